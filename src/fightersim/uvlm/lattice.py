"""The bound vortex lattice: rings, influence matrix, LU factors and the trailing-edge placement.

The lattice lives in the stretched (Prandtl-Glauert-Goethert) frame and is fixed in body
axes, so its influence matrix is built and factorized once; only a new placement of the
newest shed vortex (:meth:`BoundLattice.place_trailing_edge`) rebuilds the trailing-edge
columns and refactorizes.  Control surfaces deflect through the normals of the right-hand
side, never through the matrix.
"""

from __future__ import annotations

import warnings

import numpy as np
import scipy.linalg as sla

from ..errors import MeshError
from .frames import stretched_direction
from .influence import ring_influence_matrix, segments_induced_velocity
from .mesh import Mesh

__all__ = ["BoundLattice", "factorize", "unique_segments"]


def factorize(A: np.ndarray, name: str):
    """LU factors of an influence matrix, refusing a (nearly) singular one.

    Parameters
    ----------
    A : ndarray (n, n)
        Normal velocity at the collocation points per unit ring circulation.
    name : str
        Mesh name for the error messages.

    Returns
    -------
    tuple
        The factors of :func:`scipy.linalg.lu_factor`.

    Raises
    ------
    MeshError
        If the matrix is not finite or its pivot ratio is below 1e-9.
    """
    if not np.all(np.isfinite(A)):
        raise MeshError(f"mesh {name!r}: the influence matrix is not finite (a collocation point on "
                        "another surface's vortex?); surfaces must not touch or overlap")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", sla.LinAlgWarning)  # a singular matrix is refused below
        lu = sla.lu_factor(A, check_finite=False)
    d = np.abs(np.diag(lu[0]))
    ratio = float(d.min() / d.max()) if d.max() > 0 else 0.0
    if not ratio > 1e-9:
        raise MeshError(f"mesh {name!r}: the influence matrix is singular (pivot ratio {ratio:.2g}); "
                        "two surfaces coincide or nearly do, which a lattice cannot resolve")
    return lu


def unique_segments(sm: Mesh, rings: np.ndarray, ext_rings: np.ndarray | None):
    """Unique segments of the bound lattice and the circulation map of each.

    Each segment carries ``Gamma[plus] - Gamma[minus]`` (-1: none).  With trailing-edge
    extension rings each surface gets one more virtual row of rings with its trailing-edge
    panels' circulations; the shared leg between a trailing-edge ring and its extension
    carries nothing and is left out.

    Parameters
    ----------
    sm : Mesh
        The (stretched) lattice: its surfaces' shapes.
    rings : ndarray (n_panels, 4, 3)
        Ring vertices (the trailing-edge rings as placed).
    ext_rings : ndarray (n_te, 4, 3) or None
        Trailing-edge extension rings.

    Returns
    -------
    segments : list of 6 ndarray (m,)
        Start x, y, z and end x, y, z of every segment.
    plus, minus : ndarray (m,) int
        Panels whose circulations the segment carries with sign + and - (-1: none).
    """
    a, b, gp, gm = [], [], [], []
    off = 0
    k_te = 0
    for s in sm.surfaces:
        nc, ns = s.n_chord, s.n_span
        rr = rings[off: off + nc * ns].reshape(nc, ns, 4, 3)
        nk = nc + (ext_rings is not None)  # ring rows, the extension included
        r = np.empty((nk + 1, ns + 1, 3))
        r[:nc, :ns] = rr[:, :, 0]
        r[:nc, ns] = rr[:, -1, 1]
        r[nc, :ns] = rr[-1, :, 3]
        r[nc, ns] = rr[-1, -1, 2]
        if ext_rings is not None:
            e = ext_rings[k_te: k_te + ns]
            r[nc + 1, :ns] = e[:, 3]
            r[nc + 1, ns] = e[-1, 2]
        j = np.arange(ns)
        jj = np.arange(ns + 1)

        def idx(i, col, nc=nc, nk=nk, ns=ns, off=off):
            row = min(i, nc - 1) if i <= nk - 1 else -1  # the extension row has the TE rings' Gamma
            ok = (i >= 0) & (row >= 0) & (col >= 0) & (col < ns)
            return np.where(ok, off + row * ns + col, -1)

        for k in range(nk + 1):
            if ext_rings is not None and k == nc:
                continue  # trailing-edge ring's back leg = extension's front leg: cancels
            a.append(r[k, :ns]), b.append(r[k, 1:]), gp.append(idx(k, j)), gm.append(idx(k - 1, j))
        for k in range(nk):
            a.append(r[k]), b.append(r[k + 1]), gp.append(idx(k, jj - 1)), gm.append(idx(k, jj))
        off += nc * ns
        k_te += ns
    a, b = np.concatenate(a), np.concatenate(b)
    segments = [np.ascontiguousarray(v) for v in (a[:, 0], a[:, 1], a[:, 2], b[:, 0], b[:, 1], b[:, 2])]
    return segments, np.concatenate(gp), np.concatenate(gm)


class BoundLattice:
    """Bound vortex rings of the stretched lattice with their factorized influence matrix.

    Parameters
    ----------
    sm : Mesh
        The stretched lattice (the physical one at M = 0).
    normals : ndarray (n_panels, 3)
        Undeflected physical panel normals: the matrix's no-penetration directions.
    beta : float
        Prandtl-Glauert factor (maps the physical shed direction into the lattice's frame).
    bound_core : float
        Core radius of bound-on-bound influence [length].
    name : str
        Mesh name for error messages.

    Attributes
    ----------
    cx, cy, cz : ndarray (n_panels,)
        Collocation points.
    rings : ndarray (n_panels, 4, 3)
        Ring vertices; the trailing-edge rings' back legs where the newest shed vortex is.
    te_points : ndarray (n_te_points, 3)
        The newest shed vortex's line (the wake's first line).
    V : ndarray (n_panels, n_panels, 3)
        Velocity at the collocation points per unit ring circulation (extension included).
    A : ndarray (n_panels, n_panels)
        Its normal component; ``lu`` its LU factors.
    offset, direction : float or None, ndarray (3,) or None
        Trailing-edge placement (:meth:`place_trailing_edge`).
    ext_rings : ndarray (n_te, 4, 3) or None
        Extension rings from a quarter of the last panel to the newest shed vortex.
    V_ext : ndarray (n_panels * 3, n_te) or None
        Their velocity at the collocation points per unit circulation.
    segments, segment_plus, segment_minus
        The unique segments (:func:`unique_segments`).
    """

    def __init__(self, sm: Mesh, normals: np.ndarray, beta: float, bound_core: float, name: str):
        self.sm = sm
        self.normals = normals
        self.beta = beta
        self.bound_core = bound_core
        self.name = name
        c = np.ascontiguousarray(sm.collocation.T)
        self.cx, self.cy, self.cz = c[0].copy(), c[1].copy(), c[2].copy()
        self.rings = sm.rings.copy()
        self.te_points = sm.te_points.copy()
        self.V = ring_influence_matrix(self.cx, self.cy, self.cz, self.rings, bound_core)
        self.A = np.einsum("ijk,ik->ij", self.V, normals)
        self.lu = factorize(self.A, name)
        self.offset = None  # None: quarter of the last panel (steady VLM placement)
        self.direction = None  # None: along the chord; else the shed path's unit vector (body axes)
        self.ext_rings = None
        self.V_ext = None
        self._te_cols = None  # (trailing-edge rings, their influence columns) of the last placement
        self.segments, self.segment_plus, self.segment_minus = unique_segments(sm, self.rings, None)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """Ring circulations for a right-hand side of normal velocities.

        Parameters
        ----------
        rhs : ndarray (n_panels,) or (n_panels, k)
            Minus the normal velocity to cancel at the collocation points.

        Returns
        -------
        ndarray
        """
        return sla.lu_solve(self.lu, rhs, check_finite=False)

    def place_trailing_edge(self, offset: float | None, direction: np.ndarray | None = None) -> bool:
        """Put the newest shed vortex ``offset`` behind the trailing edge.

        Up to a quarter of the last panel the path runs along the chord (the steady
        lattice's placement); beyond it along ``direction`` when one is given, carried by
        an extension ring per trailing-edge panel with that panel's circulation.  The
        trailing-edge influence columns are rebuilt and the matrix refactorized.

        Parameters
        ----------
        offset : float or None
            Path length behind the trailing edge [length], stretched frame; None: a quarter
            of the last panel's chord.
        direction : array-like (3,), optional
            Physical direction of the path beyond the quarter panel (body axes); None
            continues along the chord.

        Returns
        -------
        bool
            False when the placement was already this one (nothing rebuilt).
        """
        if direction is not None:
            direction = np.asarray(direction, dtype=float)
            direction = direction / np.linalg.norm(direction)
        same_dir = (direction is None and self.direction is None) or (
            direction is not None and self.direction is not None and np.allclose(direction, self.direction))
        if offset == self.offset and same_dir:
            return False
        sm = self.sm
        if direction is not None:
            d_str = stretched_direction(direction, self.beta)
        std, end = [], []
        for s in sm.surfaces:
            c = s.corners
            d = c[-1] - c[-2]
            nd = np.linalg.norm(d, axis=1)
            mean_dir = d.sum(axis=0) / np.linalg.norm(d.sum(axis=0))
            u = np.where(nd[:, None] > 1e-12, d / np.maximum(nd, 1e-300)[:, None], mean_dir)
            if offset is None:
                std.append(c[-1] + 0.25 * d)
                end.append(std[-1])
                continue
            q = np.minimum(offset, 0.25 * nd)  # along the chord, at most the steady quarter panel
            std.append(c[-1] + q[:, None] * u)
            rest = (offset - q)[:, None]
            end.append(std[-1] + rest * (u if direction is None else d_str[None, :]))
        std, end = np.concatenate(std, axis=0), np.concatenate(end, axis=0)
        rings = sm.rings.copy()
        ext = np.empty((sm.te_panels.size, 4, 3))
        k = 0
        for s_i, s in enumerate(sm.surfaces):
            po, ns = sm.wake_point_offset[s_i], sm.wake_n_span[s_i]
            for j in range(ns):
                p = sm.te_panels[k]
                rings[p, 2] = std[po + j + 1]
                rings[p, 3] = std[po + j]
                ext[k] = (std[po + j], std[po + j + 1], end[po + j + 1], end[po + j])
                k += 1
        has_ext = bool(np.any(np.abs(end - std) > 0.0))
        te_rings = np.ascontiguousarray(rings[sm.te_panels])
        cached = self._te_cols
        if cached is not None and np.array_equal(cached[0], te_rings):
            cols = cached[1]  # a re-aim along a new wind keeps the trailing-edge rings
        else:
            cols = ring_influence_matrix(self.cx, self.cy, self.cz, te_rings, self.bound_core)
            self._te_cols = (te_rings, cols)
        # the extension is wake in all but name (off the surface, the trailing-edge rings'
        # circulation): in the matrix, as it must be solved for, and in the velocity that
        # loads the panels, like the wake's (left out of that velocity, the F-16 at 30 deg
        # lost 3-8 % of CL at dt 0.01-0.02 s even with the path along the wind)
        self.V_ext = None
        if has_ext:
            self.V_ext = ring_influence_matrix(self.cx, self.cy, self.cz, np.ascontiguousarray(ext),
                                               self.bound_core)
            cols = cols + self.V_ext
            # (points x 3, rings) for one matrix-vector product a step (an einsum over the
            # 3-D array cost 0.3 ms a step at 500 panels)
            self.V_ext = np.ascontiguousarray(self.V_ext.transpose(0, 2, 1).reshape(-1, ext.shape[0]))
        self.V[:, sm.te_panels] = cols
        self.A[:, sm.te_panels] = np.einsum("ijk,ik->ij", cols, self.normals)
        self.rings, self.te_points = rings, end
        self.ext_rings = ext if has_ext else None
        self.lu = factorize(self.A, self.name)
        self.offset = offset
        self.direction = direction
        self.segments, self.segment_plus, self.segment_minus = unique_segments(sm, self.rings, self.ext_rings)
        return True

    def segment_strengths(self, gamma: np.ndarray) -> np.ndarray:
        """Circulation of every unique segment of :attr:`segments` for ring circulations ``gamma``.

        Parameters
        ----------
        gamma : ndarray (n_panels,)
            Ring circulations.

        Returns
        -------
        ndarray (m,)
        """
        return np.where(self.segment_plus >= 0, gamma[self.segment_plus], 0.0) - \
            np.where(self.segment_minus >= 0, gamma[self.segment_minus], 0.0)

    def velocity(self, gamma: np.ndarray, px: np.ndarray, py: np.ndarray, pz: np.ndarray, core: float,
                 single: bool = False) -> np.ndarray:
        """Velocity induced by the bound rings (and the extension) at field points.

        Parameters
        ----------
        gamma : ndarray (n_panels,)
            Ring circulations.
        px, py, pz : ndarray (n,)
            Field points (stretched frame).
        core : float
            Core radius of the segments [length] (the wake's: the points are wake points).
        single : bool
            Sum in float32.

        Returns
        -------
        ndarray (n, 3)
        """
        g = np.where(self.segment_plus >= 0, gamma[self.segment_plus], 0.0) - \
            np.where(self.segment_minus >= 0, gamma[self.segment_minus], 0.0)
        u = np.zeros((3, px.size))
        segments_induced_velocity(px, py, pz, *self.segments, g, np.full(g.size, core), u[0], u[1], u[2], single)
        return u.T
