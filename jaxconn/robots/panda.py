"""Franka Panda arm (7 DoF) + Franka hand, built with `mujoco.MjSpec`.

Kinematics follow the Craig (modified) DH table of Franka's documentation: link frame i is
``Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i) Rz(q_i)`` of frame i-1, so every body ``link1..link7``
is a hinge about its local z axis. These frames coincide with MuJoCo Menagerie's
``panda_nohand.xml`` (checked in ``tests/test_robots.py`` against the numbers of that file).

The hand sits on the DH flange (d = 0.107 m) rotated -pi/4 about z; its tool centre point
(site ``tcp``) is 0.1034 m further along z. Collision geometry is our own set of capsules and
spheres per link, sized from public sphere approximations of the Panda meshes and inflated by
about 3 mm; it is intentionally conservative (it may report contact a few mm early).
"""

from __future__ import annotations

import math
from typing import Sequence

import mujoco
import numpy as np

# Craig DH: (a_{i-1}, d_i, alpha_{i-1}, q_min, q_max) for joints 1..7.
DH = (
    (0.0, 0.333, 0.0, -2.8973, 2.8973),
    (0.0, 0.0, -math.pi / 2, -1.7628, 1.7628),
    (0.0, 0.316, math.pi / 2, -2.8973, 2.8973),
    (0.0825, 0.0, math.pi / 2, -3.0718, -0.0698),
    (-0.0825, 0.384, -math.pi / 2, -2.8973, 2.8973),
    (0.0, 0.0, math.pi / 2, -0.0175, 3.7525),
    (0.088, 0.0, math.pi / 2, -2.8973, 2.8973),
)
FLANGE_D = 0.107
HAND_YAW = -math.pi / 4
TCP_OFFSET = 0.1034
VELOCITY_LIMITS = (2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61)
HOME = (0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398)

# Collision primitives per body, in that body's frame: (kind, from, to, radius); a sphere
# has from == to. Link frames are the DH frames above.
_CAPS = {
    "link0": (((0, 0, 0.05), (0, 0, 0.11), 0.088), ((-0.08, 0, 0.06), (-0.08, 0, 0.06), 0.07)),
    "link1": (((0, 0, -0.20), (0, 0, -0.05), 0.066), ((0, -0.085, 0), (0, -0.015, 0), 0.062)),
    "link2": (((0, 0, 0.0), (0, 0, 0.08), 0.058), ((0, -0.20, 0), (0, -0.03, 0), 0.058)),
    "link3": (((0, 0, -0.14), (0, 0, -0.03), 0.063), ((0.08, 0.0, 0), (0.08, 0.07, 0), 0.055)),
    "link4": (((0, 0, 0.0), (0, 0, 0.07), 0.055), ((-0.08, 0.05, 0), (-0.08, 0.11, 0), 0.055)),
    "link5": (((0, 0, -0.26), (0, 0, -0.14), 0.065), ((0, 0.075, -0.16), (0, 0.075, -0.03), 0.04),
              ((0, 0, -0.06), (0, 0, 0.0), 0.055)),
    "link6": (((0, 0, -0.03), (0, 0, 0.01), 0.055), ((0.088, -0.02, 0), (0.088, 0.04, 0), 0.055)),
    "link7": (((0, 0, 0.03), (0, 0, 0.09), 0.05), ((0.042, 0.042, 0.085), (0.042, 0.042, 0.085), 0.03)),
    "hand": (((0, -0.08, 0.03), (0, 0.08, 0.03), 0.035), ((0, -0.015, 0.065), (0, -0.015, 0.105), 0.012),
             ((0, 0.015, 0.065), (0, 0.015, 0.105), 0.012)),
}

COLLISION_GROUP = 3  # MuJoCo geom group of collision primitives (hidden by default in viewer)


def quat_axis_angle(axis: Sequence[float], angle: float) -> np.ndarray:
  """wxyz quaternion of a rotation by `angle` about unit `axis`."""
  axis = np.asarray(axis, float)
  axis = axis / np.linalg.norm(axis)
  return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])


def add_capsules(body, prefix: str, link: str, caps, rgba=(0.9, 0.9, 0.9, 1.0)) -> list[str]:
  """Adds capsule/sphere collision geoms `caps` to `body`; returns their names."""
  names = []
  for k, (p0, p1, r) in enumerate(caps):
    name = f"{prefix}{link}_col{k}"
    if np.allclose(p0, p1):
      body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[r, 0, 0], pos=p0,
                    group=COLLISION_GROUP, rgba=rgba, contype=0, conaffinity=0)
    else:
      body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[r, 0, 0],
                    fromto=list(p0) + list(p1), group=COLLISION_GROUP, rgba=rgba,
                    contype=0, conaffinity=0)
    names.append(name)
  return names


def add_panda(parent, prefix: str, pos=(0.0, 0.0, 0.0), yaw: float = 0.0, with_hand: bool = True):
  """Adds one Panda (bodies `{prefix}link0..link7`, `{prefix}hand`) under `parent`.

  Returns a dict with the joint names (7), the tcp site name, the hand body name and
  ``links``: list of (body name, [collision geom names]) from link0 to the hand.
  """
  base = parent.add_body(name=f"{prefix}link0", pos=list(pos), quat=list(quat_axis_angle((0, 0, 1), yaw)))
  links = [(f"{prefix}link0", add_capsules(base, prefix, "link0", _CAPS["link0"]))]
  body = base
  joints = []
  for i, (a, d, alpha, lo, hi) in enumerate(DH, start=1):
    pos_i = (a, -d * math.sin(alpha), d * math.cos(alpha))
    body = body.add_body(name=f"{prefix}link{i}", pos=pos_i, quat=list(quat_axis_angle((1, 0, 0), alpha)))
    jname = f"{prefix}joint{i}"
    body.add_joint(name=jname, type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1], range=[lo, hi],
                   limited=mujoco.mjtLimited.mjLIMITED_TRUE)
    joints.append(jname)
    links.append((f"{prefix}link{i}", add_capsules(body, prefix, f"link{i}", _CAPS[f"link{i}"])))
  body.add_site(name=f"{prefix}flange", pos=[0, 0, FLANGE_D], size=[0.005, 0, 0], group=4)
  out = {"joints": joints, "links": links, "flange": f"{prefix}flange"}
  if with_hand:
    hand = body.add_body(name=f"{prefix}hand", pos=[0, 0, FLANGE_D], quat=list(quat_axis_angle((0, 0, 1), HAND_YAW)))
    links.append((f"{prefix}hand", add_capsules(hand, prefix, "hand", _CAPS["hand"], rgba=(0.3, 0.3, 0.3, 1))))
    hand.add_site(name=f"{prefix}tcp", pos=[0, 0, TCP_OFFSET], size=[0.01, 0, 0], group=4, rgba=[1, 0, 0, 1])
    out.update(tcp=f"{prefix}tcp", hand=f"{prefix}hand")
  return out
