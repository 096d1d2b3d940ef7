"""Seeded benchmark scenes: obstacles, start / goal object poses and their IK candidate sets.

``python -m jaxconn.scenes --task dual_fixed --num 100 --seed 0 --out results/scenes``
(``--min-candidates K``: a scene needs K candidates per side instead of the spec's)

A scene (SPEC.md, "Benchmark protocol") is the task's fixed scene geometry (mount + shelf /
tables / low boxes) plus `tasks.NUM_OBSTACLES` = 3 random axis-aligned boxes, a start and a
goal pose of the held object, and for each of them the candidate set: the distinct IK
solutions from ``attempts`` random seeds (default 100, `ik.solve_pose`) that lie within the
joint limits, satisfy the constraint (residual < 1e-4), pass the orientation side check and
are free of self- and scene collisions with a margin of `MARGIN` IN THAT SCENE (the
planner's 5 mm, so `jaxconn.bench` can plan every stored candidate).

Sampling (all ranges are `SCENE_SPECS`, per task):
- ``places``: pose ranges of the held object. Start and goal are two DIFFERENT places drawn
  uniformly (either direction), then a pose uniformly in each: position in the box
  [lo, hi], yaw about world z in ``yaw`` (applied on the left of ``base_mat``) and roll /
  pitch within +-``tilt`` (0 for the *_fixed tasks and for the cup: the constraint demands
  a level tray / upright cup, so only yaw varies).
  * ``fixed_orientation``: the cup stands (its centre 0.09-0.12 m above the board) on one of
    the three lowest shelf boards (z = 0.01, 0.38, 0.75), x in [0.58, 0.72] (inside the
    0.55-1.05 m deep shelf), |y| <= 0.22, approached from the robot (tool z = world +x) with
    yaw +-0.4 rad; start and goal on different boards.
  * ``dual`` / ``dual_fixed``: the tray over the right table (y in [-0.48, -0.28]) or the
    left table (y in [0.28, 0.48]), x in [0.40, 0.60], z in [0.72, 0.95] (table top at
    0.60), yaw +-0.4; ``dual`` adds +-0.2 rad roll / pitch.
  * ``triple``: the chair (seat centre; legs reach 0.265 m below it) held by all three arms,
    clear of the four low boxes (tops at z = 1.165): a "high" place with the legs above the
    boxes, x in [0.50, 0.62], y in [0.02, 0.10], z in [1.45, 1.50], yaw +-0.25, tilt +-0.1
    (the -y side of it is mostly out of reach), and a "far" place with the seat low and the
    legs beside / in front of the boxes, x in [0.69, 0.75], y in [-0.04, 0.01], z in
    [1.33, 1.40], yaw +-0.1, tilt +-0.05 (larger yaw / tilt swings a leg into a box). Checked
    with 16 poses and 16 IK restarts each in the fixed scene: 13 / 16 (high) and 10 / 16 (far)
    poses clear and with >= 2 candidates; a seat nearer the arms (x < 0.4, where the legs
    would clear the boxes) is out of the third arm's reach.
  * ``tocabi_dual`` / ``tocabi_dual_fixed``: the tray over Tocabi's right table
    (y in [-0.40, -0.22], z in [0.92, 1.10]) or the left table (y in [0.20, 0.30],
    z in [1.00, 1.12]; the left side reaches less far out with this tray grasp), x in
    [0.35, 0.55] (table tops at z = 0.825), yaw +-0.3; ``tocabi_dual`` adds +-0.15 rad tilt.
- ``obstacles``: three boxes, each with its centre uniform in [lo, hi] relative to an anchor
  (``world`` origin, or the sampled ``start`` / ``goal`` object position) and half sizes
  uniform in [half_lo, half_hi]. One box stands between the two places (it splits paths
  and the arm configurations that reach around it); one sits near the start and one near
  the goal (above / beside the object: they rule out some elbow postures there and leave
  others, so the candidate sets are split into reachable and blocked homotopy classes).
  ``triple`` cannot put a box between the places without blocking the chair itself: its
  "between" box stands in the right arm's elbow-out region (x in [0.10, 0.40], y in
  [-0.65, -0.45], z in [1.45, 1.75], beside the path from the high to the far place), and
  the start / goal boxes sit where the third arm's elbow is (object + x in [0.45, 0.70],
  y in [0.20, 0.45], z in [-0.05, 0.20], half sizes 0.03-0.06).
- Rejection: a scene is rejected and resampled when the held object at the start or goal
  pose is closer than `OBJECT_CLEARANCE` to any box (fixed scene or obstacle) — then every
  candidate would collide — or when either side has fewer than the spec's ``min_candidates``
  candidates (`MIN_CANDIDATES` = 2 unless the task's spec asks for more: ``tocabi_dual``
  needs 10 since its v3 file. On its v2 scenes, made with 2, Joint- and Feature-Space failed
  mostly where a side kept few of its 100 IK attempts: such a pose is walled in by the boxes
  and its few candidates often connect to nothing on the other side; see
  results/cpu_v3_td/README.md and results/cpu_k10_td/README.md).
  Attempt j of scene i uses the key ``fold_in(fold_in(PRNGKey(seed), i), j)``, so scene i
  depends only on (task, seed, i, attempts, min_candidates) and not on how many scenes are
  generated (its candidates also on which scenes share its IK batch).

Storage: one compressed ``<task>.npz`` per task (written atomically) with ``obstacles``
(S, 3, 2, 3) float64 [centre, half size], ``start_pos`` / ``goal_pos`` (S, 3) and
``start_mat`` / ``goal_mat`` (S, 3, 3) float64, ``start_q`` / ``goal_q`` (S, K, n) float32
zero-padded with ``start_mask`` / ``goal_mask`` (S, K) bool (K = the largest candidate set
in the file), ``tries`` (S,) int (attempts used per scene) and scalar metadata ``task``,
``seed``, ``attempts``, ``max_iters``, ``margin``, ``format_version``, ``version`` (jaxconn),
``task_fingerprint`` (`Task.fingerprint` at generation: `load_scenes` refuses a file made for an
earlier definition of the task; files without it, such as the packaged ones, are not checked).
A ``<task>.json`` summary (timing, candidate statistics, versions) is written next to it.

The files of seed 0 (100 scenes per task) ship with the package under
``jaxconn/data_files/scenes/`` (`PACKAGED_DIR`, package data in pyproject.toml); `load_scenes`
reads them by default. The CLI writes wherever ``--out`` says (``results/scenes`` for a
benchmark run's own copy; ``--out jaxconn/data_files/scenes`` refreshes the packaged files).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import os
import pathlib
import sys
import time
from typing import Sequence

import jax
import jax.numpy as jnp
import numpy as np

from jaxconn._io import atomic_write
from jaxconn import collision as col
from jaxconn import data as data_lib
from jaxconn import ik as ik_lib
from jaxconn import kinematics as kin
from jaxconn import tasks as tasks_lib
from jaxconn.planning import tasks as _ptasks

FORMAT_VERSION = 1
MIN_CANDIDATES = 2       # per side; fewer -> the scene is resampled
# Collision margin (m) of the candidates: the planner's own (planning.tasks.DEFAULT_MARGIN), so
# that every stored candidate passes its start / goal check. (Until session 10 it was 1 mm: in
# 5-8 of the 100 scenes per task every candidate of one side sat 1-5 mm from a box, so those
# scenes had nothing to plan.)
MARGIN = _ptasks.DEFAULT_MARGIN
OBJECT_CLEARANCE = 0.02  # held object at start / goal vs any box (m)
MAX_TRIES = 200          # attempts per scene before giving up with an error
BATCH_SCENES = 8         # scenes per jitted IK call (2 poses each)
PACKAGED_DIR = pathlib.Path(__file__).resolve().parent / "data_files" / "scenes"

_ANCHORS = ("world", "start", "goal")


@dataclasses.dataclass(frozen=True)
class PoseRange:
  """Object poses: position uniform in [lo, hi], yaw in `yaw`, roll / pitch in +-tilt (rad)."""
  lo: tuple
  hi: tuple
  yaw: tuple = (-0.4, 0.4)
  tilt: float = 0.0


@dataclasses.dataclass(frozen=True)
class BoxRange:
  """Obstacle box: centre = anchor + uniform [lo, hi], half size uniform [half_lo, half_hi]."""
  anchor: str  # 'world', 'start' or 'goal'
  lo: tuple
  hi: tuple
  half_lo: tuple
  half_hi: tuple


@dataclasses.dataclass(frozen=True)
class SceneSpec:
  places: tuple      # PoseRange, >= 2; start and goal are two different ones
  obstacles: tuple   # NUM_OBSTACLES BoxRange
  base_mat: tuple = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))  # object frame at yaw 0
  max_iters: int = 100  # IK iterations per seed (every seed runs them all under vmap: the cost)
  # Candidates a scene needs on each side (>= MIN_CANDIDATES). A pose where few of the IK
  # attempts survive the scene's boxes is mostly walled in, and its few candidates often lie in
  # pockets that connect to nothing on the other side (measured on tocabi_dual in session 39:
  # results/cpu_v3_td/README.md; its >= 10 variant: results/scenes_td_k10, results/cpu_k10_td).
  min_candidates: int = MIN_CANDIDATES


# Cup upright (tool x = world z) and approached from the robot (tool z = world +x).
_CUP_FORWARD = ((0.0, 0.0, 1.0), (0.0, -1.0, 0.0), (1.0, 0.0, 0.0))


def _cup_on_board(top: float) -> PoseRange:
  return PoseRange((0.58, -0.22, top + 0.09), (0.72, 0.22, top + 0.12), (-0.4, 0.4))


def _dual(tilt: float, max_iters: int = 100) -> SceneSpec:
  return SceneSpec(
      places=(PoseRange((0.40, -0.48, 0.72), (0.60, -0.28, 0.95), (-0.4, 0.4), tilt),
              PoseRange((0.40, 0.28, 0.72), (0.60, 0.48, 0.95), (-0.4, 0.4), tilt)),
      obstacles=(BoxRange("world", (0.35, -0.10, 0.75), (0.70, 0.10, 1.20), (0.03, 0.02, 0.05), (0.10, 0.06, 0.15)),
                 BoxRange("start", (-0.15, -0.20, 0.20), (0.15, 0.20, 0.35), (0.03, 0.03, 0.02), (0.08, 0.08, 0.06)),
                 BoxRange("goal", (-0.15, -0.20, 0.20), (0.15, 0.20, 0.35), (0.03, 0.03, 0.02), (0.08, 0.08, 0.06))),
      max_iters=max_iters)


def _tocabi(tilt: float, min_candidates: int = MIN_CANDIDATES) -> SceneSpec:
  return SceneSpec(
      places=(PoseRange((0.35, -0.40, 0.92), (0.55, -0.22, 1.10), (-0.3, 0.3), tilt),
              PoseRange((0.35, 0.20, 1.00), (0.55, 0.30, 1.12), (-0.3, 0.3), tilt)),
      obstacles=(BoxRange("world", (0.35, -0.06, 0.95), (0.65, 0.06, 1.30), (0.03, 0.02, 0.05), (0.08, 0.05, 0.12)),
                 BoxRange("start", (-0.10, -0.20, 0.18), (0.15, 0.20, 0.30), (0.03, 0.03, 0.02), (0.07, 0.07, 0.05)),
                 BoxRange("goal", (-0.10, -0.20, 0.18), (0.15, 0.20, 0.30), (0.03, 0.03, 0.02), (0.07, 0.07, 0.05))),
      min_candidates=min_candidates)


SCENE_SPECS = {
    "fixed_orientation": SceneSpec(
        places=tuple(_cup_on_board(top) for top in (0.02, 0.39, 0.76)),
        obstacles=(BoxRange("world", (0.30, -0.35, 0.25), (0.48, 0.35, 1.00), (0.02, 0.02, 0.03), (0.05, 0.08, 0.10)),
                   BoxRange("start", (0.00, -0.20, -0.04), (0.20, 0.20, 0.04), (0.02, 0.02, 0.03), (0.05, 0.05, 0.06)),
                   BoxRange("goal", (0.00, -0.20, -0.04), (0.20, 0.20, 0.04), (0.02, 0.02, 0.03), (0.05, 0.05, 0.06))),
        base_mat=_CUP_FORWARD, max_iters=150),
    "dual": _dual(0.2),
    "dual_fixed": _dual(0.0, max_iters=150),  # 150 as in the packaged file (the others: 100, cheaper)
    "triple": SceneSpec(
        places=(PoseRange((0.50, 0.02, 1.45), (0.62, 0.10, 1.50), (-0.25, 0.25), 0.1),  # high: legs over the low boxes
                PoseRange((0.69, -0.04, 1.33), (0.75, 0.01, 1.40), (-0.1, 0.1), 0.05)),   # far: legs beside them
        obstacles=(BoxRange("world", (0.10, -0.65, 1.45), (0.40, -0.45, 1.75), (0.03, 0.03, 0.05), (0.08, 0.06, 0.12)),
                   BoxRange("start", (0.45, 0.20, -0.05), (0.70, 0.45, 0.20), (0.03, 0.03, 0.03), (0.06, 0.06, 0.06)),
                   BoxRange("goal", (0.45, 0.20, -0.05), (0.70, 0.45, 0.20), (0.03, 0.03, 0.03), (0.06, 0.06, 0.06)))),
    # >= 10 candidates per side since the v3 file (session 40; v2, with 2: results/scenes_v2/)
    "tocabi_dual": _tocabi(0.15, min_candidates=10),
    "tocabi_dual_fixed": _tocabi(0.0),
}


def check_scene_spec(spec: SceneSpec, task_name: str = "?") -> None:
  """Raises ValueError naming the first unusable range of `spec` (for `register_task`)."""
  where = f"scene spec of task {task_name!r}"
  if len(spec.places) < 2 or not all(isinstance(r, PoseRange) for r in spec.places):
    raise ValueError(f"{where}: places must hold at least two PoseRange (start and goal are "
                     "drawn from two different ones)")
  for k, r in enumerate(spec.places):
    tasks_lib._check_pose_range(r, f"{where}: places[{k}]")
  if len(spec.obstacles) != tasks_lib.NUM_OBSTACLES or not all(isinstance(b, BoxRange) for b in spec.obstacles):
    raise ValueError(f"{where}: obstacles must hold exactly {tasks_lib.NUM_OBSTACLES} BoxRange")
  for k, b in enumerate(spec.obstacles):
    if b.anchor not in _ANCHORS:
      raise ValueError(f"{where}: obstacles[{k}].anchor {b.anchor!r} is not one of {', '.join(_ANCHORS)}")
    vec = lambda x, what: tasks_lib._vec(x, 3, f"{where}: obstacles[{k}].{what}")  # noqa: E731
    lo, hi, hlo, hhi = vec(b.lo, "lo"), vec(b.hi, "hi"), vec(b.half_lo, "half_lo"), vec(b.half_hi, "half_hi")
    if np.any(lo > hi) or np.any(hlo <= 0) or np.any(hlo > hhi):
      raise ValueError(f"{where}: obstacles[{k}] needs lo <= hi and 0 < half_lo <= half_hi")
  tasks_lib._check_rotation(spec.base_mat, f"{where}: base_mat")
  if not (isinstance(spec.max_iters, int) and spec.max_iters >= 1):
    raise ValueError(f"{where}: max_iters must be a positive int, got {spec.max_iters!r}")
  if not (isinstance(spec.min_candidates, int) and spec.min_candidates >= MIN_CANDIDATES):
    raise ValueError(f"{where}: min_candidates must be an int >= {MIN_CANDIDATES} (candidates per side "
                     f"a scene needs), got {spec.min_candidates!r}")


# ---------------------------------------------------------------------------------------
def _float32_within(q: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
  """float32 copy of q inside the float64 limits (a limit's nearest float32 may lie outside)."""
  lo, hi = lower.astype(np.float32), upper.astype(np.float32)
  lo = np.where(lo < lower, np.nextafter(lo, np.float32(np.inf)), lo)
  hi = np.where(hi > upper, np.nextafter(hi, np.float32(-np.inf)), hi)
  return np.clip(np.asarray(q, np.float32), lo, hi)


def _orthonormal(r: np.ndarray) -> np.ndarray:
  """Nearest rotations (..., 3, 3) in float64 (the sampler works in float32)."""
  u, _, vt = np.linalg.svd(r)
  return u @ vt


def _rot(yaw, pitch, roll):
  """Rz(yaw) Ry(pitch) Rx(roll) (3, 3)."""
  cz, sz, cy, sy, cx, sx = (jnp.cos(yaw), jnp.sin(yaw), jnp.cos(pitch), jnp.sin(pitch), jnp.cos(roll),
                            jnp.sin(roll))
  return jnp.array([[cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
                    [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
                    [-sy, cy * sx, cy * cx]])


def _object_geoms(task):
  """Held-object primitives in the object frame -> (capsules, boxes) of (pos, mat, size) arrays."""
  m = task.model
  body = m.site_bodyid[task.object_site]
  site_p, site_m = m.site_pos[task.object_site], kin.quat_to_mat_np(m.site_quat[task.object_site])
  caps, boxes = [], []
  for g in np.nonzero(m.geom_bodyid == body)[0]:
    p = site_m.T @ (m.geom_pos[g] - site_p)
    r = site_m.T @ kin.quat_to_mat_np(m.geom_quat[g])
    if m.geom_type[g] == 6:  # mjGEOM_BOX
      boxes.append((p, r, m.geom_size[g].copy()))
    else:  # capsule (or sphere): radius, half length
      caps.append((p, r, np.array([m.geom_size[g][0], m.geom_size[g][1] if m.geom_type[g] == 3 else 0.0, 0.0])))
  stack = lambda xs: tuple(np.array([x[k] for x in xs]).reshape((-1,) + ((3,) if k != 1 else (3, 3)))  # noqa: E731
                           for k in range(3))
  return stack(caps), stack(boxes)


def _object_clearance(geoms, obj_pos, obj_mat, boxes, active):
  """Minimum signed distance of the held object at (obj_pos, obj_mat) to the active boxes."""
  (cp, cm, cs), (bp, bm, bs) = geoms
  d = jnp.inf
  if len(cp):
    wp = obj_pos + jnp.einsum("ij,kj->ki", obj_mat, cp)
    wm = jnp.einsum("ij,kjl->kil", obj_mat, cm)
    p0, p1 = col.capsule_segment(wp, wm, jnp.asarray(cs[:, 1]))
    dd = col.capsules_to_aabbs(p0, p1, jnp.asarray(cs[:, 0]), boxes)
    d = jnp.minimum(d, jnp.min(jnp.where(active[None], dd, jnp.inf)))
  if len(bp):
    wp = obj_pos + jnp.einsum("ij,kj->ki", obj_mat, bp)
    wm = jnp.einsum("ij,kjl->kil", obj_mat, bm)
    dd = col.boxes_to_aabbs(wp, wm, jnp.asarray(bs), boxes)
    d = jnp.minimum(d, jnp.min(jnp.where(active[None], dd, jnp.inf)))
  return d


def _spec_arrays(spec: SceneSpec):
  pl = spec.places
  obs = spec.obstacles
  if len(pl) < 2 or len(obs) != tasks_lib.NUM_OBSTACLES:
    raise ValueError(f"a scene spec needs >= 2 places and {tasks_lib.NUM_OBSTACLES} obstacle ranges")
  return dict(
      lo=np.array([p.lo for p in pl]), hi=np.array([p.hi for p in pl]), yaw=np.array([p.yaw for p in pl]),
      tilt=np.array([p.tilt for p in pl]), base=np.array(spec.base_mat),
      anchor=np.array([_ANCHORS.index(b.anchor) for b in obs]), olo=np.array([b.lo for b in obs]),
      ohi=np.array([b.hi for b in obs]), hlo=np.array([b.half_lo for b in obs]),
      hhi=np.array([b.half_hi for b in obs]))


@functools.lru_cache(maxsize=None)
def _make_sampler(task, spec: SceneSpec):
  """Jitted key -> (obstacles (3, 2, 3), start pos, mat, goal pos, mat, clearance, IK keys (2,))."""
  a = {k: jnp.asarray(v) for k, v in _spec_arrays(spec).items()}
  num_places = len(spec.places)
  geoms = _object_geoms(task)
  fixed_boxes, fixed_active = task.scene_boxes(None)
  n_fixed = len(task.boxes)

  def pose(key, g):
    k1, k2, k3 = jax.random.split(key, 3)
    p = jax.random.uniform(k1, (3,), minval=a["lo"][g], maxval=a["hi"][g])
    yaw = jax.random.uniform(k2, (), minval=a["yaw"][g, 0], maxval=a["yaw"][g, 1])
    rp = jax.random.uniform(k3, (2,), minval=-a["tilt"][g], maxval=a["tilt"][g])
    return p, _rot(yaw, rp[0], rp[1]) @ a["base"]

  def sample(key):
    kp, ks, kg, ko, kh, kik = jax.random.split(key, 6)
    gs = jax.random.randint(kp, (), 0, num_places)
    gg = (gs + jax.random.randint(jax.random.fold_in(kp, 1), (), 1, num_places)) % num_places
    sp, sm = pose(ks, gs)
    gp, gm = pose(kg, gg)
    anchors = jnp.stack([jnp.zeros(3), sp, gp])[a["anchor"]]
    centre = anchors + jax.random.uniform(ko, (tasks_lib.NUM_OBSTACLES, 3), minval=a["olo"], maxval=a["ohi"])
    half = jax.random.uniform(kh, (tasks_lib.NUM_OBSTACLES, 3), minval=a["hlo"], maxval=a["hhi"])
    obstacles = jnp.stack([centre, half], axis=1)
    boxes = jnp.asarray(fixed_boxes).at[n_fixed:].set(obstacles)
    active = jnp.asarray(fixed_active).at[n_fixed:].set(True)
    clear = jnp.minimum(_object_clearance(geoms, sp, sm, boxes, active),
                        _object_clearance(geoms, gp, gm, boxes, active))
    return obstacles, sp, sm, gp, gm, clear, jax.random.split(kik)

  with jax.default_matmul_precision("highest"):
    return jax.jit(sample)


@functools.lru_cache(maxsize=None)
def _make_ik(task, attempts: int, max_iters: int):
  """Jitted IK over P poses, each in its own scene: keys (P,), pos (P, 3), mat (P, 3, 3),
  boxes (P, S, 2, 3), active (P, S) -> q (P, R, n), keep (P, R)."""

  def one(key, p, m, boxes, active):
    q, keep, _ = ik_lib.solve_pose(task, key, p, m, restarts=attempts, max_keep=attempts, boxes=boxes,
                                   active=active, max_iters=max_iters, margin=MARGIN)
    return q, keep

  return jax.jit(jax.vmap(one))


# ---------------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True, eq=False)
class Scenes:
  """The benchmark scenes of one task (S scenes; K = padded candidate-set size; n = task.n)."""
  task_name: str
  obstacles: np.ndarray    # (S, 3, 2, 3) float64 [centre, half size]
  start_pos: np.ndarray    # (S, 3) float64, object frame
  start_mat: np.ndarray    # (S, 3, 3)
  goal_pos: np.ndarray     # (S, 3)
  goal_mat: np.ndarray     # (S, 3, 3)
  start_q: np.ndarray      # (S, K, n) float32, zero-padded
  start_mask: np.ndarray   # (S, K) bool
  goal_q: np.ndarray       # (S, K, n) float32
  goal_mask: np.ndarray    # (S, K) bool
  tries: np.ndarray        # (S,) int: attempts (scene draws) used per scene
  seed: int = 0
  attempts: int = 100      # IK seeds per pose
  max_iters: int = 150
  margin: float = MARGIN
  version: str = ""
  path: str | None = None  # the file it was loaded from
  task_fingerprint: str = ""  # `Task.fingerprint` of the task the candidates were solved for

  def __len__(self) -> int:
    return int(self.obstacles.shape[0])

  @property
  def task(self):
    return tasks_lib.get_task(self.task_name)

  def obstacles_for(self, i: int) -> np.ndarray:
    """Obstacles (3, 2, 3) [centre, half size] of scene i (for `Task.scene_boxes`)."""
    return self.obstacles[i]

  def boxes_for(self, i: int, layers: Sequence[str] = ("mount", "scene")):
    """Collision boxes of scene i -> (boxes (B, 2, 3), active (B,)) as `Task.scene_boxes`."""
    return self.task.scene_boxes(self.obstacles[i], layers)

  def start_candidates(self, i: int) -> np.ndarray:
    """Start candidates (k_s, n) float32 of scene i."""
    return self.start_q[i][self.start_mask[i]]

  def goal_candidates(self, i: int) -> np.ndarray:
    """Goal candidates (k_g, n) float32 of scene i."""
    return self.goal_q[i][self.goal_mask[i]]

  def fingerprint(self) -> str:
    """sha256 (first 16 hex digits) of the scene arrays and the task: benchmark records carry
    it, so a record is never resumed on other scenes."""
    import hashlib
    h = hashlib.sha256(self.task_name.encode())
    for k, a in sorted(self.arrays().items()):
      a = np.ascontiguousarray(a)
      h.update(f"{k}{a.dtype}{a.shape}".encode())
      h.update(a.tobytes())
    return h.hexdigest()[:16]

  def num_candidates(self) -> np.ndarray:
    """(S, 2) int: [start, goal] candidate counts per scene."""
    return np.stack([self.start_mask.sum(1), self.goal_mask.sum(1)], axis=1)

  def export_xml(self, i: int, path: str | os.PathLike, layers: Sequence[str] = ("mount", "scene"),
                 *, shared_base: bool = False) -> str:
    """Writes the MJCF of scene i (fixed geometry + its obstacles; ``shared_base``: see
    ``Task.export_xml``); returns the path."""
    return self.task.export_xml(path, obstacles=self.obstacles[i], layers=layers, shared_base=shared_base)

  def arrays(self) -> dict:
    return dict(obstacles=self.obstacles, start_pos=self.start_pos, start_mat=self.start_mat,
                goal_pos=self.goal_pos, goal_mat=self.goal_mat, start_q=self.start_q, start_mask=self.start_mask,
                goal_q=self.goal_q, goal_mask=self.goal_mask, tries=self.tries)

  def save(self, path: str | os.PathLike) -> pathlib.Path:
    """Writes the compressed ``.npz`` atomically (temp file + os.replace); returns the path."""
    return atomic_write(path, lambda f: np.savez_compressed(
        f, task=np.array(self.task_name), seed=np.array(self.seed),
        attempts=np.array(self.attempts), max_iters=np.array(self.max_iters),
        margin=np.array(self.margin), format_version=np.array(FORMAT_VERSION),
        version=np.array(self.version), task_fingerprint=np.array(self.task_fingerprint),
        **self.arrays()), mode="wb")


def scenes_path(task_name: str, path: str | os.PathLike | None = None) -> pathlib.Path:
  """The file for `task_name`: `path` itself if it is a file name, else ``<dir>/<task>.npz``."""
  if path is None:
    return PACKAGED_DIR / f"{task_name}.npz"
  path = pathlib.Path(path)
  return path if path.suffix == ".npz" else path / f"{task_name}.npz"


def _regen_hint(task_name: str, path: pathlib.Path) -> str:
  return (f"regenerate it with `python -m jaxconn.scenes --task {task_name} --num 100 --seed 0 "
          f"--out {path.parent}`")


def load_scenes(task_name: str, path: str | os.PathLike | None = None) -> Scenes:
  """Loads the scenes of `task_name` from `path` (a ``.npz`` or a folder; default the packaged
  files in `PACKAGED_DIR`); validates the format and every array's shape."""
  task = tasks_lib.get_task(task_name)
  f = scenes_path(task_name, path)
  if not f.exists():
    raise FileNotFoundError(f"scene file {f} not found; {_regen_hint(task_name, f)}")
  try:
    with np.load(f, allow_pickle=False) as z:
      d = {k: z[k] for k in z.files}
  except Exception as e:
    raise ValueError(f"scene file {f} is corrupt ({type(e).__name__}: {e}); {_regen_hint(task_name, f)}") from e

  def bad(msg):
    return ValueError(f"scene file {f} is invalid: {msg}; {_regen_hint(task_name, f)}")

  need = ("task", "seed", "attempts", "format_version", "obstacles", "start_pos", "start_mat", "goal_pos",
          "goal_mat", "start_q", "start_mask", "goal_q", "goal_mask")
  missing = [k for k in need if k not in d]
  if missing:
    raise bad(f"missing arrays {', '.join(missing)}")
  if int(d["format_version"]) != FORMAT_VERSION:
    raise bad(f"format_version {int(d['format_version'])}, this jaxconn reads {FORMAT_VERSION}")
  if str(d["task"]) != task_name:
    raise bad(f"it holds task {str(d['task'])!r}, not {task_name!r}")
  s = d["obstacles"].shape[0]
  k = d["start_q"].shape[1] if d["start_q"].ndim == 3 else -1
  shapes = dict(obstacles=(s, tasks_lib.NUM_OBSTACLES, 2, 3), start_pos=(s, 3), start_mat=(s, 3, 3),
                goal_pos=(s, 3), goal_mat=(s, 3, 3), start_q=(s, k, task.n), start_mask=(s, k),
                goal_q=(s, k, task.n), goal_mask=(s, k))
  for name, shape in shapes.items():
    if d[name].shape != shape:
      raise bad(f"{name} has shape {d[name].shape}, expected {shape} (n = {task.n})")
  for name in ("start_mask", "goal_mask"):
    if d[name].dtype != bool:
      raise bad(f"{name} has dtype {d[name].dtype}, expected bool")
  for name in ("obstacles", "start_pos", "start_mat", "goal_pos", "goal_mat", "start_q", "goal_q"):
    if not np.all(np.isfinite(d[name])):
      raise bad(f"{name} contains NaN or inf")
  made_for = str(d.get("task_fingerprint", ""))
  if made_for and made_for != task.fingerprint:
    raise bad(f"its candidates were solved for an earlier definition of task {task_name!r} (task "
              f"fingerprint {made_for}, now {task.fingerprint}): their IK solutions and collision "
              "checks no longer hold")
  tries = d.get("tries", np.ones(s, int))
  return Scenes(task_name, d["obstacles"], d["start_pos"], d["start_mat"], d["goal_pos"], d["goal_mat"],
                d["start_q"], d["start_mask"], d["goal_q"], d["goal_mask"], tries, seed=int(d["seed"]),
                attempts=int(d["attempts"]), max_iters=int(d.get("max_iters", 0)),
                margin=float(d.get("margin", MARGIN)), version=str(d.get("version", "")), path=str(f),
                task_fingerprint=made_for)


# ---------------------------------------------------------------------------------------
def generate_scenes(task_name: str, num: int = 100, seed: int = 0, attempts: int = 100, progress: bool = True,
                    *, max_iters: int | None = None, max_tries: int = MAX_TRIES,
                    batch_scenes: int = BATCH_SCENES, stats: dict | None = None,
                    min_candidates: int | None = None) -> Scenes:
  """Generates `num` scenes of `task_name` (module docstring); deterministic in (task, seed, i,
  attempts, max_iters, batch_scenes, min_candidates). `stats`, if given, receives counters and
  timings. `min_candidates` overrides the spec's (candidates a scene needs per side)."""
  import jaxconn
  task = tasks_lib.get_task(task_name)
  spec = SCENE_SPECS.get(task_name)
  if spec is None:
    raise ValueError(f"task {task_name!r} has no scene spec (where start / goal poses and obstacles "
                     "go); register it with jaxconn.tasks.register_task(definition, scene_spec=SceneSpec(...))")
  max_iters = int(spec.max_iters if max_iters is None else max_iters)
  need = int(spec.min_candidates if min_candidates is None else min_candidates)
  if need < MIN_CANDIDATES:
    raise ValueError(f"min_candidates must be >= {MIN_CANDIDATES}, got {need}")
  if num < 1 or attempts < need:
    raise ValueError(f"need num >= 1 and attempts >= {need} (min_candidates: a scene needs that many per side); "
                     f"got num={num}, attempts={attempts}")
  t0 = time.time()
  sample = _make_sampler(task, spec)
  solve = _make_ik(task, attempts, max_iters)
  fixed_boxes, fixed_active = task.scene_boxes(None)
  n_fixed = len(task.boxes)
  base = jax.random.PRNGKey(seed)
  tries = np.zeros(num, int)
  out = [None] * num
  pending = list(range(num))
  counts = dict(clearance_rejects=0, ik_rejects=0, ik_calls=0)
  from tqdm.auto import tqdm
  bar = tqdm(total=num, desc=f"{task_name} scenes", unit="scene", disable=not progress)

  def draw(i):
    while True:
      if tries[i] >= max_tries:
        raise RuntimeError(f"{task_name}: scene {i} found no valid draw in {max_tries} attempts "
                           f"({counts['clearance_rejects']} draws had the held object within {OBJECT_CLEARANCE} m "
                           f"of a box, {counts['ik_rejects']} had < {need} IK candidates on a side); "
                           "widen the pose ranges or shrink the obstacles in jaxconn.scenes.SCENE_SPECS")
      key = jax.random.fold_in(jax.random.fold_in(base, i), int(tries[i]))
      s = jax.device_get(sample(key))
      if float(s[5]) >= OBJECT_CLEARANCE:
        return s
      counts["clearance_rejects"] += 1
      tries[i] += 1

  while pending:
    batch, pending = pending[:batch_scenes], pending[batch_scenes:]
    draws = [draw(i) for i in batch]
    pad = draws + [draws[-1]] * (batch_scenes - len(draws))
    boxes = np.repeat(fixed_boxes[None], batch_scenes, 0)
    boxes[:, n_fixed:] = np.stack([x[0] for x in pad])
    active = np.repeat(fixed_active[None], batch_scenes, 0)
    active[:, n_fixed:] = True
    pos = np.stack([x[k] for x in pad for k in (1, 3)]).astype(np.float32)
    mat = np.stack([x[k] for x in pad for k in (2, 4)]).astype(np.float32)
    keys = np.stack([x[6][j] for x in pad for j in (0, 1)])
    q, keep = jax.device_get(solve(keys, pos, mat, np.repeat(boxes, 2, 0).astype(np.float32),
                                   np.repeat(active, 2, 0)))
    counts["ik_calls"] += 1
    retry = []
    for b, i in enumerate(batch):
      ks, kg = keep[2 * b], keep[2 * b + 1]
      if ks.sum() >= need and kg.sum() >= need:
        out[i] = (draws[b], q[2 * b][ks], q[2 * b + 1][kg])
        tries[i] += 1
        bar.update(1)
      else:
        counts["ik_rejects"] += 1
        tries[i] += 1
        retry.append(i)
    pending = retry + pending
  bar.close()

  kmax = max(max(len(o[1]), len(o[2])) for o in out)

  def pack(side):
    qs = np.zeros((num, kmax, task.n), np.float32)
    mask = np.zeros((num, kmax), bool)
    for i, o in enumerate(out):
      c = o[side]
      qs[i, :len(c)] = _float32_within(c, task.lower, task.upper)
      mask[i, :len(c)] = True
    return qs, mask

  sq, sm = pack(1)
  gq, gm = pack(2)
  f64 = lambda k: np.stack([np.asarray(o[0][k], np.float64) for o in out])  # noqa: E731
  scenes = Scenes(task_name, f64(0), f64(1), _orthonormal(f64(2)), f64(3), _orthonormal(f64(4)), sq, sm, gq, gm, tries.copy(), seed=int(seed),
                  attempts=int(attempts), max_iters=max_iters, margin=MARGIN, version=jaxconn.__version__,
                  task_fingerprint=task.fingerprint)
  if stats is not None:
    nc = scenes.num_candidates()
    stats.update(counts, required_candidates=need, seconds=time.time() - t0, draws=int(tries.sum()),
                 rejection_rate=float(1 - num / tries.sum()), mean_start=float(nc[:, 0].mean()),
                 mean_goal=float(nc[:, 1].mean()), min_candidates=int(nc.min()), max_candidates=int(nc.max()))
  return scenes


def main(argv=None) -> None:
  import argparse
  p = argparse.ArgumentParser(prog="python -m jaxconn.scenes", description=__doc__.split("\n")[0])
  p.add_argument("--task", required=True, help=f"task name or 'all' ({', '.join(tasks_lib.list_tasks())})")
  p.add_argument("--num", type=int, default=100)
  p.add_argument("--seed", type=int, default=0)
  p.add_argument("--attempts", type=int, default=None, help="IK seeds per pose (default 100)")
  p.add_argument("--min-candidates", type=int, default=None,
                 help="candidates a scene needs per side (default: the task's SceneSpec, 2 unless raised); "
                      "a scene below it is drawn again")
  p.add_argument("--out", default="results/scenes", help="output folder (<out>/<task>.npz and .json)")
  p.add_argument("--no-progress", action="store_true")
  a = p.parse_args(argv)
  valid = [t for t in tasks_lib.list_tasks() if t in SCENE_SPECS]  # (loads the task plugins)
  names = valid if a.task == "all" else [a.task]
  for name in names:
    if name not in SCENE_SPECS:
      p.error(f"unknown task {name!r} or one without a scene spec; valid tasks: {', '.join(valid)}")
  for name in names:
    stats = {}
    attempts = a.attempts or 100
    try:
      scenes = generate_scenes(name, a.num, a.seed, attempts, progress=not a.no_progress, stats=stats,
                               min_candidates=a.min_candidates)
    except ValueError as e:
      p.error(str(e))
    path = scenes.save(scenes_path(name, a.out))
    summary = dict(task=name, num=a.num, seed=a.seed, attempts=attempts, max_iters=scenes.max_iters,
                   file_bytes=path.stat().st_size, device=str(jax.devices()[0]), versions=data_lib.versions(),
                   **stats)
    data_lib.atomic_write_text(path.with_suffix(".json"), json.dumps(summary, indent=2))
    print(f"[scenes] {name}: {a.num} scenes in {stats['seconds']:.0f} s, candidates per side "
          f"{stats['mean_start']:.1f} / {stats['mean_goal']:.1f} (min {stats['min_candidates']}), "
          f"rejection rate {stats['rejection_rate']:.0%} -> {path}")


if __name__ == "__main__":
  # Run the importable module's main, not this __main__ copy's: task plugins register their
  # scene specs in jaxconn.scenes.SCENE_SPECS.
  from jaxconn.scenes import main as _main  # pylint: disable=g-import-not-at-top
  _main(sys.argv[1:])
