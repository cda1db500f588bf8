"""Speed of the vortex-lattice parent (prints one JSON line).

Figures: compile/first-call time; per-step time on the F-16 configuration with about
500 bound panels and a 30-row wake, prescribed and free wake, with the fuselage (the
default) and without it (``body=False``, the thin-surface lattice) and the ratio; an 18 s ramp-and-hold
maneuver of all F-16 variables at dt = 0.01 s with the HDF5 snapshot file written.
Optionally (``--ptera``) the pterasoftware side by side of bench_parent_ptera.py.

Run: ``python benchmarks/bench_parent.py [--ptera] [--threads N]``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

import numpy as np


def _per_step(solver, motion, dt, n_warm, n_steps):
    from fightersim.parent import Motion  # noqa: F401

    solver.run(motion, dt=dt, t_final=n_warm * dt)  # fills caches, same code path
    times = []
    for _ in range(3):
        res = solver.run(motion, dt=dt, t_final=n_steps * dt)
        times.append(res.wall_time / res.n_steps)
    return min(times), float(np.median(times))


def _per_step_pair(a, b, motion, dt, n_warm, n_steps, repeats=5):
    """Per-step times of two solvers measured alternately (a shared machine's load drifts)."""
    for s in (a, b):
        s.run(motion, dt=dt, t_final=n_warm * dt)
    ta, tb = [], []
    for _ in range(repeats):
        for s, out in ((a, ta), (b, tb)):
            res = s.run(motion, dt=dt, t_final=n_steps * dt)
            out.append(res.wall_time / res.n_steps)
    return (min(ta), float(np.median(ta))), (min(tb), float(np.median(tb)))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--ptera", action="store_true", help="also run bench_parent_ptera.py (needs a venv)")
    ap.add_argument("--threads", type=int, default=None, help="numba threads (default: all)")
    ap.add_argument("--n-panels", type=int, default=500)
    args = ap.parse_args()
    import numba

    if args.threads:
        numba.set_num_threads(args.threads)
    load0 = round(os.getloadavg()[0], 2)
    t0 = time.perf_counter()
    from fightersim import parent
    from fightersim.signals.ramps_and_holds import ramps_and_holds

    mesh = parent.f16_configuration(args.n_panels)
    first = parent.UVLM(mesh, wake_rows=30)
    first.run(parent.Motion.steady(500.0, 5.0), dt=0.01, t_final=0.02)
    first_call = time.perf_counter() - t0

    # steady-state wake of 30 rows: a 30-step warm-up, then timed steps
    mot = parent.Motion.pitch_oscillation(500.0, 5.0, 3.0, 1.0, 2.0)
    # with the fuselage (the default) and the thin-surface lattice (body=False), alternately
    thin = parent.f16_configuration(args.n_panels, body=False)
    pres, pres_thin = _per_step_pair(parent.UVLM(mesh, wake_rows=30), parent.UVLM(thin, wake_rows=30), mot, 0.01,
                                     30, 60)
    free, free_thin = _per_step_pair(parent.UVLM(mesh, wake_rows=30, free_wake=True),
                                     parent.UVLM(thin, wake_rows=30, free_wake=True), mot, 0.01, 30, 30)
    pres32 = _per_step(parent.UVLM(mesh, wake_rows=30, wake_precision="float32"), mot, 0.01, 30, 60)
    free32 = _per_step(parent.UVLM(mesh, wake_rows=30, free_wake=True, wake_precision="float32"), mot, 0.01, 30, 30)

    spec = {
        "alpha_deg": {"range": (0.0, 20.0), "rate": (5.0, 30.0), "hold": (0.3, 1.5)},
        "beta_deg": {"range": (-5.0, 5.0), "rate": (2.0, 10.0), "hold": (0.3, 1.5)},
        "p": {"range": (-0.5, 0.5), "rate": (0.5, 2.0), "hold": (0.3, 1.5)},
        "q": {"range": (-0.2, 0.2), "rate": (0.2, 1.0), "hold": (0.3, 1.5)},
        "r": {"range": (-0.1, 0.1), "rate": (0.1, 0.5), "hold": (0.3, 1.5)},
        "speed": {"range": (400.0, 600.0), "rate": (10.0, 50.0), "hold": (0.5, 2.0)},
        "elevator_deg": {"range": (-10.0, 10.0), "rate": (10.0, 60.0), "hold": (0.2, 1.0)},
        "aileron_deg": {"range": (-10.0, 10.0), "rate": (10.0, 80.0), "hold": (0.2, 1.0)},
        "rudder_deg": {"range": (-10.0, 10.0), "rate": (10.0, 120.0), "hold": (0.2, 1.0)},
        "lef_deg": {"range": (0.0, 20.0), "rate": (5.0, 25.0), "hold": (0.5, 2.0)},
    }
    t, ch = ramps_and_holds(18.0, 0.01, spec, seed=0)
    man = parent.Motion.from_ramps_and_holds(t, ch)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "maneuver.h5")
        tm = time.perf_counter()
        res = parent.UVLM(mesh, wake_rows=30, separation=True).run(man, dt=0.01, t_final=18.0, snapshot_path=path)
        maneuver_wall = time.perf_counter() - tm
        h5_mb = os.path.getsize(path) / 1e6
    out = {
        "benchmark": "bench_parent",
        "machine": {"python": platform.python_version(), "cpus": os.cpu_count(), "numba_threads": numba.get_num_threads(),
                    "load_average_1min_at_start": load0},
        "n_panels": mesh.n_panels, "wake_rows": 30,
        "first_call_s": round(first_call, 3),
        "prescribed_ms_per_step": round(1e3 * pres[0], 2), "prescribed_ms_per_step_median": round(1e3 * pres[1], 2),
        "free_ms_per_step": round(1e3 * free[0], 2), "free_ms_per_step_median": round(1e3 * free[1], 2),
        "thin_n_panels": thin.n_panels,
        "prescribed_no_body_ms_per_step": round(1e3 * pres_thin[0], 2),
        "prescribed_no_body_ms_per_step_median": round(1e3 * pres_thin[1], 2),
        "free_no_body_ms_per_step": round(1e3 * free_thin[0], 2),
        "body_cost_prescribed": round(pres[0] / pres_thin[0] - 1.0, 3),
        "body_cost_free": round(free[0] / free_thin[0] - 1.0, 3),
        "prescribed_f32_ms_per_step": round(1e3 * pres32[0], 2), "free_f32_ms_per_step": round(1e3 * free32[0], 2),
        "maneuver_18s_steps": int(res.n_steps), "maneuver_18s_wall_s": round(maneuver_wall, 2),
        "maneuver_snapshot_MB": round(h5_mb, 1),
        "targets": {"prescribed_ms": 8.0, "free_ms": 30.0, "maneuver_s": 20.0},
    }
    if args.ptera:
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bench_parent_ptera.py")
        r = subprocess.run([sys.executable, script], capture_output=True, text=True)
        try:
            out["ptera"] = json.loads(r.stdout.strip().splitlines()[-1])
        except (IndexError, json.JSONDecodeError):
            out["ptera"] = {"error": (r.stderr or r.stdout)[-500:]}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
