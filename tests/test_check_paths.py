"""bench/check_paths.py on committed closed-chain CBiRRT paths (dual_fixed, cpu_v2), and on
copies broken in known ways: a bent waypoint, a wrong start index, a missing file."""
import json
import pathlib
import re
import shutil
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import check_paths as cp  # noqa: E402
from jaxconn import _io  # noqa: E402

SRC = ROOT / "results" / "cpu_v2"
TASK = "dual_fixed"


def _copy(tmp_path, scenes=(0, 1)):
  """The Feature-Space record trimmed to ``scenes``, with its scene MJCF and path files."""
  rec = json.loads((SRC / TASK / "cbirrt_feature.json").read_text())
  rec["queries"] = {k: v for k, v in rec["queries"].items() if int(k) in scenes}
  for e in rec["queries"].values():
    assert e["success"]  # both solved in the committed run
    for name in ("scene_xml", "waypoints"):
      (tmp_path / e[name]).parent.mkdir(parents=True, exist_ok=True)
      shutil.copy(SRC / e[name], tmp_path / e[name])
    xml = (SRC / e["scene_xml"]).read_text()
    for inc in re.findall(r'<include file="([^"]+)"', xml):  # the shared base of split scenes
      shutil.copy((SRC / e["scene_xml"]).parent / inc, (tmp_path / e["scene_xml"]).parent / inc)
  path = tmp_path / TASK / "cbirrt_feature.json"
  path.write_text(json.dumps(rec))
  return rec, path


def test_committed_paths_pass_and_broken_copies_are_named(tmp_path, capsys):
  rec, path = _copy(tmp_path)
  res = cp.check_paths(tmp_path, TASK, strategies=("feature",))
  assert res["feature"]["checked"] == 2 and res["feature"]["passed"] == 2
  assert 0 < res["feature"]["max_residual"] <= rec["settings"]["tol"]
  # Bend one waypoint of scene 1's path by 0.05 rad: off the closed-chain manifold.
  e = rec["queries"]["1"]
  q = _io.load_waypoints(tmp_path / e["waypoints"]).astype(np.float64)
  q[len(q) // 2, 2] += 0.05
  with open(tmp_path / e["waypoints"], "wb") as f:
    _io.save_waypoints(f, q.astype(np.float32))
  assert cp.main([str(tmp_path), TASK, "--strategy", "feature"]) == 1
  out = capsys.readouterr().out
  assert "dual_fixed cbirrt feature: 1/2 solved paths pass" in out
  assert "scene 1: " in out and "residual" in out.split("scene 1: ")[1]
  # Scene 0 claims another start candidate: the path no longer begins at it.
  rec["queries"]["0"]["start_index"] += 1
  path.write_text(json.dumps(rec))
  res = cp.check_paths(tmp_path, TASK, strategies=("feature",), num_scenes=1)
  assert res["feature"]["checked"] == 1
  assert any("start waypoint differs" in p for p in res["feature"]["failed"][0])
  (tmp_path / rec["queries"]["0"]["scene_xml"]).unlink()
  res = cp.check_paths(tmp_path, TASK, strategies=("feature",), num_scenes=1)
  assert any("scene_xml file" in p and "missing" in p for p in res["feature"]["failed"][0])


def test_wrong_folders_and_scenes_name_the_fix(tmp_path):
  with pytest.raises(SystemExit, match="no cbirrt records of feature"):
    cp.check_paths(tmp_path, TASK, strategies=("feature",))
  rec, path = _copy(tmp_path, scenes=(0,))
  rec["settings"]["scenes"] = "0000000000000000"
  path.write_text(json.dumps(rec))
  with pytest.raises(SystemExit, match="ran on scenes.*other candidate sets: pass the scene files they "
                     "ran on with --scenes-path"):
    cp.check_paths(tmp_path, TASK, strategies=("feature",))
  path.write_text("{broken")
  with pytest.raises(SystemExit, match="unreadable record"):
    cp.check_paths(tmp_path, TASK, strategies=("feature",))


def test_scenes_path_option(tmp_path, capsys):
  _copy(tmp_path)
  packaged = ROOT / "jaxconn" / "data_files" / "scenes" / f"{TASK}.npz"
  own = tmp_path / "my_scenes" / f"{TASK}.npz"
  own.parent.mkdir()
  shutil.copy(packaged, own)
  assert cp.main([str(tmp_path), TASK, "--strategy", "feature", "--scenes-path", str(own.parent)]) == 0
  assert "dual_fixed cbirrt feature: 2/2 solved paths pass" in capsys.readouterr().out
  with pytest.raises(SystemExit):
    cp.main([str(tmp_path), TASK, "--scenes-path", str(tmp_path / "nowhere")])
  assert "nowhere" in capsys.readouterr().err
