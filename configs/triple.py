"""triple: three Pandas carrying a chair.

n = 21 joints, manifold dim 9, feature dim 128::

  python -m jaxconn.train --config triple.py        # paper settings
  python -m jaxconn.train --config triple.py:quick  # CPU smoke run

Full: training ~26 h on a 2-core CPU (target: 5 min on one H100), plus data
and labels; writes a 752 KB bundle (default workdir runs/<name>). Quick:
1-2 minutes of CPU training once data and labels exist; the loss falls over
its 40 epochs. Layout, variants and expected results: config_utils.base_config.
"""

from jaxconn import config_utils


def get_config(arg=None):
  return config_utils.base_config(
      "triple", n=21, manifold_dim=9, feature_dim=128, arg=arg)
