"""bench/link_duplicates.py on a throw-away git checkout."""
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import link_duplicates as ld  # noqa: E402


def _git(root, *args):
  subprocess.run(["git", *args], cwd=root, check=True, capture_output=True)


def test_duplicates_become_relative_links_to_one_copy(tmp_path):
  _git(tmp_path, "init", "-q")
  (tmp_path / ".gitignore").write_text("ignored/\n")
  files = {"results/a/scene.xml": "<mujoco/>", "results/b/scene.xml": "<mujoco/>",
           "results/b/deep/scene.xml": "<mujoco/>", "results/a/other.xml": "<other/>",
           "results/ignored/scene.xml": "<mujoco/>", "elsewhere/scene.xml": "<mujoco/>"}
  for name, text in files.items():
    (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
    (tmp_path / name).write_text(text)
  _git(tmp_path, "add", "results/a")  # tracked and untracked-not-ignored files both count
  linked, saved = ld.link_duplicates(["results"], root=tmp_path)
  assert (linked, saved) == (2, 2 * len("<mujoco/>"))
  keep = tmp_path / "results/a/scene.xml"
  assert not keep.is_symlink()
  for name in ("results/b/scene.xml", "results/b/deep/scene.xml"):
    p = tmp_path / name
    assert p.is_symlink() and not pathlib.Path(p.readlink()).is_absolute()
    assert p.resolve() == keep.resolve() and p.read_text() == "<mujoco/>"
  for name in ("results/a/other.xml", "results/ignored/scene.xml", "elsewhere/scene.xml"):
    assert not (tmp_path / name).is_symlink()
  # A new copy is linked to the copy the existing links point at; a second run changes nothing.
  (tmp_path / "results/0/scene.xml").parent.mkdir()
  (tmp_path / "results/0/scene.xml").write_text("<mujoco/>")
  assert ld.link_duplicates(["results"], root=tmp_path)[0] == 1
  assert (tmp_path / "results/0/scene.xml").resolve() == keep.resolve()
  assert ld.link_duplicates(["results"], root=tmp_path) == (0, 0)


def test_a_tracked_file_stays_a_file_and_new_copies_link_to_it(tmp_path):
  # Session 28: new results under results/a_new sorted before the committed results/z_old, and
  # the committed files became links into the new folder. A tracked regular file is preferred.
  _git(tmp_path, "init", "-q")
  for name in ("results/z_old/scene.xml", "results/a_new/scene.xml", "results/b_new/scene.xml"):
    (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
    (tmp_path / name).write_text("<mujoco/>")
  _git(tmp_path, "add", "results/z_old")
  assert ld.link_duplicates(["results"], root=tmp_path)[0] == 2
  old = tmp_path / "results/z_old/scene.xml"
  assert not old.is_symlink()
  for name in ("results/a_new/scene.xml", "results/b_new/scene.xml"):
    assert (tmp_path / name).is_symlink() and (tmp_path / name).resolve() == old.resolve()
