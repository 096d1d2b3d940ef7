"""Sharded batch work on 4 simulated CPU devices equals the 1-device results.

This pytest process has already initialised JAX with one CPU device, so the
sharded runs happen in a subprocess started with
``XLA_FLAGS=--xla_force_host_platform_device_count=4``, the 1-device reference in
another (both with XLA's default emitters: ``conftest.default_emitter_flags``); both
run the same ``_compute`` (default ``mesh=None``: all visible devices) and the
parent compares. Batches are chosen not to divide by 4, so padding is exercised.
"""

import os
import pathlib
import subprocess
import sys

import jax
import numpy as np
import pytest

from jaxconn import sharding

NUM_DEVICES = 4


def _compute() -> dict[str, np.ndarray]:
  """Data chunk, planner batch, train steps, k-NN graph, embedding -> arrays."""
  import jax.numpy as jnp  # pylint: disable=g-import-not-at-top
  import optax  # pylint: disable=g-import-not-at-top
  from jaxconn import data, labels, query, tasks, train  # pylint: disable=g-import-not-at-top
  from jaxconn.nn import models  # pylint: disable=g-import-not-at-top
  from jaxconn.planning import cbirrt, toy  # pylint: disable=g-import-not-at-top

  out = {"num_devices": np.int64(jax.device_count())}
  # Data: 24 // 4 restarts = 6 poses, padded to 8 on 4 devices.
  chunk = data._chunk_fn(tasks.get_task("fixed_orientation"), "ik", 24, 4,  # pylint: disable=protected-access
                         1e-4, 30)
  out["chunk_q"], out["chunk_keep"], out["chunk_ns"] = map(
      np.asarray, chunk(jax.random.PRNGKey(3)))

  # Planner: 6 sphere problems (padded to 8), open and closed corridors.
  num = 6
  starts, goals, _ = toy.sphere_batch(num, gap=0.0)
  scene = toy.SphereScene(
      half_height=jnp.full((num,), 0.2), gap=jnp.asarray(
          [0.3, 0.0, 0.2, 0.3, 0.0, 0.25], jnp.float32),
      margin=jnp.full((num,), 0.01))
  lim = np.full(3, 1.2, np.float32)
  res = cbirrt.plan(toy.SPHERE, cbirrt.CBiRRTConfig(capacity=256,
                                                    shortcut_iters=3),
                    starts, goals, scene, -lim, lim, jax.random.key(0),
                    max_iters=150)
  out.update(plan_status=res.status, plan_iterations=res.iterations,
             plan_steps=res.steps, plan_tree_sizes=res.tree_sizes,
             plan_paths=res.padded_paths())
  # The same with 3 lanes per problem: 18 rows, padded to 20 on 4 devices. The
  # winners do not depend on the chunking; the summed iterations do (lanes stop
  # at the chunk end after the winner), so they are not compared.
  res = cbirrt.plan(toy.SPHERE, cbirrt.CBiRRTConfig(capacity=256, shortcut_iters=3),
                    starts, goals, scene, -lim, lim, jax.random.key(0), max_iters=150,
                    lanes=3)
  out.update(lanes_status=res.status, lanes_tree_sizes=res.tree_sizes,
             lanes_paths=res.padded_paths())
  # Compaction: 16 problems, 2 closed corridors; once the open ones are solved the search
  # narrows (to 2 rows on one device, 4 on four: a multiple of the device count).
  many = np.array([0.3, 0.0, 0.3, 0.3, 0.25, 0.3, 0.3, 0.3, 0.3, 0.0, 0.3, 0.3, 0.25, 0.3,
                   0.3, 0.3], np.float32)
  starts, goals, _ = toy.sphere_batch(len(many), gap=0.0)
  scene = toy.SphereScene(half_height=jnp.full((len(many),), 0.2), gap=jnp.asarray(many),
                          margin=jnp.full((len(many),), 0.01))
  res = cbirrt.plan(toy.SPHERE, cbirrt.CBiRRTConfig(capacity=256, shortcut_iters=3),
                    starts, goals, scene, -lim, lim, jax.random.key(1), max_iters=300,
                    compact_every=16)
  out.update(compact_status=res.status, compact_iterations=res.iterations,
             compact_tree_sizes=res.tree_sizes, compact_paths=res.padded_paths(),
             compact_widths=np.asarray(res.widths))

  # Training: 3 data-parallel steps of a tiny model, batch 16.
  rng = np.random.default_rng(0)
  n, r, num_points = 5, 3, 64
  q = rng.normal(size=(num_points, n)).astype(np.float32)
  ns = np.linalg.qr(rng.normal(size=(num_points, n, r)))[0].astype(np.float32)
  y = rng.integers(-1, 4, (2, num_points)).astype(np.int32)
  model = models.ConnectivityModel(hidden=(32, 32), feature_dim=8,
                                   proj_hidden=16, proj_dim=4)
  variables = jax.device_get(models.init_variables(model, jax.random.key(0),
                                                   q))
  tx = optax.adam(1e-3)
  state = sharding.replicate(train.TrainState(
      params=variables["params"], opt_state=tx.init(variables["params"]),
      norm=variables["norm"]))
  step_fn = train.make_train_step(model, tx, batch_size=16, tau=0.1,
                                  sigma=0.05, weights=np.ones(2), seed=0)
  batch = sharding.replicate({"q": q, "nullspace": ns, "labels": y})
  perm = sharding.replicate(train.epoch_permutation(0, 0, num_points))
  losses = []
  for step in range(3):
    state, m = step_fn(state, batch, perm, 0, step)
    losses.append(m["loss"])
  out["train_loss"] = np.asarray(losses)
  out["train_params"] = np.concatenate(
      [np.ravel(x) for x in jax.tree.leaves(jax.device_get(state.params))])

  # k-NN graph: 150 points, blocks of 50 rows (rounded up to 52 on 4 devices).
  x = rng.normal(size=(150, 4)).astype(np.float32)
  out["knn_idx"], out["knn_dist"] = labels.knn_graph(x, 7, block_rows=50)

  # Embedding: a batch above the sharding threshold (not a multiple of 4).
  fm = query.FeatureModel(
      {"task": "toy", "n": n, "model": dict(hidden=[32, 32], feature_dim=8,
                                            proj_hidden=16, proj_dim=4)},
      variables)
  qe = rng.normal(size=(query._SHARD_MIN_ROWS + 3, n)).astype(np.float32)  # pylint: disable=protected-access
  f = fm.embed(qe)
  out["embed_devices"] = np.int64(len(f.sharding.device_set))
  out["embed"] = np.asarray(f)
  return out


@pytest.fixture(scope="module")
def results(tmp_path_factory):
  """Both sides in child processes, side by side, with XLA's default emitters (this process may
  run with the suite's faster-compiling ones, which don't keep the 1- and 4-device programs
  bit for bit the same: `conftest.default_emitter_flags`)."""
  from conftest import default_emitter_flags  # pylint: disable=g-import-not-at-top
  folder = tmp_path_factory.mktemp("sharding")
  procs = {}
  for devices in (1, NUM_DEVICES):
    env = dict(os.environ, JAX_PLATFORMS="cpu")
    env["XLA_FLAGS"] = (default_emitter_flags(env.get("XLA_FLAGS", "")) + " --xla_force_host_"
                        f"platform_device_count={devices}").strip()
    procs[devices] = subprocess.Popen([sys.executable, __file__, str(folder / f"{devices}.npz")],
                                      env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
  out = {}
  try:
    for devices, proc in procs.items():
      log, _ = proc.communicate(timeout=400)
      assert proc.returncode == 0, log.decode()[-4000:]
      with np.load(folder / f"{devices}.npz") as z:
        out[devices] = dict(z)
  finally:
    for proc in procs.values():
      proc.kill()
  return out[1], out[NUM_DEVICES]


def test_runs_on_one_and_four_devices(results):
  single, sharded = results
  assert single["num_devices"] == 1 and sharded["num_devices"] == NUM_DEVICES
  assert sharded["embed_devices"] == NUM_DEVICES


def test_data_chunk_bitwise(results):
  single, sharded = results
  assert single["chunk_keep"].any()
  for key in ("chunk_q", "chunk_keep", "chunk_ns"):
    np.testing.assert_array_equal(sharded[key], single[key], err_msg=key)


def test_planner_bitwise(results):
  single, sharded = results
  assert (single["plan_status"] == 1).sum() >= 3  # the open corridors solve
  assert (single["lanes_status"] == 1).sum() >= (single["plan_status"] == 1).sum()
  for key in ("plan_status", "plan_iterations", "plan_steps",
              "plan_tree_sizes", "plan_paths", "lanes_status", "lanes_tree_sizes",
              "lanes_paths", "compact_status", "compact_iterations", "compact_tree_sizes",
              "compact_paths"):
    np.testing.assert_array_equal(sharded[key], single[key], err_msg=key)
  assert (single["compact_status"] != 1).sum() == 2  # the closed corridors
  for widths in (single["compact_widths"], sharded["compact_widths"]):
    assert widths[0] == 16 and len(widths) >= 2, widths  # it narrowed
  assert all(w % NUM_DEVICES == 0 for w in sharded["compact_widths"])  # whole shards


def test_train_step_close(results):
  single, sharded = results
  np.testing.assert_allclose(sharded["train_loss"], single["train_loss"],
                             rtol=1e-5, atol=1e-5)
  np.testing.assert_allclose(sharded["train_params"], single["train_params"],
                             rtol=0, atol=1e-5)


def test_knn_graph_exact(results):
  single, sharded = results
  np.testing.assert_array_equal(sharded["knn_idx"], single["knn_idx"])
  np.testing.assert_array_equal(sharded["knn_dist"], single["knn_dist"])


def test_embed_close(results):
  single, sharded = results
  np.testing.assert_allclose(sharded["embed"], single["embed"], rtol=0,
                             atol=1e-6)


def test_pad_unpad_and_errors(monkeypatch):
  x = {"a": np.arange(6.0), "b": np.ones((6, 2))}
  padded, pad = sharding.pad_batch(x, 4)
  assert pad == 2 and padded["a"].tolist() == [0, 1, 2, 3, 4, 5, 5, 5]
  assert sharding.unpad(padded, pad)["b"].shape == (6, 2)
  assert sharding.pad_batch(x, 3)[1] == 0
  with pytest.raises(ValueError, match="same leading"):
    sharding.pad_batch({"a": np.ones(3), "b": np.ones(4)}, 2)
  mesh = sharding.batch_mesh()
  assert mesh.axis_names == ("batch",) and mesh.size == jax.device_count()
  y, pad = sharding.shard_batch(np.arange(5.0), mesh)
  assert pad == -5 % mesh.size and y.sharding == sharding.batch_sharding(
      mesh, 1)
  for var in ("JAX_COORDINATOR_ADDRESS", "SLURM_NTASKS", "OMPI_COMM_WORLD_SIZE"):
    monkeypatch.delenv(var, raising=False)
  assert not sharding.maybe_initialize_distributed()  # a single process


if __name__ == "__main__":
  np.savez(pathlib.Path(sys.argv[1]), **_compute())
