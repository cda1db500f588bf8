"""The unsteady vortex-lattice method (UVLM) solver.

Method (Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd ed., ch. 12-13):

* bound vortex rings on the panels' quarter-chord lines, collocation points at three
  quarter chord, no-penetration condition there;
* the influence matrix of the bound rings is built and LU-factorized once per run.  The
  body moves rigidly (the lattice is fixed in body axes) and control surfaces deflect
  through rotated normals (transpiration), so the matrix never changes;
* Kutta condition at every trailing edge: each step a wake row is shed from the
  trailing-edge ring line with the trailing-edge panel's circulation; wake points move
  with the free stream and body rotation (prescribed wake) or also with the induced
  velocity of all vortices (free wake); rows beyond ``wake_rows`` are dropped;
* pressure jump from the unsteady Bernoulli equation,
  ``dp = rho [ Q.t_c dG/dc + Q.t_s dG/ds + dG/dt ]``, with Q the kinematic plus
  wake-induced velocity and dG/dt a second-order backward difference in time; panel
  force ``dp A n`` at the panel's quarter-chord point;
* compressibility by the Prandtl-Glauert-Goethert rule: the lattice is stretched by
  1/beta along x and the pressure divided by beta (beta = sqrt(1 - M^2)); valid for
  M <= 0.8, steady or slowly varying flow (unsteady terms are not corrected).

This module holds the :class:`UVLM` class, which checks its arguments, builds the parts
(one module each, see the class's Notes) and runs them step by step.
"""

from __future__ import annotations

import copy
import time

import numpy as np

from ..errors import InputError, MeshError, SimulationError
from ..progress import Progress
from .body_terms import BodyTerms
from .controls import check_channels, check_limits, deflected_normals, surface_deflections
from .frames import body_velocity, stretched_mesh
from .lattice import BoundLattice
from .loads import Loads
from .memory import check_history_memory, check_lattice_memory, format_bytes
from .mesh import Mesh
from .motion import Motion
from .pressure import PressureModel, dgamma_dt
from .results import Result
from .separation import SeparationParams, blend_loads, gk_update, static_attachment
from .shed_path import SHED_TOLERANCE_DEG, ShedPath
from .steady import SteadyResult, solve_steady
from .wake import Wake

__all__ = ["UVLM", "SteadyResult", "MACH_LIMIT", "MAX_STEPS", "SHED_TOLERANCE_DEG"]

MACH_LIMIT = 0.8
#: largest number of time steps of one run (beyond it the result arrays alone need tens of GB)
MAX_STEPS = 10_000_000

#: the run state that save_state copies (besides the wake, the placement and the shed path's memory)
_STATE_KEYS = ("gamma", "gamma_prev", "dt_prev", "sep_state", "alpha_eff_prev", "time", "step_count", "_pending")


class UVLM:
    """Nonlinear unsteady vortex-lattice solver.

    Parameters
    ----------
    mesh : Mesh
        The lattice (body axes).
    wake_rows : int
        Maximum number of wake rows kept (older rows are dropped).
    free_wake : bool
        Convect the wake with the induced velocity as well as the free stream.
    separation : bool or SeparationParams
        Dynamic separation per strip.  True uses the mesh's own calibration
        (``mesh.separation_params``, e.g. the F-16's on ``f16_configuration``) and, for a
        mesh without one, the generic ``SeparationParams()`` defaults; False is attached
        flow; a SeparationParams is used as given.
    mach : float
        Free-stream Mach number, 0 <= mach <= 0.8.
    rho : float
        Air density [mass/length^3] (slug/ft^3 by default: 0.0023769, sea level).
    core_radius : float, optional
        Vortex core radius of wake segments [length]; default 5 % of the smallest
        trailing-edge panel chord.  Bound-on-bound influence uses 1e-6 chords.
    max_row_length : float
        Largest allowed wake row length ``speed * dt`` in reference chords.
    te_fraction : float or None
        The newest shed vortex is placed ``te_fraction * speed * dt`` (in :meth:`run`)
        behind the trailing edge (Katz & Plotkin: 0.2-0.3); None keeps a quarter of the
        last panel.
    wake_precision : {"float64", "float32"}
        Arithmetic of the wake-induced velocities (the Biot-Savart sums over wake
        segments, the hot loop): float32 is about twice as fast, with relative errors of
        order 1e-6 in the induced velocities; everything else stays float64.
    cd0 : float
        Constant profile-drag coefficient added along the free stream (the lattice
        carries no friction or leading-edge suction, so a flat plate's body Cx is 0);
        default 0.  A mesh with a body (``mesh.body``) gets its zero-lift drag from the
        component build-up (:mod:`~fightersim.uvlm.drag_buildup`) at each step's speed on
        top of this; for other solvers it is an input.
    shed_direction : {"stream", "chord"}
        Path of the newest shed vortex beyond a quarter of the last panel: along the
        relative wind ("stream", the default; re-aimed in :meth:`run` whenever the wind
        turns by more than ``SHED_TOLERANCE_DEG``), as the steady lattice's wake, or
        straight on along the chord ("chord", the placement before this option).  Along
        the chord the converged loads of a steady run depended on the step at high alpha:
        the wing's trailing legs ran in the chord plane for a quarter of ``V dt`` and
        past the F-16's stabilator leading edge (30 deg: CL 1.465 / 1.512 / 1.563 at dt
        0.02 / 0.01 / 0.005 s against the steady lattice's 1.582, Cm -0.036 / -0.076 /
        -0.115 against -0.125).

    viscosity : float, optional
        Dynamic viscosity of the air [mass/(length s)] for the build-up's Reynolds number;
        default Sutherland's law at the standard troposphere's temperature at ``rho``
        (slug/(ft s): US units, like the default ``rho``).
    reynolds_speed : float, optional
        Flight speed of the build-up in :meth:`steady` when no ``speed`` is given
        [length/s]; default ``mach`` times the speed of sound at that temperature, or
        500 ft/s at mach 0.
    Attributes
    ----------
    sep : SeparationParams or None
        The separation parameters in use (None: attached flow).
    sm : Mesh
        The lattice stretched for compressibility (``mesh`` itself at M = 0).
    lattice : BoundLattice
        Bound rings, influence matrix and its factors, the trailing-edge placement.
    wake : Wake
        The shed wake.
    pressure : PressureModel
        Pressure jumps and the strips' angles.
    loads : Loads
        Force and moment coefficients.
    body : BodyTerms or None
        The mesh's body terms (:mod:`~fightersim.uvlm.body_terms`: slender-body, inlet and
        crossflow loads, zero-lift drag build-up), None for thin surfaces only.
    gamma : ndarray (n_panels,)
        Ring circulations of the last step.
    sep_state : ndarray (n_strips,)
        Separation state of the last step.
    time : float
        Time of the last step [s].
    setup_time : float
        Wall time of building and factorizing the influence matrix [s].
    memory_estimate : int
        Estimated peak memory of the lattice [bytes]
        (:func:`~fightersim.uvlm.memory.lattice_bytes`); a lattice beyond the machine's
        available memory is refused with a :class:`~fightersim.errors.SimulationError`.

    Notes
    -----
    ``run`` returns a :class:`~fightersim.uvlm.results.Result`; ``steady`` solves the
    steady problem with a straight wake along the free stream.  The solver orchestrates:
    the bound lattice and its matrix (``lattice.py``), the shed path (``shed_path.py``),
    the wake (``wake.py``), the pressure jump (``pressure.py``), the loads (``loads.py``),
    the control surfaces (``controls.py``) and the steady solution (``steady.py``).
    """

    def __init__(self, mesh: Mesh, wake_rows: int = 30, free_wake: bool = False,
                 separation: bool | SeparationParams = False, mach: float = 0.0, rho: float = 0.0023769,
                 core_radius: float | None = None, max_row_length: float = 2.0, te_fraction: float | None = 0.25,
                 wake_precision: str = "float64", cd0: float = 0.0, shed_direction: str = "stream",
                 viscosity: float | None = None, reynolds_speed: float | None = None):
        if not isinstance(mesh, Mesh):
            raise MeshError(f"mesh must be a fightersim.uvlm.Mesh, got {type(mesh).__name__}")
        if isinstance(wake_rows, bool) or not isinstance(wake_rows, (int, np.integer)) or wake_rows < 1:
            raise InputError(f"wake_rows={wake_rows!r} is invalid; an integer >= 1 is accepted")
        mach = float(mach)
        if not (0.0 <= mach <= MACH_LIMIT):
            raise InputError(f"mach={mach!r} is outside the Prandtl-Glauert range; 0 <= mach <= {MACH_LIMIT} "
                             f"is accepted")
        if not (np.isfinite(rho) and rho > 0):
            raise InputError(f"rho={rho!r} is invalid; a positive density is accepted")
        if separation is True:
            # the configuration's own calibration where its mesh carries one: the constants
            # of the separation model are properties of the configuration, not of the method
            separation = mesh.separation_params if mesh.separation_params is not None else SeparationParams()
        elif separation is False or separation is None:
            separation = None
        elif not isinstance(separation, SeparationParams):
            raise InputError(f"separation={separation!r} is invalid; True, False or SeparationParams is accepted")
        if core_radius is not None and not (np.isfinite(core_radius) and 0.0 < core_radius < mesh.ref_span):
            raise InputError(f"core_radius={core_radius!r} is invalid; a positive length below the reference span "
                             f"({mesh.ref_span:g}) or None (5 % of the smallest trailing-edge panel chord) is accepted")
        if not (np.isfinite(max_row_length) and max_row_length > 0):
            raise InputError(f"max_row_length={max_row_length!r} is invalid; a positive number of reference chords "
                             "is accepted")
        self.mesh = mesh
        self.wake_rows = int(wake_rows)
        self.free_wake = bool(free_wake)
        self.sep = separation
        self.mach = mach
        self.beta_pg = float(np.sqrt(1.0 - mach * mach))
        self.rho = float(rho)
        self.max_row_length = float(max_row_length)
        if te_fraction is not None and not (0.0 < float(te_fraction) <= 1.0):
            raise InputError(f"te_fraction={te_fraction!r} is invalid; a fraction in (0, 1] or None is accepted")
        self.te_fraction = None if te_fraction is None else float(te_fraction)
        if shed_direction not in ("stream", "chord"):
            raise InputError(f"shed_direction={shed_direction!r} is invalid; 'stream' or 'chord' is accepted")
        self.shed_direction = shed_direction
        if wake_precision not in ("float64", "float32"):
            raise InputError(f"wake_precision={wake_precision!r} is invalid; 'float64' or 'float32' is accepted")
        self.single = wake_precision == "float32"
        if not (np.isfinite(cd0) and cd0 >= 0.0):
            raise InputError(f"cd0={cd0!r} is invalid; a profile-drag coefficient >= 0 is accepted")
        self.cd0 = float(cd0)
        self.sm = stretched_mesh(mesh, self.beta_pg)
        te_chord = mesh.panel_chord[mesh.te_panels].min()
        self.core = float(core_radius) if core_radius is not None else 0.05 * te_chord
        bound_core = 1e-6 * mesh.ref_chord
        # refused before the matrix is built: past the machine's memory the build ends in a
        # MemoryError after minutes, or the kernel kills the process (issue 14: 20,000 panels
        # peaked at 19.5 of 24 GB)
        self.memory_estimate = check_lattice_memory(mesh.n_panels)
        t0 = time.perf_counter()
        try:
            self.lattice = BoundLattice(self.sm, mesh.normals, self.beta_pg, bound_core, mesh.name)
        except MemoryError:
            raise SimulationError(f"out of memory building the influence matrix of {mesh.n_panels} panels (about "
                                  f"{format_bytes(self.memory_estimate)} at the peak); use fewer panels") from None
        self.setup_time = time.perf_counter() - t0
        self._shed = ShedPath(self.lattice, self.te_fraction, shed_direction, self.core)
        self.wake = Wake(self.sm, self.wake_rows, bound_core, self.core, self.single)
        self.pressure = PressureModel(self.sm, mesh, self.beta_pg)
        self.loads = Loads(mesh, self.cd0)
        self.body = None if mesh.body is None else BodyTerms(mesh, self.sm, self.beta_pg, self.rho, self.mach,
                                                            viscosity, reynolds_speed)
        self._r_coll = mesh.collocation - mesh.ref_point
        self.reset()

    # ------------------------------------------------------------------ shed path
    @property
    def te_offset(self) -> float | None:
        """Length of the newest shed vortex's path behind the trailing edge (None: steady)."""
        return self.lattice.offset

    @property
    def te_direction(self) -> np.ndarray | None:
        """Direction of that path beyond a quarter panel (None: along the chord)."""
        return self.lattice.direction

    def set_te_offset(self, offset: float | None, direction: np.ndarray | None = None) -> None:
        """Place the newest shed vortex ``offset`` behind the trailing edge.

        The newest shed vortex sits on the trailing-edge rings' back legs during the step
        that sheds it; Katz & Plotkin (sec. 13.8) put it at 0.2-0.3 of the distance
        travelled in a step, which makes unsteady loads independent of the ratio of step to
        panel size.  Up to a quarter of the last panel the path runs along the chord (the
        steady lattice's placement); beyond it, along ``direction`` when one is given, so
        that in a steady state the vortex system is the steady lattice's whatever the step
        (an extension ring per trailing-edge panel, with that panel's circulation, carries
        the rest of the path).  ``None`` restores the steady placement (a quarter of the last
        panel's chord).  The influence columns of the trailing-edge panels are rebuilt and
        the matrix refactorized.

        Parameters
        ----------
        offset : float or None
            Path length behind the trailing edge [length], in the (stretched) solver frame.
        direction : array-like (3,), optional
            Direction of the path beyond the quarter panel in body axes (physical frame):
            the relative wind, ``-(body velocity)``.  None continues along the chord.
        """
        if self.lattice.place_trailing_edge(offset, direction):
            # the newest shed vortex (the wake's first line, not yet convected) moves with the
            # rings' back legs: left where the old path put it, a free wake's first points sat
            # within a tenth of a foot of the new extension's legs and jumped (F-16, 300
            # panels, dt 0.02: CL 1.57 -> 2.46 for a step at each re-aim)
            self.wake.points[0] = self.lattice.te_points

    def shed_path(self, speed: float, dt: float, alpha: float, beta: float) -> None:
        """Aim the newest shed vortex for a step at ``speed``, ``dt``, ``alpha``, ``beta``.

        Places it ``te_fraction * speed * dt`` behind the trailing edge (along the relative
        wind for ``shed_direction`` "stream"), unless the current placement is within 5 %
        of that length and ``SHED_TOLERANCE_DEG`` of that direction (re-placing
        refactorizes the matrix); along the chord for a wind whose own path makes the
        step-to-step coupling grow (:class:`~fightersim.uvlm.shed_path.ShedPath`).
        Does nothing when ``te_fraction`` is None.

        Parameters
        ----------
        speed : float
            Flight speed [length/s].
        dt : float
            Time step [s].
        alpha, beta : float
            Angle of attack and sideslip [rad].
        """
        # through the instance's set_te_offset, so that the placements can be counted
        self._shed.aim(self.set_te_offset, speed, dt, alpha, beta)

    # ------------------------------------------------------------------ state
    def reset(self) -> None:
        """Clear the wake and the time history (start of a new run)."""
        self.wake.reset(self.lattice.te_points)
        self.gamma = np.zeros(self.mesh.n_panels)
        self.gamma_prev, self.dt_prev = None, None  # the step before (for the BDF2 dGamma/dt)
        self.sep_state = np.ones(self.mesh.n_strips)
        self.alpha_eff_prev = None
        self._pending = None  # (body velocity, rates, TE circulation) of the last step, to shed
        self.time = 0.0
        self.step_count = 0
        if self.body is not None:
            self.body.reset()

    def save_state(self) -> dict:
        """Copy of the solver state (wake, circulation, separation, time)."""
        out = {k: copy.deepcopy(getattr(self, k)) for k in _STATE_KEYS}
        out["wake"] = self.wake.state()
        out["te_offset"], out["te_direction"] = copy.deepcopy(self.te_offset), copy.deepcopy(self.te_direction)
        # the chord path kept in place of the wind's (shed_path), so that a restored run
        # does not re-place it every step
        out["shed_fallback"] = copy.deepcopy(self._shed.fallback)
        out["body"] = None if self.body is None else self.body.state()
        return out

    def restore_state(self, state: dict) -> None:
        """Restore a state from :meth:`save_state`.

        Parameters
        ----------
        state : dict
            From :meth:`save_state`.
        """
        # the offset shapes the trailing-edge rings (and the factorized matrix): rebuild
        # them first, then restore the wake that was shed from them
        self.set_te_offset(state["te_offset"], state["te_direction"])
        self.wake.restore(state["wake"])
        self._shed.fallback = copy.deepcopy(state["shed_fallback"])
        for k in _STATE_KEYS:
            setattr(self, k, copy.deepcopy(state[k]))
        if self.body is not None:
            self.body.restore(state.get("body"))

    # ------------------------------------------------------------------ controls
    def surface_deflections(self, values: dict[str, float]) -> dict[str, float]:
        """Control-surface deflections [deg] from motion channels (surfaces and mixer).

        Parameters
        ----------
        values : dict
            Motion sample (surface names and/or pilot controls such as ``elevator_deg``).

        Returns
        -------
        dict of str to float
        """
        return surface_deflections(self.mesh, values)

    def check_row_length(self, speed: float, dt: float) -> None:
        """Refuse a step whose wake row ``speed * dt`` exceeds ``max_row_length`` reference chords.

        Parameters
        ----------
        speed : float
            Largest flight speed of the step(s) [length/s].
        dt : float
            Time step [s].
        """
        row = speed * dt / self.mesh.ref_chord
        if row > self.max_row_length:
            raise InputError(f"dt={dt:g} s is too large for the wake spacing: rows of speed*dt = {speed * dt:.4g} "
                             f"({row:.3g} reference chords) at speed {speed:g}; at most {self.max_row_length:g} "
                             f"chords is accepted, i.e. dt <= {self.max_row_length * self.mesh.ref_chord / speed:.4g} s")

    def check_limits(self, motion: Motion, times: np.ndarray) -> None:
        """Raise InputError if a motion drives a surface beyond its position or rate limit.

        Parameters
        ----------
        motion : Motion
            The motion.
        times : ndarray
            Times at which the solver samples it [s].
        """
        check_limits(self.mesh, motion, times)

    # ------------------------------------------------------------------ one step
    def _induced_at(self, points: np.ndarray) -> np.ndarray:
        """Velocity of the wake and the bound lattice at wake points (free-wake convection)."""
        p = np.ascontiguousarray(points.T)
        ui = self.wake.velocity(p[0].copy(), p[1].copy(), p[2].copy())
        ui += self.lattice.velocity(self.gamma, p[0].copy(), p[1].copy(), p[2].copy(), self.core, self.single)
        return ui

    def step(self, values: dict[str, float], dt: float) -> tuple[dict, np.ndarray]:
        """Advance one time step with the given operational variables.

        Parameters
        ----------
        values : dict
            Motion sample at the new time (``speed``, ``alpha_deg``, ``beta_deg``,
            ``p``, ``q``, ``r`` and deflections [deg]).
        dt : float
            Time step [s].

        Returns
        -------
        coefficients : dict of str to float
        delta_cp : ndarray (n_panels,)
        """
        mesh, lat = self.mesh, self.lattice
        if self._pending is not None:
            # shed the last step's trailing-edge circulation and convect the wake over *this*
            # step: the row shed between two solves is V dt long, dt the step to the new solve
            # (convecting at the end of the previous step with its dt gave wrong rows whenever
            # dt changed: a 24 % high CL amplitude with dt random in 0.5..1.5 of the mean)
            vb_prev, omega_prev, gamma_te = self._pending
            self.wake.advance(lat.te_points, vb_prev, omega_prev, gamma_te, dt, mesh.ref_point, self.beta_pg,
                              self._induced_at if self.free_wake else None)
            self._pending = None
        V = values["speed"]
        alpha, beta = np.radians(values["alpha_deg"]), np.radians(values["beta_deg"])
        omega = np.array([values["p"], values["q"], values["r"]])
        vb = body_velocity(V, alpha, beta)
        u_kin = -(vb + np.cross(omega, self._r_coll))
        v_w = self.wake.velocity(lat.cx, lat.cy, lat.cz)
        nrm = deflected_normals(mesh, surface_deflections(mesh, values))
        Q = u_kin + v_w
        rhs = -np.einsum("ij,ij->i", Q, nrm)
        if not np.all(np.isfinite(rhs)):
            what = ("the wake-induced velocity at the collocation points" if not np.all(np.isfinite(v_w))
                    else "the motion's velocity or the surface normals")
            raise SimulationError(f"{what} is non-finite" + (
                " (a free wake rolled up onto itself: a larger core_radius or a smaller dt may help)"
                if self.free_wake else ""))
        gamma = lat.solve(rhs)
        if lat.V_ext is not None:
            Q = Q + (lat.V_ext @ gamma[self.sm.te_panels]).reshape(-1, 3)
        dgdt = dgamma_dt(gamma, self.gamma, self.gamma_prev, dt, self.dt_prev)
        self.gamma_prev, self.dt_prev = (self.gamma, dt) if self.step_count > 0 else (None, None)
        self.gamma = gamma
        dcp, aeff, aflow = self.pressure.jump(Q, u_kin, gamma, dgdt, V, nrm)
        shift = self.pressure.unsteady_shift(dgdt, V)
        if self.sep is not None:
            if self.alpha_eff_prev is None:
                self.sep_state = static_attachment(aeff, self.sep)
            else:
                adot = (aeff - self.alpha_eff_prev) / dt
                self.sep_state = gk_update(self.sep_state, aeff, adot, dt, mesh.ref_chord / V, self.sep)
            dcp = blend_loads(dcp, mesh.strip, self.sep_state, aflow, self.sep, mesh.areas)
            shift = shift * self.sep_state[mesh.strip]  # the separated load carries no added mass
        self.alpha_eff_prev = aeff
        body = None
        if self.body is not None:
            a, b, g = self.wake.segments()
            body = self.body.terms(vb, omega, V, lat, gamma, [(a, b, g)], dt)
        coeffs = self.loads.coefficients(dcp, nrm, alpha, beta, shift, body)
        self._pending = (vb, omega, gamma[self.sm.te_panels].copy())
        self.time += dt
        self.step_count += 1
        return coeffs, dcp

    # ------------------------------------------------------------------ runs
    def run(self, motion: Motion, dt: float, t_final: float, snapshot_path: str | None = None,
            flush_every: int = 100, store_pressure: bool = True, progress: bool = False) -> Result:
        """Run a prescribed motion from a fresh wake.

        Parameters
        ----------
        motion : Motion
            Prescribed operational variables.
        dt : float
            Time step [s].
        t_final : float
            End time [s]; steps at ``t = 0, dt, ...`` up to ``t_final`` (the last multiple of
            ``dt`` not beyond it).  A motion with a time vector must span ``0..t_final``.
        snapshot_path : str, optional
            HDF5 snapshot file written while running (kept if the run fails).
        flush_every : int
            Steps between flushes of the snapshot file (>= 1).

        store_pressure : bool
            Keep the pressure jump of every panel at every step.
        progress : bool
            Show a progress bar (steps, time left) on stderr.

        Returns
        -------
        Result

        Raises
        ------
        SimulationError
            If the flow goes non-finite; ``.result`` holds the steps before it, and the
            snapshot file keeps them (any other error that stops the run, an interrupt
            included, keeps them the same way).
        """
        if not isinstance(motion, Motion):
            raise InputError(f"motion must be a fightersim.uvlm.Motion, got {type(motion).__name__}")
        dt, t_final = float(dt), float(t_final)
        if not (np.isfinite(dt) and dt > 0):
            raise InputError(f"dt={dt!r} is invalid; a positive time step [s] is accepted")
        if not (np.isfinite(t_final) and t_final >= dt):
            raise InputError(f"t_final={t_final!r} is invalid; a time >= dt={dt:g} s is accepted")
        if isinstance(flush_every, bool) or not isinstance(flush_every, (int, np.integer)) or flush_every < 1:
            raise InputError(f"flush_every={flush_every!r} is invalid; an integer >= 1 (steps) is accepted")
        # steps at 0, dt, ... up to t_final (never past it; a t_final within 1e-9 steps of a
        # multiple of dt counts as that multiple)
        n = int(np.floor(t_final / dt + 1e-9)) + 1
        if n > MAX_STEPS:
            raise InputError(f"t_final / dt = {t_final:g} / {dt:g} gives {n} steps; at most {MAX_STEPS} are accepted")
        check_history_memory(self.mesh.n_panels, self.mesh.n_strips, n, store_pressure)
        times = dt * np.arange(n)
        check_channels(self.mesh, motion)
        if motion.t is not None and (motion.t[0] > times[0] + 1e-9 or motion.t[-1] < times[-1] - 1e-9):
            raise InputError(f"the motion covers t = {motion.t[0]:g}..{motion.t[-1]:g} s but the run needs "
                             f"0..{times[-1]:g} s; a motion spanning the run is accepted (outside its times it "
                             "would be held constant)")
        samples = motion.sample_all(times)
        self.check_row_length(float(np.max(samples["speed"])), dt)
        self.check_limits(motion, times)
        vmean = float(np.mean(samples["speed"]))
        alphas, betas = np.radians(samples["alpha_deg"]), np.radians(samples["beta_deg"])
        self.shed_path(vmean, dt, float(alphas[0]), float(betas[0]))
        self.reset()
        try:
            res = Result.allocate(self, times, samples, store_pressure)
        except MemoryError:
            raise SimulationError(f"out of memory allocating the histories of {n} steps on {self.mesh.n_panels} "
                                  f"panels; ask for fewer steps (a larger dt or a shorter t_final) or "
                                  f"store_pressure=False") from None
        writer = None
        if snapshot_path is not None:
            from .snapshots import SnapshotWriter
            writer = SnapshotWriter(snapshot_path, self, res)
        t0 = time.perf_counter()
        keys = list(samples)
        done = 0  # steps stored
        where = f" in {snapshot_path!r}" if writer else ""
        bar = Progress(n, progress, f"UVLM {self.mesh.name}, {self.mesh.n_panels} panels", unit="step")
        try:
            for k in range(n):
                vals = {c: float(samples[c][k]) for c in keys}
                # the newest vortex follows the relative wind (re-aimed past SHED_TOLERANCE_DEG)
                self.shed_path(vmean, dt, float(alphas[k]), float(betas[k]))
                try:
                    coeffs, dcp = self.step(vals, dt)
                except SimulationError as e:
                    raise SimulationError(f"run went non-finite at step {k} (t={times[k]:g} s): {e}; the {k} "
                                          f"finite step(s) before it are kept{where}") from None
                if not (np.isfinite(dcp).all() and all(np.isfinite(v) for v in coeffs.values())):
                    bad = [c for c, v in coeffs.items() if not np.isfinite(v)] or ["delta_cp"]
                    raise SimulationError(f"run went non-finite at step {k} (t={times[k]:g} s): "
                                          f"{', '.join(bad)} non-finite; the {k} finite step(s) before it are "
                                          f"kept{where}")
                res.store(k, coeffs, dcp, self.sep_state,
                          None if self.body is None else self.body.model.normal_force)
                done = k + 1
                bar.update(1)
                if writer is not None and done % flush_every == 0:
                    writer.flush(res, done)
        except BaseException as e:
            bar.close()
            # whatever stopped the run (non-finite flow, an interrupt, a library error), the
            # steps computed so far are kept: in the result attached to the error and on disk
            res.truncate(done)
            res.wall_time = time.perf_counter() - t0
            if writer is not None:
                writer.flush(res, res.n_steps)
                writer.close(complete=False, wall_time=res.wall_time)
            try:
                e.result = res
            except AttributeError:
                pass
            raise
        bar.close()
        res.wall_time = time.perf_counter() - t0
        if writer is not None:
            writer.flush(res, res.n_steps)
            writer.close(complete=True, wall_time=res.wall_time)
        return res

    # ------------------------------------------------------------------ steady
    def steady(self, alpha_deg: float, beta_deg: float = 0.0, speed: float | None = None, p: float = 0.0,
               q: float = 0.0, r: float = 0.0, wake_length: float | None = None,
               **deflections_deg: float) -> SteadyResult:
        """Steady vortex-lattice solution with a straight wake along the free stream.

        Parameters
        ----------
        alpha_deg, beta_deg : float
            Angle of attack and sideslip [deg].
        speed : float, optional
            Flight speed [length/s]: the lattice's coefficients do not depend on it, a
            body's zero-lift drag does (Reynolds number); default the solver's
            ``reynolds_speed`` (1 without a body).
        p, q, r : float
            Body rates [rad/s].
        wake_length : float, optional
            Wake length [length]; default 200 reference spans.
        **deflections_deg : float
            Surface or pilot-control deflections [deg].

        Returns
        -------
        SteadyResult
        """
        if speed is None:
            speed = 1.0 if self.body is None else self.body.reynolds_speed
        if self.te_offset is None:
            return solve_steady(self, alpha_deg, beta_deg, speed, p, q, r, wake_length, deflections_deg)
        # the steady lattice has its trailing-edge segments a quarter panel behind the edge,
        # whatever offset a previous run() left (its answer changed after a run: F-16 at
        # 30 deg, CL 1.610 before, 1.539 after a run at dt 0.01)
        prev, prev_dir = self.te_offset, self.te_direction
        self.set_te_offset(None)
        try:
            return solve_steady(self, alpha_deg, beta_deg, speed, p, q, r, wake_length, deflections_deg)
        finally:
            self.set_te_offset(prev, prev_dir)
