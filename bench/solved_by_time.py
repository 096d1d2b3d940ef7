"""How many queries had each benchmark run solved after t seconds? (planner settings compared)

    python bench/solved_by_time.py TASK LABEL=DIR [LABEL=DIR ...] [--strategy random,joint,feature]
                                   [--planner cbirrt] [--at 1,2,5,10,30,60,100] [--out DIR]

Each DIR is a ``python -m jaxconn.bench --out`` folder holding TASK's records. A success rate
at the time limit is one point of a heavy-tailed run-time distribution; this gives the whole
curve: per run and strategy (and pooled over the strategies), the queries solved within each
of the ``--at`` times, the median and 90th percentile of the time to solve (an unsolved query
counts as never solved, so a percentile past the solved fraction is "never"), and the failed
scenes. The first run is the reference: each later run's pooled failures at the limit are set
against its with Fisher's exact test (two-sided; the runs plan other searches, so they are not
paired by query). Beside it, each run's sustained search rate: the median constrained steps
and iterations per second of the queries that searched at least ``RATE_MIN_S`` (what a step
costs on that host at that step length). Writes ``solved_by_time.{json,md}`` (atomically) and
``solved_by_time.png`` (fraction solved against time, one line per run, pooled) under
``--out`` (default: the first DIR). A missing record, or runs of other scenes or time limits,
stop it with a message that names the fix.
"""
from __future__ import annotations

import argparse
import math
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
for path in (ROOT, ROOT / "bench"):  # jaxconn from this checkout; bench/_analysis
  if str(path) not in sys.path:
    sys.path.insert(0, str(path))
# pylint: disable=wrong-import-position
from jaxconn import bench  # noqa: E402

DEFAULT_AT = "1,2,5,10,30,60,100"
RATE_MIN_S = 5.0  # queries searching at least this long give the sustained step rate


def rates(rec: dict) -> np.ndarray:
  """A record -> (K, 2) constrained steps and iterations per second of its queries that
  searched at least RATE_MIN_S (an unsolved query searched for the time limit)."""
  limit = float(rec["settings"]["time_limit"])
  out = []
  for q in rec["queries"].values():
    t = float(q["time_s"]) if q.get("success") else limit
    if t >= RATE_MIN_S and q.get("steps") is not None:
      out.append((q["steps"] / t, q["iterations"] / t))
  return np.asarray(out, np.float64).reshape(-1, 2)


def solve_times(rec: dict) -> tuple[list[str], np.ndarray]:
  """A record -> (scene ids in order, (N,) time to solve, inf where unsolved)."""
  ids = sorted(rec["queries"], key=int)
  t = [float(rec["queries"][k]["time_s"]) if rec["queries"][k].get("success") else math.inf
       for k in ids]
  return ids, np.asarray(t, np.float64)


def quantile(times: np.ndarray, q: float) -> float | None:
  """The q-quantile of times to solve (inf counts as unsolved): the smallest t with at least
  q * N queries solved by t (the empirical inverse CDF); None if fewer ever solved."""
  k = max(1, math.ceil(q * len(times)))
  t = float(np.sort(times)[k - 1])
  return t if math.isfinite(t) else None


def summarise(times: np.ndarray, at: list[float]) -> dict:
  return {"queries": int(len(times)), "solved": int(np.isfinite(times).sum()),
          "solved_by": {f"{t:g}": int((times <= t).sum()) for t in at},
          "median_s": quantile(times, 0.5), "p90_s": quantile(times, 0.9)}


def fisher(fail_a: int, n_a: int, fail_b: int, n_b: int) -> float:
  from scipy import stats
  return float(stats.fisher_exact([[fail_a, n_a - fail_a], [fail_b, n_b - fail_b]])[1])


def analyse(task: str, runs: list[tuple[str, pathlib.Path]], strategies: list[str],
            planner: str, at: list[float]) -> tuple[dict, list[np.ndarray]]:
  """-> (the result dict, runs in order, the first the reference; each run's pooled times)."""
  out, ref, all_times = [], None, []
  for label, folder in runs:
    entry = {"label": label, "folder": str(folder), "strategies": {}}
    pooled, rate = [], []
    for s in strategies:
      path = bench.record_path(folder, task, planner, s)
      if not path.is_file():
        raise SystemExit(f"solved_by_time: no record {path}: run jaxconn.bench --task {task} "
                         f"--strategy {s} --out {folder} first, or leave {s} out (--strategy)")
      try:
        rec = bench.read_record(path)
      except bench.BenchError as e:
        raise SystemExit(f"solved_by_time: {e}") from e
      st = rec["settings"]
      here = (st.get("scenes"), st["time_limit"])
      if ref is None:
        ref = here
      elif here != ref:
        raise SystemExit(f"solved_by_time: {path} has scenes {here[0]} / time limit {here[1]} s, "
                         f"the first run {ref[0]} / {ref[1]} s: compare runs of the same protocol")
      ids, times = solve_times(rec)
      entry["strategies"][s] = {**summarise(times, at),
                                "failed_scenes": [int(k) for k, t in zip(ids, times) if not math.isfinite(t)]}
      entry.setdefault("step", st["planner_config"]["step"])
      entry.setdefault("host", rec.get("environment", {}).get("host_cpu_model"))
      pooled.append(times)
      rate.append(rates(rec))
    entry["pooled"] = summarise(np.concatenate(pooled), at)
    rate = np.concatenate(rate)
    entry["rate"] = {"queries": int(len(rate)),
                     "steps_per_s": float(np.median(rate[:, 0])) if len(rate) else None,
                     "iterations_per_s": float(np.median(rate[:, 1])) if len(rate) else None}
    all_times.append(np.concatenate(pooled))
    out.append(entry)
  base = out[0]["pooled"]
  for e in out[1:]:
    p = e["pooled"]
    e["fisher_p_vs_first"] = fisher(base["queries"] - base["solved"], base["queries"],
                                    p["queries"] - p["solved"], p["queries"])
  return {"task": task, "planner": planner, "strategies": strategies, "at_s": at,
          "time_limit_s": ref[1], "runs": out}, all_times


def markdown(result: dict) -> str:
  at = [f"{t:g}" for t in result["at_s"]]
  fmt = lambda x: "never" if x is None else f"{x:.2f}"  # noqa: E731
  lines = [f"# {result['task']}: queries solved by time t ({result['planner']})", "",
           f"Command: `{result.get('command', '')}`", "",
           "| run | step (rad) | strategy | n | " + " | ".join(f"by {t} s" for t in at)
           + " | median (s) | p90 (s) | failed scenes |",
           "|---|---|---|---|" + "---|" * len(at) + "---|---|---|"]
  for e in result["runs"]:
    for s, v in [*e["strategies"].items(), ("pooled", e["pooled"])]:
      fails = ", ".join(map(str, v.get("failed_scenes", []))) if s != "pooled" else \
          f"{v['queries'] - v['solved']} in all"
      name = f"**{s}**" if s == "pooled" else s
      lines.append(f"| {e['label']} | {e['step']:g} | {name} | {v['queries']} | "
                   + " | ".join(str(v["solved_by"][t]) for t in at)
                   + f" | {fmt(v['median_s'])} | {fmt(v['p90_s'])} | {fails} |")
  lines += ["", f"Sustained search rate, median over the queries that searched at least "
            f"{RATE_MIN_S:g} s (an unsolved one for the whole limit): constrained steps (one "
            "projection + edge check each) and iterations per second:", "",
            "| run | step (rad) | queries | steps / s | iterations / s | steps / s x step (rad / s) |",
            "|---|---|---|---|---|---|"]
  for e in result["runs"]:
    r = e["rate"]
    if r["queries"]:
      lines.append(f"| {e['label']} | {e['step']:g} | {r['queries']} | {r['steps_per_s']:.0f} | "
                   f"{r['iterations_per_s']:.0f} | {r['steps_per_s'] * e['step']:.0f} |")
  lines += ["", "Pooled failures at the limit against the first run (Fisher's exact test, "
            "two-sided; other searches, not paired by query):", ""]
  first = result["runs"][0]
  for e in result["runs"][1:]:
    a, b = first["pooled"], e["pooled"]
    lines.append(f"- {e['label']}: {b['queries'] - b['solved']} of {b['queries']} vs "
                 f"{first['label']}: {a['queries'] - a['solved']} of {a['queries']}, "
                 f"p = {e['fisher_p_vs_first']:.3g}")
  return "\n".join(lines) + "\n"


def plot(result: dict, times: list[np.ndarray], path: pathlib.Path) -> None:
  import matplotlib
  matplotlib.use("Agg")
  import matplotlib.pyplot as plt

  from jaxconn._io import atomic_write
  fig, ax = plt.subplots(figsize=(6.4, 4.0))
  limit = result["time_limit_s"]
  grid = np.logspace(-1, math.log10(limit), 400)
  for e, t in zip(result["runs"], times):
    ax.plot(grid, [(t <= g).mean() for g in grid], label=e["label"])
  ax.set_xscale("log")
  ax.set_xlabel("time to solve (s, log)")
  ax.set_ylabel("fraction of queries solved")
  ax.set_title(f"{result['task']}: {', '.join(result['strategies'])} pooled")
  ax.grid(alpha=0.3)
  ax.legend()
  fig.tight_layout()
  atomic_write(path, lambda f: fig.savefig(f, dpi=120, format="png"), mode="wb")
  plt.close(fig)


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("task")
  p.add_argument("runs", nargs="+", metavar="LABEL=DIR")
  p.add_argument("--strategy", default="random,joint,feature")
  p.add_argument("--planner", default="cbirrt")
  p.add_argument("--at", default=DEFAULT_AT, help=f"times in s (default {DEFAULT_AT})")
  p.add_argument("--out", default=None)
  args = p.parse_args(argv)
  runs = []
  for r in args.runs:
    label, sep, folder = r.partition("=")
    if not sep or not label or not folder:
      p.error(f"a run is LABEL=DIR (e.g. step0.2=results/x), got {r!r}")
    runs.append((label, pathlib.Path(folder)))
  try:
    at = sorted(float(t) for t in args.at.split(","))
  except ValueError:
    p.error(f"--at takes a comma list of seconds, got {args.at!r}")
  result, times = analyse(args.task, runs, args.strategy.split(","), args.planner, at)
  from _analysis import write_analysis
  out = pathlib.Path(args.out) if args.out else runs[0][1]
  out.mkdir(parents=True, exist_ok=True)
  plot(result, times, out / "solved_by_time.png")
  return write_analysis("solved_by_time", result, markdown, out, argv=argv)


if __name__ == "__main__":
  sys.exit(main())
