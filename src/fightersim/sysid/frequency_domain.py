"""Frequency-domain equation error: least squares on the Fourier transforms of the data.

Klein & Morelli (*Aircraft System Identification*, ch. 7): at chosen frequencies
``omega_k`` inside the band the maneuver excited, the finite Fourier transform of every
signal,

    X(omega) = dt sum_i x(t_i) exp(-j omega t_i),

turns the equation ``z(t) = sum_j theta_j x_j(t)`` into ``Z(omega_k) = sum_j theta_j X_j(omega_k)``,
solved by complex least squares::

    theta = Re(X^H X)^-1 Re(X^H Z),   s^2 = |Z - X theta|^2 / (M - n_p),   Cov = s^2 Re(X^H X)^-1

A time derivative is ``j omega X(omega)`` plus the end-point term ``x(T) exp(-j omega T) - x(0)``,
so state equations are fitted without differentiating noisy data; biases, trim values and
drifts live at zero and very low frequencies and drop out of the fit (no bias term).  The
transform is evaluated directly at the chosen frequencies, one matrix product (M x N): for a
few tens of frequencies that is cheaper than an FFT and needs no interpolation between its
lines (what a chirp z-transform would give on a uniform grid).  Residuals at frequencies a few ``1/T`` apart are nearly uncorrelated, so
the plain bound needs no coloured-residual correction.

:func:`frequency_domain_equation_error` fits one equation; :func:`linear_model_frequency_domain`
the state equations ``x' = A x + B u`` of a linear model, which
:meth:`LinearFrequencyModel.to_control` hands to python-control (frequency responses, Bode
plots, simulation).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..checks import finite_number
from ..errors import InputError
from .coefficients import COEFFICIENTS, measured_coefficient
from .least_squares import collinear_columns
from .records import channel, sample_interval, time_base
from .regressors import regressor_matrix

__all__ = ["finite_fourier_transform", "FrequencyDomainFit", "frequency_domain_equation_error",
           "LinearFrequencyModel", "linear_model_frequency_domain", "frequency_grid"]


def frequency_grid(f_min: float, f_max: float, duration: float, step: float | None = None) -> np.ndarray:
    """Frequencies for the fit: a uniform grid over the excited band.

    Parameters
    ----------
    f_min, f_max : float
        The band (Hz).
    duration : float
        Record length (s); the default spacing is its resolution ``1 / duration``.
    step : float, optional
        Spacing (Hz); at least ``1 / duration`` keeps the residuals nearly uncorrelated.

    Returns
    -------
    ndarray
        Frequencies (Hz).
    """
    f_min = finite_number(f_min, "f_min", where="frequency_grid", positive=True)
    f_max = finite_number(f_max, "f_max", where="frequency_grid", positive=True)
    duration = finite_number(duration, "duration", where="frequency_grid", positive=True)
    if f_max <= f_min:
        raise InputError(f"frequency_grid: f_max={f_max} Hz must exceed f_min={f_min} Hz")
    df = 1.0 / duration if step is None else finite_number(step, "step", where="frequency_grid", positive=True)
    return np.arange(f_min, f_max + 0.5 * df, df)


def finite_fourier_transform(x, dt: float, frequencies_hz, t0: float = 0.0) -> np.ndarray:
    """The finite Fourier transform of sampled signals at given frequencies.

    Parameters
    ----------
    x : array_like (N,) or (N, m)
        Signals, one per column.
    dt : float
        Sample interval (s).
    frequencies_hz : array_like (M,)
        Frequencies (Hz).
    t0 : float
        Time of the first sample (s).

    Returns
    -------
    ndarray (M,) or (M, m), complex
        ``dt sum_i x(t_i) exp(-j omega t_i)``.
    """
    x = np.asarray(x, dtype=float)
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    t = t0 + dt * np.arange(x.shape[0])
    kernel = np.exp(-2j * np.pi * np.outer(f, t))  # (M, N)
    return dt * (kernel @ x)


def _derivative_transform(x, dt, f, t0):
    """Transform of x' for a 1-D x: j omega X + x(T) exp(-j omega T) - x(0) exp(-j omega t0)."""
    w = 2j * np.pi * f
    t_end = t0 + dt * (x.size - 1)
    return w * finite_fourier_transform(x, dt, f, t0) + x[-1] * np.exp(-w * t_end) - x[0] * np.exp(-w * t0)


def _complex_lsq(xf, zf, names, where):
    groups = collinear_columns(np.vstack([xf.real, xf.imag]), names)
    if groups:
        raise InputError(f"{where}: the regressor matrix is singular at these frequencies; collinear regressors: "
                         + "; ".join("{" + ", ".join(g) + "}" for g in groups)
                         + ". Drop one of each group or excite them independently")
    m, n_p = xf.shape
    if m <= n_p:
        raise InputError(f"{where}: {m} frequencies for {n_p} parameters; more frequencies are needed")
    info = np.real(xf.conj().T @ xf)
    theta = np.linalg.solve(info, np.real(xf.conj().T @ zf))
    r = zf - xf @ theta
    s2 = float(np.real(np.vdot(r, r))) / (m - n_p)
    return theta, s2 * np.linalg.inv(info), s2, r


@dataclass
class FrequencyDomainFit:
    """A frequency-domain equation-error fit.

    Parameters
    ----------
    output : str
        The fitted quantity.
    names : tuple of str
        Regressors.
    parameters : ndarray
        Estimates per unit of each regressor.
    covariance : ndarray
        ``s^2 Re(X^H X)^-1``.
    frequencies_hz : ndarray
        The frequencies fitted.
    z, y : ndarray, complex
        The output's transform and the model's.
    meta : dict
        Options of the fit.
    """

    output: str
    names: tuple
    parameters: np.ndarray
    covariance: np.ndarray
    frequencies_hz: np.ndarray
    z: np.ndarray
    y: np.ndarray
    meta: dict = field(default_factory=dict)

    @property
    def estimates(self) -> dict:
        """Parameter name -> estimate."""
        return dict(zip(self.names, map(float, self.parameters)))

    @property
    def std_errors(self) -> dict:
        """Parameter name -> Cramer-Rao bound."""
        return dict(zip(self.names, map(float, np.sqrt(np.diag(self.covariance)))))

    @property
    def r2(self) -> float:
        """``1 - |Z - Y|^2 / |Z|^2`` over the frequencies."""
        return 1.0 - float(np.sum(np.abs(self.z - self.y) ** 2) / np.sum(np.abs(self.z) ** 2))

    def table(self) -> str:
        """Parameter, estimate, Cramer-Rao bound and percent error as text.

        Returns
        -------
        str
        """
        rows = [f"{'parameter':<16} {'estimate':>12} {'CRB':>10} {'% error':>8}"]
        for k, v in self.estimates.items():
            se = self.std_errors[k]
            rows.append(f"{k:<16} {v:>12.5g} {se:>10.3g} {100 * se / abs(v) if v else float('inf'):>8.2f}")
        rows.append(f"{self.output}: {self.frequencies_hz.size} frequencies "
                    f"{self.frequencies_hz[0]:.3g}..{self.frequencies_hz[-1]:.3g} Hz, R^2 = {self.r2:.4f}")
        return "\n".join(rows)


def frequency_domain_equation_error(record, output: str, regressors, frequencies_hz, aircraft=None,
                                    derivative: bool = False, thrust: str | None = "thrust_lbf",
                                    differentiation: dict | None = None) -> FrequencyDomainFit:
    """Frequency-domain equation error for one equation.

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight (uniformly sampled).
    output : str
        A coefficient (``"Cm"``..., recovered from the record with ``aircraft``) or a channel.
    regressors : sequence of str
        Regressor names (see :func:`~fightersim.sysid.regressors.regressor_column`); no bias.
    frequencies_hz : array_like
        Frequencies of the fit (Hz), inside the excited band (:func:`frequency_grid`).
    aircraft : AircraftConstants or object, optional
        Needed for a coefficient output and for ``p_hat, q_hat, r_hat``.
    derivative : bool
        Fit the time derivative of the output channel (``j omega Z`` with the end-point
        term): a state equation ``x' = ...``.
    thrust : str or None
        Thrust channel for CX, CL, CD.
    differentiation : dict, optional
        Rate differentiation of a moment coefficient.

    Returns
    -------
    FrequencyDomainFit
    """
    from .coefficients import AircraftConstants

    where = f"frequency-domain equation error for {output}"
    t = time_base(record, where, min_samples=8)
    dt = sample_interval(t, where)
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    if f.ndim != 1 or f.size == 0 or not np.all(np.isfinite(f)) or np.any(f <= 0.0):
        raise InputError(f"{where}: frequencies_hz must be positive finite frequencies (Hz), got {frequencies_hz!r}")
    nyquist = 0.5 / dt
    if f.max() >= nyquist:
        raise InputError(f"{where}: frequency {f.max():.6g} Hz is at or above the Nyquist frequency {nyquist:.6g} Hz")
    k = AircraftConstants.from_aircraft(aircraft) if aircraft is not None else None
    name = {"Cx": "CX", "Cy": "CY", "Cz": "CZ"}.get(output, output)
    if name in COEFFICIENTS:
        if k is None:
            raise InputError(f"{where}: the coefficient {output!r} is recovered with the aircraft's constants; "
                             f"pass aircraft=")
        z = measured_coefficient(record, k, name, thrust, differentiation)
    else:
        z = channel(record, output, where)
    x, names = regressor_matrix(record, regressors, k, bias=False, where=where)
    zf = _derivative_transform(z, dt, f, t[0]) if derivative else finite_fourier_transform(z, dt, f, t[0])
    xf = finite_fourier_transform(x, dt, f, t[0])
    theta, cov, s2, _ = _complex_lsq(xf, zf, names, where)
    return FrequencyDomainFit(output=output + ("'" if derivative else ""), names=tuple(names), parameters=theta,
                              covariance=cov, frequencies_hz=f, z=zf, y=xf @ theta,
                              meta={"derivative": derivative, "s2": s2})


@dataclass
class LinearFrequencyModel:
    """State equations ``x' = A x + B u`` estimated in the frequency domain.

    Parameters
    ----------
    a, b : ndarray
        Estimated matrices.
    a_std, b_std : ndarray
        Their Cramer-Rao bounds.
    state_names, input_names : tuple of str
        Channels of the states and inputs.
    fits : list of FrequencyDomainFit
        One fit per state equation.
    """

    a: np.ndarray
    b: np.ndarray
    a_std: np.ndarray
    b_std: np.ndarray
    state_names: tuple
    input_names: tuple
    fits: list

    def to_control(self):
        """The model as a python-control ``StateSpace`` (outputs: the states).

        Returns
        -------
        control.StateSpace
        """
        import control

        n = self.a.shape[0]
        return control.ss(self.a, self.b, np.eye(n), np.zeros((n, self.b.shape[1])),
                          states=list(self.state_names), inputs=list(self.input_names),
                          outputs=list(self.state_names))


def linear_model_frequency_domain(record, states, inputs, frequencies_hz) -> LinearFrequencyModel:
    """Estimate ``x' = A x + B u`` from a record by frequency-domain equation error.

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight; the states and inputs are its channels, as perturbations or not
        (trim values fall at zero frequency and drop out).
    states : sequence of str
        State channels (``["alpha", "q"]``).
    inputs : sequence of str
        Input channels (``["elevator_deg"]``).
    frequencies_hz : array_like
        Frequencies of the fit (Hz).

    Returns
    -------
    LinearFrequencyModel
    """
    states, inputs = tuple(states), tuple(inputs)
    if not states:
        raise InputError("linear_model_frequency_domain: states is empty; name the state channels")
    fits = [frequency_domain_equation_error(record, s, states + inputs, frequencies_hz, derivative=True)
            for s in states]
    n = len(states)
    par = np.array([f.parameters for f in fits])
    std = np.array([np.sqrt(np.diag(f.covariance)) for f in fits])
    return LinearFrequencyModel(a=par[:, :n], b=par[:, n:], a_std=std[:, :n], b_std=std[:, n:], state_names=states,
                                input_names=inputs, fits=fits)
