"""Every packaged config (and its :quick variant) loads and is consistent."""

import ml_collections
import pytest
from absl import flags

from jaxconn import config_utils

# task -> (dof n, manifold dim, feature dim), from the paper / SPEC.md.
EXPECTED = {
    "fixed_orientation": (7, 5, 32),
    "dual": (14, 8, 64),
    "dual_fixed": (14, 6, 64),
    "triple": (21, 9, 128),
    "tocabi_dual": (16, 10, 64),
    "tocabi_dual_fixed": (16, 8, 64),
    "swissroll": (3, 2, 16),
}
REQUIRED = {
    "data": {"num_samples", "mode", "tol", "chunk_size"},
    "labels": {"n_neighbors", "min_dist", "n_components", "min_cluster_size",
               "min_samples"},
    "model": {"hidden", "feature_dim", "proj_hidden", "proj_dim"},
    "train": {"epochs", "batch_size", "lr", "tau", "sigma", "reproject",
              "scale_weights", "checkpoint_every", "log_every", "resume"},
    "eval": {"num_points", "multiscale_plot"},
}


def test_all_configs_are_listed():
  assert set(config_utils.available_configs()) == set(EXPECTED)


@pytest.mark.parametrize("variant", ["", ":quick"])
@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_config_loads_and_is_consistent(name, variant):
  config = config_utils.load_config(f"{name}.py{variant}")
  assert isinstance(config, ml_collections.ConfigDict) and config.is_locked
  assert config.task == name and isinstance(config.seed, int)
  for group, keys in REQUIRED.items():
    assert keys <= set(config[group]), (group, keys - set(config[group]))
  n, manifold_dim, feature_dim = EXPECTED[name]
  assert config.labels.n_components == manifold_dim
  assert config.model.proj_dim == manifold_dim
  assert config.model.feature_dim == feature_dim
  assert config.meta.dof == n and config.meta.manifold_dim == manifold_dim
  assert len(config.model.hidden) == 3  # + the linear feature layer = 4 layers
  t = config.train
  assert t.tau > 0 and t.sigma > 0 and t.lr > 0 and t.batch_size > 0
  assert 0 < t.log_every <= t.epochs and 0 < t.checkpoint_every <= t.epochs
  assert len(config.labels.n_neighbors) * len(config.labels.min_dist) >= 2
  if variant:
    assert config.data.num_samples <= 5_000 and t.epochs <= 50
  elif name != "swissroll":  # paper settings
    assert (config.data.num_samples, t.epochs, t.batch_size, t.lr) == (
        50_000, 5_000, 1024, 1e-4)
    assert min(config.labels.n_neighbors) == 3
    assert max(config.labels.n_neighbors) == 50
    assert tuple(config.labels.min_dist) == (0.1, 0.2)


def test_manifold_dims_match_tasks():
  from jaxconn import tasks
  for name, (n, manifold_dim, _) in EXPECTED.items():
    if name == "swissroll":
      continue
    task = tasks.get_task(name)
    assert (task.n, task.manifold_dim) == (n, manifold_dim), name


def test_unknown_names_and_variants():
  with pytest.raises(ValueError, match=r"unknown config 'nope.py'.*dual_fixed"):
    config_utils.load_config("nope.py:quick")
  with pytest.raises(ValueError, match="unknown variant 'fast'"):
    config_utils.load_config("dual.py:fast")


def test_path_spec(tmp_path):
  path = tmp_path / "mine.py"
  path.write_text("from jaxconn import config_utils\n"
                  "def get_config(arg=None):\n"
                  "  return config_utils.base_config('dual', manifold_dim=8,"
                  " feature_dim=4, arg=arg)\n")
  config = config_utils.load_config(f"{path}:quick")
  assert config.model.feature_dim == 4 and config.train.epochs == 40


def _parse(argv):
  fv = flags.FlagValues()
  holder = config_utils.define_config_flag("config", flag_values=fv,
                                           sys_argv=argv)
  fv(argv)
  return holder.value


def test_command_line_overrides():
  config = _parse(["prog", "--config=dual_fixed.py:quick",
                   "--config.train.epochs=7",
                   "--config.train.scale_weights=(0.25,0.25,0.25,0.25)"])
  assert config.train.epochs == 7
  assert tuple(config.train.scale_weights) == (0.25,) * 4
  assert config.train.batch_size == 256


@pytest.mark.parametrize("bad, match", [
    ("--config.train.epocs=7", r"unknown config key config\.train\.epocs"),
    ("--config.optim.lr=1", r"unknown config key config\.optim"),
])
def test_command_line_unknown_keys_fail(bad, match):
  with pytest.raises(flags.IllegalFlagValueError, match=match):
    _parse(["prog", "--config=dual_fixed.py", bad])
