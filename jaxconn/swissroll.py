"""The paper's Fig. 3 toy: a Swiss roll with a narrow passage and a detached part.

The surface is the roll p(t, h) = (t cos t, h, t sin t), sampled uniformly by
area on three pieces of the (t, h) parameter rectangle:

  region 0  left lobe   t in [1.5 pi, 2.6 pi],  h in [0, 21]
  region 1  passage     t in (2.6 pi, 2.8 pi),  h in [9, 12]   (1/7 the height)
  region 2  right lobe  t in [2.8 pi, 3.9 pi],  h in [0, 21]
  region 3  detached    t in [4.05 pi, 4.6 pi], h in [0, 21]

Regions 0-2 form one connected component (id 0): the passage is narrow but
continuous, so it is connected; planners rarely sample it, which is why the
finer pseudo-label scales are expected to cut it (the paper treats such
passages as "effectively disconnected", Sec. IV). Region 3 is a separate
component (id 1): a gap of about 6 units of arc length (about 7 point
spacings at N = 3000) separates it from region 2 along the roll, and the roll's
wraps are 2 pi apart. ``component`` is the topological truth; ``region`` lets
a caller score the passage separately.

Like a robot dataset the points carry a null-space basis: an orthonormal
basis of the surface's tangent plane, so null-space augmentation
(x + N eps) moves along the surface to first order.
"""

from __future__ import annotations

import os

import numpy as np

from jaxconn._io import atomic_write
from jaxconn.labels import LabelSet

__all__ = ["component_recovery", "make_dataset", "plot_multiscale",
           "surface_point"]

_PI = np.pi
_H = 21.0
# (t_lo, t_hi, h_lo, h_hi) of regions 0..3.
_REGIONS = np.array([
    [1.5 * _PI, 2.6 * _PI, 0.0, _H],
    [2.6 * _PI, 2.8 * _PI, 9.0, 12.0],
    [2.8 * _PI, 3.9 * _PI, 0.0, _H],
    [4.05 * _PI, 4.6 * _PI, 0.0, _H],
])
_REGION_COMPONENT = np.array([0, 0, 0, 1], np.int32)
_T_MIN, _T_MAX = 1.5 * _PI, 4.6 * _PI


def surface_point(t: np.ndarray, h: np.ndarray) -> np.ndarray:
  """Roll parameterisation: (...,) t, (...,) h -> (..., 3) points."""
  t = np.asarray(t, np.float64)
  return np.stack([t * np.cos(t), np.broadcast_to(h, t.shape), t * np.sin(t)],
                  axis=-1)


def _region_of(t: np.ndarray, h: np.ndarray) -> np.ndarray:
  """Region id of each (t, h), -1 outside the domain: (M,), (M,) -> (M,)."""
  r = np.full(t.shape, -1, np.int32)
  for i, (t0, t1, h0, h1) in enumerate(_REGIONS):
    r[(t >= t0) & (t <= t1) & (h >= h0) & (h <= h1) & (r < 0)] = i
  return r


def make_dataset(n: int = 5000, seed: int = 0) -> dict[str, np.ndarray]:
  """Samples the modified Swiss roll uniformly by area.

  Args:
    n: number of points.
    seed: NumPy seed; the same (n, seed) gives the same arrays.

  Returns:
    dict with
      q: (n, 3) float32 points.
      nullspace: (n, 3, 2) float32 orthonormal tangent basis at each point
        (columns: unit d/dt, unit d/dh).
      component: (n,) int32 connected component (0 = main roll including the
        passage, 1 = detached part).
      region: (n,) int32 region id 0..3 (see the module docstring).
      t, h: (n,) float32 surface parameters.
  """
  if n < 1:
    raise ValueError(f"n must be >= 1, got {n}")
  rng = np.random.default_rng(seed)
  ts, hs, rs = [], [], []
  have = 0
  # Area element |dp/dt x dp/dh| = sqrt(1 + t^2): rejection-sample t by it.
  w_max = np.sqrt(1.0 + _T_MAX ** 2)
  while have < n:
    m = 4 * (n - have) + 64
    t = rng.uniform(_T_MIN, _T_MAX, m)
    h = rng.uniform(0.0, _H, m)
    keep = rng.uniform(0.0, w_max, m) < np.sqrt(1.0 + t ** 2)
    r = _region_of(t, h)
    keep &= r >= 0
    ts.append(t[keep]), hs.append(h[keep]), rs.append(r[keep])
    have += int(keep.sum())
  t = np.concatenate(ts)[:n]
  h = np.concatenate(hs)[:n]
  region = np.concatenate(rs)[:n]
  q = surface_point(t, h)
  dt = np.stack([np.cos(t) - t * np.sin(t), np.zeros_like(t),
                 np.sin(t) + t * np.cos(t)], axis=-1)
  dt /= np.linalg.norm(dt, axis=-1, keepdims=True)
  dh = np.broadcast_to(np.array([0.0, 1.0, 0.0]), dt.shape)
  nullspace = np.stack([dt, dh], axis=-1)
  return dict(q=q.astype(np.float32), nullspace=nullspace.astype(np.float32),
              component=_REGION_COMPONENT[region], region=region,
              t=t.astype(np.float32), h=h.astype(np.float32))


def component_recovery(labelset: LabelSet,
                       component: np.ndarray) -> list[float]:
  """Adjusted Rand index per scale, pseudo-labels vs true components.

  All points count; HDBSCAN noise (-1) is one more cluster, so noise lowers
  the score.

  Args:
    labelset: K scales of (N,) labels.
    component: (N,) true component ids.

  Returns:
    K floats in [-0.5, 1], 1 = the components exactly.
  """
  from sklearn.metrics import adjusted_rand_score  # pylint: disable=g-import-not-at-top
  component = np.asarray(component)
  if component.shape != labelset.labels.shape[1:]:
    raise ValueError(f"component has shape {component.shape}, labels are "
                     f"{labelset.labels.shape}")
  return [float(adjusted_rand_score(component, lab))
          for lab in labelset.labels]


def _colors(labels: np.ndarray) -> np.ndarray:
  """RGBA per point: tab20 by cluster id, noise grey: (N,) -> (N, 4)."""
  from matplotlib import colormaps  # pylint: disable=g-import-not-at-top
  cmap = colormaps["tab20"]
  rgba = np.asarray(cmap(np.mod(labels, 20)))
  rgba[labels < 0] = (0.7, 0.7, 0.7, 0.5)
  return rgba


def plot_multiscale(x: np.ndarray, labelset: LabelSet, path: str | os.PathLike,
                    title: str | None = None) -> None:
  """Draws Fig. 3's layout and writes it atomically to ``path``.

  Top row: the (N, 3) data in 3-D coloured by each scale's pseudo-labels.
  Bottom row: the first two UMAP components of each scale, same colours
  (left empty when the LabelSet kept no embeddings). Noise is grey.

  Args:
    x: (N, 3) points.
    labelset: K scales of labels (and embeddings) for x.
    path: output image; the format follows its extension (.png, .pdf, ...).
    title: optional figure title.
  """
  import matplotlib  # pylint: disable=g-import-not-at-top
  matplotlib.use("Agg")
  from matplotlib import pyplot as plt  # pylint: disable=g-import-not-at-top
  x = np.asarray(x)
  if x.ndim != 2 or x.shape[1] != 3 or len(x) != labelset.labels.shape[1]:
    raise ValueError(f"x must be (N, 3) with N = {labelset.labels.shape[1]}, "
                     f"got {x.shape}")
  k = len(labelset.scales)
  fig = plt.figure(figsize=(2.4 * k, 5.0))
  for i, ((nn, md), lab) in enumerate(zip(labelset.scales, labelset.labels)):
    c = _colors(lab)
    n_cl = int(lab.max()) + 1
    ax = fig.add_subplot(2, k, i + 1, projection="3d")
    ax.scatter(x[:, 0], x[:, 2], x[:, 1], c=c, s=1, linewidths=0)
    ax.set_title(f"k={nn}, d={md:g}\n{n_cl} clusters", fontsize=8)
    ax.set_axis_off()
    ax.view_init(elev=60, azim=-65)  # looking down the roll axis: the spiral and its gaps show
    ax2 = fig.add_subplot(2, k, k + i + 1)
    if labelset.embeddings is not None:
      e = labelset.embeddings[i]
      ax2.scatter(e[:, 0], e[:, 1 if e.shape[1] > 1 else 0], c=c, s=1,
                  linewidths=0)
    ax2.set_xticks([])
    ax2.set_yticks([])
  if title:
    fig.suptitle(title)
  fig.tight_layout()
  ext = os.path.splitext(os.fspath(path))[1].lstrip(".") or "png"
  try:
    atomic_write(path, lambda f: fig.savefig(f, format=ext, dpi=150), mode="wb")
  finally:
    plt.close(fig)
