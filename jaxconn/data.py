"""Constrained-configuration datasets: ``python -m jaxconn.data --config dual_fixed.py``.

Two sampling modes (SPEC.md):
- ``ik`` (the paper's): object poses uniformly in the task's pose region, IK from
  ``restarts`` random seeds per pose, every distinct valid solution kept;
- ``project``: uniform q in the joint limits, Newton projection onto the manifold.
Either way a sample is kept only if it satisfies the constraint to ``tol`` (2-norm of the
residual), lies within the joint limits by at least ``limit_margin`` (rad), passes the
orientation side check and is free of self-collision (robot + held object; scene geometry
absent). The margin matters in ``ik`` mode: the solver clamps its iterate to the limits, and
where Newton would leave them it converges *on* a limit face (measured on fixed_orientation,
20,000 samples: 15% had joint 2 within 0.5% of its range of a limit, against 0.4% for
``project`` mode, whose density there is the manifold's own). Such piles are an artifact of
the solver, not of the manifold, and distort the density that UMAP / HDBSCAN label; 1e-3 rad
drops them and removes about 0.3% of the interior. Each kept sample stores q and
the orthonormal null-space basis of the constraint Jacobian.

Generation is chunked: chunk i uses the key ``fold_in(PRNGKey(seed), i)`` and is written
to ``<stem>.chunks/`` atomically as it finishes, so an interrupted run resumes where it
stopped and the final file is the same as an uninterrupted run's. The result is one ``.npz``
(``q`` (N, n) float32, ``nullspace`` (N, n, n-m) float32) plus ``<stem>.manifest.json``.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import pathlib
import platform
import shutil
import sys
import time
from typing import Any, Mapping

import jax
import jax.numpy as jnp
import numpy as np

from jaxconn import ik as ik_lib
from jaxconn import sharding
from jaxconn._io import atomic_write
from jaxconn import tasks as tasks_lib

DEFAULTS = dict(num_samples=50_000, mode="ik", tol=1e-4, chunk_size=2048, restarts=4, max_iters=150,
                limit_margin=1e-3, seed=None)
# The settings a dataset's content depends on (besides task, size and seed): part of its file name.
_CONTENT_KEYS = ("mode", "tol", "chunk_size", "restarts", "max_iters", "limit_margin")
MODES = ("ik", "project")


def _cfg(data_cfg: Mapping | None) -> dict:
  cfg = dict(DEFAULTS)
  if data_cfg is not None:
    items = data_cfg.items() if hasattr(data_cfg, "items") else dict(data_cfg).items()
    for k, v in items:
      if k not in DEFAULTS:
        raise ValueError(f"unknown data config key {k!r}; valid keys: {', '.join(DEFAULTS)}")
      cfg[k] = v
  if cfg["mode"] not in MODES:
    raise ValueError(f"unknown sampling mode {cfg['mode']!r}; use one of {MODES}")
  if int(cfg["num_samples"]) < 1:
    raise ValueError("num_samples must be >= 1")
  if int(cfg["chunk_size"]) < int(cfg["restarts"]):
    raise ValueError("chunk_size must be >= restarts")
  return cfg


def atomic_save_npz(path: pathlib.Path, **arrays) -> None:
  atomic_write(path, lambda f: np.savez(f, **arrays), mode="wb")


def atomic_write_text(path: pathlib.Path, text: str) -> None:
  atomic_write(path, lambda f: f.write(text))


def _chunk_fn(task, mode: str, chunk: int, restarts: int, tol: float, max_iters: int, *,
              limit_margin: float = 0.0, mesh=None):
  """Jitted: key -> q (C, n), keep (C,), nullspace (C, n, n-m).

  The chunk's poses (``ik``) or start configurations (``project``) are drawn
  from the key on every device, then sharded over ``mesh`` (None: all visible
  devices, see ``jaxconn.sharding``): each device solves, checks and takes the
  null spaces of its slice. Samples are independent, so the chunk is bitwise
  the single-device chunk. The function is cached by its settings, so a
  process that generates (or resumes) the same kind of dataset again reuses
  the compiled chunk instead of compiling it anew.
  """
  mesh = sharding.batch_mesh() if mesh is None else mesh
  return _make_chunk_fn(task, mode, int(chunk), int(restarts), float(tol), int(max_iters),
                        float(limit_margin), mesh)


@functools.lru_cache(maxsize=16)  # as train._cached_train_step: equal meshes hash equal
def _make_chunk_fn(task, mode, chunk, restarts, tol, max_iters, limit_margin, mesh):
  lower, upper = jnp.asarray(task.lower), jnp.asarray(task.upper)

  def check(q, keep):  # q (R, n), keep (R,) -> q, keep & valid, nullspace
    f = jax.vmap(task.residual)(q)
    valid = jax.vmap(task.is_valid)(q)
    keep = keep & valid & (jnp.linalg.norm(f, axis=-1) < tol)
    keep &= jnp.all((q >= lower + limit_margin) & (q <= upper - limit_margin), axis=-1)
    return q, keep, jax.vmap(task.nullspace)(q)

  def ik_pose(k, pos, mat):
    q, keep, _ = ik_lib.solve_pose(task, k, pos, mat, restarts=restarts, max_iters=max_iters)
    return check(q, keep)

  def project_q(q0):
    q, ok, _ = task.project(q0, tol=tol, max_iters=max_iters)
    q, keep, ns = check(q[None], ok[None])
    return q[0], keep[0], ns[0]

  def fn(key):
    if mode == "ik":
      k1, k2 = jax.random.split(key)
      poses = chunk // restarts
      pos, mat = task.sample_object_poses(k1, poses)
      keys = jax.random.split(k2, poses)  # ik.solve_many's per-pose keys
      q, keep, ns = sharding.batch_map(ik_pose, mesh)(keys, pos, mat)
      return q.reshape(-1, task.n), keep.reshape(-1), ns.reshape(-1, *ns.shape[2:])
    return sharding.batch_map(project_q, mesh)(task.random_q(key, (chunk,)))

  return jax.jit(fn)


def dataset_stem(task: str, cfg: Mapping, seed: int) -> str:
  """File name stem: task, mode, size, seed and a hash of the other content settings."""
  settings = json.dumps({k: cfg[k] for k in _CONTENT_KEYS}, sort_keys=True)
  digest = hashlib.sha256(settings.encode()).hexdigest()[:8]
  return f"{task}-{cfg['mode']}-n{int(cfg['num_samples'])}-seed{seed}-{digest}"


def generate(task_name: str, data_cfg: Mapping | None, out_dir: str | os.PathLike, *, seed: int = 0,
             progress: bool = True, mesh=None) -> pathlib.Path:
  """Generates (or resumes) the dataset; returns the path of the final ``.npz``.

  Each chunk is sharded over ``mesh`` (None: all visible devices); the file
  does not depend on the device count.
  """
  cfg = _cfg(data_cfg)
  seed = int(cfg["seed"]) if cfg["seed"] is not None else int(seed)
  task = tasks_lib.get_task(task_name)
  out_dir = pathlib.Path(out_dir)
  stem = dataset_stem(task_name, cfg, seed)
  final = out_dir / f"{stem}.npz"
  mpath = out_dir / f"{stem}.manifest.json"

  def stale(what, made_for):
    return ValueError(f"{what} was generated for another definition of task {task_name!r} (task "
                      f"fingerprint {made_for}, now {task.fingerprint}): the task changed since; "
                      f"delete it (and the labels made from it) or use another --workdir")

  if final.exists():
    try:
      made_for = json.loads(mpath.read_text()).get("task_fingerprint") if mpath.exists() else None
    except ValueError:
      made_for = None
    if made_for is not None and made_for != task.fingerprint:
      raise stale(f"dataset {final}", made_for)
    return final
  chunk_dir = out_dir / f"{stem}.chunks"
  chunk_dir.mkdir(parents=True, exist_ok=True)
  stamp = chunk_dir / "task_fingerprint.txt"
  if not stamp.exists():
    atomic_write_text(stamp, task.fingerprint)
  elif (made_for := stamp.read_text().strip()) != task.fingerprint:
    raise stale(f"the partial dataset {chunk_dir}", made_for)
  n_target = int(cfg["num_samples"])
  chunk = int(cfg["chunk_size"])
  fn = _chunk_fn(task, cfg["mode"], chunk, int(cfg["restarts"]), float(cfg["tol"]), int(cfg["max_iters"]),
                 limit_margin=float(cfg["limit_margin"]), mesh=mesh)
  base = jax.random.PRNGKey(seed)
  qs, nss, have, attempts, i = [], [], 0, 0, 0
  t0 = time.time()
  try:
    from tqdm.auto import tqdm
    bar = tqdm(total=n_target, desc=f"{task_name} dataset", unit="sample", disable=not progress)
  except ImportError:  # pragma: no cover
    bar = None
  while have < n_target:
    path = chunk_dir / f"chunk_{i:05d}.npz"
    loaded = None
    if path.exists():
      try:
        with np.load(path) as z:
          loaded = (z["q"], z["nullspace"], int(z["attempts"]))
      except Exception:  # a torn file cannot exist (atomic writes), but be safe
        path.unlink()
    if loaded is None:
      q, keep, ns = sharding.to_host(fn(jax.random.fold_in(base, i)))
      loaded = (q[keep].astype(np.float32), ns[keep].astype(np.float32),
                int(keep.size))
      atomic_save_npz(path, q=loaded[0], nullspace=loaded[1], attempts=loaded[2])
    qs.append(loaded[0])
    nss.append(loaded[1])
    attempts += loaded[2]
    have += len(loaded[0])
    if bar is not None:
      bar.update(min(len(loaded[0]), n_target - bar.n))
    i += 1
    if i > 50 and have == 0:
      raise RuntimeError(f"{task_name}: no valid sample in {attempts} attempts; the pose region or "
                         "tolerance is infeasible")
  if bar is not None:
    bar.close()
  q = np.concatenate(qs)[:n_target]
  ns = np.concatenate(nss)[:n_target]
  elapsed = time.time() - t0
  scene = task.export_xml(out_dir / f"{task_name}.xml", layers=("mount",))
  manifest = {
      "task": task_name, "num_samples": int(len(q)), "seed": seed, "mode": cfg["mode"],
      "tol": float(cfg["tol"]), "restarts": int(cfg["restarts"]), "chunk_size": chunk,
      "max_iters": int(cfg["max_iters"]), "limit_margin": float(cfg["limit_margin"]),
      "n": task.n, "m": task.m, "manifold_dim": task.manifold_dim, "task_fingerprint": task.fingerprint,
      "joint_names": list(task.joint_names), "attempts": attempts, "chunks": i,
      "acceptance_rate": float(have / max(attempts, 1)), "seconds": elapsed,
      "samples_per_s": float(len(q) / max(elapsed, 1e-9)), "scene_xml": os.path.abspath(scene),
      "sha256": {"q": hashlib.sha256(q.tobytes()).hexdigest(), "nullspace": hashlib.sha256(ns.tobytes()).hexdigest()},
      "versions": versions(), "device": str(jax.devices()[0]),
  }
  atomic_save_npz(final, q=q, nullspace=ns)
  atomic_write_text(mpath, json.dumps(manifest, indent=2))
  shutil.rmtree(chunk_dir, ignore_errors=True)
  if progress:
    print(f"[data] {task_name}: {len(q)} samples in {elapsed:.1f} s ({manifest['samples_per_s']:.0f}/s), "
          f"acceptance {manifest['acceptance_rate']:.1%} of {attempts} attempts ({cfg['mode']} mode) -> {final}")
  return final


def ensure_dataset(task: str, data_cfg: Mapping | None, workdir: str | os.PathLike, *, progress: bool = True,
                   seed: int = 0) -> pathlib.Path:
  """The dataset's path under ``workdir/data``, generating it first if missing."""
  return generate(task, data_cfg, pathlib.Path(workdir) / "data", seed=seed, progress=progress)


def load_dataset(path: str | os.PathLike) -> dict[str, Any]:
  """Loads a dataset -> {'q': (N, n), 'nullspace': (N, n, n-m), 'manifest': dict}; verifies hashes."""
  path = pathlib.Path(path)
  if not path.exists():
    raise FileNotFoundError(f"dataset {path} not found; generate it with `python -m jaxconn.data --config <task>.py`")
  try:
    with np.load(path) as z:
      q, ns = z["q"], z["nullspace"]
  except Exception as e:
    raise ValueError(f"dataset {path} is corrupt ({e}); delete it and regenerate") from e
  mpath = path.with_name(path.name[:-4] + ".manifest.json")
  manifest = json.loads(mpath.read_text()) if mpath.exists() else {}
  if "sha256" in manifest and hashlib.sha256(q.tobytes()).hexdigest() != manifest["sha256"]["q"]:
    raise ValueError(f"dataset {path} does not match its manifest's sha256; delete it and regenerate")
  return {"q": q, "nullspace": ns, "manifest": manifest}


def versions(dists=("jax", "numpy", "mujoco", "mujoco-mjx")) -> dict:
  """{"python": ..., dist: installed version or None} for the distributions ``dists``."""
  from importlib.metadata import PackageNotFoundError, version
  out = {"python": platform.python_version()}
  for dist in dists:
    try:
      out[dist] = version(dist)
    except PackageNotFoundError:
      out[dist] = None
  return out


def main(argv=None) -> None:
  import argparse
  from jaxconn import config_utils
  p = argparse.ArgumentParser(prog="python -m jaxconn.data", description=__doc__.split("\n")[0])
  p.add_argument("--config", required=True, help="config name or path, e.g. dual_fixed.py or dual_fixed.py:quick")
  p.add_argument("--workdir", default=None, help="where to write (default runs/<task>; data goes to WORKDIR/data)")
  p.add_argument("--no-progress", action="store_true")
  a = p.parse_args(argv)
  sharding.maybe_initialize_distributed()
  config = config_utils.load_config(a.config)
  workdir = a.workdir or os.path.join("runs", config.task)
  path = ensure_dataset(config.task, config.data, workdir, progress=not a.no_progress, seed=int(config.seed))
  print(path)


if __name__ == "__main__":
  main(sys.argv[1:])
