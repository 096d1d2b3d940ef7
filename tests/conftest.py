"""Shared fixtures: tasks are compiled once per session (building one takes ~0.1 s, jit more)."""

import os

# The suite is compile-bound (small batches, many distinct programs). LLVM's optimisation level 0
# cuts XLA:CPU compile time and so the suite's wall time (12.3 against 15.1 min on the 2-core CPU,
# same day; user time 22.7 against 28.4 min). The machine code is slower and may round
# differently (e.g. fewer fused multiply-adds); no test tolerance was loosened for it. Benchmarks
# never set it. Flags already in XLA_FLAGS are kept.
_FLAGS = {"--xla_cpu_multi_thread_eigen": "false", "--xla_backend_optimization_level": "0"}
_xla = os.environ.get("XLA_FLAGS", "")
os.environ["XLA_FLAGS"] = " ".join([_xla] + [f"{k}={v}" for k, v in _FLAGS.items() if k not in _xla]).strip()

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
