"""Query latency of a FeatureModel on whatever device JAX sees.

    python bench/query.py [--config dual_fixed.py] [--bundle RUN_DIR]

End-to-end wall-clock latency (NumPy in, host values out, transfers
included) of ``embed`` for 1 configuration and batches of 100 and 10,000, and
of ``select_pair`` for 100 x 100 start/goal candidates (feature and joint
metrics, and a batch of 16 such queries). The model is the config's encoder
with random weights unless ``--bundle`` names a trained one (latency does not
depend on the weights). Compared with the paper's 0.783 ms to embed one
configuration and with the target of select_pair(100 x 100) < 1 ms on a CPU.
Writes results/query_<platform>.json and .md (atomically).
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import tempfile
import time

import jax
import numpy as np

# bench/train.py's helpers; importing it also puts the repo root on sys.path.
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
# pylint: disable=g-import-not-at-top,wrong-import-position
from kinematics import ceilings
from train import ROOT, environment, load_note, write_results

from jaxconn import FeatureModel, config_utils, query
from jaxconn.nn import models
# pylint: enable=g-import-not-at-top,wrong-import-position

PAPER_EMBED_MS = 0.783
SELECT_TARGET_MS = 1.0


def _timeit(fn, repeats: int) -> dict:
  for _ in range(5):
    fn()
  times = []
  for _ in range(repeats):
    t0 = time.perf_counter()
    fn()
    times.append(time.perf_counter() - t0)
  ms = 1e3 * np.array(times)
  return {"median_ms": float(np.median(ms)), "p10_ms": float(np.percentile(
      ms, 10)), "p90_ms": float(np.percentile(ms, 90)), "repeats": repeats}


def _model(config, bundle: str | None) -> tuple[FeatureModel, float, int]:
  """-> (model, load seconds, bundle bytes)."""
  with tempfile.TemporaryDirectory() as tmp:
    if bundle is None:
      module = models.ConnectivityModel(**config.model.to_dict())
      variables = models.init_variables(
          module, jax.random.key(0), np.zeros((2, config.meta.dof)))
      bundle = query.save_bundle(tmp, variables, task=config.task,
                                 n=config.meta.dof,
                                 model=config.model.to_dict())
    path = query._bundle_path(bundle)  # pylint: disable=protected-access
    t0 = time.perf_counter()
    fm = FeatureModel.load(path)
    return fm, time.perf_counter() - t0, path.stat().st_size


def bench(fm: FeatureModel, repeats: int) -> dict:
  rng = np.random.default_rng(0)
  q = lambda *s: rng.normal(size=(*s, fm.n)).astype(np.float32)
  q1, q100, q10k = q(), q(100), q(10_000)
  starts, goals = q(100), q(100)
  bstarts, bgoals = q(16, 100), q(16, 100)
  cases = {
      "embed_1": (lambda: np.asarray(fm.embed(q1)), 1),
      "embed_100": (lambda: np.asarray(fm.embed(q100)), 100),
      "embed_10k": (lambda: np.asarray(fm.embed(q10k)), 10_000),
      "select_pair_100x100_feature": (
          lambda: fm.select_pair(starts, goals), 200),
      "select_pair_100x100_joint": (
          lambda: fm.select_pair(starts, goals, metric="joint"), 200),
      "select_pair_16x100x100_feature": (
          lambda: fm.select_pair(bstarts, bgoals), 16 * 200),
  }
  out = {}
  for name, (fn, num_configs) in cases.items():
    r = _timeit(fn, max(10, repeats // 10) if "10k" in name or "16x" in name
                else repeats)
    r["num_configs"] = num_configs
    r["ms_per_config"] = r["median_ms"] / num_configs
    out[name] = r
  return out


def encoder_flops(fm: FeatureModel) -> int:
  """Multiply-add FLOPs (2 per MAC) of one encoder pass: the Dense kernels of phi."""
  kernels = [np.shape(v) for path, v in jax.tree_util.tree_leaves_with_path(
      fm.variables["params"]) if "encoder" in jax.tree_util.keystr(path)
             and jax.tree_util.keystr(path).endswith("['kernel']")]
  return int(sum(2 * a * b for a, b in kernels))


def add_compute_bound(result: dict, fm: FeatureModel, platform: str) -> None:
  """Adds achieved FLOP/s per case and the floor at the float32 matmul rate measured in
  this run (bench/kinematics.ceilings: the attainable compute rate of this device)."""
  ceil = ceilings(platform)
  flops, rate = encoder_flops(fm), ceil["f32_matmul_flops_per_s"]
  result["encoder_flops_per_config"], result["matmul_flops_per_s"] = flops, rate
  result["matmul_n"] = ceil["matmul_n"]
  for name, case in result["cases"].items():
    if "joint" in name:
      continue  # no encoder pass
    work = flops * case["num_configs"]
    case["achieved_flops_per_s"] = work / (1e-3 * case["median_ms"])
    case["floor_ms"] = 1e3 * work / rate
    case["fraction_of_matmul_rate"] = case["achieved_flops_per_s"] / rate


def _markdown(result: dict, env: dict) -> str:
  c = result["cases"]
  rows = "\n".join(
      f"| `{k}` | {v['median_ms']:.3f} | {v['p10_ms']:.3f} | "
      f"{v['p90_ms']:.3f} | {v['ms_per_config']:.5f} |" for k, v in c.items())
  sel = c["select_pair_100x100_feature"]["median_ms"]
  bound = ""
  if "matmul_flops_per_s" in result:
    cs = c["select_pair_100x100_feature"]
    big = c["embed_10k"]
    bound = f"""- Limit: compute. The encoder costs {result['encoder_flops_per_config']:,} FLOPs per
  configuration; a jitted {result['matmul_n']}^3 float32 matmul runs at {result['matmul_flops_per_s'] / 1e9:.1f} GFLOP/s
  here, which puts the 200-configuration select_pair floor at {cs['floor_ms']:.3f} ms; measured
  {sel:.3f} ms = {cs['fraction_of_matmul_rate']:.0%} of that rate (small 256-wide matmuls, dispatch,
  validation and transfers included); embed_10k reaches {big['fraction_of_matmul_rate']:.0%}.
"""
  return f"""# Query latency ({env['platform']})

Command: `{env['command']}`, {env['date']}.
Device: {env['device']} ({env['device_kind']}), host CPU {env['cpu']} x
{env['cpu_count']}; jax {env['jax']}, flax {env['flax']}, numpy {env['numpy']},
Python {env['python']}; host load average {env['load_avg_1m']:.1f} at the start
({load_note(env)}).

Model: `{result['config']}` encoder (n = {result['n']}, feature dim
{result['feature_dim']}), bundle {result['bundle_bytes']:,} bytes, loaded in
{1e3 * result['load_s']:.0f} ms. Wall-clock per call, NumPy in and host values
out (validation, transfers and dispatch included), after warm-up.

| call | median ms | p10 ms | p90 ms | ms per configuration |
|---|---|---|---|---|
{rows}

- Embedding one configuration: {c['embed_1']['median_ms']:.3f} ms vs the
  paper's {PAPER_EMBED_MS} ms (RTX 4080 workstation, framework unknown).
- select_pair, 100 x 100 candidates: {sel:.3f} ms vs the < {SELECT_TARGET_MS} ms
  CPU target: {"met" if sel < SELECT_TARGET_MS else "NOT met"}.
{bound}"""


def main():
  parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
  parser.add_argument("--config", default="dual_fixed.py")
  parser.add_argument("--bundle", default=None)
  parser.add_argument("--repeats", type=int, default=200)
  parser.add_argument("--no-write", action="store_true")
  args = parser.parse_args()
  env = environment()
  config = config_utils.load_config(args.config)
  fm, load_s, size = _model(config, args.bundle)
  result = {"benchmark": "query", "config": args.config, "n": fm.n,
            "feature_dim": fm.feature_dim, "bundle_bytes": size,
            "load_s": load_s, "cases": bench(fm, args.repeats),
            "paper_embed_ms": PAPER_EMBED_MS,
            "select_target_ms": SELECT_TARGET_MS, "environment": env}
  add_compute_bound(result, fm, env['platform'])
  print(json.dumps(result, indent=2))
  if not args.no_write:
    for path in write_results(f"query_{env['platform']}", result,
                              _markdown(result, env)):
      print("wrote", path.relative_to(ROOT))


if __name__ == "__main__":
  main()
