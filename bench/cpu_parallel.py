"""The benchmark on many CPU cores: each query alone, one ``jaxconn.bench`` process per core.

    python bench/cpu_parallel.py --task fixed_orientation --cores 0-15 --out DIR \\
        [--strategy random,joint,feature] [--scenes 100] [-- ARGS for jaxconn.bench]

Process k (pinned to the k-th core given) plans scenes k, k + P, k + 2P, ... (P processes;
interleaved, so the hard scenes spread) for every strategy, each query alone
(``--batch-queries 1``: one compilation per process), into ``DIR/parts/p<k>``; then the parts
are merged into ``DIR`` (``bench/merge_records.py``: the same records, picks and searches as
one process planning every scene, since a query's pick and key depend on its scene index
alone) and the tables are written. Each process has its core to itself, not the machine: on the
lent 16-vCPU Xeon a search took 2.11x its time alone with 16 processes running
(results/cpu_xeon16_fo), so with a wall-clock limit give fewer processes than cores where each
query's speed matters. Run it again to resume (each part resumes its record).
Logs: ``DIR/parts/p<k>.log``; a line every ``--report-s`` seconds counts the finished queries.

``JAX_PLATFORMS`` defaults to ``cpu`` for the children (a GPU host's processes stay off its
GPU); ``XLA_FLAGS`` and the rest of the environment pass through, and end up in the records.
"""
from __future__ import annotations

import argparse
import json
import os
import pathlib
import subprocess
import sys
import time
from collections.abc import Sequence

ROOT = pathlib.Path(__file__).resolve().parents[1]
for _p in (ROOT, ROOT / "bench"):  # jaxconn, and merge_records beside this file
  if str(_p) not in sys.path:
    sys.path.insert(0, str(_p))
# pylint: disable=wrong-import-position
from jaxconn import bench  # noqa: E402

import merge_records  # noqa: E402


def split(num_scenes: int, procs: int) -> list[list[int]]:
  """Scenes 0..num-1 over ``procs`` processes, interleaved; no empty part."""
  parts = [list(range(k, num_scenes, procs)) for k in range(min(procs, num_scenes))]
  return [p for p in parts if p]


def _done(folder: pathlib.Path) -> int:
  n = 0
  for path in folder.glob("p*/*/*.json"):  # parts/p<k>/<task>/<planner>_<strategy>.json
    try:
      n += len(json.loads(path.read_text()).get("queries", {}))
    except (OSError, ValueError):
      pass  # being replaced (atomic writes): counted at the next report
  return n


def main(argv: Sequence[str] | None = None) -> int:
  argv = list(sys.argv[1:] if argv is None else argv)
  extra = argv[argv.index("--") + 1:] if "--" in argv else []
  argv = argv[:argv.index("--")] if "--" in argv else argv
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("--task", required=True, help="one task")
  p.add_argument("--strategy", default=",".join(bench.STRATEGIES))
  p.add_argument("--scenes", type=bench.positive(int), default=100, help="the first N scenes")
  p.add_argument("--cores", type=bench.index_list("core"), required=True,
                 help="CPU cores to use, one process each (e.g. 0-15)")
  p.add_argument("--out", required=True)
  p.add_argument("--report-s", type=bench.positive(float), default=30.0)
  args = p.parse_args(argv)
  usable = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
  if usable is not None and (bad := sorted(set(args.cores) - usable)):
    p.error(f"--cores {bad} are not usable here (usable: {sorted(usable)})")
  for flag in ("--scene-ids", "--scenes", "--batch-queries", "--batch-scenes", "--out",
               "--task", "--strategy"):
    if flag in extra:
      p.error(f"{flag} is this script's to set (it splits the scenes); drop it after --")
  out = pathlib.Path(args.out)
  parts = split(args.scenes, len(args.cores))
  total = args.scenes * len(bench._csv(args.strategy, bench.STRATEGIES, "strategy"))
  env = {**os.environ, "JAX_PLATFORMS": os.environ.get("JAX_PLATFORMS", "cpu"),
         "PYTHONUNBUFFERED": "1"}
  (out / "parts").mkdir(parents=True, exist_ok=True)
  procs = []
  for k, (core, ids) in enumerate(zip(args.cores, parts)):
    cmd = [sys.executable, "-m", "jaxconn.bench", "--task", args.task, "--strategy",
           args.strategy, "--scene-ids", ",".join(map(str, ids)), "--batch-queries", "1",
           "--no-progress", "--out", str(out / "parts" / f"p{k}"), *extra]
    log = open(out / "parts" / f"p{k}.log", "a")
    pin = (lambda c=core: os.sched_setaffinity(0, {c})) if usable is not None else None
    procs.append((subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env,
                                   cwd=ROOT, preexec_fn=pin), log, k))
  print(f"[cpu_parallel] {args.task}: {total} queries on {len(procs)} processes "
        f"(cores {','.join(map(str, args.cores[:len(procs)]))}), logs in {out / 'parts'}",
        flush=True)
  start, last = time.monotonic(), 0.0
  while any(pr.poll() is None for pr, _, _ in procs):
    time.sleep(1.0)
    if time.monotonic() - last >= args.report_s:
      last = time.monotonic()
      running = sum(pr.poll() is None for pr, _, _ in procs)
      print(f"[cpu_parallel] {time.monotonic() - start:.0f} s: {_done(out / 'parts')} of "
            f"{total} queries done, {running} processes running", flush=True)
  failed = []
  for pr, log, k in procs:
    log.close()
    if pr.returncode:
      failed.append(k)
  if failed:
    print(f"[cpu_parallel] processes {failed} failed (see their logs: "
          f"{', '.join(str(out / 'parts' / f'p{k}.log') for k in failed)}); run again to resume",
          file=sys.stderr)
    return 1
  print(f"[cpu_parallel] all {len(procs)} processes done in {time.monotonic() - start:.0f} s "
        f"({_done(out / 'parts')} of {total} queries); merging", flush=True)
  try:
    merge_records.merge(out, [out / "parts" / f"p{k}" for _, _, k in procs])
  except merge_records.MergeError as e:
    print(f"cpu_parallel: {e}", file=sys.stderr)
    return 2
  for path in bench.write_tables(out):
    print(f"[cpu_parallel] wrote {path}")
  return 0


if __name__ == "__main__":
  sys.exit(main())
