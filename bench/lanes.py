"""The latency of one query alone against the number of lanes (OR-parallel searches).

    python bench/lanes.py [--task dual_fixed] [--strategy joint] [--scenes 10] \
        [--lanes 1,8,32] [--checkpoint runs/{task}] [--out results/lanes_<platform>]

Each query of the first ``--scenes`` benchmark scenes is planned alone
(``python -m jaxconn.bench --batch-queries 1 --lanes K``) once per K, in one
process: every K's programs are compiled first, side by side on threads (XLA
compiles with the GIL released), then the K runs go one after the other on the
same device, so lanes=1 is the peer measured in the same run. Joint-Space (the
default) needs no trained model. Each K's benchmark records go to
``<out>/lanes_<K>/`` (resumable, checkable like any benchmark record); the
summary (per K: solved, mean / median / max planning time of the solved
queries, the speed-up of the mean over lanes=1 on the queries both solved, the
paper's time and a tenth of it) to ``<out>/lanes.json`` and ``lanes.md``, rewritten after
every K (marked partial until the last), so a run stopped by a time limit keeps its summary.
``--summary-only`` rebuilds that summary from the records under ``<out>`` (also partial ones,
e.g. a K cut mid-way) without planning anything.

The limit: a search of one query is a chain of small dependent kernels (one
constrained step per tick), so a GPU runs it far below its throughput and K
lanes cost little more per tick than one until the device fills; the expected
time to the first of K independent solutions falls with K as far as the spread
of one search's solve times allows (its fastest runs bound it).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
# pylint: disable=g-import-not-at-top,wrong-import-position
from train import ROOT, write_results  # also puts the repo root on sys.path

from jaxconn import bench
# pylint: enable=g-import-not-at-top,wrong-import-position


def _depth(entry: dict) -> int:
  """The chain of dependent steps of the search that solved a query (lanes=1: its steps)."""
  return entry.get("winner_steps", entry["steps"])


def summarize(records: dict[int, dict], task: str, strategy: str) -> dict:
  """{K: benchmark record} -> per-K latency statistics (times of solved queries)."""
  paper = bench.PAPER_CBIRRT.get(task, {}).get(strategy, (np.nan, np.nan, np.nan))
  base = records.get(1, {}).get("queries", {})
  rows = []
  for k in sorted(records):
    qs = records[k]["queries"]
    times = np.array([e["time_s"] for e in qs.values() if e["success"]], float)
    both = [s for s, e in qs.items() if e["success"] and s in base and base[s]["success"]]
    speedup = (float(np.mean([base[s]["time_s"] for s in both])
                     / np.mean([qs[s]["time_s"] for s in both])) if both and k != 1 else None)
    setup = [e["batch"]["setup_s"] for e in qs.values() if e.get("batch")]
    depths = np.array([_depth(e) for e in qs.values() if e["success"]], float)
    depth_speedup = (float(np.mean([_depth(base[s]) for s in both])
                           / np.mean([_depth(qs[s]) for s in both])) if both and k != 1 else None)
    rows.append({
        "lanes": k, "queries": len(qs), "solved": int(len(times)),
        "mean_s": float(times.mean()) if len(times) else None,
        "median_s": float(np.median(times)) if len(times) else None,
        "max_s": float(times.max()) if len(times) else None,
        "std_s": float(times.std()) if len(times) else None,
        "speedup_vs_1": speedup, "common_solved": len(both) if k != 1 else None,
        "iterations_mean": float(np.mean([e["iterations"] for e in qs.values()])) if qs else None,
        "winner_steps_mean": float(depths.mean()) if len(depths) else None,
        "winner_steps_median": float(np.median(depths)) if len(depths) else None,
        "depth_speedup_vs_1": depth_speedup,
        "setup_s_first": float(setup[0]) if setup else None})
  return {"task": task, "strategy": strategy, "paper_mean_s": paper[0],
          "target_s": paper[0] / 10, "rows": rows}


def markdown(summary: dict, env: dict, command: str, compile_s: float | None) -> str:
  compiled = ("not recorded (summary rebuilt from the records)" if compile_s is None
              else f"{compile_s:.0f} s")
  lines = [f"# One query alone vs lanes: {summary['task']}, {summary['strategy']}",
           "", f"`{command}`", "",
           f"Device {env['device']}, jax {env['jax']}, mujoco {env['mujoco']}, commit "
           f"{env['git_commit']}. Programs of every K compiled side by side first: "
           f"{compiled}. Paper (CBiRRT, {summary['strategy']}): "
           f"{summary['paper_mean_s']:.2f} s mean; a tenth: {summary['target_s']:.2f} s.", ""]
  if summary.get("partial"):
    lines += [f"**Partial**: {summary['partial']}.", ""]
  lines += [
           "Steps of the winner: the steps of the lane that solved the query, one per tick, "
           "the chain of dependent steps a device runs whatever the lanes beside it; where a "
           "tick of K lanes costs what a tick of one does (a GPU below its throughput), the "
           "time falls by the depth speed-up.", "",
           "| lanes | solved | mean s | median s | max s | speed-up of the mean vs 1 lane "
           "(queries both solved) | iterations / query (all lanes) | steps of the winner, "
           "mean / median | depth speed-up vs 1 lane |",
           "|---|---|---|---|---|---|---|---|---|"]
  f = lambda x: "-" if x is None else f"{x:.2f}"
  for r in summary["rows"]:
    sp = "-" if r["speedup_vs_1"] is None else f"{r['speedup_vs_1']:.2f}x ({r['common_solved']})"
    ds = "-" if r["depth_speedup_vs_1"] is None else f"{r['depth_speedup_vs_1']:.2f}x"
    depth = ("-" if r["winner_steps_mean"] is None else
             f"{r['winner_steps_mean']:.0f} / {r['winner_steps_median']:.0f}")
    lines.append(f"| {r['lanes']} | {r['solved']} / {r['queries']} | {f(r['mean_s'])} | "
                 f"{f(r['median_s'])} | {f(r['max_s'])} | {sp} | {f(r['iterations_mean'])} | "
                 f"{depth} | {ds} |")
  return "\n".join(lines) + "\n"


def main(argv=None) -> int:
  import jax

  from jaxconn.planning import cbirrt
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("--task", default="dual_fixed")
  p.add_argument("--strategy", default="joint", choices=bench.STRATEGIES)
  p.add_argument("--scenes", type=bench.positive(int), default=10)
  p.add_argument("--lanes", default="1,8,32", help="comma list of K (1 is the peer)")
  p.add_argument("--time-limit", type=bench.positive(float), default=100.0)
  p.add_argument("--checkpoint", default="runs/{task}", help="feature strategy's model")
  p.add_argument("--out", default=None, help="default results/lanes_<platform>")
  p.add_argument("--summary-only", action="store_true",
                 help="rebuild lanes.json / lanes.md from the records under --out; plan nothing")
  args = p.parse_args(argv)
  try:
    lanes = sorted({int(k) for k in args.lanes.split(",") if k})
  except ValueError:
    p.error(f"--lanes: {args.lanes!r} is not a comma list of integers")
  if not lanes or lanes[0] < 1:
    p.error(f"--lanes: need integers >= 1, got {args.lanes!r}")
  out = pathlib.Path(args.out or ROOT / "results" / f"lanes_{jax.default_backend()}")
  command = "python bench/lanes.py " + " ".join(sys.argv[1:] if argv is None else argv)
  if args.summary_only:
    records = {}
    for k in lanes:
      recs = bench.read_task_records(out / f"lanes_{k}", args.task, strategies=(args.strategy,),
                                     missing_ok=True)
      if args.strategy in recs:
        records[k] = recs[args.strategy]
    if not records:
      raise SystemExit(f"lanes: no {args.strategy} records of {args.task} under "
                       f"{out}/lanes_<K> for K in {lanes}; give the --out of the run")
    env = next(iter(records.values()))["environment"]
    write_summary(records, args, lanes, out, env,
                  f"{command}  # from the records of: {env.get('command', '?')}", None)
    return 0
  compile_s = [0.0]

  def plan_fn(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    if not compile_s[0]:  # first query: compile every K's programs side by side
      t0 = time.perf_counter()
      with concurrent.futures.ThreadPoolExecutor(len(lanes)) as pool:
        for f in [pool.submit(cbirrt.plan, fns, cfg, starts, goals, params, lower, upper,
                              keys, time_limit=1.0, max_iters=0, lanes=k) for k in lanes]:
          f.result()
      compile_s[0] = time.perf_counter() - t0
      print(f"[lanes] compiled for lanes {lanes} in {compile_s[0]:.1f} s", flush=True)
    return cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw)

  records = {}
  for k in lanes:
    print(f"[lanes] {args.task} {args.strategy}: {args.scenes} queries alone, {k} lane(s)",
          flush=True)
    rec = bench.run_task(args.task, strategies=(args.strategy,), num_scenes=args.scenes,
                         time_limit=args.time_limit, out=out / f"lanes_{k}",
                         checkpoint=args.checkpoint, batch_queries=1, lanes=k,
                         plan_fn=plan_fn, progress=False, check=args.scenes)
    records[k] = rec[args.strategy]
    text = write_summary(records, args, lanes, out, bench.environment(), command, compile_s[0])
  print(text)
  return 0


def write_summary(records: dict[int, dict], args, lanes: list[int], out: pathlib.Path,
                  env: dict, command: str, compile_s: float | None) -> str:
  """Writes <out>/lanes.json and lanes.md for the K's in ``records`` (partial: a K of ``lanes``
  without its record, or a record with fewer than ``--scenes`` queries); -> the Markdown."""
  summary = summarize(records, args.task, args.strategy)
  short = [f"K={k} has {len(records[k]['queries'])} of {args.scenes} queries"
           for k in lanes if k in records and len(records[k]["queries"]) < args.scenes]
  short += [f"K={k} not run" for k in lanes if k not in records]
  summary.update(environment=env, command=command, compile_s=compile_s,
                 partial="; ".join(short) or None)
  text = markdown(summary, env, command, compile_s)
  write_results("lanes", summary, text, out=out)
  return text


if __name__ == "__main__":
  sys.exit(main())
