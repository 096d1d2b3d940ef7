"""Datasets: constraint + self-collision checked with MuJoCo C, determinism, resume, errors."""

import json
import os
import stat

import mujoco
import numpy as np
import pytest

from jaxconn import _io, data, tasks

# One chunk of 256 IK attempts gives 47 samples for seed 1, so 48 need two chunks (resume
# computes the second); the limit-margin test below reuses the same compiled chunk function.
CFG = dict(num_samples=48, chunk_size=256, restarts=4, max_iters=100)


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
  out = tmp_path_factory.mktemp("d1")
  return data.generate("fixed_orientation", CFG, out, seed=1, progress=False)


def test_dataset_is_on_manifold_and_self_collision_free(dataset):
  d = data.load_dataset(dataset)
  task = tasks.get_task("fixed_orientation")
  q, ns = d["q"], d["nullspace"]
  assert q.shape == (48, 7) and ns.shape == (48, 7, 5) and q.dtype == np.float32
  model = task.mj_model(layers=("mount",))
  md = mujoco.MjData(model)
  for x in q.astype(np.float64):
    md.qpos[:] = x
    mujoco.mj_kinematics(model, md)
    mujoco.mj_collision(model, md)
    assert md.ncon == 0
    # Fixed orientation: the tool x-axis is world +z to 1e-4 (independent float64 check).
    r = md.site_xmat[task.tool_sites[0]].reshape(3, 3)
    assert np.linalg.norm(r[:2, 0]) < 1e-4 and r[2, 0] > 0.9
    assert np.all(x >= task.lower) and np.all(x <= task.upper)
  m = d["manifest"]
  assert m["task"] == "fixed_orientation" and m["num_samples"] == 48 and m["seed"] == 1
  assert json.loads(json.dumps(m))["sha256"]["q"]


def test_same_seed_same_file_and_resume(dataset, tmp_path):
  # An interrupted run (final file gone, some chunks kept) resumes to the same bytes.
  again = data.generate("fixed_orientation", CFG, tmp_path, seed=1, progress=False)
  np.testing.assert_array_equal(np.load(again)["q"], np.load(dataset)["q"])
  stem = again.name[:-4]
  chunks = tmp_path / f"{stem}.chunks"
  chunks.mkdir()
  again.unlink()
  # Pretend the first chunk was finished by an earlier run.
  import jax
  q, keep, ns = data._chunk_fn(tasks.get_task("fixed_orientation"), "ik", 256, 4, 1e-4, 100,
                               limit_margin=data.DEFAULTS["limit_margin"])(
      jax.random.fold_in(jax.random.PRNGKey(1), 0))
  keep = np.asarray(keep)
  data.atomic_save_npz(chunks / "chunk_00000.npz", q=np.asarray(q)[keep], nullspace=np.asarray(ns)[keep],
                       attempts=keep.size)
  resumed = data.generate("fixed_orientation", CFG, tmp_path, seed=1, progress=False)
  np.testing.assert_array_equal(np.load(resumed)["q"], np.load(dataset)["q"])


def test_bad_config_and_missing_file(tmp_path):
  with pytest.raises(ValueError, match="unknown data config key 'samples'"):
    data.generate("dual", dict(samples=3), tmp_path)
  with pytest.raises(ValueError, match="unknown sampling mode"):
    data.generate("dual", dict(mode="grid"), tmp_path)
  with pytest.raises(FileNotFoundError, match="python -m jaxconn.data"):
    data.load_dataset(tmp_path / "nope.npz")
  bad = tmp_path / "bad.npz"
  bad.write_bytes(b"garbage")
  with pytest.raises(ValueError, match="corrupt"):
    data.load_dataset(bad)


def test_limit_margin_drops_solutions_clamped_onto_a_limit():
  # The IK clamps its iterate to the joint limits, so without a margin some
  # solutions sit exactly on a limit face; the margin drops those and only those.
  import jax
  task = tasks.get_task("fixed_orientation")
  lo, hi = np.asarray(task.lower), np.asarray(task.upper)
  key = jax.random.PRNGKey(0)
  q0, k0, _ = map(np.asarray, data._chunk_fn(task, "ik", 256, 4, 1e-4, 100)(key))
  q1, k1, _ = map(np.asarray, data._chunk_fn(task, "ik", 256, 4, 1e-4, 100,
                                             limit_margin=1e-3)(key))
  np.testing.assert_array_equal(q0, q1)
  margin = np.minimum(q0 - lo, hi - q0).min(axis=1)
  assert (k0 & (margin == 0.0)).sum() >= 5  # solutions on a limit face exist
  np.testing.assert_array_equal(k1, k0 & (margin >= 1e-3))
  # The margin is part of the dataset's identity (file name).
  cfg = data._cfg({})
  assert data.dataset_stem("t", cfg, 0) != data.dataset_stem("t", {**cfg, "limit_margin": 0.0}, 0)
  assert data.dataset_stem("t", cfg, 0) == data.dataset_stem("t", data._cfg({}), 0)


def test_atomic_writes_get_plain_file_permissions(tmp_path):
  """Outputs are readable like files written with open(): not mkstemp's private 0o600."""
  plain = tmp_path / "plain.txt"
  plain.write_text("x")
  new = tmp_path / "new.txt"
  data.atomic_write_text(new, "y")
  assert stat.S_IMODE(new.stat().st_mode) == stat.S_IMODE(plain.stat().st_mode)
  assert new.read_text() == "y"
  os.chmod(new, 0o640)  # an existing file keeps its mode across a rewrite
  _io.atomic_write(new, lambda f: f.write("z"))
  assert stat.S_IMODE(new.stat().st_mode) == 0o640 and new.read_text() == "z"
  assert sorted(p.name for p in tmp_path.iterdir()) == ["new.txt", "plain.txt"]
