"""CBiRRT on toy manifolds, checked by an independent float64 NumPy checker.

The checker knows each toy's constraint and TRUE obstacles (no collision
margin) in closed form and shares no code with the planner.
"""

import dataclasses
import time
import types

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from jaxconn.planning import cbirrt, toy
from jaxconn.planning import path as path_lib
from jaxconn.planning import tree as tree_lib

TOL = 1e-3  # planning tolerance on the constraint residual
CFG = cbirrt.CBiRRTConfig(capacity=512, shortcut_iters=10)
LIM3 = np.full(3, 1.2, np.float32)
LIM2 = np.full(2, 1.5, np.float32)


# ----------------------------------------------------- independent checker ---


def sphere_residual(p):
  return np.linalg.norm(p, axis=-1) - 1.0


def torus_residual(p):
  rho = np.hypot(p[..., 0], p[..., 1])
  return np.hypot(rho - toy.TORUS_R, p[..., 2]) - toy.TORUS_r


def band_hit(half_height, gap):
  def hit(p):
    in_gap = (p[..., 0] > 0) & (np.abs(p[..., 1]) < gap)
    return (np.abs(p[..., 2]) < half_height) & ~in_gap
  return hit


def box_hit(lo, hi):
  return lambda p: np.all((p > lo) & (p < hi), axis=-1)


def check_path(path, start, goal, residual, hit, lower, upper,
               resolution=CFG.edge_resolution, fine=8):
  """Asserts that path (L, n) is a valid densified path from start to goal."""
  path = np.asarray(path, np.float64)
  assert path.ndim == 2 and len(path) >= 2
  np.testing.assert_array_equal(path[0], np.asarray(start, np.float64))
  np.testing.assert_array_equal(path[-1], np.asarray(goal, np.float64))
  gaps = np.linalg.norm(np.diff(path, axis=0), axis=-1)
  assert gaps.max() <= resolution, gaps.max()
  t = np.linspace(0.0, 1.0, fine + 1)[:, None, None]
  pts = (path[:-1] + t * (path[1:] - path[:-1])).reshape(-1, path.shape[1])
  assert np.abs(residual(pts)).max() < TOL
  assert not hit(pts).any()
  assert np.all(pts >= lower) and np.all(pts <= upper)


# ----------------------------------------------------------------- helpers ---


def sphere_problems(gaps, half_height=0.2):
  """North cap -> south cap problems, one per corridor half-width in gaps."""
  num = len(gaps)
  starts, goals, _ = toy.sphere_batch(num, gap=0.0, half_height=half_height)
  scene = toy.SphereScene(
      half_height=jnp.full((num,), half_height, jnp.float32),
      gap=jnp.asarray(gaps, jnp.float32), margin=jnp.full((num,), 0.01))
  return starts, goals, scene


def plan_sphere(gaps, key=0, **kw):
  starts, goals, scene = sphere_problems(gaps)
  keys = jax.random.split(jax.random.key(key), len(gaps))
  return starts, goals, cbirrt.plan(
      toy.SPHERE, kw.pop("cfg", CFG), starts, goals, scene, -LIM3, LIM3,
      keys, **kw)


def plan_checked(fns, residual, starts, goals, lo, hi, lim, key, max_iters):
  """Plans around one box obstacle per problem; all must succeed and check."""
  num = len(starts)
  scene = toy.BoxScene(lo=jnp.tile(lo, (num, 1)), hi=jnp.tile(hi, (num, 1)),
                       margin=jnp.full((num,), 0.01))
  res = cbirrt.plan(fns, CFG, starts, goals, scene, -lim, lim,
                    jax.random.key(key), max_iters=max_iters)
  assert res.success.all(), res.status
  for b in range(num):
    check_path(res.paths[b], starts[b], goals[b], residual, box_hit(lo, hi),
               -lim, lim)
  return res


# ------------------------------------------------------------------- tests ---


def test_sphere_band_with_gap_solved_and_valid():
  starts, goals, res = plan_sphere([0.3, 0.3, 0.2, 0.2], max_iters=3000)
  assert res.success.all(), res.status
  for b in range(4):
    check_path(res.paths[b], starts[b], goals[b], sphere_residual,
               band_hit(0.2, [0.3, 0.3, 0.2, 0.2][b]), -LIM3, LIM3)
    assert np.isclose(res.path_length[b],
                      np.linalg.norm(np.diff(res.paths[b], axis=0), axis=1).sum())
  assert np.all(res.time_s > 0) and np.all(res.iterations > 0)
  assert res.path_len.tolist() == [len(p) for p in res.paths]
  padded = res.padded_paths()
  assert padded.shape == (4, res.path_len.max(), 3)


def test_sphere_wall_fails_within_budget():
  # gap 0: the band splits the sphere into two caps; no path exists.
  _, _, res = plan_sphere([0.0, 0.0, 0.0, 0.0], max_iters=300)
  assert not res.success.any()
  assert all(len(p) == 0 for p in res.paths)
  assert np.isnan(res.path_length).all() and np.isnan(res.time_s).all()
  assert set(res.status.tolist()) <= {cbirrt.Status.BUDGET, cbirrt.Status.FULL}
  assert np.all(res.iterations <= 300)


def test_deterministic_and_batch_independent():
  gaps = [0.3, 0.0, 0.2, 0.3]
  keys = jax.random.split(jax.random.key(7), 4)
  starts, goals, scene = sphere_problems(gaps)
  run = lambda idx: cbirrt.plan(
      toy.SPHERE, CFG, starts[idx], goals[idx],
      jax.tree.map(lambda x: x[idx], scene), -LIM3, LIM3, keys[idx],
      max_iters=200)
  full = np.arange(4)
  a, b = run(full), run(full)
  # The same problems in another order and batch: per-problem results agree.
  perm = np.array([3, 1, 2, 0])
  c = run(perm)
  single = run(np.array([2]))  # batch of one: its own compiled program
  for r, order in ((b, full), (c, perm), (single, [2])):
    np.testing.assert_array_equal(r.status, a.status[order])
    np.testing.assert_array_equal(r.iterations, a.iterations[order])
    np.testing.assert_array_equal(r.tree_sizes, a.tree_sizes[order])
    for i, j in enumerate(order):
      np.testing.assert_array_equal(r.paths[i], a.paths[j])


def test_solved_problems_stop_consuming_iterations():
  # Easy problems next to an impossible one: theirs match a run without it.
  _, _, mixed = plan_sphere([0.3, 0.0, 0.3, 0.3], max_iters=400)
  _, _, easy = plan_sphere([0.3, 0.3, 0.3, 0.3], max_iters=400)
  assert mixed.status[1] in (cbirrt.Status.BUDGET, cbirrt.Status.FULL)
  for b in (0, 2, 3):
    assert mixed.success[b] and mixed.iterations[b] < 400
    assert mixed.iterations[b] == easy.iterations[b]
    np.testing.assert_array_equal(mixed.paths[b], easy.paths[b])


def test_chunked_edge_check_gives_the_full_edge_verdict():
  # The planning-time check (rounds of a few points, stopping at the first
  # failure) against _edge's one-shot evaluation of every point at full size:
  # the same verdict on edges of 1 to beyond max_edge_segments segments, free
  # and through the band (gap 0.3 around longitude 0), on and off the sphere.
  cfg = dataclasses.replace(CFG, step=0.1)
  chunk, most = cbirrt._edge_chunk(cfg), cfg.max_edge_segments
  assert 1 < chunk < most
  rng = np.random.default_rng(5)
  lat = rng.uniform(-0.6, 0.6, 400)
  lon = rng.uniform(-np.pi, np.pi, 400)
  qa = np.stack([toy.sphere_point(a, b) for a, b in zip(lat, lon)])
  d = rng.normal(size=(400, 3))
  d /= np.linalg.norm(d, axis=1, keepdims=True)
  length = rng.uniform(0.0, 1.3 * most * cbirrt._spacing(cfg), 400)
  qb = np.array(jax.vmap(lambda q: toy.SPHERE.project(q, None)[0])(
      jnp.asarray(qa + length[:, None] * d, jnp.float32)))
  qb[::17] += 0.05  # some ends off the manifold
  scene = toy.SphereScene(half_height=jnp.float32(0.2), gap=jnp.float32(0.3),
                          margin=jnp.float32(0.01))
  lo, hi = -LIM3, LIM3
  full = jax.jit(jax.vmap(lambda a, b: cbirrt._edge(toy.SPHERE, cfg, a, b, scene, lo, hi,
                                                    cbirrt._STRICT)[2]))(qa, qb)
  chunked = jax.jit(jax.vmap(lambda a, b, on: cbirrt._edge_ok(
      toy.SPHERE, cfg, a, b, scene, lo, hi, on)))
  got = chunked(qa, qb, np.ones(400, bool))
  np.testing.assert_array_equal(np.asarray(got), np.asarray(full))
  segs = np.ceil(np.linalg.norm(qb - qa, axis=1) / cbirrt._spacing(cfg))
  for cut in (segs <= chunk, (segs > chunk) & (segs <= most), segs > most):
    assert cut.sum() >= 20  # every regime is exercised
  assert np.asarray(full)[(segs > chunk) & (segs <= most)].any()  # long valid edges
  assert not np.asarray(full)[(segs > chunk) & (segs <= most)].all()
  assert not np.asarray(got)[segs > most].any()
  assert not np.asarray(chunked(qa, qb, np.zeros(400, bool))).any()  # inactive: no verdict
  # check_end (the planner's loops, whose steps leave their point check to the edge):
  # the verdict and qb's own point check, with one-segment edges taking a round.
  qb[::5] *= 1.0 + 3e-3  # some ends just off the sphere, beyond the 1e-3 point tolerance
  ends = jax.jit(jax.vmap(lambda b: cbirrt._point_ok(toy.SPHERE, cfg, b, scene, lo, hi,
                                                     cbirrt._STRICT)))(qb)
  full = jax.jit(jax.vmap(lambda a, b: cbirrt._edge(toy.SPHERE, cfg, a, b, scene, lo, hi,
                                                    cbirrt._STRICT)[2]))(qa, qb)
  with_end = jax.jit(jax.vmap(lambda a, b: cbirrt._edge_ok(
      toy.SPHERE, cfg, a, b, scene, lo, hi, True, check_end=True)))(qa, qb)
  np.testing.assert_array_equal(np.asarray(with_end), np.asarray(full) & np.asarray(ends))
  assert (np.asarray(full) & ~np.asarray(ends)).sum() >= 5  # valid edges to invalid ends
  # One-segment edges (no interior point): only qb's check can fail them.
  near = np.array(jax.vmap(lambda q: toy.SPHERE.project(q, None)[0])(
      jnp.asarray(qa[:40] + 0.3 * cbirrt._spacing(cfg) * d[:40], jnp.float32)))
  near[::2] *= 1.0 + 3e-3
  one = jax.jit(jax.vmap(lambda a, b: cbirrt._edge_ok(
      toy.SPHERE, cfg, a, b, scene, lo, hi, True, check_end=True)))(qa[:40], near)
  near_ok = jax.vmap(lambda b: cbirrt._point_ok(toy.SPHERE, cfg, b, scene, lo, hi,
                                                cbirrt._STRICT))(near)
  np.testing.assert_array_equal(np.asarray(one), np.asarray(near_ok))
  assert 5 <= np.asarray(one).sum() <= 20  # the perturbed half fails


def test_lanes_solve_each_query_with_its_fastest_lane():
  # lanes=K runs K searches per query; the reference is the plain planner on the
  # B * K lane problems as separate problems (lane 0: the query's key, lane j:
  # fold_in(key, j)), each run to the end. Per query the result must be the
  # solved lane with the fewest steps (ties: the lowest lane), whatever the
  # host's chunking; the impossible query (gap 0) fails in every lane.
  gaps, lanes, budget = [0.3, 0.0, 0.2], 4, 300
  starts, goals, scene = sphere_problems(gaps)
  keys = jax.random.split(jax.random.key(11), len(gaps))
  raw = jax.random.key_data(keys)
  lane_keys = jnp.stack([raw[b] if j == 0 else jax.random.fold_in(raw[b], j)
                         for b in range(len(gaps)) for j in range(lanes)])
  rep = lambda x: np.repeat(np.asarray(x), lanes, axis=0)
  ref = cbirrt.plan(toy.SPHERE, CFG, rep(starts), rep(goals), jax.tree.map(rep, scene),
                    -LIM3, LIM3, lane_keys, max_iters=budget)
  runs = [cbirrt.plan(toy.SPHERE, CFG, starts, goals, scene, -LIM3, LIM3, keys,
                      max_iters=budget, lanes=lanes, target_chunk_s=chunk)
          for chunk in (1e-4, 0.05)]  # a few ticks per chunk, and many
  for b in range(len(gaps)):
    row = slice(b * lanes, (b + 1) * lanes)
    solved = np.flatnonzero(ref.success[row])
    for res in runs:
      assert res.lanes == lanes and len(res.paths) == len(gaps)
      if not len(solved):
        assert not res.success[b] and len(res.paths[b]) == 0
        assert res.status[b] in (cbirrt.Status.BUDGET, cbirrt.Status.FULL)
        assert res.iterations[b] == ref.iterations[row].sum()  # every lane ran out
        continue
      win = b * lanes + solved[np.argmin(ref.steps[row][solved])]
      assert res.success[b] and res.status[b] == cbirrt.Status.SOLVED
      np.testing.assert_array_equal(res.paths[b], ref.paths[win])
      np.testing.assert_array_equal(res.tree_sizes[b], ref.tree_sizes[win])
      assert res.winner_steps[b] == ref.steps[win] < res.steps[b]  # steps: all lanes
      # The other lanes stopped when the winner was seen solved: no more work
      # than running them to the end, at least the winner's own.
      assert ref.iterations[win] <= res.iterations[b] <= ref.iterations[row].sum()
      check_path(res.paths[b], starts[b], goals[b], sphere_residual,
                 band_hit(0.2, gaps[b]), -LIM3, LIM3)
  assert not runs[0].success[1] and runs[0].success[[0, 2]].all()
  assert runs[0].iterations[0] < ref.iterations[:lanes].sum()  # short chunks: stopped early
  # Some query's fastest lane is not lane 0 (else the test shows nothing).
  assert any(np.argmin(np.where(ref.success[b * lanes:(b + 1) * lanes],
                                ref.steps[b * lanes:(b + 1) * lanes], 1 << 30)) > 0
             for b in (0, 2))
  one = cbirrt.plan(toy.SPHERE, CFG, starts, goals, scene, -LIM3, LIM3, keys,
                    max_iters=budget, lanes=1)  # lane 0 alone: the plain planner
  np.testing.assert_array_equal(one.winner_steps, one.steps)
  for b in range(len(gaps)):
    np.testing.assert_array_equal(one.paths[b], ref.paths[b * lanes])
  for bad in (0, -1, 1.5, True):
    with pytest.raises(ValueError, match="lanes"):
      cbirrt.plan(toy.SPHERE, CFG, starts, goals, scene, -LIM3, LIM3, keys, lanes=bad)


def test_time_limit_honoured():
  # Trees large enough not to fill within the limit: the clock stops the
  # impossible problems, the possible one is solved on the way.
  cfg = dataclasses.replace(CFG, capacity=4096)
  plan_sphere([0.3] * 4, cfg=cfg, max_iters=3000)  # compile everything first
  seen = []
  t0 = time.perf_counter()
  _, _, res = plan_sphere([0.0, 0.0, 0.3, 0.0], time_limit=0.3, cfg=cfg,
                          progress=seen.append)
  wall = time.perf_counter() - t0
  assert len(seen) >= 2 and seen[-1].elapsed_s == res.elapsed_s
  assert np.all(np.diff([p.elapsed_s for p in seen]) > 0)
  np.testing.assert_array_equal(seen[-1].iterations, res.iterations)
  assert np.all(res.steps >= res.iterations)
  assert res.status.tolist() == [cbirrt.Status.TIMEOUT, cbirrt.Status.TIMEOUT,
                                 cbirrt.Status.SOLVED, cbirrt.Status.TIMEOUT]
  assert 0.3 <= res.elapsed_s < 0.45, res.elapsed_s
  assert wall < res.elapsed_s + 0.5
  assert res.time_s[2] <= res.elapsed_s
  assert np.all(res.iterations[[0, 1, 3]] > res.iterations[2])


def test_tree_growth_changes_nothing_but_fullness():
  # Two solvable problems and an impossible one (its trees grow until the
  # budget). Fixed 64-slot trees: the impossible one fills them (FULL).
  # Growing from 64 slots (to 512): every result equals the fixed 1024-slot run's
  # (same iterations, trees and paths: growth only adds empty slots), the
  # clock excludes the growth and its compilation, and the ceiling holds.
  gaps, budget = [0.3, 0.0, 0.2], 400
  big = dataclasses.replace(CFG, capacity=1024)
  _, _, ref = plan_sphere(gaps, cfg=big, max_iters=budget)
  assert ref.status[1] == cbirrt.Status.BUDGET and ref.tree_sizes[1].max() > 128
  assert ref.success[[0, 2]].all() and ref.capacity == 1024 and ref.grow_s == 0
  assert ref.setup_s > 0  # compilation happens before the clock starts
  _, _, fixed = plan_sphere(gaps, cfg=dataclasses.replace(CFG, capacity=64),
                            max_iters=budget)
  assert fixed.status[1] == cbirrt.Status.FULL and fixed.tree_sizes[1].max() == 64
  grow = dataclasses.replace(CFG, capacity=64, max_capacity=1024)
  _, _, res = plan_sphere(gaps, cfg=grow, max_iters=budget)
  np.testing.assert_array_equal(res.status, ref.status)
  np.testing.assert_array_equal(res.iterations, ref.iterations)
  np.testing.assert_array_equal(res.tree_sizes, ref.tree_sizes)
  for a, b in zip(res.paths, ref.paths):
    np.testing.assert_array_equal(a, b)
  # Grown (eightfold) only when less than an eighth of the slots were free.
  need, cap, old = ref.tree_sizes.max(), res.capacity, res.capacity // cbirrt._GROWTH
  assert cap == 512 and res.grow_s > 0
  assert old - old // 8 < need <= cap
  ceiling = dataclasses.replace(CFG, capacity=64, max_capacity=128)
  _, _, capped = plan_sphere(gaps, cfg=ceiling, max_iters=budget)
  assert capped.status[1] == cbirrt.Status.FULL and capped.capacity == 128
  assert capped.tree_sizes[1].max() == 128
  for r in (ref, fixed, res, capped):  # no tree holds more than its slots
    assert r.tree_sizes.max() <= r.capacity
  # Post-processing after growth: when the solved paths plus the shortcut's
  # headroom fit the initial width, they are cut to it and run through the
  # programs compiled before the search (one new shortcut program, none at the
  # grown width), with the results of a run that never grew.
  few = dataclasses.replace(CFG, shortcut_iters=2)  # headroom 2 x 63 waypoints
  _, _, ref2 = plan_sphere(gaps, cfg=dataclasses.replace(few, capacity=1024),
                           max_iters=budget)
  start = int(ref2.tree_sizes.max())  # the impossible problem outgrows this
  wide = dataclasses.replace(few, capacity=start, max_capacity=1024)
  # (The solved paths have far fewer than 2 x start - 126 nodes; else the check
  # below on the compiled programs fails.)
  compiled = cbirrt._shortcut._cache_size()
  _, _, trim = plan_sphere(gaps, cfg=wide, max_iters=budget)
  assert trim.capacity == 1024 and trim.grow_s > 0
  assert cbirrt._shortcut._cache_size() == compiled + 1
  np.testing.assert_array_equal(trim.status, ref2.status)
  np.testing.assert_array_equal(trim.iterations, ref2.iterations)
  for a, b in zip(trim.paths, ref2.paths):
    np.testing.assert_array_equal(a, b)


def test_compaction_changes_nothing_but_the_width():
  # Eight problems, two impossible (gap 0, run to the budget): after the easy ones
  # are solved the search goes on in a narrower batch. Every result equals the
  # run that keeps the full width (compact_every=0), bit for bit, also with the
  # trees growing in the narrow batch (the full batch grows to match when the rows
  # go back) and with lanes (lanes retired across a compacted batch).
  gaps, budget = [0.3, 0.0, 0.3, 0.3, 0.2, 0.3, 0.0, 0.2], 400
  # (256 slots: the easy problems fit, the impossible ones outgrow them after the
  # compaction, so the narrow batch grows and the full one must follow.)
  grow = dataclasses.replace(CFG, capacity=256, max_capacity=1024)
  for cfg, lanes in ((CFG, 1), (grow, 1), (CFG, 2)):
    _, _, ref = plan_sphere(gaps, cfg=cfg, max_iters=budget, compact_every=0, lanes=lanes)
    _, _, res = plan_sphere(gaps, cfg=cfg, max_iters=budget, compact_every=16, lanes=lanes,
                            compact_min_width=8)
    assert ref.widths == (len(gaps) * lanes,) and ref.compact_s == 0
    assert len(res.widths) >= 2 and res.widths[0] == len(gaps) * lanes, res.widths
    assert all(w * cbirrt._COMPACT_SHRINK <= v for v, w in zip(res.widths, res.widths[1:]))
    assert res.compact_s > 0
    assert not ref.success[[1, 6]].any() and ref.success[[0, 2, 3, 4, 5, 7]].all(), ref.status
    # (With lanes, a query's other lanes stop at the end of the chunk its winner was
    # seen in, so its summed iterations and steps depend on the chunking: the
    # winner's result does not.)
    same = ("status", "tree_sizes", "winner_steps") + (("iterations", "steps") if lanes == 1 else ())
    for name in same:
      np.testing.assert_array_equal(getattr(res, name), getattr(ref, name), err_msg=name)
    assert res.capacity == ref.capacity
    for a, b in zip(res.paths, ref.paths):
      np.testing.assert_array_equal(a, b)
  assert res.capacity == CFG.capacity
  _, _, grown = plan_sphere(gaps, cfg=grow, max_iters=budget, compact_every=16,
                            compact_min_width=8)
  assert grown.widths == (8, 2) and grown.capacity == 1024 and grown.grow_s > 0
  assert grown.tree_sizes.max() > grow.capacity - grow.capacity // 8  # grew when narrow
  # The default minimum width (16) leaves a batch of 8 alone.
  _, _, wide = plan_sphere(gaps, cfg=grow, max_iters=budget, compact_every=16)
  assert wide.widths == (8,) and wide.compact_s == 0
  with pytest.raises(ValueError, match="compact_every"):
    plan_sphere(gaps, compact_every=-1)
  with pytest.raises(ValueError, match="compact_min_width"):
    plan_sphere(gaps, compact_min_width=None)


def test_compaction_is_on_by_default_on_cpus_only():
  # The default period follows the mesh's platform: compaction pays on a CPU (3.1x for the
  # tail of a batch of 8, results/cpu_compaction) and not on a GPU (1.24x on an H200).
  from jaxconn import sharding
  assert cbirrt.default_compact_every(sharding.batch_mesh()) == cbirrt.COMPACT_EVERY == 32
  fake = lambda *platforms: types.SimpleNamespace(
      devices=np.array([types.SimpleNamespace(platform=p) for p in platforms]))
  assert cbirrt.default_compact_every(fake("cpu", "cpu")) == 32
  assert cbirrt.default_compact_every(fake("gpu")) == 0
  assert cbirrt.default_compact_every(fake("cpu", "gpu")) == 0


def test_post_width_keeps_the_compiled_width_while_paths_fit():
  # Compiled at 2 x 100 slots; one shortcut round adds at most 63 waypoints.
  compiled = (None, dataclasses.replace(CFG, capacity=100, shortcut_iters=1), 0)
  grown = (None, dataclasses.replace(compiled[1], capacity=800), 0)
  for longest, want in [(0, compiled), (137, compiled), (138, grown), (1600, grown)]:
    static, width = cbirrt._post_width(compiled, grown, np.array([3, longest, 0]))
    assert static is want and width == 2 * want[1].capacity, longest
  none = (None, dataclasses.replace(compiled[1], shortcut_iters=0), 0)
  assert cbirrt._post_width(none, grown, np.array([200]))[1] == 200  # no headroom needed


def test_circle_goes_around_the_box():
  # The box blocks the top of the circle: the path must pass through y < 0.
  lo, hi = np.array([-0.3, 0.7], np.float32), np.array([0.3, 1.3], np.float32)
  ang = np.array([np.pi / 6, 5 * np.pi / 6])
  start = np.stack([np.cos(ang), np.sin(ang)], -1).astype(np.float32)
  starts, goals = start[:1].repeat(2, 0), start[1:].repeat(2, 0)
  res = plan_checked(toy.CIRCLE, sphere_residual, starts, goals, lo, hi, LIM2,
                     key=1, max_iters=500)
  for b in range(2):
    assert res.paths[b][:, 1].min() < -0.9
    # Around the bottom: 240 degrees of arc (densified chords are shorter).
    assert 4 * np.pi / 3 * 0.99 < res.path_length[b] < 4 * np.pi / 3 * 1.01


def test_torus_with_newton_projection():
  lo, hi = np.array([-1.5, -0.2, -0.5], np.float32), np.array(
      [-0.5, 0.2, 0.1], np.float32)
  starts = np.stack([toy.torus_point(0.0, 0.5), toy.torus_point(0.0, -2.0)])
  goals = np.stack([toy.torus_point(np.pi, 0.5), toy.torus_point(2.5, 1.0)])
  plan_checked(toy.TORUS, torus_residual, starts, goals, lo, hi,
               np.full(3, 1.5, np.float32), key=2, max_iters=2000)


def test_invalid_start_is_reported():
  starts, goals, scene = sphere_problems([0.3] * 4)
  starts = starts.copy()
  starts[1] = [0.0, 0.0, 0.5]  # off the sphere
  starts[2] = toy.sphere_point(0.0, np.pi)  # inside the band
  res = cbirrt.plan(toy.SPHERE, CFG, starts, goals, scene, -LIM3, LIM3,
                    jax.random.key(0), max_iters=3000)
  assert res.status.tolist()[1:3] == [cbirrt.Status.INVALID] * 2
  assert res.iterations[1] == 0 and res.iterations[2] == 0
  assert res.success[[0, 3]].all()


def test_pair_grid_plans_all_pairs_of_one_scene():
  s = np.stack([toy.sphere_point(1.2, a) for a in (0.0, 2.0)])
  g = np.stack([toy.sphere_point(-1.2, a) for a in (0.5, -1.0)])
  starts, goals = cbirrt.pair_grid(jnp.asarray(s), jnp.asarray(g))
  assert starts.shape == (4, 3)
  np.testing.assert_array_equal(starts[1], s[0])
  np.testing.assert_array_equal(goals[1], g[1])
  scene = toy.SphereScene(half_height=jnp.float32(0.2), gap=jnp.float32(0.3),
                          margin=jnp.float32(0.01))  # one scene, shared
  res = cbirrt.plan(toy.SPHERE, CFG, starts, goals, scene, -LIM3, LIM3,
                    jax.random.key(3), max_iters=3000, params_axes=None)
  assert res.success.all(), res.status
  for b in range(4):
    check_path(res.paths[b], starts[b], goals[b], sphere_residual,
               band_hit(0.2, 0.3), -LIM3, LIM3)


def test_bad_shapes_raise():
  with pytest.raises(ValueError):
    cbirrt.plan(toy.SPHERE, CFG, np.zeros((2, 3)), np.zeros((3, 3)), None,
                -LIM3, LIM3, jax.random.key(0))


def test_config_refuses_unusable_settings():
  # Each unusable setting is refused when the config is built, naming it; the
  # boundary values are accepted.
  for kw, name in [(dict(step=0.0), "step"), (dict(step=float("nan")), "step"),
                   (dict(lam=0.5), "lam"), (dict(capacity=1), "capacity"),
                   (dict(capacity=4096, max_capacity=2048), "max_capacity 2048 is below capacity 4096"),
                   (dict(max_extend_steps=0), "max_extend_steps"),
                   (dict(edge_resolution=-0.01), "edge_resolution"), (dict(edge_margin=1.5), "edge_margin"),
                   (dict(residual_tol=0.0), "residual_tol"), (dict(goal_bias=1.2), "goal_bias"),
                   (dict(steps_per_chunk=0), "steps_per_chunk"), (dict(shortcut_iters=-1), "shortcut_iters")]:
    with pytest.raises(ValueError, match=name):
      cbirrt.CBiRRTConfig(**kw)
  ok = cbirrt.CBiRRTConfig(capacity=2, max_capacity=2, lam=1.0, edge_margin=1.0, goal_bias=1.0,
                           shortcut_iters=0)
  assert ok.capacity_ceiling == 2
  assert cbirrt.CBiRRTConfig(capacity=4096, max_capacity=0).capacity_ceiling == 4096


def test_tree_add_nearest_branch_and_capacity():
  trees = tree_lib.init(jnp.zeros(2), jnp.ones(2), capacity=4)
  trees, a, ok_a = tree_lib.add(trees, 0, jnp.array([0.5, 0.0]), 0, True)
  trees, b, ok_b = tree_lib.add(trees, 0, jnp.array([0.9, 0.1]), a, True)
  trees, _, ok_off = tree_lib.add(trees, 0, jnp.array([9.0, 9.0]), b, False)
  assert (int(a), int(b), bool(ok_a), bool(ok_b), bool(ok_off)) == (1, 2, True, True, False)
  assert int(tree_lib.nearest(trees, 0, jnp.array([1.0, 0.0]))) == 2
  assert int(tree_lib.nearest(trees, 1, jnp.array([0.0, 0.0]))) == 0
  assert int(tree_lib.nearest_within(trees, 0, jnp.array([0.4, 0.0]), (2, 4), 1)) == 1
  nodes, count = tree_lib.branch(trees, 0, b)
  np.testing.assert_array_equal(
      nodes[:int(count)], np.array([[0.9, 0.1], [0.5, 0.0], [0, 0]], np.float32))
  trees, _, ok = tree_lib.add(trees, 0, jnp.array([2.0, 2.0]), b, True)
  trees, _, full = tree_lib.add(trees, 0, jnp.array([3.0, 3.0]), b, True)
  assert bool(ok) and not bool(full) and int(trees.size[0]) == 4


def test_shortcut_and_splice_in_the_plane():
  # A zig-zag in R^2 whose every shortcut is admissible: the result is
  # shorter, keeps both ends and only ever drops waypoints.
  zig = np.array([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0], [5, 1]], np.float32)
  path = jnp.zeros((8, 2)).at[:6].set(zig)
  steer = lambda a, b, on: (jnp.zeros((3, 2)), jnp.int32(0), on)
  short, count = jax.jit(path_lib.shortcut, static_argnums=(3, 4))(
      path, jnp.int32(6), jax.random.key(0), steer, 20)
  count = int(count)
  assert 2 <= count < 6
  np.testing.assert_array_equal(short[0], zig[0])
  np.testing.assert_array_equal(short[count - 1], zig[-1])
  assert {tuple(p) for p in np.asarray(short[:count])} <= {tuple(p) for p in zig}
  assert path_lib.polyline_length(short, count) < path_lib.polyline_length(path, 6)
  seg = jnp.array([[7.0, 7.0], [8.0, 8.0], [0.0, 0.0]])
  spliced, n = path_lib.splice(path, jnp.int32(6), 1, 4, seg, 2)
  np.testing.assert_array_equal(
      spliced[:int(n)], [[0, 0], [1, 1], [7, 7], [8, 8], [4, 0], [5, 1]])


def _reference_steer(cfg, params, lower, upper):
  """One path's steer with every edge checked at the lam * step bound (no batch sizing)."""
  def steer(q_from, q_to, enabled):
    num = cfg.max_extend_steps

    def body(c):
      k, q, _, _, seg = c
      step = cbirrt._step(toy.SPHERE, cfg, q, q_to, jnp.bool_(True), params,  # pylint: disable=protected-access
                          lower, upper)
      keep = step.moved & ~step.reached
      seg = seg.at[jnp.where(keep, k, num)].set(step.q, mode="drop")
      k = k + keep.astype(jnp.int32)
      return k, jnp.where(keep, step.q, q), keep & (k < num), step.reached, seg

    k, _, _, reached, seg = jax.lax.while_loop(
        lambda c: c[2], body, (jnp.int32(0), q_from, enabled, jnp.bool_(False),
                               jnp.zeros((num,) + q_from.shape, q_from.dtype)))
    return seg, k, reached
  return steer


def test_batched_shortcut_equals_per_path_shortcut():
  # Coarse paths on the sphere (every 12th point of planned, densified ones):
  # shortcutting them as one batch, whose edge checks are sized by the
  # batch's longest step, must give exactly what shortcutting each path alone
  # with full-size edge checks gives; rows with count < 3 stay as they are.
  num = 4
  starts, goals, scene = toy.sphere_batch(num, gap=0.3)
  cfg = dataclasses.replace(CFG, shortcut_iters=0)
  res = cbirrt.plan(toy.SPHERE, cfg, starts, goals, scene, -LIM3, LIM3,
                    jax.random.key(2), max_iters=400)
  assert res.success.all()
  size = 64
  paths, counts = np.zeros((num, size, 3), np.float32), np.zeros(num, np.int32)
  for b, p in enumerate(res.paths):
    sub = np.concatenate([p[:-1:12], p[-1:]])[:size]
    paths[b, :len(sub)], counts[b] = sub, len(sub)
  counts[3] = 2  # a two-waypoint path: nothing to shortcut
  keys = jax.random.key_data(jax.random.split(jax.random.key(5), num))
  cfg = dataclasses.replace(CFG, shortcut_iters=8)
  got, got_count = cbirrt._shortcut(  # pylint: disable=protected-access
      toy.SPHERE, cfg, 0, jnp.asarray(paths), jnp.asarray(counts), keys, scene,
      jnp.asarray(-LIM3), jnp.asarray(LIM3))
  changed = 0
  for b in range(num):
    row = jax.tree.map(lambda x, b=b: x[b], scene)
    want, want_count = jax.jit(path_lib.shortcut, static_argnums=(3, 4))(
        jnp.asarray(paths[b]), jnp.asarray(counts[b]), jax.random.fold_in(keys[b], 1),
        _reference_steer(cfg, row, jnp.asarray(-LIM3), jnp.asarray(LIM3)), 8)
    np.testing.assert_array_equal(np.asarray(got[b]), np.asarray(want))
    assert int(got_count[b]) == int(want_count)
    changed += int(not np.array_equal(np.asarray(got[b]), paths[b]))
  np.testing.assert_array_equal(np.asarray(got[3]), paths[3])
  assert changed >= 2  # the comparison covers accepted shortcuts
