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
The pair kernels broadcast over leading axes; `self_distances` and `scene_distances` take one
configuration's geometry (vmap them over a batch).
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np


GOLDEN_ITERS = 18
_INVPHI = (np.sqrt(5.0) - 1.0) / 2.0
_BOX_EDGES = np.array([  # 12 edges of the unit cube [-1, 1]^3 as (start, end) corner signs
    [[-1, -1, -1], [1, -1, -1]], [[-1, 1, -1], [1, 1, -1]], [[-1, -1, 1], [1, -1, 1]],
    [[-1, 1, 1], [1, 1, 1]], [[-1, -1, -1], [-1, 1, -1]], [[1, -1, -1], [1, 1, -1]],
    [[-1, -1, 1], [-1, 1, 1]], [[1, -1, 1], [1, 1, 1]], [[-1, -1, -1], [-1, -1, 1]],
    [[1, -1, -1], [1, -1, 1]], [[-1, 1, -1], [-1, 1, 1]], [[1, 1, -1], [1, 1, 1]],
], np.float64)


def _xyz(a: jax.Array) -> list:
  """(..., 3) -> [x, y, z], each (...)."""
  return [a[..., 0], a[..., 1], a[..., 2]]


def _dot(a: list, b: list) -> jax.Array:
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _sqrt0(s: jax.Array) -> jax.Array:
  """sqrt with a zero gradient-safe branch at s <= 0."""
  return jnp.sqrt(jnp.where(s > 0, s, 0.0))


# The distance kernels below work on 3-vectors given entry by entry (lists [x, y, z] of
# arrays that broadcast against each other), so every operation is elementwise over the
# batch, pair and edge axes and XLA vectorises it along them. Written with a trailing (3,)
# axis instead, XLA:CPU vectorised the tiny minor axis and ran capsule-vs-scene checks
# about 18x slower (fixed_orientation, 459 configurations x 266 pairs: 67 ms -> 3.7 ms).


def _segment_segment(p1: list, q1: list, p2: list, q2: list) -> jax.Array:
  d1 = [b - a for a, b in zip(p1, q1)]
  d2 = [b - a for a, b in zip(p2, q2)]
  r = [a - b for a, b in zip(p1, p2)]
  a, e, f = _dot(d1, d1), _dot(d2, d2), _dot(d2, r)
  c, b = _dot(d1, r), _dot(d1, d2)
  eps = 1e-12
  denom = a * e - b * b
  s = jnp.where(denom > eps * jnp.maximum(a * e, eps),
                jnp.clip((b * f - c * e) / jnp.where(denom > 0, denom, 1.0), 0.0, 1.0), 0.0)
  t = jnp.where(e > eps, (b * s + f) / jnp.where(e > eps, e, 1.0), 0.0)
  sa = lambda num: jnp.where(a > eps, jnp.clip(num / jnp.where(a > eps, a, 1.0), 0.0, 1.0), 0.0)  # noqa: E731
  s = jnp.where(t < 0.0, sa(-c), jnp.where(t > 1.0, sa(b - c), s))
  s = jnp.where(e > eps, s, sa(-c))  # second segment is a point
  t = jnp.clip(t, 0.0, 1.0)
  gap = [(u + s * du) - (v + t * dv) for u, du, v, dv in zip(p1, d1, p2, d2)]
  return _sqrt0(_dot(gap, gap))


def _box_sdf(p: list, half: list) -> jax.Array:
  d = [jnp.abs(x) - h for x, h in zip(p, half)]
  o = [jnp.maximum(x, 0.0) for x in d]
  return _sqrt0(_dot(o, o)) + jnp.minimum(jnp.maximum(jnp.maximum(d[0], d[1]), d[2]), 0.0)


def _segment_box(p0: list, p1: list, half: list) -> jax.Array:
  shape = jnp.broadcast_shapes(*[jnp.shape(x) for x in [*p0, *p1, *half]])
  dtype = jnp.result_type(*p0, *p1, *half)
  seg = [b - a for a, b in zip(p0, p1)]
  # Materialise the inputs once: otherwise XLA fuses their producers (frame changes, box
  # edge corners, forward kinematics) into each of the ~20 SDF evaluations below and
  # recomputes them there (is_valid, fixed_orientation, 459 configurations: 19 ms without).
  rows = jax.lax.optimization_barrier(jnp.stack([jnp.broadcast_to(x, shape) for x in p0 + seg]))
  p0, seg = [rows[i] for i in range(3)], [rows[3 + i] for i in range(3)]
  f = lambda t: _box_sdf([a + t * s for a, s in zip(p0, seg)], half)  # noqa: E731
  a, b = jnp.zeros(shape, dtype), jnp.ones(shape, dtype)
  c, d = a + (1.0 - _INVPHI), a + _INVPHI
  fc, fd = f(c), f(d)
  for _ in range(GOLDEN_ITERS):  # unrolled: one fused kernel (a lax loop is ~30% slower on CPU)
    left = fc < fd                      # minimiser in [a, d]: drop (d, b]
    a, b = jnp.where(left, a, c), jnp.where(left, d, b)
    x = jnp.where(left, b - _INVPHI * (b - a), a + _INVPHI * (b - a))
    fx = f(x)
    c, d = jnp.where(left, x, d), jnp.where(left, c, x)
    fc, fd = jnp.where(left, fx, fd), jnp.where(left, fc, fx)
  best = jnp.minimum(jnp.minimum(fc, fd), jnp.minimum(f(0.0), f(1.0)))
  return best - 0.5 * (b - a) * _sqrt0(_dot(seg, seg))


def segment_segment(p1, q1, p2, q2) -> jax.Array:
  """Distance between segments [p1, q1] and [p2, q2] (each (..., 3), broadcast), robust to points."""
  return _segment_segment(_xyz(p1), _xyz(q1), _xyz(p2), _xyz(q2))


def box_sdf(p: jax.Array, half: jax.Array) -> jax.Array:
  """Signed distance from point p (..., 3) to the box [-half, half] in its own frame."""
  return _box_sdf(_xyz(p), _xyz(half))


def segment_box(p0, p1, half) -> jax.Array:
  """Lower bound (tight to ~1e-4 of the segment length) of min over [p0, p1] of the box SDF.

  p0, p1, half (..., 3), broadcast, in the box frame. Golden-section search keeps a bracket
  [a, b] of the minimiser and two interior points with their values, so each step costs one
  SDF evaluation.
  """
  return _segment_box(_xyz(p0), _xyz(p1), _xyz(half))


def smallest(d: jax.Array) -> jax.Array:
  """Minimum of all entries of d -> ().

  Via ``lax.top_k`` rather than ``jnp.min``: XLA:CPU fuses a min-reduction with its
  producer and the fused reduction loop does not vectorise the distance kernels (one
  min over fixed_orientation's 266 capsule / box distances: 29 ms for 459 configurations
  against 3.7 ms with the distances materialised first, which top_k's separate kernel
  forces). NaN entries: the caller rejects non-finite configurations before trusting it.
  """
  return -jax.lax.top_k(-d.reshape(-1), 1)[0][0]


def capsule_segment(pos, mat, half_len):
  """Capsule axis end points from its frame (local z) -> (p0 (..., 3), p1 (..., 3))."""
  axis = mat[..., :, 2] * jnp.asarray(half_len)[..., None]
  return pos - axis, pos + axis


def _in_frame(p, pos, mat) -> list:
  """Points p (..., 3) in the frame (pos (..., 3), mat (..., 3, 3)): mat^T (p - pos) as [x, y, z]."""
  rel = [p[..., j] - pos[..., j] for j in range(3)]
  return [sum(mat[..., j, i] * rel[j] for j in range(3)) for i in range(3)]


def _edges_in(p1, r1, h1, p2, r2):
  """Box-1 edges (corners p1 + r1 (s * h1)) in box-2's frame -> (start, end) 3-lists of (..., 12)."""
  t = _in_frame(p1, p2, r2)                                                     # r2^T (p1 - p2)
  rot = [[sum(r2[..., k, i] * r1[..., k, j] for k in range(3)) for j in range(3)]
         for i in range(3)]                                                     # r2^T r1
  ends = []
  for e in range(2):
    signs = [_BOX_EDGES[:, e, j] for j in range(3)]                             # (12,) constants
    ends.append([t[i][..., None] + sum((rot[i][j] * h1[..., j])[..., None] * signs[j]
                                       for j in range(3)) for i in range(3)])
  return ends


def box_box(pa, ra, ha, pb, rb, hb) -> jax.Array:
  """Signed distance bound between oriented boxes (p (..., 3), r (..., 3, 3), half (..., 3)), broadcast; see module doc."""
  def one_way(p1, r1, h1, p2, r2, h2):
    start, end = _edges_in(p1, r1, h1, p2, r2)
    half = [h2[..., i][..., None] for i in range(3)]
    return jnp.min(_segment_box(start, end, half), axis=-1)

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
    p0, p1 = capsule_segment(gpos[cm.cap_geom], gmat[cm.cap_geom], cm.cap_half.astype(gpos.dtype))
    i, j = cm.cc_pairs[:, 0], cm.cc_pairs[:, 1]
    d = segment_segment(p0[i], p1[i], p0[j], p1[j])
    out.append(d - (cm.cap_radius[i] + cm.cap_radius[j]).astype(gpos.dtype))
  if len(cm.cb_pairs):
    i, k = cm.cb_pairs[:, 0], cm.cb_pairs[:, 1]
    p0, p1 = capsule_segment(gpos[cm.cap_geom[i]], gmat[cm.cap_geom[i]], cm.cap_half[i].astype(gpos.dtype))
    bp, bm = gpos[cm.box_geom[k]], gmat[cm.box_geom[k]]
    half = [jnp.asarray(cm.box_half[k, r], gpos.dtype) for r in range(3)]
    d = _segment_box(_in_frame(p0, bp, bm), _in_frame(p1, bp, bm), half)
    out.append(d - cm.cap_radius[i].astype(gpos.dtype))
  if len(cm.bb_pairs):
    i, k = cm.bb_pairs[:, 0], cm.bb_pairs[:, 1]
    half = jnp.asarray(cm.box_half, gpos.dtype)
    bp, bm = gpos[cm.box_geom], gmat[cm.box_geom]
    out.append(box_box(bp[i], bm[i], half[i], bp[k], bm[k], half[k]))
  if not out:
    return jnp.full((0,), jnp.inf, gpos.dtype)
  return jnp.concatenate(out)


def scene_distances(cm: CollisionModel, gpos: jax.Array, gmat: jax.Array, boxes: jax.Array,
                    active: jax.Array) -> jax.Array:
  """Signed distances of moving primitives to scene AABBs -> (C_s + B_s, S); inactive = +inf.

  boxes (S, 2, 3) [centre, half]; active (S,) bool.
  """
  rows = []
  ci = np.nonzero(cm.cap_static)[0]
  if len(ci):
    p0, p1 = capsule_segment(gpos[cm.cap_geom[ci]], gmat[cm.cap_geom[ci]], cm.cap_half[ci].astype(gpos.dtype))
    rows.append(capsules_to_aabbs(p0, p1, cm.cap_radius[ci].astype(gpos.dtype), boxes))
  bi = np.nonzero(cm.box_static)[0]
  if len(bi):
    rows.append(boxes_to_aabbs(gpos[cm.box_geom[bi]], gmat[cm.box_geom[bi]],
                               jnp.asarray(cm.box_half[bi], gpos.dtype), boxes))
  if not rows:
    return jnp.full((0, boxes.shape[0]), jnp.inf, gpos.dtype)
  d = jnp.concatenate(rows)
  return jnp.where(active[None, :], d, jnp.inf)


def capsules_to_aabbs(p0: jax.Array, p1: jax.Array, radius: jax.Array, boxes: jax.Array) -> jax.Array:
  """Capsules (axis ends p0, p1 (C, 3), radius (C,)) vs AABBs (S, 2, 3) -> (C, S) distance bounds."""
  cen, half = boxes[:, 0], boxes[:, 1]
  rel = lambda p: [p[:, None, i] - cen[None, :, i] for i in range(3)]  # noqa: E731
  return _segment_box(rel(p0), rel(p1), [half[None, :, i] for i in range(3)]) - radius[:, None]


def boxes_to_aabbs(pos: jax.Array, mat: jax.Array, half: jax.Array, boxes: jax.Array) -> jax.Array:
  """Oriented boxes (pos (K, 3), mat (K, 3, 3), half (K, 3)) vs AABBs (S, 2, 3) -> (K, S) distance bounds."""
  eye = jnp.eye(3, dtype=pos.dtype)
  return box_box(pos[:, None], mat[:, None], half[:, None], boxes[None, :, 0], eye, boxes[None, :, 1])
