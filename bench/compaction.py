"""What compaction saves: the tail of a batch whose other queries have finished.

    python bench/compaction.py [--task dual_fixed] [--batch 8] [--long-row 2] [--long 300]

Takes the ``--strategy`` queries (default Joint-Space) of the first ``--batch`` packaged scenes
of a task and plans them in one ``cbirrt.plan`` call three times, in one process:

1. ``full``: the batch at its full width to the end (``compact_every=0``);
2. ``compacted``: the same with compaction (``--every`` ticks);
3. ``alone``: the long row's query by itself, a batch of one.

Every row but ``--long-row`` gets an iteration budget of ``--short`` (it stops early, as a
solved query would); the long row gets ``--long``. So the long row does the same work in all
three runs (the same iterations and steps: checked), and its search time says what the
rows beside it cost: the tick of the full batch computes every row, finished or not, while the
compacted search goes on at the width of the rows still running. The lower bound is the long
row alone. Compilation is outside every timed figure (``plan`` compiles before its clock, and
compaction pauses the clock while it compiles the narrower width: ``compact_s``, reported).
Writes ``results/compaction_<platform>.{json,md}`` (``--out``).
"""

from __future__ import annotations

import argparse
import dataclasses
import pathlib
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "bench")]  # jaxconn from this checkout; bench/train.py


def run(args) -> dict:
  import jax
  import numpy as np
  from jaxconn import bench
  from jaxconn.planning import cbirrt
  out = {}
  t_start = time.perf_counter()

  def say(msg):  # progress on stderr: the runs below take minutes on a GPU, and this is a long job
    print(f"[compaction {time.perf_counter() - t_start:7.1f} s] {msg}", file=sys.stderr, flush=True)

  def probe(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    cfg = dataclasses.replace(cfg, shortcut_iters=0)  # the search is what is measured
    num = len(starts)
    if not 0 <= args.long_row < num:
      raise SystemExit(f"compaction: --long-row {args.long_row} is not a row of the batch "
                       f"of {num}")
    budget = np.full(num, args.short, np.int32)
    budget[args.long_row] = args.long
    say(f"compiling the batch of {num} ...")
    t0 = time.perf_counter()
    cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys, max_iters=0)
    out["setup_s"] = time.perf_counter() - t0
    runs = {}
    for name, every in (("full", 0), ("compacted", args.every)):
      say(f"{name}: row {args.long_row} to {args.long} iterations, the others to {args.short} ...")
      res = cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys,
                        time_limit=args.time_limit, max_iters=budget, compact_every=every,
                        compact_min_width=2)  # (the default, 16, would leave a batch of 8)
      runs[name] = res
      say(f"{name}: search {float(res.elapsed_s):.1f} s, widths {list(map(int, res.widths))}, "
          f"compaction compile {float(res.compact_s):.1f} s")
    one = slice(args.long_row, args.long_row + 1)
    take = lambda x: jax.tree.map(lambda a: a[one], x)
    say("alone: compiling the batch of one ...")
    t0 = time.perf_counter()
    cbirrt.plan(fns, cfg, starts[one], goals[one], take(params), lower, upper, keys[one],
                max_iters=0)  # compiles the batch of one (compaction may have already)
    out["setup_alone_s"] = time.perf_counter() - t0
    runs["alone"] = cbirrt.plan(fns, cfg, starts[one], goals[one], take(params), lower, upper,
                                keys[one], time_limit=args.time_limit,
                                max_iters=budget[one], compact_every=0)
    say(f"alone: search {float(runs['alone'].elapsed_s):.1f} s")
    row = {"full": args.long_row, "compacted": args.long_row, "alone": 0}
    for name, res in runs.items():
      r = row[name]
      out[name] = {
          "search_s": float(res.elapsed_s), "widths": [int(w) for w in res.widths],
          "compact_s": float(res.compact_s),
          "long_status": cbirrt.Status(int(res.status[r])).name,
          "long_iterations": int(res.iterations[r]), "long_steps": int(res.steps[r]),
          "ms_per_step": 1e3 * float(res.elapsed_s) / max(int(res.steps[r]), 1),
          "iterations": [int(i) for i in res.iterations],
          "status": [int(s) for s in res.status]}
    full, comp = runs["full"], runs["compacted"]
    out["same_results"] = bool(
        np.array_equal(full.status, comp.status) and np.array_equal(full.steps, comp.steps)
        and np.array_equal(full.iterations, comp.iterations)
        and all(np.array_equal(a, b) for a, b in zip(full.paths, comp.paths)))
    out["same_long_row_alone"] = bool(
        runs["alone"].steps[0] == full.steps[args.long_row]
        and np.array_equal(runs["alone"].paths[0], full.paths[args.long_row]))
    out["batch"] = num
    return comp

  say(f"{args.task}: preparing the first {args.batch} scenes' {args.strategy} queries ...")
  with tempfile.TemporaryDirectory() as tmp:
    bench.run_task(args.task, strategies=(args.strategy,), num_scenes=args.batch,
                   time_limit=args.time_limit, out=tmp, batch_queries=args.batch,
                   checkpoint=args.checkpoint,
                   plan_fn=probe, progress=False, check=0, log=lambda *a, **k: None)
  dev = jax.devices()[0]
  out["device"] = f"{dev.platform}: {dev.device_kind}"
  return out


def markdown(result: dict) -> str:
  env = result["environment"]
  lines = [
      f"# Compaction: the tail of a batch ({result['task']}, batch {result['batch']})", "",
      f"`{result['command']}`; device {result['device']}, jax {env.get('jax')}, commit "
      f"{env.get('git_commit')}. The {result.get('strategy', 'joint')} queries of the first "
      f"{result['batch']} packaged "
      f"scenes in one `cbirrt.plan` call; every row but row {result['long_row']} stops after "
      f"{result['short']} iterations, that row gets {result['long']}. Search time (compilation "
      f"excluded; compaction's own compile time beside it, the clock paused).", "",
      "| run | widths | search s | long row: status | iterations | steps | ms / step | "
      "compaction s (clock paused) |",
      "|---|---|---|---|---|---|---|---|"]
  for name in ("full", "compacted", "alone"):
    r = result[name]
    lines.append(
        f"| {name} | {' -> '.join(map(str, r['widths']))} | {r['search_s']:.2f} | "
        f"{r['long_status']} | {r['long_iterations']} | "
        f"{r['long_steps']} | {r['ms_per_step']:.1f} | {r['compact_s']:.1f} |")
  full, comp, alone = (result[k]["search_s"] for k in ("full", "compacted", "alone"))
  lines += [
      "",
      f"Compacted against full: **{full / max(comp, 1e-9):.2f}x** faster; the bound, the long "
      f"row alone: {full / max(alone, 1e-9):.2f}x (compacted is "
      f"{comp / max(alone, 1e-9):.2f}x the row alone: its first ticks ran at the full width, "
      f"the rest at width {result['compacted']['widths'][-1]}). Same results with and without compaction (status, "
      f"iterations, steps, paths of every row): {'yes' if result['same_results'] else 'NO'}; "
      f"the long row alone ran the same search: "
      f"{'yes' if result['same_long_row_alone'] else 'no'}"
      + ("." if result["same_results"] and result["same_long_row_alone"] else
         " (programs compiled for different widths round differently here, and the searches "
         "then diverge: compare the rows' step counts, not their paths)."),
      f"Set-up (compilation) of the batch: {result['setup_s']:.1f} s, of the batch of one: "
      f"{result['setup_alone_s']:.1f} s"
      + (" (compaction had compiled width 1 already)." if 1 in result["compacted"]["widths"]
         else " (compiled there: compaction stopped at width "
         f"{result['compacted']['widths'][-1]}, as the next width, 1, is more than a quarter "
         f"of it)."), ""]
  return "\n".join(lines)


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("--markdown-only", default=None, metavar="JSON",
                 help="rewrite the Markdown next to a results JSON of this script and stop")
  p.add_argument("--task", default="dual_fixed")
  p.add_argument("--batch", type=int, default=8, help="queries in the batch (first N scenes)")
  p.add_argument("--strategy", default="joint", help="the queries' selection strategy")
  p.add_argument("--checkpoint", default="runs/{task}", help="model (Feature-Space only)")
  p.add_argument("--long-row", type=int, default=2, help="the row that keeps searching")
  p.add_argument("--long", type=int, default=300, help="its iteration budget")
  p.add_argument("--short", type=int, default=10, help="the other rows' iteration budget")
  p.add_argument("--every", type=int, default=32, help="compaction period (ticks)")
  p.add_argument("--time-limit", type=float, default=600.0)
  p.add_argument("--out", default=str(ROOT / "results"))
  args = p.parse_args(argv)
  if args.markdown_only:
    import json
    from train import atomic_write
    path = pathlib.Path(args.markdown_only)
    text = markdown(json.loads(path.read_text()))
    atomic_write(path.with_suffix(".md"), lambda f: f.write(text))
    return 0
  if args.strategy not in ("random", "joint", "feature"):
    p.error(f"--strategy must be random, joint or feature, got {args.strategy!r}")
  if args.batch < 2 or args.long < 1 or args.short < 1 or args.every < 1:
    p.error("need --batch >= 2 and --long, --short, --every >= 1")
  result = run(args)
  from jaxconn import bench
  from train import write_results
  result.update(task=args.task, strategy=args.strategy, long_row=args.long_row, long=args.long, short=args.short,
                every=args.every, environment=bench.environment(),
                command="python bench/compaction.py " + " ".join(
                    sys.argv[1:] if argv is None else argv))
  text = markdown(result)
  plat = result["device"].split(":")[0]
  write_results(f"compaction_{plat}", result, text, out=args.out)
  print(text)
  return 0


if __name__ == "__main__":
  sys.exit(main())
