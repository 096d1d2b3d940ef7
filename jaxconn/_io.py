"""Atomic file writes: a temporary file in the target's folder, fsync, then os.replace.

A reader sees the old file or the new one, never a torn one; a failed write leaves no
temporary file behind. The file gets the permissions a plain ``open(path, "w")`` would give it
(an existing file's mode, else 0o666 less the umask), not ``mkstemp``'s private 0o600.
"""

from __future__ import annotations

import json
import os
import pathlib
import secrets
from collections.abc import Callable
from typing import Any


def _new_temp(path: pathlib.Path) -> tuple[int, pathlib.Path]:
  """A new temporary file beside ``path``, created as open() creates files: mode 0o666 less
  the umask (applied by the OS, so the process umask is never touched), not mkstemp's 0o600."""
  while True:
    tmp = path.parent / f"{path.name}.{secrets.token_hex(6)}.tmp"
    try:
      return os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0),
                     0o666), tmp
    except FileExistsError:
      continue


def atomic_write(path: str | os.PathLike, write: Callable[[Any], None],
                 mode: str = "w") -> pathlib.Path:
  """Calls ``write(f)`` on a temporary file opened with ``mode``, then renames it to path."""
  path = pathlib.Path(path)
  path.parent.mkdir(parents=True, exist_ok=True)
  fd, tmp = _new_temp(path)
  try:
    try:
      os.fchmod(fd, path.stat().st_mode & 0o7777)  # a rewrite keeps the file's mode
    except FileNotFoundError:
      pass
    with os.fdopen(fd, mode) as f:
      write(f)
      f.flush()
      os.fsync(f.fileno())
    os.replace(tmp, path)
  except BaseException:
    tmp.unlink(missing_ok=True)
    raise
  return path


def load_record(path: pathlib.Path, fresh: dict, expect: dict, what: str,
                error: type[Exception],
                adapt: Callable[[dict], dict] | None = None) -> dict:
  """A resumable JSON record: ``fresh`` if ``path`` does not exist, else the stored one.

  The stored record must carry the ``expect`` items (format, task, ...; else "is not
  <what>") and ``fresh``'s settings; every mismatch raises ``error`` naming the fix.
  ``adapt`` (stored record -> record) runs before the settings are compared: a caller
  that knows which old settings stay valid under the new ones updates them there.
  """
  if not path.exists():
    return fresh
  try:
    rec = json.loads(path.read_text())
  except ValueError as e:
    raise error(f"{path}: unreadable record ({e}); delete it to re-run") from e
  if any(rec.get(k) != v for k, v in expect.items()):
    raise error(f"{path} is not {what}")
  if adapt is not None:
    rec = adapt(rec)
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
