"""The steady 6-DOF accelerations of an aircraft flying given aerodynamic coefficients.

The real trim of a virtual flight test asks whether the flow solver's loads, with the
engine's thrust, hold the aircraft in steady flight.  :class:`SteadyAccelerations` answers
with the aircraft's own equations of motion: its textbook composition with the
aerodynamics replaced by a Python component whose outputs (the six coefficients) are held
values, so that one compiled evaluation gives the body accelerations of any coefficient set
(the same rigid body, engine and air data that fly the maneuvers).
"""

from __future__ import annotations

import numpy as np

from ..aero.provider import CallbackAero
from ..errors import InputError

__all__ = ["SteadyAccelerations", "AccelerationResidual", "G0"]

#: standard gravity for expressing accelerations in g (ft/s^2)
G0 = 32.174
_COEFFS = ("cx", "cy", "cz", "cl", "cm", "cn")


def _held_coefficients(t, dt, vt, alpha, beta, p, q, r, elevator_deg, aileron_deg, rudder_deg, lef_deg=0.0):
    """Never called: the coefficients are set as the component's held outputs."""
    raise RuntimeError("SteadyAccelerations evaluates with held coefficients only")


class AccelerationResidual:
    """Body accelerations of one evaluation.

    Attributes
    ----------
    linear_g : ndarray (3,)
        ``(u_dot, v_dot, w_dot)`` in body axes [g].
    angular : ndarray (3,)
        ``(p_dot, q_dot, r_dot)`` [rad/s^2].
    outputs : dict
        The composition's signals that a flight control system reads (``nz``, ``ny``,
        ``qbar``, ``ps``, ``mach``, ``thrust_lbf``).
    """

    def __init__(self, linear_g, angular, outputs):
        self.linear_g = np.asarray(linear_g, dtype=float)
        self.angular = np.asarray(angular, dtype=float)
        self.outputs = dict(outputs)

    @property
    def max_linear_g(self) -> float:
        """Largest body acceleration component [g]."""
        return float(np.max(np.abs(self.linear_g)))

    @property
    def max_angular(self) -> float:
        """Largest angular acceleration component [rad/s^2]."""
        return float(np.max(np.abs(self.angular)))

    def __repr__(self) -> str:
        return (f"AccelerationResidual(linear {np.array2string(self.linear_g, precision=3)} g, angular "
                f"{np.array2string(self.angular, precision=3)} rad/s^2)")


class SteadyAccelerations:
    """Accelerations of ``aircraft`` at a state, controls and coefficient set.

    Parameters
    ----------
    aircraft : object
        An aircraft with ``analysis_system(aero=, lef=)`` and ``steady_power(throttle)``
        (``fs.F16``); HIFI takes the flap as a fifth control.
    """

    def __init__(self, aircraft):
        if not hasattr(aircraft, "analysis_system"):
            raise InputError(f"SteadyAccelerations: aircraft must be an aircraft such as fs.F16, got "
                             f"{type(aircraft).__name__}")
        self.aircraft = aircraft
        self.system = aircraft.analysis_system(aero=CallbackAero(_held_coefficients), lef="frozen")
        self._held = [self.system.held_names.index(c) for c in _COEFFS]
        self._n_ext = len(self.system.external)

    def evaluate(self, x, u, coefficients) -> AccelerationResidual:
        """Body accelerations with ``coefficients`` as the aerodynamics.

        Parameters
        ----------
        x : array_like (13,)
            Textbook state (``power`` is the engine's; give its steady value in a trim).
        u : array_like (4,) or (5,)
            Throttle and surfaces (deg); the flap (deg) fifth where the aircraft has one.
        coefficients : sequence of 6 float
            ``Cx, Cy, Cz, Cl, Cm, Cn`` about the centre of gravity (body axes).

        Returns
        -------
        AccelerationResidual
        """
        x = np.asarray(x, dtype=float)
        c = np.asarray(coefficients, dtype=float)
        if x.shape != (13,) or c.shape != (6,) or not (np.all(np.isfinite(x)) and np.all(np.isfinite(c))):
            raise InputError(f"SteadyAccelerations.evaluate: x (13 finite values) and coefficients (6 finite values) "
                             f"are required; got shapes {x.shape} and {c.shape}")
        ext = np.zeros(self._n_ext)
        uu = np.asarray(u, dtype=float)
        ext[:min(uu.size, self._n_ext)] = uu[:self._n_ext]
        held = self.system.held0.copy()
        held[self._held] = c
        xdot, sig = self.system.evaluate(x, ext, held=held)
        vt, alpha, beta = x[0], x[1], x[2]
        vtd, ad, bd = xdot[0], xdot[1], xdot[2]
        ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
        # u = vt cos(a) cos(b), v = vt sin(b), w = vt sin(a) cos(b), differentiated
        udot = vtd * ca * cb - vt * sa * cb * ad - vt * ca * sb * bd
        vdot = vtd * sb + vt * cb * bd
        wdot = vtd * sa * cb + vt * ca * cb * ad - vt * sa * sb * bd
        idx = self.system.index
        outputs = {k: float(sig[idx[k]]) for k in ("nz", "ny", "nx", "qbar", "ps", "mach", "thrust_lbf")
                   if k in idx}
        return AccelerationResidual(np.array([udot, vdot, wdot]) / G0, xdot[6:9].copy(), outputs)
