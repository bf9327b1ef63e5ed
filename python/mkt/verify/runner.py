"""Running the C++ evaluation applications and OpenFOAM tools.

The applications (``src_cpp/applications``) are installed by ``scripts/setup.sh`` to
``platform/bin``; ``MKT_PLATFORM`` overrides the platform folder (tests, builds
elsewhere). The OpenFOAM environment, the platform folder and running a program with
its log are :mod:`mkt.foam` (one place for every part of mkt).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .. import foam
from ..foam import SetupError, openfoam_env, platform_dir, run_tool

__all__ = ["FAMILIES", "repo_root", "platform_dir", "find_app", "plugin_library",
           "openfoam_env", "run_tool", "write_foam_dict", "foam_list", "make_chain_case",
           "read_table", "SetupError"]

FAMILIES = {
    "twoPhaseEuler": ("mktEvaluateClosures", "libmktKineticTheoryModels.so"),
    "reacting": ("mktReactingEvaluateClosures", "libmktReactingKineticTheoryModels.so"),
    "multiphase": ("mktMultiphaseEvaluateClosures", "libmktMultiphaseKineticTheoryModels.so"),
}
"""family -> (evaluation application, plug-in library)."""


def repo_root() -> Path:
    return Path(__file__).resolve().parents[3]


def find_app(family: str) -> Path:
    if family not in FAMILIES:
        raise ValueError(f"--family = {family!r} must be one of {sorted(FAMILIES)}, 'both' or 'all'")
    name = FAMILIES[family][0]
    path = platform_dir() / "bin" / name
    if not path.is_file():
        raise SetupError(f"{name} not found at {path}: build and install the C++ project "
                         f"(bash scripts/setup.sh) or set MKT_PLATFORM")
    return path


def plugin_library(family: str) -> Path:
    path = platform_dir() / "lib" / FAMILIES[family][1]
    if not path.is_file():
        raise SetupError(f"{path.name} not found at {path}: build and install the C++ "
                         f"project (bash scripts/setup.sh) or set MKT_PLATFORM")
    return path


# ----------------------------------------------------------------------------- I/O
def foam_list(values: np.ndarray) -> str:
    """An OpenFOAM scalar list with every double written exactly (repr)."""
    v = np.asarray(values, dtype=np.float64).ravel()
    body = "\n".join(repr(float(x)) for x in v)
    return f"{v.size}\n(\n{body}\n)"


def write_foam_dict(path: Path, body: str, cls: str = "dictionary") -> None:
    """:func:`mkt.foam.write_foam_dict` with the banner ``written by mkt verify``."""
    foam.write_foam_dict(path, body, cls, note="written by mkt verify")


def make_chain_case(case: Path, n: int) -> None:
    """A case with an n-cell chain of unit cubes along x (blockMesh).

    Patches: ``ends`` (x = 0, x = n), ``bottom`` (y = 0), ``top`` (y = 1), and
    ``frontAndBack`` (z, empty). Cell i spans x in [i, i + 1].
    """
    write_foam_dict(case / "system" / "controlDict", """\
application     mktEvaluateClosures;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         1;
deltaT          1;
writeControl    timeStep;
writeInterval   1;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   17;
runTimeModifiable false;
""")
    write_foam_dict(case / "system" / "fvSchemes", """\
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default Gauss linear; }
laplacianSchemes { default Gauss linear uncorrected; }
interpolationSchemes { default linear; }
snGradSchemes { default uncorrected; }
""")
    write_foam_dict(case / "system" / "fvSolution", "solvers {}\n")
    write_foam_dict(case / "system" / "blockMeshDict", f"""\
scale 1;
vertices
(
    (0 0 0) ({n} 0 0) ({n} 1 0) (0 1 0)
    (0 0 1) ({n} 0 1) ({n} 1 1) (0 1 1)
);
blocks ( hex (0 1 2 3 4 5 6 7) ({n} 1 1) simpleGrading (1 1 1) );
boundary
(
    ends {{ type patch; faces ( (0 4 7 3) (1 2 6 5) ); }}
    bottom {{ type patch; faces ( (0 1 5 4) ); }}
    top {{ type patch; faces ( (3 7 6 2) ); }}
    frontAndBack {{ type empty; faces ( (0 3 2 1) (4 5 6 7) ); }}
);
""")
    run_tool(["blockMesh"], case, "log.blockMesh")


def read_table(path: Path) -> dict[str, np.ndarray]:
    """Read the output of mktEvaluateClosures: header lines, then binary or ascii rows."""
    raw = path.read_bytes()
    lines: list[bytes] = []
    pos = 0
    while True:
        end = raw.index(b"\n", pos)
        line = raw[pos:end]
        pos = end + 1
        if line in (b"binary", b"ascii"):
            mode = line.decode()
            break
        lines.append(line)
    meta = {}
    for ln in lines:
        parts = ln.decode().lstrip("# ").split()
        if parts and parts[0] == "rows":
            meta["rows"], meta["cols"] = int(parts[1]), int(parts[3])
        elif parts and parts[0] == "names":
            meta["names"] = parts[1:]
    n, m, names = meta["rows"], meta["cols"], meta["names"]
    if mode == "binary":
        data = np.frombuffer(raw, dtype="<f8", offset=pos, count=n * m).reshape(n, m)
    else:
        data = np.loadtxt(raw[pos:].decode().splitlines(), dtype=np.float64, ndmin=2)
    if data.shape != (n, m) or len(names) != m:
        raise RuntimeError(f"{path}: expected {n} x {m} values, got {data.shape}")
    return {name: np.array(data[:, j]) for j, name in enumerate(names)}


def states_dict(states: Mapping[str, np.ndarray]) -> str:
    return "states\n{\n" + "\n".join(f"    {k} {foam_list(v)};" for k, v in states.items()) + "\n}\n"
