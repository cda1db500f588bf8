"""The frame bookkeeping of the compiled loop: which discrete frames are due, what they hold.

These do not depend on the composition, so they are written once, here, rather than in the
loop template that every generated module carries.  They are inlined into each loop
(``inline="always"``): called across modules they would be real calls with eight array
arguments, three times a step, which costs the hot loop more than their typing costs the
compile.
"""

from __future__ import annotations

from .._numba import njit

__all__ = ["set_effective", "due_frames", "count_frames"]


@njit(inline="always")
def set_effective(t, held, prev, eff, held_comp, period, t_last, interp):
    """Effective discrete outputs at ``t``: held, or ramped over one frame (``interp``).

    Parameters
    ----------
    t : float
        Time (s).
    held, prev : ndarray
        Newest and previous frame's outputs, by held slot.
    eff : ndarray
        Written: what the continuous part sees.
    held_comp : ndarray of int
        Each slot's compiled component (-1: a Python component's, held as written).
    period, t_last : ndarray
        Each compiled component's frame period and last frame time (s).
    interp : ndarray of bool
        Each compiled component's outputs ramp (``hold="interpolate"``).
    """
    for j in range(held.shape[0]):
        c = held_comp[j]
        if c < 0:
            continue  # a Python component's slot: written by the executive, held
        if interp[c]:
            f = (t - t_last[c]) / period[c]
            f = min(max(f, 0.0), 1.0)
            eff[j] = prev[j] + f * (held[j] - prev[j])
        else:
            eff[j] = held[j]


@njit(inline="always")
def due_frames(t, eps, k_count, period, due):
    """Mark the compiled components whose next frame is at or before ``t`` (+ ``eps``).

    Parameters
    ----------
    t, eps : float
        Time and tolerance (s).
    k_count : ndarray of int
        Each component's next sample number.
    period : ndarray
        Frame periods (s).
    due : ndarray of bool
        Written: which are due.

    Returns
    -------
    bool
        Whether any is due.
    """
    any_due = False
    for c in range(period.shape[0]):
        d = k_count[c] * period[c] <= t + eps
        due[c] = d
        any_due = any_due or d
    return any_due


@njit(inline="always")
def count_frames(due, k_count, period, t_last):
    """Count the frames just run: each by its sample number, so sample times never drift.

    Parameters
    ----------
    due : ndarray of bool
        The frames that ran.
    k_count : ndarray of int
        Next sample numbers (advanced).
    period : ndarray
        Frame periods (s).
    t_last : ndarray
        Written: each frame's time (s).
    """
    for c in range(period.shape[0]):
        if due[c]:
            t_last[c] = k_count[c] * period[c]
            k_count[c] += 1
