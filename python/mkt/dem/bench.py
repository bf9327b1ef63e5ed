"""Benchmark: engine speed (particle-steps per second) and strain saved by the automatic stop.

1. Speed: one chunk of shear at a chosen state point, timed (wall clock of the engine
   process, start-up included), reported as N * steps / seconds.
2. Strain saved: for every finished point of a campaign, the strain actually
   simulated (steady-state detection + stop at the target uncertainty) against a
   fixed-length run of ``--fixed-strain`` (default: the campaign's strain budget),
   and the detected start of steady state against a fixed discarded transient.
Only numbers and ratios are printed; nothing is asserted.
"""
from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--phi", type=float, default=0.3, help="volume fraction (default 0.3)")
    p.add_argument("--e", type=float, default=0.9, help="restitution coefficient (default 0.9)")
    p.add_argument("--mu", type=float, default=0.0, help="friction coefficient (default 0)")
    p.add_argument("--n", type=int, default=2048, help="particles (default 2048)")
    p.add_argument("--kn-star", type=float, default=1e6, help="kn/(rho_s d^3 gd^2) (default 1e6)")
    p.add_argument("--strain", type=float, default=2.0, help="strain of the timed run (default 2)")
    p.add_argument("--ranks", type=_rank_list, default=[1], metavar="N[,N...]",
                   help="MPI ranks of the timed run; a list (1,2) times each and prints the "
                        "speed-up against the first (default 1)")
    p.add_argument("--executor-overhead", action="store_true",
                   help="time the executor overhead per state point: trivial tasks and a "
                        "tiny point, local threads against a Dask cluster")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="Dask scheduler for --executor-overhead (default: a LocalCluster "
                        "with 2 worker processes started here)")
    p.add_argument("--campaign", action="append", default=[],
                   help="campaign(s) whose finished points are used for the strain comparison")
    p.add_argument("--fixed-strain", type=float, default=None,
                   help="length of the fixed-length reference run (default: strain budget)")
    p.add_argument("--fixed-transient", type=float, default=20.0,
                   help="transient a fixed recipe would discard (default 20)")
    p.add_argument("--skip-speed", action="store_true", help="only the strain comparison")


def _rank_list(text: str) -> list[int]:
    try:
        ranks = [int(x) for x in text.split(",") if x.strip()]
    except ValueError:
        ranks = []
    if not ranks or any(not 1 <= r <= 256 for r in ranks):
        raise argparse.ArgumentTypeError(
            f"--ranks = {text!r} is invalid: expected N or a comma-separated list, each "
            f"1 <= N <= 256")
    return ranks


def speed(phi: float, e: float, mu: float, n: int, kn_star: float, strain: float,
          ranks: int) -> dict[str, float]:
    """Time one chunk of shear; returns particle-steps/s and seconds per strain unit."""
    from . import engine as eng
    from .initial import initial_velocities, random_packing, write_data_file
    from .inputs import shear_script
    from .params import ContactParameters, RunSettings, StatePoint

    sp = StatePoint(phi, e, mu)
    rs = RunSettings(n_particles=n, kn_star=kn_star, chunk_strain=strain, ranks=ranks,
                     max_gammadot_hat=max(1e-3, 1.01 * kn_star ** -0.5),
                     max_strain=max(150.0, strain), min_transient_strain=0.0)
    cp = ContactParameters.derive(sp, rs)
    with tempfile.TemporaryDirectory(prefix="mkt-dem-bench-") as tmp:
        wd = Path(tmp)
        x = random_packing(n, cp.box, rs.diameter, 10007)
        v = initial_velocities(x, cp.box, rs.shear_rate, rs.diameter, rs.velocity_noise, 10007)
        write_data_file(wd / "init.data", x, v, cp.box, rs.diameter, rs.density)
        script = wd / "bench.in"
        script.write_text(shear_script(sp, rs, cp, chunk_index=0, nsteps=cp.steps_per_chunk,
                                       samples_file="s.dat", restart_out="r.bin",
                                       data_file="init.data"))
        t0 = os.times()
        res = eng.run_engine(script, wd, ranks=ranks)
        t1 = os.times()
        if res.returncode != 0:
            raise RuntimeError(f"benchmark run failed:\n{eng.tail(res.output)}")
    steps = cp.steps_per_chunk
    cpu = (t1.children_user + t1.children_system) - (t0.children_user + t0.children_system)
    return {"N": n, "steps": steps, "strain": cp.strain_per_chunk, "wall_s": res.wall_time,
            "cpu_s": cpu, "particle_steps_per_s": n * steps / res.wall_time,
            "particle_steps_per_cpu_s": n * steps / cpu if cpu > 0 else float("nan"),
            "s_per_strain": res.wall_time / cp.strain_per_chunk, "ranks": ranks}


def strain_saved(campaigns: list[str], fixed: float | None, fixed_transient: float
                 ) -> list[dict[str, float]]:
    from .campaign import iter_results, load_campaign

    rows = []
    for name in campaigns:
        c = load_campaign(name)
        ref = fixed if fixed is not None else c.settings.max_strain
        for d in iter_results(c):
            st = d["steady"]
            rows.append({"key": d["key"], "used": st["total_strain"], "fixed": ref,
                         "start": st["start_strain"], "fixed_start": fixed_transient,
                         "converged": d["converged"]})
    return rows


def main(args: argparse.Namespace) -> int:
    if args.executor_overhead:
        for line in executor_overhead(args.scheduler):
            print(line)
        return 0
    if not args.skip_speed:
        base = None
        for ranks in args.ranks:
            r = speed(args.phi, args.e, args.mu, args.n, args.kn_star, args.strain, ranks)
            base = base or r
            print(f"speed: N = {r['N']}, {r['steps']} steps ({r['strain']:.2f} strain) on "
                  f"{r['ranks']} rank(s) in {r['wall_s']:.2f} s: "
                  f"{r['particle_steps_per_s']:.3g} particle-steps/s, "
                  f"{r['s_per_strain']:.2f} s per strain unit (start-up included); CPU time "
                  f"{r['cpu_s']:.2f} s: {r['particle_steps_per_cpu_s']:.3g} particle-steps per "
                  f"CPU-second (wall > CPU when the machine is shared)")
            if len(args.ranks) > 1:
                print(f"  {r['ranks']} rank(s) against {base['ranks']}: speed-up "
                      f"{base['wall_s'] / r['wall_s']:.2f} (wall), parallel efficiency "
                      f"{base['wall_s'] * base['ranks'] / (r['wall_s'] * r['ranks']):.2f}")
    if args.campaign:
        rows = strain_saved(args.campaign, args.fixed_strain, args.fixed_transient)
        if not rows:
            print("strain saved: no finished points yet")
            return 0
        print(f"{'point':28s} {'used':>7s} {'fixed':>7s} {'saved':>7s} {'ratio':>6s} "
              f"{'start':>6s} {'fixed start':>11s}")
        tot_u = tot_f = 0.0
        for r in rows:
            tot_u += r["used"]
            tot_f += r["fixed"]
            print(f"{r['key']:28s} {r['used']:7.1f} {r['fixed']:7.1f} "
                  f"{r['fixed'] - r['used']:7.1f} {r['used'] / r['fixed']:6.2f} "
                  f"{r['start']:6.1f} {r['fixed_start']:11.1f}"
                  f"{'' if r['converged'] else '  (budget spent)'}")
        print(f"total: {tot_u:.0f} strain units used against {tot_f:.0f} for fixed-length runs: "
              f"{tot_f - tot_u:.0f} saved ({100 * (1 - tot_u / tot_f):.0f} %)")
    return 0


def _noop(i: int) -> int:
    return i


def executor_overhead(scheduler: str | None = None, n_trivial: int = 50, rounds: int = 3
                      ) -> list[str]:
    """Seconds per point that the executor itself costs (no engine), local vs Dask.

    1. ``n_trivial`` trivial tasks, submitted and collected one at a time (round trip).
    2. A tiny campaign (2 points, N = 200, four chunks of 1 strain) run through
       run_campaign with each executor: the wall time per point, engine included, and
       the difference dask - local as the per-point overhead of the whole machinery
       (shared-directory check, task shipping, progress polling, result return).
    """
    import threading
    import time

    from .campaign import load_campaign, run_campaign
    from .executor import dask_client, make_executor

    out = []
    own = None
    if scheduler is None:
        from distributed import Client, LocalCluster
        t0 = time.perf_counter()
        own = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=None, host="127.0.0.1")
        client = Client(own, set_as_default=False)
        out.append(f"LocalCluster (2 worker processes) started in "
                   f"{time.perf_counter() - t0:.2f} s")
    else:
        client = dask_client(scheduler)
    try:
        local = make_executor("local", workers=1, stop=threading.Event())
        for name, submit, result in (
                ("local", lambda i: local._pool.submit(_noop, i), lambda f: f.result()),
                ("dask", lambda i: client.submit(_noop, i, pure=False),
                 lambda f: f.result())):
            t0 = time.perf_counter()
            for i in range(n_trivial):
                assert result(submit(i)) == i
            dt = (time.perf_counter() - t0) / n_trivial
            out.append(f"trivial task round trip ({name}): {1e3 * dt:.2f} ms per task "
                       f"({n_trivial} tasks)")
        local.close()
        import importlib
        t0 = time.perf_counter()
        client.run(importlib.import_module, "mkt.dem.runner")  # once per worker process
        out.append(f"workers import mkt.dem (once per worker): {time.perf_counter() - t0:.2f} s")
        per: dict[str, list[float]] = {"local": [], "dask": []}
        with tempfile.TemporaryDirectory(prefix="mkt-dem-overhead-") as tmp:
            for rnd in range(rounds):  # alternated: a shared machine's load drifts
                for name in ("local", "dask"):
                    cfg = Path(tmp) / f"{name}{rnd}.toml"
                    cfg.write_text(_TINY.format(out=Path(tmp) / f"{name}{rnd}" / "out",
                                                work=Path(tmp) / f"{name}{rnd}" / "work"))
                    c = load_campaign(cfg)
                    t0 = time.perf_counter()
                    rep = run_campaign(c, progress=False, executor=name,
                                       scheduler=client if name == "dask" else None)
                    per[name].append((time.perf_counter() - t0) / len(c.points))
                    if rep.done != len(c.points):
                        raise RuntimeError(f"overhead campaign ({name}) did not finish: {rep}")
        for name, ts in per.items():
            out.append(f"tiny point (N = 200, 4 chunks of 1 strain) via {name}: "
                       f"{', '.join(f'{t:.2f}' for t in ts)} s per point (2 points at once; "
                       f"{rounds} rounds)")
        d = [b - a for a, b in zip(per["local"], per["dask"])]
        out.append(f"executor overhead per point, dask - local: "
                   f"{', '.join(f'{x:+.2f}' for x in d)} s (min {min(d):+.2f} s)")
    finally:
        client.close()
        if own is not None:
            own.close()
    return out


_TINY = """
name = "overhead"
output = "{out}"
workdir = "{work}"
workers = 2
seed = 10007
[grid]
phi = [0.3, 0.4]
e = [0.9]
mu = [0.0]
[run]
n_particles = 200
kn_star = 1e5
max_gammadot_hat = 1e-2
chunk_strain = 1.0
max_strain = 4.0
min_strain = 4.0
min_steady_strain = 1.0
min_transient_strain = 0.5
target_rel_err = 1e-9
"""
