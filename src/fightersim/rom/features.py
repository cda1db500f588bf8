"""The terms of the modal ODE (Carlson eq. 4) and of the force model (eq. 5).

Operational variables ``eta`` (nine, :data:`VARIABLES`) enter in normalized form: each raw
variable is first made physical for the pressure coefficient (angles in radians, body rates
as reduced rates ``p b / 2V``, ``q c / 2V``, ``r b / 2V``, because the pressure coefficient
of a lattice depends on ``omega / V``), then centred and scaled to the training range,
``eta_i = (g_i - center_i) / scale_i``, so that every variable spans about -1..1 in
training.  ``eta_rate`` is the time derivative of that ``eta`` [1/s].

The feature vector, in this order (blocks kept per ``terms``):

====================  ===================================  =====================
block                 entries                              count (r modes, m vars)
====================  ===================================  =====================
``const``             1                                    1
``eta``               eta_1 .. eta_m                       m
``eta_rate``          deta_1/dt .. deta_m/dt               m
``eta2``              eta_i eta_j, i <= j (row-major)      m (m + 1) / 2
``eta_rate2``         deta_i deta_j, i <= j                m (m + 1) / 2
``a``                 a_1 .. a_r                           r
``a2``                a_i a_j, i <= j (row-major)          r (r + 1) / 2
``a_eta``             a_i eta_j (i slow, j fast)           r m
====================  ===================================  =====================


The force features are ``[1, eta, a]`` (eq. 5) and optionally ``a_eta`` (a_i eta_j),
which lets a linear-in-pressure body force be turned to wind axes (CL, CD) at high alpha.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError

__all__ = ["VARIABLES", "TERMS", "DEFAULT_TERMS", "FORCE_TERMS", "DEFAULT_FORCE_TERMS", "features",
           "force_features", "feature_blocks", "physical_variables", "quadratic"]

#: the operational variables, in the order of ``eta``
VARIABLES = ("alpha_deg", "beta_deg", "p", "q", "r", "elevator_deg", "aileron_deg", "rudder_deg", "speed")
#: every term block of the modal ODE, in feature order
TERMS = ("const", "eta", "eta_rate", "eta2", "eta_rate2", "a", "a2", "a_eta")
#: the eq. 4 terms kept by default (the rates enter linearly, as in eq. 4)
DEFAULT_TERMS = ("const", "eta", "eta_rate", "eta2", "a", "a2", "a_eta")
FORCE_TERMS = ("const", "eta", "a", "a_eta")
DEFAULT_FORCE_TERMS = ("const", "eta", "a", "a_eta")


def quadratic(x: np.ndarray) -> np.ndarray:
    """The products ``x_i x_j``, ``i <= j``, row-major (the last axis is the vector).

    Parameters
    ----------
    x : ndarray (..., n)

    Returns
    -------
    ndarray (..., n (n + 1) / 2)
    """
    i, j = np.triu_indices(x.shape[-1])
    return x[..., i] * x[..., j]


def feature_blocks(terms, n_modes: int, n_vars: int) -> list:
    """``(name, start, stop)`` of every kept block in the feature vector.

    Parameters
    ----------
    terms : sequence of str
        Kept blocks (a subset of :data:`TERMS` or :data:`FORCE_TERMS`).
    n_modes, n_vars : int
        Modes r and operational variables m.

    Returns
    -------
    list of (str, int, int)
    """
    r, m = n_modes, n_vars
    size = {"const": 1, "eta": m, "eta_rate": m, "eta2": m * (m + 1) // 2, "eta_rate2": m * (m + 1) // 2,
            "a": r, "a2": r * (r + 1) // 2, "a_eta": r * m}
    unknown = [t for t in terms if t not in size]
    if unknown:
        raise InputError(f"terms {unknown} are not known; accepted: {', '.join(TERMS)}")
    out, k = [], 0
    for name in TERMS:
        if name in terms:
            out.append((name, k, k + size[name]))
            k += size[name]
    return out


def features(a: np.ndarray, eta: np.ndarray, eta_rate: np.ndarray, terms=DEFAULT_TERMS) -> np.ndarray:
    """The modal-ODE feature vector (order: module docstring), one row per sample.

    Parameters
    ----------
    a : ndarray (..., r)
        Modal amplitudes.
    eta : ndarray (..., m)
        Normalized operational variables.
    eta_rate : ndarray (..., m)
        Their time derivatives [1/s].
    terms : sequence of str
        Kept blocks.

    Returns
    -------
    ndarray (..., n_features)
    """
    a, eta, eta_rate = np.asarray(a, float), np.asarray(eta, float), np.asarray(eta_rate, float)
    parts = []
    for name in TERMS:
        if name not in terms:
            continue
        if name == "const":
            parts.append(np.ones(a.shape[:-1] + (1,)))
        elif name == "eta":
            parts.append(eta)
        elif name == "eta_rate":
            parts.append(eta_rate)
        elif name == "eta2":
            parts.append(quadratic(eta))
        elif name == "eta_rate2":
            parts.append(quadratic(eta_rate))
        elif name == "a":
            parts.append(a)
        elif name == "a2":
            parts.append(quadratic(a))
        elif name == "a_eta":
            parts.append((a[..., :, None] * eta[..., None, :]).reshape(a.shape[:-1] + (-1,)))
    return np.concatenate(parts, axis=-1)


def force_features(a: np.ndarray, eta: np.ndarray, terms=DEFAULT_FORCE_TERMS) -> np.ndarray:
    """The force-model feature vector ``[1, eta, a (, a_i eta_j)]`` (eq. 5).

    Parameters
    ----------
    a : ndarray (..., r)
        Modal amplitudes.
    eta : ndarray (..., m)
        Normalized operational variables.
    terms : sequence of str
        Kept blocks of :data:`FORCE_TERMS`.

    Returns
    -------
    ndarray (..., n_force_features)
    """
    bad = [t for t in terms if t not in FORCE_TERMS]
    if bad:
        raise InputError(f"force terms {bad} are not known; accepted: {', '.join(FORCE_TERMS)}")
    return features(a, eta, np.zeros_like(np.asarray(eta, float)), terms)


def physical_variables(motion: dict, ref: dict, where: str = "motion") -> np.ndarray:
    """The operational variables in the physical form the features use, ``(steps, 9)``.

    Angles [rad], reduced rates ``p b / 2V``, ``q c / 2V``, ``r b / 2V``, speed [length/s].

    Parameters
    ----------
    motion : dict of str to ndarray (steps,)
        Channels by the names of :data:`VARIABLES` (missing kinematic channels are an error).
    ref : dict
        ``span`` and ``chord`` [length].
    where : str
        What the motion is, for messages.

    Returns
    -------
    ndarray (steps, 9)
    """
    missing = [v for v in VARIABLES if v not in motion]
    if missing:
        raise InputError(f"{where}: motion: variable(s) {', '.join(missing)} missing; the ROM's operational "
                         f"variables are {', '.join(VARIABLES)}")
    g = {k: np.asarray(motion[k], dtype=float) for k in VARIABLES}
    V = g["speed"]
    return np.stack([np.radians(g["alpha_deg"]), np.radians(g["beta_deg"]), g["p"] * ref["span"] / (2 * V),
                     g["q"] * ref["chord"] / (2 * V), g["r"] * ref["span"] / (2 * V),
                     np.radians(g["elevator_deg"]), np.radians(g["aileron_deg"]), np.radians(g["rudder_deg"]),
                     V], axis=-1)
