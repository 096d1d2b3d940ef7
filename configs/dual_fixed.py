"""dual_fixed: two Pandas carrying a tray level.

n = 14 joints, manifold dim 6, feature dim 64::

  python -m jaxconn.train --config dual_fixed.py        # paper settings
  python -m jaxconn.train --config dual_fixed.py:quick  # CPU smoke run

Full: training ~26 h on a 2-core CPU (target: 5 min on one H100), plus data
and labels; writes a 627 KB bundle (default workdir runs/<name>). Quick:
1-2 minutes of CPU training once data and labels exist; the loss falls over
its 40 epochs. Layout, variants and expected results: config_utils.base_config.
"""

from jaxconn import config_utils


def get_config(arg=None):
  return config_utils.base_config(
      "dual_fixed", n=14, manifold_dim=6, feature_dim=64, arg=arg)
