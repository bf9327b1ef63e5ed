#!/usr/bin/env python3
"""Cost of the ChialvoSundaresan RAS model against OpenFOAM's kineticTheory.

Runs the stock RAS/fluidisedBed tutorial of a solver family for the same number of
time steps with stock kineticTheory (the tutorial's Gidaspow / Lun / SinclairJackson
sub-models) and with the plug-in's ChialvoSundaresan RAS model, in one invocation,
and prints the time per step of each and their ratio (ChialvoSundaresan / stock).
With ``--shear-correction`` the ChialvoSundaresan model runs twice per repeat, with
``shearCorrection none`` (Table I) and ``shearCorrection shearRatio`` (beyond the
paper, docs/model.md), and the ratio shearRatio / none is printed too; the runs of a
repeat are then interleaved one after the other (order rotated every repeat). With
``--diagnostics`` the same for the model with its default coefficients and with
``writeDiagnostics on`` (the diagnostic fields, and every correct() the pPrime and the
phase-pressure force of docs/cpp.md "The phase-pressure force"): the ratio on / off.

Time per step = the solver's own CPU time (``ExecutionTime``) between the end of
the first ``--skip`` steps and the last step, divided by the number of steps in
between (start-up, mesh and field reading excluded). ``--repeats`` pairs of runs
are made; by default the two runs of a pair run at the same time, one per core,
so that whatever else loads the machine slows both alike (``--sequential`` runs
them one after the other instead). The ratio reported is the median of the
per-pair ratios; the ratio of the fastest runs of each model and the wall-clock
ratios (``ClockTime``) are printed too.

With ``--instructions`` the three (stock, CS-none, CS-spin — ``shearCorrection
shearRatioRoughSpheres``, the library's default, which also transports Θ_r; ``--models``
chooses, e.g. ``CS-none,CS-shearRatio``) run under valgrind's callgrind instead, and the instructions executed per step are compared: a count the
load of the machine does not change (the CPU-time ratios spread by +-8 % per repeat
even on an idle machine), with the RAS model's own ``correct()`` share and the linear
solvers' iterations per step, so that a difference can be told apart as closure code
or as a changed flow.

Usage:
    python benchmarks/bench_kt.py [--family twoPhaseEulerFoam] [--steps 300]
                                  [--repeats 3] [--skip 20] [--keep DIR]
                                  [--sequential] [--shear-correction | --diagnostics]
    python benchmarks/bench_kt.py --instructions [--steps 60] [--skip 20]
                                  [--models stock,CS-none,CS-shearRatio,CS-spin]
Needs the installed Debian OpenFOAM v1912 and the plug-in in platform/lib
(``bash scripts/setup.sh``).
"""
from __future__ import annotations

import argparse
import re
import threading
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from cpp_cases.foamcase import (DELTA_T, FAMILIES, clone, copy_tutorial, cs_ras,  # noqa: E402
                                lib_path, run, set_control, solver_ok, stock_kt_ras,
                                write_turbulence)

CS_COEFFS = "        e 0.8;\n        mu 0.3;\n"
EXTRA = {"ChialvoSundaresan": "", "CS-none": "        shearCorrection none;\n",
         "CS-shearRatio": "        shearCorrection shearRatio;\n",
         "CS-spin": "        shearCorrection shearRatioRoughSpheres;\n",
         "CS-diagnostics": "        writeDiagnostics on;\n"}
"""model name -> the coefficients written besides e and mu ("": the C++ defaults)"""


def time_per_step(log: str, skip: int) -> tuple[float, float, int]:
    """(CPU s/step, wall s/step, steps timed) from a solver log."""
    cpu, wall = [], []
    for m in re.finditer(r"^ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s",
                         log, flags=re.M):
        cpu.append(float(m.group(1)))
        wall.append(float(m.group(2)))
    n = len(cpu)
    if n <= skip + 1:
        raise RuntimeError(f"only {n} time steps in the log")
    steps = n - 1 - skip
    return ((cpu[-1] - cpu[skip]) / steps, (wall[-1] - wall[skip]) / steps, steps)


def run_jobs(target, jobs: list[tuple], parallel: bool = True) -> None:
    """Call ``target(*job)`` for every job, all at once in threads (``parallel``) or one
    after the other; every job runs even if one fails, then the first error is raised."""
    errors: list[BaseException] = []

    def call(job: tuple) -> None:
        try:
            target(*job)
        except BaseException as exc:  # re-raised below, after every job has run
            errors.append(exc)

    if parallel:
        threads = [threading.Thread(target=call, args=(job,)) for job in jobs]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    else:
        for job in jobs:
            call(job)
    if errors:
        raise errors[0]


def run_case(base: Path, work: Path, family: str, name: str, model: str,
             steps: int, prefix: list[str] | None = None) -> str:
    """Run ``model`` for ``steps`` time steps in a clone of ``base``; the solver log.
    ``prefix``: a command the solver runs under (e.g. valgrind)."""
    case = clone(base, work / name)
    end = steps * DELTA_T
    # no output during the timed steps except at the end
    set_control(case, end_time=end, write_interval=end, libs=[str(lib_path(family))],
                write_precision=6)
    if model == "stock":
        write_turbulence(case, stock_kt_ras())
    else:
        write_turbulence(case, cs_ras(CS_COEFFS + EXTRA[model]))
    cmd = [FAMILIES[family]["solver"]]
    if prefix:
        cmd = [a.replace("{case}", str(case)) for a in prefix] + cmd
    proc = run(case, cmd, "log.solver", timeout=4 * 3600,
               env={"FOAM_SIGFPE": "false"} if prefix else None)
    if not solver_ok(proc.stdout):
        raise RuntimeError(f"{name} did not finish: see {case}/log.solver")
    return proc.stdout


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--family", choices=sorted(FAMILIES), default="twoPhaseEulerFoam")
    ap.add_argument("--steps", type=int, default=300, help="time steps per run (300)")
    ap.add_argument("--repeats", type=int, default=3, help="pairs of runs (3)")
    ap.add_argument("--skip", type=int, default=20, help="steps excluded at the start (20)")
    ap.add_argument("--keep", type=Path, help="keep the cases in this folder")
    ap.add_argument("--sequential", action="store_true",
                    help="run the two models of a pair one after the other")
    ap.add_argument("--shear-correction", action="store_true",
                    help="three runs per repeat: stock, ChialvoSundaresan with "
                         "shearCorrection none (Table I) and with shearRatio, one after "
                         "the other (implies --sequential)")
    ap.add_argument("--diagnostics", action="store_true",
                    help="two runs per repeat: ChialvoSundaresan with its defaults and "
                         "with writeDiagnostics on, one after the other (implies "
                         "--sequential)")
    ap.add_argument("--instructions", action="store_true",
                    help="instructions per step under valgrind's callgrind (--models; "
                         "stock, CS-none, CS-spin), a count the machine's load does not "
                         "change; --steps timed steps after --skip (--steps 60 --skip 20: "
                         "~15 min on 2 cores)")
    ap.add_argument("--models", default="stock,CS-none,CS-spin",
                    help="with --instructions: the models counted, comma-separated, from "
                         f"stock, {', '.join(EXTRA)} (default stock,CS-none,CS-spin: stock "
                         "kineticTheory, Table I and the library's default shearCorrection)")
    args = ap.parse_args(argv)
    args.models = tuple(m for m in args.models.split(",") if m)
    bad = [m for m in args.models if m != "stock" and m not in EXTRA]
    if bad or not args.models:
        ap.error(f"--models = {','.join(args.models)!r}: unknown {bad}; valid: stock, "
                 f"{', '.join(EXTRA)}")
    if args.instructions:
        if args.steps < 1:
            ap.error(f"--steps = {args.steps} must be at least 1 with --instructions")
    elif args.steps <= args.skip + 1:
        ap.error("--steps must exceed --skip + 1")
    if args.repeats < 1:
        ap.error("--repeats must be at least 1")
    if args.instructions:
        return instructions_benchmark(args)
    if args.shear_correction and args.diagnostics:
        ap.error("--shear-correction and --diagnostics exclude each other")
    if args.shear_correction:
        return interleaved_benchmark(args, ("stock", "CS-none", "CS-shearRatio"),
                                     (("CS-shearRatio", "CS-none"), ("CS-none", "stock"),
                                      ("CS-shearRatio", "stock")))
    if args.diagnostics:
        return interleaved_benchmark(args, ("ChialvoSundaresan", "CS-diagnostics"),
                                     (("CS-diagnostics", "ChialvoSundaresan"),))

    with tempfile.TemporaryDirectory(prefix="bench_kt_") as tmp:
        work = args.keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        base = copy_tutorial(args.family, work / "base")
        rows = []
        models = ("stock", "ChialvoSundaresan")
        for r in range(args.repeats):
            logs: dict[str, str] = {}

            def one(model: str, r: int = r) -> None:
                logs[model] = run_case(base, work, args.family, f"{model}_{r}", model,
                                       args.steps)

            order = models if not args.sequential or r % 2 == 0 else models[::-1]
            run_jobs(one, [(m,) for m in order], parallel=not args.sequential)
            pair = {m: time_per_step(logs[m], args.skip) for m in models}
            for m in models:
                cpu, wall, n = pair[m]
                print(f"  pair {r + 1}/{args.repeats} {m:18s} {n} steps: "
                      f"{1e3 * cpu:8.2f} ms/step CPU, {1e3 * wall:8.2f} ms/step wall",
                      flush=True)
            rows.append(pair)

    ratios_cpu = [p["ChialvoSundaresan"][0] / p["stock"][0] for p in rows]
    ratios_wall = [p["ChialvoSundaresan"][1] / p["stock"][1] for p in rows]
    stock_cpu = statistics.median(p["stock"][0] for p in rows)
    cs_cpu = statistics.median(p["ChialvoSundaresan"][0] for p in rows)
    print()
    mode = "one after the other" if args.sequential else "side by side"
    print(f"family: {args.family}; {args.steps} steps per run ({args.steps * DELTA_T:g} s), "
          f"first {args.skip} excluded; {args.repeats} pairs run {mode}")
    print(f"stock kineticTheory (Gidaspow/Lun/SinclairJackson): {1e3 * stock_cpu:.2f} ms/step")
    print(f"ChialvoSundaresan:                                  {1e3 * cs_cpu:.2f} ms/step")
    print("per-pair ratios (CPU): " + ", ".join(f"{x:.3f}" for x in ratios_cpu))
    print("per-pair ratios (wall): " + ", ".join(f"{x:.3f}" for x in ratios_wall))
    fastest = (min(p["ChialvoSundaresan"][0] for p in rows)
               / min(p["stock"][0] for p in rows))
    print(f"ratio of the fastest runs (CPU): {fastest:.3f}")
    print(f"time-per-step ratio ChialvoSundaresan/stock (median, CPU): "
          f"{statistics.median(ratios_cpu):.3f}")
    return 0


def interleaved_benchmark(args: argparse.Namespace, models: tuple[str, ...],
                          pairs: tuple[tuple[str, str], ...]) -> int:
    """``models`` interleaved: repeat r runs them one after the other, in an order
    rotated by r (so that a drift of the machine's load is shared); the ratios a/b of
    ``pairs`` per repeat, medians printed."""
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench_kt_") as tmp:
        work = args.keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        base = copy_tutorial(args.family, work / "base")
        for r in range(args.repeats):
            k = r % len(models)
            order = models[k:] + models[:k]
            res = {}
            for m in order:
                log = run_case(base, work, args.family, f"{m}_{r}", m, args.steps)
                res[m] = time_per_step(log, args.skip)
                cpu, wall, n = res[m]
                print(f"  repeat {r + 1}/{args.repeats} {m:14s} {n} steps: "
                      f"{1e3 * cpu:8.2f} ms/step CPU, {1e3 * wall:8.2f} ms/step wall",
                      flush=True)
            rows.append(res)

    def ratios(a: str, b: str, k: int = 0) -> list[float]:
        return [p[a][k] / p[b][k] for p in rows]

    print()
    print(f"family: {args.family}; {args.steps} steps per run ({args.steps * DELTA_T:g} s), "
          f"first {args.skip} excluded; {args.repeats} repeats of ({', '.join(models)}) "
          "one after the other, order rotated")
    for m in models:
        print(f"{m:14s} median {1e3 * statistics.median(p[m][0] for p in rows):8.2f} ms/step "
              f"CPU (fastest {1e3 * min(p[m][0] for p in rows):.2f})")
    for a, b in pairs:
        rc, rw = ratios(a, b, 0), ratios(a, b, 1)
        fastest = min(p[a][0] for p in rows) / min(p[b][0] for p in rows)
        print(f"{a}/{b}: per-repeat CPU " + ", ".join(f"{x:.3f}" for x in rc)
              + f"; median CPU {statistics.median(rc):.3f}, wall {statistics.median(rw):.3f}"
              f", fastest runs {fastest:.3f}")
    return 0


CALLGRIND = ["valgrind", "--tool=callgrind", "--callgrind-out-file={case}/callgrind.out"]


def callgrind_total(path: Path) -> int:
    """Instructions executed (Ir) of a callgrind output file: its ``summary:`` line
    (older valgrind: ``totals:``)."""
    for line in path.read_text().splitlines():
        if line.startswith(("summary:", "totals:")):
            return int(line.split()[1])
    raise RuntimeError(f"{path}: no summary line (did valgrind finish?)")


def solver_iterations(log: str) -> int:
    """Linear-solver iterations of a solver log, summed over every solve."""
    return sum(int(m) for m in re.findall(r"No Iterations (\d+)", log))


def correct_instructions(path: Path) -> int:
    """Inclusive instructions of the RAS model's ``correct()`` (ChialvoSundaresanModel or
    stock kineticTheoryModel) in a callgrind output file, by ``callgrind_annotate
    --inclusive=yes``; 0 if neither is listed."""
    import subprocess
    out = subprocess.run(["callgrind_annotate", "--inclusive=yes", str(path)],
                         capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        if re.search(r"RASModels::(ChialvoSundaresanModel|kineticTheoryModel)::correct\(\)", line):
            return int(line.split()[0].replace(",", ""))
    return 0


def instructions_benchmark(args: argparse.Namespace) -> int:
    """Instructions per time step of ``args.models`` (stock, CS-none and CS-shearRatio by
    default), counted by callgrind: each model runs twice from the same start, for ``skip`` and for
    ``skip + steps`` steps; per step = (I_long - I_short)/steps, so start-up, mesh and
    field reading cancel. A count of what the CPU executes, repeatable to ~1e-4
    whatever else the machine does (the wall-time ratios of the other
    modes carry +-8 % per repeat here); it does not see memory stalls (not measured)."""
    import shutil
    if shutil.which("valgrind") is None:
        print("bench_kt.py: --instructions needs valgrind (apt-get install valgrind)",
              file=sys.stderr)
        return 2
    models = args.models
    per_step: dict[str, float] = {}
    with tempfile.TemporaryDirectory(prefix="bench_kt_") as tmp:
        work = args.keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        base = copy_tutorial(args.family, work / "base")
        counts: dict[tuple[str, int], int] = {}
        iters: dict[tuple[str, int], int] = {}
        ras: dict[tuple[str, int], int] = {}
        n0 = max(args.skip, 1)
        n1 = args.skip + args.steps

        def one(m: str, n: int) -> None:
            name = f"{m}_{n}"
            log = run_case(base, work, args.family, name, m, n, prefix=CALLGRIND)
            steps = len(re.findall(r"^ExecutionTime = ", log, flags=re.M))
            if steps != n:
                raise RuntimeError(f"{name}: {steps} steps in the log, expected {n}")
            out = work / name / "callgrind.out"
            counts[(m, n)] = callgrind_total(out)
            iters[(m, n)] = solver_iterations(log)
            ras[(m, n)] = correct_instructions(out)
            print(f"  {m:14s} {n:4d} steps: {counts[(m, n)]:.6e} instructions, "
                  f"{iters[(m, n)]} solver iterations", flush=True)

        for m in models:                          # two at a time, one per core
            run_jobs(one, [(m, n0), (m, n1)])
        for m in models:
            per_step[m] = (counts[(m, n1)] - counts[(m, n0)]) / (n1 - n0)
    print()
    print(f"family: {args.family}; instructions per step over steps {n0 + 1}-{n1} "
          f"(callgrind, runs of {n0} and {n1} steps)")
    for m in models:
        ras_step = (ras[(m, n1)] - ras[(m, n0)]) / (n1 - n0)
        it = (iters[(m, n1)] - iters[(m, n0)]) / (n1 - n0)
        print(f"{m:14s} {per_step[m]:.6e} instructions/step, of which the RAS model's "
              f"correct() {ras_step:.4e} ({100 * ras_step / per_step[m]:.2f} %); "
              f"{it:.2f} solver iterations/step")
    base_model = "CS-none" if "CS-none" in models else models[0]
    for a in models:
        if a != base_model:
            print(f"{a}/{base_model}: {per_step[a] / per_step[base_model]:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
