"""Point-by-point comparison, the error table and the error picture."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from ..fileio import atomic_write_text, save_figure
from .references import Reference

__all__ = ["QuantityResult", "compare", "format_table", "plot_errors", "write_json"]

INF_LIKE = 1e290
"""Both 'infinite': NumPy gives inf (e.g. M = J/K' with K' = 0 at e = 1, mu = 0), the
C++ code a huge finite number (K'M/max(K', VSMALL))."""


@dataclass
class QuantityResult:
    name: str
    n: int
    max_abs: float
    max_rel: float          # max |c - r|/|r| over r != 0
    max_err: float          # max |c - r|/scale: what the tolerance is applied to
    tol: float
    passed: bool
    worst: int              # index of the worst point (by max_err)
    reason: str
    source: str
    missing: bool = False
    alt_max_err: float | None = None   # against the documented departure, if any
    alt_note: str = ""


def _errors(c: np.ndarray, ref: Reference) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r = ref.value
    both_inf = (np.isinf(r) & (np.abs(c) >= INF_LIKE)) | (np.isnan(r) & np.isnan(c))
    with np.errstate(invalid="ignore", over="ignore"):
        diff = np.abs(c - r)
    diff = np.where(both_inf | (c == r), 0.0, diff)
    diff = np.where(np.isnan(diff), np.inf, diff)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(diff == 0, 0.0, diff / np.abs(r))
        err = np.where(diff == 0, 0.0, diff / ref.scale)
    rel = np.where(np.isnan(rel), np.inf, rel)
    err = np.where(np.isnan(err), np.inf, err)
    return diff, rel, err


def compare(cpp: dict[str, np.ndarray], refs: dict[str, Reference]) -> tuple[list[QuantityResult], dict[str, np.ndarray]]:
    """Compare every reference with the C++ column of the same name.

    Returns the per-quantity results and the per-point error arrays (for the picture).
    A reference without a C++ column fails (the application did not evaluate it).
    """
    results, errs = [], {}
    for name, ref in refs.items():
        if name not in cpp:
            results.append(QuantityResult(name, ref.value.size, np.inf, np.inf, np.inf, ref.tol,
                                          False, -1, ref.reason, ref.source, missing=True))
            continue
        diff, rel, err = _errors(cpp[name], ref)
        finite_r = np.isfinite(ref.value) & (ref.value != 0)
        max_rel = float(np.max(rel[finite_r])) if np.any(finite_r) else 0.0
        worst = int(np.argmax(err)) if err.size else -1
        max_err = float(err[worst]) if err.size else 0.0
        passed = bool(np.all(err <= ref.tol))
        alt_err = None
        if ref.alt is not None:
            _, _, aerr = _errors(cpp[name], ref.alt)
            alt_err = float(np.max(aerr)) if aerr.size else 0.0
            if not passed:
                passed = bool(np.all(aerr <= ref.alt.tol))
        results.append(QuantityResult(name, ref.value.size, float(np.max(diff)) if diff.size else 0.0,
                                      max_rel, max_err, ref.tol, passed, worst, ref.reason,
                                      ref.source, alt_max_err=alt_err, alt_note=ref.alt_note))
        errs[name] = err
    return results, errs


def _fmt(x: float) -> str:
    if x == 0:
        return "0"
    if not np.isfinite(x):
        return "inf"
    return f"{x:.2e}"


def format_table(title: str, results: list[QuantityResult], tags: np.ndarray | None = None,
                 phi: np.ndarray | None = None) -> str:
    w = max([len(r.name) for r in results] + [8])
    lines = [title, f"{'quantity':<{w}}  {'n':>6}  {'max abs':>9}  {'max rel':>9}  "
             f"{'max err':>9}  {'tol':>7}  result  worst point"]
    for r in results:
        where = ""
        if r.missing:
            where = "not written by the C++ application"
        elif r.worst >= 0 and r.max_err > 0 and tags is not None:
            where = f"{tags[r.worst]}" + (f", phi = {phi[r.worst]:.9g}" if phi is not None else "")
        verdict = "pass" if r.passed else "FAIL"
        if r.passed and r.alt_max_err is not None and r.max_err > r.tol:
            verdict = "DEPART"
            where += f"; as implemented in v1912 (err {_fmt(r.alt_max_err)}): {r.alt_note}"
        lines.append(f"{r.name:<{w}}  {r.n:>6}  {_fmt(r.max_abs):>9}  {_fmt(r.max_rel):>9}  "
                     f"{_fmt(r.max_err):>9}  {_fmt(r.tol):>7}  {verdict:<6}  {where}")
    nfail = sum(not r.passed for r in results)
    ndep = sum(r.passed and r.alt_max_err is not None and r.max_err > r.tol for r in results)
    lines.append(f"{len(results) - nfail} of {len(results)} quantities within tolerance"
                 + (f" ({ndep} of them only as the documented OpenFOAM departure, DEPART)"
                    if ndep else "")
                 + ("" if nfail == 0 else f"; {nfail} FAILED"))
    return "\n".join(lines)


def plot_errors(path: Path, phi: np.ndarray, errs: dict[str, np.ndarray], title: str,
                floor: float = 1e-18) -> Path:
    """PNG of the error (|C++ − NumPy|/scale) of every quantity over φ: at each φ of
    the point set the largest error over all other state variables (an envelope)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    names = [n for n in errs if not n.startswith("in.")]
    uphi, inv = np.unique(np.asarray(phi), return_inverse=True)
    fig, ax = plt.subplots(figsize=(11, 5.5))
    cmap = plt.get_cmap("tab20")
    markers = "o^sv<>Dph*"
    for i, n in enumerate(names):
        e = np.where(np.isfinite(errs[n]), errs[n], 1.0)
        env = np.full(uphi.size, 0.0)
        np.maximum.at(env, inv, e)
        env = np.maximum(env, floor)
        ax.semilogy(uphi, env, marker=markers[(i // 20) % len(markers)], ms=3, lw=0.6,
                    color=cmap(i % 20), label=n.split(".", 1)[-1])
    ax.axhline(1e-12, color="k", lw=0.8, ls="--", label="1e-12")
    ax.set_xlabel("volume fraction φ")
    ax.set_ylabel("max |C++ − NumPy| / scale at each φ  (0 plotted at 1e-18)")
    ax.set_ylim(floor / 2, 1.0)
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=5.5, ncol=2, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)
    return path


def write_json(path: Path, data: dict) -> None:
    def conv(o):
        if isinstance(o, QuantityResult):
            d = asdict(o)
            for k in ("max_abs", "max_rel", "max_err", "tol"):
                d[k] = d[k] if np.isfinite(d[k]) else None
            return d
        raise TypeError(type(o))
    atomic_write_text(path, json.dumps(data, indent=1, default=conv) + "\n")
