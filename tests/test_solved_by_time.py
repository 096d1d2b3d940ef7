"""bench/solved_by_time.py: solved-by-time curves of benchmark runs, on hand-built records."""
import json
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import solved_by_time  # noqa: E402

from jaxconn import bench  # noqa: E402


def _record(folder, strategy, times, step=0.1, limit=100.0, scenes="abc"):
  """A record of len(times) queries; None: unsolved (TIMEOUT). Query i took 1000 (i + 1)
  steps and 10 (i + 1) iterations."""
  queries = {str(i): ({"success": True, "status": "SOLVED", "time_s": t} if t is not None else
                      {"success": False, "status": "TIMEOUT", "time_s": None})
             | {"steps": 1000 * (i + 1), "iterations": 10 * (i + 1)}
             for i, t in enumerate(times)}
  rec = {"format": bench.FORMAT, "settings": {"time_limit": limit, "scenes": scenes, "planner_config": {"step": step}},
         "environment": {"host_cpu_model": "test cpu"}, "queries": queries}
  path = pathlib.Path(folder) / "fixed_orientation" / f"cbirrt_{strategy}.json"
  path.parent.mkdir(parents=True, exist_ok=True)
  path.write_text(json.dumps(rec))


def test_counts_quantiles_and_fisher_by_hand(tmp_path, capsys):
  a, b = tmp_path / "a", tmp_path / "b"
  _record(a, "joint", [0.5, 3.0, 40.0, None])        # 1 / 2 / 3 solved by 1 / 5 / 100 s
  _record(a, "feature", [1.0, 2.0, None, None])
  _record(b, "joint", [0.2, 0.3, 0.4, 0.6], step=0.2)
  _record(b, "feature", [9.0, 8.0, 7.0, 6.0], step=0.2)
  out = tmp_path / "out"
  assert solved_by_time.main(["fixed_orientation", f"base={a}", f"big={b}", "--strategy",
                              "joint,feature", "--at", "1,5,100", "--out", str(out)]) == 0
  res = json.loads((out / "solved_by_time.json").read_text())
  ra, rb = res["runs"]
  assert ra["strategies"]["joint"]["solved_by"] == {"1": 1, "5": 2, "100": 3}
  assert ra["strategies"]["joint"]["failed_scenes"] == [3]
  assert ra["strategies"]["feature"]["failed_scenes"] == [2, 3]
  # pooled a: sorted 0.5 1 2 3 40 inf inf inf: median = 4th of 8 = 3.0; p90 = 8th = never
  assert ra["pooled"]["median_s"] == 3.0 and ra["pooled"]["p90_s"] is None
  assert ra["pooled"]["solved_by"] == {"1": 2, "5": 4, "100": 5}
  # pooled b: 0.2 0.3 0.4 0.6 6 7 8 9: median 0.6, p90 = ceil(7.2) = 8th = 9.0
  assert rb["pooled"]["median_s"] == 0.6 and rb["pooled"]["p90_s"] == 9.0
  assert rb["step"] == 0.2 and rb["host"] == "test cpu"
  # searched >= 5 s: a's joint 2 (40 s: 3000 steps) and 3 (unsolved: the 100 s limit, 4000),
  # feature 2, 3 (unsolved: 3000 and 4000 steps in 100 s): steps/s 75, 40, 30, 40 -> median 40
  assert ra["rate"] == {"queries": 4, "steps_per_s": 40.0, "iterations_per_s": 0.4}
  # b's feature 9, 8, 7, 6 s: 1000/9, 2000/8, 3000/7, 4000/6 steps/s -> median of the middle two
  assert rb["rate"]["queries"] == 4
  assert rb["rate"]["steps_per_s"] == pytest.approx((2000 / 8 + 3000 / 7) / 2)
  # Fisher, [[3, 5], [0, 8]]: P(table) = C(8,3) C(8,0) / C(16,3) = 56 / 560; the tables at
  # least as extreme on both sides ([[0,8],[3,5]] too) double it: p = 0.2
  assert rb["fisher_p_vs_first"] == pytest.approx(0.2)
  text = (out / "solved_by_time.md").read_text()
  assert "| base | 0.1 | **pooled** | 8 | 2 | 4 | 5 | 3.00 | never | 3 in all |" in text
  assert "| base | 0.1 | 4 | 40 | 0 | 4 |" in text  # 40 steps of 0.1 rad a second
  assert "p = 0.2" in text and (out / "solved_by_time.png").stat().st_size > 1000
  assert "| big | 0.2 | joint | 4 | 4 | 4 | 4 | 0.30 | 0.60 |  |" in capsys.readouterr().out


def test_refuses_missing_records_and_other_protocols(tmp_path):
  a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
  _record(a, "joint", [1.0])
  _record(b, "joint", [1.0], limit=50.0)
  _record(c, "joint", [1.0], scenes="other")
  with pytest.raises(SystemExit, match="no record .*cbirrt_feature.json.*--strategy"):
    solved_by_time.main(["fixed_orientation", f"a={a}", "--strategy", "joint,feature"])
  for other in (b, c):
    with pytest.raises(SystemExit, match="same protocol"):
      solved_by_time.main(["fixed_orientation", f"a={a}", f"o={other}", "--strategy", "joint"])
  with pytest.raises(SystemExit):
    solved_by_time.main(["fixed_orientation", str(a)])  # not LABEL=DIR: a usage error
  bench.record_path(c, "fixed_orientation", "cbirrt", "joint").write_text("{not json")
  with pytest.raises(SystemExit, match="unreadable record"):
    solved_by_time.main(["fixed_orientation", f"c={c}", "--strategy", "joint"])
