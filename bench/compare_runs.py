"""Do two benchmark runs agree query by query? (two hosts, CPU and GPU, two commits, XLA flags)

    python bench/compare_runs.py A B TASK [--planner cbirrt] [--strategy feature,joint,random]
                                 [--json FILE]

A and B are folders that ``python -m jaxconn.bench`` wrote (its ``--out``). A query's search is
fixed by its start / goal pair, its PRNG key (seed, scene, strategy), the scene and the code:
two runs of the same pair differ only where the compiled code rounds differently (another host
CPU or GPU, other XLA flags, another batch width on a GPU) or where a time limit or iteration
budget stopped one run earlier than the other. For every scene both records of a strategy hold,
the query is

- ``identical``: same pair, status, iterations and steps, and (solved) the same path bit for bit;
- ``rounding``: the same search (pair, status, iterations, steps) whose path differs in the
  last bits (the largest joint difference is reported; same waypoint count);
- ``pair``: another start / goal pair (another model, scene file, candidate filter or seed);
- ``cut``: one run stopped (TIMEOUT / BUDGET) after fewer iterations than the other ran, and
  the two agree as far as that shows (the shorter run's iterations are no more than the
  longer's): they may be the same search, stopped at different points;
- ``diverged``: anything else (the same pair, but another search).

For the same searches (identical or rounding) it gives B's planning time over A's (median, range): the speed of the two
machines on the same work. Prints a Markdown summary; ``--json`` writes it with the per-query
verdicts too (atomically). Exit status 0 when every common query is the same search (identical or rounding), 1 otherwise.
"""
from __future__ import annotations

import argparse
import pathlib
import sys
from collections.abc import Sequence

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
  sys.path.insert(0, str(ROOT))
# pylint: disable=wrong-import-position
from jaxconn import bench  # noqa: E402

VERDICTS = ("identical", "rounding", "pair", "cut", "diverged")
_STOPPED = ("TIMEOUT", "BUDGET")


def path_difference(a: dict, b: dict, dir_a: pathlib.Path, dir_b: pathlib.Path) -> float | None:
  """Largest |q_a - q_b| over the two solved paths' waypoints (0.0: bit for bit the same
  values); None where either has no path file or their waypoint counts differ."""
  if not a.get("waypoints") or not b.get("waypoints"):
    return None
  pa, pb = bench.load_path(dir_a / a["waypoints"]), bench.load_path(dir_b / b["waypoints"])
  if pa.shape != pb.shape:
    return None
  if np.array_equal(pa.view(np.uint32), pb.view(np.uint32)):
    return 0.0
  return float(np.abs(pa.astype(np.float64) - pb).max())


def verdict(a: dict, b: dict, dir_a: pathlib.Path, dir_b: pathlib.Path
            ) -> tuple[str, float | None]:
  """One query's entries in runs A and B -> (one of VERDICTS, the largest waypoint difference
  of a same-search pair of paths, else None); see the module docstring."""
  if (a["start_index"], a["goal_index"]) != (b["start_index"], b["goal_index"]):
    return "pair", None
  same = (a["status"], a["iterations"], a["steps"]) == (b["status"], b["iterations"], b["steps"])
  if same:
    if not a["success"]:
      return "identical", None
    diff = path_difference(a, b, dir_a, dir_b)
    return ("identical" if diff == 0.0 else "rounding" if diff is not None else "diverged"), diff
  short, long_ = sorted((a, b), key=lambda e: e["iterations"])
  if short["status"] in _STOPPED and short["iterations"] < long_["iterations"]:
    return "cut", None
  return "diverged", None


def compare(dir_a, dir_b, task: str, *, planner: str = "cbirrt",
            strategies: Sequence[str] = bench.STRATEGIES) -> dict:
  """Runs A and B of ``task`` -> {strategies: {s: summary}, queries: {s: {scene: verdict}},
  a: run A's environment, b: run B's}. BenchError where a folder holds no record, or the two
  share no strategy or scene."""
  dir_a, dir_b = pathlib.Path(dir_a), pathlib.Path(dir_b)
  recs_a = bench.read_task_records(dir_a, task, planner, strategies)
  recs_b = bench.read_task_records(dir_b, task, planner, strategies)
  common = [s for s in strategies if s in recs_a and s in recs_b]
  if not common:
    raise bench.BenchError(f"{dir_a} and {dir_b} hold no {planner} record of the same strategy "
                           f"of {task} (A: {', '.join(recs_a)}; B: {', '.join(recs_b)})")
  out = {"task": task, "planner": planner, "a": str(dir_a), "b": str(dir_b),
         "environment_a": recs_a[common[0]].get("environment", {}),
         "environment_b": recs_b[common[0]].get("environment", {}),
         "settings_differ": {s: sorted(k for k in set(recs_a[s]["settings"]) |
                                       set(recs_b[s]["settings"])
                                       if recs_a[s]["settings"].get(k) !=
                                       recs_b[s]["settings"].get(k)) for s in common},
         "strategies": {}, "queries": {}}
  for s in common:
    qa, qb = recs_a[s]["queries"], recs_b[s]["queries"]
    scenes = sorted(set(qa) & set(qb), key=int)
    if not scenes:
      raise bench.BenchError(f"the {s} records of {dir_a} and {dir_b} share no scene")
    both = {k: verdict(qa[k], qb[k], dir_a, dir_b) for k in scenes}
    v = {k: x[0] for k, x in both.items()}
    diffs = [x[1] for x in both.values() if x[0] == "rounding"]
    ratios = np.array([qb[k]["time_s"] / qa[k]["time_s"] for k in scenes
                       if v[k] in ("identical", "rounding") and qa[k]["success"]
                       and qa[k]["time_s"]])
    out["queries"][s] = v
    out["strategies"][s] = {
        "scenes": len(scenes), **{name: sum(x == name for x in v.values()) for name in VERDICTS},
        "solved_a": sum(qa[k]["success"] for k in scenes),
        "solved_b": sum(qb[k]["success"] for k in scenes),
        "max_rounding": max(diffs) if diffs else None,
        "time_ratio_median": float(np.median(ratios)) if len(ratios) else None,
        "time_ratio_range": [float(ratios.min()), float(ratios.max())] if len(ratios) else None,
        "time_ratio_n": int(len(ratios))}
  return out


def _host(env: dict) -> str:
  bits = [env.get("device"), env.get("host_cpu_model"), env.get("git_commit")]
  if env.get("xla_flags"):
    bits.append(f"XLA_FLAGS={env['xla_flags']}")
  return ", ".join(str(b) for b in bits if b) or "not recorded"


def markdown(result: dict) -> str:
  lines = [f"# `{result['task']}` ({result['planner']}): run B against run A, query by query", "",
           f"- A: `{result['a']}` ({_host(result['environment_a'])})",
           f"- B: `{result['b']}` ({_host(result['environment_b'])})"]
  differ = {s: d for s, d in result["settings_differ"].items() if d}
  if differ:
    lines.append("- settings that differ: " + "; ".join(
        f"{s}: {', '.join(d)}" for s, d in differ.items()))
  lines += ["", "| strategy | scenes | identical | same search, path rounded (largest dq) | "
            "other pair | cut by a limit | diverged | solved A / B | "
            "time B / A of the same solved searches (median, range, n) |",
            "|---|---|---|---|---|---|---|---|---|"]
  for s, st in result["strategies"].items():
    t = ("-" if st["time_ratio_median"] is None else
         f"{st['time_ratio_median']:.2f}x ({st['time_ratio_range'][0]:.2f}-"
         f"{st['time_ratio_range'][1]:.2f}, {st['time_ratio_n']})")
    lines.append(f"| {bench.STRATEGY_NAMES.get(s, s)} | "
                 f"{st['scenes']} | {st['identical']} | {st['rounding']}"
                 + (f" ({st['max_rounding']:.1e} rad)" if st["rounding"] else "") +
                 f" | {st['pair']} | {st['cut']} | "
                 f"{st['diverged']} | {st['solved_a']} / {st['solved_b']} | {t} |")
  return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("a", help="run A: a folder the benchmark wrote (its --out)")
  p.add_argument("b", help="run B: another")
  p.add_argument("task")
  p.add_argument("--planner", default="cbirrt")
  p.add_argument("--strategy", default=",".join(bench.STRATEGIES),
                 help="comma list of strategies (those both runs hold are compared)")
  p.add_argument("--json", default=None, help="also write the comparison here (JSON)")
  args = p.parse_args(argv)
  strategies = bench.record_strategies(p, args.strategy)
  try:
    result = compare(args.a, args.b, args.task, planner=args.planner, strategies=strategies)
  except bench.BenchError as e:
    raise SystemExit(f"compare_runs: {e}") from e
  print(markdown(result), end="")
  if args.json:
    bench._write_json(pathlib.Path(args.json), result)  # atomically, the records' layout
  return 0 if all(st["identical"] + st["rounding"] == st["scenes"]
                  for st in result["strategies"].values()) else 1


if __name__ == "__main__":
  sys.exit(main())
