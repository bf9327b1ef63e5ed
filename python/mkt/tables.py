"""Coefficient dictionaries for the C++ library (OpenFOAM dictionary syntax).

:func:`coefficient_dictionary` turns a :class:`~mkt.params.Parameters` into the
entries of a ``ChialvoSundaresanCoeffs`` dictionary: Table II as lists and every
constant, written with the shortest decimal that reads back to the same double
(Python's ``repr``), so the C++ library sees exactly the Python numbers. The output
carries no FoamFile header by default, so a case can ``#include`` it inside its
``ChialvoSundaresanCoeffs { ... }``; ``header=True`` writes a stand-alone dictionary.
"""

from __future__ import annotations

import os
from datetime import datetime, timezone
from pathlib import Path

from .fileio import atomic_write_text
from .params import DEFAULT, Parameters

__all__ = ["coefficient_dictionary", "write_coefficient_dictionary", "format_number",
           "rotation_table_entry"]

_ORDER = (
    ("muTable", "mu nodes of Table II"),
    ("phicTable", "critical volume fraction phic(mu), Table II"),
    ("etasTable", "yield stress ratio etas(mu), Table II"),
    ("I0", "Eq. (41)"),
    ("alpha", "Eqs. (40), (49)"),
    ("alpha1", "Eq. (30)"),
    ("alpha2", "Eq. (31)"),
    ("fA", "f(mu) = fA mu exp(-fB mu), Eq. (23)"),
    ("fB", "Eq. (23)"),
    ("psiA", "psi = 1 + psiA (1-e^2)^(-psiB) (1 - exp(-psiC mu)), Eq. (32)"),
    ("psiB", "Eq. (32)"),
    ("psiC", "Eq. (32)"),
    ("chiExponent", "chi = 1/((I0/I')^chiExponent + 1), Eq. (41)"),
    ("deltaPhiReg", "dense tangent regularisation starts at phic - deltaPhiReg"),
    ("phiMin", "floor of alpha inside the closures"),
    ("gammaDotMin", "floor of the shear rate in the yield viscosity [1/s]"),
    ("muExtrapolation", "mu outside the table: error | clamp"),
)


def format_number(x: float) -> str:
    """Shortest decimal that reads back to the same double (OpenFOAM reads it exactly)."""
    r = repr(float(x))
    return r[:-2] if r.endswith(".0") else r


def rotation_table_entry(e: float, mu: float) -> str:
    """The ``rotationTable`` sub-dictionary of ``shearCorrection shearRatioRoughSpheres``
    (docs/model.md, "Unsheared states with spin"): a_T(ρ) and a_R(ρ) of the two-temperature
    theory of the calibration's contact law at (e, μ) on its nodes ρ = Θ_r/Θ
    (:func:`mkt.rough_spheres.rotation_table`), each number the shortest decimal that
    reads back to the same double, so C++ and NumPy interpolate the same table."""
    from .rough_spheres import KT_OVER_KN, rotation_table
    t = rotation_table(float(e), float(mu))

    def row(v) -> str:
        return "(" + " ".join(format_number(x) for x in v) + ")"
    return "\n".join([
        "rotationTable  // two-temperature factors of rough spheres (mkt.rough_spheres)",
        "{",
        f"    e   {format_number(t.e)};",
        f"    mu  {format_number(t.mu)};",
        f"    // contact law: kt/kn = {format_number(KT_OVER_KN)}, solid spheres; "
        f"{len(t.rho)} nodes rho = Theta_r/Theta",
        f"    rho {row(t.rho)};",
        f"    aT  {row(t.a_T)};",
        f"    aR  {row(t.a_R)};",
        "}",
        ""])


def coefficient_dictionary(params: Parameters = DEFAULT, *, source: str = "paper defaults",
                           header: bool = False,
                           rotation: tuple[float, float] | None = None) -> str:
    """Return the ``ChialvoSundaresanCoeffs`` entries as OpenFOAM dictionary text; with
    ``rotation`` = (e, μ) also the :func:`rotation_table_entry` of that particle pair."""
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [
        "/*--------------------------------*- C++ -*----------------------------------*\\",
        "  mkt: Chialvo & Sundaresan (2013) coefficient dictionary",
        f"  written by `mkt tables` {stamp}",
        f"  source: {source}",
        "  #include this file inside ChialvoSundaresanCoeffs { ... }",
        "\\*---------------------------------------------------------------------------*/",
    ]
    if header:
        lines += [
            "FoamFile",
            "{",
            "    version     2.0;",
            "    format      ascii;",
            "    class       dictionary;",
            "    object      ChialvoSundaresanCoeffs;",
            "}",
        ]
    lines.append("")
    width = max(len(k) for k, _ in _ORDER) + 2
    for key, comment in _ORDER:
        value = getattr(params, key)
        if isinstance(value, tuple):
            text = "(" + " ".join(format_number(v) for v in value) + ")"
        elif isinstance(value, str):
            text = value
        else:
            text = format_number(value)
        lines.append(f"{key:<{width}}{text};  // {comment}")
    lines.append("")
    if rotation is not None:
        lines.append(rotation_table_entry(*rotation))
    return "\n".join(lines)


def write_coefficient_dictionary(path: str | os.PathLike[str], params: Parameters = DEFAULT,
                                 *, source: str = "paper defaults",
                                 header: bool = False,
                                 rotation: tuple[float, float] | None = None) -> Path:
    """Write :func:`coefficient_dictionary` atomically to ``path``; returns the path."""
    p = Path(path)
    atomic_write_text(p, coefficient_dictionary(params, source=source, header=header,
                                                rotation=rotation))
    return p
