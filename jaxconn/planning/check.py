"""Independent path checker on MuJoCo's C API (float64 NumPy; no JAX, no planner code).

    checker = PathChecker(task, "results/scenes_xml/dual_fixed_3.xml")
    report = checker.check(path, start, goal)   # CheckReport; report.ok, report.problems

The scene is the exported MJCF (``Task.export_xml`` with that scene's
obstacles), loaded fresh, so the check covers the export too. Per waypoint
and per interpolated point:

* constraint, from ``mj_kinematics`` site poses: for each non-reference tool
  ``E = C_i^-1 T_0^-1 T_i`` with ``T`` from ``site_xpos`` / ``site_xmat`` of the
  ``*tcp`` sites (reference first) -> [translation(E), rotation vector of
  R_E] (``mju_mat2Quat`` + ``mju_quat2Vel``); for fixed-orientation tasks the
  pinned axis of the ``object`` site (the cup's axis is its x axis, the tray's
  normal its z axis) -> its world x and y components, plus the side check
  (world z component > 0.9). ``|residual|_2 <= tol``.
  The relative grasps ``C_i`` are the task's constants (``Task.rel``).
* joint limits from the model's ``jnt_range``;
* collisions: ``mj_collision`` over the model's explicit pair list (self pairs,
  held object, fixed boxes and obstacles), ``ncon == 0``.

The first and last waypoints must equal the chosen start and goal exactly;
consecutive waypoints are joined by straight segments subdivided so that
checked points are at most ``resolution / 2`` apart (at least the midpoint).
"""

from __future__ import annotations

import dataclasses
import math
import os

import mujoco
import numpy as np

__all__ = ["CheckReport", "PathChecker"]

_MIN_COS = 0.9


@dataclasses.dataclass
class CheckReport:
  """Outcome of ``PathChecker.check``; ``problems`` is empty when ok."""
  ok: bool
  problems: list[str]
  num_points: int           # configurations checked (waypoints + interpolated)
  max_residual: float       # largest |residual|_2 over them
  max_gap: float            # largest 2-norm between consecutive waypoints (rad)
  collisions: int           # checked points with ncon > 0

  def as_dict(self) -> dict:
    return dataclasses.asdict(self)


class PathChecker:
  """Checks paths of ``task`` in one exported scene (MJCF path or MjModel)."""

  def __init__(self, task, scene: str | os.PathLike | mujoco.MjModel, *,
               tol: float = 1e-3, resolution: float = 0.01):
    self.model = (scene if isinstance(scene, mujoco.MjModel)
                  else mujoco.MjModel.from_xml_path(os.fspath(scene)))
    self.data = mujoco.MjData(self.model)
    self.tol, self.resolution = tol, resolution
    names = [task.model.site(int(i)).name for i in task.tool_sites]
    self.tcp = [self.model.site(name).id for name in names]
    self.rel = [(np.asarray(p, np.float64), np.asarray(r, np.float64))
                for p, r in task.rel]
    self.axis = None  # pinned axis of the object site, or None
    if task.definition.fixed_orientation:
      self.axis = int(task.up_axis)
    self.object = self.model.site("object").id
    self.lower = self.model.jnt_range[:, 0].copy()
    self.upper = self.model.jnt_range[:, 1].copy()
    if self.model.nq != task.n:
      raise ValueError(f"scene has nq={self.model.nq}, task {task.name} n={task.n}")

  def _forward(self, q: np.ndarray):
    self.data.qpos[:] = q
    mujoco.mj_kinematics(self.model, self.data)

  def residual(self, q: np.ndarray) -> tuple[np.ndarray, bool]:
    """q (n,) -> (constraint residual (m,) float64, side check passed)."""
    self._forward(q)
    return self._residual()

  def _residual(self) -> tuple[np.ndarray, bool]:
    d = self.data
    pos = d.site_xpos[self.tcp]
    mat = d.site_xmat[self.tcp].reshape(-1, 3, 3)
    out, side = [], True
    for i, (c_pos, c_mat) in enumerate(self.rel, start=1):
      rel_p = mat[0].T @ (pos[i] - pos[0])
      rel_r = mat[0].T @ mat[i]
      e_p, e_r = c_mat.T @ (rel_p - c_pos), c_mat.T @ rel_r
      quat, vec = np.zeros(4), np.zeros(3)
      mujoco.mju_mat2Quat(quat, e_r.reshape(-1))
      mujoco.mju_quat2Vel(vec, quat, 1.0)
      out += [e_p, vec]
    if self.axis is not None:
      axis = d.site_xmat[self.object].reshape(3, 3)[:, self.axis]
      out.append(axis[:2])
      side = bool(axis[2] > _MIN_COS)
    return np.concatenate(out), side

  def collides(self, q: np.ndarray) -> int:
    """q (n,) -> number of contacts (0: collision-free)."""
    self._forward(q)
    mujoco.mj_collision(self.model, self.data)
    return int(self.data.ncon)

  def check(self, path, start=None, goal=None) -> CheckReport:
    """path (L, n) [, start (n,), goal (n,)] -> CheckReport."""
    path = np.asarray(path, np.float64)
    problems = []
    if path.ndim != 2 or path.shape[0] < 1 or path.shape[1] != self.model.nq:
      return CheckReport(False, [f"bad path shape {path.shape}"], 0, math.nan,
                         math.nan, 0)
    for name, want, got in (("start", start, path[0]), ("goal", goal, path[-1])):
      if want is not None and not np.array_equal(
          np.asarray(want, np.float64), got):
        problems.append(f"{name} waypoint differs from the chosen {name} "
                        f"(max |diff| {np.abs(np.asarray(want) - got).max():.3g})")
    gaps = np.linalg.norm(np.diff(path, axis=0), axis=-1)
    points = [path[:1]]
    for a, b, gap in zip(path[:-1], path[1:], gaps):
      k = max(2, math.ceil(2 * gap / self.resolution))
      t = np.arange(1, k + 1)[:, None] / k
      points.append(a + t * (b - a))
    points = np.concatenate(points)
    worst, collisions, first = 0.0, 0, {}
    for k, q in enumerate(points):
      if np.any(q < self.lower) or np.any(q > self.upper):
        first.setdefault("limits", k)
      self._forward(q)
      f, side = self._residual()
      norm = float(np.linalg.norm(f))
      worst = max(worst, norm)
      if not norm <= self.tol:
        first.setdefault("residual", k)
      if not side:
        first.setdefault("side", k)
      mujoco.mj_collision(self.model, self.data)
      if self.data.ncon:
        collisions += 1
        first.setdefault("collision", k)
    what = {"limits": "outside the joint limits",
            "residual": f"constraint residual above {self.tol:g}",
            "side": f"pinned axis not up (z <= {_MIN_COS})",
            "collision": "in collision (mj_collision ncon > 0)"}
    for key, k in first.items():
      problems.append(f"point {k} of {len(points)} {what[key]}")
    return CheckReport(not problems, problems, len(points), worst,
                       float(gaps.max(initial=0.0)), collisions)
