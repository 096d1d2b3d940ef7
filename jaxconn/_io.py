"""Atomic file writes: a temporary file in the target's folder, fsync, then os.replace.

A reader sees the old file or the new one, never a torn one; a failed write leaves no
temporary file behind. The file gets the permissions a plain ``open(path, "w")`` would give it
(an existing file's mode, else 0o666 less the umask), not ``mkstemp``'s private 0o600.
"""

from __future__ import annotations

import json
import os
import pathlib
import tempfile
from collections.abc import Callable
from typing import Any


def _file_mode(path: pathlib.Path) -> int:
  """The mode open(path, "w") leaves: the existing file's, else 0o666 less the umask."""
  try:
    return path.stat().st_mode & 0o7777
  except FileNotFoundError:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def atomic_write(path: str | os.PathLike, write: Callable[[Any], None],
                 mode: str = "w") -> pathlib.Path:
  """Calls ``write(f)`` on a temporary file opened with ``mode``, then renames it to path."""
  path = pathlib.Path(path)
  path.parent.mkdir(parents=True, exist_ok=True)
  fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
  try:
    os.fchmod(fd, _file_mode(path))
    with os.fdopen(fd, mode) as f:
      write(f)
      f.flush()
      os.fsync(f.fileno())
    os.replace(tmp, path)
  except BaseException:
    pathlib.Path(tmp).unlink(missing_ok=True)
    raise
  return path


def load_record(path: pathlib.Path, fresh: dict, expect: dict, what: str,
                error: type[Exception]) -> dict:
  """A resumable JSON record: ``fresh`` if ``path`` does not exist, else the stored one.

  The stored record must carry the ``expect`` items (format, task, ...; else "is not
  <what>") and ``fresh``'s settings; every mismatch raises ``error`` naming the fix.
  """
  if not path.exists():
    return fresh
  try:
    rec = json.loads(path.read_text())
  except ValueError as e:
    raise error(f"{path}: unreadable record ({e}); delete it to re-run") from e
  if any(rec.get(k) != v for k, v in expect.items()):
    raise error(f"{path} is not {what}")
  settings = fresh["settings"]
  if "scenes" in settings and "scenes" not in rec["settings"]:
    raise error(f"{path} was made before records named their scene files (fingerprint "
                f"{settings['scenes']} now): if it was made with these scene files, add "
                f"\"scenes\": \"{settings['scenes']}\" to its settings; else use another --out "
                "(records of the v1 scenes: --scenes-path results/scenes_v1)")
  if rec["settings"] != settings:
    diff = {k: (rec["settings"].get(k), v) for k, v in settings.items()
            if rec["settings"].get(k) != v}
    hint = (" (other scene files: pass the ones it was made with, e.g. --scenes-path "
            "results/scenes_v1 for records older than the v2 scenes)") if "scenes" in diff else ""
    raise error(f"{path} was made with other settings {diff} (old, new){hint}: use another "
                "--out or delete the record to start over")
  return rec
