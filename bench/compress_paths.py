"""Rewrite the plain .npy path files of benchmark records as compact .npz path files.

    python bench/compress_paths.py [FOLDER ...]     (default: results)

Records written before session 14 stored each solved path as a float32 ``.npy``
(about 36 KB for a thousand waypoints of 9 joints). ``jaxconn.bench`` now writes
``jaxconn._io.save_waypoints`` files (the waypoints' bit differences, deflated: a quarter of
the size, bit for bit the same waypoints). This converts every record under the folders: each
path is written as .npz, read back and compared bit for bit with the .npy, the record's
``waypoints`` entry is updated (atomic rewrite), and only when every record is done are the
converted .npy files removed (some are links into other folders, so none goes before all are
read). Run ``python bench/link_duplicates.py`` afterwards; the same path gives the same bytes.
Idempotent: records without .npy entries are left alone.
"""
from __future__ import annotations

import argparse
import json
import os
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from jaxconn import _io, bench  # noqa: E402


def compress_paths(folders=("results",)) -> tuple[int, int, int]:
  """-> (records rewritten, paths converted, bytes of .npy removed)."""
  old_files, records, converted = set(), 0, 0
  for folder in folders:
    for rec_path in sorted(pathlib.Path(folder).rglob("*.json")):
      try:
        rec = json.loads(rec_path.read_text())
      except ValueError:
        continue
      if not isinstance(rec, dict) or rec.get("format") != "jaxconn-bench":
        continue
      out = rec_path.parent.parent  # records live in <out>/<task>/
      changed = False
      for entry in rec.get("queries", {}).values():
        rel = entry.get("waypoints")
        if not rel or not rel.endswith(".npy"):
          continue
        src, dst = out / rel, out / (rel[:-4] + ".npz")
        q = np.load(src, allow_pickle=False)
        _io.atomic_write(dst, lambda f, q=q: _io.save_waypoints(f, q), mode="wb")
        back = _io.load_waypoints(dst)
        if back.shape != q.shape or not np.array_equal(back.view(np.uint32), q.view(np.uint32)):
          raise SystemExit(f"{dst}: round trip differs from {src}; nothing removed")
        entry["waypoints"] = rel[:-4] + ".npz"
        old_files.add(src)
        converted += 1
        changed = True
      if changed:
        bench._write_json(rec_path, rec)  # the benchmark's own layout
        records += 1
  removed = 0
  for f in sorted(old_files):
    removed += 0 if os.path.islink(f) else f.stat().st_size
    f.unlink()
  return records, converted, removed


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("folders", nargs="*", default=["results"])
  args = p.parse_args(argv)
  records, paths, removed = compress_paths(args.folders)
  print(f"compress_paths: {records} records rewritten, {paths} paths converted, "
        f"{removed / 1e6:.1f} MB of .npy removed")
  return 0


if __name__ == "__main__":
  sys.exit(main())
