#!/usr/bin/env python3
"""Cost of the ChialvoSundaresan RAS model against OpenFOAM's kineticTheory.

Runs the stock RAS/fluidisedBed tutorial of a solver family for the same number of
time steps with stock kineticTheory (the tutorial's Gidaspow / Lun / SinclairJackson
sub-models) and with the plug-in's ChialvoSundaresan RAS model, in one invocation,
and prints the time per step of each and their ratio (ChialvoSundaresan / stock).
With ``--shear-correction`` the ChialvoSundaresan model runs twice per repeat, with
``shearCorrection none`` (Table I) and ``shearCorrection shearRatio`` (beyond the
paper, docs/model.md), and the ratio shearRatio / none is printed too; the runs of a
repeat are then interleaved one after the other (order rotated every repeat).

Time per step = the solver's own CPU time (``ExecutionTime``) between the end of
the first ``--skip`` steps and the last step, divided by the number of steps in
between (start-up, mesh and field reading excluded). ``--repeats`` pairs of runs
are made; by default the two runs of a pair run at the same time, one per core,
so that whatever else loads the machine slows both alike (``--sequential`` runs
them one after the other instead). The ratio reported is the median of the
per-pair ratios; the ratio of the fastest runs of each model and the wall-clock
ratios (``ClockTime``) are printed too.

Usage:
    python benchmarks/bench_kt.py [--family twoPhaseEulerFoam] [--steps 300]
                                  [--repeats 3] [--skip 20] [--keep DIR]
                                  [--sequential] [--shear-correction]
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
SHEAR = {"ChialvoSundaresan": None, "CS-none": "none", "CS-shearRatio": "shearRatio"}
"""model name -> shearCorrection written (None: not written, the C++ default)"""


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


def run_case(base: Path, work: Path, family: str, name: str, model: str,
             steps: int) -> str:
    case = clone(base, work / name)
    end = steps * DELTA_T
    # no output during the timed steps except at the end
    set_control(case, end_time=end, write_interval=end, libs=[str(lib_path(family))],
                write_precision=6)
    if model == "stock":
        write_turbulence(case, stock_kt_ras())
    else:
        sc = SHEAR[model]
        write_turbulence(case, cs_ras(CS_COEFFS + ("" if sc is None else
                                                   f"        shearCorrection {sc};\n")))
    proc = run(case, [FAMILIES[family]["solver"]], "log.solver")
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
    args = ap.parse_args(argv)
    if args.steps <= args.skip + 1:
        ap.error("--steps must exceed --skip + 1")
    if args.repeats < 1:
        ap.error("--repeats must be at least 1")
    if args.shear_correction:
        return shear_correction_benchmark(args)

    with tempfile.TemporaryDirectory(prefix="bench_kt_") as tmp:
        work = args.keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        base = copy_tutorial(args.family, work / "base")
        rows = []
        models = ("stock", "ChialvoSundaresan")
        for r in range(args.repeats):
            logs: dict[str, str] = {}
            errors: list[BaseException] = []

            def one(model: str, r: int = r) -> None:
                try:
                    logs[model] = run_case(base, work, args.family, f"{model}_{r}", model,
                                           args.steps)
                except BaseException as exc:  # reported below
                    errors.append(exc)

            if args.sequential:
                for m in (models if r % 2 == 0 else models[::-1]):
                    one(m)
            else:
                threads = [threading.Thread(target=one, args=(m,)) for m in models]
                for t in threads:
                    t.start()
                for t in threads:
                    t.join()
            if errors:
                raise errors[0]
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


def shear_correction_benchmark(args: argparse.Namespace) -> int:
    """stock, CS-none and CS-shearRatio interleaved: repeat r runs the three one after
    the other, in an order rotated by r (so that a drift of the machine's load is
    shared); ratios per repeat, medians printed."""
    models = ("stock", "CS-none", "CS-shearRatio")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench_kt_") as tmp:
        work = args.keep or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        base = copy_tutorial(args.family, work / "base")
        for r in range(args.repeats):
            order = models[r % 3:] + models[:r % 3]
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
          f"first {args.skip} excluded; {args.repeats} repeats of (stock, CS-none, "
          f"CS-shearRatio) one after the other, order rotated")
    for m in models:
        print(f"{m:14s} median {1e3 * statistics.median(p[m][0] for p in rows):8.2f} ms/step "
              f"CPU (fastest {1e3 * min(p[m][0] for p in rows):.2f})")
    for a, b in (("CS-shearRatio", "CS-none"), ("CS-none", "stock"),
                 ("CS-shearRatio", "stock")):
        rc, rw = ratios(a, b, 0), ratios(a, b, 1)
        fastest = min(p[a][0] for p in rows) / min(p[b][0] for p in rows)
        print(f"{a}/{b}: per-repeat CPU " + ", ".join(f"{x:.3f}" for x in rc)
              + f"; median CPU {statistics.median(rc):.3f}, wall {statistics.median(rw):.3f}"
              f", fastest runs {fastest:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
