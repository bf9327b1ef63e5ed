"""The tutorials' files: the stock-model bed is the new-model bed but for the model.

``fluidisedBedKineticTheory`` is kept as its own tutorial (so that `mkt case compare`
runs the two side by side), and this test keeps it honest: every file is
byte-identical to ``fluidisedBed``'s except the particle turbulence model, the README,
the controlDict, which may differ only by the plug-in ``libs`` entry (and its comment),
and fvSchemes, which may differ only by the plug-in's ``phasePressureSecant`` entry (and
the comment above it; stock kineticTheory has no such scheme and keeps ``linear``). A
negative control shows a one-character edit is caught.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from cpp_cases.foamcase import without_secant
from mkt.cases import TUTORIALS

NEW, STOCK = "fluidisedBed", "fluidisedBedKineticTheory"
MAY_DIFFER = {"README.md", "constant/turbulenceProperties.particles"}
GENERATED = ("log.", "processor", "postProcessing", "figures")


def _files(case: Path) -> set[str]:
    out = set()
    for p in case.rglob("*"):
        rel = p.relative_to(case)
        top = rel.parts[0]
        if (p.is_file() and not top.startswith(GENERATED) and "polyMesh" not in rel.parts
                and not (top[0].isdigit() and top != "0")
                and rel.as_posix() not in ("0/alpha.air", "0/alpha.particles")):
            out.add(rel.as_posix())
    return out


def _control_without_libs(path: Path) -> list[str]:
    return [ln for ln in path.read_text().splitlines()
            if not ln.startswith("libs") and "the mkt library" not in ln and ln.strip()]


def _schemes_without_secant(path: Path) -> list[str]:
    return [ln for ln in without_secant(path.read_text()).splitlines() if ln.strip()]


def differences(a: Path, b: Path) -> list[str]:
    """The files of two bed tutorials that differ where they must not."""
    fa, fb = _files(a), _files(b)
    bad = sorted(fa ^ fb)
    for rel in sorted(fa & fb - MAY_DIFFER):
        if rel == "system/controlDict":
            if _control_without_libs(a / rel) != _control_without_libs(b / rel):
                bad.append(rel)
        elif rel == "system/fvSchemes":
            if _schemes_without_secant(a / rel) != _schemes_without_secant(b / rel):
                bad.append(rel)
        elif (a / rel).read_bytes() != (b / rel).read_bytes():
            bad.append(rel)
    return bad


def test_stock_bed_shares_every_file_but_the_model():
    assert differences(TUTORIALS / NEW, TUTORIALS / STOCK) == []
    stock_libs = [ln for ln in (TUTORIALS / STOCK / "system/controlDict").read_text().splitlines()
                  if ln.startswith("libs")]
    assert stock_libs == []
    assert "kineticTheory;" in (TUTORIALS / STOCK / "constant/turbulenceProperties.particles").read_text()
    assert "ChialvoSundaresan;" in (TUTORIALS / NEW / "constant/turbulenceProperties.particles").read_text()


def test_negative_control(tmp_path):
    copy = tmp_path / STOCK
    shutil.copytree(TUTORIALS / STOCK, copy, ignore=shutil.ignore_patterns(*[g + "*" for g in GENERATED]))
    fv = copy / "system" / "fvSolution"
    fv.write_text(fv.read_text().replace("1e-", "2e-", 1))
    (copy / "system" / "extra").write_text("x")
    sc = copy / "system" / "fvSchemes"
    sc.write_text(sc.read_text().replace("default     linear;", "default     midPoint;", 1))
    assert differences(TUTORIALS / NEW, copy) == ["system/extra", "system/fvSchemes",
                                                  "system/fvSolution"]
