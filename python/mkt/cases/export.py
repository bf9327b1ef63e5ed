"""Export a run's cell fields as a time series that ParaView opens (meshio).

``mkt case export NAME_OR_RUN [--times ...] [--format xdmf|vtu]`` reads the mesh of
the run (``constant/polyMesh``: points, faces, owner, neighbour, through foamlib) and
the cell fields of its written times with the project's exact field reader
(:func:`mkt.foam.read_field`), and writes

* ``xdmf`` (default): one ``RUN.xdmf`` file, the mesh once and every time as a
  temporal collection, the numbers inline as text with 17 significant digits
  (meshio's XML data format: exact for float64, and no HDF5 library needed);
* ``vtu``: one ``RUN_<i>.vtu`` per time (binary, exact) and the ``RUN.pvd`` index
  that ParaView reads as one time series.

Cells: the tutorials' block meshes are hexahedra; each cell's 6 quadrilateral faces
are turned into VTK's vertex order (a face of the cell turned inward as the bottom
0-1-2-3, then the vertex joined to each by the cell's fourth edge as 4-5-6-7). A
mesh with other cells is refused (ValueError naming the cell). Fields exported where
written: α (alpha.particles, alpha.air), U (U.particles, U.air), Θ (Theta.particles),
p and p_rgh. Every file is written to a temporary name and renamed (atomic).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .. import foam
from ..fileio import atomic_write_text

__all__ = ["FIELDS", "read_hex_mesh", "export_run"]

FIELDS = ("alpha.particles", "alpha.air", "U.particles", "U.air", "Theta.particles", "p", "p_rgh")
"""The cell fields exported when a time directory holds them."""


def read_hex_mesh(case: str | os.PathLike[str]) -> tuple[np.ndarray, np.ndarray]:
    """(points (n_points, 3), hexahedra (n_cells, 8) in VTK order) of a case's
    ``constant/polyMesh``, cell i of the array = OpenFOAM cell i."""
    from foamlib import FoamFile

    mesh = Path(case) / "constant" / "polyMesh"
    if not (mesh / "faces").exists():
        raise ValueError(f"run {str(case)!r} has no mesh (constant/polyMesh/faces): run it first")
    points = np.asarray(FoamFile(mesh / "points")[None], dtype=np.float64)
    faces = [np.asarray(f, dtype=np.int64) for f in FoamFile(mesh / "faces")[None]]
    owner = np.asarray(FoamFile(mesh / "owner")[None], dtype=np.int64)
    neighbour = np.asarray(FoamFile(mesh / "neighbour")[None], dtype=np.int64)
    n_cells = int(owner.max()) + 1
    cell_faces: list[list[np.ndarray]] = [[] for _ in range(n_cells)]
    for i, f in enumerate(faces):                 # faces point out of their owner
        cell_faces[owner[i]].append(f)
    for i, c in enumerate(neighbour):
        cell_faces[c].append(faces[i][::-1])
    hexes = np.empty((n_cells, 8), dtype=np.int64)
    for c, fs in enumerate(cell_faces):
        if len(fs) != 6 or any(len(f) != 4 for f in fs):
            raise ValueError(f"cell {c} of {mesh} is not a hexahedron ({len(fs)} faces with "
                             f"{[len(f) for f in fs]} vertices): only hexahedral meshes are exported")
        bottom = fs[0][::-1]                     # turned inward: VTK's 0-1-2-3
        joined: dict[int, set[int]] = {}
        for f in fs:
            for a, b in zip(f, np.roll(f, -1)):
                joined.setdefault(int(a), set()).add(int(b))
                joined.setdefault(int(b), set()).add(int(a))
        base = {int(v) for v in bottom}
        top = []
        for v in bottom:
            up = joined[int(v)] - base
            if len(up) != 1:
                raise ValueError(f"cell {c} of {mesh} is not a hexahedron (vertex {int(v)})")
            top.append(up.pop())
        hexes[c, :4] = bottom
        hexes[c, 4:] = top
    return points, hexes


def _select_times(run: Path, times: Sequence[str] | None) -> list[Path]:
    written = [p for p in foam.time_dirs(run) if any((p / f).exists() for f in FIELDS)]
    if not written:
        raise ValueError(f"run {str(run)!r} has no time directory with the fields {list(FIELDS)}")
    if not times:
        return written
    if list(times) == ["latest"]:
        return written[-1:]
    out = []
    for t in times:
        try:
            value = float(t)
        except ValueError:
            raise ValueError(f"--times value {t!r} is not a number (or 'latest')") from None
        match = [p for p in written if abs(float(p.name) - value) <= 1e-9 * max(1.0, abs(value))]
        if not match:
            raise ValueError(f"--times {t}: run {str(run)!r} has no such written time "
                             f"(written: {', '.join(p.name for p in written)})")
        out.append(match[0])
    return out


def _cell_data(tdir: Path, n_cells: int) -> dict[str, np.ndarray]:
    return {name: foam.read_field(tdir / name, n_cells) for name in FIELDS if (tdir / name).exists()}


def _tmp_name(path: Path) -> Path:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    return Path(tmp)


def _publish(tmp: Path, path: Path) -> None:
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def export_run(run: str | os.PathLike[str], out_dir: str | os.PathLike[str],
               times: Sequence[str] | None = None, fmt: str = "xdmf") -> Path:
    """Export the cell fields of ``run`` at ``times`` (default: every written time;
    ``["latest"]``: the last) to ``out_dir``; returns the file ParaView opens
    (``RUN.xdmf`` or ``RUN.pvd``)."""
    import meshio
    from meshio.xdmf import TimeSeriesWriter

    if fmt not in ("xdmf", "vtu"):
        raise ValueError(f"--format = {fmt!r} must be xdmf or vtu")
    run = Path(run)
    selected = _select_times(run, times)
    points, hexes = read_hex_mesh(run)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    stem = run.resolve().name
    cells = [("hexahedron", hexes)]
    if fmt == "xdmf":
        target = out / f"{stem}.xdmf"
        tmp = _tmp_name(target)
        try:
            with TimeSeriesWriter(tmp, data_format="XML") as writer:
                writer.write_points_cells(points, cells)
                for tdir in selected:
                    data = _cell_data(tdir, len(hexes))
                    writer.write_data(float(tdir.name), cell_data={k: [v] for k, v in data.items()})
            _publish(tmp, target)
        finally:
            tmp.unlink(missing_ok=True)
        return target
    entries = []
    for i, tdir in enumerate(selected):
        path = out / f"{stem}_{i}.vtu"
        tmp = _tmp_name(path)
        try:
            data = _cell_data(tdir, len(hexes))
            meshio.write(tmp, meshio.Mesh(points, cells, cell_data={k: [v] for k, v in data.items()}),
                         file_format="vtu")
            _publish(tmp, path)
        finally:
            tmp.unlink(missing_ok=True)
        entries.append(f'    <DataSet timestep="{float(tdir.name)!r}" part="0" file="{path.name}"/>')
    target = out / f"{stem}.pvd"
    atomic_write_text(target, '<?xml version="1.0"?>\n'
                      '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n'
                      "  <Collection>\n" + "\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")
    return target
