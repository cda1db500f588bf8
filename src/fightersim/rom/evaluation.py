"""How well a ROM reproduces its parent: surface-pressure error (eq. 7), POD floor, NRMSE."""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .snapshots import Snapshots, read

__all__ = ["pressure_error", "pod_floor", "nrmse_pct", "coefficient_errors"]


def _pressure_of(x, n_panels: int | None = None):
    if hasattr(x, "delta_cp") and not isinstance(x, Snapshots):
        return np.asarray(x.t), np.asarray(x.delta_cp)
    if isinstance(x, Snapshots):
        return x.t, x.pressure
    raise InputError(f"{type(x).__name__} has no pressure history; a parent Result, Snapshots or a ROM "
                     "Prediction is accepted")


def _window(t: np.ndarray, skip: float) -> slice:
    k = int(np.searchsorted(t, t[0] + float(skip) - 1e-9))
    if k >= t.size:
        raise InputError(f"skip={skip!r} s leaves no step of the {t[-1] - t[0]:g} s record")
    return slice(k, None)


def pressure_error(reference, prediction, skip: float = 0.0) -> float:
    """Surface-pressure error of Carlson eq. 7 [percent].

    ``E = 100 sqrt( sum_t sum_i A_i (cp_ref - cp_rom)^2 / sum_t sum_i A_i cp_ref^2 )``:
    the area-weighted integral over the surface and the time of the maneuver.

    Parameters
    ----------
    reference : fightersim.uvlm.Result, Snapshots or str
        The parent's run (or its snapshot file).
    prediction : Prediction, Result or Snapshots
        Same time steps and panels.
    skip : float
        Seconds at the start left out (the parent's impulsive start) [s].

    Returns
    -------
    float
    """
    ref = read(reference)
    t, cp = _pressure_of(prediction)
    if cp.shape[1] != ref.n_panels:
        raise InputError(f"prediction has {cp.shape[1]} panels but the reference {ref.n_panels}; the same mesh "
                         "is accepted")
    n = min(t.size, ref.n_steps)
    if n < 1 or np.abs(t[:n] - ref.t[:n]).max() > 1e-6 * max(1.0, abs(ref.t[-1])):
        raise InputError("prediction and reference are not on the same time steps; predict with the reference's "
                         f"dt={ref.dt:g} s from t=0")
    s = _window(ref.t[:n], skip)
    q, p = ref.pressure[:n][s], cp[:n][s]
    return 100.0 * float(np.sqrt(np.sum((q - p) ** 2 * ref.areas) / np.sum(q ** 2 * ref.areas)))


def pod_floor(model, reference, skip: float = 0.0) -> float:
    """Eq. 7 error of the reference projected on the model's modes (the best any ROM of that basis does).

    Parameters
    ----------
    model : ROM
    reference : Result, Snapshots or str
    skip : float
        Seconds left out at the start [s].

    Returns
    -------
    float
    """
    from .model import check_mesh

    ref = read(reference)
    check_mesh(model, ref)
    s = _window(ref.t, skip)
    q = ref.pressure[s]
    rec = ((q * model.areas) @ model.modes) @ model.modes.T
    return 100.0 * float(np.sqrt(np.sum((q - rec) ** 2 * ref.areas) / np.sum(q ** 2 * ref.areas)))


def nrmse_pct(reference, prediction) -> float:
    """RMS error over the reference's range [percent] (``100 (1 - fightersim.metrics`` nrmse ``)``).

    Parameters
    ----------
    reference, prediction : array_like (n,)

    Returns
    -------
    float
        NaN for a constant reference.
    """
    from ..metrics.statistics import nrmse

    return 100.0 * (1.0 - nrmse(np.asarray(reference, float), np.asarray(prediction, float)))


def coefficient_errors(reference, prediction, names=("CL", "CD", "CY", "Cl", "Cm", "Cn"), skip: float = 0.0) -> dict:
    """NRMSE [percent] of each coefficient history.

    Parameters
    ----------
    reference : Result, Snapshots or str
    prediction : Prediction
    names : sequence of str
    skip : float
        Seconds left out at the start [s].

    Returns
    -------
    dict of str to float
    """
    ref = read(reference)
    n = min(ref.n_steps, prediction.t.size)
    s = _window(ref.t[:n], skip)
    return {k: nrmse_pct(ref.coefficients[k][:n][s], prediction.coefficients[k][:n][s]) for k in names
            if k in ref.coefficients and k in prediction.coefficients}
