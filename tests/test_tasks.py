"""Registry, exported scenes, and one smoke test over every task (build, jit, FK, project, null space, IK, export)."""

import os

import jax
import mujoco
import numpy as np
import pytest

from jaxconn import ik, tasks
from jaxconn.planning import check as check_lib


def test_registry_lists_names_on_unknown_task():
  with pytest.raises(KeyError, match="valid tasks: dual, dual_fixed, fixed_orientation, tocabi_dual, tocabi_dual_fixed, triple"):
    tasks.get_task("quadruple")


EXPECTED = {"fixed_orientation": (7, 5), "dual": (14, 8), "dual_fixed": (14, 6), "triple": (21, 9),
            "tocabi_dual": (16, 10), "tocabi_dual_fixed": (16, 8)}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_smoke(name, tmp_path):
  task = tasks.get_task(name)
  assert (task.n, task.manifold_dim) == EXPECTED[name]
  key = jax.random.PRNGKey(0)
  q0 = task.random_q(key, (64,))  # tocabi_dual_fixed: none of the first 8 projections converge

  # (Collision distances: test_collision checks every task's against MuJoCo C.)
  @jax.jit
  def run(q0):
    q, ok, f = jax.vmap(task.project)(q0)
    ns = jax.vmap(task.nullspace)(q)
    tp, _ = jax.vmap(task.tool_poses)(q)
    return q, ok, f, ns, tp

  q, ok, f, ns, tp = run(q0)
  assert q.shape == (64, task.n) and ns.shape == (64, task.n, task.manifold_dim)
  assert tp.shape == (64, len(task.tool_sites), 3)
  for x in (q, f, ns, tp):
    assert np.all(np.isfinite(np.asarray(x)))
  pos, mat = task.sample_object_poses(key, 2)
  qi, keep, err = ik.solve_batch(task, key, pos, mat, restarts=4, max_iters=20)
  assert qi.shape == (2, 4, task.n) and keep.shape == (2, 4) and np.all(np.isfinite(np.asarray(qi)))
  # The exported scene is standalone MJCF whose qpos is q.
  path = task.export_xml(tmp_path / f"{name}.xml")
  model = mujoco.MjModel.from_xml_path(path)
  assert model.nq == task.n and model.njnt == task.n
  sites = [model.site(i).name for i in range(model.nsite)]
  assert sum(s.endswith("tcp") for s in sites) == len(task.tool_sites)
  data = mujoco.MjData(model)
  data.qpos[:] = np.asarray(q[0])
  mujoco.mj_kinematics(model, data)
  np.testing.assert_allclose(data.site_xpos[task.tool_sites], tp[0], atol=1e-5)
  assert model.npair == len(task.xml_pairs)
  # Projection and null space against MuJoCo C in float64 (the exported scene's PathChecker):
  # converged rows satisfy the constraint, and the basis is orthonormal, annihilated by the
  # residual's central-difference Jacobian, and as wide as that Jacobian's null space.
  ok = np.asarray(ok)
  assert ok.any(), "no projection of 64 random seeds converged"
  checker = check_lib.PathChecker(task, path)
  for i in np.flatnonzero(ok)[:4]:
    qi64 = np.asarray(q[i], np.float64)
    f0, side = checker.residual(qi64)
    assert np.linalg.norm(f0) < 2e-4 and side
    basis = np.asarray(ns[i], np.float64)
    np.testing.assert_allclose(basis.T @ basis, np.eye(task.manifold_dim), atol=1e-4)
    eps = 1e-6
    jac = np.stack([(checker.residual(qi64 + eps * e)[0] - checker.residual(qi64 - eps * e)[0])
                    / (2 * eps) for e in np.eye(task.n)], axis=1)  # (m, n)
    assert jac.shape == (task.n - task.manifold_dim, task.n)
    np.testing.assert_allclose(jac @ basis, 0.0, atol=1e-4)
    assert np.linalg.svd(jac, compute_uv=False)[-1] > 1e-2  # full row rank: no null direction missed


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_shared_base_export_compiles_to_the_standalone_model(name, tmp_path):
  """Per-scene files that include one shared base: MuJoCo compiles them to the standalone
  export's model (every MjModel array; the pairs as a set: the obstacles' come last); the
  base is written once and compiles alone."""
  task = tasks.get_task(name)
  rng = np.random.default_rng(0)
  scenes = [np.stack([np.stack([rng.uniform(-0.5, 0.5, 3) + [0.5, 0.0, 1.0], rng.uniform(0.02, 0.08, 3)])
                      for _ in range(tasks.NUM_OBSTACLES)]) for _ in range(2)]
  for i, obs in enumerate(scenes):
    full = mujoco.MjModel.from_xml_path(task.export_xml(tmp_path / f"full{i}.xml", obstacles=obs))
    split = task.export_xml(tmp_path / f"scene{i}.xml", obstacles=obs, shared_base=True)
    part = mujoco.MjModel.from_xml_path(split)
    assert tasks.model_differences(full, part) == []
    assert full.npair == part.npair == len(task.xml_pairs)
    assert not np.array_equal(full.pair_geom1, part.pair_geom1)  # the obstacles' pairs come last
    obstacle_ids = [full.geom(g).id for g in task.obstacle_geoms]
    np.testing.assert_allclose(part.geom_pos[obstacle_ids], obs[:, 0], rtol=1e-5)  # to_xml: 6 digits
    np.testing.assert_allclose(part.geom_size[obstacle_ids], obs[:, 1], rtol=1e-5)
    assert os.path.getsize(split) < os.path.getsize(tmp_path / f"full{i}.xml") / 3
  bases = sorted(p.name for p in tmp_path.glob(f"{name}_base-*.xml"))
  assert len(bases) == 1  # both scenes include the same base
  base = mujoco.MjModel.from_xml_path(str(tmp_path / bases[0]))
  assert base.nq == task.n and base.ngeom == full.ngeom - tasks.NUM_OBSTACLES
  with pytest.raises(ValueError, match="no <include>"):
    tasks.split_scene_xml((tmp_path / "scene0.xml").read_text(), task.obstacle_geoms)
  with pytest.raises(ValueError, match="no world geom named obstacle9"):
    tasks.split_scene_xml((tmp_path / "full0.xml").read_text(), ["obstacle9"])


def test_tocabi_names_follow_public_model():
  task = tasks.get_task("tocabi_dual")
  names = {task.model.body(i).name for i in range(task.model.nbody)}
  for side in "LR":
    for link in ("Shoulder1", "Shoulder2", "Shoulder3", "Armlink", "Elbow", "Forearm", "Wrist1", "Wrist2"):
      assert f"{side}_{link}_Link" in names
  assert "Upperbody_Link" in names


def test_tocabi_arms_mirror(rng):
  task = tasks.get_task("tocabi_dual")
  m = task.model
  d = mujoco.MjData(m)
  d.qpos[:] = 0
  mujoco.mj_kinematics(m, d)
  assert d.xpos[m.body("L_Wrist2_Link").id][1] > 0.8  # T-pose: the left hand far out along +y
  # The right arm is the left one reflected in the xz plane (M = diag(1, -1, 1)). A reflection
  # maps a rotation by t about axis a to one by t about -M a, and every right joint axis is
  # +-(M a) as SPEC.md's table gives it, so right angles = -left angles put every right link at
  # M x_left with orientation M R_left M, at any posture.
  mirror = np.diag([1.0, -1.0, 1.0])
  names = ["Shoulder1", "Shoulder2", "Shoulder3", "Armlink", "Elbow", "Forearm", "Wrist1",
           "Wrist2"]
  for q in [np.zeros(8), *rng.uniform(-1.5, 1.5, size=(3, 8))]:
    for k, name in enumerate(names):
      d.qpos[m.joint(f"L_{name}_Joint").qposadr[0]] = q[k]
      d.qpos[m.joint(f"R_{name}_Joint").qposadr[0]] = -q[k]
    mujoco.mj_kinematics(m, d)
    for name in names:
      bl, br = m.body(f"L_{name}_Link").id, m.body(f"R_{name}_Link").id
      np.testing.assert_allclose(mirror @ d.xpos[bl], d.xpos[br], atol=1e-9)
      np.testing.assert_allclose(mirror @ d.xmat[bl].reshape(3, 3) @ mirror,
                                 d.xmat[br].reshape(3, 3), atol=1e-9)


def test_check_q_errors():
  task = tasks.get_task("dual")
  with pytest.raises(ValueError, match=r"shape \(\.\.\., 14\)"):
    task.check_q(np.zeros(7))
  with pytest.raises(ValueError, match="NaN"):
    task.check_q(np.full(14, np.nan))
  with pytest.raises(ValueError, match="limits of joint left_joint4"):
    task.check_q(np.zeros(14), check_limits=True)
