"""`mkt case export`: a run's cell fields as XDMF / VTU (meshio), read back exactly.

A small graded block mesh (blockMesh: 4 × 3 × 2 cells, every cell a different box)
with non-uniform α, U and Θ written at full precision at two times and a uniform p.
Independent truths: the values read back by meshio equal the fields read by foamlib
to the last bit; the hexahedra are in VTK's order (positive volume, summing to the
block's volume) and each sits where OpenFOAM puts its cell (the mean of its 8
vertices is the cell centre of ``postProcess -func writeCellCentres``, which holds
for boxes); the cell count is the mesh's.
"""
from __future__ import annotations

import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from mkt import foam
from mkt.cases import export
from mkt.cli import main

pytestmark = [pytest.mark.openfoam,
              pytest.mark.skipif(shutil.which("blockMesh") is None, reason="OpenFOAM not installed")]

NX, NY, NZ = 4, 3, 2
N = NX * NY * NZ
SIZE = (0.3, 0.2, 0.1)


def _header(cls, obj):
    return f"FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {cls};\n    object {obj};\n}}\n"


def _scalar(path, values):
    body = "\n".join(repr(float(v)) for v in values)
    path.write_text(_header("volScalarField", path.name) + "dimensions [0 0 0 0 0 0 0];\n"
                    f"internalField nonuniform List<scalar>\n{len(values)}\n(\n{body}\n)\n;\n"
                    "boundaryField\n{\n    \".*\"\n    {\n        type zeroGradient;\n    }\n}\n")


def _vector(path, values):
    body = "\n".join("(" + " ".join(repr(float(x)) for x in v) + ")" for v in values)
    path.write_text(_header("volVectorField", path.name) + "dimensions [0 1 -1 0 0 0 0];\n"
                    f"internalField nonuniform List<vector>\n{len(values)}\n(\n{body}\n)\n;\n"
                    "boundaryField\n{\n    \".*\"\n    {\n        type zeroGradient;\n    }\n}\n")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    case = tmp_path_factory.mktemp("export") / "box"
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    lx, ly, lz = SIZE
    (case / "system" / "controlDict").write_text(
        _header("dictionary", "controlDict") + "application twoPhaseEulerFoam;\nstartFrom startTime;\n"
        "startTime 0;\nstopAt endTime;\nendTime 1;\ndeltaT 1;\nwriteControl timeStep;\n"
        "writeInterval 1;\nwriteFormat ascii;\nwritePrecision 17;\ntimePrecision 6;\n")
    (case / "system" / "fvSchemes").write_text(_header("dictionary", "fvSchemes") + "ddtSchemes { default Euler; }\n"
        "gradSchemes { default Gauss linear; }\ndivSchemes { default none; }\n"
        "laplacianSchemes { default Gauss linear corrected; }\ninterpolationSchemes { default linear; }\n"
        "snGradSchemes { default corrected; }\n")
    (case / "system" / "fvSolution").write_text(_header("dictionary", "fvSolution"))
    (case / "system" / "blockMeshDict").write_text(
        _header("dictionary", "blockMeshDict") + "scale 1;\nvertices\n(\n"
        f"(0 0 0) ({lx} 0 0) ({lx} {ly} 0) (0 {ly} 0) (0 0 {lz}) ({lx} 0 {lz}) ({lx} {ly} {lz}) (0 {ly} {lz})\n);\n"
        f"blocks ( hex (0 1 2 3 4 5 6 7) ({NX} {NY} {NZ}) simpleGrading (3 0.5 2) );\n"
        "boundary ( walls { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7) ); } );\n")
    foam.run_tool(["blockMesh"], case, "log.blockMesh")
    rng = np.random.default_rng(3)
    fields = {}
    for t in ("0", "0.5"):
        (case / t).mkdir()
        f = {"alpha.particles": rng.uniform(0, 0.6, N), "Theta.particles": rng.uniform(0, 1e-3, N),
             "U.particles": rng.normal(size=(N, 3))}
        _scalar(case / t / "alpha.particles", f["alpha.particles"])
        _scalar(case / t / "Theta.particles", f["Theta.particles"])
        _vector(case / t / "U.particles", f["U.particles"])
        (case / t / "p").write_text(_header("volScalarField", "p") + "dimensions [1 -1 -2 0 0 0 0];\n"
                                    "internalField uniform 100000;\nboundaryField\n{\n    \".*\"\n"
                                    "    {\n        type calculated;\n        value uniform 100000;\n    }\n}\n")
        f["p"] = np.full(N, 1e5)
        fields[t] = f
    return case, fields


def _check_hexes(points, hexes, centres):
    assert hexes.shape == (N, 8)
    p = points[hexes]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 3] - p[:, 0]), p[:, 4] - p[:, 0])
    assert np.all(vol > 0)                                   # VTK order: the top above the bottom
    assert vol.sum() == pytest.approx(np.prod(SIZE), rel=1e-12)
    np.testing.assert_allclose(p.mean(axis=1), centres, rtol=0, atol=1e-12)


def test_xdmf_round_trip(run, tmp_path):
    import meshio

    case, fields = run
    centres = foam.cell_centres(case, "0")
    points, hexes = export.read_hex_mesh(case)
    _check_hexes(points, hexes, centres)
    assert main(["case", "export", str(case), "--out", str(tmp_path)]) == 0
    with meshio.xdmf.TimeSeriesReader(str(tmp_path / "box.xdmf")) as reader:
        pts, cells = reader.read_points_cells()
        assert reader.num_steps == 2
        _check_hexes(pts, cells[0].data, centres)
        for k, name in enumerate(("0", "0.5")):
            t, _pd, cd = reader.read_data(k)
            assert t == float(name)
            assert set(cd) == {"alpha.particles", "Theta.particles", "U.particles", "p"}
            for field, value in fields[name].items():
                np.testing.assert_array_equal(np.asarray(cd[field][0]).reshape(value.shape), value)
    # no temporary files left behind
    assert sorted(p.name for p in tmp_path.iterdir()) == ["box.xdmf"]


def test_vtu_series_and_bad_input(run, tmp_path):
    import meshio

    case, fields = run
    path = export.export_run(case, tmp_path, times=["latest"], fmt="vtu")
    files = [d.get("file") for d in ET.parse(path).getroot().iter("DataSet")]
    assert files == ["box_0.vtu"]
    mesh = meshio.read(tmp_path / "box_0.vtu")
    assert len(mesh.cells[0].data) == N
    for field, value in fields["0.5"].items():
        np.testing.assert_array_equal(np.asarray(mesh.cell_data[field][0]).reshape(value.shape), value)
    with pytest.raises(ValueError, match=r"--times 0.7: .* no such written time \(written: 0, 0.5\)"):
        export.export_run(case, tmp_path, times=["0.7"])
    with pytest.raises(ValueError, match="--format = 'vtk' must be xdmf or vtu"):
        export.export_run(case, tmp_path, fmt="vtk")
    assert main(["case", "export", str(tmp_path / "nothing")]) == 2
