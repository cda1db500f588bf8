"""fightersim.sysid: instrumentation errors, data compatibility, Wiener smoothing, output error,
frequency-domain equation error, and least squares held against statsmodels and the textbook formula."""

from __future__ import annotations

import numpy as np
import pytest

import fightersim as fs
import fightersim.sysid as sysid
from fightersim.errors import InputError


@pytest.fixture(scope="module")
def lofi_multisine():
    """A LOFI flight at a statically stable cg (0.25 cbar), open loop, a 20-s elevator multisine at 100 Hz."""
    f16 = fs.F16(xcg=0.25)
    tp = fs.trim(f16, vt=500.0, alt=10000.0)
    sig = fs.inputs.multisine(["elevator_deg"], amplitude=1.0, f_min=0.1, f_max=2.0, duration=20.0, dt=0.01,
                              start=0.5)
    th = fs.simulate(f16, tp, t_final=20.0, dt=0.01, inputs=sig)
    assert th.completed
    return f16, tp, th


def _lofi_local(f16, tp):
    """The LOFI tables' local Cm and CL derivatives at the trim point (central differences)."""
    from fightersim.aircraft.f16 import constants as K
    from fightersim.aircraft.f16.lofi import LOFI_TABLES, lofi_coefficients

    a0, el0, vt, h = np.degrees(tp.x[1]), tp.u[1], tp.x[0], 1e-3

    def c(a=a0, q=0.0, el=el0):
        return np.array(lofi_coefficients(LOFI_TABLES, a, 0.0, el, 0.0, 0.0, 0.0, q, 0.0, vt, f16.xcg, K.B, K.CBAR,
                                          K.XCGR))

    ca, sa = np.cos(tp.x[1]), np.sin(tp.x[1])
    da = (c(a=a0 + h) - c(a=a0 - h)) / (2 * h) * np.degrees(1.0)
    dq = (c(q=h) - c(q=-h)) / (2 * h) * (2 * vt / f16.chord)
    de = (c(el=el0 + h) - c(el=el0 - h)) / (2 * h)
    return {"Cm_alpha": da[4], "Cm_q_hat": dq[4], "Cm_elevator_deg": de[4], "CL_alpha": -da[2] * ca + da[0] * sa,
            "CL_elevator_deg": -de[2] * ca + de[0] * sa}


# -- instrumentation errors ------------------------------------------------------------------
def test_corrupt_noise_bias_scale_delay(lofi_multisine):
    _, _, th = lofi_multisine
    n = sysid.corrupt(th, seed=4)
    for ch in ("alpha", "q", "nz", "elevator_deg"):  # the default levels, measured back
        assert np.std(n[ch] - th[ch]) == pytest.approx(sysid.FLIGHT_TEST_NOISE[ch], rel=0.05)
    np.testing.assert_allclose(n["alpha_deg"], np.degrees(n["alpha"]))  # both spellings, one measurement
    np.testing.assert_array_equal(n["thrust_lbf"], th["thrust_lbf"])  # not a sensor
    again = sysid.corrupt(th, seed=4)
    np.testing.assert_array_equal(again["q"], n["q"])
    b = sysid.corrupt(th, noise=None, bias={"q": 0.01}, scale={"alpha": 0.1}, delay={"elevator_deg": 0.05})
    np.testing.assert_allclose(b["q"] - th["q"], 0.01)
    np.testing.assert_allclose(b["alpha"], 1.1 * th["alpha"])
    np.testing.assert_allclose(b["elevator_deg"][5:], th["elevator_deg"][:-5], atol=1e-9)  # 5 samples late
    assert b.meta["instrumentation"]["delay"] == {"elevator_deg": 0.05}
    with pytest.raises(InputError, match="channel 'alpha_vane'"):
        sysid.corrupt(th, noise={"alpha_vane": 0.001})
    with pytest.raises(InputError, match="'alpha_deg', which is recomputed from 'alpha'"):
        sysid.corrupt(th, bias={"alpha_deg": 0.1})
    with pytest.raises(InputError, match=r"noise\['q'\]"):
        sysid.corrupt(th, noise={"q": -1.0})
    with pytest.raises(InputError, match="channel 'q' has 10 samples and the time base 2001"):
        sysid.corrupt({"t": th.t, "q": th["q"][:10]})


# -- data compatibility ----------------------------------------------------------------------
def test_kinematics_reconstruct_the_clean_flight(lofi_multisine):
    _, _, th = lofi_multisine
    rec = sysid.reconstruct_kinematics(th)
    for ch, tol in (("alpha", 2e-5), ("beta", 1e-6), ("theta", 2e-5), ("phi", 1e-6)):
        assert np.max(np.abs(rec[ch] - th[ch])) < tol, ch
    assert np.max(np.abs(rec["vt"] - th["vt"])) < 0.05  # ft/s over 20 s


def test_compatibility_check_finds_the_instrument_errors(lofi_multisine):
    _, _, th = lofi_multisine
    errors = {"nz": 0.01, "nx": 0.004, "q": 0.002, "p": -0.001}
    n = sysid.corrupt(th, bias=errors, scale={"alpha": 0.05}, seed=3)
    res = sysid.compatibility_check(n, estimate=("bias_nx", "bias_nz", "bias_p", "bias_q", "scale_alpha"))
    truth = {"bias_nz": 0.01, "bias_nx": 0.004, "bias_q": 0.002, "bias_p": -0.001, "scale_alpha": 0.05}
    for k, v in truth.items():
        assert abs(res.estimates[k] - v) < max(4 * res.std_errors[k], 0.05 * abs(v)), (k, res.estimates[k], v)
    # after the fit the residuals are the sensors' noise; before it the biases dominate
    assert res.residual_rms["alpha"] == pytest.approx(sysid.FLIGHT_TEST_NOISE["alpha"], rel=0.2)
    assert res.residual_rms_uncorrected["theta"] > 10 * res.residual_rms["theta"]
    assert "bias_nz" in res.table()
    with pytest.raises(InputError, match="'bias_vt'"):
        sysid.compatibility_check(n, estimate=("bias_vt",))


# -- smoothing -------------------------------------------------------------------------------
def test_wiener_smoother_finds_the_band_and_removes_the_noise():
    dt = 0.01
    t = np.arange(0, 20.0, dt)
    clean = np.sin(2 * np.pi * 0.5 * t) + 0.4 * np.sin(2 * np.pi * 1.5 * t + 1.0) + 0.1 * t
    noisy = clean + np.random.default_rng(0).normal(0, 0.05, t.size)
    cut = sysid.wiener_cutoff(noisy, dt)
    assert 1.5 <= cut < 3.0  # the highest line is 1.5 Hz
    smooth, slope = sysid.smooth_derivative(noisy, dt, method="wiener")
    inner = slice(50, -50)
    assert np.std((smooth - clean)[inner]) < 0.3 * 0.05  # the noise outside the band is gone (0.21 left)
    true_slope = np.pi * np.cos(np.pi * t) + 0.4 * 3 * np.pi * np.cos(3 * np.pi * t + 1.0) + 0.1
    assert np.std((slope - true_slope)[inner]) < 0.05 * np.std(true_slope)
    rec = sysid.smooth_record({"t": t, "x": noisy, "y": noisy.copy()}, ["x"])
    np.testing.assert_array_equal(rec["y"], noisy)
    np.testing.assert_allclose(rec["x"], smooth)


# -- least squares against statsmodels and the textbook --------------------------------------
def test_ols_matches_statsmodels_and_the_textbook():
    sm = pytest.importorskip("statsmodels.api")
    from scipy.signal import lfilter

    rng = np.random.default_rng(7)
    n = 2000
    t = np.arange(n) * 0.01
    x = np.column_stack([np.ones(n), np.sin(2 * np.pi * 0.3 * t), np.sign(np.sin(2 * np.pi * 0.11 * t))])
    theta = np.array([0.2, -1.0, 0.5])
    v = 0.05 * lfilter([1.0], [1.0, -0.9], rng.normal(size=n))  # coloured, AR(1)
    z = x @ theta + v
    ours = sysid.ordinary_least_squares(x, z, ("bias", "x1", "x2"), max_lag=50)
    ref = sm.OLS(z, x).fit()
    # textbook (SIDPAC lesq): p = (X'X)^-1 X'z, s^2 = r'r/(N-np), CRB = s^2 (X'X)^-1
    p = np.linalg.solve(x.T @ x, x.T @ z)
    s2 = np.sum((z - x @ p) ** 2) / (n - 3)
    np.testing.assert_allclose(ours.parameters, p, rtol=1e-10)
    np.testing.assert_allclose(ref.params, p, rtol=1e-10)
    np.testing.assert_allclose(np.sqrt(np.diag(ours.covariance)), np.sqrt(np.diag(s2 * np.linalg.inv(x.T @ x))))
    np.testing.assert_allclose(np.sqrt(np.diag(ours.covariance)), ref.bse, rtol=1e-10)
    # coloured residuals: ours (Morelli's form, Bartlett lags) against Newey-West HAC at the same lags
    hac = sm.OLS(z, x).fit(cov_type="HAC", cov_kwds={"maxlags": 50, "use_correction": False})
    ratio = np.sqrt(np.diag(ours.covariance_colored)) / hac.bse
    assert np.all((ratio > 0.8) & (ratio < 1.25)), ratio
    assert np.all(ours.std_errors["x1"] > 2 * ours.std_errors_white["x1"])  # the correction matters here
    for name, truth in zip(("bias", "x1", "x2"), theta):  # and is honest about the truth
        assert abs(ours.estimates[name] - truth) < 3 * ours.std_errors[name]


# -- output error ----------------------------------------------------------------------------
def test_output_error_recovers_the_lofi_derivatives(lofi_multisine):
    f16, tp, th = lofi_multisine
    n = sysid.corrupt(th, seed=2)
    res = sysid.output_error(n, f16)
    local = _lofi_local(f16, tp)
    for name, truth in local.items():
        assert res.estimates[name] == pytest.approx(truth, rel=0.05), (name, res.estimates[name], truth)
    # the residuals are the sensors' noise: the model flies the measured response
    assert res.sigma["alpha"] == pytest.approx(sysid.FLIGHT_TEST_NOISE["alpha"], rel=0.3)
    assert res.sigma["q"] == pytest.approx(sysid.FLIGHT_TEST_NOISE["q"], rel=0.3)
    assert "Cm_alpha" in res.table()
    # the bounds against the scatter over noise seeds (measured, 6 seeds: 0.87-1.53 for the plain bound,
    # about twice that corrected for coloured residuals)
    runs = [sysid.output_error(sysid.corrupt(th, seed=s), f16) for s in range(3, 9)]
    for name in local:
        scatter = np.std([r.estimates[name] for r in runs], ddof=1)
        assert 0.4 < res.std_errors[name] / scatter < 2.5, name
        assert res.std_errors_colored[name] > res.std_errors[name]
    bounded = sysid.output_error(n, f16, bounds={"Cm_q_hat": (-20.0, 0.0)})
    assert bounded.info["method"] == "trf"
    assert bounded.estimates["Cm_alpha"] == pytest.approx(res.estimates["Cm_alpha"], rel=1e-3)
    with pytest.raises(InputError, match="cm_regressors must include q_hat"):
        sysid.output_error(n, f16, cm_regressors=("alpha", "elevator_deg"))
    with pytest.raises(InputError, match="'alpha\\^2' reads alpha or q"):
        sysid.output_error(n, f16, cl_regressors=("alpha", "q_hat", "alpha^2"))
    with pytest.raises(InputError, match="bounds name 'Cm_de'"):
        sysid.output_error(n, f16, bounds={"Cm_de": (-1, 0)})


# -- frequency domain ------------------------------------------------------------------------
def test_frequency_domain_state_equations_match_python_control():
    control = pytest.importorskip("control")
    a = np.array([[-1.2, 0.98], [-8.0, -1.5]])
    b = np.array([[-0.002], [-0.2]])
    truth = control.ss(a, b, np.eye(2), np.zeros((2, 1)))
    dt = 0.01
    t = np.arange(0.0, 20.0, dt)
    sig = fs.inputs.multisine(["elevator_deg"], amplitude=2.0, f_min=0.1, f_max=2.0, duration=20.0, dt=dt)
    u = np.array([sig["elevator_deg"](ti) for ti in t])
    y = control.forced_response(truth, t, u).outputs
    fits = []
    for seed in range(2):
        rng = np.random.default_rng(seed)
        rec = {"t": t, "alpha": y[0] + rng.normal(0, 8.7e-4, t.size), "q": y[1] + rng.normal(0, 8.7e-4, t.size),
               "elevator_deg": u}
        fits.append(sysid.linear_model_frequency_domain(rec, ["alpha", "q"], ["elevator_deg"],
                                                        sysid.frequency_grid(0.1, 2.0, 20.0)))
    m = fits[0]
    assert np.all(np.abs(m.a - a) < 4 * m.a_std) and np.all(np.abs(m.b - b) < 4 * m.b_std)
    assert np.all(np.abs(m.a - a) < 0.02 * np.abs(a))
    w = 2 * np.pi * np.array([0.2, 1.0, 2.0])
    est = control.frequency_response(m.to_control(), w)
    ref = control.frequency_response(truth, w)
    np.testing.assert_allclose(np.abs(est.complex), np.abs(ref.complex), rtol=0.03)
    fit = sysid.frequency_domain_equation_error(rec, "q", ["alpha", "q", "elevator_deg"],
                                                sysid.frequency_grid(0.1, 2.0, 20.0), derivative=True)
    assert fit.r2 > 0.99 and "elevator_deg" in fit.table()
    with pytest.raises(InputError, match="Nyquist"):
        sysid.frequency_domain_equation_error(rec, "q", ["alpha"], [60.0], derivative=True)
    rec2 = dict(rec, u2=2.0 * u)
    with pytest.raises(InputError, match=r"collinear regressors: \{elevator_deg, u2\}"):
        sysid.frequency_domain_equation_error(rec2, "q", ["alpha", "elevator_deg", "u2"], [0.2, 0.4, 0.6, 0.8])
    with pytest.raises(InputError, match="pass aircraft="):
        sysid.frequency_domain_equation_error(rec, "Cm", ["alpha"], [0.2, 0.4])


# -- bad input, the record level -------------------------------------------------------------
def test_bad_records_name_the_channel(lofi_multisine):
    f16, _, th = lofi_multisine
    rec = {"t": th.t, **{c: th[c].copy() for c in ("q", "p", "r", "qbar", "alpha", "vt", "elevator_deg")}}
    with pytest.raises(InputError, match="channel 'lef_deg' is not in the record"):
        sysid.equation_error(rec, f16, "Cm", ["alpha", "lef_deg"])
    bad = dict(rec, elevator_deg=rec["elevator_deg"].copy())
    bad["elevator_deg"][123] = np.nan
    with pytest.raises(InputError, match="channel 'elevator_deg' has 1 non-finite sample.*index 123"):
        sysid.equation_error(bad, f16, "Cm", ["alpha", "elevator_deg"])
    short = dict(rec, elevator_deg=rec["elevator_deg"][:-3])
    with pytest.raises(InputError, match="different lengths"):
        sysid.equation_error(short, f16, "Cm", ["alpha", "elevator_deg"])
    slow = {k: v[::2] for k, v in rec.items()}  # another rate: stacked records are each checked
    fit = sysid.equation_error([rec, slow], f16, "Cm", ["alpha", "q_hat", "elevator_deg"])
    assert fit.n == th.t.size + slow["t"].size
    mixed = dict(rec, t=np.concatenate([rec["t"][:100], rec["t"][100:] * 1.001]))
    with pytest.raises(InputError, match="not uniformly sampled"):
        sysid.equation_error(mixed, f16, "Cm", ["alpha"])
    twin = dict(rec, stab_deg=rec["elevator_deg"] * 1.0)
    with pytest.raises(InputError, match=r"collinear regressors: \{elevator_deg, stab_deg\}"):
        sysid.equation_error(twin, f16, "Cm", ["alpha", "elevator_deg", "stab_deg"])
    with pytest.raises(InputError, match="channel 'nx' is not in the record"):
        sysid.compatibility_check(rec)
