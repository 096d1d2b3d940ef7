"""Re-plan a few benchmark queries with far more search: are their pairs connected at all?

    python bench/hard_queries.py --task fixed_orientation --scene-ids 16,52,97 \
        --strategy joint,feature --lanes 64 --time-limit 300 --out results/gpu_hard_fo

A query that the benchmark lost to its time limit is either a pair that is not connected (the
pick's fault) or a connected pair whose search is in the long tail of CBiRRT's run times (the
planner's luck). This plans the given scenes' queries of the given strategies -- the same
candidates and so the same Joint- and Feature-Space picks as ``python -m jaxconn.bench``
(Random draws per scene id, so its pick is the benchmark's too) -- with many independent
searches per query (``--lanes``) and a long limit, through ``jaxconn.bench.run_task`` on the
subset of scenes. A solved query proves its pair connected (the path is re-checked with
MuJoCo's C API like every benchmark path); an unsolved one after that much search is strong
evidence against it.

The records under ``--out`` number the subset's scenes 0..k-1 (their search keys follow that
numbering, so these are other searches than the benchmark's); ``hard_queries.json`` and
``hard_queries.md`` map them back to the benchmark's scene ids, with each query's pick and
outcome; ``scenes/<task>.npz`` is the subset they ran on (``bench/check_paths.py OUT TASK
--scenes-path OUT/scenes`` re-checks the paths).
"""

import argparse
import dataclasses
import pathlib
import sys
from unittest import mock

import numpy as np

from jaxconn import bench, scenes as scenes_lib


def subset(scenes, ids):
  """The scenes ``ids`` (benchmark numbering) of ``scenes`` as a Scenes of their own."""
  bad = [i for i in ids if not 0 <= i < len(scenes)]
  if bad:
    raise SystemExit(f"hard_queries: scene ids {bad} outside 0..{len(scenes) - 1}")
  return dataclasses.replace(scenes, **{k: v[np.asarray(ids)] for k, v in scenes.arrays().items()})


def main(argv=None, plan_fn=None):
  """The CLI; ``plan_fn`` replaces ``cbirrt.plan`` (tests)."""
  ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  ap.add_argument("--task", required=True)
  ap.add_argument("--scene-ids", required=True, help="comma list of benchmark scene ids")
  ap.add_argument("--strategy", default="joint,feature")
  ap.add_argument("--lanes", type=int, default=64)
  ap.add_argument("--time-limit", type=float, default=300.0)
  ap.add_argument("--max-iterations", type=int, default=None)
  ap.add_argument("--checkpoint", default="runs/{task}")
  ap.add_argument("--scenes-path", default=None)
  ap.add_argument("--out", required=True)
  ap.add_argument("--check", type=int, default=10 ** 6,
                  help="solved paths per strategy re-checked with MuJoCo (default: all)")
  ap.add_argument("--no-progress", action="store_true")
  args = ap.parse_args(argv)
  ids = [int(s) for s in args.scene_ids.split(",") if s.strip()]
  if not ids or len(set(ids)) != len(ids):
    raise SystemExit(f"hard_queries: --scene-ids needs distinct ids, got {args.scene_ids!r}")
  strategies = tuple(s.strip() for s in args.strategy.split(",") if s.strip())
  unknown = [s for s in strategies if s not in bench.STRATEGIES]
  if unknown:
    raise SystemExit(f"hard_queries: unknown strategies {unknown} (use {', '.join(bench.STRATEGIES)})")
  full = scenes_lib.load_scenes(args.task, args.scenes_path)
  sub = subset(full, ids)
  # The records' scenes, so that `bench/check_paths.py OUT TASK --scenes-path OUT/scenes`
  # can re-check their paths (their fingerprint is the subset's, not the benchmark's).
  sub.save(pathlib.Path(args.out) / "scenes" / f"{args.task}.npz")
  # Random's pick is drawn per scene id: give it the benchmark's ids, not the subset's.
  real_select = bench.select_pairs

  def select(strategy, *a, scene_ids=None, **k):
    if scene_ids is not None:
      scene_ids = [ids[int(i)] for i in scene_ids]
    return real_select(strategy, *a, scene_ids=scene_ids, **k)

  try:
    with mock.patch.object(bench, "select_pairs", select):
      records = bench.run_task(args.task, strategies=strategies, num_scenes=len(ids),
                               time_limit=args.time_limit, out=args.out, checkpoint=args.checkpoint,
                               scenes=sub, lanes=args.lanes, max_iterations=args.max_iterations,
                               check=args.check, progress=not args.no_progress, plan_fn=plan_fn)
  except bench.BenchError as e:
    raise SystemExit(f"hard_queries: {e}") from e
  rows = []
  for s, rec in records.items():
    for k, q in sorted(rec["queries"].items(), key=lambda kv: int(kv[0])):
      rows.append(dict(scene=ids[int(k)], strategy=s, start_index=q["start_index"],
                       goal_index=q["goal_index"], status=q["status"], time_s=q["time_s"],
                       iterations=q["iterations"], check=(q.get("check") or {}).get("ok")))
  out = pathlib.Path(args.out)
  summary = dict(task=args.task, scene_ids=ids, lanes=args.lanes, time_limit=args.time_limit,
                 max_iterations=args.max_iterations, environment=bench.environment(),
                 scenes=full.fingerprint(), queries=rows)
  bench._write_json(out / "hard_queries.json", summary)  # pylint: disable=protected-access
  lines = [f"# `{args.task}`: {len(rows)} queries re-planned with {args.lanes} lanes, "
           f"{args.time_limit:g} s" + (f", {args.max_iterations:,} iterations per lane"
                                       if args.max_iterations else ""), "",
           "| scene | strategy | pair (start, goal) | status | time (s) | iterations (all lanes) | MuJoCo-C check |",
           "|---|---|---|---|---|---|---|"]
  for r in rows:
    t = "-" if r["time_s"] is None or not np.isfinite(r["time_s"]) else f"{r['time_s']:.2f}"
    chk = {True: "pass", False: "FAIL", None: "-"}[r["check"]]
    lines.append(f"| {r['scene']} | {r['strategy']} | ({r['start_index']}, {r['goal_index']}) | "
                 f"{r['status']} | {t} | {r['iterations']:,} | {chk} |")
  text = "\n".join(lines) + "\n"
  bench.atomic_write(out / "hard_queries.md", lambda f: f.write(text))
  print(text)
  return summary


if __name__ == "__main__":
  sys.exit(main() and 0)
