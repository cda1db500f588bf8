"""Force and moment coefficients from the panels' pressure jumps.

Each panel's force ``dp A n`` acts at its quarter-chord point (the bound vortex); the
part of the unsteady pressure that the pressure model puts elsewhere on the panel enters
as a moment correction (:meth:`fightersim.uvlm.pressure.PressureModel.unsteady_shift`).
Moments are about the mesh's reference point; CL, CD, CY in wind axes, Cx, Cy, Cz in body
axes (Stevens & Lewis signs).
"""

from __future__ import annotations

import numpy as np

from .mesh import Mesh

__all__ = ["Loads"]


class Loads:
    """Integration of pressure jumps over a lattice.

    Parameters
    ----------
    mesh : Mesh
        The physical lattice (areas, reference quantities).
    cd0 : float
        Constant profile-drag coefficient added along the free stream.
    """

    def __init__(self, mesh: Mesh, cd0: float = 0.0):
        self.mesh = mesh
        self.cd0 = float(cd0)
        fp = mesh.panel_corners
        le = 0.5 * (fp[:, 0] + fp[:, 1])
        te = 0.5 * (fp[:, 2] + fp[:, 3])
        self.r_force = le + 0.25 * (te - le) - mesh.ref_point
        self.chord_vec = te - le  # leading to trailing edge of every panel (physical frame)

    def coefficients(self, dcp: np.ndarray, n_p: np.ndarray, alpha: float, beta: float,
                     shift: np.ndarray | None = None, body: tuple | None = None) -> dict[str, float]:
        """Force and moment coefficients of a pressure-jump distribution.

        Parameters
        ----------
        dcp : ndarray (n_panels,)
            Pressure-jump coefficients.
        n_p : ndarray (n_panels, 3)
            Panel normals the pressure acts along (deflected).
        alpha, beta : float
            Angle of attack and sideslip [rad] (wind axes, profile drag).
        shift : ndarray (n_panels,), optional
            Moment-arm correction of the unsteady pressure (fraction of the panel chord
            times its pressure part).
        body : tuple, optional
            ``(force, moment, cd0)`` of a body (:mod:`fightersim.uvlm.body`): force / (q S)
            and moment / (q S) in body axes, and a profile-drag coefficient added along the
            free stream besides ``cd0``.

        Returns
        -------
        dict of str to float
            CL, CD, CY, Cl, Cm, Cn, Cx, Cy, Cz.
        """
        m = self.mesh
        f = (dcp * m.areas)[:, None] * n_p  # force / q
        F = f.sum(axis=0) / m.ref_area
        M = np.cross(self.r_force, f).sum(axis=0) / m.ref_area
        if shift is not None:
            # the d(phi)/dt pressure acts at its own centroid, not at the quarter chord
            M += np.cross(self.chord_vec, (shift * m.areas)[:, None] * n_p).sum(axis=0) / m.ref_area
        cd0 = self.cd0
        if body is not None:
            F = F + body[0]
            M = M + body[1]
            cd0 += body[2]
        cx, cy, cz = F
        ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
        if cd0:
            # drag along the free stream: body components of -cd0 * (wind x axis)
            cx -= cd0 * ca * cb
            cy -= cd0 * sb
            cz -= cd0 * sa * cb
        return {
            "CL": -cz * ca + cx * sa,
            "CD": -cx * ca * cb - cy * sb - cz * sa * cb,
            "CY": -cx * ca * sb + cy * cb - cz * sa * sb,
            "Cl": M[0] / m.ref_span, "Cm": M[1] / m.ref_chord, "Cn": M[2] / m.ref_span,
            "Cx": cx, "Cy": cy, "Cz": cz,
        }
