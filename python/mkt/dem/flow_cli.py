"""``mkt dem flow``: the wall-bounded DEM flows (Couette, inclined chute); see docs/dem.md.

``mkt dem flow run NAME`` runs (or resumes) a campaign of mkt.dem.flows (``--extend``:
continue budget-spent cases after max_time was raised), ``status`` shows what is done,
``reanalyse`` recomputes finished results from the kept chunks, ``check`` validates a campaign file and prints its cases and their cost
parameters, ``hstop`` prints h_stop(theta) bracketed by the finished chute runs.
"""
from __future__ import annotations

import argparse
import os
import sys


def _cmd_run(args: argparse.Namespace) -> int:
    from ..errors import Locked
    from .campaign import CampaignLocked
    from .flowcampaign import load_flow_campaign, run_flow_campaign

    c = load_flow_campaign(args.campaign)
    if args.nice:
        os.nice(args.nice)
    try:
        n = run_flow_campaign(c, retry_failed=args.retry_failed, extend=args.extend)
    except CampaignLocked as exc:
        raise Locked(f"mkt dem flow run: {exc}") from None
    print(f"campaign {c.name}: {n['done']} finished, {n['failed']} failed, {n['skipped']} "
          f"done/failed before; results in {c.output}")
    if n["interrupted"]:
        print("interrupted: run the same command again to resume", file=sys.stderr)
        return 130
    return 1 if n["failed"] else 0


def _cmd_reanalyse(args: argparse.Namespace) -> int:
    from .flowcampaign import load_flow_campaign, reanalyse_flow_campaign

    c = load_flow_campaign(args.campaign)
    n = reanalyse_flow_campaign(c)
    print(f"campaign {c.name}: {n} finished case(s) reanalysed from their chunks")
    return 0


def _cmd_status(args: argparse.Namespace) -> int:
    from .campaign import _lock_holder
    from .flowcampaign import flow_status, load_flow_campaign

    c = load_flow_campaign(args.campaign)
    rows = flow_status(c)
    lock = _lock_holder(c)
    print(f"campaign {c.name} ({c.kind}, {c.path})\n  results: {c.output}\n  workdir: "
          f"{c.workdir}\n  runner: {'running (pid ' + lock + ')' if lock else 'not running'}")
    counts = {s: sum(r[1] == s for r in rows) for s in ("done", "failed", "pending")}
    print(f"  {len(rows)} cases: {counts['done']} done, {counts['failed']} failed, "
          f"{counts['pending']} pending")
    for case, st, det in rows:
        print(f"  {case.key:42s} {st:8s} {det}")
    return 0


def _cmd_check(args: argparse.Namespace) -> int:
    from .flowcampaign import load_flow_campaign
    from .flowcases import FlowSetup

    c = load_flow_campaign(args.campaign)
    print(f"campaign {c.name}: {c.kind}, {len(c.cases)} cases, box {c.settings.lx:g} x "
          f"{c.settings.ly:g} d, budget {c.settings.max_time:g}")
    for case in c.cases:
        su = FlowSetup.derive(case, c.settings)
        steps = c.settings.max_time / su.dt
        print(f"  {case.key:42s} N_flow {su.n_flow:6d}  kn {su.kn:.4g}  dt {su.dt:.4g}  "
              f"<= {steps:.3g} steps")
    return 0


def _cmd_hstop(args: argparse.Namespace) -> int:
    from .flowcampaign import load_flow_results
    from .flowstats import flow_rule, h_stop_brackets

    results = load_flow_results(args.directory, "chute")
    rows = h_stop_brackets(results)
    for r in rows:
        hs = (f"{r['h_stop']:.1f} +- {r['h_stop_halfwidth']:.1f}" if r["h_stop"] is not None
              else "not bracketed")
        print(f"mu {r['mu']:g} e {r['e']:g} theta {r['theta']:g}: stopped up to h = "
              f"{r['h_stopped']}, flowing from h = {r['h_flowing']}: h_stop = {hs}")
    fr = flow_rule(results)
    if fr:
        print("flow rule (Fr = u_mean/sqrt(g h cos theta) against h/h_stop):")
    for r in fr:
        print(f"  mu {r['mu']:g} e {r['e']:g} theta {r['theta']:g} h {r['h']:g}: h/h_stop = "
              f"{r['h_over_h_stop']:.2f} +- {r['h_over_h_stop_err']:.2f}, Fr = "
              f"{r['froude']:.3f} +- {r['froude_sem']:.3f} ({r['state']})")
    return 0


def add_flow_subparser(sub) -> None:
    """Add ``flow`` (run, status, check, hstop) to the ``mkt dem`` subcommands."""
    p = sub.add_parser("flow", help="wall-bounded DEM flows: Couette and inclined chute",
                       description="Bounded plane shear between bumpy walls and inclined chute "
                                   "flow over a rough base (mkt.dem.flows, docs/dem.md).")
    fs = p.add_subparsers(dest="flow_command", metavar="SUBCOMMAND", required=True)
    q = fs.add_parser("run", help="run (or resume) a Couette/chute campaign")
    q.add_argument("campaign", help="campaign file, or its name in dem_calibration/campaigns/")
    q.add_argument("--nice", type=int, default=0, help="raise the niceness by this much")
    q.add_argument("--retry-failed", action="store_true", help="run failed cases again")
    q.add_argument("--extend", action="store_true",
                   help="continue the cases that spent their time budget, if the campaign's "
                        "max_time was raised")
    q.set_defaults(func=_cmd_run)
    q = fs.add_parser("reanalyse", help="recompute finished results from the kept chunks")
    q.add_argument("campaign")
    q.set_defaults(func=_cmd_reanalyse)
    q = fs.add_parser("status", help="done / failed / pending cases")
    q.add_argument("campaign")
    q.set_defaults(func=_cmd_status)
    q = fs.add_parser("check", help="validate a campaign file and show its cases")
    q.add_argument("campaign")
    q.set_defaults(func=_cmd_check)
    q = fs.add_parser("hstop", help="h_stop(theta) bracketed by finished chute runs, and the "
                                    "flow rule Fr against h/h_stop")
    q.add_argument("directory", nargs="?", default="dem_calibration/data/validation/chute")
    q.set_defaults(func=_cmd_hstop)
