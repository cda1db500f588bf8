"""Identification truth tests on the HIFI tables at the COMSAC paper's condition (Mach 0.6, 10,000 ft).

One closed-loop flight (the F-16 FLCS, an orthogonal multisine injected after it on the elevator,
aileron and rudder), corrupted 20 times with the default flight-test noise; equation error with
the regressors smoothed (Wiener) estimates the derivatives, checked against the tables' local
derivatives by central differences at the trim point.  The leading-edge flap follows alpha
through its lead-lag: it is a regressor (``lef_deg``) of the longitudinal models, so the
estimated alpha derivatives are those at a fixed flap, as the central differences are taken.
The lateral derivatives of the tables vary with alpha (their tables are in alpha, and the flap
follows alpha), and Cn has an elevator term (its table is in alpha, beta and the elevator): the
lateral models carry those terms as perturbations from trim (``dalpha = alpha - alpha_trim``), so
that the linear terms stay the derivatives at the trim point.  Without them the estimates are
as close (within 2.4 %), but the residual keeps a deterministic part that the coloured-residual
bound counts and the scatter over noise seeds does not (bound / scatter 2.3-3.8 for Cl_beta,
Cl_p, Cl_da, Cn_beta; see docs/sysid.md).
A second flight (another multisine seed) and a pitch and a yaw doublet through the FLCS validate
the six coefficient models.
"""

from __future__ import annotations

import numpy as np
import pytest

import fightersim as fs
import fightersim.sysid as sysid

AMPLITUDE = {"elevator_deg": 4.0, "aileron_deg": 3.0, "rudder_deg": 3.0}
MODELS = {
    "CL": ["alpha", "q_hat", "elevator_deg", "lef_deg"],
    "Cm": ["alpha", "q_hat", "elevator_deg", "lef_deg"],
    "Cl": ["beta", "p_hat", "r_hat", "aileron_deg", "rudder_deg", "beta*dalpha", "p_hat*dalpha", "aileron_deg*dalpha"],
    "Cn": ["beta", "p_hat", "r_hat", "aileron_deg", "rudder_deg", "elevator_deg", "p_hat*dalpha"],
}
CHECKED = [("Cm", "alpha"), ("Cm", "q_hat"), ("Cm", "elevator_deg"), ("CL", "alpha"), ("Cl", "beta"), ("Cl", "p_hat"),
           ("Cl", "aileron_deg"), ("Cn", "beta"), ("Cn", "r_hat"), ("Cn", "rudder_deg")]
N_SEEDS = 20


def _fly(f16, tp, seed):
    sig = fs.inputs.multisine(list(AMPLITUDE), amplitude=AMPLITUDE, f_min=0.1, f_max=2.0, duration=20.0, dt=0.01,
                              start=1.0, seed=seed)
    th = fs.simulate(f16, tp, t_final=22.0, dt=0.01, controller=fs.control.F16FLCS(), inputs=sig)
    assert th.completed
    return th


def _perturbations(th, tp):
    """The record with ``dalpha``, the angle of attack less its trim value (rad)."""
    channels = {c: th[c] for c in th.channels}
    channels["dalpha"] = th["alpha"] - tp.x[1]
    return fs.TimeHistory(th.t, channels, dict(th.units, dalpha="rad"), th.meta)


@pytest.fixture(scope="module")
def flights(hifi_data):
    from fightersim.atmosphere import adc

    f16 = fs.F16(aero="hifi", xcg=0.35, hifi_data=hifi_data)
    tp = fs.trim(f16, vt=0.6 / adc(1.0, 10000.0)[0], alt=10000.0)
    return f16, tp, _fly(f16, tp, 0), _fly(f16, tp, 7)


def _local_derivatives(f16, tp, lef0):
    """The tables' derivatives at the trim point, flap held at its trim position."""
    from fightersim.aircraft.f16.hifi import hifi_coefficients

    x0, u0, vt, h = tp.x, tp.u, tp.x[0], 1e-2
    base = dict(a=np.degrees(x0[1]), b=np.degrees(x0[2]), el=u0[1], ail=u0[2], rud=u0[3], p=0.0, q=0.0, r=0.0)

    def c(**kw):
        s = dict(base, **kw)
        return np.array(hifi_coefficients(f16.hifi_tables, s["a"], s["b"], s["el"], s["ail"], s["rud"], lef0,
                                          s["p"], s["q"], s["r"], vt, f16.xcg))

    def d(key, scale):
        return (c(**{key: base[key] + h}) - c(**{key: base[key] - h})) / (2 * h) * scale

    per_rad, ca, sa = np.degrees(1.0), np.cos(x0[1]), np.sin(x0[1])
    da, db = d("a", per_rad), d("b", per_rad)
    dp, dq, dr = d("p", 2 * vt / f16.span), d("q", 2 * vt / f16.chord), d("r", 2 * vt / f16.span)
    return {("Cm", "alpha"): da[4], ("Cm", "q_hat"): dq[4], ("Cm", "elevator_deg"): d("el", 1.0)[4],
            ("CL", "alpha"): -da[2] * ca + da[0] * sa, ("Cl", "beta"): db[3], ("Cl", "p_hat"): dp[3],
            ("Cl", "aileron_deg"): d("ail", 1.0)[3], ("Cn", "beta"): db[5], ("Cn", "r_hat"): dr[5],
            ("Cn", "rudder_deg"): d("rud", 1.0)[5]}


@pytest.fixture(scope="module")
def seeds(flights):
    """Estimates and bounds of the checked derivatives over 20 noise seeds of one flight."""
    f16, tp, th, _ = flights
    est, se, se_white = {}, {}, {}
    fits0 = {}
    for seed in range(N_SEEDS):
        noisy = _perturbations(sysid.corrupt(th, seed=seed), tp)
        for out, regs in MODELS.items():
            fit = sysid.equation_error(noisy, f16, out, regs, regressor_smoothing={})
            if seed == 0:
                fits0[out] = fit
            for o, k in CHECKED:
                if o == out:
                    est.setdefault((o, k), []).append(fit.estimates[k])
                    se.setdefault((o, k), []).append(fit.std_errors[k])
                    se_white.setdefault((o, k), []).append(fit.std_errors_white[k])
    truth = _local_derivatives(f16, tp, float(th["lef_deg"][0]))
    arr = {k: (np.array(est[k]), np.array(se[k]), np.array(se_white[k])) for k in CHECKED}
    return truth, arr, fits0


def test_estimates_within_5_percent_of_the_tables(seeds):
    truth, arr, _ = seeds
    # measured (20 seeds, mean): Cm_alpha -1.8 %, Cm_q +0.7, Cm_de +1.2, CL_alpha -3.8, Cl_beta -0.7, Cl_p +0.2,
    # Cl_da +0.0, Cn_beta +1.8, Cn_r +0.8, Cn_dr +0.1
    for key in CHECKED:
        e, s, _ = arr[key]
        for value, bound in ((e[0], s[0]), (e.mean(), s.mean())):  # one seed, and the mean over seeds
            tol = max(0.05 * abs(truth[key]), 2.0 * bound)
            assert abs(value - truth[key]) < tol, (key, value, truth[key], bound)


def test_bounds_against_the_scatter_over_seeds(seeds):
    _, arr, _ = seeds
    ratio = {k: arr[k][1].mean() / arr[k][0].std(ddof=1) for k in CHECKED}
    white = {k: arr[k][2].mean() / arr[k][0].std(ddof=1) for k in CHECKED}
    # measured: Cm_alpha 1.90, Cm_q 1.71, Cm_de 1.83, CL_alpha 1.11, Cl_beta 1.74, Cl_p 1.80, Cl_da 1.27,
    # Cn_beta 1.65, Cn_r 1.16, Cn_dr 1.10; the plain s^2 (X'X)^-1 bounds are too small where the
    # residuals are coloured
    for k in CHECKED:
        assert 0.5 < ratio[k] < 2.0, (k, ratio[k], white[k])
    assert min(white.values()) < 0.8  # without the correction some bound is optimistic


VALIDATION_MODELS = dict(MODELS, CX=["alpha", "q_hat", "elevator_deg", "lef_deg", "alpha^2", "elevator_deg^2"],
                         CZ=["alpha", "q_hat", "elevator_deg", "lef_deg"],
                         CY=["beta", "p_hat", "r_hat", "aileron_deg", "rudder_deg"])


def _validation_nrmse(f16, tp, th, validation, outputs):
    noisy = _perturbations(sysid.corrupt(th, seed=0), tp)
    validation = _perturbations(validation, tp)
    scores = {}
    for out in outputs:
        fit = sysid.equation_error(noisy, f16, out, VALIDATION_MODELS[out], regressor_smoothing={})
        reference = sysid.measured_coefficient(validation, f16, out)  # the tables flown, as the paper's ATLAS data
        scores[out] = fs.metrics.nrmse(reference, fit.predict(validation))
    return scores


def test_validation_on_another_multisine(flights):
    f16, tp, th, th_val = flights
    scores = _validation_nrmse(f16, tp, th, th_val, ("CX", "CY", "CZ", "Cl", "Cm", "Cn", "CL"))
    # measured: CX 0.962, CY 0.990, CZ 0.995, CL 0.996, Cl 0.998, Cm 0.998, Cn 0.997 (the paper's Table 6:
    # 0.84 for Cl and Cn)
    for out, nrmse in scores.items():
        assert nrmse >= 0.95, (out, nrmse, scores)


def test_validation_on_doublets(flights):
    f16, tp, th, _ = flights
    flcs = fs.control.F16FLCS()
    pitch = fs.simulate(f16, tp, t_final=8.0, dt=0.01, controller=flcs,
                        inputs={"pitch_stick": fs.inputs.doublet(0.2, start=1.0, width=1.0)})
    yaw = fs.simulate(f16, tp, t_final=8.0, dt=0.01, controller=fs.control.F16FLCS(),
                      inputs={"pedal": fs.inputs.doublet(0.3, start=1.0, width=1.0)})
    scores = {**_validation_nrmse(f16, tp, th, pitch, ("CX", "CZ", "CL", "Cm")),
              **_validation_nrmse(f16, tp, th, yaw, ("CY", "Cl", "Cn"))}
    # measured: pitch doublet CX 0.965, CZ 0.993, CL 0.994, Cm 0.988; yaw doublet CY 0.997, Cl 0.994, Cn 0.990
    for out, nrmse in scores.items():
        assert nrmse >= 0.95, (out, nrmse, scores)
