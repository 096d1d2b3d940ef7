"""The latent planner's model: a variational autoencoder of the constraint manifold.

    python -m jaxconn.latent --run runs/dual_fixed        # -> runs/dual_fixed/latent/latent.bundle
    lm = LatentModel.load("runs/dual_fixed")              # run dir, its latent/ dir or the bundle
    z = lm.encode(q)                                      # (..., n) -> (..., d) posterior means
    q2 = lm.decode(z)                                     # (..., d) -> (..., n)
    chart = lm.chart(step=0.1, jump_prob=0.1)             # cbirrt.LatentChart for the planner

The paper's second planner ("Latent Motion", its reference Park et al. 2024)
plans in the latent space of a VAE learned from the same obstacle-free
constrained configurations as the feature model. This module is that model:

* Encoder: ``len(hidden)`` Dense + ReLU layers, then two linear heads for the
  mean and log-variance of a ``d``-dimensional Gaussian posterior
  (``d`` = the task's manifold dimension unless set). Decoder: the mirror
  MLP from z to q. Inputs and outputs are standardised with the dataset's
  mean and std, stored in the ``'norm'`` collection as in the feature model.
* Tangent-space augmentation: every batch is ``x = q + N eps`` with the
  stored null-space basis N and ``eps ~ N(0, sigma^2 I)`` (sampled on the
  device), so the model sees the manifold's neighbourhood along itself.
* Loss: ``|x_hat - x|^2`` (standardised units, summed over joints) +
  ``beta KL(q(z|x) || N(0, I))`` + ``residual_weight |h(decode(mu(x)))|^2``
  with the task's constraint residual h: the decoded means are pulled onto
  the manifold, so the planner's projection of a decoded point starts close.

Training writes ``config.json`` (resolved settings), ``metrics.jsonl``,
``loss.png``, Orbax checkpoints every ``checkpoint_every`` epochs (a killed run
resumes from the last one with the same result) and ``latent.bundle`` (the
feature model's bundle layout, format ``jaxconn-latent``) into
``<run>/latent/``. Same seed, same model.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import json
import os
import pathlib
import shutil
import sys
import time
from collections.abc import Mapping, Sequence
from typing import Any

import flax.linen as nn
import jax
import jax.numpy as jnp
import numpy as np
import optax

from jaxconn import query
from jaxconn._io import atomic_write

__all__ = ["BUNDLE_NAME", "LatentConfig", "LatentModel", "VAE", "ensure_latent",
           "latent_dir", "train_latent"]

BUNDLE_NAME = "latent.bundle"
SUBDIR = "latent"
_KIND = "jaxconn-latent"
_MODEL_KEYS = ("hidden", "latent_dim")


@dataclasses.dataclass(frozen=True)
class LatentConfig:
  """Training settings of the latent model (``python -m jaxconn.latent --help``)."""
  hidden: tuple[int, ...] = (256, 256, 256)
  latent_dim: int = 0            # 0: the task's manifold dimension n - m
  epochs: int = 200
  batch_size: int = 512
  lr: float = 1e-3
  beta: float = 0.01             # KL weight
  sigma: float = 0.1             # tangent-space augmentation std (rad)
  residual_weight: float = 1.0   # weight of |h(decode(mu))|^2
  seed: int = 0
  checkpoint_every: int = 25     # epochs between checkpoints
  log_every: int = 5             # epochs between metrics rows


class VAE(nn.Module):
  """q (..., n) <-> z (..., latent_dim); standardisation in the 'norm' collection."""

  hidden: Sequence[int]
  latent_dim: int
  n: int

  def setup(self):
    self.mean = self.variable("norm", "mean", jnp.zeros, (self.n,), jnp.float32)
    self.std = self.variable("norm", "std", jnp.ones, (self.n,), jnp.float32)
    self.enc = [nn.Dense(w, name=f"enc_{i}") for i, w in enumerate(self.hidden)]
    self.enc_mu = nn.Dense(self.latent_dim, name="enc_mu")
    self.enc_logvar = nn.Dense(self.latent_dim, name="enc_logvar")
    self.dec = [nn.Dense(w, name=f"dec_{i}")
                for i, w in enumerate(reversed(tuple(self.hidden)))]
    self.dec_out = nn.Dense(self.n, name="dec_out")

  def encode(self, q: jax.Array) -> tuple[jax.Array, jax.Array]:
    """q (..., n) -> posterior (mean, log variance), each (..., latent_dim)."""
    h = (q - self.mean.value) / self.std.value
    for layer in self.enc:
      h = nn.relu(layer(h))
    return self.enc_mu(h), self.enc_logvar(h)

  def decode(self, z: jax.Array) -> jax.Array:
    """z (..., latent_dim) -> q (..., n) (de-standardised)."""
    h = z
    for layer in self.dec:
      h = nn.relu(layer(h))
    return self.dec_out(h) * self.std.value + self.mean.value

  def __call__(self, q: jax.Array) -> jax.Array:
    return self.decode(self.encode(q)[0])


def latent_dir(run: str | os.PathLike) -> pathlib.Path:
  """A run directory, its latent/ directory or a bundle path -> the latent directory."""
  p = pathlib.Path(run)
  if p.suffix == ".bundle":
    return p.parent
  return p if p.name == SUBDIR or (p / BUNDLE_NAME).is_file() else p / SUBDIR


def _bundle_file(path: str | os.PathLike) -> pathlib.Path:
  p = pathlib.Path(path)
  return p if p.suffix == ".bundle" else latent_dir(p) / BUNDLE_NAME


# ------------------------------------------------------------------ train ---


def _loss_fn(model: VAE, residual, cfg: LatentConfig):
  def loss(params, norm, x, key):
    variables = {"params": params, "norm": norm}
    mu, logvar = model.apply(variables, x, method=VAE.encode)
    z = mu + jnp.exp(0.5 * logvar) * jax.random.normal(key, mu.shape, mu.dtype)
    x_hat = model.apply(variables, z, method=VAE.decode)
    rec = jnp.mean(jnp.sum(jnp.square((x_hat - x) / norm["std"]), -1))
    kl = jnp.mean(0.5 * jnp.sum(jnp.exp(logvar) + mu ** 2 - 1.0 - logvar, -1))
    q_mu = model.apply(variables, mu, method=VAE.decode)
    res = jnp.mean(jnp.sum(jnp.square(jax.vmap(residual)(q_mu)), -1))
    total = rec + cfg.beta * kl + cfg.residual_weight * res
    return total, {"loss": total, "reconstruction": rec, "kl": kl, "residual": res}
  return loss


@functools.lru_cache(maxsize=8)
def _train_step(model: VAE, residual, cfg: LatentConfig):
  tx = optax.adam(cfg.lr)
  grad = jax.grad(_loss_fn(model, residual, cfg), has_aux=True)

  @jax.jit
  def step(params, opt_state, norm, data, perm, epoch, index):
    key = jax.random.fold_in(jax.random.fold_in(jax.random.key(cfg.seed), epoch), index)
    k_aug, k_z = jax.random.split(key)
    rows = jax.lax.dynamic_slice_in_dim(perm, index * cfg.batch_size, cfg.batch_size)
    q, ns = data["q"][rows], data["nullspace"][rows]
    eps = cfg.sigma * jax.random.normal(k_aug, (q.shape[0], ns.shape[2]), q.dtype)
    x = q + jnp.einsum("bnr,br->bn", ns, eps)
    g, metrics = grad(params, norm, x, k_z)
    updates, opt_state = tx.update(g, opt_state, params)
    return optax.apply_updates(params, updates), opt_state, metrics

  return tx, step


def train_latent(task_name: str, dataset: Mapping[str, np.ndarray],
                 workdir: str | os.PathLike, cfg: LatentConfig = LatentConfig(), *,
                 progress: bool = True, log=print) -> dict[str, Any]:
  """Trains the VAE on ``dataset`` ({'q' (N, n), 'nullspace' (N, n, r)}) in ``workdir``.

  Resumes from ``workdir/checkpoints`` when it holds a checkpoint of the same
  settings (``epochs`` may grow); -> the summary (also in the bundle header).
  """
  import orbax.checkpoint as ocp
  from tqdm.auto import tqdm

  from jaxconn import tasks, train
  task = tasks.get_task(task_name)
  q = np.asarray(dataset["q"], np.float32)
  ns = np.asarray(dataset["nullspace"], np.float32)
  if q.ndim != 2 or q.shape[1] != task.n or ns.shape[:2] != q.shape:
    raise ValueError(f"dataset must be q (N, {task.n}) and nullspace (N, {task.n}, r) "
                     f"for task {task_name!r}; got {q.shape} and {ns.shape}")
  if not (np.all(np.isfinite(q)) and np.all(np.isfinite(ns))):
    raise ValueError("dataset contains NaN or inf; regenerate it")
  cfg = dataclasses.replace(cfg, hidden=tuple(int(h) for h in cfg.hidden),
                            latent_dim=int(cfg.latent_dim or task.manifold_dim),
                            batch_size=int(min(cfg.batch_size, len(q))))
  workdir = pathlib.Path(workdir)
  workdir.mkdir(parents=True, exist_ok=True)
  settings = {"task": task_name, "num_samples": int(len(q)),
              "dataset_sha256": dataset.get("manifest", {}).get("sha256", {}).get("q"),
              **dataclasses.asdict(cfg)}
  ckpt_dir = workdir / "checkpoints"
  _check_resumable(workdir / "config.json", ckpt_dir, settings)
  atomic_write(workdir / "config.json",
                     lambda f: f.write(json.dumps(settings, indent=2) + "\n"))

  model = VAE(hidden=cfg.hidden, latent_dim=cfg.latent_dim, n=task.n)
  variables = model.init(jax.random.key(cfg.seed), jnp.zeros((1, task.n), jnp.float32))
  norm = {"mean": jnp.asarray(q.mean(0), jnp.float32),
          "std": jnp.asarray(np.maximum(q.astype(np.float64).std(0), 1e-6), jnp.float32)}
  tx, step = _train_step(model, task.residual, cfg)
  state = train.TrainState(params=variables["params"],
                           opt_state=tx.init(variables["params"]), norm=norm)
  mngr = train._checkpoint_manager(ckpt_dir)  # pylint: disable=protected-access
  state, start = train._restore(mngr, ckpt_dir, state)  # pylint: disable=protected-access
  metrics_path = workdir / "metrics.jsonl"
  rows = train._read_metrics(metrics_path, start)  # pylint: disable=protected-access
  train._write_jsonl(metrics_path, rows)  # pylint: disable=protected-access

  data = {"q": jnp.asarray(q), "nullspace": jnp.asarray(ns)}
  steps = len(q) // cfg.batch_size
  params, opt_state = state.params, state.opt_state
  t0 = time.perf_counter()
  bar = tqdm(range(start, cfg.epochs), initial=start, total=cfg.epochs,
             desc=f"latent {task_name}", disable=not progress, dynamic_ncols=True)
  for epoch in bar:
    perm = jnp.asarray(train.epoch_permutation(cfg.seed, epoch, len(q)))
    got = []
    for i in range(steps):
      params, opt_state, m = step(params, opt_state, norm, data, perm, epoch, i)
      got.append(m)
    done = epoch + 1
    if done % cfg.log_every == 0 or done == cfg.epochs:
      host = jax.device_get(got)
      row = {"epoch": done, **{k: float(np.mean([h[k] for h in host])) for k in host[0]},
             "time": time.perf_counter() - t0}
      if not np.isfinite(row["loss"]):
        raise FloatingPointError(
            f"latent loss is {row['loss']} at epoch {done} ({workdir}); lower --lr or "
            "--beta; the last checkpoint predates the divergence")
      rows.append(row)
      with metrics_path.open("a") as f:
        f.write(json.dumps(row) + "\n")
      bar.set_postfix(loss=f"{row['loss']:.4f}", refresh=False)  # shown at the next throttled redraw
    if done % cfg.checkpoint_every == 0 or done == cfg.epochs:
      mngr.save(done, args=ocp.args.StandardSave(
          {"params": params, "opt_state": opt_state, "norm": norm}))
  jax.block_until_ready(params)
  seconds = time.perf_counter() - t0
  mngr.wait_until_finished()
  mngr.close()

  variables = {"params": params, "norm": norm}
  summary = {"task": task_name, "epochs": cfg.epochs, "epochs_run": cfg.epochs - start,
             "train_seconds": seconds, "steps_per_epoch": steps,
             "first": rows[0] if rows else None, "final": rows[-1] if rows else None,
             **_quality(model, variables, task, q[:2048])}
  bundle = query.save_bundle(
      workdir / BUNDLE_NAME, variables, task=task_name, n=task.n,
      model={"hidden": list(cfg.hidden), "latent_dim": cfg.latent_dim},
      extra={"summary": summary, "config": settings}, kind=_KIND, model_keys=_MODEL_KEYS)
  summary["bundle"] = str(bundle)
  _plot(rows, workdir / "loss.png")
  atomic_write(workdir / "summary.json",
                     lambda f: f.write(json.dumps(summary, indent=2) + "\n"))
  log(f"[latent] {task_name}: {cfg.epochs} epochs in {seconds:.0f} s, loss "
      f"{summary['final']['loss'] if rows else float('nan'):.4f}; decoded means: median "
      f"residual {summary['decoded_residual_median']:.2e}, reconstruction "
      f"{summary['reconstruction_rad_median']:.3f} rad -> {bundle}")
  return summary


def _quality(model: VAE, variables, task, q: np.ndarray) -> dict[str, float]:
  """Median |h(decode(mu(q)))| and |decode(mu(q)) - q| on (a slice of) the data."""
  mu, _ = model.apply(variables, jnp.asarray(q), method=VAE.encode)
  q_hat = model.apply(variables, mu, method=VAE.decode)
  res = np.linalg.norm(np.asarray(jax.vmap(task.residual)(q_hat)), axis=-1)
  return {"decoded_residual_median": float(np.median(res)),
          "reconstruction_rad_median": float(np.median(
              np.linalg.norm(np.asarray(q_hat) - q, axis=-1))),
          "latent_std": np.asarray(mu).std(0).round(4).tolist()}


def _check_resumable(previous: pathlib.Path, ckpt_dir: pathlib.Path, settings: dict):
  from jaxconn import train  # pylint: disable=g-import-not-at-top
  free = ("epochs", "checkpoint_every", "log_every")
  if not (ckpt_dir.exists() and previous.exists()):
    return
  diff = train.changed_settings(json.loads(previous.read_text()), settings,
                                lambda k: k in free)
  if diff:
    raise train.CheckpointError(
        f"{ckpt_dir} was written with different latent settings (differs in {diff}; see "
        f"{previous}); delete {ckpt_dir.parent} or use another run to start afresh")


def _plot(rows: list[dict], path: pathlib.Path):
  if not rows:
    return
  import matplotlib
  matplotlib.use("Agg")
  import matplotlib.pyplot as plt
  fig, ax = plt.subplots(figsize=(6, 3.5))
  epochs = [r["epoch"] for r in rows]
  for k in ("loss", "reconstruction", "kl", "residual"):
    ax.plot(epochs, [max(r[k], 1e-12) for r in rows], label=k)
  ax.set_yscale("log")
  ax.set_xlabel("epoch")
  ax.legend()
  ax.set_title("latent model (VAE) training")
  fig.tight_layout()
  tmp = path.with_suffix(".tmp.png")
  fig.savefig(tmp, dpi=100)
  plt.close(fig)
  tmp.replace(path)


# ------------------------------------------------------------------ model ---


class LatentModel:
  """A trained VAE: ``encode`` (posterior means), ``decode`` and the planner's ``chart``."""

  def __init__(self, header: Mapping[str, Any], variables: Mapping[str, Any]):
    self.header = dict(header)
    self.task: str = header["task"]
    self.n: int = int(header["n"])
    self.latent_dim: int = int(header["model"]["latent_dim"])
    self.module = VAE(hidden=tuple(header["model"]["hidden"]),
                      latent_dim=self.latent_dim, n=self.n)
    expected = jax.eval_shape(self.module.init, jax.random.key(0),
                              jnp.zeros((1, self.n), jnp.float32))
    self.variables = jax.tree_util.tree_map(
        lambda x: jnp.asarray(x, jnp.float32),
        query.restore_variables(expected, variables))
    self._encode = jax.jit(lambda q: self.module.apply(
        self.variables, q, method=VAE.encode)[0])
    self._decode = jax.jit(lambda z: self.module.apply(
        self.variables, z, method=VAE.decode))
    self._charts: dict[tuple, Any] = {}

  @classmethod
  def load(cls, path: str | os.PathLike) -> "LatentModel":
    """Run directory, its latent/ directory or a latent.bundle -> LatentModel."""
    bundle = _bundle_file(path)
    run = bundle.parent.parent if bundle.parent.name == SUBDIR else bundle.parent
    header, variables = query.read_bundle(
        bundle, kind=_KIND, model_keys=_MODEL_KEYS,
        fix=f"retrain it with `python -m jaxconn.latent --run {run} --fresh`")
    return cls(header, variables)

  def encode(self, q) -> np.ndarray:
    """q (..., n) -> posterior means (..., d)."""
    q = query.check_configurations(q, "q", self.n)
    return np.asarray(self._encode(q.reshape(-1, self.n))).reshape(
        q.shape[:-1] + (self.latent_dim,))

  def decode(self, z) -> np.ndarray:
    """z (..., d) -> configurations (..., n) (near the manifold; not projected)."""
    z = query.check_configurations(z, "z", self.latent_dim)
    return np.asarray(self._decode(z.reshape(-1, self.latent_dim))).reshape(
        z.shape[:-1] + (self.n,))

  def chart(self, step: float = 0.1, jump_prob: float = 0.1,
            sample_scale: float = 1.0):
    """-> cbirrt.LatentChart over this model (the same object for the same arguments,
    so ``cbirrt.plan`` reuses its compiled programs)."""
    from jaxconn.planning import cbirrt
    key = (float(step), float(jump_prob), float(sample_scale))
    if key not in self._charts:
      variables, module = self.variables, self.module
      self._charts[key] = cbirrt.LatentChart(
          dim=self.latent_dim,
          encode=lambda q: module.apply(variables, q, method=VAE.encode)[0],
          decode=lambda z: module.apply(variables, z, method=VAE.decode),
          step=key[0], jump_prob=key[1], sample_scale=key[2])
    return self._charts[key]


# --------------------------------------------------------------- pipeline ---


def _run_dataset(run: pathlib.Path, task_name: str | None, progress: bool):
  """-> (task name, dataset) of a training run dir (its config.json), or of the task's
  packaged config (dataset generated under run/data if missing)."""
  from jaxconn import config_utils, data
  cfg_path = run / "config.json"
  if cfg_path.is_file():
    cfg = json.loads(cfg_path.read_text())
    if task_name and cfg["task"] != task_name:
      raise ValueError(f"{run} is a run of task {cfg['task']!r}, not {task_name!r}")
    data_cfg, seed, data_dir = cfg["data"], cfg.get("seed", 0), cfg.get("data_dir") or run
  elif task_name:
    cfg = config_utils.load_config(f"{task_name}.py")
    data_cfg, seed, data_dir = cfg.data.to_dict(), cfg.seed, run
  else:
    raise FileNotFoundError(f"{cfg_path} not found: pass a training run directory "
                            "(python -m jaxconn.train --workdir ...) or --task NAME")
  path = data.ensure_dataset(cfg["task"] if cfg_path.is_file() else task_name, data_cfg,
                             data_dir, progress=progress, seed=seed)
  return (cfg["task"] if cfg_path.is_file() else task_name), data.load_dataset(path)


def ensure_latent(task_name: str, run: str | os.PathLike, cfg: LatentConfig = LatentConfig(),
                  *, progress: bool = True, log=print) -> tuple[LatentModel, str]:
  """-> (LatentModel, bundle path) of ``run``; trains it first when the bundle is missing."""
  bundle = _bundle_file(run)
  if not bundle.is_file():
    run_dir = bundle.parent.parent
    log(f"[latent] no latent model at {bundle}: training one ({cfg.epochs} epochs; about "
        f"2-5 minutes on a 2-core CPU for 20,000 samples) from the dataset of {run_dir}")
    name, dataset = _run_dataset(run_dir, task_name, progress)
    train_latent(name, dataset, bundle.parent, cfg, progress=progress, log=log)
  lm = LatentModel.load(bundle)
  if lm.task != task_name:
    raise query.BundleError(f"{bundle} is a latent model of task {lm.task!r}, not "
                            f"{task_name!r}")
  return lm, str(bundle)


def main(argv: Sequence[str] | None = None) -> int:
  p = argparse.ArgumentParser(prog="python -m jaxconn.latent", description=__doc__.splitlines()[0])
  p.add_argument("--run", required=True,
                 help="training run directory (its dataset; the model goes to RUN/latent/)")
  p.add_argument("--task", default=None, help="task name (needed when RUN has no config.json)")
  p.add_argument("--fresh", action="store_true", help="delete RUN/latent first")
  p.add_argument("--no-progress", action="store_true")
  d = LatentConfig()
  for f in dataclasses.fields(LatentConfig):
    kind = (lambda s: tuple(int(x) for x in s.split(","))) if f.name == "hidden" else type(
        getattr(d, f.name))
    p.add_argument("--" + f.name.replace("_", "-"), type=kind, default=getattr(d, f.name),
                   help=f"default {getattr(d, f.name)}")
  args = p.parse_args(argv)
  cfg = LatentConfig(**{f.name: getattr(args, f.name) for f in dataclasses.fields(LatentConfig)})
  run = pathlib.Path(args.run)
  out = run / SUBDIR
  if args.fresh and out.exists():
    shutil.rmtree(out)
  try:
    name, dataset = _run_dataset(run, args.task, not args.no_progress)
    summary = train_latent(name, dataset, out, cfg, progress=not args.no_progress)
  except (ValueError, FileNotFoundError, FloatingPointError, query.BundleError) as e:
    sys.exit(f"jaxconn.latent: {e}")
  except Exception as e:  # CheckpointError names its fix
    if type(e).__name__ == "CheckpointError":
      sys.exit(f"jaxconn.latent: {e}")
    raise
  json.dump(summary, sys.stdout, indent=2)
  print()
  return 0


if __name__ == "__main__":
  sys.exit(main())
