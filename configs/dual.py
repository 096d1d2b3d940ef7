"""dual: two Pandas carrying a tray (closed chain).

n = 14 joints, manifold dim 8, feature dim 64::

  python -m jaxconn.train --config dual.py        # paper settings
  python -m jaxconn.train --config dual.py:quick  # CPU smoke run

Full: training should take ~2.5 min on one H200 (a first-session probe gave
0.56 ms/step for dual_fixed, not recorded under results/; the target is 5 min
on an H100, not yet measured) or ~20 h on a 2-core CPU, plus
data generation and labelling; writes a 627 KB bundle (workdir runs/<name>).
Quick: ~10 s of CPU training, 1-2 minutes with data and labels; the loss falls
over its 40 epochs. Layout, variants and expected results:
jaxconn.config_utils.base_config.
"""

from jaxconn import config_utils


def get_config(arg=None):
  return config_utils.base_config(
      "dual", n=14, manifold_dim=8, feature_dim=64, arg=arg)
