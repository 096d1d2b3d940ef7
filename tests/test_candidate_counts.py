"""bench/candidate_counts.py: success against the smaller candidate set, on hand-made records."""

import json
import pathlib
import sys
import types

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import candidate_counts  # noqa: E402


def _scenes(counts):
  """Scenes with the given (start, goal) candidate counts."""
  counts = np.asarray(counts)
  k = int(counts.max())
  mask = lambda side: np.arange(k)[None, :] < counts[:, side, None]  # noqa: E731
  return types.SimpleNamespace(obstacles=np.zeros((len(counts), 3, 2, 3)), start_mask=mask(0),
                               goal_mask=mask(1), num_candidates=lambda: counts.copy())


def _record(counts, success):
  return {"queries": {str(s): {"success": ok, "num_start_candidates": int(c[0]),
                               "num_goal_candidates": int(c[1])}
                      for s, (c, ok) in enumerate(zip(counts, success))}}


COUNTS = [(2, 9), (5, 5), (12, 3), (10, 11), (20, 30)]   # smaller side 2, 5, 3, 10, 20


def test_thresholds_by_hand():
  recs = {"joint": _record(COUNTS, [False, True, False, True, True]),
          "feature": _record(COUNTS, [True, True, False, False, True])}
  out = candidate_counts.by_candidate_count(recs, _scenes(COUNTS), thresholds=(2, 4, 10, 21))
  assert out["smaller_side"] == [2, 5, 3, 10, 20]
  rows = {r["min_candidates"]: r for r in out["thresholds"]}
  assert rows[2]["scenes"] == 5 and rows[2]["solved"] == {"joint": 3, "feature": 3}
  assert rows[4]["scenes"] == 3            # scenes 1, 3, 4
  assert rows[4]["solved"] == {"joint": 3, "feature": 2}
  assert rows[4]["failed"] == {"joint": [], "feature": [3]}
  assert rows[10]["scenes"] == 2 and rows[10]["failed"]["feature"] == [3]
  assert rows[21]["scenes"] == 0 and rows[21]["solved"] == {"joint": 0, "feature": 0}
  text = candidate_counts.markdown(dict(out, task="t", command="c", strategies=recs))
  assert "| 4 | 3 | 3 (100 %) | 2 (67 %) | - | 3 |" in text


def test_only_scenes_every_record_ran_are_compared():
  recs = {"joint": _record(COUNTS, [True] * 5), "random": _record(COUNTS[:3], [False] * 3)}
  out = candidate_counts.by_candidate_count(recs, _scenes(COUNTS), thresholds=(2,))
  assert out["scenes"] == [0, 1, 2] and out["thresholds"][0]["solved"] == {"joint": 3, "random": 0}


def test_records_of_other_scenes_are_refused():
  other = [(3, 9)] + COUNTS[1:]
  with pytest.raises(SystemExit, match="scene 0's candidate sets differ"):
    candidate_counts.by_candidate_count({"joint": _record(other, [True] * 5)}, _scenes(COUNTS))
  with pytest.raises(SystemExit, match="scene 5 is not among the 5 scenes"):
    candidate_counts.by_candidate_count({"joint": _record(COUNTS + [(4, 4)], [True] * 6)},
                                        _scenes(COUNTS))


def test_cli_writes_json_and_markdown(tmp_path):
  # Joint-Space record of the packaged dual_fixed scenes' first 3 scenes, verdicts made up.
  from jaxconn import scenes as scenes_lib
  s = scenes_lib.load_scenes("dual_fixed")
  counts = s.num_candidates()[:3]
  (tmp_path / "dual_fixed").mkdir()
  (tmp_path / "dual_fixed" / "cbirrt_joint.json").write_text(
      json.dumps(_record(counts, [True, False, True])))
  assert candidate_counts.main([str(tmp_path), "dual_fixed", "--thresholds", "2,1000"]) == 0
  res = json.loads((tmp_path / "dual_fixed" / "candidate_counts.json").read_text())
  assert res["strategies"] == ["joint"] and res["thresholds"][0]["failed"]["joint"] == [1]
  assert res["thresholds"][1]["scenes"] == 0
  assert "# Success against candidate-set size (dual_fixed)" in (
      tmp_path / "dual_fixed" / "candidate_counts.md").read_text()
  with pytest.raises(SystemExit):
    candidate_counts.main([str(tmp_path), "dual_fixed", "--thresholds", "2,x"])
  # A record whose fingerprint names other scene files is refused even where the
  # candidate-set sizes agree.
  rec = dict(_record(counts, [True, False, True]), settings={"scenes": "0123abcd"})
  (tmp_path / "dual_fixed" / "cbirrt_joint.json").write_text(json.dumps(rec))
  with pytest.raises(SystemExit, match=f"ran on scenes \\['0123abcd'\\], the scenes given are "
                                       f"{s.fingerprint()}.*--scenes-path"):
    candidate_counts.main([str(tmp_path), "dual_fixed"])
  rec["settings"]["scenes"] = s.fingerprint()
  (tmp_path / "dual_fixed" / "cbirrt_joint.json").write_text(json.dumps(rec))
  assert candidate_counts.main([str(tmp_path), "dual_fixed", "--thresholds", "2"]) == 0
  with pytest.raises(SystemExit):
    candidate_counts.main([str(tmp_path), "dual_fixed", "--strategies", "feature"])
