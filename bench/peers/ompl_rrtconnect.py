r"""OMPL peer: the benchmark's queries planned by OMPL's constrained RRTConnect.

    python bench/peers/ompl_rrtconnect.py --task fixed_orientation --scenes 10 \
        --time-limit 60 --out results/cpu_reduced [--strategy random,joint,feature] \
        [--checkpoint runs/{task}] [--callbacks mujoco|jax] [--measure-callbacks]
    python bench/peers/ompl_rrtconnect.py --task triple --scenes 3 --walks 8 --out DIR

Needs the optional extra ``pip install -e ".[peers]"`` (``ompl>=2.0.1``).

Same problems as ``python -m jaxconn.bench``: the task's packaged scenes
(``jaxconn.bench.load_scenes``), the candidates ``planning.tasks.candidate_ok``
accepts, the start / goal pair ``jaxconn.bench.select_pairs`` picks with the same
seed (feature: the ``--checkpoint`` FeatureModel), and the same per-query time
limit. OMPL plans each query alone (one at a time, one CPU thread) with
``ProjectedStateSpace`` + ``ConstrainedSpaceInformation`` + ``RRTConnect``:

* constraint: the task's residual and analytic Jacobian (``Task.constraints``,
  ``jaxconn.constraints``) as an ``ompl.base.Constraint`` subclass; projection
  to ``DEFAULT_TOL / 2`` in at most 50 damped, clipped Newton steps, the iteration of
  ``planning.tasks.task_fns`` (``project`` overridden in Python by ``newton_project``:
  one FK pass per step);
* validity: joint limits, the pinned-axis side check and a collision margin of
  ``DEFAULT_MARGIN`` (MuJoCo pairs with ``pair_margin = margin``: a contact is any
  pair closer than the margin);
* edges: the projected geodesic with ``delta = 0.01`` rad between checked states
  (CBiRRT's ``edge_resolution``), ``lambda = 5`` (CBiRRT's ``lam``); RRTConnect's
  range is OMPL's default (0.2 x the space's extent) unless ``--range``; the
  valid states of an extension join the tree (``addIntermediateStates``).
  OMPL takes one RNG seed per process (``--seed`` + 1), so a run is repeatable
  for the same query order.

Callbacks: ``--callbacks mujoco`` (default) runs FK / site Jacobians /
collisions through MuJoCo's C API on the scene's exported MJCF, in float64
NumPy; ``--callbacks jax`` calls jitted single-configuration JAX functions
(``Task.residual_and_jacobian``, ``Task.is_valid``). ``--measure-callbacks``
prints the cost per call of both (on the 2-core CPU the mujoco path is 2.5-4x
cheaper for the constraint, 16-80x for validity; results/cpu_reduced/README.md).

Records: ``jaxconn.bench``'s format under ``<out>/<task>/ompl_<strategy>.json``
(planner "ompl"), resumable (finished scenes are skipped; settings must
match). A query's ``time_s`` is OMPL's planning time (its own wall clock, one
query at a time, not a share of a batch), ``iterations`` the states in both trees, ``steps`` the validity
checks; the returned path is shortcut (``--simplify`` s, excluded from the time,
recorded as ``batch.postprocess_s``) and interpolated along the projected
geodesics to about ``delta`` between waypoints, then re-checked (``--check``
paths per strategy) with ``jaxconn.planning.check.PathChecker``. ``write_tables``
then shows OMPL beside CBiRRT in table1.md / table2.md.

``--walks N`` plans nothing: from each query's start it draws N samples the way OMPL's
sampler does and runs the extension step RRTConnect takes toward each one
(``ConstrainedStateSpace::interpolate``, which keeps nothing unless the whole projected walk
to the sample ends within ``delta`` of it), next to a NumPy replay of that walk
(``traverse_manifold``) that says how it ended: the measurement behind OMPL's trees staying
at their roots on the closed chains (``<out>/<task>/ompl_walks.json``).
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import pathlib
import sys
import time
import types
from collections.abc import Callable, Sequence

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
  sys.path.insert(0, str(ROOT))
# pylint: disable=wrong-import-position
from jaxconn import bench  # noqa: E402
from jaxconn import data as data_lib  # noqa: E402
from jaxconn import constraints as _cons  # noqa: E402

PLANNER = "ompl"


@dataclasses.dataclass(frozen=True)
class OmplSettings:
  """OMPL-side settings (recorded as the record's ``planner_config``)."""
  planner: str = "RRTConnect"
  space: str = "ProjectedStateSpace"
  delta: float = 0.01          # geodesic step between checked states (rad)
  lam: float = 5.0             # ConstrainedStateSpace lambda (its projected walk caps a step at 2 delta)
  range: float = 0.0           # RRTConnect range (0: OMPL's default)
  project_tol: float = 0.5e-3  # Constraint tolerance (= planning.tasks' project_tol)
  max_iters: int = 50          # Newton steps of a projection
  project_damping: float = _cons.PROJECT_DAMPING  # DLS damping of a projection step
  project_max_step: float = _cons.PROJECT_MAX_STEP  # inf-norm clip of a projection step (rad)
  simplify_s: float = 2.0      # shortcutting budget after a solve (0: none)
  intermediate: bool = True    # RRTConnect keeps the valid geodesic states of an extension
  callbacks: str = "mujoco"    # 'mujoco' (C API + NumPy) or 'jax' (jitted)


# ------------------------------------------------------------- callbacks ---


def _skew(v):
  return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _so3_log(r):
  v = 0.5 * np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
  cos = np.clip(0.5 * (np.trace(r) - 1.0), -1.0, 1.0)
  s2 = v @ v
  if s2 < 1e-12:
    return (1.0 + s2 / 6.0) * v
  s = np.sqrt(s2)
  return np.arctan2(s, cos) / s * v


def _jr_inv(phi):
  t2 = phi @ phi
  if t2 < 1e-8:
    coef = 1.0 / 12.0 + t2 / 720.0
  else:
    t = np.sqrt(t2)
    coef = 1.0 / t2 - (1.0 + np.cos(t)) / (2.0 * t * np.sin(t))
  k = _skew(phi)
  return np.eye(3) + 0.5 * k + coef * (k @ k)


class MujocoFns:
  """Residual, Jacobian and validity of one task in one scene, on MuJoCo's C API (float64).

  The constraint mirrors ``Task.constraints`` (``ClosedChain`` / ``AxisUp`` of
  ``jaxconn.constraints``) from ``mj_kinematics`` + ``mj_jacSite``; validity is
  ``Task.is_valid``'s: limits, side check (pinned axis z > 0.9) and no MuJoCo
  contact with ``pair_margin = margin``.
  """

  def __init__(self, task, scene_xml: str | os.PathLike, margin: float):
    import mujoco
    from jaxconn import constraints as cons
    self._mj = mujoco
    self.task = task
    self.model = mujoco.MjModel.from_xml_path(os.fspath(scene_xml))
    if self.model.npair == 0:
      raise ValueError(f"{scene_xml}: no explicit collision pairs")
    self.model.pair_margin[:] = margin
    self.model.pair_gap[:] = 0.0
    self.data = mujoco.MjData(self.model)
    self.n, self.m = task.n, task.m
    names = [task.model.site(int(i)).name for i in task.tool_sites]
    self.sites = [self.model.site(name).id for name in names]
    self.lower = np.asarray(task.lower, np.float64)
    self.upper = np.asarray(task.upper, np.float64)
    self.parts = []
    for c in task.constraints:
      if isinstance(c, cons.ClosedChain):
        self.parts.append(("chain", c.frames, np.asarray(c.rel_pos, np.float64),
                           np.asarray(c.rel_mat, np.float64)))
      elif isinstance(c, cons.AxisUp):
        self.parts.append(("axis", c.frame, c.axis, np.asarray(c.offset_mat, np.float64)))
      else:
        raise TypeError(f"no MuJoCo version of constraint {type(c).__name__}")
    self._jacp = np.zeros((len(self.sites), 3, self.model.nv))
    self._jacr = np.zeros((len(self.sites), 3, self.model.nv))
    self.calls = {"function": 0, "jacobian": 0, "valid": 0}

  def _fk(self, q):
    self.data.qpos[:] = q
    self._mj.mj_kinematics(self.model, self.data)
    pos = self.data.site_xpos[self.sites]
    mat = self.data.site_xmat[self.sites].reshape(-1, 3, 3)
    return pos, mat

  def residual(self, q) -> np.ndarray:
    self.calls["function"] += 1
    pos, mat = self._fk(q)
    return self._residual(pos, mat)

  def _residual(self, pos, mat) -> np.ndarray:
    out = []
    for part in self.parts:
      if part[0] == "chain":
        _, frames, rel_pos, rel_mat = part
        r0t = mat[frames[0]].T
        for i, f in enumerate(frames[1:]):
          cmt = rel_mat[i].T
          out += [cmt @ (r0t @ (pos[f] - pos[frames[0]]) - rel_pos[i]),
                  _so3_log(cmt @ r0t @ mat[f])]
      else:
        _, frame, axis, off = part
        out.append((mat[frame] @ off)[:2, axis])
    return np.concatenate(out)

  def jacobian(self, q) -> np.ndarray:
    return self.residual_and_jacobian(q)[1]

  def residual_and_jacobian(self, q) -> tuple[np.ndarray, np.ndarray]:
    """One FK pass -> (residual (m,), Jacobian (m, n))."""
    self.calls["jacobian"] += 1
    mj = self._mj
    pos, mat = self._fk(q)
    mj.mj_comPos(self.model, self.data)  # cdof, which mj_jacSite reads
    for k, s in enumerate(self.sites):
      mj.mj_jacSite(self.model, self.data, self._jacp[k], self._jacr[k], s)
    jacp, jacr = self._jacp[:, :, :self.n], self._jacr[:, :, :self.n]
    rows = []
    for part in self.parts:
      if part[0] == "chain":
        _, frames, _, rel_mat = part
        ref = frames[0]
        for i, f in enumerate(frames[1:]):
          a = rel_mat[i].T @ mat[ref].T
          rows.append(a @ (jacp[f] - jacp[ref] + _skew(pos[f] - pos[ref]) @ jacr[ref]))
          rows.append(_jr_inv(_so3_log(a @ mat[f])) @ mat[f].T @ (jacr[f] - jacr[ref]))
      else:
        _, frame, axis, off = part
        rows.append(-(_skew((mat[frame] @ off)[:, axis]) @ jacr[frame])[:2])
    return self._residual(pos, mat), np.concatenate(rows)

  def valid(self, q) -> bool:
    self.calls["valid"] += 1
    if np.any(q < self.lower) or np.any(q > self.upper):
      return False
    _, mat = self._fk(q)
    for part in self.parts:
      if part[0] == "axis":
        _, frame, axis, off = part
        if not (mat[frame] @ off)[2, axis] > 0.9:
          return False
    self._mj.mj_collision(self.model, self.data)
    return self.data.ncon == 0


class JaxFns:
  """The same three callbacks as jitted single-configuration JAX functions (``Task`` methods)."""

  def __init__(self, task, obstacles, margin: float):
    import jax
    import jax.numpy as jnp
    from jaxconn.planning import tasks as ptasks
    params = ptasks.scene_params(task, np.asarray(obstacles))
    self.n, self.m = task.n, task.m
    self._res = jax.jit(lambda q: task.residual(q.astype(jnp.float32)))
    self._fj = jax.jit(lambda q: task.residual_and_jacobian(q.astype(jnp.float32)))
    self._valid = jax.jit(lambda q: task.is_valid(q.astype(jnp.float32), params.boxes,
                                                  params.active, margin))
    self.calls = {"function": 0, "jacobian": 0, "valid": 0}

  def residual(self, q):
    self.calls["function"] += 1
    return np.asarray(self._res(q), np.float64)

  def jacobian(self, q):
    return self.residual_and_jacobian(q)[1]

  def residual_and_jacobian(self, q):
    self.calls["jacobian"] += 1
    f, jac = self._fj(q)
    return np.asarray(f, np.float64), np.asarray(jac, np.float64)

  def valid(self, q):
    self.calls["valid"] += 1
    return bool(self._valid(q))


def make_fns(kind: str, task, scene_xml, obstacles, margin: float):
  if kind == "mujoco":
    return MujocoFns(task, scene_xml, margin)
  if kind == "jax":
    return JaxFns(task, obstacles, margin)
  raise ValueError(f"unknown callbacks {kind!r}; use mujoco or jax")


def measure_callbacks(task, scene_xml, obstacles, margin: float, qs: np.ndarray,
                      repeats: int = 3) -> dict[str, dict[str, float]]:
  """-> {kind: {function|function+jacobian|valid: microseconds per call}} over configurations qs.

  function+jacobian is one fused call (one FK pass), what the Newton projection calls.
  """
  out = {}
  for kind in ("mujoco", "jax"):
    fns = make_fns(kind, task, scene_xml, obstacles, margin)
    for q in qs[:2]:  # compile / warm up
      fns.residual(q), fns.residual_and_jacobian(q), fns.valid(q)
    res = {}
    for name, f in (("function", fns.residual), ("function+jacobian", fns.residual_and_jacobian),
                    ("valid", fns.valid)):
      best = np.inf
      for _ in range(repeats):
        t0 = time.perf_counter()
        for q in qs:
          f(q)
        best = min(best, (time.perf_counter() - t0) / len(qs))
      res[name] = 1e6 * best
    out[kind] = res
  return out


# ------------------------------------------------------------------ OMPL ---


_SEEDED: list[int] = []


def newton_project(fj, q: np.ndarray, settings: OmplSettings) -> tuple[np.ndarray, bool]:
  """``jaxconn.constraints.project``'s iteration in float64 NumPy -> (q, |f| <= tol).

  Damped least-squares steps ``J^T (J J^T + mu I)^-1 f``, each clipped to
  ``project_max_step`` in the inf-norm, until ``|f| <= project_tol`` (2-norm) or
  ``max_iters`` steps. (Until session 6 the peer took undamped, unclipped Newton
  steps like OMPL's own ``Constraint::project``: of 40 uniform samples of OMPL's
  sampler on ``dual_fixed`` none ended on the manifold, 7 with these steps. The
  planners should differ in the search, not in the projection.) Limits are not
  checked here: OMPL's state validity does that.
  """
  tol2 = settings.project_tol ** 2
  for _ in range(settings.max_iters + 1):
    f, jac = fj(q)
    if f @ f <= tol2:
      return q, True
    dq = jac.T @ np.linalg.solve(jac @ jac.T + settings.project_damping * np.eye(len(f)), f)
    q = q - dq * min(1.0, settings.project_max_step / (np.abs(dq).max() + 1e-12))
  return q, False


def _state_array(state, n: int) -> np.ndarray:
  return np.fromiter((state[i] for i in range(n)), np.float64, n)


def _seed_ompl(seed: int | None):
  import ompl.util as ou
  ou.setLogLevel(ou.LOG_WARN)
  if seed is not None and not _SEEDED:
    # OMPL takes one seed per process, before its first sampler: later queries
    # continue that stream (deterministic for the same query order).
    ou.RNG.setSeed(int(seed))
    _SEEDED.append(seed)


def build_space(task, fns, settings: OmplSettings) -> types.SimpleNamespace:
  """The task's ``ProjectedStateSpace`` + ``ConstrainedSpaceInformation`` (validity: ``fns``)
  -> namespace(css, csi, constraint); keep it alive while OMPL uses the space."""
  import ompl.base as ob
  n, m = task.n, task.m

  class TaskConstraint(ob.Constraint):
    def __init__(self):
      super().__init__(n, m, settings.project_tol)
      self.setMaxIterations(settings.max_iters)

    def function(self, x, out):
      out[:] = fns.residual(x)

    def jacobian(self, x, out):
      out[:, :] = fns.jacobian(x)

    def project(self, x):
      # CBiRRT's projection (jaxconn.constraints.project) in float64, in place of
      # OMPL's plain Newton: f and J from one FK pass per step.
      q, ok = newton_project(fns.residual_and_jacobian, np.array(x, np.float64), settings)
      x[:] = q
      return ok

  rv = ob.RealVectorStateSpace(n)
  bounds = ob.RealVectorBounds(n)
  for k in range(n):
    bounds.setLow(k, float(task.lower[k]))
    bounds.setHigh(k, float(task.upper[k]))
  rv.setBounds(bounds)
  constraint = TaskConstraint()
  css = ob.ProjectedStateSpace(rv, constraint)
  css.setDelta(settings.delta)
  css.setLambda(settings.lam)
  csi = ob.ConstrainedSpaceInformation(css)
  csi.setStateValidityChecker(lambda s: fns.valid(_state_array(s, n)))
  return types.SimpleNamespace(css=css, csi=csi, constraint=constraint, ambient=rv)


def plan_query(task, fns, start, goal, time_limit: float, settings: OmplSettings,
               seed: int | None = None) -> dict:
  """Plans one query -> {status (cbirrt.Status name), success, time_s, iterations,
  steps, path (L, n) float64 or (0, n), postprocess_s}."""
  import ompl.base as ob
  import ompl.geometric as og

  _seed_ompl(seed)
  space = build_space(task, fns, settings)
  n, css, csi = task.n, space.css, space.csi
  ss = og.SimpleSetup(csi)
  s0, s1 = css.allocState(), css.allocState()
  s0.copy(np.asarray(start, np.float64).tolist())
  s1.copy(np.asarray(goal, np.float64).tolist())
  ss.setStartAndGoalStates(s0, s1)
  planner = og.RRTConnect(csi, settings.intermediate)
  if settings.range > 0:
    planner.setRange(settings.range)
  ss.setPlanner(planner)
  ss.setup()
  checks0 = fns.calls["valid"]
  status = ss.solve(float(time_limit))
  time_s = float(ss.getLastPlanComputationTime())
  steps = fns.calls["valid"] - checks0
  data = ob.PlannerData(csi)
  planner.getPlannerData(data)
  iterations = int(data.numVertices())
  name = str(status)
  out = {"time_s": None, "iterations": iterations, "steps": steps,
         "path": np.zeros((0, n)), "postprocess_s": 0.0, "ompl_status": name}
  if name != "Exact solution":
    out.update(success=False, status="INVALID" if "Invalid" in name else "TIMEOUT")
    return out
  t0 = time.perf_counter()
  if settings.simplify_s > 0:
    ss.simplifySolution(settings.simplify_s)
  path = ss.getSolutionPath()
  path.interpolate()
  q = np.stack([_state_array(s, n) for s in path.getStates()])
  # the exact chosen endpoints (OMPL stores them in float64 copies of the same values)
  q[0], q[-1] = start, goal
  out.update(success=True, status="SOLVED", time_s=time_s, path=q,
             postprocess_s=time.perf_counter() - t0)
  return out


# ------------------------------------------------------ extension walks ---

WALK_ENDS = ("reached", "projection_failed", "deviated", "no_progress", "step_cap")


def traverse_manifold(fj, start: np.ndarray, target: np.ndarray, settings: OmplSettings,
                      max_steps: int = 100_000) -> tuple[str, np.ndarray]:
  """``ProjectedStateSpace::traverseManifold(from, to, interpolate=true)`` of OMPL 1.6 / 2.0,
  replayed in NumPy with the peer's projection -> (how it ended, the walk (L, n)).

  Steps of ``delta`` along the straight line to ``target``, each projected; it ends
  "projection_failed", "deviated" (a projected step longer than 2 delta), "no_progress" (no
  closer to ``target`` than before the step) or "reached" (within ``delta``: OMPL's only
  success); "step_cap" if it is still creeping closer after ``max_steps`` steps (OMPL's own
  walk has no cap). Validity is not checked (``interpolate=true``, the path RRTConnect's extension
  takes through ``ConstrainedStateSpace::interpolate``).
  """
  delta = settings.delta
  prev = np.asarray(start, np.float64)
  walk = [prev]
  dist = float(np.linalg.norm(target - prev))
  for _ in range(max_steps):
    if dist <= delta:
      return "reached", np.stack(walk)
    q, ok = newton_project(fj, prev + (target - prev) * (delta / dist), settings)
    if not ok:
      return "projection_failed", np.stack(walk)
    if np.linalg.norm(q - prev) > 2.0 * delta:
      return "deviated", np.stack(walk)
    new = float(np.linalg.norm(target - q))
    if new >= dist:
      return "no_progress", np.stack(walk)
    dist, prev = new, q
    walk.append(q)
  return "step_cap", np.stack(walk)  # still creeping closer after max_steps: OMPL walks on


def geodesic_walks(task, fns, root: np.ndarray, num: int, settings: OmplSettings,
                   seed: int = 0, targets: np.ndarray | None = None) -> dict:
  """OMPL's extension step, measured on one tree root -> summary + one row per walk.

  RRTConnect extends toward a sample of the space's own sampler (OMPL's
  ``ProjectedStateSampler``, drawn here through ``allocStateSampler``: uniform in the bounds,
  ``project``, and in ompl 2.0.1 clamped back into the bounds, so that a projection which
  left the joint limits gives a sample off the manifold) by
  ``ConstrainedStateSpace::interpolate(node, sample, range / d)``,
  which walks the projected geodesic from the node all the way toward the sample and, unless
  the walk ends within ``delta`` of it, returns the node itself: RRTConnect's
  ``equalStates(node, new)`` test then calls the extension TRAPPED and the tree does not
  grow. Each step is run by OMPL itself (``interpolate`` with RRTConnect's default range,
  0.2 x the space's extent, unless ``settings.range``; "moved" = RRTConnect would go on to
  check the motion) and replayed by ``traverse_manifold`` for how the walk ended and how
  far from the sample. ``targets`` (num, n), if given, replace the sampler's draws.
  """
  _seed_ompl(seed)  # before the space's setup, which starts OMPL's RNG
  space = build_space(task, fns, settings)
  css = space.css
  css.setup()
  max_d = settings.range if settings.range > 0 else 0.2 * css.getMaximumExtent()
  sampler = css.allocStateSampler()
  root = np.asarray(root, np.float64)
  s0, s1, new = css.allocState(), css.allocState(), css.allocState()
  s0.copy(root.tolist())
  rows = []
  for k in range(int(num)):
    if targets is None:
      sampler.sampleUniform(s1)
    else:
      s1.copy(np.asarray(targets[k], np.float64).tolist())
    sample = _state_array(s1, task.n)
    on_manifold = float(np.linalg.norm(fns.residual(sample))) <= settings.project_tol
    d = float(np.linalg.norm(sample - root))
    calls0 = fns.calls["jacobian"]  # one per projection step
    t0 = time.perf_counter()
    if d > max_d:
      css.interpolate(s0, s1, max_d / d, new)
      moved = not css.equalStates(s0, new)
    else:  # RRTConnect goes straight to checking the motion to the sample
      moved = True
    seconds = time.perf_counter() - t0
    evaluations = fns.calls["jacobian"] - calls0
    end, walk = traverse_manifold(fns.residual_and_jacobian, root, sample, settings)
    rows.append({"sample_distance": d, "sample_on_manifold": bool(on_manifold),
                 "ompl_moved": bool(moved), "seconds": seconds,
                 "projection_steps": int(evaluations), "replay_end": end,
                 "replay_states": len(walk),
                 "replay_walked": float(np.linalg.norm(np.diff(walk, axis=0), axis=-1).sum()),
                 "replay_remaining": float(np.linalg.norm(sample - walk[-1]))})
  summary = {"delta": settings.delta, "range": max_d, **_walk_summary(rows)}
  return {"summary": summary, "rows": rows}


def _walk_summary(rows: list[dict]) -> dict:
  """Counts and means over ``geodesic_walks`` rows (one root's, or a whole run's)."""
  def mean(key):
    return float(np.mean([r[key] for r in rows]))
  return {
      "walks": len(rows),
      "samples_on_manifold": int(sum(r["sample_on_manifold"] for r in rows)),
      "ompl_moved": int(sum(r["ompl_moved"] for r in rows)),
      "replay_ends": {e: sum(r["replay_end"] == e for r in rows) for e in WALK_ENDS},
      "replay_agrees": int(sum((r["replay_end"] == "reached") == r["ompl_moved"] for r in rows)),
      "mean_sample_distance": mean("sample_distance"), "mean_walked": mean("replay_walked"),
      "mean_remaining": mean("replay_remaining"), "mean_walk_s": mean("seconds"),
      "mean_walk_projection_steps": mean("projection_steps"),
  }


def run_walks(task_name: str, *, num_scenes: int, walks: int, out: str | os.PathLike,
              settings: OmplSettings = OmplSettings(), strategy: str = "joint", seed: int = 0,
              checkpoint: str = "runs/{task}", scenes_path: str | None = None,
              log=print) -> dict:
  """``geodesic_walks`` from the start of each of the first ``num_scenes`` queries of
  ``strategy`` (the benchmark's pairs) -> the record written to
  ``<out>/<task>/ompl_walks.json``."""
  from jaxconn import tasks
  from jaxconn.planning import tasks as ptasks
  out = pathlib.Path(out)
  task = tasks.get_task(task_name)
  scenes = bench.load_scenes(task_name, scenes_path)
  todo = [bench.Query(i, strategy) for i in range(min(int(num_scenes), len(scenes.obstacles)))]
  prep = bench.prepare_queries(task, scenes, todo, {strategy: {"queries": {}}}, out,
                               ptasks.task_fns(task), seed=seed, checkpoint=checkpoint,
                               train_arg=None, log=log)
  record = {"task": task_name, "strategy": strategy, "settings": dataclasses.asdict(settings),
            "walks_per_root": int(walks), "seed": int(seed), "scene_files": bench.scenes_id(scenes),
            "environment": bench.environment(),
            "scenes": {}}
  record["environment"].update(_ompl_versions())
  for q in todo:
    if q.start_index < 0:
      continue
    fns = make_fns(settings.callbacks, task, prep.xml[q.scene], scenes.obstacles[q.scene],
                   ptasks.DEFAULT_MARGIN)
    res = geodesic_walks(task, fns, prep.start_q[prep.row[q.scene], q.start_index], walks,
                         settings, seed=seed + 1)
    record["scenes"][str(q.scene)] = res
    sm = res["summary"]
    log(f"[ompl walks] {task_name} scene {q.scene}: {sm['ompl_moved']}/{sm['walks']} extensions "
        f"moved; ends {sm['replay_ends']}; samples on the manifold {sm['samples_on_manifold']}; "
        f"{sm['mean_walk_s']:.2f} s and {sm['mean_walk_projection_steps']:.0f} projection "
        f"steps per walk")
  rows = [r for sc in record["scenes"].values() for r in sc["rows"]]
  if rows:
    record["total"] = _walk_summary(rows)
  bench._write_json(out / task_name / "ompl_walks.json", record)
  return record


# ------------------------------------------------------------- benchmark ---


def _as_result(r: dict) -> types.SimpleNamespace:
  """One plan_query result in the shape jaxconn.bench._store reads (a batch of 1)."""
  from jaxconn.planning import cbirrt
  path = r["path"]
  length = (np.linalg.norm(np.diff(path, axis=0), axis=-1).sum() if r["success"]
            else np.nan)
  return types.SimpleNamespace(
      paths=[path], success=np.array([r["success"]]),
      status=np.array([int(cbirrt.Status[r["status"]])]),
      time_s=np.array([np.nan if r["time_s"] is None else r["time_s"]]),
      iterations=np.array([r["iterations"]]), steps=np.array([r["steps"]]),
      path_length=np.array([length]))


def run_task(task_name: str, *, strategies: Sequence[str] = bench.STRATEGIES,
             num_scenes: int = 100, time_limit: float = 100.0,
             out: str | os.PathLike = "results", checkpoint: str = "runs/{task}",
             train_arg: str | None = None, scenes=None, seed: int = 0, check: int = 10,
             settings: OmplSettings = OmplSettings(), scenes_path: str | None = None,
             plan_fn: Callable | None = None, log=print) -> dict[str, dict]:
  """Runs (or resumes) one task's OMPL queries; -> {strategy: record}.

  ``plan_fn`` overrides ``plan_query`` (same signature; tests).
  """
  for s in strategies:
    if s not in bench.STRATEGIES:
      raise ValueError(f"unknown strategy {s!r}; use one of {bench.STRATEGIES}")
  from jaxconn import tasks
  from jaxconn.planning import check as check_lib
  from jaxconn.planning import tasks as ptasks

  out = pathlib.Path(out)
  task = tasks.get_task(task_name)
  if scenes is None:
    scenes = bench.load_scenes(task_name, scenes_path)
  num = min(int(num_scenes), len(scenes.obstacles))
  rec_settings = {"time_limit": float(time_limit), "seed": int(seed),
                  "tol": ptasks.DEFAULT_TOL, "margin": ptasks.DEFAULT_MARGIN,
                  "planner_config": dataclasses.asdict(settings),
                  "scenes": bench.scenes_id(scenes)}
  env = bench.environment()
  env["command"] = " ".join(["python bench/peers/ompl_rrtconnect.py"] + sys.argv[1:]) \
      if sys.argv and sys.argv[0].endswith("ompl_rrtconnect.py") else env["command"]
  env.update(_ompl_versions())
  records = {s: bench.load_record(bench.record_path(out, task_name, PLANNER, s), rec_settings,
                                  {"task": task_name, "planner": PLANNER, "strategy": s})
             for s in strategies}
  todo = [bench.Query(i, s) for i in range(num) for s in strategies
          if str(i) not in records[s]["queries"]]
  if not todo:
    log(f"[ompl] {task_name}: all {num} scenes x {len(strategies)} strategies done")
    return records
  # The same scene files, candidate filter and pairs as jaxconn.bench.run_task.
  prep = bench.prepare_queries(task, scenes, todo, records, out, ptasks.task_fns(task),
                               seed=seed, checkpoint=checkpoint, train_arg=train_arg, log=log)
  xml, row, sq, gq = prep.xml, prep.row, prep.start_q, prep.goal_q
  smask, gmask = prep.start_mask, prep.goal_mask

  plan_fn = plan_fn or plan_query
  done, starts, goals = [], [], []
  for k, q in enumerate(todo):
    r = row[q.scene]
    counts = (smask[r].sum(), gmask[r].sum())
    if q.start_index < 0:  # no candidate the planner accepts: a failure
      bench._store(records[q.strategy], q, task_name, scenes, xml[q.scene], out, None,
                   *counts, None, None)
    else:
      start, goal = sq[r, q.start_index], gq[r, q.goal_index]
      fns = make_fns(settings.callbacks, task, xml[q.scene], scenes.obstacles[q.scene],
                     ptasks.DEFAULT_MARGIN)
      res = plan_fn(task, fns, start, goal, float(time_limit), settings,
                    seed=seed + 1)
      info = {"queries": 1, "elapsed_s": res["time_s"] if res["success"] else float(time_limit),
              "postprocess_s": float(res["postprocess_s"])}
      bench._store(records[q.strategy], q, task_name, scenes, xml[q.scene], out,
                   (_as_result(res), 0, info), *counts, start, goal)
      records[q.strategy]["queries"][str(q.scene)]["ompl_status"] = res["ompl_status"]
      done.append(q)
      starts.append(start)
      goals.append(goal)
      log(f"[ompl] {task_name} {q.strategy} scene {q.scene} ({k + 1}/{len(todo)}): "
          f"{res['status']}" + (f" in {res['time_s']:.2f} s" if res["success"] else "")
          + f", {res['iterations']} states, {res['steps']} checks")
    if check and done and (k == len(todo) - 1):
      bench._check_sample(records, done, task, out, check, seed, check_lib, starts, goals)
    records[q.strategy]["environment"] = env
    bench._write_json(bench.record_path(out, task_name, PLANNER, q.strategy),
                      records[q.strategy])
  for s in strategies:
    records[s]["environment"] = env
    bench._write_json(bench.record_path(out, task_name, PLANNER, s), records[s])
  return records


def _ompl_versions() -> dict[str, str]:
  return {"ompl": data_lib.versions(("ompl",))["ompl"] or "unknown"}


# ------------------------------------------------------------------- CLI ---


def main(argv: Sequence[str] | None = None) -> int:
  p = argparse.ArgumentParser(prog="python bench/peers/ompl_rrtconnect.py",
                              description=__doc__.split("\n\n")[0],
                              formatter_class=argparse.RawDescriptionHelpFormatter)
  bench.add_query_args(p, task_default="fixed_orientation", time_help="seconds per query")
  p.add_argument("--callbacks", default="mujoco", choices=["mujoco", "jax"])
  p.add_argument("--range", type=float, default=0.0, help="RRTConnect range (0: default)")
  p.add_argument("--no-intermediate", action="store_true",
                 help="RRTConnect adds only the extension's end state (OMPL's default)")
  p.add_argument("--delta", type=float, default=0.01,
                 help="geodesic step between checked states (rad)")
  p.add_argument("--simplify", type=float, default=2.0, help="shortcutting seconds (0: none)")
  p.add_argument("--walks", type=int, default=0, metavar="N",
                 help="instead of planning: N extension walks of OMPL's RRTConnect from each "
                      "query's start (why its trees stay at their roots; <out>/<task>/ompl_walks.json)")
  p.add_argument("--measure-callbacks", action="store_true",
                 help="print the cost per callback call (mujoco vs jax) and exit")
  args = p.parse_args(argv)
  from jaxconn import tasks as tasks_lib  # (imports the task plugins: $JAXCONN_TASKS)
  tasks_ = bench._csv(args.task, tasks_lib.list_tasks(), "task")
  strategies = bench._csv(args.strategy, bench.STRATEGIES, "strategy")
  settings = OmplSettings(delta=args.delta, range=args.range, simplify_s=args.simplify,
                          intermediate=not args.no_intermediate, callbacks=args.callbacks)
  if args.measure_callbacks:
    _print_callback_costs(tasks_, args.out)
    return 0
  if args.walks > 0:
    for t in tasks_:
      run_walks(t, num_scenes=args.scenes, walks=args.walks, out=args.out, settings=settings,
                strategy=strategies[0], seed=args.seed, checkpoint=args.checkpoint,
                scenes_path=args.scenes_path)
    return 0
  for t in tasks_:
    try:
      run_task(t, strategies=strategies, num_scenes=args.scenes, time_limit=args.time_limit,
               out=args.out, checkpoint=args.checkpoint, train_arg=args.train_config_arg,
               seed=args.seed, check=args.check, settings=settings,
               scenes_path=args.scenes_path)
    except bench.BenchError as e:
      raise SystemExit(f"ompl_rrtconnect: {e}") from e
  for path in bench.write_tables(args.out):
    print(f"[ompl] wrote {path}")
  return 0


def _print_callback_costs(task_names, out):
  import tempfile

  import jax
  from jaxconn import tasks
  from jaxconn.planning import tasks as ptasks
  for name in task_names:
    task = tasks.get_task(name)
    scenes = bench.load_scenes(name)
    with tempfile.TemporaryDirectory() as tmp:
      xml = task.export_xml(pathlib.Path(tmp) / "scene.xml", obstacles=scenes.obstacles[0])
      q = np.asarray(jax.vmap(lambda x: task.project(x, tol=1e-4)[0])(
          task.random_q(jax.random.PRNGKey(0), (200,))), np.float64)
      cost = measure_callbacks(task, xml, scenes.obstacles[0], ptasks.DEFAULT_MARGIN, q)
    for kind, c in cost.items():
      print(f"{name} {kind:6s} " + "  ".join(f"{k} {v:.1f} us" for k, v in c.items()))


if __name__ == "__main__":
  code = main()
  sys.stdout.flush()
  sys.stderr.flush()
  os._exit(code)  # skip nanobind's interpreter-exit leak report for OMPL's objects
