"""Multi-scale pseudo-labels: UMAP embeddings clustered by HDBSCAN (Sec. IV-A).

For every scale ``(n_neighbors, min_dist)`` of a grid the configurations are
embedded with UMAP into ``n_components`` dimensions and the embedding is
clustered with HDBSCAN; the K label vectors are the supervision of the
multi-scale contrastive loss (noise points get label -1).

What is shared between the scales, and why (measured in
``results/labels_cpu.md``; ``python bench/labels.py`` reproduces it):

1. One exact k-nearest-neighbour graph for the largest ``n_neighbors``,
   computed in JAX (:func:`knn_graph`; blocked pairwise distances +
   ``lax.top_k``, on the GPU when there is one). Every smaller scale uses a
   prefix of its rows, which is exactly its own k-NN graph.
2. One fuzzy simplicial set (UMAP's graph) per ``n_neighbors``, computed in
   JAX (:func:`fuzzy_graph`) and used by both ``min_dist`` values: the graph
   does not depend on ``min_dist``. This also skips umap-learn's numba
   compilation of its graph kernels, which costs 15-30 s in every fresh
   process.
3. The scales run in ``n_jobs`` worker processes, each single-threaded. With a
   fixed seed umap-learn's (0.5.x-compatible) layout is single-threaded, so
   processes are how a seeded run uses several cores. Worker processes are
   started with the 'spawn' method (JAX state must not be forked), so a script
   that calls :func:`compute_labels` with ``n_jobs != 1`` needs the usual
   ``if __name__ == "__main__":`` guard.
4. Fewer layout epochs than UMAP's default (``n_epochs``, see
   :func:`default_label_config`) and an initialisation shared by all scales.

Seeding: each scale's layout is seeded with ``np.random.RandomState(seed)``
and runs single-threaded, HDBSCAN is deterministic, so the labels depend only
on ``(x, cfg, seed)``: not on ``n_jobs``, on which worker ran which scale, or
on the other scales of the grid.

Cache: ``cache_dir/labels-<key>.npz`` with ``key = sha256(x bytes, shape,
dtype, resolved config without n_jobs, seed, format version)``. A cache file
that cannot be read is reported with a warning that names it and is then
recomputed and overwritten (the cache is a pure function of its key, so
nothing is lost by recomputing).
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import functools
import hashlib
import itertools
import json
import multiprocessing
import os
import time
from collections.abc import Mapping
from typing import Any
import warnings

import jax
import jax.numpy as jnp
import ml_collections
import numpy as np
import scipy.sparse

from jaxconn import sharding
from jaxconn._io import atomic_write

__all__ = [
    "LabelSet",
    "compute_labels",
    "default_label_config",
    "fuzzy_graph",
    "knn_graph",
    "load_labels",
    "save_labels",
]

_FORMAT_VERSION = 1
# UMAP's constants for the smooth k-NN distance (umap/umap_.py).
_SMOOTH_K_TOLERANCE = 1e-5
_MIN_K_DIST_SCALE = 1e-3
_SMOOTH_K_ITERS = 64
# Distance-block budget of knn_graph: rows per block * N <= this many floats.
_KNN_BLOCK_ELEMS = 1 << 26
# Extra top-k candidates whose distances are recomputed exactly.
_KNN_EXTRA = 8
_KNN_BACKENDS = ("jax", "umap")
_INITS = ("pca", "spectral", "random")
# Keys that change how the work is spread, never the labels: not hashed.
_UNHASHED_KEYS = ("n_jobs",)


@dataclasses.dataclass(frozen=True)
class LabelSet:
  """Pseudo-labels at K scales for N points.

  Attributes:
    labels: (K, N) int32 HDBSCAN cluster ids per scale, -1 = noise.
    scales: K pairs (n_neighbors, min_dist), in the order of ``labels``.
    embeddings: (K, N, d) float32 UMAP embeddings, or None when not kept.
    stats: K dicts with n_neighbors, min_dist, n_clusters, noise_fraction,
      seconds (UMAP layout + HDBSCAN of that scale).
    config: the resolved label settings (defaults merged with the overrides) that
      ``compute_labels`` used; None for a LabelSet read from a file alone.
  """
  labels: np.ndarray
  scales: tuple[tuple[int, float], ...]
  embeddings: np.ndarray | None
  stats: list[dict]
  config: dict | None = None


def default_label_config() -> ml_collections.ConfigDict:
  """Returns the label configuration (paper values; speed settings measured).

  Keys:
    n_neighbors, min_dist: the scale grid is their product (paper: 3..50 and
      {0.1, 0.2}).
    n_components: UMAP dimension; None = min(x.shape[1], 8), callers pass
      the manifold dimension (paper: n_components = manifold dim).
    min_cluster_size, min_samples: HDBSCAN (paper: 20, 10).
    n_epochs: UMAP layout epochs; None = UMAP's default (200 for N > 10,000,
      else 500). Default 50: see results/labels_cpu.md for the label
      agreement with full-epoch layouts.
    init: layout initialisation, 'pca' (default: computed once, shared by all
      scales), 'spectral' (UMAP's default; one eigen-solve per n_neighbors)
      or 'random'.
    knn_backend: 'jax' (exact shared k-NN graph + shared fuzzy graphs) or
      'umap' (plain umap.UMAP per scale with its own approximate graph: the
      baseline).
    metric: input metric; the 'jax' backend supports 'euclidean' only.
    keep_embeddings: keep the (K, N, d) embeddings in the LabelSet.
    n_jobs: worker processes for the scales; -1 = all usable cores.
  """
  cfg = ml_collections.ConfigDict()
  cfg.n_neighbors = (3, 5, 10, 20, 50)
  cfg.min_dist = (0.1, 0.2)
  cfg.n_components = None
  cfg.min_cluster_size = 20
  cfg.min_samples = 10
  cfg.n_epochs = 50
  cfg.init = "pca"
  cfg.knn_backend = "jax"
  cfg.metric = "euclidean"
  cfg.keep_embeddings = True
  cfg.n_jobs = -1
  return cfg


def _is_int(v: Any) -> bool:
  return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


def _resolve_config(cfg: ml_collections.ConfigDict | Mapping | None,
                    n_features: int) -> dict[str, Any]:
  """Merges ``cfg`` over the defaults, validates it; returns a plain dict."""
  out = default_label_config().to_dict()
  user = {} if cfg is None else (
      cfg.to_dict() if isinstance(cfg, ml_collections.ConfigDict) else
      dict(cfg))
  unknown = sorted(set(user) - set(out))
  if unknown:
    raise ValueError(f"unknown label config key(s) {unknown}; valid keys: "
                     f"{sorted(out)}")
  out.update(user)
  for key in ("n_neighbors", "min_dist"):
    v = out[key]
    out[key] = tuple(v) if isinstance(v, (list, tuple)) else (v,)
    if not out[key]:
      raise ValueError(f"cfg.{key} must not be empty")
  if not all(_is_int(k) and k >= 2 for k in out["n_neighbors"]):
    raise ValueError(f"cfg.n_neighbors must be integers >= 2, got "
                     f"{out['n_neighbors']}")
  out["n_neighbors"] = tuple(int(k) for k in out["n_neighbors"])
  if not all(isinstance(m, (int, float)) and m >= 0 for m in out["min_dist"]):
    raise ValueError(f"cfg.min_dist must be numbers >= 0, got "
                     f"{out['min_dist']}")
  out["min_dist"] = tuple(float(m) for m in out["min_dist"])
  if out["n_components"] is None:
    out["n_components"] = min(n_features, 8)
  for key, low in (("n_components", 1), ("min_cluster_size", 2),
                   ("min_samples", 1)):
    if not _is_int(out[key]) or out[key] < low:
      raise ValueError(f"cfg.{key} must be an integer >= {low}, got "
                       f"{out[key]!r}")
    out[key] = int(out[key])
  if out["n_epochs"] is not None:
    if not _is_int(out["n_epochs"]) or out["n_epochs"] < 1:
      raise ValueError(f"cfg.n_epochs must be None or an integer >= 1, got "
                       f"{out['n_epochs']!r}")
    out["n_epochs"] = int(out["n_epochs"])
  if out["init"] not in _INITS:
    raise ValueError(f"cfg.init must be one of {_INITS}, got {out['init']!r}")
  if out["knn_backend"] not in _KNN_BACKENDS:
    raise ValueError(f"cfg.knn_backend must be one of {_KNN_BACKENDS}, got "
                     f"{out['knn_backend']!r}")
  if out["knn_backend"] == "jax" and out["metric"] != "euclidean":
    raise ValueError(f"knn_backend='jax' supports metric='euclidean' only, "
                     f"got {out['metric']!r}; use knn_backend='umap'")
  if not _is_int(out["n_jobs"]) or not (out["n_jobs"] == -1 or
                                        out["n_jobs"] >= 1):
    raise ValueError(f"cfg.n_jobs must be -1 or an integer >= 1, got "
                     f"{out['n_jobs']!r}")
  out["keep_embeddings"] = bool(out["keep_embeddings"])
  return out


def _validate_x(x: Any, max_k: int) -> np.ndarray:
  """Checks x is a finite (N, D) float array with N > max_k; float32 copy."""
  x = np.asarray(x)
  if x.ndim != 2:
    raise ValueError(f"x must be a 2-D array (N points, D features), got "
                     f"shape {x.shape}; reshape it, e.g. x.reshape(len(x), -1)")
  if not np.issubdtype(x.dtype, np.floating):
    raise ValueError(f"x must be a float array, got dtype {x.dtype}; convert "
                     f"it with x.astype(np.float32)")
  if not np.all(np.isfinite(x)):
    bad = int(np.sum(~np.all(np.isfinite(x), axis=1)))
    raise ValueError(f"x has {bad} row(s) with NaN or inf; drop or repair "
                     f"them before computing labels")
  if x.shape[0] <= max_k:
    raise ValueError(f"x has N={x.shape[0]} points but the largest "
                     f"n_neighbors is {max_k}: N must exceed it; use more "
                     f"points or smaller cfg.n_neighbors")
  return np.ascontiguousarray(x, dtype=np.float32)


# ----------------------------------------------------------------------------
# Exact k-NN graph (JAX).


@functools.partial(jax.jit, static_argnames=("k", "n_cand"))
def _knn_block(xq: jax.Array, start: jax.Array, xdb: jax.Array,
               sq_db: jax.Array, *, k: int,
               n_cand: int) -> tuple[jax.Array, jax.Array]:
  """k-NN of one row block: (B, D) vs (N, D) -> (B, k) int32, (B, k) f32."""
  b = xq.shape[0]
  rows = start + jnp.arange(b)
  d2 = jnp.sum(xq * xq, axis=1)[:, None] + sq_db[None, :] - 2.0 * (xq @ xdb.T)
  d2 = jnp.maximum(d2, 0.0)
  # The point itself always comes first (UMAP expects neighbour 0 = self).
  d2 = jnp.where(jnp.arange(xdb.shape[0])[None, :] == rows[:, None], -1.0, d2)
  _, cand = jax.lax.top_k(-d2, n_cand)
  # Expanded-form distances lose precision to cancellation; recompute the
  # candidates' distances from differences and re-rank them.
  diff = xq[:, None, :] - xdb[cand]
  dist = jnp.sqrt(jnp.sum(diff * diff, axis=-1))
  dist = jnp.where(cand == rows[:, None], -1.0, dist)
  order = jnp.argsort(dist, axis=1, stable=True)[:, :k]
  dist = jnp.maximum(jnp.take_along_axis(dist, order, axis=1), 0.0)
  return jnp.take_along_axis(cand, order, axis=1).astype(jnp.int32), dist


def knn_graph(x: np.ndarray, k: int, *, block_rows: int | None = None,
              mesh: jax.sharding.Mesh | None = None
              ) -> tuple[np.ndarray, np.ndarray]:
  """Exact Euclidean k-NN graph, self first: (N, D) -> (N, k) int32, (N, k) f32.

  Rows are processed in blocks of ``block_rows`` (default: about 2**26
  distances a block) so memory stays O(block_rows * N). Distances are
  selected in float32 from |a|^2 + |b|^2 - 2ab on centred data, then the
  k + 8 candidates are re-measured from coordinate differences and sorted, so
  the returned distances carry no cancellation error. Column 0 is the point
  itself at distance 0 (also with duplicate points).

  Args:
    x: (N, D) points.
    k: neighbours per point, including the point itself; k <= N.
    block_rows: rows per block; None picks it from N. Rounded up to a
      multiple of the device count.
    mesh: devices that share each block's rows (the points are replicated on
      all of them); None: all visible devices (``jaxconn.sharding``). The
      graph does not depend on it.

  Returns:
    idx: (N, k) int32 neighbour indices, C-contiguous, sorted by distance.
    dist: (N, k) float32 distances, dist[:, 0] == 0.
  """
  x = np.asarray(x, dtype=np.float32)
  n = x.shape[0]
  if not 1 <= k <= n:
    raise ValueError(f"k must be in [1, N={n}], got {k}")
  if block_rows is None:
    block_rows = int(np.clip(_KNN_BLOCK_ELEMS // max(n, 1), 8, 4096))
  mesh = sharding.batch_mesh() if mesh is None else mesh
  block_rows = -(-min(block_rows, n) // mesh.size) * mesh.size
  x = x - x.mean(axis=0, dtype=np.float64).astype(np.float32)
  xdb = sharding.replicate(x, mesh)
  sq_db = jnp.sum(xdb * xdb, axis=1)
  n_cand = min(n, k + _KNN_EXTRA)
  idx = np.empty((n, k), np.int32)
  dist = np.empty((n, k), np.float32)
  n_blocks = -(-n // block_rows)
  xpad = np.zeros((n_blocks * block_rows, x.shape[1]), np.float32)
  xpad[:n] = x

  def run(b: int) -> None:
    s = b * block_rows
    xq, _ = sharding.shard_batch(xpad[s:s + block_rows], mesh)
    i, d = sharding.to_host(_knn_block(xq, jnp.int32(s), xdb, sq_db, k=k,
                                       n_cand=n_cand))
    e = min(n, s + block_rows)
    idx[s:e] = i[:e - s]
    dist[s:e] = d[:e - s]

  # Two blocks in flight: XLA:CPU's top_k runs on one core (1.6x measured on
  # 2 cores); harmless on a GPU.
  with concurrent.futures.ThreadPoolExecutor(2) as pool:
    list(pool.map(run, range(n_blocks)))
  return idx, dist


# ----------------------------------------------------------------------------
# UMAP's fuzzy simplicial set (JAX), identical in definition to
# umap.umap_.fuzzy_simplicial_set with local_connectivity=1, set_op_mix=1.


@jax.jit
def _smooth_knn_dist(dist: jax.Array) -> tuple[jax.Array, jax.Array]:
  """UMAP's sigma, rho per point: (N, k) sorted distances -> (N,), (N,)."""
  n, k = dist.shape
  target = jnp.log2(jnp.float32(k))
  nonzero = dist > 0.0
  first = jnp.argmax(nonzero, axis=1)
  rho = jnp.where(jnp.any(nonzero, axis=1),
                  jnp.take_along_axis(dist, first[:, None], axis=1)[:, 0], 0.0)
  d = dist[:, 1:] - rho[:, None]

  def body(_, carry):
    lo, hi, mid, done = carry
    psum = jnp.sum(jnp.where(d > 0.0, jnp.exp(-d / mid[:, None]), 1.0), axis=1)
    done = done | (jnp.abs(psum - target) < _SMOOTH_K_TOLERANCE)
    above = psum > target
    new_hi = jnp.where(above, mid, hi)
    new_lo = jnp.where(above, lo, mid)
    new_mid = jnp.where(above | jnp.isfinite(hi), (new_lo + new_hi) / 2.0,
                        mid * 2.0)
    keep = lambda old, new: jnp.where(done, old, new)
    return keep(lo, new_lo), keep(hi, new_hi), keep(mid, new_mid), done

  init = (jnp.zeros(n), jnp.full(n, jnp.inf), jnp.ones(n),
          jnp.zeros(n, bool))
  _, _, sigma, _ = jax.lax.fori_loop(0, _SMOOTH_K_ITERS, body, init)
  floor = jnp.where(rho > 0.0, jnp.mean(dist, axis=1), jnp.mean(dist))
  sigma = jnp.maximum(sigma, _MIN_K_DIST_SCALE * floor)
  return sigma, rho


def fuzzy_graph(knn_idx: np.ndarray, knn_dist: np.ndarray
               ) -> scipy.sparse.csr_matrix:
  """UMAP's symmetric fuzzy graph: (N, k) idx, (N, k) dist -> (N, N) CSR f32.

  Memberships exp(-(d - rho) / sigma) with UMAP's smooth k-NN calibration
  (log2(k) target, local_connectivity 1), combined by the fuzzy union
  A + A^T - A * A^T. Column 0 of the inputs must be the point itself.
  """
  n, k = knn_idx.shape
  sigma, rho = _smooth_knn_dist(jnp.asarray(knn_dist, jnp.float32))
  sigma, rho = np.asarray(sigma), np.asarray(rho)
  d = knn_dist - rho[:, None]
  with np.errstate(divide="ignore", invalid="ignore"):
    vals = np.where((d <= 0.0) | (sigma[:, None] == 0.0), 1.0,
                    np.exp(-np.maximum(d, 0.0) / sigma[:, None])).astype(np.float32)
  vals[knn_idx == np.arange(n)[:, None]] = 0.0
  # copy=True: eliminate_zeros below compacts the index array in place.
  a = scipy.sparse.csr_matrix(
      (vals.ravel(), knn_idx.ravel(), np.arange(0, n * k + 1, k)),
      shape=(n, n), copy=True)
  a.eliminate_zeros()
  at = a.T.tocsr()
  g = (a + at - a.multiply(at)).tocsr()
  g.eliminate_zeros()
  g.sort_indices()
  return g.astype(np.float32)


# ----------------------------------------------------------------------------
# One scale: layout + HDBSCAN (runs in a worker process).


def _pca_init(x: np.ndarray, dim: int, seed: int) -> np.ndarray:
  """UMAP's 'pca' initialisation, computed once: (N, D) -> (N, dim) f32."""
  xc = x - x.mean(axis=0)
  _, _, vt = np.linalg.svd(xc, full_matrices=False)
  emb = xc @ vt[:dim].T
  if emb.shape[1] < dim:  # fewer features than dimensions: pad with noise
    emb = np.concatenate([emb, np.zeros((len(x), dim - emb.shape[1]))], 1)
  emb = 10.0 * emb / np.max(np.abs(emb))
  rng = np.random.RandomState(seed)
  return (emb + rng.normal(scale=1e-4, size=emb.shape)).astype(np.float32)


def _cluster(emb: np.ndarray, cfg: dict[str, Any]) -> np.ndarray:
  """HDBSCAN labels of an embedding: (N, d) -> (N,) int32."""
  import hdbscan  # pylint: disable=g-import-not-at-top
  labels = np.full(len(emb), -1, np.int32)
  ok = np.all(np.isfinite(emb), axis=1)  # UMAP gives NaN to isolated points
  if ok.sum() > cfg["min_cluster_size"]:
    labels[ok] = hdbscan.HDBSCAN(
        min_cluster_size=cfg["min_cluster_size"],
        min_samples=cfg["min_samples"], core_dist_n_jobs=1,
    ).fit_predict(emb[ok]).astype(np.int32)
  return labels


def _layout(x: np.ndarray, graph: scipy.sparse.csr_matrix, min_dist: float,
            init: np.ndarray | str, cfg: dict[str, Any],
            seed: int) -> np.ndarray:
  """UMAP layout of a fuzzy graph (0.5.x algorithm): -> (N, d) float32."""
  from umap import umap_  # pylint: disable=g-import-not-at-top
  a, b = umap_.find_ab_params(1.0, min_dist)
  emb, _ = umap_.simplicial_set_embedding(
      x, graph, cfg["n_components"], 1.0, a, b, 1.0, 5, cfg["n_epochs"], init,
      np.random.RandomState(seed), "euclidean", {}, False, {}, False,
      parallel=False, compatibility_layout=True)
  return np.asarray(emb, np.float32)


def _spectral_init(x: np.ndarray, graph: scipy.sparse.csr_matrix,
                   cfg: dict[str, Any], seed: int) -> np.ndarray:
  """UMAP's spectral initialisation, noised and scaled as UMAP does."""
  from umap import spectral, umap_  # pylint: disable=g-import-not-at-top
  rng = np.random.RandomState(seed)
  g = graph.tocoo()
  emb = spectral.spectral_layout(x, g, cfg["n_components"], rng,
                                 metric="euclidean", metric_kwds={},
                                 compatibility_layout=True)
  return umap_.noisy_scale_coords(emb, rng, max_coord=10,
                                  noise=0.0001).astype(np.float32)


def _plain_umap(x: np.ndarray, k: int, min_dist: float, cfg: dict[str, Any],
                seed: int) -> np.ndarray:
  """Baseline: umap.UMAP builds its own graph -> (N, d) float32."""
  import umap  # pylint: disable=g-import-not-at-top
  reducer = umap.UMAP(
      n_neighbors=k, min_dist=min_dist, n_components=cfg["n_components"],
      metric=cfg["metric"], n_epochs=cfg["n_epochs"], init=cfg["init"],
      random_state=seed, compatibility_layout=True)
  return np.asarray(reducer.fit_transform(x), np.float32)


_WORKER: dict[str, Any] = {}


def _worker_init(x: np.ndarray, cfg: dict[str, Any], seed: int,
                 init: np.ndarray | None) -> None:
  """Stores the shared inputs in a worker process; limits it to one thread."""
  import threadpoolctl  # pylint: disable=g-import-not-at-top
  threadpoolctl.threadpool_limits(1)
  import numba  # pylint: disable=g-import-not-at-top
  numba.set_num_threads(1)
  _WORKER.update(x=x, cfg=cfg, seed=seed, init=init)


def _run_group(k: int, min_dists: tuple[float, ...],
               graph: scipy.sparse.csr_matrix | None
              ) -> list[tuple[np.ndarray, np.ndarray, float]]:
  """All min_dist scales of one n_neighbors: -> [(labels, emb, seconds)]."""
  x, cfg, seed, init = (_WORKER[s] for s in ("x", "cfg", "seed", "init"))
  out = []
  t0 = time.perf_counter()
  with warnings.catch_warnings():
    warnings.filterwarnings("ignore", category=UserWarning, module="umap")
    warnings.filterwarnings("ignore", category=FutureWarning, module="umap")
    if graph is not None and cfg["init"] == "spectral":
      init = _spectral_init(x, graph, cfg, seed)
    elif graph is not None and cfg["init"] == "random":
      init = "random"
    shared = time.perf_counter() - t0  # split the shared init over the group
    for md in min_dists:
      t = time.perf_counter()
      if graph is None:
        emb = _plain_umap(x, k, md, cfg, seed)
      else:
        emb = _layout(x, graph, md, init, cfg, seed)
      labels = _cluster(emb, cfg)
      out.append((labels, emb,
                  time.perf_counter() - t + shared / len(min_dists)))
  return out


# ----------------------------------------------------------------------------
# Public entry point, cache and file format.


def _cache_key(x: np.ndarray, cfg: dict[str, Any], seed: int) -> str:
  h = hashlib.sha256()
  h.update(np.ascontiguousarray(x).tobytes())
  h.update(repr((x.shape, x.dtype.str)).encode())
  hashed = {k: v for k, v in cfg.items() if k not in _UNHASHED_KEYS}
  h.update(json.dumps(hashed, sort_keys=True).encode())
  h.update(f"seed={seed};format={_FORMAT_VERSION}".encode())
  return h.hexdigest()


def _n_workers(n_jobs: int, n_tasks: int) -> int:
  cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") \
      else (os.cpu_count() or 1)
  return max(1, min(n_tasks, cores if n_jobs == -1 else n_jobs))


def compute_labels(x: np.ndarray,
                   cfg: ml_collections.ConfigDict | Mapping | None = None, *,
                   cache_dir: str | os.PathLike | None = None,
                   progress: bool = True, seed: int = 0) -> LabelSet:
  """Multi-scale UMAP + HDBSCAN pseudo-labels: (N, D) -> LabelSet (K, N).

  Args:
    x: (N, D) finite float configurations, N > max(cfg.n_neighbors).
    cfg: overrides of :func:`default_label_config` (missing keys keep their
      defaults; an unknown key raises ValueError).
    cache_dir: if given, results are read from / written to
      ``cache_dir/labels-<sha256>.npz``.
    progress: show a tqdm bar over the scales and print one line per scale
      (n_neighbors, min_dist, clusters, noise fraction, seconds); False
      prints nothing.
    seed: seeds every layout; same (x, cfg, seed) -> same labels.

  Returns:
    LabelSet with K = len(n_neighbors) * len(min_dist) scales in the order
    of itertools.product(n_neighbors, min_dist).
  """
  x_in = np.asarray(x)
  c = _resolve_config(cfg, x_in.shape[1] if x_in.ndim == 2 else 1)
  x = _validate_x(x_in, max(c["n_neighbors"]))
  scales = tuple(itertools.product(c["n_neighbors"], c["min_dist"]))
  say = print if progress else (lambda *a, **k: None)

  path = None
  if cache_dir is not None:
    path = os.path.join(os.fspath(cache_dir),
                        f"labels-{_cache_key(x_in, c, seed)}.npz")
    if os.path.exists(path):
      try:
        ls = load_labels(path)
        if ls.scales != scales or ls.labels.shape != (len(scales), len(x)):
          raise ValueError(f"it holds scales {ls.scales}, labels "
                           f"{ls.labels.shape}; expected {scales}")
        say(f"labels: cache hit {path}")
        return dataclasses.replace(ls, config=c)
      except ValueError as e:
        warnings.warn(f"label cache file {path} is unreadable ({e}); "
                      f"recomputing and overwriting it", RuntimeWarning)

  t_all = time.perf_counter()
  graphs: dict[int, scipy.sparse.csr_matrix | None] = {
      k: None for k in c["n_neighbors"]}
  init = None
  if c["knn_backend"] == "jax":
    t = time.perf_counter()
    idx, dist = knn_graph(x, max(c["n_neighbors"]))
    say(f"labels: exact {idx.shape[1]}-NN graph of {x.shape} on "
        f"{jax.devices()[0].platform} in {time.perf_counter() - t:.1f} s")
    t = time.perf_counter()
    for k in c["n_neighbors"]:
      graphs[k] = fuzzy_graph(np.ascontiguousarray(idx[:, :k]),
                              np.ascontiguousarray(dist[:, :k]))
    del idx, dist
    if c["init"] == "pca":
      init = _pca_init(x, c["n_components"], seed)
    say(f"labels: {len(graphs)} fuzzy graphs in "
        f"{time.perf_counter() - t:.1f} s")

  # Largest graphs first: they take longest, so the pool ends balanced.
  order = sorted(c["n_neighbors"], key=lambda k: -k)
  results: dict[tuple[int, float], tuple[np.ndarray, np.ndarray, float]] = {}
  from tqdm.auto import tqdm  # pylint: disable=g-import-not-at-top
  bar = tqdm(total=len(scales), desc="label scales", disable=not progress)

  def collect(k: int, group: list[tuple[np.ndarray, np.ndarray, float]]):
    for md, r in zip(c["min_dist"], group):
      results[(k, md)] = r
      n_cl = int(r[0].max()) + 1
      bar.write(f"  n_neighbors={k:3d} min_dist={md:.2f}: {n_cl:4d} clusters,"
                f" noise {np.mean(r[0] < 0):.3f}, {r[2]:6.1f} s"
                ) if progress else None
      bar.update(1)

  n_workers = _n_workers(c["n_jobs"], len(order))
  try:
    if n_workers == 1:
      _worker_init(x, c, seed, init)
      for k in order:
        collect(k, _run_group(k, c["min_dist"], graphs[k]))
    else:
      ctx = multiprocessing.get_context("spawn")
      with concurrent.futures.ProcessPoolExecutor(
          n_workers, mp_context=ctx, initializer=_worker_init,
          initargs=(x, c, seed, init)) as pool:
        futures = {pool.submit(_run_group, k, c["min_dist"], graphs[k]): k
                   for k in order}
        for f in concurrent.futures.as_completed(futures):
          collect(futures[f], f.result())
  finally:
    bar.close()

  labels = np.stack([results[s][0] for s in scales]).astype(np.int32)
  emb = (np.stack([results[s][1] for s in scales]).astype(np.float32)
         if c["keep_embeddings"] else None)
  stats = [dict(n_neighbors=k, min_dist=md,
                n_clusters=int(results[(k, md)][0].max()) + 1,
                noise_fraction=float(np.mean(results[(k, md)][0] < 0)),
                seconds=float(results[(k, md)][2])) for k, md in scales]
  ls = LabelSet(labels=labels, scales=scales, embeddings=emb, stats=stats, config=c)
  say(f"labels: {len(scales)} scales in {time.perf_counter() - t_all:.1f} s "
      f"({n_workers} worker(s))")
  if path is not None:
    save_labels(path, ls)
  return ls


def save_labels(path: str | os.PathLike, labelset: LabelSet) -> None:
  """Writes a LabelSet to ``path`` (.npz) atomically (tmp file + replace)."""
  arrays = dict(
      format_version=np.int64(_FORMAT_VERSION),
      labels=np.asarray(labelset.labels, np.int32),
      n_neighbors=np.asarray([s[0] for s in labelset.scales], np.int64),
      min_dist=np.asarray([s[1] for s in labelset.scales], np.float64),
      stats=np.asarray(json.dumps(labelset.stats)))
  if labelset.embeddings is not None:
    arrays["embeddings"] = np.asarray(labelset.embeddings, np.float32)
  atomic_write(path, lambda f: np.savez(f, **arrays), mode="wb")


def load_labels(path: str | os.PathLike) -> LabelSet:
  """Reads a LabelSet written by :func:`save_labels`.

  Raises:
    ValueError: naming the file, when it is not a readable label file.
  """
  path = os.fspath(path)
  try:
    with np.load(path, allow_pickle=False) as z:
      if int(z["format_version"]) != _FORMAT_VERSION:
        raise ValueError(f"format version {int(z['format_version'])}, "
                         f"expected {_FORMAT_VERSION}")
      labels = z["labels"].astype(np.int32)
      scales = tuple((int(k), float(m))
                     for k, m in zip(z["n_neighbors"], z["min_dist"]))
      emb = z["embeddings"] if "embeddings" in z.files else None
      stats = json.loads(str(z["stats"]))
  except FileNotFoundError:
    raise
  except Exception as e:  # zip, key, json and shape errors alike
    raise ValueError(f"cannot read label file {path}: {e!r}; delete it (it "
                     f"is recomputed on the next compute_labels call)") from e
  if labels.ndim != 2 or len(scales) != labels.shape[0] or len(stats) != len(
      scales) or (emb is not None and emb.shape[:2] != labels.shape):
    raise ValueError(f"label file {path} is inconsistent: labels "
                     f"{labels.shape}, {len(scales)} scales; delete it")
  return LabelSet(labels=labels, scales=scales, embeddings=emb, stats=stats)
