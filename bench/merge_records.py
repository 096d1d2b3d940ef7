"""Merge benchmark runs over disjoint scene sets into one folder (one record per strategy).

    python bench/merge_records.py OUT SRC [SRC ...] [--planner cbirrt]

Each SRC is a folder that ``python -m jaxconn.bench --scene-ids ...`` wrote (its ``--out``), for
instance one process per CPU core, each planning its own scenes alone. A query's pick and search
key depend only on its scene index and strategy, never on the other scenes in the run, so the
merged record holds exactly the queries a single run over all those scenes would have planned
(with every query's time measured in its own process).

For every ``<task>/<planner>_<strategy>.json`` found, the records of all SRC (and OUT's own, if
it has one: merging is incremental) must agree on what defines a query (format, task, planner,
strategy, settings, the feature model) and on where it ran (device, host CPU model, jax, jaxlib,
mujoco, commit); a scene planned in two of them must hold the same entry. The merged record
keeps the first source's environment and lists every source's in ``merged`` (folder, scenes,
environment, its command line among them). The path files and scene MJCFs the queries name are
copied beside it (a file of the same name that differs is an error); records are written
atomically, then ``table1.md`` / ``table2.md`` and the bar chart are rebuilt for OUT.
Exit status 0, or 2 with a message that names the conflict.
"""
from __future__ import annotations

import argparse
import filecmp
import json
import pathlib
import shutil
import sys
from collections.abc import Sequence

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
  sys.path.insert(0, str(ROOT))
# pylint: disable=wrong-import-position
from jaxconn import _io, bench  # noqa: E402

# What must agree for two records' queries to belong in one record.
SAME_RECORD = ("format", "task", "planner", "strategy", "settings", "model_sha256")
SAME_HOST = ("device", "host_cpu_model", "jax", "jaxlib", "mujoco", "git_commit", "xla_flags")


class MergeError(ValueError):
  pass


def _records(folder: pathlib.Path, planner: str) -> dict[tuple[str, str], dict]:
  """{(task, strategy): record} of the benchmark records under ``folder``."""
  found = {}
  for path in sorted(folder.glob(f"*/{planner}_*.json")):
    try:
      rec = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
      raise MergeError(f"{path}: unreadable record ({e})") from e
    if not isinstance(rec, dict) or rec.get("format") != bench.FORMAT:
      continue  # not a benchmark record (e.g. a summary written beside them)
    found[(rec["task"], rec["strategy"])] = rec
  return found


def _copy(src_root: pathlib.Path, rel: str, dst_root: pathlib.Path) -> None:
  src, dst = src_root / rel, dst_root / rel
  if not src.is_file():
    raise MergeError(f"{src} is named by a record but missing")
  if dst.exists():
    if not filecmp.cmp(src, dst, shallow=False):
      raise MergeError(f"{dst} exists and differs from {src}: merge into an empty folder")
    return
  with open(src, "rb") as f:
    _io.atomic_write(dst, lambda out: shutil.copyfileobj(f, out), mode="wb")


def _includes(xml: pathlib.Path) -> list[str]:
  """The shared base files a per-scene MJCF includes (file names beside it)."""
  import xml.etree.ElementTree as ET
  try:
    return [e.get("file") for e in ET.parse(xml).getroot().iter("include") if e.get("file")]
  except (OSError, ET.ParseError) as e:
    raise MergeError(f"{xml}: unreadable scene MJCF ({e})") from e


def merge(out: str | pathlib.Path, sources: Sequence[str | pathlib.Path],
          planner: str = "cbirrt", log=print) -> list[pathlib.Path]:
  """-> the merged record paths under ``out`` (see the module docstring)."""
  out = pathlib.Path(out)
  srcs = [pathlib.Path(s) for s in sources]
  for s in srcs:
    if not s.is_dir():
      raise MergeError(f"{s} is not a folder (give the benchmark's --out folders)")
    if s.resolve() == out.resolve():
      raise MergeError(f"{s} is the output folder: OUT's own records are merged anyway")
  groups: dict[tuple[str, str], list[tuple[pathlib.Path, dict]]] = {}
  for root in ([out] if out.is_dir() else []) + srcs:
    for key, rec in _records(root, planner).items():
      groups.setdefault(key, []).append((root, rec))
  if not any(root != out for g in groups.values() for root, _ in g):
    raise MergeError(f"no {planner} records under {', '.join(map(str, srcs))}")
  written = []
  for (task, strategy), recs in sorted(groups.items()):
    first_root, first = recs[0]
    env0 = first.get("environment", {})
    merged = {k: v for k, v in first.items() if k not in ("queries", "merged")}
    merged["queries"], merged["merged"] = {}, []
    for root, rec in recs:
      for k in SAME_RECORD:
        if rec.get(k) != first.get(k):
          raise MergeError(f"{task} {strategy}: {root} and {first_root} differ in {k!r} "
                           f"({rec.get(k)!r} vs {first.get(k)!r}): not the same benchmark")
      env = rec.get("environment", {})
      for k in SAME_HOST:
        if env.get(k) != env0.get(k):
          raise MergeError(f"{task} {strategy}: {root} ran with {k} {env.get(k)!r}, {first_root} "
                           f"with {env0.get(k)!r}: records of one table come from one setup")
      # OUT's own record carries its sources already; a source folder is one source
      for run in rec["merged"] if "merged" in rec else [
          {"from": str(root), "scenes": sorted(map(int, rec["queries"])), "environment": env}]:
        if run not in merged["merged"]:  # a source merged before is listed once
          merged["merged"].append(run)
      for sid, entry in rec["queries"].items():
        have = merged["queries"].get(sid)
        if have is not None and have != entry:
          raise MergeError(f"{task} {strategy}: scene {sid} is in more than one source with "
                           f"different results ({root}): merge disjoint runs")
        merged["queries"][sid] = entry
        if root == out:
          continue
        for rel in (entry.get("waypoints"), entry.get("scene_xml")):
          if rel:
            _copy(root, rel, out)
        if entry.get("scene_xml"):
          xml_dir = pathlib.PurePosixPath(entry["scene_xml"]).parent
          for inc in _includes(root / entry["scene_xml"]):
            _copy(root, str(xml_dir / inc), out)
    merged["queries"] = dict(sorted(merged["queries"].items(), key=lambda kv: int(kv[0])))
    path = bench.record_path(out, task, planner, strategy)
    bench._write_json(path, merged)
    written.append(path)
    log(f"[merge] {path}: {len(merged['queries'])} scenes from {len(merged['merged'])} run(s)")
  return written


def main(argv: Sequence[str] | None = None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("out", help="the folder to merge into (created; its own records are kept)")
  p.add_argument("sources", nargs="+", help="benchmark --out folders over disjoint scenes")
  p.add_argument("--planner", default="cbirrt")
  args = p.parse_args(argv)
  try:
    merge(args.out, args.sources, args.planner)
  except MergeError as e:
    print(f"merge_records: {e}", file=sys.stderr)
    return 2
  for path in bench.write_tables(args.out, args.planner):
    print(f"[merge] wrote {path}")
  return 0


if __name__ == "__main__":
  sys.exit(main())
