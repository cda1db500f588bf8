"""Flight-test instrumentation errors laid on a simulated record: noise, bias, scale factor, time delay.

A simulation records the truth; a flight test records it through sensors.  :func:`corrupt`
gives a record what an instrumentation system adds, per channel:

    measured(t) = (1 + scale) * true(t - delay) + bias + noise(t)

``noise`` is white and Gaussian with the channel's standard deviation, drawn from one seeded
generator (the same seed gives the same record); ``delay`` shifts the channel later by linear
interpolation (before the first sample the first value is held).  Channels that are derived
from others (``alpha_deg`` from ``alpha``, ``q_deg_s`` from ``q``, ``beta_deg`` ...) are
recomputed from the corrupted primary channel, so that the two spellings of one measurement
stay one measurement.

:data:`FLIGHT_TEST_NOISE` holds the default standard deviations.  They are of the order of
the noise levels of research flight-test instrumentation and the resolution of its
sensors, in the record's own units:

============================  =================  ==================================================
channel                       std deviation      reasoning
============================  =================  ==================================================
``alpha``, ``beta``           0.05 deg           nose-boom vanes: a potentiometer or synchro resolves
                                                 about 0.01-0.02 deg; boom vibration and turbulence
                                                 add a few hundredths of a degree
``p``, ``q``, ``r``           0.05 deg/s         tactical-grade rate gyros: 0.01-0.05 deg/s resolution,
                                                 the rest structural vibration
``nx``, ``ny``, ``nz``        0.005 g            servo accelerometers resolve 1e-4..1e-3 g; engine and
                                                 airframe vibration at the sensor give a few mg
``phi``, ``theta``, ``psi``   0.05 deg           INS / AHRS attitude (0.01-0.1 deg)
``vt``                        0.5 ft/s           air-data computer, about 0.1 % at Mach 0.6
``qbar``                      0.5 lbf/ft^2       pitot-static transducers, about 0.1 % of 400 lbf/ft^2
``alt``                       5 ft               static pressure at 10,000 ft
``elevator_deg`` etc.         0.02 deg           surface-position RVDTs / potentiometers
============================  =================  ==================================================

These are reasoned estimates, not a quoted table: Klein & Morelli (*Aircraft System
Identification*, 2006, ch. 9-10) describe such systems and give typical accuracies of the
same order; a real test's levels come from its own data (the residual spectra of the
compatibility check, :mod:`~fightersim.sysid.compatibility`).  The thrust is not a sensor
(an engine deck's estimate) and gets none.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..checks import finite_number
from ..errors import InputError
from .records import DERIVED_CHANNELS, channel, channel_names, sample_interval, time_base

__all__ = ["FLIGHT_TEST_NOISE", "corrupt"]

_DEG = np.pi / 180.0

#: default noise standard deviation per channel, in the channel's units (rad, rad/s, g, ...)
FLIGHT_TEST_NOISE = {
    "alpha": 0.05 * _DEG, "beta": 0.05 * _DEG,
    "p": 0.05 * _DEG, "q": 0.05 * _DEG, "r": 0.05 * _DEG,
    "nx": 0.005, "ny": 0.005, "nz": 0.005,
    "phi": 0.05 * _DEG, "theta": 0.05 * _DEG, "psi": 0.05 * _DEG,
    "vt": 0.5, "qbar": 0.5, "alt": 5.0,
    "elevator_deg": 0.02, "aileron_deg": 0.02, "rudder_deg": 0.02, "lef_deg": 0.02,
}

def _per_channel(spec, what: str, names, default=None) -> dict:
    """A {channel: value} dict from None, "default" (noise only) or a mapping, checked."""
    if spec is None:
        return {}
    if isinstance(spec, str):
        if spec == "default" and default is not None:
            return {k: v for k, v in default.items() if k in names}
        raise InputError(f"corrupt: {what}={spec!r} is not known; None, a dict of channel -> value"
                         + (" or 'default'" if default is not None else "") + " is accepted")
    if not isinstance(spec, Mapping):
        raise InputError(f"corrupt: {what} must be a dict of channel -> value, got {type(spec).__name__}")
    out = {}
    for name, value in spec.items():
        if name not in names:
            raise InputError(f"corrupt: {what} names channel {name!r}, which is not in the record; channels: "
                             f"{', '.join(names)}")
        if name in DERIVED_CHANNELS:
            primary = DERIVED_CHANNELS[name][0]
            raise InputError(f"corrupt: {what} names {name!r}, which is recomputed from {primary!r}; give "
                             f"{primary!r} (in its units) instead")
        nonneg = what in ("noise", "delay")
        out[name] = finite_number(value, f"{what}[{name!r}]", where="corrupt", nonnegative=nonneg)
    return out


def corrupt(record, noise="default", bias=None, scale=None, delay=None, seed: int = 0):
    """The record as an instrumentation system would have measured it.

    Parameters
    ----------
    record : TimeHistory or mapping
        The true flight (uniformly sampled).
    noise : "default", dict or None
        White-noise standard deviation per channel, in the channel's units;
        ``"default"`` applies :data:`FLIGHT_TEST_NOISE` to the channels the record has;
        None adds none.
    bias : dict, optional
        Constant offset per channel (channel units).
    scale : dict, optional
        Scale-factor error per channel (fraction: 0.02 reads 2 % high).
    delay : dict, optional
        Time delay per channel (s, >= 0): the channel reads its value of ``delay`` s
        earlier.
    seed : int
        Seed of the noise generator.

    Returns
    -------
    TimeHistory or dict
        A new record of the input's kind; channels not named are copied unchanged,
        the degree-unit spellings (``alpha_deg``, ``q_deg_s``, ...) recomputed.
        A TimeHistory's ``meta["instrumentation"]`` records what was applied.
    """
    t = time_base(record, "corrupt")
    dt = sample_interval(t, "corrupt")
    names = channel_names(record)
    sigma = _per_channel(noise, "noise", names, default=FLIGHT_TEST_NOISE)
    offsets = _per_channel(bias, "bias", names)
    factors = _per_channel(scale, "scale", names)
    lags = _per_channel(delay, "delay", names)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise InputError(f"corrupt: seed={seed!r} is invalid; an integer is accepted")
    rng = np.random.default_rng(int(seed))
    out = {}
    for name in names:
        values = np.asarray(record[name], dtype=float)
        if values.shape != t.shape:
            raise InputError(f"corrupt: channel {name!r} has {values.size} samples and the time base {t.size}; "
                             f"records whose channels share one time base are accepted")
        touched = name in sigma or name in offsets or name in factors or name in lags
        if not touched:
            out[name] = values.copy()
            continue
        x = channel(record, name, "corrupt")  # checked finite
        if lags.get(name, 0.0) > 0.0:
            if lags[name] > t[-1] - t[0]:
                raise InputError(f"corrupt: delay[{name!r}]={lags[name]} s exceeds the record's "
                                 f"{t[-1] - t[0]:.6g} s")
            x = np.interp(t - lags[name], t, x)
        x = (1.0 + factors.get(name, 0.0)) * x + offsets.get(name, 0.0)
        if sigma.get(name, 0.0) > 0.0:
            x = x + rng.normal(0.0, sigma[name], size=x.size)
        out[name] = x
    for name, (primary, factor) in DERIVED_CHANNELS.items():
        if name in out and primary in out:
            out[name] = out[primary] * factor
    info = {"noise": sigma, "bias": offsets, "scale": factors, "delay": lags, "seed": int(seed), "dt": dt}
    if hasattr(record, "units") and hasattr(record, "channels"):
        meta = dict(getattr(record, "meta", {}) or {})
        meta["instrumentation"] = info
        return type(record)(t.copy(), out, dict(record.units), meta)
    out["t"] = t.copy()
    return out
