"""Shared ending of the bench/ scripts that analyse stored records (pick_confidence, candidate_counts)."""

from __future__ import annotations

import sys


def write_analysis(name: str, result: dict, markdown, out, argv=None) -> int:
  """Adds the environment and command line to `result`, writes ``<out>/<name>.{json,md}``
  (atomic, `bench/train.py`'s writer) with ``markdown(result)`` as the table, prints it; -> 0."""
  from jaxconn import bench
  from train import write_results
  result = {**result, "environment": bench.environment(),
            "command": f"python bench/{name}.py " + " ".join(sys.argv[1:] if argv is None else argv)}
  text = markdown(result)
  write_results(name, result, text, out=out)
  print(text)
  return 0


def record_parser(doc: str, strategies: str):
  """The arguments both scripts take: RESULTS_DIR TASK [--strategies] [--planner]
  [--scenes-path] [--out]; add the script's own, then `load_records`."""
  import argparse
  p = argparse.ArgumentParser(description=doc.split("\n\n")[0])
  p.add_argument("results", help="a jaxconn.bench --out folder")
  p.add_argument("task")
  p.add_argument("--strategies", default=strategies, help=f"comma list (default {strategies})")
  p.add_argument("--planner", default="cbirrt")
  p.add_argument("--scenes-path", default=None, help="the records' scenes (default: packaged)")
  p.add_argument("--out", default=None, help="default: RESULTS/TASK")
  return p


def load_records(p, args, required: bool) -> tuple:
  """-> (folder, {strategy: record}); a missing record is an error when `required`, else
  skipped (and none at all is an error)."""
  import json
  import pathlib
  folder = pathlib.Path(args.results) / args.task
  records = {}
  for s in args.strategies.split(","):
    path = folder / f"{args.planner}_{s}.json"
    if path.is_file():
      records[s] = json.loads(path.read_text())
    elif required:
      p.error(f"no record {path}: run jaxconn.bench --task {args.task} --strategy {s} first")
  if not records:
    p.error(f"no {args.planner} record of {args.strategies} in {folder}: run jaxconn.bench first")
  return folder, records


def record_queries(name: str, strategy: str, rec: dict, scenes) -> list:
  """-> [(scene index, query)] of a benchmark record in scene order, checked against the
  loaded scenes: by the scene-set fingerprint where the record has one (with
  `jaxconn.bench.require_scenes`), and for every record by scene: the scene exists and
  its candidate-set sizes are the record's (all a record made before the fingerprints
  allows); `name` prefixes the errors (SystemExit naming the fix)."""
  from jaxconn import bench
  ids = sorted(rec["queries"], key=int)
  if not ids:
    raise SystemExit(f"{name}: the {strategy} record has no queries")
  if rec.get("settings", {}).get("scenes") is not None and bench.scenes_id(scenes) is not None:
    try:
      bench.require_scenes({strategy: rec}, scenes)
    except bench.BenchError as e:
      raise SystemExit(f"{name}: the {strategy} record: {e}") from e
  out = []
  for k in ids:
    q, s = rec["queries"][k], int(k)
    if s >= len(scenes.obstacles):
      raise SystemExit(f"{name}: the {strategy} record's scene {s} is not among the "
                       f"{len(scenes.obstacles)} scenes loaded: pass its --scenes-path")
    if (int(scenes.start_mask[s].sum()), int(scenes.goal_mask[s].sum())) != (
        q["num_start_candidates"], q["num_goal_candidates"]):
      raise SystemExit(f"{name}: scene {s}'s candidate sets differ from the {strategy} "
                       "record's: it was made with other scenes (--scenes-path)")
    out.append((s, q))
  return out
