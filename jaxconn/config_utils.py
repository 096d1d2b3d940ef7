"""Config resolution and the shared layout of the packaged configs.

``load_config("dual_fixed.py:quick")`` (or ``"dual_fixed:quick"``, or a path
``"my/configs/x.py:arg"``) returns the locked ``ConfigDict`` that
``python -m jaxconn.train --config dual_fixed.py:quick`` would use. Bare names
resolve to the packaged configs (package ``jaxconn.configs``, mapped by
setuptools from the top-level ``configs/`` directory; in an uninstalled source
checkout that directory is used directly). :func:`define_config_flag` gives
the absl flag with the same resolution, built on
``ml_collections.config_flags`` so ``--config.train.epochs=10`` overrides work
and unknown keys fail.
"""

from __future__ import annotations

import importlib.resources
import importlib.util
import pathlib
import re
import sys
from collections.abc import Sequence

import ml_collections
from absl import flags
from ml_collections import config_flags
from ml_collections.config_flags import config_flags as _config_flags_impl

__all__ = [
    "available_configs", "base_config", "define_config_flag", "load_config",
    "resolve_config_path",
]

_PACKAGE = "jaxconn.configs"


def _config_dir() -> pathlib.Path:
  try:
    return pathlib.Path(str(importlib.resources.files(_PACKAGE)))
  except ModuleNotFoundError:  # source checkout without `pip install -e .`
    return pathlib.Path(__file__).resolve().parents[1] / "configs"


def available_configs() -> list[str]:
  """Names of the packaged configs, e.g. ['dual', 'dual_fixed', ...]."""
  return sorted(p.stem for p in _config_dir().glob("*.py")
                if not p.name.startswith("_"))


def resolve_config_path(spec: str) -> str:
  """'name[.py][:arg]' or 'path/to/file.py[:arg]' -> 'abs/path.py[:arg]'.

  An existing file path wins; otherwise a bare name is looked up among the
  packaged configs. Raises ValueError naming the available configs.
  """
  path, sep, arg = spec.partition(":")
  candidate = pathlib.Path(path).expanduser()
  if candidate.is_file():
    return str(candidate.resolve()) + sep + arg
  name = path[:-3] if path.endswith(".py") else path
  packaged = _config_dir() / f"{name}.py"
  if "/" not in path and packaged.is_file():
    return str(packaged) + sep + arg
  raise ValueError(
      f"unknown config {path!r}: not a file, and not one of the packaged "
      f"configs {available_configs()} (in {_config_dir()})")


class _ResolvingParser(_config_flags_impl.ConfigFileFlagParser):
  """ml_collections' config-file parser that also accepts packaged names.

  It loads the file with ``importlib`` (``exec_module``) itself, so errors in
  the config surface directly. With ``check_argv`` it also checks every
  ``--<name>.a.b=...`` override in ``argv`` (default ``sys.argv``) against the
  config, so an unknown key fails with the list of valid ones.
  """

  def __init__(self, name: str, lock_config: bool = True,
               check_argv: bool = False, argv: Sequence[str] | None = None):
    super().__init__(name=name, lock_config=lock_config)
    self._check_argv = check_argv
    self._argv = argv

  def _check_overrides(self, config: ml_collections.ConfigDict):
    argv = sys.argv if self._argv is None else self._argv
    for arg in argv:
      match = re.match(rf"^--?(?:no)?{self.name}\.([^=]+)", arg)
      if not match:
        continue
      node, walked = config, self.name
      for key in match.group(1).split("."):
        if not isinstance(node, ml_collections.ConfigDict) or key not in node:
          keys = sorted(node) if isinstance(node, ml_collections.ConfigDict) \
              else []
          raise ValueError(f"unknown config key {walked}.{key} (in {arg!r}); "
                           f"{walked} has keys {keys}")
        node, walked = node[key], f"{walked}.{key}"

  def parse(self, path):
    file, sep, arg = resolve_config_path(path).partition(":")
    spec = importlib.util.spec_from_file_location(
        f"{self.name}_config_{pathlib.Path(file).stem}", file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    config = module.get_config(*([arg] if sep else []))
    if not isinstance(config, ml_collections.ConfigDict):
      raise TypeError(f"{path}: get_config() returned "
                      f"{type(config).__name__}, expected a ConfigDict")
    if self._check_argv:
      self._check_overrides(config)
    if self._lock_config:
      config.lock()
    return config


def define_config_flag(name: str = "config", default: str | None = None,
                       flag_values: flags.FlagValues = flags.FLAGS,
                       sys_argv: Sequence[str] | None = None
                       ) -> flags.FlagHolder:
  """An absl config-file flag (locked config) with packaged-name resolution."""
  holder = config_flags.DEFINE_config_file(
      name, default, "config: a packaged name (e.g. dual_fixed.py:quick, one "
      f"of {available_configs()}) or a path to a config file.",
      flag_values=flag_values, lock_config=True,
      sys_argv=None if sys_argv is None else list(sys_argv))
  flag_values[name].parser = _ResolvingParser(
      name=name, lock_config=True, check_argv=True, argv=sys_argv)
  return holder


def load_config(spec: str) -> ml_collections.ConfigDict:
  """'dual_fixed.py:quick' -> the locked ConfigDict (no command line)."""
  return _ResolvingParser(name="config", lock_config=True).parse(spec)


def base_config(
    task: str,
    *,
    manifold_dim: int,
    feature_dim: int,
    arg: str | None = None,
    n: int | None = None,
) -> ml_collections.ConfigDict:
  """The layout every packaged config shares; ``arg`` 'quick' or None.

  Layout: ``task``, ``seed``; ``data`` (num_samples, mode, tol, chunk_size, limit_margin:
  passed to jaxconn.data.ensure_dataset); ``data_dir`` (datasets go to
  <data_dir>/data; '' = the run's workdir: set it to share them);
  ``labels`` (overrides of jaxconn.labels.default_label_config());
  ``model`` (hidden, feature_dim, proj_hidden, proj_dim); ``train`` (epochs,
  batch_size, lr, tau, sigma, reproject, scale_weights [None = uniform],
  checkpoint_every, log_every, resume); ``eval`` (num_points, multiscale_plot);
  ``meta`` (dof, manifold_dim, variant: documentation and tests only).

  Full variant, the paper's settings (Sec. V): 50,000 samples; UMAP
  n_neighbors (3, 5, 10, 20, 50) x min_dist (0.1, 0.2) = 10 scales with
  n_components = manifold dim; HDBSCAN min_cluster_size 20, min_samples 10;
  a 4-layer 256-wide encoder (~600 KB exported); Adam 1e-4, batch 1024, 5,000
  epochs, tau 0.07, sigma 0.1. Expected: the features keep the pseudo-label
  clusters apart -- summary.json's knn_agreement_feature (share of points
  whose nearest feature-space neighbour has the same label) close to 1 at
  the coarse scales and above knn_agreement_joint.

  ``:quick`` variant, a CPU smoke run (~10 s of training; 1-2 minutes with
  data and labels): 3,000 samples, n_neighbors
  (10, 30) x min_dist (0.1, 0.2) = 4 scales, 40 epochs, batch 256, lr 1e-3.
  Expected: the loss falls over the 40 epochs. ``n`` (dof) is recorded in
  ``meta`` for documentation and tests; the dataset defines it.
  """
  if arg not in (None, "", "quick"):
    raise ValueError(f"unknown variant {arg!r} for config {task!r}: use "
                     f"'{task}.py' or '{task}.py:quick'")
  quick = arg == "quick"
  config = ml_collections.ConfigDict()
  config.task = task
  config.seed = 0
  config.data = ml_collections.ConfigDict(dict(
      num_samples=3_000 if quick else 50_000, mode="ik", tol=1e-4,
      chunk_size=2048, limit_margin=1e-3))
  config.data_dir = ""  # '' -> the run's workdir
  config.labels = ml_collections.ConfigDict(dict(
      n_neighbors=(10, 30) if quick else (3, 5, 10, 20, 50),
      min_dist=(0.1, 0.2),
      n_components=manifold_dim,
      min_cluster_size=20,
      min_samples=10,
  ))
  config.model = ml_collections.ConfigDict(dict(
      hidden=(256, 256, 256), feature_dim=feature_dim,
      proj_hidden=feature_dim, proj_dim=manifold_dim))
  config.train = ml_collections.ConfigDict(dict(
      epochs=40 if quick else 5_000,
      batch_size=256 if quick else 1024,
      lr=1e-3 if quick else 1e-4,
      tau=0.07,
      sigma=0.1,
      reproject=False,
      scale_weights=ml_collections.config_dict.placeholder(tuple),
      checkpoint_every=10 if quick else 250,
      log_every=1 if quick else 10,
      resume=True,
  ))
  config.eval = ml_collections.ConfigDict(dict(
      num_points=2_000 if quick else 5_000, multiscale_plot=""))
  config.meta = ml_collections.ConfigDict(dict(
      dof=n or 0, manifold_dim=manifold_dim, variant=arg or ""))
  return config
