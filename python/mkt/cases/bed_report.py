"""The figures and summary of the bed report (``mkt case report NAME``).

For one or more runs of a fluidised bed (the numbers: :mod:`mkt.cases.bed`): bed
pressure drop against time and against the bed weight, bed height, solids-fraction
snapshots, time-averaged solids-fraction profiles (``pressure_drop.png``,
``bed_height.png``, ``snapshots_LABEL.png``, ``profiles.png``), the runs overlaid,
and ``summary.json``; the running averages of pooled runs
(``pressure_drop_pooled.png``). Every file is written atomically (mkt.fileio).
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from ..fileio import atomic_write_text, save_figure
from .bed import (HEIGHT_THRESHOLD, _row_profile, _snapshots, bed_height, bed_summary,
                  phase_pressure_force, pressure_drop, time_averaged_alpha)

__all__ = ["plt", "report", "pooled_figure"]


def plt():
    """matplotlib.pyplot with the Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot

    return pyplot


def report(runs: dict[str, Path], out_dir: str | os.PathLike[str],
           t_start: float | None = None) -> dict[str, Any]:
    """Write the bed report for one or more runs (label → run folder); returns summaries.

    With two or more runs the figures overlay them (e.g. the new model against stock
    kinetic theory on the same bed).
    """
    pyplot = plt()
    out = Path(out_dir)
    summaries: dict[str, Any] = {}
    series = {}
    forces = {}
    for label, run in runs.items():
        snaps = _snapshots(run)
        drop = pressure_drop(run)
        forces[label] = phase_pressure_force(run, snaps[1])
        summaries[label] = bed_summary(run, t_start, snaps, drop, forces[label])
        series[label] = (drop[0], drop[1], *snaps)

    # 1. pressure drop against time
    fig, ax = pyplot.subplots(figsize=(8, 4))
    for label, (t, dp, _times, _centres, _alphas) in series.items():
        sm = summaries[label]
        line, = ax.plot(t, dp, lw=0.8,
                        label=f"{label}: mean of t ≥ t_start {sm['dp_mean_Pa']:.0f} Pa = "
                              f"({sm['dp_over_weight']:.3f} ± "
                              f"{sm['dp_over_weight_standard_error']:.3f}) W")
        tf, force = forces[label]
        if len(tf):
            bal = summaries[label].get("dp_plus_F_over_weight", math.nan)
            ax.plot(tf, np.interp(tf, t, dp) + force, "o", ms=3, color=line.get_color(),
                    label=f"{label}: Δp + phase-pressure force F (mean of t ≥ t_start: "
                          f"{bal:.3f} W)")
    w = next(iter(summaries.values()))["bed_weight_per_area_Pa"]
    ax.axhline(w, color="k", ls="--", lw=1, label=f"bed weight / area = {w:.0f} Pa")
    ax.axhspan(0.97 * w, 1.03 * w, color="0.85", zorder=0, label="±3 %")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\Delta p$ across the bed [Pa]")
    ax.set_ylim(0, 2 * w)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save_figure(fig, out / "pressure_drop.png")
    pyplot.close(fig)

    # 2. bed height against time
    fig, ax = pyplot.subplots(figsize=(8, 4))
    for label, (_t, _dp, times, centres, alphas) in series.items():
        h = [bed_height(centres, a, HEIGHT_THRESHOLD) for a in alphas]
        ax.plot(times, h, "o-", ms=3, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("bed height [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, out / "bed_height.png")
    pyplot.close(fig)

    # 3. snapshots of the solids fraction
    for label, (_t, _dp, times, centres, alphas) in series.items():
        k = min(8, len(times))
        pick = np.unique(np.linspace(0, len(times) - 1, k).round().astype(int))
        fig, axes = pyplot.subplots(1, len(pick), figsize=(1.6 * len(pick) + 1, 6), sharey=True)
        axes = np.atleast_1d(axes)
        x, y = centres[:, 0], centres[:, 1]
        for ax, i in zip(axes, pick):
            im = ax.tricontourf(x, y, alphas[i], levels=np.linspace(0, 0.65, 27), cmap="viridis")
            ax.set_title(f"t = {times[i]:.2f} s", fontsize=8)
            ax.set_aspect("equal")
            ax.set_xticks([])
        fig.colorbar(im, ax=axes.tolist(), label=r"$\alpha_s$", shrink=0.8)
        fig.suptitle(f"solids fraction, {label}")
        save_figure(fig, out / f"snapshots_{label}.png")
        pyplot.close(fig)

    # 4. time-averaged solids fraction profiles
    fig, axes = pyplot.subplots(1, 2, figsize=(10, 4))
    for label, (_t, _dp, times, centres, alphas) in series.items():
        mean, what = time_averaged_alpha(runs[label], times, alphas,
                                         summaries[label]["t_start_average"])
        summaries[label]["profile_average"] = what
        ys, prof = _row_profile(centres, mean, axis=1)
        line, = axes[0].plot(prof, ys, label=f"{label}: {what}")
        yc = np.round(centres[:, 1], 10)
        ylev = np.unique(yc)
        for target, ls in ((0.15, "-"), (0.3, "--")):
            row = ylev[np.argmin(np.abs(ylev - target))]
            m = yc == row
            order = np.argsort(centres[m, 0])
            axes[1].plot(centres[m, 0][order], mean[m][order], ls, color=line.get_color(),
                         label=f"{label}, y = {row:.2f} m")
    axes[0].set_xlabel(r"$\langle\alpha_s\rangle$ (horizontal and time average)")
    axes[0].set_ylabel("height y [m]")
    axes[1].set_xlabel("x [m]")
    axes[1].set_ylabel(r"$\langle\alpha_s\rangle$ (time average)")
    axes[0].set_xlim(0, 0.65)
    for ax, loc in zip(axes, ("upper right", "best")):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc=loc)
    save_figure(fig, out / "profiles.png")
    pyplot.close(fig)

    atomic_write_text(out / "summary.json", json.dumps(summaries, indent=2) + "\n")
    return summaries




def pooled_figure(chains: list[tuple[Path, float]], series: list[tuple[np.ndarray, np.ndarray]],
                  pooled: dict[str, Any], figure: str | os.PathLike[str]) -> Path:
    """Each run's running average of Δp/W with the pooled result (±2 × its largest
    error estimate) and the ±3 % band (PNG); ``chains``, ``series`` and ``pooled`` as
    returned by mkt.cases.bed.pooled_dp_over_weight."""
    out = pooled
    pyplot = plt()
    fig, ax = pyplot.subplots(figsize=(8, 4))
    for (run, _ts), (t, x), c in zip(chains, series, out["chains"]):
        running = np.cumsum(x) / np.arange(1, len(x) + 1)
        ax.plot(t, running, lw=1.2, label=f"{Path(run).name}: running average from "
                                          f"{c['t_start']:g} s, end {c['mean']:.4f} ± "
                                          f"{c['standard_error']:.4f}")
    t_last = max(float(t[-1]) for t, _x in series)
    ax.errorbar([t_last], [out["mean"]], yerr=[2 * out["standard_error_max"]], fmt="ks",
                capsize=4, label=f"pooled: {out['mean']:.4f} ± {out['standard_error']:.4f} "
                                 f"(bar: ±2 × the largest error estimate, "
                                 f"{out['standard_error_max']:.4f})")
    ax.axhline(1.0, color="k", ls="--", lw=1)
    ax.axhspan(0.97, 1.03, color="0.85", zorder=0, label="Δp = W ± 3 %")
    ax.set_ylim(0.85, 1.15)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"time average of $\Delta p / W$")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    save_figure(fig, Path(figure))
    pyplot.close(fig)
    return Path(figure)
