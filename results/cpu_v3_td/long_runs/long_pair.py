"""Plan one packaged scene's query of one strategy alone with a long limit (investigation).

    python long_pair.py TASK STRATEGY SCENE[,SCENE ...] LIMIT_S [--max-capacity N] [--no-obstacles]
        [--no-collision] [--checkpoint RUN] [--scenes-path P] [--pairs I,J [I,J ...]]

Runs ``jaxconn.bench.run_task`` up to SCENE, one query per plan call, every earlier scene's
query with no iterations (so the scenes, pairs and keys are the benchmark's), and plans SCENE's
query for LIMIT_S seconds; ``--no-obstacles`` switches the scene's random boxes off (the task's
fixed boxes, e.g. tables, stay); ``--drop K ...`` switches off only those
random boxes (0: between the places, 1: near the start, 2: near the goal); ``--no-collision`` switches every collision check off (self,
fixed scene and boxes: only the joint limits, the side check and the constraint are left, so a
TIMEOUT then points at the manifold's own topology under the limits); ``--pairs`` plans those (start, goal) candidate indices of the
scene instead of the strategy's pick, one after the other, each alone. Prints a JSON line per
planned pair: status, iterations, steps, tree sizes.
"""
import argparse
import json
import math
import pathlib
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3]))  # the checkout
from jaxconn import bench, tasks  # noqa: E402
from jaxconn.planning import cbirrt  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("task")
p.add_argument("strategy")
p.add_argument("scene", type=lambda x: [int(v) for v in x.split(",")], help="a scene index or a comma list (each planned in turn, one compilation)")
p.add_argument("limit", type=float)
p.add_argument("--max-capacity", type=int, default=1 << 21)
p.add_argument("--no-obstacles", action="store_true")
p.add_argument("--drop", type=int, nargs="+", default=None,
               help="switch off only these random boxes (0 = the box between the places, 1 = the start's, 2 = the goal's)")
p.add_argument("--no-collision", action="store_true")
p.add_argument("--checkpoint", default="runs/{task}")
p.add_argument("--scenes-path", default=None, help="a scene file or folder other than the packaged one")
p.add_argument("--pairs", nargs="+", default=None, help="candidate index pairs I,J")
args = p.parse_args()
if args.no_collision:  # before anything is traced: every distance reads as 1 m
  import jax.numpy as jnp
  tasks.Task.min_distance = lambda self, q, boxes=None, active=None: jnp.ones((), jnp.float32)
calls = []
scenes = bench.load_scenes(args.task, args.scenes_path)


def probe(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
  calls.append(len(calls))
  if len(calls) - 1 not in args.scene:
    return cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys, max_iters=0,
                       time_limit=1.0)
  if args.no_obstacles:  # the last NUM_OBSTACLES boxes are the scene's random ones
    params = params.replace(active=params.active.at[:, -tasks.NUM_OBSTACLES:].set(False))
  for k in args.drop or ():
    params = params.replace(active=params.active.at[:, k - tasks.NUM_OBSTACLES].set(False))
  pairs = [None] if args.pairs is None else [tuple(map(int, x.split(","))) for x in args.pairs]
  for pair in pairs:
    if pair is not None:
      starts = scenes.start_q[len(calls) - 1][pair[0]][None]
      goals = scenes.goal_q[len(calls) - 1][pair[1]][None]
    t = time.time()
    res = cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys, time_limit=args.limit)
    time_s = float(res.time_s[0])
    print(json.dumps(dict(
        scene=len(calls) - 1, pair=pair, no_obstacles=args.no_obstacles, no_collision=args.no_collision, drop=args.drop,
        status=cbirrt.Status(int(res.status[0])).name,
        iterations=int(res.iterations[0]), steps=int(res.steps[0]),
        time_s=None if math.isnan(time_s) else time_s, elapsed_s=float(res.elapsed_s),
        tree_sizes=[int(x) for x in res.tree_sizes[0]], capacity=int(res.capacity),
        wall_s=time.time() - t)), flush=True)
  return res


with tempfile.TemporaryDirectory() as tmp:
  bench.run_task(args.task, strategies=(args.strategy,), num_scenes=max(args.scene) + 1,
                 time_limit=args.limit, out=tmp, batch_queries=1, plan_fn=probe, progress=False,
                 check=0, checkpoint=args.checkpoint, scenes_path=args.scenes_path, max_capacity=args.max_capacity,
                 log=lambda *a, **k: None)
