"""The ``mkt case`` command: list, run, report, compare and export the tutorials."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from ..errors import Failed
from ..fileio import atomic_write_text
from .bed import pooled_dp_over_weight
from .bed_report import pooled_figure, report
from .run import CASES, ROOT, TUTORIALS, case_info, run_case

__all__ = ["add_subparser"]


def _cmd_list(args: argparse.Namespace) -> int:
    for name, info in CASES.items():
        mark = "" if (TUTORIALS / name).is_dir() else "  (not available)"
        print(f"{name:28s} {info.description}{mark}")
    return 0


def _run_and_time(option: str, spec: str, what: str) -> tuple[Path, float]:
    """Parse the RUN_DIR:<what> value of a CLI option."""
    path, sep, ts = spec.rpartition(":")
    if not sep or not path:
        raise ValueError(f"{option} {spec!r}: expected RUN_DIR:{what}")
    try:
        return Path(path), float(ts)
    except ValueError:
        raise ValueError(f"{option} {spec!r}: {what} {ts!r} is not a number") from None


def _cmd_run(args: argparse.Namespace) -> int:
    start_from = _run_and_time("--start-from", args.start_from, "TIME") if args.start_from else None
    run = run_case(args.name, args.run_dir, np_=args.np, end_time=args.end_time,
                   write_interval=args.write_interval, resume=args.resume,
                   progress=not args.quiet, start_from=start_from)
    print(f"finished: {run}")
    if args.report:
        return _cmd_report(argparse.Namespace(name=args.name, run_dir=str(run), out=None,
                                              compare=args.compare, t_start=None, pool=None,
                                              time=None, tail=0.25))
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    info = case_info(args.name)
    run = Path(args.run_dir) if args.run_dir else ROOT / "runs" / args.name
    if not run.is_dir():
        raise ValueError(f"run folder {str(run)!r} does not exist (run `mkt case run {args.name}` first)")
    out = Path(args.out) if args.out else ROOT / "reports" / args.name
    if info.kind == "chute":
        from .chute import chute_report

        chute_report(run, out, time=args.time, compare=args.compare, tail=args.tail)
        print(f"report: {out}")
        return 0
    if info.kind == "multiphaseBed":
        from .multiphase import multiphase_report

        if args.time is not None or args.compare or args.pool:
            raise ValueError("--time, --compare and --pool are not options of the N-phase "
                             "bed report")
        summary = multiphase_report(run, out, args.t_start)
        print(f"{args.name}: phases {', '.join(summary['phases'])}; dp/W (t >= "
              f"{summary['t_start_average']:g} s) = {summary['dp_over_weight_mean']}; "
              "volume drift " + ", ".join(f"{k} {v:.2e}" for k, v in
                                          summary["volume_drift_rel"].items()))
        b = summary.get("momentum_budget", {})
        if "R" in b:
            print(f"  momentum budget over {len(b['windows'])} windows from "
                  f"{b['windows'][0]['t_a']:g} s (shares of W, ± block-averaging errors): "
                  + ", ".join(f"{label} {b[k]['mean']:.4f} ± {b[k]['standard_error']:.4f}"
                              for k, label in (("dp", "dp"), ("F", "phase-pressure force F"),
                                               ("dMdt", "dM/dt"), ("R", "rest R"))))
        if "segregation_index" in summary:
            print(f"  segregation index S at the last write: "
                  f"{summary['segregation_index']['S'][-1]:.4f}")
        print(f"report: {out}")
        return 0
    if info.kind != "bed":
        raise ValueError(f"case {args.name!r} ({info.kind}) has no report; see its README")
    if args.time is not None:
        raise ValueError("--time is an option of the inclinedChute report only")
    runs = {args.name: run}
    for other in args.compare or []:
        label, _, path = other.partition("=")
        if not path:
            label, path = Path(other).name, other
        if not Path(path).is_dir():
            raise ValueError(f"--compare run folder {path!r} does not exist")
        runs[label] = Path(path)
    pool = [_run_and_time("--pool", spec, "T_START") for spec in args.pool or []]
    for path, _t in pool:
        if not path.is_dir():
            raise ValueError(f"--pool run folder {str(path)!r} does not exist")
    summaries = report(runs, out, args.t_start)
    _print_summaries(summaries)
    if pool:
        chains = [(run, summaries[args.name]["t_start_average"])] + pool
        pooled, series = pooled_dp_over_weight(chains)
        pooled_figure(chains, series, pooled, out / "pressure_drop_pooled.png")
        summaries[args.name]["dp_over_weight_pooled"] = pooled
        atomic_write_text(out / "summary.json", json.dumps(summaries, indent=2) + "\n")
        for c in pooled["chains"]:
            print(f"  chain {c['run']} ({c['t_start']:g}-{c['t_end']:g} s): dp/weight = "
                  f"{c['mean']:.4f} ± {c['standard_error']:.4f}")
        batch = ", ".join(f"{v:.4f}" for v in pooled["batch_means_standard_errors"].values())
        print(f"  pooled over {len(chains)} independent runs: dp/weight = {pooled['mean']:.4f} "
              f"± {pooled['standard_error']:.4f} (standard error; batch means: {batch}; "
              f"largest {pooled['standard_error_max']:.4f}; pressure_drop_pooled.png)")
    print(f"report: {out}")
    return 0


def _cmd_compare(args: argparse.Namespace) -> int:
    """Run the new-model bed and the stock bed side by side (one core each), then report."""
    from concurrent.futures import ThreadPoolExecutor

    names = [args.name, args.reference]
    for n in names:
        if case_info(n).kind != "bed":
            raise ValueError(f"case {n!r} is not a fluidised bed")
    base = Path(args.runs)
    with ThreadPoolExecutor(max_workers=2) as pool:
        futures = [pool.submit(run_case, n, base / n, np_=args.np, end_time=args.end_time,
                               progress=not args.quiet, bar_position=i)
                   for i, n in enumerate(names)]
        runs = [f.result() for f in futures]
    out = Path(args.out) if args.out else ROOT / "reports" / args.name
    summaries = report({args.name: runs[0], args.reference: runs[1]}, out, args.t_start)
    _print_summaries(summaries)
    s0, s1 = summaries[args.name], summaries[args.reference]
    if "seconds_per_step" in s0 and "seconds_per_step" in s1:
        print(f"time per step, {args.name}/{args.reference}: "
              f"{s0['seconds_per_step'] / s1['seconds_per_step']:.3f} (run side by side)")
    print(f"report: {out}")
    return 0


def _cmd_export(args: argparse.Namespace) -> int:
    from .export import export_run

    if args.name in CASES and not Path(args.name).is_dir():
        run = ROOT / "runs" / args.name
    else:
        run = Path(args.name)
    if not (run / "system" / "controlDict").exists():
        raise ValueError(f"NAME_OR_RUN = {args.name!r}: {str(run)!r} is not a run folder "
                         f"(a tutorial name {sorted(CASES)} or a folder with system/controlDict)")
    out = Path(args.out) if args.out else ROOT / "reports" / run.resolve().name / "export"
    times = [t.strip() for t in args.times.split(",")] if args.times else None
    path = export_run(run, out, times, args.format)
    print(f"exported: {path}")
    return 0


def _cmd_split_check(args: argparse.Namespace) -> int:
    """The split-phase invariance of the N-phase library (multiphaseFluidisedBed)."""
    from .multiphase import run_split_check

    for flag, value in (("--end-time", args.end_time), ("--write-interval", args.write_interval)):
        if value is not None and not value > 0:
            raise ValueError(f"{flag} = {value} must be > 0")
    res = run_split_check(Path(args.runs), args.end_time, args.write_interval,
                          progress=not args.quiet)
    out = Path(args.out)
    atomic_write_text(out / "summary.json", json.dumps(res, indent=2) + "\n")
    for ref in ("vs_one_phase_multiphase", "vs_reactingTwoPhaseEulerFoam"):
        print(f"split bed {ref.replace('_', ' ')}:")
        for r in res[ref]:
            extra = (f", Theta in the bed {r['theta_max_rel_in_bed']:.2e}"
                     if "theta_max_rel_in_bed" in r else "")
            print(f"  t = {r['t']:.4f} s: max|sum alpha - alpha| = {r['alpha_sum_max_abs']:.2e}, "
                  f"|d dp|/dp = {r['dp_rel']:.2e}, max|d Theta|/max Theta = "
                  f"{r['theta_max_rel']:.2e}{extra}")
    tol = res["tolerance"]
    verdict = "holds" if res["passed"] else "FAILS"
    print(f"stated tolerance over the first {tol['steps']} steps (vs the one-phase N-phase bed): "
          f"{verdict} (sum alpha {tol['alpha_sum_max_abs']:g}, dp {tol['dp_rel']:g}, Theta in "
          f"the bed {tol['theta_max_rel_in_bed']:g}); {out / 'summary.json'}")
    if not res["passed"]:
        raise Failed("split-phase invariance outside the stated tolerance")
    return 0


def _print_summaries(summaries: dict[str, Any]) -> None:
    for label, s in summaries.items():
        print(f"{label}: dp/weight = {s['dp_over_weight']:.4f} "
              f"(dp {s['dp_mean_Pa']:.1f} ± {s['dp_std_Pa']:.1f} Pa, weight {s['bed_weight_per_area_Pa']:.1f} Pa), "
              f"expansion {s['bed_expansion_mean']:.3f}, mass drift {s['solids_mass_relative_drift_max']:.2e}, "
              f"{s.get('seconds_per_simulated_second', float('nan')):.0f} s per simulated s")
        print(f"  time average dp/weight = {s['dp_over_weight']:.3f} "
              f"± {s['dp_over_weight_standard_error']:.3f} (standard error, block averaging)")
        if "dp_plus_F_over_weight" in s:
            print(f"  phase-pressure force F = {s['phase_pressure_force_mean_Pa']:.0f} Pa "
                  f"({s['phase_pressure_force_snapshots']} snapshots), "
                  f"(dp + F)/weight = {s['dp_plus_F_over_weight']:.3f}")
        if "theta_gradient_force_mean_Pa" in s:
            print(f"  Theta-gradient force F_T = {s['theta_gradient_force_mean_Pa']:.0f} Pa "
                  f"(-rho_s H grad Theta; "
                  f"{'applied: ThetaPressureGradient on' if s['theta_gradient_force_applied'] else 'not applied: ThetaPressureGradient off'})")
        if "min_Theta" in s:
            print(f"  Theta in [{s['min_Theta']:.3g}, {s['max_Theta']:.3g}] m2/s2, "
                  f"{'all fields finite' if s['finite'] else 'NON-FINITE VALUES'}")
        if "theta_peak" in s:
            pk = s["theta_peak"]
            state = ", ".join(f"{k} {pk[k]:.3g}" for k in ("alpha", "gammaDot", "Jvis", "Gamma")
                              if k in pk)
            print(f"  hottest written cell: Theta {pk['Theta']:.3g} m2/s2 at t = {pk['t']:g} s, "
                  f"x = {pk['x']:.4g} m, y = {pk['y']:.4g} m ({state})")
        if "max_alpha_every_step" in s:
            m = s["max_alpha_every_step"]
            print(f"  largest alpha over every time step (solver log): {m['max_alpha']:.6g} "
                  f"at t = {m['t']:g} s")
        if "friction_below_onset" in s:
            f = s["friction_below_onset"]
            print(f"  frictional stress below alphaMinFriction {f['alphaMinFriction']:g}: "
                  f"{f['cells_with_friction_below_onset']} of {f['cells_below_onset']} cells "
                  f"({f['written_times']} written times), largest nuFric there "
                  f"{f['max_nuFric_below_onset']:.3g} m2/s")


def add_subparser(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("case", help="run tutorial cases and report on them",
                              description="Run the tutorials in tutorials/ and write reports.")
    sub = p.add_subparsers(dest="case_command", metavar="ACTION", required=True)
    q = sub.add_parser("list", help="list the tutorial cases")
    q.set_defaults(func=_cmd_list)
    q = sub.add_parser("run", help="run a tutorial (copy to a run folder, Allrun, progress bar)")
    q.add_argument("name", help="tutorial name (see `mkt case list`)")
    q.add_argument("--np", type=int, default=1, help="MPI ranks (decomposePar/reconstructPar); default 1")
    q.add_argument("--end-time", type=float, help="simulated end time, s (default: the tutorial's)")
    q.add_argument("--write-interval", type=float, help="write interval, s")
    q.add_argument("--run-dir", help="run folder (default runs/NAME)")
    q.add_argument("--resume", action="store_true", help="continue an interrupted run from its latest time")
    q.add_argument("--start-from", metavar="RUN_DIR:TIME",
                   help="start from the written time TIME of another run of the same case "
                        "(a second realisation of the flow, for `report --pool`)")
    q.add_argument("--report", action="store_true", help="write the report when finished")
    q.add_argument("--compare", action="append", metavar="[LABEL=]RUN_DIR",
                   help="with --report: overlay another run (repeatable)")
    q.add_argument("--quiet", action="store_true", help="no progress bar")
    q.set_defaults(func=_cmd_run)
    q = sub.add_parser("report", help="write the report of a finished run",
                       description="Figures and summary.json of a finished run: the beds' "
                                   "pressure drop, bed height and profiles; inclinedChute's "
                                   "profiles, velocity history and momentum balance.")
    q.add_argument("name", help="tutorial name")
    q.add_argument("--run-dir", help="run folder (default runs/NAME)")
    q.add_argument("--out", help="report folder (default reports/NAME)")
    q.add_argument("--compare", action="append", metavar="[LABEL=]RUN_DIR",
                   help="overlay another run (repeatable), e.g. stock=runs/fluidisedBedKineticTheory")
    q.add_argument("--t-start", type=float, help="start of the time averages, s (default: half the run)")
    q.add_argument("--time", help="inclinedChute: the time directory to analyse (default: the latest)")
    q.add_argument("--tail", type=float, default=0.25,
                   help="inclinedChute: window (s) over which the mean velocity must not change by "
                        "more than 2%% to count as steady (default 0.25)")
    q.add_argument("--pool", action="append", metavar="RUN_DIR:T_START",
                   help="pool the time-averaged dp/weight with an independent run of the same "
                        "bed, averaged from T_START s (repeatable); e.g. a run started with "
                        "`run --start-from`, its first seconds (still close to the source) discarded")
    q.set_defaults(func=_cmd_report)
    q = sub.add_parser("split-check", help="split-phase invariance of the N-phase library",
                       description="Run reactingFluidisedBed, the same bed with one granular "
                                   "phase in reactingMultiphaseEulerFoam and "
                                   "multiphaseFluidisedBed (its solids as two identical "
                                   "phases) for the first steps and compare summed alpha, "
                                   "pressure drop and Theta (tolerance: "
                                   "mkt.cases.multiphase.SPLIT_TOLERANCE); exit 1 if outside.")
    q.add_argument("--end-time", type=float, default=None,
                   help="simulated end time, s (default: 10 steps of the tutorials' deltaT)")
    q.add_argument("--write-interval", type=float, default=None,
                   help="write interval, s (default: the end time)")
    q.add_argument("--runs", default=str(ROOT / "runs" / "split-check"),
                   help="folder for the three runs (default runs/split-check)")
    q.add_argument("--out", default=str(ROOT / "reports" / "split-check"),
                   help="report folder (default reports/split-check)")
    q.add_argument("--quiet", action="store_true", help="no progress bars")
    q.set_defaults(func=_cmd_split_check)
    q = sub.add_parser("compare", help="run a bed with the new model and with stock kinetic "
                                       "theory side by side, then report both",
                       description="Run two bed tutorials concurrently (one core each by "
                                   "default) and write the comparison report.")
    q.add_argument("name", nargs="?", default="fluidisedBed", help="new-model bed (default fluidisedBed)")
    q.add_argument("--reference", default="fluidisedBedKineticTheory",
                   help="stock bed (default fluidisedBedKineticTheory)")
    q.add_argument("--end-time", type=float, help="simulated end time of both, s")
    q.add_argument("--np", type=int, default=1, help="MPI ranks per run (default 1)")
    q.add_argument("--runs", default=str(ROOT / "runs"), help="folder for the run folders (default runs/)")
    q.add_argument("--out", help="report folder (default reports/NAME)")
    q.add_argument("--t-start", type=float, help="start of the time averages, s (default: half the run)")
    q.add_argument("--quiet", action="store_true", help="no progress bars")
    q.set_defaults(func=_cmd_compare)
    q = sub.add_parser("export", help="export a run's cell fields (alpha, U, Theta, p) as a time "
                                      "series for ParaView (XDMF or VTU)",
                       description="Write the cell fields of a run's written times as one XDMF "
                                   "file (default) or a VTU series with its .pvd index (meshio).")
    q.add_argument("name", metavar="NAME_OR_RUN",
                   help="tutorial name (its run folder runs/NAME) or a run folder")
    q.add_argument("--times", help="comma-separated written times, or 'latest' (default: all)")
    q.add_argument("--format", choices=("xdmf", "vtu"), default="xdmf", help="default xdmf")
    q.add_argument("--out", help="output folder (default reports/NAME/export)")
    q.set_defaults(func=_cmd_export)


