#!/usr/bin/env python3
"""Throughput of the NumPy reference model.

Reports state points per second of ``mkt.model.steady_shear`` and
``mkt.model.source_terms`` on N random points (default 10^6, one core), and the
ratio against a baseline measured in the same invocation: the scalar pure-Python
implementation of the same equations in tests/scalar_reference.py, one point at a
time. No pass/fail: numbers to read.

    .venv/bin/python benchmarks/bench_model.py [--n 1000000] [--repeat 3]
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import scalar_reference  # noqa: E402

from mkt import model  # noqa: E402
from mkt.params import DEFAULT  # noqa: E402


def best_of(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--n-scalar", type=int, default=20_000)
    args = ap.parse_args()
    rng = np.random.default_rng(12345)
    n = args.n
    mu = rng.uniform(0.0, 1.0, n)
    e = rng.uniform(0.3, 0.99, n)
    phi = rng.uniform(0.01, 1.0, n) * (DEFAULT.phic(mu) - 2e-3)
    gd = rng.uniform(0.1, 100.0, n)
    d = rng.uniform(1e-4, 5e-3, n)
    rho = rng.uniform(1000.0, 3000.0, n)
    T = rng.uniform(0.0, 1.0, n)

    t_ss = best_of(lambda: model.steady_shear(phi, e, mu, gamma_dot=gd, d=d, rho_s=rho), args.repeat)
    t_st = best_of(lambda: model.source_terms(phi, T, gd, e, mu, d, rho), args.repeat)
    m = args.n_scalar
    t_sc = best_of(lambda: [scalar_reference.steady(phi[i], e[i], mu[i], gd[i], d[i], rho[i])
                            for i in range(m)], 1)
    rate_ss, rate_st, rate_sc = n / t_ss, n / t_st, m / t_sc
    print(f"points                      : {n:,} random states (phi < phic - 2e-3, e in [0.3, 0.99], mu in [0, 1])")
    print(f"steady_shear                : {rate_ss:12,.0f} points/s  ({t_ss:.3f} s)")
    print(f"source_terms                : {rate_st:12,.0f} points/s  ({t_st:.3f} s)")
    print(f"baseline: scalar Python     : {rate_sc:12,.0f} points/s  ({m:,} points)")
    print(f"ratio steady_shear/baseline : {rate_ss / rate_sc:12.1f}")
    print(f"ratio source_terms/baseline : {rate_st / rate_sc:12.1f}")


if __name__ == "__main__":
    main()
