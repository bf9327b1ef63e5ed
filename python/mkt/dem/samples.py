"""Sampled raw sums from the shear runs and the stress/temperature series built from them.

Each record written by ``fix ave/time`` (templates/shear.in) is the average of
``samples_per_record`` instantaneous samples taken every ``sample_every`` steps of

    Pc_xx, Pc_yy, Pc_zz, Pc_xz   contact (pair) virial / V, compression positive [Pa]
    S_ab = sum_i v'_a v'_b       (ab = xx, yy, zz, xz) [m^2/s^2]
    s_a  = sum_i v'_a            (a = x, y, z) [m/s]

with v' = v - gammadot (z - L/2) e_x the velocity relative to the streaming profile.
From these, with V the box volume, m the particle mass and N the particle number:

    P_ab  = Pc_ab + (m/V) (S_ab - s_a s_b / N)     full stress, compression positive
    p     = (P_xx + P_yy + P_zz) / 3               pressure [Pa]
    tau   = -P_xz                                   shear stress [Pa] (> 0 for du_x/dz > 0)
    T     = (S_xx + S_yy + S_zz - |s|^2/N) / (3N)   granular temperature per unit mass [m^2/s^2]

and the scaled T* = T/(gammadot d)^2, p* = p/(rho_s (gammadot d)^2),
tau* = tau/(rho_s (gammadot d)^2), eta = tau/p.
(The mean-velocity correction uses record averages of s_a; s_a is zero to rounding
because Lees-Edwards shear conserves the peculiar momentum, see ``drift``.)
"""
from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

N_COLUMNS = 12  # step + 11 values


def read_columns(path: Path | str, n_columns: int) -> np.ndarray:
    """Read a fix ave/time file of ``n_columns`` columns (comment lines skipped); returns
    an (n, n_columns) float array (may have 0 rows). A line of another width is an error."""
    rows = []
    with open(path) as fh:
        for line in fh:
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            parts = line.split()
            if len(parts) != n_columns:
                raise ValueError(f"{path}: malformed record line {line.strip()!r} "
                                 f"({len(parts)} columns, expected {n_columns})")
            rows.append([float(p) for p in parts])
    return np.array(rows, dtype=float).reshape(-1, n_columns)


def read_records(path: Path | str) -> np.ndarray:
    """Read a shear run's fix ave/time file; returns an (n, 12) float array."""
    return read_columns(path, N_COLUMNS)


def dump_frames(path: Path | str) -> Iterator[tuple[int, np.ndarray]]:
    """The snapshots of a LIGGGHTS/LAMMPS ``dump custom`` file: (step, (n, columns)
    float array of the ITEM: ATOMS lines), in file order."""
    with open(path) as fh:
        lines = fh.read().splitlines()
    i = 0
    while i < len(lines):
        if not lines[i].startswith("ITEM: TIMESTEP"):
            i += 1
            continue
        step = int(lines[i + 1])
        j = i + 2
        while not lines[j].startswith("ITEM: NUMBER OF ATOMS"):
            j += 1
        n = int(lines[j + 1])
        while not lines[j].startswith("ITEM: ATOMS"):
            j += 1
        rows = [ln.split() for ln in lines[j + 1:j + 1 + n]]
        width = len(rows[0]) if rows else 0
        yield step, np.array(rows, dtype=float).reshape(n, width)
        i = j + 1 + n


@dataclass
class Series:
    """Scaled time series of one run (one value per record).

    strain: gammadot * t at the end of each record; the others are dimensionless.
    p_c, tau_c: contact parts of p*, tau*; the kinetic parts are p - p_c, tau - tau_c.
    pxx, pyy, pzz: scaled normal stresses.  drift: |mean v'| / sqrt(T) per record.
    """

    strain: np.ndarray
    T: np.ndarray
    p: np.ndarray
    tau: np.ndarray
    p_c: np.ndarray
    tau_c: np.ndarray
    pxx: np.ndarray
    pyy: np.ndarray
    pzz: np.ndarray
    drift: np.ndarray

    def __len__(self) -> int:
        return len(self.strain)

    @property
    def eta(self) -> np.ndarray:
        return self.tau / self.p


def build_series(records: np.ndarray, *, n_particles: int, mass: float, volume: float,
                 dt: float, shear_rate: float, diameter: float, density: float) -> Series:
    """Turn raw records (read_records) into scaled series (SI inputs)."""
    r = np.asarray(records, dtype=float)
    step = r[:, 0]
    pc = r[:, 1:5]                     # xx yy zz xz
    S = r[:, 5:9]                      # xx yy zz xz
    s = r[:, 9:12]                     # x y z
    n = float(n_particles)
    corr = np.column_stack([s[:, 0] ** 2, s[:, 1] ** 2, s[:, 2] ** 2, s[:, 0] * s[:, 2]]) / n
    pk = (mass / volume) * (S - corr)
    P = pc + pk
    vscale2 = (shear_rate * diameter) ** 2
    sscale = density * vscale2
    T = (S[:, :3].sum(axis=1) - corr[:, :3].sum(axis=1)) / (3.0 * n)
    with np.errstate(divide="ignore", invalid="ignore"):
        drift = np.sqrt((s ** 2).sum(axis=1)) / n / np.sqrt(T)
    return Series(
        strain=step * dt * shear_rate,
        T=T / vscale2,
        p=P[:, :3].mean(axis=1) / sscale,
        tau=-P[:, 3] / sscale,
        p_c=pc[:, :3].mean(axis=1) / sscale,
        tau_c=-pc[:, 3] / sscale,
        pxx=P[:, 0] / sscale, pyy=P[:, 1] / sscale, pzz=P[:, 2] / sscale,
        drift=drift,
    )
