"""OpenFOAM 1-D plane Couette case (twoPhaseEulerFoam) and its comparison with the BVP.

The case template is ``python/mkt/validation/cases/couette1D`` (phase properties,
thermophysical properties); this module writes a copy under ``runs/`` with N cells
across the gap: the mesh (one cell along x, cyclic; one along y, empty; N cells in z
between the walls ``bottom`` at z = 0 moving at −U and ``top`` at z = h at +U), the
initial fields (φ̄ uniform, the linear velocity profile for both phases, Θ the
homogeneous steady value) and the particle model, then runs blockMesh and the solver
to steady state.

Boundary conditions, identical to :func:`mkt.validation.bvp.couette`: particle
velocity ``fixedValue`` ±U (no slip); Θ ``fixedValue`` Θw or ``zeroGradient``;
α ``zeroGradient``; the closed gap keeps its particles (∫φ dz = φ̄ h).

The gas does not matter (see :func:`gas_terms` and docs/validation.md): density
1.16 kg/m³ (perfect gas at 10⁵ Pa, 300 K, Cp = 1e9 J/(kg K) so that T and the density stay constant and the gap keeps its solids), viscosity 1e-12 Pa s, Schiller–Naumann
drag; its size relative to the stresses and to the dissipation is computed from the
run's own fields.
"""

from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..fileio import atomic_write_text
from ..foam import openfoam_env, ras_dictionary, write_foam_dict
from ..params import Parameters
from ..tables import coefficient_dictionary
from . import bvp

TEMPLATE = Path(__file__).resolve().parent / "cases" / "couette1D"
REPO = bvp.REPO
RHO_GAS = 1e5 * 28.9 / (8314.47 * 300.0)
MU_GAS = 1e-12

_NOTE = "mkt: 1-D plane Couette (python/mkt/validation/foam1d.py)"


def _write(path: Path, body: str, cls: str = "dictionary") -> None:
    write_foam_dict(path, body, cls, note=_NOTE)


def check_cells_and_positive(case: Any, names: tuple[str, ...]) -> None:
    """ValueError unless ``case.n`` is an int in [2, 100000] and every field in ``names``
    is a finite number > 0 (the set-up checks of the 1-D cases)."""
    if not (isinstance(case.n, int) and 2 <= case.n <= 100000):
        raise ValueError(f"n = {case.n!r} cells is outside the valid range [2, 100000]")
    for name in names:
        v = getattr(case, name)
        if not (isinstance(v, (int, float)) and v > 0 and math.isfinite(v)):
            raise ValueError(f"{name} = {v!r} is outside the valid range (0, inf)")


@dataclass(frozen=True)
class CouetteCase:
    """Set-up of one 1-D Couette run (SI units)."""

    n: int
    h: float = 0.02
    U: float = 1.0
    phi_mean: float = 0.3
    Theta_wall: float | None = None
    e: float = 0.9
    mu: float = 0.5
    variant: str = "paper"
    end_time: float = 20.0
    delta_t: float = 2e-3
    write_interval: float = 1.0
    theta_pressure_gradient: bool = True
    n_correctors: int = 1
    """PIMPLE nCorrectors: twoPhaseEulerFoam has no momentum predictor, so each
    corrector is one Jacobi sweep of the (implicit-in-name) viscous term."""
    acceleration: float = 0.0
    """Body acceleration (m/s²) along +x on the particles (``phaseAcceleration`` fvOption
    of platform/lib, as the inclinedChute tutorial's along-slope gravity)."""

    @property
    def balance(self) -> str:
        """The BVP's cross-gap balance matching this case: 'p' or 'phi'."""
        return "p" if (self.theta_pressure_gradient and self.variant != "stock") else "phi"

    def check(self) -> None:
        check_cells_and_positive(self, ("h", "U", "end_time", "delta_t", "write_interval"))
        if self.variant not in bvp.VARIANTS:
            raise ValueError(f"variant = {self.variant!r} must be one of {bvp.VARIANTS}")
        if not (0 < self.phi_mean < 0.6):
            raise ValueError(f"phi_mean = {self.phi_mean!r} is outside the valid range (0, 0.6)")
        if self.Theta_wall is not None and not self.Theta_wall > 0:
            raise ValueError(f"Theta_wall = {self.Theta_wall!r} is outside the valid range "
                             f"(0, inf)")


def _turbulence(c: CouetteCase, params: Parameters) -> str:
    if c.variant == "stock":
        return f"""\
simulationType  RAS;
RAS
{{
    RASModel        kineticTheory;
    turbulence      on;
    printCoeffs     on;
    kineticTheoryCoeffs
    {{
        equilibrium             off;
        e                       {c.e!r};
        alphaMax                0.64;
        alphaMinFriction        0.63;   // above every phi of the case: no friction
        residualAlpha           1e-4;
        viscosityModel          Gidaspow;
        conductivityModel       Gidaspow;
        granularPressureModel   Lun;
        frictionalStressModel   JohnsonJackson;
        radialModel             CarnahanStarling;
        JohnsonJacksonCoeffs
        {{
            Fr                      0.05;
            eta                     2;
            p                       5;
            phi                     28.5;
            alphaDeltaMin           0.05;
        }}
    }}
}}
"""
    body = "\n".join("        " + ln for ln in coefficient_dictionary(params).splitlines()
                     if not ln.startswith(("/*", "\\*", "  ")))
    return ras_dictionary("ChialvoSundaresan", f"""\
{body}
        e                       {c.e!r};
        mu                      {c.mu!r};
        equilibrium             off;
        ThetaPressureGradient   {'on' if c.theta_pressure_gradient else 'off'};
        conductivityCorrection  none;
        shearCorrection         {bvp.shear_correction(c.variant)};
        residualAlpha           1e-4;
        maxNut                  1000;
        frictionalStressModel   none;
        writeDiagnostics        on;""")


def _patches(walls: str, cyc: str = "type cyclic;") -> str:
    return ("boundaryField\n{\n"
            f"    left {{ {cyc} }}\n    right {{ {cyc} }}\n"
            "    frontAndBack { type empty; }\n"
            f"{walls}}}\n")


def _scalar(path: Path, dims: str, internal: str, walls: str) -> None:
    _write(path, f"dimensions {dims};\ninternalField {internal};\n" + _patches(walls),
           "volScalarField")


def _nonuniform(v: np.ndarray) -> str:
    return f"nonuniform List<scalar> {v.size}\n(\n" + "\n".join(repr(float(x)) for x in v) + "\n)"


def write_case(case: Path, c: CouetteCase, initial: dict[str, np.ndarray] | None = None) -> None:
    """Write the case folder ``case`` (removed first if it exists).

    Initial state: φ̄ uniform, the linear velocity profile, Θ the homogeneous steady
    value; or ``initial`` = {"z", "u", "Theta", "phi"} (e.g. the steady state of a
    coarser mesh: grid sequencing), interpolated linearly to the cell centres. The
    particle velocity of ``initial`` is given to both phases.
    """
    c.check()
    mat = bvp.material(c.variant, c.e, c.mu)
    if case.exists():
        shutil.rmtree(case)
    (case / "constant").mkdir(parents=True)
    for f in (TEMPLATE / "constant").iterdir():
        shutil.copy(f, case / "constant" / f.name)
    _write(case / "constant" / "g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 0);",
           "uniformDimensionedVectorField")
    _write(case / "constant" / "turbulenceProperties.particles", _turbulence(c, mat.params))
    plat = REPO / "platform" / "lib"
    names = [] if c.variant == "stock" else [plat / "libmktKineticTheoryModels.so"]
    if c.acceleration != 0.0:
        names.append(plat / "libmktPhaseAcceleration.so")
        _write(case / "constant" / "fvOptions", f"""\
bodyForce
{{
    type            phaseAcceleration;
    active          yes;
    selectionMode   all;
    phaseAccelerationCoeffs
    {{
        fields          (U.particles);
        acceleration    ({float(c.acceleration)!r} 0 0);
    }}
}}
""")
    libs = ("libs (" + " ".join(f'"{x}"' for x in names) + ");") if names else ""
    _write(case / "system" / "controlDict", f"""\
application     twoPhaseEulerFoam;
{libs}
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {c.end_time!r};
deltaT          {c.delta_t!r};
writeControl    runTime;
writeInterval   {c.write_interval!r};
purgeWrite      2;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
adjustTimeStep  no;
""")
    write_numerics(case, c.n_correctors)
    write_block_mesh(case, c.n, c.h)
    dz = c.h / c.n
    zc = (np.arange(c.n) + 0.5) * dz
    ulin = -c.U + 2.0 * c.U * zc / c.h
    hom = bvp.couette_homogeneous(mat, c.h, c.U, c.phi_mean)
    T0 = float(hom.Theta[0])
    phi0: str = f"uniform {c.phi_mean!r}"
    alpha0: str = f"uniform {1.0 - c.phi_mean!r}"
    theta0: str = f"uniform {T0!r}"
    if initial is not None:
        zi = np.asarray(initial["z"], dtype=float)
        ulin = np.interp(zc, zi, initial["u"])
        ph = np.interp(zc, zi, initial["phi"])
        ph *= c.phi_mean / ph.mean()       # the gap's exact solids inventory
        phi0, alpha0 = _nonuniform(ph), _nonuniform(1.0 - ph)
        theta0 = _nonuniform(np.interp(zc, zi, initial["Theta"]))
    zg = "    \"(bottom|top)\" { type zeroGradient; }\n"
    zero = case / "0"
    _scalar(zero / "alpha.particles", "[0 0 0 0 0 0 0]", phi0, zg)
    _scalar(zero / "alpha.air", "[0 0 0 0 0 0 0]", alpha0, zg)
    tw = (zg if c.Theta_wall is None else
          f"    \"(bottom|top)\" {{ type fixedValue; value uniform {c.Theta_wall!r}; }}\n")
    _scalar(zero / "Theta.particles", "[0 2 -2 0 0 0 0]", theta0, tw)
    for ph in ("particles", "air"):
        _scalar(zero / f"T.{ph}", "[0 0 0 1 0 0 0]", "uniform 300", zg)
        calc = "    \"(bottom|top)\" { type calculated; value uniform 0; }\n"
        _scalar(zero / f"nut.{ph}", "[0 2 -1 0 0 0 0]", "uniform 0", calc)
        _scalar(zero / f"alphat.{ph}", "[1 -1 -1 0 0 0 0]", "uniform 0", calc)
        vec = "\n".join(f"({float(x)!r} 0 0)" for x in ulin)
        _write(zero / f"U.{ph}", f"""\
dimensions [0 1 -1 0 0 0 0];
internalField nonuniform List<vector> {c.n}
(
{vec}
);
""" + _patches(f"""\
    bottom {{ type fixedValue; value uniform ({-c.U!r} 0 0); }}
    top {{ type fixedValue; value uniform ({c.U!r} 0 0); }}
"""), "volVectorField")
    _scalar(zero / "p", "[1 -1 -2 0 0 0 0]", "uniform 1e5",
            "    \"(bottom|top)\" { type calculated; value uniform 1e5; }\n")
    _scalar(zero / "p_rgh", "[1 -1 -2 0 0 0 0]", "uniform 1e5",
            "    \"(bottom|top)\" { type fixedFluxPressure; value uniform 1e5; }\n")


def write_numerics(case: Path, n_correctors: int) -> None:
    """system/fvSchemes and system/fvSolution of the 1-D cases (second-order, tight
    tolerances; ``n_correctors`` PIMPLE correctors)."""
    _write(case / "system" / "fvSchemes", """\
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default                         Gauss linear;
    "div\\(phi,alpha.*\\)"            Gauss vanLeer;
    "div\\(phir,alpha.*\\)"           Gauss vanLeer;
}
laplacianSchemes { default Gauss linear uncorrected; }
interpolationSchemes { default linear; }
snGradSchemes { default uncorrected; }
""")
    _write(case / "system" / "fvSolution", """\
solvers
{
    "alpha.*"
    {
        nAlphaCorr      1;
        nAlphaSubCycles 1;
        smoothLimiter   0.1;
        implicitPhasePressure yes;
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-14;
        relTol          0;
        minIter         1;
    }
    p_rgh { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }
    p_rghFinal { $p_rgh; }
    "U.*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-14; relTol 0; minIter 1; }
    "(h|e).*" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-12; relTol 0; minIter 1; maxIter 5; }
    "Theta.*" { solver PBiCGStab; preconditioner DILU; tolerance 1e-15; relTol 0; minIter 1; }
}
PIMPLE
{
    nOuterCorrectors 1;
    nCorrectors      NCORRECTORS;
    nNonOrthogonalCorrectors 0;
    pRefCell        0;
    pRefValue       1e5;
}
relaxationFactors { equations { ".*" 1; } }
""".replace("NCORRECTORS", str(n_correctors)))


def write_block_mesh(case: Path, n: int, h: float) -> None:
    """system/blockMeshDict: one cell along x (cyclic left/right) and y (empty), n cells
    in z from the wall ``bottom`` (z = 0) to the wall ``top`` (z = h)."""
    dz = h / n
    w = dz   # width of the single cell in x and y (any value: 1-D)
    _write(case / "system" / "blockMeshDict", f"""\
scale 1;
vertices
(
    (0 0 0) ({w!r} 0 0) ({w!r} {w!r} 0) (0 {w!r} 0)
    (0 0 {h!r}) ({w!r} 0 {h!r}) ({w!r} {w!r} {h!r}) (0 {w!r} {h!r})
);
blocks ( hex (0 1 2 3 4 5 6 7) (1 1 {n}) simpleGrading (1 1 1) );
boundary
(
    left {{ type cyclic; neighbourPatch right; faces ( (0 4 7 3) ); }}
    right {{ type cyclic; neighbourPatch left; faces ( (1 2 6 5) ); }}
    bottom {{ type wall; faces ( (0 3 2 1) ); }}
    top {{ type wall; faces ( (4 5 6 7) ); }}
    frontAndBack {{ type empty; faces ( (0 1 5 4) (3 7 6 2) ); }}
);
""")


def run_case(case: Path, nice: int = 10) -> float:
    """blockMesh and twoPhaseEulerFoam in ``case``; returns the wall time (s)."""
    t0 = time.perf_counter()
    for app in ("blockMesh", "twoPhaseEulerFoam"):
        with open(case / f"log.{app}", "w") as log:
            r = subprocess.run(["nice", "-n", str(nice), app], cwd=case, stdout=log,
                               stderr=subprocess.STDOUT, env=openfoam_env())
        if r.returncode != 0:
            tail = (case / f"log.{app}").read_text()[-2000:]
            raise RuntimeError(f"{app} failed in {case} (exit {r.returncode}):\n{tail}")
    return time.perf_counter() - t0


def read_field(path: Path) -> np.ndarray:
    """Internal field of an ascii OpenFOAM field file (scalar → (n,), vector → (n, 3))."""
    text = path.read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", text)
    if m is None:
        m2 = re.search(r"internalField\s+uniform\s+(\(?[^;]*\)?);", text)
        if m2 is None:
            raise RuntimeError(f"{path}: no internalField")
        v = np.array([float(x) for x in m2.group(1).strip("()").split()])
        return v
    kind, n = m.group(1), int(m.group(2))
    body = text[m.end():]
    if kind == "scalar":   # short lists are written on one line: n(a b c)
        vals = np.array([float(x) for x in body[:body.index(")")].split()])
        return vals
    vecs = re.findall(r"\(([^()]*)\)", body)[:n]
    return np.array([[float(x) for x in v.split()] for v in vecs])


def times(case: Path) -> list[str]:
    out = []
    for d in case.iterdir():
        try:
            float(d.name)
        except ValueError:
            continue
        if d.is_dir() and d.name != "0":
            out.append(d.name)
    return sorted(out, key=float)


def read_state(case: Path, time_name: str | None = None) -> dict[str, np.ndarray]:
    """u (x-velocity of the particles), Θ, φ, gas u at the latest (or given) time."""
    t = time_name or times(case)[-1]
    d = case / t
    out = {"u": read_field(d / "U.particles")[:, 0], "Theta": read_field(d / "Theta.particles"),
           "phi": read_field(d / "alpha.particles"), "u_air": read_field(d / "U.air")[:, 0],
           "time": float(t)}
    return out


def steadiness(case: Path, per_quantity: bool = False) -> float | dict[str, float]:
    """Largest relative change of u, Θ, φ between the last two written times (or the
    change of each, ``per_quantity``)."""
    ts = times(case)
    if len(ts) < 2:
        return {k: math.inf for k in ("u", "Theta", "phi")} if per_quantity else math.inf
    a, b = read_state(case, ts[-2]), read_state(case, ts[-1])
    d = {k: float(np.max(np.abs(a[k] - b[k])) / np.max(np.abs(b[k])))
         for k in ("u", "Theta", "phi")}
    return d if per_quantity else max(d.values())


def compare(state: dict[str, np.ndarray], prof: bvp.Profile, h: float) -> dict[str, float]:
    """Relative differences max|f_foam − f_bvp| / max|f_bvp| at the cell centres."""
    n = state["u"].size
    zc = (np.arange(n) + 0.5) * h / n
    ref = prof.at(zc)
    return {k: float(np.max(np.abs(state[k] - ref[k])) / np.max(np.abs(ref[k])))
            for k in ("u", "Theta", "phi")}


def drag_coefficient(state: dict[str, np.ndarray], d: float = 1e-3, rho_gas: float = RHO_GAS,
                     mu_gas: float = MU_GAS) -> tuple[np.ndarray, np.ndarray]:
    """Schiller–Naumann drag coefficient K (kg/(m³ s)) per cell and the slip |u − u_air| (m/s).

    K = 0.75 Cd Re ρg νg φ/d², Cd Re = 24(1 + 0.15 Re^0.687) (Re < 1000) or 0.44 Re,
    Re = max(|u − u_air| d/νg, 1e-3) (the case's residualRe).
    """
    nu_g = mu_gas / rho_gas
    slip = np.abs(state["u"] - state["u_air"])
    Re = np.maximum(slip * d / nu_g, 1e-3)
    CdRe = np.where(Re < 1000, 24.0 * (1.0 + 0.15 * Re ** 0.687), 0.44 * Re)
    return 0.75 * CdRe * rho_gas * nu_g * state["phi"] / d ** 2, slip


def gas_terms(state: dict[str, np.ndarray], prof: bvp.Profile, d: float = 1e-3) -> dict[str, float]:
    """Size of the gas's terms relative to the particle terms (Schiller–Naumann drag).

    K = 0.75 Cd Re ρg νg φ/d², Cd Re = 24(1 + 0.15 Re^0.687) (Re < 1000) or 0.44 Re,
    Re = |u − u_air| d/νg.  Returns the drag force K|Δu| over τ/h (the stress
    gradient scale), and the drag damping 3KΘ of the Θ equation over Γ.
    """
    K, slip = drag_coefficient(state, d)
    n = slip.size
    zc = (np.arange(n) + 0.5) * prof.z[-1] / n
    Gamma = np.interp(zc, prof.z, prof.Gamma)
    tau = float(np.mean(np.abs(prof.tau)))
    h = float(prof.z[-1])
    return {"drag_force_over_stress_gradient": float(np.max(K * slip) / (tau / h)),
            "drag_damping_over_dissipation": float(np.max(3 * K * state["Theta"] / Gamma)),
            "max_slip_m_per_s": float(np.max(slip)), "K_max": float(np.max(K))}


def execution_time(case: Path) -> float | None:
    """The solver's last reported ExecutionTime (CPU s) in log.twoPhaseEulerFoam."""
    try:
        text = (case / "log.twoPhaseEulerFoam").read_text(errors="replace")
    except OSError:
        return None
    m = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)
    return float(m[-1]) if m else None


def convergence(errors: list[float], ns: list[int]) -> list[float | None]:
    """Observed order log(e_{k−1}/e_k)/log(n_k/n_{k−1}) (None for the first mesh)."""
    out: list[float | None] = [None]
    for k in range(1, len(ns)):
        out.append(math.log(errors[k - 1] / errors[k]) / math.log(ns[k] / ns[k - 1]))
    return out


def mesh_refinement_axis(ax: Any, ns: list[int], target: float = 1e-3) -> None:
    """The x axis of a mesh-convergence plot (log–log): a tick at each mesh ``ns`` with
    its cell count, no minor labels, and the verification target (relative difference
    ``target``) as a grey line."""
    ax.axhline(target, color="grey", lw=0.8)
    if ns:
        from matplotlib.ticker import NullFormatter
        ax.set_xticks(ns)
        ax.set_xticklabels([str(n) for n in ns])
        ax.xaxis.set_minor_formatter(NullFormatter())


CONVERGENCE_DEFINITION = ("max over cells |f_OpenFOAM - f_BVP| / max |f_BVP| at the cell "
                          "centres, f = u, Theta, phi; order = log(e_{k-1}/e_k)/log(n_k/n_{k-1})")


def read_convergence(path: Path) -> dict[str, Any]:
    """A committed OpenFOAM-vs-BVP convergence table (``{"series": []}`` if there is none),
    with each series' reference profile ``bvp`` in place (the file keeps each distinct
    profile once, under ``bvps``, and a series names it by its index)."""
    if not Path(path).is_file():
        return {"series": []}
    data = json.loads(Path(path).read_text())
    bvps = data.pop("bvps", [])
    for s in data.get("series", []):
        if isinstance(s.get("bvp"), int):
            s["bvp"] = bvps[s["bvp"]]
    return data


def pack_profiles(series: list[dict[str, Any]]) -> tuple[list[dict[str, Any]], list[Any]]:
    """The series with each reference profile ``bvp`` replaced by its index in the list of
    distinct profiles (series of one BVP at several numerical settings share it), and
    that list."""
    bvps: list[Any] = []
    out = []
    for s in series:
        b = s.get("bvp")
        if isinstance(b, dict):
            if b not in bvps:
                bvps.append(b)
            s = dict(s, bvp=bvps.index(b))
        out.append(s)
    return out, bvps


def write_convergence(series: list[dict[str, Any]], path: Path) -> None:
    """Write a convergence table (atomically) with the date, host and the error
    definition; each distinct reference profile once (:func:`read_convergence`)."""
    import platform
    from datetime import datetime, timezone
    packed, bvps = pack_profiles(series)
    data: dict[str, Any] = {"created": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                            "host": platform.node(), "definition": CONVERGENCE_DEFINITION,
                            "series": packed}
    if bvps:
        data["bvps"] = bvps
    atomic_write_text(path, json.dumps(data, indent=1) + "\n")
