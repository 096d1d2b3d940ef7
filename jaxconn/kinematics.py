"""Batched forward kinematics and Jacobians for revolute trees, derived from an `mjx.Model`.

`mjx.kinematics` is the reference device-side implementation but it is slow on a CPU (it
walks the generic MuJoCo tree with scans and gathers). `Chain` extracts the same model's
body offsets, joint axes and anchors once, on the host, and `fk` walks them as straight-line
code: one configuration in, every body frame out. Batching is added by the caller with
`jax.vmap`; see `bench/kinematics.py` for the measured difference (CPU and GPU).

Precision: every product here is an explicit elementwise multiply-add, never a `dot`, so the
result is exact float32 arithmetic on every backend (JAX's default matmul precision on NVIDIA
GPUs is TF32, whose error, ~4e-4 m, is larger than the 1e-4 constraint tolerance).

Frames: ``xpos`` (nbody, 3) and ``xmat`` (nbody, 3, 3) are world positions / rotations of the
body frames (MuJoCo's ``data.xpos`` / ``data.xmat`` reshaped).
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import mujoco
import numpy as np


def quat_to_mat_np(quat) -> np.ndarray:
  """wxyz quaternion(s) (..., 4) -> rotation matrices (..., 3, 3), NumPy."""
  quat = np.asarray(quat, np.float64)
  q = quat / np.linalg.norm(quat, axis=-1, keepdims=True)
  w, x, y, z = np.moveaxis(q, -1, 0)
  return np.stack([
      np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
      np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
      np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
  ], -2)


def matmul3(a: jax.Array, b) -> jax.Array:
  """(..., 3, 3) @ (..., 3, 3) as exact elementwise float arithmetic (no TF32)."""
  return jnp.sum(a[..., :, :, None] * b[..., None, :, :], axis=-2)


def matvec3(a: jax.Array, v) -> jax.Array:
  """(..., 3, 3) @ (..., 3) as exact elementwise float arithmetic."""
  return jnp.sum(a * v[..., None, :], axis=-1)


@dataclasses.dataclass(frozen=True, eq=False)
class Chain:
  """Host-side (NumPy) description of a revolute kinematic tree; shapes per field.

  Built once from an `mjx.Model` (or `mujoco.MjModel`) with `Chain.from_model`; closed over
  as constants by the functions below (it is not a pytree, so it never becomes a tracer).
  """
  nq: int
  parent: np.ndarray      # (nbody,) int, parent body id (world = 0)
  body_pos: np.ndarray    # (nbody, 3) position in parent frame
  body_mat: np.ndarray    # (nbody, 3, 3) rotation in parent frame
  body_qadr: np.ndarray   # (nbody,) qpos address of the body's hinge, -1 if welded
  jnt_axis: np.ndarray    # (nbody, 3) hinge axis in body frame (unused if welded)
  jnt_pos: np.ndarray     # (nbody, 3) hinge anchor in body frame
  site_body: np.ndarray   # (nsite,) body id
  site_pos: np.ndarray    # (nsite, 3)
  site_mat: np.ndarray    # (nsite, 3, 3)
  geom_body: np.ndarray   # (ngeom,)
  geom_pos: np.ndarray    # (ngeom, 3)
  geom_mat: np.ndarray    # (ngeom, 3, 3)
  ancestors: np.ndarray   # (nbody, nq) bool: hinge at qpos address j moves body b

  @classmethod
  def from_model(cls, model) -> "Chain":
    """Extracts the tree of an `mjx.Model` or `mujoco.MjModel` (hinge joints only)."""
    g = lambda name: np.asarray(getattr(model, name))  # noqa: E731
    nbody = int(model.nbody)
    jtype = g("jnt_type")
    if np.any(jtype != mujoco.mjtJoint.mjJNT_HINGE):
      raise ValueError("Chain supports hinge joints only; the model has other joint types.")
    body_jntnum, body_jntadr = g("body_jntnum"), g("body_jntadr")
    if np.any(body_jntnum > 1):
      raise ValueError("Chain supports at most one hinge per body.")
    qadr = np.full(nbody, -1, int)
    axis = np.zeros((nbody, 3))
    jpos = np.zeros((nbody, 3))
    for b in range(nbody):
      if body_jntnum[b] == 1:
        j = body_jntadr[b]
        qadr[b] = g("jnt_qposadr")[j]
        axis[b] = g("jnt_axis")[j] / np.linalg.norm(g("jnt_axis")[j])
        jpos[b] = g("jnt_pos")[j]
    parent = g("body_parentid").astype(int)
    anc = np.zeros((nbody, int(model.nq)), bool)
    for b in range(1, nbody):
      anc[b] = anc[parent[b]]
      if qadr[b] >= 0:
        anc[b, qadr[b]] = True
    return cls(
        nq=int(model.nq), parent=parent, body_pos=g("body_pos").astype(np.float64),
        body_mat=quat_to_mat_np(g("body_quat")), body_qadr=qadr, jnt_axis=axis, jnt_pos=jpos,
        site_body=g("site_bodyid").astype(int), site_pos=g("site_pos").astype(np.float64),
        site_mat=quat_to_mat_np(g("site_quat")) if int(model.nsite) else np.zeros((0, 3, 3)),
        geom_body=g("geom_bodyid").astype(int), geom_pos=g("geom_pos").astype(np.float64),
        geom_mat=quat_to_mat_np(g("geom_quat")), ancestors=anc)


# --- The walk, written entry by entry ------------------------------------------------------
# A 3x3 rotation is a list of 9 entries and a vector a list of 3; an entry is either a Python
# float (a model constant: body offsets, joint axes) or a scalar jax array. Products with the
# constants 0 and +-1, which make up most of a robot model's offsets and axes, are skipped at
# trace time. Under `vmap` every entry becomes one (B,) array and every operation an elementwise
# loop over the batch, which XLA vectorises well; the (..., 3, 3) broadcasts and size-3
# reductions of a matrix formulation vectorise poorly on a CPU (bench/kinematics.py: about 8x
# slower for the two-arm tasks). Each jointed body's 12 entries are stacked into one array
# behind an optimisation barrier before its children read them: without that materialisation
# point XLA fuses (duplicates) the ancestors' chains, sines included, into every consumer, and
# the walk runs 6-7x slower.


def _snap(x) -> float:
  """A model constant as a Python float, with round-off around 0 and +-1 removed."""
  x = float(x)
  for v in (0.0, 1.0, -1.0):
    if abs(x - v) < 1e-12:
      return v
  return x


def _mul(a, b):
  if isinstance(a, float) and isinstance(b, float):
    return a * b
  if isinstance(b, float):
    a, b = b, a
  if isinstance(a, float):
    if a == 0.0:
      return 0.0
    if a == 1.0:
      return b
    if a == -1.0:
      return -b
  return a * b


def _add(*terms):
  acc = 0.0
  for t in terms:
    if isinstance(t, float) and t == 0.0:
      continue
    acc = t if isinstance(acc, float) and acc == 0.0 else acc + t
  return acc


def _mm(a: list, b: list) -> list:
  return [_add(*[_mul(a[3 * i + k], b[3 * k + j]) for k in range(3)])
          for i in range(3) for j in range(3)]


def _mv(a: list, v: list) -> list:
  return [_add(*[_mul(a[3 * i + k], v[k]) for k in range(3)]) for i in range(3)]


def _consts(x) -> list:
  return [_snap(v) for v in np.asarray(x, np.float64).reshape(-1)]


def _hinge(axis: np.ndarray, c, s) -> list:
  """Entries of the rotation by angle (cos c, sin s) about the constant unit `axis`."""
  k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
  aat = np.outer(axis, axis)
  return [_add(_mul(_snap(np.eye(3)[i, j] - aat[i, j]), c), _mul(_snap(k[i, j]), s),
               _snap(aat[i, j])) for i in range(3) for j in range(3)]


def _walk(chain: Chain, q: jax.Array) -> tuple[list, list, list]:
  """One configuration -> per-body position / rotation entries and the bodies' (12,) rows."""
  dtype = q.dtype
  cos, sin = jnp.cos(q), jnp.sin(q)
  pos, mat = [[0.0] * 3], [_consts(np.eye(3))]
  rows = [jnp.asarray(np.concatenate([np.zeros(3), np.eye(3).ravel()]), dtype)]
  for b in range(1, len(chain.parent)):
    p = chain.parent[b]
    x = [_add(u, v) for u, v in zip(pos[p], _mv(mat[p], _consts(chain.body_pos[b])))]
    r = _mm(mat[p], _consts(chain.body_mat[b]))
    qa = chain.body_qadr[b]
    if qa >= 0:
      jp = _consts(chain.jnt_pos[b])
      anchor = [_add(u, v) for u, v in zip(x, _mv(r, jp))]
      r = _mm(r, _hinge(chain.jnt_axis[b], cos[qa], sin[qa]))
      x = [_add(u, _mul(-1.0, v)) for u, v in zip(anchor, _mv(r, jp))]
    row = _stack(x + r, dtype)
    if qa >= 0:  # the materialisation point (welded bodies stay constant-folded entries)
      row = jax.lax.optimization_barrier(row)
      x, r = [row[i] for i in range(3)], [row[3 + i] for i in range(9)]
    rows.append(row)
    pos.append(x)
    mat.append(r)
  return pos, mat, rows


def _stack(entries: list, dtype) -> jax.Array:
  """Entries (Python floats or scalar arrays) -> one (len,) array."""
  return jnp.stack([jnp.asarray(v, dtype) for v in entries])


def _frame_entries(pos: list, mat: list, body_ids, local_pos, local_mat) -> tuple[list, list]:
  """Entries of frames rigidly attached to bodies (constant local offsets)."""
  fp, fm = [], []
  for b, lp, lm in zip(body_ids, local_pos, local_mat):
    fp.append([_add(u, v) for u, v in zip(pos[b], _mv(mat[b], _consts(lp)))])
    fm.append(_mm(mat[b], _consts(lm)))
  return fp, fm


def _stack_frames(fp: list, fm: list, dtype) -> tuple[jax.Array, jax.Array]:
  """Frame entries -> pos (k, 3), mat (k, 3, 3)."""
  k = len(fp)
  return (_stack([v for e in fp for v in e], dtype).reshape(k, 3),
          _stack([v for e in fm for v in e], dtype).reshape(k, 3, 3))


def _frames_from_q(chain: Chain, q: jax.Array, body_ids, local_pos, local_mat):
  pos, mat, _ = _walk(chain, q)
  return _stack_frames(*_frame_entries(pos, mat, body_ids, local_pos, local_mat), q.dtype)


def fk(chain: Chain, q: jax.Array) -> tuple[jax.Array, jax.Array]:
  """Body frames for one configuration. q (nq,) -> xpos (nbody, 3), xmat (nbody, 3, 3)."""
  rows = jnp.stack(_walk(chain, q)[2])
  return rows[:, :3], rows[:, 3:].reshape(-1, 3, 3)


def site_poses(chain: Chain, q: jax.Array, site_ids=None):
  """World site poses for one configuration. q (nq,) -> pos (k, 3), mat (k, 3, 3)."""
  ids = np.arange(len(chain.site_body)) if site_ids is None else np.asarray(site_ids)
  return _frames_from_q(chain, q, chain.site_body[ids], chain.site_pos[ids], chain.site_mat[ids])


def geom_poses(chain: Chain, q: jax.Array, geom_ids=None):
  """World geom poses for one configuration. q (nq,) -> pos (k, 3), mat (k, 3, 3)."""
  ids = np.arange(len(chain.geom_body)) if geom_ids is None else np.asarray(geom_ids)
  return _frames_from_q(chain, q, chain.geom_body[ids], chain.geom_pos[ids], chain.geom_mat[ids])


def _cross(a: list, b: list) -> list:
  return [_add(_mul(a[1], b[2]), _mul(-1.0, _mul(a[2], b[1]))),
          _add(_mul(a[2], b[0]), _mul(-1.0, _mul(a[0], b[2]))),
          _add(_mul(a[0], b[1]), _mul(-1.0, _mul(a[1], b[0])))]


def site_jacobians(chain: Chain, q: jax.Array, site_ids):
  """Site poses and geometric Jacobians (like `mj_jacSite`) from one FK pass.

  q (nq,) -> pos (k, 3), mat (k, 3, 3), jacp (k, 3, nq), jacr (k, 3, nq); columns of joints
  that do not move a site are zero. Column j of a hinge with world axis w and anchor a is
  w x (p - a) (translation) and w (rotation).
  """
  ids = np.asarray(site_ids)
  pos, mat, _ = _walk(chain, q)
  sp, sm = _frame_entries(pos, mat, chain.site_body[ids], chain.site_pos[ids], chain.site_mat[ids])
  axis, anchor = {}, {}  # qpos address -> world axis / anchor entries
  for a in range(1, len(chain.parent)):
    j = chain.body_qadr[a]
    if j >= 0:
      axis[j] = _mv(mat[a], _consts(chain.jnt_axis[a]))
      anchor[j] = [_add(u, v) for u, v in zip(pos[a], _mv(mat[a], _consts(chain.jnt_pos[a])))]
  jacp, jacr = [], []
  for s, p in zip(ids, sp):
    cols_p, cols_r = [], []
    for j in range(chain.nq):
      if j in axis and chain.ancestors[chain.site_body[s], j]:
        cols_p.append(_cross(axis[j], [_add(u, _mul(-1.0, v)) for u, v in zip(p, anchor[j])]))
        cols_r.append(axis[j])
      else:
        cols_p.append([0.0] * 3)
        cols_r.append([0.0] * 3)
    jacp += [cols_p[j][r] for r in range(3) for j in range(chain.nq)]
    jacr += [cols_r[j][r] for r in range(3) for j in range(chain.nq)]
  k, dtype = len(ids), q.dtype
  return (*_stack_frames(sp, sm, dtype),
          _stack(jacp, dtype).reshape(k, 3, chain.nq), _stack(jacr, dtype).reshape(k, 3, chain.nq))


def site_jacobian(chain: Chain, q: jax.Array, site_id: int) -> tuple[jax.Array, jax.Array]:
  """Geometric Jacobian of one site like `mj_jacSite`. q (nq,) -> jacp (3, nq), jacr (3, nq)."""
  _, _, jacp, jacr = site_jacobians(chain, q, [site_id])
  return jacp[0], jacr[0]


def mjx_fk(mjx_model, q: jax.Array):
  """Reference path: `mjx.kinematics` for one configuration -> xpos (nbody,3), xmat (nbody,3,3)."""
  from jaxconn._mjx import import_mjx
  mjx = import_mjx()
  data = mjx.make_data(mjx_model).replace(qpos=q)
  data = mjx.kinematics(mjx_model, data)
  return data.xpos, data.xmat
