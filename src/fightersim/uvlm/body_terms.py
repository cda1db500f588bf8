"""The body's share of a solver step: induced crossflow, slender-body loads, zero-lift drag.

Joins :class:`~fightersim.uvlm.body.BodyLoads` (the loads of the mesh's body for a given
crossflow), the lattice and wake singularities whose velocity at the body stations gives
that crossflow (Multhopp's up- and downwash), and the component build-up of
:mod:`~fightersim.uvlm.drag_buildup` at the step's speed.  The steady and the unsteady
solutions call :meth:`BodyTerms.terms` with their own wake.
"""

from __future__ import annotations

import numpy as np

from .body import BodyLoads
from .drag_buildup import ZeroLiftDrag, standard_temperature, sutherland_viscosity
from .influence import point_core_induced_velocity, point_core_influence

__all__ = ["BodyTerms", "ring_segments", "MAX_INDUCED_POINTS"]

#: most stations along the body at which the wake's and lattice's velocity is evaluated (the
#: inlet is one more); the others interpolate linearly in s.  The field is smoothed over the
#: section's half-width, so points a few half-widths apart resolve it, and the wake's
#: Biot-Savart sum is the body's main cost per step (all 51 F-16 stations: 1.1 ms a step at
#: 500 panels with a 30-row wake, single thread; 15 and the inlet: about 0.4 ms, two blocks of
#: 8 points on two threads about 0.2 ms).  Settable per solver: ``BodyTerms(..., max_points=)``.
MAX_INDUCED_POINTS = 15

#: ratio of specific heats and gas constant of air [ft lbf/(slug R)], for the speed of sound
_GAMMA, _R_AIR = 1.4, 1716.49


def ring_segments(rings: np.ndarray, gamma: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The four legs of vortex rings (A, B, C, D order) as segments.

    Parameters
    ----------
    rings : ndarray (m, 4, 3)
        Ring vertices.
    gamma : ndarray (m,)
        Ring circulations.

    Returns
    -------
    a, b : ndarray (3, 4 m)
        Segment start and end points.
    g : ndarray (4 m,)
    """
    a = rings.reshape(-1, 3)
    b = np.roll(rings, -1, axis=1).reshape(-1, 3)
    return np.ascontiguousarray(a.T), np.ascontiguousarray(b.T), np.repeat(gamma, 4)


class BodyTerms:
    """The body terms of one solver.

    Parameters
    ----------
    mesh : Mesh
        Physical lattice with a ``body``.
    sm : Mesh
        The stretched lattice (unused but for its frame: the stations are mapped the same way).
    beta : float
        Prandtl-Glauert factor.
    rho : float
        Density [mass/length^3].
    mach : float
        Mach number.
    viscosity : float or None
        Dynamic viscosity [mass/(length s)]; None: Sutherland at the standard temperature at ``rho``.
    reynolds_speed : float or None
        Speed of the build-up in steady solutions; None: ``mach`` times the speed of sound (500 at mach 0).
    max_points : int
        Most stations at which the induced velocity is evaluated (:data:`MAX_INDUCED_POINTS`).
    """

    def __init__(self, mesh, sm, beta: float, rho: float, mach: float, viscosity: float | None,
                 reynolds_speed: float | None, max_points: int = MAX_INDUCED_POINTS):
        from ..errors import InputError

        self.model = BodyLoads(mesh.body, mesh, beta)
        self.drag = ZeroLiftDrag(mesh.body, mesh)
        self.rho, self.mach = float(rho), float(mach)
        temp = standard_temperature(rho)
        if viscosity is not None and not (np.isfinite(viscosity) and viscosity > 0):
            raise InputError(f"viscosity={viscosity!r} is invalid; a positive dynamic viscosity is accepted")
        self.viscosity = sutherland_viscosity(temp) if viscosity is None else float(viscosity)
        if reynolds_speed is None:
            a = np.sqrt(_GAMMA * _R_AIR * temp)
            reynolds_speed = self.mach * a if self.mach > 0 else 500.0
        elif not (np.isfinite(reynolds_speed) and reynolds_speed > 0):
            raise InputError(f"reynolds_speed={reynolds_speed!r} is invalid; a positive speed is accepted")
        self.reynolds_speed = float(reynolds_speed)
        self._cd0_cache = (None, 0.0)
        m = self.model
        n = m.body.n_stations
        step = max(1, int(np.ceil((n - 1) / (max(int(max_points), 2) - 1))))
        idx = list(range(0, n, step))
        if idx[-1] != n - 1:
            idx.append(n - 1)
        self.eval_index = np.array(idx + list(range(n, m.n_points)), dtype=np.int64)  # and the inlet
        e = self.eval_index
        self._ep = tuple(np.ascontiguousarray(v[e]) for v in (m.px, m.py, m.pz, m.core))
        self._s_eval = m.body.s[np.array(idx)]
        self._n_along = len(idx)
        self._bound_key = None
        self._bound = None

    def reset(self) -> None:
        """Start a new run (no time-derivative memory)."""
        self.model.reset()

    def state(self):
        """Time-derivative memory (see :meth:`BodyLoads.state`)."""
        return self.model.state()

    def restore(self, state) -> None:
        """Restore :meth:`state`.

        Parameters
        ----------
        state : ndarray or None
            From :meth:`state`.
        """
        self.model.restore(state)

    def cd0(self, speed: float) -> float:
        """Zero-lift drag coefficient of the build-up at a speed (cached for a repeated speed).

        Parameters
        ----------
        speed : float
            Flight speed [length/s].
        """
        if self._cd0_cache[0] != speed:
            self._cd0_cache = (speed, self.drag.coefficient(speed, self.rho, self.viscosity, self.mach))
        return self._cd0_cache[1]

    def induced(self, lattice, gamma: np.ndarray, wakes) -> np.ndarray:
        """Velocity of the bound lattice and the wake(s) at the body points (n_points, 3).

        Evaluated at :attr:`eval_index` (at most :data:`MAX_INDUCED_POINTS` stations along
        the body, the ends and the break points of the carry-over weights, and the inlet)
        and interpolated linearly in s between them.

        Parameters
        ----------
        lattice : BoundLattice
            The bound rings (and extension).
        gamma : ndarray (n_panels,)
            Ring circulations.
        wakes : list of (a, b, g)
            Wake segments (stretched frame).
        """
        m = self.model
        px, py, pz, rc = self._ep
        if self._bound_key is not lattice.segments:
            # the bound rings move only when the trailing-edge placement changes
            self._bound = point_core_influence(px, py, pz, rc, *lattice.segments).reshape(3 * px.size, -1)
            self._bound_key = lattice.segments
        ue = (self._bound @ lattice.segment_strengths(gamma)).reshape(px.size, 3).T.copy()
        for a, b, g in wakes:
            if g.size:
                point_core_induced_velocity(px, py, pz, rc, a[0], a[1], a[2], b[0], b[1], b[2],
                                            np.ascontiguousarray(g), ue[0], ue[1], ue[2])
        n = m.body.n_stations
        k = self._n_along
        u = np.empty((m.n_points, 3))
        s = m.body.s
        for c in range(3):
            u[:n, c] = np.interp(s, self._s_eval, ue[c, :k])
        u[n:] = ue[:, k:].T
        return u

    def terms(self, vb: np.ndarray, omega: np.ndarray, speed: float, lattice, gamma: np.ndarray, wakes,
              dt: float | None) -> tuple[np.ndarray, np.ndarray, float]:
        """``(force, moment, cd0)`` of the body for :meth:`Loads.coefficients`.

        Parameters
        ----------
        vb : ndarray (3,)
            Body velocity.
        omega : ndarray (3,)
            Body rates [rad/s].
        speed : float
            Flight speed [length/s].
        lattice : BoundLattice
            The bound lattice.
        gamma : ndarray (n_panels,)
            Ring circulations.
        wakes : list of (a, b, g)
            Wake segments.
        dt : float or None
            Step (None: steady).
        """
        c = self.model.crossflow(vb, omega, self.induced(lattice, gamma, wakes))
        f, mom = self.model.loads(c, speed, float(vb[0]), dt)
        return f.copy(), mom.copy(), self.cd0(speed)
