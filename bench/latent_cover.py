"""Where the latent planner fails and CBiRRT does not: how far out in the VAE's prior do the paths go?

    python bench/latent_cover.py DIR TASK --checkpoint RUN [--strategy random,joint,feature]
                                 [--out FILE.json]

For every query that the CBiRRT record of DIR solved, the path's waypoints are encoded with the
VAE the latent record ran with (``RUN/latent/latent.bundle``; its sha256 must be the record's)
and decoded again. Per path: the largest and the 90th-percentile latent radius |z| of its
waypoints, and the largest / median joint-space reconstruction error |decode(encode(q)) - q|.
The paths are grouped by whether the latent planner solved the same query (same pair). The
latent planner draws its random targets from N(0, s^2 I) (``sample_scale`` s of the record), so
a path through radius r needs targets out there: the report gives P(|z| > r) under that prior
(chi distribution with latent_dim degrees of freedom) beside the radii of the training data.
Writes FILE.json (default DIR/TASK/latent_cover.json) and a Markdown table beside it.
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys
from collections.abc import Callable, Sequence

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
  sys.path.insert(0, str(ROOT))
# pylint: disable=wrong-import-position
from jaxconn import _io, bench  # noqa: E402
from jaxconn import data as data_lib  # noqa: E402


def prior_tail(radius, dim: int, scale: float = 1.0) -> np.ndarray:
  """P(|z| > radius) for z ~ N(0, scale^2 I_dim)."""
  from scipy import stats
  return stats.chi2.sf((np.asarray(radius, np.float64) / scale) ** 2, dim)


def path_stats(encode: Callable, decode: Callable, path: np.ndarray) -> dict[str, float]:
  """Latent radii and reconstruction errors of one path's waypoints (L, n)."""
  z = np.asarray(encode(path), np.float64)
  r = np.linalg.norm(z, axis=-1)
  err = np.linalg.norm(np.asarray(decode(z), np.float64) - path, axis=-1)
  return {"max_radius": float(r.max()), "p90_radius": float(np.quantile(r, 0.9)),
          "max_recon": float(err.max()), "median_recon": float(np.median(err))}


def _summary(rows: list[dict], dim: int, scale: float) -> dict:
  if not rows:
    return {"paths": 0}
  a = {k: np.array([r[k] for r in rows]) for k in rows[0] if k != "scene"}
  out = {"paths": len(rows)}
  for k in ("max_radius", "p90_radius", "max_recon", "median_recon", "path_length"):
    out[f"median_{k}"] = float(np.median(a[k]))
  out["fraction_max_radius_over_3"] = float(np.mean(a["max_radius"] > 3.0))
  out["median_prior_tail_at_max_radius"] = float(np.median(prior_tail(a["max_radius"], dim, scale)))
  return out


def latent_cover(folder, task_name: str, run, strategies: Sequence[str] = bench.STRATEGIES):
  from jaxconn.latent import LatentModel
  folder, run = pathlib.Path(folder), pathlib.Path(run)
  lm = LatentModel.load(run)
  lat = bench.read_task_records(folder, task_name, "latent", strategies)
  peer = bench.read_task_records(folder, task_name, "cbirrt", strategies)
  out = {"task": task_name, "folder": str(folder), "run": str(run),
         "bundle_sha256": lm.header["payload_sha256"], "latent_dim": lm.latent_dim,
         "strategies": {}}
  data = sorted((run / "data").glob(f"{task_name}-*.npz"))
  if data:
    q = data_lib.load_dataset(data[0])["q"]  # clear error on a corrupt file
    sub = q[np.random.default_rng(0).permutation(len(q))[:5000]]
    r = np.linalg.norm(lm.encode(sub), axis=-1)
    out["dataset_radius"] = {"median": float(np.median(r)), "p99": float(np.quantile(r, 0.99)),
                             "max": float(r.max()), "samples": int(len(sub))}
  for s in strategies:
    if s not in lat or s not in peer:
      continue
    settings = lat[s]["settings"]["latent"]
    if settings["bundle_sha256"] != out["bundle_sha256"]:
      raise SystemExit(f"latent_cover: {folder}/{task_name}/latent_{s}.json ran with VAE "
                       f"{settings['bundle_sha256'][:8]}, {run}/latent has "
                       f"{out['bundle_sha256'][:8]}: pass the run the record was made with")
    scale = float(settings.get("sample_scale", 1.0))
    groups = {"latent_solved": [], "latent_failed": []}
    for key, c in sorted(peer[s]["queries"].items(), key=lambda kv: int(kv[0])):
      e = lat[s]["queries"].get(key)
      if not c["success"] or e is None:
        continue
      if (e["start_index"], e["goal_index"]) != (c["start_index"], c["goal_index"]):
        continue  # not the same pair (Feature-Space with another model)
      path = _io.load_waypoints(folder / c["waypoints"])
      row = {"scene": int(key), "path_length": float(c["path_length"]),
             **path_stats(lm.encode, lm.decode, path)}
      groups["latent_solved" if e["success"] else "latent_failed"].append(row)
    out["strategies"][s] = {"sample_scale": scale,
                            **{g: _summary(rows, lm.latent_dim, scale) for g, rows in groups.items()},
                            "failed_scenes": groups["latent_failed"]}
  return out


def markdown(rep: dict) -> str:
  lines = [f"# Latent cover of CBiRRT's paths: {rep['task']}", "",
           f"VAE `{rep['bundle_sha256'][:8]}` (latent dim {rep['latent_dim']}) of `{rep['run']}`; "
           f"records in `{rep['folder']}`; produced by `python bench/latent_cover.py`.", ""]
  if "dataset_radius" in rep:
    d = rep["dataset_radius"]
    lines += [f"Training data |z| ({d['samples']} samples): median {d['median']:.2f}, "
              f"99th percentile {d['p99']:.2f}, max {d['max']:.2f}.", ""]
  lines += ["| Strategy | Latent planner | Paths | max \\|z\\| (median) | 90% \\|z\\| (median) | "
            "P(\\|z\\| > max) under the prior | max \\|z\\| > 3 | max recon. [rad] | "
            "median recon. [rad] | CBiRRT path length |", "|" + "---|" * 10]
  for s, r in rep["strategies"].items():
    for g in ("latent_solved", "latent_failed"):
      v = r[g]
      if not v["paths"]:
        lines.append(f"| {s} | {g.split('_')[1]} | 0 | | | | | | | |")
        continue
      lines.append(
          f"| {s} | {g.split('_')[1]} | {v['paths']} | {v['median_max_radius']:.2f} | "
          f"{v['median_p90_radius']:.2f} | {v['median_prior_tail_at_max_radius']:.3f} | "
          f"{100 * v['fraction_max_radius_over_3']:.0f}% | {v['median_max_recon']:.3f} | "
          f"{v['median_median_recon']:.3f} | {v['median_path_length']:.1f} |")
  return "\n".join(lines) + "\n"


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
  p.add_argument("folder")
  p.add_argument("task")
  p.add_argument("--checkpoint", required=True, help="the run whose latent/ VAE the record used")
  p.add_argument("--strategy", default=",".join(bench.STRATEGIES))
  p.add_argument("--out", default=None)
  args = p.parse_args(argv)
  rep = latent_cover(args.folder, args.task, args.checkpoint, args.strategy.split(","))
  path = pathlib.Path(args.out or pathlib.Path(args.folder) / args.task / "latent_cover.json")
  _io.atomic_write(path, lambda f: f.write(json.dumps(rep, indent=1)))
  _io.atomic_write(path.with_suffix(".md"), lambda f: f.write(markdown(rep)))
  print(markdown(rep))
  print(f"wrote {path} and {path.with_suffix('.md')}")
  return 0


if __name__ == "__main__":
  sys.exit(main())
