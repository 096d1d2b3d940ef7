"""Rewrite standalone benchmark scene MJCFs as small per-scene files that share one base.

    python bench/split_scene_xml.py [FOLDER ...]     (default: results)

Before session 16 every ``scenes_xml/<task>_<scene>.xml`` the benchmark wrote was a
standalone model: the arms, the held object, the fixed geometry and 2,301 collision pairs
(triple: 150 KB) repeated for each of 100 scenes, for the three obstacle boxes that differ.
``jaxconn.bench`` now writes ``Task.export_xml(..., shared_base=True)``: the scene's
obstacles and their pairs, including ``<task>_base-<hash>.xml`` beside it. This script
converts the files of earlier runs the same way (``jaxconn.tasks.split_scene_xml``), from
the file's own text (a model exported by an older version keeps its geometry and gets
a base of its own), and accepts a conversion only if MuJoCo compiles the new pair of files
to the original model: every ``MjModel`` array equal, the collision pairs equal as a set.
The file names stay, so the records' ``scene_xml`` entries stay valid. MuJoCo looks for an
included file beside the path it is given, not beside a link's target: a link to a file
split already stays and gets a copy of the base beside it; a link to a standalone file is
replaced by a split file. Run ``bench/link_duplicates.py`` afterwards.
"""
from __future__ import annotations

import argparse
import os
import pathlib
import re
import sys
import tempfile

import mujoco

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
from jaxconn import tasks  # noqa: E402
from jaxconn._io import atomic_write  # noqa: E402

_NAME = re.compile(r"^(?P<task>.+)_(?P<scene>\d+)\.xml$")


def split_file(path: pathlib.Path) -> bool:
  """Converts one standalone scene file in place; False if it already includes a base."""
  m = _NAME.match(path.name)
  if not m or m["task"] not in tasks.list_tasks():
    raise ValueError(f"{path}: not a benchmark scene file (<task>_<scene>.xml, task one of "
                     f"{', '.join(tasks.list_tasks())})")
  text = path.read_text(encoding="utf-8")
  if "<include" in text:  # split already (a link to a split file: its base must lie here too)
    base_name = re.search(r'<include file="([^"]+)"', text)[1]
    if not (path.parent / base_name).exists():
      base = (path.resolve().parent / base_name).read_text(encoding="utf-8")
      atomic_write(path.parent / base_name, lambda f: f.write(base))
    return False
  obstacle_geoms = tasks.get_task(m["task"]).obstacle_geoms
  base_name, base, scene = tasks.split_scene_xml(text, obstacle_geoms)
  original = mujoco.MjModel.from_xml_string(text)
  base_path = path.parent / base_name
  if not base_path.exists():
    atomic_write(base_path, lambda f: f.write(base))
  elif base_path.read_text(encoding="utf-8") != base:
    raise ValueError(f"{base_path} exists with other content: its name's hash no longer matches")
  with tempfile.NamedTemporaryFile("w", suffix=".xml", dir=path.parent, delete=False) as f:
    f.write(scene)
  try:
    bad = tasks.model_differences(original, mujoco.MjModel.from_xml_path(f.name))
    if bad:
      raise ValueError(f"{path}: the split model differs from the original in {', '.join(bad)}")
  finally:
    os.unlink(f.name)
  if path.is_symlink():
    path.unlink()
  atomic_write(path, lambda f: f.write(scene))
  return True


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
  p.add_argument("folders", nargs="*", default=["results"])
  args = p.parse_args(argv)
  files = sorted({f for d in args.folders for f in pathlib.Path(d).rglob("scenes_xml/*.xml")
                  if _NAME.match(f.name) and "_base-" not in f.name})
  before = sum(f.stat().st_size for f in files if not f.is_symlink())
  done = sum(split_file(f) for f in files)
  after = sum(f.stat().st_size for d in args.folders for f in pathlib.Path(d).rglob("scenes_xml/*.xml")
              if not f.is_symlink())
  print(f"{done} of {len(files)} scene files split; scene MJCF bytes {before / 1e6:.1f} MB -> "
        f"{after / 1e6:.1f} MB (before linking duplicates)")
  return 0


if __name__ == "__main__":
  sys.exit(main())
