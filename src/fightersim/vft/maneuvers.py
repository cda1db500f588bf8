"""The study's maneuvers: the paper's four virtual flight tests and two new ones to validate on.

At Mach 0.6 and 10,000 ft, through the FLCS (stick and pedal in -1..1 of full force; the
multisines injected on the surfaces after the FLCS with the pilot's controls at trim, as
the paper flies them).  About 42 s of coupled flight for the four:

=====================  ==============================================================
``pitch_doublet``      aft-then-forward pitch stick, 0.25 of full force, 1 s each way
``yaw_doublet``        right-then-left pedal, 0.3 of full force, 1 s each way
``long_multisine``     Schroeder-phased multisine on the elevator, 1.5 deg, 0.1-1.5 Hz, 10 s
``lat_multisine``      orthogonal multisines on aileron and rudder, 2 deg, 0.1-1.5 Hz, 10 s
=====================  ==============================================================

The validation maneuvers (flown on the tables, never used for fitting) are of another kind:
``long_validation`` a pitch-stick 3-2-1-1 and ``lat_validation`` a roll-stick doublet
followed by a pedal doublet.
"""

from __future__ import annotations

from ..errors import InputError
from ..maneuvers import library
from ..signals import inputs as sig

__all__ = ["STUDY_MANEUVERS", "VALIDATION_MANEUVERS", "study_maneuver", "LONGITUDINAL", "LATERAL"]

#: the paper's four virtual flight tests (Tables 1-4), in order
STUDY_MANEUVERS = ("pitch_doublet", "yaw_doublet", "long_multisine", "lat_multisine")
#: the new maneuvers the identified models are validated on (Tables 5-6)
VALIDATION_MANEUVERS = ("long_validation", "lat_validation")
#: which maneuvers are longitudinal / lateral-directional
LONGITUDINAL = ("pitch_doublet", "long_multisine", "long_validation")
LATERAL = ("yaw_doublet", "lat_multisine", "lat_validation")


def _lat_validation():
    inputs = {"roll_stick": sig.doublet(0.15, start=1.0, width=1.0), "pedal": sig.doublet(0.25, start=5.0, width=0.75)}
    return library.Maneuver("lat_validation", 10.0, inputs,
                            description="roll-stick doublet 0.15 (1 s each way), then pedal doublet 0.25 (0.75 s)")


_BUILDERS = {
    "pitch_doublet": lambda: library.pitch_doublet(amplitude=0.25, start=1.0, width=1.0, t_final=8.0),
    "yaw_doublet": lambda: library.yaw_doublet(amplitude=0.3, start=1.0, width=1.0, t_final=8.0),
    "long_multisine": lambda: _renamed(library.multisine(("elevator_deg",), amplitude=1.5, f_min=0.1, f_max=1.5,
                                                         duration=10.0, dt=0.01, start=1.0), "long_multisine"),
    "lat_multisine": lambda: _renamed(library.multisine(("aileron_deg", "rudder_deg"), amplitude=2.0, f_min=0.1,
                                                        f_max=1.5, duration=10.0, dt=0.01, start=1.0),
                                      "lat_multisine"),
    "long_validation": lambda: _renamed(library.pitch_3211(amplitude=0.15, start=1.0, unit=0.5, t_final=10.0),
                                        "long_validation"),
    "lat_validation": _lat_validation,
}


def _renamed(m, name):
    m.name = name
    return m


def study_maneuver(name: str):
    """One of the study's maneuvers by name.

    Parameters
    ----------
    name : str
        One of :data:`STUDY_MANEUVERS` or :data:`VALIDATION_MANEUVERS`.

    Returns
    -------
    fightersim.maneuvers.Maneuver
    """
    if name not in _BUILDERS:
        raise InputError(f"maneuver {name!r} is not a maneuver of the study; accepted: {', '.join(_BUILDERS)}")
    return _BUILDERS[name]()
