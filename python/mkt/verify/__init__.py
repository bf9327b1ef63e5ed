"""``mkt verify``: the C++ library point by point against the NumPy reference.

* :func:`verify_closures` — the plug-in's sub-models (radial ChialvoSundaresan and
  Torquato, GarzoDufty viscosity, conductivity and pressure) and every per-cell
  closure of the ChialvoSundaresan RAS model, evaluated by the C++ application
  ``mktEvaluateClosures`` (one per solver family) on a point set covering the whole
  range, compared with :mod:`mkt.model`;
* :func:`verify_ras` — the RAS model itself, constructed on an N-cell mesh by the
  same application, its fields (nut, kappa, pPrime, Theta, ...) against
  :func:`mkt.model.source_terms`;
* :func:`verify_stock` — the same harness on OpenFOAM's own stock sub-models against
  the published formulas (:mod:`mkt.stock`);
* :func:`verify_steady_shear` — homogeneous simple shear through the real RAS model
  (``tutorials/homogeneousShear``), Θ solved to steady state by the model's own
  transport equation, against :func:`mkt.model.steady_shear`.

Exit status of the command (mkt.cli.main): 0 all within tolerance, 1 a tolerance
exceeded (``Failed``), 2 bad input or a missing program (``ValueError``, the message
names it).
"""

from __future__ import annotations

import argparse
import re
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import model
from .. import params as params_mod
from ..errors import Failed
from ..fileio import atomic_write_text
from ..params import Parameters
from ..rough_spheres import rotation_table
from ..tables import coefficient_dictionary, rotation_table_entry
from . import compare as cmp
from . import points as pts_mod
from . import references as refs
from . import runner

__all__ = ["Outcome", "verify_closures", "verify_stock", "verify_ras", "verify_steady_shear",
           "add_subparser"]

STOCK_ALPHA_MAX = 0.63
STOCK_ALPHA_MIN_FRICTION = 0.5
STOCK_HS_L = 5e-4
SHEAR_CORRECTION_DEFAULT: str = model.SHEAR_CORRECTION_DEFAULT
"""The default of shearCorrection of the NumPy reference (``mkt.model.source_terms``):
the reference of the closures set that does not write the keyword (``mktSpinOwn``),
so the C++ default (ChialvoSundaresanClosures::shearCorrectionDefault,
ChialvoSundaresanClosures.H) must be the same or the check fails."""


@dataclass
class Outcome:
    """Result of one check: the table text, per-quantity results, files written."""

    title: str
    results: list[cmp.QuantityResult]
    table: str
    seconds: float
    files: list[Path] = field(default_factory=list)
    extra: dict = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return all(r.passed for r in self.results)


def _families(family: str) -> list[str]:
    if family == "both":
        return ["twoPhaseEuler", "reacting"]
    if family == "all":
        return list(runner.FAMILIES)
    if family not in runner.FAMILIES:
        raise ValueError(f"--family = {family!r} must be one of "
                         f"{sorted(runner.FAMILIES) + ['both', 'all']}")
    return [family]


def _coeffs_body(params: Parameters, coeffs_file: Path | None) -> str:
    """Entries of ChialvoSundaresanCoeffs: a user file (FoamFile header dropped) or
    the dictionary of ``mkt tables`` for the parameter set."""
    if coeffs_file is None:
        return coefficient_dictionary(params)
    p = Path(coeffs_file)
    if not p.is_file():
        raise ValueError(f"--coeffs file {str(p)!r} does not exist")
    text = p.read_text()
    text = re.sub(r"FoamFile\s*\{[^}]*\}", "", text)
    return text


def _indent(text: str, n: int = 8) -> str:
    return "\n".join((" " * n + ln) if ln.strip() else ln for ln in text.splitlines())


def _evaluate(family: str, pts: pts_mod.PointSet, model_sets: str, work: Path) -> dict[str, np.ndarray]:
    app = runner.find_app(family)
    case = work / family
    case.mkdir(parents=True, exist_ok=True)
    runner.make_chain_case(case, len(pts))
    runner.write_foam_dict(case / "system" / "evaluateClosuresDict",
                           'output "closures.dat";\n\n' + runner.states_dict(pts.states())
                           + "\nmodelSets\n(\n" + model_sets + "\n);\n")
    runner.run_tool([app], case, "log.evaluate")
    return runner.read_table(case / "closures.dat")


def _mkt_model_sets(params: Parameters, coeffs_file: Path | None) -> str:
    body = _indent(_coeffs_body(params, coeffs_file), 8)
    return f"""\
    mkt
    {{
        prefix                  mkt;
        radialModels            (ChialvoSundaresan Torquato);
        granularPressureModels  (GarzoDufty);
        viscosityModels         (GarzoDufty);
        conductivityModels      (GarzoDufty);
        closures                no;
        conductivityCorrection  none;
        ChialvoSundaresanCoeffs
        {{
{body}
            mu 0;
        }}
    }}
    mktDeltaTau
    {{
        prefix                  mktDeltaTau;
        closures                yes;
        conductivityCorrection  deltaTau;
        ChialvoSundaresanCoeffs
        {{
{body}
            mu 0;
            shearCorrection shearRatio;
        }}
    }}
    mktShearRatio
    {{
        prefix                  mktShearRatio;
        closures                yes;
        conductivityCorrection  none;
        ChialvoSundaresanCoeffs
        {{
{body}
            mu 0;
            shearCorrection shearRatio;
        }}
    }}
    mktShearNone
    {{
        prefix                  mktShearNone;
        closures                yes;
        conductivityCorrection  none;
        ChialvoSundaresanCoeffs
        {{
{body}
            mu 0;
            shearCorrection none;
        }}
    }}"""


def _stock_model_sets() -> str:
    return f"""\
    stock
    {{
        prefix                  stock;
        alphaMax                {STOCK_ALPHA_MAX};
        alphaMinFriction        {STOCK_ALPHA_MIN_FRICTION};
        radialModels            (CarnahanStarling SinclairJackson LunSavage);
        granularPressureModels  (Lun SyamlalRogersOBrien);
        viscosityModels         (Gidaspow Syamlal HrenyaSinclair);
        conductivityModels      (Gidaspow Syamlal HrenyaSinclair);
        HrenyaSinclairCoeffs
        {{
            L                   {STOCK_HS_L};
        }}
    }}"""


def _finish(title: str, results, errs, pts, out: Path | None, stem: str, t0: float,
            extra: dict | None = None) -> Outcome:
    table = cmp.format_table(title, results, pts.tag, pts.phi)
    files = []
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        files.append(cmp.plot_errors(out / f"{stem}.png", pts.phi, errs, title))
        atomic_write_text(out / f"{stem}.txt", table + "\n")
        files.append(out / f"{stem}.txt")
        cmp.write_json(out / f"{stem}.json", {"title": title, "results": results,
                                              **(extra or {})})
        files.append(out / f"{stem}.json")
    return Outcome(title, results, table, time.perf_counter() - t0, files, extra or {})


def verify_closures(family: str = "twoPhaseEuler", params: Parameters = params_mod.DEFAULT,
                    coeffs_file: Path | None = None, reduced: bool = False,
                    out: Path | None = None, workdir: Path | None = None) -> Outcome:
    """The plug-in's sub-models and the RAS model's closures against mkt.model."""
    t0 = time.perf_counter()
    pts = pts_mod.model_point_set(params, reduced=reduced)
    with tempfile.TemporaryDirectory(prefix="mkt-verify-", dir=workdir) as tmp:
        cpp = _evaluate(family, pts, _mkt_model_sets(params, coeffs_file), Path(tmp))
    # the sub-models (no shearCorrection: g0 of Eq. 31 whatever the default)
    ref = {k: v for k, v in refs.mkt_references(pts, params, "mkt", "none", submodels=True,
                                                shearCorrection="none").items()
           if not k.startswith("mkt.closures.")}
    ref.update({k: v for k, v in refs.mkt_references(pts, params, "mktDeltaTau", "deltaTau",
                                                      submodels=False,
                                                      shearCorrection="shearRatio"
                                                      ).items()
                if k.startswith("mktDeltaTau.closures.kappa")})
    # shearCorrection (beyond the paper) set explicitly, each value against its
    # reference: every closure of the RAS model. These states span many (e, mu);
    # the default (shearRatioRoughSpheres, one table per pair) is checked below
    for prefix, sc in (("mktShearRatio", "shearRatio"), ("mktShearNone", "none")):
        ref.update({k: v for k, v in refs.mkt_references(pts, params, prefix, "none",
                                                          submodels=False,
                                                          shearCorrection=sc).items()
                    if k.startswith(prefix + ".")})
    results, errs = cmp.compare(cpp, ref)
    # shearCorrection shearRatioRoughSpheres: one particle pair per table, so one run
    # per pair, the states of that pair with a rotational temperature
    n_spin = 0
    for e, mu in pts_mod.SPIN_PAIRS:
        sp = pts_mod.spin_point_set(pts, e, mu)
        n_spin += len(sp)
        with tempfile.TemporaryDirectory(prefix="mkt-verify-", dir=workdir) as tmp:
            c2 = _evaluate(family, sp, _spin_model_set(params, coeffs_file, e, mu), Path(tmp))
        # mktSpin: the keyword and the table given; mktSpinOwn: neither, so the C++
        # default against the NumPy default (its table of the pair, the same numbers)
        r2 = {k: v for k, v in refs.mkt_references(
            sp, params, "mktSpin", "none", submodels=False,
            shearCorrection=model.SHEAR_CORRECTION_SPIN, rotation=rotation_table(e, mu)
            ).items() if k.startswith("mktSpin.") or k == "in.Theta_r"}
        r2.update({k: v for k, v in refs.mkt_references(
            sp, params, "mktSpinOwn", "none", submodels=False,
            shearCorrection=SHEAR_CORRECTION_DEFAULT).items()
            if k.startswith("mktSpinOwn.")})
        res2, _ = cmp.compare(c2, r2)
        for r in res2:
            r.name = f"{r.name} (e={e}, mu={mu})"
        results += res2
    title = (f"mkt closures, {family} family ({runner.FAMILIES[family][1]}): "
             f"{len(pts)} states{' (reduced set)' if reduced else ''}, "
             f"and {n_spin} with a rotational temperature")
    return _finish(title, results, errs, pts, out, f"closures-{family}", t0)


def _spin_model_set(params: Parameters, coeffs_file: Path | None, e: float, mu: float) -> str:
    """The model sets of shearCorrection shearRatioRoughSpheres for one particle pair:
    ``mktSpin`` with the keyword and the rotationTable of `mkt tables --rotation`,
    ``mktSpinOwn`` with neither: the library's default shearCorrection, and the table the
    library computes from the contact law (RoughSpheresTable.H)."""
    body = _indent(_coeffs_body(params, coeffs_file), 8)
    table = _indent(rotation_table_entry(e, mu), 12)
    return f"""\
    mktSpinOwn
    {{
        prefix                  mktSpinOwn;
        closures                yes;
        conductivityCorrection  none;
        ChialvoSundaresanCoeffs
        {{
{body}
            mu 0;
        }}
    }}
    mktSpin
    {{
        prefix                  mktSpin;
        closures                yes;
        conductivityCorrection  none;
        ChialvoSundaresanCoeffs
        {{
{body}
            mu 0;
            shearCorrection shearRatioRoughSpheres;
{table}
        }}
    }}"""


def verify_stock(family: str = "twoPhaseEuler", reduced: bool = False, out: Path | None = None,
                 workdir: Path | None = None) -> Outcome:
    """OpenFOAM's stock sub-models against their published formulas (mkt.stock)."""
    t0 = time.perf_counter()
    pts = pts_mod.stock_point_set(STOCK_ALPHA_MAX, reduced=reduced)
    with tempfile.TemporaryDirectory(prefix="mkt-verify-", dir=workdir) as tmp:
        cpp = _evaluate(family, pts, _stock_model_sets(), Path(tmp))
    ref = refs.stock_references(pts, STOCK_ALPHA_MAX, STOCK_HS_L, STOCK_ALPHA_MIN_FRICTION)
    results, errs = cmp.compare(cpp, ref)
    title = (f"OpenFOAM v1912 stock sub-models, {family} family, against the published "
             f"formulas: {len(pts)} states (alphaMax = {STOCK_ALPHA_MAX}, "
             f"HrenyaSinclair L = {STOCK_HS_L} m)")
    return _finish(title, results, errs, pts, out, f"stock-{family}", t0)


def verify_ras(*args, **kwargs):  # defined in .ras (imported lazily below)
    from .ras import verify_ras as f
    return f(*args, **kwargs)


def verify_steady_shear(*args, **kwargs):
    from .steady import verify_steady_shear as f
    return f(*args, **kwargs)


# ---------------------------------------------------------------------------- CLI
def _cmd_verify(args: argparse.Namespace) -> int:
    prm = params_mod.DEFAULT if args.params is None else params_mod.load(args.params)
    fams = _families(args.family)
    out = Path(args.out)
    outcomes: list[Outcome] = []
    if args.coeffs is not None and not Path(args.coeffs).is_file():
        raise ValueError(f"--coeffs file {args.coeffs!r} does not exist")
    coeffs = None if args.coeffs is None else Path(args.coeffs)
    checks = []
    if not (args.stock_only or args.steady_shear_only):
        for f in fams:
            checks.append(lambda f=f: verify_closures(f, prm, coeffs, args.reduced, out))
            checks.append(lambda f=f: verify_ras(f, prm, coeffs, args.reduced, out))
    if args.stock or args.stock_only:
        for f in fams:
            checks.append(lambda f=f: verify_stock(f, args.reduced, out))
    if args.steady_shear or args.steady_shear_only:
        for f in fams:
            checks.append(lambda f=f: verify_steady_shear(prm, coeffs, args.reduced, out,
                                                          family=f,
                                                          shearCorrection=args.shear_correction))
    for check in checks:
        o = check()
        outcomes.append(o)
        print(o.table)
        print(f"({o.seconds:.1f} s{'; ' + ', '.join(str(p) for p in o.files) if o.files else ''})\n")
    nfail = sum(not o.passed for o in outcomes)
    summary = (f"mkt verify: {len(outcomes) - nfail} of {len(outcomes)} checks passed"
               + ("" if nfail == 0 else f", {nfail} FAILED"))
    print(summary)
    atomic_write_text(out / "summary.txt", "\n\n".join(o.table for o in outcomes)
                      + "\n\n" + summary + "\n")
    if nfail:
        raise Failed(f"{nfail} of {len(outcomes)} checks FAILED (tables above; {out / 'summary.txt'})")
    return 0


def add_subparser(subparsers) -> None:
    p = subparsers.add_parser(
        "verify", help="verify the C++ library point by point against the NumPy reference",
        description="Evaluate the C++ closures (plug-in sub-models and the RAS model's "
                    "per-cell quantities) on a point set covering the model's whole range, "
                    "compare with mkt.model, print the max absolute/relative error per "
                    "quantity, write PNGs of the errors over phi; exit 1 if a tolerance is "
                    "exceeded. --stock adds OpenFOAM's stock models against their published "
                    "formulas; --steady-shear adds the dynamic homogeneous-shear check.")
    p.add_argument("--family", default="both",
                   help="solver family: twoPhaseEuler, reacting, multiphase "
                        "(reactingMultiphaseEulerFoam), both (the two two-phase families; "
                        "default) or all")
    p.add_argument("--stock", action="store_true",
                   help="also verify OpenFOAM's stock sub-models against the literature")
    p.add_argument("--stock-only", action="store_true", help="only the stock sub-models")
    p.add_argument("--steady-shear", action="store_true",
                   help="also run the dynamic homogeneous simple-shear check")
    p.add_argument("--steady-shear-only", action="store_true",
                   help="only the dynamic homogeneous simple-shear check")
    p.add_argument("--shear-correction", choices=("none", "shearRatio"), default=None,
                   help="shearCorrection written into the steady-shear check's "
                        "ChialvoSundaresanCoeffs (default: not written, the C++ default); "
                        "the closures and RAS checks always cover both values")
    p.add_argument("--reduced", action="store_true",
                   help="a reduced point set (the test suite's; seconds)")
    p.add_argument("--params", metavar="FILE",
                   help="parameter file (JSON) of the NumPy reference; default: the paper")
    p.add_argument("--coeffs", metavar="FILE",
                   help="ChialvoSundaresanCoeffs entries given to the C++ code (default: "
                        "written from --params by `mkt tables`)")
    p.add_argument("--out", default="reports/verify",
                   help="output folder for tables, JSON and PNGs (default reports/verify)")
    p.set_defaults(func=_cmd_verify)

