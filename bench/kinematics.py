"""Kinematics, projection, collision and IK throughput on whatever device JAX sees.

    python bench/kinematics.py [--tasks dual_fixed,triple] [--quick] [--dataset-time]

For every task (all six by default) and each batch size, the configurations/s of
  fk        FK of all bodies with the fused walk, ``jax.vmap(kinematics.fk)``;
  fk_jac    FK + tool-site Jacobians, ``jax.vmap(kinematics.site_jacobians)``;
  mjx_fk    ``jax.vmap(kinematics.mjx_fk)`` (``mjx.kinematics``; small batch on a CPU);
  mujoco_c  MuJoCo C ``mj_kinematics`` (+ ``mj_comPos`` + ``mj_jacSite`` per tool site,
            which is the peer of fk_jac) in a Python loop on one core, in the same run;
  project   ``jax.vmap(task.project)`` from uniform random q (success fraction too);
  collision ``jax.vmap(task.min_distance)`` against the task's scene boxes;
  ik        ``ik.solve_batch`` (configurations/s = poses x restarts, poses/s, success).
Timing: AOT compile (reported separately), one warm-up call, then the median of several
calls with ``block_until_ready``, alternating between two random input sets. Each figure
is set against a floor: bytes that must cross device memory (inputs read once, outputs
written once) over the measured copy bandwidth, and an analytic FLOP count over the
measured float32 matmul rate (both ceilings measured at the start of the run).

Accuracy: max abs error of the fused FK (float32) and of its tool-site Jacobians against
MuJoCo C (float64) on 1,000 random configurations, and of ``mjx.kinematics`` with JAX's
default matmul precision and under ``jax.default_matmul_precision('highest')`` (on GPUs the
default is TF32; the fused walk has no dot products, so it is the same either way).

``--dataset-time`` also times ``data.generate('dual_fixed', 50,000 samples)`` end to end.
Targets: CPU: fk_jac >= the MuJoCo C loop; H100: >= 1e8 configurations/s FK on dual_fixed;
the 50,000-sample dual_fixed dataset in < 60 s (GPU). Writes results/kinematics_<platform>
.json and .md atomically (``_quick`` added to the name with ``--quick``).
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import pathlib
import subprocess
import sys
import tempfile
import time

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

# bench/train.py's helpers; importing it also puts the repo root on sys.path.
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
# pylint: disable=g-import-not-at-top,wrong-import-position
from train import environment, write_results

from jaxconn import data as data_lib
from jaxconn import ik as ik_lib
from jaxconn import kinematics as kin
from jaxconn import tasks as tasks_lib
# pylint: enable=g-import-not-at-top,wrong-import-position

GPU_FK_TARGET = 1e8          # configurations/s, dual_fixed FK on one H100
DATASET_TARGET_S = 60.0      # 50,000-sample dual_fixed dataset on one GPU
IK_RESTARTS, IK_ITERS = 4, 150   # as jaxconn.data's defaults
PROJECT_ITERS = 50               # Task.project's default
ACCURACY_CONFIGS = 1000
COLLISION_CONFIGS = 10_000
IK_REACH_POSES = {"cpu": 100, "gpu": 2000, "quick": 16}   # poses of random valid q
IK_REPAIR_ITERS = 40   # ik.repair steps for converged but colliding seeds in the reachable-pose check

# Batch sizes (configurations; IK: poses, each with IK_RESTARTS seeds).
BATCHES = {
    "cpu": dict(fk=[1024], fk_jac=[1024], mjx_fk=[16], project=[1024], collision=[1024],
                ik=[256]),
    "gpu": dict(fk=[65536, 262144, 1048576], fk_jac=[65536, 262144, 1048576],
                mjx_fk=[4096, 65536], project=[65536], collision=[65536], ik=[16384]),
}
QUICK = {
    "cpu": dict(fk=[256], fk_jac=[256], mjx_fk=[4], project=[64], collision=[64], ik=[8]),
    "gpu": dict(fk=[65536, 1048576], fk_jac=[65536], mjx_fk=[4096], project=[8192],
                collision=[8192], ik=[2048]),
}


# ----------------------------------------------------------------------------------------
# Environment and ceilings.
def _versions() -> dict:
  out = data_lib.versions(("jax", "jaxlib", "mujoco", "mujoco-mjx", "numpy", "flax"))
  out["mujoco_runtime"] = mujoco.__version__
  return out


def _gpu_names() -> list[str]:
  try:
    out = subprocess.run(["nvidia-smi", "--query-gpu=name,memory.total,driver_version",
                          "--format=csv,noheader"], capture_output=True, text=True, timeout=20)
    return [line.strip() for line in out.stdout.splitlines() if line.strip()]
  except (OSError, subprocess.SubprocessError):
    return []


def _median_time(fn, repeats: int) -> float:
  times = []
  for _ in range(repeats):
    t0 = time.perf_counter()
    jax.block_until_ready(fn())
    times.append(time.perf_counter() - t0)
  return float(np.median(times))


def ceilings(platform: str) -> dict:
  """Measured float32 matmul rate and device copy bandwidth (the floors' denominators)."""
  n_mm = 8192 if platform == "gpu" else 1024
  n_copy = (1 << 28) if platform == "gpu" else (1 << 25)
  k1, k2 = jax.random.split(jax.random.PRNGKey(1))
  a = jax.random.normal(k1, (n_mm, n_mm), jnp.float32)
  b = jax.random.normal(k2, (n_mm, n_mm), jnp.float32)
  mm = jax.jit(lambda x, y: jnp.matmul(x, y, precision=jax.lax.Precision.HIGHEST))
  jax.block_until_ready(mm(a, b))
  t_mm = _median_time(lambda: mm(a, b), 5)
  x = jax.random.normal(k1, (n_copy,), jnp.float32)
  cp = jax.jit(lambda v: v * 1.000001 + 1.0)
  jax.block_until_ready(cp(x))
  t_cp = _median_time(lambda: cp(x), 10)
  return {"f32_matmul_flops_per_s": 2 * n_mm ** 3 / t_mm, "matmul_n": n_mm,
          "matmul_precision": "HIGHEST (true float32, no TF32)",
          "copy_bytes_per_s": 2 * 4 * n_copy / t_cp, "copy_bytes": 2 * 4 * n_copy,
          "note": "measured here, this run: elementwise y = a x + b (bytes read + written) and "
                  "an n x n x n float32 matmul"}


# ----------------------------------------------------------------------------------------
# Analytic work per configuration (nominal: every multiply and add in the code's formulas;
# XLA may fold some constant factors; sin/cos counted as 1 each).
def _fk_flops(chain) -> int:
  nb = len(chain.parent) - 1
  nh = int(np.sum(chain.body_qadr >= 0))
  # pos = p + R b (18), mat = R B (45); hinge: anchor (18), Rodrigues (~40), R J (45), pos (18).
  return 63 * nb + 121 * nh


def _jac_flops(chain, k: int) -> int:
  nh = int(np.sum(chain.body_qadr >= 0))
  # site frames (63 each), per hinge axis + anchor (33), per (site, hinge) cross + masks (~15).
  return _fk_flops(chain) + 63 * k + 33 * nh + 15 * k * nh


def _dls_flops(m: int, n: int) -> int:
  return 2 * m * m * n + (2 * m ** 3) // 3 + 2 * m * n + 4 * n


def _collision_flops(task, num_scene: int) -> int:
  cm = task.collision
  golden = (tasks_lib.col.GOLDEN_ITERS + 4) * 30   # one box SDF of ~30 flops per step
  cc = len(cm.cc_pairs) * 80
  cb = len(cm.cb_pairs) * (golden + 40)
  scene = int(np.sum(cm.cap_static)) * num_scene * golden
  scene += int(np.sum(cm.box_static)) * num_scene * 24 * (golden + 60)
  return _fk_flops(task.chain) + 63 * len(task.chain.geom_body) + cc + cb + scene


def work(task, op: str) -> dict:
  """Nominal FLOPs and minimal device-memory bytes per configuration of `op`."""
  c, n, k = task.chain, task.n, len(task.tool_sites)
  nbody = len(c.parent)
  if op in ("fk", "mjx_fk"):
    return {"flops": _fk_flops(c), "bytes": 4 * n + 4 * 12 * nbody}
  if op in ("fk_jac", "mujoco_c"):
    return {"flops": _jac_flops(c, k), "bytes": 4 * n + 4 * k * (12 + 6 * n)}
  if op == "project":
    per_iter = _jac_flops(c, k) + 40 * task.m + _dls_flops(task.m, n)
    return {"flops": PROJECT_ITERS * per_iter, "bytes": 4 * n + 4 * n + 5,
            "note": f"x {PROJECT_ITERS} iterations: a vmapped while_loop runs until its slowest "
                    "lane stops, so every lane pays max_iters once one does not converge"}
  if op == "collision":
    return {"flops": _collision_flops(task, task.scene_boxes()[0].shape[0]), "bytes": 4 * n + 4}
  if op == "ik":
    per_iter = _jac_flops(c, k) + 150 * k + _dls_flops(6 * k, n)
    return {"flops": IK_ITERS * per_iter, "bytes": 4 * n + 5 + 48 // IK_RESTARTS,
            "note": f"x {IK_ITERS} iterations (max_iters; slowest lane), plus the validity and "
                    "collision check of every solution (not counted)"}
  raise ValueError(op)


# ----------------------------------------------------------------------------------------
# Timing.
def time_compiled(fn, arg_sets, min_repeats: int = 3, max_repeats: int = 20,
                  budget_s: float = 1.0) -> dict:
  """AOT-compiles jax.jit(fn) on arg_sets[0]; warm-up; median over alternating arg sets."""
  t0 = time.perf_counter()
  compiled = jax.jit(fn).lower(*arg_sets[0]).compile()
  compile_s = time.perf_counter() - t0
  t0 = time.perf_counter()
  out = jax.block_until_ready(compiled(*arg_sets[0]))
  warm_s = time.perf_counter() - t0
  repeats = int(min(max_repeats, max(min_repeats, math.ceil(budget_s / max(warm_s, 1e-6)))))
  times = []
  for r in range(repeats):
    args = arg_sets[(r + 1) % len(arg_sets)]
    t0 = time.perf_counter()
    out = jax.block_until_ready(compiled(*args))
    times.append(time.perf_counter() - t0)
  return {"compile_s": compile_s, "warmup_s": warm_s, "median_s": float(np.median(times)),
          "min_s": float(np.min(times)), "max_s": float(np.max(times)), "repeats": repeats,
          "out": out}


def _figure(batch: int, t: dict, w: dict, ceil: dict, extra: dict | None = None,
            unit_per_call: int | None = None) -> dict:
  per_s = (unit_per_call or batch) / t["median_s"]
  flop_floor = ceil["f32_matmul_flops_per_s"] / w["flops"]
  byte_floor = ceil["copy_bytes_per_s"] / w["bytes"]
  limit = min(flop_floor, byte_floor)
  rec = {"batch": batch, "configs_per_s": per_s, "median_ms": 1e3 * t["median_s"],
         "min_ms": 1e3 * t["min_s"], "max_ms": 1e3 * t["max_s"], "repeats": t["repeats"],
         "compile_s": t["compile_s"], "warmup_s": t["warmup_s"],
         "flops_per_config": w["flops"], "bytes_per_config": w["bytes"],
         "limit_configs_per_s": limit, "limit_kind": "flops" if flop_floor < byte_floor else "bytes",
         "fraction_of_limit": per_s / limit,
         "achieved_flops_per_s": per_s * w["flops"], "achieved_bytes_per_s": per_s * w["bytes"]}
  if "note" in w:
    rec["limit_note"] = w["note"]
  rec.update(extra or {})
  return rec


def _q_sets(task, key, batch: int, num: int = 2):
  return [task.random_q(k, (batch,)) for k in jax.random.split(key, num)]


def bench_jax_ops(task, batches: dict, ceil: dict, key, log) -> dict:
  """The jitted ops (fk, fk_jac, mjx_fk, project, collision, ik) of one task."""
  chain, sites = task.chain, task.tool_sites
  boxes, active = (jnp.asarray(x) for x in task.scene_boxes())
  boxes = boxes.astype(jnp.float32)
  fns = {
      "fk": jax.vmap(functools.partial(kin.fk, chain)),
      "fk_jac": jax.vmap(lambda q: kin.site_jacobians(chain, q, sites)),
      "mjx_fk": jax.vmap(functools.partial(kin.mjx_fk, task.mjx_model)),
      "project": jax.vmap(lambda q: task.project(q, max_iters=PROJECT_ITERS)),
      "collision": jax.vmap(lambda q: task.min_distance(q, boxes, active)),
  }
  out = {}
  for op in ("fk", "fk_jac", "mjx_fk", "project", "collision", "ik"):
    out[op] = []
    for batch in batches[op]:
      k = jax.random.fold_in(key, batch)
      w = work(task, op)
      try:
        if op == "ik":
          pose_sets = [task.sample_object_poses(kk, batch) for kk in jax.random.split(k, 2)]
          ikf = functools.partial(ik_lib.solve_batch, task, restarts=IK_RESTARTS,
                                  max_iters=IK_ITERS)
          t = time_compiled(ikf, [(k, p, m) for p, m in pose_sets])
          _, keep, err = t.pop("out")
          keep = np.asarray(keep)
          cfgs = batch * IK_RESTARTS
          extra = {"poses": batch, "restarts": IK_RESTARTS, "max_iters": IK_ITERS,
                   "poses_per_s": batch / t["median_s"],
                   "pose_success_fraction": float(np.mean(keep.any(-1))),
                   "solution_fraction": float(np.mean(keep)),
                   "converged_fraction": float(np.mean(np.asarray(err) < 1e-5))}
          rec = _figure(cfgs, t, w, ceil, extra, unit_per_call=cfgs)
        else:
          t = time_compiled(fns[op], [(q,) for q in _q_sets(task, k, batch)])
          res = t.pop("out")
          extra = {}
          if op == "project":
            extra = {"success_fraction": float(np.mean(np.asarray(res[1]))),
                     "max_iters": PROJECT_ITERS, "tol": 1e-4}
          elif op == "collision":
            d = np.asarray(res)
            extra = {"collision_free_fraction": float(np.mean(d > 0)),
                     "finite_fraction": float(np.mean(np.isfinite(d))),
                     "scene_boxes": int(np.sum(np.asarray(active)))}
          rec = _figure(batch, t, w, ceil, extra)
        del t
      except Exception as e:  # pylint: disable=broad-except
        rec = {"batch": batch, "error": f"{type(e).__name__}: {e}"[:500]}
      out[op].append(rec)
      log(f"  {task.name:18s} {op:9s} batch {batch:>8d}: " + (
          f"{rec['configs_per_s']:12.4g} configs/s  compile {rec['compile_s']:6.1f} s  "
          f"{100 * rec['fraction_of_limit']:6.2f}% of {rec['limit_kind']} limit"
          if "error" not in rec else rec["error"]))
  return out


# ----------------------------------------------------------------------------------------
# MuJoCo C peer and accuracy.
def reachable_poses(task, key, num: int, max_draws: int = 64) -> tuple[np.ndarray, int]:
  """Up to ``num`` valid configurations (projected from uniform q, within limits, side check,
  collision-free) and how many uniform q were drawn: batches of max(8 num, 1024) until ``num``
  are found or ``max_draws`` batches are spent (triple keeps about 1 in 100)."""
  batch = max(8 * num, 1024)

  @jax.jit
  def valid_projections(q0):
    qp, ok, _ = jax.vmap(task.project)(q0)
    return qp, ok & jax.vmap(task.is_valid)(qp)

  found, drawn = [], 0
  for b in range(max_draws):
    qp, valid = valid_projections(task.random_q(jax.random.fold_in(key, b), (batch,)))
    found.append(np.asarray(qp)[np.asarray(valid)])
    drawn += batch
    if sum(map(len, found)) >= num:
      break
  return np.concatenate(found)[:num], drawn


def ik_reachable(task, key, num: int, restarts: int = 64, max_iters: int = 200,
                 repair_iters: int = 0, q_ref: np.ndarray | None = None) -> dict:
  """IK success on poses of random valid configurations (the >= 99% target of issue 2).

  ``repair_iters``: `ik.repair` steps for converged but colliding seeds (0: none). ``q_ref``:
  the valid configurations to take the poses from (default: drawn here with `key`), so that
  several settings can be compared on the same poses and seeds."""
  drawn = None
  if q_ref is None:
    q_ref, drawn = reachable_poses(task, key, num)
  if not len(q_ref):
    return {"poses": 0, "uniform_q_drawn": drawn, "restarts": restarts, "max_iters": max_iters,
            "repair_iters": repair_iters, "success_fraction": None, "mean_solutions": None,
            "seconds_incl_compile": 0.0, "target": 0.99}
  pos, mat = jax.vmap(task.object_pose)(jnp.asarray(q_ref))
  t0 = time.perf_counter()
  qs, keep, err = ik_lib.solve_batch(task, jax.random.fold_in(key, 1), pos, mat,
                                     restarts=restarts, max_iters=max_iters,
                                     repair_iters=repair_iters)
  keep, err = np.asarray(keep), np.asarray(err)
  failed = np.flatnonzero(~keep.any(-1))
  why = []  # per unsolved pose: how its seeds ended (pose converged, then which check failed)
  for p in failed:
    q = jnp.asarray(qs[p])
    conv = err[p] < 1e-4
    limits = np.asarray(jnp.all((q >= task.lower) & (q <= task.upper), -1))
    free = np.asarray(jax.vmap(task.min_distance)(q)) > 0
    cres = ((np.asarray(jax.vmap(lambda x: jnp.linalg.norm(task.residual(x)))(q)) < 1e-4)
            & np.asarray(jax.vmap(task.side_ok)(q)))
    why.append({"pose_converged": int(conv.sum()), "and_within_limits": int((conv & limits).sum()),
                "and_constraint": int((conv & limits & cres).sum()),
                "and_collision_free": int((conv & limits & cres & free).sum())})
  return {"poses": int(len(q_ref)), "uniform_q_drawn": drawn, "restarts": restarts,
          "max_iters": max_iters, "repair_iters": repair_iters,
          "success_fraction": float(keep.any(-1).mean()),
          "mean_solutions": float(keep.sum(-1).mean()),
          "failed_poses": failed.tolist(),
          "failed_best_pose_error": [float(np.min(err[i])) for i in failed],
          "failed_seeds": why,
          "seconds_incl_compile": time.perf_counter() - t0, "target": 0.99}


def ik_markdown(reach: dict[str, dict]) -> list[str]:
  """The 'IK on reachable poses' section: one row per task of ``ik_reachable`` results."""
  lines = ["## IK on reachable poses", "",
           "Object poses of random valid (projected, collision-free) configurations, "
           "`ik.solve_batch` from random seeds; solved = at least one distinct valid solution "
           "(limits, side check, collision-free, pose error < 1e-4, constraint < 1e-4). "
           "Target >= 99%. Repair: `ik.repair` steps for seeds that reached the pose but "
           "collide (0: none; moves along the self-motion null space away from contact).", "",
           "Unsolved poses: the best pose error over the seeds, and how many seeds converged on "
           "the pose / were also within limits / met the constraint and side check / were also "
           "collision-free.",
           "",
           "| task | poses (uniform q drawn) | restarts | iterations | repair | solved "
           "| mean solutions | unsolved: best pose error; seeds | s (incl. compile) |",
           "|---|---|---|---|---|---|---|---|---|"]
  rows = [(name, r) for name, rs in reach.items() if rs is not None
          for r in (rs if isinstance(rs, list) else [rs])]
  for name, r in rows:
    rep = r.get("repair_iters", 0)
    if not r["poses"]:
      lines.append(f"| {name} | 0 ({r.get('uniform_q_drawn') or 0:,}) | {r['restarts']} | "
                   f"{r['max_iters']} | {rep} | no valid q found | | | |")
      continue
    worst = ", ".join(
        f"{e:.1e}" + (f" ({w['pose_converged']}/{w['and_within_limits']}/{w['and_constraint']}/"
                      f"{w['and_collision_free']})" if w else "")
        for e, w in zip(r.get("failed_best_pose_error", [])[:5],
                        (r.get("failed_seeds") or [None] * 5)[:5]))
    drawn = f" ({r['uniform_q_drawn']:,})" if r.get("uniform_q_drawn") else ""
    lines.append(f"| {name} | {r['poses']}{drawn} | {r['restarts']} | {r['max_iters']} | {rep} | "
                 f"{r['success_fraction']:.1%} | {r['mean_solutions']:.1f} | {worst} | "
                 f"{r['seconds_incl_compile']:.1f} |")
  return lines


def mujoco_c(task, q64: np.ndarray, repeats: int = 3) -> dict:
  """Python loop over mj_kinematics (+ mj_comPos + mj_jacSite) on one core; the outputs."""
  m = task.model
  d = mujoco.MjData(m)
  k, nv = len(task.tool_sites), m.nv
  num = len(q64)
  xpos = np.empty((num, m.nbody, 3))
  xmat = np.empty((num, m.nbody, 3, 3))
  jacp = np.empty((num, k, 3, nv))
  jacr = np.empty((num, k, 3, nv))

  def fk_only():
    for i in range(num):
      d.qpos[:] = q64[i]
      mujoco.mj_kinematics(m, d)
      xpos[i] = d.xpos
      xmat[i] = d.xmat.reshape(-1, 3, 3)

  def with_jac():
    for i in range(num):
      d.qpos[:] = q64[i]
      mujoco.mj_kinematics(m, d)
      mujoco.mj_comPos(m, d)
      for s, site in enumerate(task.tool_sites):
        mujoco.mj_jacSite(m, d, jacp[i, s], jacr[i, s], int(site))

  t_fk, t_jac = [], []
  for _ in range(repeats):
    t0 = time.perf_counter()
    fk_only()
    t_fk.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    with_jac()
    t_jac.append(time.perf_counter() - t0)
  return {"fk_configs_per_s": num / float(np.median(t_fk)),
          "fk_jac_configs_per_s": num / float(np.median(t_jac)),
          "configs": num, "repeats": repeats,
          "calls": "fk: mj_kinematics; fk_jac: mj_kinematics + mj_comPos + "
                   f"{k} x mj_jacSite (mj_jac needs cdof from mj_comPos)",
          "arrays": (xpos, xmat, jacp, jacr)}


def _max_err(a, b) -> float:
  return float(np.max(np.abs(np.asarray(a, np.float64) - b)))


def collision_agreement(task, key, num: int = COLLISION_CONFIGS, margin: float = 1e-3) -> dict:
  """Our collision verdicts against MuJoCo C ``mj_collision`` on ``num`` random q.

  Same model (``task.mj_model`` with 3 random obstacle boxes and the fixed scene layer, whose
  explicit ``<pair>`` list is ours), float64 MuJoCo vs float32 jaxconn. Counts: agree,
  disagree within the margin (either side's distance / depth below ``margin``), and
  ``false_free_beyond_margin``: we say free where MuJoCo penetrates deeper than the margin
  (must be 0).
  """
  rng = np.random.default_rng(int(jax.random.randint(key, (), 0, 2**31 - 1)))
  obstacles = np.stack([rng.uniform([0.2, -0.6, 0.2], [0.8, 0.6, 1.3], (3, 3)),
                        rng.uniform(0.03, 0.15, (3, 3))], 1)
  model = task.mj_model(obstacles)
  boxes, active = task.scene_boxes(obstacles)
  qs = rng.uniform(task.lower, task.upper, size=(num, task.n))
  fn = jax.jit(jax.vmap(lambda q: task.min_distance(q, jnp.asarray(boxes, jnp.float32),
                                                    jnp.asarray(active))))
  q32 = jnp.asarray(qs, jnp.float32)
  dist = np.asarray(fn(q32))  # also the warm-up of the timing below
  jax_s = _median_time(lambda: fn(q32), 3)
  data = mujoco.MjData(model)
  ncon = np.zeros(num, int)
  deepest = np.full(num, np.inf)

  def mj_loop():  # the peer: the verdict (ncon) and deepest contact per q, as used below
    for k in range(num):
      data.qpos[:] = qs[k]
      mujoco.mj_kinematics(model, data)
      mujoco.mj_collision(model, data)
      ncon[k] = data.ncon
      deepest[k] = min((c.dist for c in data.contact[:data.ncon]), default=np.inf)

  mj_s = _median_time(mj_loop, 3)
  agree = near = false_free = mj_free_n = 0
  for k in range(num):
    mj_free = ncon[k] == 0
    mj_free_n += mj_free
    ours_free = dist[k] > 0
    if ours_free == mj_free:
      agree += 1
    elif abs(dist[k]) < margin or abs(deepest[k]) < margin:
      near += 1
    if ours_free and deepest[k] < -margin:
      false_free += 1
  return {"configs": num, "margin": margin, "agree": agree, "disagree_within_margin": near,
          "disagree_beyond_margin": num - agree - near, "false_free_beyond_margin": false_free,
          "mujoco_free_fraction": mj_free_n / num,
          # Same scene, same q, same run: our batched min_distance (one jitted call over all
          # of them, compile excluded) vs a Python loop of mj_kinematics + mj_collision on
          # one core (the loop's Python overhead is part of the peer's figure).
          "jax_configs_per_s": num / jax_s, "mujoco_c_configs_per_s": num / mj_s}


def accuracy(task, q32: jax.Array, ref: tuple, platform: str) -> dict:
  """Max abs errors against MuJoCo C (float64) for the fused walk and mjx.kinematics."""
  xpos, xmat, jacp, jacr = ref
  chain, sites = task.chain, task.tool_sites
  out = {"configs": int(q32.shape[0])}
  fk = jax.vmap(functools.partial(kin.fk, chain))
  jac = jax.vmap(lambda q: kin.site_jacobians(chain, q, sites))
  mjx = jax.vmap(functools.partial(kin.mjx_fk, task.mjx_model))
  n_mjx = q32.shape[0] if platform != "cpu" else min(128, q32.shape[0])
  results = {}
  for prec in ("default", "highest"):
    ctx = jax.default_matmul_precision("highest") if prec == "highest" else _null()
    with ctx:
      p, r = jax.jit(fk)(q32)
      _, _, jp, jr = jax.jit(jac)(q32)
      mp, mr = jax.jit(mjx)(q32[:n_mjx])
    results[prec] = (np.asarray(p), np.asarray(r))
    out[prec] = {
        "fused_fk_xpos_m": _max_err(p, xpos), "fused_fk_xmat": _max_err(r, xmat),
        "fused_jacp": _max_err(jp, jacp), "fused_jacr": _max_err(jr, jacr),
        "mjx_xpos_m": _max_err(mp, xpos[:n_mjx]),
        "mjx_xmat": _max_err(np.asarray(mr).reshape(n_mjx, -1, 3, 3), xmat[:n_mjx]),
        "mjx_configs": int(n_mjx)}
  out["fused_default_vs_highest_max_abs_diff"] = max(
      _max_err(results["default"][0], results["highest"][0]),
      _max_err(results["default"][1], results["highest"][1]))
  return out


class _null:
  def __enter__(self):
    return self

  def __exit__(self, *exc):
    return False


# ----------------------------------------------------------------------------------------
def dataset_time(platform: str, num_samples: int, log) -> dict:
  """End-to-end wall time of data.generate('dual_fixed', num_samples) (compile included)."""
  cfg = dict(num_samples=num_samples, mode="ik", chunk_size=65536 if platform == "gpu" else 4096,
             restarts=IK_RESTARTS, max_iters=IK_ITERS)
  with tempfile.TemporaryDirectory() as tmp:
    t0 = time.perf_counter()
    path = data_lib.generate("dual_fixed", cfg, tmp, seed=0, progress=False)
    wall = time.perf_counter() - t0
    manifest = json.loads(path.with_name(path.name[:-4] + ".manifest.json").read_text())
  rec = {"task": "dual_fixed", "config": cfg, "wall_s": wall, "samples": manifest["num_samples"],
         "attempts": manifest["attempts"], "chunks": manifest["chunks"],
         "acceptance_rate": manifest["acceptance_rate"], "samples_per_s": manifest["num_samples"] / wall,
         "generate_seconds": manifest["seconds"], "target_s": DATASET_TARGET_S,
         "meets_target": bool(wall < DATASET_TARGET_S) if num_samples >= 50_000 else None}
  log(f"  dataset dual_fixed {rec['samples']} samples: {wall:.1f} s, acceptance "
      f"{rec['acceptance_rate']:.1%}, {rec['samples_per_s']:.0f} samples/s")
  return rec


def targets(result: dict, platform: str) -> dict:
  out = {}
  if platform == "cpu":
    per = {}
    for name, t in result["tasks"].items():
      jac = max((r.get("configs_per_s", 0) for r in t["ops"]["fk_jac"]), default=0)
      c = t["mujoco_c"]["fk_jac_configs_per_s"]
      per[name] = {"fk_jac_configs_per_s": jac, "mujoco_c_configs_per_s": c, "ratio": jac / c,
                   "met": bool(jac >= c)}
    out["cpu_fk_jac_vs_mujoco_c"] = {"target": "fk_jac throughput >= MuJoCo C loop, same run",
                                     "per_task": per, "met": all(v["met"] for v in per.values())}
  else:
    t = result["tasks"].get("dual_fixed")
    if t is not None:
      best = max((r.get("configs_per_s", 0) for r in t["ops"]["fk"]), default=0)
      out["gpu_fk_dual_fixed"] = {"target": ">= 1e8 configurations/s (H100)",
                                  "configs_per_s": best, "met": bool(best >= GPU_FK_TARGET)}
  if result.get("dataset"):
    ds = result["dataset"]
    out["dataset_dual_fixed_50k"] = {"target": f"< {DATASET_TARGET_S:.0f} s (GPU)",
                                     "wall_s": ds["wall_s"], "met": ds["meets_target"]}
  return out


# ----------------------------------------------------------------------------------------
def _fmt(x: float) -> str:
  return f"{x:.3g}" if x < 1e4 else f"{x:.3e}"


def markdown(result: dict) -> str:
  env, ceil = result["environment"], result["ceilings"]
  gpus = "; ".join(env.get("gpus") or []) or "none"
  v = env["versions"]
  lines = [
      f"# Kinematics throughput ({env['platform']})", "",
      f"Command: `{env['command']}`, {env['date']}.",
      f"Device: {env['device']} ({env['device_kind']}); GPU: {gpus}; host CPU {env['cpu']} x "
      f"{env['cpu_count']}, load average {env['load_avg_1m']:.1f} at the start.",
      f"Python {env['python']}, jax {v['jax']}, jaxlib {v['jaxlib']}, mujoco {v['mujoco']}, "
      f"mujoco-mjx {v['mujoco-mjx']}, numpy {v['numpy']}.", "",
      f"Ceilings measured in this run: float32 matmul (HIGHEST) {ceil['f32_matmul_flops_per_s'] / 1e9:,.0f} "
      f"GFLOP/s, device copy {ceil['copy_bytes_per_s'] / 1e9:,.1f} GB/s (read + write). The limit "
      "of each figure is min(those FLOP/s / nominal FLOPs per configuration, copy bandwidth / "
      "minimal bytes per configuration); '% of limit' is how close the measurement comes.", "",
      "Timing: compile (AOT) excluded and shown separately; one warm-up call; median of the "
      "repeats with `block_until_ready`, two random input sets alternating. MuJoCo C: a Python "
      "loop on one core (mj_kinematics; + mj_comPos + mj_jacSite per tool site for the "
      "Jacobian peer), over the accuracy configurations.", ""]
  if not result.get("complete", True):
    done = [n for n, t in result["tasks"].items() if t.get("ik_reachable") is not None]
    lines += [f"**Partial results**: the run stopped before it finished (these files are "
              f"rewritten after every task's steps); tasks complete: {', '.join(done) or 'none'}; "
              f"{result['total_s']:.0f} s measured.", ""]
  if env["platform"] == "cpu":
    lines += ["On a CPU `mjx.kinematics` is slow (a generic tree walk with scans and gathers, on "
              "the order of 100 configurations/s), so its batch is small.", ""]
  lines += ["## Throughput (configurations/s)", "",
            "| task | op | batch | configs/s | median ms | compile s | limit configs/s (bound) "
            "| % of limit | notes |", "|---|---|---|---|---|---|---|---|---|"]
  for name, t in result["tasks"].items():
    for op, recs in t["ops"].items():
      for r in recs:
        if "error" in r:
          lines.append(f"| {name} | {op} | {r['batch']} | error | | | | | {r['error'][:120]} |")
          continue
        note = ""
        if op == "project":
          note = f"success {r['success_fraction']:.1%}"
        elif op == "collision":
          note = f"free {r['collision_free_fraction']:.1%}, {r['scene_boxes']} boxes"
        elif op == "ik":
          note = (f"{r['poses']} poses x {r['restarts']}: {_fmt(r['poses_per_s'])} poses/s, "
                  f"pose success {r['pose_success_fraction']:.1%}, solutions {r['solution_fraction']:.1%}")
        lines.append(f"| {name} | {op} | {r['batch']:,} | {_fmt(r['configs_per_s'])} | "
                     f"{r['median_ms']:.3g} | {r['compile_s']:.1f} | {_fmt(r['limit_configs_per_s'])} "
                     f"({r['limit_kind']}) | {100 * r['fraction_of_limit']:.3g}% | {note} |")
    c = t["mujoco_c"]
    lines.append(f"| {name} | mujoco_c fk | {c['configs']} (loop) | {_fmt(c['fk_configs_per_s'])} | | | | | one core |")
    lines.append(f"| {name} | mujoco_c fk_jac | {c['configs']} (loop) | {_fmt(c['fk_jac_configs_per_s'])} | | | | | one core |")
  lines += ["", "Nominal work per configuration (FLOPs; minimal device bytes):", "",
            "| task | nbody | nq | tool sites | fk | fk_jac | project | collision | ik |",
            "|---|---|---|---|---|---|---|---|---|"]
  for name, t in result["tasks"].items():
    w = t["work"]
    lines.append(f"| {name} | {t['nbody']} | {t['nq']} | {t['tool_sites']} | "
                 + " | ".join(f"{w[o]['flops']:,}; {w[o]['bytes']} B" for o in
                              ("fk", "fk_jac", "project", "collision", "ik")) + " |")
  lines += ["", "project / ik FLOPs count max_iters iterations: a vmapped `while_loop` runs until "
            "its slowest lane stops.", "",
            "## Accuracy against MuJoCo C (float64), max abs error", "",
            "| task | precision | fused xpos (m) | fused xmat | fused jacp | fused jacr | mjx xpos (m) "
            "| mjx xmat | fused default vs highest |", "|---|---|---|---|---|---|---|---|---|"]
  for name, t in result["tasks"].items():
    a = t["accuracy"]
    for prec in ("default", "highest"):
      e = a[prec]
      lines.append(f"| {name} | {prec} | {e['fused_fk_xpos_m']:.2e} | {e['fused_fk_xmat']:.2e} | "
                   f"{e['fused_jacp']:.2e} | {e['fused_jacr']:.2e} | {e['mjx_xpos_m']:.2e} | "
                   f"{e['mjx_xmat']:.2e} ({e['mjx_configs']} cfgs) | "
                   f"{a['fused_default_vs_highest_max_abs_diff']:.1e} |")
  lines += ["", f"{ACCURACY_CONFIGS} random configurations (fused walk); float32 inputs, "
            "cast to float64 for MuJoCo C. 'highest' = under "
            "`jax.default_matmul_precision('highest')`.", ""]
  if result.get("dataset"):
    ds = result["dataset"]
    lines += ["## Dataset generation", "",
              f"`data.generate('dual_fixed', {ds['config']})`: {ds['samples']:,} samples in "
              f"{ds['wall_s']:.1f} s wall (compile included; {ds['chunks']} chunks, "
              f"{ds['attempts']:,} attempts), acceptance {ds['acceptance_rate']:.1%}, "
              f"{ds['samples_per_s']:,.0f} samples/s.", ""]
  lines += ik_markdown({name: t["ik_reachable"] for name, t in result["tasks"].items()})
  lines += ["", "## Collision verdicts against MuJoCo C", "",
            "Random q within limits, 3 random obstacle boxes + the fixed scene; `mj_collision` "
            "on the exported model (its `<pair>` list is ours) vs `task.min_distance` > 0.", "",
            "Throughput on the same q and scene, same run: ours one jitted batch "
            "(`vmap(task.min_distance)`, compile excluded), MuJoCo C a Python loop of "
            "`mj_kinematics` + `mj_collision` on one core.", "",
            "| task | configs | agree | differ within 1 mm margin | differ beyond | "
            "free where MuJoCo penetrates > margin | MuJoCo free | ours configs/s | "
            "MuJoCo C configs/s |", "|---|---|---|---|---|---|---|---|---|"]
  for name, t in result["tasks"].items():
    a = t["collision_vs_mujoco"]
    lines.append(f"| {name} | {a['configs']} | {a['agree']} | {a['disagree_within_margin']} | "
                 f"{a['disagree_beyond_margin']} | {a['false_free_beyond_margin']} | "
                 f"{a['mujoco_free_fraction']:.1%} | {_fmt(a['jax_configs_per_s'])} | "
                 f"{_fmt(a['mujoco_c_configs_per_s'])} |")
  lines += ["", "## Targets", ""]
  for key, tg in result["targets"].items():
    if key == "cpu_fk_jac_vs_mujoco_c":
      lines.append(f"- CPU {tg['target']}: {'met' if tg['met'] else 'NOT met'}; "
                   + ", ".join(f"{n} {p['ratio']:.1f}x" for n, p in tg["per_task"].items()) + ".")
    elif key == "gpu_fk_dual_fixed":
      lines.append(f"- GPU dual_fixed FK {tg['target']}: {_fmt(tg['configs_per_s'])} configs/s, "
                   f"{'met' if tg['met'] else 'NOT met'}.")
    else:
      lines.append(f"- 50,000-sample dual_fixed dataset {tg['target']}: {tg['wall_s']:.1f} s, "
                   f"{ {True: 'met', False: 'NOT met', None: 'not the full size'}[tg['met']]}.")
  for t in ("- CPU: fk_jac >= MuJoCo C loop in the same run.",
            f"- H100: >= {GPU_FK_TARGET:.0e} configurations/s FK for dual_fixed.",
            f"- 50,000-sample dual_fixed dataset < {DATASET_TARGET_S:.0f} s (GPU)."):
    lines.append(t + " (stated target)")
  return "\n".join(lines) + "\n"


def main():
  parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
  parser.add_argument("--tasks", default=",".join(tasks_lib.list_tasks()),
                      help="comma-separated task names (default: all six)")
  parser.add_argument("--quick", action="store_true", help="small smoke run (writes *_quick.*)")
  parser.add_argument("--dataset-time", action="store_true",
                      help="also time data.generate('dual_fixed', 50,000 samples)")
  parser.add_argument("--dataset-samples", type=int, default=50_000)
  parser.add_argument("--no-write", action="store_true")
  parser.add_argument("--out", default=None, help="result folder (default results/)")
  parser.add_argument("--tag", default="", help="suffix of the result files' names")
  args = parser.parse_args()
  names = [n for n in args.tasks.split(",") if n]
  for n in names:
    tasks_lib.get_task(n)  # unknown names fail before any timing

  def log(msg):
    print(msg, flush=True)

  platform = jax.devices()[0].platform
  platform = "gpu" if platform in ("gpu", "cuda", "rocm") else platform
  batches = (QUICK if args.quick else BATCHES).get(platform, BATCHES["cpu"])
  env = environment()
  env.update(platform=platform, versions=_versions(), gpus=_gpu_names(),
             devices=[str(d) for d in jax.devices()])
  log(f"[kinematics] {env['devices']} {env['gpus']} cpu={env['cpu']!r} x{env['cpu_count']}")
  t_start = time.perf_counter()
  ceil = ceilings(platform)
  log(f"  ceilings: {ceil['f32_matmul_flops_per_s'] / 1e9:,.0f} GFLOP/s f32 matmul, "
      f"{ceil['copy_bytes_per_s'] / 1e9:,.1f} GB/s copy")
  result = {"benchmark": "kinematics", "quick": args.quick, "batches": batches,
            "ceilings": ceil, "tasks": {}, "complete": False}
  stem = f"kinematics_{platform}" + ("_quick" if args.quick else "") + args.tag

  def save(complete: bool = False) -> str:
    """Writes the results so far (atomically; after each task's measurements and its IK check),
    so a run stopped by a time limit keeps what it measured; ``complete``: the final write."""
    result["complete"] = complete
    result["targets"] = targets(result, platform)
    result["total_s"] = time.perf_counter() - t_start
    result["environment"] = env
    md = markdown(result)
    if not args.no_write:
      for path in write_results(stem, result, md, out=args.out):
        if complete:
          print("wrote", path)
    return md

  num_acc = 100 if args.quick else ACCURACY_CONFIGS
  for i, name in enumerate(names):
    task = tasks_lib.get_task(name)
    key = jax.random.fold_in(jax.random.PRNGKey(0), i)
    q32 = task.random_q(jax.random.fold_in(key, 7), (num_acc,))
    c = mujoco_c(task, np.asarray(q32, np.float64))
    ref = c.pop("arrays")
    log(f"  {name:18s} mujoco_c  loop of {num_acc}: {c['fk_configs_per_s']:12.4g} fk/s, "
        f"{c['fk_jac_configs_per_s']:12.4g} fk+jac/s (one core)")
    acc = accuracy(task, q32, ref, platform)
    log(f"  {name:18s} accuracy: fused xpos {acc['default']['fused_fk_xpos_m']:.2e} m, "
        f"mjx default {acc['default']['mjx_xpos_m']:.2e} m, highest {acc['highest']['mjx_xpos_m']:.2e} m")
    agree = collision_agreement(task, jax.random.fold_in(key, 13),
                                1000 if args.quick else COLLISION_CONFIGS)
    log(f"  {name:18s} collision vs mj_collision on {agree['configs']} q: {agree['agree']} agree, "
        f"{agree['disagree_within_margin']} within margin, {agree['false_free_beyond_margin']} "
        "false free beyond margin")
    ops = bench_jax_ops(task, batches, ceil, key, log)
    result["tasks"][name] = {
        "nbody": int(task.model.nbody), "nq": task.n, "tool_sites": len(task.tool_sites),
        "ngeom": int(task.model.ngeom), "self_pairs": task.collision.num_self_pairs,
        "work": {op: work(task, op) for op in ("fk", "fk_jac", "project", "collision", "ik")},
        "ops": ops, "mujoco_c": c, "accuracy": acc, "ik_reachable": None,
        "collision_vs_mujoco": agree}
    save()
    reach = ik_reachable(task, jax.random.fold_in(key, 11),
                         IK_REACH_POSES[platform if not args.quick else "quick"],
                         repair_iters=IK_REPAIR_ITERS)
    log(f"  {name:18s} ik on {reach['poses']} reachable poses, {reach['restarts']} restarts: "
        + (f"{reach['success_fraction']:.1%} solved" if reach["poses"] else "no valid q found"))
    result["tasks"][name]["ik_reachable"] = reach
    save()
  if args.dataset_time:
    try:
      result["dataset"] = dataset_time(platform, args.dataset_samples, log)
    except Exception as e:  # pylint: disable=broad-except
      result["dataset_error"] = f"{type(e).__name__}: {e}"[:500]
      log(f"  dataset: {result['dataset_error']}")
  print(save(complete=True))

if __name__ == "__main__":
  main()
