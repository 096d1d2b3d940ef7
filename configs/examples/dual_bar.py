"""dual_bar: a held object of your own, end to end (an example of `jaxconn.tasks.HeldObject`).

The paper's two Pandas (the `dual_fixed` layout: bases 0.6 m apart on a 1 m base box, the two
tables) carry a 0.5 m bar kept level, grasped from above 0.4 m apart: each hand's tool z
points down and its tool x along the bar's x (across the bar), the reference (left) arm at
the bar's +y end. The closed chain (6 equations) and the level constraint (the bar's z axis
along world +z, 2 equations) leave a 6-dimensional manifold of n = 14 joints. The bar is a
capsule with a box plate and a sphere weight under it, all checked against the arms (not the
hands that hold it), the tables and the obstacles. Benchmark scenes use the dual_fixed
layout: the bar over the right or the left table, one box between the tables and one near
each of start and goal.

Importing this file registers the task; as a config it trains the task's model::

  python -m jaxconn.train --config configs/examples/dual_bar.py:quick --workdir runs/dual_bar_quick
  export JAXCONN_TASKS=configs/examples/dual_bar.py    # every other CLI finds the task so
  python -m jaxconn.scenes --task dual_bar --num 20 --out runs/dual_bar_quick/scenes
  python -m jaxconn.bench --task dual_bar --scenes 20 --time-limit 30 --batch-queries 1 \\
      --checkpoint runs/dual_bar_quick --scenes-path runs/dual_bar_quick/scenes --out runs/dual_bar_quick/bench
"""

import dataclasses

from jaxconn import config_utils, scenes, tasks

NAME = "dual_bar"
_DOWN = ((1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0))   # tool z down, tool x = bar x
BAR = tasks.HeldObject(
    "bar",
    grasps=(((0.0, 0.2, 0.0), _DOWN),      # left arm (reference), the bar's +y end
            ((0.0, -0.2, 0.0), _DOWN)),    # right arm
    geoms=(tasks.ObjectGeom("bar_rod", "capsule", (0.02,), fromto=(0.0, -0.25, 0.0, 0.0, 0.25, 0.0)),
           tasks.ObjectGeom("bar_plate", "box", (0.06, 0.08, 0.008), pos=(0.0, 0.0, 0.03)),
           tasks.ObjectGeom("bar_weight", "sphere", (0.04,), pos=(0.0, 0.0, -0.06))),
    up_axis=2)
TASK = dataclasses.replace(
    tasks.TASK_DEFS["dual_fixed"], name=NAME, obj=BAR,
    description="two Pandas carrying a level bar grasped from above (closed chain + bar z vertical)")
SCENES = scenes.SCENE_SPECS["dual_fixed"]
tasks.register_task(TASK, SCENES)


def get_config(arg=None):
  return config_utils.base_config(NAME, n=14, manifold_dim=6, feature_dim=64, arg=arg)

