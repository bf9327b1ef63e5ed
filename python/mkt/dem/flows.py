"""Wall-bounded DEM flows: bounded plane shear (Couette) and the inclined chute.

The particles and contacts are the calibration's (docs/dem.md sec. 2: linear
spring-dashpot, kt/kn = 2/7, gamman from e, dt = t_c/20); what differs is the
geometry (``mkt.dem.walls``: rough walls of frozen particles, periodic in x and y).

Units: d = 1 m, rho_s = 1 kg/m^3 and

* Couette: the walls move at -U (bottom) and +U (top) along x, U = gammabar H/2 with
  the mean shear rate gammabar = 2U/H = 1 1/s; time unit 1/gammabar (strain), stress
  unit rho_s (gammabar d)^2, T unit (gammabar d)^2.  kn = kn_star rho_s d^3 gammabar^2.
* chute: g = 1 m/s^2 along (sin theta, 0, -cos theta) (x down the slope, z normal to
  the base), time unit sqrt(d/g), velocity unit sqrt(g d), stress unit rho_s g d.
  kn = kn_star rho_s d^3 (gref sqrt(g/d))^2 with gref = reference_shear_rate (0.3, a
  typical shear rate of a dense chute flow in sqrt(g/d)), i.e. the calibration's
  kn* = 1e6 at that shear rate (kn = 9e4 rho_s g d^2, Silbert et al. 2001 used
  2e5 m g/d = 1.05e5 rho_s g d^2).

So the SI numbers written are the dimensionless ones.  Geometry conventions:

* Couette: H is the distance between the centre planes of the two rough layers
  (z = d and z = d + H); the mean solids fraction phi = N (pi d^3/6)/(Lx Ly H).
* chute: the base's rough layer has its centres at z = d; the depth h is set by the
  particle count, N = h Lx Ly phi_ref/(pi d^3/6) with phi_ref = 0.6 (the measured
  thickness of the layer, where phi falls to half its bulk value, is reported too).

One run ("point") goes in chunks with restart files like the homogeneous-shear runner
(``mkt.dem.runner``, whose pieces it reuses); after every chunk the per-atom dump is
reduced to bin sums (``profile_NNNN.npz``) and the global series is re-analysed.
"""
from __future__ import annotations

import math
import platform
import threading
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import engine as _engine
from .inputs import render
from .params import next_prime, restitution_to_gamman
from .runner import (PointInterrupted, RunFailed, _chunk_files, _cleanup_incomplete,
                     _dangerous_builds, _mkt_version, _now)
from .stats import blocking, ratio_blocking, steady_start
from .store import atomic_write_json, read_json
from .walls import fill, rough_wall, sphere_volume_below, write_flow_data

FLOW_SCHEMA = "mkt.dem.flow/1"
PROGRESS_VERSION = 1
KINDS = ("couette", "chute")
PHI_REF = 0.6            # chute: depth h by particle count at this solids fraction
N_RECORD_COLUMNS = 11    # step, F_bottom(3), F_top(3), ke, vcm(3)
BIN_FIELDS = ("n", "vol", "vx", "vy", "vz", "vxx", "vyy", "vzz", "vxz",
              "sxx", "syy", "szz", "sxz", "z", "zz", "zvx", "zvz")


def _check(name: str, value: Any, ok: bool, valid: str) -> None:
    if not ok:
        raise ValueError(f"{name} = {value!r} is invalid: valid range is {valid}")


def _real(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{name} = {value!r} is invalid: expected a finite number")
    return float(value)


@dataclass(frozen=True)
class FlowCase:
    """One wall-bounded flow.

    kind:  "couette" or "chute"
    e, mu: restitution (0 < e <= 1) and friction (mu >= 0) coefficients
    H:     Couette gap between the rough layers' centre planes [d], 4 <= H <= 200
    phi:   Couette mean solids fraction, 0 < phi <= 0.55
    theta: chute inclination [degrees], 0 < theta < 60
    h:     chute depth by particle count [d], 0 < h <= 200
    """

    kind: str
    e: float
    mu: float
    H: float | None = None
    phi: float | None = None
    theta: float | None = None
    h: float | None = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"kind = {self.kind!r} is invalid: valid values are {KINDS}")
        e, mu = _real("e", self.e), _real("mu", self.mu)
        _check("e", self.e, 0.0 < e <= 1.0, "0 < e <= 1")
        _check("mu", self.mu, mu >= 0.0, "mu >= 0")
        object.__setattr__(self, "e", e)
        object.__setattr__(self, "mu", mu)
        if self.kind == "couette":
            if self.theta is not None or self.h is not None:
                raise ValueError("a couette case takes H and phi, not theta or h")
            H, phi = _real("H", self.H), _real("phi", self.phi)
            _check("H", self.H, 4.0 <= H <= 200.0, "4 <= H <= 200 (particle diameters)")
            _check("phi", self.phi, 0.0 < phi <= 0.55, "0 < phi <= 0.55")
            object.__setattr__(self, "H", H)
            object.__setattr__(self, "phi", phi)
        else:
            if self.H is not None or self.phi is not None:
                raise ValueError("a chute case takes theta and h, not H or phi")
            theta, h = _real("theta", self.theta), _real("h", self.h)
            _check("theta", self.theta, 0.0 < theta < 60.0, "0 < theta < 60 (degrees)")
            _check("h", self.h, 0.0 < h <= 200.0, "0 < h <= 200 (particle diameters)")
            object.__setattr__(self, "theta", theta)
            object.__setattr__(self, "h", h)

    @property
    def key(self) -> str:
        if self.kind == "couette":
            return f"couette_H{self.H:g}_phi{self.phi:.3f}_e{self.e:.3f}_mu{self.mu:.3f}"
        return f"chute_theta{self.theta:05.2f}_h{self.h:g}_e{self.e:.3f}_mu{self.mu:.3f}"

    def to_dict(self) -> dict[str, Any]:
        return {k: v for k, v in asdict(self).items() if v is not None}


@dataclass(frozen=True)
class FlowSettings:
    """How a flow is simulated and when its run stops (times in the case's time unit:
    strain gammabar*t for Couette, t/sqrt(d/g) for the chute).

    lx, ly:          periodic box lengths along x (flow) and y [d]
    kn_star:         kn/(rho_s d^3 gref^2) (gref: Couette 2U/H, chute reference_shear_rate)
    reference_shear_rate: chute gref [sqrt(g/d)]
    kt_over_kn, dt_fraction: as in the calibration (2/7, dt = t_c/20)
    wall_coverage:   areal coverage of the rough layers (walls.rough_layer)
    chunk_time:      time per engine run (analysis and restart between chunks)
    max_time, min_time, min_steady_time: budget, minimum run, minimum averaged time
    target_rel_err:  Couette: relative SE of the wall shear stress; chute: of u_mean
    sample_every, samples_per_record: global records (wall forces, KE, vcm)
    snapshot_time:   time between per-atom snapshots (binned profiles)
    bin_width:       profile bin width [d]
    min_transient_time, mser_batch_time: steady-state detection (stats.steady_start)
    velocity_noise:  initial velocity fluctuation per component [gref d resp. sqrt(g d)]
    stop_speed:      chute: r.m.s. speed below which the layer counts as stopped [sqrt(g d)]
    max_froude:      chute: u_mean/sqrt(g h) above which it counts as accelerating (run ends)
    trend_limit, trend_time: a flow is not steady if u_mean (chute) or the wall shear
                     stress (Couette) changes by more than trend_limit of itself per
                     trend_time (rate from the means of the two halves of the window)
    skin_fraction, thermo_time, ranks: neighbour skin/d, engine log interval, MPI ranks
    """

    lx: float = 10.0
    ly: float = 10.0
    kn_star: float = 1.0e6
    reference_shear_rate: float = 0.3
    kt_over_kn: float = 2.0 / 7.0
    dt_fraction: float = 0.05
    wall_coverage: float = 0.45
    chunk_time: float = 10.0
    max_time: float = 150.0
    min_time: float = 40.0
    min_steady_time: float = 20.0
    target_rel_err: float = 0.03
    sample_every: int = 10
    samples_per_record: int = 10
    snapshot_time: float = 0.5
    bin_width: float = 1.0
    min_transient_time: float = 5.0
    mser_batch_time: float = 1.0
    velocity_noise: float = 0.1
    stop_speed: float = 1.0e-3
    max_froude: float = 5.0
    trend_limit: float = 0.05
    trend_time: float = 100.0
    skin_fraction: float = 0.2
    thermo_time: float = 5.0
    ranks: int = 1

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if f.type in ("int",):
                if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                    raise ValueError(f"{f.name} = {v!r} is invalid: expected an integer >= 1")
            else:
                object.__setattr__(self, f.name, _real(f.name, v))
        _check("lx", self.lx, self.lx >= 3.0, "lx >= 3 (particle diameters)")
        _check("ly", self.ly, self.ly >= 3.0, "ly >= 3 (particle diameters)")
        _check("kn_star", self.kn_star, self.kn_star >= 1e4, "kn_star >= 1e4")
        _check("dt_fraction", self.dt_fraction, 0 < self.dt_fraction <= 0.2,
               "0 < dt_fraction <= 0.2")
        _check("reference_shear_rate", self.reference_shear_rate,
               self.reference_shear_rate > 0, "reference_shear_rate > 0")
        for name in ("chunk_time", "max_time", "snapshot_time", "bin_width",
                     "mser_batch_time", "thermo_time", "stop_speed", "max_froude",
                     "trend_limit", "trend_time", "target_rel_err"):
            _check(name, getattr(self, name), getattr(self, name) > 0, f"{name} > 0")
        _check("min_time", self.min_time, 0 <= self.min_time <= self.max_time,
               "0 <= min_time <= max_time")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "FlowSettings":
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f"unknown run setting(s) {unknown}: valid names are {sorted(names)}")
        return cls(**data)


#: settings that fix the simulated trajectory (a resumed run must use the same ones)
TRAJECTORY_SETTINGS = ("lx", "ly", "kn_star", "reference_shear_rate", "kt_over_kn",
                       "dt_fraction", "wall_coverage", "chunk_time", "sample_every",
                       "samples_per_record", "snapshot_time", "velocity_noise",
                       "skin_fraction")


@dataclass(frozen=True)
class FlowSetup:
    """Derived parameters of one flow [SI, with d = rho_s = 1 and gammabar = 1 or g = 1]."""

    mass: float
    meff: float
    kn: float
    kt: float
    gamman: float
    t_c: float
    dt: float
    n_flow: int
    wall_speed: float          # Couette U (0 for the chute)
    gravity: float             # chute g (0 for Couette)
    z_bins: tuple[float, float, int]   # first edge, last edge, number of bins
    steps_per_record: int
    dump_every: int
    steps_per_chunk: int
    time_per_chunk: float
    thermo_every: int

    @classmethod
    def derive(cls, case: FlowCase, fs: FlowSettings) -> "FlowSetup":
        mass = math.pi / 6.0
        meff = 0.5 * mass
        gref = 1.0 if case.kind == "couette" else fs.reference_shear_rate
        kn = fs.kn_star * gref ** 2
        gamman = restitution_to_gamman(case.e, kn, meff)
        t_c = math.pi / math.sqrt(kn / meff - 0.25 * gamman ** 2)
        dt = fs.dt_fraction * t_c
        spr = fs.sample_every * fs.samples_per_record
        dump_every = spr * max(1, round(fs.snapshot_time / (spr * dt)))
        n_dump = max(1, round(fs.chunk_time / (dump_every * dt)))
        steps = n_dump * dump_every
        if case.kind == "couette":
            n = int(round(case.phi * fs.lx * fs.ly * case.H / mass))
            nb = max(1, int(round((case.H + 2.0) / fs.bin_width)))
            bins = (0.0, nb * fs.bin_width, nb)
            U, g = 0.5 * case.H, 0.0
        else:
            n = int(round(case.h * fs.lx * fs.ly * PHI_REF / mass))
            nb = int(math.ceil((2.0 * case.h + 11.0) / fs.bin_width))
            bins = (0.0, nb * fs.bin_width, nb)
            U, g = 0.0, 1.0
        if n < 1:
            raise ValueError(f"{case.key}: no flowing particle fits (N = {n})")
        return cls(mass=mass, meff=meff, kn=kn, kt=fs.kt_over_kn * kn, gamman=gamman,
                   t_c=t_c, dt=dt, n_flow=n, wall_speed=U, gravity=g, z_bins=bins,
                   steps_per_record=spr, dump_every=dump_every, steps_per_chunk=steps,
                   time_per_chunk=steps * dt,
                   thermo_every=max(1, round(fs.thermo_time / dt)))

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @property
    def edges(self) -> np.ndarray:
        z0, z1, nb = self.z_bins
        return np.linspace(z0, z1, nb + 1)


# ---------------------------------------------------------------------------------------
# initial state and input scripts

def initial_state(case: FlowCase, fs: FlowSettings, su: FlowSetup, seed: int, path: Path
                  ) -> int:
    """Write the LIGGGHTS data file of the initial state; returns the number of atoms."""
    rng = np.random.default_rng(seed)
    lx, ly = fs.lx, fs.ly
    bottom = rough_wall(lx, ly, 1.0, 1.0, +1, fs.wall_coverage, rng)
    if case.kind == "couette":
        H, U = case.H, su.wall_speed
        top = rough_wall(lx, ly, 1.0, 1.0 + H, -1, fs.wall_coverage, rng)
        xf = fill(su.n_flow, lx, ly, 2.0 + 1e-3, H - 1e-3, 1.0, rng)
        vf = rng.normal(0.0, fs.velocity_noise, xf.shape)
        vf -= vf.mean(axis=0)
        vf[:, 0] += U * (2.0 * (xf[:, 2] - (1.0 + 0.5 * H)) / H)
        zlo, zhi = -1.0, H + 3.0
    else:
        top = np.zeros((0, 3))
        zmax = 2.0 + 2.5 * case.h + 5.0
        xf = fill(su.n_flow, lx, ly, 2.0 + 1e-3, zmax, 1.0, rng, lowest=True)
        vf = rng.normal(0.0, fs.velocity_noise, xf.shape)
        vf -= vf.mean(axis=0)
        zlo, zhi = -1.0, float(xf[:, 2].max()) + 2.0
        U = 0.0
    x = np.vstack([xf, bottom, top])
    v = np.vstack([vf, np.tile([-U, 0.0, 0.0], (len(bottom), 1)),
                   np.tile([U, 0.0, 0.0], (len(top), 1))])
    types = np.concatenate([np.ones(len(xf)), np.full(len(bottom), 2), np.full(len(top), 3)])
    write_flow_data(path, x, v, types.astype(int), (0.0, lx, 0.0, ly, zlo, zhi), 1.0, 1.0)
    return len(x)


def _g(x: float) -> str:
    return f"{x:.17g}"


def flow_script(case: FlowCase, fs: FlowSettings, su: FlowSetup, *, chunk_index: int,
                files: dict[str, Path], data_file: str | None = None,
                restart_in: str | None = None) -> str:
    """Input script of one chunk (templates/flow.in)."""
    if (data_file is None) == (restart_in is None):
        raise ValueError("give exactly one of data_file and restart_in")
    zb = "f" if case.kind == "couette" else "fm"
    if data_file is not None:
        state = (f"units           si\natom_style      sphere\natom_modify     map array\n"
                 f"boundary        p p {zb}\nnewton          off\nprocessors      * * *\n"
                 f"read_data       {data_file}")
        pair = render("pair_start.in")
    else:
        state = render("continue.in", restart_in=restart_in, processors="* * *")
        pair = render("pair_continue.in")
    if case.kind == "chute":
        th = math.radians(case.theta)
        grav = (f"fix grav flow gravity {_g(su.gravity)} vector {_g(math.sin(th))} 0 "
                f"{_g(-math.cos(th))}")
        label = f"theta={case.theta:g} h={case.h:g} e={case.e:g} mu={case.mu:g}"
    else:
        grav = "# no gravity"
        label = f"H={case.H:g} phi={case.phi:g} e={case.e:g} mu={case.mu:g} U={su.wall_speed:g}"
    nine = lambda v: " ".join([_g(v)] * 9)  # noqa: E731
    return render(
        "flow.in", kind=case.kind, case_label=label, chunk_index=chunk_index,
        state_commands=state, pair_commands=pair, skin=_g(fs.skin_fraction),
        kn9=nine(su.kn), kt9=nine(su.kt), gamman9=nine(su.gamman), zero9=nine(0.0),
        mu9=nine(case.mu), dt=_g(su.dt), gravity_commands=grav,
        sample_every=fs.sample_every, samples_per_record=fs.samples_per_record,
        steps_per_record=su.steps_per_record, samples_file=files["samples"].name,
        dump_every=su.dump_every, dump_file=files["dump"].name,
        thermo_every=su.thermo_every, nsteps=su.steps_per_chunk,
        restart_out=files["restart"].name)


def _files(wd: Path, k: int) -> dict[str, Path]:
    f = _chunk_files(wd, k)
    f["dump"] = wd / f"dump_{k:04d}.txt"
    f["profile"] = wd / f"profile_{k:04d}.npz"
    return f


# ---------------------------------------------------------------------------------------
# reading the engine's output

def read_flow_records(path: Path) -> np.ndarray:
    """fix ave/time records of templates/flow.in: (n, 11) array."""
    rows = []
    with open(path) as fh:
        for line in fh:
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            parts = line.split()
            if len(parts) != N_RECORD_COLUMNS:
                raise ValueError(f"{path}: malformed record line {line.strip()!r}")
            rows.append([float(p) for p in parts])
    return np.array(rows, dtype=float).reshape(-1, N_RECORD_COLUMNS)


def bin_dump(path: Path, edges: np.ndarray, mass: float, radius: float = 0.5,
             after_step: int = -1) -> tuple[np.ndarray, np.ndarray]:
    """Bin sums of the per-atom snapshots in a dump file.

    Returns (steps, sums) with sums of shape (snapshots, bins, len(BIN_FIELDS)):
    n (particle centres in the bin), vol (sphere volume inside the bin, exact caps),
    sums of v_a, of v_a v_b (xx, yy, zz, xz) and of the per-atom contact stress s_ab
    (pressure x volume, LAMMPS sign), and of z, z^2, z v_x, z v_z (for the mean-velocity
    gradient inside a bin).  Snapshots at steps <= after_step are skipped
    (the first snapshot of a continued chunk repeats the last of the previous one).
    """
    steps, out = [], []
    nb = len(edges) - 1
    with open(path) as fh:
        lines = fh.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            j = i + 4
            while not lines[j].startswith("ITEM: ATOMS"):
                j += 1
            block = lines[j + 1:j + 1 + n]
            i = j + 1 + n
            if step <= after_step:
                continue
            a = np.array([ln.split() for ln in block], dtype=float).reshape(n, 9)
            z, v, s = a[:, 1], a[:, 2:5], a[:, 5:9]
            idx = np.searchsorted(edges, z, side="right") - 1
            ok = (idx >= 0) & (idx < nb)
            res = np.zeros((nb, len(BIN_FIELDS)))
            ii = idx[ok]
            cols = [np.ones(ok.sum()), None, v[ok, 0], v[ok, 1], v[ok, 2],
                    v[ok, 0] ** 2, v[ok, 1] ** 2, v[ok, 2] ** 2, v[ok, 0] * v[ok, 2],
                    s[ok, 0], s[ok, 1], s[ok, 2], s[ok, 3],
                    z[ok], z[ok] ** 2, z[ok] * v[ok, 0], z[ok] * v[ok, 2]]
            for c, col in enumerate(cols):
                if col is not None:
                    res[:, c] = np.bincount(ii, weights=col, minlength=nb)
            below = sphere_volume_below(z[:, None], radius, edges[None, :])
            res[:, 1] = (below[:, 1:] - below[:, :-1]).sum(axis=0)
            steps.append(step)
            out.append(res)
        else:
            i += 1
    return np.array(steps, dtype=np.int64), np.array(out).reshape(-1, nb, len(BIN_FIELDS))


# ---------------------------------------------------------------------------------------
# analysis

@dataclass
class GlobalSeries:
    """Per-record series: time, wall stresses, kinetic energy, centre-of-mass velocity.

    tau_b = F_x(bottom)/A, tau_t = -F_x(top)/A, p_b = -F_z(bottom)/A, p_t = F_z(top)/A
    (forces the flowing particles exert on the frozen walls; A = Lx Ly), ke: kinetic
    energy of the flowing particles per particle, u: vcm along x.
    """

    time: np.ndarray
    tau_b: np.ndarray
    tau_t: np.ndarray
    p_b: np.ndarray
    p_t: np.ndarray
    ke: np.ndarray
    u: np.ndarray
    v: np.ndarray
    w: np.ndarray

    def __len__(self) -> int:
        return len(self.time)


def global_series(records: np.ndarray, fs: FlowSettings, su: FlowSetup) -> GlobalSeries:
    r = np.asarray(records, dtype=float).reshape(-1, N_RECORD_COLUMNS)
    area = fs.lx * fs.ly
    return GlobalSeries(time=r[:, 0] * su.dt, tau_b=r[:, 1] / area, tau_t=-r[:, 4] / area,
                        p_b=-r[:, 3] / area, p_t=r[:, 6] / area, ke=r[:, 7] / su.n_flow,
                        u=r[:, 8], v=r[:, 9], w=r[:, 10])


def _entry(b) -> dict[str, float]:
    rel = abs(b.sem / b.mean) if b.mean != 0 else math.inf
    return {"mean": b.mean, "sem": b.sem, "rel_sem": rel, "blocks": b.n_blocks,
            "reliable": b.reliable}


@dataclass
class Window:
    start: int            # first record of the averaging window
    start_time: float
    settled: bool
    values: dict[str, dict[str, float]]
    reliable: bool


def analyse_window(gs: GlobalSeries, case: FlowCase, fs: FlowSettings) -> Window | None:
    """Steady window (MSER, stats.steady_start) and block-averaged global means.

    MSER runs on the wall shear stress(es) and the kinetic energy (Couette: both walls;
    chute: basal stress, ke and u).  If the series has not settled, the window is its
    last quarter (after min_transient_time) and settled is False.  None while too few
    records.
    """
    n = len(gs)
    if n < 32:
        return None
    rec = (gs.time[-1] - gs.time[0]) / max(n - 1, 1)
    first = int(np.searchsorted(gs.time, gs.time[0] - rec + fs.min_transient_time))
    if n - first < 32:
        return None
    batch = max(1, int(round(fs.mser_batch_time / rec)))
    if case.kind == "couette":
        test = {"tau_b": gs.tau_b[first:], "tau_t": gs.tau_t[first:], "ke": gs.ke[first:]}
    else:
        test = {"tau_b": gs.tau_b[first:], "ke": gs.ke[first:], "u": gs.u[first:]}
    cut, settled = steady_start(test, batch)
    start = first + cut
    if not settled:  # no steady state found: the last quarter, flagged as not settled
        start = max(first, n - (n - first) // 4)
    if n - start < 32:
        return None
    sl = slice(start, None)
    vals, reliable = {}, True
    for name in ("tau_b", "tau_t", "p_b", "p_t", "ke", "u"):
        if case.kind == "chute" and name in ("tau_t", "p_t"):
            continue
        b = blocking(getattr(gs, name)[sl])
        vals[name] = _entry(b)
        if name in ("tau_b", "u", "ke"):
            reliable &= b.reliable
    if case.kind == "couette":
        tau = 0.5 * (gs.tau_b + gs.tau_t)
        vals["tau_wall"] = _entry(blocking(tau[sl]))
        vals["p_wall"] = _entry(blocking(0.5 * (gs.p_b + gs.p_t)[sl]))
        vals["tau_imbalance"] = _entry(blocking((gs.tau_b - gs.tau_t)[sl]))
        vals["eta_wall"] = _entry(ratio_blocking(tau[sl], 0.5 * (gs.p_b + gs.p_t)[sl]))
    else:
        vals["mu_base"] = _entry(ratio_blocking(gs.tau_b[sl], gs.p_b[sl]))
    t0 = gs.time[start - 1] if start > 0 else gs.time[0] - rec
    return Window(start, float(t0), settled, vals, reliable)


def trend(u: np.ndarray, t: np.ndarray, per: float = 1.0) -> tuple[float, float]:
    """Relative rate of change of u over ``per`` time units, and its standard error:
    (mean2 - mean1)/|mean| * per/(t_2 - t_1), the means (errors by blocking) and the
    mean times t_1, t_2 of the two halves of the series."""
    h = len(u) // 2
    if h < 8:
        return math.nan, math.nan
    b1, b2 = blocking(u[:h]), blocking(u[h:])
    m = 0.5 * (b1.mean + b2.mean)
    dt = float(np.mean(t[h:]) - np.mean(t[:h]))
    if m == 0 or dt <= 0:
        return math.nan, math.nan
    f = per / dt / abs(m)
    return (b2.mean - b1.mean) * f, math.hypot(b1.sem, b2.sem) * f


def classify(gs: GlobalSeries, win: Window | None, case: FlowCase, fs: FlowSettings
             ) -> tuple[str, float, float]:
    """State of a run from its global series: (state, relative trend, its SE).

    chute: "stopped" if the r.m.s. speed of the last record is below stop_speed;
    "accelerating" if u_mean/sqrt(g h) exceeds max_froude, or if u_mean grows by more
    than trend_limit of itself per trend_time (and by more than 3 SE) over the
    averaging window;
    "decelerating" likewise for a decrease; otherwise "steady".
    Couette: "steady" or "unsteady" by the same trend test on the wall shear stress.
    Without a significant trend but with no settled MSER window: "not settled".
    """
    if case.kind == "chute":
        speed = math.sqrt(2.0 * gs.ke[-1] / (math.pi / 6.0))
        if speed < fs.stop_speed:
            return "stopped", math.nan, math.nan
        if gs.u[-1] / math.sqrt(case.h) > fs.max_froude:
            return "accelerating", math.nan, math.nan
        series = gs.u
    else:
        series = 0.5 * (gs.tau_b + gs.tau_t)
    start = win.start if win is not None else len(gs) // 2
    r, se = trend(series[start:], gs.time[start:], fs.trend_time)
    if not math.isfinite(r):
        return "transient", r, se
    if abs(r) > fs.trend_limit and abs(r) > 3.0 * se:
        if case.kind == "couette":
            return "unsteady", r, se
        return ("accelerating" if r > 0 else "decelerating"), r, se
    if win is None or not win.settled:
        return "not settled", r, se
    return "steady", r, se


def profiles(steps: np.ndarray, sums: np.ndarray, start_step: int, fs: FlowSettings,
             su: FlowSetup) -> dict[str, Any]:
    """Binned profiles over the snapshots after start_step, with block-averaged errors.

    phi: volume fraction (exact sphere-slab volumes); ux (mean velocity, Favre: sum v /
    count); T = <|v - u(z)|^2>/3 about the bin's time-averaged mean velocity, with u_x
    linear inside the bin (slope dux_dz from the particles of the bin, so the mean shear
    across a bin is not counted as temperature); the stress
    P_ab = [-sum s_ab + m sum (v_a - u_a)(v_b - u_b)] / V_bin (compression positive,
    contact part from compute stress/atom by particle centre, kinetic part about u);
    p = tr P/3, tau = -P_xz, pzz = P_zz, tau_over_p, tau_over_pzz.
    Bins with fewer than 0.05 particle centres per snapshot on average are None.
    """
    sel = steps > start_step
    s = sums[sel]
    k = len(s)
    edges = su.edges
    zc = 0.5 * (edges[1:] + edges[:-1])
    vbin = fs.lx * fs.ly * np.diff(edges)
    out: dict[str, Any] = {"z": zc.round(6).tolist(), "snapshots": int(k),
                           "bin_width": float(np.diff(edges)[0])}
    names = ("phi", "ux", "uy", "uz", "T", "p", "tau", "pzz", "tau_over_p", "tau_over_pzz",
             "p_contact", "tau_contact", "n_mean", "dux_dz")
    res = {q: {"mean": [], "sem": []} for q in names}
    F = {f: i for i, f in enumerate(BIN_FIELDS)}
    for b in range(len(zc)):
        x = s[:, b, :] if k else np.zeros((0, len(BIN_FIELDS)))
        n = x[:, F["n"]] if k else np.zeros(0)
        vals: dict[str, tuple[float, float]] = {}
        if k >= 8:
            bb = blocking(x[:, F["vol"]] / vbin[b])
            vals["phi"] = (bb.mean, bb.sem)
            vals["n_mean"] = (float(n.mean()), 0.0)
        if k >= 8 and n.mean() >= 0.05:
            u = [x[:, F[c]].sum() / n.sum() for c in ("vx", "vy", "vz")]
            for c, q in zip(("vx", "vy", "vz"), ("ux", "uy", "uz")):
                bb = ratio_blocking(x[:, F[c]], n)
                vals[q] = (bb.mean, bb.sem)
            # fluctuation sums about the fixed window mean u
            def fl(a: str, c: str, ua: float, uc: float) -> np.ndarray:
                key = "v" + a + c
                return (x[:, F[key]] - ua * x[:, F["v" + c]] - uc * x[:, F["v" + a]]
                        + ua * uc * n)
            # u_x varies inside the bin: fluctuations are taken about the bin's linear
            # mean profile u_x + g (z - zbar), g = cov(z, v_x)/var(z) over the window
            N, Z = n.sum(), x[:, F["z"]].sum()
            zbar = Z / N
            varz = x[:, F["zz"]].sum() / N - zbar ** 2
            g = ((x[:, F["zvx"]].sum() / N - zbar * u[0]) / varz) if varz > 1e-12 else 0.0
            dz_v = lambda c, uc: (x[:, F["zv" + c]] - zbar * x[:, F["v" + c]]  # noqa: E731
                                  - uc * x[:, F["z"]] + uc * zbar * n)
            dz2 = x[:, F["zz"]] - 2.0 * zbar * x[:, F["z"]] + zbar ** 2 * n
            kxx = fl("x", "x", u[0], u[0]) - 2.0 * g * dz_v("x", u[0]) + g * g * dz2
            kyy = fl("y", "y", u[1], u[1])
            kzz = fl("z", "z", u[2], u[2])
            kxz = fl("x", "z", u[0], u[2]) - g * dz_v("z", u[2])
            vals["dux_dz"] = (float(g), 0.0)
            bb = ratio_blocking(kxx + kyy + kzz, 3.0 * n)
            vals["T"] = (bb.mean, bb.sem)
            m = su.mass
            Pxx = (-x[:, F["sxx"]] + m * kxx) / vbin[b]
            Pyy = (-x[:, F["syy"]] + m * kyy) / vbin[b]
            Pzz = (-x[:, F["szz"]] + m * kzz) / vbin[b]
            Pxz = (-x[:, F["sxz"]] + m * kxz) / vbin[b]
            p = (Pxx + Pyy + Pzz) / 3.0
            pc = -(x[:, F["sxx"]] + x[:, F["syy"]] + x[:, F["szz"]]) / 3.0 / vbin[b]
            for q, arr in (("p", p), ("tau", -Pxz), ("pzz", Pzz), ("p_contact", pc),
                           ("tau_contact", x[:, F["sxz"]] / vbin[b])):
                bb = blocking(arr)
                vals[q] = (bb.mean, bb.sem)
            if abs(p.mean()) > 0:
                bb = ratio_blocking(-Pxz, p)
                vals["tau_over_p"] = (bb.mean, bb.sem)
            if abs(Pzz.mean()) > 0:
                bb = ratio_blocking(-Pxz, Pzz)
                vals["tau_over_pzz"] = (bb.mean, bb.sem)
        for q in names:
            mval, se = vals.get(q, (None, None))
            res[q]["mean"].append(None if mval is None else float(mval))
            res[q]["sem"].append(None if se is None else float(se))
    out.update(res)
    return out


def layer_thickness(prof: dict[str, Any]) -> float | None:
    """Chute: height above the base's rough-layer plane (z = d) where phi falls to half
    of its bulk value (the median of phi over the lower 3/4 of the occupied bins) [d]."""
    z = np.array(prof["z"], dtype=float)
    phi = np.array([np.nan if v is None else v for v in prof["phi"]["mean"]], dtype=float)
    occ = np.nonzero(np.nan_to_num(phi) > 0.02)[0]
    if len(occ) < 4:
        return None
    bulk = float(np.median(phi[occ[: max(1, 3 * len(occ) // 4)]]))
    above = np.nonzero((np.nan_to_num(phi) < 0.5 * bulk) & (z > z[occ[len(occ) // 2]]))[0]
    if not len(above):
        return None
    i = above[0]
    z1, z0, p1, p0 = z[i], z[i - 1], phi[i], phi[i - 1]
    zh = z0 + (0.5 * bulk - p0) * (z1 - z0) / (p1 - p0) if p1 != p0 else z1
    return float(zh - 1.0)


# ---------------------------------------------------------------------------------------
# one run

ProgressCallback = Callable[[str, float, float, str], None]


def _identity(fs: FlowSettings) -> dict[str, Any]:
    d = fs.to_dict()
    return {k: d[k] for k in TRAJECTORY_SETTINGS}


def _load_chunks(wd: Path, done: int, edges: np.ndarray) -> tuple[list[np.ndarray], list[np.ndarray],
                                               list[np.ndarray]]:
    recs, steps, sums = [], [], []
    for k in range(done):
        f = _files(wd, k)
        recs.append(read_flow_records(f["samples"]))
        with np.load(f["profile"]) as z:
            if ("edges" not in z or not np.array_equal(z["edges"], edges)
                    or z["sums"].shape[-1] != len(BIN_FIELDS)):
                raise ValueError(f"{f['profile']}: bins or binned fields differ from the current ones; "
                                 f"delete {wd} to start this case over")
            steps.append(z["steps"])
            sums.append(z["sums"])
    return recs, steps, sums


def _cleanup(wd: Path, done: int) -> None:
    _cleanup_incomplete(wd, done)
    for pat in ("dump_*.txt", "profile_*.npz"):
        for f in wd.glob(pat):
            if int(f.stem.split("_")[1]) >= done:
                f.unlink(missing_ok=True)
    for f in wd.glob("dump_*.txt"):
        f.unlink(missing_ok=True)  # binned into profile_*.npz once the chunk counted
    for f in wd.glob("walls_*.txt"):  # checked; the newest is kept
        if int(f.stem.split("_")[1]) != done - 1:
            f.unlink(missing_ok=True)


def _finished(case: FlowCase, fs: FlowSettings, gs: GlobalSeries, win: Window | None,
              total: float) -> tuple[bool, str]:
    """Whether the run can stop, and why."""
    state, r, se = classify(gs, win, case, fs)
    if case.kind == "chute" and state == "stopped":
        return True, "stopped"
    if case.kind == "chute" and state == "accelerating" and not math.isfinite(r):
        return True, f"accelerating (u_mean/sqrt(g h) > {fs.max_froude:g})"
    if total >= fs.max_time - 0.5 * FlowSetup.derive(case, fs).time_per_chunk - 1e-9:
        return True, "time budget spent"
    if win is None or not win.settled or not win.reliable or state != "steady":
        return False, ""
    averaged = gs.time[-1] - win.start_time
    if total < fs.min_time - 1e-9 or averaged < fs.min_steady_time - 1e-9:
        return False, ""
    q = "tau_wall" if case.kind == "couette" else "u"
    if win.values[q]["rel_sem"] <= fs.target_rel_err:
        return True, "target reached"
    return False, ""


def run_flow(case: FlowCase, fs: FlowSettings, seed: int, workdir: Path, *,
             campaign: str = "", stop: threading.Event | None = None,
             engine: Path | None = None, progress: ProgressCallback | None = None
             ) -> dict[str, Any]:
    """Run (or resume) one flow; returns its result record (status done / failed).

    Raises PointInterrupted if ``stop`` is set first (completed chunks are kept).
    """
    workdir.mkdir(parents=True, exist_ok=True)
    su = FlowSetup.derive(case, fs)
    engine = engine or _engine.find_engine()
    _engine.kill_stale(workdir / "engine.pid")
    prog_file = workdir / "progress.json"
    prog: dict[str, Any] = {}
    if prog_file.exists():
        prog = read_json(prog_file)
        if (prog.get("trajectory") != _identity(fs) or prog.get("seed") != seed
                or prog.get("case") != case.to_dict() or prog.get("version") != PROGRESS_VERSION):
            raise ValueError(f"work directory {workdir} holds a run of {prog.get('case')} with "
                             f"seed {prog.get('seed')} and settings {prog.get('trajectory')}, "
                             f"not the requested ones; delete it to start over")
    if not prog:
        prog = {"version": PROGRESS_VERSION, "case": case.to_dict(), "trajectory": _identity(fs),
                "seed": seed, "chunks_done": 0, "wall_time": 0.0, "dangerous_builds": 0,
                "last_step": 0, "started": _now(), "n_atoms": None}
        atomic_write_json(prog_file, prog)
    _cleanup(workdir, prog["chunks_done"])
    edges = su.edges
    recs, steps, sums = _load_chunks(workdir, prog["chunks_done"], edges)

    def state_now():
        gs = global_series(np.vstack(recs) if recs else np.zeros((0, N_RECORD_COLUMNS)), fs, su)
        return gs, (analyse_window(gs, case, fs) if len(gs) else None)

    gs, win = state_now()
    reason = ""
    try:
        while True:
            total = prog["chunks_done"] * su.time_per_chunk
            if len(gs):
                fin, reason = _finished(case, fs, gs, win, total)
                if fin:
                    break
            if stop is not None and stop.is_set():
                raise PointInterrupted(case.key)
            k = prog["chunks_done"]
            if progress:
                progress(case.key, total, fs.max_time, _progress_msg(case, gs, win))
            f = _files(workdir, k)
            if k == 0:
                prog["n_atoms"] = initial_state(case, fs, su, seed, workdir / "init.data")
                atomic_write_json(prog_file, prog)
                script = flow_script(case, fs, su, chunk_index=k, files=f, data_file="init.data")
            else:
                script = flow_script(case, fs, su, chunk_index=k, files=f,
                                     restart_in=_files(workdir, k - 1)["restart"].name)
            f["in"].write_text(script)
            res = _engine.run_engine(f["in"], workdir, ranks=fs.ranks, engine=engine,
                                     output=f["out"], stop=stop)
            if res.interrupted:
                raise PointInterrupted(case.key)
            if res.returncode != 0:
                raise RunFailed(f"engine exited with code {res.returncode}",
                                _engine.tail(f["out"]))
            rec = _check_flow_chunk(f, su, prog["n_atoms"])
            st, sm = bin_dump(f["dump"], edges, su.mass, after_step=prog["last_step"])
            if len(st) != su.steps_per_chunk // su.dump_every:
                raise RunFailed(f"chunk dump holds {len(st)} snapshots, expected "
                                f"{su.steps_per_chunk // su.dump_every}", _engine.tail(f["out"]))
            np.savez_compressed(f["profile"], steps=st, sums=sm, edges=edges)
            recs.append(rec)
            steps.append(st)
            sums.append(sm)
            prog["chunks_done"] = k + 1
            prog["last_step"] = int(rec[-1, 0])
            prog["wall_time"] += res.wall_time
            prog["dangerous_builds"] += _dangerous_builds(f["out"])
            atomic_write_json(prog_file, prog)
            _cleanup(workdir, prog["chunks_done"])
            gs, win = state_now()
    except RunFailed as exc:
        return _flow_failed(case, fs, su, seed, campaign, engine, prog, str(exc), exc.log_tail)
    return _flow_done(case, fs, su, seed, campaign, engine, prog, gs, win, steps, sums, reason)


def read_wall_dump(path: Path) -> list[np.ndarray]:
    """Snapshots of the wall dump (templates/flow.in): arrays of id type x y z vx vy vz
    omegax omegay omegaz, one per snapshot."""
    snaps, lines = [], Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[i + 1])
            j = i + 2
            while not lines[j].startswith("ITEM: ATOMS"):
                j += 1
            snaps.append(np.array([ln.split() for ln in lines[j + 1:j + 1 + n]],
                                  dtype=float).reshape(n, 11))
            i = j + 1 + n
        else:
            i += 1
    return snaps


def wall_velocity_error(snaps: list[np.ndarray], wall_speed: float) -> float:
    """Largest deviation of a wall particle's velocity from its prescribed value
    (type 2: -U e_x, type 3: +U e_x, no rotation), relative to max(U, 1)."""
    err = 0.0
    for a in snaps:
        target = np.zeros((len(a), 6))
        target[:, 0] = np.where(a[:, 1] == 2, -wall_speed, wall_speed)
        err = max(err, float(np.abs(a[:, 5:11] - target).max(initial=0.0)))
    return err / max(wall_speed, 1.0)


def reanalyse_flow(case: FlowCase, fs: FlowSettings, seed: int, workdir: Path, *,
                   campaign: str = "", previous: dict[str, Any] | None = None
                   ) -> dict[str, Any]:
    """The result of a finished case recomputed from the chunks kept in its workdir
    (no engine run); the stop reason of ``previous`` is kept.  ValueError if the
    workdir holds no run of this case."""
    su = FlowSetup.derive(case, fs)
    pf = workdir / "progress.json"
    if not pf.exists():
        raise ValueError(f"no progress.json in {workdir}: nothing to reanalyse")
    prog = read_json(pf)
    if prog.get("trajectory") != _identity(fs) or prog.get("seed") != seed:
        raise ValueError(f"{workdir} holds a run with other settings or seed")
    recs, steps, sums = _load_chunks(workdir, prog["chunks_done"], su.edges)
    if not recs:
        raise ValueError(f"{workdir}: no completed chunk")
    gs = global_series(np.vstack(recs), fs, su)
    win = analyse_window(gs, case, fs)
    engine = Path((previous or {}).get("metadata", {}).get("engine") or _engine.find_engine())
    reason = (previous or {}).get("stop_reason") or _finished(
        case, fs, gs, win, prog["chunks_done"] * su.time_per_chunk)[1]
    res = _flow_done(case, fs, su, seed, campaign, engine, prog, gs, win, steps, sums, reason)
    if previous and "metadata" in previous:
        res["metadata"]["finished"] = previous["metadata"].get("finished")
        res["metadata"]["reanalysed"] = _now()
    return res


def _check_flow_chunk(f: dict[str, Path], su: FlowSetup, n_atoms: int | None) -> np.ndarray:
    out = f["out"].read_text(errors="replace") if f["out"].exists() else ""
    err = [ln for ln in out.splitlines() if ln.startswith("ERROR")]
    if err:
        raise RunFailed(f"engine error: {err[0]}", _engine.tail(f["out"]))
    for name in ("samples", "restart", "dump"):
        if not f[name].exists():
            raise RunFailed(f"engine finished without its {name} file", _engine.tail(f["out"]))
    rec = read_flow_records(f["samples"])
    expected = su.steps_per_chunk // su.steps_per_record
    if len(rec) != expected:
        raise RunFailed(f"chunk wrote {len(rec)} records, expected {expected}",
                        _engine.tail(f["out"]))
    if not np.all(np.isfinite(rec)):
        raise RunFailed("non-finite values in the sampled wall forces (diverged)",
                        _engine.tail(f["out"]))
    wf = f["in"].parent / f"walls_{int(f['in'].stem.split('_')[1])}.txt"
    if wf.exists():
        err = wall_velocity_error(read_wall_dump(wf), su.wall_speed)
        if err > 1e-9:
            raise RunFailed(f"wall particles changed their velocity (relative error "
                            f"{err:.2e}): walls not frozen", _engine.tail(f["out"]))
    import re
    m = re.findall(r"^\s*\d+\s+(\d+)\s+\S+\s*$", out, flags=re.M)
    if n_atoms is not None and m and int(m[-1]) != n_atoms:
        raise RunFailed(f"atoms lost: {m[-1]} of {n_atoms} left", _engine.tail(f["out"]))
    return rec


def _progress_msg(case: FlowCase, gs: GlobalSeries, win: Window | None) -> str:
    if not len(gs):
        return "starting"
    if case.kind == "couette":
        t = 0.5 * (gs.tau_b[-1] + gs.tau_t[-1])
        msg = f"tau_wall {t:.4g}"
        if win is not None:
            msg += f" avg {win.values['tau_wall']['mean']:.4g} ({100 * win.values['tau_wall']['rel_sem']:.1f}%)"
        return msg
    return f"u_mean {gs.u[-1]:.4g} ke {gs.ke[-1]:.3g} tau/p {gs.tau_b[-1] / max(gs.p_b[-1], 1e-300):.3f}"


def _flow_metadata(case, fs, su, seed, engine, prog) -> dict[str, Any]:
    steps = prog.get("chunks_done", 0) * su.steps_per_chunk
    wall = prog.get("wall_time", 0.0)
    return {
        "engine": str(engine), "engine_version": _engine.engine_version(str(engine)),
        "mkt_version": _mkt_version(), "host": platform.node(),
        "python": platform.python_version(), "numpy": np.__version__,
        "started": prog.get("started"), "finished": _now(), "wall_time_s": round(wall, 2),
        "chunks": prog.get("chunks_done", 0), "steps": steps,
        "N_flow": su.n_flow, "N_atoms": prog.get("n_atoms"),
        "box": {"lx": fs.lx, "ly": fs.ly, "z_bins": list(su.z_bins)},
        "kn": su.kn, "kn_star": fs.kn_star, "dt": su.dt, "dt_over_tc": fs.dt_fraction,
        "particle_steps_per_s": (round((prog.get("n_atoms") or 0) * steps / wall)
                                 if wall > 0 else None),
        "contact": {k: getattr(su, k) for k in ("mass", "meff", "kn", "kt", "gamman", "t_c",
                                                "dt")},
        "setup": su.to_dict(), "seed": seed, "ranks": fs.ranks,
        "dangerous_builds": prog.get("dangerous_builds", 0), "settings": fs.to_dict(),
        "units": ("d = rho_s = 1; Couette: gammabar = 2U/H = 1 (time = strain, stress in "
                  "rho_s (gammabar d)^2); chute: g = 1 (time in sqrt(d/g), stress in "
                  "rho_s g d, velocity in sqrt(g d))"),
    }


def _coarse(gs: GlobalSeries, n_bins: int = 200) -> dict[str, list]:
    n = len(gs)
    per = max(1, n // n_bins)
    m = (n // per) * per
    out = {"time": gs.time[per - 1:m:per].round(4).tolist()}
    for q in ("tau_b", "tau_t", "p_b", "p_t", "ke", "u"):
        out[q] = getattr(gs, q)[:m].reshape(-1, per).mean(axis=1).tolist()
    return out


def _flow_done(case, fs, su, seed, campaign, engine, prog, gs, win, steps, sums,
               reason) -> dict[str, Any]:
    state, r, se = classify(gs, win, case, fs)
    if win is None:  # stopped or run away before a window could be analysed: last 25 %
        start = int(0.75 * len(gs))
        start_time = float(gs.time[start - 1]) if start else 0.0
        vals = {}
        for name in ("tau_b", "p_b", "ke", "u"):
            arr = getattr(gs, name)[start:]
            vals[name] = _entry(blocking(arr)) if len(arr) >= 4 else None
        if case.kind == "chute" and len(gs) - start >= 4:
            vals["mu_base"] = _entry(ratio_blocking(gs.tau_b[start:], gs.p_b[start:]))
        settled = False
    else:
        start, start_time, vals, settled = win.start, win.start_time, win.values, win.settled
    st = np.concatenate(steps) if steps else np.zeros(0, dtype=np.int64)
    sm = np.concatenate(sums) if sums else np.zeros((0, len(su.edges) - 1, len(BIN_FIELDS)))
    start_step = int(round(start_time / su.dt))
    if np.count_nonzero(st > start_step) < 8:  # stopped early: the last snapshots
        start_step = int(st[max(0, len(st) - 8) - 1]) if len(st) > 8 else -1
    prof = profiles(st, sm, start_step, fs, su)
    derived: dict[str, Any] = {}
    if case.kind == "chute":
        th = math.radians(case.theta)
        derived["tan_theta"] = math.tan(th)
        derived["h_count"] = case.h
        derived["thickness"] = layer_thickness(prof)
        u = vals.get("u")
        if u is not None:
            derived["froude"] = u["mean"] / math.sqrt(case.h * math.cos(th))
            derived["froude_sem"] = u["sem"] / math.sqrt(case.h * math.cos(th))
            derived["froude_definition"] = "u_mean / sqrt(g cos(theta) h_count)"
        derived["weight_pressure"] = su.n_flow * su.mass * math.cos(th) / (fs.lx * fs.ly)
        mb = vals.get("mu_base")
        if mb is not None:  # M du/dt = M g sin(theta) - tau_b A and p_b A = M g cos(theta)
            derived["acceleration_from_base"] = math.sin(th) - math.cos(th) * mb["mean"]
            derived["acceleration_from_base_sem"] = math.cos(th) * mb["sem"]
    else:
        derived["wall_speed"] = su.wall_speed
        derived["mean_shear_rate"] = 2.0 * su.wall_speed / case.H
    return {
        "schema": FLOW_SCHEMA, "status": "done", "campaign": campaign, "key": case.key,
        "kind": case.kind, "case": case.to_dict(), "state": state,
        "trend": {"relative": r, "sem": se, "quantity": "u_mean" if case.kind == "chute"
                  else "tau_wall", "limit": fs.trend_limit, "per_time": fs.trend_time,
                  "definition": "relative change per per_time from the means of the two "
                                "halves of the averaging window"},
        "converged": reason == "target reached", "stop_reason": reason,
        "global": vals, "derived": derived, "profiles": prof,
        "steady": {"start_time": start_time, "settled": settled,
                   "averaged_time": float(gs.time[-1] - start_time) if len(gs) else 0.0,
                   "total_time": float(gs.time[-1]) if len(gs) else 0.0,
                   "records": int(len(gs) - start),
                   "method": "MSER (stats.steady_start) on the wall shear stress(es), the "
                             "kinetic energy (and u_mean for the chute); blocking errors"},
        "metadata": _flow_metadata(case, fs, su, seed, engine, prog),
        "series": _coarse(gs),
    }


def _flow_failed(case, fs, su, seed, campaign, engine, prog, message, log_tail) -> dict[str, Any]:
    return {"schema": FLOW_SCHEMA, "status": "failed", "campaign": campaign, "key": case.key,
            "kind": case.kind, "case": case.to_dict(), "error": message, "log_tail": log_tail,
            "metadata": _flow_metadata(case, fs, su, seed, engine, prog)}


def load_flow_results(directory: Path | str, kind: str | None = None, *,
                      include_failed: bool = False) -> list[dict[str, Any]]:
    """The result files (schema mkt.dem.flow/1) in ``directory``, of one kind if given;
    failed runs only if include_failed.  Sorted by key."""
    import json
    out = []
    for f in sorted(Path(directory).glob("*.json")):
        try:
            d = json.loads(f.read_text())
        except (OSError, json.JSONDecodeError):
            continue
        if not isinstance(d, dict) or d.get("schema") != FLOW_SCHEMA:
            continue
        if kind is not None and d.get("kind") != kind:
            continue
        if d.get("status") == "done" or include_failed:
            out.append(d)
    return out


def h_stop_brackets(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """h_stop(theta) bracketed by finished chute runs of one (e, mu): for each theta the
    largest h that stopped and the smallest h that flowed (steady or accelerating).

    Returns rows {e, mu, theta, h_stopped, h_flowing, h_stop, h_stop_halfwidth}
    (h_stop the midpoint where both exist, else None).
    """
    rows: dict[tuple, dict[str, Any]] = {}
    for d in results:
        if d.get("status") != "done" or d.get("kind") != "chute":
            continue
        c = d["case"]
        r = rows.setdefault((c["e"], c["mu"], c["theta"]),
                            {"e": c["e"], "mu": c["mu"], "theta": c["theta"],
                             "h_stopped": None, "h_flowing": None})
        if d["state"] == "stopped":
            r["h_stopped"] = max(c["h"], r["h_stopped"] or -1.0)
        elif d["state"] in ("steady", "accelerating"):
            r["h_flowing"] = min(c["h"], r["h_flowing"] or math.inf)
    out = []
    for r in sorted(rows.values(), key=lambda r: (r["mu"], r["e"], r["theta"])):
        a, b = r["h_stopped"], r["h_flowing"]
        ok = a is not None and b is not None and a < b
        r["h_stop"] = 0.5 * (a + b) if ok else None
        r["h_stop_halfwidth"] = 0.5 * (b - a) if ok else None
        out.append(r)
    return out


# ---------------------------------------------------------------------------------------
# campaigns

FLOW_TOP_KEYS = {"name", "description", "kind", "output", "workdir", "seed", "grid", "run"}
GRID_KEYS = {"couette": {"H", "phi", "e", "mu"}, "chute": {"theta", "h", "e", "mu"}}


@dataclass
class FlowCampaign:
    name: str
    kind: str
    path: Path
    cases: list[FlowCase]
    settings: FlowSettings
    output: Path
    workdir: Path
    seed: int
    description: str = ""
    raw: dict[str, Any] | None = None

    def seed_for(self, case: FlowCase) -> int:
        import zlib
        return next_prime(self.seed + zlib.crc32(case.key.encode()) % 1_000_000)

    def result_path(self, case: FlowCase) -> Path:
        return self.output / f"{case.key}.json"

    def case_workdir(self, case: FlowCase) -> Path:
        return self.workdir / case.key


def load_flow_campaign(spec: str | Path) -> FlowCampaign:
    """Parse a Couette/chute campaign file (TOML with ``kind``); ValueError on bad input."""
    import itertools
    import tomllib

    from .campaign import DEM_DIR, resolve_campaign_path
    from .inputs import REPO_ROOT
    from .params import is_prime

    path = resolve_campaign_path(spec)
    try:
        raw = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"campaign file {path}: malformed TOML: {exc}") from None
    unknown = sorted(set(raw) - FLOW_TOP_KEYS)
    if unknown:
        raise ValueError(f"campaign file {path}: unknown key(s) {unknown}; valid keys are "
                         f"{sorted(FLOW_TOP_KEYS)}")
    kind = raw.get("kind")
    if kind not in KINDS:
        raise ValueError(f"campaign file {path}: kind = {kind!r} is invalid: valid values "
                         f"are {KINDS}")
    name = raw.get("name", path.stem)
    grids = raw.get("grid")
    if grids is None:
        raise ValueError(f"campaign file {path}: no [[grid]] table")
    grids = [grids] if isinstance(grids, dict) else grids
    cases, seen = [], set()
    for g in grids:
        keys = GRID_KEYS[kind]
        if set(g) != keys:
            raise ValueError(f"campaign file {path}: {kind} grid keys must be exactly "
                             f"{sorted(keys)} (got {sorted(g)})")
        order = sorted(keys)
        lists = [g[k] if isinstance(g[k], list) else [g[k]] for k in order]
        for combo in itertools.product(*lists):
            c = FlowCase(kind=kind, **dict(zip(order, combo)))
            if c.key not in seen:
                seen.add(c.key)
                cases.append(c)
    settings = FlowSettings.from_dict(raw.get("run", {}))
    for c in cases:
        FlowSetup.derive(c, settings)
    seed = raw.get("seed", 10007)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed <= 10000 or not is_prime(seed):
        raise ValueError(f"seed = {seed!r} is invalid: valid values are primes > 10000")
    output = Path(raw.get("output", f"data/validation/{kind}"))
    output = output if output.is_absolute() else DEM_DIR / output
    workdir = Path(raw.get("workdir", f"runs/dem/{name}"))
    workdir = workdir if workdir.is_absolute() else REPO_ROOT / workdir
    return FlowCampaign(name, kind, path, cases, settings, output, workdir, seed,
                        str(raw.get("description", "")), raw)


def flow_status(c: FlowCampaign) -> list[tuple[FlowCase, str, str]]:
    """(case, done|failed|pending, detail) for every case of the campaign."""
    rows = []
    for case in c.cases:
        rp = c.result_path(case)
        if rp.exists():
            d = read_json(rp)
            if d.get("status") == "done":
                rows.append((case, "done", _one_line(d)))
                continue
            if d.get("status") == "failed":
                rows.append((case, "failed", d.get("error", "")))
                continue
        pf = c.case_workdir(case) / "progress.json"
        det = ""
        if pf.exists():
            p = read_json(pf)
            su = FlowSetup.derive(case, c.settings)
            det = f"started, time {p['chunks_done'] * su.time_per_chunk:.0f}/{c.settings.max_time:g}"
        rows.append((case, "pending", det))
    return rows


def _one_line(d: dict[str, Any]) -> str:
    g = d["global"]
    t = d["steady"]["total_time"]
    if d["kind"] == "couette":
        return (f"{d['state']} ({d['stop_reason']}, t {t:.0f}): tau_wall "
                f"{g['tau_wall']['mean']:.4g}±{g['tau_wall']['sem']:.2g} tau/p "
                f"{g['eta_wall']['mean']:.3f}, wall wall time {d['metadata']['wall_time_s']:.0f} s")
    u = g.get("u") or {"mean": math.nan, "sem": math.nan}
    mb = g.get("mu_base") or {"mean": math.nan}
    return (f"{d['state']} ({d['stop_reason']}, t {t:.0f}): u_mean {u['mean']:.4g}±"
            f"{u['sem']:.2g} Fr {d['derived'].get('froude', math.nan):.3g} tau/p(base) "
            f"{mb['mean']:.4f} (tan theta {d['derived']['tan_theta']:.4f}), "
            f"{d['metadata']['wall_time_s']:.0f} s")


def _extendable(c: FlowCampaign, case: FlowCase) -> bool:
    """Done because its time budget was spent, and the campaign's budget is now larger."""
    try:
        d = read_json(c.result_path(case))
    except (OSError, ValueError):
        return False
    if d.get("status") != "done" or d.get("stop_reason") != "time budget spent":
        return False
    chunk = FlowSetup.derive(case, c.settings).time_per_chunk
    return d["steady"]["total_time"] < c.settings.max_time - 0.5 * chunk - 1e-9


def reanalyse_flow_campaign(c: FlowCampaign) -> int:
    """Recompute every finished case's result from its kept chunks; returns the count."""
    from .campaign import _Lock
    n = 0
    with _Lock(c):
        for case in c.cases:
            rp = c.result_path(case)
            if not rp.exists():
                continue
            old = read_json(rp)
            if old.get("status") != "done":
                continue
            atomic_write_json(rp, reanalyse_flow(case, c.settings, c.seed_for(case),
                                                 c.case_workdir(case), campaign=c.name,
                                                 previous=old))
            n += 1
    return n


def run_flow_campaign(c: FlowCampaign, *, retry_failed: bool = False, extend: bool = False,
                      stop: threading.Event | None = None, log=None) -> dict[str, int]:
    """Run every pending case of c, one after the other (resumable; one runner per
    campaign, file lock).  Results are written atomically as each case finishes.
    extend: also continue the cases that spent their time budget when the campaign's
    max_time has since been raised (from their kept chunks)."""
    import sys

    from .campaign import (CampaignLocked, _install_signal_handlers, _Lock,  # noqa: F401
                           _restore_signal_handlers, _stamp)
    from .store import RESULT_SCHEMA  # noqa: F401

    log = log or sys.stderr
    stop = stop or threading.Event()
    counts = {"done": 0, "failed": 0, "skipped": 0, "interrupted": 0}
    with _Lock(c):
        c.output.mkdir(parents=True, exist_ok=True)
        atomic_write_json(c.output / f"campaign_{c.name}.json",
                          {"name": c.name, "file": str(c.path), "description": c.description,
                           "campaign": c.raw})
        old = _install_signal_handlers(stop)
        try:
            for case, st, _ in flow_status(c):
                if ((st == "done" and not (extend and _extendable(c, case)))
                        or (st == "failed" and not retry_failed)):
                    counts["skipped"] += 1
                    continue
                if stop.is_set():
                    counts["interrupted"] = 1
                    break

                def on_progress(key, t, budget, msg):
                    print(f"{_stamp()} {key}: time {t:.1f}/{budget:g} {msg}", file=log,
                          flush=True)
                try:
                    res = run_flow(case, c.settings, c.seed_for(case), c.case_workdir(case),
                                   campaign=c.name, stop=stop, progress=on_progress)
                except PointInterrupted:
                    counts["interrupted"] = 1
                    break
                except Exception as exc:  # recorded, the campaign goes on
                    import traceback
                    res = {"schema": FLOW_SCHEMA, "status": "failed", "campaign": c.name,
                           "key": case.key, "kind": case.kind, "case": case.to_dict(),
                           "error": f"{type(exc).__name__}: {exc}",
                           "log_tail": traceback.format_exc()[-4000:],
                           "metadata": {"seed": c.seed_for(case)}}
                atomic_write_json(c.result_path(case), res)
                counts[res["status"]] += 1
                line = _one_line(res) if res["status"] == "done" else "FAILED: " + res["error"]
                print(f"{_stamp()} {case.key}: {line}", file=log, flush=True)
        finally:
            _restore_signal_handlers(old)
    return counts
