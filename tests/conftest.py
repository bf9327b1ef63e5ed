"""Shared test configuration: paths, the hypothesis profile and the pytest markers.

Markers (select with ``-m``, e.g. ``bash scripts/test.sh -m "not openfoam and not liggghts"``
runs the NumPy suite only):

- ``openfoam``: runs an OpenFOAM solver or application, or needs the C++ plug-ins in
  ``platform/``;
- ``liggghts``: runs the DEM engine (``mkt-liggghts``, or LAMMPS);
- ``slow``: takes more than ~30 s on its own.

New tests put the marks on themselves (``@pytest.mark.openfoam``, ``pytestmark = ...``).
The tests written before the markers existed are marked here, by the fixtures that
start solvers or the engine and by the table ``EXISTING`` below.
"""
from __future__ import annotations

import fnmatch
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))

try:
    from hypothesis import settings

    settings.register_profile("mkt", max_examples=300, deadline=None)
    settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "mkt"))
except ImportError:  # pragma: no cover - hypothesis is a test dependency
    pass

MARKERS = {
    "openfoam": "runs an OpenFOAM solver/application or needs the C++ plug-ins (platform/)",
    "liggghts": "runs the DEM engine (mkt-liggghts or LAMMPS)",
    "slow": "takes more than ~30 s on its own",
}

#: fixtures that run OpenFOAM or the DEM engine: every test using one gets the mark
FIXTURES = {
    "base_case": ("openfoam",),      # tests/cpp_cases: meshed tutorial copies
    "long_runs": ("openfoam", "slow"),
    "stock_runs": ("openfoam",),
    "chute_run": ("openfoam", "slow"),
    "engine": ("liggghts",),         # mkt-liggghts, built when missing
}

#: existing tests that run a solver or the engine without one of those fixtures:
#: (file pattern, test-name pattern) -> marks
EXISTING = {
    ("test_cpp_*.py", "*"): ("openfoam",),
    ("test_chute.py", "*"): ("openfoam",),
    ("test_dem_resume.py", "*"): ("liggghts", "slow"),
    ("test_verify.py", "test_reduced_*"): ("openfoam",),
    ("test_verify.py", "test_a_wrong_constant_*"): ("openfoam",),
    ("test_stock.py", "test_openfoam_stock_models_*"): ("openfoam",),
    ("test_cases.py", "test_short_bed_run_and_report"): ("openfoam",),
    ("test_cases.py", "test_parallel_and_resume"): ("openfoam",),
    ("test_cases.py", "test_start_from_another_run"): ("openfoam",),
    ("test_cases.py", "test_solids_inventory_error_*"): ("openfoam", "slow"),
    ("test_cases.py", "test_serial_and_parallel_agree"): ("openfoam", "slow"),
}


def pytest_configure(config: pytest.Config) -> None:
    for name, text in MARKERS.items():
        config.addinivalue_line("markers", f"{name}: {text}")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        marks: set[str] = set()
        for fixture in getattr(item, "fixturenames", ()):
            marks.update(FIXTURES.get(fixture, ()))
        file, name = item.path.name, getattr(item, "originalname", item.name)
        for (fpat, npat), ms in EXISTING.items():
            if fnmatch.fnmatch(file, fpat) and fnmatch.fnmatch(name, npat):
                marks.update(ms)
        for m in sorted(marks - {m.name for m in item.iter_markers()}):
            item.add_marker(getattr(pytest.mark, m))


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT
