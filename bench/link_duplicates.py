"""Keep one copy of files that several result folders hold byte for byte; link the others.

    python bench/link_duplicates.py [FOLDER ...]     (default: results)

Benchmark runs copy scene MJCFs and earlier paths into each output folder. The device tool
carries at most 64 MiB of working tree and carries a symbolic link as a link, so duplicates are
replaced by relative symlinks to one copy. That copy is, in this order of preference: one an
existing link already points at; one git already tracks as a regular file (so that committed
files stay files and the new copies link to them); the first by path. Only files git tracks or
would track (not ignored) are considered. Run it before committing new results.
"""
from __future__ import annotations

import argparse
import collections
import hashlib
import os
import subprocess
import sys


def link_duplicates(folders=("results",), root: str | os.PathLike = ".") -> tuple[int, int]:
  """Replaces duplicates under ``folders`` (relative to the git checkout ``root``) by relative
  symlinks; returns (files linked, bytes saved)."""
  out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard",
                        "--", *folders], cwd=root, capture_output=True, check=True).stdout
  names = sorted({n for n in out.decode().split("\0") if n})
  full = {n: os.path.join(root, n) for n in names}
  staged = subprocess.run(["git", "ls-files", "-z", "--stage", "--", *folders], cwd=root,
                          capture_output=True, check=True).stdout
  tracked_files = {e.split("\t", 1)[1] for e in staged.decode().split("\0")
                   if e and not e.startswith("120000 ")}  # mode 120000: a symlink
  targets = {os.path.normpath(os.path.join(os.path.dirname(n), os.readlink(full[n])))
             for n in names if os.path.islink(full[n])}
  groups = collections.defaultdict(list)
  for n in names:
    if os.path.isfile(full[n]) and not os.path.islink(full[n]):
      with open(full[n], "rb") as f:
        groups[hashlib.sha256(f.read()).hexdigest()].append(n)
  linked = saved = 0
  for paths in groups.values():
    if len(paths) < 2:
      continue
    keep = next((p for p in paths if p in targets),
                next((p for p in paths if p in tracked_files), paths[0]))
    for p in paths:
      if p == keep:
        continue
      saved += os.path.getsize(full[p])
      linked += 1
      tmp = full[p] + ".link.tmp"
      os.symlink(os.path.relpath(keep, os.path.dirname(p)), tmp)
      os.replace(tmp, full[p])  # atomic: the file is never missing
  return linked, saved


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
  p.add_argument("folders", nargs="*", default=["results"])
  args = p.parse_args(argv)
  linked, saved = link_duplicates(args.folders)
  print(f"linked {linked} duplicate files, {saved / 1e6:.1f} MB saved")
  return 0


if __name__ == "__main__":
  sys.exit(main())
