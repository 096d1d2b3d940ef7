"""bench/compaction.py's report: rebuilt from a results JSON (no planning here)."""

import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _run(name, widths, search, steps=2714):
  return {"search_s": search, "widths": widths, "compact_s": 40.0 if len(widths) > 1 else 0.0,
          "long_status": "BUDGET", "long_iterations": 300, "long_steps": steps,
          "ms_per_step": 1e3 * search / steps, "iterations": [300], "status": [2]}


def test_markdown_only_rebuilds_the_report(tmp_path):
  result = {"task": "dual_fixed", "batch": 8, "long_row": 2, "long": 300, "short": 10,
            "every": 32, "device": "cpu: cpu", "setup_s": 70.0, "setup_alone_s": 80.0,
            "same_results": True, "same_long_row_alone": False,
            "full": _run("full", [8], 60.0), "compacted": _run("compacted", [8, 2], 20.0),
            "alone": _run("alone", [1], 10.0),
            "environment": {"jax": "0.10.2", "git_commit": "abc1234"},
            "command": "python bench/compaction.py"}
  path = tmp_path / "compaction_cpu.json"
  path.write_text(json.dumps(result))
  subprocess.run([sys.executable, str(ROOT / "bench" / "compaction.py"), "--markdown-only",
                  str(path)], check=True)
  text = path.with_suffix(".md").read_text()
  assert "| compacted | 8 -> 2 | 20.00 | BUDGET | 300 | 2714 | 7.4 | 40.0 |" in text
  assert "**3.00x** faster; the bound, the long row alone: 6.00x" in text
  assert "2.00x the row alone" in text and "the rest at width 2" in text
  assert "(status, iterations, steps, paths of every row): yes" in text
  assert "the long row alone ran the same search: no" in text
  assert "compaction stopped at width 2" in text
