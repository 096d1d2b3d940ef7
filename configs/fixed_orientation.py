"""fixed_orientation: one Panda carrying a cup upright.

n = 7 joints, manifold dim 5, feature dim 32::

  python -m jaxconn.train --config fixed_orientation.py        # paper settings
  python -m jaxconn.train --config fixed_orientation.py:quick  # CPU smoke run

Full: training ~26 h on a 2-core CPU (target: 5 min on one H100), plus data
and labels; writes a 573 KB bundle (default workdir runs/<name>). Quick:
1-2 minutes of CPU training once data and labels exist; the loss falls over
its 40 epochs. Layout, variants and expected results: config_utils.base_config.
"""

from jaxconn import config_utils


def get_config(arg=None):
  return config_utils.base_config(
      "fixed_orientation", n=7, manifold_dim=5, feature_dim=32, arg=arg)
