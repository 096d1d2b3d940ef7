"""Tocabi humanoid upper body: fixed waist and two 8-DoF arms, built with `mujoco.MjSpec`.

Body positions, joint axes and ranges are those of the public Tocabi description (see
SPEC.md). The three waist joints are held at 0 for every task, so the waist is modelled as
a rigid offset and the configuration vector holds the 16 arm joints only. Body names keep
the public model's names (``Upperbody_Link``, ``L_Shoulder1_Link`` ... ``R_Wrist2_Link``).

Collision geometry is ours: one capsule per arm link from its joint to the next joint,
capsules for the hands, a box for the torso and pelvis and a sphere for the head.

Hand (tool) frames. Each ``*_Wrist2_Link`` carries a site ``L_tcp`` / ``R_tcp`` 0.08 m
down the palm (local -z). Its orientation is chosen so that the Panda tray grasp of SPEC.md
(reference TCP -> second TCP and TCP -> tray transforms) holds the tray level in front of
the chest with both hands in a natural forward pose; see `TCP_QUAT` for the numbers and
`tasks._tocabi_tcp_quats` for how they were derived.
"""

from __future__ import annotations

import mujoco

from jaxconn.robots.panda import COLLISION_GROUP, add_capsules

PELVIS_POS = (0.0, 0.0, 0.92)  # standing pelvis height (our choice; documented in README)
WAIST_OFFSET = (0.11, 0.0, 0.1979)
ARM_VELOCITY_LIMIT = 5.0

# (name, body position in parent, axis, range) for the left arm; the right arm mirrors it.
_LEFT = (
    ("Shoulder1", (0.023, 0.154, 0.2275), (0, 0, 1), (-2.09, 1.54)),
    ("Shoulder2", (0.0, 0.0341, 0.065), (0, 1, 0), (-3.14159, 3.14159)),
    ("Shoulder3", (0.0, 0.115, 0.0), (-1, 0, 0), (-1.9199, 1.9199)),
    ("Armlink", (0.0, 0.1281, 0.0), (0, 1, 0), (-3.14159, 3.14159)),
    ("Elbow", (0.0, 0.207, -0.0325), (1, 0, 0), (-3.14159, 2.8)),
    ("Forearm", (0.0, 0.1244, 0.0325), (0, 1, 0), (-3.14159, 3.14159)),
    ("Wrist1", (0.0, 0.1451, 0.0), (1, 0, 0), (-3.14159, 3.14159)),
    ("Wrist2", (0.0, 0.046, 0.0), (0, 1, 0), (-2.094, 2.094)),
)
_WRIST2_QUAT = {"L": (0.0, 0.0, -0.707107, 0.707107), "R": (0.0, 0.0, 0.707107, 0.707107)}
_RIGHT_RANGE = {"Shoulder1": (-1.54, 2.09), "Elbow": (-2.967, 3.14159)}
_RIGHT_NEG_AXIS = {"Shoulder2", "Armlink", "Forearm", "Wrist2"}
_RADIUS = {"Shoulder1": 0.06, "Shoulder2": 0.06, "Shoulder3": 0.055, "Armlink": 0.055,
           "Elbow": 0.05, "Forearm": 0.05, "Wrist1": 0.045}
TCP_POS = (0.0, 0.0, -0.08)
# wxyz orientation of the tcp sites in their Wrist2 frames. Derived numerically: the tool
# frames were placed at the world poses that hold a level tray (SPEC.md grasp) in front of the
# chest with the left tool at (0.35, 0.181, 1.12); both arms were solved for position only from
# 40 random seeds, and the posture `NOMINAL_Q` (collision-free, 1.6 cm clearance) whose tool
# frames gave the most collision-free projected samples fixed these quaternions.
TCP_QUAT = {"L": (-0.28005347, 0.11635706, 0.86104888, -0.40819838),
            "R": (0.09825025, -0.52496332, 0.84401541, 0.0489734)}
NOMINAL_Q = (0.1582, 2.1445, -1.0774, 0.4489, 1.5904, 1.8024, -0.3523, -0.9098,
             0.7889, -0.5073, -0.6633, -2.0193, -2.1642, -1.6239, -0.1004, -0.6290)


def arm_table(side: str):
  """The (name, pos, axis, range) table of one arm (`side` in {'L', 'R'})."""
  rows = []
  for name, pos, axis, rng in _LEFT:
    if side == "R":
      pos = (pos[0], -pos[1], pos[2])
      axis = tuple(-a for a in axis) if name in _RIGHT_NEG_AXIS else axis
      rng = _RIGHT_RANGE.get(name, rng)
    rows.append((name, pos, axis, rng))
  return rows


def add_tocabi(parent, tcp_quat=None):
  """Adds the Tocabi upper body under `parent`; returns per-arm joints / links / tcp names."""
  tcp_quat = tcp_quat or TCP_QUAT
  pelvis = parent.add_body(name="Pelvis_Link", pos=list(PELVIS_POS))
  pelvis.add_geom(name="pelvis_col", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.1, 0.16, 0.09],
                  pos=[0.0, 0, 0.0], group=COLLISION_GROUP, contype=0, conaffinity=0)
  upper = pelvis.add_body(name="Upperbody_Link", pos=list(WAIST_OFFSET))
  upper.add_geom(name="torso_col", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.11, 0.12, 0.17],
                 pos=[-0.02, 0, 0.12], group=COLLISION_GROUP, contype=0, conaffinity=0)
  upper.add_geom(name="head_col", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.11, 0, 0],
                 pos=[0.0, 0, 0.48], group=COLLISION_GROUP, contype=0, conaffinity=0)
  arms = {}
  for side in ("L", "R"):
    rows = arm_table(side)
    body, joints, links = upper, [], []
    for k, (name, pos, axis, rng) in enumerate(rows):
      kw = {"quat": list(_WRIST2_QUAT[side])} if name == "Wrist2" else {}
      body = body.add_body(name=f"{side}_{name}_Link", pos=list(pos), **kw)
      jname = f"{side}_{name}_Joint"
      body.add_joint(name=jname, type=mujoco.mjtJoint.mjJNT_HINGE, axis=list(axis), range=list(rng),
                     limited=mujoco.mjtLimited.mjLIMITED_TRUE)
      joints.append(jname)
      if name == "Wrist2":
        caps = (((0, 0, 0), (0, 0, -0.10), 0.045),)
      else:
        caps = (((0, 0, 0), rows[k + 1][1], _RADIUS[name]),)
      links.append((f"{side}_{name}_Link", add_capsules(body, "", f"{side}_{name}", caps)))
    body.add_site(name=f"{side}_tcp", pos=list(TCP_POS), quat=list(tcp_quat[side]), size=[0.01, 0, 0],
                  group=4, rgba=[1, 0, 0, 1])
    arms[side] = {"joints": joints, "links": links, "tcp": f"{side}_tcp", "hand": f"{side}_Wrist2_Link"}
  return {"arms": arms, "torso": [("Pelvis_Link", ["pelvis_col"]), ("Upperbody_Link", ["torso_col", "head_col"])]}
