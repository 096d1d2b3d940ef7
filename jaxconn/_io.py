"""Atomic file writes: a temporary file in the target's folder, fsync, then os.replace.

A reader sees the old file or the new one, never a torn one; a failed write leaves no
temporary file behind.
"""

from __future__ import annotations

import os
import pathlib
import tempfile
from collections.abc import Callable
from typing import Any


def atomic_write(path: str | os.PathLike, write: Callable[[Any], None],
                 mode: str = "w") -> pathlib.Path:
  """Calls ``write(f)`` on a temporary file opened with ``mode``, then renames it to path."""
  path = pathlib.Path(path)
  path.parent.mkdir(parents=True, exist_ok=True)
  fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
  try:
    with os.fdopen(fd, mode) as f:
      write(f)
      f.flush()
      os.fsync(f.fileno())
    os.replace(tmp, path)
  except BaseException:
    pathlib.Path(tmp).unlink(missing_ok=True)
    raise
  return path
