"""Constraint residuals, analytic Jacobians (vs finite differences), projection and null space."""

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from jaxconn import constraints as cons
from jaxconn import tasks

ALL = ["fixed_orientation", "dual", "dual_fixed", "triple", "tocabi_dual", "tocabi_dual_fixed"]


def test_tray_geometry_hand_computed():
  (xp, xm), (cp, cm) = tasks.tray_geometry()
  np.testing.assert_allclose(xp, [0, 0.1175, 0.1432], atol=1e-4)
  np.testing.assert_allclose(cp, [0, 0.2837, 0.2251], atol=1e-4)
  np.testing.assert_allclose(np.linalg.norm(cp), 0.3622, atol=1e-4)
  np.testing.assert_allclose(cm, Rotation.from_euler("x", math.pi - 1.8).as_matrix(), atol=1e-12)


def test_so3_log_matches_scipy(rng):
  for v in np.concatenate([rng.normal(size=(20, 3)), 1e-7 * rng.normal(size=(3, 3)), np.zeros((1, 3))]):
    if np.linalg.norm(v) > 3.0:
      v = v / np.linalg.norm(v) * 3.0
    r = Rotation.from_rotvec(v).as_matrix()
    np.testing.assert_allclose(cons.so3_log(jnp.asarray(r)), v, atol=2e-6)


def test_right_jacobian_inverse_finite_difference(rng):
  with jax.enable_x64(True):
    for _ in range(5):
      phi = rng.normal(size=3)
      r = Rotation.from_rotvec(phi).as_matrix()
      eps = 1e-6
      num = np.stack([(Rotation.from_matrix(r @ Rotation.from_rotvec(eps * e).as_matrix()).as_rotvec()
                       - Rotation.from_matrix(r @ Rotation.from_rotvec(-eps * e).as_matrix()).as_rotvec()) / (2 * eps)
                      for e in np.eye(3)], 1)
      np.testing.assert_allclose(cons.so3_right_jacobian_inv(jnp.asarray(phi)), num, atol=1e-6)


@pytest.mark.parametrize("name", ALL)
def test_jacobian_matches_central_differences(name, rng):
  task = tasks.get_task(name)
  with jax.enable_x64(True):
    q = jnp.asarray(rng.uniform(task.lower, task.upper))
    jac = np.asarray(task.jacobian(q))
    assert jac.shape == (task.m, task.n)
    eps = 1e-6
    num = np.stack([(np.asarray(task.residual(q + eps * e)) - np.asarray(task.residual(q - eps * e))) / (2 * eps)
                    for e in np.eye(task.n)], 1)
    np.testing.assert_allclose(jac, num, atol=1e-6)


@pytest.mark.parametrize("name", ["fixed_orientation", "dual_fixed"])
def test_project_and_nullspace(name):
  task = tasks.get_task(name)
  q0 = task.random_q(jax.random.PRNGKey(0), (64,))
  q, ok, fnorm = jax.jit(jax.vmap(task.project))(q0)
  ok = np.asarray(ok)
  assert ok.mean() > 0.02, "projection from uniform samples should succeed sometimes"
  q = np.asarray(q)[ok]
  with jax.enable_x64(True):
    res = np.stack([np.asarray(task.residual(jnp.asarray(x, jnp.float64))) for x in q])
  assert np.all(np.linalg.norm(res, axis=1) < 1e-4)
  assert np.all((q >= task.lower) & (q <= task.upper))
  ns = np.asarray(jax.jit(jax.vmap(task.nullspace))(jnp.asarray(q)))
  jac = np.asarray(jax.jit(jax.vmap(task.jacobian))(jnp.asarray(q)))
  assert ns.shape == (len(q), task.n, task.manifold_dim)
  np.testing.assert_allclose(np.einsum("bmn,bnk->bmk", jac, ns), 0, atol=1e-4)
  np.testing.assert_allclose(np.einsum("bnk,bnl->bkl", ns, ns), np.broadcast_to(np.eye(task.manifold_dim), (len(q),) * 1 + (task.manifold_dim,) * 2), atol=1e-5)
  # A small step along the null space keeps the residual second-order small.
  step = 1e-3 * ns[..., 0]
  r2 = np.asarray(jax.vmap(task.residual)(jnp.asarray(q + step)))
  assert np.all(np.linalg.norm(r2, axis=1) < 1e-4 + 5e-5)


def test_fixed_orientation_side_check():
  task = tasks.get_task("fixed_orientation")
  q0 = task.random_q(jax.random.PRNGKey(1), (128,))
  q, ok, fnorm = jax.jit(jax.vmap(task.project))(q0)
  _, mat = jax.vmap(task.tool_poses)(q)
  up = np.asarray(mat[:, 0, 2, 0])  # tool x axis, world z component
  ok = np.asarray(ok)
  assert ok.any() and np.all(up[ok] > 0.9)
  # Seeds that converged onto the flipped branch (x axis down: the residual, the axis' world
  # x and y components, is zero there too) exist among random ones, and are all rejected.
  flipped = (np.asarray(fnorm) < 1e-4) & (up < -0.9)
  assert flipped.any()
  assert not ok[flipped].any()


@pytest.mark.parametrize("name", ["dual", "fixed_orientation"])  # without / with a side check
def test_project_inside_shard_map_equals_vmap(name):
  # The planner runs the projection under shard_map, where a loop's carry must keep one
  # varying type: the loop's initial scalars and the side condition (a constant where the
  # task has none) are made like q. Same points, bitwise, as the plain vmap.
  task = tasks.get_task(name)
  q0 = task.random_q(jax.random.PRNGKey(2), (8,))
  plain = jax.jit(jax.vmap(task.project))(q0)
  mesh = jax.make_mesh((1,), ("batch",))
  spec = jax.sharding.PartitionSpec("batch")
  sharded = jax.jit(jax.shard_map(jax.vmap(task.project), mesh=mesh, in_specs=spec,
                                  out_specs=spec))(
      jax.device_put(q0, jax.sharding.NamedSharding(mesh, spec)))
  for a, b in zip(plain, sharded):
    np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


def test_project_follows_the_clipped_dls_iteration():
  # A hand-checkable manifold, the unit circle f = |q|^2 - 1, against the same iteration
  # in float64 NumPy: DLS steps J^T (J J^T + mu)^-1 f clipped to max_step (inf-norm) until
  # |f| < tol or max_iters steps; ok needs convergence and the limits.
  from dls_reference import circle_dls, circle_fj
  fj = circle_fj
  ref = lambda q, max_iters: circle_dls(  # noqa: E731
      q, max_iters, 1e-4, cons.PROJECT_DAMPING, cons.PROJECT_MAX_STEP)

  lo, hi = -np.ones(2) * 3, np.ones(2) * 3
  for q0, iters in [((2.5, 0.0), 50), ((0.3, -0.2), 50), ((2.5, 0.0), 2), ((0.6, 0.8), 50)]:
    q, ok, fnorm = cons.project(fj, jnp.asarray(q0, jnp.float32), lo, hi, max_iters=iters)
    q_ref, f_ref = ref(q0, iters)
    np.testing.assert_allclose(np.asarray(q), q_ref, atol=1e-5)
    assert bool(ok) == (f_ref < 1e-4)
  # (2.5, 0) needs its first steps clipped (to 2.0, 1.5): two steps end far from the circle.
  _, ok, fnorm = cons.project(fj, jnp.asarray([2.5, 0.0]), lo, hi, max_iters=2)
  np.testing.assert_allclose(float(fnorm), 1.5 ** 2 - 1.0, rtol=1e-6)
  assert not bool(ok)
  # A side condition from the same pass (the upper half-plane) and limits gate ok.
  side = lambda q: (*fj(q), q[1] > 0)  # noqa: E731
  assert bool(cons.project(side, jnp.asarray([0.3, 0.4]), lo, hi)[1])
  assert not bool(cons.project(side, jnp.asarray([0.3, -0.4]), lo, hi)[1])
  assert not bool(cons.project(fj, jnp.asarray([0.3, 0.4]), lo, np.array([0.5, 0.5]))[1])
