"""bench/kinematics.py keeps what it measured when a run is cut short.

The measurements themselves are stubbed (they take minutes); what is tested is the bookkeeping:
the JSON and Markdown are rewritten after each task's measurements and its IK check, marked
partial until the end, and a task whose IK check never ran is listed without it.
"""
import json
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import kinematics as kin_bench  # noqa: E402


def _row(batch):
  return {"batch": batch, "configs_per_s": 3e5, "median_ms": 1.0, "compile_s": 0.1,
          "limit_configs_per_s": 1e9, "limit_kind": "bytes", "fraction_of_limit": 3e-4}


def _stub(monkeypatch, fail_ik_of=None):
  errors = {k: 1e-7 for k in ("fused_fk_xpos_m", "fused_fk_xmat", "fused_jacp", "fused_jacr",
                              "mjx_xpos_m", "mjx_xmat")}
  monkeypatch.setattr(kin_bench, "ceilings", lambda platform: {
      "f32_matmul_flops_per_s": 1e12, "copy_bytes_per_s": 1e11})
  monkeypatch.setattr(kin_bench, "mujoco_c", lambda task, q: {
      "arrays": None, "configs": len(q), "fk_configs_per_s": 2e5, "fk_jac_configs_per_s": 1e5})
  monkeypatch.setattr(kin_bench, "accuracy", lambda task, q, ref, platform: {
      "default": dict(errors, mjx_configs=4), "highest": dict(errors, mjx_configs=4),
      "fused_default_vs_highest_max_abs_diff": 0.0})
  monkeypatch.setattr(kin_bench, "collision_agreement", lambda task, key, num: {
      "configs": num, "agree": num, "disagree_within_margin": 0, "disagree_beyond_margin": 0,
      "false_free_beyond_margin": 0, "mujoco_free_fraction": 0.5, "jax_configs_per_s": 1e6,
      "mujoco_c_configs_per_s": 1e4})
  monkeypatch.setattr(kin_bench, "bench_jax_ops", lambda task, batches, ceil, key, log: {
      "fk": [_row(8)], "fk_jac": [_row(8)]})

  def ik(task, key, num, repair_iters=0):
    if task.name == fail_ik_of:
      raise RuntimeError("stage limit reached")  # what a timeout's kill looks like from here
    return {"poses": 4, "restarts": 8, "max_iters": 10, "repair_iters": repair_iters,
            "success_fraction": 1.0, "mean_solutions": 2.0, "seconds_incl_compile": 0.5}
  monkeypatch.setattr(kin_bench, "ik_reachable", ik)


def _run(monkeypatch, out):
  monkeypatch.setattr(sys, "argv", ["kinematics.py", "--quick", "--tasks",
                                    "fixed_orientation,dual", "--out", str(out), "--tag", "_t"])
  kin_bench.main()


def test_cut_run_keeps_finished_tasks(monkeypatch, tmp_path):
  _stub(monkeypatch, fail_ik_of="dual")
  with pytest.raises(RuntimeError, match="stage limit"):
    _run(monkeypatch, tmp_path)
  stem = f"kinematics_{kin_bench.jax.devices()[0].platform}_quick_t"
  result = json.loads((tmp_path / f"{stem}.json").read_text())
  assert result["complete"] is False
  assert list(result["tasks"]) == ["fixed_orientation", "dual"]
  assert result["tasks"]["fixed_orientation"]["ik_reachable"]["success_fraction"] == 1.0
  assert result["tasks"]["dual"]["ik_reachable"] is None
  assert result["tasks"]["dual"]["ops"]["fk"][0]["configs_per_s"] == 3e5
  md = (tmp_path / f"{stem}.md").read_text()
  assert "**Partial results**" in md and "tasks complete: fixed_orientation;" in md
  assert "| dual | fk | 8 |" in md  # the cut task's throughput is kept
  ik_rows = [l for l in md.split("## IK on reachable poses")[1].split("\n## ")[0].splitlines()
             if l.startswith("| fixed_orientation") or l.startswith("| dual")]
  assert [l.split(" |")[0] for l in ik_rows] == ["| fixed_orientation"]


def test_finished_run_is_complete(monkeypatch, tmp_path):
  _stub(monkeypatch)
  _run(monkeypatch, tmp_path)
  stem = f"kinematics_{kin_bench.jax.devices()[0].platform}_quick_t"
  result = json.loads((tmp_path / f"{stem}.json").read_text())
  assert result["complete"] is True
  assert all(t["ik_reachable"]["poses"] == 4 for t in result["tasks"].values())
  assert "Partial" not in (tmp_path / f"{stem}.md").read_text()
