"""The ``mkt`` command: one entry point, subcommands, ``--help`` everywhere.

Subcommands raise; :func:`main` is the one place that turns an exception into a
one-line message on standard error and an exit status (the table in
:mod:`mkt.errors`): bad input (``ValueError``, the message naming the parameter, its
value and the valid range) 2, a failed run or check 1, a locked campaign 3, a missing
external program 4, interrupted 130.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from . import __version__
from . import params as params_mod
from .errors import MktError, exit_status, message_kind
from .fileio import atomic_write_text

# sub-command groups that live in their own modules; each exposes add_subparser()
_PLUGINS = ("mkt.dem.cli", "mkt.verify", "mkt.cases", "mkt.validation.cli")


def _load_params(path: str | None) -> params_mod.Parameters:
    return params_mod.DEFAULT if path is None else params_mod.load(path)


def _add_params_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--params", metavar="FILE",
                   help="parameter file (JSON, see `mkt params`); default: the paper's values")


# ----------------------------------------------------------------- steady-shear
def _cmd_steady_shear(args: argparse.Namespace) -> int:
    from . import model

    prm = _load_params(args.params)
    phic = float(prm.phic(args.mu)) if args.model == "modified" else 0.636
    phi_max = args.phi_max if args.phi_max is not None else min(0.58, phic - 0.005)
    if args.n < 1:
        raise ValueError(f"--n = {args.n} must be >= 1")
    if not 0 < args.phi_min <= phi_max:
        raise ValueError(f"--phi-min = {args.phi_min} must be in (0, --phi-max = {phi_max}]")
    phi = np.linspace(args.phi_min, phi_max, args.n)
    s = model.steady_shear(phi, args.e, args.mu, prm, gamma_dot=args.gamma_dot, d=args.d,
                           rho_s=args.rho_s, model=args.model, radial=args.radial)
    cols = ["phi", "T_star", "p_star", "eta", "tau_star", "T", "p", "tau", "Iprime", "chi",
            "delta_tau", "delta_Gamma", "g0"]
    data = np.column_stack([np.broadcast_to(getattr(s, c), phi.shape) for c in cols])
    if args.csv:
        import io

        buf = io.StringIO()
        head = (f"model={args.model} e={args.e} mu={args.mu} gamma_dot={args.gamma_dot} "
                f"d={args.d} rho_s={args.rho_s}")
        np.savetxt(buf, data, delimiter=",", header=head + "\n" + ",".join(cols),
                   fmt="%.17g")
        atomic_write_text(args.csv, buf.getvalue())
        print(f"wrote {args.csv} ({len(phi)} rows)")
    print(f"# steady simple shear, {args.model} model, e = {args.e:g}, mu = {args.mu:g}"
          f"{'' if args.model == 'GD' else f', phic = {phic:.4g}'}")
    print(f"{'phi':>8} {'T*':>12} {'p*':>12} {'eta=tau/p':>12}")
    for row in data:
        print(f"{row[0]:8.4f} {row[1]:12.5g} {row[2]:12.5g} {row[3]:12.5g}")
    return 0


# ------------------------------------------------------------------------ plot
def _cmd_plot_rheology(args: argparse.Namespace) -> int:
    from . import plots

    prm = _load_params(args.params)
    out = Path(args.out)
    paths = plots.rheology(out, prm, mus=args.mu, es=args.e)
    paths.append(plots.radial_functions(out, prm))
    for p in paths:
        print(f"wrote {p}")
    return 0


# ---------------------------------------------------------------------- tables
def _cmd_tables(args: argparse.Namespace) -> int:
    from . import tables

    prm = _load_params(args.params)
    source = f"parameter file {args.params}" if args.params else "paper defaults"
    rot = None
    if args.rotation is not None:
        if len(args.rotation) != 2:
            raise ValueError(f"--rotation = {args.rotation!r} must be two numbers E,MU "
                             "(the particles' restitution and friction coefficients)")
        rot = (args.rotation[0], args.rotation[1])
    if args.out == "-":
        sys.stdout.write(tables.coefficient_dictionary(prm, source=source, header=args.header,
                                                       rotation=rot))
    else:
        path = tables.write_coefficient_dictionary(args.out, prm, source=source,
                                                   header=args.header, rotation=rot)
        print(f"wrote {path}")
    return 0


# ---------------------------------------------------------------------- params
def _cmd_params(args: argparse.Namespace) -> int:
    import json

    prm = _load_params(args.params)
    if args.write:
        params_mod.save(prm, args.write)
        print(f"wrote {args.write}")
    else:
        print(json.dumps(prm.to_dict(), indent=2))
    return 0


def _floats(name: str):
    def conv(text: str) -> list[float]:
        try:
            return [float(v) for v in text.split(",") if v.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: expected comma-separated numbers")
    return conv


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="mkt",
        description="Chialvo & Sundaresan (2013) modified kinetic theory: reference model, "
                    "OpenFOAM coefficient tables, verification, DEM calibration, tutorials.")
    ap.add_argument("--version", action="version", version=f"mkt {__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("steady-shear", help="table of steady simple-shear T*, p*, tau/p over phi",
                       description="Steady homogeneous simple shear predictions over a range "
                                   "of volume fractions (scaled T* = T/(gd)^2, p* = p/(rho_s (gd)^2)).")
    p.add_argument("--e", type=float, required=True, help="restitution coefficient, (0, 1]")
    p.add_argument("--mu", type=float, default=0.0, help="friction coefficient, >= 0 (default 0)")
    p.add_argument("--phi-min", type=float, default=0.05, help="smallest phi (default 0.05)")
    p.add_argument("--phi-max", type=float, default=None,
                   help="largest phi (default min(0.58, phic(mu) - 0.005))")
    p.add_argument("--n", type=int, default=25, help="number of phi values (default 25)")
    p.add_argument("--model", choices=("modified", "GD"), default="modified")
    p.add_argument("--radial", choices=("ChialvoSundaresan", "Torquato", "CarnahanStarling"),
                   default=None, help="g0 (default: Eq. 31 for modified, Torquato for GD)")
    p.add_argument("--gamma-dot", type=float, default=1.0, help="shear rate, 1/s (default 1)")
    p.add_argument("--d", type=float, default=1.0, help="particle diameter, m (default 1)")
    p.add_argument("--rho-s", type=float, default=1.0, help="material density, kg/m3 (default 1)")
    p.add_argument("--csv", metavar="FILE", help="also write every column to a CSV file")
    _add_params_option(p)
    p.set_defaults(func=_cmd_steady_shear)

    p = sub.add_parser("plot", help="pictures of the model",
                       description="Write PNG pictures of the model.")
    psub = p.add_subparsers(dest="what", metavar="WHAT", required=True)
    q = psub.add_parser("rheology", help="p*, tau/p, T* versus phi (paper Figs. 1, 2, 5, 8, 10)",
                        description="Scaled pressure, stress ratio and temperature versus phi "
                                    "for several e, modified model beside GD with Torquato g0.")
    q.add_argument("--out", default="reports/rheology", help="output folder (default reports/rheology)")
    q.add_argument("--mu", type=_floats("--mu"), default=[0.1, 0.5],
                   help="friction coefficients, comma-separated (default 0.1,0.5)")
    q.add_argument("--e", type=_floats("--e"), default=[0.7, 0.8, 0.9, 0.95],
                   help="restitution coefficients, comma-separated (default 0.7,0.8,0.9,0.95)")
    _add_params_option(q)
    q.set_defaults(func=_cmd_plot_rheology)

    p = sub.add_parser("tables", help="write the C++ coefficient dictionary",
                       description="Write the ChialvoSundaresanCoeffs entries (OpenFOAM "
                                   "dictionary syntax) from the paper's defaults or a parameter "
                                   "file; #include it inside ChialvoSundaresanCoeffs { }.")
    p.add_argument("--out", default="-", help="output file (default: standard output)")
    p.add_argument("--header", action="store_true", help="write a FoamFile header")
    p.add_argument("--rotation", type=_floats("--rotation"), default=None, metavar="E,MU",
                   help="also write the rotationTable of shearCorrection "
                        "shearRatioRoughSpheres for particles of restitution E and "
                        "friction MU (docs/model.md)")
    _add_params_option(p)
    p.set_defaults(func=_cmd_tables)

    p = sub.add_parser("params", help="show or write a parameter file",
                       description="Print the parameter set as JSON (the paper's values, or "
                                   "a file's after validation), or write it with --write.")
    p.add_argument("--write", metavar="FILE", help="write the parameter file")
    _add_params_option(p)
    p.set_defaults(func=_cmd_params)

    for name in _PLUGINS:
        if importlib.util.find_spec(name) is not None:
            importlib.import_module(name).add_subparser(sub)
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``mkt ARGV``; return the exit status (the one place exceptions become one)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (MktError, ValueError, RuntimeError, OSError, KeyboardInterrupt) as exc:
        # the message only, no traceback: what failed, named by the code that raised
        text = str(exc)
        print(f"mkt {args.command}: {message_kind(exc)}{': ' + text if text else ''}",
              file=sys.stderr)
        return exit_status(exc)


if __name__ == "__main__":
    sys.exit(main())
