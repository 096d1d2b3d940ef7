"""Success against the size of a scene's candidate sets (what a stricter scene rule would keep).

    python bench/candidate_counts.py RESULTS_DIR TASK [--strategies random,joint,feature]
        [--thresholds 2,4,6,8,10,12,15] [--scenes-path DIR]

For the benchmark records ``RESULTS_DIR/TASK/<planner>_<strategy>.json`` (``jaxconn.bench``),
takes each scene's smaller candidate set, min(|start candidates|, |goal candidates|), and for
every threshold K lists how many scenes have at least K candidates on both sides, each
strategy's success on those scenes and the scenes it failed there. It answers, without planning
anything, what a scene rule "at least K candidates per side" (`jaxconn.scenes.SceneSpec.
min_candidates`) would do to the rates, read off the scenes that already meet it; a regenerated
file draws new scenes in place of the others, so this is an estimate, not the new benchmark.
Writes ``RESULTS_DIR/TASK/candidate_counts.{json,md}`` (``--out``).
"""

from __future__ import annotations

import pathlib
import sys


ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "bench")]  # jaxconn from this checkout; bench/train.py

THRESHOLDS = (2, 4, 6, 8, 10, 12, 15)


def by_candidate_count(records: dict, scenes, thresholds=THRESHOLDS) -> dict:
  """{strategy: record} -> per threshold K: scenes with >= K candidates per side, solved, failed."""
  from _analysis import record_queries
  smaller = scenes.num_candidates().min(axis=1)  # (S,) the smaller of start and goal
  solved = {}
  for strategy, rec in records.items():
    solved[strategy] = {s: bool(q["success"]) for s, q in
                        record_queries("candidate_counts", strategy, rec, scenes)}
  common = sorted(set.intersection(*(set(r) for r in solved.values())))
  rows = []
  for k in thresholds:
    keep = [s for s in common if smaller[s] >= k]
    rows.append({"min_candidates": int(k), "scenes": len(keep),
                 "solved": {n: int(sum(r[s] for s in keep)) for n, r in solved.items()},
                 "failed": {n: [s for s in keep if not r[s]] for n, r in solved.items()}})
  return {"scenes": common, "smaller_side": [int(smaller[s]) for s in common], "thresholds": rows}


LIST_MAX = 16


def _scene_list(ids) -> str:
  if not ids:
    return "-"
  return ", ".join(map(str, ids)) if len(ids) <= LIST_MAX else f"{len(ids)} scenes"


def markdown(result: dict) -> str:
  names = list(result["strategies"])
  lines = [f"# Success against candidate-set size ({result['task']})", "",
           f"`{result['command']}`. Scenes whose smaller candidate set (start or goal) holds at "
           "least K candidates, and each strategy's solved / failed scenes among them.", "",
           "| K | scenes | " + " | ".join(f"{n} solved" for n in names) + " | "
           + " | ".join(f"{n} failed scenes" for n in names) + " |",
           "|---|---|" + "---|" * (2 * len(names))]
  for r in result["thresholds"]:
    pct = lambda n: f"{r['solved'][n]} ({100 * r['solved'][n] / max(r['scenes'], 1):.0f} %)"  # noqa: E731
    lines.append(f"| {r['min_candidates']} | {r['scenes']} | " + " | ".join(pct(n) for n in names) + " | "
                 + " | ".join(_scene_list(r["failed"][n]) for n in names) + " |")
  lines += ["", f"Longer lists than {LIST_MAX} scenes are in the JSON.", ""]
  return "\n".join(lines)


def main(argv=None) -> int:
  from _analysis import load_records, record_parser, write_analysis
  p = record_parser(__doc__, "random,joint,feature")
  p.add_argument("--thresholds", default=",".join(map(str, THRESHOLDS)))
  args = p.parse_args(argv)
  from jaxconn import bench
  folder, records = load_records(p, args, required=False)
  try:
    thresholds = tuple(int(x) for x in args.thresholds.split(","))
  except ValueError:
    p.error(f"--thresholds must be comma-separated integers, got {args.thresholds!r}")
  try:
    scenes = bench.load_scenes(args.task, args.scenes_path)
  except bench.BenchError as e:
    p.error(str(e))
  return write_analysis("candidate_counts", {"task": args.task, "strategies": list(records),
                                             **by_candidate_count(records, scenes, thresholds)},
                        markdown, args.out or folder, argv)


if __name__ == "__main__":
  sys.exit(main())
