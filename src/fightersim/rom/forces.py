"""Force and moment coefficients from modal amplitudes: the eq. 5 fit and exact integration.

* :func:`fit_force_model`: ``C = F @ force_features(a, eta)`` by least squares on the
  training coefficients (Carlson eq. 5; optionally with the ``a_i eta_j`` products).
* :func:`modal_loads`: each mode's pressure integrated over the surface, as the parent's
  loads do (force ``dcp A n`` at each panel's moment arm, moments about the reference
  point), giving body-axis Cx, Cy, Cz, Cl, Cm, Cn linear in the amplitudes; the wind-axis
  CL, CD, CY follow by rotation with alpha and beta (:func:`wind_axes`).  It uses the
  undeflected normals and leaves out the parent's unsteady moment shift (the ``d(phi)/dt``
  pressure at its own centroid), which the snapshots do not carry.
"""

from __future__ import annotations

import numpy as np

from .features import force_features

__all__ = ["COEFFICIENTS", "fit_force_model", "modal_loads", "wind_axes"]

#: coefficient names, in the order of the force model's rows (those the snapshots carry)
COEFFICIENTS = ("CL", "CD", "CY", "Cl", "Cm", "Cn", "Cx", "Cy", "Cz")


def fit_force_model(a: np.ndarray, eta: np.ndarray, C: np.ndarray, terms, ridge: float = 1e-10) -> np.ndarray:
    """Least-squares ``F`` of ``C = F @ force_features(a, eta)``.

    Parameters
    ----------
    a : ndarray (samples, r)
        Modal amplitudes (projected snapshots).
    eta : ndarray (samples, m)
        Normalized operational variables.
    C : ndarray (samples, n_coefficients)
        Coefficients.
    terms : sequence of str
        Force-feature blocks.
    ridge : float
        Relative Tikhonov weight (keeps the solve defined when a variable never moved).

    Returns
    -------
    ndarray (n_coefficients, n_force_features)
    """
    X = force_features(a, eta, terms)
    rms = np.sqrt(np.mean(X ** 2, axis=0))
    s = np.where(rms > 0, rms, 1.0)
    Xs = X / s
    A = Xs.T @ Xs + ridge * X.shape[0] * np.eye(X.shape[1])
    return (np.linalg.solve(A, Xs.T @ C) / s[:, None]).T


def modal_loads(modes: np.ndarray, areas: np.ndarray, normals: np.ndarray, arms: np.ndarray,
                ref: dict) -> np.ndarray:
    """Body-axis coefficients per unit modal amplitude, rows Cx, Cy, Cz, Cl, Cm, Cn.

    Parameters
    ----------
    modes : ndarray (panels, r)
        Mode shapes (pressure coefficient per unit amplitude).
    areas : ndarray (panels,)
    normals : ndarray (panels, 3)
    arms : ndarray (panels, 3)
        Moment arms about the reference point.
    ref : dict
        ``area``, ``span``, ``chord``.

    Returns
    -------
    ndarray (6, r)
    """
    f = (areas[:, None] * normals)  # force per unit pressure coefficient / q
    m = np.cross(arms, f)
    P = np.vstack([f.T, m.T]) / ref["area"]
    P[3] /= ref["span"]
    P[4] /= ref["chord"]
    P[5] /= ref["span"]
    return P @ modes


def wind_axes(body: np.ndarray, alpha: np.ndarray, beta: np.ndarray) -> dict:
    """All nine coefficients from body-axis ``(steps, 6)`` Cx, Cy, Cz, Cl, Cm, Cn.

    Parameters
    ----------
    body : ndarray (steps, 6)
    alpha, beta : ndarray (steps,)
        [rad].

    Returns
    -------
    dict of str to ndarray
    """
    cx, cy, cz = body[:, 0], body[:, 1], body[:, 2]
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    return {"CL": -cz * ca + cx * sa, "CD": -cx * ca * cb - cy * sb - cz * sa * cb,
            "CY": -cx * ca * sb + cy * cb - cz * sa * sb, "Cl": body[:, 3], "Cm": body[:, 4], "Cn": body[:, 5],
            "Cx": cx, "Cy": cy, "Cz": cz}
