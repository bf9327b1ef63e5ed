"""The bed tutorials' enduring-contact friction against φc(μ) of Table II.

The Chialvo & Sundaresan model carries the quasi-static friction below φc(μ) itself
(the yield stress ηs χs p, Eqs. 44–45); a stock frictional stress model on top of it
below φc counts friction twice. So a bed tutorial with ``RASModel ChialvoSundaresan``
must either have no frictional model (``frictionalStressModel none``) or start it at
or above φc(μ) of the case's own μ (``alphaMinFriction >= φc(μ)``), with φc from
mkt.params (Table II, or the dictionary's own ``muTable``/``phicTable``). Its packing
limits are stated: the frictional model's ``alphaMax`` (when there is one) and the
solver's bound on α (``alphaMax`` of the particle phase in ``phaseProperties``), each
in [φc(μ), φc(0)] — at least the model's jamming point, at most the densest random
packing of Table II (frictionless spheres, 0.636) — and the README names the value
beside φc(μ). The dictionaries are read with foamlib, as mkt.foam reads fields.

fluidisedBed starts Johnson–Jackson at φc(0.3) = 0.596 (since 2026-12-24, with the
solver's phase-pressure term as the secant of the particle pressure and its Θ-gradient
part applied, see its README). reactingFluidisedBed does not pass yet (it keeps the stock
onset 0.5; the split N-phase beds are built from it): its check is a strict xfail, and a
second test pins that the onset is its only problem.
Controls: a copy with the onset at φc(0.3) = 0.596 passes and with 0.595 fails, an
``alphaMax`` above φc(0) fails, ``frictionalStressModel none`` passes.
"""
from __future__ import annotations

import shutil
import warnings
from pathlib import Path

import pytest

from cpp_cases.foamcase import edit_once
from mkt.cases import TUTORIALS
from mkt.params import DEFAULT, Parameters

BEDS = ("fluidisedBed", "reactingFluidisedBed")
_TABLE_KEYS = ("muTable", "phicTable", "etasTable")


def _read(path: Path):
    from foamlib import FoamFile

    with warnings.catch_warnings():       # the stock phaseProperties repeat residualAlpha
        warnings.simplefilter("ignore", UserWarning)
        return FoamFile(path).as_dict()


def friction_problems(case: Path) -> list[str]:
    """What is wrong with a bed case's frictional settings (empty: nothing)."""
    ras = _read(case / "constant" / "turbulenceProperties.particles")["RAS"]
    if ras.get("RASModel") != "ChialvoSundaresan":
        return [f"RASModel = {ras.get('RASModel')!r}: not the ChialvoSundaresan model"]
    c = ras["ChialvoSundaresanCoeffs"]
    tables = {k: tuple(float(v) for v in c[k]) for k in _TABLE_KEYS if k in c}
    params = Parameters(**tables) if tables else DEFAULT
    mu = float(c["mu"])
    phic = float(params.phic(mu))
    rcp = float(params.phic(params.muTable[0]))        # φc(μ = 0), densest random packing
    out = []

    def limit(name: str, value) -> None:
        if value is None:
            out.append(f"{name} not stated")
        elif not phic - 1e-12 <= float(value) <= rcp + 1e-12:
            out.append(f"{name} = {value} outside [phic({mu}) = {phic}, phic(0) = {rcp}]")

    model = c.get("frictionalStressModel", "none")
    if model != "none":
        amin = c.get("alphaMinFriction")
        if amin is None or float(amin) < phic - 1e-12:
            out.append(f"alphaMinFriction = {amin} below phic({mu}) = {phic} "
                       f"with frictionalStressModel {model}")
        limit("alphaMax (frictional model)", c.get("alphaMax"))
    solver = _read(case / "constant" / "phaseProperties")
    phase = solver["phases"][0]
    limit(f"alphaMax of phase {phase} (phaseProperties)", solver[phase].get("alphaMax"))
    readme = (case / "README.md").read_text()
    if "alphaMax" not in readme or f"{phic:.3f}" not in readme:
        out.append(f"README does not state alphaMax against phic = {phic:.3f}")
    return out


PENDING = ("reactingFluidisedBed still starts Johnson-Jackson at alphaMinFriction 0.5 < "
           "phic(0.3); the onset at phic with the secant and the Theta-gradient force is "
           "switched in fluidisedBed only (fluidisedBed README, 'Enduring contacts and the "
           "packing limit')")


@pytest.mark.parametrize("name", [b if b == "fluidisedBed" else
                                  pytest.param(b, marks=pytest.mark.xfail(strict=True, reason=PENDING))
                                  for b in BEDS])
def test_bed_friction_only_at_or_above_phic(name):
    assert friction_problems(TUTORIALS / name) == []


def test_pending_bed_fails_for_the_onset_only():
    """What the strict xfail above stands for: the onset below phic, nothing else."""
    assert friction_problems(TUTORIALS / "reactingFluidisedBed") == [
        "alphaMinFriction = 0.5 below phic(0.3) = 0.596 with frictionalStressModel JohnsonJackson"]


def _copy(tmp_path: Path, name: str) -> Path:
    dst = tmp_path / name
    for sub in ("constant",):
        shutil.copytree(TUTORIALS / name / sub, dst / sub)
    shutil.copy(TUTORIALS / name / "README.md", dst / "README.md")
    return dst


def test_negative_controls(tmp_path):
    tp = "constant/turbulenceProperties.particles"
    at_phic = _copy(tmp_path / "a", "fluidisedBed")
    assert friction_problems(at_phic) == []    # the onset at phic(0.3) passes
    edit_once(at_phic / tp, "alphaMinFriction        0.596;", "alphaMinFriction        0.595;")
    problems = friction_problems(at_phic)
    assert len(problems) == 1 and problems[0].startswith("alphaMinFriction = 0.595 below phic(0.3) = 0.596")

    too_dense = _copy(tmp_path / "b", "fluidisedBed")
    edit_once(too_dense / tp, "alphaMinFriction        0.596;", "alphaMinFriction        0.6;")
    edit_once(too_dense / "constant/phaseProperties", "alphaMax        0.62;", "alphaMax        0.65;")
    assert [p.split(" = ")[0] for p in friction_problems(too_dense)] == [
        "alphaMax of phase particles (phaseProperties)"]

    none = _copy(tmp_path / "c", "fluidisedBed")
    edit_once(none / tp, "frictionalStressModel   JohnsonJackson;", "frictionalStressModel   none;")
    edit_once(none / tp, "alphaMinFriction        0.596;", "alphaMinFriction        0.3;")
    assert friction_problems(none) == []       # no frictional model: its onset is unused
