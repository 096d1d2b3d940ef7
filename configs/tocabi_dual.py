"""tocabi_dual: Tocabi's two arms carrying a tray.

n = 16 joints, manifold dim 10, feature dim 64::

  python -m jaxconn.train --config tocabi_dual.py        # paper settings
  python -m jaxconn.train --config tocabi_dual.py:quick  # CPU smoke run

Full: training ~26 h on a 2-core CPU (target: 5 min on one H100), plus data
and labels; writes a 630 KB bundle (default workdir runs/<name>). Quick:
1-2 minutes of CPU training once data and labels exist; the loss falls over
its 40 epochs. Layout, variants and expected results: config_utils.base_config.
"""

from jaxconn import config_utils


def get_config(arg=None):
  return config_utils.base_config(
      "tocabi_dual", n=16, manifold_dim=10, feature_dim=64, arg=arg)
