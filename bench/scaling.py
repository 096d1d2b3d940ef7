"""Throughput of jaxconn's batch-parallel work on 1, 2, 4, ... devices.

    python bench/scaling.py [--devices 1 2 4 8] [--config dual_fixed.py]

For each device count k the work runs on a sub-mesh of the first k of
``jax.devices()`` (``jaxconn.sharding.batch_mesh``), with the same global
batch on every k (strong scaling):

* data: one ``jaxconn.data`` chunk (IK mode, the config's task, restarts and
  IK iterations; ``--chunk`` samples), kept samples/s and attempts/s;
* train: the jitted data-parallel train step of the config's model and batch
  size on synthetic data (``bench/train.py``), steps/s;
* plan: ``cbirrt.plan`` on a batch of closed-corridor sphere problems (they
  never finish, so every k does the same ``--plan-iters`` iterations each),
  iterations/s.

Each is compiled first and timed over ``--repeats`` calls. Writes
results/<stem>.json and .md (default stem ``scaling_<platform>``) with the
devices, versions and the command. A run on a CPU with
``XLA_FLAGS=--xla_force_host_platform_device_count=N`` is flagged as
SIMULATED: its "devices" share the host's cores, so it checks that the
sharded programs run, not how they scale. The multi-GPU measurement::

    python bench/scaling.py --devices 1 2 4 8
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import time

import jax
import jax.numpy as jnp
import numpy as np
import optax

# bench/train.py's helpers; importing it also puts the repo root on sys.path.
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from train import _synthetic, environment, write_results  # pylint: disable=g-import-not-at-top

from jaxconn import config_utils, data, sharding, tasks  # pylint: disable=g-import-not-at-top
from jaxconn import train as train_lib  # pylint: disable=g-import-not-at-top
from jaxconn.nn import losses, models  # pylint: disable=g-import-not-at-top
from jaxconn.planning import cbirrt, toy  # pylint: disable=g-import-not-at-top


def _timed(fn, repeats: int) -> tuple[float, float, object]:
  """-> (compile + first call s, mean s per later call, last output)."""
  t0 = time.perf_counter()
  out = jax.block_until_ready(fn())
  first = time.perf_counter() - t0
  t0 = time.perf_counter()
  for _ in range(repeats):
    out = jax.block_until_ready(fn())
  return first, (time.perf_counter() - t0) / repeats, out


def bench_data(config, mesh, chunk: int, repeats: int) -> dict:
  dc = data._cfg(config.data.to_dict())  # pylint: disable=protected-access
  fn = data._chunk_fn(  # pylint: disable=protected-access
      tasks.get_task(config.task), "ik", chunk, int(dc["restarts"]),
      float(dc["tol"]), int(dc["max_iters"]), mesh=mesh)
  key = jax.random.PRNGKey(0)
  first, sec, (_, keep, _) = _timed(lambda: fn(key), repeats)
  return {"chunk": chunk, "first_call_s": first, "chunk_s": sec,
          "attempts_per_s": chunk / sec,
          "samples_per_s": float(np.asarray(keep).sum()) / sec}


def bench_train(config, mesh, batch_size: int, num_samples: int,
                steps: int) -> dict:
  tc = config.train
  k = len(config.labels.n_neighbors) * len(config.labels.min_dist)
  n, dim = config.meta.dof, config.meta.manifold_dim
  q, ns, y = _synthetic(num_samples, n, n - dim, k)
  model = models.ConnectivityModel(**config.model.to_dict())
  variables = models.init_variables(model, jax.random.key(0), q)
  tx = optax.adam(tc.lr)
  state = sharding.replicate(train_lib.TrainState(
      params=variables["params"], opt_state=tx.init(variables["params"]),
      norm=variables["norm"]), mesh)
  step_fn = train_lib.make_train_step(
      model, tx, batch_size=batch_size, tau=tc.tau, sigma=tc.sigma,
      weights=losses.scale_weights(k), seed=0, mesh=mesh)
  batch = sharding.replicate({"q": q, "nullspace": ns, "labels": y}, mesh)
  perm = sharding.replicate(train_lib.epoch_permutation(0, 0, num_samples),
                            mesh)
  per_epoch = num_samples // batch_size
  box = [state, 0]

  def one():
    box[0], m = step_fn(box[0], batch, perm, 0, box[1] % per_epoch)
    box[1] += 1
    return m

  first, sec, _ = _timed(one, steps)
  return {"batch_size": batch_size, "num_samples": num_samples,
          "first_call_s": first, "step_ms": 1e3 * sec, "steps_per_s": 1 / sec,
          "anchors_per_s": batch_size / sec}


def bench_plan(mesh, batch: int, iters: int, capacity: int) -> dict:
  cfg = cbirrt.CBiRRTConfig(capacity=capacity, shortcut_iters=0)
  starts, goals, scene = toy.sphere_batch(batch, gap=0.0)
  lim = jnp.full((3,), 1.2)
  t0 = time.perf_counter()
  res = cbirrt.plan(toy.SPHERE, cfg, starts, goals, scene, -lim, lim,
                    jax.random.key(0), max_iters=iters, time_limit=600,
                    mesh=mesh)
  total = int(res.iterations.sum())
  return {"batch": batch, "iters": iters, "capacity": capacity,
          "with_compile_s": time.perf_counter() - t0,
          "search_s": res.elapsed_s, "iterations": total,
          "iterations_per_s": total / res.elapsed_s,
          "steps_per_s": float(res.steps.sum()) / res.elapsed_s}


_COLUMNS = (("data", "samples_per_s", "data: kept samples/s"),
            ("data", "attempts_per_s", "data: attempts/s"),
            ("train", "steps_per_s", "train: steps/s"),
            ("plan", "iterations_per_s", "plan: iterations/s"))


def _markdown(result: dict) -> str:
  env, args, rows = result["environment"], result["args"], result["rows"]
  head = "# Scaling over devices"
  if result["simulated"]:
    head += " (SIMULATED CPU devices: not a scaling measurement)"
  lines = [head, "", f"Command: `{env['command']}`, {env['date']}.", ""]
  if result["simulated"]:
    lines += [
        f"**Simulated**: {env['num_devices']} XLA host-platform devices "
        "(`--xla_force_host_platform_device_count`) that share "
        f"{env['cpu_count']} CPU cores ({env['cpu']}; load average "
        f"{env['load_avg_1m']:.1f} at the start, other jobs share the "
        "machine). The numbers show that the sharded programs compile and "
        "run on a k-device mesh; they say nothing about speed-ups on real "
        "devices.", ""]
  lines += [
      f"Devices: {', '.join(result['devices'])}; jax {env['jax']}, flax "
      f"{env['flax']}, optax {env['optax']}, numpy {env['numpy']}, Python "
      f"{env['python']}.", "",
      f"Strong scaling (same global batch for every k): data chunk of "
      f"{args['chunk']} IK attempts of `{result['task']}`; train batch "
      f"{args['batch_size']} of {args['num_samples']} synthetic samples; plan "
      f"{args['plan_batch']} closed-sphere problems x {args['plan_iters']} "
      f"iterations (capacity {args['plan_capacity']}). Speed-up vs 1 device "
      "in brackets.", "",
      "| devices | " + " | ".join(c[2] for c in _COLUMNS) + " |",
      "|---" * (len(_COLUMNS) + 1) + "|"]
  base = rows[0] if rows[0]["devices"] == 1 else None
  for r in rows:
    cells = []
    for part, key, _ in _COLUMNS:
      v = r[part][key]
      s = f"{v:,.1f}"
      if base is not None:
        s += f" ({v / base[part][key]:.2f}x)"
      cells.append(s)
    lines.append(f"| {r['devices']} | " + " | ".join(cells) + " |")
  lines += ["", "First calls (compile + one run), s: " + "; ".join(
      f"k={r['devices']}: data {r['data']['first_call_s']:.1f}, train "
      f"{r['train']['first_call_s']:.1f}, plan (with compile) "
      f"{r['plan']['with_compile_s']:.1f}" for r in rows) + ".", ""]
  return "\n".join(lines)


def main():
  parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
  parser.add_argument("--devices", type=int, nargs="+", default=None,
                      help="device counts (default 1, 2, 4, ... up to all)")
  parser.add_argument("--config", default="dual_fixed.py")
  parser.add_argument("--chunk", type=int, default=8192)
  parser.add_argument("--batch-size", type=int, default=None,
                      help="train batch (default: the config's)")
  parser.add_argument("--num-samples", type=int, default=50_000)
  parser.add_argument("--train-steps", type=int, default=100)
  parser.add_argument("--plan-batch", type=int, default=1024)
  parser.add_argument("--plan-iters", type=int, default=1000)
  parser.add_argument("--plan-capacity", type=int, default=2048)
  parser.add_argument("--repeats", type=int, default=3,
                      help="timed data chunks per device count")
  parser.add_argument("--stem", default=None,
                      help="results file stem (default scaling_<platform>)")
  parser.add_argument("--no-write", action="store_true")
  args = parser.parse_args()
  sharding.maybe_initialize_distributed()
  env = environment()
  config = config_utils.load_config(args.config)
  args.batch_size = args.batch_size or int(config.train.batch_size)
  total = jax.device_count()
  counts = args.devices or sorted({2 ** i for i in range(total.bit_length())
                                   if 2 ** i <= total} | {total})
  if max(counts) > total:
    sys.exit(f"asked for {max(counts)} devices, {total} visible")
  rows = []
  for k in counts:
    mesh = sharding.batch_mesh(jax.devices()[:k])
    row = {"devices": k,
           "data": bench_data(config, mesh, args.chunk, args.repeats),
           "train": bench_train(config, mesh, args.batch_size,
                                args.num_samples, args.train_steps),
           "plan": bench_plan(mesh, args.plan_batch, args.plan_iters,
                              args.plan_capacity)}
    print(json.dumps(row), flush=True)
    rows.append(row)
  simulated = env["platform"] == "cpu" and total > 1
  result = {"benchmark": "scaling", "simulated": simulated,
            "task": config.task, "devices": [str(d) for d in jax.devices()],
            "args": vars(args), "rows": rows, "environment": env}
  if not args.no_write:
    stem = args.stem or f"scaling_{env['platform']}"
    for path in write_results(stem, result, _markdown(result)):
      print("wrote", path)


if __name__ == "__main__":
  main()
