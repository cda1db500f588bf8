"""Side-by-side speed: the ROM flight simulator against the parent it was trained on.

One run: a ROM of the 500-panel parent (attached flow, built from a 30-s ramps-and-holds snapshot
file, the regularization search and stability check included) is timed while it builds; then the
F-16 flies 60 s at Mach 0.8 at sea level with the ROM as its aerodynamics, compiled in the
executive's loop (100 Hz, the ROM's step; a rudder doublet, LQI return), median of 5; and the
parent runs the same motion prescribed (10 s of it, scaled to 60 s for the ratio).  The paper's
ROM flew 71.2x faster than real time.  The snapshot records come from
``examples/rom/rom_flight.py``'s cache (made on the first run, about 30 s).

Prints one JSON line.  Usage: python benchmarks/bench_rom.py [--panels 500]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
import warnings

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples", "rom"))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--panels", type=int, default=500)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args(argv)
    import numpy as np

    import fightersim as fs
    from fightersim import parent, rom
    from rom_flight import DT, MACH, VT, XCG, doublet, motion_of, record

    from carlson_section_d import design

    train, val = record("train", 0, 30.0, args.panels), record("val", 3, 10.0, args.panels)
    t0 = time.perf_counter()
    model = rom.build(train, validation=val)
    build_s = time.perf_counter() - t0
    f16 = fs.F16(xcg=XCG)
    f16.ground_altitude_ft = None
    aero = model.provider(moment_shift=0.35 - XCG)
    tp = fs.trim(f16, vt=VT, alt=0.0, aero=aero)
    ctl = design(f16, fs.linearize(f16, tp, aero=aero), "half")
    channel, sig, t_close = doublet("rudder", 0.2)
    kw = dict(dt=DT, aero=aero, controller=ctl, inputs={channel: sig}, open_loop={channel: (0.0, t_close)})
    fs.simulate(f16, tp, t_final=1.0, **kw)  # compile, or load the cache
    walls, th = [], None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fs.SimulationWarning)
        for _ in range(args.repeats):
            th = fs.simulate(f16, tp, t_final=60.0, **kw)
            walls.append(th.meta["wall_time_s"])
    solver = parent.UVLM(parent.f16_configuration(args.panels), wake_rows=30, separation=True, mach=MACH)
    t0 = time.perf_counter()
    solver.run(motion_of(th), dt=DT, t_final=10.0)
    parent_60 = (time.perf_counter() - t0) * 6.0
    rom_s = statistics.median(walls)
    print(json.dumps({
        "benchmark": "rom_flight_vs_parent", "n_panels": args.panels, "n_modes": model.n_modes,
        "rom_build_s": build_s, "rom_flight_60s_median_s": rom_s, "rom_flight_60s_best_s": min(walls),
        "rom_real_time_factor": 60.0 / rom_s, "parent_60s_s": parent_60, "parent_real_time_factor": 60.0 / parent_60,
        "rom_vs_parent": parent_60 / rom_s, "completed": bool(th.completed), "paper_rom_real_time_factor": 71.2,
        "max_abs_beta_deg": float(np.abs(th["beta_deg"]).max())}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
