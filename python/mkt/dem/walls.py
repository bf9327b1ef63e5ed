"""Geometry of the wall-bounded DEM flows: rough walls of fixed particles, initial fill.

A rough wall is two layers of spheres of the flowing particles' diameter d:

* a *floor*: a centred-rectangular lattice of touching rows (spacing ``Lx/nx >= d``
  along x, rows ``Ly/ny >= sqrt(3) d/2`` apart, every other row shifted by half a
  spacing).  No sphere of diameter d fits through it (the largest hole has a
  circumradius below d), so no particle can leave the flow through the wall;
* a *rough layer* one diameter above the floor (below it, for a top wall): random
  sequential addition (RSA) of non-overlapping spheres at areal coverage
  ``coverage`` (fraction of the wall area covered by the discs' projections, below the
  RSA jamming limit 0.547).  Between its spheres the floor shows through: the surface
  is bumpy on the scale d, like the random bases of Silbert et al. (2001).

The *wall plane* of a wall is the centre plane of its rough layer.

Units: lengths in particle diameters times ``d`` [m]; arrays are (n, 3) positions.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

RSA_JAMMING = 0.547  # areal coverage at which random sequential addition of discs jams


def floor_layer(lx: float, ly: float, d: float, z: float) -> np.ndarray:
    """Touching-row lattice of spheres covering the periodic area lx x ly at height z [m].

    Raises ValueError if the box is too small for one row of two spheres.
    """
    nx = int(math.floor(lx / d + 1e-9))
    ny = 2 * int(math.floor(ly / (math.sqrt(3.0) * d) + 1e-9))
    if nx < 2 or ny < 2:
        raise ValueError(f"box {lx:g} x {ly:g} m is too small for a wall of spheres of "
                         f"diameter {d:g} m: valid sizes are lx >= 2 d and ly >= sqrt(3) d")
    ax, ay = lx / nx, ly / ny
    i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    x = (i + 0.5 + 0.5 * (j % 2)) * ax
    y = (j + 0.5) * ay
    pts = np.column_stack([x.ravel() % lx, y.ravel(), np.full(x.size, z)])
    return pts


def rough_layer(lx: float, ly: float, d: float, z: float, coverage: float,
                rng: np.random.Generator, max_attempts: int = 200_000) -> np.ndarray:
    """Random sequential addition of spheres (centres at height z) up to ``coverage``.

    coverage: projected area fraction, 0 < coverage < 0.547 (RSA jamming).
    """
    if not 0.0 < coverage < RSA_JAMMING:
        raise ValueError(f"wall coverage = {coverage!r} is invalid: valid range is "
                         f"0 < coverage < {RSA_JAMMING} (random sequential addition jams)")
    target = int(round(coverage * lx * ly / (math.pi * d * d / 4.0)))
    pts = np.zeros((0, 2))
    for _ in range(max_attempts):
        if len(pts) >= target:
            break
        p = rng.uniform(0.0, 1.0, 2) * (lx, ly)
        if len(pts):
            dx = pts - p
            dx[:, 0] -= lx * np.round(dx[:, 0] / lx)
            dx[:, 1] -= ly * np.round(dx[:, 1] / ly)
            if np.min(dx[:, 0] ** 2 + dx[:, 1] ** 2) < d * d * (1.0 + 1e-6):
                continue
        pts = np.vstack([pts, p])
    return np.column_stack([pts, np.full(len(pts), z)])


def rough_wall(lx: float, ly: float, d: float, plane: float, facing: int, coverage: float,
               rng: np.random.Generator) -> np.ndarray:
    """Floor plus rough layer; the rough layer's centres at ``plane``, the floor one
    diameter behind it (facing = +1: flow above the wall, -1: flow below)."""
    if facing not in (1, -1):
        raise ValueError(f"facing = {facing!r} is invalid: valid values are +1 and -1")
    return np.vstack([floor_layer(lx, ly, d, plane - facing * d),
                      rough_layer(lx, ly, d, plane, coverage, rng)])


def fcc_sites(lx: float, ly: float, z0: float, z1: float, d: float,
              spacing: float = 1.02) -> np.ndarray:
    """Sites of an fcc lattice (nearest neighbours >= spacing*d apart, periodic in x, y)
    with z0 <= z <= z1 [m]."""
    a = math.sqrt(2.0) * spacing * d
    nx, ny = int(lx // a), int(ly // a)
    if nx < 1 or ny < 1 or z1 < z0:
        return np.zeros((0, 3))
    ax, ay = lx / nx, ly / ny
    nz = int((z1 - z0) // a) + 1
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    i, j, k = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    cells = np.column_stack([i.ravel(), j.ravel(), k.ravel()]).astype(float)
    sites = (cells[:, None, :] + basis[None, :, :]).reshape(-1, 3)
    sites = sites * (ax, ay, a) + (0.25 * ax, 0.25 * ay, z0)
    return sites[sites[:, 2] <= z1 + 1e-12]


def fill(n: int, lx: float, ly: float, z0: float, z1: float, d: float,
         rng: np.random.Generator, *, lowest: bool = False, keep: float = 0.75) -> np.ndarray:
    """Positions of n non-overlapping flowing spheres with centres in [z0, z1] [m].

    Random subset of fcc sites (no overlap by construction; nearest neighbours 1.02 d
    apart, or 1.001 d if the n particles do not fit otherwise).  lowest=True (chute):
    a random fraction ``keep`` of the sites is kept and the n lowest of those are
    used, a loose layer resting near z0.  Raises ValueError if n do not fit.
    """
    sites = fcc_sites(lx, ly, z0, z1, d)
    if lowest:
        sites = sites[rng.random(len(sites)) < keep]
        sites = sites[np.argsort(sites[:, 2] + 1e-3 * d * rng.random(len(sites)))]
        if len(sites) < n:
            raise ValueError(f"n = {n} particles do not fit between z = {z0:g} and {z1:g} m")
        return sites[:n].copy()
    if len(sites) < n:  # dense gap: the tightest lattice that is safe
        sites = fcc_sites(lx, ly, z0, z1, d, spacing=1.001)
    if len(sites) < n:
        phi_max = len(sites) * math.pi * d ** 3 / 6.0 / (lx * ly * (z1 - z0 + d))
        raise ValueError(f"n = {n} particles do not fit in the gap (at most {len(sites)} "
                         f"sites, solids fraction {phi_max:.2f}): lower the solids fraction")
    return sites[rng.choice(len(sites), n, replace=False)].copy()


def write_flow_data(path: Path, x: np.ndarray, v: np.ndarray, types: np.ndarray,
                    box: tuple[float, float, float, float, float, float],
                    diameter: float, density: float) -> None:
    """LIGGGHTS ``atom_style sphere`` data file with 3 atom types (orthogonal box).

    box = (xlo, xhi, ylo, yhi, zlo, zhi) [m]; types 1 flowing, 2 bottom wall, 3 top wall.
    """
    n = len(x)
    ids = np.arange(1, n + 1)
    head = ["LIGGGHTS data file: mkt wall-bounded flow initial state", "",
            f"{n} atoms", "3 atom types", "",
            f"{box[0]:.17g} {box[1]:.17g} xlo xhi", f"{box[2]:.17g} {box[3]:.17g} ylo yhi",
            f"{box[4]:.17g} {box[5]:.17g} zlo zhi", "", "Atoms", ""]
    atoms = np.column_stack([ids, types, np.full(n, diameter), np.full(n, density), x])
    vel = np.column_stack([ids, v, np.zeros((n, 3))])
    with open(path, "w") as fh:
        fh.write("\n".join(head) + "\n")
        np.savetxt(fh, atoms, fmt=["%d", "%d", "%.17g", "%.17g", "%.17g", "%.17g", "%.17g"])
        fh.write("\nVelocities\n\n")
        np.savetxt(fh, vel, fmt=["%d"] + ["%.17g"] * 6)


def sphere_volume_below(zc: np.ndarray, r: float, z: np.ndarray) -> np.ndarray:
    """Volume of spheres (centres at heights zc, radius r) below the planes z [m^3].

    Broadcasts zc against z; exact spherical-cap formula V = pi h^2 (3 r - h)/3 with
    h = clip(z - zc + r, 0, 2 r).
    """
    h = np.clip(np.asarray(z) - np.asarray(zc) + r, 0.0, 2.0 * r)
    return math.pi * h * h * (3.0 * r - h) / 3.0
