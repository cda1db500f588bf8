"""Output error on the nonlinear longitudinal equations: CL and Cm estimated from the response they fly.

Equation error fits coefficients to coefficients; output error fits the *response*: the
short-period equations of motion are integrated with the model's coefficients, driven by
the measured inputs, and the parameters are those whose simulated ``alpha``, ``q`` (and
``nz``) best match the measured ones (Klein & Morelli, *Aircraft System Identification*,
ch. 6).  The model (Stevens & Lewis' force and moment equations, the speed, attitude,
sideslip, roll and yaw rates, thrust and drag taken from the record)::

    alpha' = q - tan(beta) (p cos(alpha) + r sin(alpha))
             + [-qbar S CL - T sin(alpha) + m g (cos(alpha) cos(phi) cos(theta) + sin(alpha) sin(theta))]
               / (m vt cos(beta))
    q'     = [qbar S cbar Cm - (Ixx - Izz) p r - Ixz (p^2 - r^2) - hx r] / Iyy
    nz     = qbar S (CL cos(alpha) + CD sin(alpha)) / (m g)

    CL = CL_bias + CL_alpha alpha + CL_q_hat q cbar/(2 vt) + sum_k CL_k x_k
    Cm = Cm_bias + Cm_alpha alpha + Cm_q_hat q cbar/(2 vt) + sum_k Cm_k x_k

with ``x_k`` further regressors read from the record (``elevator_deg``, ``lef_deg``...).
``alpha`` and ``q`` inside the model are the simulated ones.  The cost is
``sum_k sum_i (z_k(i) - y_k(i))^2 / sigma_k^2`` with ``sigma_k`` the RMS residual of output
``k``, re-estimated after each minimization until it settles (the relaxation of Morelli &
Klein); the minimization is :func:`scipy.optimize.least_squares` (Levenberg-Marquardt, or
the trust-region reflective method when bounds are given), started from the
equation-error estimates.  The Cramer-Rao bounds are ``sqrt(diag((J' R^-1 J)^-1))``, ``J``
the sensitivities of the outputs to the parameters and ``R = diag(sigma_k^2)``: with
coloured residuals (model-structure error, turbulence) they are optimistic, as Klein &
Morelli note; ``std_errors_colored`` gives them corrected as the equation-error bounds are
(each output's residual autocorrelation, Bartlett lags).  The integration is RK4 on the record's samples, inputs
at the half step averaged, compiled.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._numba import njit
from ..errors import InputError
from .coefficients import AircraftConstants, measured_coefficient
from .equation_error import equation_error
from .least_squares import lagged_residual_product
from .records import channel, sample_interval, time_base
from .regressors import regressor_matrix, source_channels

__all__ = ["OutputErrorResult", "output_error", "OUTPUT_ERROR_OUTPUTS"]

OUTPUT_ERROR_OUTPUTS = ("alpha", "q", "nz")
_STATE_REGRESSORS = ("alpha", "q_hat")  # computed from the simulated states


@njit(cache=True)
def _derivs(a, q, i, w, vt, qbar, thrust, theta, phi, beta, p, r, xl, xm, cl, cm, k):
    """alpha', q', CL at sample i (w = 0) or the half step to i+1 (w = 0.5)."""
    mass, g, s, cbar, ixx, iyy, izz, ixz, hx = k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7], k[8]

    j1 = i if w == 0.0 else i + 1  # the half step averages samples i and i+1
    v, qb, t_ = 0.5 * (vt[i] + vt[j1]), 0.5 * (qbar[i] + qbar[j1]), 0.5 * (thrust[i] + thrust[j1])
    th, ph, be = 0.5 * (theta[i] + theta[j1]), 0.5 * (phi[i] + phi[j1]), 0.5 * (beta[i] + beta[j1])
    pp, rr = 0.5 * (p[i] + p[j1]), 0.5 * (r[i] + r[j1])
    qhat = q * cbar / (2.0 * v)
    c_l = cl[0] + cl[1] * a + cl[2] * qhat
    for j in range(xl.shape[1]):
        c_l += cl[3 + j] * 0.5 * (xl[i, j] + xl[j1, j])
    c_m = cm[0] + cm[1] * a + cm[2] * qhat
    for j in range(xm.shape[1]):
        c_m += cm[3 + j] * 0.5 * (xm[i, j] + xm[j1, j])
    ca, sa = np.cos(a), np.sin(a)
    adot = (q - np.tan(be) * (pp * ca + rr * sa)
            + (-qb * s * c_l - t_ * sa + mass * g * (ca * np.cos(ph) * np.cos(th) + sa * np.sin(th)))
            / (mass * v * np.cos(be)))
    qdot = (qb * s * cbar * c_m - (ixx - izz) * pp * rr - ixz * (pp * pp - rr * rr) - hx * rr) / iyy
    return adot, qdot, c_l


@njit(cache=True)
def _simulate(dt, a0, q0, vt, qbar, thrust, theta, phi, beta, p, r, cd, xl, xm, cl, cm, k):
    n = vt.size
    out = np.empty((n, 3))
    a, q = a0, q0
    for i in range(n):
        _, _, c_l = _derivs(a, q, i, 0.0, vt, qbar, thrust, theta, phi, beta, p, r, xl, xm, cl, cm, k)
        out[i, 0], out[i, 1] = a, q
        out[i, 2] = qbar[i] * k[2] * (c_l * np.cos(a) + cd[i] * np.sin(a)) / (k[0] * k[1])
        if i == n - 1:
            break
        a1, q1, _ = _derivs(a, q, i, 0.0, vt, qbar, thrust, theta, phi, beta, p, r, xl, xm, cl, cm, k)
        a2, q2, _ = _derivs(a + 0.5 * dt * a1, q + 0.5 * dt * q1, i, 0.5, vt, qbar, thrust, theta, phi, beta, p, r,
                            xl, xm, cl, cm, k)
        a3, q3, _ = _derivs(a + 0.5 * dt * a2, q + 0.5 * dt * q2, i, 0.5, vt, qbar, thrust, theta, phi, beta, p, r,
                            xl, xm, cl, cm, k)
        a4, q4, _ = _derivs(a + dt * a3, q + dt * q3, i + 1, 0.0, vt, qbar, thrust, theta, phi, beta, p, r,
                            xl, xm, cl, cm, k)
        a += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)
        q += dt / 6.0 * (q1 + 2.0 * q2 + 2.0 * q3 + q4)
    return out


@dataclass
class OutputErrorResult:
    """An output-error estimate.

    Parameters
    ----------
    names : tuple of str
        Parameters: ``CL_bias, CL_alpha, CL_q_hat, CL_<x>..., Cm_bias, ..., alpha0, q0``.
    parameters : ndarray
        Estimates (per unit of each regressor; ``alpha0`` rad, ``q0`` rad/s).
    covariance : ndarray
        ``(J' R^-1 J)^-1``.
    covariance_colored : ndarray
        The same corrected for coloured residuals: ``M^-1 [sum_k J_k' R_k J_k] M^-1`` with
        ``M = J' R^-1 J``, ``J_k`` output ``k``'s weighted sensitivities and ``R_k`` its
        weighted residuals' autocorrelation (Bartlett lags to N/10, as
        :func:`~fightersim.sysid.least_squares.colored_residual_covariance`).
    outputs : tuple of str
        Outputs fitted.
    measured, simulated : dict of str -> ndarray
        The outputs measured and as the estimated model flies them.
    sigma : dict of str -> float
        RMS residual of each output (the noise estimate ``R``).
    start : dict of str -> float
        The equation-error estimates the minimization started from.
    info : dict
        ``nfev``, ``relaxations``, ``method``, ``seconds``.
    """

    names: tuple
    parameters: np.ndarray
    covariance: np.ndarray
    covariance_colored: np.ndarray
    outputs: tuple
    measured: dict
    simulated: dict
    sigma: dict
    start: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)

    @property
    def estimates(self) -> dict:
        """Parameter name -> estimate."""
        return dict(zip(self.names, map(float, self.parameters)))

    @property
    def std_errors(self) -> dict:
        """Parameter name -> Cramer-Rao bound ``sqrt(diag((J' R^-1 J)^-1))``."""
        return dict(zip(self.names, map(float, np.sqrt(np.clip(np.diag(self.covariance), 0.0, None)))))

    @property
    def std_errors_colored(self) -> dict:
        """Parameter name -> the bound corrected for coloured residuals."""
        return dict(zip(self.names, map(float, np.sqrt(np.clip(np.diag(self.covariance_colored), 0.0, None)))))

    def table(self) -> str:
        """Parameter, estimate, Cramer-Rao bound and percent error as text.

        Returns
        -------
        str
        """
        rows = [f"{'parameter':<20} {'estimate':>12} {'CRB':>10} {'coloured':>10} {'% error':>8}"]
        se, sc = self.std_errors, self.std_errors_colored
        for k, v in self.estimates.items():
            pct = 100.0 * sc[k] / abs(v) if v else float("inf")
            rows.append(f"{k:<20} {v:>12.5g} {se[k]:>10.3g} {sc[k]:>10.3g} {pct:>8.2f}")
        rows.append("sigma: " + ", ".join(f"{k} {v:.3g}" for k, v in self.sigma.items()))
        return "\n".join(rows)


def _extra(record, regressors, k, where):
    names = [r for r in regressors if r not in _STATE_REGRESSORS]
    for r in names:
        if set(source_channels([r])) & {"alpha", "q", "alpha_deg", "q_deg_s"}:
            raise InputError(f"{where}: regressor {r!r} reads alpha or q, which output error simulates; only "
                             f"'alpha' and 'q_hat' may (the others are measured inputs such as elevator_deg)")
    if not names:
        return np.zeros((time_base(record, where).size, 0)), ()
    x, names = regressor_matrix(record, names, k, bias=False, where=where)
    return np.ascontiguousarray(x), tuple(names)


def output_error(record, aircraft, cl_regressors=("alpha", "q_hat", "elevator_deg"),
                 cm_regressors=("alpha", "q_hat", "elevator_deg"), outputs=OUTPUT_ERROR_OUTPUTS,
                 bounds: dict | None = None, thrust: str | None = "thrust_lbf", max_relaxations: int = 6,
                 equation_error_options: dict | None = None) -> OutputErrorResult:
    """Output-error estimates of the longitudinal CL and Cm models on the nonlinear equations.

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight: ``t, alpha, q, nz`` (the outputs), ``vt, qbar, theta, phi, beta, p,
        r, nx`` (inputs; ``nx`` and ``nz`` give the drag), the thrust and the regressors'
        channels.
    aircraft : AircraftConstants or object
        Mass, inertia and geometry (``fs.F16`` accepted).
    cl_regressors, cm_regressors : sequence of str
        Regressors of CL and Cm; both must include ``"alpha"`` and ``"q_hat"`` (the
        simulated states), the others are read from the record.  A bias is included.
    outputs : sequence of str
        Outputs fitted, from ``alpha, q, nz``.
    bounds : dict, optional
        ``{name: (low, high)}`` for any parameter (see :attr:`OutputErrorResult.names`);
        with bounds the trust-region reflective method is used.
    thrust : str or None
        Thrust channel (lbf), or None.
    max_relaxations : int
        Largest number of noise-covariance updates.
    equation_error_options : dict, optional
        Keyword arguments of the equation-error fits that give the starting values.

    Returns
    -------
    OutputErrorResult
    """
    import time

    from scipy.optimize import least_squares

    start_clock = time.perf_counter()
    where = "output_error"
    k = AircraftConstants.from_aircraft(aircraft)
    outputs = tuple(outputs)
    for o in outputs:
        if o not in OUTPUT_ERROR_OUTPUTS:
            raise InputError(f"{where}: output {o!r} is not known; accepted: {', '.join(OUTPUT_ERROR_OUTPUTS)}")
    cl_regressors, cm_regressors = tuple(cl_regressors), tuple(cm_regressors)
    for label, regs in (("cl_regressors", cl_regressors), ("cm_regressors", cm_regressors)):
        missing = [r for r in _STATE_REGRESSORS if r not in regs]
        if missing:
            raise InputError(f"{where}: {label} must include {', '.join(missing)} (the simulated states); "
                             f"got {list(regs)}")
    t = time_base(record, where, min_samples=10)
    dt = sample_interval(t, where)
    data = {c: channel(record, c, where) for c in ("vt", "qbar", "theta", "phi", "beta", "p", "r", "alpha", "q", "nz")}
    thrust_arr = channel(record, thrust, where) if thrust is not None else np.zeros(t.size)
    cd = measured_coefficient(record, k, "CD", thrust)
    xl, xl_names = _extra(record, cl_regressors, k, where)
    xm, xm_names = _extra(record, cm_regressors, k, where)
    consts = np.array([k.mass, k.g, k.wing_area, k.chord, k.ixx, k.iyy, k.izz, k.ixz, k.engine_momentum])
    names = (tuple(f"CL_{n}" for n in ("bias",) + _STATE_REGRESSORS + xl_names)
             + tuple(f"Cm_{n}" for n in ("bias",) + _STATE_REGRESSORS + xm_names) + ("alpha0", "q0"))
    n_cl = 3 + len(xl_names)
    n_cm = 3 + len(xm_names)

    # starting values: the equation-error estimates of the same models
    opts = dict(equation_error_options or {})
    start = {}
    for coef, regs, extra in (("CL", cl_regressors, xl_names), ("Cm", cm_regressors, xm_names)):
        fit = equation_error(record, k, coef, list(_STATE_REGRESSORS) + list(extra), thrust=thrust, **opts)
        start.update({f"{coef}_{n}": v for n, v in fit.estimates.items()})
    start["alpha0"], start["q0"] = float(data["alpha"][0]), float(data["q"][0])
    p0 = np.array([start[n] for n in names])

    def simulate(theta):
        return _simulate(dt, theta[-2], theta[-1], data["vt"], data["qbar"], thrust_arr, data["theta"], data["phi"],
                         data["beta"], data["p"], data["r"], cd, xl, xm, np.ascontiguousarray(theta[:n_cl]),
                         np.ascontiguousarray(theta[n_cl:n_cl + n_cm]), consts)

    col = {o: i for i, o in enumerate(OUTPUT_ERROR_OUTPUTS)}
    z = np.column_stack([data[o] for o in OUTPUT_ERROR_OUTPUTS])

    lo = np.full(p0.size, -np.inf)
    hi = np.full(p0.size, np.inf)
    for name, (a, b) in (bounds or {}).items():
        if name not in names:
            raise InputError(f"{where}: bounds name {name!r}, which is not a parameter; parameters: {', '.join(names)}")
        i = names.index(name)
        lo[i], hi[i] = float(a), float(b)
        if not lo[i] < hi[i]:
            raise InputError(f"{where}: bounds[{name!r}]=({a}, {b}) is empty; low < high is accepted")
    method = "trf" if bounds else "lm"
    finite = np.isfinite(lo) & np.isfinite(hi)
    inside = np.where(finite, 1e-9 * np.where(finite, hi - lo, 0.0), 0.0)
    p0 = np.clip(p0, lo + inside, hi - inside)
    x_scale = np.maximum(np.abs(p0), 1e-4)

    y0 = simulate(p0)
    if not np.all(np.isfinite(y0)):
        raise InputError(f"{where}: the model flown with the equation-error estimates diverges; give bounds or "
                         f"a shorter record")
    sigma = np.array([max(float(np.sqrt(np.mean((z[:, col[o]] - y0[:, col[o]]) ** 2))), 1e-12) for o in outputs])
    theta = p0
    nfev = 0
    relaxations = 0
    for relaxations in range(1, max_relaxations + 1):
        def residuals(th, sig=sigma):
            y = simulate(th)
            r = (z[:, [col[o] for o in outputs]] - y[:, [col[o] for o in outputs]]) / sig
            r = r.T.ravel()
            return np.where(np.isfinite(r), r, 1e6)

        sol = least_squares(residuals, theta, method=method, bounds=(lo, hi), x_scale=x_scale)
        theta, nfev = sol.x, nfev + sol.nfev
        y = simulate(theta)
        new = np.array([max(float(np.sqrt(np.mean((z[:, col[o]] - y[:, col[o]]) ** 2))), 1e-12) for o in outputs])
        settled = np.all(np.abs(new / sigma - 1.0) < 0.01)
        sigma = new
        if settled:
            break
    jac = sol.jac  # the residuals are divided by sigma, so J' R^-1 J is jac' jac
    try:
        cov = np.linalg.inv(jac.T @ jac)
    except np.linalg.LinAlgError:
        raise InputError(f"{where}: the information matrix is singular: the record does not excite every "
                         f"parameter of {', '.join(names)}; drop some or fly a richer input") from None
    y = simulate(theta)
    n = t.size
    middle = np.zeros_like(cov)
    for j, o in enumerate(outputs):
        block = slice(j * n, (j + 1) * n)
        middle += lagged_residual_product(jac[block], (z[:, col[o]] - y[:, col[o]]) / sigma[j])
    cov_c = cov @ middle @ cov
    return OutputErrorResult(names=names, parameters=theta, covariance=cov, covariance_colored=cov_c, outputs=outputs,
                             measured={o: z[:, col[o]] for o in outputs}, simulated={o: y[:, col[o]] for o in outputs},
                             sigma=dict(zip(outputs, map(float, sigma))), start=start,
                             info={"nfev": int(nfev), "relaxations": relaxations, "method": method,
                                   "seconds": time.perf_counter() - start_clock})
