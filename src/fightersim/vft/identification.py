"""Stability-and-control models from virtual flight tests, and their validation elsewhere.

Linear models of the six coefficients fitted by equation-error least squares
(:func:`fightersim.sysid.equation_error`) to the coefficients measured along a set of
flights, then asked to predict the coefficients measured along a flight they were not
fitted on (the paper's Tables 5 and 6).  The leading-edge flap is not a regressor of its
own: under the FLCS it follows alpha through its lead-lag and a qbar/ps term that is
nearly constant at one condition, so it is collinear with alpha and its increment is
carried by the alpha derivative (and the bias).
"""

from __future__ import annotations

from ..metrics import compare
from ..simulation.timehistory import TimeHistory
from ..sysid import equation_error, measured_output

__all__ = ["LONGITUDINAL_MODELS", "LATERAL_MODELS", "identify", "validate"]

#: the model structures (regressors after a bias) of the longitudinal coefficients
LONGITUDINAL_MODELS = {
    "CL": ("alpha", "q_hat", "elevator_deg"),
    "CD": ("alpha", "alpha^2", "elevator_deg"),
    "Cm": ("alpha", "q_hat", "elevator_deg"),
}
#: ... and of the lateral-directional ones
LATERAL_MODELS = {
    "CY": ("beta", "p_hat", "r_hat", "aileron_deg", "rudder_deg"),
    "Cl": ("beta", "p_hat", "r_hat", "aileron_deg", "rudder_deg"),
    "Cn": ("beta", "p_hat", "r_hat", "aileron_deg", "rudder_deg"),
}


def identify(records, aircraft, models) -> dict:
    """Fit each coefficient's model to the flights.

    Parameters
    ----------
    records : list of TimeHistory
        The flights fitted on (stacked).
    aircraft : F16 or AircraftConstants
        Mass, inertia, geometry.
    models : dict of str -> sequence of str
        Coefficient -> regressors (see :func:`fightersim.sysid.equation_error`).

    Returns
    -------
    dict of str -> LeastSquaresFit
    """
    return {name: equation_error(list(records), aircraft, output=name, regressors=list(regs))
            for name, regs in models.items()}


def validate(fits: dict, flight, aircraft, labels=("flight", "model")):
    """The fits' predictions along a flight against its measured coefficients.

    Parameters
    ----------
    fits : dict of str -> LeastSquaresFit
        From :func:`identify`.
    flight : TimeHistory
        A flight not fitted on.
    aircraft : F16 or AircraftConstants
        Mass, inertia, geometry.
    labels : (str, str)
        Names of the measured and the predicted histories.

    Returns
    -------
    Comparison
        Per coefficient, the paper's statistics of the prediction against the measurement.
    """
    measured = {n: measured_output(flight, aircraft, n) for n in fits}
    predicted = {n: fit.predict(flight) for n, fit in fits.items()}
    units = {n: "-" for n in fits}
    ref = TimeHistory(flight.t, measured, units, {"source": "measured"})
    test = TimeHistory(flight.t, predicted, units, {"source": "model"})
    return compare(ref, test, channels=list(fits), labels=tuple(labels))
