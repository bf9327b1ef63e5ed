"""Helpers for the C++ plug-in tests: copy a stock tutorial, edit it, run OpenFOAM.

The tests use the installed Debian OpenFOAM v1912 (/usr/bin, /usr/lib) and the
plug-in libraries installed by ``scripts/setup.sh`` in ``platform/lib`` (or
``$MKT_PLATFORM/lib``). Every case is a copy of a stock ``RAS/fluidisedBed`` tutorial
(gzip'ed files unpacked) in a temporary folder. The environment, time directories,
fields and running a program are :mod:`mkt.foam`'s.
"""
from __future__ import annotations

import gzip
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np

from mkt import foam

ROOT = foam.ROOT
PLATFORM_LIB = foam.lib_dir(required=False)
EXAMPLES = Path("/usr/share/doc/openfoam-examples/examples/multiphase")

FAMILIES = {
    "twoPhaseEulerFoam": {
        "tutorial": EXAMPLES / "twoPhaseEulerFoam" / "RAS" / "fluidisedBed",
        "solver": "twoPhaseEulerFoam",
        "lib": "libmktKineticTheoryModels.so",
    },
    "reactingTwoPhaseEulerFoam": {
        "tutorial": EXAMPLES / "reactingTwoPhaseEulerFoam" / "RAS" / "fluidisedBed",
        "solver": "reactingTwoPhaseEulerFoam",
        "lib": "libmktReactingKineticTheoryModels.so",
    },
}
OTHER = {"twoPhaseEulerFoam": "reactingTwoPhaseEulerFoam",
         "reactingTwoPhaseEulerFoam": "twoPhaseEulerFoam"}

# the tutorial's particle properties
D_PARTICLE = 3e-4
RHO_PARTICLE = 2500.0
DELTA_T = 2e-4


def lib_path(family: str) -> Path:
    """The installed plug-in library of a solver family (fails if missing)."""
    p = PLATFORM_LIB / FAMILIES[family]["lib"]
    assert p.is_file(), f"{p} is not installed: run `bash scripts/setup.sh` first"
    return p


def foam_env(extra: dict[str, str] | None = None) -> dict[str, str]:
    """mkt.foam.openfoam_env (FOAM_SIGFPE=true: a NaN stops the solver)."""
    return foam.openfoam_env(extra)


def run(case: Path, args: list[str], log: str, *, timeout: float = 1800,
        env: dict[str, str] | None = None, check: bool = True) -> subprocess.CompletedProcess:
    """Run an OpenFOAM program in ``case``; stdout+stderr go to case/<log>;
    AssertionError with the end of the log if it fails and ``check``."""
    proc = foam.run_tool(args, case, log, env=env, timeout=timeout, check=False)
    if check and proc.returncode != 0:
        tail = "\n".join(proc.stdout.splitlines()[-40:])
        raise AssertionError(f"{' '.join(args)} failed in {case} (exit {proc.returncode}):\n{tail}")
    return proc


def copy_tutorial(family: str, dest: Path) -> Path:
    """Copy the family's RAS/fluidisedBed tutorial to dest (gunzipped) and mesh it."""
    src = FAMILIES[family]["tutorial"]
    shutil.copytree(src, dest)
    for p in dest.rglob("*"):
        if p.is_file():
            p.chmod(0o644)
    for gz in list(dest.rglob("*.gz")):
        target = gz.with_suffix("")
        with gzip.open(gz, "rb") as fin:
            target.write_bytes(fin.read())
        gz.unlink()
    run(dest, ["blockMesh"], "log.blockMesh")
    return dest


def prepare_bed(src: Path, dest: Path) -> Path:
    """Copy a bed tutorial (no logs, mesh or results), mesh it and set the initial bed
    (alpha.*.orig copied to alpha.*, setFields), as its Allrun does."""
    shutil.copytree(src, dest, ignore=shutil.ignore_patterns("processor*", "log.*", "polyMesh",
                                                             "postProcessing"))
    run(dest, ["blockMesh"], "log.blockMesh")
    for orig in (dest / "0").glob("alpha.*.orig"):
        shutil.copy(orig, orig.with_suffix(""))
    run(dest, ["setFields"], "log.setFields")
    return dest


def clone(base: Path, dest: Path) -> Path:
    """Copy a prepared case (mesh included, no results)."""
    shutil.copytree(base, dest, ignore=shutil.ignore_patterns("processor*", "log.*"))
    for t in time_dirs(dest):
        if t != "0":
            shutil.rmtree(dest / t)
    return dest


def set_control(case: Path, *, end_time: float, write_interval: float | None = None,
                libs: list[str] | None = None, write_precision: int = 17,
                write_format: str = "ascii", delta_t: float | None = None) -> None:
    """Edit system/controlDict: end time, output, the plug-in libs entry."""
    p = case / "system" / "controlDict"
    s = p.read_text()
    s = re.sub(r"^endTime\s+[^;]*;", f"endTime         {end_time!r};", s, flags=re.M)
    wi = end_time if write_interval is None else write_interval
    s = re.sub(r"^writeInterval\s+[^;]*;", f"writeInterval   {wi!r};", s, flags=re.M)
    s = re.sub(r"^writePrecision\s+[^;]*;", f"writePrecision  {write_precision};", s, flags=re.M)
    s = re.sub(r"^writeFormat\s+[^;]*;", f"writeFormat     {write_format};", s, flags=re.M)
    if delta_t is not None:
        s = re.sub(r"^deltaT\s+[^;]*;", f"deltaT          {delta_t!r};", s, flags=re.M)
    s = re.sub(r"^libs\s*\([^)]*\);\s*$", "", s, flags=re.M)
    if libs:
        s += "\nlibs (" + " ".join(f'"{x}"' for x in libs) + ");\n"
    p.write_text(s)


TURBULENCE_HEADER = """FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "constant";
    object      turbulenceProperties.particles;
}
"""


def write_turbulence(case: Path, ras_body: str) -> Path:
    """Write constant/turbulenceProperties.particles with the given RAS { } body."""
    p = case / "constant" / "turbulenceProperties.particles"
    p.write_text(TURBULENCE_HEADER + "\nsimulationType  RAS;\n\nRAS\n{\n" + ras_body + "\n}\n")
    return p


def cs_ras(coeffs: str, model: str = "ChialvoSundaresan") -> str:
    """A RAS { } body selecting the ChialvoSundaresan RAS model."""
    return (f"    RASModel        {model};\n    turbulence      on;\n    printCoeffs     on;\n"
            f"    ChialvoSundaresanCoeffs\n    {{\n{coeffs}\n    }}\n")


STOCK_KT = """        equilibrium             off;
        e                       0.8;
        alphaMax                0.62;
        alphaMinFriction        0.5;
        residualAlpha           1e-4;
        viscosityModel          {viscosity};
        conductivityModel       {conductivity};
        granularPressureModel   {pressure};
        frictionalStressModel   JohnsonJackson;
        radialModel             {radial};
        JohnsonJacksonCoeffs
        {{
            Fr                      0.05;
            eta                     2;
            p                       5;
            phi                     28.5;
            alphaDeltaMin           0.05;
        }}
{extra}"""


def stock_kt_ras(viscosity: str = "Gidaspow", conductivity: str = "Gidaspow",
                 pressure: str = "Lun", radial: str = "SinclairJackson",
                 extra: str = "") -> str:
    """A RAS { } body for stock kineticTheory with the tutorial's coefficients."""
    body = STOCK_KT.format(viscosity=viscosity, conductivity=conductivity,
                           pressure=pressure, radial=radial, extra=extra)
    return ("    RASModel        kineticTheory;\n    turbulence      on;\n"
            "    printCoeffs     on;\n    kineticTheoryCoeffs\n    {\n" + body + "    }\n")


def time_dirs(case: Path) -> list[str]:
    """The names of the time directories of a case, in time order."""
    return [p.name for p in foam.time_dirs(case)]


def latest_time(case: Path) -> str:
    return time_dirs(case)[-1]


def read_field(case: Path, time: str, name: str) -> np.ndarray:
    """The internal field of a volScalarField (uniform expanded by the caller's size)."""
    return foam.read_field(case / time / name)


_NAN = re.compile(rb"(?<![A-Za-z_])(nan|inf)(?![A-Za-z_])", re.I)


def fields_with_nan(case: Path) -> list[str]:
    """Every field file of every time folder (and processor folder) containing nan/inf."""
    bad = []
    roots = [case] + sorted(case.glob("processor*"))
    for r in roots:
        for t in time_dirs(r):
            for f in (r / t).iterdir():
                if f.is_file() and _NAN.search(f.read_bytes()):
                    bad.append(str(f.relative_to(case)))
    return bad


def decompose(case: Path, method: str = "simple", n: int = 2) -> None:
    """system/decomposeParDict for n subdomains (simple or hierarchical) and decomposePar."""
    if method == "simple":
        coeffs = "simpleCoeffs { n (1 %d 1); delta 0.001; }" % n
    else:
        coeffs = "hierarchicalCoeffs { n (1 %d 1); delta 0.001; order xyz; }" % n
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        f"numberOfSubdomains {n};\nmethod {method};\n{coeffs}\n")
    run(case, ["decomposePar", "-force"], "log.decomposePar")


def solver_ok(log: str) -> bool:
    """The solver reached its normal end."""
    return bool(re.search(r"^End\s*$", log, flags=re.M)) and "FOAM FATAL" not in log


def assert_keyword_refused(proc: subprocess.CompletedProcess, keyword: str,
                           message: str) -> None:
    """The run stopped (non-zero exit) with mkt's FatalIOError on ``keyword``, whose
    text holds ``message``."""
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in proc.stdout, proc.stdout[-3000:]
    assert f"Invalid keyword '{keyword}'" in proc.stdout, proc.stdout[-3000:]
    assert message in proc.stdout, proc.stdout[-3000:]


def without_secant(text: str) -> str:
    """An fvSchemes text without its ``phasePressureSecant`` entries and the comment
    lines right above each (the face value of pPrime then v1912's ``default``)."""
    kept: list[str] = []
    for ln in text.splitlines(keepends=True):
        if "phasePressureSecant" in ln:
            while kept and kept[-1].lstrip().startswith("//"):
                kept.pop()
            continue
        kept.append(ln)
    return "".join(kept)


def edit_once(path: Path, old: str, new: str) -> None:
    """Replace the one occurrence of ``old`` in a case file (fails if not exactly one)."""
    s = path.read_text()
    assert s.count(old) == 1, (path, old)
    path.write_text(s.replace(old, new))


def run_steps(case: Path, solver: str, steps: int, libs: list[str],
              delta_t: float = 2e-4) -> str:
    """Run ``solver`` on a case of fixed step ``delta_t`` for ``steps`` steps with the
    plug-in ``libs``, written once at the end; return that time's name."""
    set_control(case, end_time=delta_t * steps, libs=libs)
    proc = run(case, [solver], "log.solver")
    assert solver_ok(proc.stdout)
    t = time_dirs(case)[-1]
    assert t != "0"
    return t


def max_rel_difference(a: Path, b: Path, t: str, name: str) -> float:
    """max |field_a − field_b| / max |field_a| at time ``t``."""
    x, y = read_field(a, t, name), read_field(b, t, name)
    return float(np.max(np.abs(x - y)) / np.max(np.abs(x)))
