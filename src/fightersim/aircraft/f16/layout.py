"""The F-16's layout: the one source of the names and units of its states, controls and channels.

The 13-state textbook interface (``f16.derivatives``, trim, linearization), the simulator's
recorded channels and the linear models' names all follow from these tuples.
"""

from __future__ import annotations

__all__ = ["STATE_NAMES", "STATE_UNITS", "CONTROL_NAMES", "CONTROL_UNITS", "CHANNELS", "DEGREE_CHANNELS",
           "UNWRAPPED", "SURFACES", "OUTPUT_CHANNELS", "AERO_CHANNELS", "recorded_channels"]

#: the textbook state vector x (13)
STATE_NAMES = ("vt", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r", "north", "east", "alt", "power")
STATE_UNITS = ("ft/s", "rad", "rad", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s", "ft", "ft", "ft", "%")
#: the control vector u (4; HIFI takes the flap as an optional fifth)
CONTROL_NAMES = ("throttle", "elevator_deg", "aileron_deg", "rudder_deg", "lef_deg")
CONTROL_UNITS = ("0..1", "deg", "deg", "deg", "deg")
#: surfaces with actuators, in the order of ``F16.actuators``' rows
SURFACES = ("elevator", "aileron", "rudder", "lef")

#: what a simulation records, in order (each a signal of the composition)
CHANNELS = (
    *zip(STATE_NAMES, STATE_UNITS),
    ("throttle", "0..1"), ("elevator_cmd_deg", "deg"), ("aileron_cmd_deg", "deg"), ("rudder_cmd_deg", "deg"),
    ("elevator_deg", "deg"), ("aileron_deg", "deg"), ("rudder_deg", "deg"), ("lef_deg", "deg"),
)
#: channels recorded in degrees as well: (name, radian channel), placed after CHANNELS
DEGREE_CHANNELS = (("alpha_deg", "alpha"), ("beta_deg", "beta"), ("phi_deg", "phi"), ("theta_deg", "theta"),
                   ("psi_deg", "psi"), ("p_deg_s", "p"), ("q_deg_s", "q"), ("r_deg_s", "r"))
#: recorded after the degree channels
OUTPUT_CHANNELS = (("nx", "g"), ("ny", "g"), ("nz", "g"), ("mach", "-"), ("qbar", "lbf/ft^2"), ("ps", "lbf/ft^2"),
                   ("gamma_deg", "deg"), ("thrust_lbf", "lbf"), ("alt_rate", "ft/s"))
#: the aerodynamic model's coefficients (body axes about the cg, as the 6-DOF flew them):
#: (channel, signal), recorded last; named apart from the coefficients fightersim.sysid
#: recovers from the accelerations (``Cm``), which a flight test measures
AERO_CHANNELS = (("Cx_aero", "cx"), ("Cy_aero", "cy"), ("Cz_aero", "cz"), ("Cl_aero", "cl"), ("Cm_aero", "cm"),
                 ("Cn_aero", "cn"))
#: angles unwrapped after a run (continuous through full rolls and turns)
UNWRAPPED = ("phi", "psi")

_DEG = 57.29577951308232  # 180 / pi


def recorded_channels() -> tuple:
    """The TimeHistory channels in order: ``(name, unit, signal, scale)``, value = signal x scale."""
    return (tuple((n, u, n, 1.0) for n, u in CHANNELS)
            + tuple((n, "deg/s" if n.endswith("_s") else "deg", s, _DEG) for n, s in DEGREE_CHANNELS)
            + tuple((n, u, n, 1.0) for n, u in OUTPUT_CHANNELS)
            + tuple((n, "-", s, 1.0) for n, s in AERO_CHANNELS))
