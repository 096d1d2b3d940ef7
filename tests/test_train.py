"""End-to-end training on a toy manifold; augmentation; resume semantics."""

import hashlib
import json
import pathlib
import sys
import types

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from jaxconn import config_utils, query, train
from jaxconn.nn import augment

EPOCHS = 6


def _two_circles(num=320, seed=0):
  """Two unit circles in the z = 0 plane (2 components, 1-D manifold)."""
  rng = np.random.default_rng(seed)
  comp = rng.integers(0, 2, num)
  t = rng.uniform(0, 2 * np.pi, num)
  q = np.stack([np.cos(t) + 3 * comp, np.sin(t), np.zeros(num)], 1)
  tangent = np.stack([-np.sin(t), np.cos(t), np.zeros(num)], 1)[:, :, None]
  labels = np.stack([comp, 4 * comp + (t // (np.pi / 2)).astype(int)])
  labels[1, rng.random(num) < 0.1] = -1
  dataset = {"q": q.astype(np.float32), "nullspace": tangent.astype(np.float32)}
  return dataset, labels.astype(np.int32)


DATASET, LABELS = _two_circles()


def _config(**train):
  config = config_utils.load_config("swissroll.py:quick")
  config.task = "toy"
  config.model.hidden = (32, 32, 32)
  config.model.feature_dim = 8
  config.model.proj_hidden = 8
  config.train.update({**dict(epochs=EPOCHS, batch_size=64, checkpoint_every=2,
                              log_every=1, lr=3e-3), **train})
  config.eval.num_points = 200
  config.eval.multiscale_plot = ""
  return config


def _run(workdir, config=None, dataset=DATASET):
  return train.train_and_evaluate(config or _config(), workdir, dataset=dataset,
                                  labels=LABELS, progress=False)


def _params_digest(workdir):
  return query.read_bundle(workdir)[0]["payload_sha256"]


@pytest.fixture(scope="module")
def reference_run(tmp_path_factory):
  workdir = tmp_path_factory.mktemp("reference")
  return workdir, _run(workdir)


def test_files_and_loss(reference_run):
  workdir, summary = reference_run
  for name in ("config.json", "config.txt", "metrics.jsonl", "loss.png",
               "features.png", "model.bundle", "summary.json"):
    assert (workdir / name).is_file(), name
  assert json.loads((workdir / "config.json").read_text())["task"] == "toy"
  rows = [json.loads(l) for l in (workdir / "metrics.jsonl").read_text()
          .splitlines()]
  assert [r["epoch"] for r in rows] == list(range(1, EPOCHS + 1))
  assert rows[-1]["loss"] < 0.9 * rows[0]["loss"]
  assert summary["final_loss"] == rows[-1]["loss"]
  assert summary["steps_per_epoch"] == 320 // 64
  assert sorted(int(p.name) for p in (workdir / "checkpoints").iterdir()
                if p.name.isdigit()) == [4, 6]
  assert json.loads((workdir / "summary.json").read_text()) == summary
  # Provenance: digests of the dataset, the labels and the model, computed here independently.
  prov = summary["provenance"]
  assert prov["dataset_sha256"] == hashlib.sha256(DATASET["q"].astype(np.float32).tobytes()).hexdigest()
  assert prov["labels_sha256"] == hashlib.sha256(LABELS.astype(np.int32).tobytes()).hexdigest()
  assert prov["model_sha256"] == _params_digest(workdir)
  assert prov["versions"]["jax"] == jax.__version__ and prov["versions"]["numpy"] == np.__version__
  # The exported model is usable on its own.
  fm = query.FeatureModel.load(workdir)
  assert fm.embed(DATASET["q"][:3]).shape == (3, 8)


def test_same_seed_same_params(reference_run, tmp_path):
  _run(tmp_path)
  assert _params_digest(tmp_path) == _params_digest(reference_run[0])


def test_resume_from_shorter_run_equals_uninterrupted(reference_run, tmp_path):
  summary = _run(tmp_path, _config(epochs=4))
  assert summary["epochs_run"] == 4
  summary = _run(tmp_path)
  assert summary["epochs_run"] == EPOCHS - 4
  assert _params_digest(tmp_path) == _params_digest(reference_run[0])
  rows = (tmp_path / "metrics.jsonl").read_text().splitlines()
  assert [json.loads(l)["epoch"] for l in rows] == list(range(1, EPOCHS + 1))


def test_killed_run_resumes_to_same_result(reference_run, tmp_path,
                                           monkeypatch):
  real = train.epoch_permutation

  def dies_in_epoch_5(seed, epoch, n):
    if epoch == 4:
      raise KeyboardInterrupt("killed")
    return real(seed, epoch, n)

  monkeypatch.setattr(train, "epoch_permutation", dies_in_epoch_5)
  with pytest.raises(KeyboardInterrupt):
    _run(tmp_path)
  monkeypatch.setattr(train, "epoch_permutation", real)
  assert _run(tmp_path)["epochs_run"] == EPOCHS - 4
  assert _params_digest(tmp_path) == _params_digest(reference_run[0])


def test_corrupt_checkpoint_error_then_fresh_start(reference_run, tmp_path):
  _run(tmp_path, _config(epochs=2))
  for f in (tmp_path / "checkpoints" / "2").rglob("*"):
    if f.is_file():
      f.write_bytes(b"garbage")
  with pytest.raises(train.CheckpointError,
                     match=r"(?s)checkpoints.*resume=False"):
    _run(tmp_path)
  _run(tmp_path, _config(resume=False))
  assert _params_digest(tmp_path) == _params_digest(reference_run[0])


def test_resume_with_other_config_is_refused(tmp_path):
  _run(tmp_path, _config(epochs=2))
  with pytest.raises(train.CheckpointError,
                     match=r"differs in \['train.lr'\]"):
    _run(tmp_path, _config(lr=1e-2))


def test_changed_settings_by_hand():
  old = {"train": {"lr": 1e-3, "epochs": 5}, "data": {"n": 10, "tag": None}, "seed": 0}
  assert train.changed_settings(old, old) == []
  new = {"train": {"lr": 1e-2, "epochs": 9}, "data": {"n": 10}, "seed": 0, "extra": (1, 2)}
  # a None present in one dict only still differs; tuples compare as their JSON lists
  assert train.changed_settings(old, new) == ["data.tag", "extra", "train.epochs", "train.lr"]
  assert train.changed_settings(old, new, lambda k: k.startswith("train.")) == [
      "data.tag", "extra"]
  assert train.changed_settings({"extra": [1, 2]}, {"extra": (1, 2)}) == []


def test_nan_is_caught(tmp_path):
  bad = dict(DATASET, q=DATASET["q"].copy())
  bad["q"][5] = np.nan
  with pytest.raises(FloatingPointError, match="loss is nan at epoch 1"):
    _run(tmp_path, _config(epochs=1), dataset=bad)


@pytest.mark.parametrize("key,value,match", [
    ("batch_size", 0, "config.train.batch_size must be a positive integer, got 0"),
    ("log_every", 0, "config.train.log_every must be a positive integer"),
    ("checkpoint_every", -2, "config.train.checkpoint_every must be a positive integer"),
    ("epochs", 0, "config.train.epochs must be a positive integer"),
    ("lr", float("nan"), "config.train.lr must be a finite number > 0, got nan"),
    ("tau", 0.0, "config.train.tau must be a finite number > 0"),
    ("sigma", -0.1, "config.train.sigma must be a finite number >= 0")])
def test_bad_train_values_fail_before_any_work(tmp_path, key, value, match):
  with pytest.raises(ValueError, match=match):
    _run(tmp_path / "run", _config(**{key: value}))
  assert not (tmp_path / "run").exists()  # nothing written, no dataset or labels built


def test_resume_past_epochs_and_torn_metrics(tmp_path):
  _run(tmp_path, _config(epochs=4))
  with pytest.raises(train.CheckpointError, match=r"epoch 4, past config.train.epochs=2.*epochs=4"):
    _run(tmp_path, _config(epochs=2))
  # A kill while a metrics row was appended leaves a torn last line: dropped on resume.
  metrics = tmp_path / "metrics.jsonl"
  metrics.write_text(metrics.read_text() + '{"epoch": 5, "lo')
  summary = _run(tmp_path, _config(epochs=5))
  rows = [json.loads(l) for l in metrics.read_text().splitlines()]
  assert [r["epoch"] for r in rows] == [1, 2, 3, 4, 5] and summary["epochs_run"] == 1
  # A bad line before the last is not a kill: an error naming the file and line.
  metrics.write_text("garbage\n" + metrics.read_text())
  with pytest.raises(train.CheckpointError, match=r"metrics.jsonl line 1 is not JSON"):
    _run(tmp_path, _config(epochs=6))


def test_nan_parameters_are_never_written(tmp_path, monkeypatch):
  """A step that leaves NaN weights (the loss of a logged epoch may still be finite) stops
  before the checkpoint: no checkpoint or bundle holds NaN."""
  real = train._cached_train_step

  def poisoning(*args, **kw):
    step = real(*args, **kw)
    def run(state, data, perm, epoch, i):
      state, m = step(state, data, perm, epoch, i)
      if epoch == 1:
        state = state.replace(params=jax.tree_util.tree_map(lambda x: x * jnp.nan, state.params))
      return state, m
    return run

  monkeypatch.setattr(train, "_cached_train_step", poisoning)
  with pytest.raises(FloatingPointError, match=r"hold NaN or inf at the epoch-2 checkpoint"):
    _run(tmp_path, _config(log_every=100))
  assert sorted(p.name for p in (tmp_path / "checkpoints").iterdir() if p.name.isdigit()) == []
  assert not (tmp_path / query.BUNDLE_NAME).exists()


def test_default_stages_swissroll_path(tmp_path, monkeypatch, capsys):
  """Without injections the run calls jaxconn.swissroll and jaxconn.labels
  (stand-ins here: the real ones are tested in their own files)."""
  import jaxconn  # pylint: disable=g-import-not-at-top
  seen = {"defaults": {"n_epochs": 50}}

  def compute_labels(x, cfg, *, cache_dir=None, progress=True, seed=0):
    seen.update(cfg=cfg, cache_dir=cache_dir, n=len(x))
    resolved = {"n_neighbors": (5, 50), "min_dist": (0.1,), "n_jobs": 2, **seen["defaults"]}
    return types.SimpleNamespace(labels=LABELS, scales=((5, 0.1), (50, 0.1)), config=resolved)

  fake_labels = types.SimpleNamespace(compute_labels=compute_labels)
  fake_swissroll = types.SimpleNamespace(
      make_dataset=lambda n, seed: dict(DATASET, component=LABELS[0]),
      plot_multiscale=lambda x, ls, path: pathlib.Path(path).write_text("png"),
      component_recovery=lambda ls, comp: [0.5, 1.0])
  for name, module in (("labels", fake_labels), ("swissroll", fake_swissroll)):
    monkeypatch.setitem(sys.modules, f"jaxconn.{name}", module)
    monkeypatch.setattr(jaxconn, name, module, raising=False)
  config = _config(epochs=2)
  config.task = "swissroll"
  config.eval.multiscale_plot = str(tmp_path / "fig" / "swissroll.png")
  summary = train.train_and_evaluate(config, tmp_path / "run", progress=False)
  assert seen["n"] == len(DATASET["q"])
  assert seen["cache_dir"] == tmp_path / "run" / "labels"
  assert seen["cfg"] == config.labels.to_dict()  # overrides of the defaults
  assert (tmp_path / "fig" / "swissroll.png").is_file()
  assert summary["ari_vs_components"] == [0.5, 1.0]
  assert summary["ari_coarse_mean"] == 1.0
  assert "(50, 0.1): ARI 1.000  (coarse)" in capsys.readouterr().out
  # The resolved label settings are recorded; a resume on labels made otherwise is refused
  # (a changed default), one that only changes n_jobs is not.
  stored = json.loads((tmp_path / "run" / "labels_config.json").read_text())
  assert stored == {"n_neighbors": [5, 50], "min_dist": [0.1], "n_jobs": 2, "n_epochs": 50}
  config.train.epochs = 3
  seen["defaults"] = {"n_epochs": 50, "n_jobs": 1}
  assert train.train_and_evaluate(config, tmp_path / "run", progress=False)["epochs_run"] == 1
  seen["defaults"] = {"n_epochs": 200}
  config.train.epochs = 4
  with pytest.raises(train.CheckpointError, match=r"labels made with other settings \(differs in "
                     r"\['n_epochs'\].*--config.labels"):
    train.train_and_evaluate(config, tmp_path / "run", progress=False)


def test_augment_stays_in_null_space():
  q, ns = jnp.asarray(DATASET["q"][:50]), jnp.asarray(DATASET["nullspace"][:50])
  out = augment.null_space_augment(jax.random.key(0), q, ns, 0.1)
  step = np.asarray(out - q)
  # The step is a multiple of the tangent: no component off the null space.
  off = step - np.einsum("bnr,bmr,bm->bn", ns, ns, step)
  np.testing.assert_allclose(off, 0, atol=1e-6)
  np.testing.assert_allclose(np.std(np.linalg.norm(step, axis=1)), 0.1 * 0.6,
                             rtol=0.5)
  assert np.all(np.isfinite(step)) and np.abs(step).max() > 0


def test_augment_reprojection_and_failure_fallback():
  rng = np.random.default_rng(0)
  q = rng.normal(size=(64, 3))
  q /= np.linalg.norm(q, axis=1, keepdims=True)  # points on the unit sphere
  basis = np.linalg.svd(np.eye(3)[None] - q[:, :, None] * q[:, None, :])[0]
  ns = jnp.asarray(basis[:, :, :2], jnp.float32)  # tangent plane
  q = jnp.asarray(q, jnp.float32)

  def to_sphere(x):  # succeeds only in the upper half space
    return x / jnp.linalg.norm(x), x[2] > 0

  raw = augment.null_space_augment(jax.random.key(1), q, ns, 0.3)
  out = jax.jit(augment.null_space_augment, static_argnums=4)(
      jax.random.key(1), q, ns, 0.3, to_sphere)
  up = np.asarray(raw[:, 2] > 0)
  np.testing.assert_allclose(np.linalg.norm(out[up], axis=1), 1, atol=1e-6)
  np.testing.assert_allclose(out[~up], raw[~up], atol=1e-6)
  assert np.linalg.norm(raw[up], axis=1).min() > 1.0


def test_default_workdir():
  assert (train._default_workdir("dual_fixed.py:quick") ==
          "runs/dual_fixed_quick")
  assert train._default_workdir("/x/y/swissroll.py") == "runs/swissroll"
