"""Fly the 6-DOF with a flow solver as its aerodynamics (the Python-callback path).

:class:`FlowSolverAero` turns any :class:`fightersim.uvlm.flow_solver.FlowSolver` (the
built-in unsteady vortex lattice, or a wrapper around an external CFD code) into the
``aero=`` callback of :func:`fightersim.simulate`: each step it moves the solver's grids to
the aircraft's state (one :class:`~fightersim.uvlm.flow_solver.GridMotion`, the body plus
every control surface, ``n_grids x 15``) and returns the body-axis coefficients, which the
compiled rigid body, engine and actuators then fly for one step.

Engine effects are the COMSAC paper's "method 1": the engine's thrust (and its rotor's
angular momentum) come from the aircraft's engine model inside the 6-DOF and are added to
the flow solver's aerodynamic loads there; the solver sees the engine faces as far field
(a ``thrust_lbf`` boundary value would be method 2, left to a solver that models them).
"""

from __future__ import annotations

import copy

import numpy as np

__all__ = ["FlowSolverAero"]


def _euler_to_rotation(phi: float, theta: float, psi: float) -> np.ndarray:
    """Body -> inertial (north-east-down) rotation of yaw-pitch-roll Euler angles [rad]."""
    cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    inertial_to_body = np.array([[ct * cp, ct * sp, -st],
                                 [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
                                 [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct]])
    return inertial_to_body.T


class FlowSolverAero:
    """A flow solver as the ``aero=`` callback of :func:`fightersim.simulate`.

    Parameters
    ----------
    flow : FlowSolver
        The solver (e.g. ``parent.flow_solver.UVLMFlowSolver(parent.UVLM(mesh, ...))``).
    moment_shift : float
        ``x_ref - x_cg``: the solver's moment reference minus the aircraft's centre of
        gravity, fractions of the mean chord (positive when the cg lies ahead of the
        reference).  Cm gains ``Cz * moment_shift`` and Cn loses ``Cy * moment_shift *
        cbar / b``, the transfer the F-16 build-up uses with ``xcgr - xcg``.
    cbar_over_b : float
        Mean chord over span of the solver's reference geometry (F-16: 11.32/30).
    cd0 : float
        Profile drag coefficient added to the body-axis force, for external solvers that
        compute none (default 0: the parent with its fuselage, ``f16_configuration(...,
        body=True)``, computes its zero-lift drag by a component build-up); enters as
        ``Cx -= cd0 cos(alpha) cos(beta)``, ``Cz -= cd0 sin(alpha) cos(beta)``,
        ``Cy -= cd0 sin(beta)``.
    attitude : (float, float, float), optional
        Euler angles ``(phi, theta, psi)`` [rad] of the grids at the first step, so that the
        motion matrix's rotations are the aircraft's attitude (the solver itself reads only
        their increments); identity without.

    Attributes
    ----------
    last_motion : GridMotion or None
        The grid motion passed to the solver at the last step.
    last_output : FlowOutput or None
        What the solver returned at the last step (coefficients and surface field).
    steps : int
        Steps advanced since construction (or the last :meth:`restore_state`'s count).
    step_hook : callable or None
        Called with no argument after every step (a progress bar).

    Examples
    --------
    >>> from fightersim import parent                                     # doctest: +SKIP
    >>> flow = parent.flow_solver.UVLMFlowSolver(parent.UVLM(parent.f16_configuration(300)))
    >>> th = fs.simulate(f16, tp, t_final=2.0, dt=0.01, aero=FlowSolverAero(flow))
    """

    def __init__(self, flow, moment_shift: float = 0.0, cbar_over_b: float = 11.32 / 30.0, cd0: float = 0.0,
                 attitude=None):
        from ..errors import InputError
        from ..uvlm.flow_solver import BodyKinematics

        for name, v in (("moment_shift", moment_shift), ("cbar_over_b", cbar_over_b), ("cd0", cd0)):
            if not np.isfinite(v):
                raise InputError(f"FlowSolverAero: {name}={v!r} must be finite")
        self.flow = flow
        self.kinematics = BodyKinematics(flow)
        self.moment_shift = float(moment_shift)
        self.cbar_over_b = float(cbar_over_b)
        self.cd0 = float(cd0)
        self.description = f"FlowSolverAero({type(flow).__name__}, cd0={self.cd0})"
        self.last_motion = None
        self.last_output = None
        self.steps = 0
        self.step_hook = None
        if attitude is not None:
            self.set_attitude(*attitude)

    def set_attitude(self, phi: float, theta: float, psi: float) -> None:
        """Set the grids' attitude (before the first step, or after a restore).

        Parameters
        ----------
        phi, theta, psi : float
            Euler angles [rad].
        """
        from ..errors import InputError

        angles = np.array([phi, theta, psi], dtype=float)
        if angles.shape != (3,) or not np.all(np.isfinite(angles)):
            raise InputError(f"FlowSolverAero.set_attitude: (phi, theta, psi)={tuple(angles)!r} must be three "
                             "finite angles (rad)")
        self.kinematics.R = _euler_to_rotation(*angles)

    def __call__(self, t, dt, vt, alpha, beta, p, q, r, elevator_deg, aileron_deg, rudder_deg, lef_deg=0.0):
        """Advance the solver one step; body-axis coefficients about the cg.

        Parameters
        ----------
        t : float
            Time (s); the solver marches with ``dt``.
        dt : float
            Step (s).
        vt : float
            True airspeed (ft/s).
        alpha, beta : float
            Angle of attack and sideslip (rad).
        p, q, r : float
            Body rates (rad/s).
        elevator_deg, aileron_deg, rudder_deg : float
            Actual surface deflections (deg, Stevens & Lewis signs).
        lef_deg : float
            Leading-edge flap (deg, leading edge down): the HIFI airframe's flap (its
            schedule, or the FLCS's command), 0 for LOFI.  Moves the solver's ``lef_deg``
            control (the F-16 mesh's two flaps).

        Returns
        -------
        tuple of float
            ``(Cx, Cy, Cz, Cl, Cm, Cn)``.
        """
        kin = self.kinematics
        controls = {"elevator_deg": elevator_deg, "aileron_deg": aileron_deg, "rudder_deg": rudder_deg}
        if lef_deg:
            controls["lef_deg"] = lef_deg
        if not kin.started:
            self.flow.initialize(kin.motion(vt, alpha, beta, p, q, r, dt, controls))
            kin.started = True
        motion = kin.motion(vt, alpha, beta, p, q, r, dt, controls)
        out = self.flow.advance(motion, dt)
        self.last_motion, self.last_output = motion, out
        self.steps += 1
        c = out.coefficients
        cx, cy, cz, cl, cm, cn = c["Cx"], c["Cy"], c["Cz"], c["Cl"], c["Cm"], c["Cn"]
        ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
        cx -= self.cd0 * ca * cb
        cy -= self.cd0 * sb
        cz -= self.cd0 * sa * cb
        cm += cz * self.moment_shift
        cn -= cy * self.moment_shift * self.cbar_over_b
        if self.step_hook is not None:
            self.step_hook()
        return cx, cy, cz, cl, cm, cn

    # -- restarts ------------------------------------------------------------------------
    def save_state(self) -> dict:
        """A deep copy of the flow state and of the grids' kinematics (a restart).

        Returns
        -------
        dict
            ``flow`` (the solver's :meth:`save_state`), ``kinematics`` (attitude, position,
            surface centres, started) and ``steps``; plain numpy arrays and numbers, so it
            pickles.
        """
        kin = self.kinematics
        return {"flow": copy.deepcopy(self.flow.save_state()),
                "kinematics": {"R": kin.R.copy(), "X": kin.X.copy(),
                               "centres": {k: v.copy() for k, v in kin.centres.items()},
                               "started": bool(kin.started)},
                "steps": int(self.steps)}

    def restore_state(self, state: dict) -> None:
        """Restore a state from :meth:`save_state` (the state is not consumed).

        Parameters
        ----------
        state : dict
            From :meth:`save_state`.
        """
        self.flow.restore_state(copy.deepcopy(state["flow"]))
        kin, k = self.kinematics, state["kinematics"]
        kin.R, kin.X = np.array(k["R"], dtype=float), np.array(k["X"], dtype=float)
        kin.centres = {n: np.array(v, dtype=float) for n, v in k["centres"].items()}
        kin.started = bool(k["started"])
        self.steps = int(state.get("steps", 0))
        self.last_motion = self.last_output = None
