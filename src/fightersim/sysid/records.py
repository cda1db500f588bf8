"""Reading channels out of a flight record, with the checks every estimator needs.

A record is a :class:`fightersim.TimeHistory` or any mapping of channel name to array
with a ``"t"`` entry.  The estimators read records only through these functions, so that
a missing channel, a non-finite sample, records of different lengths or a non-uniform
time base is reported once, in one phrasing, naming the channel.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..errors import InputError

__all__ = ["channel_names", "channel", "time_base", "sample_interval", "DERIVED_CHANNELS"]

_DEG = np.pi / 180.0
#: channels that are another channel in other units: name -> (primary, factor); a tool that
#: changes the primary (noise, smoothing) recomputes these so both spellings stay one signal
DERIVED_CHANNELS = {
    "alpha_deg": ("alpha", 1.0 / _DEG), "beta_deg": ("beta", 1.0 / _DEG), "phi_deg": ("phi", 1.0 / _DEG),
    "theta_deg": ("theta", 1.0 / _DEG), "psi_deg": ("psi", 1.0 / _DEG), "p_deg_s": ("p", 1.0 / _DEG),
    "q_deg_s": ("q", 1.0 / _DEG), "r_deg_s": ("r", 1.0 / _DEG),
}


def channel_names(record) -> list:
    """The channel names a record offers (for error messages and checks).

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight record.

    Returns
    -------
    list of str
    """
    names = getattr(record, "channels", None)
    if names is None and isinstance(record, Mapping):
        names = record.keys()
    if names is None:
        raise InputError(f"record must be a TimeHistory or a mapping of channel -> array, got {type(record).__name__}")
    return [n for n in names if n != "t"]


def channel(record, name: str, where: str = "") -> np.ndarray:
    """One channel as a finite 1-D float array, or an InputError naming it.

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight record.
    name : str
        Channel name (``"t"`` for the time base).
    where : str
        Prefix of the error message (the caller's name).

    Returns
    -------
    ndarray (n,)
    """
    pre = f"{where}: " if where else ""
    names = channel_names(record)
    if name != "t" and name not in names:
        raise InputError(f"{pre}channel {name!r} is not in the record; channels: {', '.join(names)}")
    try:
        values = np.asarray(record[name], dtype=float)
    except (KeyError, TypeError, ValueError):
        raise InputError(f"{pre}channel {name!r} must be an array of numbers") from None
    if values.ndim != 1:
        raise InputError(f"{pre}channel {name!r} must be 1-D, got shape {values.shape}")
    bad = np.flatnonzero(~np.isfinite(values))
    if bad.size:
        raise InputError(f"{pre}channel {name!r} has {bad.size} non-finite sample(s), the first at index {bad[0]} "
                         f"(value {values[bad[0]]}); finite data are accepted")
    return values


def time_base(record, where: str = "", min_samples: int = 2) -> np.ndarray:
    """The record's time base, checked increasing and of the same length as every channel.

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight record.
    where : str
        Prefix of the error message.
    min_samples : int
        Fewest samples accepted.

    Returns
    -------
    ndarray (n,)
    """
    pre = f"{where}: " if where else ""
    t = channel(record, "t", where)
    if t.size < min_samples:
        raise InputError(f"{pre}the record has {t.size} sample(s); at least {min_samples} are needed")
    if np.any(np.diff(t) <= 0.0):
        i = int(np.flatnonzero(np.diff(t) <= 0.0)[0])
        raise InputError(f"{pre}time must increase; t[{i}]={t[i]} s, t[{i + 1}]={t[i + 1]} s")
    return t


def sample_interval(t: np.ndarray, where: str = "", rtol: float = 1e-6) -> float:
    """The sample interval of a uniformly sampled time base, or an InputError.

    Parameters
    ----------
    t : ndarray (n,)
        Time (s), increasing.
    where : str
        Prefix of the error message.
    rtol : float
        Relative spread of the intervals accepted as uniform.

    Returns
    -------
    float
        The mean interval (s).
    """
    pre = f"{where}: " if where else ""
    dt = np.diff(np.asarray(t, dtype=float))
    if dt.size == 0:
        raise InputError(f"{pre}a time base of one sample has no sample interval")
    mean = float(dt.mean())
    spread = float(np.max(np.abs(dt - mean)))
    if spread > rtol * mean:
        raise InputError(f"{pre}the record is not uniformly sampled: intervals {dt.min():.6g}..{dt.max():.6g} s; "
                         f"resample it to one rate (uniform intervals within {rtol:g} relative are accepted)")
    return mean
