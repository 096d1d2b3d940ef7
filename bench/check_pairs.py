"""Re-select a benchmark record's start/goal pairs and compare them with the record's.

    python bench/check_pairs.py DIR TASK [--planner cbirrt] [--strategy feature,joint,random]
                                [--checkpoint RUN] [--scenes-path FILE]

The records of ``python -m jaxconn.bench`` keep the pair each query planned, not the model
bundle that picked it (bundles are tens of MB and stay in ``runs/``). When a bundle is gone
and the model is rebuilt from its recorded command, this script tells whether the rebuilt
model is the one the record ran with, as far as the benchmark can see: it re-runs the
benchmark's own candidate filter and pair selection (``jaxconn.bench.prepare_queries``) for
every scene in the record and counts the scenes whose pair differs. Random and Joint-Space
need no model and must always match (a mismatch there means the scenes, the candidate filter
or the seed changed). Exit status 0 when every pair matches, 1 otherwise.
"""
from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile
from collections.abc import Sequence

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
  sys.path.insert(0, str(ROOT))
# pylint: disable=wrong-import-position
from jaxconn import bench  # noqa: E402


def check_pairs(folder, task_name: str, *, planner: str = "cbirrt",
                strategies: Sequence[str] = bench.STRATEGIES,
                checkpoint: str | None = None, scenes=None, log=print) -> dict[str, dict]:
  """-> {strategy: {"n": scenes compared, "same": n, "differ": {scene: (recorded, now)}}}
  for every strategy of ``strategies`` with a record under ``folder``."""
  from jaxconn import tasks
  from jaxconn.planning import tasks as ptasks
  folder = pathlib.Path(folder)
  try:
    recs = bench.read_task_records(folder, task_name, planner, strategies)
  except bench.BenchError as e:
    raise SystemExit(f"check_pairs: {e}") from e
  if "feature" in recs and checkpoint is None:
    checkpoint = recs["feature"].get("checkpoint")
    if not checkpoint:
      raise SystemExit("check_pairs: the feature record names no checkpoint; pass --checkpoint RUN")
  if "feature" in recs:
    bundle = bench.bundle_path(task_name, checkpoint)
    if not bundle.is_file():  # prepare_queries would train one: not what a check should do
      raise SystemExit(f"check_pairs: no model bundle at {bundle}; rebuild it with the command "
                       "the record's README gives, or pass --checkpoint RUN")
  task = tasks.get_task(task_name)
  if scenes is None:
    scenes = bench.load_scenes(task_name)
  seeds = {r["settings"]["seed"] for r in recs.values()}
  try:
    bench.require_scenes(recs, scenes)
  except bench.BenchError as e:
    raise SystemExit(f"check_pairs: {e}; nothing to compare") from e
  todo = [bench.Query(int(k), s) for s, r in recs.items() for k, e in r["queries"].items()
          if e.get("start_index") is not None and e.get("start_index", -1) >= 0]
  with tempfile.TemporaryDirectory() as tmp:
    for seed in seeds:  # one seed in practice: the benchmark's --seed
      part = [q for q in todo if recs[q.strategy]["settings"]["seed"] == seed]
      bench.prepare_queries(task, scenes, part, {}, pathlib.Path(tmp), ptasks.task_fns(task),
                            seed=seed, checkpoint=checkpoint or "", train_arg=None, log=log)
  result = {s: {"n": 0, "same": 0, "differ": {}} for s in recs}
  for q in todo:
    e = recs[q.strategy]["queries"][str(q.scene)]
    was, now = (e["start_index"], e["goal_index"]), (q.start_index, q.goal_index)
    r = result[q.strategy]
    r["n"] += 1
    if was == now:
      r["same"] += 1
    else:
      r["differ"][q.scene] = (was, now)
  return result


def main(argv: Sequence[str] | None = None) -> int:
  p = argparse.ArgumentParser(prog="python bench/check_pairs.py",
                              description=__doc__.split("\n\n")[0])
  bench.add_record_args(p, scenes_path=True)
  p.add_argument("--checkpoint", default=None,
                 help="the feature model (run dir or bundle); default: the record's")
  args = p.parse_args(argv)
  strategies = bench.record_strategies(p, args.strategy)
  scenes = bench.record_scenes(p, args.task, args.scenes_path)
  result = check_pairs(args.folder, args.task, planner=args.planner, strategies=strategies,
                       checkpoint=args.checkpoint, scenes=scenes)
  for s, r in result.items():
    line = f"{args.task} {args.planner} {s}: {r['same']}/{r['n']} scenes pick the recorded pair"
    if r["differ"]:
      line += "; differ: " + ", ".join(f"scene {k} {a} -> {b}" for k, (a, b) in
                                        sorted(r["differ"].items()))
    print(line)
  return 0 if all(not r["differ"] for r in result.values()) else 1


if __name__ == "__main__":
  sys.exit(main())
