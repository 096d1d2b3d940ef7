"""bench/scene_table.py on hand-written benchmark records."""
import json
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import scene_table as st  # noqa: E402


def _entry(success, time_s=None, status="SOLVED", pair=(0, 1), length=None, ok=None):
  return {"success": success, "time_s": time_s, "status": status, "iterations": 1234,
          "start_index": pair[0], "goal_index": pair[1],
          "path_length": (1.0 if success else None) if length is None else length,
          "check": None if ok is None else {"ok": ok}}


def _write(folder, planner, strategy, queries):
  path = folder / "task" / f"{planner}_{strategy}.json"
  path.parent.mkdir(parents=True, exist_ok=True)
  path.write_text(json.dumps({"format": st.bench.FORMAT,
                              "queries": {str(k): v for k, v in queries.items()}}))


def test_table_marks_lone_solvers_and_sums_up(tmp_path):
  _write(tmp_path, "cbirrt", "random", {
      0: _entry(True, 1.0, length=2.0, ok=True),
      1: _entry(False, status="FULL"),
      2: _entry(False, status="NO_CANDIDATES")})
  _write(tmp_path, "cbirrt", "joint", {
      0: _entry(True, 3.0, length=4.0, ok=True),
      1: _entry(False, status="TIMEOUT", pair=(2, 3)),
      2: _entry(False, status="NO_CANDIDATES")})
  _write(tmp_path, "cbirrt", "feature", {
      0: _entry(True, 2.0, length=3.0, ok=False),
      1: _entry(True, 4.0, length=5.0, pair=(4, 5))})
  text = st.scene_table(st.load_records(tmp_path, "task"))
  rows = text.splitlines()
  assert rows[0] == "| scene | Random | Joint-Space | Feature-Space |"
  assert rows[2] == "| 0 | 1.00 (0, 1) | 3.00 (0, 1) | 2.00 (0, 1) |"
  # scene 1: Feature-Space alone solved it -> bold; the others show status and iterations
  assert rows[3] == "| 1 | FULL (1,234) (0, 1) | TIMEOUT (1,234) (2, 3) | **4.00** (4, 5) |"
  assert rows[4] == "| 2 | no candidates | no candidates | - |"
  # time mean and (population) std over solved queries: Feature 2 and 4 -> 3.0 ± 1.0
  assert "| solved | 1/3 (33%), 1.0 ± 0.0 s | 1/3 (33%), 3.0 ± 0.0 s | 2/2 (100%), 3.0 ± 1.0 s |" in rows
  assert "| mean path length (rad) | 2.0 | 4.0 | 4.0 |" in rows
  assert "| MuJoCo-C check passed | 1/1 | 1/1 | 0/1 |" in rows
  assert rows[-1] == "F >= J >= R: holds."


def test_first_scenes_peer_and_ordering(tmp_path):
  _write(tmp_path, "cbirrt", "random", {0: _entry(True, 1.0), 1: _entry(True, 1.0),
                                        2: _entry(False, status="FULL")})
  _write(tmp_path, "cbirrt", "joint", {0: _entry(False, status="FULL"), 1: _entry(True, 2.0),
                                       2: _entry(True, 2.0)})
  _write(tmp_path, "ompl", "joint", {0: _entry(False, status="TIMEOUT")})
  cols = st.load_records(tmp_path, "task", ("cbirrt", "ompl"), num_scenes=2)
  assert list(cols.queries) == ["Random", "Joint-Space", "OMPL Joint-Space"]
  assert cols.main == {"Random": "Random", "Joint-Space": "Joint-Space"}
  assert set(cols.queries["Joint-Space"]) == {"0", "1"}
  text = st.scene_table(cols)
  assert "| 1 | 1.00 (0, 1) | 2.00 (0, 1) | - |" in text
  assert text.endswith("F >= J >= R: J < R.\n")  # 1 < 2 in the first two scenes
  assert st.ordering({"Feature-Space": 3, "Joint-Space": 4, "Random": 5}) == "F < J, J < R"


def test_latent_first_names_both_planners_and_judges_its_own_columns(tmp_path):
  _write(tmp_path, "latent", "random", {0: _entry(True, 1.0), 1: _entry(False, status="TIMEOUT")})
  _write(tmp_path, "latent", "joint", {0: _entry(True, 2.0), 1: _entry(True, 2.0)})
  _write(tmp_path, "cbirrt", "random", {0: _entry(True, 1.0), 1: _entry(True, 1.0)})
  _write(tmp_path, "cbirrt", "joint", {0: _entry(False, status="TIMEOUT"),
                                       1: _entry(False, status="TIMEOUT")})
  cols = st.load_records(tmp_path, "task", ("latent", "cbirrt"))
  assert list(cols.queries) == ["Latent Random", "Latent Joint-Space", "CBiRRT Random",
                                "CBiRRT Joint-Space"]
  assert cols.main == {"Random": "Latent Random", "Joint-Space": "Latent Joint-Space"}
  # judged on the latent columns (J 2 >= R 1), not on CBiRRT's (J 0 < R 2)
  assert st.scene_table(cols).endswith("F >= J >= R: holds.\n")
  # a peer planner alone (no first-planner columns of its strategy) is not judged
  only_peer = st.Columns({"OMPL Random": cols.queries["CBiRRT Random"]}, {})
  assert "F >= J >= R" not in st.scene_table(only_peer)


def test_missing_or_corrupt_records_name_the_fix(tmp_path):
  with pytest.raises(SystemExit, match="no cbirrt records.*--out"):
    st.load_records(tmp_path, "task")
  (tmp_path / "task").mkdir()
  (tmp_path / "task" / "cbirrt_joint.json").write_text("{not json")
  with pytest.raises(SystemExit, match="unreadable record"):
    st.load_records(tmp_path, "task")
  (tmp_path / "task" / "cbirrt_joint.json").write_text('{"format": "jaxconn-bench"}')
  with pytest.raises(SystemExit, match="not a jaxconn benchmark record"):
    st.load_records(tmp_path, "task")


def test_cli_writes_the_table(tmp_path, capsys):
  _write(tmp_path, "cbirrt", "joint", {0: _entry(True, 1.5, length=2.5, ok=True)})
  out = tmp_path / "table.md"
  assert st.main([str(tmp_path), "task", "--out", str(out)]) == 0
  assert out.read_text().startswith("| scene | Joint-Space |\n|---|---|\n| 0 | 1.50 (0, 1) |")
  assert st.main([str(tmp_path), "task"]) == 0
  assert capsys.readouterr().out == out.read_text()
