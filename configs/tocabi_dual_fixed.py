"""tocabi_dual_fixed: Tocabi's arms carrying a tray level.

n = 16 joints, manifold dim 8, feature dim 64::

  python -m jaxconn.train --config tocabi_dual_fixed.py        # paper settings
  python -m jaxconn.train --config tocabi_dual_fixed.py:quick  # CPU smoke run

Full: training takes ~2.5 min on one GPU (dual_fixed, bench/train.py: 0.63 ms/step on an
H100, results/gpu_h100, the target being 5 min there; the full run took 140.6 s on an H200,
results/gpu_h200) or ~20 h on a 2-core CPU, plus
data generation and labelling; writes a 629 KB bundle (workdir runs/<name>).
Quick: ~10 s of CPU training, 1-2 minutes with data and labels; the loss falls
over its 40 epochs. Layout, variants and expected results:
jaxconn.config_utils.base_config.
"""

from jaxconn import config_utils


def get_config(arg=None):
  return config_utils.base_config(
      "tocabi_dual_fixed", n=16, manifold_dim=8, feature_dim=64, arg=arg)
