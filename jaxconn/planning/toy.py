"""Toy constrained problems for the planner's tests, examples and benchmarks.

* ``SPHERE``: the unit sphere in R^3 (1 equation, manifold dim 2) with an
  obstacle band ``|z| < half_height`` around the equator, open only in a
  corridor ``{x > 0, |y| < gap}``; ``gap = 0`` closes it and the band splits
  the manifold into two caps (no path exists).
* ``CIRCLE``: the unit circle in R^2 with an axis-aligned box obstacle.
* ``TORUS``: the torus ``(sqrt(x^2+y^2) - R)^2 + z^2 = r^2`` in R^3 projected
  by a generic damped Gauss-Newton iteration (``newton_project``), like the
  robot tasks, with an axis-aligned box obstacle.

Collision checks are conservative by ``margin`` (obstacles inflated), as the
robot checkers are, so a path checked at ``edge_resolution <= margin`` keeps
clear of the true obstacle in between. Run ``python -m jaxconn.planning.toy``
for the throughput benchmark (iterations/s for several batch sizes).
"""

from __future__ import annotations

import argparse
import platform
import time

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from jaxconn.planning import cbirrt

__all__ = ["BoxScene", "CIRCLE", "SPHERE", "SphereScene", "TORUS",
           "newton_project", "sphere_point", "torus_point"]

TORUS_R, TORUS_r = 1.0, 0.35


@struct.dataclass
class SphereScene:
  """Equator band obstacle of the sphere toy (add a leading (B,) axis for a batch)."""
  half_height: jax.Array  # () band is |z| < half_height.
  gap: jax.Array          # () corridor {x > 0, |y| < gap} is free; 0 closes it.
  margin: jax.Array       # () collision margin (obstacle inflation).


@struct.dataclass
class BoxScene:
  """One axis-aligned box obstacle (add a leading (B,) axis for a batch)."""
  lo: jax.Array      # (n,) lower corner.
  hi: jax.Array      # (n,) upper corner.
  margin: jax.Array  # () collision margin (obstacle inflation).


def _sphere_project(q, params):
  del params
  r = jnp.linalg.norm(q)
  return q / jnp.maximum(r, 1e-9), r > 1e-3


def _sphere_residual(q, params):
  del params
  return jnp.linalg.norm(q, keepdims=True) - 1.0


def _sphere_valid(q, s: SphereScene):
  in_band = jnp.abs(q[2]) < s.half_height + s.margin
  in_gap = (q[0] > s.margin) & (jnp.abs(q[1]) < s.gap - s.margin)
  return ~(in_band & ~in_gap)


def _box_valid(q, s: BoxScene):
  return ~jnp.all((q > s.lo - s.margin) & (q < s.hi + s.margin))


def newton_project(residual, tol: float = 1e-5, iters: int = 12,
                   damping: float = 1e-6):
  """residual(q (n,), params) -> (m,) gives project(q, params) -> (q_proj (n,), ok ()).

  Damped Gauss-Newton ``q <- q - J^T (J J^T + damping I)^-1 f``; fails when the
  final residual exceeds ``tol`` or is not finite.
  """
  jac = jax.jacfwd(residual)

  def project(q, params):
    def body(_, q):
      f, j = residual(q, params), jac(q, params)
      dq = j.T @ jnp.linalg.solve(j @ j.T + damping * jnp.eye(f.shape[0]), f)
      return q - dq
    q = jax.lax.fori_loop(0, iters, body, q)
    err = jnp.linalg.norm(residual(q, params))
    return q, jnp.isfinite(err) & (err < tol)

  return project


def _torus_residual(q, params):
  del params
  rho = jnp.sqrt(q[0] ** 2 + q[1] ** 2 + 1e-12)
  return jnp.sqrt((rho - TORUS_R) ** 2 + q[2] ** 2 + 1e-12)[None] - TORUS_r


SPHERE = cbirrt.ConstrainedFns(project=_sphere_project, valid=_sphere_valid,
                               residual=_sphere_residual)
CIRCLE = cbirrt.ConstrainedFns(project=_sphere_project, valid=_box_valid,
                               residual=_sphere_residual)
TORUS = cbirrt.ConstrainedFns(project=newton_project(_torus_residual),
                              valid=_box_valid, residual=_torus_residual)


def sphere_point(lat: float, lon: float) -> np.ndarray:
  """Latitude, longitude (rad) -> point (3,) on the unit sphere."""
  return np.array([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon),
                   np.sin(lat)], np.float32)


def torus_point(u: float, v: float) -> np.ndarray:
  """Angles u (around z), v (around the tube) -> point (3,) on the torus."""
  rho = TORUS_R + TORUS_r * np.cos(v)
  return np.array([rho * np.cos(u), rho * np.sin(u), TORUS_r * np.sin(v)],
                  np.float32)


def sphere_batch(num: int, gap: float, half_height: float = 0.2,
                 margin: float = 0.01):
  """-> (starts (B, 3), goals (B, 3), SphereScene (B,)) north cap -> south cap problems."""
  rng = np.random.default_rng(0)
  lon = rng.uniform(-np.pi, np.pi, (num, 2))
  starts = np.stack([sphere_point(1.2, a) for a in lon[:, 0]])
  goals = np.stack([sphere_point(-1.2, a) for a in lon[:, 1]])
  full = lambda x: jnp.full((num,), x, jnp.float32)
  return starts, goals, SphereScene(full(half_height), full(gap), full(margin))


def _bench(batches, iters: int, capacity: int) -> None:
  """Prints iterations/s on the closed sphere (problems never finish early)."""
  cfg = cbirrt.CBiRRTConfig(capacity=capacity, shortcut_iters=0)
  lim = jnp.full((3,), 1.2)
  print(f"device={jax.devices()[0].device_kind} jax={jax.__version__} "
        f"cpu={platform.processor() or platform.machine()} capacity={capacity} "
        f"step={cfg.step} edge_segments<={cfg.max_edge_segments}")
  for num in batches:
    starts, goals, scene = sphere_batch(num, gap=0.0)
    t0 = time.perf_counter()
    res = cbirrt.plan(SPHERE, cfg, starts, goals, scene, -lim, lim,
                      jax.random.key(0), max_iters=iters, time_limit=600)
    total, steps = res.iterations.sum(), res.steps.sum()
    print(f"B={num:5d}: {total / res.elapsed_s:9.0f} iterations/s, "
          f"{steps / res.elapsed_s:9.0f} steps/s ({total} iterations, {steps} "
          f"steps in {res.elapsed_s:.2f} s; {time.perf_counter() - t0:.1f} s "
          f"with compilation; mean tree size {res.tree_sizes.mean():.0f})")


if __name__ == "__main__":
  parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
  parser.add_argument("--batches", type=int, nargs="+", default=[1, 64, 1024])
  parser.add_argument("--iters", type=int, default=2000)
  parser.add_argument("--capacity", type=int, default=4096)
  args = parser.parse_args()
  _bench(args.batches, args.iters, args.capacity)
