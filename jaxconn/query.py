"""FeatureModel: load a bundle; embed, connectivity, start/goal selection.

    from jaxconn import FeatureModel
    fm = FeatureModel.load("runs/dual_fixed")          # or ".../model.bundle"
    f = fm.embed(q)                                    # (..., n) -> (..., d)
    p = fm.connectivity(q_start, q_goal)               # exp(-||phi(a)-phi(b)||)
    i, j, score = fm.select_pair(starts, goals)        # (S, n), (G, n)

The bundle is one small file that loads without the dataset::

    JAXCONN-BUNDLE\\n
    {JSON header: format version, task, n, dims, sha256 and size of payload, sha256 of the header}\\n
    <msgpack payload (flax.serialization): {'params': ..., 'norm': {mean, std}}>

It is written atomically (temporary file + rename); a truncated, altered or
foreign file fails with an error naming the path. Queries are jit-compiled
once per input shape; inputs are validated on the host first.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import pathlib
from collections.abc import Mapping
from typing import Any

import flax.serialization
import jax
import jax.numpy as jnp
import numpy as np

from jaxconn import sharding
from jaxconn._io import atomic_write
from jaxconn.nn.models import ConnectivityModel

__all__ = ["BUNDLE_NAME", "BundleError", "FeatureModel", "check_configurations",
           "read_bundle", "restore_variables", "save_bundle"]

BUNDLE_NAME = "model.bundle"
_MAGIC = b"JAXCONN-BUNDLE\n"
_FORMAT_VERSION = 1
_MODEL_KEYS = ("hidden", "feature_dim", "proj_hidden", "proj_dim")
_HEADER_KEYS = ("format", "version", "task", "n", "model", "payload_bytes",
                "payload_sha256")
_METRICS = ("feature", "joint")
# embed shards batches of at least this many configurations over the devices.
_SHARD_MIN_ROWS = 8192


class BundleError(RuntimeError):
  """A model bundle is missing, corrupt or incompatible."""


def _bundle_path(path: str | os.PathLike) -> pathlib.Path:
  p = pathlib.Path(path)
  return p / BUNDLE_NAME if p.is_dir() else p


def save_bundle(path: str | os.PathLike, variables: Mapping[str, Any], *,
                task: str, n: int, model: Mapping[str, Any],
                extra: Mapping[str, Any] | None = None,
                kind: str = "jaxconn-bundle",
                model_keys: tuple[str, ...] = _MODEL_KEYS) -> pathlib.Path:
  """Atomically writes {'params', 'norm'} + header; returns the file's path.

  ``model`` holds the ConnectivityModel fields (hidden, feature_dim,
  proj_hidden, proj_dim), or ``model_keys`` of another model (``kind`` names
  its format, e.g. jaxconn.latent's); ``extra`` goes into the header as is
  (JSON-able).
  """
  path = _bundle_path(path)
  state = jax.tree_util.tree_map(
      lambda x: np.asarray(x, np.float32),
      {"params": variables["params"], "norm": variables["norm"]})
  payload = flax.serialization.msgpack_serialize(
      flax.serialization.to_state_dict(state))
  header = {
      "format": kind, "version": _FORMAT_VERSION, "task": task,
      "n": int(n), "model": {k: model[k] for k in model_keys},
      "payload_bytes": len(payload),
      "payload_sha256": hashlib.sha256(payload).hexdigest(),
      "extra": dict(extra or {}),
  }
  header["model"]["hidden"] = [int(w) for w in header["model"]["hidden"]]
  header["header_sha256"] = _header_digest(header)
  blob = _MAGIC + json.dumps(header, sort_keys=True).encode() + b"\n" + payload
  return atomic_write(path, lambda f: f.write(blob), mode="wb")


def _header_digest(header: Mapping[str, Any]) -> str:
  """sha256 of the header's canonical JSON without its own digest (so an altered task name,
  dimension or `extra` entry is caught like an altered payload)."""
  body = {k: v for k, v in header.items() if k != "header_sha256"}
  return hashlib.sha256(json.dumps(body, sort_keys=True).encode()).hexdigest()


def read_bundle(path: str | os.PathLike, *, kind: str = "jaxconn-bundle",
                model_keys: tuple[str, ...] = _MODEL_KEYS,
                fix: str | None = None) -> tuple[dict, dict]:
  """bundle file or run dir -> (header, {'params', 'norm'} of numpy arrays).

  ``kind`` / ``model_keys``: the format and model fields expected (default:
  a FeatureModel's); ``fix`` the remedy named in errors.
  """
  path = _bundle_path(path)
  fix = fix or ("re-export it by re-running `python -m jaxconn.train` on its run "
                "directory (training resumes from the last checkpoint)")
  if not path.is_file():
    raise BundleError(f"no model bundle at {path}: pass a run directory that "
                      f"contains {BUNDLE_NAME}, or the bundle file itself")
  blob = path.read_bytes()
  if not blob.startswith(_MAGIC):
    raise BundleError(f"{path} is not a jaxconn model bundle (bad magic); "
                      f"{fix}")
  head, sep, payload = blob[len(_MAGIC):].partition(b"\n")
  try:
    header = json.loads(head)
    missing = set(_HEADER_KEYS) - set(header)
    if missing:
      raise KeyError(f"missing keys {sorted(missing)}")
    wrong_kind = header["format"] != kind
    if not wrong_kind and set(model_keys) - set(header["model"]):
      raise KeyError("missing keys in model")
    ok = (sep and len(payload) == header["payload_bytes"] and
          hashlib.sha256(payload).hexdigest() == header["payload_sha256"])
    # bundles written before the header digest existed have none; they still load
    ok = ok and ("header_sha256" not in header or
                 header["header_sha256"] == _header_digest(header))
  except (ValueError, KeyError, TypeError, AttributeError) as e:
    raise BundleError(f"{path}: corrupt bundle header ({e}); {fix}") from e
  if wrong_kind:
    raise BundleError(f"{path} is a {header['format']!r} bundle, not a {kind!r} "
                      "one: pass the bundle of the other model")
  if not ok:
    raise BundleError(f"{path}: corrupt bundle (payload size or a checksum "
                      f"mismatch; truncated or modified?); {fix}")
  if header["version"] > _FORMAT_VERSION:
    raise BundleError(f"{path}: bundle format {header['version']} is newer "
                      f"than this jaxconn reads ({_FORMAT_VERSION}); upgrade")
  return header, flax.serialization.msgpack_restore(payload)


def nonfinite_leaves(tree: Any) -> list[str]:
  """Paths (``jax.tree_util.keystr``) of the leaves of ``tree`` holding NaN or inf."""
  return [jax.tree_util.keystr(k) for k, v in
          jax.tree_util.tree_leaves_with_path(jax.device_get(tree))
          if not np.all(np.isfinite(np.asarray(v)))]


def restore_variables(expected: Any, variables: Mapping[str, Any]) -> dict:
  """A bundle's {'params', 'norm'} checked against the module's ``eval_shape``d init."""
  expected = {"params": expected["params"], "norm": expected["norm"]}
  try:
    variables = flax.serialization.from_state_dict(expected, variables)
    bad = [jax.tree_util.keystr(k) for (k, e), v in zip(
        jax.tree_util.tree_leaves_with_path(expected),
        jax.tree_util.tree_leaves(variables)) if e.shape != np.shape(v)]
  except (ValueError, KeyError, TypeError) as e:
    raise BundleError(
        f"bundle parameters do not match its header: {e}") from e
  if bad:
    raise BundleError(
        f"bundle parameter shapes do not match its header: {bad}")
  nonfinite = nonfinite_leaves(variables)
  if nonfinite:
    raise BundleError(f"bundle parameters {nonfinite[:3]} hold NaN or inf (a diverged "
                      "training run); retrain with a lower config.train.lr")
  return variables


def _as_host(x: Any, what: str, n: int) -> np.ndarray:
  """Validates (..., n) finite configurations; returns float32 numpy."""
  a = np.asarray(x, np.float32)
  if a.ndim < 1 or a.shape[-1] != n:
    raise ValueError(f"{what} must have shape (..., {n}), got {a.shape}")
  if not np.all(np.isfinite(a)):
    raise ValueError(f"{what} contains NaN or inf")
  return a


def _as_mask(mask: Any, shape: tuple[int, ...], what: str) -> np.ndarray | None:
  """None (no mask) stays None; else a bool array of ``shape``."""
  if mask is None:
    return None
  m = np.asarray(mask)
  if m.shape != shape:
    raise ValueError(f"{what} must have shape {shape}, got {m.shape}")
  return m.astype(bool)


def _closest_pair(fa: jax.Array, fb: jax.Array, smask: jax.Array | None,
                  gmask: jax.Array | None) -> jax.Array:
  """(Q,S,d), (Q,G,d), (Q,S)|None, (Q,G)|None -> (Q, 3) [i, j, distance].

  One float32 output, so the host fetches a single array (i and j are exact
  in float32 below 2^24).

  The search uses ||a||^2 + ||b||^2 - 2 a.b (one matmul: 7x faster than
  explicit differences on a CPU at 100 x 100); the returned distance is then
  recomputed exactly from the chosen pair. Pairs whose distances differ by
  less than float32 round-off of ||a||^2 may be ranked either way.
  """
  sq = (jnp.sum(fa * fa, -1)[:, :, None] + jnp.sum(fb * fb, -1)[:, None, :]
        - 2 * jnp.einsum("qsd,qgd->qsg", fa, fb))
  if smask is not None:
    sq = jnp.where(smask[:, :, None], sq, jnp.inf)
  if gmask is not None:
    sq = jnp.where(gmask[:, None, :], sq, jnp.inf)
  k = jnp.argmin(sq.reshape(sq.shape[0], -1), axis=-1)
  i, j = k // fb.shape[1], k % fb.shape[1]
  rows = jnp.arange(fa.shape[0])
  d = jnp.linalg.norm(fa[rows, i] - fb[rows, j], axis=-1)
  return jnp.stack([i.astype(d.dtype), j.astype(d.dtype), d], axis=-1)


class FeatureModel:
  """A trained encoder phi: configurations (..., n) -> features (..., d)."""

  def __init__(self, header: Mapping[str, Any], variables: Mapping[str, Any]):
    self.header = dict(header)
    self.task: str = header["task"]
    self.n: int = int(header["n"])
    self.module = ConnectivityModel(**{
        k: tuple(v) if k == "hidden" else v
        for k, v in header["model"].items()})
    self.feature_dim: int = self.module.feature_dim
    expected = jax.eval_shape(self.module.init, jax.random.key(0),
                              jnp.zeros((1, self.n), jnp.float32))
    variables = restore_variables(expected, variables)
    self.variables = jax.tree_util.tree_map(
        lambda x: jnp.asarray(x, jnp.float32), variables)
    self._embed = jax.jit(functools.partial(
        self.module.apply, method=ConnectivityModel.embed))
    self._select = jax.jit(self._select_impl, static_argnames="metric")
    self._replicated = {}  # mesh -> variables replicated on it (embed)

  @classmethod
  def load(cls, path: str | os.PathLike) -> "FeatureModel":
    """Run directory (holding model.bundle) or bundle file -> FeatureModel."""
    header, variables = read_bundle(path)
    try:
      return cls(header, variables)
    except BundleError as e:
      raise BundleError(f"{_bundle_path(path)}: {e}") from e

  def __repr__(self) -> str:
    return (f"FeatureModel(task={self.task!r}, n={self.n}, "
            f"feature_dim={self.feature_dim})")

  def embed(self, q: Any, *, mesh: jax.sharding.Mesh | None = None
            ) -> jax.Array:
    """q (..., n) -> phi(q) (..., d).

    Batches of at least ``_SHARD_MIN_ROWS`` configurations are sharded over
    ``mesh`` (None: all visible devices; ``jaxconn.sharding``), the weights
    replicated; smaller ones run on the default device, where a transfer to
    every device would cost more than it saves.
    """
    q = _as_host(q, "q", self.n)
    flat = q.reshape(-1, self.n)
    if len(flat) < _SHARD_MIN_ROWS:
      flat = self._embed(self.variables, flat)
    else:
      mesh = sharding.batch_mesh() if mesh is None else mesh
      if mesh not in self._replicated:
        self._replicated[mesh] = sharding.replicate(self.variables, mesh)
      flat, pad = sharding.shard_batch(flat, mesh)
      flat = sharding.unpad(self._embed(self._replicated[mesh], flat), pad)
    return flat.reshape(*q.shape[:-1], self.feature_dim)

  def distance(self, qa: Any, qb: Any) -> jax.Array:
    """qa (..., n), qb (..., n) (broadcast) -> ||phi(qa) - phi(qb)|| (...)."""
    qa, qb = _as_host(qa, "qa", self.n), _as_host(qb, "qb", self.n)
    try:
      np.broadcast_shapes(qa.shape[:-1], qb.shape[:-1])
    except ValueError:
      raise ValueError(f"qa {qa.shape} and qb {qb.shape}: batch shapes "
                       f"{qa.shape[:-1]} and {qb.shape[:-1]} do not broadcast") from None
    fa, fb = self.embed(qa), self.embed(qb)
    return jnp.linalg.norm(fa - fb, axis=-1)

  def connectivity(self, qa: Any, qb: Any) -> jax.Array:
    """qa (..., n), qb (..., n) -> exp(-||phi(qa) - phi(qb)||) (...), eq. 3."""
    return jnp.exp(-self.distance(qa, qb))

  def _select_impl(self, variables, starts, goals, smask, gmask, *, metric):
    if metric == "feature":  # one encoder pass over starts and goals
      f = self.module.apply(variables, jnp.concatenate([starts, goals], 1),
                            method=ConnectivityModel.embed)
      starts, goals = f[:, :starts.shape[1]], f[:, starts.shape[1]:]
    return _closest_pair(starts, goals, smask, gmask)

  def select_pair(self, starts: Any, goals: Any, start_mask: Any = None,
                  goal_mask: Any = None, metric: str = "feature"):
    """starts (S,n)|(Q,S,n), goals (G,n)|(Q,G,n), masks (S,)|(Q,S) ... ->
    (i, j, score): the unmasked pair with the smallest feature (or joint)
    distance; ints and a float, or (Q,) arrays with a leading query axis."""
    if metric not in _METRICS:
      raise ValueError(f"unknown metric {metric!r}; use one of {_METRICS}")
    starts = _as_host(starts, "starts", self.n)
    goals = _as_host(goals, "goals", self.n)
    if starts.ndim != goals.ndim or starts.ndim not in (2, 3):
      raise ValueError(
          f"starts {starts.shape} and goals {goals.shape} must both be (S, n) "
          "and (G, n), or both (Q, S, n) and (Q, G, n)")
    batched = starts.ndim == 3
    if not batched:
      starts, goals = starts[None], goals[None]
    if starts.shape[0] != goals.shape[0]:
      raise ValueError(f"query axis differs: starts {starts.shape[0]}, "
                       f"goals {goals.shape[0]}")
    lead = slice(0, 2) if batched else slice(1, 2)
    masks = []
    for name, x, mask in (("starts", starts, start_mask),
                          ("goals", goals, goal_mask)):
      m = _as_mask(mask, x.shape[lead], f"{name[:-1]}_mask")
      m = None if m is None else m.reshape(x.shape[:2])
      empty = ~m.any(axis=-1) if m is not None else np.full(
          x.shape[0], x.shape[1] == 0)
      if empty.any():
        raise ValueError(f"{name}: empty or fully masked candidate set in "
                         f"queries {np.flatnonzero(empty).tolist()}")
      masks.append(m)
    out = np.asarray(self._select(self.variables, starts, goals, *masks,
                                  metric=metric))
    i, j = out[:, 0].astype(np.int64), out[:, 1].astype(np.int64)
    score = out[:, 2]
    if batched:
      return i, j, score
    return int(i[0]), int(j[0]), float(score[0])


check_configurations = _as_host  # public name (jaxconn.latent)
