"""How a benchmark reads the result of a child process it runs for isolation (its own XLA flags,
a fresh compilation cache, one measurement per process): the child prints one line
``RESULT <json>``; the parent takes the last such line of the child's standard output, so the
child's own logging can go to the same stream."""
from __future__ import annotations

import json

PREFIX = "RESULT "


def emit(result: dict) -> None:
  """In the child: prints ``result`` as its RESULT line."""
  print(PREFIX + json.dumps(result), flush=True)


def parse(stdout: str) -> dict | None:
  """In the parent: the last RESULT line of ``stdout``, decoded; None if there is none."""
  lines = [ln for ln in stdout.splitlines() if ln.startswith(PREFIX)]
  return json.loads(lines[-1][len(PREFIX):]) if lines else None
