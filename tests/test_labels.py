"""Tests for jaxconn.labels: exact k-NN, fuzzy graph, labels, cache, errors."""

import os
import warnings

import numpy as np
import pytest
from sklearn.metrics import adjusted_rand_score

from jaxconn import labels as L

_FAST = dict(n_neighbors=(5, 15), min_dist=(0.1,), n_components=2,
             n_epochs=50, n_jobs=1)


def _blobs(n_per: int = 300, dim: int = 6, seed: int = 0):
  rng = np.random.default_rng(seed)
  x = np.concatenate([rng.normal(0.0, 1.0, (n_per, dim)),
                      rng.normal(12.0, 1.0, (n_per, dim))]).astype(np.float32)
  return x, np.repeat([0, 1], n_per)


def _brute_knn(x: np.ndarray, k: int):
  x = x.astype(np.float64)
  d2 = np.sum((x[:, None, :] - x[None, :, :]) ** 2, axis=-1)
  idx = np.argsort(d2, axis=1, kind="stable")[:, :k]
  return idx, np.sqrt(np.take_along_axis(d2, idx, axis=1))


@pytest.mark.parametrize("block_rows", [None, 64])
def test_knn_matches_float64_brute_force(block_rows):
  rng = np.random.default_rng(1)
  # Far from the origin: |a|^2 + |b|^2 - 2ab alone would lose digits here.
  x = (rng.normal(size=(700, 5)) * 2.0 + 300.0).astype(np.float32)
  idx, dist = L.knn_graph(x, 15, block_rows=block_rows)
  ref_idx, ref_dist = _brute_knn(x, 15)
  assert idx.shape == dist.shape == (700, 15)
  assert idx.dtype == np.int32 and dist.dtype == np.float32
  assert idx.flags.c_contiguous and dist.flags.c_contiguous
  np.testing.assert_array_equal(idx[:, 0], np.arange(700))
  np.testing.assert_array_equal(dist[:, 0], 0.0)
  for i in range(700):
    assert set(idx[i]) == set(ref_idx[i]), i
  np.testing.assert_allclose(dist[:, 1:], ref_dist[:, 1:], rtol=1e-5)
  assert np.all(np.diff(dist, axis=1) >= 0.0)


def test_knn_self_first_with_duplicates():
  rng = np.random.default_rng(2)
  base = rng.normal(size=(50, 3)).astype(np.float32)
  x = np.concatenate([base, base, base])  # every point has two twins
  idx, dist = L.knn_graph(x, 4)
  np.testing.assert_array_equal(idx[:, 0], np.arange(150))
  np.testing.assert_array_equal(dist[:, :3], 0.0)
  for i in range(150):
    assert set(idx[i, :3]) == {i % 50, i % 50 + 50, i % 50 + 100}


def _reference_fuzzy_graph(idx: np.ndarray, dist: np.ndarray, directed: bool = False) -> np.ndarray:
  """UMAP's definition (McInnes et al. 2018, Sec. 3.1), float64, dense (``directed``: the
  per-row memberships before the fuzzy union)."""
  n, k = idx.shape
  target = np.log2(k)
  g = np.zeros((n, n))
  for i in range(n):
    d = dist[i].astype(np.float64)
    rho = d[d > 0][0]
    lo, hi = 0.0, np.inf
    for _ in range(200):  # bisection on sigma: sum_j exp(-(d_j-rho)/s) = log2 k
      s = 1.0 if hi == np.inf and lo == 0.0 else (
          2.0 * lo if hi == np.inf else 0.5 * (lo + hi))
      p = np.sum(np.exp(-np.maximum(d[1:] - rho, 0.0) / s))
      lo, hi = (lo, s) if p > target else (s, hi)
    sigma = max(s, 1e-3 * d.mean())
    g[i, idx[i, 1:]] = np.exp(-np.maximum(d[1:] - rho, 0.0) / sigma)
  return g if directed else g + g.T - g * g.T


def test_fuzzy_graph_matches_reference_definition():
  rng = np.random.default_rng(3)
  x = rng.normal(size=(120, 4)).astype(np.float32)
  idx, dist = L.knn_graph(x, 8)
  idx_before = idx.copy()
  g = L.fuzzy_graph(idx, dist)
  np.testing.assert_array_equal(idx, idx_before)  # inputs are not modified
  dense = g.toarray()
  np.testing.assert_allclose(dense, dense.T, atol=1e-7)
  np.testing.assert_array_equal(np.diag(dense), 0.0)
  np.testing.assert_allclose(dense, _reference_fuzzy_graph(idx, dist),
                             atol=2e-4)
  assert g.dtype == np.float32
  # The reference is calibrated as the definition asks: each row's directed memberships over
  # its k - 1 neighbours (the nearest one at 1) sum to log2(k).
  np.testing.assert_allclose(_reference_fuzzy_graph(idx, dist, directed=True).sum(1),
                             np.log2(idx.shape[1]), rtol=1e-6)


def test_blobs_are_separated_with_shapes_and_determinism():
  x, truth = _blobs()
  a = L.compute_labels(x, _FAST, progress=False, seed=0)
  b = L.compute_labels(x, _FAST, progress=False, seed=0)
  assert a.scales == ((5, 0.1), (15, 0.1))
  assert a.labels.shape == (2, 600) and a.labels.dtype == np.int32
  assert a.embeddings.shape == (2, 600, 2)
  assert a.embeddings.dtype == np.float32
  assert [s["n_neighbors"] for s in a.stats] == [5, 15]
  for lab, st in zip(a.labels, a.stats):
    ok = lab >= 0
    assert ok.mean() > 0.9
    assert adjusted_rand_score(truth[ok], lab[ok]) > 0.99
    assert st["n_clusters"] == lab.max() + 1
    assert st["noise_fraction"] == pytest.approx(np.mean(lab < 0))
    assert st["seconds"] > 0.0
  np.testing.assert_array_equal(a.labels, b.labels)
  np.testing.assert_array_equal(a.embeddings, b.embeddings)


def test_worker_processes_give_the_same_labels():
  x, _ = _blobs(n_per=150)
  cfg = dict(_FAST, n_neighbors=(5, 10))
  one = L.compute_labels(x, cfg, progress=False, seed=3)
  two = L.compute_labels(x, dict(cfg, n_jobs=2), progress=False, seed=3)
  np.testing.assert_array_equal(one.labels, two.labels)
  np.testing.assert_array_equal(one.embeddings, two.embeddings)


def test_cache_hit_skips_recomputation(tmp_path, monkeypatch):
  x, _ = _blobs(n_per=150)
  cfg = dict(_FAST, keep_embeddings=False)
  first = L.compute_labels(x, cfg, cache_dir=tmp_path, progress=False)
  files = os.listdir(tmp_path)
  assert len(files) == 1 and files[0].startswith("labels-")
  assert first.embeddings is None

  def boom(*args, **kwargs):
    raise AssertionError("recomputed despite a cache hit")

  monkeypatch.setattr(L, "_layout", boom)
  monkeypatch.setattr(L, "knn_graph", boom)
  again = L.compute_labels(x, cfg, cache_dir=tmp_path, progress=False)
  np.testing.assert_array_equal(first.labels, again.labels)
  assert again.stats == first.stats
  # n_jobs changes how the work is spread, not the key.
  L.compute_labels(x, dict(cfg, n_jobs=2), cache_dir=tmp_path, progress=False)
  # Another seed is another key: it must compute (and so hit boom).
  with pytest.raises(AssertionError, match="recomputed"):
    L.compute_labels(x, cfg, cache_dir=tmp_path, progress=False, seed=1)


def test_corrupt_cache_warns_names_file_and_recomputes(tmp_path):
  x, _ = _blobs(n_per=150)
  cfg = dict(_FAST, n_neighbors=(5,))
  first = L.compute_labels(x, cfg, cache_dir=tmp_path, progress=False)
  (path,) = [tmp_path / f for f in os.listdir(tmp_path)]
  path.write_bytes(b"not an npz file")
  with pytest.warns(RuntimeWarning, match=str(path.name)):
    again = L.compute_labels(x, cfg, cache_dir=tmp_path, progress=False)
  np.testing.assert_array_equal(first.labels, again.labels)
  with warnings.catch_warnings():
    warnings.simplefilter("error")  # the rewritten file reads cleanly
    L.compute_labels(x, cfg, cache_dir=tmp_path, progress=False)
  with pytest.raises(ValueError, match="delete it"):
    path.write_bytes(b"garbage")
    L.load_labels(path)


def test_save_load_round_trip(tmp_path):
  rng = np.random.default_rng(4)
  ls = L.LabelSet(labels=rng.integers(-1, 3, (2, 9)).astype(np.int32),
                  scales=((3, 0.1), (50, 0.2)),
                  embeddings=rng.normal(size=(2, 9, 2)).astype(np.float32),
                  stats=[dict(n_clusters=3), dict(n_clusters=2)])
  L.save_labels(tmp_path / "a.npz", ls)
  back = L.load_labels(tmp_path / "a.npz")
  np.testing.assert_array_equal(back.labels, ls.labels)
  np.testing.assert_array_equal(back.embeddings, ls.embeddings)
  assert back.scales == ls.scales and back.stats == ls.stats
  no_emb = L.LabelSet(ls.labels, ls.scales, None, ls.stats)
  L.save_labels(tmp_path / "a.npz", no_emb)  # overwrite in place
  assert L.load_labels(tmp_path / "a.npz").embeddings is None
  assert sorted(os.listdir(tmp_path)) == ["a.npz"]  # no temp files left


@pytest.mark.parametrize("x, cfg, match", [
    (np.full((100, 3), np.nan, np.float32), {}, "NaN"),
    (np.zeros(100, np.float32), {}, "2-D"),
    (np.zeros((100, 3), np.int64), {}, "float"),
    (np.zeros((40, 3), np.float32), {"n_neighbors": (5, 50)}, "N=40"),
    (np.zeros((100, 3), np.float32), {"n_neigbors": (5,)}, "n_neighbors"),
    (np.zeros((100, 3), np.float32), {"metric": "cosine"}, "euclidean"),
    (np.zeros((100, 3), np.float32), {"n_epochs": 0}, "n_epochs"),
    (np.zeros((100, 3), np.float32), {"init": "tsne"}, "init"),
])
def test_bad_inputs_raise_clear_errors(x, cfg, match):
  with pytest.raises(ValueError, match=match):
    L.compute_labels(x, dict(cfg), progress=False)


def test_unknown_key_lists_valid_keys():
  with pytest.raises(ValueError) as e:
    L.compute_labels(np.zeros((100, 3), np.float32), {"bogus": 1},
                     progress=False)
  for key in L.default_label_config():
    assert key in str(e.value)


def test_default_config_matches_paper():
  cfg = L.default_label_config()
  assert tuple(cfg.n_neighbors) == (3, 5, 10, 20, 50)
  assert tuple(cfg.min_dist) == (0.1, 0.2)
  assert (cfg.min_cluster_size, cfg.min_samples) == (20, 10)
  assert cfg.knn_backend == "jax" and cfg.n_components is None
