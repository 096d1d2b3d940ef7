"""swissroll: the modified Swiss roll of Fig. 2 (narrow passages, gaps).

Labels the 3-D Swiss roll at several UMAP + HDBSCAN scales, draws them with
``jaxconn.swissroll.plot_multiscale`` and trains a small encoder on them::

  python -m jaxconn.train --config swissroll.py

writes ``results/swissroll.png`` (``--config.eval.multiscale_plot=PATH`` moves
it; '' skips it) and prints the adjusted Rand index of each scale's labels vs
the true components; the run itself lands in ``runs/swissroll``. Expected:
about a minute on a laptop CPU (labelling dominates); the coarse scales
(large n_neighbors) recover the components (ARI close to 1), the fine scales
split them further. ``swissroll.py:quick`` does the same on 2,000 points with
3 scales and 20 epochs in well under a minute.
"""

from jaxconn import config_utils


def get_config(arg=None):
  config = config_utils.base_config(
      "swissroll", n=3, manifold_dim=2, feature_dim=16, arg=arg)
  quick = arg == "quick"
  config.data.num_samples = 2_000 if quick else 5_000
  config.data.mode = "swissroll"
  config.labels.n_neighbors = (10, 50) if quick else (5, 10, 20, 50)
  config.labels.min_dist = (0.1,) if quick else (0.1, 0.2)
  config.model.hidden = (64, 64, 64)
  config.train.epochs = 20 if quick else 100
  config.train.batch_size = 256 if quick else 512
  config.train.lr = 1e-3
  config.train.checkpoint_every = 10 if quick else 50
  config.train.log_every = 1 if quick else 5
  config.eval.multiscale_plot = "results/swissroll.png"
  return config
