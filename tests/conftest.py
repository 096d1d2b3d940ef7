"""Shared fixtures: tasks are compiled once per session (building one takes ~0.1 s, jit more)."""

import os

# The suite is compile-bound (small batches, many distinct programs). LLVM's optimisation level 0
# cuts XLA:CPU compile time and so the suite's wall time (12.3 against 15.1 min on the 2-core CPU,
# same day; user time 22.7 against 28.4 min). The machine code is slower and may round
# differently (e.g. fewer fused multiply-adds); no test tolerance was loosened for it. Benchmarks
# never set it. Flags already in XLA_FLAGS are kept.
_FLAGS = {"--xla_cpu_multi_thread_eigen": "false", "--xla_backend_optimization_level": "0"}
# XLA:CPU's older loop emitters instead of its fusion emitters: about half the compile time
# (solve_many of triple: 9.4 against 18.2 s), and the suite is 85% JAX compilation (session 44,
# jax.monitoring: of 1,937 s in tests, XLA compile 1,100 s, tracing 393 s, lowering 162 s), so
# its wall time halves: 8 min 28 s against 16 min 29 s on the 2-core CPU the same day, 364 and
# 360 tests. Same kind of trade as above, with one more cost: two programs that share a
# computation may now round it differently, so results compared bit for bit across programs
# are compared within one program (test_ik) or computed in children without this flag
# (test_sharding, `default_emitter_flags`). A flag this XLA does not know would abort every
# process, so it is tried once in a child first and left out if that fails (a later jaxlib
# may drop it).
_OPTIONAL = {"--xla_cpu_use_fusion_emitters": "false"}
_xla = os.environ.get("XLA_FLAGS", "")
_flags = [f"{k}={v}" for k, v in _FLAGS.items() if k not in _xla]
_try = [f"{k}={v}" for k, v in _OPTIONAL.items() if k not in _xla]
if _try:
  import subprocess
  import sys
  try:
    _probe = subprocess.run([sys.executable, "-c", "import jax.numpy as jnp; jnp.zeros(1).block_until_ready()"],
                            env={**os.environ, "XLA_FLAGS": " ".join([_xla, *_flags, *_try]),
                                 "JAX_PLATFORMS": "cpu"},
                            capture_output=True, timeout=120, check=False)
    if _probe.returncode == 0:
      _flags += _try
  except (OSError, subprocess.TimeoutExpired):  # no probe, no optional flags
    pass
os.environ["XLA_FLAGS"] = " ".join([_xla] + _flags).strip()


def default_emitter_flags(flags: str) -> str:
  """XLA_FLAGS without the optional compile-time flags above: for subprocesses whose results
  are compared bit for bit across programs (one device against four), a property of XLA's
  default pipeline that the loop emitters do not keep (they fuse, and so round, the 1- and the
  4-device program differently)."""
  return " ".join(f for f in flags.split() if f.split("=")[0] not in _OPTIONAL)

# One persistent compilation cache for the whole run: the first process to load this file (the
# pytest-xdist controller, or the only process) makes a fresh folder, and its workers and every
# subprocess a test starts (the CLIs, test_sharding's 4-device child) inherit the variable, so a
# program another test file or process already compiled is loaded instead of compiled again. The
# loaded executable is the one XLA produced for the same program and flags, so no result changes.
# Fresh per run (a stale cache from other code can't leak in) and removed at the end by its maker.
# JAX_COMPILATION_CACHE_DIR already set (or set to "" for none) is respected. Measured with
# .ci/run on fresh clones the same day: 19 min 21 s without, 16 min 0 s with; JAX's 1 s compile
# time below which an entry is not written is kept (0.25 s: 15 min 38 s, within run-to-run noise).
_CACHE_OWNER = "JAX_COMPILATION_CACHE_DIR" not in os.environ
if _CACHE_OWNER:
  import tempfile
  os.environ["JAX_COMPILATION_CACHE_DIR"] = tempfile.mkdtemp(prefix="jaxconn-test-jax-cache-")

import numpy as np  # noqa: E402
import pytest  # noqa: E402


def pytest_unconfigure(config):
  if _CACHE_OWNER:
    import shutil
    shutil.rmtree(os.environ["JAX_COMPILATION_CACHE_DIR"], ignore_errors=True)


@pytest.fixture(scope="session")
def rng():
  return np.random.default_rng(0)


@pytest.fixture(scope="session")
def bundle_dir(tmp_path_factory):
  """An untrained FeatureModel for fixed_orientation (plumbing only)."""
  import jax  # imported here, not at collection time (test_sharding sets up its devices first)

  from jaxconn import query, tasks
  from jaxconn.nn import models
  task = tasks.get_task("fixed_orientation")
  cfg = dict(hidden=(16, 16), feature_dim=4, proj_hidden=4, proj_dim=2)
  variables = models.init_variables(models.ConnectivityModel(**cfg), jax.random.key(0),
                                    np.random.default_rng(0).uniform(task.lower, task.upper, (50, task.n)))
  run = tmp_path_factory.mktemp("run")
  query.save_bundle(run, variables, task="fixed_orientation", n=task.n, model=cfg)
  return run
