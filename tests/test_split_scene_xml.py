"""bench/split_scene_xml.py on standalone exports: one in each of two folders, one a link."""
import os
import pathlib
import sys

import mujoco
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import split_scene_xml as ssx  # noqa: E402

from jaxconn import tasks  # noqa: E402


def test_standalone_scenes_become_split_files_compiling_to_the_same_model(tmp_path):
  task = tasks.get_task("fixed_orientation")
  obs = np.array([[[0.6, 0.1, 0.5], [0.03, 0.04, 0.05]], [[0.5, -0.2, 0.9], [0.05, 0.05, 0.05]],
                  [[0.4, 0.0, 0.3], [0.02, 0.06, 0.04]]])
  a, b = tmp_path / "results/a/scenes_xml", tmp_path / "results/b/scenes_xml"
  a.mkdir(parents=True)
  b.mkdir(parents=True)
  full = task.export_xml(a / "fixed_orientation_0.xml", obstacles=obs)
  original = mujoco.MjModel.from_xml_path(full)
  task.export_xml(a / "fixed_orientation_1.xml", obstacles=obs[::-1])
  os.symlink("../../a/scenes_xml/fixed_orientation_0.xml", b / "fixed_orientation_0.xml")
  size = os.path.getsize(full)
  assert ssx.main([str(tmp_path / "results")]) == 0
  for f in (a / "fixed_orientation_0.xml", b / "fixed_orientation_0.xml"):
    assert "<include" in f.read_text() and os.path.getsize(f) < size / 3
    assert tasks.model_differences(original, mujoco.MjModel.from_xml_path(str(f))) == []
  # b's link was read after a's file was split: it stays a link, with the base beside it.
  assert (b / "fixed_orientation_0.xml").is_symlink()
  assert len(list(a.glob("fixed_orientation_base-*.xml"))) == 1
  assert len(list(b.glob("fixed_orientation_base-*.xml"))) == 1
  # The same split the benchmark writes now; a second run changes nothing.
  fresh = task.export_xml(tmp_path / "fresh.xml", obstacles=obs, shared_base=True)
  assert pathlib.Path(fresh).read_text() == (a / "fixed_orientation_0.xml").read_text()
  assert not ssx.split_file(a / "fixed_orientation_0.xml")
  # A link to a standalone file, split before its target, becomes a split file of its own.
  c = tmp_path / "results/c/scenes_xml"
  c.mkdir(parents=True)
  task.export_xml(tmp_path / "results/d/fixed_orientation_1.xml", obstacles=obs[::-1])
  os.symlink("../../d/fixed_orientation_1.xml", c / "fixed_orientation_1.xml")
  assert ssx.split_file(c / "fixed_orientation_1.xml")
  assert not (c / "fixed_orientation_1.xml").is_symlink()
  assert "<include" not in (tmp_path / "results/d/fixed_orientation_1.xml").read_text()
  assert tasks.model_differences(mujoco.MjModel.from_xml_path(str(a / "fixed_orientation_1.xml")),
                        mujoco.MjModel.from_xml_path(str(c / "fixed_orientation_1.xml"))) == []
  # The check compares models: a scene with other geometry is reported, array by array.
  other = task.export_xml(tmp_path / "fixed_orientation_2.xml", obstacles=obs * 1.1)
  assert "geom_pos" in tasks.model_differences(original, mujoco.MjModel.from_xml_path(other))
  with pytest.raises(ValueError, match="not a benchmark scene file"):
    ssx.split_file(tmp_path / "fresh.xml")
