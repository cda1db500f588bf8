"""Compiled Biot-Savart kernels of the vortex-lattice method.

Every kernel works on straight vortex segments.  A vortex ring is four segments; a
structured lattice of rings is evaluated through its *unique* segments (each interior
edge once, with the difference of the two neighbouring ring strengths), which halves
the work.  Points are stored structure-of-arrays (``px, py, pz``) so that the inner
loop over points vectorizes.

Units: lengths in any consistent unit (ft in the F-16 configuration), circulation in
length^2/time, velocities in length/time.
"""

from __future__ import annotations

import numpy as np
from numba import prange

from .._numba import njit

__all__ = [
    "segments_induced_velocity",
    "lattice_segments",
    "ring_influence_matrix",
    "point_core_induced_velocity",
    "point_core_influence",
]

_FOUR_PI_INV = 1.0 / (4.0 * np.pi)
_BLOCK = 16


@njit
def _segment_terms(r1x, r1y, r1z, x0, y0, z0, l2c, tiny):
    """Biot-Savart terms of one straight segment at one point (the shared inner formula).

    ``r1`` is the point minus the segment start, ``(x0, y0, z0)`` the segment vector and
    ``l2c = core^2 |segment|^2 (+ tiny)`` the core regularization.  Returns ``(f, cx, cy,
    cz)``: the induced velocity per unit circulation is ``f (cx, cy, cz) / (4 pi)``.
    Scalars only, so the compiled callers keep it inlined and reference-count nothing.
    """
    r2x = r1x - x0
    r2y = r1y - y0
    r2z = r1z - z0
    cx = r1y * r2z - r1z * r2y
    cy = r1z * r2x - r1x * r2z
    cz = r1x * r2y - r1y * r2x
    c2 = cx * cx + cy * cy + cz * cz + l2c
    r1 = np.sqrt(r1x * r1x + r1y * r1y + r1z * r1z + tiny)
    r2 = np.sqrt(r2x * r2x + r2y * r2y + r2z * r2z + tiny)
    # one division: (d1/r1 - d2/r2)/c2 = (d1 r2 - d2 r1) / (r1 r2 c2)
    num = (x0 * r1x + y0 * r1y + z0 * r1z) * r2 - (x0 * r2x + y0 * r2y + z0 * r2z) * r1
    return num / (r1 * r2 * c2), cx, cy, cz


def _make_segment_kernel(tiny):
    """Compile-time specialization of the segment kernel for one float type."""

    def kernel(px, py, pz, ax, ay, az, bx, by, bz, g, core, ux, uy, uz):
        n = px.shape[0]
        m = ax.shape[0]
        nb = (n + _BLOCK - 1) // _BLOCK
        for blk in prange(nb):
            i0 = blk * _BLOCK
            i1 = min(n, i0 + _BLOCK)
            nn = i1 - i0
            lx = px[i0:i1].copy()
            ly = py[i0:i1].copy()
            lz = pz[i0:i1].copy()
            vx = np.zeros_like(lx)
            vy = np.zeros_like(lx)
            vz = np.zeros_like(lx)
            for k in range(m):
                gk = g[k]
                if gk == 0.0:
                    continue
                x1 = ax[k]
                y1 = ay[k]
                z1 = az[k]
                x0 = bx[k] - x1
                y0 = by[k] - y1
                z0 = bz[k] - z1
                l2c = core[k] * core[k] * (x0 * x0 + y0 * y0 + z0 * z0) + tiny
                for i in range(nn):
                    f, cx, cy, cz = _segment_terms(lx[i] - x1, ly[i] - y1, lz[i] - z1, x0, y0, z0, l2c, tiny)
                    f *= gk
                    vx[i] += f * cx
                    vy[i] += f * cy
                    vz[i] += f * cz
            for i in range(nn):
                ux[i0 + i] += vx[i]
                uy[i0 + i] += vy[i]
                uz[i0 + i] += vz[i]

    return kernel


_kernel64 = njit(parallel=True, fastmath=False, error_model="numpy")(_make_segment_kernel(np.float64(1e-24)))
_kernel32 = njit(parallel=True, fastmath=False, error_model="numpy")(_make_segment_kernel(np.float32(1e-30)))


def segments_induced_velocity(px, py, pz, ax, ay, az, bx, by, bz, g, core, ux, uy, uz, single=False):
    """Add the velocity induced by straight vortex segments at a set of points.

    Parameters
    ----------
    px, py, pz : ndarray (n,)
        Field points.
    ax, ay, az, bx, by, bz : ndarray (m,)
        Segment start and end points; the circulation runs from a to b.
    g : ndarray (m,)
        Segment circulations [length^2/time].
    core : ndarray (m,)
        Core radius of each segment [length]: the kernel is regularized as
        ``h^2 + core^2`` with ``h`` the distance to the segment's line.
    ux, uy, uz : ndarray (n,)
        Velocities (float64), incremented in place [length/time].
    single : bool
        Evaluate in float32 (about twice as fast; relative error ~1e-6).

    Notes
    -----
    Points are processed in blocks of 16 (one block per thread task) with block-local
    copies, so the loop over the points of a block vectorizes (``error_model="numpy"``
    lets LLVM emit packed divisions and square roots; no fastmath).
    """
    gs = g * _FOUR_PI_INV
    if not single:
        _kernel64(px, py, pz, ax, ay, az, bx, by, bz, gs, core, ux, uy, uz)
        return
    f = np.float32
    vx, vy, vz = np.zeros(px.size, f), np.zeros(px.size, f), np.zeros(px.size, f)
    _kernel32(px.astype(f), py.astype(f), pz.astype(f), ax.astype(f), ay.astype(f), az.astype(f), bx.astype(f),
              by.astype(f), bz.astype(f), gs.astype(f), core.astype(f), vx, vy, vz)
    ux += vx
    uy += vy
    uz += vz


@njit(fastmath=False)
def lattice_segments(pts, gam, pt_off, strip_off, n_span, n_rows, core_lead, core, out_a, out_b, out_g, out_c):
    """Unique segments of several structured ring lattices sharing a row count.

    Parameters
    ----------
    pts : ndarray (n_rows_max + 1, n_points_total, 3)
        Lattice corner points, row-major in the "chordwise" (row) index; the lattices
        of all surfaces are side by side along axis 1.
    gam : ndarray (n_rows_max, n_strips_total)
        Ring circulations.
    pt_off, strip_off, n_span : ndarray (n_surfaces,) int
        Offsets of each lattice's points and strips along axis 1, and its strip count.
    n_rows : int
        Number of active rows (rings) of every lattice.
    core_lead, core : float
        Core radius of the leading row of segments (which coincide with the bound
        trailing-edge segments and must cancel them exactly) and of all others [length].
    out_a, out_b : ndarray (3, m_max)
        Output segment end points (coordinate-major, so each coordinate is contiguous).
    out_g, out_c : ndarray (m_max,)
        Output segment circulations and core radii.

    Returns
    -------
    int
        Number of segments written.
    """
    m = 0
    if n_rows == 0:
        return 0
    for s in range(pt_off.shape[0]):
        po = pt_off[s]
        so = strip_off[s]
        ns = n_span[s]
        # spanwise edges: row k, between span points j and j+1 (direction +j)
        for k in range(n_rows + 1):
            for j in range(ns):
                gk = gam[k, so + j] if k < n_rows else 0.0
                gp = gam[k - 1, so + j] if k > 0 else 0.0
                for d in range(3):
                    out_a[d, m] = pts[k, po + j, d]
                    out_b[d, m] = pts[k, po + j + 1, d]
                out_g[m] = gk - gp
                out_c[m] = core_lead if k == 0 else core
                m += 1
        # chordwise edges: column j, between rows k and k+1 (direction +k)
        for k in range(n_rows):
            for j in range(ns + 1):
                gl = gam[k, so + j - 1] if j > 0 else 0.0
                gr = gam[k, so + j] if j < ns else 0.0
                for d in range(3):
                    out_a[d, m] = pts[k, po + j, d]
                    out_b[d, m] = pts[k + 1, po + j, d]
                out_g[m] = gl - gr
                out_c[m] = core
                m += 1
    return m


@njit(parallel=True, fastmath=False, error_model="numpy")
def ring_influence_matrix(px, py, pz, rings, core):
    """Velocity induced at points by unit-strength vortex rings.

    Parameters
    ----------
    px, py, pz : ndarray (n,)
        Field points.
    rings : ndarray (m, 4, 3)
        Ring vertices in circulation order (A, B, C, D).
    core : float
        Core radius [length].

    Returns
    -------
    ndarray (n, m, 3)
        Velocity per unit circulation.
    """
    n = px.shape[0]
    m = rings.shape[0]
    out = np.zeros((n, m, 3))
    core2 = core * core
    tiny = 1e-24
    for i in prange(n):
        for j in range(m):
            vx = 0.0
            vy = 0.0
            vz = 0.0
            for e in range(4):
                x1 = rings[j, e, 0]
                y1 = rings[j, e, 1]
                z1 = rings[j, e, 2]
                e2 = (e + 1) % 4
                x0 = rings[j, e2, 0] - x1
                y0 = rings[j, e2, 1] - y1
                z0 = rings[j, e2, 2] - z1
                l2c = core2 * (x0 * x0 + y0 * y0 + z0 * z0) + tiny
                f, cx, cy, cz = _segment_terms(px[i] - x1, py[i] - y1, pz[i] - z1, x0, y0, z0, l2c, tiny)
                f *= _FOUR_PI_INV
                vx += f * cx
                vy += f * cy
                vz += f * cz
            out[i, j, 0] = vx
            out[i, j, 1] = vy
            out[i, j, 2] = vz
    return out


@njit(parallel=True, fastmath=False, error_model="numpy")
def _point_core_kernel(px, py, pz, rc, ax, ay, az, bx, by, bz, g, ux, uy, uz):
    # blocks of points with the segment loop outside, as in the shared kernel, so that the
    # loop over a block's points vectorizes (each point has its own core here)
    n = px.shape[0]
    m = ax.shape[0]
    tiny = 1e-24
    # half blocks: a body has 10-20 points, and two blocks keep both threads of a 2-core machine busy
    bs = _BLOCK // 2
    nb = (n + bs - 1) // bs
    for blk in prange(nb):
        i0 = blk * bs
        i1 = min(n, i0 + bs)
        nn = i1 - i0
        lx = px[i0:i1].copy()
        ly = py[i0:i1].copy()
        lz = pz[i0:i1].copy()
        c2 = rc[i0:i1] * rc[i0:i1]
        vx = np.zeros_like(lx)
        vy = np.zeros_like(lx)
        vz = np.zeros_like(lx)
        for k in range(m):
            gk = g[k]
            if gk == 0.0:
                continue
            x1 = ax[k]
            y1 = ay[k]
            z1 = az[k]
            x0 = bx[k] - x1
            y0 = by[k] - y1
            z0 = bz[k] - z1
            seg2 = x0 * x0 + y0 * y0 + z0 * z0
            for i in range(nn):
                f, cx, cy, cz = _segment_terms(lx[i] - x1, ly[i] - y1, lz[i] - z1, x0, y0, z0,
                                               c2[i] * seg2 + tiny, tiny)
                f *= gk
                vx[i] += f * cx
                vy[i] += f * cy
                vz[i] += f * cz
        for i in range(nn):
            ux[i0 + i] += vx[i]
            uy[i0 + i] += vy[i]
            uz[i0 + i] += vz[i]


def point_core_induced_velocity(px, py, pz, rc, ax, ay, az, bx, by, bz, g, ux, uy, uz):
    """Add the velocity of straight vortex segments at points, each point with its own core.

    The kernel is regularized as ``h^2 + rc_i^2`` (``h`` the distance of point ``i`` to a
    segment's line): the velocity a point sees is smoothed over a radius ``rc_i`` around it,
    e.g. the local radius of a body whose mean crossflow is wanted rather than the field on
    its axis.

    Parameters
    ----------
    px, py, pz : ndarray (n,)
        Field points.
    rc : ndarray (n,)
        Core radius of each point [length].
    ax, ay, az, bx, by, bz : ndarray (m,)
        Segment start and end points; the circulation runs from a to b.
    g : ndarray (m,)
        Segment circulations [length^2/time].
    ux, uy, uz : ndarray (n,)
        Velocities (float64), incremented in place [length/time].
    """
    _point_core_kernel(px, py, pz, rc, ax, ay, az, bx, by, bz, g * _FOUR_PI_INV, ux, uy, uz)


@njit(parallel=True, fastmath=False, error_model="numpy")
def _point_core_influence(px, py, pz, rc, ax, ay, az, bx, by, bz, out):
    n = px.shape[0]
    m = ax.shape[0]
    tiny = 1e-24
    for i in prange(n):
        c2 = rc[i] * rc[i]
        for k in range(m):
            x1 = ax[k]
            y1 = ay[k]
            z1 = az[k]
            x0 = bx[k] - x1
            y0 = by[k] - y1
            z0 = bz[k] - z1
            l2c = c2 * (x0 * x0 + y0 * y0 + z0 * z0) + tiny
            f, cx, cy, cz = _segment_terms(px[i] - x1, py[i] - y1, pz[i] - z1, x0, y0, z0, l2c, tiny)
            f *= _FOUR_PI_INV
            out[i, 0, k] = f * cx
            out[i, 1, k] = f * cy
            out[i, 2, k] = f * cz


def point_core_influence(px, py, pz, rc, ax, ay, az, bx, by, bz):
    """Velocity per unit circulation of every segment at every point, each point with its own core.

    The matrix form of :func:`point_core_induced_velocity` for segments that do not move
    (a bound lattice): ``(out.reshape(3 n, m) @ g).reshape(n, 3)`` is the velocity.

    Parameters
    ----------
    px, py, pz : ndarray (n,)
        Field points.
    rc : ndarray (n,)
        Core radius of each point [length].
    ax, ay, az, bx, by, bz : ndarray (m,)
        Segment start and end points.

    Returns
    -------
    ndarray (n, 3, m)
    """
    out = np.empty((px.shape[0], 3, ax.shape[0]))
    _point_core_influence(px, py, pz, rc, ax, ay, az, bx, by, bz, out)
    return out
