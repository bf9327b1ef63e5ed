"""The wall-bounded DEM flows' definitions: a flow (FlowCase), the run settings
(FlowSettings) and the parameters derived from both (FlowSetup).

Units and geometry conventions: mkt.dem.flows (d = rho_s = 1; Couette gammabar = 1,
chute g = 1).  Bad input raises ValueError naming the parameter, its value and the
valid range.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import Any

import numpy as np

from .params import _check, _real, check_names, check_numbers, restitution_to_gamman

FLOW_SCHEMA = "mkt.dem.flow/1"
PROGRESS_VERSION = 1
KINDS = ("couette", "chute")
PHI_REF = 0.6            # chute: depth h by particle count at this solids fraction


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
        check_numbers(self)
        for f in fields(self):
            if f.type in ("int",):
                _check(f.name, getattr(self, f.name), getattr(self, f.name) >= 1, f"{f.name} >= 1")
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
        check_names(cls, data)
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
