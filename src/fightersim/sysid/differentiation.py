"""Smoothing and numerical differentiation of measured signals.

The moment coefficients need the angular accelerations, which flight-test data do not
record: they are differentiated from the measured body rates.  Two methods:

``"local_polynomial"`` (Savitzky-Golay)
    A polynomial of degree ``order`` is fitted by least squares to the ``window`` samples
    centred on each sample; its value and slope at the centre are the smoothed signal and
    its derivative.  The filter is central, so it adds no time shift; at the ends the
    polynomial fitted to the first (last) window is evaluated off-centre.  With ``order``
    3 a window of 2 m + 1 samples differentiates cubics exactly; the bandwidth shrinks as
    the window grows (about ``(order + 1) / (window dt)`` Hz / 3 for the slope).
``"fourier"``
    The line joining the end points is removed so that the record starts and ends at
    zero, the remainder is extended as an odd function (its periodic extension then has a
    continuous value and slope, so the transform has no end-point leakage), and the
    discrete Fourier transform is low-passed (flat to ``cutoff_hz``, a raised-cosine
    taper to zero at 1.5 ``cutoff_hz``) and differentiated by ``j omega``.  The line's
    slope is added back.  This is the Fourier smoothing of Morelli & Klein (Aircraft
    System Identification, ch. 11) with a fixed cut-off in place of their Wiener filter.
``"wiener"``
    The same transform with the optimal (Wiener) filter in place of the fixed low-pass:
    the noise floor ``N^2`` is the mean power of the upper half of the band (estimated as
    its median / 0.455, the median of a one-degree chi-square over its mean, the odd
    extension's transform being imaginary; a few signal lines there do not move it), the signal's power
    ``S^2`` the transform's power smoothed over 9 lines less that floor, and each line is
    weighted by ``S^2 / (S^2 + N^2)``; above the lowest frequency where the smoothed
    power falls to 3 ``N^2`` (the cut-off, :func:`wiener_cutoff`) every weight is zero.
    No cut-off to choose: the record's own spectrum sets it.  White noise is assumed
    (the floor flat); a record whose signal fills the whole band has no floor to find and
    is returned nearly unsmoothed.
"""

from __future__ import annotations

import numpy as np

from ..checks import finite_number
from ..errors import InputError
from .records import DERIVED_CHANNELS, channel, channel_names, sample_interval, time_base

__all__ = ["smooth_derivative", "DIFFERENTIATION_METHODS", "wiener_cutoff", "smooth_record"]

DIFFERENTIATION_METHODS = ("local_polynomial", "fourier", "wiener")
_WIENER_LINES = 9        # spectral lines averaged for the signal power estimate
_WIENER_THRESHOLD = 3.0  # smoothed power / noise floor above which a line holds signal
_CHI2_1_MEDIAN = 0.45494  # median of a chi-square variable of one degree of freedom, over its mean


def smooth_derivative(x, dt: float, method: str = "local_polynomial", window: int = 11, order: int = 3,
                      cutoff_hz: float | None = None) -> tuple:
    """The smoothed signal and its time derivative.

    Parameters
    ----------
    x : array_like (n,)
        Uniformly sampled signal.
    dt : float
        Sample interval (s).
    method : {"local_polynomial", "fourier", "wiener"}
        Savitzky-Golay local polynomial (default), Fourier-domain smoothing with a fixed
        cut-off, or with the optimal (Wiener) filter; see the module notes.
    window : int
        Local polynomial: samples in each fit (odd, > ``order``).
    order : int
        Local polynomial: degree of the fitted polynomial.
    cutoff_hz : float, optional
        Fourier: the pass band's edge (Hz); required with ``method="fourier"``.

    Returns
    -------
    tuple of ndarray
        ``(smoothed, derivative)``, each (n,); the derivative per second.
    """
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or not np.all(np.isfinite(x)):
        raise InputError(f"smooth_derivative: x must be a finite 1-D array, got shape {x.shape}")
    dt = finite_number(dt, "dt", where="smooth_derivative", positive=True)
    if method == "local_polynomial":
        return _local_polynomial(x, dt, window, order)
    if method == "fourier":
        if cutoff_hz is None:
            raise InputError("smooth_derivative: method='fourier' needs cutoff_hz= (Hz), e.g. 5.0")
        cutoff = finite_number(cutoff_hz, "cutoff_hz", where="smooth_derivative", positive=True)
        return _fourier(x, dt, cutoff)
    if method == "wiener":
        if x.size < 4 * _WIENER_LINES:
            raise InputError(f"smooth_derivative: the Wiener method needs at least {4 * _WIENER_LINES} samples, "
                             f"got {x.size}")
        return _fourier(x, dt, None)
    raise InputError(f"smooth_derivative: method={method!r} is not known; accepted: {', '.join(DIFFERENTIATION_METHODS)}")


def _local_polynomial(x: np.ndarray, dt: float, window: int, order: int) -> tuple:
    from scipy.signal import savgol_filter

    if isinstance(window, bool) or not isinstance(window, (int, np.integer)) or window < 3 or window % 2 == 0:
        raise InputError(f"smooth_derivative: window={window!r} is invalid; an odd integer >= 3 is accepted")
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or not 1 <= order < window:
        raise InputError(f"smooth_derivative: order={order!r} is invalid; an integer 1 <= order < window "
                         f"({window}) is accepted")
    if x.size < window:
        raise InputError(f"smooth_derivative: the signal has {x.size} samples, fewer than window={window}")
    # mode="interp": the end windows' polynomials are evaluated off-centre, no padding is invented
    smoothed = savgol_filter(x, window, order, deriv=0, mode="interp")
    slope = savgol_filter(x, window, order, deriv=1, delta=dt, mode="interp")
    return smoothed, slope


def _odd_extension(x: np.ndarray) -> tuple:
    """The record less its end-point line, extended as an odd function; and that line."""
    n = x.size
    k = np.arange(n)
    slope_per_sample = (x[-1] - x[0]) / (n - 1)
    line = x[0] + slope_per_sample * k
    y = x - line  # zero at both ends
    return np.concatenate([y, -y[-2:0:-1]]), line, slope_per_sample  # period 2n - 2


def _wiener_gain(power: np.ndarray, f: np.ndarray) -> tuple:
    """Wiener weights of the lines of a spectrum, and the cut-off above which they are zero."""
    upper = power[f > 0.5 * f[-1]]
    # the odd extension's transform is imaginary: a noise line's power is chi-square with one
    # degree of freedom, whose median is 0.4549 times its mean
    floor = float(np.median(upper)) / _CHI2_1_MEDIAN if upper.size else 0.0
    smoothed = np.convolve(power, np.ones(_WIENER_LINES) / _WIENER_LINES, mode="same")
    if floor <= 0.0:
        return np.ones_like(f), float(f[-1])
    # the cut-off is where the signal's spectrum first meets the floor: isolated lines above it
    # (a discrete controller's frame rate aliased into the band) are not taken for signal
    below = np.flatnonzero(smoothed[1:] <= _WIENER_THRESHOLD * floor)
    cutoff = float(f[below[0]]) if below.size else float(f[-1])
    gain = np.clip(1.0 - floor / np.maximum(smoothed, 1e-300), 0.0, 1.0)
    gain[f > cutoff] = 0.0
    gain[0] = 1.0  # the mean is kept
    return gain, cutoff


def wiener_cutoff(x, dt: float) -> float:
    """The cut-off frequency the Wiener smoother finds in a signal's spectrum.

    Parameters
    ----------
    x : array_like (n,)
        Uniformly sampled signal.
    dt : float
        Sample interval (s).

    Returns
    -------
    float
        The lowest frequency (Hz) where the smoothed power falls to three times the noise floor.
    """
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size < 4 * _WIENER_LINES or not np.all(np.isfinite(x)):
        raise InputError(f"wiener_cutoff: x must be a finite 1-D array of at least {4 * _WIENER_LINES} samples, "
                         f"got shape {x.shape}")
    dt = finite_number(dt, "dt", where="wiener_cutoff", positive=True)
    ext, _, _ = _odd_extension(x)
    spec = np.fft.rfft(ext)
    return _wiener_gain(np.abs(spec) ** 2, np.fft.rfftfreq(ext.size, dt))[1]


def _fourier(x: np.ndarray, dt: float, cutoff: float | None) -> tuple:
    n = x.size
    if n < 4:
        raise InputError(f"smooth_derivative: the Fourier method needs at least 4 samples, got {n}")
    ext, line, slope_per_sample = _odd_extension(x)
    f = np.fft.rfftfreq(ext.size, dt)
    spec = np.fft.rfft(ext)
    if cutoff is None:
        gain, _ = _wiener_gain(np.abs(spec) ** 2, f)
    else:
        gain = np.ones_like(f)
        band = (f > cutoff) & (f < 1.5 * cutoff)
        gain[band] = 0.5 * (1.0 + np.cos(np.pi * (f[band] - cutoff) / (0.5 * cutoff)))
        gain[f >= 1.5 * cutoff] = 0.0
    spec = spec * gain
    smooth = np.fft.irfft(spec, ext.size)[:n]
    deriv = np.fft.irfft(spec * (2j * np.pi * f), ext.size)[:n]
    return smooth + line, deriv + slope_per_sample / dt


def smooth_record(record, channels, method: str = "wiener", **options):
    """A copy of a record with the named channels smoothed.

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight record (uniformly sampled).
    channels : sequence of str
        Channels to smooth; the rest are copied.  The degree spellings of a smoothed
        angle or rate (``alpha_deg`` for ``alpha``, ``q_deg_s`` for ``q``) follow it.
    method : {"wiener", "fourier", "local_polynomial"}
        The smoother (see :func:`smooth_derivative`).
    **options : dict
        Further keyword arguments of :func:`smooth_derivative` (``cutoff_hz``, ``window``, ...).

    Returns
    -------
    TimeHistory or dict
        The record's kind.
    """
    t = time_base(record, "smooth_record")
    dt = sample_interval(t, "smooth_record")
    if isinstance(channels, str):
        channels = (channels,)
    out = {n: np.asarray(record[n], dtype=float).copy() for n in channel_names(record)}
    for name in channels:
        out[name] = smooth_derivative(channel(record, name, "smooth_record"), dt, method=method, **options)[0]
    for name, (primary, factor) in DERIVED_CHANNELS.items():
        if name in out and primary in channels:
            out[name] = out[primary] * factor
    if hasattr(record, "units") and hasattr(record, "channels"):
        meta = dict(getattr(record, "meta", {}) or {})
        meta["smoothed"] = {"channels": tuple(channels), "method": method, **options}
        return type(record)(t.copy(), out, dict(record.units), meta)
    out["t"] = t.copy()
    return out
