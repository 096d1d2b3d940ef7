"""bench/lanes.py's summary on hand-written benchmark records."""
import json
import pathlib
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import lanes  # noqa: E402


def _rec(times, iterations=10, steps=None):
  """scene -> time (None: unsolved) -> a record with those queries; ``steps``: scene ->
  (steps, winner_steps or None)."""
  qs = {str(s): {"success": t is not None, "time_s": t, "iterations": iterations,
                 "steps": 100, "batch": {"setup_s": 5.0}} for s, t in times.items()}
  for s, (total, winner) in (steps or {}).items():
    qs[str(s)]["steps"] = total
    if winner is not None:
      qs[str(s)]["winner_steps"] = winner
  return {"queries": qs}


def test_summary_by_hand():
  records = {1: _rec({0: 4.0, 1: 8.0, 2: None}, 10, {0: (300, None), 1: (500, None)}),
             8: _rec({0: 1.0, 1: None, 2: 3.0}, 40, {0: (960, 60), 2: (800, 90)})}
  s = lanes.summarize(records, "dual_fixed", "joint")
  assert s["paper_mean_s"] == pytest.approx(56.163) and s["target_s"] == pytest.approx(5.6163)
  one, eight = s["rows"]
  assert (one["lanes"], one["solved"], one["queries"]) == (1, 2, 3)
  assert one["mean_s"] == 6.0 and one["median_s"] == 6.0 and one["max_s"] == 8.0
  assert one["speedup_vs_1"] is None and one["setup_s_first"] == 5.0
  # Only scene 0 is solved by both: 4.0 / 1.0.
  assert eight["solved"] == 2 and eight["mean_s"] == 2.0 and eight["common_solved"] == 1
  assert eight["speedup_vs_1"] == 4.0 and eight["iterations_mean"] == 40
  # the chain depth: lanes=1 its steps (300, 500), lanes=8 the winners' (60, 90); scene 0: 300 / 60
  assert (one["winner_steps_mean"], one["winner_steps_median"]) == (400, 400)
  assert (eight["winner_steps_mean"], eight["depth_speedup_vs_1"]) == (75, 5.0)
  assert one["depth_speedup_vs_1"] is None
  text = lanes.markdown(s, {"device": "cpu: cpu x1", "jax": "0", "mujoco": "0",
                            "git_commit": "abc"}, "python bench/lanes.py", 12.0)
  assert "| 8 | 2 / 3 | 2.00 | 2.00 | 3.00 | 4.00x (1) | 40.00 | 75 / 75 | 5.00x |" in text
  assert "| 1 | 2 / 3 | 6.00 | 6.00 | 8.00 | - | 10.00 | 400 / 400 | - |" in text


def test_nothing_solved_and_bad_lanes(capsys):
  s = lanes.summarize({1: _rec({0: None})}, "dual", "feature")
  assert s["rows"][0]["mean_s"] is None and np.isfinite(s["target_s"])
  for bad in ("0,8", "x"):
    with pytest.raises(SystemExit):
      lanes.main(["--lanes", bad])
    assert "--lanes" in capsys.readouterr().err


_ENV = {"device": "gpu: Fake x1", "jax": "0", "mujoco": "0", "git_commit": "abc",
        "command": "bench/lanes.py --task dual_fixed --lanes 1,8"}


def test_summary_written_after_every_k(monkeypatch, tmp_path):
  """A run stopped during its second K keeps the first K's summary, marked partial."""
  ran = []

  def run_task(task, *, lanes, out, **kw):
    ran.append(lanes)
    if lanes == 8:
      raise RuntimeError("stage limit")  # the device call's timeout, as seen from here
    return {"joint": _rec({0: 4.0, 1: 8.0})}
  monkeypatch.setattr(lanes.bench, "run_task", run_task)
  monkeypatch.setattr(lanes.bench, "environment", lambda: dict(_ENV))
  with pytest.raises(RuntimeError):
    lanes.main(["--scenes", "2", "--lanes", "1,8", "--out", str(tmp_path)])
  assert ran == [1, 8]
  summary = json.loads((tmp_path / "lanes.json").read_text())
  assert [r["lanes"] for r in summary["rows"]] == [1] and summary["partial"] == "K=8 not run"
  assert "**Partial**: K=8 not run." in (tmp_path / "lanes.md").read_text()


def test_summary_only_from_partial_records(tmp_path, capsys):
  for k, times in ((1, {0: 4.0, 1: 8.0, 2: 6.0}), (8, {0: 1.0, 1: 2.0})):  # K=8 cut after 2
    rec = dict(_rec(times), format=lanes.bench.FORMAT, environment=_ENV)
    path = tmp_path / f"lanes_{k}" / "dual_fixed" / "cbirrt_joint.json"
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps(rec))
  assert lanes.main(["--scenes", "3", "--lanes", "1,8", "--out", str(tmp_path),
                     "--summary-only"]) == 0
  summary = json.loads((tmp_path / "lanes.json").read_text())
  eight = summary["rows"][1]
  assert (eight["solved"], eight["queries"], eight["speedup_vs_1"]) == (2, 2, 4.0)  # 6.0 / 1.5
  assert summary["partial"] == "K=8 has 2 of 3 queries" and summary["compile_s"] is None
  text = (tmp_path / "lanes.md").read_text()
  assert "Device gpu: Fake x1" in text and "from the records of: bench/lanes.py" in text
  with pytest.raises(SystemExit, match="no joint records"):
    lanes.main(["--lanes", "1", "--out", str(tmp_path / "empty"), "--summary-only"])
