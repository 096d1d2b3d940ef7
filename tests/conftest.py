"""Shared fixtures: tasks are compiled once per session (building one takes ~0.1 s, jit more)."""

import os

os.environ.setdefault("XLA_FLAGS", "--xla_cpu_multi_thread_eigen=false")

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
