"""Training throughput of the jaxconn encoder on whatever device JAX sees.

    python bench/train.py [--config dual_fixed.py] [--steps 50]

Times the jitted train step (model, batch size and number of label scales
of the config; synthetic data of the config's size, since throughput does not
depend on the values) including each epoch's host-side permutation, and
estimates the time of the config's full run (epochs x N // batch steps),
compared with the 5-minute target for the full 50,000-sample x 5,000-epoch
run on one H100. Writes results/train_<platform>.json and .md (atomically),
with device, versions and the command.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import sys
import time

import jax
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from jaxconn import config_utils, sharding, train  # pylint: disable=g-import-not-at-top
from jaxconn._io import atomic_write  # pylint: disable=g-import-not-at-top
from jaxconn.nn import losses, models  # pylint: disable=g-import-not-at-top

H100_TARGET_S = 300.0


def environment() -> dict:
  """Device, host and library versions for a results file: ``jaxconn.bench.environment()``
  (device, jax / jaxlib / mujoco / numpy / python versions, host CPU model and usable cores,
  git commit) plus the fields these scripts' Markdown reads (platform, device name and kind,
  device count, CPU and its cores, flax / optax versions, load average, command, date)."""
  import flax  # pylint: disable=g-import-not-at-top
  import optax  # pylint: disable=g-import-not-at-top
  from jaxconn import bench  # pylint: disable=g-import-not-at-top
  dev = jax.devices()[0]
  env = bench.environment()
  env.update({
      "platform": dev.platform, "device": str(dev),
      "device_kind": getattr(dev, "device_kind", ""),
      "num_devices": jax.device_count(), "cpu": env["host_cpu_model"],
      "cpu_count": os.cpu_count(),
      "flax": flax.__version__, "optax": optax.__version__,
      "load_avg_1m": os.getloadavg()[0],
      "command": " ".join([pathlib.Path(sys.executable).name, *sys.argv]),
      "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
  })
  return env


def load_note(env: dict) -> str:
  """Whether the run shared the machine, from the load average at its start."""
  return "other jobs shared the cores" if env["load_avg_1m"] > 1.0 else "a quiet machine"


def write_results(stem: str, result: dict, markdown: str,
                  out: str | os.PathLike | None = None) -> list[pathlib.Path]:
  """Atomically writes <out>/<stem>.json and .md (default out: results/); returns their paths."""
  out = ROOT / "results" if out is None else pathlib.Path(out)
  out.mkdir(parents=True, exist_ok=True)
  paths = []
  for suffix, text in ((".json", json.dumps(result, indent=2) + "\n"),
                       (".md", markdown)):
    paths.append(atomic_write(out / f"{stem}{suffix}", lambda f, t=text: f.write(t)))
  return paths


def _synthetic(num, n, r, k, seed=0):
  rng = np.random.default_rng(seed)
  basis = np.linalg.qr(rng.normal(size=(num, n, r)))[0].astype(np.float32)
  return (rng.normal(size=(num, n)).astype(np.float32), basis,
          rng.integers(-1, 30, (k, num)).astype(np.int32))


def bench(config, steps: int, num_samples: int | None) -> dict:
  """Times `steps` train steps (after one compile) of `config`'s model."""
  tc = config.train
  n, manifold_dim = config.meta.dof, config.meta.manifold_dim
  k = len(config.labels.n_neighbors) * len(config.labels.min_dist)
  num = num_samples or config.data.num_samples
  q, ns, y = _synthetic(num, n, n - manifold_dim, k)
  model = models.ConnectivityModel(**config.model.to_dict())
  variables = models.init_variables(model, jax.random.key(0), q)
  step_fn = train._cached_train_step(  # pylint: disable=protected-access
      model, tc.lr, tc.batch_size, tc.tau, tc.sigma,
      tuple(losses.scale_weights(k).tolist()), 0, None)
  tx_state = train.optax.adam(tc.lr).init(variables["params"])
  state = train.TrainState(params=variables["params"], opt_state=tx_state,
                           norm=variables["norm"])
  state = sharding.replicate(state)
  data = sharding.replicate({"q": q, "nullspace": ns, "labels": y})
  steps_per_epoch = num // tc.batch_size

  t0 = time.perf_counter()
  perm = sharding.replicate(train.epoch_permutation(0, 0, num))
  state, m = step_fn(state, data, perm, 0, 0)
  jax.block_until_ready(m)
  compile_s = time.perf_counter() - t0

  t0 = time.perf_counter()
  for i in range(steps):
    epoch, step = divmod(i, steps_per_epoch)
    if step == 0:
      perm = sharding.replicate(train.epoch_permutation(0, epoch, num))
    state, m = step_fn(state, data, perm, epoch, step)
  jax.block_until_ready((state, m))
  seconds = time.perf_counter() - t0
  steps_per_s = steps / seconds
  full_steps = tc.epochs * (config.data.num_samples // tc.batch_size)
  return {
      "config_task": config.task, "n": n, "num_scales": k,
      "batch_size": tc.batch_size, "num_samples": num,
      "num_params": models.num_params(variables["params"]),
      "steps_timed": steps, "compile_s": compile_s,
      "step_ms": 1e3 * seconds / steps, "steps_per_s": steps_per_s,
      "samples_per_s": steps_per_s * tc.batch_size,
      "full_run": {"epochs": tc.epochs,
                   "num_samples": config.data.num_samples,
                   "steps": full_steps,
                   "estimated_s": full_steps / steps_per_s,
                   "h100_target_s": H100_TARGET_S},
      "final_loss": float(m["loss"]),
  }


def _markdown(result: dict, env: dict) -> str:
  full = result["full_run"]
  est, target = full["estimated_s"], full["h100_target_s"]
  epochs, samples = f"{full['epochs']:,}", f"{full['num_samples']:,}"
  return f"""# Training throughput ({env['platform']})

Command: `{env['command']}`, {env['date']}.
Device: {env['device']} ({env['device_kind']}), host CPU {env['cpu']} x
{env['cpu_count']}; jax {env['jax']}, flax {env['flax']}, optax {env['optax']},
numpy {env['numpy']}, Python {env['python']}; host load average
{env['load_avg_1m']:.1f} at the start ({load_note(env)}).

Model and batch of `{result['config_task']}` (n = {result['n']},
{result['num_params']:,} parameters), batch {result['batch_size']} anchors +
their null-space views, {result['num_scales']} label scales, synthetic data of
{result['num_samples']:,} samples.

| quantity | value |
|---|---|
| compile (first step) | {result['compile_s']:.2f} s |
| time per step | {result['step_ms']:.2f} ms |
| steps/s | {result['steps_per_s']:.1f} |
| anchors/s | {result['samples_per_s']:,.0f} |
| full run: {epochs} epochs x {samples} samples | {full['steps']:,} steps |
| estimated full-run time here | {est:,.0f} s ({est / 3600:.2f} h) |
| target on one H100 | {target:.0f} s (estimate = {est / target:.2f}x target) |
"""


def main():
  parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
  parser.add_argument("--config", default="dual_fixed.py")
  parser.add_argument("--steps", type=int, default=50)
  parser.add_argument("--num-samples", type=int, default=None)
  parser.add_argument("--no-write", action="store_true")
  args = parser.parse_args()
  env = environment()
  result = bench(config_utils.load_config(args.config), args.steps,
                 args.num_samples)
  result = {"benchmark": "train", **result, "environment": env}
  print(json.dumps(result, indent=2))
  if not args.no_write:
    for path in write_results(f"train_{env['platform']}", result,
                              _markdown(result, env)):
      print("wrote", path)


if __name__ == "__main__":
  main()
