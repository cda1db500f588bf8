"""Data compatibility: are a record's accelerations, rates and air data one consistent flight?

A flight test records the same motion twice: the accelerometers and rate gyros (whose
integrals are the motion) and the air-data vanes, the airspeed and the attitude (the
motion itself).  Before any coefficient is estimated the two are reconciled (Klein &
Morelli, *Aircraft System Identification*, ch. 10): the rigid-body kinematics are integrated
from the measured specific forces and rates, less their unknown biases,

    u' = r v - q w - g sin(theta) + g ax          phi'   = p + tan(theta) (q sin(phi) + r cos(phi))
    v' = p w - r u + g cos(theta) sin(phi) + g ay  theta' = q cos(phi) - r sin(phi)
    w' = q u - p v + g cos(theta) cos(phi) + g az

(``ax = nx - b_nx``, ``ay = ny - b_ny``, ``az = -(nz - b_nz)``: this package's ``nz`` is
positive up; ``p = p_m - b_p`` ...), and the reconstructed ``vt = |(u, v, w)|``,
``alpha = atan(w/u)``, ``beta = asin(v/vt)``, ``phi``, ``theta`` are fitted to the measured
ones by output error (:func:`scipy.optimize.least_squares`), with vane scale factors
(``alpha_m = (1 + k_alpha) alpha``; a vane reads the local, upwashed flow) and the initial
conditions.  Every residual is weighted by the inverse of its output's RMS residual,
re-estimated until the weights settle (Morelli & Klein's relaxation), and the
Cramer-Rao bounds are ``sqrt(diag((J' W J)^-1))``.  The accelerometers are taken at the
centre of gravity.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._numba import njit
from ..errors import InputError
from .records import channel, sample_interval, time_base

__all__ = ["CompatibilityResult", "compatibility_check", "reconstruct_kinematics", "COMPATIBILITY_PARAMETERS"]

#: the parameters a compatibility check can estimate (instrument errors), units in brackets
COMPATIBILITY_PARAMETERS = {
    "bias_nx": "g", "bias_ny": "g", "bias_nz": "g", "bias_p": "rad/s", "bias_q": "rad/s", "bias_r": "rad/s",
    "scale_alpha": "-", "scale_beta": "-", "bias_alpha": "rad", "bias_beta": "rad",
}
_INITIAL = ("vt0", "alpha0", "beta0", "phi0", "theta0")
_OUTPUTS = ("vt", "alpha", "beta", "phi", "theta")
_DEFAULT = ("bias_nx", "bias_ny", "bias_nz", "bias_p", "bias_q", "bias_r", "scale_alpha", "scale_beta")


@njit(cache=True)
def _rates(s, ax, ay, az, p, q, r, g):
    u, v, w, phi, theta = s[0], s[1], s[2], s[3], s[4]
    sp, cp, st, ct = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta)
    out = np.empty(5)
    out[0] = r * v - q * w - g * st + g * ax
    out[1] = p * w - r * u + g * ct * sp + g * ay
    out[2] = q * u - p * v + g * ct * cp + g * az
    out[3] = p + st / ct * (q * sp + r * cp)
    out[4] = q * cp - r * sp
    return out


@njit(cache=True)
def _integrate(dt, ax, ay, az, p, q, r, s0, g):
    """RK4 over the samples; inputs at the half step are the mean of the two samples."""
    n = ax.size
    states = np.empty((n, 5))
    s = s0.copy()
    states[0] = s
    for i in range(n - 1):
        axm, aym, azm = 0.5 * (ax[i] + ax[i + 1]), 0.5 * (ay[i] + ay[i + 1]), 0.5 * (az[i] + az[i + 1])
        pm, qm, rm = 0.5 * (p[i] + p[i + 1]), 0.5 * (q[i] + q[i + 1]), 0.5 * (r[i] + r[i + 1])
        k1 = _rates(s, ax[i], ay[i], az[i], p[i], q[i], r[i], g)
        k2 = _rates(s + 0.5 * dt * k1, axm, aym, azm, pm, qm, rm, g)
        k3 = _rates(s + 0.5 * dt * k2, axm, aym, azm, pm, qm, rm, g)
        k4 = _rates(s + dt * k3, ax[i + 1], ay[i + 1], az[i + 1], p[i + 1], q[i + 1], r[i + 1], g)
        s = s + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        states[i + 1] = s
    return states


def reconstruct_kinematics(record, biases: dict | None = None, initial: dict | None = None,
                           g: float = 32.17) -> dict:
    """The air data and attitude the accelerations and rates imply, integrated from the start.

    Parameters
    ----------
    record : TimeHistory or mapping
        Needs ``t, nx, ny, nz`` (g, ``nz`` up), ``p, q, r`` (rad/s) and, unless
        ``initial`` gives them, ``vt, alpha, beta, phi, theta`` at the first sample.
    biases : dict, optional
        Instrument biases removed before integrating (``bias_nx`` ... ``bias_r``).
    initial : dict, optional
        ``vt0`` (ft/s), ``alpha0, beta0, phi0, theta0`` (rad); default the record's first sample.
    g : float
        Gravity (ft/s^2) the load factors are expressed in.

    Returns
    -------
    dict of str -> ndarray
        ``vt, alpha, beta, phi, theta`` reconstructed.
    """
    where = "reconstruct_kinematics"
    t = time_base(record, where, min_samples=3)
    dt = sample_interval(t, where)
    b = {k: 0.0 for k in COMPATIBILITY_PARAMETERS}
    for k, v in (biases or {}).items():
        if k not in b:
            raise InputError(f"{where}: bias {k!r} is not known; accepted: {', '.join(COMPATIBILITY_PARAMETERS)}")
        b[k] = float(v)
    x0 = {k: float(channel(record, k[:-1], where)[0]) for k in _INITIAL if k not in (initial or {})}
    x0.update({k: float(v) for k, v in (initial or {}).items()})
    return _reconstruct(_inputs(record, where), dt, b, x0, g)


def _inputs(record, where) -> dict:
    return {c: channel(record, c, where) for c in ("nx", "ny", "nz", "p", "q", "r")}


def _reconstruct(m: dict, dt: float, b: dict, x0: dict, g: float) -> dict:
    vt0, a0, b0 = x0["vt0"], x0["alpha0"], x0["beta0"]
    s0 = np.array([vt0 * np.cos(a0) * np.cos(b0), vt0 * np.sin(b0), vt0 * np.sin(a0) * np.cos(b0),
                   x0["phi0"], x0["theta0"]])
    states = _integrate(dt, m["nx"] - b["bias_nx"], m["ny"] - b["bias_ny"], -(m["nz"] - b["bias_nz"]),
                        m["p"] - b["bias_p"], m["q"] - b["bias_q"], m["r"] - b["bias_r"], s0, float(g))
    u, v, w = states[:, 0], states[:, 1], states[:, 2]
    vt = np.sqrt(u * u + v * v + w * w)
    return {"vt": vt, "alpha": np.arctan2(w, u), "beta": np.arcsin(np.clip(v / vt, -1.0, 1.0)),
            "phi": states[:, 3], "theta": states[:, 4]}


@dataclass
class CompatibilityResult:
    """The outcome of a data-compatibility check.

    Parameters
    ----------
    estimates : dict of str -> float
        Instrument errors and initial conditions estimated.
    std_errors : dict of str -> float
        Their Cramer-Rao bounds.
    measured : dict of str -> ndarray
        The measured ``vt, alpha, beta, phi, theta``.
    reconstructed : dict of str -> ndarray
        The same from the corrected accelerations and rates, with the vane errors applied.
    residual_rms : dict of str -> float
        RMS of measured less reconstructed, per output, after the fit.
    residual_rms_uncorrected : dict of str -> float
        The same with no instrument error removed (the raw inconsistency).
    info : dict
        ``nfev``, ``cost``, ``iterations`` of the weight relaxation.
    """

    estimates: dict
    std_errors: dict
    measured: dict
    reconstructed: dict
    residual_rms: dict
    residual_rms_uncorrected: dict
    info: dict = field(default_factory=dict)

    def table(self) -> str:
        """The estimates and the residuals as plain text.

        Returns
        -------
        str
        """
        rows = [f"{'parameter':<12} {'estimate':>12} {'std error':>11}"]
        for k, v in self.estimates.items():
            rows.append(f"{k:<12} {v:>12.5g} {self.std_errors[k]:>11.3g}")
        rows.append(f"{'output':<12} {'RMS before':>12} {'RMS after':>11}")
        for k in _OUTPUTS:
            rows.append(f"{k:<12} {self.residual_rms_uncorrected[k]:>12.4g} {self.residual_rms[k]:>11.4g}")
        return "\n".join(rows)


def compatibility_check(record, estimate=_DEFAULT, g: float = 32.17, outputs=_OUTPUTS,
                        max_relaxations: int = 5) -> CompatibilityResult:
    """Estimate the instrument biases and scale factors that make a record kinematically consistent.

    Parameters
    ----------
    record : TimeHistory or mapping
        Needs ``t, nx, ny, nz, p, q, r, vt, alpha, beta, phi, theta``.
    estimate : sequence of str
        Instrument errors to estimate, from :data:`COMPATIBILITY_PARAMETERS`; the initial
        conditions ``vt0, alpha0, beta0, phi0, theta0`` are always estimated.
    g : float
        Gravity (ft/s^2) of the load factors.
    outputs : sequence of str
        Measured outputs fitted, from ``vt, alpha, beta, phi, theta``.
    max_relaxations : int
        Re-weightings of the outputs by their residual RMS.

    Returns
    -------
    CompatibilityResult
    """
    from scipy.optimize import least_squares

    where = "compatibility_check"
    estimate = tuple(estimate)
    for k in estimate:
        if k not in COMPATIBILITY_PARAMETERS:
            raise InputError(f"{where}: estimate names {k!r}; accepted: {', '.join(COMPATIBILITY_PARAMETERS)}")
    outputs = tuple(outputs)
    for k in outputs:
        if k not in _OUTPUTS:
            raise InputError(f"{where}: output {k!r} is not known; accepted: {', '.join(_OUTPUTS)}")
    t = time_base(record, where, min_samples=10)
    dt = sample_interval(t, where)
    m = _inputs(record, where)
    z = {k: channel(record, k, where) for k in _OUTPUTS}
    names = _INITIAL + estimate
    p0 = np.array([z[k[:-1]][0] for k in _INITIAL] + [0.0] * len(estimate))
    # scales of the parameters, so that the finite-difference Jacobian steps are sensible
    typical = {"vt0": max(abs(p0[0]), 1.0), "bias_nx": 1e-2, "bias_ny": 1e-2, "bias_nz": 1e-2, "bias_p": 1e-3,
               "bias_q": 1e-3, "bias_r": 1e-3, "scale_alpha": 1e-2, "scale_beta": 1e-2}
    x_scale = np.array([typical.get(k, 1e-3) for k in names])

    def model(theta):
        par = dict(zip(names, theta))
        b = {k: par.get(k, 0.0) for k in COMPATIBILITY_PARAMETERS}
        y = _reconstruct(m, dt, b, {k: par[k] for k in _INITIAL}, g)
        y["alpha"] = (1.0 + b["scale_alpha"]) * y["alpha"] + b["bias_alpha"]
        y["beta"] = (1.0 + b["scale_beta"]) * y["beta"] + b["bias_beta"]
        return y

    def rms(y):
        return {k: float(np.sqrt(np.mean((z[k] - y[k]) ** 2))) for k in _OUTPUTS}

    raw = rms(model(p0))
    weights = {k: 1.0 / max(raw[k], 1e-12) for k in outputs}
    theta = p0
    iterations = 0
    for iterations in range(1, max_relaxations + 1):
        def residuals(th, w=weights):
            y = model(th)
            return np.concatenate([(z[k] - y[k]) * w[k] for k in outputs])

        sol = least_squares(residuals, theta, x_scale=x_scale, method="lm")
        theta = sol.x
        now = rms(model(theta))
        new = {k: 1.0 / max(now[k], 1e-12) for k in outputs}
        settled = all(abs(new[k] / weights[k] - 1.0) < 0.05 for k in outputs)
        weights = new
        if settled:
            break
    y = model(theta)
    resid = np.concatenate([(z[k] - y[k]) * weights[k] for k in outputs])
    jac = sol.jac
    n_eff = resid.size - len(names)
    s2 = float(resid @ resid) / max(n_eff, 1)  # about 1 once the weights are the residuals' RMS
    try:
        cov = s2 * np.linalg.inv(jac.T @ jac)
    except np.linalg.LinAlgError:
        raise InputError(f"{where}: the parameters {', '.join(estimate)} cannot all be told apart on this record "
                         f"(singular information matrix); estimate fewer or fly a richer maneuver") from None
    se = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    return CompatibilityResult(estimates=dict(zip(names, map(float, theta))), std_errors=dict(zip(names, map(float, se))),
                               measured=z, reconstructed=y, residual_rms=rms(y), residual_rms_uncorrected=raw,
                               info={"nfev": int(sol.nfev), "cost": float(sol.cost), "iterations": iterations})
