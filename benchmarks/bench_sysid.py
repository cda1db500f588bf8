"""Speed of the identification: equation error on a 20-s record at 100 Hz (Cm on alpha, q_hat,
elevator_deg, with the measured Cm recovered from the record, bounds and the coloured-residual
correction included; and with the regressors Wiener-smoothed), statsmodels' OLS on the same matrix timed beside it (the peer: estimates
and standard errors only; with HAC at the same lags too), and output error of the longitudinal
model (CL and Cm, 10 parameters) on the same record.  Prints one JSON line (best of --repeats).

    python benchmarks/bench_sysid.py [--repeats 7]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

import fightersim as fs
from fightersim import sysid


def _best(fn, repeats):
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return min(out), float(np.median(out))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    import statsmodels.api as sm

    f16 = fs.F16(xcg=0.25)
    tp = fs.trim(f16, vt=500.0, alt=10000.0)
    sig = fs.inputs.multisine(["elevator_deg"], amplitude=1.0, f_min=0.1, f_max=2.0, duration=20.0, dt=0.01,
                              start=0.5)
    th = sysid.corrupt(fs.simulate(f16, tp, t_final=20.0, dt=0.01, inputs=sig), seed=0)
    regs = ["alpha", "q_hat", "elevator_deg"]
    t0 = time.perf_counter()
    sysid.equation_error(th, f16, "Cm", regs)
    first_ee = time.perf_counter() - t0
    ee, ee_med = _best(lambda: sysid.equation_error(th, f16, "Cm", regs), args.repeats)
    ee_smooth, _ = _best(lambda: sysid.equation_error(th, f16, "Cm", regs, regressor_smoothing={}), args.repeats)
    fit = sysid.equation_error(th, f16, "Cm", regs)
    x = fit.meta["builder"](th)
    z = fit.z
    ours_ls, _ = _best(lambda: sysid.ordinary_least_squares(x, z, fit.names), args.repeats)
    sm_ols, _ = _best(lambda: sm.OLS(z, x).fit().bse, args.repeats)
    lag = z.size // 10
    sm_hac, _ = _best(lambda: sm.OLS(z, x).fit(cov_type="HAC", cov_kwds={"maxlags": lag}).bse, args.repeats)
    t0 = time.perf_counter()
    sysid.output_error(th, f16)
    first_oe = time.perf_counter() - t0
    oe, oe_med = _best(lambda: sysid.output_error(th, f16), max(1, args.repeats // 2))
    print(json.dumps({
        "record": "LOFI, 20 s at 100 Hz (2001 samples), noise as FLIGHT_TEST_NOISE",
        "equation_error_ms": round(1e3 * ee, 2), "equation_error_median_ms": round(1e3 * ee_med, 2),
        "equation_error_first_call_ms": round(1e3 * first_ee, 1),
        "equation_error_wiener_smoothed_regressors_ms": round(1e3 * ee_smooth, 2),
        "least_squares_with_colored_bounds_ms": round(1e3 * ours_ls, 2),
        "statsmodels_ols_ms": round(1e3 * sm_ols, 2), "statsmodels_ols_hac_ms": round(1e3 * sm_hac, 2),
        "output_error_s": round(oe, 3), "output_error_median_s": round(oe_med, 3),
        "output_error_first_call_s": round(first_oe, 2),
    }))


if __name__ == "__main__":
    main()
