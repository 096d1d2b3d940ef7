"""FeatureModel: embed / distance / select_pair vs NumPy; bundle I/O."""

import json

import jax
import numpy as np
import pytest

import jaxconn
from jaxconn import config_utils, query
from jaxconn.nn import models

N_DOF = 5


def _numpy_embed(variables, q):
  """Independent NumPy forward pass of the encoder."""
  p, norm = variables["params"]["encoder"], variables["norm"]["encoder"]
  h = (np.asarray(q, np.float64) - norm["mean"]) / norm["std"]
  layers = sorted(p, key=lambda s: int(s.split("_")[1]))
  for i, name in enumerate(layers):
    h = h @ np.asarray(p[name]["kernel"], np.float64) + p[name]["bias"]
    if i < len(layers) - 1:
      h = np.maximum(h, 0)
  return h


@pytest.fixture(scope="module")
def bundle(tmp_path_factory):
  cfg = dict(hidden=(32, 32, 32), feature_dim=8, proj_hidden=8, proj_dim=3)
  model = models.ConnectivityModel(**cfg)
  q_train = np.random.default_rng(0).normal(size=(100, N_DOF)) * [1, 2, 3, 4, 5]
  variables = models.init_variables(model, jax.random.key(1), q_train)
  run_dir = tmp_path_factory.mktemp("run")
  path = query.save_bundle(run_dir, variables, task="toy", n=N_DOF, model=cfg,
                           extra={"note": "test"})
  return path, jax.device_get(variables)


@pytest.fixture(scope="module")
def fm(bundle):
  return jaxconn.FeatureModel.load(bundle[0].parent)  # via the run directory


def _q(*shape, seed=0):
  return np.random.default_rng(seed).normal(size=(*shape, N_DOF)).astype(
      np.float32) * 2


def test_round_trip(bundle, fm):
  path, variables = bundle
  assert path.name == query.BUNDLE_NAME
  assert fm.task == "toy" and fm.n == N_DOF and fm.feature_dim == 8
  assert fm.header["extra"] == {"note": "test"}
  jax.tree_util.tree_map(np.testing.assert_array_equal,
                         jax.device_get(fm.variables), variables)
  assert "FeatureModel(task='toy'" in repr(fm)


@pytest.mark.parametrize("shape", [(), (7,), (2, 3)])
def test_embed_shape_and_values(bundle, fm, shape):
  q = _q(*shape)
  f = fm.embed(q)
  assert f.shape == (*shape, 8)
  np.testing.assert_allclose(f, _numpy_embed(bundle[1], q), rtol=1e-5,
                             atol=1e-5)


def test_distance_and_connectivity_broadcast(bundle, fm):
  qa, qb = _q(4, 1, seed=1), _q(1, 6, seed=2)
  d = fm.distance(qa, qb)
  assert d.shape == (4, 6)
  fa, fb = _numpy_embed(bundle[1], qa), _numpy_embed(bundle[1], qb)
  np.testing.assert_allclose(d, np.linalg.norm(fa - fb, axis=-1), rtol=1e-5,
                             atol=1e-5)
  np.testing.assert_allclose(fm.connectivity(qa, qb), np.exp(-d), rtol=1e-6)
  np.testing.assert_allclose(fm.connectivity(qa[0, 0], qa[0, 0]), 1.0)


def _brute_force(fa, fb, smask, gmask):
  best = (None, None, np.inf)
  for i in range(len(fa)):
    for j in range(len(fb)):
      if smask[i] and gmask[j]:
        d = np.linalg.norm(fa[i] - fb[j])
        if d < best[2]:
          best = (i, j, d)
  return best


@pytest.mark.parametrize("metric", ["feature", "joint"])
def test_select_pair_matches_brute_force(bundle, fm, metric):
  rng = np.random.default_rng(3)
  q_num, s, g = 4, 9, 11
  starts, goals = _q(q_num, s, seed=4), _q(q_num, g, seed=5)
  smask, gmask = rng.random((q_num, s)) < 0.6, rng.random((q_num, g)) < 0.6
  smask[:, 0] = gmask[:, 0] = True
  feat = (lambda x: _numpy_embed(bundle[1], x)) if metric == "feature" else (
      lambda x: x.astype(np.float64))
  i, j, score = fm.select_pair(starts, goals, smask, gmask, metric=metric)
  assert i.shape == j.shape == score.shape == (q_num,)
  for b in range(q_num):
    bi, bj, bd = _brute_force(feat(starts[b]), feat(goals[b]), smask[b],
                              gmask[b])
    assert (i[b], j[b]) == (bi, bj)
    np.testing.assert_allclose(score[b], bd, rtol=1e-5, atol=1e-5)
  # Unbatched call, no masks: plain Python scalars.
  i0, j0, s0 = fm.select_pair(starts[0], goals[0], metric=metric)
  bi, bj, bd = _brute_force(feat(starts[0]), feat(goals[0]), [True] * s,
                            [True] * g)
  assert (i0, j0) == (bi, bj) and isinstance(i0, int)
  assert isinstance(s0, float) and abs(s0 - bd) < 1e-4


def test_select_pair_errors(fm):
  s, g = _q(3), _q(4)
  with pytest.raises(ValueError, match="metric"):
    fm.select_pair(s, g, metric="cosine")
  with pytest.raises(ValueError, match=r"\(\.\.\., 5\)"):
    fm.select_pair(s[:, :4], g)
  bad = s.copy()
  bad[1, 2] = np.nan
  with pytest.raises(ValueError, match="NaN"):
    fm.select_pair(bad, g)
  with pytest.raises(ValueError, match="empty or fully masked"):
    fm.select_pair(s[:0], g)
  with pytest.raises(ValueError, match="goals: empty or fully masked"):
    fm.select_pair(s, g, goal_mask=np.zeros(4, bool))
  with pytest.raises(ValueError, match="start_mask must have shape"):
    fm.select_pair(s, g, start_mask=np.ones(4, bool))
  with pytest.raises(ValueError, match="both"):
    fm.select_pair(s[None], g)
  with pytest.raises(ValueError, match="query axis"):
    fm.select_pair(_q(2, 3), _q(3, 4))
  with pytest.raises(ValueError, match="NaN"):
    fm.embed(np.full((2, N_DOF), np.inf))


def test_missing_and_corrupt_bundles(bundle, tmp_path):
  with pytest.raises(query.BundleError, match="no model bundle at"):
    jaxconn.FeatureModel.load(tmp_path / "nothing")
  blob = bundle[0].read_bytes()
  cases = {
      "truncated": blob[:-100],
      "flipped": blob[:-50] + bytes([blob[-50] ^ 1]) + blob[-49:],
      "magic": b"PK" + blob[2:],
      "header": blob[:20] + b"\0" + blob[21:],
      "key": blob.replace(b'"task"', b'"tusk"', 1),
      "task": blob.replace(b'"task": "toy"', b'"task": "tay"', 1),   # valid JSON, altered value
      "empty": b"",
  }
  for name, data in cases.items():
    path = tmp_path / f"{name}.bundle"
    path.write_bytes(data)
    with pytest.raises(query.BundleError, match=str(path)):
      jaxconn.FeatureModel.load(path)


def test_bundle_without_header_digest_still_loads(bundle, tmp_path):
  """Bundles written before the header digest existed (format 1 all the same) load as before."""
  blob = bundle[0].read_bytes()
  head, _, payload = blob[len(query._MAGIC):].partition(b"\n")
  header = json.loads(head)
  assert len(header.pop("header_sha256")) == 64
  path = tmp_path / "old.bundle"
  path.write_bytes(query._MAGIC + json.dumps(header, sort_keys=True).encode() + b"\n" + payload)
  old = jaxconn.FeatureModel.load(path)
  q = _q(5)
  np.testing.assert_array_equal(np.asarray(old.embed(q)),
                                np.asarray(jaxconn.FeatureModel.load(bundle[0]).embed(q)))


def test_bundle_shape_mismatch(bundle, tmp_path):
  header, variables = query.read_bundle(bundle[0])
  header["model"]["feature_dim"] = 9
  with pytest.raises(query.BundleError, match="shapes do not match"):
    jaxconn.FeatureModel(header, variables)


def test_nan_bundle_and_unbroadcastable_distance(bundle, fm, tmp_path):
  _, variables = bundle
  bad = jax.tree_util.tree_map(np.array, variables)
  bad["params"]["encoder"]["dense_1"]["kernel"][0, 0] = np.nan
  path = query.save_bundle(tmp_path / "nan.bundle", bad, task="toy", n=N_DOF,
                           model=dict(hidden=(32, 32, 32), feature_dim=8, proj_hidden=8, proj_dim=3))
  with pytest.raises(query.BundleError, match=rf"{path}.*dense_1.*NaN or inf"):
    jaxconn.FeatureModel.load(path)
  with pytest.raises(ValueError, match=r"batch shapes \(3,\) and \(4,\) do not broadcast"):
    fm.distance(_q(3), _q(4))
  with pytest.raises(ValueError, match="qb contains NaN"):
    fm.distance(_q(3), np.full((3, N_DOF), np.nan))


def test_paper_sized_bundle(tmp_path):
  """The dual_fixed model exports to about 600 KB, as in the paper."""
  cfg = config_utils.load_config("dual_fixed.py").model.to_dict()
  model = models.ConnectivityModel(**cfg)
  variables = models.init_variables(model, jax.random.key(0),
                                    np.zeros((2, 14), np.float32))
  path = query.save_bundle(tmp_path, variables, task="dual_fixed", n=14,
                           model=cfg)
  assert 560e3 < path.stat().st_size < 680e3
