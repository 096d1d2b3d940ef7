"""The planner's edge-check round size against its time per tick (one query, same search).

    python bench/edge_reach.py [--task dual_fixed] [--reach 1.5,1.15] [--repeats 5] \
        [--rounds 2] [--out results]

``cbirrt`` checks a step's edge in rounds of ``_edge_chunk(cfg)`` points (a while loop that
stops at the edge's end or at its first failure). The verdict does not depend on the round
size; the work does: a round evaluates all its points (a projection and a point check each),
those past the edge's end included, and an edge longer than a round takes another round.
``cbirrt._EDGE_REACH`` sets the round per backend, in steps (``ceil(reach * step /
spacing) - 1`` points). For each reach one child process (compiling afresh, persistent cache
off) plans the task's first Joint-Space query ``--repeats`` times and reports ms per tick;
``--rounds`` runs the children again in alternating order, so that drift on a shared machine
reaches every value. The limit: on a CPU a tick costs about its evaluated points (the edge
round's plus the step's and the sample's projections), so the ideal is the fewest points that
still fit a typical step in one round; on a GPU a round costs its latency, not its width.
Writes ``<out>/edge_reach_<platform>.json`` and ``.md`` (atomically) with device, versions and
the command.
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import children  # noqa: E402  (bench/children.py: the child RESULT line)


def _child(task: str, reach: float, repeats: int) -> dict:
  import jax
  import numpy as np
  jax.config.update("jax_enable_compilation_cache", False)
  sys.path.insert(0, str(ROOT))
  from jaxconn import bench
  from jaxconn.planning import cbirrt
  cbirrt._EDGE_REACH[jax.default_backend()] = reach  # pylint: disable=protected-access
  out = {}

  def probe(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    t0 = time.perf_counter()
    cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys, time_limit=1.0,
                max_iters=0)
    out["setup_s"] = time.perf_counter() - t0
    times = []
    for _ in range(repeats):
      res = cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys, time_limit=60.0)
      times.append(float(res.elapsed_s))
    ticks = int(np.max(res.steps))
    out.update(chunk=cbirrt._edge_chunk(cfg), ticks=ticks,  # pylint: disable=protected-access
               iterations=[int(i) for i in res.iterations],
               status=[int(s) for s in res.status], times_s=times,
               ms_per_tick=[1e3 * t / max(ticks, 1) for t in times])
    return res

  with tempfile.TemporaryDirectory() as tmp:
    bench.run_task(task, strategies=("joint",), num_scenes=1, time_limit=60.0, out=tmp,
                   batch_queries=1, plan_fn=probe, progress=False, check=0,
                   log=lambda *a, **k: None)
  dev = jax.devices()[0]
  out["device"] = f"{dev.platform}: {dev.device_kind}"
  return out


def summarize(runs: list[dict]) -> dict[str, dict]:
  """Child results (each with "reach") -> per reach: chunk, median ms per tick over every
  repeat of every round, each round's median, set-ups, and whether every run took the same
  search (ticks, iterations, status) as the first reach's first run."""
  ref = runs[0]
  out = {}
  for r in runs:
    row = out.setdefault(str(r["reach"]), {"reach": r["reach"], "chunk": r["chunk"],
                                           "ms": [], "round_ms": [], "setup_s": [],
                                           "same_search": True})
    row["ms"] += r["ms_per_tick"]
    row["round_ms"].append(statistics.median(r["ms_per_tick"]))
    row["setup_s"].append(r["setup_s"])
    row["same_search"] &= all(r[k] == ref[k] for k in ("ticks", "iterations", "status"))
  for row in out.values():
    row["median_ms"] = statistics.median(row.pop("ms"))
  return out


def markdown(result: dict) -> str:
  rows, env = result["summary"], result["environment"]
  base = next(iter(rows.values()))
  lines = [f"# Edge-check round size: {result['task']}, one query", "",
           f"`{result['command']}`", "",
           f"Device {result['device']}, jax {env['jax']}, commit {env['git_commit']}; "
           f"{result['repeats']} timed searches per child, {result['rounds']} rounds of "
           "children in alternating order, persistent compilation cache off. Reach: steps one "
           "round covers (`cbirrt._EDGE_REACH`); points: per round. Same search: ticks, "
           "iterations and status equal to the first row's in every run.", "",
           "| reach | points | ms / tick (median) | per round | vs first | set-up s | same search |",
           "|---|---|---|---|---|---|---|"]
  for row in rows.values():
    lines.append(f"| {row['reach']:g} | {row['chunk']} | {row['median_ms']:.2f} | "
                 f"{', '.join(f'{m:.2f}' for m in row['round_ms'])} | "
                 f"{row['median_ms'] / base['median_ms']:.2f}x | "
                 f"{', '.join(f'{s:.0f}' for s in row['setup_s'])} | "
                 f"{'yes' if row['same_search'] else 'no'} |")
  return "\n".join(lines) + "\n"


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("--task", default="dual_fixed")
  p.add_argument("--reach", default="1.5,1.15", help="comma list; the first is the peer")
  p.add_argument("--repeats", type=int, default=5, help="timed searches per child")
  p.add_argument("--rounds", type=int, default=2, help="children per reach, alternating order")
  p.add_argument("--out", default=str(ROOT / "results"))
  p.add_argument("--child", type=float, default=None, help=argparse.SUPPRESS)
  args = p.parse_args(argv)
  if args.child is not None:
    children.emit(_child(args.task, args.child, args.repeats))
    return 0
  try:
    reaches = [float(x) for x in args.reach.split(",") if x.strip()]
  except ValueError:
    p.error(f"--reach: {args.reach!r} is not a comma list of numbers (e.g. 1.5,1.15)")
  if not reaches or min(reaches) <= 0 or args.repeats < 1 or args.rounds < 1:
    p.error("--reach needs positive values; --repeats and --rounds must be >= 1")
  runs = []
  for k in range(args.rounds):
    for reach in (reaches if k % 2 == 0 else reaches[::-1]):
      cmd = [sys.executable, __file__, "--child", str(reach), "--task", args.task,
             "--repeats", str(args.repeats)]
      proc = subprocess.run(cmd, stdout=subprocess.PIPE, text=True, check=False)
      child = children.parse(proc.stdout)
      if proc.returncode != 0 or child is None:
        raise SystemExit(f"edge_reach: reach {reach} failed (exit {proc.returncode}); "
                         "its error is above")
      r = {"reach": reach, **child}
      print(f"[edge_reach] round {k}, reach {reach:g} ({r['chunk']} points): "
            f"{statistics.median(r['ms_per_tick']):.2f} ms / tick", flush=True)
      runs.append(r)
  runs.sort(key=lambda r: reaches.index(r["reach"]))  # stable: rounds stay in order
  sys.path[:0] = [str(ROOT), str(ROOT / "bench")]
  from jaxconn import bench
  from train import write_results
  command = "python bench/edge_reach.py " + " ".join(sys.argv[1:] if argv is None else argv)
  result = {"task": args.task, "repeats": args.repeats, "rounds": args.rounds,
            "device": runs[0]["device"], "summary": summarize(runs), "runs": runs,
            "environment": bench.environment(), "command": command}
  text = markdown(result)
  write_results(f"edge_reach_{result['device'].split(':')[0]}", result, text, out=args.out)
  print(text)
  return 0


if __name__ == "__main__":
  sys.exit(main())
