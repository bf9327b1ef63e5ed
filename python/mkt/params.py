"""The parameter set of the Chialvo & Sundaresan (2013) model.

Table II of the paper (the μ-dependent critical volume fraction φc and yield stress
ratio ηs) and the μ-independent constants (I0, α, α1, α2), the constants of f(μ),
Eq. (23), and ψ, Eq. (32), and the regularisation parameters documented in
``docs/model.md``. Field names are the OpenFOAM dictionary keywords, so that the same
quantity has the same name in Python, C++ and the coefficient dictionaries.

Between the μ nodes of Table II, φc(μ) and ηs(μ) are interpolated linearly in μ
(the paper does not say how; see ``docs/model.md``). Outside the table the default
``muExtrapolation="error"`` refuses the value and ``"clamp"`` holds the end value.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .fileio import atomic_write_text

__all__ = ["Parameters", "DEFAULT", "load", "save"]

_TABLE_KEYS = ("muTable", "phicTable", "etasTable")

#: Torquato's freezing point phif of Eq. (12) (also mkt.model.PHIF_TORQUATO; the C++
#: ChialvoSundaresanClosures::phifTorquato): phicTable must lie above it.
PHIF_TORQUATO = 0.49
_EXTRAPOLATION = ("error", "clamp")


@dataclass(frozen=True)
class Parameters:
    """Constants of the modified kinetic theory (defaults: the paper's Table II).

    All values are dimensionless except ``gammaDotMin`` (1/s).
    """

    muTable: tuple[float, ...] = (0.0, 0.1, 0.3, 0.5, 1.0)
    """μ nodes of Table II (strictly increasing, ≥ 0)."""
    phicTable: tuple[float, ...] = (0.636, 0.613, 0.596, 0.587, 0.581)
    """Critical volume fraction φc at the nodes, each in (0, 1)."""
    etasTable: tuple[float, ...] = (0.105, 0.268, 0.357, 0.382, 0.405)
    """Yield stress ratio ηs at the nodes, each ≥ 0."""
    I0: float = 0.2
    """Inertial number of the χ transition, Eq. (41)."""
    alpha: float = 0.36
    """Dense-regime slope α of η against I′, Eqs. (40), (49)."""
    alpha1: float = 0.06
    """Dense-temperature amplitude α1, Eqs. (27), (30)."""
    alpha2: float = 0.58
    """Dense g0 amplitude α2, Eq. (31)."""
    fA: float = 1.5
    """f(μ) = fA μ exp(−fB μ), Eq. (23)."""
    fB: float = 3.0
    """f(μ) = fA μ exp(−fB μ), Eq. (23)."""
    psiA: float = 0.3
    """ψ = 1 + psiA (1−e²)^(−psiB) [1 − exp(−psiC μ)], Eq. (32)."""
    psiB: float = 2.0 / 3.0
    """Exponent of (1 − e²) in ψ, Eq. (32)."""
    psiC: float = 8.0
    """Rate of the μ saturation in ψ, Eq. (32)."""
    chiExponent: float = 1.5
    """Exponent of (I0/I′) in χ, Eq. (41)."""
    deltaPhiReg: float = 1.0e-3
    """Distance below φc(μ) where the dense tangent regularisation starts."""
    phiMin: float = 1.0e-6
    """Floor of φ inside every closure (dilute regularisation)."""
    gammaDotMin: float = 1.0e-6
    """Floor of the shear rate in the yield viscosity only, 1/s."""
    muExtrapolation: str = "error"
    """μ outside the table: 'error' (refuse) or 'clamp' (nearest end node)."""

    def __post_init__(self) -> None:
        for key in _TABLE_KEYS:
            value = getattr(self, key)
            try:
                as_tuple = tuple(float(v) for v in value)
            except TypeError:
                raise ValueError(f"{key} = {value!r} must be a list of numbers") from None
            object.__setattr__(self, key, as_tuple)
        for f in fields(self):
            if f.name in _TABLE_KEYS or f.name == "muExtrapolation":
                continue
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"{f.name} = {value!r} must be a number")
            object.__setattr__(self, f.name, float(value))
        self._validate()

    # ------------------------------------------------------------------ checks
    def _validate(self) -> None:
        mu, phic, etas = self.muTable, self.phicTable, self.etasTable
        if len(mu) < 2:
            raise ValueError(f"muTable = {list(mu)} must have at least 2 nodes")
        if len(phic) != len(mu) or len(etas) != len(mu):
            raise ValueError(
                f"muTable, phicTable and etasTable must have equal lengths; "
                f"got {len(mu)}, {len(phic)} and {len(etas)}"
            )
        for key, values in zip(_TABLE_KEYS, (mu, phic, etas)):
            if not all(math.isfinite(v) for v in values):
                raise ValueError(f"{key} = {list(values)} must be finite")
        if mu[0] < 0:
            raise ValueError(f"muTable[0] = {mu[0]} must be >= 0")
        for i in range(1, len(mu)):
            if not mu[i] > mu[i - 1]:
                raise ValueError(
                    f"muTable = {list(mu)} must be strictly increasing "
                    f"(muTable[{i}] = {mu[i]} <= muTable[{i - 1}] = {mu[i - 1]})"
                )
        for i, v in enumerate(phic):
            if not 0.0 < v < 1.0:
                raise ValueError(f"phicTable[{i}] = {v} must be in (0, 1)")
        for i, v in enumerate(etas):
            if v < 0.0:
                raise ValueError(f"etasTable[{i}] = {v} must be >= 0")
        positive = ("I0", "chiExponent", "gammaDotMin")
        nonnegative = ("alpha", "alpha1", "alpha2", "fA", "fB", "psiA", "psiB", "psiC")
        for key in positive:
            v = getattr(self, key)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{key} = {v} must be > 0")
        for key in nonnegative:
            v = getattr(self, key)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"{key} = {v} must be >= 0")
        if not 0.0 < self.deltaPhiReg < min(phic):
            raise ValueError(
                f"deltaPhiReg = {self.deltaPhiReg} must be in (0, min(phicTable) = {min(phic)})"
            )
        lim = PHIF_TORQUATO + self.deltaPhiReg
        for i, v in enumerate(phic):
            if not v > lim:
                raise ValueError(
                    f"phicTable[{i}] = {v} must be > phif + deltaPhiReg = {lim:g} "
                    f"(Torquato's g0, Eq. 12, the unsheared limit of shearCorrection "
                    f"shearRatio: freezing point phif = {PHIF_TORQUATO})"
                )
        if not 0.0 < self.phiMin <= 0.01:
            raise ValueError(f"phiMin = {self.phiMin} must be in (0, 0.01]")
        if self.muExtrapolation not in _EXTRAPOLATION:
            raise ValueError(
                f"muExtrapolation = {self.muExtrapolation!r} must be one of {list(_EXTRAPOLATION)}"
            )

    # ------------------------------------------------------- Table II lookups
    def check_mu(self, mu: ArrayLike) -> NDArray[np.float64]:
        """Return μ as a float64 array after checking it against the table.

        Raises ValueError for μ < 0, non-finite μ, or μ outside
        [muTable[0], muTable[-1]] when ``muExtrapolation == 'error'``.
        """
        m = np.asarray(mu, dtype=np.float64)
        if not np.all(np.isfinite(m)):
            raise ValueError(f"mu = {_first_bad(m, ~np.isfinite(m))} must be finite")
        if np.any(m < 0):
            raise ValueError(f"mu = {_first_bad(m, m < 0)} must be >= 0")
        lo, hi = self.muTable[0], self.muTable[-1]
        if self.muExtrapolation == "error":
            out = (m < lo) | (m > hi)
            if np.any(out):
                raise ValueError(
                    f"mu = {_first_bad(m, out)} is outside the table [{lo}, {hi}] "
                    f"(set muExtrapolation = 'clamp' to use the end values)"
                )
        return m

    def phic(self, mu: ArrayLike) -> NDArray[np.float64]:
        """Critical volume fraction φc(μ): Table II, linear in μ between nodes."""
        return self.interpolate(self.phicTable, self.check_mu(mu))

    def etas(self, mu: ArrayLike) -> NDArray[np.float64]:
        """Yield stress ratio ηs(μ): Table II, linear in μ between nodes."""
        return self.interpolate(self.etasTable, self.check_mu(mu))

    def interpolate(self, values: tuple[float, ...], mu: NDArray[np.float64]) -> NDArray[np.float64]:
        """Piecewise-linear interpolation of a Table II column at (checked) μ.

        The rule, written identically in C++: μ is clamped to [muTable[0],
        muTable[-1]]; i is the last node with muTable[i] <= μ (at most n − 2);
        w = (μ − muTable[i])/(muTable[i+1] − muTable[i]); value =
        (1 − w) values[i] + w values[i+1], which is exact at every node.
        """
        x = np.asarray(self.muTable)
        v = np.asarray(values)
        m = np.clip(mu, x[0], x[-1])
        i = np.clip(np.searchsorted(x, m, side="right") - 1, 0, len(x) - 2)
        w = (m - x[i]) / (x[i + 1] - x[i])
        return (1.0 - w) * v[i] + w * v[i + 1]

    # ------------------------------------------------------------------- I/O
    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        for key in _TABLE_KEYS:
            d[key] = list(d[key])
        return d

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "Parameters":
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known - {"comment", "source", "uncertainty", "metadata"})
        if unknown:
            raise ValueError(f"unknown parameter(s) {unknown}; valid names: {sorted(known)}")
        return cls(**{k: v for k, v in data.items() if k in known})

    def replace(self, **changes: Any) -> "Parameters":
        """A copy with some fields changed (validated)."""
        return replace(self, **changes)


def _first_bad(a: NDArray[np.float64], mask: NDArray[np.bool_]) -> float:
    return float(np.broadcast_to(a, mask.shape)[mask].flat[0])


DEFAULT = Parameters()
"""The paper's values (Table II and Sec. IV)."""


def load(path: str | os.PathLike[str]) -> Parameters:
    """Read a parameter file (JSON object with the field names of Parameters).

    Missing fields take the paper's defaults; extra keys 'comment', 'source',
    'uncertainty' and 'metadata' are allowed and ignored.
    """
    p = Path(path)
    try:
        data = json.loads(p.read_text())
    except FileNotFoundError:
        raise ValueError(f"parameter file {str(p)!r} does not exist") from None
    except json.JSONDecodeError as exc:
        raise ValueError(f"parameter file {str(p)!r} is not valid JSON: {exc}") from None
    if not isinstance(data, dict):
        raise ValueError(f"parameter file {str(p)!r} must hold a JSON object")
    return Parameters.from_dict(data)


def save(params: Parameters, path: str | os.PathLike[str], **extra: Any) -> None:
    """Write a parameter file atomically (temporary file + rename).

    ``extra`` entries (e.g. ``source=...``, ``uncertainty={...}``) are stored beside
    the parameters; :func:`load` ignores them.
    """
    data = params.to_dict()
    data.update(extra)
    atomic_write_text(path, json.dumps(data, indent=2) + "\n")
