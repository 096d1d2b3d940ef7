"""Per-scene Markdown table of one task's benchmark records (the tables in results/*/README.md).

    python bench/scene_table.py DIR TASK [--planner cbirrt] [--peer ompl] [--scenes N] [--out FILE]

Reads ``DIR/TASK/<planner>_<strategy>.json`` (``jaxconn.bench`` records; ``--peer`` adds the
records of a second planner, e.g. the OMPL peer's; columns of any planner but the first CBiRRT
are named after it, "OMPL Joint-Space", "Latent Joint-Space") and prints one row per scene: the planning
time in seconds, or the status and the iterations reached, then the chosen (start, goal)
candidate indices. **Bold** marks the only column that solved the scene. Summary rows: solved
(with the mean and standard deviation of the time over solved queries), mean path length in
joint space, the paths that passed the MuJoCo-C check, and whether Feature-Space >= Joint-Space
>= Random holds among the first planner's columns. ``--scenes N`` keeps the first N scenes.
"""
from __future__ import annotations

import argparse
import dataclasses
import math
import pathlib
import sys
from collections.abc import Sequence

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
  sys.path.insert(0, str(ROOT))
# pylint: disable=wrong-import-position
from jaxconn import bench  # noqa: E402  (numpy only; no jax at import)
from jaxconn._io import atomic_write  # noqa: E402


@dataclasses.dataclass(frozen=True)
class Columns:
  """The table's columns: ``queries`` = {column label: {scene (str): query entry}} in column
  order; ``main`` = {strategy name: column label} of the first planner's columns, the ones
  the ordering F >= J >= R is judged on."""
  queries: dict[str, dict]
  main: dict[str, str]


def load_records(folder, task: str, planners: Sequence[str] = ("cbirrt",),
                 num_scenes: int | None = None) -> Columns:
  """The records found for ``planners`` (first planner first), in strategy order."""
  folder = pathlib.Path(folder)
  cols, main = {}, {}
  for planner in planners:
    try:
      recs = bench.read_task_records(folder, task, planner, tuple(bench.STRATEGY_NAMES),
                                     missing_ok=True)
    except bench.BenchError as e:
      raise SystemExit(f"scene_table: {e}") from e
    for s, rec in recs.items():
      queries = rec["queries"]
      if num_scenes is not None:
        queries = {k: v for k, v in queries.items() if int(k) < num_scenes}
      label = column_label(planner, bench.STRATEGY_NAMES[s], first=planner == planners[0])
      cols[label] = queries
      if planner == planners[0]:
        main[bench.STRATEGY_NAMES[s]] = label
  if not cols:
    raise SystemExit(f"scene_table: no {'/'.join(planners)} records under {folder / task}; "
                     "give the folder passed to the benchmark's --out and a task it ran")
  return Columns(cols, main)


def column_label(planner: str, strategy_name: str, *, first: bool) -> str:
  """'Joint-Space' for the default planner's own columns, else 'OMPL Joint-Space', 'Latent ...'."""
  if first and planner == "cbirrt":
    return strategy_name
  return f"{bench.PLANNER_NAMES.get(planner, planner.upper())} {strategy_name}"


def ordering(solved: dict[str, int]) -> str:
  """'holds' if Feature-Space >= Joint-Space >= Random among the given counts, else the breach."""
  names = bench.STRATEGY_NAMES
  order = [names[s] for s in ("feature", "joint", "random") if names[s] in solved]
  short = {names[s]: s[0].upper() for s in names}
  breaches = [f"{short[a]} < {short[b]}" for a, b in zip(order, order[1:])
              if solved[a] < solved[b]]
  return "holds" if not breaches else ", ".join(breaches)


def scene_table(columns: Columns) -> str:
  """The Markdown table of ``load_records``' columns."""
  cols = columns.queries
  scenes = sorted({int(k) for q in cols.values() for k in q})
  lines = ["| scene | " + " | ".join(cols) + " |", "|---|" + "---|" * len(cols)]
  for i in scenes:
    solvers = [c for c, q in cols.items() if q.get(str(i), {}).get("success")]
    cells = []
    for c, q in cols.items():
      e = q.get(str(i))
      if e is None:
        cells.append("-")
        continue
      pair = f"({e.get('start_index')}, {e.get('goal_index')})"
      if e["success"]:
        t = f"{e['time_s']:.2f}"
        lone = len(solvers) == 1 and len(cols) > 1
        cells.append(f"**{t}** {pair}" if lone else f"{t} {pair}")
      elif e.get("status") == "NO_CANDIDATES":
        cells.append("no candidates")
      else:
        cells.append(f"{e['status']} ({e.get('iterations', 0):,}) {pair}")
    lines.append(f"| {i} | " + " | ".join(cells) + " |")
  solved, lengths, checks = [], [], []
  counts = {}
  for c, q in cols.items():
    st = bench._stats({"queries": q})  # pylint: disable=protected-access  (write_tables' numbers)
    counts[c] = st["success"]
    pct = 100.0 * st["success"] / st["n"] if st["n"] else 0.0
    solved.append(f"{st['success']}/{st['n']} ({pct:.0f}%)"
                  + (f", {st['mean']:.1f} ± {st['std']:.1f} s" if st["success"] else ""))
    lengths.append(f"{st['length']:.1f}" if math.isfinite(st["length"]) else "-")
    checks.append(f"{st['check_ok']}/{st['checked']}")
  lines += ["| solved | " + " | ".join(solved) + " |",
            "| mean path length (rad) | " + " | ".join(lengths) + " |",
            "| MuJoCo-C check passed | " + " | ".join(checks) + " |"]
  main = {name: counts[label] for name, label in columns.main.items()}
  if len(main) > 1:
    lines.append(f"\nF >= J >= R: {ordering(main)}.")
  return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
  p = argparse.ArgumentParser(prog="python bench/scene_table.py",
                              description=__doc__.split("\n\n")[0])
  bench.add_record_args(p, strategy=False)
  p.add_argument("--peer", default=None, help="a second planner's records, e.g. ompl")
  p.add_argument("--scenes", type=int, default=None, help="only the first N scenes")
  p.add_argument("--out", default=None, help="write the table here instead of printing it")
  args = p.parse_args(argv)
  planners = [args.planner] + ([args.peer] if args.peer else [])
  text = scene_table(load_records(args.folder, args.task, planners, args.scenes))
  if args.out:
    atomic_write(args.out, lambda f: f.write(text))
  else:
    print(text, end="")
  return 0


if __name__ == "__main__":
  sys.exit(main())
