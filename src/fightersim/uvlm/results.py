"""Time histories produced by a UVLM run."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["Result"]

COEFFICIENTS = ("CL", "CD", "CY", "Cl", "Cm", "Cn", "Cx", "Cy", "Cz")


@dataclass
class Result:
    """Result of :meth:`fightersim.uvlm.UVLM.run`.

    Attributes
    ----------
    t : ndarray (steps,)
        Time [s].
    coefficients : dict of str to ndarray (steps,)
        CL, CD, CY (wind axes), Cl, Cm, Cn (body axes, about the reference point) and
        Cx, Cy, Cz (body axes; Cx forward, Cz down).  Reference area, span and chord
        are the mesh's.
    delta_cp : ndarray (steps, panels)
        Pressure-jump coefficient (lower minus upper surface, along the panel normal).
    separation : ndarray (steps, strips)
        Separation state of each strip (1 attached).
    motion : dict of str to ndarray (steps,)
        The operational variables as sampled by the solver.
    settings : dict
        Solver settings (metadata of the snapshot file).
    wall_time : float
        Wall-clock time of the time loop [s].
    body_normal_force : ndarray (steps, body segments) or None
        Normal force (``-z``, body axes) of every segment between two body stations, per
        dynamic pressure and reference area (the mesh has a body), else None.
    """

    t: np.ndarray
    coefficients: dict
    delta_cp: np.ndarray
    separation: np.ndarray
    motion: dict
    settings: dict
    mesh: object = field(repr=False, default=None)
    deflections: dict = field(default_factory=dict)
    wall_time: float = 0.0
    n_steps: int = 0
    body_normal_force: np.ndarray | None = None

    @classmethod
    def allocate(cls, solver, times: np.ndarray, samples: dict, store_pressure: bool = True) -> "Result":
        n = times.size
        m = solver.mesh
        coeffs = {k: np.full(n, np.nan) for k in COEFFICIENTS}
        dcp = np.full((n, m.n_panels) if store_pressure else (0, m.n_panels), np.nan, dtype=np.float64)
        sep = np.ones((n, m.n_strips))
        defl = {name: np.zeros(n) for name in m.control_surfaces}
        for k in range(n):
            d = solver.surface_deflections({c: samples[c][k] for c in samples})
            for name, v in d.items():
                defl[name][k] = v
        settings = {
            "solver": "fightersim.uvlm.UVLM",
            "mesh": m.name, "n_panels": m.n_panels, "n_strips": m.n_strips,
            "ref_area": m.ref_area, "ref_span": m.ref_span, "ref_chord": m.ref_chord,
            "ref_point": list(map(float, m.ref_point)),
            "wake_rows": solver.wake_rows, "free_wake": solver.free_wake, "mach": solver.mach,
            "rho": solver.rho, "core_radius": solver.core, "cd0": solver.cd0, "te_fraction": solver.te_fraction,
            "shed_direction": solver.shed_direction,
            "wake_precision": "float32" if solver.single else "float64", "dt": float(times[1] - times[0]) if n > 1 else 0.0,
            "separation": solver.sep.to_dict() if solver.sep is not None else None,
        }
        if m.body is not None:
            settings["body"] = {"name": m.body.name, "n_stations": int(m.body.n_stations),
                                "volume": m.body.volume, "wetted_area": m.body.wetted_area}
        out = cls(times.copy(), coeffs, dcp, sep, {k: np.asarray(v).copy() for k, v in samples.items()},
                  settings, m, defl)
        if m.body is not None:
            out.body_normal_force = np.full((n, m.body.n_stations - 1), np.nan)
        return out

    def store(self, k: int, coeffs: dict, dcp: np.ndarray, sep: np.ndarray,
              body_normal_force: np.ndarray | None = None) -> None:
        """Store step ``k``.

        Parameters
        ----------
        k : int
            Step index.
        coeffs : dict
            Coefficients of the step.
        dcp : ndarray (panels,)
            Pressure jumps.
        sep : ndarray (strips,)
            Separation states.
        body_normal_force : ndarray (body segments,), optional
            The body's normal force per segment (a mesh with a body).
        """
        for name, v in coeffs.items():
            self.coefficients[name][k] = v
        if self.delta_cp.shape[0]:
            self.delta_cp[k] = dcp
        self.separation[k] = sep
        if body_normal_force is not None and self.body_normal_force is not None:
            self.body_normal_force[k] = body_normal_force
        self.n_steps = k + 1

    def truncate(self, n: int) -> None:
        """Keep the first ``n`` steps only.

        Parameters
        ----------
        n : int
            Steps kept.
        """
        self.t = self.t[:n]
        self.coefficients = {k: v[:n] for k, v in self.coefficients.items()}
        if self.delta_cp.shape[0]:
            self.delta_cp = self.delta_cp[:n]
        self.separation = self.separation[:n]
        if self.body_normal_force is not None:
            self.body_normal_force = self.body_normal_force[:n]
        self.motion = {k: v[:n] for k, v in self.motion.items()}
        self.deflections = {k: v[:n] for k, v in self.deflections.items()}
        self.n_steps = n

    @property
    def time_per_step(self) -> float:
        """Mean wall time per step [s]."""
        return self.wall_time / max(self.n_steps, 1)

    def write(self, path: str) -> None:
        """Write the HDF5 snapshot file (see :mod:`fightersim.uvlm.snapshots`).

        Parameters
        ----------
        path : str
            File name (``.h5``).
        """
        from .snapshots import write_result

        write_result(path, self)

    def write_vtu(self, directory: str, every: int = 1) -> list[str]:
        """Write a ParaView surface time series (``.vtu`` files plus a ``.pvd`` index).

        Parameters
        ----------
        directory : str
            Output directory.
        every : int
            Write every n-th step.

        Returns
        -------
        list of str
            Files written.
        """
        from .snapshots import write_vtu_series

        return write_vtu_series(directory, self, every)

    def plot(self, path: str | None = None, names=("CL", "CD", "Cm", "CY", "Cl", "Cn")):
        """Plot coefficient histories.

        Parameters
        ----------
        path : str, optional
            Save the figure there (PNG/PDF...).
        names : sequence of str
            Coefficients to plot.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from .snapshots import plot_coefficients

        return plot_coefficients(self, path, names)
