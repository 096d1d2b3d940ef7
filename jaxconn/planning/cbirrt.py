"""Batched projection-based bidirectional RRT (CBiRRT, Berenson et al. 2009).

``plan`` solves B independent constrained planning problems at once (the batch
axis is anything: scenes x strategies x candidate pairs, or the S*G pairs of
one scene, see ``pair_grid``). It is generic over the constraint and the
collision checker, given as pure JAX functions of ONE configuration
(``ConstrainedFns``) and a per-problem ``params`` pytree.

With ``ConstrainedFns.chart`` (a ``LatentChart``: a learned encoder / decoder
of the manifold) the same machine is the latent-space planner of the paper's
"Latent Motion" columns: nodes carry [q, z], samples come from the latent
prior, extensions steer in z (or, with probability ``chart.jump_prob``, in q
as below), and every node and edge passes exactly the checks described here.

Algorithm (per problem, standard CBiRRT): tree 0 is rooted at the start, tree
1 at the goal. Iteration i draws ``q_rand`` uniformly in the joint limits
(projected onto the manifold when ``project_samples``), extends tree
``i % 2`` from its nearest node toward it, then extends the other tree from its
nearest node toward the node that extension reached (CONNECT). An extension
repeats constrained steps: move at most ``step`` toward the target, project,
and stop on projection failure, an invalid point or edge, no progress toward
the target, a projected step longer than ``lam * step``, reaching the target
or ``max_extend_steps`` steps. CONNECT reaching its target joins the trees.

Edges (manifold-faithful validation, choice (b) of the design brief): the edge
between two nodes is the projected chord of ``path.edge_points``; every
interior point must project, lie within the limits, pass ``valid`` and have
``|residual| <= residual_tol``, and consecutive points must be at most
``edge_resolution`` apart (2-norm). The returned path is densified through the
same points and re-validated, so the straight segments a user interpolates
between its waypoints are at most ``edge_resolution`` long, with both ends on
the manifold and valid.

Batching without lock-step waste: each problem is a small state machine and
the jitted loop advances every problem by one constrained *step* per tick
(starting a new extension, with its nearest-neighbour query, whenever the
previous one ended), so no problem idles while another finishes a long
extension. The host calls one jitted chunk of ticks at a time, checks the wall
clock between chunks and records when each problem was solved; solved or
failed problems are frozen (no-ops). Chunk lengths are traced, so adapting them
never recompiles. The batch is sharded over all visible devices (``plan``'s
``mesh``); each device advances its own shard, with no per-tick communication. Each problem's result depends only on its key, start, goal
and params, not on the batch, the chunking or the device speed (a run stopped
by the time limit can differ in how far it got), up to float rounding between
differently shaped compiled programs (none seen on the toys, where the tests
require bit-identical results).

Timing: ``plan`` compiles everything before its clock starts. ``time_s[b]`` is
the wall time from the start of the search to the end of the chunk in which
problem b was solved (chunks last about ``target_chunk_s``, so this is
conservative by at most one chunk); in a batch, the B problems share the
device, so it is the batch's time, not a single query's (``lanes``: OR-parallel
searches of each query, for the latency of one query on a device that one
search leaves idle; see ``plan``). Path post-processing
(extraction, shortcutting, densification, re-validation) runs once after the
search and is reported as ``postprocess_s`` for the whole batch; the solved
paths are shortcut a few at a time (``_SHORTCUT_LANES``: unsolved problems cost
nothing there) with the same batch-wide edge sizing as the search.

Tree growth: trees have a fixed capacity inside the jitted loop (a full tree
ends its problem with FULL). With ``max_capacity > capacity`` the host loop
grows them instead: a chunk never has more ticks than the fullest tree has free
slots (a tick adds at most one node), and when fewer than an eighth of its
slots are free every tree of the batch grows eightfold (zero-padded, up to
``max_capacity``) and the programs for the new size are compiled, with the
clock paused (``PlanResult.grow_s``). Growth changes no result: the nearest-node
search and every other step read only filled slots, so a problem that never
filled its trees behaves exactly as without growth, and one that would have
filled them goes on searching (until solved, the time limit or the ceiling).
Post-processing keeps the programs compiled before the search: the extracted
paths are cut to the initial width whenever the longest one still fits it with
the shortcut's headroom (``_post_width``), which a grown tree's path almost
always does.

Compaction: a batch's tick costs as much as its widest work (masked rows still
compute, and every while loop runs to its slowest row), so a batch whose queries
have mostly finished would go on paying for all of them. At every
``compact_every``-th tick (a fixed tick count, so the points do not depend on the
wall clock) the host gathers the still-searching rows into a narrower batch
(the next power of two, a multiple of the device count) when that is at most a
``_COMPACT_SHRINK``-th of the current width and the current width is at least
``compact_min_width`` (16), compiles the search for it with the
clock paused (``PlanResult.compact_s``) and scatters the rows back into the full
batch for post-processing; ``PlanResult.widths`` lists the widths the search ran at.
On a CPU it changes no result, like growth (XLA:CPU's per-row arithmetic does not
depend on the batch width; the tests require bit-identical results). On a GPU a
program compiled for another width may round differently (different kernels), and
a search that rounds differently diverges: an H200 gave the same query 20,648
extend steps in 1,000 iterations at width 100 and 21,796 alone. There it is off by
default: its tick is bound by latency, not width (the same H200: 1,000 iterations
of one query took 34.5 s at width 100, 27.9 s compacted to width 1, 27.4 s alone;
results/gpu_h200/compaction), so it buys at most ~1.3x for a compile of ~45 s per
width, while on a 2-core CPU it bought 3.1x (results/cpu_compaction).

Between consecutive returned waypoints (both on the manifold within
``residual_tol`` and valid, at most ``edge_resolution`` apart) the straight
segment deviates from the manifold by O(curvature * resolution^2) (about
1e-5 for unit curvature at 0.01) and is collision-free if ``valid`` is
conservative by the distance a point can sweep over half a segment, as
collision margins of a few millimetres are.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import enum
import functools
import math
import time
from collections.abc import Callable
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from jaxconn import sharding
from jaxconn.planning import path as path_lib
from jaxconn.planning import tree as tree_lib

__all__ = [
    "CBiRRTConfig", "ConstrainedFns", "LatentChart", "PlanResult", "PlanState",
    "Progress", "Status", "pair_grid", "plan",
]

_EXTEND, _CONNECT = 0, 1
# Planning-time checks are this much stricter than the final re-validation, so
# float rounding between two compiled programs cannot flip a verdict.
_STRICT = 0.999
_DENSIFY_CHUNK = 256  # edges per densification call (one compiled shape)
# Tree growth factor: every growth recompiles the search (about a minute for a
# Panda task on a 2-core CPU), so grow in few large steps; empty slots cost
# memory only (the nearest-node search reads the filled ones).
_GROWTH = 8
# Compaction: only to a width at most this fraction of the current one (each new width
# compiles the search once: about 30 s on a 2-core CPU or an H100 for a Panda task).
_COMPACT_SHRINK = 4
# Ticks between compaction points (``plan``'s default on a CPU, where a chunk is a tick or
# a few and the points are seconds apart; off elsewhere: ``default_compact_every``).
COMPACT_EVERY = 32
# The narrowest batch that compacts (``plan``'s default): the tail of a small batch rarely
# outlasts the compilation of a narrower one.
COMPACT_MIN_WIDTH = 16
# Solved problems shortcut per call (one compiled shape; padding rows are
# disabled but still evaluated, and on the CPU every row costs its share).
_SHORTCUT_LANES = {"cpu": 8}
_SHORTCUT_LANES_DEFAULT = 256
# Reach of one planning-time edge-check round, in steps (``_edge_chunk``). On a
# CPU every evaluated point costs time, so a round covers about an unstretched
# step (dual_fixed: 12 points; 1.9 -> 1.3-1.7 ms per tick against 1.5, the same
# search); on a GPU a round's latency costs, so it covers steps that their
# projection stretched by up to about 1.4x in one round.
_EDGE_REACH = {"cpu": 1.15}
_EDGE_REACH_DEFAULT = 1.5


def default_compact_every(mesh: jax.sharding.Mesh) -> int:
  """``plan``'s compaction period for a batch on ``mesh``: ``COMPACT_EVERY`` where its
  devices are CPUs, 0 (never) on accelerators (see the module docstring)."""
  platforms = {d.platform for d in np.asarray(mesh.devices).flat}
  return COMPACT_EVERY if platforms == {"cpu"} else 0


class Status(enum.IntEnum):
  """Per-problem outcome."""
  TIMEOUT = 0   # still searching (in a result: stopped by the time limit)
  SOLVED = 1    # trees joined; path returned
  BUDGET = 2    # max_iters iterations spent
  FULL = 3      # a tree ran out of capacity
  INVALID = 4   # start or goal invalid or off the manifold
  REJECTED = 5  # the densified path failed the final re-validation
  SUPERSEDED = 6  # plan(lanes=K) only, inside the search: a sibling lane solved the query


@dataclasses.dataclass(frozen=True)
class LatentChart:
  """A learned chart of the constraint manifold: the latent planner's steering space.

  With ``ConstrainedFns.chart`` set, ``plan`` is the latent-space bidirectional
  RRT (the "Latent Motion" planner of the paper's Table I, after Park et al.
  2024): every tree node holds a configuration q and a latent code z; samples
  are drawn from the latent prior and decoded; an extension steers in the
  latent space (nearest node by latent distance, steps of at most ``step`` in
  z, each decoded and projected onto the manifold) or, with probability
  ``jump_prob`` per extension, in the joint space exactly as CBiRRT does (the
  new nodes' codes are ``encode(q)``). Every node and every edge passes the
  same joint-space checks as CBiRRT's (projection, limits, ``valid``,
  residual, the projected chord at ``edge_resolution``, the ``lam * step``
  length bound in joint space), so the returned paths carry the same
  guarantees; the chart only decides where the trees grow.

  Functions of ONE point, pure JAX; hashable by identity like ``ConstrainedFns``.
  """
  dim: int                                  # d: latent dimension
  encode: Callable[[jax.Array], jax.Array]  # q (n,) -> z (d,)
  decode: Callable[[jax.Array], jax.Array]  # z (d,) -> q (n,), near the manifold
  step: float = 0.1                         # longest latent step (latent units)
  jump_prob: float = 0.1                    # P(an extension steers in joint space)
  sample_scale: float = 1.0                 # latent samples ~ N(0, scale^2 I)


@dataclasses.dataclass(frozen=True)
class ConstrainedFns:
  """The problem's functions; one configuration each, pure JAX, vmap-able.

  Hashable by identity: build it once per task so ``plan`` reuses compiled
  programs.
  """
  # project(q (n,), params) -> (q_proj (n,), ok ()): onto the manifold.
  project: Callable[[jax.Array, Any], tuple[jax.Array, jax.Array]]
  # valid(q (n,), params) -> (): within limits and collision-free.
  valid: Callable[[jax.Array, Any], jax.Array]
  # residual(q (n,), params) -> (m,): constraint residual; None skips the
  # residual checks (then ``project``'s ok is trusted alone).
  residual: Callable[[jax.Array, Any], jax.Array] | None = None
  # A learned chart: ``plan`` becomes the latent-space planner (``LatentChart``).
  chart: LatentChart | None = None


@dataclasses.dataclass(frozen=True)
class CBiRRTConfig:
  """Static planner settings (hashable: a jit static argument)."""
  step: float = 0.1              # delta: longest unprojected step (rad); paper 0.05-0.5
  lam: float = 5.0               # reject projected steps longer than lam * step
  capacity: int = 2048           # C: slots per tree (initial, when growing)
  max_capacity: int = 0          # trees grow up to this many slots (0: never grow)
  max_extend_steps: int = 64     # steps per extension / connect / shortcut steer
  edge_resolution: float = 0.01  # longest gap between checked edge points (2-norm, rad)
  edge_margin: float = 0.9       # chord spacing = margin * resolution (projection stretches it)
  residual_tol: float = 1e-3     # |residual|_2 bound for nodes and edge points
  goal_bias: float = 0.0         # probability of extending toward the other root
  project_samples: bool = True   # project q_rand onto the manifold first
  reach_eps: float = 1e-6        # "reached the target" distance (2-norm)
  steps_per_chunk: int = 128     # ticks in the first chunk (later adapted)
  shortcut_iters: int = 50       # shortcut rounds per solved path (0: none)

  def __post_init__(self):
    """Raises ValueError naming the first unusable setting and what would work."""
    def need(ok, what):
      if not ok:
        raise ValueError(f"CBiRRTConfig: {what}")
    need(self.step > 0 and math.isfinite(self.step), f"step must be a finite length > 0 (rad), got {self.step}")
    need(self.lam >= 1 and math.isfinite(self.lam), f"lam must be >= 1 (a projected step may be lam * step long), got {self.lam}")
    need(int(self.capacity) == self.capacity and self.capacity >= 2,
         f"capacity must be an int >= 2 (slots per tree, the root included), got {self.capacity}")
    need(int(self.max_capacity) == self.max_capacity and (self.max_capacity == 0 or self.max_capacity >= self.capacity),
         f"max_capacity {self.max_capacity} is below capacity {self.capacity}: give 0 (trees of a fixed "
         "size) or a ceiling >= the starting capacity")
    need(int(self.max_extend_steps) == self.max_extend_steps and self.max_extend_steps >= 1,
         f"max_extend_steps must be an int >= 1, got {self.max_extend_steps}")
    need(self.edge_resolution > 0 and math.isfinite(self.edge_resolution),
         f"edge_resolution must be a finite length > 0 (rad), got {self.edge_resolution}")
    need(0 < self.edge_margin <= 1, f"edge_margin must be in (0, 1], got {self.edge_margin}")
    need(self.residual_tol > 0 and math.isfinite(self.residual_tol),
         f"residual_tol must be finite and > 0, got {self.residual_tol}")
    need(0 <= self.goal_bias <= 1, f"goal_bias is a probability in [0, 1], got {self.goal_bias}")
    need(self.reach_eps > 0, f"reach_eps must be > 0, got {self.reach_eps}")
    need(int(self.steps_per_chunk) == self.steps_per_chunk and self.steps_per_chunk >= 1,
         f"steps_per_chunk must be an int >= 1, got {self.steps_per_chunk}")
    need(int(self.shortcut_iters) == self.shortcut_iters and self.shortcut_iters >= 0,
         f"shortcut_iters must be an int >= 0 (0: no shortcutting), got {self.shortcut_iters}")

  @property
  def capacity_ceiling(self) -> int:
    """The most slots a tree may reach (``capacity`` unless growing)."""
    return max(self.capacity, self.max_capacity)

  @property
  def max_edge_segments(self) -> int:
    """Segments of the longest admissible edge (lam * step)."""
    return max(1, math.ceil(
        self.lam * self.step / (self.edge_resolution * self.edge_margin)))


@struct.dataclass
class PlanState:
  """One problem's search state (a batch of them carries a leading (B,) axis)."""
  trees: tree_lib.TreePair
  key: jax.Array          # (2,) uint32 raw PRNG key.
  status: jax.Array       # () int32 Status; TIMEOUT while searching.
  iteration: jax.Array    # () int32 iterations started (samples drawn).
  phase: jax.Array        # () int32 _EXTEND or _CONNECT: the current extension's role.
  fresh: jax.Array        # () bool the next tick starts a new extension.
  grow: jax.Array         # () int32 tree grown by the current extension.
  cur: jax.Array          # () int32 slot (in tree `grow`) of the extension's end.
  steps: jax.Array        # () int32 steps taken by the current extension.
  total_steps: jax.Array  # () int32 constrained steps taken in all.
  target: jax.Array       # (n,) the current extension's target.
  target_on: jax.Array    # () bool target is on the manifold (may be landed on).
  target_slot: jax.Array  # () int32 CONNECT: target's slot in tree 1 - grow.
  link: jax.Array         # (2,) int32 solved: slots in trees 0 / 1 joined by an edge.
  latent: jax.Array       # () bool the current extension steers in the chart's latent space.


class Progress(NamedTuple):
  """What ``plan`` reports to its ``progress`` callback after every chunk."""
  elapsed_s: float
  status: np.ndarray      # (B,) int Status
  iterations: np.ndarray  # (B,) int


@dataclasses.dataclass
class PlanResult:
  """Host-side (NumPy) results of ``plan``."""
  success: np.ndarray      # (B,) bool: solved and the path passed re-validation.
  status: np.ndarray       # (B,) int Status.
  time_s: np.ndarray       # (B,) s from search start until seen solved; NaN if not.
  iterations: np.ndarray   # (B,) iterations used.
  steps: np.ndarray        # (B,) constrained steps (projection + edge check) taken.
  tree_sizes: np.ndarray   # (B, 2) nodes in the start / goal tree.
  paths: list[np.ndarray]  # B arrays (L_b, n): densified path; (0, n) on failure.
  path_length: np.ndarray  # (B,) joint-space length of paths[b] (2-norm); NaN on failure.
  elapsed_s: float         # search wall time (compilation and tree growth excluded).
  postprocess_s: float     # extraction + shortcutting + densification wall time.
  capacity: int = 0        # slots per tree at the end (> cfg.capacity after growth).
  grow_s: float = 0.0      # wall time spent growing trees and compiling for them.
  setup_s: float = 0.0     # wall time before the clock started (transfers, init, compilation).
  lanes: int = 1           # searches per query (``plan(lanes=K)``); arrays are per query.
  # (B,) steps of the search that gave the result: with lanes, the winning lane's (``steps``
  # sums all lanes). A search takes one step per tick, so this is the length of the chain of
  # dependent steps a device runs for the query, whatever the lanes beside it.
  winner_steps: np.ndarray | None = None
  widths: tuple[int, ...] = ()  # batch widths the search ran at (compaction; rows incl. lanes)
  compact_s: float = 0.0        # wall time spent compacting and compiling for it (clock paused)

  @property
  def path_len(self) -> np.ndarray:
    """(B,) waypoints per path."""
    return np.array([len(p) for p in self.paths], np.int64)

  def padded_paths(self) -> np.ndarray:
    """-> (B, max L, n) paths, each padded by repeating its last waypoint."""
    n = self.paths[0].shape[1]
    size = max(1, int(self.path_len.max(initial=0)))
    out = np.zeros((len(self.paths), size, n), self.paths[0].dtype)
    for b, p in enumerate(self.paths):
      if len(p):
        out[b, :len(p)], out[b, len(p):] = p, p[-1]
    return out


def pair_grid(starts: jax.Array, goals: jax.Array) -> tuple[jax.Array, jax.Array]:
  """starts (S, n), goals (G, n) -> all pairs (S*G, n), (S*G, n); pair s*G + g."""
  num_s, num_g = starts.shape[0], goals.shape[0]
  return jnp.repeat(starts, num_g, axis=0), jnp.tile(goals, (num_s, 1))


def _q(fns: ConstrainedFns, x: jax.Array) -> jax.Array:
  """A tree node (..., W) -> its configuration (..., n) (W = n + d with a chart)."""
  return x if fns.chart is None else x[..., :x.shape[-1] - fns.chart.dim]


def _z(fns: ConstrainedFns, x: jax.Array) -> jax.Array:
  """A tree node (..., n + d) of the latent planner -> its latent code (..., d)."""
  return x[..., x.shape[-1] - fns.chart.dim:]


def _lift(fns: ConstrainedFns, q: jax.Array) -> jax.Array:
  """q (n,) -> its tree node: q itself, or [q, encode(q)] with a chart."""
  if fns.chart is None:
    return q
  return jnp.concatenate([q, fns.chart.encode(q).astype(q.dtype)])


# ----------------------------------------------------------------- checks ---


def _point_ok(fns: ConstrainedFns, cfg: CBiRRTConfig, q: jax.Array, params: Any,
              lower: jax.Array, upper: jax.Array, slack: float) -> jax.Array:
  """q (n,) -> () finite, within limits, valid, |residual| <= slack * tol."""
  ok = jnp.all(jnp.isfinite(q)) & jnp.all(q >= lower) & jnp.all(q <= upper)
  ok &= jnp.asarray(fns.valid(q, params), bool)
  if fns.residual is not None:
    ok &= jnp.linalg.norm(fns.residual(q, params)) <= slack * cfg.residual_tol
  return ok


def _edge(fns: ConstrainedFns, cfg: CBiRRTConfig, qa: jax.Array, qb: jax.Array,
          params: Any, lower: jax.Array, upper: jax.Array, slack: float,
          max_segments: int | None = None
          ) -> tuple[jax.Array, jax.Array, jax.Array]:
  """qa (n,), qb (n,) -> (edge points (M+1, n), segments (), valid ())."""
  points, segments, ok = path_lib.edge_points(
      qa, qb, lambda q: fns.project(q, params), _spacing(cfg),
      max_segments or cfg.max_edge_segments)
  point_ok = jax.vmap(
      lambda q: _point_ok(fns, cfg, q, params, lower, upper, slack))(points[1:-1])
  interior = jnp.arange(1, points.shape[0] - 1) < segments
  gaps = jnp.linalg.norm(jnp.diff(points, axis=0), axis=-1)
  valid = (jnp.all(ok) & jnp.all(point_ok | ~interior)
           & jnp.all(gaps <= slack * cfg.edge_resolution))
  return points, segments, valid


def _spacing(cfg: CBiRRTConfig) -> float:
  return cfg.edge_resolution * cfg.edge_margin


def _edge_chunk(cfg: CBiRRTConfig) -> int:
  """Points the planning-time edge check evaluates per round, for the default
  backend: a step up to about ``_EDGE_REACH`` x ``step`` long needs one round.
  Verdicts do not depend on it, only the work and rounds per tick do."""
  reach = _EDGE_REACH.get(jax.default_backend(), _EDGE_REACH_DEFAULT)
  return max(1, min(math.ceil(reach * cfg.step / _spacing(cfg)), cfg.max_edge_segments) - 1)


class _Step(NamedTuple):
  q: jax.Array        # (n,) the new point (q itself where it did not move).
  ok: jax.Array       # () the step is admissible (point and edge valid).
  reached: jax.Array  # () ok and the new point is the target (within reach_eps).
  moved: jax.Array    # () ok and the new point differs from q.


def _propose(fns: ConstrainedFns, cfg: CBiRRTConfig, x: jax.Array,
             target: jax.Array, target_on: jax.Array, params: Any,
             lower: jax.Array, upper: jax.Array, latent: jax.Array | None = None,
             check_point: bool = True) -> _Step:
  """x (W,), target (W,), target_on () -> step toward target.

  Everything but the edge check (``_with_edge``): a step of at most ``step``,
  projected (or landing on an on-manifold target within one step), making
  progress, not longer than ``lam * step``, at a valid point. ``reached``: at
  the target in the space the step steers in. ``check_point=False`` leaves the
  new point's check to the edge check (``_edge_ok(..., check_end=True)``, which
  evaluates it among its points anyway): the planner's loops then hold one copy
  of the point check (kinematics and collision) instead of two.

  Nodes are q (W = n) or, with ``fns.chart`` (the latent planner), [q, z]
  (W = n + d). There ``latent`` () picks the steering space: z moves by at
  most ``chart.step`` toward the target's code and is decoded; otherwise q
  moves as in CBiRRT and the new code is ``encode(q_new)``. Progress is judged
  in the steering space; the length and point checks are CBiRRT's, in q.
  ``latent=None``: plain configurations x = q whatever ``fns.chart`` (the
  post-processing steers paths whose codes are gone).
  """
  if latent is None:
    fns = dataclasses.replace(fns, chart=None)
  chart = fns.chart
  q, tq = _q(fns, x), _q(fns, target)
  dq = tq - q
  if chart is None:
    dist, step_len = jnp.linalg.norm(dq), cfg.step
  else:
    z, tz = _z(fns, x), _z(fns, target)
    dz = tz - z
    dist = jnp.where(latent, jnp.linalg.norm(dz), jnp.linalg.norm(dq))
    step_len = jnp.where(latent, chart.step, cfg.step)
  there = dist <= cfg.reach_eps
  within = dist <= step_len
  frac = step_len / jnp.maximum(dist, cfg.reach_eps)
  q_raw = jnp.where(within, tq, q + dq * frac)
  if chart is not None:
    z_step = jnp.where(within, tz, z + dz * frac)
    q_raw = jnp.where(latent, chart.decode(z_step).astype(q.dtype), q_raw)
  q_proj, ok_proj = fns.project(q_raw, params)
  land = within & target_on  # the target is on the manifold: step onto it
  q_new = jnp.where(land, tq, q_proj)
  if chart is None:
    x_new, gap = q_new, lambda y: jnp.linalg.norm(tq - y)
  else:
    z_new = jnp.where(land, tz, jnp.where(latent, z_step,
                                           chart.encode(q_new).astype(z.dtype)))
    x_new = jnp.concatenate([q_new, z_new])
    gap = lambda y: jnp.where(latent, jnp.linalg.norm(tz - _z(fns, y)),
                              jnp.linalg.norm(tq - _q(fns, y)))
  length = jnp.linalg.norm(q_new - q)
  ok = land | jnp.asarray(ok_proj, bool)
  ok &= gap(x_new) < dist  # progress
  ok &= length <= cfg.lam * cfg.step
  if check_point:
    ok &= _point_ok(fns, cfg, q_new, params, lower, upper, _STRICT)
  x_new = jnp.where(there, x, x_new)
  ok |= there
  close = gap(x_new) <= cfg.reach_eps
  return _Step(q=x_new, ok=ok, reached=ok & close, moved=ok & ~there)


def _with_edge(step: _Step, edge_ok: jax.Array) -> _Step:
  """Adds the edge check's verdict to a proposed step."""
  return _Step(q=step.q, ok=step.ok & edge_ok, reached=step.reached & edge_ok,
               moved=step.moved & edge_ok)


def _edge_ok(fns: ConstrainedFns, cfg: CBiRRTConfig, qa: jax.Array, qb: jax.Array,
             params: Any, lower: jax.Array, upper: jax.Array,
             active: jax.Array | bool = True, check_end: bool = False) -> jax.Array:
  """The planning-time edge verdict () of qa -> qb: ``_edge``'s (strict slack, up
  to ``max_edge_segments``) on the same points, evaluated ``_edge_chunk(cfg)``
  interior points per round of a while loop that stops at the edge's end or its
  first failure. ``check_end``: qb's point check too (``_edge`` and
  ``_point_ok(qb)``); the rounds then cover qb, so an edge of one segment takes
  a round instead of none.

  One copy of the projection and point checks in the program (a switch over
  static edge sizes held one per size, the bulk of the compile time), and under
  vmap a round costs what a typical step needs; a long edge takes a few rounds.
  ``active`` False: no rounds, verdict False (a finished problem of a batch
  must not keep the loop going).
  """
  chunk, most = _edge_chunk(cfg), cfg.max_edge_segments
  need = jnp.ceil(jnp.linalg.norm(qb - qa) / _spacing(cfg))
  segments = jnp.clip(need, 1, most).astype(jnp.int32)
  bound = _STRICT * cfg.edge_resolution

  last_k = segments if check_end else segments - 1  # the last point checked

  def body(c):
    r, prev, ok = c
    k = 1 + r * chunk + jnp.arange(chunk)
    t = (k / segments).astype(qa.dtype)
    projected, proj_ok = jax.vmap(lambda q: fns.project(q, params))(qa + t[:, None] * (qb - qa))
    interior = k < segments
    points = jnp.where(interior[:, None], projected, qb)  # qb from k = segments on
    point_ok = jax.vmap(
        lambda q: _point_ok(fns, cfg, q, params, lower, upper, _STRICT))(points)
    gaps = jnp.linalg.norm(jnp.diff(jnp.concatenate([prev[None], points]), axis=0), axis=-1)
    ok &= (jnp.all(((jnp.asarray(proj_ok, bool) | ~interior) & point_ok) | (k > last_k))
           & jnp.all(gaps <= bound))
    return r + 1, points[-1], ok

  _, last, ok = jax.lax.while_loop(
      lambda c: c[2] & (1 + c[0] * chunk <= last_k), body,
      (jnp.int32(0), qa, (need <= most) & active))
  return ok & (jnp.linalg.norm(qb - last) <= bound)


def _step(fns: ConstrainedFns, cfg: CBiRRTConfig, q: jax.Array, target: jax.Array,
          target_on: jax.Array, params: Any, lower: jax.Array,
          upper: jax.Array) -> _Step:
  """q (n,), target (n,), target_on () -> one checked constrained step toward target."""
  step = _propose(fns, cfg, q, target, target_on, params, lower, upper)
  return _with_edge(
      step, _edge(fns, cfg, q, step.q, params, lower, upper, _STRICT)[2])


# ----------------------------------------------------------- state machine ---
#
# A tick is three per-problem phases with a batch-wide reduction after the
# first, so that the nearest-node search covers only the slots filled in the
# largest tree being searched (lax.switch over static sizes, index shared by
# the batch), not its capacity; the edge check runs rounds of a few points
# while any edge of the batch needs them (``_edge_ok``). Results do not depend
# on either: every size is large enough.


def _init(fns: ConstrainedFns, cfg: CBiRRTConfig, start: jax.Array,
          goal: jax.Array, key: jax.Array, params: Any, lower: jax.Array,
          upper: jax.Array) -> PlanState:
  """start (n,), goal (n,), key (2,) -> initial search state of one problem."""
  ok = jnp.all(jax.vmap(  # one copy of the point check for both ends
      lambda q: _point_ok(fns, cfg, q, params, lower, upper, _STRICT))(jnp.stack([start, goal])))
  zero = jnp.int32(0)
  start, goal = _lift(fns, start), _lift(fns, goal)
  return PlanState(
      trees=tree_lib.init(start, goal, cfg.capacity), key=key,
      status=jnp.where(ok, Status.TIMEOUT, Status.INVALID).astype(jnp.int32),
      iteration=zero, phase=jnp.int32(_EXTEND), fresh=jnp.bool_(True),
      grow=zero, cur=zero, steps=zero, total_steps=zero, target=start,
      target_on=jnp.bool_(True),
      target_slot=jnp.int32(-1), link=jnp.full((2,), -1, jnp.int32),
      latent=jnp.bool_(False))


def _begin(fns: ConstrainedFns, cfg: CBiRRTConfig, s: PlanState, params: Any,
           lower: jax.Array, upper: jax.Array, max_iters: jax.Array,
           search: jax.Array) -> PlanState:
  """Tick phase 1: starts a new extension where the last one ended.

  EXTEND (iteration i): tree i % 2 toward a fresh sample. CONNECT: the other
  tree toward the node the EXTEND reached. Spends the iteration budget; the
  nearest-node search covers ``search_limits(C)[search]`` slots.
  """
  running = s.status == Status.TIMEOUT
  is_ext = s.phase == _EXTEND
  out_of_budget = running & s.fresh & is_ext & (s.iteration >= max_iters)
  begin = running & s.fresh & ~out_of_budget
  chart = fns.chart
  if chart is None:
    key, k_sample, k_bias = jax.random.split(s.key, 3)
  else:
    key, k_sample, k_bias, k_mode = jax.random.split(s.key, 4)

  ext_grow = s.iteration % 2
  # Only a tick that begins an extension uses its sample. The others project the current
  # node instead, which lies on the manifold, so their projection loop stops at its first
  # evaluation: one kinematics pass instead of a sample's projection (5-10 iterations from
  # a uniform dual_fixed sample; results/tick_sample_cpu). The sample's value matters only
  # where ``begin`` holds, so the search is the same.
  here = _q(fns, s.trees.nodes[s.grow, s.cur])
  settle = lambda q: jnp.where(begin, q, here)  # noqa: E731
  if chart is not None:  # a latent sample, decoded and projected
    z_rand = chart.sample_scale * jax.random.normal(k_sample, (chart.dim,), lower.dtype)
    q_dec = chart.decode(z_rand).astype(lower.dtype)
    q_proj, ok_proj = fns.project(settle(q_dec), params)
    rand_on = jnp.asarray(ok_proj, bool) & jnp.all(jnp.isfinite(q_proj))
    q_rand = jnp.concatenate([jnp.where(rand_on, q_proj, q_dec), z_rand])
  else:
    q_rand = jax.random.uniform(k_sample, lower.shape, lower.dtype, lower, upper)
    rand_on = jnp.bool_(False)
  if cfg.project_samples and chart is None:
    q_proj, ok_proj = fns.project(settle(q_rand), params)
    rand_on = jnp.asarray(ok_proj, bool) & jnp.all(jnp.isfinite(q_proj))
    q_rand = jnp.where(rand_on, q_proj, q_rand)
  if cfg.goal_bias > 0:
    to_root = jax.random.uniform(k_bias) < cfg.goal_bias
    q_rand = jnp.where(to_root, s.trees.nodes[1 - ext_grow, 0], q_rand)
    rand_on |= to_root
  grow = jnp.where(is_ext, ext_grow, 1 - s.grow)
  target = jnp.where(is_ext, q_rand, s.trees.nodes[s.grow, s.cur])
  limits = tree_lib.search_limits(cfg.capacity)
  latent = jnp.bool_(False)
  if chart is None:
    cur = tree_lib.nearest_within(s.trees, grow, target, limits, search)
  else:  # nearest by latent distance, or by joint distance for a joint-space jump
    width = target.shape[0]
    latent = jax.random.uniform(k_mode) >= chart.jump_prob
    cur = jnp.where(
        latent,
        tree_lib.nearest_within(s.trees, grow, target, limits, search,
                                cols=(width - chart.dim, width)),
        tree_lib.nearest_within(s.trees, grow, target, limits, search,
                                cols=(0, width - chart.dim)))
  pick = lambda new, old: jnp.where(begin, new, old)
  return s.replace(
      latent=pick(latent, s.latent),
      key=jnp.where(running, key, s.key),
      status=jnp.where(out_of_budget, Status.BUDGET, s.status).astype(jnp.int32),
      iteration=s.iteration + (begin & is_ext).astype(jnp.int32),
      fresh=s.fresh & ~begin, grow=pick(grow, s.grow), cur=pick(cur, s.cur),
      steps=pick(0, s.steps), target=pick(target, s.target),
      target_on=pick(jnp.where(is_ext, rand_on, True), s.target_on),
      target_slot=pick(jnp.where(is_ext, -1, s.cur), s.target_slot))


def _propose_tick(fns: ConstrainedFns, cfg: CBiRRTConfig, s: PlanState,
                  params: Any, lower: jax.Array, upper: jax.Array) -> _Step:
  """Tick phase 2: the current extension's next step, before its edge check."""
  x = s.trees.nodes[s.grow, s.cur]
  return _propose(fns, cfg, x, s.target, s.target_on, params, lower, upper,
                  latent=s.latent, check_point=False)


def _commit(fns: ConstrainedFns, cfg: CBiRRTConfig, s: PlanState, step: _Step,
            params: Any, lower: jax.Array, upper: jax.Array) -> PlanState:
  """Tick phase 3: edge check, node insertion, end of extension, joining.

  Checks the step's edge, adds the node, ends the extension where due and
  joins the trees where CONNECT reached its target.
  """
  active = s.status == Status.TIMEOUT
  q = _q(fns, s.trees.nodes[s.grow, s.cur])
  step = _with_edge(step, _edge_ok(fns, cfg, q, _q(fns, step.q), params, lower, upper,
                                   active, check_end=True))
  is_ext = s.phase == _EXTEND
  joined = ~is_ext & step.reached  # CONNECT reached the other tree's node
  want = active & step.moved & ~joined
  trees, slot, added = tree_lib.add(s.trees, s.grow, step.q, s.cur, want)
  full = want & ~added
  cur = jnp.where(added, slot, s.cur)
  steps = s.steps + 1
  end = ~step.ok | step.reached | full | (steps >= cfg.max_extend_steps)
  solved = active & joined
  link = jnp.where(s.grow == 0, jnp.stack([cur, s.target_slot]),
                   jnp.stack([s.target_slot, cur]))
  pick = lambda new, old: jnp.where(active, new, old)
  status = jnp.where(solved, Status.SOLVED, jnp.where(full, Status.FULL, s.status))
  return s.replace(
      trees=trees, status=status.astype(jnp.int32), cur=pick(cur, s.cur),
      steps=pick(steps, s.steps), fresh=pick(end, s.fresh),
      total_steps=s.total_steps + active.astype(jnp.int32),
      phase=pick(jnp.where(end, 1 - s.phase, s.phase), s.phase),
      link=jnp.where(solved, link, s.link))


def _tick(fns: ConstrainedFns, cfg: CBiRRTConfig, params_axes: Any,
          s: PlanState, params: Any, lower: jax.Array, upper: jax.Array,
          max_iters: jax.Array) -> PlanState:
  """Batch (B,) state -> state after one constrained step of every running problem."""
  vmap = lambda f, *axes: jax.vmap(functools.partial(f, fns, cfg), in_axes=axes)
  need = (s.status == Status.TIMEOUT) & s.fresh
  largest = jnp.max(jnp.where(need, jnp.max(s.trees.size, axis=-1), 0))
  search = _bucket(tree_lib.search_limits(cfg.capacity), largest)
  s = vmap(_begin, 0, params_axes, None, None, 0, None)(
      s, params, lower, upper, max_iters, search)
  step = vmap(_propose_tick, 0, params_axes, None, None)(s, params, lower, upper)
  return vmap(_commit, 0, 0, params_axes, None, None)(s, step, params, lower, upper)


def _bucket(limits: tuple[int, ...], need: jax.Array) -> jax.Array:
  """-> index () of the first limit >= need (the last one if none is)."""
  return jnp.minimum(jnp.searchsorted(jnp.asarray(limits), need),
                     len(limits) - 1).astype(jnp.int32)


def _steer_batch(fns: ConstrainedFns, cfg: CBiRRTConfig, params_axes: Any,
                 q_from: jax.Array, q_to: jax.Array, enabled: jax.Array,
                 params: Any, lower: jax.Array, upper: jax.Array
                 ) -> tuple[jax.Array, jax.Array, jax.Array]:
  """q_from (G, n), q_to (G, n) on the manifold, enabled (G,) -> path.shortcut_batch's steer.

  Repeats checked constrained steps from q_from toward q_to (at most
  ``max_extend_steps``), keeping the points that moved and stopping a row at
  the first step that fails or reaches q_to (edge checks as in ``_tick``).
  """
  num = cfg.max_extend_steps
  rows = jnp.arange(q_from.shape[0])
  seg = jnp.zeros((q_from.shape[0], num) + q_from.shape[1:], q_from.dtype)
  propose = jax.vmap(
      lambda q, t, p: _propose(fns, cfg, q, t, jnp.bool_(True), p, lower, upper,
                               check_point=False),
      in_axes=(0, 0, params_axes))
  check = jax.vmap(
      lambda q, qn, p, a: _edge_ok(fns, cfg, q, qn, p, lower, upper, a, check_end=True),
      in_axes=(0, 0, params_axes, 0))

  def body(c):
    k, q, active, reached, seg = c
    step = propose(q, q_to, params)
    step = _with_edge(step, check(q, step.q, params, active))
    keep = active & step.moved & ~step.reached
    seg = seg.at[rows, jnp.where(keep, k, num)].set(step.q, mode="drop")
    reached = jnp.where(active, step.reached, reached)
    k = k + keep.astype(jnp.int32)
    return k, jnp.where(keep[:, None], step.q, q), keep & (k < num), reached, seg

  k, _, _, reached, seg = jax.lax.while_loop(
      lambda c: jnp.any(c[2]), body,
      (jnp.zeros(rows.shape, jnp.int32), q_from, enabled,
       jnp.zeros(rows.shape, bool), seg))
  return seg, k, reached


# -------------------------------------------------------- jitted programs ---


def _place_params(params: Any, params_axes: Any, mesh) -> Any:
  """params on ``mesh``: batched leaves (axis 0) sharded, shared ones (None) replicated."""
  return jax.tree.map(
      lambda ax, sub: sharding.replicate(sub, mesh) if ax is None else
      sharding.shard_batch(sub, mesh)[0],
      params_axes, params, is_leaf=lambda x: x is None)


def _take(params: Any, idx: jax.Array, params_axes: Any) -> Any:
  """Rows idx of the batched leaves of params (leaves with axis None are shared)."""
  return jax.tree.map(
      lambda ax, sub: sub if ax is None else jax.tree.map(lambda x: x[idx], sub),
      params_axes, params, is_leaf=lambda x: x is None)


@functools.partial(jax.jit, static_argnames=("fns", "cfg", "params_axes"))
def _init_batch(fns, cfg, params_axes, starts, goals, keys, params, lower, upper):
  return jax.vmap(functools.partial(_init, fns, cfg),
                  in_axes=(0, 0, 0, params_axes, None, None))(
                      starts, goals, keys, params, lower, upper)


@functools.partial(jax.jit, static_argnames=("fns", "cfg", "params_axes",
                                             "mesh"),
                   donate_argnames=("state",))
def _advance(fns, cfg, params_axes, state, params, lower, upper, max_iters,
             num_ticks, mesh):
  """Advances every running problem by up to num_ticks constrained steps.

  Each device of ``mesh`` runs this loop on its own shard of the batch
  (``shard_map``): its batch-wide reductions (search and edge sizes, the loop
  condition) stay local, so a tick needs no cross-device collective and a
  device whose problems are done stops early.
  """

  def advance(state, params, lower, upper, max_iters, num_ticks):
    def cond(c):
      return (c[0] < num_ticks) & jnp.any(c[1].status == Status.TIMEOUT)

    def body(c):
      return c[0] + 1, _tick(fns, cfg, params_axes, c[1], params, lower, upper,
                             max_iters)

    return jax.lax.while_loop(cond, body, (jnp.int32(0), state))[1]

  batch, shared = jax.sharding.PartitionSpec(sharding.AXIS), jax.sharding.PartitionSpec()
  params_specs = jax.tree.map(lambda ax: shared if ax is None else batch,
                              params_axes, is_leaf=lambda x: x is None)
  return jax.shard_map(
      advance, mesh=mesh, out_specs=batch,
      in_specs=(batch, params_specs, shared, shared, batch, shared))(
          state, params, lower, upper, max_iters, num_ticks)


@jax.jit
def _extract(state):
  """-> node paths (B, 2C, n) and counts (B,) (0 where unsolved)."""

  def one(s):
    path, count = path_lib.extract(s.trees, s.link)
    return path, jnp.where(s.status == Status.SOLVED, count, 0)

  return jax.vmap(one)(state)


@functools.partial(jax.jit, static_argnames=("fns", "cfg", "params_axes"))
def _shortcut(fns, cfg, params_axes, paths, counts, keys, params, lower, upper):
  """paths (G, 2C, n), counts (G,), keys (G, 2), params of the G rows -> shortcut paths, counts."""
  steer = functools.partial(_steer_batch, fns, cfg, params_axes, params=params,
                            lower=lower, upper=upper)
  keys = jax.vmap(lambda k: jax.random.fold_in(k, 1))(keys)
  return path_lib.shortcut_batch(paths, counts, keys, steer, cfg.shortcut_iters)


@functools.partial(jax.jit, static_argnames=("fns", "cfg", "params_axes"))
def _densify(fns, cfg, params_axes, qa, qb, owner, params, lower, upper):
  """qa (E, n), qb (E, n), owner (E,) -> edge points (E, M, n), segments (E,), valid (E,)."""
  points, segments, valid = jax.vmap(
      lambda a, b, p: _edge(fns, cfg, a, b, p, lower, upper, 1.0),
      in_axes=(0, 0, params_axes))(
          qa, qb, _take(params, owner, params_axes))
  return points[:, :-1], segments, valid


# ------------------------------------------------------------------- host ---


def _problem_keys(key: jax.Array, num: int) -> jax.Array:
  """One key or (B,) keys (typed or raw uint32) -> raw keys (B, 2)."""
  if jnp.issubdtype(key.dtype, jax.dtypes.prng_key):
    key = jax.random.key_data(key)
  if key.ndim == 1:
    key = jax.random.split(key, num)
  if key.shape[0] != num:
    raise ValueError(f"need one key or {num} keys, got shape {key.shape}")
  return key


def _densify_edges(static, qa: np.ndarray, qb: np.ndarray, owner: np.ndarray,
                   params, lower, upper) -> tuple[np.ndarray, ...]:
  """qa (E, n), qb (E, n), owner (E,) -> host (points (E, M, n), segments (E,), valid (E,))."""
  out = []
  for lo in range(0, len(owner), _DENSIFY_CHUNK):
    sl = slice(lo, lo + _DENSIFY_CHUNK)
    pad = lambda x: np.concatenate(  # one compiled shape: repeat the first edge
        [x[sl], np.repeat(x[:1], _DENSIFY_CHUNK - len(x[sl]), 0)])
    out.append(sharding.to_host(_densify(*static, pad(qa), pad(qb), pad(owner),
                                       params, lower, upper)))
  return tuple(np.concatenate([c[i] for c in out])[:len(owner)]
               for i in range(3))


def _shortcut_lanes(num: int) -> int:
  return min(num, _SHORTCUT_LANES.get(jax.default_backend(), _SHORTCUT_LANES_DEFAULT))


def _shortcut_call(static, paths: np.ndarray, counts: np.ndarray, keys: np.ndarray,
                   take: np.ndarray, params, lower, upper) -> tuple[np.ndarray, np.ndarray]:
  """One ``_shortcut`` call on host rows (problems ``take``); also plan()'s pre-compile,
  so that both pass the same input kinds (a device array there recompiled here)."""
  fns, cfg, params_axes = static
  return sharding.to_host(_shortcut(fns, cfg, params_axes, paths, counts, keys,
                                    _take(params, take, params_axes), lower, upper))


def _shortcut_rows(static, node_paths: np.ndarray, counts: np.ndarray,
                   keys: np.ndarray, params, lower, upper) -> None:
  """Shortcuts the solved paths in place, ``_shortcut_lanes`` rows per call."""
  todo = np.flatnonzero(counts >= 3)
  lanes = _shortcut_lanes(len(counts))
  for lo in range(0, len(todo), lanes):
    idx = todo[lo:lo + lanes]
    take = np.concatenate([idx, np.full(lanes - len(idx), idx[0])])
    cnt = counts[take].copy()
    cnt[len(idx):] = 0  # padding rows: count 0, never steered
    p, c = _shortcut_call(static, node_paths[take], cnt, keys[take], take, params,
                          lower, upper)
    node_paths[idx], counts[idx] = p[:len(idx)], c[:len(idx)]


def _post_width(compiled, static, counts: np.ndarray) -> tuple[tuple, int]:
  """-> (static, path width) for the post-processing programs.

  After tree growth the extracted paths are (B, 2C, n) for the grown C, but a
  shortcut round lengthens a path by at most ``max_extend_steps - 1`` waypoints,
  so while the longest path plus that headroom fits the width compiled before the
  clock started (``compiled``'s 2C) the programs run on paths cut to it, with
  the same result and no recompilation (up to a minute per program and size on a
  2-core CPU). Otherwise: the grown width and programs.
  """
  cfg = compiled[1]
  need = int(counts.max(initial=0)) + cfg.shortcut_iters * (cfg.max_extend_steps - 1)
  if need <= 2 * cfg.capacity:
    return compiled, 2 * cfg.capacity
  return static, 2 * static[1].capacity


def _postprocess(static, compiled, state, params, lower, upper, status
                 ) -> tuple[list[np.ndarray], np.ndarray]:
  """-> densified paths (B ragged (L_b, n)) and status with REJECTED applied.

  ``static``: the search's (after growth, its grown config); ``compiled``: the
  one the post-processing programs were compiled with before the search.
  """
  node_paths, counts = (np.array(x) for x in sharding.to_host(_extract(state)))
  static, width = _post_width(compiled, static, counts)
  node_paths = node_paths[:, :width, :lower.shape[0]]  # the latent planner's codes go
  if static[1].shortcut_iters > 0:
    _shortcut_rows(static, node_paths, counts, sharding.to_host(state.key),
                   params, lower, upper)
  paths = [np.zeros((0, node_paths.shape[-1]), node_paths.dtype)
           for _ in range(len(counts))]
  solved = np.flatnonzero(counts >= 2)
  if not len(solved):
    return paths, status
  points, segments, valid = _densify_edges(
      static, np.concatenate([node_paths[b, :counts[b] - 1] for b in solved]),
      np.concatenate([node_paths[b, 1:counts[b]] for b in solved]),
      np.repeat(solved, counts[solved] - 1).astype(np.int32),
      params, lower, upper)
  status = status.copy()
  first = 0
  for b in solved:
    edges = slice(first, first + counts[b] - 1)
    first = edges.stop
    if not valid[edges].all():
      status[b] = Status.REJECTED
      continue
    paths[b] = np.concatenate(
        [p[:s] for p, s in zip(points[edges], segments[edges])]
        + [node_paths[b, counts[b] - 1][None]])
  return paths, status


@functools.partial(jax.jit, static_argnames=("capacity",))
def _grow(state: PlanState, capacity: int) -> PlanState:
  """Batch state -> the same with every tree padded to ``capacity`` slots."""
  trees = state.trees
  more = capacity - trees.nodes.shape[2]  # (B, 2, C, n): batched trees
  return state.replace(trees=trees.replace(
      nodes=jnp.pad(trees.nodes, ((0, 0), (0, 0), (0, more), (0, 0))),
      parent=jnp.pad(trees.parent, ((0, 0), (0, 0), (0, more)), constant_values=-1)))


def _maybe_grow(state: PlanState, static, ceiling: int, largest: int, mesh,
                params, lower, upper, budget) -> tuple[PlanState, tuple]:
  """Grows the trees ``_GROWTH``-fold (up to ``ceiling`` slots) while fewer than
  an eighth of the fullest tree's slots are free; compiles the search for the new size."""
  fns, cfg, params_axes = static
  capacity = cfg.capacity
  while capacity < ceiling and capacity - largest < capacity // 8:
    capacity = min(_GROWTH * capacity, ceiling)
  if capacity == cfg.capacity:
    return state, static
  static = (fns, dataclasses.replace(cfg, capacity=capacity), params_axes)
  state, _ = sharding.shard_batch(_grow(state, capacity), mesh)
  state = _advance(*static, state, params, lower, upper, budget, 0, mesh)
  jax.block_until_ready(state)
  return state, static


def _check_chart(chart: LatentChart, n: int, dtype) -> None:
  """Raises ValueError naming the problem if the chart's shapes do not fit q (n,)."""
  z = jax.eval_shape(chart.encode, jax.ShapeDtypeStruct((n,), dtype))
  q = jax.eval_shape(chart.decode, jax.ShapeDtypeStruct((chart.dim,), dtype))
  if z.shape != (chart.dim,) or q.shape != (n,):
    raise ValueError(
        f"LatentChart(dim={chart.dim}): encode maps (n,)=({n},) to {z.shape} and "
        f"decode maps ({chart.dim},) to {q.shape}; they must give ({chart.dim},) "
        f"and ({n},): build the chart from a model of this task")
  if not (0.0 <= chart.jump_prob <= 1.0 and chart.step > 0 and chart.sample_scale > 0):
    raise ValueError(f"LatentChart: need 0 <= jump_prob <= 1, step > 0 and sample_scale > 0, "
                     f"got jump_prob={chart.jump_prob}, step={chart.step}, "
                     f"sample_scale={chart.sample_scale}")

# ------------------------------------------------------------------ lanes ---
#
# plan(lanes=K) runs K independent searches of every query side by side (OR
# parallelism: the query is solved when its first lane is). The batch then has
# B * K rows, query b's lanes in rows b*K .. b*K + K - 1; lane 0 keeps the
# query's own key, so lanes=1 is exactly the plain planner. Every running row
# advances one constrained step per tick, so the lanes of a query move in
# lock-step and a solved lane's ``total_steps`` is the tick it was solved at:
# the winner is the solved lane with the fewest ticks (ties: the lowest lane),
# which does not depend on how the host chunked the ticks.


def _lane_keys(keys: jax.Array, lanes: int) -> jax.Array:
  """Raw keys (B, 2) -> (B * K, 2): lane 0 the query's key, lane j fold_in(key, j)."""
  more = jax.vmap(lambda k: jax.vmap(lambda j: jax.random.fold_in(k, j))(
      jnp.arange(1, lanes)))(keys)
  return jnp.concatenate([keys[:, None], more], axis=1).reshape(-1, keys.shape[-1])


def _row_query(rows: int, num: int, lanes: int) -> np.ndarray:
  """-> query index of each of ``rows`` batch rows (padding rows copy row num - 1)."""
  return np.minimum(np.arange(rows), num - 1) // lanes


def _query_status(status: np.ndarray, lanes: int) -> np.ndarray:
  """Lane statuses (B * K,) -> per query: SOLVED if a lane is, else TIMEOUT if a
  lane is still searching, else lane 0's."""
  st = status.reshape(-1, lanes)
  return np.where((st == Status.SOLVED).any(1), Status.SOLVED,
                  np.where((st == Status.TIMEOUT).any(1), Status.TIMEOUT, st[:, 0]))


def _winners(status: np.ndarray, ticks: np.ndarray, lanes: int) -> np.ndarray:
  """-> (B,) row of each query's winning lane (lane 0 where none solved)."""
  st, ticks = status.reshape(-1, lanes), ticks.reshape(-1, lanes).astype(np.int64)
  order = np.where(st == Status.SOLVED, ticks, np.iinfo(np.int64).max)
  return np.arange(len(st)) * lanes + np.argmin(order, axis=1)


@jax.jit
def _set_status(state: PlanState, mask: jax.Array, value: jax.Array) -> PlanState:
  return state.replace(status=jnp.where(mask, value, state.status).astype(jnp.int32))


def _supersede(state: PlanState, status: np.ndarray, mask: np.ndarray,
               mesh, gather: np.ndarray | None = None) -> tuple[PlanState, np.ndarray]:
  """Marks rows ``mask`` SUPERSEDED on the device and in the host copy ``status``
  (full-batch rows; ``gather``: the full-batch row of each row of a compacted state)."""
  if not mask.any():
    return state, status
  dev_mask, _ = sharding.shard_batch(jnp.asarray(mask if gather is None else mask[gather]), mesh)
  state, _ = sharding.shard_batch(
      _set_status(state, dev_mask, jnp.int32(Status.SUPERSEDED)), mesh)
  status = np.where(mask, Status.SUPERSEDED, status)
  return state, status


def _retire_lanes(state: PlanState, status: np.ndarray, num: int, lanes: int,
                  mesh, gather: np.ndarray | None = None) -> tuple[PlanState, np.ndarray]:
  """Stops the still-searching lanes of every query that a lane has solved."""
  owner = _row_query(len(status), num, lanes)
  solved = np.zeros(num // lanes, bool)
  np.logical_or.at(solved, owner[:num], status[:num] == Status.SOLVED)
  return _supersede(state, status, solved[owner] & (status == Status.TIMEOUT), mesh, gather)


@jax.jit
def _take_rows(state: PlanState, rows: jax.Array) -> PlanState:
  return jax.tree.map(lambda x: x[rows], state)

# ------------------------------------------------------------- compaction ---


@jax.jit
def _put_rows(full: PlanState, rows: jax.Array, part: PlanState) -> PlanState:
  """full (W, ...) with its rows ``rows`` (w,) set to part (w, ...); rows >= W are dropped."""
  return jax.tree.map(lambda f, p: f.at[rows].set(p, mode="drop"), full, part)


def _compact_width(running: int, devices: int) -> int:
  """-> the batch width for ``running`` rows: a power of two per device, times the devices."""
  per = -(-running // devices)
  return devices * (1 << (per - 1).bit_length())


def _put_back(full: PlanState, part: PlanState, gather: np.ndarray, real: int) -> PlanState:
  """The full batch with rows gather[:real] replaced by part's first ``real`` rows (the
  rest of part repeats its last row), the full batch's trees grown to part's capacity."""
  capacity = part.trees.nodes.shape[2]
  if full.trees.nodes.shape[2] < capacity:
    full = _grow(full, capacity)
  rows = np.where(np.arange(len(gather)) < real, gather, np.iinfo(np.int32).max)
  return _put_rows(full, jnp.asarray(rows, jnp.int32), part)


def _compact(state: PlanState, full: PlanState | None, gather: np.ndarray | None,
             real: int, running: np.ndarray, width: int, mesh
             ) -> tuple[PlanState, PlanState, np.ndarray]:
  """-> (state of the full-batch rows ``running`` in a batch of ``width`` rows, the full
  batch, gather): the rows of ``state`` written back into the full batch first."""
  full = state if full is None else _put_back(full, state, gather, real)
  gather = np.concatenate([running, np.full(width - len(running), running[-1])])
  narrow, _ = sharding.shard_batch(_take_rows(full, jnp.asarray(gather, jnp.int32)), mesh)
  return narrow, full, gather


def plan(fns: ConstrainedFns, cfg: CBiRRTConfig, starts: jax.Array,
         goals: jax.Array, params: Any, lower: jax.Array, upper: jax.Array,
         key: jax.Array, *, time_limit: float = 100.0,
         max_iters: int | np.ndarray | None = None, params_axes: Any = 0,
         target_chunk_s: float = 0.05,
         progress: Callable[[Progress], None] | None = None,
         mesh: jax.sharding.Mesh | None = None, lanes: int = 1,
         compact_every: int | None = None,
         compact_min_width: int = COMPACT_MIN_WIDTH) -> PlanResult:
  """starts (B, n), goals (B, n), params (B, ...), lower (n,), upper (n,), key -> PlanResult.

  Args:
    fns: the problem's project / valid / residual functions.
    cfg: planner settings.
    starts, goals: on the manifold and valid (the node checks, with
      residual <= 0.999 * residual_tol; else INVALID); paths begin / end
      exactly there.
    params: per-problem pytree handed to ``fns``; leading axis B on the leaves
      that ``params_axes`` maps to 0 (``params_axes=None``: shared by all).
    lower, upper: joint limits; samples are drawn uniformly between them.
    key: one PRNG key (split into B) or B keys; problem b's result depends
      only on its key, start, goal and params.
    time_limit: wall-clock seconds for the search (compilation excluded),
      checked between chunks; a chunk is sized to ``target_chunk_s``.
    max_iters: per-problem iteration budget (int or (B,)); None: unlimited.
      (``cfg.max_capacity > cfg.capacity``: trees grow instead of filling;
      see the module docstring.)
    progress: called with a ``Progress`` after every chunk.
    mesh: the B problems are sharded over its devices (None: all visible
      devices; ``jaxconn.sharding``), B padded to a multiple of their count
      with copies of the last problem (same key: they finish when it does;
      dropped from the result). Per-problem results do not depend on it.
    lanes: independent searches per problem (K, default 1), run side by side
      in one batch of B * K rows; a problem is solved when its first lane is
      (OR parallelism: on a GPU, where one problem leaves the device mostly
      idle, K lanes cost little more per tick than one and cut the time to a
      solution; on a CPU they cost K times the work). Lane 0 is the plain
      search with the problem's key; ``max_iters`` is per lane. The result
      stays per problem: the winning lane's status, time, tree sizes and path,
      iterations and steps summed over the lanes.
    compact_every: ticks between compaction points (see the module docstring;
      0: the search keeps the full batch width to the end; None:
      ``default_compact_every(mesh)``, 32 on CPUs and 0 on GPUs).
    compact_min_width: a batch (rows, lanes included) narrower than this is not
      compacted.

  Returns:
    A ``PlanResult``: per problem success, status, time, iterations, tree
    sizes, the densified path (first waypoint == start, last == goal, as
    given) and its joint-space length.
  """
  entry_time = time.perf_counter()
  starts, goals = jnp.asarray(starts), jnp.asarray(goals)
  lower = jnp.asarray(lower, starts.dtype)
  upper = jnp.asarray(upper, starts.dtype)
  num = starts.shape[0]
  if starts.ndim != 2 or goals.shape != starts.shape or lower.shape != starts.shape[1:]:
    raise ValueError(f"starts/goals must be (B, n) and limits (n,); got "
                     f"{starts.shape}, {goals.shape}, {lower.shape}")
  if fns.chart is not None:
    _check_chart(fns.chart, starts.shape[1], starts.dtype)
  keys = _problem_keys(key, num)
  budget = np.iinfo(np.int32).max if max_iters is None else max_iters
  budget = jnp.broadcast_to(jnp.asarray(budget, jnp.int32), (num,))
  if isinstance(lanes, bool) or not isinstance(lanes, (int, np.integer)) or lanes < 1:
    raise ValueError(f"lanes must be an integer >= 1 (searches per problem), got {lanes!r}")
  for name, value, least in (("compact_every", 0 if compact_every is None else compact_every, 0),
                             ("compact_min_width", compact_min_width, 1)):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least:
      raise ValueError(f"{name} must be an integer >= {least} (compact_every: ticks between "
                       f"compaction points, 0: never compact; compact_min_width: the "
                       f"narrowest batch that compacts), got {value!r}")
  lanes, queries = int(lanes), num
  if lanes > 1:
    rows = np.repeat(np.arange(num), lanes)  # each query's row K times, in place
    starts, goals, budget = _take((starts, goals, budget), rows, 0)
    params = _take(params, rows, params_axes)
    keys, num = _lane_keys(keys, lanes), num * lanes
  static = (fns, cfg, params_axes)
  mesh = sharding.batch_mesh() if mesh is None else mesh
  if compact_every is None:
    compact_every = default_compact_every(mesh)
  (starts, goals, keys, budget), pad = sharding.shard_batch(
      (starts, goals, keys, budget), mesh)
  params = _place_params(params, params_axes, mesh)
  lower, upper = sharding.replicate((lower, upper), mesh)

  # Compile every program before the clock starts: the post-processing ones on worker
  # threads while this one compiles initialisation and search (XLA compiles with the GIL
  # released, so the programs compile side by side; results are discarded).
  # With lanes the post-processing runs on the Q winners' rows (params gathered the same way).
  warm = []
  post_params = params if lanes == 1 else _take(params, np.zeros(queries, np.int32), params_axes)
  with concurrent.futures.ThreadPoolExecutor(2) as pool:
    if cfg.shortcut_iters > 0:
      rows = _shortcut_lanes(num + pad if lanes == 1 else queries)
      take = np.zeros(rows, np.int32)
      warm.append(pool.submit(
          _shortcut_call, static,
          np.zeros((rows, 2 * cfg.capacity) + starts.shape[1:], starts.dtype),
          np.zeros(rows, np.int32), sharding.to_host(keys)[take], take, post_params,
          lower, upper))
    one = np.asarray(starts[:1])
    warm.append(pool.submit(_densify_edges, static, one, one, np.zeros(1, np.int32),
                            post_params, lower, upper))
    state = _init_batch(*static, starts, goals, keys, params, lower, upper)
    state, _ = sharding.shard_batch(state, mesh)  # the layout _advance returns
    jax.block_until_ready(_extract(state))  # before _advance donates the state
    state = _advance(*static, state, params, lower, upper, budget, 0, mesh)
    for f in warm:
      f.result()  # re-raises a failed compilation here
  compiled = static  # the post-processing programs' config (growth replaces static)
  status, iterations, sizes = (np.array(x) for x in sharding.to_host(
      (state.status, state.iteration, state.trees.size)))
  time_s = np.full(num + pad, np.nan)
  ticks, sec_per_tick = cfg.steps_per_chunk, None
  start_time = time.perf_counter()
  setup_s = start_time - entry_time
  elapsed, grow_s, compact_s = 0.0, 0.0, 0.0
  # Host arrays (status, iterations, sizes, time_s) index the full batch. While the search
  # runs compacted, ``full`` holds the full batch (its finished rows), ``gather`` (w,) the
  # full-batch row of each row of ``state`` (padding repeats the last) and ``real`` how
  # many rows are not padding; ``run_params`` / ``run_budget`` are gathered the same way.
  full, gather, real = None, None, 0
  run_params, run_budget = params, budget
  widths, tick = [num + pad], 0
  while (status == Status.TIMEOUT).any() and elapsed < time_limit:
    if sec_per_tick is not None:  # size the chunk to the target and the limit
      left = max(time_limit - elapsed, 0.0)
      ticks = int(np.clip(min(target_chunk_s, left) / sec_per_tick, 1, 1 << 16))
    if compact_every and tick and tick % compact_every == 0:
      running = np.flatnonzero(status == Status.TIMEOUT)
      width = _compact_width(len(running), mesh.size)
      if width * _COMPACT_SHRINK <= widths[-1] and widths[-1] >= compact_min_width:
        compact_start = time.perf_counter()
        state, full, gather = _compact(state, full, gather, real, running, width, mesh)
        real = len(running)
        rows = jnp.asarray(gather, jnp.int32)
        run_params = _place_params(_take(params, rows, params_axes), params_axes, mesh)
        run_budget, _ = sharding.shard_batch(budget[rows], mesh)
        state = _advance(*static, state, run_params, lower, upper, run_budget, 0, mesh)
        jax.block_until_ready(state)  # compiled for the new width
        widths.append(width)
        compact_s += time.perf_counter() - compact_start
        start_time += time.perf_counter() - compact_start  # the clock was paused
    if static[1].capacity < cfg.capacity_ceiling:  # growing: never let a tree fill
      largest = int(sizes[status == Status.TIMEOUT].max())  # finished ones stay put
      grow_start = time.perf_counter()
      state, static = _maybe_grow(state, static, cfg.capacity_ceiling, largest, mesh,
                                  run_params, lower, upper, run_budget)
      grow_s += time.perf_counter() - grow_start
      start_time += time.perf_counter() - grow_start  # the clock was paused
      if static[1].capacity < cfg.capacity_ceiling:
        ticks = min(ticks, static[1].capacity - largest)
    if compact_every:  # chunks end on the compaction points (whatever the clock says)
      ticks = min(ticks, compact_every - tick % compact_every)
    chunk_start = time.perf_counter()
    state = _advance(*static, state, run_params, lower, upper, run_budget, ticks, mesh)
    tick += ticks
    now_status, now_iterations, now_sizes = sharding.to_host(
        (state.status, state.iteration, state.trees.size))
    if gather is None:
      status, iterations, sizes = (np.array(x) for x in (now_status, now_iterations, now_sizes))
    else:  # the rows searched: gather[:real]
      mine = gather[:real]
      status[mine], iterations[mine] = now_status[:real], now_iterations[:real]
      sizes[mine] = now_sizes[:real]
    now = time.perf_counter()
    sec_per_tick = (now - chunk_start) / ticks
    elapsed = now - start_time
    time_s[(status == Status.SOLVED) & np.isnan(time_s)] = elapsed
    if lanes > 1:  # a solved query's other lanes stop
      state, status = _retire_lanes(state, status, num, lanes, mesh, gather)
    if progress is not None:
      if lanes == 1:
        progress(Progress(elapsed, status[:num], iterations[:num]))
      else:
        progress(Progress(elapsed, _query_status(status[:num], lanes),
                          iterations[:num].reshape(-1, lanes).sum(1)))
  if full is not None:  # the searched rows back into the full batch
    state, _ = sharding.shard_batch(_put_back(full, state, gather, real), mesh)

  post_start = time.perf_counter()
  iterations, steps, tree_sizes = sharding.unpad(sharding.to_host(
      (state.iteration, state.total_steps, state.trees.size)), pad)
  status = np.asarray(status)
  if lanes == 1:
    paths, status = _postprocess(static, compiled, state, params, lower, upper, status)
    status, paths, time_s = status[:num], paths[:num], time_s[:num]
    winner_steps = steps
  else:  # post-process each query's winning lane only
    win = _winners(status[:num], steps, lanes)
    paths, win_status = _postprocess(
        static, compiled, _take_rows(state, jnp.asarray(win)),
        _take(params, win, params_axes), lower, upper, status[win])
    by_query = _query_status(status[:num], lanes)
    status = np.where(by_query == Status.SOLVED, win_status, by_query)
    time_s, tree_sizes, winner_steps = time_s[win], tree_sizes[win], steps[win]
    iterations = iterations.reshape(-1, lanes).sum(1)
    steps = steps.reshape(-1, lanes).sum(1)
  success = status == Status.SOLVED
  lengths = np.array([np.linalg.norm(np.diff(p.astype(np.float64), axis=0),
                                     axis=-1).sum() if s else np.nan
                      for p, s in zip(paths, success)])
  return PlanResult(
      success=success, status=status, time_s=np.where(success, time_s, np.nan),
      iterations=iterations, steps=steps, tree_sizes=tree_sizes,
      paths=paths, path_length=lengths, elapsed_s=elapsed,
      postprocess_s=time.perf_counter() - post_start,
      capacity=static[1].capacity, grow_s=grow_s, setup_s=setup_s, lanes=lanes,
      winner_steps=winner_steps, widths=tuple(widths), compact_s=compact_s)
