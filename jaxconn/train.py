r"""Train the connectivity-aware encoder (Sec. IV-B of the paper).

    python -m jaxconn.train --config dual_fixed.py:quick [--workdir DIR] \
        [--config.train.epochs=100 ...]

``main`` only handles flags; :func:`train_and_evaluate` is the importable
pipeline: dataset (``jaxconn.data.ensure_dataset``, or the Swiss roll) ->
multi-scale pseudo-labels (``jaxconn.labels.compute_labels``, cached in the
workdir) -> contrastive training -> bundle export and evaluation. A run writes
into its workdir:

  config.json, config.txt   the resolved config
  metrics.jsonl             one JSON line per log step
  loss.png                  loss curve (total and per scale)
  features.png              PCA of the learned features, coloured by label
  checkpoints/              Orbax checkpoints (every K epochs and at the end)
  model.bundle              the exported model (see jaxconn.query)
  summary.json              the run summary that train_and_evaluate returns

Determinism: the data order of epoch ``e`` is a permutation drawn from
``numpy.random.default_rng((seed, e))`` and the augmentation key of step ``s``
is ``fold_in(fold_in(key(seed), e), s)``, so a run killed after a checkpoint
and resumed gives bit-for-bit the same parameters as an uninterrupted run.
Each epoch takes ``N // batch_size`` full batches (the remainder is dropped;
it is a different subset every epoch).
"""

from __future__ import annotations

import functools
import hashlib
import json
import pathlib
import shutil
import sys
import time
from collections.abc import Callable, Mapping
from typing import Any

import flax.struct
import jax
import jax.numpy as jnp
import ml_collections
import numpy as np
import optax
import orbax.checkpoint as ocp
from absl import app, flags, logging
from tqdm.auto import tqdm

from jaxconn import _io, config_utils, query, sharding
from jaxconn.nn import augment, losses, models

__all__ = ["TrainState", "make_train_step", "train_and_evaluate"]

_SUMMARY = "summary.json"


@flax.struct.dataclass
class TrainState:
  """params and opt_state (trained), norm {'mean','std'} (n,) (fixed)."""
  params: Any
  opt_state: Any
  norm: Any


class CheckpointError(RuntimeError):
  """A checkpoint could not be restored."""


def make_train_step(
    model: models.ConnectivityModel,
    tx: optax.GradientTransformation,
    *,
    batch_size: int,
    tau: float,
    sigma: float,
    weights: np.ndarray,
    seed: int,
    project: augment.ProjectFn | None = None,
    mesh: jax.sharding.Mesh | None = None,
) -> Callable[..., tuple[TrainState, dict[str, jax.Array]]]:
  """-> jitted step(state, data, perm (N,), epoch, step) -> (state, metrics).

  ``data`` = {'q' (N,n), 'nullspace' (N,n,r), 'labels' (K,N)} stays on the
  device; the step gathers batch ``step`` of permutation ``perm``, augments
  it with key fold_in(fold_in(key(seed), epoch), step) and takes one Adam
  step. ``state`` is donated.

  Data-parallel over ``mesh`` (None: all visible devices; see
  ``jaxconn.sharding``): pass ``state``, ``data`` and ``perm`` replicated
  (``sharding.replicate``); the step shards the batch's indices over 'batch',
  so each device gathers, augments and encodes its slice of the batch. The
  loss is still the GLOBAL batch's: under jit GSPMD all-gathers the features
  for the InfoNCE similarity matrices (every anchor is contrasted with all
  ``batch_size`` positives, not just its device's) and all-reduces the
  gradients, and the new state comes out replicated. Results equal the
  single-device step's up to float rounding. ``batch_size`` must be a
  multiple of the mesh size.
  """
  base_key = jax.random.key(seed)
  weights = jnp.asarray(weights, jnp.float32)
  mesh = sharding.batch_mesh() if mesh is None else mesh
  if batch_size % mesh.size:
    raise ValueError(
        f"batch_size {batch_size} is not a multiple of the {mesh.size} devices "
        "of the mesh; change config.train.batch_size or use fewer devices "
        "(e.g. sharding.batch_mesh(jax.devices()[:k]))")
  replicated = jax.sharding.NamedSharding(mesh, jax.sharding.PartitionSpec())

  def train_step(state: TrainState, data, perm, epoch, step):
    idx = jax.lax.dynamic_slice_in_dim(perm, step * batch_size, batch_size)
    idx = sharding.constrain_batch(idx, mesh)
    q = data["q"][idx]
    key = jax.random.fold_in(jax.random.fold_in(base_key, epoch), step)
    q_aug = augment.null_space_augment(key, q, data["nullspace"][idx], sigma,
                                       project)

    def loss_fn(params):
      _, z = model.apply({"params": params, "norm": state.norm},
                         jnp.concatenate([q, q_aug]))
      return losses.multiscale_info_nce(z[:batch_size], z[batch_size:],
                                        data["labels"][:, idx], weights, tau)

    (loss, per_scale), grads = jax.value_and_grad(loss_fn, has_aux=True)(
        state.params)
    updates, opt_state = tx.update(grads, state.opt_state, state.params)
    state = state.replace(params=optax.apply_updates(state.params, updates),
                          opt_state=opt_state)
    return state, {"loss": loss, "per_scale": per_scale}

  return jax.jit(train_step, donate_argnums=0, out_shardings=replicated)


@functools.lru_cache(maxsize=8)
def _cached_train_step(model, lr, batch_size, tau, sigma, weights, seed,
                       project, mesh=None):
  """make_train_step with Adam(lr), memoised so that repeated runs in one
  process (tests, sweeps, notebooks) reuse the compiled step."""
  return make_train_step(model, optax.adam(lr), batch_size=batch_size, tau=tau,
                         sigma=sigma, weights=np.asarray(weights), seed=seed,
                         project=project, mesh=mesh)


def _train_mesh(batch_size: int) -> jax.sharding.Mesh:
  """The most visible devices whose count divides batch_size (all, usually)."""
  devices = jax.devices()
  k = max(d for d in range(1, len(devices) + 1) if batch_size % d == 0)
  if k < len(devices):
    logging.warning("batch size %d does not split over %d devices; training "
                    "on %d of them", batch_size, len(devices), k)
  return sharding.batch_mesh(devices[:k])


def epoch_permutation(seed: int, epoch: int, n: int) -> np.ndarray:
  """The data order of one epoch: (n,) int32, a pure function of its args."""
  return np.random.default_rng((seed, epoch)).permutation(n).astype(np.int32)


# ----------------------------------------------------------------------------
# Pipeline stages (host side).


def _load_dataset(config: ml_collections.ConfigDict, workdir: pathlib.Path,
                  progress: bool) -> dict[str, Any]:
  """Swiss roll, or the task's dataset under <data_dir or workdir>/data."""
  if config.task == "swissroll":
    from jaxconn import swissroll  # pylint: disable=g-import-not-at-top
    return swissroll.make_dataset(config.data.num_samples, config.seed)
  from jaxconn import data  # pylint: disable=g-import-not-at-top
  path = data.ensure_dataset(config.task, config.data.to_dict(),
                             config.data_dir or workdir, progress=progress,
                             seed=config.seed)
  return data.load_dataset(path)


def _compute_labels(config, q, workdir, progress):
  """config.labels overrides jaxconn.labels.default_label_config()."""
  from jaxconn import labels  # pylint: disable=g-import-not-at-top
  return labels.compute_labels(q, config.labels.to_dict(),
                               cache_dir=workdir / "labels", seed=config.seed,
                               progress=progress)


def _label_array(labelset: Any, num: int) -> tuple[np.ndarray, list]:
  """LabelSet or (K,N) array -> ((K,N) int32, scales list)."""
  y = np.asarray(getattr(labelset, "labels", labelset))
  if y.ndim == 1:
    y = y[None]
  if y.ndim != 2 or y.shape[1] != num:
    raise ValueError(f"labels must be (K, {num}), got {y.shape}")
  if not np.issubdtype(y.dtype, np.integer) or y.min() < -1:
    raise ValueError("labels must be integers >= -1 (-1 = noise)")
  scales = list(getattr(labelset, "scales", None) or
                [f"scale {k}" for k in range(y.shape[0])])
  return y.astype(np.int32), scales


def _project_fn(config, project):
  """The re-projection used by augmentation: None unless train.reproject."""
  if not config.train.reproject:
    return None
  if project is not None:
    return project
  from jaxconn import tasks  # pylint: disable=g-import-not-at-top
  return tasks.get_task(config.task).project


def _write_text(path: pathlib.Path, text: str) -> None:
  _io.atomic_write(path, lambda f: f.write(text))


def _write_config(config: ml_collections.ConfigDict, workdir: pathlib.Path):
  _write_text(workdir / "config.json", config.to_json_best_effort(indent=2))
  _write_text(workdir / "config.txt", str(config))


def check_train_config(tc: ml_collections.ConfigDict) -> None:
  """Raises ValueError naming the first config.train value that cannot train a model."""
  for key in ("epochs", "batch_size", "log_every", "checkpoint_every"):
    v = tc[key]
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
      raise ValueError(f"config.train.{key} must be a positive integer, got {v!r}; "
                       f"e.g. --config.train.{key}=100")
  for key in ("lr", "tau"):
    v = tc[key]
    if not (isinstance(v, (int, float)) and np.isfinite(v) and v > 0):
      raise ValueError(f"config.train.{key} must be a finite number > 0, got {v!r}")
  if not (isinstance(tc.sigma, (int, float)) and np.isfinite(tc.sigma) and tc.sigma >= 0):
    raise ValueError(f"config.train.sigma must be a finite number >= 0, got {tc.sigma!r}")


def _require_finite(params, what: str, workdir: pathlib.Path) -> None:
  """Refuses to store parameters holding NaN / inf (a checkpoint or bundle that would embed
  every configuration to NaN)."""
  bad = query.nonfinite_leaves(params)
  if bad:
    raise FloatingPointError(
        f"the parameters {', '.join(bad[:3])} hold NaN or inf at {what} (workdir {workdir}); "
        "nothing was written. Lower config.train.lr or check the dataset for NaN / duplicate "
        "samples; resume from the last checkpoint in checkpoints/ or start afresh with "
        "--config.train.resume=False.")


def _checkpoint_manager(ckpt_dir: pathlib.Path) -> ocp.CheckpointManager:
  return ocp.CheckpointManager(
      ckpt_dir.absolute(), options=ocp.CheckpointManagerOptions(
          max_to_keep=2, create=True, enable_async_checkpointing=False))


def _restore(mngr: ocp.CheckpointManager, ckpt_dir: pathlib.Path,
             state: TrainState) -> tuple[TrainState, int]:
  """-> (restored state, epoch) or (state, 0) when there is no checkpoint."""
  try:
    epoch = mngr.latest_step()
    if epoch is None:
      return state, 0
    target = jax.tree_util.tree_map(ocp.utils.to_shape_dtype_struct,
                                    _as_tree(state))
    tree = mngr.restore(epoch, args=ocp.args.StandardRestore(target))
  except Exception as e:  # pylint: disable=broad-except
    raise CheckpointError(
        f"could not restore the checkpoint in {ckpt_dir} ({type(e).__name__}: "
        f"{e}). It is corrupt, incomplete or from a different config. Delete "
        f"{ckpt_dir} or pass --config.train.resume=False to start "
        "afresh.") from e
  return TrainState(**tree), int(epoch)


# Keys that may change between a run and its resumption.
_RESUME_FREE = ("epochs", "log_every", "checkpoint_every", "resume")


def changed_settings(old: dict, new: dict, free=lambda key: False) -> list[str]:
  """Dotted keys ('train.lr') whose values differ between two nested settings
  dicts (JSON-like; a key in only one of them differs), skipping ``free(key)``."""
  def flat(c: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in c.items():
      if isinstance(v, dict):
        out.update(flat(v, f"{prefix}{k}."))
      else:
        out[f"{prefix}{k}"] = v
    return out
  old, new = flat(old), flat(json.loads(json.dumps(new)))
  missing = object()
  return sorted(k for k in set(old) | set(new)
                if not free(k) and old.get(k, missing) != new.get(k, missing))


def _check_resumable(workdir: pathlib.Path, ckpt_dir: pathlib.Path, config):
  """Refuses to resume checkpoints written under a different config."""
  previous = workdir / "config.json"
  if not (ckpt_dir.exists() and previous.exists()):
    return
  diff = changed_settings(
      json.loads(previous.read_text()), json.loads(config.to_json_best_effort()),
      lambda k: k.startswith("eval.") or k.removeprefix("train.") in _RESUME_FREE)
  if diff:
    raise CheckpointError(
        f"{ckpt_dir} was written with a different config (differs in "
        f"{diff}; see {previous}). Only train.{list(_RESUME_FREE)} and eval "
        "may change on resume: pass --config.train.resume=False to start "
        "afresh, or use another --workdir.")


_LABEL_SETTINGS = "labels_config.json"


def _record_label_settings(workdir: pathlib.Path, ckpt_dir: pathlib.Path, labelset: Any, *,
                           resumed: bool) -> None:
  """Writes the resolved label settings the run trains on (``LabelSet.config``: defaults
  merged with config.labels) to labels_config.json; a resumed run whose labels were made
  with other settings (a changed default, say) is refused."""
  settings = getattr(labelset, "config", None)
  if settings is None:  # labels passed in as an array: nothing to record
    return
  settings = json.loads(json.dumps(settings, default=str))
  path = workdir / _LABEL_SETTINGS
  if resumed and path.exists():
    try:
      old = json.loads(path.read_text())
    except json.JSONDecodeError as e:
      raise CheckpointError(f"{path} is not JSON ({e}); delete it to resume, or start afresh "
                            "with --config.train.resume=False") from None
    diff = changed_settings(old, settings, lambda key: key == "n_jobs")
    if diff:
      raise CheckpointError(
          f"the checkpoint in {ckpt_dir} was trained on labels made with other settings "
          f"(differs in {diff}; {path} holds the old ones): set them back with "
          "--config.labels.<key>=..., or start afresh with --config.train.resume=False")
  _write_text(path, json.dumps(settings, indent=2))


def _as_tree(state: TrainState) -> dict[str, Any]:
  return {"params": state.params, "opt_state": state.opt_state,
          "norm": state.norm}


def _read_metrics(path: pathlib.Path, upto_epoch: int) -> list[dict]:
  if not path.exists():
    return []
  rows = []
  for k, line in enumerate(lines := path.read_text().splitlines()):
    if not line:
      continue
    try:
      rows.append(json.loads(line))
    except json.JSONDecodeError:
      if k == len(lines) - 1:  # a line torn by a kill while it was appended: dropped
        break
      raise CheckpointError(f"{path} line {k + 1} is not JSON; delete the file (the metrics "
                            "before the last checkpoint are lost) or start afresh with "
                            "--config.train.resume=False") from None
  return [r for r in rows if r["epoch"] <= upto_epoch]


def _write_jsonl(path: pathlib.Path, rows: list[dict]):
  tmp = path.with_suffix(".tmp")
  tmp.write_text("".join(json.dumps(r) + "\n" for r in rows))
  tmp.replace(path)


# ----------------------------------------------------------------------------
# Evaluation.


def _knn_agreement(x: np.ndarray, y: np.ndarray, chunk: int = 1024) -> list:
  """x (M,d), y (K,M) -> per scale, share of labelled points whose nearest
  other point (Euclidean in x) has the same label."""
  sq = np.sum(x * x, 1)
  nn = np.empty(len(x), np.int64)
  for s in range(0, len(x), chunk):
    d = sq[s:s + chunk, None] - 2 * x[s:s + chunk] @ x.T + sq[None]
    d[np.arange(d.shape[0]), np.arange(s, s + d.shape[0])] = np.inf
    nn[s:s + chunk] = np.argmin(d, 1)
  out = []
  for yk in y:
    keep = yk >= 0
    out.append(float(np.mean(yk[keep] == yk[nn[keep]])) if keep.any()
               else float("nan"))
  return out


def _plot_loss(rows: list[dict], scales: list, path: pathlib.Path):
  import matplotlib  # pylint: disable=g-import-not-at-top
  matplotlib.use("Agg")
  import matplotlib.pyplot as plt  # pylint: disable=g-import-not-at-top
  fig, ax = plt.subplots(figsize=(6, 4))
  ep = [r["epoch"] for r in rows]
  per = np.array([r["per_scale"] for r in rows])
  for k in range(per.shape[1] if per.ndim == 2 else 0):
    ax.plot(ep, per[:, k], lw=0.8, alpha=0.6, label=str(scales[k]))
  ax.plot(ep, [r["loss"] for r in rows], "k", lw=2, label="weighted total")
  ax.set(xlabel="epoch", ylabel="multi-scale InfoNCE", title="training loss")
  ax.legend(fontsize=6)
  fig.tight_layout()
  _io.atomic_write(path, lambda f: fig.savefig(f, dpi=120, format="png"), mode="wb")
  plt.close(fig)


def _plot_features(f: np.ndarray, y: np.ndarray, scales: list,
                   path: pathlib.Path):
  import matplotlib  # pylint: disable=g-import-not-at-top
  matplotlib.use("Agg")
  import matplotlib.pyplot as plt  # pylint: disable=g-import-not-at-top
  fc = f - f.mean(0)
  pc = fc @ np.linalg.svd(fc, full_matrices=False)[2][:2].T
  ks = np.unique(np.linspace(0, len(y) - 1, min(len(y), 4)).round().astype(int))
  fig, axes = plt.subplots(1, len(ks), figsize=(4 * len(ks), 4), squeeze=False)
  for ax, k in zip(axes[0], ks):
    noise = y[k] < 0
    ax.scatter(*pc[noise].T, s=2, c="lightgrey")
    ax.scatter(*pc[~noise].T, s=2, c=y[k][~noise] % 20, cmap="tab20",
               vmin=0, vmax=19)
    ax.set_title(f"{scales[k]}: {len(np.unique(y[k][~noise]))} clusters",
                 fontsize=8)
    ax.set_xticks([])
    ax.set_yticks([])
  fig.suptitle("PCA of learned features, coloured by pseudo-label")
  fig.tight_layout()
  _io.atomic_write(path, lambda f: fig.savefig(f, dpi=120, format="png"), mode="wb")
  plt.close(fig)


# ----------------------------------------------------------------------------


def train_and_evaluate(
    config: ml_collections.ConfigDict,
    workdir: str | pathlib.Path,
    *,
    dataset: Mapping[str, np.ndarray] | None = None,
    labels: Any = None,
    project: augment.ProjectFn | None = None,
    progress: bool = True,
) -> dict[str, Any]:
  """Runs the whole pipeline in ``workdir``; returns the run summary.

  ``dataset`` ({'q' (N,n), 'nullspace' (N,n,r)}), ``labels`` (LabelSet or
  (K,N) int array) and ``project`` (one configuration -> (q, ok), used when
  ``config.train.reproject``) replace the default stages, e.g. in tests.
  """
  workdir = pathlib.Path(workdir)
  tc = config.train
  check_train_config(tc)
  workdir.mkdir(parents=True, exist_ok=True)
  ckpt_dir = workdir / "checkpoints"
  if not tc.resume and ckpt_dir.exists():
    shutil.rmtree(ckpt_dir)
  _check_resumable(workdir, ckpt_dir, config)
  _write_config(config, workdir)

  if dataset is None:
    dataset = _load_dataset(config, workdir, progress)
  q = np.asarray(dataset["q"], np.float32)
  nullspace = np.asarray(dataset["nullspace"], np.float32)
  num, n = q.shape
  if nullspace.shape[:2] != (num, n):
    raise ValueError(f"nullspace {nullspace.shape} does not match q {q.shape}")
  if labels is None:
    labels = _compute_labels(config, q, workdir, progress)
  labelset = labels
  y, scales = _label_array(labels, num)
  weights = losses.scale_weights(len(y), tc.scale_weights)
  batch_size = min(tc.batch_size, num)
  steps_per_epoch = num // batch_size

  model = models.ConnectivityModel(
      hidden=tuple(config.model.hidden), feature_dim=config.model.feature_dim,
      proj_hidden=config.model.proj_hidden, proj_dim=config.model.proj_dim)
  tx = optax.adam(tc.lr)
  variables = models.init_variables(model, jax.random.key(config.seed), q)
  state = TrainState(params=variables["params"],
                     opt_state=tx.init(variables["params"]),
                     norm=variables["norm"])

  mngr = _checkpoint_manager(ckpt_dir)
  state, start_epoch = _restore(mngr, ckpt_dir, state)
  _record_label_settings(workdir, ckpt_dir, labelset, resumed=start_epoch > 0)
  if start_epoch > tc.epochs:
    raise CheckpointError(
        f"the checkpoint in {ckpt_dir} is at epoch {start_epoch}, past config.train.epochs="
        f"{tc.epochs}; resume with --config.train.epochs={start_epoch} or more, or start "
        "afresh with --config.train.resume=False")
  metrics_path = workdir / "metrics.jsonl"
  rows = _read_metrics(metrics_path, start_epoch)
  _write_jsonl(metrics_path, rows)

  mesh = _train_mesh(batch_size)
  step_fn = _cached_train_step(model, tc.lr, batch_size, tc.tau, tc.sigma,
                               tuple(weights.tolist()), config.seed,
                               _project_fn(config, project), mesh)
  state = sharding.replicate(state, mesh)
  data = sharding.replicate({"q": q, "nullspace": nullspace, "labels": y},
                            mesh)

  t0 = time.perf_counter()
  bar = tqdm(range(start_epoch, tc.epochs), initial=start_epoch,
             total=tc.epochs, desc=f"train {config.task}", disable=not progress,
             dynamic_ncols=True)
  for epoch in bar:
    perm = sharding.replicate(epoch_permutation(config.seed, epoch, num), mesh)
    epoch_metrics = []
    for step in range(steps_per_epoch):
      state, m = step_fn(state, data, perm, epoch, step)
      epoch_metrics.append(m)
    done = epoch + 1
    if done % tc.log_every == 0 or done == tc.epochs:
      host = jax.device_get(epoch_metrics)
      loss = float(np.mean([h["loss"] for h in host]))
      if not np.isfinite(loss):
        raise FloatingPointError(
            f"loss is {loss} at epoch {done} (workdir {workdir}); lower "
            "config.train.lr or check the dataset for NaN/duplicate samples. "
            "The last checkpoint in checkpoints/ predates the divergence.")
      row = {"epoch": done, "step": done * steps_per_epoch, "loss": loss,
             "per_scale": np.mean([h["per_scale"] for h in host], 0).tolist(),
             "time": time.perf_counter() - t0}
      rows.append(row)
      with metrics_path.open("a") as f:
        f.write(json.dumps(row) + "\n")
      bar.set_postfix(loss=f"{loss:.4f}", refresh=False)  # shown at the bar's next (throttled) redraw
    if done % tc.checkpoint_every == 0 or done == tc.epochs:
      _require_finite(state.params, f"the epoch-{done} checkpoint", workdir)
      mngr.save(done, args=ocp.args.StandardSave(_as_tree(state)))
  jax.block_until_ready(state)
  train_seconds = time.perf_counter() - t0
  mngr.wait_until_finished()
  mngr.close()

  return _evaluate(config, workdir, state, q, y, scales, labelset, dataset,
                   rows, train_seconds,
                   epochs_run=tc.epochs - start_epoch,
                   steps_per_epoch=steps_per_epoch)


def _evaluate(config, workdir, state, q, y, scales, labelset, dataset, rows,
              train_seconds, *, epochs_run, steps_per_epoch):
  """Bundle export, pictures, label agreement; writes summary.json."""
  variables = {"params": state.params, "norm": state.norm}
  _require_finite(variables, "the model export", workdir)
  bundle = query.save_bundle(
      workdir / query.BUNDLE_NAME, variables, task=config.task, n=q.shape[1],
      model=config.model.to_dict(),
      extra={"seed": config.seed, "epochs": config.train.epochs,
             "scales": [str(s) for s in scales]})
  fm = query.FeatureModel.load(bundle)
  sub = np.random.default_rng(config.seed).permutation(len(q))[
      :config.eval.num_points]
  feats = np.asarray(fm.embed(q[sub]))
  ys = y[:, sub]
  _plot_features(feats, ys, scales, workdir / "features.png")
  if rows:
    _plot_loss(rows, scales, workdir / "loss.png")
  norm = jax.device_get(state.norm)
  summary = {
      "task": config.task, "workdir": str(workdir), "bundle": str(bundle),
      "bundle_bytes": bundle.stat().st_size,
      "num_params": models.num_params(state.params),
      "num_samples": int(len(q)), "num_scales": int(len(y)),
      "scales": [str(s) for s in scales],
      "epochs": config.train.epochs, "epochs_run": epochs_run,
      "steps_per_epoch": steps_per_epoch,
      "train_seconds": train_seconds,
      "first_loss": rows[0]["loss"] if rows else None,
      "final_loss": rows[-1]["loss"] if rows else None,
      "knn_agreement_feature": _knn_agreement(feats, ys),
      "knn_agreement_joint": _knn_agreement(
          (q[sub] - norm["encoder"]["mean"]) / norm["encoder"]["std"], ys),
      "device": str(jax.devices()[0]),
      "provenance": _provenance(q, y, fm),
  }
  if config.task == "swissroll":
    summary.update(_swissroll_report(config, dataset, labelset, scales))
  _write_text(workdir / _SUMMARY, json.dumps(summary, indent=2))
  return summary


def _provenance(q, y, fm) -> dict[str, Any]:
  """Digests of each stage's output and the versions that made them.

  Two runs of the same config and seed give the same model only where the libraries agree;
  when two models differ, comparing these names the first stage that did (the dataset: the
  kinematics / IK, the labels: UMAP / HDBSCAN, or the training itself).
  """
  from jaxconn import data  # pylint: disable=g-import-not-at-top
  versions = data.versions(("jax", "jaxlib", "flax", "optax", "orbax-checkpoint", "mujoco",
                            "mujoco-mjx", "numpy", "umap-learn", "hdbscan", "pynndescent",
                            "numba", "scikit-learn"))
  return {
      # the dataset manifest's digest (jaxconn.data): float32 q, C order
      "dataset_sha256": hashlib.sha256(
          np.ascontiguousarray(q, np.float32).tobytes()).hexdigest(),
      "labels_sha256": hashlib.sha256(
          np.ascontiguousarray(y, np.int32).tobytes()).hexdigest(),
      "model_sha256": fm.header["payload_sha256"],
      "versions": versions,
  }


def _swissroll_report(config, dataset, labelset, scales) -> dict[str, Any]:
  from jaxconn import swissroll  # pylint: disable=g-import-not-at-top
  out = {}
  if config.eval.multiscale_plot:
    path = pathlib.Path(config.eval.multiscale_plot)
    path.parent.mkdir(parents=True, exist_ok=True)
    swissroll.plot_multiscale(dataset["q"], labelset, path)
    out["multiscale_plot"] = str(path)
  ari = [float(a) for a in swissroll.component_recovery(
      labelset, dataset["component"])]
  out["ari_vs_components"] = ari
  coarse = _coarse_scales(scales)
  out["ari_coarse_mean"] = float(np.mean([ari[k] for k in coarse]))
  print("Adjusted Rand index of the pseudo-labels vs the true components:")
  for k, (s, a) in enumerate(zip(scales, ari)):
    print(f"  {s}: ARI {a:.3f}{'  (coarse)' if k in coarse else ''}")
  print(f"  mean over the coarse scales: {out['ari_coarse_mean']:.3f}")
  return out


def _coarse_scales(scales: list) -> list[int]:
  """Indices of the coarse half of the scales: n_neighbors at or above the
  median when scales are (n_neighbors, min_dist) pairs, else the last half."""
  try:
    nn = np.array([float(s[0]) for s in scales])
  except (TypeError, ValueError, IndexError):
    return list(range(len(scales) // 2, len(scales)))
  return [k for k in range(len(scales)) if nn[k] >= np.median(nn)]


# ----------------------------------------------------------------------------
# Command line.

_CONFIG = config_utils.define_config_flag("config")
_WORKDIR = flags.DEFINE_string(
    "workdir", None, "run directory; default runs/<config name>[_<variant>]")


def _default_workdir(spec: str) -> str:
  path, _, arg = spec.partition(":")
  name = pathlib.Path(path).name.removesuffix(".py")
  return str(pathlib.Path("runs") / (f"{name}_{arg}" if arg else name))


def main(argv):
  if len(argv) > 1:
    raise app.UsageError(f"unexpected arguments {argv[1:]}")
  sharding.maybe_initialize_distributed()
  if not flags.FLAGS["verbosity"].present:  # Orbax logs every step at INFO
    logging.set_verbosity(logging.WARNING)
  if _CONFIG.value is None:
    raise app.UsageError(
        "--config is required, e.g. --config dual_fixed.py:quick; packaged "
        f"configs: {config_utils.available_configs()}")
  workdir = _WORKDIR.value or _default_workdir(
      flags.FLAGS["config"].config_filename)
  try:
    summary = train_and_evaluate(_CONFIG.value, workdir)
  except (CheckpointError, FloatingPointError, query.BundleError, ValueError,
          KeyError) as e:  # bad input or state: the message names it and the fix
    msg = e.args[0] if isinstance(e, KeyError) and e.args else e  # KeyError quotes its text
    sys.exit(f"jaxconn.train: {type(e).__name__}: {msg}")
  json.dump(summary, sys.stdout, indent=2)
  print()


if __name__ == "__main__":
  app.run(main)
