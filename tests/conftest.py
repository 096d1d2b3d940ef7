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

import numpy as np  # noqa: E402
import pytest  # noqa: E402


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
