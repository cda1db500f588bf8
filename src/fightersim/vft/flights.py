"""Flights of a virtual flight test: the closed-loop aircraft from its trim, on a flow solver
or on its tables, through the same inputs.

The flow-solver flight is the slower path of :func:`fightersim.simulate`: the FLCS, the
actuators, the engine and the rigid body are compiled, and the flow solver is a Python
component advanced once per plant step (its step is the plant's), moved by the grid-motion
matrix of the body and every control surface, the flap among them (the FLCS drives it).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError

__all__ = ["fly_restart", "fly_tables", "DEFAULT_DT"]

#: the plant step of the study (s): two steps per 64 Hz FLCS frame, 5 ft of flight per wake row at Mach 0.6
DEFAULT_DT = 1.0 / 128.0


def _flcs(trim, controller):
    if controller is not None:
        return controller
    from ..control import F16FLCS

    return F16FLCS(trim=trim)


def fly_restart(aircraft, restart, aero, inputs=None, t_final: float = 10.0, dt: float | None = None,
                controller=None, progress=None, pilot=None):
    """Fly from a restart with a flow solver as the aerodynamics.

    Parameters
    ----------
    aircraft : F16
        The aircraft (mass, engine, actuators, flap).
    restart : Restart
        Where to start; its flow state is restored into ``aero`` first.
    aero : FlowSolverAero
        The flow solver as aerodynamics.
    inputs : dict of str -> Signal, optional
        Pilot channels and surface injections (after the FLCS).
    t_final : float
        Duration (s).
    dt : float, optional
        Plant step (s); the restart's (the step its wake was settled with) by default.
    controller : object, optional
        The flight control system (default ``F16FLCS(trim=restart.trim)``).
    progress : Progress, optional
        Advanced by one per flow-solver step.
    pilot : object, optional
        A pilot model (``fs.control.PilotPID``, a maneuver's ``pilot``).

    Returns
    -------
    TimeHistory
    """
    from ..simulation.simulate import simulate

    dt = restart.trim.dt if dt is None else float(dt)
    if abs(dt - restart.trim.dt) > 1e-12:
        raise InputError(f"fly_restart: dt={dt!r} s differs from the restart's {restart.trim.dt!r} s; the wake was "
                         "settled at the restart's step (re-trim at the new step)")
    restart.apply(aero)
    aero.step_hook = (lambda: progress.update(1)) if progress is not None else None
    try:
        th = simulate(aircraft, (restart.x.copy(), np.asarray(restart.u, dtype=float).copy()), t_final=t_final,
                      dt=dt, inputs=inputs or {}, aero=aero, controller=_flcs(restart.trim, controller),
                      pilot=pilot)
    finally:
        aero.step_hook = None
    th.meta["flow_steps"] = int(aero.steps)
    return th


def fly_tables(aircraft, trim_point, inputs=None, t_final: float = 10.0, dt: float = DEFAULT_DT, controller=None,
               pilot=None):
    """Fly the same inputs on the aircraft's own tables from their trim.

    Parameters
    ----------
    aircraft : F16
        The aircraft on its tables.
    trim_point : TrimPoint
        The tables' trim (the pre-trim).
    inputs : dict of str -> Signal, optional
        Pilot channels and surface injections.
    t_final : float
        Duration (s).
    dt : float
        Plant step (s).
    controller : object, optional
        The flight control system (default ``F16FLCS(trim=trim_point)``).
    pilot : object, optional
        A pilot model.

    Returns
    -------
    TimeHistory
    """
    from ..simulation.simulate import simulate

    return simulate(aircraft, trim_point, t_final=t_final, dt=dt, inputs=inputs or {},
                    controller=_flcs(trim_point, controller), pilot=pilot)
