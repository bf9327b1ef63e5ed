"""Synthetic bed run folders for the report-arithmetic tests (no OpenFOAM): the
column and the gas that mkt.cases.bed reads (system/blockMeshDict, the gas's
molWeight, 0/T.air), written from known inputs."""
from __future__ import annotations

from pathlib import Path


def header(cls: str, obj: str) -> str:
    """An ascii FoamFile header."""
    return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            f"    class {cls};\n    object {obj};\n}}\n")


def write_column(run: Path, lx: float, length: float, lz: float, mol_weight: float,
                 t_gas: float, blocks: str = "") -> None:
    """A box column lx × length × lz (blockMeshDict vertices, and ``blocks`` as given,
    e.g. "hex (0 1 2 3 4 5 6 7) (1 4 1) simpleGrading (1 1 1)"), the gas's molWeight
    (constant/thermophysicalProperties.air) and a uniform gas temperature (0/T.air)."""
    for sub in ("system", "constant", "0"):
        (run / sub).mkdir(parents=True, exist_ok=True)
    (run / "system" / "blockMeshDict").write_text(
        header("dictionary", "blockMeshDict") + "scale 1;\nvertices\n(\n"
        f"    (0 0 0) ({lx} 0 0) ({lx} {length} 0) (0 {length} 0)\n"
        f"    (0 0 {lz}) ({lx} 0 {lz}) ({lx} {length} {lz}) (0 {length} {lz})\n);\n"
        + (f"blocks\n(\n    {blocks}\n);\n" if blocks else ""))
    (run / "constant" / "thermophysicalProperties.air").write_text(
        header("dictionary", "thermophysicalProperties.air")
        + f"mixture\n{{\n    specie\n    {{\n        molWeight {mol_weight};\n    }}\n}}\n")
    (run / "0" / "T.air").write_text(
        header("volScalarField", "T.air") + "dimensions [0 0 0 1 0 0 0];\n"
        f"internalField uniform {t_gas};\nboundaryField\n{{\n}}\n")
