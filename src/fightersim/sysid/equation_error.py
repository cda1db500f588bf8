"""Equation error on flight records: the measured coefficient regressed on named channels.

``fs.sysid.equation_error(th, f16, output="Cm", regressors=["alpha", "q_hat", "elevator_deg"])``
recovers the measured ``Cm`` from ``th``'s rates, accelerations and air data
(:mod:`~fightersim.sysid.coefficients`), builds the regressors
(:mod:`~fightersim.sysid.regressors`), and fits them by least squares with a bias term
(:mod:`~fightersim.sysid.least_squares`).  Several records (maneuvers) may be fitted
together: their samples are stacked, each differentiated on its own.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .coefficients import AircraftConstants, measured_coefficient
from .differentiation import smooth_record
from .least_squares import LeastSquaresFit, ordinary_least_squares
from .records import channel_names, time_base
from .regressors import regressor_matrix, source_channels
from .stepwise import StepwiseResult, stepwise_regression

__all__ = ["equation_error", "stepwise_equation_error", "measured_output"]


def _records(record) -> list:
    records = list(record) if isinstance(record, (list, tuple)) else [record]
    if not records:
        raise InputError("equation_error: no record given; a TimeHistory (or a list of them) is accepted")
    return records


def _window(record, t_range, where):
    t = time_base(record, where)
    if t_range is None:
        return np.ones(t.size, dtype=bool)
    lo, hi = (float(v) for v in t_range)
    keep = (t >= lo) & (t <= hi)
    if not keep.any():
        raise InputError(f"{where}: t_range={t_range!r} holds no sample of the record ({t[0]}..{t[-1]} s)")
    return keep


def measured_output(record, aircraft, output: str, thrust: str | None = "thrust_lbf",
                    differentiation: dict | None = None, t_range=None) -> np.ndarray:
    """The measured coefficient of one record or several records stacked.

    Parameters
    ----------
    record : TimeHistory, mapping or list of them
        The flight(s).
    aircraft : AircraftConstants or object
        The aircraft's constants (``fs.F16`` accepted).
    output : str
        Coefficient (see :data:`~fightersim.sysid.coefficients.COEFFICIENTS`).
    thrust : str or None
        Thrust channel (lbf), or None.
    differentiation : dict, optional
        Keyword arguments of the rate differentiation.
    t_range : (float, float), optional
        Keep the samples in this time window (s) of each record; the differentiation sees
        the whole record.

    Returns
    -------
    ndarray (N,)
    """
    k = AircraftConstants.from_aircraft(aircraft)
    parts = []
    for rec in _records(record):
        keep = _window(rec, t_range, "measured_output")
        parts.append(measured_coefficient(rec, k, output, thrust, differentiation)[keep])
    return np.concatenate(parts)


def _smoothed(rec, smoothing, regressors):
    """The record with the channels the regressors read smoothed (``smoothing``: smooth_record options)."""
    if smoothing is None:
        return rec
    opts = dict(smoothing)
    names = opts.pop("channels", None)
    if names is None:
        names = sorted({c for c in source_channels(regressors) if c in channel_names(rec)})
    return smooth_record(rec, names, **opts)


def equation_error(record, aircraft, output: str, regressors, thrust: str | None = "thrust_lbf",
                   differentiation: dict | None = None, t_range=None, max_lag="auto",
                   regressor_smoothing: dict | None = None) -> LeastSquaresFit:
    """Equation-error least-squares estimate of a coefficient's linear model.

    Parameters
    ----------
    record : TimeHistory, mapping or list of them
        The flight(s): the measured output is recovered from their accelerations, rates
        and air data, never read from an aerodynamic model.
    aircraft : AircraftConstants or object
        Mass, inertia and geometry (``fs.F16`` accepted, read by
        :meth:`~fightersim.sysid.coefficients.AircraftConstants.from_aircraft`).
    output : str
        ``"CX", "CY", "CZ", "CL", "CD", "Cl", "Cm"`` or ``"Cn"``.
    regressors : sequence of str
        Channel names, ``p_hat, q_hat, r_hat``, products ``"a*b"``, powers ``"a^2"``; a
        bias term is always included (named ``"bias"``).
    thrust : str or None
        Thrust channel (lbf), or None.
    differentiation : dict, optional
        Keyword arguments of the rate differentiation
        (:func:`~fightersim.sysid.differentiation.smooth_derivative`).
    t_range : (float, float), optional
        Fit only the samples in this time window (s) of each record.
    max_lag : int, "auto" or None
        Lags of the coloured-residual correction (see
        :func:`~fightersim.sysid.least_squares.colored_residual_covariance`).
    regressor_smoothing : dict, optional
        Smooth the channels the regressors read before building them, with these keyword
        arguments of :func:`~fightersim.sysid.differentiation.smooth_record` (``{}``: the
        Wiener smoother; ``channels=`` to name them).  Noise on a regressor biases least
        squares towards zero (errors in the variables); the output keeps its noise, which
        least squares tolerates.  :meth:`~LeastSquaresFit.predict` smooths alike.

    Returns
    -------
    LeastSquaresFit
        ``estimates`` and ``std_errors`` per unit of each regressor's channel;
        ``predict(other_record)`` gives the model's output along another flight.

    Examples
    --------
    >>> fit = fs.sysid.equation_error(th, f16, "Cm", ["alpha", "q_hat", "elevator_deg"])  # doctest: +SKIP
    >>> print(fit.table())                                                                # doctest: +SKIP
    """
    k = AircraftConstants.from_aircraft(aircraft)
    where = f"equation_error({output})"
    regressors = tuple(regressors) if not isinstance(regressors, str) else regressors
    z = measured_output(record, k, output, thrust, differentiation, t_range)

    def build(rec, window=None):
        mats = []
        for r in _records(rec):
            x, _ = regressor_matrix(_smoothed(r, regressor_smoothing, regressors), regressors, k, bias=True,
                                    where=where)
            mats.append(x if window is None else x[_window(r, window, where)])
        return np.vstack(mats)

    x = build(record, t_range)
    _, names = regressor_matrix(_records(record)[0], regressors, k, bias=True, where=where)
    fit = ordinary_least_squares(x, z, names, output=output, max_lag=max_lag)
    fit.meta.update({"regressors": regressors, "aircraft": k, "thrust": thrust, "t_range": t_range,
                     "builder": build, "regressor_smoothing": regressor_smoothing})
    return fit


def stepwise_equation_error(record, aircraft, output: str, candidates, f_in: float = 4.0, f_out: float = 4.0,
             criterion: str = "F", thrust: str | None = "thrust_lbf", differentiation: dict | None = None,
             t_range=None, regressor_smoothing: dict | None = None) -> StepwiseResult:
    """Stepwise regression of a measured coefficient on candidate regressors of a record.

    Parameters
    ----------
    record : TimeHistory, mapping or list of them
        The flight(s).
    aircraft : AircraftConstants or object
        The aircraft's constants.
    output : str
        Coefficient to model.
    candidates : sequence of str
        Candidate regressors (see :func:`equation_error`).
    f_in : float
        Partial F to enter.
    f_out : float
        Partial F to remove.
    criterion : {"F", "pse"}
        Partial F ratios, or the predicted square error.
    thrust : str or None
        Thrust channel (lbf), or None.
    differentiation : dict, optional
        Keyword arguments of the rate differentiation.
    t_range : (float, float), optional
        Fit only the samples in this time window (s).
    regressor_smoothing : dict, optional
        Smoothing of the regressors' channels (see :func:`equation_error`).

    Returns
    -------
    StepwiseResult
        Its ``fit`` predicts other records like :func:`equation_error`'s.
    """
    k = AircraftConstants.from_aircraft(aircraft)
    where = f"stepwise({output})"
    z = measured_output(record, k, output, thrust, differentiation, t_range)
    mats = []
    for rec in _records(record):
        x, names = regressor_matrix(_smoothed(rec, regressor_smoothing, candidates), candidates, k, bias=False,
                                    where=where)
        mats.append(x[_window(rec, t_range, where)])
    result = stepwise_regression(np.vstack(mats), z, names, output=output, f_in=f_in, f_out=f_out,
                                 criterion=criterion)
    refit = equation_error(record, k, output, result.selected, thrust, differentiation, t_range,
                           regressor_smoothing=regressor_smoothing)
    result.fit = refit
    return result
