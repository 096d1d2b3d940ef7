"""Atomic file writes, resumable JSON records and compact path files.

Writes go to a temporary file in the target's folder, fsync, then os.replace: a reader sees
the old file or the new one, never a torn one; a failed write leaves no temporary file behind.
The file gets the permissions a plain ``open(path, "w")`` would give it (an existing file's
mode, else 0o666 less the umask), not ``mkstemp``'s private 0o600.

Path files (``save_waypoints``): a densified path is about a thousand float32 waypoints that
change little from one to the next, so the file stores the bit patterns' differences between
consecutive waypoints (row 0: waypoint 0's bits), as uint32 in a deflated ``.npz`` with fixed
zip timestamps (the same path gives the same bytes). Lossless, about a quarter of the ``.npy``
size, and readable with NumPy alone::

    q = np.cumsum(np.load(f)["bits_delta"], axis=0, dtype=np.uint32).view(np.float32)
"""

from __future__ import annotations

import io
import json
import os
import pathlib
import secrets
import zipfile
from collections.abc import Callable
from typing import Any

import numpy as np

# Where the scene files that records made before a regeneration ran on are kept (for the
# errors that refuse a record made on other scene files).
EARLIER_SCENES = ("results/scenes_v1 for records older than the v2 scenes, results/scenes_v2 "
                  "for tocabi_dual records older than its v3 scenes")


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
            f"{EARLIER_SCENES})") if "scenes" in diff else ""
    raise error(f"{path} was made with other settings {diff} (old, new){hint}: use another "
                "--out or delete the record to start over")
  return rec


WAYPOINTS_KEY = "bits_delta"


def save_waypoints(f, q: np.ndarray) -> None:
  """Writes waypoints q (L, n) float32 to the open binary file f (see the module docstring)."""
  q = np.ascontiguousarray(q, np.float32)
  if q.ndim != 2:
    raise ValueError(f"waypoints must be (L, n), got shape {q.shape}")
  bits = q.view(np.uint32)
  delta = np.diff(bits, axis=0, prepend=np.zeros((1, q.shape[1]), np.uint32))  # wraps mod 2^32
  buf = io.BytesIO()
  np.lib.format.write_array(buf, delta, allow_pickle=False)
  info = zipfile.ZipInfo(WAYPOINTS_KEY + ".npy", date_time=(1980, 1, 1, 0, 0, 0))
  with zipfile.ZipFile(f, "w") as z:
    z.writestr(info, buf.getvalue(), compress_type=zipfile.ZIP_DEFLATED, compresslevel=9)


def load_waypoints(path: str | os.PathLike) -> np.ndarray:
  """A path file -> waypoints (L, n) float32: ``save_waypoints``' .npz, or a plain .npy."""
  path = pathlib.Path(path)
  if path.suffix == ".npy":
    return np.load(path, allow_pickle=False)
  with np.load(path, allow_pickle=False) as z:
    if WAYPOINTS_KEY not in z.files:
      raise ValueError(f"{path}: not a path file (no {WAYPOINTS_KEY!r} array)")
    delta = z[WAYPOINTS_KEY]
  return np.cumsum(delta, axis=0, dtype=np.uint32).view(np.float32)
