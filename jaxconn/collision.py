"""Signed distances between the task's primitives: capsules (spheres), oriented boxes, AABBs.

Moving geometry (robot links, held object) is a set of capsules (a sphere is a capsule of
zero length) and oriented boxes whose poses come from forward kinematics. Scene geometry
(mount boxes, tables, shelf, per-scene obstacles) is axis-aligned boxes given as data:
``boxes`` (S, 2, 3) = [centre, half-size] with an ``active`` mask (S,), so a new scene is new
data, never a recompilation.

Distances (positive = separated, negative = penetration):
- capsule / capsule: exact segment-segment distance minus the radii;
- capsule / box: the box's signed distance field is convex, so its minimum along the capsule
  axis is bracketed by golden-section search (`GOLDEN_ITERS` steps, one SDF evaluation each;
  the bracket shrinks to 0.618^18 = 1.7e-4 of the segment) and returned as a lower bound: the
  SDF is 1-Lipschitz, so the best value found minus half the bracket's length in metres is
  never above the true minimum (at most ~0.03 mm below it for a 0.3 m link). Minus the radius
  this is the distance when separated, conservative near contact, and when penetrating a
  depth that differs from MuJoCo's contact depth (ours: radius plus the deepest axis point's
  distance to the box surface);
- box / box: minimum over the 24 edges of either box of the edge-to-other-box distance. For
  separated boxes this is the exact distance (a closest pair always has a point on an edge);
  for intersecting boxes it is negative (some edge pierces the other box) but its magnitude is
  only a bound on the penetration depth.
All functions take one configuration's geometry; vmap at the call site.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np

from jaxconn.kinematics import matvec3

GOLDEN_ITERS = 18
_INVPHI = (np.sqrt(5.0) - 1.0) / 2.0
_BOX_EDGES = np.array([  # 12 edges of the unit cube [-1, 1]^3 as (start, end) corner signs
    [[-1, -1, -1], [1, -1, -1]], [[-1, 1, -1], [1, 1, -1]], [[-1, -1, 1], [1, -1, 1]],
    [[-1, 1, 1], [1, 1, 1]], [[-1, -1, -1], [-1, 1, -1]], [[1, -1, -1], [1, 1, -1]],
    [[-1, -1, 1], [-1, 1, 1]], [[1, -1, 1], [1, 1, 1]], [[-1, -1, -1], [-1, -1, 1]],
    [[1, -1, -1], [1, -1, 1]], [[-1, 1, -1], [-1, 1, 1]], [[1, 1, -1], [1, 1, 1]],
], np.float64)


def _safe_norm(x: jax.Array, axis=-1) -> jax.Array:
  s = jnp.sum(x * x, axis=axis)
  return jnp.sqrt(jnp.where(s > 0, s, 0.0))


def segment_segment(p1, q1, p2, q2) -> jax.Array:
  """Distance between segments [p1, q1] and [p2, q2] (each (3,)), robust to points."""
  d1, d2, r = q1 - p1, q2 - p2, p1 - p2
  a, e, f = jnp.dot(d1, d1), jnp.dot(d2, d2), jnp.dot(d2, r)
  c, b = jnp.dot(d1, r), jnp.dot(d1, d2)
  eps = 1e-12
  denom = a * e - b * b
  s = jnp.where(denom > eps * jnp.maximum(a * e, eps), jnp.clip((b * f - c * e) / jnp.where(denom > 0, denom, 1.0), 0.0, 1.0), 0.0)
  t = jnp.where(e > eps, (b * s + f) / jnp.where(e > eps, e, 1.0), 0.0)
  sa = lambda num: jnp.where(a > eps, jnp.clip(num / jnp.where(a > eps, a, 1.0), 0.0, 1.0), 0.0)  # noqa: E731
  s = jnp.where(t < 0.0, sa(-c), jnp.where(t > 1.0, sa(b - c), s))
  s = jnp.where(e > eps, s, sa(-c))  # second segment is a point
  t = jnp.clip(t, 0.0, 1.0)
  return _safe_norm((p1 + s * d1) - (p2 + t * d2))


def box_sdf(p: jax.Array, half: jax.Array) -> jax.Array:
  """Signed distance from point p (3,) to the box [-half, half] in its own frame."""
  d = jnp.abs(p) - half
  return _safe_norm(jnp.maximum(d, 0.0)) + jnp.minimum(jnp.max(d), 0.0)


def segment_box(p0, p1, half) -> jax.Array:
  """Lower bound (tight to ~1e-4 of the segment length) of min over [p0, p1] of the box SDF.

  p0, p1 in the box frame. Golden-section search keeps a bracket [a, b] of the minimiser and
  two interior points with their values, so each step costs one SDF evaluation.
  """
  seg = p1 - p0
  f = lambda t: box_sdf(p0 + t * seg, half)  # noqa: E731
  zero, one = jnp.zeros((), p0.dtype), jnp.ones((), p0.dtype)
  c, d = one - _INVPHI, zero + _INVPHI
  a, b, fc, fd = zero, one, f(c), f(d)
  for _ in range(GOLDEN_ITERS):  # unrolled: one fused kernel (a lax loop is ~30% slower on CPU)
    left = fc < fd                      # minimiser in [a, d]: drop (d, b]
    a, b = jnp.where(left, a, c), jnp.where(left, d, b)
    x = jnp.where(left, b - _INVPHI * (b - a), a + _INVPHI * (b - a))
    fx = f(x)
    c, d = jnp.where(left, x, d), jnp.where(left, c, x)
    fc, fd = jnp.where(left, fx, fd), jnp.where(left, fc, fx)
  best = jnp.minimum(jnp.minimum(fc, fd), jnp.minimum(f(zero), f(one)))
  return best - 0.5 * (b - a) * _safe_norm(seg)


def capsule_segment(pos, mat, half_len):
  """Capsule axis end points from its frame (local z) -> (p0 (3,), p1 (3,))."""
  axis = mat[:, 2] * half_len
  return pos - axis, pos + axis


def box_box(pa, ra, ha, pb, rb, hb) -> jax.Array:
  """Signed distance bound between oriented boxes (p (3,), r (3, 3), half (3,)); see module doc."""
  edges = _BOX_EDGES.astype(pa.dtype)

  def one_way(p1, r1, h1, p2, r2, h2):
    ends = edges * h1  # (12, 2, 3) in box-1 frame
    world = p1 + jnp.einsum("ij,ekj->eki", r1, ends, precision=jax.lax.Precision.HIGHEST)
    local = jnp.einsum("ji,ekj->eki", r2, world - p2, precision=jax.lax.Precision.HIGHEST)
    return jnp.min(jax.vmap(lambda e: segment_box(e[0], e[1], h2))(local))

  return jnp.minimum(one_way(pa, ra, ha, pb, rb, hb), one_way(pb, rb, hb, pa, ra, ha))


@dataclasses.dataclass(frozen=True, eq=False)
class CollisionModel:
  """Which primitives exist and which pairs are checked (host-side, static)."""
  cap_geom: np.ndarray      # (C,) geom ids of capsules / spheres
  cap_radius: np.ndarray    # (C,)
  cap_half: np.ndarray      # (C,) half length along local z (0 for spheres)
  box_geom: np.ndarray      # (B,) geom ids of moving (oriented) boxes
  box_half: np.ndarray      # (B, 3)
  cc_pairs: np.ndarray      # (P1, 2) capsule-capsule pairs (indices into cap_*)
  cb_pairs: np.ndarray      # (P2, 2) capsule-box pairs (cap index, box index)
  bb_pairs: np.ndarray      # (P3, 2) box-box pairs (box indices)
  cap_static: np.ndarray    # (C,) bool: capsule is checked against scene boxes
  box_static: np.ndarray    # (B,) bool: moving box is checked against scene boxes
  cap_names: tuple = ()
  box_names: tuple = ()

  @property
  def num_self_pairs(self) -> int:
    return len(self.cc_pairs) + len(self.cb_pairs) + len(self.bb_pairs)


def self_distances(cm: CollisionModel, gpos: jax.Array, gmat: jax.Array) -> jax.Array:
  """Signed distances of the self pairs (cc, cb, then bb) -> (P1 + P2 + P3,). gpos (ngeom, 3)."""
  out = []
  if len(cm.cc_pairs):
    cp, cmat = gpos[cm.cap_geom], gmat[cm.cap_geom]
    p0, p1 = jax.vmap(capsule_segment)(cp, cmat, jnp.asarray(cm.cap_half, gpos.dtype))
    i, j = cm.cc_pairs[:, 0], cm.cc_pairs[:, 1]
    d = jax.vmap(segment_segment)(p0[i], p1[i], p0[j], p1[j])
    out.append(d - cm.cap_radius[i] - cm.cap_radius[j])
  if len(cm.cb_pairs):
    i, k = cm.cb_pairs[:, 0], cm.cb_pairs[:, 1]
    cp, cmat = gpos[cm.cap_geom[i]], gmat[cm.cap_geom[i]]
    p0, p1 = jax.vmap(capsule_segment)(cp, cmat, jnp.asarray(cm.cap_half[i], gpos.dtype))
    bp, bm = gpos[cm.box_geom[k]], gmat[cm.box_geom[k]]
    to_local = lambda p, c, r: matvec3(r.T, p - c)  # noqa: E731
    l0 = jax.vmap(to_local)(p0, bp, bm)
    l1 = jax.vmap(to_local)(p1, bp, bm)
    d = jax.vmap(segment_box)(l0, l1, jnp.asarray(cm.box_half[k], gpos.dtype))
    out.append(d - cm.cap_radius[i])
  if len(cm.bb_pairs):
    i, k = cm.bb_pairs[:, 0], cm.bb_pairs[:, 1]
    half = jnp.asarray(cm.box_half, gpos.dtype)
    bp, bm = gpos[cm.box_geom], gmat[cm.box_geom]
    out.append(jax.vmap(box_box)(bp[i], bm[i], half[i], bp[k], bm[k], half[k]))
  if not out:
    return jnp.full((0,), jnp.inf, gpos.dtype)
  return jnp.concatenate(out)


def scene_distances(cm: CollisionModel, gpos: jax.Array, gmat: jax.Array, boxes: jax.Array,
                    active: jax.Array) -> jax.Array:
  """Signed distances of moving primitives to scene AABBs -> (C_s + B_s, S); inactive = +inf.

  boxes (S, 2, 3) [centre, half]; active (S,) bool.
  """
  cen, half = boxes[:, 0], boxes[:, 1]
  rows = []
  ci = np.nonzero(cm.cap_static)[0]
  if len(ci):
    p0, p1 = jax.vmap(capsule_segment)(gpos[cm.cap_geom[ci]], gmat[cm.cap_geom[ci]],
                                       jnp.asarray(cm.cap_half[ci], gpos.dtype))
    d = jax.vmap(lambda a, b: jax.vmap(lambda c, h: segment_box(a - c, b - c, h))(cen, half))(p0, p1)
    rows.append(d - cm.cap_radius[ci][:, None])
  bi = np.nonzero(cm.box_static)[0]
  if len(bi):
    eye = jnp.eye(3, dtype=gpos.dtype)
    bp, bm = gpos[cm.box_geom[bi]], gmat[cm.box_geom[bi]]
    bh = jnp.asarray(cm.box_half[bi], gpos.dtype)
    d = jax.vmap(lambda p, r, h: jax.vmap(lambda c, hh: box_box(p, r, h, c, eye, hh))(cen, half))(bp, bm, bh)
    rows.append(d)
  if not rows:
    return jnp.full((0, boxes.shape[0]), jnp.inf, gpos.dtype)
  d = jnp.concatenate(rows)
  return jnp.where(active[None, :], d, jnp.inf)
