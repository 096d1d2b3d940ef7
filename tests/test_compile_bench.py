"""bench/compile.py's parsing and summaries on hand-written inputs."""
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import compile as compile_bench  # noqa: E402


def test_variants():
  assert compile_bench.parse_variants("cpu") == {
      "default": "", "O0": "--xla_backend_optimization_level=0"}
  gpu = compile_bench.parse_variants("gpu")
  assert gpu["autotune0"] == "--xla_gpu_autotune_level=0" and gpu["default"] == ""
  assert gpu["graph_while"] == "--xla_gpu_enable_command_buffer=+WHILE,+CONDITIONAL"
  assert compile_bench.parse_variants("a=; b = --x=1 --y=2") == {"a": "", "b": "--x=1 --y=2"}
  for bad in ("nonsense", "=--x", ";"):
    with pytest.raises(ValueError, match="--variants"):
      compile_bench.parse_variants(bad)


def test_events_summed_per_program_largest_first():
  s = compile_bench.summarize_events([("jit(a)", 1.0), ("jit(b)", 5.0), ("jit(a)", 2.5)])
  assert list(s) == ["jit(b)", "jit(a)"]
  assert s["jit(a)"] == {"s": 3.5, "count": 2} and s["jit(b)"] == {"s": 5.0, "count": 1}


def test_hlo_stats_counts_a_dump(tmp_path):
  before = ("HloModule m\n\nFileNames\n1 \"/x/jaxconn/kinematics.py\"\n2 \"/x/bench/y.py\"\n\n"
            "FunctionNames\n1 \"_walk\"\n2 \"main\"\n\n"
            "FileLocations\n1 {file_name_id=1 function_name_id=1 line=5 end_line=5}\n"
            "2 {file_name_id=2 function_name_id=2 line=9 end_line=9}\n\n"
            "StackFrames\n1 {file_location_id=2 parent_frame_id=1}\n"
            "2 {file_location_id=1 parent_frame_id=1}\n\n"
            "ENTRY e {\n  a = f32[] parameter(0), metadata={stack_frame_id=1}\n"
            "  b = f32[] sine(a), metadata={stack_frame_id=2}\n"
            "  c = f32[] cosine(a), metadata={stack_frame_id=2}\n}\n")
  after = ("HloModule m\nf1 {\n  p = f32[] parameter(0)\n}\nENTRY e {\n  a = f32[] parameter(0)\n"
           "  b = f32[] fusion(a), kind=kLoop, calls=f1\n  c = f32[] fusion(b), calls=f1\n"
           "  w = (s32[]) while(t), condition=c, body=b\n}\n")
  (tmp_path / "module_0007.jit__advance.before_optimizations.txt").write_text(before)
  (tmp_path / "module_0007.jit__advance.cpu_after_optimizations.txt").write_text(after)
  (tmp_path / "module_0007.jit__advance.cpu_after_optimizations-buffer-assignment.txt"
   ).write_text("ignored = fusion(")
  (tmp_path / "module_0007.jit__advance.debug_options").write_text("x")
  stats = compile_bench.hlo_stats(tmp_path)
  # the innermost frame of each instruction: two from _walk (frame 2), one from main (frame 1)
  assert stats == {"jit(_advance)": {"before": 3, "after": 5, "fusions": 2, "whiles": 1,
                                     "sources": [("kinematics.py:_walk", 2), ("y.py:main", 1)]}}


def test_markdown_rows_and_ratios():
  row = lambda setup, tick, steps, flags: {
      "flags": flags, "device": "cpu: cpu", "setup_s": setup, "compile_s_sum": setup * 1.5,
      "programs": {"jit(_advance)": {"s": setup / 2, "count": 1}}, "ms_per_tick": tick,
      "ticks": 100, "steps": steps, "status": [1]}
  result = {"task": "dual_fixed", "batch": 1, "parallel": 1, "command": "python bench/compile.py",
            "environment": {"jax": "0", "git_commit": "abc"},
            "variants": {"default": row(200.0, 2.0, [100], ""),
                         "O0": row(100.0, 8.0, [99], "--xla_backend_optimization_level=0")}}
  result["hlo"] = {"variant": "default", "flags": "", "programs": {
      "jit(_advance)": {"before": 10, "after": 20, "fusions": 3, "whiles": 1,
                        "sources": [["kinematics.py:_walk", 5]]}}}
  text = compile_bench.markdown(result)
  assert "| default | `(none)` | 200.0 | 300.0 | jit(_advance) 100.0 s | 2.00 | 100 | - | - | - |" in text
  assert ("| O0 | `--xla_backend_optimization_level=0` | 100.0 | 150.0 | jit(_advance) 50.0 s | "
          "8.00 | 100 | 0.50x | 4.00x | no |") in text
  assert "| jit(_advance) | 100.0 | 10 | 20 | 3 | 1 |" in text  # the timed default's 100 s
  assert "| `kinematics.py:_walk` | 5 | 50 % |" in text
  # a variant whose child crashed keeps a row and leaves the others' ratios alone
  result["variants"]["bad"] = {"flags": "--x=1", "failed": "exit -11, no result"}
  text = compile_bench.markdown(result)
  assert "| bad | `--x=1` | failed (exit -11, no result) | - |" in text
  assert "8.00 | 100 | 0.50x | 4.00x | no |" in text


def test_failed_child_becomes_a_row(capsys):
  class Proc:
    returncode = -11
    def communicate(self):
      return "compiling\n", None
  assert compile_bench._collect("graph_while", Proc()) == {"failed": "exit -11, no result"}
  assert "graph_while: failed (exit -11, no result)" in capsys.readouterr().out
  Proc.returncode = 0
  Proc.communicate = lambda self: ('RESULT {"setup_s": 1.0}\n', None)
  assert compile_bench._collect("default", Proc()) == {"setup_s": 1.0}


def test_child_result_line_round_trip(capsys):
  import children  # noqa: E402 (bench/ is on the path above)
  children.emit({"ms": [1.5, 2.0], "device": "cpu: cpu"})
  children.emit({"ms": [3.0]})
  out = "[child] compiling\n" + capsys.readouterr().out + "[child] done\n"
  assert children.parse(out) == {"ms": [3.0]}  # the last RESULT line, logging around it
  assert children.parse("[child] crashed before its result\n") is None
  assert children.parse("") is None


def test_edge_reach_summary_pools_rounds_and_compares_searches():
  import edge_reach  # noqa: E402 (bench/ is on the path above)

  def run(reach, chunk, ms, ticks=10):
    return {"reach": reach, "chunk": chunk, "ms_per_tick": ms, "setup_s": 60.0,
            "ticks": ticks, "iterations": [3], "status": [1]}

  runs = [run(1.5, 16, [2.0, 4.0, 3.0]), run(1.5, 16, [5.0, 1.0, 2.0]),
          run(1.15, 12, [1.0, 1.5, 2.0]), run(1.15, 12, [1.2, 1.1, 9.0], ticks=11)]
  s = edge_reach.summarize(runs)
  assert list(s) == ["1.5", "1.15"]
  assert s["1.5"]["median_ms"] == 2.5 and s["1.5"]["round_ms"] == [3.0, 2.0]  # of 6, of 3
  assert s["1.15"]["median_ms"] == 1.35 and s["1.15"]["chunk"] == 12
  assert s["1.5"]["same_search"] and not s["1.15"]["same_search"]  # 11 ticks in one run
  text = edge_reach.markdown({"summary": s, "task": "t", "command": "c", "device": "cpu: cpu",
                              "repeats": 3, "rounds": 2,
                              "environment": {"jax": "x", "git_commit": "y"}})
  assert "| 1.15 | 12 | 1.35 | 1.50, 1.20 | 0.54x | 60, 60 | no |" in text
