"""Bed physics of the fluidised-bed tutorials: pressure drop, bed weight, bed height,
time averages and their errors, the phase-pressure force.

Definitions (see also tutorials/*/README.md):

* pressure drop Δp = ⟨p⟩inlet − ⟨p⟩outlet − ρgas g L (area averages; the gas
  hydrostatic head over the column height L is removed so that Δp is the part that
  supports the bed): :func:`gas_head`, :func:`pressure_drop`;
* bed weight per area W = ms g (1 − ρgas/ρs)/A, ms = ρs ∫ αs dV (the buoyancy of the
  solids in the gas removed), A = inlet area: :func:`bed_weight_per_area`;
* bed height = the lowest height above which the horizontally averaged solids
  fraction stays below half its initial packed value (0.55/2); expansion = height /
  initial height;
* "fluidised" averages are taken over t ≥ ``t_start`` (default: the later half of
  the run);
* the standard error of the time-averaged Δp/W is estimated by block averaging
  (mkt.dem.stats.blocking); a slugging bed needs many seconds for it to fall to 1 %;
  :func:`pooled_dp_over_weight` pools the average with independent runs of the same
  bed (e.g. a second run resumed from a written time of the first: the flow is
  chaotic, and the 8-digit rounding of the restart fields is enough for the two to
  part within a few seconds — measured in tutorials/fluidisedBed/README.md; discard
  that part with its start time);
* phase-pressure force F: the upward force per area of the solvers' −pPrime ∇α term
  on the solids (:func:`phase_pressure_force`, when the run writes ``pPrime``), from
  the written snapshots; reported beside Δp as a diagnostic (the other terms of the
  mixture momentum balance — solids stress on the inlet face, acceleration — are not
  measured);
* Θ-gradient force F_T: the upward force per area of −ρs H ∇Θ, the part of the kinetic
  pressure's gradient that pPrime ∇α leaves out (:func:`theta_gradient_force`, from the
  written ``ps`` and Θ); the solids feel it only with ``ThetaPressureGradient on``;
* state diagnostics: the largest α over every corrector of every time step, from the
  solver log and the logs of a resumed run's earlier segments
  (:func:`alpha_max_every_step_resumed`; the written fields miss excursions between
  writes), the frictional viscosity below the frictional onset alphaMinFriction
  (:func:`friction_below_onset`, from the written ``nuFric``) and the hottest written
  cell with its local state (:func:`theta_peak`).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np

from .. import foam
from ..foam import load_series

G = 9.81
"""Gravity [m/s²] of the bed tutorials (constant/g)."""
R_GAS = 8.314462618
"""Molar gas constant [J/(mol K)]."""
HEIGHT_THRESHOLD = 0.5 * 0.55
"""Bed surface: row-averaged solids fraction of half the initial packed value 0.55."""
MIN_SERIES = 16
"""Fewest values of a series whose time-average error is estimated (block averaging)."""


# =============================================================================
# the Δp/W arithmetic (pure functions)
# =============================================================================

def gas_head(rho_g: float, length: float, g: float = G) -> float:
    """Hydrostatic head of the gas over the column, ρgas g L [Pa]."""
    return rho_g * g * length


def pressure_drop_series(p_in: np.ndarray, p_out: np.ndarray, rho_g: float, length: float,
                         g: float = G) -> np.ndarray:
    """Δp = ⟨p⟩inlet − ⟨p⟩outlet − ρgas g L [Pa]: the part of the pressure difference
    that supports the bed."""
    return np.asarray(p_in, dtype=float) - np.asarray(p_out, dtype=float) - gas_head(rho_g, length, g)


def bed_weight_per_area(solids_volume: float, rho_s: float, rho_g: float, area: float,
                        g: float = G) -> float:
    """W = ρs Vs g (1 − ρgas/ρs) / A [Pa]: the weight of the solids less their buoyancy
    in the gas, per inlet area."""
    if not area > 0:
        raise ValueError(f"inlet area = {area} m2 must be > 0")
    return float(rho_s * solids_volume * g * (1.0 - rho_g / rho_s) / area)


def ideal_gas_density(p: float, mol_weight: float, T: float) -> float:
    """ρ = p M / (R T) [kg/m³], M in kg/kmol (g/mol) as OpenFOAM's ``molWeight``."""
    return p * mol_weight * 1e-3 / (R_GAS * T)


# =============================================================================
# reading a bed run
# =============================================================================

def _gas_density(run: Path, p: float) -> float:
    """Ideal-gas density of the continuous phase at pressure p (from its thermo file)."""
    from foamlib import FoamFieldFile, FoamFile

    thermo = FoamFile(run / "constant" / "thermophysicalProperties.air")
    mw = float(thermo["mixture"]["specie"]["molWeight"])
    T = float(np.mean(FoamFieldFile(run / "0" / "T.air").internal_field))
    return ideal_gas_density(p, mw, T)


def _solids_density(run: Path) -> float:
    from foamlib import FoamFile

    thermo = FoamFile(run / "constant" / "thermophysicalProperties.particles")
    return float(thermo["mixture"]["equationOfState"]["rho"])


def _snapshots(run: Path) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """Cell centres and alpha.particles at every written time (reconstructed)."""
    from foamlib import FoamCase

    foam.export_openfoam_env()
    case = FoamCase(run)
    times = [case[i] for i in range(len(case))]
    times = [t for t in times if (t.path / "alpha.particles").exists()]
    centres = np.asarray(times[0].cell_centers().internal_field)
    alphas = [np.asarray(t["alpha.particles"].internal_field, dtype=float) for t in times]
    return np.array([t.time for t in times]), centres, alphas


def _row_profile(centres: np.ndarray, alpha: np.ndarray, axis: int = 1):
    """Horizontally averaged alpha against the coordinate ``axis`` (structured mesh)."""
    y = np.round(centres[:, axis], 10)
    ys, inv = np.unique(y, return_inverse=True)
    prof = np.bincount(inv, weights=alpha) / np.bincount(inv)
    return ys, prof


def bed_height(centres: np.ndarray, alpha: np.ndarray, threshold: float) -> float:
    """Lowest height above which the row-averaged solids fraction stays below threshold."""
    ys, prof = _row_profile(centres, alpha)
    above = prof >= threshold
    if not np.any(above):
        return 0.0
    i = int(np.max(np.nonzero(above)[0]))
    if i + 1 >= len(ys):
        return float(ys[-1])
    # linear interpolation of the crossing between rows i and i+1
    p0, p1 = prof[i], prof[i + 1]
    w = (p0 - threshold) / (p0 - p1) if p0 != p1 else 0.0
    return float(ys[i] + w * (ys[i + 1] - ys[i]))


def time_averaged_alpha(run: Path, times: np.ndarray, alphas: list[np.ndarray],
                        t_start: float) -> tuple[np.ndarray, str]:
    """Time-averaged solids fraction: the solver's every-step fieldAverage
    (alpha.particlesMean at the latest time, averaged from its timeStart) when the
    run has one, else the mean of the written snapshots with t ≥ t_start."""
    from foamlib import FoamFieldFile, FoamFile

    latest = foam.time_dirs(run)[-1]
    mean_file = latest / "alpha.particlesMean"
    if mean_file.exists():
        try:
            ts = float(FoamFile(run / "system" / "controlDict")["functions"]["fieldAverage1"]["timeStart"])
        except (KeyError, TypeError):
            ts = 0.0
        if ts < float(latest.name):
            field = np.asarray(FoamFieldFile(mean_file).internal_field, dtype=float)
            return field, f"fieldAverage every step, {ts:g} s ≤ t ≤ {float(latest.name):g} s"
    sel = [a for tt, a in zip(times, alphas) if tt >= t_start]
    if not sel:
        sel = alphas[-1:]
    return np.mean(sel, axis=0), f"{len(sel)} snapshots, t ≥ {t_start:g} s"


def _geometry(run: Path) -> tuple[float, float]:
    """Column length (y extent) and inlet area (x × z extent) from blockMeshDict."""
    from foamlib import FoamFile

    bm = FoamFile(run / "system" / "blockMeshDict")
    verts = np.asarray(bm["vertices"], dtype=float) * float(bm.get("scale", 1) or 1)
    ext = verts.max(axis=0) - verts.min(axis=0)
    return float(ext[1]), float(ext[0] * ext[2])


def pressure_drop(run: Path) -> tuple[np.ndarray, np.ndarray, float]:
    """(t, Δp, ρgas): inlet minus outlet area-averaged p minus the gas head ρgas g L."""
    t_in, p_in = load_series(run, "inletPressure")
    t_out, p_out = load_series(run, "outletPressure")
    n = min(len(t_in), len(t_out))
    length, _area = _geometry(run)
    rho_g = _gas_density(run, float(np.mean(p_out[:n])))
    return t_in[:n], pressure_drop_series(p_in[:n], p_out[:n], rho_g, length), rho_g


# The names under which the solvers interpolate the phase-pressure diffusivity of the
# ChialvoSundaresan model to the faces (twoPhaseEulerFoam pU/pEqn.H; the reacting
# family's MomentumTransferPhaseSystem), to find the scheme fvSchemes gives them.
PPRIME_INTERPOLATION_NAMES = (
    "interpolate((rAU.particles*(turbulentDispersionModel:D+pPrime.particles)))",
    "interpolate((rAU.particles*pPrime.particles))",
    "interpolate(pPrime.particles)",
)


def pprime_interpolation(run: Path) -> str:
    """The interpolation scheme of the phase-pressure diffusivity in ``system/fvSchemes``:
    the first ``interpolationSchemes`` key (a regular expression, as OpenFOAM reads it)
    that matches one of PPRIME_INTERPOLATION_NAMES, else ``default``."""
    from foamlib import FoamFile

    schemes = FoamFile(run / "system" / "fvSchemes")["interpolationSchemes"]
    for key, value in schemes.items():
        if key == "default":
            continue
        pattern = key.strip('"')
        if any(re.fullmatch(pattern, n) or n == pattern for n in PPRIME_INTERPOLATION_NAMES):
            return _scheme_name(value)
    return _scheme_name(schemes["default"])


def _scheme_name(value: Any) -> str:
    """The scheme's name of an interpolationSchemes entry: its first word (foamlib gives
    an entry with arguments, e.g. ``phasePressureSecant particles``, as a tuple)."""
    if isinstance(value, (tuple, list)):
        value = value[0]
    return str(value).split()[0]


def phase_pressure_force(run: Path, centres: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(t, F): the upward force per bed area of the solvers' phase-pressure term.

    twoPhaseEulerFoam and reactingTwoPhaseEulerFoam apply the particle pressure as the
    face flux interpolate(rAU pPrime) snGrad(α) (pU/pEqn.H): a force −pPrime ∇α on the
    solids, not −∇p. Summed over a column of the structured mesh it is
    F = Σ_interior horizontal faces pPrime_f (α_below − α_above) (pPrime_f interpolated
    as fvSchemes says: the average of the two cells for ``linear``, the smaller one for
    ``localMin``; no contribution from the inlet and outlet faces, where α is
    zero-gradient), averaged over the columns. Read at the written times that hold
    ``pPrime.particles`` (``writeDiagnostics on`` in the ChialvoSundaresan RAS model).
    For any other scheme (e.g. the plug-in's ``phasePressureSecant``) F is the column
    integral Σ f_y Δy of the written force field ``phasePressureForce.particles`` (the
    solvers' face force reconstructed to the cells, docs/cpp.md; its volume integral is
    the total force), where the run writes it; empty arrays otherwise. In the time-averaged
    mixture momentum balance of a bed, W = Δp + F + (the solids stress on the inlet
    face and the wall shear, not computed here). Not
    meaningful where α exceeds φc: pPrime of the regularised branch is ~1e7 Pa and
    more, and the written digits of α do not resolve the differences it multiplies.
    """
    scheme = pprime_interpolation(run)
    grid = _column_grid(centres)
    if grid is None:
        return np.array([]), np.array([])          # not a structured 2D mesh
    shape, ix, iy, dy = grid
    ts, fs = [], []
    for p in foam.time_dirs(run):
        if scheme not in ("linear", "localMin"):
            ff = p / "phasePressureForce.particles"
            if dy is None or not ff.exists():
                continue
            grid_f = np.zeros(shape)
            grid_f[iy, ix] = foam.read_field(ff, len(centres))[:, 1]
            ts.append(float(p.name))
            fs.append(float(np.mean(np.sum(grid_f, axis=0)) * dy))
            continue
        fp, fa = p / "pPrime.particles", p / "alpha.particles"
        if not (fp.exists() and fa.exists()):
            continue
        grid_p = np.zeros(shape)
        grid_a = np.zeros(shape)
        grid_p[iy, ix] = foam.read_field(fp, len(centres))
        grid_a[iy, ix] = foam.read_field(fa, len(centres))
        if scheme == "linear":
            pf = 0.5 * (grid_p[1:] + grid_p[:-1])   # uniform mesh: weights 1/2
        else:
            pf = np.minimum(grid_p[1:], grid_p[:-1])
        ts.append(float(p.name))
        fs.append(float(np.mean(np.sum(pf * (grid_a[:-1] - grid_a[1:]), axis=0))))
    return np.array(ts), np.array(fs)


def _column_grid(centres: np.ndarray) -> tuple[tuple[int, int], np.ndarray, np.ndarray,
                                                float | None] | None:
    """(shape (rows, columns), column and row index of each cell, the row spacing Δy
    where the rows are uniformly spaced, else None) of a structured 2-D mesh; None for
    any other mesh."""
    xs, ix = np.unique(np.round(centres[:, 0], 10), return_inverse=True)
    ys, iy = np.unique(np.round(centres[:, 1], 10), return_inverse=True)
    if len(xs) * len(ys) != len(centres):
        return None
    gaps = np.diff(ys)
    dy = (float(np.mean(gaps)) if gaps.size and np.allclose(gaps, gaps[0], rtol=1e-6, atol=0)
          else None)
    return (len(ys), len(xs)), ix, iy, dy


def theta_gradient_force(run: Path, centres: np.ndarray,
                         thetas: dict[str, np.ndarray] | None = None
                         ) -> tuple[np.ndarray, np.ndarray]:
    """(t, F_T): the upward force per bed area of −ρs H ∇Θ on the solids, at the written
    times that hold ``ps.particles`` and ``Theta.particles`` (``writeDiagnostics on``).

    The kinetic pressure p = ρs H Θ (Eq. 1) has the gradient pPrime ∇α + ρs H ∇Θ (at the
    cell's γ̇); the solvers apply only the first, and ``ThetaPressureGradient on`` adds
    the second as a cell force (docs/cpp.md). F_T = −Σ_rows (ps/Θ) (Θ_above face −
    Θ_below face), per column and averaged over the columns, with the face values the
    mean of the two cells and the end faces the end cell's (zero gradient, as Θ at the
    inlet and outlet; OpenFOAM's Gauss linear gradient on a uniform mesh). ps/Θ is ρs H
    where Θ > 0 (ps is the kinetic pressure), 0 elsewhere. A uniform mesh in the
    vertical only; empty arrays otherwise. Where Θ grows upward F_T < 0: it pulls the
    solids down, and without it the solvers' F carries that much more of the weight.
    ``thetas``: Θ by time-folder name (:func:`_theta_scan`'s) when the caller has read it."""
    grid = _column_grid(centres)
    if grid is None or grid[3] is None:
        return np.array([]), np.array([])
    shape, ix, iy, _dy = grid
    ts, fs = [], []
    for p in foam.time_dirs(run):
        fp, ft = p / "ps.particles", p / "Theta.particles"
        if not (fp.exists() and ft.exists()):
            continue
        ps, th = np.zeros(shape), np.zeros(shape)
        ps[iy, ix] = foam.read_field(fp, len(centres))
        th[iy, ix] = (thetas[p.name] if thetas is not None and p.name in thetas
                      else foam.read_field(ft, len(centres)))
        rho_h = np.divide(ps, th, out=np.zeros(shape), where=th > 0)
        faces = np.vstack([th[:1], 0.5 * (th[1:] + th[:-1]), th[-1:]])
        ts.append(float(p.name))
        fs.append(float(-np.mean(np.sum(rho_h * np.diff(faces, axis=0), axis=0))))
    return np.array(ts), np.array(fs)


def _particle_coeffs(run: Path) -> dict[str, Any]:
    """The ``<RASModel>Coeffs`` of the particle phase's RAS model (empty when the case has
    no constant/turbulenceProperties.particles or no such entry)."""
    from foamlib import FoamFile

    f = run / "constant" / "turbulenceProperties.particles"
    if not f.exists():
        return {}
    ras = FoamFile(f).get("RAS", {})
    return ras.get(f"{ras.get('RASModel')}Coeffs", {})


def theta_pressure_gradient_on(run: Path) -> bool:
    """Whether the particle phase's ChialvoSundaresan model applies ρs H ∇Θ
    (``ThetaPressureGradient`` in its coefficients; off when absent)."""
    value = _particle_coeffs(run).get("ThetaPressureGradient", False)
    return str(value).lower() in ("on", "yes", "true", "1")


def _solids_mass_and_weight(run: Path, rho_g: float) -> tuple[np.ndarray, float]:
    """(solids mass series [kg], bed weight per area W [Pa] from the initial mass)."""
    _length, area = _geometry(run)
    _tv, vs = load_series(run, "solidsVolume")
    rho_s = _solids_density(run)
    return rho_s * vs, bed_weight_per_area(float(vs[0]), rho_s, rho_g, area)


def pooled_time_average(chains: list[np.ndarray]) -> dict[str, Any]:
    """Time average of one quantity over independent runs ("chains") of the same case.

    Each chain is a series sampled at the same constant interval. The pooled mean is
    the sample-weighted mean Σ nᵢ x̄ᵢ / N; as the chains are independent, its standard
    error is √(Σ (nᵢ/N)² sᵢ²), sᵢ the block-averaging error of chain i. Also returns
    each chain's (n, mean, standard error) and, for two or more chains, the largest
    |x̄ᵢ − pooled mean| in units of its own standard error (consistency of the chains).

    A block-averaging error from a few blocks is itself uncertain (±1/√(2(k−1)) for k
    blocks), so a second estimate is returned: batch means pooled over the chains
    (batches of 2^(L−1), 2^L, 2^(L+1) values, L the blocking level of the longest
    chain; sizes with at least 8 batches in all), SE = std(batch means)/√K. Batches
    too short for the correlation time bias it low for a positively correlated
    series and high for an oscillating one (a slugging bed's Δp: neighbouring 0.5 s
    batch means correlate at −0.6), so ``standard_error_max``, the largest of all
    these estimates, is the one to test a tolerance with.
    """
    from ..dem.stats import blocking

    if not chains:
        raise ValueError("pooled_time_average: no chains")
    xs = [np.asarray(x, dtype=float) for x in chains]
    for i, x in enumerate(xs):
        if x.ndim != 1 or len(x) < MIN_SERIES:
            raise ValueError(f"pooled_time_average: chain {i} has {x.size} values, "
                             f"needs >= {MIN_SERIES}")
    blocks = [blocking(x) for x in xs]
    n = np.array([len(x) for x in xs], dtype=float)
    m = np.array([b.mean for b in blocks])
    se = np.array([b.sem for b in blocks])
    w = n / n.sum()
    mean = float(w @ m)
    out: dict[str, Any] = {
        "mean": mean, "standard_error": float(np.sqrt(w**2 @ se**2)),
        "chains": [{"samples": len(x), "mean": b.mean, "standard_error": b.sem}
                   for x, b in zip(xs, blocks)]}
    if len(xs) > 1:
        out["max_chain_deviation_in_standard_errors"] = float(np.max(np.abs(m - mean) / se))
    level = blocks[int(np.argmax(n))].level
    batch_se = {}
    for size in (2 ** max(level - 1, 0), 2 ** level, 2 ** (level + 1)):
        z = [x[len(x) % size:].reshape(-1, size).mean(axis=1) for x in xs if len(x) >= size]
        z = np.concatenate(z) if z else np.array([])
        if len(z) >= 8:
            batch_se[int(size)] = float(np.std(z, ddof=1) / math.sqrt(len(z)))
    out["batch_means_standard_errors"] = batch_se
    out["standard_error_max"] = max([out["standard_error"], *batch_se.values()])
    return out


def dp_over_weight(run: Path, t_start: float) -> tuple[np.ndarray, np.ndarray]:
    """(t, Δp/W) of a bed run for t ≥ t_start; ValueError if fewer than MIN_SERIES samples."""
    t, dp, rho_g = pressure_drop(Path(run))
    _mass, weight = _solids_mass_and_weight(Path(run), rho_g)
    sel = t >= t_start
    if np.count_nonzero(sel) < MIN_SERIES:
        raise ValueError(f"run {str(run)!r}: fewer than {MIN_SERIES} pressure-drop samples after "
                         f"t = {t_start:g} s (it ends at {t[-1]:g} s)")
    return t[sel], dp[sel] / weight


def pooled_dp_over_weight(chains: list[tuple[Path, float]]
                          ) -> tuple[dict[str, Any], list[tuple[np.ndarray, np.ndarray]]]:
    """Pooled time average of Δp/W over independent runs of one bed, each as
    (run folder, start of its average [s]); see pooled_time_average. Returns the
    pooled result and each run's (t, Δp/W) series (for the figure of
    mkt.cases.bed_report.pooled_figure)."""
    series = [dp_over_weight(run, t_start) for run, t_start in chains]
    out = pooled_time_average([x for _t, x in series])
    for c, (run, t_start), (t, _x) in zip(out["chains"], chains, series):
        c.update(run=str(run), t_start=float(t_start), t_end=float(t[-1]))
    return out, series


def _standard_error(x: np.ndarray) -> float:
    """Standard error of the time average of a correlated series (block averaging,
    mkt.dem.stats.blocking: the same method as the DEM statistics); NaN if too short."""
    from ..dem.stats import blocking

    if len(x) < MIN_SERIES:
        return math.nan
    return blocking(np.asarray(x, dtype=float)).sem


_ALPHA_LINE = re.compile(r"^alpha\.particles volume fraction = \S+\s+Min\([^)]*\) = \S+"
                         r"\s+Max\([^)]*\) = (\S+)")


def alpha_max_every_step(log: Path) -> dict[str, float] | None:
    """The largest solids fraction the two-phase solvers report over every PIMPLE
    corrector of every time step (their log's ``alpha.particles volume fraction = …
    Max(…) = …`` line) and the time step it was in; None if the log has no such line
    (reactingMultiphaseEulerFoam prints per-phase fractions only). The log is read
    line by line: a 40 s run at Δt = 1e-4 s writes ~10⁷ lines."""
    best, t_best, t = -math.inf, math.nan, math.nan
    with open(log, errors="replace") as f:
        for line in f:
            if line.startswith("Time = "):
                try:
                    t = float(line[7:])
                except ValueError:
                    pass
            elif line.startswith("alpha.particles volume fraction"):
                m = _ALPHA_LINE.match(line)
                if m and float(m.group(1)) > best:
                    best, t_best = float(m.group(1)), t
    return None if best == -math.inf else {"max_alpha": best, "t": t_best}


def alpha_max_every_step_resumed(log: Path) -> dict[str, float] | None:
    """:func:`alpha_max_every_step` over the solver log and the earlier segments' logs
    that the tutorials' Allrun keeps when a run is resumed (``log.<solver>.<epoch>``),
    so that a resumed run's largest α is that of the whole run. A segment interrupted
    after its last write also counts the steps the resumed run then repeats."""
    segments = [log, *sorted(log.parent.glob(log.name + ".*"))]
    found = [r for r in (alpha_max_every_step(f) for f in segments
                         if f.suffix[1:].isdigit() or f == log) if r is not None]
    return max(found, key=lambda r: r["max_alpha"]) if found else None


def _frictional_onset(run: Path) -> float | None:
    """alphaMinFriction of the particle phase's RAS model (None without a frictional
    stress model, or for a case that is not a two-phase bed)."""
    coeffs = _particle_coeffs(run)
    if coeffs.get("frictionalStressModel", "none") == "none" or "alphaMinFriction" not in coeffs:
        return None
    return float(coeffs["alphaMinFriction"])


def friction_below_onset(run: Path, times: np.ndarray,
                         alphas: list[np.ndarray]) -> dict[str, Any] | None:
    """Where the written frictional viscosity ``nuFric.particles`` (writeDiagnostics)
    is non-zero below the onset alphaMinFriction: the number of such cells summed over
    the written times, the largest value there, and the number of cells below the onset
    (so that a zero is seen to mean something). None without the field or a frictional
    model; ``times`` and ``alphas`` are the written α (:func:`_snapshots`). (The written α
    has 8 digits: a cell within 1e-8 of the onset counts as at it.)"""
    onset = _frictional_onset(run)
    if onset is None:
        return None
    alpha_at = dict(zip(times.tolist(), alphas))
    worst, n_cells, n_times, n_below = 0.0, 0, 0, 0
    for p in foam.time_dirs(run):
        a = alpha_at.get(float(p.name))
        if a is None or not (p / "nuFric.particles").exists():
            continue
        nu = foam.read_field(p / "nuFric.particles", a.size)
        below = a < onset - 1e-8
        n_times += 1
        n_below += int(np.count_nonzero(below))
        hit = below & (nu != 0)
        n_cells += int(np.count_nonzero(hit))
        if np.any(hit):
            worst = max(worst, float(np.max(np.abs(nu[hit]))))
    if n_times == 0:
        return None
    return {"alphaMinFriction": onset, "written_times": n_times, "cells_below_onset": n_below,
            "cells_with_friction_below_onset": n_cells, "max_nuFric_below_onset": worst}


def _theta_scan(run: Path, n: int) -> tuple[list[tuple[float, float]], tuple | None,
                                             dict[str, np.ndarray]]:
    """One pass over the written ``Theta.particles``: (min, max) at every written time,
    (time folder, cell, value) of the largest value (None if Θ is not written), and the
    fields by time-folder name (for :func:`theta_gradient_force`)."""
    extremes, best, fields = [], None, {}
    for p in foam.time_dirs(run):
        if (p / "Theta.particles").exists():
            th = fields[p.name] = foam.read_field(p / "Theta.particles", n)
            i = int(np.argmax(th))
            extremes.append((float(np.min(th)), float(th[i])))
            if best is None or th[i] > best[2]:
                best = (p, i, float(th[i]))
    return extremes, best, fields


def theta_peak(run: Path, centres: np.ndarray, scan: tuple | None = None) -> dict[str, Any] | None:
    """The hottest written cell: time, position, Θ and the local state there (α, and
    with writeDiagnostics the shear rate γ̇ [1/s], shear production Jvis and collisional
    dissipation Γ [W/m³], the radial distribution g0); None if Θ is not written.
    ``scan``: the result of :func:`_theta_scan` when the caller has it."""
    n = len(centres)
    best = (scan if scan is not None else _theta_scan(run, n))[1]
    if best is None:
        return None
    p, i, th = best
    out = {"t": float(p.name), "x": float(centres[i, 0]), "y": float(centres[i, 1]),
           "Theta": th}
    for key, field in (("alpha", "alpha.particles"), ("gammaDot", "gammaDot.particles"),
                       ("Jvis", "Jvis.particles"), ("Gamma", "Gamma.particles"),
                       ("g0", "gs0.particles")):
        if (p / field).exists():
            out[key] = float(foam.read_field(p / field, n)[i])
    return out


def bed_summary(run: Path, t_start: float | None = None,
                snapshots: tuple | None = None, drop: tuple | None = None,
                force: tuple | None = None) -> dict[str, Any]:
    """Numbers of a fluidised-bed run (definitions in the module docstring).

    ``snapshots``, ``drop`` and ``force``: the results of _snapshots, pressure_drop and
    phase_pressure_force for this run when the caller has them already."""
    run = Path(run)
    t, dp, rho_g = drop if drop is not None else pressure_drop(run)
    mass, weight = _solids_mass_and_weight(run, rho_g)
    if t_start is None:
        t_start = 0.5 * float(t[-1])
    sel = t >= t_start
    times, centres, alphas = snapshots if snapshots is not None else _snapshots(run)
    heights = np.array([bed_height(centres, a, HEIGHT_THRESHOLD) for a in alphas])
    h0 = heights[0] if heights[0] > 0 else math.nan
    selh = times >= t_start
    out = {
        "run": str(run),
        "t_end": float(t[-1]),
        "t_start_average": float(t_start),
        "bed_weight_per_area_Pa": float(weight),
        "dp_mean_Pa": float(np.mean(dp[sel])),
        "dp_std_Pa": float(np.std(dp[sel])),
        "dp_over_weight": float(np.mean(dp[sel]) / weight),
        "dp_over_weight_standard_error": _standard_error(dp[sel] / weight),
        "gas_density_kg_m3": rho_g,
        "solids_mass_initial_kg": float(mass[0]),
        "solids_mass_relative_drift_max": float(np.max(np.abs(mass / mass[0] - 1.0))),
        "bed_height_initial_m": float(h0),
        "bed_height_mean_m": float(np.mean(heights[selh])) if np.any(selh) else math.nan,
        "bed_expansion_mean": float(np.mean(heights[selh]) / h0) if np.any(selh) else math.nan,
        "snapshots": len(times),
        "min_alpha": float(min(a.min() for a in alphas)),
        "max_alpha": float(max(a.max() for a in alphas)),
        "finite": bool(all(np.all(np.isfinite(a)) for a in alphas)),
    }
    scan = _theta_scan(run, len(centres))
    thetas = scan[0]
    if thetas:
        out["min_Theta"], out["max_Theta"] = min(v[0] for v in thetas), max(v[1] for v in thetas)
        out["finite"] = out["finite"] and all(math.isfinite(v[0]) and math.isfinite(v[1])
                                              for v in thetas)
    tf, force = force if force is not None else phase_pressure_force(run, centres)
    sel_f = tf >= t_start
    if np.count_nonzero(sel_f) >= 2:
        # Δp at the same instants (its series is written every few steps)
        dp_f = np.interp(tf[sel_f], t, dp)
        bal = (dp_f + force[sel_f]) / weight
        out.update({
            "phase_pressure_force_mean_Pa": float(np.mean(force[sel_f])),
            "phase_pressure_force_snapshots": int(np.count_nonzero(sel_f)),
            "dp_at_snapshots_over_weight": float(np.mean(dp_f) / weight),
            "dp_plus_F_over_weight": float(np.mean(bal)),
            # snapshots 1/writeInterval apart, treated as independent: a lower bound
            "dp_plus_F_naive_standard_error": float(np.std(bal, ddof=1) / math.sqrt(len(bal))),
        })
    tt, ftheta = theta_gradient_force(run, centres, scan[2])
    sel_t = tt >= t_start
    if np.count_nonzero(sel_t) >= 2:
        out["theta_gradient_force_mean_Pa"] = float(np.mean(ftheta[sel_t]))
        out["theta_gradient_force_applied"] = theta_pressure_gradient_on(run)
    for key, value in (("theta_peak", theta_peak(run, centres, scan)),
                       ("friction_below_onset", friction_below_onset(run, times, alphas))):
        if value is not None:
            out[key] = value
    logs = sorted(run.glob("log.*Foam"))
    if logs:
        out.update(foam.execution(logs[0]))
        every = alpha_max_every_step_resumed(logs[0])
        if every is not None:
            out["max_alpha_every_step"] = every
    return out


# =============================================================================
