"""The F-16 as components: which models make up its airframe for a flight or an analysis.

``simulation_plant`` builds what a simulation flies (quaternion attitude, the actuators as
set on the aircraft, the flap law with its lead-lag); ``analysis_components`` builds the
textbook interface (Euler angles, surfaces at their commands, the flap's steady schedule)
with the options of linearization (engine lag or not, thrust as an input, linear
actuators, the flap frozen or scheduled).
"""

from __future__ import annotations

import math

from ...actuators import actuator_component
from ...atmosphere import air_data_component
from ...rigid_body import rigid_body_component
from ...simulation.executive import Limit
from ...simulation.plant import Command, Plant
from . import constants as K
from .engine import engine_component
from .layout import SURFACES, UNWRAPPED, recorded_channels
from .lef_law import lef_law_component

__all__ = ["simulation_plant", "analysis_components", "commands", "GROUND_TOLERANCE_FT"]

#: ground contact below this altitude: a trim at sea level must not "touch down" on round-off
GROUND_TOLERANCE_FT = -1e-3
_D = 180.0 / math.pi


def rigid_body_params(f16) -> tuple:
    """The rigid body's parameters (see ``fightersim.rigid_body.RB_PARAMS``)."""
    return (1.0 / f16.mass, f16.g, f16.wing_area, f16.span, f16.chord, f16.engine_momentum, *f16.inertia_constants)


def commands(f16, u, flap: bool, thrust: bool = False, clip_throttle: bool = True) -> list:
    """The command channels, trimmed at ``u``."""
    lo, hi = (0.0, 1.0) if clip_throttle else (-math.inf, math.inf)
    first = (Command("thrust_lbf", "thrust_cmd", "lbf", float(u[0])) if thrust
             else Command("throttle", "throttle", "0..1", float(u[0]), lo, hi, travel=(0.0, 1.0)))
    act = f16.actuators
    out = [first] + [Command(f"{s}_deg", f"{s}_cmd_deg", "deg", float(u[1 + k]),
                             travel=(float(act[k, K.A_POS_MIN]), float(act[k, K.A_POS_MAX])))
                     for k, s in enumerate(SURFACES[:3])]
    if flap:
        out.append(Command("lef_deg", "lef_cmd_deg", "deg", float(u[4]) if len(u) > 4 else 0.0,
                           travel=(float(act[3, K.A_POS_MIN]), float(act[3, K.A_POS_MAX]))))
    return out


def _surfaces(f16, model: str, u, lef_actuated: bool) -> list:
    out = []
    act = f16.actuators
    for k, s in enumerate(SURFACES):
        if s == "lef" and not lef_actuated:
            continue
        row = act[k]
        m = model
        if model == "model":
            m = "ideal" if row[K.A_IDEAL] else "lag"
        init = float(u[1 + k]) if k < 3 else float(u[4])
        init = min(max(init, row[K.A_POS_MIN]), row[K.A_POS_MAX]) if m == "lag" else init
        out.append(actuator_component(s, row[K.A_BANDWIDTH], row[K.A_POS_MIN], row[K.A_POS_MAX], row[K.A_RATE],
                                      model=m, initial=init))
    return out


def simulation_plant(f16, x, u, aero, lef: str) -> Plant:
    """The airframe a simulation flies from state ``x`` (13) and controls ``u``.

    Parameters
    ----------
    f16 : F16
        The aircraft.
    x, u : ndarray
        Textbook state and controls (``u[4]``, when present, the flap's command).
    aero : AeroProvider
        The aerodynamics.
    lef : {"scheduled", "commanded", "none"}
        The flap on its control law, commanded as a channel, or absent (held at 0).

    Returns
    -------
    Plant
    """
    from ...kinematics import euler_to_quaternion
    import numpy as np

    quat = np.empty(4)
    euler_to_quaternion.py_func(x[3], x[4], x[5], quat)  # plain Python: set-up only
    init = dict(zip(("vt", "alpha", "beta"), x[:3]))
    init.update(zip(("q0", "q1", "q2", "q3"), quat))
    init.update(zip(("p", "q", "r", "north", "east", "alt"), x[6:12]))
    comps = [air_data_component(f16.atmosphere)]
    comps += rigid_body_component(rigid_body_params(f16), "quaternion", init)
    comps.append(engine_component("power", power=float(x[12]), thrust_scale=f16.thrust_scale))
    comps.append(aero.component())
    uu = list(u) + [0.0] * (5 - len(u))
    if lef == "scheduled":
        comps.append(lef_law_component(dynamic=True, alpha=float(x[1])))
    if lef == "scheduled" or (lef == "commanded" and len(u) < 5):
        uu[4] = f16.lef_schedule(x)  # the flap starts where its schedule holds it in trim
    comps += _surfaces(f16, "model", uu, lef_actuated=lef != "none")
    constants = {"lef_deg": (0.0, "deg")} if lef == "none" else {}
    cmds = commands(f16, uu, flap=lef == "commanded")
    a_lo, a_hi = f16.alpha_range_deg
    b_hi = f16.beta_range_deg[1]
    return Plant(
        components=comps, commands=cmds, channels=recorded_channels(), unwrap=UNWRAPPED,
        limits=[] if f16.ground_altitude_ft is None else [
            Limit("alt", f16.ground_altitude_ft + GROUND_TOLERANCE_FT, math.inf,
                  f"ground contact (altitude below {f16.ground_altitude_ft:g} ft)")],
        range_limits=aero.range_limits() if hasattr(aero, "range_limits") else [
            Limit("alpha", a_lo / _D, a_hi / _D, "angle of attack left the aerodynamic tables' range"),
            Limit("beta", -b_hi / _D, b_hi / _D, "sideslip left the aerodynamic tables' range")],
        constants=constants, description=repr(f16))


def analysis_components(f16, aero, *, engine: str = "power", actuators: str = "direct", lef: str = "scheduled",
                        u=None) -> tuple[list, list, dict]:
    """The textbook interface's components: Euler-angle rigid body, states in textbook order.

    Parameters
    ----------
    f16 : F16
        The aircraft.
    aero : AeroProvider
        The aerodynamics.
    engine : {"power", "static", "thrust"}
        Engine representation (see :func:`fightersim.linearize`).
    actuators : {"direct", "linear", "model"}
        Surfaces at their commands, first-order lags without limits (states
        ``elevator_act, aileron_act, rudder_act``, and ``thrust_act`` with thrust input), or
        the aircraft's actuator models.
    lef : {"scheduled", "frozen", "none"}
        HIFI flap on its steady schedule, held as the input ``lef_deg``, or absent.
    u : sequence, optional
        The trim controls (the commands' trim values).

    Returns
    -------
    components, commands, constants
    """
    comps = [air_data_component(f16.atmosphere)]
    comps += rigid_body_component(rigid_body_params(f16), "euler")
    thrust_lag = engine == "thrust" and actuators == "linear"
    comps.append(engine_component(engine, thrust_scale=f16.thrust_scale))
    if engine == "thrust":
        comps.append(actuator_component("thrust", 1.0, -math.inf, math.inf, math.inf,
                                        model="linear" if thrust_lag else "direct", unit="lbf"))
    comps.append(aero.component())
    uu = list(u if u is not None else [0.0] * 5) + [0.0] * 5
    act = f16.actuators
    for k, s in enumerate(SURFACES[:3]):
        row = act[k]
        comps.append(actuator_component(s, row[K.A_BANDWIDTH], row[K.A_POS_MIN], row[K.A_POS_MAX], row[K.A_RATE],
                                        model=actuators if actuators != "model" else (
                                            "ideal" if row[K.A_IDEAL] else "lag"), initial=uu[1 + k]))
    constants = {}
    if lef == "scheduled":
        comps.append(lef_law_component(dynamic=False))
        comps.append(actuator_component("lef", 0.0, -math.inf, math.inf, math.inf, model="direct"))
    elif lef == "frozen":
        comps.append(actuator_component("lef", 0.0, -math.inf, math.inf, math.inf, model="direct"))
    else:
        constants["lef_deg"] = (0.0, "deg")
    cmds = commands(f16, uu, flap=lef == "frozen", thrust=engine == "thrust", clip_throttle=False)
    return comps, cmds, constants
