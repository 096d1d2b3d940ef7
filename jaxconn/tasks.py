"""The six constrained tasks of the paper, and your own, as MuJoCo scenes + constraint + held object.

`register_task` adds a task (a Panda layout, Tocabi, or a robot of your own built by a
callable; configs/examples/ur_cup.py is a worked example); task plugins ($JAXCONN_TASKS, the
``jaxconn.tasks`` entry points) register theirs in every process that looks a task up.

A `Task` is built once per name (`get_task`, cached) from an `mujoco.MjSpec` composed in
code: the arms (reference arm first, joints prefixed per arm), the held object rigidly
attached to the reference hand, the mount boxes (always present), the fixed scene geometry
(shelf / tables / low boxes; a switchable layer, off while generating datasets) and
`NUM_OBSTACLES` obstacle boxes whose poses are per-scene *data* (parked out of the way in
the compiled model). The compiled model's ``qpos`` is exactly the task's configuration q.

All methods on `Task` take ONE configuration and are pure JAX (jit / vmap at the caller).
Tool frames (``tools``) are the arms' ``*tcp`` sites, reference first; the object frame is
the site ``object``.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import os
import re
import sys
from typing import Any, Sequence

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

from jaxconn._io import atomic_write
from jaxconn import collision as col
from jaxconn import constraints as cons
from jaxconn import kinematics as kin
from jaxconn.robots import panda, tocabi

NUM_OBSTACLES = 3
PARKED = np.array([[0.0, 0.0, -50.0], [0.01, 0.01, 0.01]])  # centre, half size of a hidden box


def rot_x(a: float) -> np.ndarray:
  c, s = math.cos(a), math.sin(a)
  return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(a: float) -> np.ndarray:
  c, s = math.cos(a), math.sin(a)
  return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def mat_to_quat(r: np.ndarray) -> np.ndarray:
  q = np.zeros(4)
  mujoco.mju_mat2Quat(q, np.asarray(r, np.float64).reshape(-1))
  return q


# ---------------------------------------------------------------------------------------
# Held objects (poses relative to the reference tool frame and the other grasps).
TRAY_D1, TRAY_D2, TRAY_THETA = 0.30, 0.05, 0.90
TRAY_HALF = (0.1125, 0.15, 0.005)


def tray_geometry():
  """Tray grasp of SPEC.md -> (X_pos, X_mat) tray in ref tool, (C_pos, C_mat) second tool in ref."""
  d1, d2, th = TRAY_D1, TRAY_D2, TRAY_THETA
  x_pos = np.array([0.0, d1 / 2 * math.sin(th), d2 + d1 / 2 * math.cos(th)])
  x_mat = rot_x(-(math.pi / 2 + th))
  ell = d1 + 2 * d2 * math.cos(th)
  c_pos = np.array([0.0, ell * math.sin(th), ell * math.cos(th)])
  c_mat = rot_x(math.pi - 2 * th)
  return (x_pos, x_mat), (c_pos, c_mat)


# Chair: a 0.45 x 0.45 x 0.5 m rigid frame (seat plate, a 0.24 x 0.25 m back plate between the
# left and right arms' forearms, four 0.25 m legs).
# Chair frame at the seat centre, z up, the back towards -x (towards the left / right arms).
# Three top-down grasps on the seat's edges: left and right (left = reference arm) and front
# (+x, the third arm facing them). Tool z points down. Legs and back are shorter than a
# full-size chair (0.8 m) and no grasp is on the back's top so that the chair clears the 1.0 m
# base box while every arm reaches its grasp: with 0.4 m legs and a grasp on top of a 0.4 m
# back no pose was both collision-free and reachable by all three arms.
CHAIR_NOMINAL = (np.array([0.65, 0.0, 1.35]), np.eye(3))
_DOWN_X = np.diag([1.0, -1.0, -1.0])                       # tool x = +x, z = -z
_DOWN_Y = np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, -1]])    # tool x = +y, z = -z
CHAIR_GRASPS = ((np.array([0.0, 0.225, 0.0]), _DOWN_X), (np.array([0.0, -0.225, 0.0]), _DOWN_X),
                (np.array([0.225, 0.0, 0.0]), _DOWN_Y))


def _inv(p, r):
  return -r.T @ p, r.T


def _compose(a, b):
  return a[0] + a[1] @ b[0], a[1] @ b[1]


@dataclasses.dataclass(frozen=True)
class ObjectGeom:
  """A collision primitive of a `HeldObject`, in the object's frame.

  ``type``: ``'box'`` (``size`` = its 3 half sizes, centred at ``pos`` and turned by the unit
  quaternion ``quat``, w first), ``'capsule'`` (``size`` = (radius,), its axis from
  ``fromto[:3]`` to ``fromto[3:]``) or ``'sphere'`` (``size`` = (radius,), centred at ``pos``):
  the primitives `jaxconn.collision` computes.
  """
  name: str
  type: str
  size: tuple
  pos: tuple = (0.0, 0.0, 0.0)
  quat: tuple = (1.0, 0.0, 0.0, 0.0)
  fromto: tuple | None = None


@dataclasses.dataclass(frozen=True)
class HeldObject:
  """A held object of your own, for ``TaskDef.obj`` (the paper's are ``'cup'``, ``'tray'`` and
  ``'chair'``).

  ``grasps``: one ``(position (3,), rotation (3 x 3))`` per arm, reference arm first: the arm's
  tool frame (its ``tcp`` site) in the object frame. The object hangs from the reference hand
  at the inverse of the first grasp; with two or more grasps the others make the closed chain
  (tool i relative to the reference tool is ``inv(grasps[0]) o grasps[i]``). ``geoms``: its
  collision primitives (`ObjectGeom`, names unlike the robot's and the boxes'). ``up_axis``:
  the object-frame axis (0 = x, 1 = y, 2 = z) that ``fixed_orientation=True`` keeps along
  world +z. One grasp needs ``fixed_orientation=True`` (otherwise nothing is constrained).
  """
  name: str
  grasps: tuple
  geoms: tuple = ()
  up_axis: int = 2


# The paper's objects as (object in the reference tool frame, tool i in the reference tool
# frame, up axis, collision geoms, colour).
def _builtin_object(obj: str):
  if obj == "tray":
    (xp, xm), (cp, cm) = tray_geometry()
    return (xp, xm), [(cp, cm)], 2, [ObjectGeom("tray", "box", TRAY_HALF)], [0.6, 0.4, 0.2, 1]
  if obj == "cup":
    return ((np.zeros(3), np.eye(3)), [], 0,
            [ObjectGeom("cup", "capsule", (0.03,), fromto=(-0.05, 0, 0, 0.05, 0, 0))], [0.2, 0.5, 0.9, 1])
  g_ref = CHAIR_GRASPS[0]
  legs = [ObjectGeom(f"chair_leg{k}", "capsule", (0.015,),
                     fromto=(0.2 * sx, 0.2 * sy, -0.015, 0.2 * sx, 0.2 * sy, -0.25))
          for k, (sx, sy) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1)))]
  return (_inv(*g_ref), [_compose(_inv(*g_ref), g) for g in CHAIR_GRASPS[1:]], 2,
          [ObjectGeom("chair_seat", "box", (0.225, 0.225, 0.015)),
           ObjectGeom("chair_back", "box", (0.015, 0.12, 0.125), pos=(-0.21, 0, 0.14))] + legs,
          [0.5, 0.3, 0.1, 1])


def _object_parts(obj):
  """A definition's ``obj`` -> (object in the reference tool frame (pos, mat), [tool i in the
  reference tool frame (pos, mat)], up axis, [ObjectGeom], rgba)."""
  if isinstance(obj, str):
    return _builtin_object(obj)
  grasps = [(np.asarray(p, float), np.asarray(r, float)) for p, r in obj.grasps]
  ref_inv = _inv(*grasps[0])
  return ref_inv, [_compose(ref_inv, g) for g in grasps[1:]], obj.up_axis, list(obj.geoms), [0.55, 0.45, 0.7, 1]


def _object_name(obj) -> str:
  return obj if isinstance(obj, str) else obj.name


def _num_holding_arms(obj) -> int:
  return OBJECTS[obj] if isinstance(obj, str) else len(obj.grasps)


# ---------------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Box:
  name: str
  center: tuple
  half: tuple
  layer: str  # 'mount' (always present) or 'scene' (benchmarks only)


@dataclasses.dataclass(frozen=True)
class PoseRegion:
  """Object pose sampling region: uniform position box, yaw range, roll/pitch range."""
  lo: tuple
  hi: tuple
  yaw: tuple = (-math.pi, math.pi)
  tilt: float = 0.0   # max |roll|, |pitch| (rad) around the nominal orientation
  base_mat: np.ndarray = dataclasses.field(default_factory=lambda: np.eye(3))


@dataclasses.dataclass(frozen=True)
class TaskDef:
  """What a task is made of (the six paper tasks are `TASK_DEFS`; `register_task` adds more).

  ``robot``: ``'panda'`` (one Panda per entry of ``arms``: ``(name prefix, base position,
  base yaw)``, reference arm first), ``'tocabi'`` (Tocabi's upper body; ``arms`` empty) or a
  callable ``robot(worldbody) -> {"arms": [...], "torso": [...]}`` that adds your own robot to
  the `mujoco.MjSpec`'s world body (``arms`` empty; see `register_task` for the contract).
  ``obj``: the held object, ``'cup'`` (one arm), ``'tray'`` (two arms, closed chain),
  ``'chair'`` (three arms) or a `HeldObject` of your own (its grasps, geoms and up axis).
  ``fixed_orientation``: add the level-object constraint (cup upright / tray level / the
  object's ``up_axis`` along world +z). ``mount``: boxes that are always present (layer ``'mount'``);
  ``scene``: the benchmark's fixed geometry (layer ``'scene'``, off while generating
  datasets). ``region``: where the dataset's object poses are sampled. ``feature_dim``: the
  encoder's output size.
  """
  name: str
  description: str
  robot: Any                     # 'panda', 'tocabi' or a robot builder (callable)
  arms: tuple                    # panda: ((prefix, pos, yaw), ...) reference first
  obj: Any                       # 'cup', 'tray', 'chair' or a HeldObject
  fixed_orientation: bool
  mount: tuple                   # Box(layer='mount')
  scene: tuple                   # Box(layer='scene')
  region: PoseRegion
  feature_dim: int


def _shelf() -> tuple:
  cx, cy, w, dep, h, t = 0.8, 0.0, 0.7, 0.5, 1.5, 0.02
  boxes = [Box(f"shelf_board{k}", (cx, cy, z), (dep / 2, w / 2, t / 2), "scene")
           for k, z in enumerate((0.01, 0.38, 0.75, 1.12, 1.49))]
  boxes += [Box("shelf_side_l", (cx, cy + w / 2, h / 2), (dep / 2, t / 2, h / 2), "scene"),
            Box("shelf_side_r", (cx, cy - w / 2, h / 2), (dep / 2, t / 2, h / 2), "scene"),
            Box("shelf_back", (1.04, cy, h / 2), (t / 2, w / 2, h / 2), "scene")]
  return tuple(boxes)


_PANDA_TABLES = (Box("table_r", (0.5, -0.6, 0.575), (0.25, 0.45, 0.025), "scene"),
                 Box("table_l", (0.5, 0.6, 0.575), (0.25, 0.45, 0.025), "scene"))
_TOCABI_TABLES = (Box("table_r", (0.6, -0.6, 0.80), (0.25, 0.45, 0.025), "scene"),
                  Box("table_l", (0.6, 0.6, 0.80), (0.25, 0.45, 0.025), "scene"))
_TRIPLE_LOW = (Box("low_box0", (0.45, -0.45, 1.0825), (0.10, 0.12, 0.0825), "scene"),
               Box("low_box1", (0.70, -0.40, 1.0825), (0.12, 0.10, 0.0825), "scene"),
               Box("low_box2", (0.45, 0.36, 1.0825), (0.15, 0.10, 0.0825), "scene"),
               Box("low_box3", (0.72, 0.30, 1.0825), (0.10, 0.185, 0.0825), "scene"))
_DUAL_ARMS = (("left_", (0.0, 0.3, 0.5), 0.0), ("right_", (0.0, -0.3, 0.5), 0.0))
_DUAL_MOUNT = (Box("base", (0.0, 0.0, 0.0), (0.15, 0.45, 0.5), "mount"),)

TASK_DEFS = {
    "fixed_orientation": TaskDef(
        "fixed_orientation", "single Panda carrying a cup upright (tool x-axis along world +z)",
        "panda", (("", (0.0, 0.0, 0.0), 0.0),), "cup", True, (), _shelf(),
        PoseRegion((0.25, -0.55, 0.15), (0.75, 0.55, 1.0), tilt=0.0,
                   base_mat=np.array([[0.0, 0, -1], [0, 1, 0], [1, 0, 0]])), 32),
    "dual": TaskDef(
        "dual", "two Pandas carrying a tray (closed chain)", "panda", _DUAL_ARMS, "tray", False,
        _DUAL_MOUNT, _PANDA_TABLES, PoseRegion((0.35, -0.35, 0.75), (0.8, 0.35, 1.3), (-1.0, 1.0), 0.5), 64),
    "dual_fixed": TaskDef(
        "dual_fixed", "two Pandas carrying a level tray (closed chain + tray z vertical)", "panda",
        _DUAL_ARMS, "tray", True, _DUAL_MOUNT, _PANDA_TABLES,
        PoseRegion((0.35, -0.35, 0.75), (0.8, 0.35, 1.3), (-1.0, 1.0), 0.0), 64),
    "triple": TaskDef(
        "triple", "three Pandas rotating a chair (closed chain)", "panda",
        (("left_", (0.0, 0.3, 1.006), 0.0), ("right_", (0.0, -0.3, 1.006), 0.0),
         ("top_", (1.35, 0.3, 1.006), math.pi)), "chair", False,
        (Box("base", (0.4, 0.0, 0.5), (1.35, 0.6, 0.5), "mount"),), _TRIPLE_LOW,
        PoseRegion((0.45, -0.1, 1.28), (0.65, 0.1, 1.42), (-0.4, 0.4), 0.2), 128),
    "tocabi_dual": TaskDef(
        "tocabi_dual", "Tocabi's two arms carrying a tray (closed chain)", "tocabi", (), "tray", False,
        (), _TOCABI_TABLES, PoseRegion((0.2, -0.25, 0.95), (0.55, 0.25, 1.4), (-0.8, 0.8), 0.4), 64),
    "tocabi_dual_fixed": TaskDef(
        "tocabi_dual_fixed", "Tocabi's two arms carrying a level tray", "tocabi", (), "tray", True,
        (), _TOCABI_TABLES, PoseRegion((0.2, -0.25, 0.95), (0.55, 0.25, 1.4), (-0.8, 0.8), 0.0), 64),
}


BUILTIN_TASKS = tuple(TASK_DEFS)   # the paper's six; they cannot be replaced
TASKS_ENV = "JAXCONN_TASKS"        # task plugins to import: module names or .py files
ENTRY_POINT_GROUP = "jaxconn.tasks"
OBJECTS = {"cup": 1, "tray": 2, "chair": 3}   # held object -> number of arms holding it
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_plugins_loaded = False


def list_tasks() -> list[str]:
  """Names of the registered tasks (the paper's six, then any `register_task` added, task
  plugins included)."""
  _load_plugins()
  return sorted(TASK_DEFS)


def register_task(definition: TaskDef, scene_spec=None, *, replace: bool = False) -> TaskDef:
  """Adds your own task, so that `get_task` and the dataset, label, training, scene, latent,
  benchmark and all-pairs stages know it by ``definition.name``.

  ``definition`` is a `TaskDef` (see its docstring); with ``robot='panda'`` only ``arms`` (the
  base of each Panda), the object, the boxes and the pose region are yours. A robot of your
  own is a callable ``robot(worldbody)`` that adds it under ``worldbody`` (a `mujoco.MjsBody`)
  and returns ``{"arms": [arm, ...], "torso": [(body name, [geom names]), ...]}`` (torso
  optional: fixed bodies checked against the arms and the object), reference arm first; each
  ``arm`` a dict with
    - ``joints``: its hinge joint names (every joint of the model belongs to one arm, and the
      arms list them in the model's order: that order is the task's q),
    - ``links``: ``[(body name, [collision geom names]), ...]`` from the base to the hand;
      collision geoms are spheres, capsules or boxes (what `jaxconn.collision` computes),
    - ``tcp``: the tool site, whose frame follows the Panda's ``tcp`` convention (z out of the
      hand: the object grasps of `tray_geometry` / `CHAIR_GRASPS` / a `HeldObject` and the
      cup's upright axis, tool x, are written in it),
  and optionally the collision rules, by link index: ``object_links`` (not checked against
  the held object; default the last link), ``static_links`` (not checked against the mount,
  scene and obstacle boxes; default none), ``torso_links`` (not checked against the torso;
  default the first), ``self_gap`` (links of one arm are checked when their indices differ
  by at least this; default 3).

  ``scene_spec`` (a `jaxconn.scenes.SceneSpec`): where `python -m jaxconn.scenes` puts the
  start / goal poses and obstacles of benchmark scenes; without it the task has datasets and
  models but no scenes. Registering the same definition again does nothing (a task module
  may be imported twice); a different one under a registered name needs ``replace=True`` (the
  paper's tasks cannot be replaced). Everything is checked here, the scene compiled once, and
  a ValueError names what is wrong.

  In a fresh process (every CLI; `FeatureModel.load` itself needs no task), tasks come from plugins: the modules or
  ``.py`` files listed in the environment variable ``JAXCONN_TASKS`` (separated by
  ``os.pathsep``), and the entry points of group ``jaxconn.tasks`` of installed packages (a
  module, or a callable that is called), each imported once when a task is first looked up.
  """
  if not isinstance(definition, TaskDef):
    raise TypeError(f"register_task needs a jaxconn.tasks.TaskDef, got {type(definition).__name__}")
  name = definition.name
  if not (isinstance(name, str) and _NAME.match(name)):
    raise ValueError(f"task name {name!r} must be an identifier (letters, digits, _): it names "
                     "files, configs and CLI arguments")
  if name in BUILTIN_TASKS:
    raise ValueError(f"task {name!r} is one of the paper's tasks and cannot be replaced; "
                     "choose another name")
  if scene_spec is not None:
    from jaxconn import scenes  # pylint: disable=g-import-not-at-top (scenes imports tasks)
    if not isinstance(scene_spec, scenes.SceneSpec):
      raise TypeError(f"scene_spec of task {name!r} must be a jaxconn.scenes.SceneSpec, got "
                      f"{type(scene_spec).__name__}")
    scenes.check_scene_spec(scene_spec, name)
  old = TASK_DEFS.get(name)
  if old is not None:
    from jaxconn import scenes  # pylint: disable=g-import-not-at-top
    same = (_key(old) == _key(definition)
            and _key(scenes.SCENE_SPECS.get(name)) == _key(scene_spec))
    if same:
      return old
    if not replace:
      raise ValueError(f"task {name!r} is already registered with another definition; pass "
                       "replace=True to replace it (or choose another name)")
  _check_definition(definition)
  TASK_DEFS[name] = definition
  from jaxconn import scenes  # pylint: disable=g-import-not-at-top
  if scene_spec is None:
    scenes.SCENE_SPECS.pop(name, None)
  else:
    scenes.SCENE_SPECS[name] = scene_spec
  get_task.cache_clear()
  return definition


def unregister_task(name: str) -> None:
  """Removes a task `register_task` added (the paper's cannot be removed)."""
  if name in BUILTIN_TASKS:
    raise ValueError(f"task {name!r} is one of the paper's tasks and cannot be removed")
  if name not in TASK_DEFS:
    raise KeyError(f"task {name!r} is not registered; registered: {', '.join(sorted(TASK_DEFS))}")
  del TASK_DEFS[name]
  from jaxconn import scenes  # pylint: disable=g-import-not-at-top
  scenes.SCENE_SPECS.pop(name, None)
  get_task.cache_clear()


def _key(x):
  """A comparable form of a definition: arrays as lists, callables by name and bytecode."""
  if dataclasses.is_dataclass(x) and not isinstance(x, type):
    return (type(x).__name__,) + tuple(_key(getattr(x, f.name)) for f in dataclasses.fields(x))
  if isinstance(x, np.ndarray):
    return ("array", x.shape, tuple(np.asarray(x, float).ravel().tolist()))
  if isinstance(x, (tuple, list)):
    return tuple(_key(v) for v in x)
  if callable(x):
    code = getattr(x, "__code__", None)
    return ("callable", getattr(x, "__qualname__", repr(x)),
            None if code is None else (code.co_code, code.co_names))
  return x


def _vec(x, size: int, what: str) -> np.ndarray:
  v = np.asarray(x, float)
  if v.shape != (size,) or not np.all(np.isfinite(v)):
    raise ValueError(f"{what} must be {size} finite numbers, got {x!r}")
  return v


def _check_pose_range(r, what: str) -> None:
  """lo / hi (3 each), yaw (2) and tilt of a PoseRegion or scenes.PoseRange."""
  lo, hi = _vec(r.lo, 3, f"{what}.lo"), _vec(r.hi, 3, f"{what}.hi")
  yaw = _vec(r.yaw, 2, f"{what}.yaw")
  if np.any(lo > hi) or yaw[0] > yaw[1]:
    raise ValueError(f"{what} needs lo <= hi and yaw[0] <= yaw[1]; got lo {r.lo}, hi {r.hi}, "
                     f"yaw {r.yaw}")
  if not (math.isfinite(r.tilt) and r.tilt >= 0):
    raise ValueError(f"{what}.tilt must be >= 0 (rad), got {r.tilt}")


def _check_rotation(m, what: str) -> None:
  bm = np.asarray(m, float)
  if bm.shape != (3, 3) or not np.allclose(bm @ bm.T, np.eye(3), atol=1e-6) or np.linalg.det(bm) < 0:
    raise ValueError(f"{what} must be a rotation matrix (3 x 3, orthonormal, det +1)")


def _robot_name(d: TaskDef) -> str:
  """'panda', 'tocabi' or the robot builder's qualified name."""
  return d.robot if isinstance(d.robot, str) else getattr(d.robot, "__qualname__",
                                                          type(d.robot).__qualname__)


def _check_object(o: HeldObject, where: str) -> None:
  """A `HeldObject`'s grasps, up axis and geoms (the compiled model checks the rest)."""
  where = f"{where}: object {o.name!r}"
  if not (isinstance(o.name, str) and _NAME.match(o.name)):
    raise ValueError(f"{where}: its name must be an identifier (letters, digits, _)")
  if not (isinstance(o.grasps, (tuple, list)) and o.grasps):
    raise ValueError(f"{where}: grasps must be a non-empty tuple of (position, rotation), one "
                     "per arm holding it, reference arm first")
  for k, g in enumerate(o.grasps):
    if not (isinstance(g, (tuple, list)) and len(g) == 2):
      raise ValueError(f"{where}: grasps[{k}] must be (position (3,), rotation (3 x 3)), got {g!r}")
    _vec(g[0], 3, f"{where}: grasps[{k}] position")
    _check_rotation(g[1], f"{where}: grasps[{k}] rotation")
  if o.up_axis not in (0, 1, 2) or isinstance(o.up_axis, bool):
    raise ValueError(f"{where}: up_axis must be 0, 1 or 2 (the object-frame x, y or z axis that "
                     f"fixed_orientation keeps up), got {o.up_axis!r}")
  names = set()
  for k, g in enumerate(o.geoms):
    if not isinstance(g, ObjectGeom):
      raise ValueError(f"{where}: geoms[{k}] must be a jaxconn.tasks.ObjectGeom, got {g!r}")
    what = f"{where}: geom {g.name!r}"
    if not (isinstance(g.name, str) and g.name) or g.name in names:
      raise ValueError(f"{what}: geom names must be non-empty and differ")
    names.add(g.name)
    if g.type not in ("box", "capsule", "sphere"):
      raise ValueError(f"{what}: type must be 'box', 'capsule' or 'sphere' (what the collision "
                       f"model computes), got {g.type!r}")
    size = np.asarray(g.size, float).reshape(-1)
    want = 3 if g.type == "box" else 1
    if size.shape != (want,) or not np.all(np.isfinite(size)) or np.any(size <= 0):
      raise ValueError(f"{what}: a {g.type} needs size = {want} positive number(s) "
                       f"({'half sizes' if want == 3 else 'the radius'}), got {g.size!r}")
    _vec(g.pos, 3, f"{what} pos")
    if np.linalg.norm(_vec(g.quat, 4, f"{what} quat")) < 1e-9:
      raise ValueError(f"{what}: quat must be a non-zero quaternion (w, x, y, z)")
    if g.type == "capsule":
      if g.fromto is None:
        raise ValueError(f"{what}: a capsule needs fromto = its axis' two end points (6 numbers)")
      ft = _vec(g.fromto, 6, f"{what} fromto")
      if np.linalg.norm(ft[3:] - ft[:3]) < 1e-9:
        raise ValueError(f"{what}: fromto's end points coincide; use a sphere")
    elif g.fromto is not None:
      raise ValueError(f"{what}: fromto is for capsules; a {g.type} is placed by pos")


def _check_definition(d: TaskDef) -> None:
  """Checks a definition field by field, then builds and compiles its scene once."""
  where = f"task {d.name!r}"
  if not isinstance(d.description, str):
    raise ValueError(f"{where}: description must be a string")
  if isinstance(d.obj, HeldObject):
    _check_object(d.obj, where)
  elif not (isinstance(d.obj, str) and d.obj in OBJECTS):
    raise ValueError(f"{where}: unknown object {d.obj!r}; valid: {', '.join(OBJECTS)}, or a "
                     "jaxconn.tasks.HeldObject of your own")
  if _num_holding_arms(d.obj) == 1 and not d.fixed_orientation:
    raise ValueError(f"{where}: the {_object_name(d.obj)} is held by one arm, so only "
                     "fixed_orientation=True constrains it (without it the task has no constraint)")
  if d.robot == "panda":
    if not (isinstance(d.arms, tuple) and d.arms):
      raise ValueError(f"{where}: robot 'panda' needs arms = ((prefix, base position, base yaw), ...)")
    for k, arm in enumerate(d.arms):
      if not (isinstance(arm, tuple) and len(arm) == 3 and isinstance(arm[0], str)):
        raise ValueError(f"{where}: arms[{k}] must be (name prefix, (x, y, z), yaw), got {arm!r}")
      _vec(arm[1], 3, f"{where}: arms[{k}] base position")
      _vec([arm[2]], 1, f"{where}: arms[{k}] base yaw")
    prefixes = [a[0] for a in d.arms]
    if len(set(prefixes)) != len(prefixes):
      raise ValueError(f"{where}: arm prefixes {prefixes} must differ (they prefix every name)")
  elif d.robot == "tocabi" or callable(d.robot):
    if d.arms:
      raise ValueError(f"{where}: arms must be () for robot {d.robot!r} (it places its own arms)")
  else:
    raise ValueError(f"{where}: robot must be 'panda', 'tocabi' or a robot builder (callable), "
                     f"got {d.robot!r}")
  names = set()
  for layer, boxes in (("mount", d.mount), ("scene", d.scene)):
    for b in boxes:
      if not isinstance(b, Box) or b.layer != layer:
        raise ValueError(f"{where}: {layer} must hold Box(..., layer={layer!r}) entries, got {b!r}")
      _vec(b.center, 3, f"{where}: box {b.name!r} centre")
      if np.any(_vec(b.half, 3, f"{where}: box {b.name!r} half sizes") <= 0):
        raise ValueError(f"{where}: box {b.name!r} needs positive half sizes, got {b.half}")
      if b.name in names or b.name.startswith("obstacle") or b.name == "floor":
        raise ValueError(f"{where}: box name {b.name!r} is taken (box names must differ and not "
                         "be 'floor' or start with 'obstacle')")
      names.add(b.name)
  r = d.region
  if not isinstance(r, PoseRegion):
    raise ValueError(f"{where}: region must be a PoseRegion, got {type(r).__name__}")
  _check_pose_range(r, f"{where}: region")
  _check_rotation(r.base_mat, f"{where}: region.base_mat")
  if not (isinstance(d.feature_dim, int) and d.feature_dim >= 1):
    raise ValueError(f"{where}: feature_dim must be a positive int, got {d.feature_dim!r}")
  spec, info = _build_spec(d)
  try:
    model = spec.compile()
  except Exception as e:  # noqa: BLE001 (MuJoCo's compiler errors are ValueError / mujoco.FatalError)
    raise ValueError(f"{where}: MuJoCo cannot compile the scene ({e})") from e
  _check_compiled(d, info, model)


def _check_compiled(d: TaskDef, info, model: mujoco.MjModel) -> None:
  """What the fused kinematics, the collision model and q's layout need of the compiled model."""
  where = f"task {d.name!r}"
  try:
    kin.Chain.from_model(model)
  except ValueError as e:
    raise ValueError(f"{where}: {e} Use one hinge joint per moving body.") from e
  joints = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(model.njnt)]
  listed = [j for a in info["arms"] for j in a["joints"]]
  if listed != joints:
    raise ValueError(f"{where}: the arms list the joints {listed}, the model has {joints}; every "
                     "joint must belong to one arm, in the model's order, reference arm first")
  ok = {int(mujoco.mjtGeom.mjGEOM_SPHERE), int(mujoco.mjtGeom.mjGEOM_CAPSULE), int(mujoco.mjtGeom.mjGEOM_BOX)}
  for g, _, _ in _moving_geoms(info):
    gid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, g)
    if gid < 0:
      raise ValueError(f"{where}: collision geom {g!r} named by the robot is not in the model")
    if int(model.geom_type[gid]) not in ok:
      raise ValueError(f"{where}: collision geom {g!r} is a {mujoco.mjtGeom(int(model.geom_type[gid])).name}; "
                       "collision geoms must be spheres, capsules or boxes")


def _load_plugins() -> None:
  """Imports the task plugins (`register_task`) once per process."""
  global _plugins_loaded
  if _plugins_loaded:
    return
  _plugins_loaded = True
  import importlib
  import importlib.metadata
  import importlib.util
  for entry in [e for e in os.environ.get(TASKS_ENV, "").split(os.pathsep) if e.strip()]:
    entry = entry.strip()
    try:
      if entry.endswith(".py"):
        path = os.path.abspath(os.path.expanduser(entry))
        if not os.path.isfile(path):
          raise FileNotFoundError(f"no file {path}")
        mod_name = "jaxconn_task_plugin_" + re.sub(r"\W", "_", os.path.basename(path)[:-3])
        spec = importlib.util.spec_from_file_location(mod_name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[mod_name] = module
        spec.loader.exec_module(module)
      else:
        importlib.import_module(entry)
    except Exception as e:
      _plugins_loaded = False
      raise RuntimeError(f"task plugin {entry!r} (from ${TASKS_ENV}) failed to load: "
                         f"{type(e).__name__}: {e}; fix it or remove it from ${TASKS_ENV}") from e
  for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
    try:
      obj = ep.load()
      if callable(obj):
        obj()
    except Exception as e:
      raise RuntimeError(f"task plugin {ep.name!r} (entry point {ep.value!r} of group "
                         f"{ENTRY_POINT_GROUP!r}) failed to load: {type(e).__name__}: {e}") from e


def _float32_inward(lower, upper) -> tuple[np.ndarray, np.ndarray]:
  lo64, hi64 = np.asarray(lower, np.float64), np.asarray(upper, np.float64)
  lo, hi = lo64.astype(np.float32), hi64.astype(np.float32)
  lo = np.where(lo.astype(np.float64) < lo64, np.nextafter(lo, np.float32(np.inf)), lo)
  hi = np.where(hi.astype(np.float64) > hi64, np.nextafter(hi, np.float32(-np.inf)), hi)
  return lo.astype(np.float64), hi.astype(np.float64)


# ---------------------------------------------------------------------------------------
class Task:
  """A compiled task. See the module docstring; every method takes one configuration."""

  def __init__(self, d: TaskDef):
    self.definition = d
    self.name = d.name
    spec, info = _build_spec(d)
    self.spec = spec
    self.model: mujoco.MjModel = spec.compile()
    from jaxconn._mjx import import_mjx
    mjx = import_mjx()
    self.mjx_model = mjx.put_model(self.model)
    self.chain = kin.Chain.from_model(self.mjx_model)
    m = self.model
    self.n = int(m.nq)
    # Joint limits, rounded inwards to float32-representable values (at most ~2e-7 rad
    # inside the model's range), so that a float32 q clamped to a limit is within the
    # float64 limits too; and within the limits of the exported MJCF, which MuJoCo writes with
    # 6 significant digits: a range of +-pi comes back as +-3.14159, and a path planned up to
    # pi would fail PathChecker's limit check on the exported scene (the paper's six tasks
    # round-trip exactly).
    xml_range = mujoco.MjModel.from_xml_string(spec.to_xml()).jnt_range
    self.lower, self.upper = _float32_inward(np.maximum(m.jnt_range[:, 0], xml_range[:, 0]),
                                             np.minimum(m.jnt_range[:, 1], xml_range[:, 1]))
    self.joint_names = tuple(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(m.njnt))
    self.arm_dofs = tuple(len(a["joints"]) for a in info["arms"])
    self.tool_sites = np.array([m.site(a["tcp"]).id for a in info["arms"]])
    self.object_site = int(m.site("object").id)
    self.obj_in_ref = info["obj_in_ref"]            # (pos, mat) of the object in the ref tool frame
    self.rel = info["rel"]                          # [(pos, mat)] of tool i in the ref tool frame
    self.constraints = []
    if len(self.rel):
      self.constraints.append(cons.ClosedChain(tuple(range(len(self.tool_sites))),
                                               np.stack([r[0] for r in self.rel]),
                                               np.stack([r[1] for r in self.rel])))
    self.up_axis = info["up_axis"]                  # object axis that fixed_orientation keeps up
    self.axis_up = None
    if d.fixed_orientation:  # the cup's axis is its x axis (= its tool's), the tray's normal its z
      self.axis_up = cons.AxisUp(0, self.up_axis, self.obj_in_ref[1])
      self.constraints.append(self.axis_up)
    self.m = sum(c.dim for c in self.constraints)
    self.manifold_dim = self.n - self.m
    self.feature_dim = d.feature_dim
    self.boxes = info["boxes"]                       # list[Box] (mount + scene)
    self.obstacle_geoms = info["obstacle_geoms"]
    self.collision = _collision_model(self, info)
    self.region = d.region
    self.xml_pairs = info["pairs"]

  def __repr__(self):
    return f"Task({self.name!r}, n={self.n}, m={self.m}, manifold_dim={self.manifold_dim})"

  @functools.cached_property
  def fingerprint(self) -> str:
    """sha256 (16 hex digits) of what the task is: its definition (a robot builder by name) and
    the compiled model's kinematics, limits, geometry and collision pairs (rounded to 1e-9), so
    that a dataset or scene file made for an earlier definition of a task is recognised as stale."""
    import hashlib  # pylint: disable=g-import-not-at-top
    m = self.model
    arrays = [np.round(np.asarray(getattr(m, k), float), 9) for k in (
        "jnt_range", "jnt_axis", "jnt_pos", "body_pos", "body_quat", "body_parentid", "geom_type",
        "geom_size", "geom_pos", "geom_quat", "geom_bodyid", "site_pos", "site_quat", "site_bodyid",
        "pair_geom1", "pair_geom2")]
    d = dataclasses.replace(self.definition, robot=_robot_name(self.definition))
    h = hashlib.sha256(repr(_key(d)).encode())
    for a in arrays:
      h.update(a.tobytes())
    h.update(np.asarray([self.lower, self.upper], float).tobytes())
    return h.hexdigest()[:16]

  # ----- kinematics ---------------------------------------------------------------
  def tool_poses(self, q: jax.Array):
    """q (n,) -> tool frame positions (k, 3) and rotations (k, 3, 3), reference first."""
    return kin.site_poses(self.chain, q, self.tool_sites)

  def object_pose(self, q: jax.Array):
    """q (n,) -> object frame position (3,), rotation (3, 3)."""
    p, r = kin.site_poses(self.chain, q, [self.object_site])
    return p[0], r[0]

  # ----- constraint ---------------------------------------------------------------
  def residual(self, q: jax.Array) -> jax.Array:
    """Constraint residual (m,) of one configuration (n,)."""
    pos, mat = self.tool_poses(q)
    return jnp.concatenate([c.residual(pos, mat) for c in self.constraints])

  def residual_and_jacobian(self, q: jax.Array):
    """Residual (m,) and its analytic Jacobian (m, n) from one FK pass."""
    return self._residual_jacobian_side(q)[:2]

  def _residual_jacobian_side(self, q: jax.Array):
    """Residual, Jacobian and the side condition (True without one) from one FK pass."""
    pos, mat, jacp, jacr = kin.site_jacobians(self.chain, q, self.tool_sites)
    f = jnp.concatenate([c.residual(pos, mat) for c in self.constraints])
    jac = jnp.concatenate([c.jacobian(pos, mat, jacp, jacr) for c in self.constraints])
    return f, jac, self._side(mat)

  def jacobian(self, q: jax.Array) -> jax.Array:
    """Constraint Jacobian (m, n), analytic (tested against finite differences)."""
    return self.residual_and_jacobian(q)[1]

  def side_ok(self, q: jax.Array) -> jax.Array:
    """Side condition of the orientation constraint (True when there is none)."""
    if self.axis_up is None:
      return jnp.asarray(True)
    return self._side(self.tool_poses(q)[1])

  def _side(self, mat: jax.Array) -> jax.Array:
    """The side condition from tool frame rotations (k, 3, 3) (True without one)."""
    return jnp.bool_(True) if self.axis_up is None else cons.axis_up_ok(self.axis_up, mat)

  def in_limits(self, q: jax.Array) -> jax.Array:
    return jnp.all(q >= self.lower) & jnp.all(q <= self.upper)

  def project(self, q: jax.Array, tol: float = 1e-4, max_iters: int = 50,
              damping: float = cons.PROJECT_DAMPING):
    """Projects q (n,) onto the manifold -> (q (n,), ok, |f|); ok includes limits + side check."""
    return cons.project(self._residual_jacobian_side, q, self.lower, self.upper, tol=tol,
                        max_iters=max_iters, damping=damping)

  def nullspace(self, q: jax.Array) -> jax.Array:
    """Orthonormal basis (n, n - m) of the constraint Jacobian's null space at q."""
    return cons.nullspace(self.jacobian(q))

  # ----- collision ----------------------------------------------------------------
  def geom_poses(self, q: jax.Array):
    return kin.geom_poses(self.chain, q)

  def self_distance(self, q: jax.Array) -> jax.Array:
    """Minimum signed distance over the self pairs (robot, arms, held object)."""
    gpos, gmat = self.geom_poses(q)
    return col.smallest(col.self_distances(self.collision, gpos, gmat))

  def distances(self, q: jax.Array, boxes: jax.Array | None = None, active: jax.Array | None = None):
    """Signed distances of every checked pair: the self pairs, then (with scene boxes (S, 2, 3)
    and mask (S,)) every moving primitive against every box (inactive boxes: +inf) -> (P,)."""
    gpos, gmat = self.geom_poses(q)
    d = [col.self_distances(self.collision, gpos, gmat)]
    if boxes is not None:
      if active is None:
        active = jnp.ones(boxes.shape[0], bool)
      d.append(col.scene_distances(self.collision, gpos, gmat, boxes, active).reshape(-1))
    return jnp.concatenate(d)

  def min_distance(self, q: jax.Array, boxes: jax.Array | None = None, active: jax.Array | None = None):
    """Minimum signed distance over self pairs and against scene boxes (S, 2, 3) with mask (S,)."""
    return col.smallest(self.distances(q, boxes, active))

  def is_valid(self, q: jax.Array, boxes=None, active=None, margin: float = 0.0) -> jax.Array:
    """Within limits, orientation side check and collision-free with `margin`."""
    return self.in_limits(q) & self.side_ok(q) & (self.min_distance(q, boxes, active) > margin)

  def scene_boxes(self, obstacles: np.ndarray | None = None, layers: Sequence[str] = ("mount", "scene")):
    """Scene AABBs -> (boxes (S, 2, 3), active (S,)): task boxes then `NUM_OBSTACLES` obstacles.

    obstacles: (K <= NUM_OBSTACLES, 2, 3) [centre, half]; missing ones are inactive.
    """
    fixed = np.array([[b.center, b.half] for b in self.boxes], np.float64).reshape(-1, 2, 3)
    act = np.array([b.layer in layers for b in self.boxes], bool)
    obs = np.repeat(PARKED[None], NUM_OBSTACLES, axis=0)
    obs_act = np.zeros(NUM_OBSTACLES, bool)
    if obstacles is not None:
      obstacles = np.asarray(obstacles, np.float64).reshape(-1, 2, 3)
      if len(obstacles) > NUM_OBSTACLES:
        raise ValueError(f"at most {NUM_OBSTACLES} obstacles per scene, got {len(obstacles)}")
      obs[: len(obstacles)] = obstacles
      obs_act[: len(obstacles)] = True
    return np.concatenate([fixed, obs]), np.concatenate([act, obs_act])

  # ----- sampling and IK targets ---------------------------------------------------
  def random_q(self, key: jax.Array, shape=()) -> jax.Array:
    """Uniform configurations within the joint limits, shape (*shape, n)."""
    u = jax.random.uniform(key, (*shape, self.n))
    return jnp.asarray(self.lower + (self.upper - self.lower) * u, jnp.float32)

  def sample_object_poses(self, key: jax.Array, num: int):
    """Object poses in the task's region -> pos (num, 3), mat (num, 3, 3) (float32)."""
    r = self.region
    k1, k2, k3 = jax.random.split(key, 3)
    pos = jax.random.uniform(k1, (num, 3), minval=jnp.asarray(r.lo), maxval=jnp.asarray(r.hi))
    yaw = jax.random.uniform(k2, (num,), minval=r.yaw[0], maxval=r.yaw[1])
    tilt = jax.random.uniform(k3, (num, 2), minval=-r.tilt, maxval=r.tilt)
    rz = jax.vmap(_rz)(yaw)
    rx = jax.vmap(_rx)(tilt[:, 0])
    ry = jax.vmap(_ry)(tilt[:, 1])
    mat = jnp.einsum("nij,njk,nkl,lm->nim", rz, ry, rx, jnp.asarray(r.base_mat, jnp.float32),
                     precision=jax.lax.Precision.HIGHEST)
    return pos.astype(jnp.float32), mat.astype(jnp.float32)

  def tool_targets(self, obj_pos: jax.Array, obj_mat: jax.Array):
    """Object pose -> target tool frames pos (k, 3), mat (k, 3, 3) of all arms."""
    xp, xm = self.obj_in_ref
    ref_m = kin.matmul3(obj_mat, jnp.asarray(xm.T, obj_mat.dtype))
    ref_p = obj_pos - kin.matvec3(ref_m, jnp.asarray(xp, obj_pos.dtype))
    ps, ms = [ref_p], [ref_m]
    for cp, cm in self.rel:
      ps.append(ref_p + kin.matvec3(ref_m, jnp.asarray(cp, obj_pos.dtype)))
      ms.append(kin.matmul3(ref_m, jnp.asarray(cm, obj_pos.dtype)))
    return jnp.stack(ps), jnp.stack(ms)

  def ik_residual(self, q: jax.Array, target_pos: jax.Array, target_mat: jax.Array) -> jax.Array:
    """Pose error (6 k,) of every tool frame against its target."""
    pos, mat = self.tool_poses(q)
    eye = jnp.eye(3, dtype=q.dtype)
    zero = jnp.zeros(3, q.dtype)
    return jnp.concatenate([cons.pose_error(target_pos[i], target_mat[i], pos[i], mat[i], zero, eye)
                            for i in range(len(self.tool_sites))])

  def ik_residual_and_jacobian(self, q: jax.Array, target_pos: jax.Array, target_mat: jax.Array):
    """`ik_residual` (6 k,) and its analytic Jacobian (6 k, n)."""
    pos, mat, jacp, jacr = kin.site_jacobians(self.chain, q, self.tool_sites)
    fs, js = [], []
    for i in range(len(self.tool_sites)):
      rt = target_mat[i]
      e_r = kin.matmul3(rt.T, mat[i])
      phi = cons.so3_log(e_r)
      fs += [kin.matvec3(rt.T, pos[i] - target_pos[i]), phi]
      js += [jnp.einsum("ji,jn->in", rt, jacp[i], precision=cons.HI),
             jnp.einsum("ij,kj,kn->in", cons.so3_right_jacobian_inv(phi), mat[i], jacr[i], precision=cons.HI)]
    return jnp.concatenate(fs), jnp.concatenate(js)

  # ----- validation / export ----------------------------------------------------------
  def check_q(self, q, *, name: str = "q", check_limits: bool = False) -> np.ndarray:
    """Host-side input validation: shape (..., n), finite, optionally within limits."""
    q = np.asarray(q)
    if q.ndim < 1 or q.shape[-1] != self.n:
      raise ValueError(f"{name} must have shape (..., {self.n}) for task {self.name!r} "
                       f"(joints {', '.join(self.joint_names)}); got {q.shape}")
    if not np.all(np.isfinite(q)):
      raise ValueError(f"{name} contains NaN or inf values; pass finite joint angles (rad)")
    if check_limits:
      bad = (q < self.lower - 1e-9) | (q > self.upper + 1e-9)
      if np.any(bad):
        j = int(np.nonzero(bad.reshape(-1, self.n).any(0))[0][0])
        raise ValueError(f"{name} violates the limits of joint {self.joint_names[j]} "
                         f"[{self.lower[j]:.4f}, {self.upper[j]:.4f}]; clip or re-sample it")
    return q

  def export_xml(self, path: str | os.PathLike, obstacles=None, layers: Sequence[str] = ("mount", "scene"),
                 *, shared_base: bool = False) -> str:
    """Writes the MJCF of this scene (qpos = q); returns the path. Atomic; a file (or a link
    to one) that already holds exactly this MJCF is left as it is.

    By default the file is standalone. With ``shared_base`` it holds only the obstacle boxes
    and their collision pairs and includes ``<task>_base-<sha256[:8]>.xml``, written beside it,
    with everything else (arms, held object, fixed geometry): what the benchmark's per-scene
    files use, so that 100 scenes share one copy of the robot (``split_scene_xml``). MuJoCo
    compiles both forms to the same model, up to the order of the collision pairs
    (``model_differences``).
    """
    spec = self.spec.copy()
    boxes, active = self.scene_boxes(obstacles, layers)
    names = [b.name for b in self.boxes] + list(self.obstacle_geoms)
    for name, (c, h), a in zip(names, boxes, active):
      g = spec.geom(name)
      if a:
        g.pos, g.size = c.tolist(), h.tolist()
      else:
        g.pos, g.size = PARKED[0].tolist(), PARKED[1].tolist()
    xml = spec.to_xml()
    path = os.fspath(path)
    if shared_base:
      base_name, base, xml = split_scene_xml(xml, self.obstacle_geoms)
      _write_if_changed(os.path.join(os.path.dirname(path), base_name), base)
    _write_if_changed(path, xml)
    return path

  def mj_model(self, obstacles=None, layers: Sequence[str] = ("mount", "scene")) -> mujoco.MjModel:
    """A fresh MjModel with the scene's boxes placed (inactive ones parked)."""
    model = self.spec.copy().compile()
    boxes, active = self.scene_boxes(obstacles, layers)
    names = [b.name for b in self.boxes] + list(self.obstacle_geoms)
    for name, (c, h), a in zip(names, boxes, active):
      gid = model.geom(name).id
      model.geom_pos[gid] = c if a else PARKED[0]
      model.geom_size[gid] = h if a else PARKED[1]
      # keep MuJoCo's bounding volumes consistent with the new size (used by mj_collision)
      model.geom_rbound[gid] = np.linalg.norm(model.geom_size[gid])
      model.geom_aabb[gid] = np.concatenate([np.zeros(3), model.geom_size[gid]])
    return model


def _write_if_changed(path: str, text: str) -> None:
  """Atomic write, skipped when the file (or a link's target) already holds ``text``."""
  try:
    with open(path, encoding="utf-8") as f:
      if f.read() == text:
        return
  except (OSError, UnicodeDecodeError):
    pass
  atomic_write(path, lambda f: f.write(text))


def split_scene_xml(xml: str, obstacle_geoms: Sequence[str]) -> tuple[str, str, str]:
  """Splits a standalone scene MJCF into (base file name, base MJCF, scene MJCF).

  The scene MJCF keeps the world geoms named in ``obstacle_geoms`` and the ``<pair>``
  elements that name one of them, and includes the base, which holds all the rest and
  compiles on its own. The base's name carries a hash of its text, so scenes exported by
  different versions of a model never share a base by accident.
  """
  import hashlib
  import xml.etree.ElementTree as ET
  root = ET.fromstring(xml)
  if root.tag != "mujoco" or root.find("include") is not None:
    raise ValueError("split_scene_xml needs a standalone <mujoco> model (no <include>); "
                     "export it with Task.export_xml(..., shared_base=False)")
  wanted = set(obstacle_geoms)
  world = root.find("worldbody")
  geoms = [] if world is None else [g for g in world.findall("geom") if g.get("name") in wanted]
  if len(geoms) != len(wanted):
    missing = sorted(wanted - {g.get("name") for g in geoms})
    raise ValueError(f"the MJCF has no world geom named {', '.join(missing)}: not a scene "
                     "exported by Task.export_xml, or exported for another task")
  for g in geoms:
    world.remove(g)
  pairs = []
  for contact in root.findall("contact"):
    for p in contact.findall("pair"):
      if p.get("geom1") in wanted or p.get("geom2") in wanted:
        contact.remove(p)
        pairs.append(p)
  ET.indent(root, "  ")
  base = ET.tostring(root, encoding="unicode") + "\n"
  model = root.get("model", "scene")
  base_name = f"{model}_base-{hashlib.sha256(base.encode()).hexdigest()[:8]}.xml"
  scene = ET.Element("mujoco", model=model)
  scene.append(ET.Comment(f" The obstacles of one scene; {base_name} holds the arms, the held "
                          "object and the fixed geometry. "))
  ET.SubElement(scene, "include", file=base_name)
  ET.SubElement(scene, "worldbody").extend(geoms)
  if pairs:
    ET.SubElement(scene, "contact").extend(pairs)
  ET.indent(scene, "  ")
  return base_name, base, ET.tostring(scene, encoding="unicode") + "\n"


def model_differences(a: mujoco.MjModel, b: mujoco.MjModel) -> list[str]:
  """Names of the ``MjModel`` arrays in which two models differ, with the collision pairs
  compared as a set (``"pairs"``; a split scene lists its obstacles' pairs last); [] when
  they are the same model."""
  def arrays(model):
    out = {}
    for k in dir(model):
      if not k.startswith("_"):
        try:
          v = getattr(model, k)
        except Exception:  # accessors that need arguments
          continue
        if isinstance(v, np.ndarray):
          out[k] = v
    return out

  x, y = arrays(a), arrays(b)
  bad = sorted(set(x) ^ set(y))
  for k in sorted(set(x) & set(y)):
    if k not in ("pair_geom1", "pair_geom2", "pair_signature") and (
        x[k].shape != y[k].shape or not np.array_equal(x[k], y[k])):
      bad.append(k)
  pairs = lambda m: sorted(zip(m.pair_geom1.tolist(), m.pair_geom2.tolist()))
  if pairs(a) != pairs(b):
    bad.append("pairs")
  return bad


def _rz(a):
  c, s = jnp.cos(a), jnp.sin(a)
  z, o = jnp.zeros_like(a), jnp.ones_like(a)
  return jnp.stack([jnp.stack([c, -s, z]), jnp.stack([s, c, z]), jnp.stack([z, z, o])])


def _rx(a):
  c, s = jnp.cos(a), jnp.sin(a)
  z, o = jnp.zeros_like(a), jnp.ones_like(a)
  return jnp.stack([jnp.stack([o, z, z]), jnp.stack([z, c, -s]), jnp.stack([z, s, c])])


def _ry(a):
  c, s = jnp.cos(a), jnp.sin(a)
  z, o = jnp.zeros_like(a), jnp.ones_like(a)
  return jnp.stack([jnp.stack([c, z, s]), jnp.stack([z, o, z]), jnp.stack([-s, z, c])])


# ---------------------------------------------------------------------------------------
def _add_box_geom(body, box: Box, rgba):
  body.add_geom(name=box.name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=list(box.center), size=list(box.half),
                rgba=rgba, contype=0, conaffinity=0, group=1 if box.layer == "scene" else 0)


def _add_robot(d: TaskDef, spec: mujoco.MjSpec):
  """Adds the robot -> (arms, torso); every arm dict carries its collision rules (see
  `register_task`): object_links, static_links, torso_links, self_gap."""
  wb = spec.worldbody
  if d.robot == "panda":
    # a Panda's hand touches the held object and its link0 stands on the mount
    arms = [dict(panda.add_panda(wb, prefix, pos, yaw), static_links=(0,)) for prefix, pos, yaw in d.arms]
    torso = []
  elif d.robot == "tocabi":
    t = tocabi.add_tocabi(wb, tcp_quat=_tocabi_tcp_quats())
    # the wrist touches the tray too; shoulder links 1-2 are mounted on the torso
    arms = [dict(t["arms"][side], object_links=(len(t["arms"][side]["links"]) - 2,
                                                len(t["arms"][side]["links"]) - 1),
                 torso_links=(0, 1)) for side in ("L", "R")]
    torso = t["torso"]
  else:
    parts = d.robot(wb)
    where = f"task {d.name!r}: the robot builder {_robot_name(d)!r}"
    if not (isinstance(parts, dict) and isinstance(parts.get("arms"), (list, tuple)) and parts["arms"]):
      raise ValueError(f"{where} must return a dict with a non-empty 'arms' list")
    arms = []
    for k, a in enumerate(parts["arms"]):
      missing = [key for key in ("joints", "links", "tcp") if key not in a]
      if missing:
        raise ValueError(f"{where}: arm {k} has no {', '.join(missing)}")
      extra = set(a) - {"joints", "links", "tcp", "hand", "flange", "object_links", "static_links",
                        "torso_links", "self_gap"}
      if extra:
        raise ValueError(f"{where}: arm {k} has unknown keys {sorted(extra)}")
      arms.append(dict(a))
    torso = list(parts.get("torso", []))
    for _, geoms in [link for a in arms for link in a["links"]] + torso:
      for g in geoms:
        geom = spec.geom(g)
        if geom is None:
          raise ValueError(f"{where}: collision geom {g!r} is not in the model")
        geom.contype = geom.conaffinity = 0  # only the task's explicit pairs collide
  out = []
  for a in arms:
    last = len(a["links"]) - 1
    a.setdefault("object_links", (last,))
    a.setdefault("static_links", ())
    a.setdefault("torso_links", (0,))
    a.setdefault("self_gap", 3)
    out.append(a)
  if len(out) != _num_holding_arms(d.obj):
    raise ValueError(f"task {d.name!r}: the {_object_name(d.obj)} is held by "
                     f"{_num_holding_arms(d.obj)} arm(s) (one grasp each), the robot has {len(out)}")
  return out, torso


def _build_spec(d: TaskDef):
  spec = mujoco.MjSpec()
  spec.modelname = d.name
  spec.compiler.autolimits = True
  spec.compiler.degree = False  # joint ranges are in radians
  wb = spec.worldbody
  wb.add_light(name="top", pos=[0, 0, 3.0], dir=[0, 0, -1])
  wb.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[3, 3, 0.05], rgba=[0.8, 0.8, 0.8, 1],
              contype=0, conaffinity=0)
  arms, torso = _add_robot(d, spec)
  info = {"arms": arms, "torso": torso}

  # The held object: a body under the reference hand at tool o X.
  (xp, xm), rel, up_axis, geoms, rgba = _object_parts(d.obj)
  info["obj_in_ref"], info["rel"], info["up_axis"] = (xp, xm), rel, up_axis
  ref_tcp = spec.site(arms[0]["tcp"])
  hand_body = ref_tcp.parent
  t_pos = np.asarray(ref_tcp.pos, float)
  t_mat = kin.quat_to_mat_np(np.asarray(ref_tcp.quat, float))
  obj = hand_body.add_body(name="object_body", pos=list(t_pos + t_mat @ xp), quat=list(mat_to_quat(t_mat @ xm)))
  obj.add_site(name="object", size=[0.01, 0, 0], group=4, rgba=[0, 0, 1, 1])
  obj_caps, obj_boxes = [], []
  taken = {x.name for x in spec.geoms} | {b.name for b in d.mount + d.scene}  # boxes come later
  for g in geoms:
    if g.name in taken or g.name.startswith("obstacle"):
      raise ValueError(f"task {d.name!r}: object geom {g.name!r} has the name of another geom "
                       "(the robot's, a box's or an obstacle's); rename it")
    kw = dict(name=g.name, rgba=rgba, contype=0, conaffinity=0, group=panda.COLLISION_GROUP)
    if g.type == "box":
      obj.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[float(v) for v in g.size],
                   pos=[float(v) for v in g.pos], quat=[float(v) for v in g.quat], **kw)
      obj_boxes.append(g.name)
    elif g.type == "capsule":
      obj.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[float(g.size[0]), 0, 0],
                   fromto=[float(v) for v in g.fromto], **kw)
      obj_caps.append(g.name)
    else:  # sphere
      obj.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[float(g.size[0]), 0, 0],
                   pos=[float(v) for v in g.pos], **kw)
      obj_caps.append(g.name)
  info["obj_caps"], info["obj_boxes"] = obj_caps, obj_boxes

  boxes = list(d.mount) + list(d.scene)
  for b in boxes:
    _add_box_geom(wb, b, [0.55, 0.5, 0.45, 1] if b.layer == "mount" else [0.75, 0.7, 0.6, 1])
  obstacles = []
  for k in range(NUM_OBSTACLES):
    name = f"obstacle{k}"
    wb.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=PARKED[0].tolist(), size=PARKED[1].tolist(),
                rgba=[0.9, 0.2, 0.2, 0.8], contype=0, conaffinity=0, group=1)
    obstacles.append(name)
  info["boxes"], info["obstacle_geoms"] = boxes, tuple(obstacles)
  info["pairs"] = _pair_names(d, info)
  for g1, g2 in info["pairs"]:
    spec.add_pair(geomname1=g1, geomname2=g2)
  return spec, info


def _moving_geoms(info):
  """[(geom name, owner, link index)] for every moving collision primitive."""
  out = []
  for a_i, arm in enumerate(info["arms"]):
    for l_i, (_, geoms) in enumerate(arm["links"]):
      out += [(g, a_i, l_i) for g in geoms]
  for _, geoms in info["torso"]:
    out += [(g, "torso", 0) for g in geoms]
  out += [(g, "object", 0) for g in info["obj_caps"] + info["obj_boxes"]]
  return out


def _checked(info, a, b) -> bool:
  """Whether the self pair of moving primitives a, b = (name, owner, link) is checked (the
  arms' rules of `_add_robot`)."""
  (_, oa, la), (_, ob, lb) = a, b
  if oa == ob:  # same arm: skip links closer than self_gap
    return isinstance(oa, int) and abs(la - lb) >= info["arms"][oa]["self_gap"]
  if "object" in (oa, ob):
    other, link = (ob, lb) if oa == "object" else (oa, la)
    if other == "torso":
      return True
    # Every arm holds the object; the links that grasp it touch it by design.
    return link not in info["arms"][other]["object_links"]
  if "torso" in (oa, ob):
    arm, link = (ob, lb) if oa == "torso" else (oa, la)
    return link not in info["arms"][arm]["torso_links"]
  return True  # two different arms


def _pair_names(d: TaskDef, info):
  mov = _moving_geoms(info)
  pairs = []
  for i in range(len(mov)):
    for j in range(i + 1, len(mov)):
      if _checked(info, mov[i], mov[j]):
        pairs.append((mov[i][0], mov[j][0]))
  static = [b.name for b in list(d.mount) + list(d.scene)] + [f"obstacle{k}" for k in range(NUM_OBSTACLES)]
  for g, owner, link in mov:
    if _static_checked(info, owner, link):
      pairs += [(g, s) for s in static]
  return pairs


def _static_checked(info, owner, link) -> bool:
  """Whether a moving primitive is checked against the boxes (not an arm's static_links)."""
  return not (isinstance(owner, int) and link in info["arms"][owner]["static_links"])


def _collision_model(task: Task, info) -> col.CollisionModel:
  m = task.model
  mov = _moving_geoms(info)
  box_names = {x[0] for x in mov if m.geom_type[m.geom(x[0]).id] == mujoco.mjtGeom.mjGEOM_BOX}
  caps = [x for x in mov if x[0] not in box_names]
  bxs = [x for x in mov if x[0] in box_names]
  cap_idx = {x[0]: i for i, x in enumerate(caps)}
  box_idx = {x[0]: i for i, x in enumerate(bxs)}
  cap_geom = np.array([m.geom(x[0]).id for x in caps], int)
  cap_radius = np.array([m.geom_size[g][0] for g in cap_geom])
  cap_half = np.array([m.geom_size[g][1] if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE else 0.0
                       for g in cap_geom])
  box_geom = np.array([m.geom(x[0]).id for x in bxs], int)
  box_half = np.array([m.geom_size[g] for g in box_geom]).reshape(-1, 3)
  cc, cb, bb = [], [], []
  for i in range(len(mov)):
    for j in range(i + 1, len(mov)):
      if not _checked(info, mov[i], mov[j]):
        continue
      a, b = mov[i][0], mov[j][0]
      if a in cap_idx and b in cap_idx:
        cc.append((cap_idx[a], cap_idx[b]))
      elif a in cap_idx:
        cb.append((cap_idx[a], box_idx[b]))
      elif b in cap_idx:
        cb.append((cap_idx[b], box_idx[a]))
      else:
        bb.append((box_idx[a], box_idx[b]))
  return col.CollisionModel(
      cap_geom=cap_geom, cap_radius=cap_radius, cap_half=cap_half, box_geom=box_geom, box_half=box_half,
      cc_pairs=np.array(cc, int).reshape(-1, 2), cb_pairs=np.array(cb, int).reshape(-1, 2),
      bb_pairs=np.array(bb, int).reshape(-1, 2),
      cap_static=np.array([_static_checked(info, x[1], x[2]) for x in caps], bool),
      box_static=np.array([_static_checked(info, x[1], x[2]) for x in bxs], bool),
      cap_names=tuple(x[0] for x in caps), box_names=tuple(x[0] for x in bxs))


def _tocabi_tcp_quats():
  return tocabi.TCP_QUAT


@functools.lru_cache(maxsize=None)
def get_task(name: str) -> Task:
  """The compiled task `name` (cached). Unknown names raise with the list of valid ones."""
  if name not in TASK_DEFS:
    _load_plugins()
  if name not in TASK_DEFS:
    raise KeyError(f"unknown task {name!r}; valid tasks: {', '.join(list_tasks())} (your own: "
                   f"jaxconn.tasks.register_task, in a fresh process through ${TASKS_ENV} or the "
                   f"{ENTRY_POINT_GROUP!r} entry points)")
  return Task(TASK_DEFS[name])


def main(argv=None) -> None:
  """``python -m jaxconn.tasks``: the registered tasks as a table; ``--export DIR`` writes their
  standalone scene MJCF (qpos = q) for ``python -m mujoco.viewer --mjcf=DIR/<task>.xml``."""
  import argparse
  p = argparse.ArgumentParser(prog="python -m jaxconn.tasks", description=main.__doc__.split(";")[0])
  p.add_argument("--task", default="all", help="comma list of tasks, or 'all'")
  p.add_argument("--export", default=None, metavar="DIR", help="write DIR/<task>.xml per task")
  p.add_argument("--no-scene", action="store_true", help="export without the scene layer "
                 "(tables, shelf: as datasets are generated)")
  a = p.parse_args(argv)
  valid = list_tasks()  # (imports the task plugins)
  names = valid if a.task == "all" else [t.strip() for t in a.task.split(",") if t.strip()]
  bad = [t for t in names if t not in valid]
  if bad or not names:
    p.error(f"unknown task(s) {bad or a.task!r}; valid: {', '.join(valid)}")
  from jaxconn import scenes  # pylint: disable=g-import-not-at-top
  print("| task | robot | object | n | m | manifold dim | feature dim | scenes | description |")
  print("|---|---|---|---|---|---|---|---|---|")
  for name in names:
    t = get_task(name)
    d = t.definition
    arms = f" x{len(d.arms)}" if d.robot == "panda" else ""
    print(f"| {name} | {_robot_name(d)}{arms} | {_object_name(d.obj)} | {t.n} | {t.m} | {t.manifold_dim} | {t.feature_dim} | "
          f"{'yes' if name in scenes.SCENE_SPECS else 'no'} | {d.description} |")
    if a.export:
      os.makedirs(a.export, exist_ok=True)
      path = t.export_xml(os.path.join(a.export, f"{name}.xml"),
                          layers=("mount",) if a.no_scene else ("mount", "scene"))
      print(f"  -> {path}", file=sys.stderr)


if __name__ == "__main__":
  from jaxconn.tasks import main as _main  # pylint: disable=g-import-not-at-top (plugins register there)
  _main(sys.argv[1:])
