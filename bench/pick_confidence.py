"""Does the model know which benchmark queries will fail? P of each chosen pair against success.

    python bench/pick_confidence.py RESULTS_DIR TASK --checkpoint RUN [--strategies joint,feature]

For every query in ``RESULTS_DIR/TASK/cbirrt_<strategy>.json`` (a ``jaxconn.bench`` record),
computes the model's connectivity ``P = exp(-||phi(qs) - phi(qg)||)`` of the pair the strategy
chose (the packaged scenes' candidates, or ``--scenes-path``), then the ROC-AUC of P for
"CBiRRT solved it" (``jaxconn.allpairs.auc``: ties count 1/2) and the solved fraction per P bin.
An AUC near 1 says the failures are queries the model already rates as poorly connected: with
Feature-Space, scenes where even the best pair has a low P. Writes
``RESULTS_DIR/TASK/pick_confidence.{json,md}`` (``--out``).
"""

from __future__ import annotations

import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "bench")]  # jaxconn from this checkout; bench/train.py

BINS = (0.0, 0.1, 0.2, 0.3, 1.0)


def pair_confidence(records: dict, scenes, model) -> dict:
  """{strategy: record} -> {strategy: {P, solved, AUC, bins}} (P of each query's chosen pair)."""
  from _analysis import record_queries
  from jaxconn import allpairs
  out = {}
  for strategy, rec in records.items():
    queries = record_queries("pick_confidence", strategy, rec, scenes)
    qs = [scenes.start_q[s][q["start_index"]] for s, q in queries]
    qg = [scenes.goal_q[s][q["goal_index"]] for s, q in queries]
    solved = [bool(q["success"]) for _, q in queries]
    p = np.asarray(model.connectivity(np.stack(qs), np.stack(qg)), np.float64)
    y = np.asarray(solved)
    bins = []
    for lo, hi in zip(BINS[:-1], BINS[1:]):
      m = (p >= lo) & ((p < hi) if hi < 1.0 else (p <= hi))
      bins.append({"lo": lo, "hi": hi, "queries": int(m.sum()), "solved": int(y[m].sum())})
    out[strategy] = {
        "queries": len(queries), "solved": int(y.sum()), "auc": allpairs.auc(p, y),
        "median_p_solved": float(np.median(p[y])) if y.any() else None,
        "median_p_failed": float(np.median(p[~y])) if (~y).any() else None,
        "bins": bins, "scenes": [s for s, _ in queries], "p": p.round(6).tolist(),
        "success": y.tolist()}
  return out


def markdown(result: dict) -> str:
  lines = [f"# Connectivity of the chosen pairs against success ({result['task']})", "",
           f"`{result['command']}`; model {result['model']}. P = exp(-feature distance) of each "
           "query's chosen pair; AUC: how often a solved query's P exceeds a failed one's.", "",
           "| strategy | queries | solved | ROC-AUC of P | median P solved | median P failed | "
           + " | ".join(f"P in [{b['lo']:.1f}, {b['hi']:.1f}{']' if b['hi'] == 1.0 else ')'}"
                        for b in next(iter(result["strategies"].values()))["bins"]) + " |",
           "|---|---|---|---|---|---|" + "---|" * (len(BINS) - 1)]
  fmt = lambda x: "-" if x is None else f"{x:.3f}"
  for name, r in result["strategies"].items():
    lines.append(f"| {name} | {r['queries']} | {r['solved']} | {fmt(r['auc'])} | "
                 f"{fmt(r['median_p_solved'])} | {fmt(r['median_p_failed'])} | "
                 + " | ".join(f"{b['solved']} / {b['queries']}" for b in r["bins"]) + " |")
  lines += ["", "Bins: solved / queries whose chosen pair's P falls in the bin.", ""]
  return "\n".join(lines)


def main(argv=None) -> int:
  from _analysis import load_records, record_parser
  p = record_parser(__doc__, "joint,feature")
  p.add_argument("--checkpoint", required=True, help="run dir or model.bundle of the task's model ('{task}' is replaced)")
  args = p.parse_args(argv)
  from jaxconn import bench
  folder, records = load_records(p, args, required=True)
  bundle = bench.bundle_path(args.task, args.checkpoint)
  if not bundle.is_file():
    p.error(f"no model at {bundle}: give the task's run directory or its model.bundle")
  try:
    model = bench.load_model(args.task, bundle)
    scenes = bench.load_scenes(args.task, args.scenes_path)
  except bench.BenchError as e:
    p.error(str(e))
  from _analysis import write_analysis
  return write_analysis("pick_confidence", {"task": args.task, "model": model.header["payload_sha256"][:8],
                                            "strategies": pair_confidence(records, scenes, model)},
                        markdown, args.out or folder, argv)


if __name__ == "__main__":
  sys.exit(main())
