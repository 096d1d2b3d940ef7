"""bench/latent_cover.py: prior tail and per-path statistics against hand-computed values."""
import pathlib
import sys

import numpy as np
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "bench"))

import latent_cover as lc  # noqa: E402


@pytest.mark.parametrize("scale", [1.0, 1.5])
def test_prior_tail_in_two_and_one_dimensions(scale):
  r = np.array([0.0, 0.5, 1.0, 2.0, 4.1])
  # |z| of a 2-D standard normal is Rayleigh: P(|z| > r) = exp(-r^2 / (2 s^2)).
  np.testing.assert_allclose(lc.prior_tail(r, 2, scale), np.exp(-r**2 / (2 * scale**2)), rtol=1e-12)
  # 1-D: P(|z| > r) = erfc(r / (s sqrt 2)).
  from math import erfc, sqrt
  np.testing.assert_allclose(lc.prior_tail(r, 1, scale), [erfc(x / (scale * sqrt(2))) for x in r],
                             rtol=1e-12)


def test_path_stats_of_a_hand_made_chart():
  # encode: the first two coordinates; decode: (z, 0) -- the third joint is lost.
  path = np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0], [0.0, 1.0, 2.0], [1.0, 0.0, 0.0]])
  enc = lambda q: q[:, :2]
  dec = lambda z: np.concatenate([z, np.zeros((len(z), 1))], 1)
  s = lc.path_stats(enc, dec, path)
  assert s["max_radius"] == 5.0 and s["max_recon"] == 2.0 and s["median_recon"] == 0.0
  assert s["p90_radius"] == pytest.approx(np.quantile([0.0, 5.0, 1.0, 1.0], 0.9))
