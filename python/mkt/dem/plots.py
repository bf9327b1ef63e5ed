"""Pictures of the DEM results beside the kinetic theories (paper Figs. 1, 2, 5, 8, 9).

For each friction coefficient: p*, tau/p and T* against phi; DEM points (error bars:
one standard error, open symbols: not settled / budget spent) for each e, with the
Garzo-Dufty predictions (Torquato g0, phic = 0.636, as in the paper's Figs. 1-2) and
the modified model of mkt.model.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..fileio import save_figure
from .store import load_results


def rheology_figures(data_dirs: list[Path], out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from mkt import model as km

    rows = [d for dd in data_dirs for d in load_results(Path(dd))]
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for mu in sorted({d["state"]["mu"] for d in rows}):
        fig, axes = plt.subplots(1, 3, figsize=(13, 4))
        es = sorted({d["state"]["e"] for d in rows if d["state"]["mu"] == mu})
        for k, e in enumerate(es):
            pts = sorted((d for d in rows if d["state"]["mu"] == mu and d["state"]["e"] == e),
                         key=lambda d: d["state"]["phi"])
            phi = np.array([d["state"]["phi"] for d in pts])
            good = np.array([d["steady"]["settled"] and d["converged"] for d in pts])
            col = f"C{k}"
            for ax, q in zip(axes, ("p_star", "eta", "T_star")):
                m = np.array([d["results"][q]["mean"] for d in pts])
                s = np.array([d["results"][q]["sem"] for d in pts])
                ax.errorbar(phi[good], m[good], s[good], fmt="o", color=col, ms=4,
                            label=f"DEM e = {e:g}")
                if (~good).any():
                    ax.errorbar(phi[~good], m[~good], s[~good], fmt="o", mfc="none",
                                color=col, ms=4)
            x = np.linspace(0.05, 0.6, 200)
            gd = km.steady_shear(x, e, mu, model="GD", radial="Torquato")
            x2 = x[x < 0.99 * float(_phic(mu))]
            mod = km.steady_shear(x2, e, mu, model="modified")
            for ax, q in zip(axes, ("p_star", "eta", "T_star")):
                ax.plot(x, np.asarray(getattr(gd, q)), "--", color=col, lw=1,
                        label=f"GD (Torquato) e = {e:g}")
                ax.plot(x2, np.asarray(getattr(mod, q)), "-", color=col, lw=1,
                        label=f"modified e = {e:g}")
        for ax, lab in zip(axes, ("p* = p/(rho_s (gd d)^2)", "tau/p", "T* = T/(gd d)^2")):
            ax.set_xlabel("phi")
            ax.set_ylabel(lab)
            if lab != "tau/p":
                ax.set_yscale("log")
        axes[0].legend(fontsize=7)
        fig.suptitle(f"homogeneous simple shear, mu = {mu:g}")
        fig.tight_layout()
        path = out / f"dem_rheology_mu{mu:g}.png"
        save_figure(fig, path, dpi=120)
        plt.close(fig)
        paths.append(path)
    return paths


def _phic(mu: float) -> float:
    from mkt.params import DEFAULT

    return float(DEFAULT.phic(mu))
