"""Finite-size study: T*, p* and tau/p at N = 2048, 8192, 32768 against the statistical error.

Reads the finished points of the campaigns finite_size_N{2048,8192,32768} (docs/dem.md,
"Finite-size study") and prints, per state point and quantity, the values at every size
that has finished that point (at least two) with their block-averaged standard errors,
z = (q_small - q_large)/sqrt(s_small^2 + s_large^2) between the smallest and the largest
size present, and, where all three sizes exist, the size effect of the N = 2048 data from
a weighted fit q(N) = q_inf + a/N: a/2048 +- its standard error, also relative to q_inf.
Points finished at one size only are listed as such.

With ``--json OUT`` it also writes the size-effect table that ``mkt dem fit
--size-systematic OUT`` adds to the fit's standard errors (schema mkt.dem.size_effect/1;
committed as data/finite_size/size_effect.json): per point and quantity the effect of
N = 2048 relative to the large-N value, effect_rel = (a/2048)/q_inf from the a/N fit where
all three sizes exist, else (q_2048 - q_largest)/q_largest, with its standard error.

    .venv/bin/python dem_calibration/finite_size.py [--json OUT] [DIR_2048 DIR_8192 DIR_32768]
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

SIZES = (2048, 8192, 32768)
QUANTITIES = ("T_star", "p_star", "eta")
HERE = Path(__file__).resolve().parent


def size_effect(N: np.ndarray, q: np.ndarray, s: np.ndarray) -> dict[str, float]:
    """Size effect of one quantity measured at particle numbers N (ascending, >= 2 sizes)
    with means q and standard errors s.

    Returns z = (q[0] - q[-1]) / sqrt(s[0]^2 + s[-1]^2) (smallest against largest N),
    diff = q[0] - q[-1] and its error; with three or more sizes also the weighted
    least-squares fit q(N) = q_inf + a/N: q_inf, a, and the size effect of the smallest
    size a/N[0] with its standard error (from the fit's covariance, errors taken as
    known: no rescaling by the fit's chi^2) and chi2 of the fit (dof = len(N) - 2)."""
    N, q, s = (np.asarray(x, dtype=float) for x in (N, q, s))
    if N.size < 2 or not (N.size == q.size == s.size):
        raise ValueError(f"size_effect: need >= 2 sizes with a value and an error each, "
                         f"got N={N.tolist()}, q={q.tolist()}, s={s.tolist()}")
    if np.any(s <= 0) or np.any(np.diff(N) <= 0):
        raise ValueError(f"size_effect: N must ascend and errors be > 0, "
                         f"got N={N.tolist()}, s={s.tolist()}")
    out = {"diff": float(q[0] - q[-1]), "diff_se": float(np.hypot(s[0], s[-1]))}
    out["z"] = out["diff"] / out["diff_se"]
    if N.size >= 3:
        A = np.vstack([np.ones_like(N), 1.0 / N]).T / s[:, None]
        (q_inf, a), *_ = np.linalg.lstsq(A, q / s, rcond=None)
        cov = np.linalg.inv(A.T @ A)
        r = (q - q_inf - a / N) / s
        out.update(q_inf=float(q_inf), a=float(a), effect=float(a / N[0]),
                   effect_se=float(np.sqrt(cov[1, 1]) / N[0]), chi2=float(r @ r))
    return out


def main(argv: list[str]) -> int:
    import json

    from mkt.dem.store import results_table
    from mkt.fileio import atomic_write_text

    out = None
    if argv[:1] == ["--json"]:
        if len(argv) < 2:
            print("finite_size.py: --json needs an output path", file=sys.stderr)
            return 2
        out, argv = Path(argv[1]), argv[2:]
    if argv and len(argv) != len(SIZES):
        print(f"finite_size.py: give {len(SIZES)} folders (N = {SIZES}) or none, got {argv}",
              file=sys.stderr)
        return 2
    records = []
    dirs = dict(zip(SIZES, argv)) if argv else {
        N: HERE / "data" / "finite_size" / f"N{N}" for N in SIZES}
    tab = {N: results_table(Path(dirs[N]), require_settled=False)
           for N in SIZES if Path(dirs[N]).is_dir()}
    rows = {N: {(t["mu"][i], t["e"][i], t["phi"][i]): i for i in range(len(t["phi"]))}
            for N, t in tab.items()}
    points = sorted(set().union(*(set(r) for r in rows.values()))) if rows else []
    if not points:
        print("no state point finished yet")
        return 1
    for k in points:
        sizes = [N for N in SIZES if k in rows.get(N, {})]
        if len(sizes) < 2:
            print(f"mu={k[0]:.2g} e={k[1]:.2g} phi={k[2]:.3f}: finished at N = {sizes[0]} only")
    for q in QUANTITIES:
        for k in points:
            sizes = [N for N in SIZES if k in rows.get(N, {})]
            if len(sizes) < 2:
                continue
            m = np.array([tab[N][q][rows[N][k]] for N in sizes])
            s = np.array([tab[N][q + "_sem"][rows[N][k]] for N in sizes])
            r = size_effect(np.array(sizes), m, s)
            rec = {"mu": k[0], "e": k[1], "phi": k[2], "quantity": q, "sizes": sizes,
                   "values": m.tolist(), "sems": s.tolist(), "z": r["z"]}
            if "effect" in r:
                rec.update(effect_rel=r["effect"] / r["q_inf"],
                           effect_se_rel=r["effect_se"] / abs(r["q_inf"]),
                           method=f"a/N fit, a/{sizes[0]} over q_inf", chi2=r["chi2"])
            else:
                rec.update(effect_rel=r["diff"] / m[-1], effect_se_rel=r["diff_se"] / abs(m[-1]),
                           method=f"(q_{sizes[0]} - q_{sizes[-1]}) / q_{sizes[-1]}")
            records.append(rec)
            line = (f"{q:7s} mu={k[0]:.2g} e={k[1]:.2g} phi={k[2]:.3f}: "
                    + "  ".join(f"N={N}: {mi:.4g}±{si:.2g}" for N, mi, si in zip(sizes, m, s))
                    + f"  z({sizes[0]} vs {sizes[-1]}) = {r['z']:+.1f}"
                    + f" (diff {100 * r['diff'] / m[-1]:+.1f} ± {100 * r['diff_se'] / m[-1]:.1f} %)")
            if "effect" in r:
                line += (f";  a/{sizes[0]} = {r['effect']:+.3g}±{r['effect_se']:.2g} "
                         f"({100 * r['effect'] / r['q_inf']:+.1f} % of q_inf, chi2 {r['chi2']:.1f})")
            print(line)
    if out is not None:
        atomic_write_text(out, json.dumps({
            "schema": "mkt.dem.size_effect/1",
            "description": "finite-size effect of the N = 2048 data relative to large N "
                           "(docs/dem.md, Finite-size study); mkt dem fit --size-systematic",
            "records": records}, indent=1) + "\n")
        print(f"wrote {out} ({len(records)} records)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
