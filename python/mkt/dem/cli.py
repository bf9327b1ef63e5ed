"""``mkt dem``: LIGGGHTS homogeneous-shear campaigns (run, status, check, list, bench, engine).

Plugged into the ``mkt`` command by mkt.cli through add_subparser().  The command
functions raise (mkt.errors): bad input ValueError, a missing engine or mpirun
ToolMissing, a campaign run by another process Locked, failed points Failed;
mkt.cli.main turns them into a one-line message and the exit status.
"""
from __future__ import annotations

import argparse
import functools
import os
import sys

from mkt.errors import Failed, Interrupted, Locked, ToolMissing


def _engine_errors(fn):
    """A missing engine or mpirun (the engine module's EngineNotFound) is ToolMissing."""
    @functools.wraps(fn)
    def wrapper(args: argparse.Namespace) -> int:
        from .engine import EngineNotFound
        try:
            return fn(args)
        except EngineNotFound as exc:
            raise ToolMissing(str(exc)) from exc
    return wrapper


@_engine_errors
def _cmd_run(args: argparse.Namespace) -> int:
    from .campaign import CampaignLocked, load_campaign, run_campaign

    c = load_campaign(args.campaign)
    if args.workers is not None and not 1 <= args.workers <= 64:
        raise ValueError(f"--workers = {args.workers} is invalid: valid range is 1 <= workers <= 64")
    if args.ranks is not None:
        if not 1 <= args.ranks <= 256:
            raise ValueError(f"--ranks = {args.ranks} is invalid: valid range is "
                             f"1 <= ranks <= 256 (MPI ranks per LIGGGHTS run)")
        import dataclasses
        c.settings = dataclasses.replace(c.settings, ranks=args.ranks)
    if args.executor == "local" and c.settings.ranks > 1:
        import shutil

        from mkt.errors import ToolMissing
        if shutil.which("mpirun") is None:
            raise ToolMissing(f"ranks = {c.settings.ranks} needs mpirun (install openmpi-bin)")
    if args.nice:
        os.nice(args.nice)
    try:
        rep = run_campaign(c, workers=args.workers, retry_failed=args.retry_failed,
                           extend=args.extend, progress=not args.no_progress,
                           executor=args.executor, scheduler=args.scheduler,
                           connect_timeout=args.connect_timeout)
    except CampaignLocked as exc:
        raise Locked(str(exc)) from exc
    print(f"campaign {c.name}: {rep.done} finished, {rep.failed} failed, "
          f"{rep.skipped} already done/failed before; results in {c.output}")
    for f in rep.failures:
        print(f"  FAILED {f}")
    if rep.interrupted:
        raise Interrupted("run the same command again to resume")
    if rep.failed:
        raise Failed(f"{rep.failed} state point(s) failed (listed above)")
    return 0


def _cmd_status(args: argparse.Namespace) -> int:
    from .campaign import campaign_status, format_status, load_campaign

    c = load_campaign(args.campaign)
    sys.stdout.write(format_status(c, campaign_status(c)))
    return 0


@_engine_errors
def _cmd_reanalyse(args: argparse.Namespace) -> int:
    from .campaign import load_campaign, reanalyse_campaign

    c = load_campaign(args.campaign)
    n = reanalyse_campaign(c)
    print(f"campaign {c.name}: {n} finished point(s) reanalysed from their samples")
    return 0


def _cmd_compare(args: argparse.Namespace) -> int:
    from .campaign import load_campaign
    from .compare import compare, format_rows

    for name in args.campaign:
        c = load_campaign(name)
        radial = None if args.radial == "default" else args.radial
        rows = compare(c, model=args.model, radial=radial)
        label = "GD-CS" if (args.model, radial) == ("GD", "CarnahanStarling") else args.model[:7]
        print(f"campaign {c.name}: {len(rows)} finished point(s), DEM vs {args.model} "
              f"(g0: {args.radial})")
        sys.stdout.write(format_rows(rows, label, check=args.model == "GD"
                                     and radial == "CarnahanStarling"))
    return 0


def _cmd_crosscheck(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .lammps import run_lammps_point
    from .params import RunSettings, StatePoint

    sp = StatePoint(args.phi, args.e, args.mu)
    rs = RunSettings(n_particles=args.n, kn_star=args.kn_star, min_transient_strain=2.0)
    wd = Path(args.workdir) / f"{sp.key}_N{args.n}_check-{args.neigh_check}"
    r = run_lammps_point(sp, rs, args.seed, wd, args.strain, neigh_check=args.neigh_check)
    print(f"{r.version}, {sp.key}, N = {args.n}, {r.total_strain:.1f} strain in "
          f"{r.wall_time:.0f} s (work dir {wd})")
    print(f"  steady from strain {r.start_strain:.1f} (settled: {r.settled})")
    print(f"  T* = {r.T_star[0]:.4f} ± {r.T_star[1]:.4f}   p* = {r.p_star[0]:.4f} ± "
          f"{r.p_star[1]:.4f}   tau/p = {r.eta[0]:.4f} ± {r.eta[1]:.4f}")
    print(f"  box-flip momentum jumps (stock LAMMPS bug): {r.momentum_jumps}"
          + (f" at strain {r.jump_strains}" if r.jump_strains else ""))
    if args.campaign:
        from .campaign import load_campaign, point_status
        from .store import read_json
        c = load_campaign(args.campaign)
        rp = c.result_path(sp)
        if point_status(c, sp).status == "done":
            d = read_json(rp)["results"]
            for q, lab, (m, e) in (("T_star", "T*", r.T_star), ("p_star", "p*", r.p_star),
                                   ("eta", "tau/p", r.eta)):
                a, ea = d[q]["mean"], d[q]["sem"]
                z = (m - a) / (e * e + ea * ea) ** 0.5
                print(f"  LIGGGHTS {lab} = {a:.4f} ± {ea:.4f}: LAMMPS/LIGGGHTS - 1 = "
                      f"{100 * (m / a - 1):+.1f} % ({z:+.1f} sigma)")
        else:
            print(f"  (no finished LIGGGHTS result for {sp.key} in campaign {c.name})")
    return 0


def _cmd_plot(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .campaign import load_campaign
    from .plots import rheology_figures

    dirs = [load_campaign(c).output for c in args.campaign]
    for p in rheology_figures(dirs, Path(args.out)):
        print(f"wrote {p}")
    return 0


def _cmd_check(args: argparse.Namespace) -> int:
    from .campaign import load_campaign
    from .params import ContactParameters

    c = load_campaign(args.campaign)
    s = c.settings
    print(f"campaign {c.name}: {len(c.points)} state points, {c.workers} worker(s), "
          f"{s.ranks} rank(s) per run")
    print(f"  N = {s.n_particles}, kn* = {s.kn_star:g} (gammadot_hat = {s.gammadot_hat:.2g}), "
          f"dt = {s.dt_fraction:g} t_c, chunks of {s.chunk_strain:g} strain, budget "
          f"{s.max_strain:g}, target {100 * s.target_rel_err:g} % on {list(s.target_quantities)}")
    for sp in c.points:
        cp = ContactParameters.derive(sp, s)
        print(f"  {sp.key}  seed {c.seed_for(sp)}  box {cp.box:.4g} m  dt {cp.dt:.4g} s  "
              f"{cp.steps_per_chunk} steps/chunk")
    return 0


def _cmd_list(args: argparse.Namespace) -> int:
    from .campaign import CAMPAIGN_DIR, load_campaign

    for f in sorted(CAMPAIGN_DIR.glob("*.toml")):
        try:
            import tomllib
            if "kind" in tomllib.loads(f.read_text()):
                from .flowcampaign import load_flow_campaign  # mkt dem flow (Couette, chute)
                fc = load_flow_campaign(f)
                print(f"{f.stem:24s} {len(fc.cases):3d} {fc.kind} cases (mkt dem flow)  "
                      f"{fc.description}")
                continue
            c = load_campaign(f)
            print(f"{f.stem:24s} {len(c.points):3d} points  {c.description}")
        except ValueError as exc:
            print(f"{f.stem:24s} INVALID: {exc}")
    return 0


@_engine_errors
def _cmd_engine(args: argparse.Namespace) -> int:
    from .engine import engine_version, find_engine

    e = find_engine()
    print(e)
    print(engine_version(str(e)))
    return 0


@_engine_errors
def _cmd_fit(args: argparse.Namespace) -> int:
    import numpy as np

    from mkt import fit as fitmod
    from mkt import plots
    from mkt.params import DEFAULT, load

    data = fitmod.load_dem(args.data, include_unsettled=args.include_unsettled)
    start = DEFAULT if args.params is None else load(args.params)
    print(f"{len(data)} state points, mu = {sorted(set(data.mu.tolist()))}, "
          f"e = {sorted(set(data.e.tolist()))}")
    if args.size_systematic:
        table = fitmod.load_size_systematic(args.size_systematic)
        inflated = fitmod.with_size_systematic(data, table)
        for q in ("T_star", "p_star", "eta"):
            f = getattr(inflated, q + "_err") / getattr(data, q + "_err")
            print(f"{q}: standard errors x {np.median(f):.2f} (median; {f.min():.2f}-{f.max():.2f}) "
                  f"with the finite-size systematic of {args.size_systematic}")
        data = inflated
    result = fitmod.fit(data, start)
    print(result.summary())
    source = ", ".join(map(str, args.data))
    if args.size_systematic:
        source += f" with the finite-size systematic of {args.size_systematic}"
    fitmod.write(result, args.out, source)
    print(f"wrote {args.out} (turn it into the C++ dictionary with `mkt tables --params {args.out}`)")
    if args.plots:
        recs = data.records()
        paths = plots.rheology(args.plots, start, mus=sorted(set(data.mu.tolist())),
                               es=sorted(set(data.e.tolist())), dem=recs,
                               label="paper constants", params_alt=result.params,
                               label_alt="refitted", stem="fit")
        for p in paths:
            print(f"wrote {p}")
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from .bench import main as bench_main

    return bench_main(args)


def add_subparser(subparsers) -> None:
    """Add the ``dem`` command (with run, status, check, list, engine, bench)."""
    p = subparsers.add_parser(
        "dem", help="DEM (LIGGGHTS) homogeneous-shear calibration campaigns",
        description="LIGGGHTS simple-shear simulations (Lees-Edwards, linear spring-dashpot) "
                    "for the calibration of the model; see docs/dem.md.")
    sub = p.add_subparsers(dest="dem_command", metavar="SUBCOMMAND", required=True)

    q = sub.add_parser("run", help="run (or resume) a campaign",
                       description="Run every pending state point of a campaign; finished "
                                   "points are written at once; interrupt at any time and run "
                                   "again to resume.")
    q.add_argument("campaign", help="campaign file, or its name in dem_calibration/campaigns/")
    q.add_argument("--workers", type=int, default=None,
                   help="state points run at the same time (default: the campaign's)")
    q.add_argument("--retry-failed", action="store_true", help="run failed points again")
    q.add_argument("--extend", action="store_true",
                   help="continue finished points that spent their strain budget without "
                        "reaching the target, if the campaign's max_strain was raised")
    q.add_argument("--no-progress", action="store_true", help="no progress bar")
    q.add_argument("--nice", type=int, default=0, help="lower the priority by this (os.nice)")
    q.add_argument("--ranks", type=int, default=None,
                   help="MPI ranks per LIGGGHTS run (mpirun -np; default: the campaign's "
                        "ranks, 1)")
    q.add_argument("--executor", choices=("local", "dask"), default="local",
                   help="local: --workers points at once on this machine (default); dask: "
                        "one task per point on the Dask cluster at --scheduler (the "
                        "campaign's workdir must be shared with the workers; docs/dem.md)")
    q.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="Dask scheduler address (tcp://host:8786) or scheduler JSON file")
    q.add_argument("--connect-timeout", type=float, default=10.0, metavar="SECONDS",
                   help="give up reaching the Dask scheduler after this (default 10 s)")
    q.set_defaults(func=_cmd_run)

    q = sub.add_parser("status", help="what is done, failed, pending",
                       description="Show the state of every point of a campaign.")
    q.add_argument("campaign", help="campaign file, or its name in dem_calibration/campaigns/")
    q.set_defaults(func=_cmd_status)

    q = sub.add_parser("reanalyse", help="recompute finished results from the kept samples",
                       description="Recompute the statistics of every finished point from the "
                                   "samples kept in the work directory (after a change of the "
                                   "analysis), without running the engine.")
    q.add_argument("campaign", help="campaign file, or its name in dem_calibration/campaigns/")
    q.set_defaults(func=_cmd_reanalyse)

    q = sub.add_parser("compare", help="finished DEM points beside the kinetic theory",
                       description="Table of the finished points of campaigns beside the "
                                   "predictions of mkt.model (default: Garzo-Dufty with the "
                                   "Carnahan-Starling g0, with the 10 %%/5 %% acceptance check for "
                                   "frictionless e = 0.9, phi <= 0.45).")
    q.add_argument("campaign", nargs="+", help="campaign file(s) or name(s)")
    q.add_argument("--model", choices=("GD", "modified"), default="GD")
    q.add_argument("--radial", choices=("CarnahanStarling", "Torquato", "ChialvoSundaresan",
                                        "default"), default="CarnahanStarling")
    q.set_defaults(func=_cmd_compare)

    q = sub.add_parser("crosscheck", help="one state point with Debian's LAMMPS (lmp)",
                       description="Run one state point with LAMMPS (gran/hooke/history, "
                                   "compute temp/deform) as an independent engine and compare "
                                   "with the LIGGGHTS result of a campaign.")
    q.add_argument("--phi", type=float, default=0.3)
    q.add_argument("--e", type=float, default=0.9)
    q.add_argument("--mu", type=float, default=0.0)
    q.add_argument("--n", type=int, default=2048)
    q.add_argument("--kn-star", type=float, default=1e6)
    q.add_argument("--strain", type=float, default=40.0)
    q.add_argument("--seed", type=int, default=10007)
    q.add_argument("--neigh-check", choices=("yes", "no"), default="yes",
                   help="no: re-neighbour every step (makes the flip bug rare; slower)")
    q.add_argument("--campaign", default=None, help="campaign with the LIGGGHTS result")
    q.add_argument("--workdir", default="runs/dem/lammps", help="default runs/dem/lammps")
    q.set_defaults(func=_cmd_crosscheck)

    q = sub.add_parser("plot", help="pictures of the DEM results beside the theories",
                       description="p*, tau/p, T* against phi per friction coefficient: DEM "
                                   "points with errors, GD (Torquato g0) and the modified model.")
    q.add_argument("campaign", nargs="+", help="campaign file(s) or name(s)")
    q.add_argument("--out", default="reports/dem", help="output folder (default reports/dem)")
    q.set_defaults(func=_cmd_plot)

    q = sub.add_parser("check", help="validate a campaign file and show its points",
                       description="Parse and validate a campaign file; print the points, "
                                   "seeds and derived run parameters.")
    q.add_argument("campaign", help="campaign file, or its name in dem_calibration/campaigns/")
    q.set_defaults(func=_cmd_check)

    q = sub.add_parser("list", help="list the campaigns in dem_calibration/campaigns/")
    q.set_defaults(func=_cmd_list)

    from .flow_cli import add_flow_subparser  # Couette and chute: mkt dem flow ...
    add_flow_subparser(sub)

    q = sub.add_parser("engine", help="show the LIGGGHTS driver in use and its version")
    q.set_defaults(func=_cmd_engine)

    q = sub.add_parser("fit", help="refit the model's constants from DEM results",
                       description="Refit the paper's constants (f(mu), alpha1, alpha2, psi, I0, "
                                   "alpha, etas(mu), phic(mu)) from finished DEM state points "
                                   "with the paper's functional forms; write a parameter file "
                                   "for `mkt tables` and plots against the model curves.")
    q.add_argument("data", nargs="+", help="DEM result files or folders (e.g. dem_calibration/data)")
    q.add_argument("--out", default="reports/fit/params.json", help="parameter file to write")
    q.add_argument("--plots", default="reports/fit", help="folder for the figures ('' for none)")
    q.add_argument("--params", help="starting parameter file (default: the paper's values)")
    q.add_argument("--include-unsettled", action="store_true",
                   help="also use points whose steady state was not detected")
    q.add_argument("--size-systematic", metavar="TABLE",
                   help="add the finite-size systematic error of this size-effect table "
                        "(dem_calibration/data/finite_size/size_effect.json, written by "
                        "dem_calibration/finite_size.py --json) in quadrature to the "
                        "standard errors before fitting")
    q.set_defaults(func=_cmd_fit)

    q = sub.add_parser("bench", help="particle-steps per second; strain saved by steady-state "
                                     "detection",
                       description="Time one LIGGGHTS shear run and compare the strain used "
                                   "by the automatic stop with a fixed-length run.")
    from .bench import add_arguments
    add_arguments(q)
    q.set_defaults(func=_cmd_bench)


def main(argv: list[str] | None = None) -> int:
    """``python -m mkt.dem ARGS`` (dem/__main__.py passes ``["dem", *ARGS]``): the one
    ``mkt`` entry point, mkt.cli.main."""
    from mkt.cli import main as mkt_main
    return mkt_main(argv)
