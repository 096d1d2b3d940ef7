"""Fused FK / Jacobians vs MuJoCo's C API (mj_kinematics, mj_jacSite) and Menagerie's Panda."""

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from jaxconn import kinematics as kin
from jaxconn import tasks

# Kinematic skeleton of MuJoCo Menagerie's panda_nohand.xml (Apache-2.0): body offsets and
# quaternions copied from that file, meshes and inertias removed.
MENAGERIE_PANDA = """
<mujoco><compiler angle="radian" autolimits="true"/><worldbody>
<body name="link0"><body name="link1" pos="0 0 0.333"><joint name="joint1" axis="0 0 1"/>
<body name="link2" quat="1 -1 0 0"><joint name="joint2" axis="0 0 1"/>
<body name="link3" pos="0 -0.316 0" quat="1 1 0 0"><joint name="joint3" axis="0 0 1"/>
<body name="link4" pos="0.0825 0 0" quat="1 1 0 0"><joint name="joint4" axis="0 0 1"/>
<body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0"><joint name="joint5" axis="0 0 1"/>
<body name="link6" quat="1 1 0 0"><joint name="joint6" axis="0 0 1"/>
<body name="link7" pos="0.088 0 0" quat="1 1 0 0"><joint name="joint7" axis="0 0 1"/>
<body name="attachment" pos="0 0 0.107" quat="0.3826834 0 0 0.9238795"><site name="attachment_site"/>
</body></body></body></body></body></body></body></body></body></worldbody></mujoco>"""

TASKS = ["fixed_orientation", "dual", "tocabi_dual", "triple"]


def _mj_fk(model, q):
  d = mujoco.MjData(model)
  d.qpos[:] = q
  mujoco.mj_kinematics(model, d)
  return d


@pytest.mark.parametrize("name", TASKS)
def test_fk_matches_mj_kinematics(name, rng):
  task = tasks.get_task(name)
  qs = rng.uniform(task.lower, task.upper, size=(16, task.n))
  xpos, xmat = jax.jit(jax.vmap(lambda q: kin.fk(task.chain, q)))(jnp.asarray(qs, jnp.float32))
  gpos, gmat = jax.jit(jax.vmap(lambda q: kin.geom_poses(task.chain, q)))(jnp.asarray(qs, jnp.float32))
  for k, q in enumerate(qs):
    d = _mj_fk(task.model, q)
    np.testing.assert_allclose(xpos[k], d.xpos, atol=1e-5)
    np.testing.assert_allclose(np.asarray(xmat[k]).reshape(-1, 9), d.xmat, atol=1e-5)
    np.testing.assert_allclose(gpos[k], d.geom_xpos, atol=1e-5)
    np.testing.assert_allclose(np.asarray(gmat[k]).reshape(-1, 9), d.geom_xmat, atol=1e-5)


@pytest.mark.parametrize("name", TASKS)
def test_site_jacobians_match_mj_jacSite(name, rng):
  task = tasks.get_task(name)
  qs = rng.uniform(task.lower, task.upper, size=(4, task.n))
  fn = jax.jit(jax.vmap(lambda q: kin.site_jacobians(task.chain, q, task.tool_sites)))
  pos, _, jacp, jacr = fn(jnp.asarray(qs, jnp.float32))
  for k, q in enumerate(qs):
    d = _mj_fk(task.model, q)
    mujoco.mj_comPos(task.model, d)
    for s_i, s in enumerate(task.tool_sites):
      jp, jr = np.zeros((3, task.model.nv)), np.zeros((3, task.model.nv))
      mujoco.mj_jacSite(task.model, d, jp, jr, int(s))
      np.testing.assert_allclose(pos[k, s_i], d.site_xpos[s], atol=1e-5)
      np.testing.assert_allclose(jacp[k, s_i], jp, atol=1e-5)
      np.testing.assert_allclose(jacr[k, s_i], jr, atol=1e-5)


def test_panda_frames_match_menagerie(rng):
  ref = mujoco.MjModel.from_xml_string(MENAGERIE_PANDA.replace('axis="0 0 1"/>', 'axis="0 0 1"/><geom size="0.01"/>'))
  task = tasks.get_task("fixed_orientation")
  ours = task.model
  np.testing.assert_allclose(ours.jnt_range, np.array([[-2.8973, 2.8973], [-1.7628, 1.7628], [-2.8973, 2.8973],
                                                       [-3.0718, -0.0698], [-2.8973, 2.8973], [-0.0175, 3.7525],
                                                       [-2.8973, 2.8973]]), atol=1e-9)
  for q in rng.uniform(task.lower, task.upper, size=(20, 7)):
    dr, do = _mj_fk(ref, q), _mj_fk(ours, q)
    for i in range(8):
      br, bo = ref.body(f"link{i}").id, ours.body(f"link{i}").id
      np.testing.assert_allclose(do.xpos[bo], dr.xpos[br], atol=1e-12)
      np.testing.assert_allclose(do.xmat[bo], dr.xmat[br], atol=1e-12)
    # Our flange site == Menagerie's attachment site position. Menagerie's attachment frame is
    # yawed +3pi/4 from link7; the Franka hand sits at -pi/4, i.e. the same frame turned by pi.
    np.testing.assert_allclose(do.site_xpos[ours.site("flange").id], dr.site_xpos[0], atol=1e-12)
    flip = np.diag([-1.0, -1.0, 1.0])
    np.testing.assert_allclose(do.xmat[ours.body("hand").id].reshape(3, 3), dr.site_xmat[0].reshape(3, 3) @ flip,
                               atol=1e-6)
    # TCP: 0.1034 m beyond the flange along the flange z axis.
    z = dr.site_xmat[0].reshape(3, 3)[:, 2]
    np.testing.assert_allclose(do.site_xpos[ours.site("tcp").id], dr.site_xpos[0] + 0.1034 * z, atol=1e-12)


def test_mjx_kinematics_agrees_with_fused_walk(rng):
  task = tasks.get_task("fixed_orientation")
  q = jnp.asarray(rng.uniform(task.lower, task.upper), jnp.float32)
  xpos, xmat = jax.jit(lambda q: kin.mjx_fk(task.mjx_model, q))(q)
  ypos, ymat = jax.jit(lambda q: kin.fk(task.chain, q))(q)
  np.testing.assert_allclose(xpos, ypos, atol=1e-5)
  np.testing.assert_allclose(np.asarray(xmat).reshape(-1, 3, 3), ymat, atol=1e-5)
