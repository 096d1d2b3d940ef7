r"""The all-pairs study: observed connectivity of every start x goal candidate pair.

    python -m jaxconn.allpairs --task fixed_orientation --scenes 10 --time-limit 10 \
        --max-candidates 8 [--checkpoint runs/{task}] [--out results] [--batch-scenes 0]
        [--scene-ids 12,21,25]

For each scene the start and goal candidates are filtered exactly as
``jaxconn.bench`` does (the scene's masks and ``planning.tasks.candidate_ok``:
the planner's own start / goal check with its collision margin), subsampled to
at most ``--max-candidates`` per side (seeded per scene; 0 keeps all), and
every start x goal pair (``cbirrt.pair_grid``) is planned with CBiRRT. All the
pairs of ``--batch-scenes`` scenes (0: all scenes) go into ONE batched
``cbirrt.plan`` call, the obstacles being per-problem params as in
``bench.run_task``; every group is padded to the same batch size with frozen
problems (iteration budget 0), so the planner compiles once.

Observed connectivity: ``C[scene][a, b] = 1`` when the pair was solved (and
its densified path passed the planner's re-validation) within the limit. A
timeout is *not observed connected*, not "disconnected": C is a lower bound on
the true connectivity, and a shorter limit (or, on a CPU, more pairs sharing
the cores: the limit is the batch's wall clock, as in ``jaxconn.bench``) lowers
it. ``--max-iters`` adds a per-pair iteration budget, which does not depend on
the device or its load.

Reported (over the scenes with at least one planned pair):

* ROC-AUC of ``-feature distance`` (the task's FeatureModel, ``--checkpoint``)
  and of ``-joint distance`` for predicting C: pooled over all pairs of all
  scenes, and the mean of the per-scene AUCs over the scenes that have both
  connected and unconnected pairs (the ranking a selector faces within a
  scene). AUC is the Mann-Whitney rank statistic with ties counted 1/2; it is
  None where a set has one class only.
* The success under C of each strategy's top-1 pick among the planned
  candidates (``bench.select_pairs``: random with the bench's seeding, joint,
  feature), beside the oracle (scenes with any connected pair) and the mean
  connection rate (the expected success of a uniformly random pair).
* Calibration of ``P = exp(-d_feature)`` (eq. 3 of the paper): ``--bins``
  equal-count (default) or equal-width bins of P against the observed
  connection rate, with counts and the expected calibration error.

Outputs under ``--out``: ``allpairs_<task>.json`` (format 'jaxconn-allpairs':
settings, environment, checkpoint, per-scene matrices as lists -- candidate
indices, connected, status names, time_s, iterations, feature / joint distances, the top-1
picks -- and the summary), ``allpairs_<task>.md`` (tables) and
``allpairs_<task>.png`` (calibration plot and ROC curves), all written
atomically. The record is rewritten after every group; re-running the command
skips the scenes it holds (settings must match) and recomputes distances and
summary with the current model (planning does not depend on it).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import pathlib
import sys
from collections.abc import Callable, Sequence

import numpy as np

from jaxconn import bench
from jaxconn import _io
from jaxconn._io import atomic_write

__all__ = ["AllPairsError", "auc", "calibration", "expected_calibration_error",
           "main", "roc_curve", "run", "summarize"]

FORMAT, VERSION = "jaxconn-allpairs", 1
METRICS = ("feature", "joint")
BIN_MODES = ("count", "width")


class AllPairsError(RuntimeError):
  """An all-pairs input or record is unusable (the message says the fix)."""


# --------------------------------------------------------------- metrics ---


def _scores_labels(scores, labels) -> tuple[np.ndarray, np.ndarray]:
  s = np.asarray(scores, np.float64).ravel()
  y = np.asarray(labels).ravel()
  if s.shape != y.shape:
    raise ValueError(f"scores {s.shape} and labels {y.shape} differ in size")
  if not np.isfinite(s).all():
    raise ValueError("scores must be finite")
  if not np.isin(y, (0, 1)).all():
    raise ValueError("labels must be 0/1 or bool")
  return s, y.astype(bool)


def _average_ranks(x: np.ndarray) -> np.ndarray:
  """x (N,) -> 1-based ranks (N,), tied values sharing their average rank."""
  order = np.argsort(x, kind="mergesort")
  xs = x[order]
  first = np.r_[0, np.flatnonzero(np.diff(xs)) + 1]
  stop = np.r_[first[1:], len(xs)]
  ranks = np.empty(len(x))
  ranks[order] = np.repeat((first + 1 + stop) / 2.0, stop - first)
  return ranks


def auc(scores, labels) -> float | None:
  """scores (N,), labels (N,) 0/1 -> P(score_pos > score_neg) + P(tie) / 2, or None.

  The Mann-Whitney U statistic over (positives x negatives) from average
  ranks; None when the labels hold one class only (AUC is undefined there).
  """
  s, y = _scores_labels(scores, labels)
  pos, neg = int(y.sum()), int((~y).sum())
  if pos == 0 or neg == 0:
    return None
  u = _average_ranks(s)[y].sum() - pos * (pos + 1) / 2.0
  return float(u / (pos * neg))


def roc_curve(scores, labels) -> tuple[np.ndarray, np.ndarray]:
  """scores (N,), labels (N,) -> (fpr, tpr) (T + 1,) from (0, 0), one point per distinct score.

  Tied scores form one step, so the trapezoid area under it equals ``auc``.
  """
  s, y = _scores_labels(scores, labels)
  pos, neg = int(y.sum()), int((~y).sum())
  if pos == 0 or neg == 0:
    raise ValueError("a ROC curve needs both classes")
  order = np.argsort(-s, kind="mergesort")
  s, y = s[order], y[order]
  last = np.r_[np.flatnonzero(np.diff(s)), len(s) - 1]  # end of each tie group
  tps = np.cumsum(y)[last]
  fps = last + 1 - tps
  return np.r_[0.0, fps / neg], np.r_[0.0, tps / pos]


def calibration(p, labels, bins: int = 10, mode: str = "count") -> list[dict]:
  """p (N,) in [0, 1], labels (N,) -> one dict per bin: lo, hi, count, mean_p, rate.

  ``mode='width'``: ``bins`` equal-width bins of [0, 1] (half-open, the last
  one closed; empty bins have count 0 and mean_p / rate None). ``'count'``:
  the values sorted (stably) and split into min(bins, N) runs of equal size
  (sizes differ by at most one; tied values may fall into neighbouring
  bins); lo / hi are the run's smallest / largest p.
  """
  p, y = _scores_labels(p, labels)
  if bins < 1:
    raise ValueError(f"bins must be >= 1, got {bins}")
  if ((p < 0) | (p > 1)).any():
    raise ValueError("p must lie in [0, 1]")
  if mode == "width":
    edges = np.linspace(0.0, 1.0, bins + 1)
    idx = np.clip(np.searchsorted(edges, p, side="right") - 1, 0, bins - 1)
    members = [np.flatnonzero(idx == k) for k in range(bins)]
    bounds = [(edges[k], edges[k + 1]) for k in range(bins)]
  elif mode == "count":
    members = np.array_split(np.argsort(p, kind="mergesort"), min(bins, len(p)))
    bounds = [(p[m].min(), p[m].max()) for m in members]
  else:
    raise ValueError(f"unknown bin mode {mode!r}; use one of {BIN_MODES}")
  out = []
  for m, (lo, hi) in zip(members, bounds):
    out.append({"lo": float(lo), "hi": float(hi), "count": int(len(m)),
                "mean_p": float(p[m].mean()) if len(m) else None,
                "rate": float(y[m].mean()) if len(m) else None})
  return out


def expected_calibration_error(bins: Sequence[dict]) -> float | None:
  """``calibration`` bins -> sum_k count_k |mean_p_k - rate_k| / N (None if N = 0)."""
  full = [b for b in bins if b["count"]]
  total = sum(b["count"] for b in full)
  if not total:
    return None
  return float(sum(b["count"] * abs(b["mean_p"] - b["rate"]) for b in full) / total)


# ---------------------------------------------------------------- record ---


def record_path(out: str | os.PathLike, task: str, suffix: str = "json") -> pathlib.Path:
  return pathlib.Path(out) / f"allpairs_{task}.{suffix}"


def _load_record(path: pathlib.Path, task: str, settings: dict) -> dict:
  """The record at ``path`` (its settings must match) or a fresh one."""
  fresh = {"format": FORMAT, "version": VERSION, "task": task, "settings": settings,
           "scenes": {}}
  return _io.load_record(path, fresh, {"format": FORMAT, "task": task},
                         f"a jaxconn all-pairs record of task {task!r}", AllPairsError)


def _load_model(task_name: str, checkpoint: str):
  """-> (FeatureModel, bundle path); a clear error where there is none."""
  bundle = bench.bundle_path(task_name, checkpoint)
  if not bundle.is_file():
    raise AllPairsError(
        f"no model bundle at {bundle}: train one first, e.g. python -m jaxconn.train "
        f"--config {task_name}.py:quick --workdir {bundle.parent}")
  try:
    return bench.load_model(task_name, bundle), str(bundle)
  except bench.BenchError as e:
    raise AllPairsError(str(e)) from e


def _subsample(mask: np.ndarray, k: int, rng: np.random.Generator) -> np.ndarray:
  """mask (K,) -> at most k of its True entries (uniform without replacement); k <= 0: all."""
  idx = np.flatnonzero(mask)
  if 0 < k < len(idx):
    idx = np.sort(rng.choice(idx, k, replace=False))
  out = np.zeros_like(mask)
  out[idx] = True
  return out


def _matrix(x, dtype=float) -> list:
  """(S, G) array -> nested lists (non-finite floats as None)."""
  x = np.asarray(x)
  if dtype is float:
    return [[bench._finite(v) for v in row] for row in x]
  return x.astype(dtype).tolist()


# ------------------------------------------------------------------ core ---


@dataclasses.dataclass
class _Scene:
  """One scene's planned candidates (original indices into the scene's sets)."""
  scene: int
  start_index: np.ndarray  # (S,)
  goal_index: np.ndarray   # (G,)
  num_start_ok: int
  num_goal_ok: int

  @property
  def num_pairs(self) -> int:
    return len(self.start_index) * len(self.goal_index)


def run(task_name: str, *, num_scenes: int = 10, time_limit: float = 10.0,
        max_candidates: int = 8, checkpoint: str = "runs/{task}",
        out: str | os.PathLike = "results", seed: int = 0, batch_scenes: int = 0,
        max_iters: int | None = None, capacity: int = 8192, max_capacity: int = 0,
        shortcut_iters: int = 0, bins: int = 10, bin_mode: str = "count", scenes=None,
        scenes_path: str | None = None, scene_ids: Sequence[int] | None = None,
        plan_fn: Callable | None = None,
        progress: bool = True, command: str | None = None, log=print) -> dict:
  """Runs (or resumes) the study of one task; -> the record (also written under ``out``).

  ``scenes`` overrides ``bench.load_scenes(task_name, scenes_path)``; ``scene_ids``
  studies those scenes instead of the first ``num_scenes`` (e.g. the ones a benchmark
  failed);
  ``plan_fn`` overrides ``cbirrt.plan`` (same signature; tests);
  ``max_capacity`` > ``capacity`` lets full trees grow to it (as the benchmark's do; 0: trees
  stay at ``capacity`` nodes, enough for the 10 s default, and a pair whose trees fill ends
  FULL, counted as not connected);
  ``shortcut_iters`` is the planner's shortcutting (paths are not used here;
  0 saves the post-processing). ``command`` is recorded as the environment's
  command line.
  """
  import jax
  import jax.numpy as jnp
  from tqdm.auto import tqdm

  from jaxconn import tasks
  from jaxconn.planning import cbirrt
  from jaxconn.planning import tasks as ptasks

  if task_name not in tasks.list_tasks():
    raise AllPairsError(f"unknown task {task_name!r}; valid: {', '.join(tasks.list_tasks())}")
  if num_scenes < 1 or time_limit <= 0 or max_candidates < 0 or batch_scenes < 0:
    raise AllPairsError("need --scenes >= 1, --time-limit > 0, --max-candidates >= 0 "
                        "and --batch-scenes >= 0")
  if bin_mode not in BIN_MODES or bins < 1:
    raise AllPairsError(f"need --bins >= 1 and --bin-mode in {BIN_MODES}")
  fm, bundle = _load_model(task_name, checkpoint)  # fail before any planning
  task = tasks.get_task(task_name)
  if scenes is None:
    scenes = bench.load_scenes(task_name, scenes_path)
  num = min(int(num_scenes), len(scenes.obstacles))
  if scene_ids is None:
    ids, which = list(range(num)), f"the first {num} scenes"
  else:
    ids = sorted({int(i) for i in scene_ids})
    bad = [i for i in ids if not 0 <= i < len(scenes.obstacles)]
    if not ids or bad:
      raise AllPairsError(f"scene ids {bad or 'none given'}: the task has scenes 0-"
                          f"{len(scenes.obstacles) - 1}; pass --scene-ids as a comma list of those")
    which = f"scenes {ids}"
  try:
    cfg = ptasks.planner_config(capacity=capacity, max_capacity=max_capacity, shortcut_iters=shortcut_iters)
  except ValueError as e:  # names the setting (CBiRRTConfig checks them all)
    raise AllPairsError(f"{e} (command line: --capacity / --max-capacity / --shortcut-iters)") from e
  fns = ptasks.task_fns(task)
  settings = {"time_limit": float(time_limit), "max_iters": max_iters,
              "max_candidates": int(max_candidates), "seed": int(seed),
              "batch_scenes": int(batch_scenes), "tol": ptasks.DEFAULT_TOL,
              "margin": ptasks.DEFAULT_MARGIN, "planner_config": dataclasses.asdict(cfg),
              "scenes": bench.scenes_id(scenes)}
  path = record_path(out, task_name)
  rec = _load_record(path, task_name, settings)
  env = bench.environment()
  if command is not None:
    env["command"] = command
  sq = np.asarray(scenes.start_q, np.float32)
  gq = np.asarray(scenes.goal_q, np.float32)

  pending = [i for i in ids if str(i) not in rec["scenes"]]
  if pending:
    params = ptasks.stack_params(
        [ptasks.scene_params(task, np.asarray(scenes.obstacles[i])) for i in pending])
    ok_fn = ptasks.candidate_ok(task, fns)
    smask = np.asarray(scenes.start_mask, bool)[pending] & np.asarray(ok_fn(sq[pending], params))
    gmask = np.asarray(scenes.goal_mask, bool)[pending] & np.asarray(ok_fn(gq[pending], params))
    todo = []
    for r, i in enumerate(pending):
      rng = np.random.default_rng((seed, i, 0xA11))
      todo.append(_Scene(i, np.flatnonzero(_subsample(smask[r], max_candidates, rng)),
                         np.flatnonzero(_subsample(gmask[r], max_candidates, rng)),
                         int(smask[r].sum()), int(gmask[r].sum())))
    for s in todo:
      if not s.num_pairs:
        log(f"[allpairs] {task_name} scene {s.scene}: no start or goal candidate passes the "
            f"planner's check ({s.num_start_ok} starts, {s.num_goal_ok} goals): skipped")
        rec["scenes"][str(s.scene)] = _entry(s, None, None, None)
    todo = [s for s in todo if s.num_pairs]
    chunk = int(batch_scenes) or max(len(todo), 1)
    groups = [todo[k:k + chunk] for k in range(0, len(todo), chunk)]
    width = max((sum(s.num_pairs for s in g) for g in groups), default=0)
    bar = tqdm(total=sum(s.num_pairs for s in todo), desc=f"{task_name} all pairs",
               unit="pair", disable=not progress, dynamic_ncols=True)
    plan_fn = plan_fn or cbirrt.plan
    root = jax.random.PRNGKey(seed)
    row = {i: r for r, i in enumerate(pending)}
    for group in groups:
      starts, goals, rows, scene_ids, pair_ids = [], [], [], [], []
      for s in group:
        a, b = cbirrt.pair_grid(jnp.asarray(sq[s.scene, s.start_index]),
                                jnp.asarray(gq[s.scene, s.goal_index]))
        starts.append(np.asarray(a))
        goals.append(np.asarray(b))
        rows += [row[s.scene]] * s.num_pairs
        scene_ids += [s.scene] * s.num_pairs
        # The pair's key depends on (seed, scene, its original candidate indices) only.
        pair_ids.append((s.start_index[:, None] * sq.shape[1] + s.goal_index[None]).ravel())
      real = len(rows)
      pad = width - real  # frozen copies of the first problem: one compiled batch size
      starts = np.concatenate(starts + [np.repeat(starts[0][:1], pad, 0)])
      goals = np.concatenate(goals + [np.repeat(goals[0][:1], pad, 0)])
      take = np.array(rows + [rows[0]] * pad)
      bparams = jax.tree.map(lambda x: x[take], params)
      keys = jax.vmap(lambda sc, pr: jax.random.fold_in(jax.random.fold_in(root, sc), pr))(
          jnp.asarray(scene_ids + [scene_ids[0]] * pad),
          jnp.asarray(np.concatenate(pair_ids + [np.zeros(pad, np.int64)])))
      budget = np.full(width, np.iinfo(np.int32).max if max_iters is None else max_iters,
                       np.int64)
      budget[real:] = 0
      done0 = bar.n

      def on_progress(p, done0=done0, real=real):
        st = p.status[:real]
        bar.n = done0 + int(np.sum(st != cbirrt.Status.TIMEOUT))
        bar.set_postfix(t=f"{p.elapsed_s:.0f}s", solved=int(np.sum(st == cbirrt.Status.SOLVED)),
                        refresh=False)
        bar.update(0)  # redraws at most every mininterval, unlike refresh()

      log(f"[allpairs] {task_name}: planning {real} pairs of {len(group)} scenes in one batch "
          f"({pad} padding), {time_limit:g} s limit (compiling first)")
      res = plan_fn(fns, cfg, starts, goals, bparams, task.lower, task.upper, keys,
                    time_limit=float(time_limit), max_iters=budget,
                    progress=on_progress if progress else None)
      bar.n = done0 + real
      bar.refresh()
      info = {"problems": real, "padding": pad, "elapsed_s": float(res.elapsed_s),
              "postprocess_s": float(res.postprocess_s)}
      first = 0
      for s in group:
        rec["scenes"][str(s.scene)] = _entry(s, res, slice(first, first + s.num_pairs), info)
        first += s.num_pairs
      _finish(rec, fm, bundle, sq, gq, ids, seed, bins, bin_mode, env, path)
    bar.close()
  if not any(e["num_pairs"] for k, e in rec["scenes"].items() if int(k) in ids):
    raise AllPairsError(f"{task_name}: none of {which} has a start and a goal "
                        "candidate that pass the planner's check: nothing to study")
  # The environment is the one of the last planning run (a resume that plans nothing keeps
  # it); the distances and the summary are this run's (``scoring``: which model, commit and
  # command scored the stored connectivity, e.g. a new model on an old matrix).
  rec["scoring"] = env
  return _finish(rec, fm, bundle, sq, gq, ids, seed, bins, bin_mode,
                 rec.get("environment", env), path)


def _entry(s: _Scene, res, sl: slice | None, info: dict | None) -> dict:
  """A scene's record entry from its slice of the batch's PlanResult (None: no pairs)."""
  from jaxconn.planning import cbirrt
  e = {"scene": s.scene, "start_index": s.start_index.tolist(),
       "goal_index": s.goal_index.tolist(), "num_start_ok": s.num_start_ok,
       "num_goal_ok": s.num_goal_ok, "num_pairs": s.num_pairs, "batch": info}
  shape = (len(s.start_index), len(s.goal_index))
  if res is None:
    return {**e, "connected": [], "status": [], "time_s": [], "iterations": []}
  return {**e, "connected": _matrix(res.success[sl].reshape(shape), int),
          "status": np.array([cbirrt.Status(int(v)).name for v in res.status[sl]]
                             ).reshape(shape).tolist(),
          "time_s": _matrix(res.time_s[sl].reshape(shape)),
          "iterations": _matrix(res.iterations[sl].reshape(shape), int)}


def _finish(rec, fm, bundle, sq, gq, ids, seed, bins, bin_mode, env, path) -> dict:
  """Distances and top-1 picks per scene (of the scene ids ``ids``), the summary; writes the
  record."""
  ids = set(ids)
  entries = [e for k, e in sorted(rec["scenes"].items(), key=lambda kv: int(kv[0]))
             if e["num_pairs"] and int(k) in ids]
  for e in entries:
    a, b = sq[e["scene"], e["start_index"]], gq[e["scene"], e["goal_index"]]
    e["feature_distance"] = _matrix(fm.distance(a[:, None], b[None]))
    e["joint_distance"] = _matrix(np.linalg.norm(
        a[:, None].astype(np.float64) - b[None].astype(np.float64), axis=-1))
  if entries:  # top-1 picks among the planned candidates, as jaxconn.bench picks
    ks, kg = sq.shape[1], gq.shape[1]
    smask = np.zeros((len(entries), ks), bool)
    gmask = np.zeros((len(entries), kg), bool)
    for r, e in enumerate(entries):
      smask[r, e["start_index"]] = gmask[r, e["goal_index"]] = True
    ids = [e["scene"] for e in entries]
    for strategy in bench.STRATEGIES:
      i, j = bench.select_pairs(strategy, sq[ids], smask, gq[ids], gmask, seed=seed,
                                scene_ids=ids, model=fm)
      for e, a, b in zip(entries, i, j):
        ia, jb = e["start_index"].index(int(a)), e["goal_index"].index(int(b))
        e.setdefault("top1", {})[strategy] = {
            "start_index": int(a), "goal_index": int(b),
            "connected": bool(e["connected"][ia][jb])}
  rec.update(environment=env, checkpoint=bundle,
             summary=summarize(entries, bins=bins, bin_mode=bin_mode))
  bench._write_json(path, rec)
  return rec


def summarize(entries: Sequence[dict], bins: int = 10, bin_mode: str = "count") -> dict:
  """Record entries (with distances and top-1 picks) -> the summary metrics."""
  y = [np.asarray(e["connected"], bool).ravel() for e in entries]
  d = {m: [np.asarray(e[f"{m}_distance"], np.float64).ravel() for e in entries]
       for m in METRICS}
  labels = np.concatenate(y) if y else np.zeros(0, bool)
  out = {"scenes": len(entries), "scene_ids": [e["scene"] for e in entries],
         "pairs": int(labels.size), "connected": int(labels.sum()),
         "connection_rate": float(labels.mean()) if labels.size else None,
         "scenes_any_connected": int(sum(v.any() for v in y)),
         "scenes_both_classes": int(sum(v.any() and not v.all() for v in y)),
         "status_counts": dict(sorted(_count(
             s for e in entries for r in e["status"] for s in r).items())),
         "auc": {}, "top1": {}}
  for m in METRICS:
    per_scene = [auc(-dm, ym) for dm, ym in zip(d[m], y)]
    per_scene = [a for a in per_scene if a is not None]
    out["auc"][m] = {
        "pooled": auc(-np.concatenate(d[m]), labels) if labels.size else None,
        "per_scene_mean": float(np.mean(per_scene)) if per_scene else None,
        "per_scene_n": len(per_scene)}
  for s in bench.STRATEGIES:
    hits = sum(e["top1"][s]["connected"] for e in entries)
    out["top1"][s] = {"success": int(hits), "n": len(entries),
                      "rate": hits / len(entries) if entries else None}
  out["top1"]["oracle"] = {"success": out["scenes_any_connected"], "n": len(entries),
                           "rate": out["scenes_any_connected"] / len(entries)
                           if entries else None}
  out["top1"]["uniform_pair_expected"] = (float(np.mean([v.mean() for v in y]))
                                          if entries else None)
  if labels.size:
    cal = calibration(np.exp(-np.concatenate(d["feature"])), labels, bins, bin_mode)
  else:
    cal = []
  out["calibration"] = {"mode": bin_mode, "bins": cal, "ece": expected_calibration_error(cal)}
  return out


def _count(items) -> dict:
  counts: dict = {}
  for x in items:
    counts[x] = counts.get(x, 0) + 1
  return counts


# --------------------------------------------------------------- reports ---


def _num(x, fmt="{:.3f}") -> str:
  return "-" if x is None else fmt.format(x)


def write_report(rec: dict, out: str | os.PathLike) -> list[pathlib.Path]:
  """Record -> allpairs_<task>.md and allpairs_<task>.png under ``out``."""
  task, sm, st, env = rec["task"], rec["summary"], rec["settings"], rec["environment"]
  top = sm["top1"]
  lines = [
      f"# All-pairs study: `{task}` (observed connectivity of every start x goal pair)", "",
      f"- device {env.get('device')}, jax {env.get('jax')}, mujoco {env.get('mujoco')}, "
      f"commit {env.get('git_commit')}; command `{env.get('command')}`",
      f"- {sm['scenes']} scenes, at most {st['max_candidates'] or 'all'} candidates per side, "
      f"{sm['pairs']} pairs; limit {st['time_limit']:g} s (batch wall clock, "
      f"scenes per batch: {st['batch_scenes'] or 'all'}), max_iters {st['max_iters']}; "
      f"model `{rec.get('checkpoint')}`",
      *([f"- distances and summary scored by commit {rec['scoring'].get('git_commit')}: "
         f"`{rec['scoring'].get('command')}` (the connectivity is the planning run's above)"]
        if rec.get("scoring", env).get("command") != env.get("command") else []),
      f"- observed connected: {sm['connected']} / {sm['pairs']} pairs "
      f"({_num(sm['connection_rate'], '{:.1%}')}); scenes with a connected pair "
      f"{sm['scenes_any_connected']}, with both classes {sm['scenes_both_classes']}; "
      f"statuses {sm['status_counts']}",
      "- a timeout counts as not observed connected: C is a lower bound on connectivity",
      *([f"- {sm['status_counts']['FULL']} pairs filled their {st['planner_config']['capacity']:,}-node "
         "trees before the limit (FULL, not connected here either): raise --capacity or let the "
         "trees grow with --max-capacity for a limit this long"]
        if sm["status_counts"].get("FULL") and not st["planner_config"].get("max_capacity") else []),
      "",
      "| score | ROC-AUC pooled | ROC-AUC per scene (mean) | scenes | top-1 success |",
      "|---|---|---|---|---|"]
  for m, name in (("feature", "Feature-Space (-feature distance)"),
                  ("joint", "Joint-Space (-joint distance)")):
    a = sm["auc"][m]
    lines.append(f"| {name} | {_num(a['pooled'])} | {_num(a['per_scene_mean'])} | "
                 f"{a['per_scene_n']} | {top[m]['success']}/{top[m]['n']} |")
  lines += [f"| Random (bench seeding) | - | - | - | {top['random']['success']}/"
            f"{top['random']['n']} |",
            f"| Oracle (any connected pair) | - | - | - | {top['oracle']['success']}/"
            f"{top['oracle']['n']} |", "",
            f"Uniformly random pair, expected top-1 success: "
            f"{_num(top['uniform_pair_expected'], '{:.1%}')}.", "",
            f"Calibration of P = exp(-feature distance), {sm['calibration']['mode']} bins "
            f"(ECE {_num(sm['calibration']['ece'])}):", "",
            "| P range | pairs | mean P | observed rate |", "|---|---|---|---|"]
  for b in sm["calibration"]["bins"]:
    lines.append(f"| {b['lo']:.3f}-{b['hi']:.3f} | {b['count']} | {_num(b['mean_p'])} | "
                 f"{_num(b['rate'])} |")
  lines += ["", "Per scene (AUC '-' where the scene has one class only; top-1: 1 = the pick "
            "was observed connected):", "",
            "| scene | pairs | connected | AUC feature | AUC joint | top-1 random / joint / "
            "feature |", "|---|---|---|---|---|---|"]
  for e in _summarized(rec):
    y = np.asarray(e["connected"], bool)
    aucs = [auc(-np.asarray(e[f"{m}_distance"], float), y) for m in METRICS]
    picks = " / ".join(str(int(e["top1"][s]["connected"])) for s in bench.STRATEGIES)
    lines.append(f"| {e['scene']} | {e['num_pairs']} | {int(y.sum())} | {_num(aucs[0])} | "
                 f"{_num(aucs[1])} | {picks} |")
  md = record_path(out, task, "md")
  atomic_write(md, lambda f: f.write("\n".join(lines) + "\n"))
  return [md, _plot(rec, record_path(out, task, "png"))]


def _summarized(rec: dict) -> list[dict]:
  """The record's entries that its summary covers."""
  return [rec["scenes"][str(i)] for i in rec["summary"]["scene_ids"]]


def _plot(rec: dict, path: pathlib.Path) -> pathlib.Path:
  import matplotlib
  matplotlib.use("Agg")
  import matplotlib.pyplot as plt
  sm = rec["summary"]
  fig, (ax, ax2) = plt.subplots(1, 2, figsize=(9.5, 4.2))
  ax.plot([0, 1], [0, 1], "k--", lw=0.8, label="perfect calibration")
  full = [b for b in sm["calibration"]["bins"] if b["count"]]
  if full:
    x, yv = [b["mean_p"] for b in full], [b["rate"] for b in full]
    n = np.array([b["count"] for b in full])
    err = [math.sqrt(max(r * (1 - r), 1e-12) / c) for r, c in zip(yv, n)]
    ax.errorbar(x, yv, yerr=err, fmt="o-", color="tab:orange", ms=4, capsize=2,
                label=f"{sm['calibration']['mode']} bins (ECE {_num(sm['calibration']['ece'])})")
    for xi, yi, c in zip(x, yv, n):
      ax.annotate(str(c), (xi, yi), textcoords="offset points", xytext=(3, 5), fontsize=7)
  # Both axes end a little above the largest P or rate seen (a small model's P and a short
  # limit's rates can all be < 0.1), so the diagonal stays at 45 degrees.
  top = max([b["hi"] for b in full] + [b["rate"] for b in full], default=1.0)
  lim = min(1.0, max(0.1, 1.25 * top))
  ax.set(xlim=(0, lim), ylim=(-0.02 * lim, lim), aspect="equal",
         xlabel="predicted P = exp(-feature distance)", ylabel="observed connection rate",
         title="calibration (labels: pairs per bin)")
  ax.legend(fontsize=7, loc="upper left")
  ax2.plot([0, 1], [0, 1], "k:", lw=0.8)
  entries = _summarized(rec)
  y = np.concatenate([np.asarray(e["connected"], bool).ravel() for e in entries])
  if y.any() and not y.all():
    for m, color in (("feature", "tab:orange"), ("joint", "tab:blue")):
      d = np.concatenate([np.asarray(e[f"{m}_distance"], float).ravel() for e in entries])
      fpr, tpr = roc_curve(-d, y)
      ax2.plot(fpr, tpr, color=color, label=f"-{m} distance (AUC {_num(sm['auc'][m]['pooled'])})")
    ax2.legend(fontsize=7, loc="lower right")
  ax2.set(xlim=(0, 1), ylim=(0, 1), xlabel="false positive rate", ylabel="true positive rate",
          title=f"ROC, pooled ({sm['connected']}/{sm['pairs']} connected)")
  fig.suptitle(f"all-pairs study: {rec['task']}, {sm['scenes']} scenes, "
               f"{rec['settings']['time_limit']:g} s limit", fontsize=9)
  fig.tight_layout()
  atomic_write(path, lambda f: fig.savefig(f, dpi=120, format="png"), mode="wb")
  plt.close(fig)
  return path


# ------------------------------------------------------------------- CLI ---


def main(argv: Sequence[str] | None = None) -> int:
  p = argparse.ArgumentParser(prog="python -m jaxconn.allpairs",
                              description=__doc__.split("\n\n")[0],
                              formatter_class=argparse.RawDescriptionHelpFormatter)
  p.add_argument("--task", required=True, help=f"one of {', '.join(bench.ALL_TASKS)} or a registered task")
  p.add_argument("--scenes", type=int, default=10, help="first N scenes")
  p.add_argument("--scene-ids", default=None,
                 help="comma list of scene ids to study instead of the first N (e.g. 12,21,25)")
  p.add_argument("--time-limit", type=float, default=10.0,
                 help="seconds = wall clock of each batched search")
  p.add_argument("--max-iters", type=int, default=None, help="per-pair iteration budget")
  p.add_argument("--max-candidates", type=int, default=8,
                 help="at most this many start and goal candidates per scene (0: all)")
  p.add_argument("--checkpoint", default="runs/{task}",
                 help="run dir or bundle; '{task}' is replaced (default runs/{task})")
  p.add_argument("--out", default="results", help="output directory")
  p.add_argument("--scenes-path", default=None,
                 help="scene .npz or folder (default: jaxconn.scenes' packaged files)")
  p.add_argument("--batch-scenes", type=int, default=0,
                 help="scenes per batched plan call (0: all in one)")
  p.add_argument("--capacity", type=int, default=8192, help="tree capacity (nodes)")
  p.add_argument("--max-capacity", type=int, default=0,
                 help="full trees grow up to this many nodes (0: no growth; the benchmark's "
                      "100 s queries use 262144)")
  p.add_argument("--shortcut-iters", type=int, default=0, help="planner shortcutting rounds")
  p.add_argument("--bins", type=int, default=10, help="calibration bins")
  p.add_argument("--bin-mode", default="count", choices=BIN_MODES,
                 help="equal-count or equal-width calibration bins")
  p.add_argument("--seed", type=int, default=0)
  p.add_argument("--no-progress", action="store_true")
  args = p.parse_args(argv)
  argv = sys.argv[1:] if argv is None else list(argv)
  try:
    ids = None if args.scene_ids is None else [int(i) for i in args.scene_ids.split(",") if i]
  except ValueError:
    p.error(f"--scene-ids must be a comma list of integers, got {args.scene_ids!r}")
  try:
    rec = run(args.task, num_scenes=args.scenes, time_limit=args.time_limit,
              max_candidates=args.max_candidates, checkpoint=args.checkpoint, out=args.out,
              seed=args.seed, batch_scenes=args.batch_scenes, max_iters=args.max_iters,
              capacity=args.capacity, max_capacity=args.max_capacity,
              shortcut_iters=args.shortcut_iters, bins=args.bins,
              bin_mode=args.bin_mode, scenes_path=args.scenes_path,
              scene_ids=ids, progress=not args.no_progress,
              command=" ".join(["python -m jaxconn.allpairs"] + argv))
  except (AllPairsError, bench.BenchError) as e:
    raise SystemExit(f"jaxconn.allpairs: {e}") from e
  for path in [record_path(args.out, args.task)] + write_report(rec, args.out):
    print(f"[allpairs] wrote {path}")
  return 0


if __name__ == "__main__":
  sys.exit(main())
