"""Multi-scale pseudo-label time: jaxconn.labels against plain per-scale UMAP.

    python bench/labels.py [--data synthetic|PATH.npz] [--num 50000]
                           [--baseline-scales all|K] [--no-write]

Both sides label the same (N, D) data at the same (n_neighbors, min_dist) grid
(the paper's default: {3, 5, 10, 20, 50} x {0.1, 0.2}, n_components = the
manifold dimension) and cluster every embedding with the same HDBSCAN
(min_cluster_size 20, min_samples 10):

  ours       ``jaxconn.labels.compute_labels`` with its defaults: one exact JAX
             k-NN graph for the largest n_neighbors, one fuzzy graph per
             n_neighbors shared by both min_dist values, a shared PCA
             initialisation, 50 layout epochs, the scales in one process per core.
  baseline   ``umap.UMAP(n_neighbors, min_dist, n_components, random_state=seed)
             .fit_transform`` per scale, one after the other (UMAP's own
             approximate graph, spectral initialisation and default epochs), as a
             user would write it.

Agreement: the adjusted Rand index between the two label vectors of each scale
(noise counted as one more cluster), so a speed-up that changed the labels shows.
``--baseline-scales K`` runs the baseline on the K largest-n_neighbors scales only
(they are the slow ones) and extrapolates its total from the time per scale of the
same n_neighbors; the default runs all of them.

Data: ``synthetic`` (default) is N points on a smooth 8-dimensional manifold in 14
dimensions with three separated pieces (the size of the paper's dual-arm data), or
a jaxconn dataset ``.npz`` (its ``q``). Writes results/labels_<platform>.json and .md.
"""

from __future__ import annotations

import argparse
import itertools
import pathlib
import sys
import time

import numpy as np
from sklearn.metrics import adjusted_rand_score

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
# pylint: disable=g-import-not-at-top,wrong-import-position
from train import environment, write_results

from jaxconn import labels as labels_lib
# pylint: enable=g-import-not-at-top,wrong-import-position

TARGET_S = 120.0  # all scales of the 50,000-sample dual dataset, 2-core CPU


def synthetic(num: int, dim: int = 14, manifold: int = 8, seed: int = 0) -> np.ndarray:
  """num points on a curved `manifold`-dim sheet in `dim`-D, in three pieces."""
  rng = np.random.default_rng(seed)
  z = rng.uniform(-1.0, 1.0, (num, manifold))
  piece = rng.integers(0, 3, num)
  z[:, 0] = z[:, 0] * 0.3 + (piece - 1) * 1.2           # gaps along the first axis
  a = rng.normal(size=(manifold, dim)) / np.sqrt(manifold)
  b = rng.normal(size=(manifold, dim))
  x = z @ a + 0.3 * np.sin(z @ b)
  return x.astype(np.float32)


def estimate_unrun(scales, measured: dict) -> float:
  """Seconds of the baseline scales not run, scaled by n_neighbors from the measured ones.

  UMAP's work per scale (graph construction and layout epochs x edges) grows about linearly
  with n_neighbors; the estimate uses the measured seconds per neighbour (which include
  numba's first-call compilation, so it errs high for the small scales).
  """
  if not measured:
    return float("nan")
  per_neighbour = np.mean([sec / k for (k, _), sec in measured.items()])
  return float(sum(per_neighbour * k for k, md in scales if (k, md) not in measured))


def _plain(x: np.ndarray, k: int, md: float, n_components: int, seed: int,
           cfg: dict) -> tuple[np.ndarray, float]:
  import umap  # pylint: disable=g-import-not-at-top
  t = time.perf_counter()
  emb = umap.UMAP(n_neighbors=k, min_dist=md, n_components=n_components,
                  random_state=seed).fit_transform(x)
  lab = labels_lib._cluster(np.asarray(emb, np.float32), cfg)  # pylint: disable=protected-access
  return lab, time.perf_counter() - t


def main():
  parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
  parser.add_argument("--data", default="synthetic")
  parser.add_argument("--num", type=int, default=50_000)
  parser.add_argument("--n-components", type=int, default=8)
  parser.add_argument("--baseline-scales", default="all")
  parser.add_argument("--seed", type=int, default=0)
  parser.add_argument("--no-write", action="store_true")
  parser.add_argument("--tag", default="", help="suffix of the results file names")
  args = parser.parse_args()
  env = environment()
  if args.data == "synthetic":
    x = synthetic(args.num, seed=args.seed)
    data_desc = f"synthetic {x.shape} (8-D manifold, 3 pieces)"
  else:
    with np.load(args.data) as z:
      x = np.asarray(z["q"], np.float32)[:args.num]
    data_desc = f"{args.data} q {x.shape}"
  cfg = labels_lib.default_label_config()
  cfg.n_components = args.n_components
  resolved = labels_lib._resolve_config(cfg, x.shape[1])  # pylint: disable=protected-access
  scales = list(itertools.product(resolved["n_neighbors"], resolved["min_dist"]))
  print(f"[labels] {data_desc}, {len(scales)} scales, load {env['load_avg_1m']:.1f}",
        flush=True)

  t0 = time.perf_counter()
  ours = labels_lib.compute_labels(x, cfg, seed=args.seed, progress=True)
  ours_s = time.perf_counter() - t0

  base_scales = scales if args.baseline_scales == "all" else sorted(
      scales, key=lambda s: -s[0])[:int(args.baseline_scales)]
  base = {}
  for k, md in base_scales:
    lab, sec = _plain(x, k, md, args.n_components, args.seed, resolved)
    base[(k, md)] = (lab, sec)
    print(f"  baseline n_neighbors={k:3d} min_dist={md:.2f}: {lab.max() + 1:4d} "
          f"clusters, {sec:6.1f} s", flush=True)
  measured = sum(s for _, s in base.values())
  extrapolated = measured + estimate_unrun(scales, {k: s for k, (_, s) in base.items()})

  rows = []
  for i, (k, md) in enumerate(scales):
    st = ours.stats[i]
    row = dict(n_neighbors=k, min_dist=md, ours_clusters=st["n_clusters"],
               ours_noise=st["noise_fraction"], ours_s=st["seconds"])
    if (k, md) in base:
      lab, sec = base[(k, md)]
      row.update(baseline_clusters=int(lab.max()) + 1,
                 baseline_noise=float(np.mean(lab < 0)), baseline_s=sec,
                 ari=float(adjusted_rand_score(lab, ours.labels[i])))
    rows.append(row)
  result = dict(benchmark="labels", data=data_desc, num=int(len(x)), dim=int(x.shape[1]),
                config={k: (list(v) if isinstance(v, tuple) else v)
                        for k, v in resolved.items()},
                ours_total_s=ours_s, baseline_measured_s=measured,
                baseline_scales_run=len(base), baseline_total_s_estimate=extrapolated,
                speedup=extrapolated / ours_s, target_s=TARGET_S,
                meets_target=bool(ours_s <= TARGET_S), scales=rows, environment=env)

  md_lines = [
      f"# Multi-scale labels ({env['platform']})", "",
      f"Command: `{env['command']}`, {env['date']}.",
      f"Device: {env['device']}, host CPU {env['cpu']} x{env['cpu_count']}; jax {env['jax']}, "
      f"numpy {env['numpy']}, Python {env['python']}; load average {env['load_avg_1m']:.1f} at "
      "the start.", "",
      f"Data: {data_desc}. Grid {len(scales)} scales, n_components {args.n_components}, "
      "HDBSCAN min_cluster_size 20, min_samples 10 on both sides.", "",
      "| n_neighbors | min_dist | ours clusters | ours noise | ours s | plain clusters | "
      "plain noise | plain s | ARI ours vs plain |", "|---|---|---|---|---|---|---|---|---|"]
  for r in rows:
    b = (f"{r['baseline_clusters']} | {r['baseline_noise']:.3f} | {r['baseline_s']:.1f} | "
         f"{r['ari']:.3f}") if "ari" in r else "- | - | - | -"
    md_lines.append(f"| {r['n_neighbors']} | {r['min_dist']} | {r['ours_clusters']} | "
                    f"{r['ours_noise']:.3f} | {r['ours_s']:.1f} | {b} |")
  md_lines += [
      "", f"- jaxconn.labels, all scales end to end (kNN graph, fuzzy graphs, layouts and "
      f"HDBSCAN, worker processes): **{ours_s:.1f} s** (target {TARGET_S:.0f} s: "
      f"{'met' if ours_s <= TARGET_S else 'NOT met'}).",
      f"- plain umap.UMAP per scale: {measured:.1f} s for {len(base)} scale(s)"
      + (f", {extrapolated:.0f} s estimated for all (unrun scales scaled by n_neighbors)"
         if len(base) < len(scales) else "")
      + f"; speed-up {extrapolated / ours_s:.1f}x.",
      "- ours' per-scale seconds run concurrently in worker processes, so they add up to "
      "more than the total; the limit here is UMAP's single-threaded SGD layout "
      "(epochs x edges of the fuzzy graph) per core.", ""]
  md = "\n".join(md_lines)
  print(md)
  if not args.no_write:
    for p in write_results(f"labels_{env['platform']}{args.tag}", result, md):
      print("wrote", p)


if __name__ == "__main__":
  main()
