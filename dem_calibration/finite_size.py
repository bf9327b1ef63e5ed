"""Finite-size study: T*, p* and tau/p at N = 2048, 8192, 32768 against the statistical error.

Reads the finished points of the campaigns finite_size_N{2048,8192,32768} (docs/dem.md,
"Finite-size study") and prints, per state point and quantity, the three values with
their block-averaged standard errors, z = (q_2048 - q_32768)/sqrt(s_2048^2 + s_32768^2),
and the size effect of the N = 2048 data from a weighted fit q(N) = q_inf + a/N:
a/2048 +- its standard error, also relative to q_inf.

    .venv/bin/python dem_calibration/finite_size.py [DIR_2048 DIR_8192 DIR_32768]
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from mkt.dem.store import results_table

SIZES = (2048, 8192, 32768)
HERE = Path(__file__).resolve().parent


def main(argv: list[str]) -> int:
    dirs = dict(zip(SIZES, argv)) if argv else {
        N: HERE / "data" / "finite_size" / f"N{N}" for N in SIZES}
    tab = {N: results_table(Path(dirs[N]), require_settled=False) for N in SIZES}
    rows = {N: {(t["mu"][i], t["e"][i], t["phi"][i]): i for i in range(len(t["phi"]))}
            for N, t in tab.items()}
    common = sorted(set.intersection(*(set(r) for r in rows.values())))
    if not common:
        print("no state point finished at all three sizes yet")
        return 1
    n_inv = 1.0 / np.array(SIZES, dtype=float)
    for q in ("T_star", "p_star", "eta"):
        for k in common:
            m = np.array([tab[N][q][rows[N][k]] for N in SIZES])
            s = np.array([tab[N][q + "_sem"][rows[N][k]] for N in SIZES])
            A = np.vstack([np.ones(3), n_inv]).T / s[:, None]
            q_inf, a = np.linalg.lstsq(A, m / s, rcond=None)[0]
            cov = np.linalg.inv(A.T @ A)
            d, sd = a / SIZES[0], np.sqrt(cov[1, 1]) / SIZES[0]
            z = (m[0] - m[-1]) / np.hypot(s[0], s[-1])
            print(f"{q:7s} mu={k[0]:.2g} e={k[1]:.2g} phi={k[2]:.3f}: "
                  + "  ".join(f"N={N}: {mi:.4g}±{si:.2g}" for N, mi, si in zip(SIZES, m, s))
                  + f"  z(2048 vs 32768) = {z:+.1f};  a/2048 = {d:+.3g}±{sd:.2g} "
                    f"({100 * d / q_inf:+.1f} % of q_inf)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
