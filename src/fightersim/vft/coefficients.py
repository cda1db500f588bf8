"""The coefficient histories of a flight, as a flight-test engineer recovers them.

``CL, CD, Cm, CY, Cl, Cn`` from each flight's recorded load factors, rates (differentiated)
and air data with the aircraft's mass, inertia, geometry and engine thrust
(:func:`fightersim.sysid.measured_coefficients`), never read from the aerodynamics that
flew, so that the parent's and the tables' flights are reduced the same way.
"""

from __future__ import annotations

from ..simulation.timehistory import TimeHistory
from ..sysid import measured_coefficients

__all__ = ["coefficient_history", "LONGITUDINAL_COEFFICIENTS", "LATERAL_COEFFICIENTS"]

#: the paper's coefficients of Tables 1, 3, 5 and of Tables 2, 4, 6
LONGITUDINAL_COEFFICIENTS = ("CL", "CD", "Cm")
LATERAL_COEFFICIENTS = ("CY", "Cl", "Cn")


def coefficient_history(th, aircraft, outputs=LONGITUDINAL_COEFFICIENTS + LATERAL_COEFFICIENTS) -> TimeHistory:
    """The measured coefficients of a flight as a TimeHistory.

    Parameters
    ----------
    th : TimeHistory
        The flight.
    aircraft : F16 or AircraftConstants
        Mass, inertia, geometry (``fs.F16``).
    outputs : sequence of str
        The coefficients.

    Returns
    -------
    TimeHistory
        One dimensionless channel per coefficient.
    """
    values = measured_coefficients(th, aircraft, outputs=tuple(outputs))
    return TimeHistory(th.t, values, {k: "-" for k in values}, {"source": th.meta.get("aero", "")})
