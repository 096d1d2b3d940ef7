"""bench/compress_paths.py on hand-made records: .npy paths (one a link into another folder)."""
import json
import os
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import compress_paths as cp  # noqa: E402

from jaxconn import bench  # noqa: E402


def _record(out, task, entries):
  rec = {"format": "jaxconn-bench", "queries": entries}
  (out / task).mkdir(parents=True, exist_ok=True)
  (out / task / "cbirrt_joint.json").write_text(json.dumps(rec))
  return out / task / "cbirrt_joint.json"


def test_npy_paths_become_npz_with_the_same_bits(tmp_path):
  rng = np.random.default_rng(1)
  q = np.cumsum(rng.normal(scale=1e-3, size=(300, 7)), 0).astype(np.float32)
  a, b = tmp_path / "results/a", tmp_path / "results/b"
  (a / "t/paths").mkdir(parents=True)
  np.save(a / "t/paths/cbirrt_joint_0.npy", q)
  (b / "t/paths").mkdir(parents=True)
  os.symlink("../../../a/t/paths/cbirrt_joint_0.npy", b / "t/paths/cbirrt_joint_0.npy")
  solved = {"waypoints": "t/paths/cbirrt_joint_0.npy", "success": True}
  failed = {"waypoints": None, "success": False}
  ra = _record(a, "t", {"0": dict(solved), "1": failed})
  rb = _record(b, "t", {"0": dict(solved)})
  (tmp_path / "results/other.json").write_text(json.dumps({"format": "something else"}))
  (tmp_path / "results/bad.json").write_text("{not json")
  assert cp.compress_paths([tmp_path / "results"]) == (2, 2, q.nbytes + 128)
  for rec_path, out in ((ra, a), (rb, b)):
    rec = json.loads(rec_path.read_text())
    assert rec["queries"]["0"]["waypoints"] == "t/paths/cbirrt_joint_0.npz"
    back = bench.load_path(out / rec["queries"]["0"]["waypoints"])
    np.testing.assert_array_equal(back.view(np.uint32), q.view(np.uint32))
    assert not list(out.rglob("*.npy"))
  assert json.loads(ra.read_text())["queries"]["1"] == failed
  # Both copies are byte-identical (link_duplicates can link them); a second run does nothing.
  assert (a / "t/paths/cbirrt_joint_0.npz").read_bytes() == (
      b / "t/paths/cbirrt_joint_0.npz").read_bytes()
  assert cp.compress_paths([tmp_path / "results"]) == (0, 0, 0)
