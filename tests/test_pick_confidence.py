"""bench/pick_confidence.py: P of each record's chosen pair against success (a stand-in model)."""

import pathlib
import sys
import types

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import pick_confidence  # noqa: E402


class _Model:  # P = exp(-|qs - qg|): the stand-in's "feature distance" is the joint distance
  def connectivity(self, qa, qb):
    return np.exp(-np.linalg.norm(np.asarray(qa) - np.asarray(qb), axis=-1))


def _scenes():
  # 4 scenes, 2 start and 2 goal slots each (the second goal slot of scene 3 empty).
  start_q = np.zeros((4, 2, 1), np.float32)
  goal_q = np.array([[[0.1], [3.0]], [[0.5], [3.0]], [[2.0], [0.2]], [[1.0], [0.0]]], np.float32)
  gmask = np.ones((4, 2), bool)
  gmask[3, 1] = False
  return types.SimpleNamespace(obstacles=np.zeros((4, 3, 2, 3)), start_q=start_q,
                               start_mask=np.ones((4, 2), bool), goal_q=goal_q, goal_mask=gmask)


def _record(picks, success, goals=(2, 2, 2, 1)):
  return {"queries": {str(s): {"start_index": 0, "goal_index": g, "success": ok,
                               "num_start_candidates": 2, "num_goal_candidates": n}
                      for s, (g, ok, n) in enumerate(zip(picks, success, goals))}}


def test_auc_and_bins_by_hand():
  # Chosen pairs' distances 0.1, 3.0, 0.2, 1.0 -> P 0.905, 0.050, 0.819, 0.368; solved: the
  # first, third and fourth, so every solved P exceeds the failed one: AUC 1.
  rec = _record([0, 1, 1, 0], [True, False, True, True])
  out = pick_confidence.pair_confidence({"feature": rec}, _scenes(), _Model())["feature"]
  np.testing.assert_allclose(out["p"], np.exp(-np.array([0.1, 3.0, 0.2, 1.0])), atol=1e-6)
  assert out["auc"] == 1.0 and out["solved"] == 3 and out["queries"] == 4
  assert [(b["queries"], b["solved"]) for b in out["bins"]] == [(1, 0), (0, 0), (0, 0), (3, 3)]
  # Swap the verdicts of the best (0.905) and the worst (0.050) pair: of the 3 solved x 1
  # failed comparisons, the failed 0.905 beats all three solved: AUC 0.
  rec = _record([0, 1, 1, 0], [False, True, True, True])
  assert pick_confidence.pair_confidence({"f": rec}, _scenes(), _Model())["f"]["auc"] == 0.0
  # One class only: AUC undefined.
  rec = _record([0, 1, 1, 0], [True] * 4)
  assert pick_confidence.pair_confidence({"f": rec}, _scenes(), _Model())["f"]["auc"] is None


def test_records_of_other_scenes_are_refused():
  rec = _record([0, 1, 1, 0], [True] * 4, goals=(2, 2, 2, 2))  # scene 3 has 1 goal, not 2
  with pytest.raises(SystemExit, match="scene 3's candidate sets differ"):
    pick_confidence.pair_confidence({"joint": rec}, _scenes(), _Model())
  rec = _record([0, 1, 1, 0], [True] * 4)
  rec["queries"]["7"] = dict(rec["queries"]["0"])
  with pytest.raises(SystemExit, match="scene 7 is not among the 4 scenes"):
    pick_confidence.pair_confidence({"joint": rec}, _scenes(), _Model())
