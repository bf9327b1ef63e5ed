"""Settings and state points of the DEM homogeneous-cooling runs (mkt.validation.dem_cooling).

CoolingSettings (how one point is simulated), CoolingPoint (φ, e, μ and N), the
contact parameters of the shear calibration with the velocity scale √T0 in place of
γ̇d (docs/dem.md §2) and the planning estimate of the cooling rate.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

from ..dem.params import (ContactParameters, RunSettings, StatePoint, _check, check_names,
                          check_numbers)

SCHEMA = "mkt.validation.cooling.dem/1"


@dataclass(frozen=True)
class CoolingSettings:
    """How one cooling point is simulated (SI units; defaults d = ρs = T0 = 1).

    n_particles:   default N (the grid may override it per point)
    kn_star:       kn/(ρs d T0)
    kt_over_kn:    kt/kn (2/7)
    dt_fraction:   dt/t_c
    diameter, density, T0: d [m], ρs [kg/m³], initial T [m²/s²]
    rot_ratio:     T_r0/T0
    growth_target: stop once T^(−1/2)/T0^(−1/2) reaches this
    chunks_planned: the planned run (from the Garzó–Dufty rate with eeff) is cut into
                   this many chunks
    max_chunks:    hard limit on chunks
    samples_per_chunk, dumps_per_chunk: sampling of T, T_r and of configurations
    skin_fraction: neighbour skin / d
    replicas:      independent runs per point (different seeds); s* is their mean
    equilibration_collisions: collisions per particle of the elastic, frictionless run
                   that relaxes the random packing before the cooling (0: none)
    """

    n_particles: int = 2048
    kn_star: float = 1.0e6
    kt_over_kn: float = 2.0 / 7.0
    dt_fraction: float = 0.05
    diameter: float = 1.0
    density: float = 1.0
    T0: float = 1.0
    rot_ratio: float = 1.0
    growth_target: float = 2.5
    chunks_planned: int = 4
    max_chunks: int = 10
    samples_per_chunk: int = 100
    dumps_per_chunk: int = 10
    skin_fraction: float = 0.2
    replicas: int = 3
    equilibration_collisions: float = 10.0

    def __post_init__(self) -> None:
        check_numbers(self)
        checks = [("n_particles", self.n_particles >= 8, "n_particles >= 8"),
                  ("kn_star", self.kn_star >= 1e4, "kn_star >= 1e4"),
                  ("kt_over_kn", self.kt_over_kn >= 0, "kt_over_kn >= 0"),
                  ("dt_fraction", 0 < self.dt_fraction <= 0.2, "0 < dt_fraction <= 0.2"),
                  ("diameter", self.diameter > 0, "diameter > 0"),
                  ("density", self.density > 0, "density > 0"),
                  ("T0", self.T0 > 0, "T0 > 0"),
                  ("rot_ratio", self.rot_ratio >= 0, "rot_ratio >= 0"),
                  ("growth_target", self.growth_target > 1.05, "growth_target > 1.05"),
                  ("chunks_planned", self.chunks_planned >= 1, "chunks_planned >= 1"),
                  ("max_chunks", self.max_chunks >= self.chunks_planned,
                   "max_chunks >= chunks_planned"),
                  ("samples_per_chunk", self.samples_per_chunk >= 10, "samples_per_chunk >= 10"),
                  ("dumps_per_chunk", self.dumps_per_chunk >= 1, "dumps_per_chunk >= 1"),
                  ("skin_fraction", self.skin_fraction > 0, "skin_fraction > 0"),
                  ("replicas", self.replicas >= 1, "replicas >= 1"),
                  ("equilibration_collisions", self.equilibration_collisions >= 0,
                   "equilibration_collisions >= 0")]
        for name, ok, valid in checks:
            _check(name, getattr(self, name), ok, valid)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "CoolingSettings":
        check_names(cls, data)
        return cls(**data)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class CoolingPoint:
    """A state point (φ, e, μ) with its particle number N."""

    state: StatePoint
    n_particles: int

    @property
    def key(self) -> str:
        return f"{self.state.key}_N{self.n_particles}"


def contact(cp: CoolingPoint, cs: CoolingSettings) -> ContactParameters:
    """The calibration's contact parameters with γ̇ → √T0/d (kn = kn* ρs d T0)."""
    rs = RunSettings(n_particles=cp.n_particles, kn_star=cs.kn_star, kt_over_kn=cs.kt_over_kn,
                     dt_fraction=cs.dt_fraction, diameter=cs.diameter, density=cs.density,
                     shear_rate=math.sqrt(cs.T0) / cs.diameter)
    return ContactParameters.derive(cp.state, rs)


def s_star_estimate(sp: StatePoint) -> float:
    """Planning estimate of s* = s d: Garzó–Dufty K/(3φ) (CS g0) with eeff of Eq. (22)."""
    from .. import model
    ee = float(model.eeff(sp.e, sp.mu))
    return float(model.K(sp.phi, ee, model.g_CS(sp.phi))) / (3.0 * sp.phi)
