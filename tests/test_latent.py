"""The latent planner (cbirrt.LatentChart) and its model (jaxconn.latent).

Planner: toy manifolds with exact charts, paths checked by test_cbirrt's independent
float64 checker; its steps against CBiRRT's own step and hand-computed latent steps.
Model: a small VAE on projected fixed_orientation configurations: training lowers the
loss, a resumed run gives the same bundle bit for bit, bad bundles are refused.
"""

import dataclasses
import json

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_cbirrt import CFG, LIM3, band_hit, check_path, sphere_problems, sphere_residual

from jaxconn import bench, latent, query, tasks
from jaxconn.planning import cbirrt, toy
from jaxconn.planning import tasks as ptasks


def _latlon(q):
  return jnp.stack([jnp.arcsin(jnp.clip(q[2], -1.0, 1.0)), jnp.arctan2(q[1], q[0])])


def _sphere_of(z):
  return jnp.stack([jnp.cos(z[0]) * jnp.cos(z[1]), jnp.cos(z[0]) * jnp.sin(z[1]),
                    jnp.sin(z[0])])


def _inflated(z):  # a poor decoder: 30 % off the sphere, the projection fixes it
  return 1.3 * _sphere_of(z)


def sphere_fns(decode=_sphere_of, **kw):
  chart = cbirrt.LatentChart(dim=2, encode=_latlon, decode=decode, **kw)
  return dataclasses.replace(toy.SPHERE, chart=chart)


LATLON = sphere_fns(step=0.1, jump_prob=0.1)
INFLATED = sphere_fns(_inflated, step=0.1, jump_prob=0.0)


@pytest.mark.parametrize("fns", [LATLON, INFLATED], ids=["exact", "inflated"])
def test_latent_planner_solves_the_sphere_corridor_with_valid_paths(fns):
  gaps = [0.3, 0.3, 0.2, 0.2]
  starts, goals, scene = sphere_problems(gaps)
  res = cbirrt.plan(fns, CFG, starts, goals, scene, -LIM3, LIM3, jax.random.key(0),
                    max_iters=3000)
  assert res.success.all(), res.status
  for b, gap in enumerate(gaps):
    check_path(res.paths[b], starts[b], goals[b], sphere_residual, band_hit(0.2, gap),
               -LIM3, LIM3)
    assert res.paths[b].shape[1] == 3  # configurations only: the codes are dropped


def test_latent_planner_fails_where_no_path_exists():
  starts, goals, scene = sphere_problems([0.0, 0.0])
  res = cbirrt.plan(LATLON, CFG, starts, goals, scene, -LIM3, LIM3, jax.random.key(1),
                    max_iters=200)
  assert not res.success.any()
  assert set(res.status.tolist()) <= {cbirrt.Status.BUDGET, cbirrt.Status.FULL}


def test_latent_planner_is_deterministic_and_batch_independent():
  gaps = [0.3, 0.2, 0.3]
  keys = jax.random.split(jax.random.key(5), 3)
  starts, goals, scene = sphere_problems(gaps)
  run = lambda idx: cbirrt.plan(
      LATLON, CFG, starts[idx], goals[idx], jax.tree.map(lambda x: x[idx], scene),
      -LIM3, LIM3, keys[idx], max_iters=3000)
  full, again, alone = run(np.arange(3)), run(np.arange(3)), run(np.array([1]))
  for b in range(3):
    np.testing.assert_array_equal(full.paths[b], again.paths[b])
  np.testing.assert_array_equal(full.paths[1], alone.paths[0])
  assert full.iterations[1] == alone.iterations[0]


def _step_inputs():
  q = toy.sphere_point(0.5, 0.2)
  tq = toy.sphere_point(0.9, 1.4)
  x = jnp.concatenate([q, _latlon(q)])
  target = jnp.concatenate([tq, _latlon(tq)])
  scene = toy.SphereScene(half_height=jnp.float32(0.2), gap=jnp.float32(0.3),
                          margin=jnp.float32(0.01))
  return q, tq, x, target, scene


def test_latent_step_moves_the_code_by_the_chart_step():
  q, tq, x, target, scene = _step_inputs()
  step = cbirrt._propose(LATLON, CFG, x, target, jnp.bool_(True), scene, -LIM3, LIM3,
                         latent=jnp.bool_(True))
  z, tz = np.asarray(_latlon(q), np.float64), np.asarray(_latlon(tq), np.float64)
  want_z = z + 0.1 * (tz - z) / np.linalg.norm(tz - z)
  lat, lon = want_z
  want_q = np.array([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)])
  assert bool(step.ok) and bool(step.moved) and not bool(step.reached)
  np.testing.assert_allclose(np.asarray(step.q[3:]), want_z, atol=1e-6)
  np.testing.assert_allclose(np.asarray(step.q[:3]), want_q, atol=1e-6)


def test_joint_space_jump_is_cbirrts_step_and_landing_is_exact():
  q, tq, x, target, scene = _step_inputs()
  jump = cbirrt._propose(LATLON, CFG, x, target, jnp.bool_(True), scene,
                         -LIM3, LIM3, latent=jnp.bool_(False))
  plain = cbirrt._propose(toy.SPHERE, CFG, q, tq, jnp.bool_(True), scene, -LIM3, LIM3)
  np.testing.assert_array_equal(np.asarray(jump.q[:3]), np.asarray(plain.q))
  np.testing.assert_allclose(np.asarray(jump.q[3:]), np.asarray(_latlon(plain.q)), atol=1e-6)
  assert bool(jump.ok) == bool(plain.ok) and bool(jump.moved) == bool(plain.moved)
  # Within one latent step of an on-manifold target (a tree node): land on it exactly.
  near = jnp.concatenate([toy.sphere_point(0.55, 0.25), _latlon(toy.sphere_point(0.55, 0.25))])
  land = cbirrt._propose(LATLON, CFG, x, near, jnp.bool_(True), scene, -LIM3, LIM3,
                         latent=jnp.bool_(True))
  assert bool(land.reached)
  np.testing.assert_array_equal(np.asarray(land.q), np.asarray(near))


def test_chart_of_the_wrong_size_is_refused():
  bad = sphere_fns(step=0.1)
  bad = dataclasses.replace(bad, chart=dataclasses.replace(bad.chart, dim=3))
  starts, goals, scene = sphere_problems([0.3])
  with pytest.raises(ValueError, match="LatentChart\\(dim=3\\).*build the chart"):
    cbirrt.plan(bad, CFG, starts, goals, scene, -LIM3, LIM3, jax.random.key(0))
  with pytest.raises(ValueError, match="jump_prob"):
    cbirrt.plan(sphere_fns(jump_prob=2.0), CFG, starts, goals, scene, -LIM3, LIM3,
                jax.random.key(0))
  with pytest.raises(ValueError, match="sample_scale=0.0"):
    cbirrt.plan(sphere_fns(sample_scale=0.0), CFG, starts, goals, scene, -LIM3, LIM3,
                jax.random.key(0))


# ------------------------------------------------------------------ model ---


def _numpy_vae(variables, q, z):
  """Independent float64 NumPy forward pass of latent.VAE: (posterior means of q, decode(z))."""
  p = jax.device_get(variables["params"])
  norm = jax.device_get(variables["norm"])
  mean, std = np.asarray(norm["mean"], np.float64), np.asarray(norm["std"], np.float64)

  def dense(h, name):
    return h @ np.asarray(p[name]["kernel"], np.float64) + np.asarray(p[name]["bias"], np.float64)

  def hidden(prefix):
    return sorted((k for k in p if k.startswith(prefix) and k[len(prefix):].isdigit()),
                  key=lambda k: int(k[len(prefix):]))

  h = (np.asarray(q, np.float64) - mean) / std
  for name in hidden("enc_"):
    h = np.maximum(dense(h, name), 0.0)
  mu = dense(h, "enc_mu")
  h = np.asarray(z, np.float64)
  for name in hidden("dec_"):
    h = np.maximum(dense(h, name), 0.0)
  return mu, dense(h, "dec_out") * std + mean


@pytest.fixture(scope="module")
def fo_dataset():
  """192 projected fixed_orientation configurations with their null-space bases."""
  task = tasks.get_task("fixed_orientation")
  q0 = task.random_q(jax.random.key(0), (768,))
  q, ok, _ = jax.vmap(lambda x: task.project(x, tol=1e-5))(q0)
  q = np.asarray(q)[np.asarray(ok) & np.asarray(jax.vmap(task.in_limits)(q))][:192]
  assert len(q) == 192
  return {"q": q, "nullspace": np.asarray(jax.vmap(task.nullspace)(jnp.asarray(q)))}


SMALL = latent.LatentConfig(hidden=(32, 32), epochs=6, batch_size=64, checkpoint_every=3,
                            log_every=1)


def test_vae_trains_resumes_bit_for_bit_and_loads(tmp_path, fo_dataset):
  latent.train_latent("fixed_orientation", fo_dataset, tmp_path / "a", SMALL,
                      progress=False, log=lambda *_: None)
  rows = [json.loads(r) for r in (tmp_path / "a" / "metrics.jsonl").read_text().splitlines()]
  assert [r["epoch"] for r in rows] == list(range(1, 7))
  assert rows[-1]["loss"] < rows[0]["loss"]
  # Stopped after 3 epochs, then resumed to 6: the same model.
  latent.train_latent("fixed_orientation", fo_dataset, tmp_path / "b",
                      dataclasses.replace(SMALL, epochs=3), progress=False, log=lambda *_: None)
  resumed = latent.train_latent("fixed_orientation", fo_dataset, tmp_path / "b", SMALL,
                                progress=False, log=lambda *_: None)
  assert resumed["epochs_run"] == 3
  ha, va = query.read_bundle(tmp_path / "a" / "latent.bundle", kind="jaxconn-latent",
                             model_keys=("hidden", "latent_dim"))
  hb, vb = query.read_bundle(tmp_path / "b" / "latent.bundle", kind="jaxconn-latent",
                             model_keys=("hidden", "latent_dim"))
  assert ha["payload_sha256"] == hb["payload_sha256"]
  lm = latent.LatentModel.load(tmp_path / "a")
  assert lm.latent_dim == tasks.get_task("fixed_orientation").manifold_dim == 5
  z = lm.encode(fo_dataset["q"][:7])
  assert z.shape == (7, 5) and lm.decode(z).shape == (7, 7)
  assert lm.decode(z[None]).shape == (1, 7, 7)
  # Both directions against an independent float64 NumPy forward pass of the bundle's weights.
  mu_ref, q_ref = _numpy_vae(lm.variables, fo_dataset["q"][:7], z)
  np.testing.assert_allclose(z, mu_ref, rtol=1e-4, atol=1e-4)
  np.testing.assert_allclose(lm.decode(z), q_ref, rtol=1e-4, atol=1e-4)
  # The chart's one-point functions are the model's batched ones.
  chart = lm.chart()
  assert chart is lm.chart() and chart.dim == 5
  np.testing.assert_allclose(np.asarray(chart.encode(jnp.asarray(fo_dataset["q"][0]))), z[0],
                             atol=1e-5)
  np.testing.assert_allclose(np.asarray(chart.decode(jnp.asarray(z[0]))), lm.decode(z)[0],
                             atol=1e-5)
  with pytest.raises(ValueError, match="NaN"):
    lm.encode(np.full((2, 7), np.nan))
  with pytest.raises(ValueError, match=r"\(\.\.\., 5\)"):
    lm.decode(np.zeros((2, 4)))
  # Other settings are not resumed from these checkpoints.
  with pytest.raises(Exception, match="different latent settings.*beta"):
    latent.train_latent("fixed_orientation", fo_dataset, tmp_path / "b",
                        dataclasses.replace(SMALL, beta=0.5), progress=False)


def test_bad_latent_bundles_are_refused(tmp_path, fo_dataset, bundle_dir):
  with pytest.raises(query.BundleError, match="no model bundle"):
    latent.LatentModel.load(tmp_path / "nothing")
  with pytest.raises(query.BundleError, match="'jaxconn-bundle' bundle, not a 'jaxconn-latent'"):
    latent.LatentModel.load(bundle_dir / "model.bundle")
  latent.train_latent("fixed_orientation", fo_dataset, tmp_path / "run" / "latent",
                      dataclasses.replace(SMALL, epochs=1), progress=False, log=lambda *_: None)
  path = tmp_path / "run" / "latent" / "latent.bundle"
  assert latent.LatentModel.load(tmp_path / "run").latent_dim == 5  # a run dir finds it
  blob = bytearray(path.read_bytes())
  blob[-3] ^= 0xFF
  path.write_bytes(bytes(blob))
  with pytest.raises(query.BundleError, match="corrupt.*jaxconn.latent --run"):
    latent.LatentModel.load(path)
  with pytest.raises(ValueError, match=r"q \(N, 7\)"):
    latent.train_latent("fixed_orientation", {"q": np.zeros((4, 6)), "nullspace": np.zeros((4, 6, 5))},
                        tmp_path / "c", SMALL, progress=False)


def test_bench_latent_planner_records_and_tables(tmp_path, fo_dataset):
  """run_task(planner='latent') plans with the chart (a fake planner records what it got)."""
  from test_bench import fake_result, stand_in_scenes
  run = tmp_path / "run"
  latent.train_latent("fixed_orientation", fo_dataset, run / "latent",
                      dataclasses.replace(SMALL, epochs=1), progress=False, log=lambda *_: None)
  got = []

  def fake_plan(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    got.append(fns)
    return fake_result(starts, goals, np.ones(len(starts), bool), fail=0)

  scenes = stand_in_scenes("fixed_orientation", num=2)
  bench.run_task("fixed_orientation", strategies=("joint",), planner="latent", num_scenes=2,
                 time_limit=1.0, out=tmp_path / "out", checkpoint=str(run), scenes=scenes,
                 check=0, progress=False, plan_fn=fake_plan,
                 latent={"jump_prob": 0.25, "sample_scale": 1.5})
  assert got and got[0].chart is not None and got[0].chart.jump_prob == 0.25
  assert got[0].chart.sample_scale == 1.5
  assert got[0].chart.dim == 5 and got[0].chart.step == 0.1
  rec = json.loads(bench.record_path(tmp_path / "out", "fixed_orientation", "latent",
                                     "joint").read_text())
  assert rec["planner"] == "latent" and rec["settings"]["latent"]["jump_prob"] == 0.25
  assert rec["settings"]["latent"]["latent_dim"] == 5
  assert rec["settings"]["latent"]["sample_scale"] == 1.5
  written = bench.write_tables(tmp_path / "out", "latent")
  assert [p.name for p in written] == ["table1_latent.md", "success_rates_latent.png"]
  table = written[0].read_text()
  # Ours, by hand: the fake solves both scenes in 0.5 s with path length 1, nothing re-checked.
  assert "| Fixed Orientation | Joint-Space | 0.500 ± 0.000 | 100 | 2 | 1.00 | 0/0 |" in table
  assert "8.230 ± 16.891 | 99 |" in table  # the paper's Latent Motion Joint-Space row
  assert "- `fixed_orientation` latent planner: device " in table
  assert "latent dimension 5, latent step 0.1, joint-space jumps 0.25" in table
  assert ptasks.latent_fns(tasks.get_task("fixed_orientation"), got[0].chart) is got[0]
