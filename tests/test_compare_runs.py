"""bench/compare_runs.py: two benchmark runs compared query by query, on hand-built records."""
import json
import pathlib
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import compare_runs  # noqa: E402

from jaxconn import _io, bench  # noqa: E402

PATH = np.linspace(0.0, 1.0, 21, dtype=np.float32)[:, None] * np.ones((1, 7), np.float32)


def _entry(out, scene, pair, status, iterations, steps, time_s=None, path=None):
  e = {"scene": scene, "start_index": pair[0], "goal_index": pair[1], "status": status,
       "success": status == "SOLVED", "iterations": iterations, "steps": steps,
       "time_s": time_s, "path_length": 1.0 if path is not None else None, "check": None,
       "waypoints": None}
  if path is not None:
    rel = pathlib.Path("triple") / "paths" / f"cbirrt_joint_{scene}.npz"
    _io.atomic_write(out / rel, lambda f: _io.save_waypoints(f, path), mode="wb")
    e["waypoints"] = str(rel)
  return e


def _write(out, entries, env):
  rec = {"format": bench.FORMAT, "version": bench.VERSION, "task": "triple", "planner": "cbirrt",
         "strategy": "joint", "environment": env,
         "settings": {"time_limit": 100.0, "planner_config": {"step": 0.1}},
         "queries": {str(e["scene"]): e for e in entries}}
  bench._write_json(bench.record_path(out, "triple", "cbirrt", "joint"), rec)


@pytest.fixture
def runs(tmp_path):
  a, b = tmp_path / "a", tmp_path / "b"
  nudged = PATH.copy()
  nudged[10, 3] += np.float32(2.0 ** -10)  # 0.5 + 2^-10: exact in float32
  _write(a, [_entry(a, 0, (1, 2), "SOLVED", 40, 400, 1.0, PATH),
             _entry(a, 1, (0, 0), "SOLVED", 50, 500, 2.0, PATH),
             _entry(a, 2, (3, 4), "SOLVED", 10, 100, 1.0, PATH),
             _entry(a, 3, (1, 1), "TIMEOUT", 500, 5000),
             _entry(a, 4, (2, 2), "SOLVED", 70, 700, 3.0, PATH),
             _entry(a, 5, (5, 5), "TIMEOUT", 900, 9000),
             _entry(a, 6, (0, 1), "SOLVED", 5, 50, 0.5, PATH)],
         {"device": "cpu: cpu x1", "host_cpu_model": "CPU A", "git_commit": "abc1234"})
  _write(b, [_entry(b, 0, (1, 2), "SOLVED", 40, 400, 2.0, PATH),
             _entry(b, 1, (0, 0), "SOLVED", 50, 500, 3.0, nudged),
             _entry(b, 2, (3, 5), "SOLVED", 10, 100, 1.0, PATH),
             _entry(b, 3, (1, 1), "SOLVED", 800, 8000, 90.0, PATH),
             _entry(b, 4, (2, 2), "SOLVED", 71, 700, 3.0, PATH),
             _entry(b, 5, (5, 5), "TIMEOUT", 900, 9000)],  # scene 6: A only
         {"device": "cpu: cpu x1", "host_cpu_model": "CPU B", "git_commit": "abc1234",
          "xla_flags": "--xla_cpu_max_isa=AVX2"})
  return a, b


def test_verdicts_counts_and_time_ratios_by_hand(runs):
  a, b = runs
  r = compare_runs.compare(a, b, "triple", strategies=("joint",))
  assert r["queries"]["joint"] == {"0": "identical", "1": "rounding", "2": "pair", "3": "cut",
                                   "4": "diverged", "5": "identical"}
  st = r["strategies"]["joint"]
  assert (st["scenes"], st["identical"], st["rounding"], st["pair"], st["cut"],
          st["diverged"]) == (6, 2, 1, 1, 1, 1)
  assert (st["solved_a"], st["solved_b"]) == (4, 5)
  assert st["max_rounding"] == 2.0 ** -10
  # the same solved searches: scene 0 (2.0 / 1.0) and scene 1 (3.0 / 2.0)
  assert st["time_ratio_median"] == pytest.approx(1.75) and st["time_ratio_n"] == 2
  assert st["time_ratio_range"] == pytest.approx([1.5, 2.0])
  assert r["settings_differ"] == {"joint": []}


def test_cli_prints_the_table_writes_json_and_exits_by_agreement(runs, tmp_path, capsys):
  a, b = runs
  assert compare_runs.main([str(a), str(b), "triple", "--strategy", "joint",
                            "--json", str(tmp_path / "c.json")]) == 1
  text = capsys.readouterr().out
  assert "| Joint-Space | 6 | 2 | 1 (9.8e-04 rad) | 1 | 1 | 1 | 4 / 5 | 1.75x (1.50-2.00, 2) |" \
      in text
  assert "CPU B, abc1234, XLA_FLAGS=--xla_cpu_max_isa=AVX2" in text
  assert json.loads((tmp_path / "c.json").read_text())["queries"]["joint"]["3"] == "cut"
  # a run against itself: every query the same search
  assert compare_runs.main([str(a), str(a), "triple", "--strategy", "joint"]) == 0


def test_bad_folders_name_the_problem(runs, tmp_path):
  a, _ = runs
  with pytest.raises(SystemExit, match="no cbirrt records of joint under"):
    compare_runs.main([str(a), str(tmp_path / "nothing"), "triple", "--strategy", "joint"])
  with pytest.raises(SystemExit, match="no cbirrt record of the same strategy"):
    compare_runs.main([str(a), str(_only(tmp_path, "random")), "triple"])
  with pytest.raises(SystemExit):  # an unknown strategy is a usage error
    compare_runs.main([str(a), str(a), "triple", "--strategy", "best"])


def _only(tmp_path, strategy):
  """A folder holding one record of ``strategy`` only."""
  out = tmp_path / f"only_{strategy}"
  rec = {"format": bench.FORMAT, "version": bench.VERSION, "task": "triple", "planner": "cbirrt",
         "strategy": strategy, "environment": {}, "settings": {}, "queries": {}}
  bench._write_json(bench.record_path(out, "triple", "cbirrt", strategy), rec)
  return out
