"""``mujoco.mjx``, imported without its optional-backend notice.

mujoco-mjx prints "Failed to import warp: ..." to stdout when the optional
NVIDIA Warp backend is not installed; jaxconn uses the JAX backend only, so
those two lines are dropped and anything else the import prints is kept.
"""

import contextlib
import io
import sys


def import_mjx():
  """-> the ``mujoco.mjx`` module."""
  if "mujoco.mjx" in sys.modules:
    return sys.modules["mujoco.mjx"]
  buf = io.StringIO()
  with contextlib.redirect_stdout(buf):
    from mujoco import mjx  # pylint: disable=g-import-not-at-top
  for line in buf.getvalue().splitlines():
    if not line.startswith(("Failed to import warp", "Failed to import mujoco_warp")):
      print(line)
  return mjx
