"""State points, run settings and the derived linear spring-dashpot parameters.

Units: SI throughout (m, kg, s).  The defaults use d = 1 m, rho_s = 1 kg/m^3 and
gammadot = 1 1/s, so that raw LIGGGHTS output equals the scaled quantities; any other
choice gives the same scaled results in the inertial regime (Bagnold scaling).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import Any

PHI_RANGE = (0.0, 0.7)  # open interval for the solids volume fraction

# Quantities the convergence target may refer to (see runner.summarise).
TARGET_QUANTITIES = ("p", "T", "tau", "eta")


def _check(name: str, value: Any, ok: bool, valid: str) -> None:
    """Raise ValueError naming the parameter, its value and the valid range."""
    if not ok:
        raise ValueError(f"{name} = {value!r} is invalid: valid range is {valid}")


def _real(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{name} = {value!r} is invalid: expected a number")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} = {value!r} is invalid: expected a finite number")
    return v


def check_numbers(obj: Any, skip: tuple[str, ...] = ()) -> None:
    """ValueError naming the field unless every field of the (frozen) dataclass ``obj``
    not in ``skip`` is an integer (fields typed ``int``) or a finite real (the others,
    stored as float)."""
    for f in fields(obj):
        if f.name in skip:
            continue
        v = getattr(obj, f.name)
        if f.type in ("int",):
            if isinstance(v, bool) or not isinstance(v, int):
                raise ValueError(f"{f.name} = {v!r} is invalid: expected an integer")
        else:
            object.__setattr__(obj, f.name, _real(f.name, v))


def check_names(cls: type, data: dict[str, Any]) -> None:
    """ValueError listing the keys of ``data`` that are not fields of dataclass ``cls``."""
    names = {f.name for f in fields(cls)}
    unknown = sorted(set(data) - names)
    if unknown:
        raise ValueError(f"unknown run setting(s) {unknown}: valid names are {sorted(names)}")


def is_prime(n: int) -> bool:
    """Deterministic primality test (trial division; n is small)."""
    if n < 2:
        return False
    if n % 2 == 0:
        return n == 2
    k = 3
    while k * k <= n:
        if n % k == 0:
            return False
        k += 2
    return True


def next_prime(n: int) -> int:
    """Smallest prime >= n."""
    n = max(n, 2)
    while not is_prime(n):
        n += 1
    return n


@dataclass(frozen=True)
class StatePoint:
    """A homogeneous-shear state point.

    phi: solids volume fraction, 0 < phi < 0.7
    e:   normal restitution coefficient, 0 < e <= 1
    mu:  Coulomb friction coefficient, mu >= 0
    """

    phi: float
    e: float
    mu: float

    def __post_init__(self) -> None:
        phi = _real("phi", self.phi)
        e = _real("e", self.e)
        mu = _real("mu", self.mu)
        _check("phi", self.phi, PHI_RANGE[0] < phi < PHI_RANGE[1], "0 < phi < 0.7")
        _check("e", self.e, 0.0 < e <= 1.0, "0 < e <= 1")
        _check("mu", self.mu, mu >= 0.0, "mu >= 0")
        object.__setattr__(self, "phi", phi)
        object.__setattr__(self, "e", e)
        object.__setattr__(self, "mu", mu)

    @property
    def key(self) -> str:
        """File-name-safe identifier, e.g. ``phi0.300_e0.900_mu0.500``."""
        return f"phi{self.phi:.3f}_e{self.e:.3f}_mu{self.mu:.3f}"


@dataclass(frozen=True)
class RunSettings:
    """How one state point is simulated and when its run stops.

    n_particles:     number of equal spheres N
    kn_star:         kn / (rho_s d^3 gammadot^2), dimensionless normal stiffness
    kt_over_kn:      tangential / normal stiffness ratio (paper: 2/7)
    dt_fraction:     time step as a fraction of the binary contact time t_c
    diameter:        particle diameter d [m]
    density:         material density rho_s [kg/m^3]
    shear_rate:      gammadot [1/s]
    chunk_strain:    strain per engine invocation (analysis between chunks)
    max_strain:      strain budget per state point (stop even if not converged)
    min_strain:      never stop before this total strain
    min_steady_strain: never stop with less averaged (post-transient) strain
    target_rel_err:  stop when the relative standard errors of target_quantities
                     are all below this (eta: absolute error of tau/p over tau/p)
    target_quantities: subset of ("p", "T", "tau", "eta")
    sample_every:    steps between instantaneous samples of the stress and T
    samples_per_record: instantaneous samples averaged into one written record
    ranks:           MPI ranks per engine run (1 = no mpirun)
    max_gammadot_hat: upper bound on gammadot d / sqrt(kn/(rho_s d)) (inertial regime)
    skin_fraction:   neighbour-list skin / d
    velocity_noise:  initial fluctuation velocity (per component) / (gammadot d)
    thermo_every_strain: strain between thermo lines in the engine log
    min_transient_strain: always discard at least this initial strain
    mser_batch_strain: batch length (strain) of the MSER steady-state test
    """

    n_particles: int = 2048
    kn_star: float = 1.0e6
    kt_over_kn: float = 2.0 / 7.0
    dt_fraction: float = 0.05
    diameter: float = 1.0
    density: float = 1.0
    shear_rate: float = 1.0
    chunk_strain: float = 5.0
    max_strain: float = 150.0
    min_strain: float = 20.0
    min_steady_strain: float = 10.0
    target_rel_err: float = 0.02
    target_quantities: tuple[str, ...] = ("p", "T", "eta")
    sample_every: int = 10
    samples_per_record: int = 10
    ranks: int = 1
    max_gammadot_hat: float = 1.0e-3
    skin_fraction: float = 0.2
    velocity_noise: float = 1.0
    thermo_every_strain: float = 0.5
    min_transient_strain: float = 2.0
    mser_batch_strain: float = 0.1

    def __post_init__(self) -> None:
        v = self.target_quantities
        if isinstance(v, str) or not all(isinstance(q, str) for q in v):
            raise ValueError(f"target_quantities = {v!r} is invalid: "
                             f"expected a list drawn from {TARGET_QUANTITIES}")
        bad = [q for q in v if q not in TARGET_QUANTITIES]
        _check("target_quantities", list(v), not bad and len(v) > 0,
               f"a non-empty subset of {list(TARGET_QUANTITIES)}")
        object.__setattr__(self, "target_quantities", tuple(v))
        check_numbers(self, skip=("target_quantities",))
        _check("n_particles", self.n_particles, 2 <= self.n_particles <= 10_000_000,
               "2 <= n_particles <= 1e7")
        _check("kn_star", self.kn_star, self.kn_star > 0, "kn_star > 0")
        _check("kt_over_kn", self.kt_over_kn, self.kt_over_kn >= 0, "kt_over_kn >= 0")
        _check("dt_fraction", self.dt_fraction, 0 < self.dt_fraction <= 0.2,
               "0 < dt_fraction <= 0.2")
        for name in ("diameter", "density", "shear_rate", "chunk_strain",
                     "max_strain", "target_rel_err", "skin_fraction"):
            _check(name, getattr(self, name), getattr(self, name) > 0, f"{name} > 0")
        _check("min_strain", self.min_strain, 0 <= self.min_strain <= self.max_strain,
               f"0 <= min_strain <= max_strain (= {self.max_strain})")
        _check("min_steady_strain", self.min_steady_strain,
               0 <= self.min_steady_strain <= self.max_strain,
               f"0 <= min_steady_strain <= max_strain (= {self.max_strain})")
        _check("sample_every", self.sample_every, self.sample_every >= 1, "sample_every >= 1")
        _check("samples_per_record", self.samples_per_record,
               self.samples_per_record >= 1, "samples_per_record >= 1")
        _check("ranks", self.ranks, 1 <= self.ranks <= 256, "1 <= ranks <= 256")
        _check("velocity_noise", self.velocity_noise, self.velocity_noise >= 0,
               "velocity_noise >= 0")
        _check("thermo_every_strain", self.thermo_every_strain,
               self.thermo_every_strain > 0, "thermo_every_strain > 0")
        _check("min_transient_strain", self.min_transient_strain,
               0 <= self.min_transient_strain < self.max_strain,
               f"0 <= min_transient_strain < max_strain (= {self.max_strain})")
        _check("mser_batch_strain", self.mser_batch_strain, self.mser_batch_strain > 0,
               "mser_batch_strain > 0")
        gh = self.gammadot_hat
        _check("kn_star", self.kn_star, gh <= self.max_gammadot_hat,
               f"kn_star >= {1.0 / self.max_gammadot_hat ** 2:g} so that "
               f"gammadot*d/sqrt(kn/(rho_s d)) = {gh:.3g} <= max_gammadot_hat "
               f"= {self.max_gammadot_hat:g} (inertial regime)")

    @property
    def gammadot_hat(self) -> float:
        """gammadot d / sqrt(kn/(rho_s d)) = kn_star**-0.5 (dimensionless)."""
        return self.kn_star ** -0.5

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["target_quantities"] = list(self.target_quantities)
        return d

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "RunSettings":
        check_names(cls, data)
        kw = dict(data)
        if "target_quantities" in kw and isinstance(kw["target_quantities"], list):
            kw["target_quantities"] = tuple(kw["target_quantities"])
        return cls(**kw)


@dataclass(frozen=True)
class ContactParameters:
    """Derived LSD contact parameters and box geometry for one state point [SI].

    mass:   particle mass m = rho_s pi d^3/6 [kg]
    meff:   reduced mass of a pair of equal spheres m/2 [kg]
    kn, kt: normal and tangential spring stiffness [N/m]
    gamman: normal damping coefficient per unit reduced mass [1/s]
            (normal damping force = meff gamman v_n), chosen so that the
            restitution coefficient of the LSD model equals e
    t_c:    binary contact duration pi / sqrt(kn/meff - gamman^2/4) [s]
    dt:     time step [s]
    box:    edge L of the cubic (initially orthogonal) box [m]
    """

    mass: float
    meff: float
    kn: float
    kt: float
    gamman: float
    t_c: float
    dt: float
    box: float
    steps_per_record: int
    steps_per_chunk: int
    strain_per_chunk: float
    thermo_every: int

    @classmethod
    def derive(cls, sp: StatePoint, rs: RunSettings) -> "ContactParameters":
        d, rho, gd = rs.diameter, rs.density, rs.shear_rate
        mass = rho * math.pi * d ** 3 / 6.0
        meff = 0.5 * mass
        kn = rs.kn_star * rho * d ** 3 * gd ** 2
        kt = rs.kt_over_kn * kn
        gamman = restitution_to_gamman(sp.e, kn, meff)
        omega = math.sqrt(kn / meff - 0.25 * gamman ** 2)
        t_c = math.pi / omega
        dt = rs.dt_fraction * t_c
        box = (rs.n_particles * math.pi * d ** 3 / (6.0 * sp.phi)) ** (1.0 / 3.0)
        spr = rs.sample_every * rs.samples_per_record
        n_rec = max(1, round(rs.chunk_strain / (gd * dt) / spr))
        steps_chunk = n_rec * spr
        thermo = max(1, round(rs.thermo_every_strain / (gd * dt)))
        return cls(mass=mass, meff=meff, kn=kn, kt=kt, gamman=gamman, t_c=t_c, dt=dt,
                   box=box, steps_per_record=spr, steps_per_chunk=steps_chunk,
                   strain_per_chunk=steps_chunk * dt * gd, thermo_every=thermo)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def restitution_to_gamman(e: float, kn: float, meff: float) -> float:
    """Damping coefficient gamman [1/s] giving restitution e for the LSD model.

    gamman = 2 sqrt(kn/meff) (-ln e) / sqrt(pi^2 + ln^2 e); the normal damping force
    is meff * gamman * v_n (LIGGGHTS hooke/stiffness without absolute_damping).
    """
    if not 0.0 < e <= 1.0:
        raise ValueError(f"e = {e!r} is invalid: valid range is 0 < e <= 1")
    le = math.log(e)
    return 2.0 * math.sqrt(kn / meff) * (-le) / math.sqrt(math.pi ** 2 + le ** 2)


def gamman_to_restitution(gamman: float, kn: float, meff: float) -> float:
    """Inverse of restitution_to_gamman: e = exp(-gamman pi / sqrt(4 kn/meff - gamman^2))."""
    return math.exp(-gamman * math.pi / math.sqrt(4.0 * kn / meff - gamman ** 2))
