"""Compilation time of the planner's programs, and what XLA flags trade for it.

    python bench/compile.py [--task dual_fixed] [--batch 1] [--variants cpu|gpu|NAME=FLAGS;...] \
        [--iters 300] [--parallel 1] [--out results]

Before a query's clock starts, ``cbirrt.plan`` compiles its programs (initialisation,
the search loop, shortcutting, densification): about 3.5 minutes on the 2-core CPU and
5 minutes on an H200 (``results/gpu_h200``: 312 s of set-up before a single query) until
session 34 halved the programs; since then about 2 minutes on the CPU
(``results/compile_cpu.md``) and 61 s on an H100 (``results/gpu_h100/compile``). That is
most of a short benchmark run. For each variant (a set of ``XLA_FLAGS``) this
runs one child process, with the persistent compilation cache off, that

1. prepares the first ``--batch`` Joint-Space queries of the task's packaged scenes (as
   ``python -m jaxconn.bench`` does) and calls ``cbirrt.plan`` with no iterations: the
   set-up wall time, and each program's XLA backend compile time
   (``jax.monitoring``'s ``backend_compile_duration`` events; programs compile on
   threads side by side, so their sum exceeds the wall time);
2. plans the same queries with ``--iters`` iterations per problem (searches run one at a
   time across children, under a file lock, when ``--parallel`` > 1): milliseconds per
   tick, what a flag costs at run time, and whether the search took the same steps as
   the default's (a flag may change float rounding, so the same search is not promised).

Then (unless ``--no-hlo``) one more, untimed child compiles the first variant again with
XLA's text dump on (the dump itself slows compilation): each program's HLO size before
and after optimisation, its fusions and while loops, and for the largest program the
source functions its instructions come from (``hlo_stats``, ``hlo_sources``).

Default variants: on a CPU the XLA defaults against ``--xla_backend_optimization_level=0``
(what ``tests/conftest.py`` sets); on a GPU the defaults against
``--xla_gpu_autotune_level=0`` (no autotuning of matrix products and fusions) and
``--xla_gpu_enable_command_buffer=+WHILE,+CONDITIONAL`` (loops as CUDA-graph nodes, run on the
device without a host round trip per iteration). The limit:
compilation is host CPU work, one thread per program; a tick is a chain of small
dependent kernels, latency-bound on a GPU. Writes ``<out>/compile_<platform>.json`` and
``.md`` (atomically) with device, versions and the command.
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import fcntl
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import children  # noqa: E402  (bench/children.py: the child RESULT line)
BACKEND_COMPILE = "/jax/core/compile/backend_compile_duration"
VARIANTS = {
    "cpu": {"default": "", "O0": "--xla_backend_optimization_level=0"},
    "gpu": {"default": "", "autotune0": "--xla_gpu_autotune_level=0",
            # while loops and conditionals as CUDA-graph nodes (not in XLA's default command
            # buffer types): the tick's loops then need no device-to-host copy of their
            # predicate per iteration, the latency lever for one query alone
            "graph_while": "--xla_gpu_enable_command_buffer=+WHILE,+CONDITIONAL"},
}


def parse_variants(text: str) -> dict[str, str]:
  """'cpu' | 'gpu' | 'NAME=FLAGS;NAME=FLAGS' -> {name: XLA_FLAGS}."""
  if text in VARIANTS:
    return dict(VARIANTS[text])
  out = {}
  for part in filter(None, (p.strip() for p in text.split(";"))):
    name, sep, flags = part.partition("=")
    if not sep or not name.strip():
      raise ValueError(f"--variants: {part!r} is not NAME=FLAGS (or use 'cpu' / 'gpu')")
    out[name.strip()] = flags.strip()
  if not out:
    raise ValueError("--variants: no variant given")
  return out


def summarize_events(events: list[tuple[str, float]]) -> dict[str, dict]:
  """[(program, seconds)] -> {program: {"s": total, "count": n}}, largest first."""
  acc = collections.defaultdict(lambda: [0.0, 0])
  for name, sec in events:
    acc[name][0] += sec
    acc[name][1] += 1
  return {k: {"s": v[0], "count": v[1]}
          for k, v in sorted(acc.items(), key=lambda kv: -kv[1][0])}


PROGRAMS = ("_advance", "_shortcut", "_densify", "_init_batch", "_extract")


def hlo_stats(dump_dir) -> dict[str, dict]:
  """XLA's text dumps (``--xla_dump_to``) -> {"jit(name)": {"before": instructions before
  optimisation, "after": after, "fusions": fusion calls, "whiles": while loops}}: the size of
  what the backend compiles (on a CPU each fusion is one LLVM function)."""
  out = {}
  for f in sorted(pathlib.Path(dump_dir).glob("module_*.jit_*")):
    if not f.name.endswith("optimizations.txt"):
      continue
    stem = f.name.split(".", 2)[1]  # jit__advance
    name = f"jit({stem[len('jit_'):]})"
    text = f.read_text()
    row = out.setdefault(name, {})
    if f.name.endswith(".before_optimizations.txt"):
      row["before"] = text.count(" = ")
      row["sources"] = hlo_sources(text)
    elif f.name.endswith("_after_optimizations.txt"):
      row.update(after=text.count(" = "), fusions=text.count(" fusion("),
                 whiles=text.count(" while("))
  return out


def _section(text: str, name: str) -> list[str]:
  """The lines of a table (FileNames, FunctionNames, ...) at the end of an HLO text dump."""
  parts = text.split(f"\n{name}\n", 1)
  return parts[1].split("\n\n", 1)[0].splitlines() if len(parts) == 2 else []


def hlo_sources(text: str, top: int = 12) -> list[tuple[str, int]]:
  """An HLO text dump before optimisation -> [("file:function", instructions)], most first:
  each instruction counted once, at the innermost Python frame that emitted it (its
  ``stack_frame_id``), so the list says which source functions the program's size comes from."""
  files = {int(ln.split()[0]): ln.split(None, 1)[1].strip('"') for ln in _section(text, "FileNames")}
  funcs = {int(ln.split()[0]): ln.split(None, 1)[1].strip('"')
           for ln in _section(text, "FunctionNames")}
  locs = {}
  for ln in _section(text, "FileLocations"):
    d = dict(re.findall(r"(\w+)=(\d+)", ln))
    name = files.get(int(d.get("file_name_id", 0)), "?")
    short = name.split("/jaxconn/", 1)[-1] if "/jaxconn/" in name else pathlib.Path(name).name
    locs[int(ln.split()[0])] = f"{short}:{funcs.get(int(d.get('function_name_id', 0)), '?')}"
  frames = {int(ln.split()[0]): int(dict(re.findall(r"(\w+)=(\d+)", ln))["file_location_id"])
            for ln in _section(text, "StackFrames")}
  counts = collections.Counter(locs.get(frames.get(int(m), -1), "?")
                               for m in re.findall(r"stack_frame_id=(\d+)", text))
  return counts.most_common(top)


def _child(args) -> dict:
  """One variant, in this process (its XLA_FLAGS already set by the parent)."""
  import jax
  import numpy as np
  jax.config.update("jax_enable_compilation_cache", False)
  sys.path.insert(0, str(ROOT))
  from jaxconn import bench
  from jaxconn.planning import cbirrt

  events = []

  def listen(event, seconds, **kw):
    if event == BACKEND_COMPILE:
      events.append((str(kw.get("fun_name", "?")), float(seconds)))

  jax.monitoring.register_event_duration_secs_listener(listen)
  out = {}

  def probe(fns, cfg, starts, goals, params, lower, upper, keys, **kw):
    t0 = time.perf_counter()
    setup = cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys, time_limit=1.0,
                        max_iters=0)
    out.update(setup_s=time.perf_counter() - t0, programs=summarize_events(events))
    if args.dump:  # the untimed size pass: no search
      return setup
    lock = contextlib.nullcontext() if args.lock is None else _locked(args.lock)
    with lock:
      res = cbirrt.plan(fns, cfg, starts, goals, params, lower, upper, keys,
                        time_limit=args.time_limit, max_iters=args.iters)
    ticks = int(np.max(res.steps))
    out.update(search_s=float(res.elapsed_s), ticks=ticks,
               ms_per_tick=1e3 * float(res.elapsed_s) / max(ticks, 1),
               steps=[int(s) for s in res.steps], iterations=[int(i) for i in res.iterations],
               status=[int(s) for s in res.status])
    return res

  with tempfile.TemporaryDirectory() as tmp:
    bench.run_task(args.task, strategies=("joint",), num_scenes=args.batch,
                   time_limit=args.time_limit, out=tmp, batch_queries=args.batch,
                   plan_fn=probe, progress=False, check=0, log=lambda *a, **k: None)
  out["compile_s_sum"] = sum(p["s"] for p in out["programs"].values())
  if args.dump:
    out["hlo"] = hlo_stats(args.dump)
  dev = jax.devices()[0]
  out["device"] = f"{dev.platform}: {dev.device_kind}"
  return out


@contextlib.contextmanager
def _locked(path):
  with open(path, "a") as f:
    fcntl.flock(f, fcntl.LOCK_EX)
    try:
      yield
    finally:
      fcntl.flock(f, fcntl.LOCK_UN)


def _spawn(args, name: str, flags: str, lock: str | None, dump: str | None) -> subprocess.Popen:
  env = dict(os.environ)
  dump_flags = (f"--xla_dump_to={dump} --xla_dump_hlo_module_re={'|'.join(PROGRAMS)}"
                if dump else "")
  env["XLA_FLAGS"] = " ".join(filter(None, [os.environ.get("XLA_FLAGS", ""), flags, dump_flags]))
  env.pop("JAX_COMPILATION_CACHE_DIR", None)
  env["XLA_PYTHON_CLIENT_PREALLOCATE"] = "false"  # children share one GPU
  cmd = [sys.executable, __file__, "--child", "--task", args.task, "--batch", str(args.batch),
         "--iters", str(args.iters), "--time-limit", str(args.time_limit)]
  if lock:
    cmd += ["--lock", lock]
  if dump:
    cmd += ["--dump", dump]
  print(f"[compile] {name}: XLA_FLAGS={env['XLA_FLAGS']!r}", flush=True)
  return subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, text=True)


def _collect(name: str, proc: subprocess.Popen) -> dict:
  """-> the child's RESULT, or {"failed": why} (a flag that crashes XLA costs its own row,
  not the other variants' results)."""
  text, _ = proc.communicate()
  result = children.parse(text)
  if proc.returncode != 0 or result is None:
    why = f"exit {proc.returncode}" + ("" if result is not None else ", no result")
    print(f"[compile] {name}: failed ({why}); its error is above", flush=True)
    return {"failed": why}
  return result


def markdown(result: dict) -> str:
  env, rows = result["environment"], result["variants"]
  ok = {n: r for n, r in rows.items() if "failed" not in r}
  base = ok.get("default")
  lines = [f"# Planner compilation: {result['task']}, batch {result['batch']}", "",
           f"`{result['command']}`", "",
           f"Device {next(iter(ok.values()))['device']}, jax {env['jax']}, commit "
           f"{env['git_commit']}; persistent compilation cache off; "
           f"{'children in parallel, searches one at a time' if result['parallel'] > 1 else 'one variant at a time'}. "
           "Set-up: wall time of `cbirrt.plan` with no iterations (transfers, initialisation, "
           "every program compiled). Compile sum: XLA backend compile time over programs "
           "(they compile side by side). Same search: the timed search took the same steps "
           "and status as the default variant's.", "",
           "| variant | XLA_FLAGS | set-up s | compile sum s | largest program | ms / tick | "
           "ticks | set-up vs default | tick vs default | same search |",
           "|---|---|---|---|---|---|---|---|---|---|"]
  for name, r in rows.items():
    if "failed" in r:
      lines.append(f"| {name} | `{r['flags'] or '(none)'}` | failed ({r['failed']}) "
                   "| - | - | - | - | - | - | - |")
      continue
    top = next(iter(r["programs"].items()), ("-", {"s": 0.0}))
    same = "-" if base is None or name == "default" else (
        "yes" if (r["steps"], r["status"]) == (base["steps"], base["status"]) else "no")
    rel = lambda k: "-" if base is None or name == "default" else f"{r[k] / base[k]:.2f}x"
    lines.append(f"| {name} | `{r['flags'] or '(none)'}` | {r['setup_s']:.1f} | "
                 f"{r['compile_s_sum']:.1f} | {top[0]} {top[1]['s']:.1f} s | "
                 f"{r['ms_per_tick']:.2f} | {r['ticks']} | {rel('setup_s')} | "
                 f"{rel('ms_per_tick')} | {same} |")
  hlo = result.get("hlo")
  if hlo:
    name, timed = hlo["variant"], rows[hlo["variant"]]["programs"]
    lines += ["", f"Program size ({name} flags; a separate untimed compilation with XLA's "
              "text dump on): HLO instructions before / after optimisation, fusions (on a "
              "CPU one LLVM function each) and while loops, beside each program's backend "
              f"compile time in the timed {name} run.", "",
              "| program | compile s | HLO before | HLO after | fusions | whiles |",
              "|---|---|---|---|---|---|"]
    for prog, st in sorted(hlo["programs"].items(), key=lambda kv: -kv[1].get("after", 0)):
      sec = timed.get(prog, {}).get("s")
      lines.append(f"| {prog} | {'-' if sec is None else f'{sec:.1f}'} | "
                   f"{st.get('before', '-')} | {st.get('after', '-')} | "
                   f"{st.get('fusions', '-')} | {st.get('whiles', '-')} |")
    big = max(hlo["programs"].items(), key=lambda kv: kv[1].get("before", 0))
    if big[1].get("sources"):
      lines += ["", f"Where {big[0]}'s {big[1]['before']} HLO instructions (before "
                "optimisation) come from, by the innermost source function that emitted each:",
                "", "| source function | instructions | share |", "|---|---|---|"]
      lines += [f"| `{src}` | {n} | {100 * n / big[1]['before']:.0f} % |"
                for src, n in big[1]["sources"]]
  return "\n".join(lines) + "\n"


def main(argv=None) -> int:
  p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
  p.add_argument("--task", default="dual_fixed")
  p.add_argument("--batch", type=int, default=1, help="queries planned in one call")
  p.add_argument("--variants", default=None,
                 help="'cpu', 'gpu' or 'NAME=FLAGS;...' (default: the device's platform)")
  p.add_argument("--iters", type=int, default=300, help="iterations per problem, timed search")
  p.add_argument("--time-limit", type=float, default=60.0, help="timed search's limit (s)")
  p.add_argument("--parallel", type=int, default=1, help="children compiling at once")
  p.add_argument("--out", default=str(ROOT / "results"))
  p.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
  p.add_argument("--lock", default=None, help=argparse.SUPPRESS)
  p.add_argument("--dump", default=None, help=argparse.SUPPRESS)
  p.add_argument("--no-hlo", action="store_true",
                 help="skip the HLO size statistics (an XLA text dump of the planner's programs)")
  args = p.parse_args(argv)
  if args.batch < 1 or args.iters < 1 or args.parallel < 1:
    p.error("--batch, --iters and --parallel must be >= 1")
  if args.child:
    children.emit(_child(args))
    return 0
  spec = args.variants
  if spec is None:  # the platform, without initialising a backend in this process
    spec = "gpu" if _has_gpu() else "cpu"
  try:
    variants = parse_variants(spec)
  except ValueError as e:
    p.error(str(e))
  # The timed variants, then (unless --no-hlo) one untimed pass with XLA's text dump on
  # (writing it slows compilation by about a fifth), for the first variant's program sizes.
  first = next(iter(variants))
  jobs = [(n, f, False) for n, f in variants.items()]
  if not args.no_hlo:
    jobs.append((f"{first} (HLO dump)", variants[first], True))
  rows, hlo = {}, None
  with tempfile.TemporaryDirectory() as tmp:
    lock = str(pathlib.Path(tmp) / "search.lock") if args.parallel > 1 else None
    for k in range(0, len(jobs), args.parallel):
      procs = [(n, f, dump, _spawn(args, n, f, lock, str(pathlib.Path(tmp) / f"dump_{k + i}")
                                   if dump else None))
               for i, (n, f, dump) in enumerate(jobs[k:k + args.parallel])]
      for n, f, dump, proc in procs:
        r = _collect(n, proc)
        if dump:
          if "failed" not in r:
            hlo = {"variant": first, "flags": f, "programs": r["hlo"]}
          continue
        rows[n] = {"flags": f, **r}
        if "failed" in r:
          continue
        print(f"[compile] {n}: set-up {r['setup_s']:.1f} s, {r['ms_per_tick']:.2f} ms / tick",
              flush=True)
  sys.path[:0] = [str(ROOT), str(ROOT / "bench")]
  from jaxconn import bench
  from train import write_results
  env = bench.environment()
  command = "python bench/compile.py " + " ".join(sys.argv[1:] if argv is None else argv)
  result = {"task": args.task, "batch": args.batch, "iters": args.iters,
            "parallel": args.parallel, "variants": rows, "hlo": hlo, "environment": env,
            "command": command}
  done = [r for r in rows.values() if "failed" not in r]
  if not done:
    raise SystemExit("compile: every variant failed; their errors are above")
  plat = done[0]["device"].split(":")[0]
  text = markdown(result)
  write_results(f"compile_{plat}", result, text, out=args.out)
  print(text)
  return 0


def _has_gpu() -> bool:
  import shutil
  return shutil.which("nvidia-smi") is not None and subprocess.run(
      ["nvidia-smi", "-L"], capture_output=True, check=False).returncode == 0


if __name__ == "__main__":
  sys.exit(main())
