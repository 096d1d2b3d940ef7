"""bench/check_pairs.py against a committed benchmark record (pairs chosen by an earlier run)."""
import json
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import check_pairs as cp  # noqa: E402

RECORD = ROOT / "results" / "cpu_v2" / "fixed_orientation" / "cbirrt_joint.json"


def _trimmed(tmp_path, scenes, tamper=None):
  rec = json.loads(RECORD.read_text())
  rec["queries"] = {k: v for k, v in rec["queries"].items() if int(k) in scenes}
  if tamper is not None:
    e = rec["queries"][str(tamper)]
    e["goal_index"] = e["goal_index"] + 1
  path = tmp_path / "fixed_orientation" / "cbirrt_joint.json"
  path.parent.mkdir(parents=True, exist_ok=True)
  path.write_text(json.dumps(rec))
  return rec


def test_recorded_pairs_are_reselected_and_a_changed_one_is_named(tmp_path, capsys):
  rec = _trimmed(tmp_path, {0, 1, 2})
  res = cp.check_pairs(tmp_path, "fixed_orientation", strategies=("joint",), log=lambda *a: None)
  assert res == {"joint": {"n": 3, "same": 3, "differ": {}}}
  e = rec["queries"]["1"]
  _trimmed(tmp_path, {0, 1, 2}, tamper=1)
  assert cp.main([str(tmp_path), "fixed_orientation", "--strategy", "joint"]) == 1
  out = capsys.readouterr().out
  want = (f"2/3 scenes pick the recorded pair; differ: scene 1 "
          f"({e['start_index']}, {e['goal_index'] + 1}) -> ({e['start_index']}, {e['goal_index']})")
  assert want in out


def test_missing_records_and_models_name_the_fix(tmp_path):
  with pytest.raises(SystemExit, match="no cbirrt records of joint"):
    cp.check_pairs(tmp_path, "fixed_orientation", strategies=("joint",))
  path = tmp_path / "fixed_orientation" / "cbirrt_feature.json"
  path.parent.mkdir(parents=True)
  path.write_text(json.dumps({"format": "jaxconn-bench", "queries": {}, "settings": {"seed": 0},
                              "checkpoint": str(tmp_path / "gone" / "model.bundle")}))
  with pytest.raises(SystemExit, match="no model bundle at .*gone"):
    cp.check_pairs(tmp_path, "fixed_orientation", strategies=("feature",))
  path.write_text("{broken")
  with pytest.raises(SystemExit, match="unreadable record.*re-run the benchmark"):
    cp.check_pairs(tmp_path, "fixed_orientation", strategies=("feature",))
  path.write_text(json.dumps({"queries": {}}))  # JSON, but no benchmark's
  with pytest.raises(SystemExit, match="not a jaxconn benchmark record.*--out"):
    cp.check_pairs(tmp_path, "fixed_orientation", strategies=("feature",))
