"""The DEM flow results of the Couette and chute validations: loading, profile averages.

Result files (``dem_calibration/data/validation/<kind>/*.json``, schema mkt.dem.flow/1,
written by ``mkt.dem.flows``) carry ``kind`` (couette, chute), ``status`` and
``profiles`` (z and, per quantity, ``{"mean": [...], "sem": [...]}``, None where a bin
is empty).
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np


def load_dem(data_dir: Path, kind: str) -> list[dict[str, Any]]:
    """Finished (status done) DEM results of ``kind`` in ``data_dir``, sorted by file name;
    each gets ``_file`` (its path).  Unreadable files and other kinds are skipped."""
    out = []
    for f in sorted(Path(data_dir).glob("*.json")) if Path(data_dir).is_dir() else []:
        try:
            d = json.loads(f.read_text())
        except (OSError, json.JSONDecodeError):
            continue
        if isinstance(d, dict) and d.get("kind") == kind and d.get("status") == "done":
            d["_file"] = str(f)
            out.append(d)
    return out


def profile(prof: dict[str, Any], q: str) -> tuple[np.ndarray, np.ndarray]:
    """(mean, standard error) arrays of profile quantity ``q`` (NaN in empty bins)."""
    m = np.array([np.nan if v is None else v for v in prof[q]["mean"]], dtype=float)
    s = np.array([np.nan if v is None else v for v in prof[q]["sem"]], dtype=float)
    return m, s


def core_mean(prof: dict[str, Any], q: str, sel: np.ndarray) -> tuple[float, float] | None:
    """Mean of ``q`` over the selected bins that hold data, and its standard error
    √(Σ se²)/n (bins independent); None if no selected bin holds data."""
    m, s = profile(prof, q)
    ok = sel & np.isfinite(m)
    if not ok.sum():
        return None
    return float(np.mean(m[ok])), float(np.sqrt(np.nansum(s[ok] ** 2)) / ok.sum())


def pyplot():
    """matplotlib.pyplot with the non-interactive Agg backend (figures written to files)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
