"""The shed wake: rows of vortex rings behind every trailing edge, convected and dropped.

Each step a row is shed from the newest shed vortex's line with the trailing-edge panels'
circulations (the unsteady Kutta condition); rows move with the kinematic velocity
(prescribed wake) or with it plus the velocity the wake and the bound lattice induce (free
wake); rows beyond the maximum are dropped.  Points are stored in the stretched frame.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .frames import kinematic_velocity
from .influence import lattice_segments, segments_induced_velocity
from .mesh import Mesh

__all__ = ["Wake"]


class Wake:
    """Wake points and circulations of a run.

    Parameters
    ----------
    sm : Mesh
        The (stretched) lattice: trailing-edge point and strip layout.
    max_rows : int
        Rows kept (older rows are dropped).
    lead_core : float
        Core radius of the newest shed vortex's spanwise segments [length]: the bound core,
        so that in steady flow they cancel the trailing-edge rings' back legs exactly.
    core : float
        Core radius of every other wake segment [length].
    single : bool
        Sum the induced velocities in float32.

    Attributes
    ----------
    points : ndarray (max_rows + 1, n_points, 3)
        Row lines; ``points[0]`` is the newest shed vortex's line.
    gamma : ndarray (max_rows, n_strips)
        Circulation of every wake ring (row 0 the newest).
    n_rows : int
        Rows shed so far (at most ``max_rows``).
    """

    def __init__(self, sm: Mesh, max_rows: int, lead_core: float, core: float, single: bool):
        self.sm = sm
        self.max_rows = int(max_rows)
        self.lead_core = lead_core
        self.core = core
        self.single = single
        self.n_points = int(sm.wake_n_span.sum() + sm.wake_n_span.size)
        self.n_strips = int(sm.n_strips)
        m_max = (self.max_rows + 1) * self.n_strips + self.max_rows * self.n_points
        # segment scratch of lattice_segments, reused every evaluation
        self._sa = np.zeros((3, m_max))
        self._sb = np.zeros((3, m_max))
        self._sg = np.zeros(m_max)
        self._sc = np.zeros(m_max)
        self.points = np.zeros((self.max_rows + 1, self.n_points, 3))
        self.gamma = np.zeros((self.max_rows, self.n_strips))
        self.n_rows = 0

    def reset(self, te_points: np.ndarray) -> None:
        """Clear the wake; its first line on the newest shed vortex.

        Parameters
        ----------
        te_points : ndarray (n_points, 3)
            The newest shed vortex's line.
        """
        self.points = np.zeros((self.max_rows + 1, self.n_points, 3))
        self.points[0] = te_points
        self.gamma = np.zeros((self.max_rows, self.n_strips))
        self.n_rows = 0

    def state(self) -> dict:
        """Copies of the points, circulations and row count (see :meth:`restore`)."""
        return {"points": self.points.copy(), "gamma": self.gamma.copy(), "n_rows": self.n_rows}

    def restore(self, state: dict) -> None:
        """Restore a state from :meth:`state`.

        Parameters
        ----------
        state : dict
            From :meth:`state`.
        """
        self.points, self.gamma, self.n_rows = state["points"].copy(), state["gamma"].copy(), state["n_rows"]

    def velocity(self, px: np.ndarray, py: np.ndarray, pz: np.ndarray) -> np.ndarray:
        """Velocity the wake induces at field points.

        Parameters
        ----------
        px, py, pz : ndarray (n,)
            Field points (stretched frame).

        Returns
        -------
        ndarray (n, 3)
        """
        u = np.zeros((3, px.size))
        if self.n_rows:
            sm = self.sm
            m = lattice_segments(self.points, self.gamma, sm.wake_point_offset, sm.wake_strip_offset,
                                 sm.wake_n_span, self.n_rows, self.lead_core, self.core, self._sa, self._sb,
                                 self._sg, self._sc)
            a, b = self._sa, self._sb
            segments_induced_velocity(px, py, pz, a[0, :m], a[1, :m], a[2, :m], b[0, :m], b[1, :m], b[2, :m],
                                      self._sg[:m], self._sc[:m], u[0], u[1], u[2], self.single)
        return u.T

    def segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The wake's unique vortex segments as they are now.

        Returns
        -------
        a, b : ndarray (3, m)
            Segment start and end points (stretched frame), views of internal buffers.
        g : ndarray (m,)
            Segment circulations (view).
        """
        if not self.n_rows:
            z = np.zeros((3, 0))
            return z, z, np.zeros(0)
        sm = self.sm
        m = lattice_segments(self.points, self.gamma, sm.wake_point_offset, sm.wake_strip_offset,
                             sm.wake_n_span, self.n_rows, self.lead_core, self.core, self._sa, self._sb,
                             self._sg, self._sc)
        return self._sa[:, :m], self._sb[:, :m], self._sg[:m]

    def advance(self, te_points: np.ndarray, vb: np.ndarray, omega: np.ndarray, gamma_te: np.ndarray, dt: float,
                ref_point: np.ndarray, beta: float,
                induced: Callable[[np.ndarray], np.ndarray] | None = None) -> None:
        """Convect the wake over a step and shed a new row from the trailing edges.

        Parameters
        ----------
        te_points : ndarray (n_points, 3)
            The newest shed vortex's line (stretched frame).
        vb, omega : ndarray (3,)
            Body velocity and rates of the step that shed the row.
        gamma_te : ndarray (n_strips,)
            Circulation of the trailing-edge panels, which the new row carries.
        dt : float
            Step [s].
        ref_point : ndarray (3,)
            Centre of rotation.
        beta : float
            Prandtl-Glauert factor.
        induced : callable, optional
            Free wake: maps points (n, 3) of the stretched frame to the velocity all vortices
            induce there (the stretched frame's gradient, divided by ``beta^2`` here).
        """
        nr = self.n_rows
        pts = self.points[: nr + 1]
        if nr > 0:
            flat = pts.reshape(-1, 3)
            u = kinematic_velocity(flat, vb, omega, ref_point, beta)
            if induced is not None:
                ui = induced(flat)
                # stretched-frame gradient (phi_x', phi_y, phi_z): the physical phi_x is
                # phi_x' / beta and dx'/dt = (dx/dt) / beta, hence beta^2
                ui[:, 0] /= beta ** 2
                u += ui
            moved = flat + dt * u
            moved = moved.reshape(nr + 1, -1, 3)
        else:
            # first shed row: trailing-edge line carried by the free stream
            moved = (te_points + dt * kinematic_velocity(te_points, vb, omega, ref_point, beta))[None]
        keep = min(nr + 1, self.max_rows)  # rows kept after shedding (points = keep + 1)
        self.points[1: keep + 1] = moved[:keep]
        self.points[0] = te_points
        self.gamma[1:keep] = self.gamma[: keep - 1].copy()
        self.gamma[0] = gamma_te
        self.n_rows = keep
