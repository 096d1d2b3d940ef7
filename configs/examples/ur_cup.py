"""ur_cup: your own robot and task, end to end (an example of `jaxconn.tasks.register_task`).

A 6-DoF arm with the standard Denavit-Hartenberg parameters of a UR5e-class robot (d1 0.1625,
a2 -0.425, a3 -0.3922, d4 0.1333, d5 0.0997, d6 0.0996 m; alpha pi/2, 0, 0, pi/2, -pi/2, 0),
every joint limited to +-pi, capsules along the DH segments as collision geometry, a 0.10 m
gripper, standing on a 0.5 m pedestal between two tables, carries a cup upright (the
fixed-orientation constraint of the paper's single-Panda task: 2 equations, so n = 6 and the
manifold is 4-dimensional). A 6-DoF arm has at most 8 IK solutions per pose (shoulder, elbow,
wrist branches): the start / goal candidate sets are these branches, and which pair lies in one
connected component of the constraint manifold is the question the method answers.

Importing this file registers the task (`register_task` is idempotent, so importing it twice
is fine); as a config it trains the task's model::

  python -m jaxconn.train --config configs/examples/ur_cup.py:quick --workdir runs/ur_cup_quick
  export JAXCONN_TASKS=configs/examples/ur_cup.py     # every other CLI finds the task so
  python -m jaxconn.scenes --task ur_cup --num 20 --out runs/ur_cup_quick/scenes
  python -m jaxconn.bench --task ur_cup --scenes 20 --time-limit 20 \
      --checkpoint runs/ur_cup_quick --scenes-path runs/ur_cup_quick/scenes --out runs/ur_cup_quick/bench

Copy it to start your own: the robot builder (`add_arm`) is the part to replace; its contract
is `jaxconn.tasks.register_task`'s docstring.

Quick: 1-2 minutes on a 2-core CPU (data, labels and 40 epochs). Full: as the paper's configs
(50,000 samples, 5,000 epochs): meant for a GPU.
"""

import math

import mujoco
import numpy as np

from jaxconn import config_utils
from jaxconn import scenes
from jaxconn import tasks

NAME = "ur_cup"
# standard DH (a, d, alpha) of joints 1..6: T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
DH = ((0.0, 0.1625, math.pi / 2), (-0.425, 0.0, 0.0), (-0.3922, 0.0, 0.0),
      (0.0, 0.1333, math.pi / 2), (0.0, 0.0997, -math.pi / 2), (0.0, 0.0996, 0.0))
RADII = (0.06, 0.055, 0.045, 0.04, 0.04, 0.04)
GRIPPER = 0.10          # flange -> tool centre point along the flange z axis (m)
BASE = (0.0, 0.0, 0.5)  # on the pedestal


def _quat_x(a):
  return [math.cos(a / 2), math.sin(a / 2), 0.0, 0.0]


def _capsule(body, name, p0, p1, radius):
  body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=list(p0) + list(p1),
                size=[radius, 0, 0], rgba=[0.6, 0.7, 0.8, 1], group=3)
  return name


def add_arm(worldbody):
  """The robot builder: adds the arm under `worldbody`, returns its joints, links and tcp."""
  base = worldbody.add_body(name="base_link", pos=list(BASE))
  links = [("base_link", [_capsule(base, "base_col", (0, 0, 0.0), (0, 0, 0.04), 0.075)])]
  joints = []
  body, placement = base, ((0.0, 0.0, 0.0), [1.0, 0, 0, 0])
  for i, ((a, d, alpha), radius) in enumerate(zip(DH, RADII), start=1):
    body = body.add_body(name=f"link{i}", pos=list(placement[0]), quat=placement[1])
    joints.append(f"joint{i}")
    body.add_joint(name=f"joint{i}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1],
                   range=[-math.pi, math.pi])
    # the segment to the next joint, (0, 0, 0) -> (0, 0, d) -> (a, 0, d) in this body's frame
    start = (0.0, 0.0, 0.07 if i == 1 else 0.0)  # keeps link1 clear of the pedestal top
    geoms = [_capsule(body, f"link{i}_col0", start, (0.0, 0.0, max(d, 0.02)), radius)]
    if a:
      geoms.append(_capsule(body, f"link{i}_col1", (0.0, 0.0, d), (a, 0.0, d), radius))
    if i == 6:  # the gripper, up to the tool centre point
      geoms.append(_capsule(body, "gripper_col", (0.0, 0.0, d), (0.0, 0.0, d + GRIPPER - 0.03), 0.03))
      body.add_site(name="tcp", pos=[0.0, 0.0, d + GRIPPER], size=[0.01, 0, 0], group=4)
    links.append((f"link{i}", geoms))
    placement = ((a, 0.0, d), _quat_x(alpha))
  # base_link stands on the pedestal (link1's capsule starts clear of it); the gripper
  # (link6) holds the cup
  return {"arms": [{"joints": joints, "links": links, "tcp": "tcp", "static_links": (0,),
                    "object_links": (6,)}]}


# Cup upright (tool x = world z), approached along world +x at yaw 0.
_CUP = np.array([[0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]])
TASK = tasks.TaskDef(
    name=NAME, description="a 6-DoF arm (UR5e-class DH) carrying a cup upright between two tables",
    robot=add_arm, arms=(), obj="cup", fixed_orientation=True,
    mount=(tasks.Box("pedestal", (0.0, 0.0, 0.25), (0.12, 0.12, 0.25), "mount"),),
    scene=(tasks.Box("table_l", (0.55, 0.45, 0.425), (0.2, 0.25, 0.025), "scene"),
           tasks.Box("table_r", (0.55, -0.45, 0.425), (0.2, 0.25, 0.025), "scene")),
    region=tasks.PoseRegion((0.25, -0.65, 0.55), (0.75, 0.65, 1.1), base_mat=_CUP),
    feature_dim=32)
# Benchmark scenes: the cup on the left or the right table (its centre 0.56-0.68 m high, the
# table top at 0.45), one box between the tables and one near each of start and goal.
SCENES = scenes.SceneSpec(
    places=(scenes.PoseRange((0.45, 0.32, 0.56), (0.65, 0.55, 0.68), (0.2, 1.2)),
            scenes.PoseRange((0.45, -0.55, 0.56), (0.65, -0.32, 0.68), (-1.2, -0.2))),
    obstacles=(scenes.BoxRange("world", (0.35, -0.08, 0.50), (0.60, 0.08, 0.90), (0.03, 0.03, 0.05), (0.08, 0.06, 0.15)),
               scenes.BoxRange("start", (-0.15, -0.15, 0.15), (0.15, 0.15, 0.30), (0.03, 0.03, 0.02), (0.07, 0.07, 0.05)),
               scenes.BoxRange("goal", (-0.15, -0.15, 0.15), (0.15, 0.15, 0.30), (0.03, 0.03, 0.02), (0.07, 0.07, 0.05))),
    base_mat=tuple(map(tuple, _CUP)))
tasks.register_task(TASK, SCENES)


def get_config(arg=None):
  return config_utils.base_config(NAME, n=6, manifold_dim=4, feature_dim=32, arg=arg)
