"""The reduced-order model: modal ODE, force model, prediction, range checks, persistence.

One discrete-time step (the primary form, step = the training ``dt``) is::

    a_next = model.O @ model.features(a, eta_next, eta_rate_next)
    C      = model.F @ model.force_features(a_next, eta_next)      # rows: model.coefficient_names

with ``eta = model.normalize(raw)`` the nine operational variables of
:data:`fightersim.rom.features.VARIABLES` in normalized form and ``eta_rate`` their backward
difference over the step, ``(eta_next - eta) / dt``.  The pressure is
``delta_cp = model.modes @ a``.  A continuous-time model (``model.time == "continuous"``)
has ``da/dt = O @ features(a, eta, eta_rate)``, integrated by RK4 at the prediction step.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..validity import Bound, ValidityRange, check_range_policy
from .features import VARIABLES, feature_blocks, features, force_features, physical_variables
from .forces import modal_loads, wind_axes

__all__ = ["ROM", "Prediction", "load", "FORMAT"]

#: ``format`` attribute of a ROM file
FORMAT = "fightersim-rom"
_UNITS = {"alpha_deg": "deg", "beta_deg": "deg", "p": "rad/s", "q": "rad/s", "r": "rad/s",
          "elevator_deg": "deg", "aileron_deg": "deg", "rudder_deg": "deg", "speed": "length/s"}


@dataclass
class Prediction:
    """A ROM prediction, shaped like the parent's result.

    Attributes
    ----------
    t : ndarray (steps,)
        Time [s].
    coefficients : dict of str to ndarray (steps,)
        Coefficients (the force model chosen in :meth:`ROM.predict`).
    a : ndarray (steps, r)
        Modal amplitudes.
    motion : dict of str to ndarray (steps,)
        The operational variables as sampled.
    modes : ndarray (panels, r)
        The model's modes (``delta_cp = a @ modes.T``).
    meta : dict
        ``extrapolated`` (messages of variables outside the training range), ``forces``.
    """

    t: np.ndarray
    coefficients: dict
    a: np.ndarray
    motion: dict
    modes: np.ndarray = field(repr=False)
    meta: dict = field(default_factory=dict)

    @property
    def delta_cp(self) -> np.ndarray:
        """Pressure-jump coefficient ``(steps, panels)``."""
        return self.a @ self.modes.T

    @property
    def n_steps(self) -> int:
        return int(self.t.size)


class ROM:
    """A physics-based reduced-order aerodynamic model (build with :func:`fightersim.rom.build`).

    Attributes
    ----------
    modes : ndarray (panels, r)
        POD modes, orthonormal in the area inner product.
    areas, normals, arms : ndarray
        The training surface (panel areas, unit normals, moment arms).
    energy : ndarray
        POD eigenvalues of the training snapshots (all).
    O : ndarray (r, n_features)
        Modal-ODE operators (order of :func:`fightersim.rom.features.features`).
    terms : tuple of str
        Kept feature blocks.
    F : ndarray (n_coefficients, n_force_features)
        Force model (eq. 5).
    force_terms : tuple of str
    coefficient_names : tuple of str
        Rows of ``F``.
    loads : ndarray (6, r)
        Body-axis Cx, Cy, Cz, Cl, Cm, Cn per unit amplitude (exact integration).
    center, scale : ndarray (9,)
        ``eta = (g - center) / scale`` of the physical variables ``g``.
    ranges : dict of str to (float, float)
        Training range of every operational variable (raw units).
    dt : float
        Training step [s].
    time : {"discrete", "continuous"}
    ref : dict
        Reference area, span, chord.
    info : dict
        Training metadata (mesh fingerprint, source, regularization, held-out error,
        stability, build time, ...).
    """

    def __init__(self, *, modes, areas, normals, arms, energy, O, terms, F, force_terms, coefficient_names,
                 center, scale, ranges, dt, time, ref, info):
        self.modes = np.ascontiguousarray(modes, dtype=float)
        self.areas = np.ascontiguousarray(areas, dtype=float)
        self.normals = np.ascontiguousarray(normals, dtype=float)
        self.arms = np.ascontiguousarray(arms, dtype=float)
        self.energy = np.ascontiguousarray(energy, dtype=float)
        self.O = np.ascontiguousarray(O, dtype=float)
        self.terms = tuple(terms)
        self.F = np.ascontiguousarray(F, dtype=float)
        self.force_terms = tuple(force_terms)
        self.coefficient_names = tuple(coefficient_names)
        self.center = np.ascontiguousarray(center, dtype=float)
        self.scale = np.ascontiguousarray(scale, dtype=float)
        self.ranges = {k: (float(v[0]), float(v[1])) for k, v in ranges.items()}
        self.dt = float(dt)
        self.time = str(time)
        self.ref = {k: float(v) for k, v in ref.items()}
        # C order whatever the source (a solve's transpose, a file): the same products bit for bit
        self.info = dict(info)
        self.loads = modal_loads(self.modes, self.areas, self.normals, self.arms, self.ref)
        self.blocks = feature_blocks(self.terms, self.n_modes, len(VARIABLES))
        if self.O.shape != (self.n_modes, self.blocks[-1][2]):
            raise InputError(f"ROM operators have shape {self.O.shape}; ({self.n_modes}, {self.blocks[-1][2]}) "
                             f"is needed for terms {self.terms}")

    # ------------------------------------------------------------------ structure
    @property
    def n_modes(self) -> int:
        return int(self.modes.shape[1])

    @property
    def n_panels(self) -> int:
        return int(self.modes.shape[0])

    @property
    def variables(self) -> tuple:
        """The operational variables, in the order of ``eta``."""
        return VARIABLES

    @property
    def fingerprint(self) -> str:
        """Fingerprint of the training mesh."""
        return self.info["mesh_fingerprint"]

    def features(self, a, eta, eta_rate) -> np.ndarray:
        """The modal-ODE features of this model (:func:`fightersim.rom.features.features`).

        Parameters
        ----------
        a : ndarray (..., r)
        eta : ndarray (..., 9)
            Normalized operational variables (:meth:`normalize`).
        eta_rate : ndarray (..., 9)
            Their time derivatives [1/s].

        Returns
        -------
        ndarray (..., n_features)
        """
        return features(a, eta, eta_rate, self.terms)

    def force_features(self, a, eta) -> np.ndarray:
        """The force features of this model (:func:`fightersim.rom.features.force_features`).

        Parameters
        ----------
        a : ndarray (..., r)
        eta : ndarray (..., 9)

        Returns
        -------
        ndarray (..., n_force_features)
        """
        return force_features(a, eta, self.force_terms)

    def normalize(self, motion: dict, where: str = "motion") -> np.ndarray:
        """Normalized operational variables ``(steps, 9)`` of raw channels.

        Parameters
        ----------
        motion : dict of str to ndarray
            Channels named as :data:`fightersim.rom.features.VARIABLES`.
        where : str
            What the motion is, for messages.

        Returns
        -------
        ndarray (steps, 9)
        """
        return (physical_variables(motion, self.ref, where) - self.center) / self.scale

    @property
    def validity(self) -> ValidityRange:
        """The training ranges as a :class:`fightersim.validity.ValidityRange` (kind ``"aero"``)."""
        return ValidityRange(tuple(Bound(k, lo, hi, _UNITS.get(k, "-"), "ROM training maneuver", "aero",
                                         "range of the training snapshots") for k, (lo, hi) in self.ranges.items()),
                             "reduced-order model")

    def check_range(self, motion: dict, range_policy: str = "stop", where: str = "ROM prediction") -> tuple:
        """Check every operational variable against its training range.

        Parameters
        ----------
        motion : dict of str to ndarray
            Sampled channels.
        range_policy : {"stop", "extrapolate"}
            Raise :class:`~fightersim.errors.OutOfRangeError`, or warn and go on.
        where : str
            For the message.

        Returns
        -------
        tuple of str
            One message per variable outside its range (each also issued as a warning under
            ``"extrapolate"``).
        """
        check_range_policy(range_policy)
        worst = {}
        for k, (lo, hi) in self.ranges.items():
            v = np.asarray(motion[k], float)
            below, above = float(v.min()), float(v.max())
            worst[k] = below if (lo - below) > (above - hi) else above
        found = self.validity.check(worst, range_policy, where)
        for msg in found:
            warnings.warn(f"{where}: {msg}; the ROM extrapolates", stacklevel=3)
        return found

    # ------------------------------------------------------------------ dynamics
    def step(self, a: np.ndarray, eta: np.ndarray, eta_rate: np.ndarray) -> np.ndarray:
        """One discrete step ``O @ features(a, eta, eta_rate)`` (discrete-time models).

        Parameters
        ----------
        a : ndarray (r,)
            Amplitudes at the previous step.
        eta, eta_rate : ndarray (9,)
            Normalized variables and their rates at the new step.

        Returns
        -------
        ndarray (r,)
        """
        return self.O @ self.features(a, eta, eta_rate)

    def rhs(self, a: np.ndarray, eta: np.ndarray, eta_rate: np.ndarray) -> np.ndarray:
        """``da/dt`` of a continuous-time model.

        Parameters
        ----------
        a : ndarray (r,)
        eta, eta_rate : ndarray (9,)

        Returns
        -------
        ndarray (r,)
        """
        return self.O @ self.features(a, eta, eta_rate)

    def steady_state(self, eta: np.ndarray, a0: np.ndarray | None = None, tol: float = 1e-12,
                     max_iter: int = 5000) -> np.ndarray:
        """The amplitudes held at constant ``eta`` (fixed point of the map, or zero rate).

        Parameters
        ----------
        eta : ndarray (9,)
            Normalized variables.
        a0 : ndarray (r,), optional
            Start (default: the training mean).
        tol : float
            Convergence on the step's change (relative to ``|a|``).
        max_iter : int
            Iterations (Newton for continuous time, fixed point for discrete).

        Returns
        -------
        ndarray (r,)
        """
        a = np.array(self.info.get("a_mean", np.zeros(self.n_modes)) if a0 is None else a0, dtype=float)
        zero = np.zeros_like(eta)
        for _ in range(max_iter):
            if self.time == "discrete":
                nxt = self.step(a, eta, zero)
            else:  # Newton on da/dt = 0 with a finite-difference Jacobian
                f0 = self.rhs(a, eta, zero)
                h = 1e-6 * max(1.0, float(np.abs(a).max()))
                J = np.column_stack([(self.rhs(a + h * e, eta, zero) - f0) / h for e in np.eye(a.size)])
                nxt = a - np.linalg.lstsq(J, f0, rcond=None)[0]
            if not np.all(np.isfinite(nxt)):
                break
            done = np.abs(nxt - a).max() <= tol * max(1.0, float(np.abs(a).max()))
            a = nxt
            if done:
                break
        return a

    def rollout(self, eta: np.ndarray, a0: np.ndarray, dt: float) -> np.ndarray:
        """Amplitudes over a sampled motion from ``a0`` at its first sample.

        Parameters
        ----------
        eta : ndarray (steps, 9)
            Normalized variables at the steps.
        a0 : ndarray (r,)
            Amplitudes at the first step.
        dt : float
            Step [s] (the training step for a discrete model).

        Returns
        -------
        ndarray (steps, r)
        """
        n = eta.shape[0]
        out = np.empty((n, self.n_modes))
        out[0] = a0
        a = np.asarray(a0, float)
        back = np.vstack([np.zeros((1, eta.shape[1])), np.diff(eta, axis=0) / dt])
        if self.time == "discrete":
            # the terms without a are known for the whole motion: one product for all steps;
            # per step only the state terms remain (same result as O @ features, fewer operations)
            blk = {name: (lo, hi) for name, lo, hi in self.blocks}
            input_cols = [np.arange(lo, hi) for name, lo, hi in self.blocks if name not in ("a", "a2", "a_eta")]
            u = np.zeros((n, self.n_modes))
            if input_cols:
                cols = np.concatenate(input_cols)
                u = features(np.zeros((n, self.n_modes)), eta, back, self.terms)[:, cols] @ self.O[:, cols].T
            Oa = self.O[:, slice(*blk["a"])] if "a" in blk else None
            Oa2 = self.O[:, slice(*blk["a2"])] if "a2" in blk else None
            Oae = self.O[:, slice(*blk["a_eta"])] if "a_eta" in blk else None
            iu, ju = np.triu_indices(self.n_modes)
            for k in range(1, n):
                nxt = u[k].copy()
                if Oa is not None:
                    nxt += Oa @ a
                if Oa2 is not None:
                    nxt += Oa2 @ (a[iu] * a[ju])
                if Oae is not None:
                    nxt += Oae @ np.outer(a, eta[k]).ravel()
                a = nxt
                out[k] = a
            return out
        rate = np.gradient(eta, dt, axis=0) if n > 2 else back
        for k in range(1, n):
            e0, e1, sec = eta[k - 1], eta[k], back[k]
            em = 0.5 * (e0 + e1)
            k1 = self.rhs(a, e0, rate[k - 1])
            k2 = self.rhs(a + 0.5 * dt * k1, em, sec)
            k3 = self.rhs(a + 0.5 * dt * k2, em, sec)
            k4 = self.rhs(a + dt * k3, e1, rate[k])
            a = a + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
            out[k] = a
        return out

    def coefficients(self, a: np.ndarray, eta: np.ndarray, motion: dict, forces: str = "fit") -> dict:
        """Coefficient histories of amplitude histories.

        Parameters
        ----------
        a : ndarray (steps, r)
        eta : ndarray (steps, 9)
        motion : dict
            Raw channels (alpha and beta for the wind axes of the integrated loads).
        forces : {"fit", "integrated"}
            The eq. 5 least-squares model, or each mode's pressure integrated over the surface.

        Returns
        -------
        dict of str to ndarray
        """
        if forces == "fit":
            C = self.force_features(a, eta) @ self.F.T
            return {k: C[:, i] for i, k in enumerate(self.coefficient_names)}
        if forces == "integrated":
            body = a @ self.loads.T
            return wind_axes(body, np.radians(np.asarray(motion["alpha_deg"], float)),
                             np.radians(np.asarray(motion["beta_deg"], float)))
        raise InputError(f"forces={forces!r} is not known; accepted: fit, integrated")

    def predict(self, motion, dt: float | None = None, t_final: float | None = None, initial="steady",
                range_policy: str = "stop", forces: str = "fit") -> Prediction:
        """Predict coefficients and surface pressure along a prescribed motion.

        Parameters
        ----------
        motion : fightersim.uvlm.Motion, Snapshots or fightersim.uvlm.Result
            The operational variables (a parent motion, or the motion of a snapshot set or a
            parent run).
        dt : float, optional
            Step [s]; default (and the only step accepted by a discrete model) the training step.
        t_final : float, optional
            End time [s]; default the motion's last time.
        initial : "steady", "first" or ndarray (r,)
            Amplitudes at t = 0: held at the first sample's variables (a start from trim),
            the projected first snapshot (``"first"``, Snapshots only), or given.
        range_policy : {"stop", "extrapolate"}
            What to do when a variable leaves its training range (an
            :class:`~fightersim.errors.OutOfRangeError`, or a warning naming it and its range).
        forces : {"fit", "integrated"}
            Force model (:meth:`coefficients`).

        Returns
        -------
        Prediction
        """
        from .snapshots import Snapshots

        check_range_policy(range_policy)
        dt = self.dt if dt is None else float(dt)
        if not (np.isfinite(dt) and dt > 0):
            raise InputError(f"dt={dt!r} is invalid; a positive step [s] is accepted")
        if self.time == "discrete" and abs(dt - self.dt) > 1e-9 * self.dt:
            raise InputError(f"dt={dt:g} s: a discrete-time ROM steps at its training step; dt={self.dt:g} s "
                             "is accepted")
        if hasattr(motion, "delta_cp") and hasattr(motion, "mesh") and not isinstance(motion, Snapshots):
            from .snapshots import read

            motion = read(motion)  # a parent result: its motion (and first snapshot)
        if isinstance(motion, Snapshots):
            if t_final is None:
                t_final = float(motion.t[-1])
            times = dt * np.arange(int(np.floor(t_final / dt + 1e-9)) + 1)
            samples = {k: np.interp(times, motion.t, v) for k, v in motion.motion.items()}
        elif hasattr(motion, "sample_all"):
            if t_final is None:
                if motion.t is None:
                    raise InputError("t_final: a constant motion needs t_final [s]")
                t_final = float(motion.t[-1])
            times = dt * np.arange(int(np.floor(float(t_final) / dt + 1e-9)) + 1)
            samples = motion.sample_all(times)
        else:
            raise InputError(f"motion: {type(motion).__name__} is not accepted; a fightersim.uvlm.Motion or "
                             "Snapshots is accepted")
        if times.size < 2:
            raise InputError(f"t_final={t_final!r} gives fewer than 2 steps of dt={dt:g} s")
        eta = self.normalize(samples)
        found = self.check_range(samples, range_policy)
        if isinstance(initial, str) and initial == "steady":
            a0 = self.steady_state(eta[0])
        elif isinstance(initial, str) and initial == "first":
            if not isinstance(motion, Snapshots):
                raise InputError("initial='first' needs Snapshots (their first snapshot is projected)")
            check_mesh(self, motion)
            a0 = (motion.pressure[0] * self.areas) @ self.modes
        else:
            a0 = np.asarray(initial, float)
            if a0.shape != (self.n_modes,):
                raise InputError(f"initial has shape {a0.shape}; 'steady', 'first' or ({self.n_modes},) is accepted")
        a = self.rollout(eta, a0, dt)
        coeffs = self.coefficients(a, eta, samples, forces)
        return Prediction(times, coeffs, a, samples, self.modes, {"extrapolated": found, "forces": forces})

    # ------------------------------------------------------ the aerodynamics of a flight
    #: the provider protocol (fightersim.aero): ``fs.simulate(f16, tp, aero=model)``,
    #: ``fs.trim(f16, ..., aero=model)``, ``fs.linearize(f16, tp, aero=model)``
    uses_flap = False

    def provider(self, moment_shift: float = 0.0, cbar_over_b: float | None = None):
        """This model as a flight's aerodynamics, about a cg of one's choice.

        Parameters
        ----------
        moment_shift : float
            ``x_ref - x_cg`` in mean chords (the parent's reference is 0.35 c: ``0.35 - xcg``).
        cbar_over_b : float, optional
            Mean chord over span (the training geometry's by default).

        Returns
        -------
        fightersim.rom.provider.ROMAero
        """
        from .provider import ROMAero

        return ROMAero(self, moment_shift, cbar_over_b)

    def component(self):
        """The compiled discrete ROM at its training step, moments about the training reference."""
        return self.provider().component()

    def steady_form(self):
        """The ROM with its modes at rest at each condition (what trim and linearize see)."""
        return self.provider().steady_form()

    def range_limits(self) -> list:
        """The training ranges of alpha, beta and speed as flight limits."""
        return self.provider().range_limits()

    # ------------------------------------------------------------------ persistence
    def save(self, path: str) -> None:
        """Write the model and its training metadata to one HDF5 file.

        Parameters
        ----------
        path : str
            File name (``.rom.h5``).
        """
        import h5py

        try:
            f = h5py.File(path, "w")
        except OSError as e:
            raise InputError(f"{path}: cannot be written ({e}); a writable file path is accepted") from None
        with f:
            f.attrs["format"] = FORMAT
            for k in ("modes", "areas", "normals", "arms", "energy", "O", "F", "center", "scale"):
                f.create_dataset(k, data=getattr(self, k))
            f.attrs["terms"] = json.dumps(self.terms)
            f.attrs["force_terms"] = json.dumps(self.force_terms)
            f.attrs["coefficient_names"] = json.dumps(self.coefficient_names)
            f.attrs["variables"] = json.dumps(VARIABLES)
            f.attrs["ranges"] = json.dumps(self.ranges)
            f.attrs["dt"] = self.dt
            f.attrs["time"] = self.time
            f.attrs["ref"] = json.dumps(self.ref)
            f.attrs["n_modes"] = self.n_modes
            f.attrs["info"] = json.dumps(self.info, default=_jsonable)

    def __repr__(self) -> str:
        return (f"ROM({self.n_modes} modes, {self.n_panels} panels, {self.time} time, dt={self.dt:g} s, "
                f"{self.O.shape[1]} features)")


def _jsonable(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (np.floating, np.integer, np.bool_)):
        return x.item()
    raise TypeError(f"{type(x).__name__} is not JSON serializable")


def check_mesh(model: ROM, snaps) -> None:
    """InputError when snapshots are on another mesh than the model's.

    Parameters
    ----------
    model : ROM
    snaps : Snapshots
    """
    if snaps.n_panels != model.n_panels or snaps.fingerprint != model.fingerprint:
        raise InputError(f"{snaps.source}: mesh: {snaps.n_panels} panels, fingerprint {snaps.fingerprint}, but the "
                         f"ROM was trained on {model.n_panels} panels, fingerprint {model.fingerprint}; snapshots "
                         "on the training mesh are accepted")


def load(path: str) -> ROM:
    """Read a model written by :meth:`ROM.save`.

    Parameters
    ----------
    path : str
        File name.

    Returns
    -------
    ROM
    """
    import h5py

    try:
        f = h5py.File(path, "r")
    except (OSError, FileNotFoundError) as e:
        raise InputError(f"{path}: not a readable HDF5 file ({e}); a ROM file written by ROM.save is "
                         "accepted") from None
    with f:
        if f.attrs.get("format", "") != FORMAT:
            raise InputError(f"{path}: format: {f.attrs.get('format', 'missing')!r}; a ROM file "
                             f"(format={FORMAT!r}) is accepted")
        arr = {k: f[k][()] for k in ("modes", "areas", "normals", "arms", "energy", "O", "F", "center", "scale")}
        return ROM(**arr, terms=json.loads(f.attrs["terms"]), force_terms=json.loads(f.attrs["force_terms"]),
                   coefficient_names=json.loads(f.attrs["coefficient_names"]),
                   ranges=json.loads(f.attrs["ranges"]), dt=float(f.attrs["dt"]), time=str(f.attrs["time"]),
                   ref=json.loads(f.attrs["ref"]), info=json.loads(f.attrs["info"]))
