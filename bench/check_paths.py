"""Re-check every solved path of a benchmark record with MuJoCo's C API alone.

    python bench/check_paths.py DIR TASK [--planner cbirrt] [--strategy feature,joint,random]
                                [--scenes N] [--scenes-path FILE]

``python -m jaxconn.bench`` re-checks a seeded sample of its solved paths while it runs (the
tables' "Check" column). This script checks all of them afterwards, from what a record keeps:
the exported scene MJCF of each query (``scene_xml``), the waypoint file (``waypoints``) and the
chosen start / goal indices into the packaged scenes. The checker is
``jaxconn.planning.check.PathChecker`` (``mj_kinematics`` residuals, joint limits from
``jnt_range``, ``mj_collision`` on every point of the straight segments at 0.01 rad, first and
last waypoint equal to the chosen start and goal); it shares no code with the planner. Exit
status 0 when every path passes, 1 when one fails (each failure is named with its problems).
"""
from __future__ import annotations

import argparse
import pathlib
import sys
from collections.abc import Sequence

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
  sys.path.insert(0, str(ROOT))
# pylint: disable=wrong-import-position
from jaxconn import bench  # noqa: E402


def check_paths(folder, task_name: str, *, planner: str = "cbirrt",
                strategies: Sequence[str] = bench.STRATEGIES, num_scenes: int | None = None,
                scenes=None) -> dict[str, dict]:
  """-> {strategy: {"checked": n, "passed": n, "failed": {scene: [problems]},
  "max_residual": float}} over the solved queries (scene < ``num_scenes`` if given)."""
  from jaxconn import tasks
  from jaxconn.planning import check as check_lib
  folder = pathlib.Path(folder)
  try:
    recs = bench.read_task_records(folder, task_name, planner, strategies)
  except bench.BenchError as e:
    raise SystemExit(f"check_paths: {e}") from e
  task = tasks.get_task(task_name)
  if scenes is None:
    scenes = bench.load_scenes(task_name)
  try:
    bench.require_scenes(recs, scenes)
  except bench.BenchError as e:
    raise SystemExit(f"check_paths: {e}") from e
  result = {}
  for s, rec in recs.items():
    tol = float(rec["settings"].get("tol", 1e-3))
    r = result[s] = {"checked": 0, "passed": 0, "failed": {}, "max_residual": 0.0}
    for key in sorted(rec["queries"], key=int):
      e = rec["queries"][key]
      i = int(key)
      if not e["success"] or (num_scenes is not None and i >= num_scenes):
        continue
      problems = []
      for name in ("scene_xml", "waypoints"):
        if not (folder / e[name]).is_file():
          problems.append(f"{name} file {folder / e[name]} is missing")
      if not problems:
        checker = check_lib.PathChecker(task, folder / e["scene_xml"], tol=tol)
        report = checker.check(bench.load_path(folder / e["waypoints"]),
                               scenes.start_q[i, e["start_index"]],
                               scenes.goal_q[i, e["goal_index"]])
        problems = report.problems
        r["max_residual"] = max(r["max_residual"], report.max_residual)
      r["checked"] += 1
      if problems:
        r["failed"][i] = problems
      else:
        r["passed"] += 1
  return result


def main(argv: Sequence[str] | None = None) -> int:
  p = argparse.ArgumentParser(prog="python bench/check_paths.py",
                              description=__doc__.split("\n\n")[0])
  bench.add_record_args(p, scenes_path=True)
  p.add_argument("--scenes", type=int, default=None, help="only scenes below this index")
  args = p.parse_args(argv)
  strategies = bench.record_strategies(p, args.strategy)
  scenes = bench.record_scenes(p, args.task, args.scenes_path)
  result = check_paths(args.folder, args.task, planner=args.planner, strategies=strategies,
                       num_scenes=args.scenes, scenes=scenes)
  for s, r in result.items():
    print(f"{args.task} {args.planner} {s}: {r['passed']}/{r['checked']} solved paths pass "
          f"the MuJoCo-C check (largest residual {r['max_residual']:.2e})")
    for scene, problems in sorted(r["failed"].items()):
      print(f"  scene {scene}: " + "; ".join(problems))
  return 0 if all(not r["failed"] for r in result.values()) else 1


if __name__ == "__main__":
  sys.exit(main())
