"""Proper orthogonal decomposition of surface snapshots (Carlson eq. 1-3).

Method of snapshots with the panel-area inner product ``<u, v> = sum_i A_i u_i v_i``: the
correlation matrix ``R_mn = <q_m, q_n>`` (steps x steps, eq. 1) has eigenvectors ``V``
and eigenvalues ``lambda`` (the energies, largest first); the modes
``phi_k = sum_m V_mk q_m / sqrt(lambda_k)`` are orthonormal in the area inner product, so
the modal amplitudes of a snapshot are ``a_k = <q, phi_k>`` (eq. 3) and ``q = Phi a``
(eq. 2).  The snapshots are not centred (as in the paper): the constant terms of the
modal ODE carry the mean.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError

__all__ = ["POD", "pod", "choose_modes", "DEFAULT_ENERGY"]

#: the share of the snapshot energy the modes keep when their number is chosen by energy
DEFAULT_ENERGY = 0.99999


@dataclass
class POD:
    """A POD basis.

    Attributes
    ----------
    modes : ndarray (panels, n_modes)
        Mode shapes, orthonormal in the area inner product (``modes.T @ (areas * modes) = I``).
    energy : ndarray (n_all,)
        Eigenvalues of the correlation matrix, largest first (all of them, not only the kept).
    areas : ndarray (panels,)
        Panel areas (the inner product's weights).
    """

    modes: np.ndarray
    energy: np.ndarray
    areas: np.ndarray

    @property
    def n_modes(self) -> int:
        return int(self.modes.shape[1])

    @property
    def energy_fraction(self) -> float:
        """Share of the snapshot energy the kept modes hold."""
        return float(self.energy[:self.n_modes].sum() / self.energy.sum())

    def project(self, pressure: np.ndarray) -> np.ndarray:
        """Modal amplitudes ``a = Phi^T W q`` of snapshots (eq. 3).

        Parameters
        ----------
        pressure : ndarray (steps, panels) or (panels,)

        Returns
        -------
        ndarray (steps, n_modes) or (n_modes,)
        """
        return (np.asarray(pressure) * self.areas) @ self.modes

    def reconstruct(self, a: np.ndarray) -> np.ndarray:
        """Pressures ``q = Phi a`` of modal amplitudes (eq. 2).

        Parameters
        ----------
        a : ndarray (steps, n_modes) or (n_modes,)

        Returns
        -------
        ndarray (steps, panels) or (panels,)
        """
        return np.asarray(a) @ self.modes.T


def choose_modes(energy: np.ndarray, fraction: float = DEFAULT_ENERGY) -> int:
    """The fewest modes whose energy share reaches ``fraction``.

    Parameters
    ----------
    energy : ndarray
        Eigenvalues, largest first.
    fraction : float
        Share in (0, 1].

    Returns
    -------
    int
    """
    if not (0.0 < fraction <= 1.0):
        raise InputError(f"energy fraction {fraction!r} is invalid; a share in (0, 1] is accepted")
    c = np.cumsum(energy) / energy.sum()
    return int(min(np.searchsorted(c, fraction - 1e-15) + 1, energy.size))


def pod(pressure: np.ndarray, areas: np.ndarray, n_modes: int | None = None,
        energy: float = DEFAULT_ENERGY) -> POD:
    """POD by the method of snapshots with the panel-area inner product.

    Parameters
    ----------
    pressure : ndarray (steps, panels)
        Snapshots.
    areas : ndarray (panels,)
        Panel areas.
    n_modes : int, optional
        Modes kept; None chooses them by ``energy``.
    energy : float
        Energy share kept when ``n_modes`` is None.

    Returns
    -------
    POD
    """
    X = np.asarray(pressure, dtype=float)
    w = np.asarray(areas, dtype=float)
    steps = X.shape[0]
    if n_modes is not None:
        if isinstance(n_modes, bool) or not isinstance(n_modes, (int, np.integer)) or n_modes < 1:
            raise InputError(f"n_modes={n_modes!r} is invalid; a positive integer or None (by energy) is accepted")
        if n_modes > min(steps, X.shape[1]):
            raise InputError(f"n_modes={n_modes} needs at least as many snapshots, but there are {steps} "
                             f"snapshots of {X.shape[1]} panels; n_modes <= {min(steps, X.shape[1])} is accepted")
    sw = np.sqrt(w)
    if steps <= X.shape[1]:  # the method of snapshots proper: eigenpairs of R (steps x steps)
        R = (X * w) @ X.T
        lam, V = np.linalg.eigh(R)
        order = np.argsort(lam)[::-1]
        lam, V = np.clip(lam[order], 0.0, None), V[:, order]
    else:  # more snapshots than panels: the same eigenpairs of R from the thin SVD of X W^1/2
        V, s, _ = np.linalg.svd(X * sw, full_matrices=False)
        lam = s ** 2
    # modes of (numerically) zero energy have no direction: never keep them
    rank = int(np.sum(lam > lam[0] * 1e-13)) if lam[0] > 0 else 0
    if rank == 0:
        raise InputError("snapshots are all zero; no POD basis exists")
    r = choose_modes(lam[:rank], energy) if n_modes is None else int(n_modes)
    if r > rank:
        raise InputError(f"n_modes={r} exceeds the {rank} independent snapshots; n_modes <= {rank} is accepted")
    modes = X.T @ (V[:, :r] / np.sqrt(lam[:r]))
    # one more Gram-Schmidt pass in the weighted norm keeps the modes orthonormal to round-off
    q, _ = np.linalg.qr(sw[:, None] * modes)
    signs = np.sign(np.sum(q * (sw[:, None] * modes), axis=0))
    modes = q * signs / sw[:, None]
    return POD(modes, lam, w)
