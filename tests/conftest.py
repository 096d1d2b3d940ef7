"""Shared fixtures: tasks are compiled once per session (building one takes ~0.1 s, jit more)."""

import os

os.environ.setdefault("XLA_FLAGS", "--xla_cpu_multi_thread_eigen=false")

import numpy as np  # noqa: E402
import pytest  # noqa: E402


@pytest.fixture(scope="session")
def rng():
  return np.random.default_rng(0)
