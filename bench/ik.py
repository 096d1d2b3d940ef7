"""IK on reachable poses for every task: the >= 99% target of issue 2, alone.

    python bench/ik.py [--tasks dual,triple] [--poses 100] [--restarts 64] [--iters 200]

For each task: draw uniform q, project them onto the constraint manifold and keep the valid
ones (limits, side check, collision-free) until ``--poses`` are found; take the held object's
pose of each as an IK target; solve all targets in one ``ik.solve_batch`` call from random
seeds. A pose is solved when at least one distinct valid solution comes back (limits, side
check, collision-free, pose error < 1e-4, constraint < 1e-4). The unsolved poses are listed
with their best pose error over the restarts. ``bench/kinematics.py`` runs the same check
beside its throughput figures; this script runs it alone, with more poses, in minutes.
Writes results/ik_<platform><tag>.json and .md atomically.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import time

import jax

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
# pylint: disable=g-import-not-at-top,wrong-import-position
from kinematics import _gpu_names, _versions, ik_markdown, ik_reachable, reachable_poses
from train import environment, load_note, write_results

from jaxconn import tasks as tasks_lib
# pylint: enable=g-import-not-at-top,wrong-import-position


def main(argv=None):
  parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
  parser.add_argument("--tasks", default=",".join(tasks_lib.list_tasks()),
                      help="comma-separated task names (default: all six)")
  parser.add_argument("--poses", type=int, default=100, help="reachable poses per task")
  parser.add_argument("--restarts", type=int, default=64, help="IK seeds per pose")
  parser.add_argument("--iters", type=int, default=200, help="LM iterations per seed")
  parser.add_argument("--repair-iters", default="0,40",
                      help="comma-separated ik.repair step counts, each run on the same poses and "
                           "seeds (0: no collision repair; default: without and with)")
  parser.add_argument("--seed", type=int, default=0)
  parser.add_argument("--tag", default="", help="suffix of the result files' names")
  parser.add_argument("--no-write", action="store_true")
  args = parser.parse_args(argv)
  names = [n for n in args.tasks.split(",") if n]
  for n in names:
    tasks_lib.get_task(n)  # unknown names fail before any work
  if args.poses < 1 or args.restarts < 1 or args.iters < 1:
    parser.error("--poses, --restarts and --iters must be positive")
  try:
    repairs = [int(x) for x in args.repair_iters.split(",") if x.strip()]
  except ValueError:
    parser.error(f"--repair-iters takes comma-separated integers, got {args.repair_iters!r}")
  if not repairs or min(repairs) < 0:
    parser.error("--repair-iters needs at least one count, each >= 0")

  platform = jax.devices()[0].platform
  platform = "gpu" if platform in ("gpu", "cuda", "rocm") else platform
  env = environment()
  env.update(platform=platform, versions=_versions(), gpus=_gpu_names())
  result = {"benchmark": "ik_reachable", "poses": args.poses, "restarts": args.restarts,
            "max_iters": args.iters, "repair_iters": repairs, "seed": args.seed, "tasks": {}}
  t_start = time.perf_counter()
  for name in names:
    task = tasks_lib.get_task(name)
    # the task's key as in earlier versions (one setting per task), so the poses are the same
    key = jax.random.fold_in(jax.random.PRNGKey(args.seed), tasks_lib.list_tasks().index(name))
    q_ref, drawn = reachable_poses(task, key, args.poses)
    rows = []
    for rep in repairs:
      r = ik_reachable(task, key, args.poses, restarts=args.restarts, max_iters=args.iters,
                       repair_iters=rep, q_ref=q_ref)
      r["uniform_q_drawn"] = drawn
      rows.append(r)
      solved = f"{r['success_fraction']:.1%} solved" if r["poses"] else "no valid q found"
      print(f"[ik] {name:18s} repair {rep:3d}: {r['poses']} poses ({drawn:,} uniform q drawn), "
            f"{solved}, {r['seconds_incl_compile']:.1f} s", flush=True)
    result["tasks"][name] = rows
  result["total_s"] = time.perf_counter() - t_start
  result["environment"] = env
  cmd = " ".join(["python", "bench/ik.py", *(sys.argv[1:] if argv is None else argv)])
  md = "\n".join([
      f"# IK on reachable poses ({platform})", "",
      f"Command: `{cmd}`, {env.get('date', '')}.",
      f"Device: {env.get('device', platform)}; GPU: {', '.join(env['gpus']) or 'none'}; "
      f"host CPU {env.get('cpu', '?')} x {env.get('cpu_count', '?')}, load average "
      f"{env['load_avg_1m']:.1f} at the start ({load_note(env)}).",
      "Versions: " + ", ".join(f"{k} {v}" for k, v in env["versions"].items()) + ".", "",
      *ik_markdown(result["tasks"]), "",
      f"Total {result['total_s']:.0f} s.", ""])
  print(md)
  if not args.no_write:
    for path in write_results(f"ik_{platform}{args.tag}", result, md):
      print("wrote", path)
  return result


if __name__ == "__main__":
  main()
