"""bench/gpu_suite.sh's orchestration, dry: python3 and nvidia-smi are stand-ins on PATH that log
their arguments, so what is checked is which commands the stages run, in which order, with which
model directories, and that a misspelt stage stops the call before anything runs (a GPU call is
scarce; a shell mistake should cost a test, not a machine)."""
import os
import pathlib
import shutil
import subprocess
import tarfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]

_PYTHON = """#!/bin/bash
echo "$*" >> "$CALLS"
[ -n "$JAXCONN_GIT_COMMIT" ] && echo "$JAXCONN_GIT_COMMIT" >> "$CALLS.commit"
[[ "$*" == *"gpu_host_isa"* ]] && echo "$JAX_PLATFORMS|$XLA_FLAGS|${JAX_COMPILATION_CACHE_DIR-unset}|$*" >> "$CALLS.isa"
if [[ "$*" == *"-m jaxconn.train"* ]]; then  # a training run leaves its bundle
  w=$(echo "$*" | sed 's/.*--workdir \\([^ ]*\\).*/\\1/'); mkdir -p "$w"; echo m > "$w/model.bundle"
fi
exit 0
"""


def _suite(tmp_path, stages, device_commit=None, **env):
  repo = tmp_path / "repo"  # a bare copy: no .whl/, no results to pack
  (repo / "bench").mkdir(parents=True, exist_ok=True)
  if device_commit is not None:
    (repo / ".device_commit").write_text(device_commit)
  shutil.copy(ROOT / "bench" / "gpu_suite.sh", repo / "bench")
  shim = tmp_path / "bin"
  shim.mkdir(exist_ok=True)
  (shim / "python3").write_text(_PYTHON)
  (shim / "nvidia-smi").write_text("#!/bin/bash\necho 'name, memory.total'\necho 'Fake, 1 MiB'\n")
  for f in shim.iterdir():
    f.chmod(0o755)
  calls = tmp_path / "calls.txt"
  calls.write_text("")
  full = dict(os.environ, PATH=f"{shim}:{os.environ['PATH']}", CALLS=str(calls))
  full.update({"JAX_CACHE": "0", "OUT": str(tmp_path / "out"),
               "OUTDIR": str(tmp_path / "outdir"), "RUNS": str(tmp_path / "runs"), **env})
  proc = subprocess.run(["bash", str(repo / "bench" / "gpu_suite.sh"), stages], env=full,
                        capture_output=True, text=True, timeout=60, check=False)
  text = calls.read_text()
  if text:  # every run checks the stages' imports first
    assert text.startswith("-c ") and "cannot import" in text
  return proc, [c for c in text.splitlines() if c.startswith("-m ")]


def test_paper_stages_run_task_by_task(tmp_path):
  runs = tmp_path / "runs"
  (runs / "triple_paper").mkdir(parents=True)
  (runs / "triple_paper" / "model.bundle").write_text("carried in")
  proc, cmds = _suite(tmp_path, "paper,paper_plan", PAPER_TASKS="fixed_orientation triple")
  assert proc.returncode == 0, proc.stderr
  bench = "-m jaxconn.bench --out results/gpu_paper --time-limit 100 --checkpoint {} --task {}"
  assert cmds == [
      f"-m jaxconn.train --config fixed_orientation.py --workdir {runs}/fixed_orientation_paper "
      "--config.data.chunk_size=65536",
      bench.format(runs / "fixed_orientation_paper", "fixed_orientation"),
      bench.format(runs / "triple_paper", "triple"),  # its model exists: not trained again
  ]
  assert "=== plan_paper_triple rc=0" in proc.stdout
  assert proc.stdout.splitlines()[-1].startswith(f"packed into {tmp_path / 'out'}/gpu_suite.tgz: ")
  with tarfile.open(tmp_path / "out" / "gpu_suite.tgz") as tar:
    names = tar.getnames()
  assert "./train_paper_fixed_orientation.log" in names and "./plan_paper_triple.log" in names
  assert "./models/fixed_orientation_paper/model.bundle" in names


def test_default_paper_stage_trains_dual_fixed_only(tmp_path):
  proc, cmds = _suite(tmp_path, "paper")
  assert proc.returncode == 0, proc.stderr
  assert cmds == [f"-m jaxconn.train --config dual_fixed.py --workdir {tmp_path}/runs/"
                  "dual_fixed_paper --config.data.chunk_size=65536"]


@pytest.mark.parametrize("stages", ["paper,paper_plna", "lane"])
def test_unknown_stage_stops_before_anything_runs(tmp_path, stages):
  proc, cmds = _suite(tmp_path, stages)
  assert proc.returncode == 2
  assert "unknown stage" in proc.stderr and "paper_plan" in proc.stderr
  assert cmds == [] and not (tmp_path / "calls.txt").read_text()


def test_compaction_stage_runs_its_benchmark(tmp_path):
  proc, _ = _suite(tmp_path, "compaction")
  assert proc.returncode == 0, proc.stderr
  calls = [c for c in (tmp_path / "calls.txt").read_text().splitlines() if c.startswith("bench/")]
  assert calls == ["bench/compaction.py --task dual_fixed --strategy random --batch 100 "
                       "--long-row 4 --long 1000 --out results/gpu_compaction"]


def test_cpu_isa_stage_runs_the_host_cpu_twice_with_and_without_the_cap(tmp_path):
  """cpu_isa: two benchmark runs on the host's CPU (JAX_PLATFORMS=cpu, compilation cache off),
  one with XLA_FLAGS capping the instruction set at AVX2, the same queries otherwise, each into
  its own folder under results/gpu_host_isa (packed: the name holds 'gpu')."""
  proc, cmds = _suite(tmp_path, "cpu_isa", JAX_CACHE="1", JAX_CACHE_DIR=str(tmp_path / "jc"))
  assert proc.returncode == 0, proc.stderr
  args = ("-m jaxconn.bench --task fixed_orientation --strategy joint --scenes 16 --time-limit "
          "3600 --max-iterations 3000 --batch-queries 1 --no-progress --check 0 --out "
          "results/gpu_host_isa/{}")
  seen = sorted((tmp_path / "calls.txt.isa").read_text().splitlines())
  assert seen == sorted([f"cpu|||{args.format('default')}",
                         f"cpu|--xla_cpu_max_isa=AVX2||{args.format('avx2')}"])
  assert "cpu_isa default (XLA_FLAGS=''): rc=0" in proc.stdout
  assert "cpu_isa avx2 (XLA_FLAGS='--xla_cpu_max_isa=AVX2'): rc=0" in proc.stdout
  with tarfile.open(tmp_path / "out" / "gpu_suite.tgz") as t:
    assert any(n.endswith("gpu_host_isa/lscpu.txt") for n in t.getnames()), t.getnames()


def test_jax_cache_is_carried_in_as_entries_or_a_returned_tgz(tmp_path):
  # A call returns its cache as jax_cache.tgz; the next may carry that tgz in .jaxcache/
  # beside loose entries: both end up in the cache directory the stages use.
  src = tmp_path / "entries"
  src.mkdir()
  (src / "jit_a-cache").write_text("a")
  repo = tmp_path / "repo"
  (repo / ".jaxcache").mkdir(parents=True)
  with tarfile.open(repo / ".jaxcache" / "jax_cache.tgz", "w:gz") as tar:
    tar.add(src / "jit_a-cache", arcname="./jit_a-cache")
  (repo / ".jaxcache" / "jit_b-cache").write_text("b")
  cache = tmp_path / "jaxcache"
  proc, _ = _suite(tmp_path, "compaction", JAX_CACHE="1", JAX_CACHE_DIR=str(cache))
  assert proc.returncode == 0, proc.stderr
  assert "jax cache: 2 entries carried in" in proc.stdout
  assert sorted(p.name for p in cache.iterdir()) == ["jit_a-cache", "jit_b-cache"]


def test_a_carried_device_commit_is_what_the_records_name(tmp_path, monkeypatch):
  """.device_commit (written beside the code before the call) reaches every python3 the suite
  runs as JAXCONN_GIT_COMMIT (its first line, blanks and other non-commit characters dropped);
  without it the variable stays unset. jaxconn.bench.git_commit() then returns it for its own checkout."""
  proc, _ = _suite(tmp_path, "query", device_commit=" 1a2b3c4+dirty \r\nsecond line\n")
  assert proc.returncode == 0, proc.stderr
  assert "records name commit 1a2b3c4+dirty" in proc.stdout
  seen = set((tmp_path / "calls.txt.commit").read_text().split())
  assert seen == {"1a2b3c4+dirty"}
  monkeypatch.delenv("JAXCONN_GIT_COMMIT", raising=False)
  (tmp_path / "calls.txt.commit").unlink()
  (tmp_path / "repo" / ".device_commit").unlink()
  proc, _ = _suite(tmp_path, "query")
  assert proc.returncode == 0 and not (tmp_path / "calls.txt.commit").exists()
  from jaxconn import bench
  own = bench.git_commit()
  monkeypatch.setenv("JAXCONN_GIT_COMMIT", "feedbee")
  assert bench.git_commit() == "feedbee"
  assert bench.git_commit(ROOT) == own  # another root: git itself
