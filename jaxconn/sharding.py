"""Batch parallelism over every visible device with ``jax.sharding``.

jaxconn's batch-parallel work (data chunks, training steps, k-NN blocks,
embedding, planning) runs under ``jit`` on inputs whose leading (batch) axis
is sharded over a 1-D :class:`~jax.sharding.Mesh` with axis ``'batch'``;
everything else (parameters, the dataset a training step gathers from, joint
limits) is replicated. XLA's SPMD partitioner (GSPMD) then runs each device on
its slice and inserts the collectives that batch-wide reductions need (the
InfoNCE denominators, gradient sums), so the program means exactly what the
single-device program means. The planner's search loop is the exception: it
runs per device under ``jax.shard_map`` (its per-tick batch reductions only
size buffers, so they stay local and a tick needs no collective). One device
is the special case of the same code (a mesh of one); nothing forks
processes.

    mesh = sharding.batch_mesh()                  # all of jax.devices()
    x_sharded, pad = sharding.shard_batch(x, mesh)
    y = sharding.unpad(f(x_sharded), pad)

Uneven batches: a sharded axis must divide evenly (a ``NamedSharding`` that
does not is rejected by ``device_put``, and inside ``jit`` it silently falls
back to replication), so :func:`shard_batch` and :func:`batch_map` PAD the
leading axis to a multiple of the device count by repeating the last row and
report the pad count; :func:`unpad` drops it. Repeating a real row (rather
than zeros) keeps the padding well-formed input: a padded planner problem is a
copy of the last problem with the same key, so it finishes exactly when that
one does and never prolongs a batch.

Determinism: per-sample results do not depend on the device count. Random
draws are shard-invariant (``jax_threefry_partitionable``, JAX's default) and
each sample's computation is independent, so e.g. a data chunk is bitwise the
single-device chunk (tests/test_sharding.py checks this on 4 simulated CPU
devices). Reductions over the batch (a loss) are equal up to float rounding,
since the partial sums are added in another order.

Multi-host: call :func:`maybe_initialize_distributed` first thing in a
process (the ``python -m jaxconn.train`` / ``jaxconn.data`` entry points do).
It calls ``jax.distributed.initialize()`` when the process was launched as one
of several: ``JAX_COORDINATOR_ADDRESS`` (+ ``JAX_NUM_PROCESSES``,
``JAX_PROCESS_ID``) set, or a multi-task SLURM / Open MPI launch (JAX
detects those itself). ``jax.devices()`` then lists every host's devices and
:func:`batch_mesh` spans all of them; every process must run the same program
on the same host inputs (jaxconn's inputs are pure functions of seeds), and
:func:`to_host` gathers a result that is not fully addressable. Untested here
(no multi-host machine).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from jax.sharding import Mesh, NamedSharding, PartitionSpec

__all__ = [
    "AXIS", "batch_map", "batch_mesh", "batch_sharding", "constrain_batch",
    "maybe_initialize_distributed", "pad_batch", "replicate", "shard_batch",
    "to_host", "unpad",
]

AXIS = "batch"


def maybe_initialize_distributed() -> bool:
  """Initialises multi-host JAX when launched as one of several processes.

  Returns True when ``jax.distributed.initialize`` ran (now or earlier),
  False for an ordinary single-process run (nothing is done). Triggers:
  ``JAX_COORDINATOR_ADDRESS`` (JAX reads it; ``JAX_NUM_PROCESSES`` and
  ``JAX_PROCESS_ID`` are passed on when set), or ``SLURM_NTASKS`` /
  ``OMPI_COMM_WORLD_SIZE`` > 1 (JAX's cluster auto-detection). Must run before
  any other JAX call.
  """
  if jax.distributed.is_initialized():
    return True
  env = os.environ
  tasks = max(int(env.get("SLURM_NTASKS", "1") or 1),
              int(env.get("OMPI_COMM_WORLD_SIZE", "1") or 1))
  if not env.get("JAX_COORDINATOR_ADDRESS") and tasks <= 1:
    return False
  kwargs = {}
  if env.get("JAX_NUM_PROCESSES"):
    kwargs["num_processes"] = int(env["JAX_NUM_PROCESSES"])
  if env.get("JAX_PROCESS_ID"):
    kwargs["process_id"] = int(env["JAX_PROCESS_ID"])
  jax.distributed.initialize(**kwargs)
  return True


def batch_mesh(devices: Sequence[jax.Device] | None = None) -> Mesh:
  """devices (default: all of ``jax.devices()``) -> 1-D Mesh, axis 'batch'."""
  devices = jax.devices() if devices is None else list(devices)
  if not devices:
    raise ValueError("batch_mesh needs at least one device")
  return Mesh(np.asarray(devices, dtype=object), (AXIS,))


def _mesh(mesh: Mesh | None) -> Mesh:
  return batch_mesh() if mesh is None else mesh


def batch_sharding(mesh: Mesh | None, ndim: int) -> NamedSharding:
  """-> NamedSharding splitting axis 0 of an ndim-D array over 'batch'."""
  if ndim < 1:
    raise ValueError(f"a batch-sharded array needs ndim >= 1, got {ndim}")
  return NamedSharding(_mesh(mesh), PartitionSpec(AXIS, *[None] * (ndim - 1)))


def _batch_size(tree: Any) -> int:
  sizes = {np.shape(x)[0] if np.ndim(x) else None
           for x in jax.tree.leaves(tree)}
  if len(sizes) != 1 or None in sizes:
    raise ValueError(f"all leaves need the same leading (batch) axis, got "
                     f"sizes {sorted(sizes, key=str)}")
  return sizes.pop()


def _pad_count(size: int, mesh: Mesh) -> int:
  return -size % mesh.size


def pad_batch(tree: Any, multiple: int) -> tuple[Any, int]:
  """Pads every leaf's axis 0 to a multiple by repeating its last row.

  Works on NumPy and JAX arrays, inside or outside ``jit``; -> (tree, pad).
  """
  size = _batch_size(tree)
  if size == 0:
    raise ValueError("cannot pad an empty batch")
  pad = -size % multiple
  if pad == 0:
    return tree, 0

  def one(x):
    xp = np if isinstance(x, np.ndarray) else jnp
    return xp.concatenate([x, xp.repeat(x[-1:], pad, axis=0)])

  return jax.tree.map(one, tree), pad


def unpad(tree: Any, pad: int) -> Any:
  """Drops the last ``pad`` rows of every leaf (the inverse of padding)."""
  if not pad:
    return tree
  return jax.tree.map(lambda x: x[:x.shape[0] - pad], tree)


def _put(x: Any, sharding: NamedSharding) -> jax.Array:
  """Host or device array -> global jax.Array with ``sharding``.

  ``make_array_from_callback`` also builds arrays spanning several hosts
  (each process supplies its addressable shards from its copy of ``x``).
  """
  if sharding.is_fully_addressable:
    return jax.device_put(x, sharding)
  x = np.asarray(x)
  return jax.make_array_from_callback(x.shape, sharding, lambda i: x[i])


def shard_batch(tree: Any, mesh: Mesh | None = None) -> tuple[Any, int]:
  """Pytree of (B, ...) arrays -> (same, axis 0 sharded over mesh, pad).

  B is padded to a multiple of the mesh size (last row repeated); ``pad`` is
  the number of rows added: pass results through ``unpad(result, pad)``.
  """
  mesh = _mesh(mesh)
  tree, pad = pad_batch(tree, mesh.size)
  return jax.tree.map(
      lambda x: _put(x, batch_sharding(mesh, np.ndim(x))), tree), pad


def replicate(tree: Any, mesh: Mesh | None = None) -> Any:
  """Pytree of arrays -> the same, a full copy on every device of mesh."""
  sharding = NamedSharding(_mesh(mesh), PartitionSpec())
  return jax.tree.map(lambda x: _put(x, sharding), tree)


def constrain_batch(tree: Any, mesh: Mesh | None = None) -> Any:
  """Inside ``jit``: asks for axis 0 of every leaf to be sharded over mesh.

  Axis 0 must divide evenly by the mesh size (see :func:`batch_map`).
  """
  mesh = _mesh(mesh)
  return jax.tree.map(lambda x: jax.lax.with_sharding_constraint(
      x, batch_sharding(mesh, x.ndim)), tree)


def batch_map(fn: Callable[..., Any], mesh: Mesh | None = None
              ) -> Callable[..., Any]:
  """``jax.vmap(fn)`` over axis 0 of every argument, that axis sharded.

  For use inside ``jit``: pads the batch to a multiple of the mesh size,
  shards inputs and outputs over 'batch', and drops the padding again, so
  ``batch_map(fn)(*args)`` equals ``jax.vmap(fn)(*args)``.
  """
  mesh = _mesh(mesh)

  def mapped(*args):
    args, pad = pad_batch(args, mesh.size)
    out = constrain_batch(jax.vmap(fn)(*constrain_batch(args, mesh)), mesh)
    return unpad(out, pad)

  return mapped


def to_host(tree: Any) -> Any:
  """Pytree of arrays -> NumPy, gathering across hosts where needed."""
  def one(x):
    if isinstance(x, jax.Array) and not x.is_fully_addressable:
      from jax.experimental import multihost_utils  # pylint: disable=g-import-not-at-top
      return np.asarray(multihost_utils.process_allgather(x, tiled=True))
    return np.asarray(x)
  return jax.tree.map(one, tree)
