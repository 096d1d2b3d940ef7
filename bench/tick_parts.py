"""Where one query's tick goes: the planner's parts timed alone, beside the whole tick.

    python bench/tick_parts.py [--task fixed_orientation] [--scene 16] [--reps 2000]
                               [--search-s 20] [--out results/tick_parts_cpu]

A tick of ``cbirrt.plan`` advances every running problem by one constrained step: begin an
extension where the last one ended (a projection: of a fresh sample where one begins, of the
current node otherwise, which stops at its first evaluation; a nearest-node search), propose
the step (its projection) and commit it (the edge check: ``_edge_ok``'s rounds of projected,
checked points, then the node insertion). With one query on a CPU nothing runs beside it, so
the tick is the chain of those parts. Each part here is the planner's own function on one
configuration of the task's scene, vmapped over a batch of one as in the planner, repeated
``--reps`` times inside one jitted ``fori_loop`` (each repetition shifted by a tiny amount so
none is hoisted), so the times are in-program costs without dispatch; every part is timed
before and after the search (a shared host's speed drifts). The whole tick is
``cbirrt.plan`` on the scene's Joint-Space pair for ``--search-s`` seconds (search time over
steps). Writes ``tick_parts.{json,md}`` with the device, versions and command.

What bounds it: a point check is a 7- to 21-joint kinematics walk and the collision model's
pairs (fixed_orientation: 122 closed-form self pairs and 209 capsule-box pairs, each an
18-step golden-section search, some 10^5 floating-point operations a point); on the 2-core
development VM the measured times are dominated by per-operation overhead of XLA's CPU runtime
(each fused kernel and each loop iteration a separate call), which the HLO size beside each
part makes explicit (instructions of its compiled timing program), while on a busy 16-core
Xeon a step's cost grew with its edge points (results/cpu_step_fo).
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
  sys.path.insert(0, str(ROOT))
# pylint: disable=wrong-import-position
import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402

from jaxconn import _io, bench, scenes as scenes_lib, tasks  # noqa: E402
from jaxconn.planning import cbirrt, tree as tree_lib  # noqa: E402
from jaxconn.planning import tasks as ptasks  # noqa: E402


def in_program(fn, args, reps: int):
  """fn(*args) repeated ``reps`` times in one jitted loop -> (timer () -> ms per call, HLO lines)."""
  def loop(*args):
    def body(i, acc):
      # small float leaves only: shifting a tree's node array would add a pass over it
      shift = jax.tree.map(lambda a: a + (1e-9 * i).astype(a.dtype)
                           if jnp.issubdtype(a.dtype, jnp.floating) and a.size <= 256 else a,
                           args)
      out = fn(*shift)
      return acc + sum(jnp.sum(jnp.asarray(x, jnp.float32)) for x in jax.tree.leaves(out))
    return jax.lax.fori_loop(0, reps, body, jnp.float32(0))
  compiled = jax.jit(loop).lower(*args).compile()
  ops = compiled.as_text().count("\n  ")  # instructions over all computations (a rough size)
  jax.block_until_ready(compiled(*args))

  def timer() -> float:
    best = np.inf
    for _ in range(3):
      t0 = time.perf_counter()
      jax.block_until_ready(compiled(*args))
      best = min(best, time.perf_counter() - t0)
    return 1e3 * best / reps
  return timer, ops


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("--task", default="fixed_orientation")
  p.add_argument("--scene", type=int, default=16)
  p.add_argument("--reps", type=bench.positive(int), default=2000)
  p.add_argument("--search-s", type=bench.positive(float), default=20.0)
  p.add_argument("--out", default="results/tick_parts_cpu")
  args = p.parse_args(argv)
  task = tasks.get_task(args.task)
  scenes = scenes_lib.load_scenes(args.task)
  if not 0 <= args.scene < len(scenes.obstacles):
    p.error(f"--scene must be in 0-{len(scenes.obstacles) - 1}")
  fns = ptasks.task_fns(task)
  cfg = ptasks.planner_config(capacity=32768, max_capacity=262144)  # the benchmark's trees
  params = ptasks.stack_params([ptasks.scene_params(task, np.asarray(scenes.obstacles[args.scene]))])
  one = jax.tree.map(lambda x: x[0], params)
  lower, upper = jnp.asarray(task.lower), jnp.asarray(task.upper)
  sq, gq = np.asarray(scenes.start_q[args.scene]), np.asarray(scenes.goal_q[args.scene])
  si, gi = bench.select_pairs("joint", sq[None], scenes.start_mask[args.scene][None], gq[None],
                              scenes.goal_mask[args.scene][None])
  q0, qg = jnp.asarray(sq[si[0]]), jnp.asarray(gq[gi[0]])
  d = qg - q0
  q_raw = q0 + cfg.step * d / jnp.linalg.norm(d)  # one unprojected step toward the goal
  q1 = fns.project(q_raw, one)[0]
  sample = jax.random.uniform(jax.random.PRNGKey(0), q0.shape, q0.dtype, lower, upper)
  b = lambda x: x[None]  # noqa: E731  (a batch of one, as the planner vmaps)
  v = lambda f: jax.vmap(f)  # noqa: E731
  parts = {
      "project from one step off (the step's projection)":
          (v(lambda q, pr: fns.project(q, pr)), (b(q_raw), params), 1.0),
      "project a node on the manifold (a tick that begins nothing)":
          (v(lambda q, pr: fns.project(q, pr)), (b(q0), params), None),
      "project a uniform sample (a tick that begins an EXTEND)":
          (v(lambda q, pr: fns.project(q, pr)), (b(sample), params), None),
      "point check (limits, kinematics, collision, residual)":
          (v(lambda q, pr: cbirrt._point_ok(fns, cfg, q, pr, lower, upper, cbirrt._STRICT)),
           (b(q1), params), None),
      "edge check of one step (the commit's _edge_ok, end point included)":
          (v(lambda a, c, pr: cbirrt._edge_ok(fns, cfg, a, c, pr, lower, upper, True,
                                               check_end=True)), (b(q0), b(q1), params), 1.0),
  }
  timers = []  # (name, timer, HLO lines, per tick): compiled first, timed around the search
  for name, (fn, fargs, per_tick) in parts.items():
    timers.append((name, *in_program(fn, fargs, args.reps), per_tick))
  rng = np.random.default_rng(0)
  for size in (1024, 16384, 131072):
    nodes = jnp.asarray(rng.uniform(-2, 2, (1, 2, size, q0.shape[0])), jnp.float32)
    trees = tree_lib.TreePair(nodes=nodes, parent=jnp.zeros((1, 2, size), jnp.int32),
                              size=jnp.full((1, 2), size, jnp.int32))
    fn = v(lambda tr, q, size=size: tree_lib.nearest(tr, jnp.int32(0), q, limit=size))
    timers.append((f"nearest node among {size:,} (once per extension begun)",
                   *in_program(fn, (trees, b(q1)), max(10, args.reps // max(1, size // 1024))),
                   None))
  before = [t() for _, t, _, _ in timers]
  # the whole tick: the planner on the scene's Joint-Space pair
  keys = jax.random.PRNGKey(0)[None]
  res = cbirrt.plan(fns, cfg, b(q0), b(qg), params, task.lower, task.upper, keys,
                    time_limit=float(args.search_s))
  ticks = int(np.max(res.steps))
  tick_ms = 1e3 * float(res.elapsed_s) / max(ticks, 1)
  after = [t() for _, t, _, _ in timers]
  rows = [dict(part=name, ms=0.5 * (x + y), ms_before=x, ms_after=y, hlo_ops=ops,
               per_tick=per_tick)
          for (name, _, ops, per_tick), x, y in zip(timers, before, after)]
  for r in rows:
    print(f"[tick_parts] {r['part']}: {1e3 * r['ms_before']:.1f} / {1e3 * r['ms_after']:.1f} us "
          f"before / after the search ({r['hlo_ops']} HLO lines)", flush=True)
  print(f"[tick_parts] whole tick: {1e3 * tick_ms:.1f} us over {ticks} ticks "
        f"({int(res.iterations[0])} iterations, {cbirrt.Status(int(res.status[0])).name})", flush=True)
  per = sum(r["ms"] * r["per_tick"] for r in rows if r["per_tick"])
  env = bench.environment()
  summary = dict(task=args.task, scene=args.scene, reps=args.reps, parts=rows,
                 tick_ms=tick_ms, ticks=ticks, iterations=int(res.iterations[0]),
                 status=cbirrt.Status(int(res.status[0])).name,
                 extensions_per_tick=2 * int(res.iterations[0]) / max(ticks, 1),
                 step_and_edge_ms=per, environment=env,
                 command=" ".join(["python bench/tick_parts.py"] + (argv or sys.argv[1:])))
  out = pathlib.Path(args.out)
  out.mkdir(parents=True, exist_ok=True)
  _io.atomic_write(out / "tick_parts.json", lambda f: json.dump(summary, f, indent=1))
  lines = [f"# Where one `{args.task}` query's tick goes (scene {args.scene}, Joint-Space pair)", "",
           f"`{summary['command']}`", "",
           f"Device {env['device']} on {env.get('host_cpu_model')}, {env['host_cores']} core(s) usable, "
           f"jax {env['jax']}, mujoco {env['mujoco']}, commit {env['git_commit']}"
           + (f", XLA_FLAGS `{env['xla_flags']}`" if env.get("xla_flags") else "") + ".", "",
           "| part | us per call (in-program), before / after the search | HLO lines of its "
           "timing program | per tick |", "|---|---|---|---|"]
  for r in rows:
    lines.append(f"| {r['part']} | {1e3 * r['ms_before']:.1f} / {1e3 * r['ms_after']:.1f} | "
                 f"{r['hlo_ops']} | {'1' if r['per_tick'] else '-'} |")
  lines += ["", f"The whole tick (the planner, {summary['status']} after {ticks:,} ticks, "
            f"{summary['iterations']:,} iterations: an extension begins every "
            f"{1 / max(summary['extensions_per_tick'], 1e-9):.1f} ticks): "
            f"**{1e3 * tick_ms:.1f} us**; the step's projection and edge check alone: "
            f"{1e3 * per:.1f} us ({per / tick_ms:.0%} of it; the mean of the times before and "
            f"after)."]
  _io.atomic_write(out / "tick_parts.md", lambda f: f.write("\n".join(lines) + "\n"), mode="w")
  print(f"[tick_parts] wrote {out / 'tick_parts.md'}")
  return 0


if __name__ == "__main__":
  sys.exit(main())
