"""DEM results beside the kinetic-theory predictions of mkt.model (tables, no fitting).

The acceptance check of the DEM machinery: frictionless e = 0.9 for
phi <= 0.45 must agree with Garzo-Dufty + Carnahan-Starling g0 within 10 % in T*
and p* and 5 % in tau/p.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from .campaign import Campaign, iter_results

TOL = {"T_star": 0.10, "p_star": 0.10, "eta": 0.05}


def predictions(phi: np.ndarray, e: float, mu: float, model: str, radial: str | None
                ) -> dict[str, np.ndarray]:
    from mkt import model as km

    s = km.steady_shear(np.asarray(phi, dtype=float), e, mu, model=model, radial=radial)
    return {"T_star": np.asarray(s.T_star), "p_star": np.asarray(s.p_star),
            "eta": np.asarray(s.eta)}


def compare(c: Campaign, model: str = "GD", radial: str | None = "CarnahanStarling"
            ) -> list[dict[str, Any]]:
    """One row per finished point: DEM mean +- error, prediction, relative deviation."""
    rows = []
    for d in iter_results(c):
        st = d["state"]
        try:
            pred = predictions(np.array([st["phi"]]), st["e"], st["mu"], model, radial)
        except ValueError:
            pred = None
        row: dict[str, Any] = {**st, "converged": d["converged"],
                               "settled": d["steady"]["settled"]}
        for q in ("T_star", "p_star", "eta"):
            m, e = d["results"][q]["mean"], d["results"][q]["sem"]
            row[q] = m
            row[q + "_sem"] = e
            if pred is not None:
                row[q + "_model"] = float(pred[q][0])
                row[q + "_dev"] = m / float(pred[q][0]) - 1.0
        rows.append(row)
    return rows


def format_rows(rows: list[dict[str, Any]], label: str, check: bool) -> str:
    lines = [f"{'phi':>5} {'e':>4} {'mu':>4} | {'T* DEM':>14} {label:>7} {'dev':>6} | "
             f"{'p* DEM':>14} {label:>7} {'dev':>6} | {'tau/p DEM':>15} {label:>7} {'dev':>6}"
             + (" | check" if check else "")]
    for r in rows:
        cells = [f"{r['phi']:5.3f} {r['e']:4.2f} {r['mu']:4.2f}"]
        ok = True
        for q in ("T_star", "p_star", "eta"):
            dem = f"{r[q]:8.4g}±{r[q + '_sem']:.1g}"
            if q + "_model" in r:
                cells.append(f"{dem:>15s} {r[q + '_model']:7.4g} {100 * r[q + '_dev']:+5.1f}%")
                ok &= abs(r[q + "_dev"]) <= TOL[q]
            else:
                cells.append(f"{dem:>15s} {'-':>7} {'-':>6}")
        line = " | ".join(cells)
        if check and r["mu"] == 0 and r["e"] == 0.9 and r["phi"] <= 0.45:
            line += " | " + ("PASS" if ok else "FAIL")
        if not r["converged"]:
            line += "  (budget spent)"
        lines.append(line)
    return "\n".join(lines) + "\n"
