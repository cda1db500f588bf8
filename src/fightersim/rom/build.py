"""Building a reduced-order model from snapshots (the Carlson pipeline's offline half).

1. the snapshots' first ``discard`` seconds are left out (the parent starts impulsively:
   its first steps carry the start-up of the wake, which no operational variable explains);
2. POD of the rest (:func:`fightersim.rom.pod.pod`), modes by energy or given;
3. the modal ODE's operators by regularized least squares (:mod:`fightersim.rom.inference`)
   in discrete time (``a_{k+1} = O f(a_k, eta_{k+1}, deta_{k+1})``, the primary form) or in
   continuous time (``da/dt`` by central differences of the projected snapshots), the
   weights chosen on held-out data: the last ``holdout`` share of the record (fit on the
   rest), or a second record ``validation``; the model is then refit on the whole record;
4. a stability check over the training envelope (:func:`stability`);
5. the force model (eq. 5) by least squares.
"""

from __future__ import annotations

import time as _time

import numpy as np

from ..errors import InputError
from .features import DEFAULT_FORCE_TERMS, DEFAULT_TERMS, VARIABLES, feature_blocks, features, physical_variables
from .forces import COEFFICIENTS, fit_force_model, modal_loads, wind_axes
from .inference import Problem, search
from .model import ROM, check_mesh
from .pod import DEFAULT_ENERGY, pod
from .snapshots import read

__all__ = ["build", "stability", "DEFAULT_DISCARD", "DEFAULT_HOLDOUT"]

#: seconds of the start of a record left out of the fit (the parent's wake start-up)
DEFAULT_DISCARD = 0.5
#: share of the record held out to choose the regularization when no validation record is given
DEFAULT_HOLDOUT = 0.2


#: held-out-best weight sets whose refit models are checked for stability, best first
MAX_STABILITY_CHECKS = 8


def _margin(st: dict) -> float:
    """How far a stability record is from the edge (<= 0 stable)."""
    if "max_spectral_radius" in st:
        return st["max_spectral_radius"] - 1.0
    return st["max_real_eigenvalue"]


def _stable(st: dict) -> bool:
    return _margin(st) <= 1e-9


def _with_fixed(snaps, fixed: dict | None):
    missing = [v for v in VARIABLES if v not in snaps.motion and v not in (fixed or {})]
    if missing:
        raise InputError(f"{snaps.source}: motion: variable(s) {', '.join(missing)} missing; the ROM needs "
                         f"{', '.join(VARIABLES)} (declare a variable held constant in training with "
                         "fixed={name: value})")
    for k, v in (fixed or {}).items():
        if k not in VARIABLES:
            raise InputError(f"fixed: {k!r} is not an operational variable; accepted: {', '.join(VARIABLES)}")
        snaps.motion.setdefault(k, np.full(snaps.n_steps, float(v)))
    return snaps


def _rates(eta: np.ndarray, dt: float, time: str) -> np.ndarray:
    """Backward differences (discrete time: causal, one step) or central differences."""
    if time == "discrete":
        return np.vstack([np.zeros((1, eta.shape[1])), np.diff(eta, axis=0) / dt])
    return np.gradient(eta, dt, axis=0)


def stability(model: ROM, eta: np.ndarray, a: np.ndarray, n_points: int = 40, steps: int = 1000) -> dict:
    """Eigenvalues of the linearized ODE and bounded free responses over the training envelope.

    At ``n_points`` training samples (amplitudes and variables), the Jacobian of the step
    (discrete) or of ``da/dt`` (continuous) with respect to ``a`` is formed by differences;
    from a tenth of them the variables are held for ``steps`` steps and the response must
    stay within ten times the largest training amplitude.

    Parameters
    ----------
    model : ROM
    eta : ndarray (steps, 9)
        Normalized training variables.
    a : ndarray (steps, r)
        Projected training amplitudes.
    n_points : int
        Samples where the Jacobian is taken.
    steps : int
        Length of each held free response.

    Returns
    -------
    dict
        ``max_spectral_radius`` (discrete) or ``max_real_eigenvalue`` [1/s] (continuous),
        ``free_response_bounded``, ``n_points``.
    """
    idx = np.linspace(0, len(a) - 1, n_points).astype(int)
    zero = np.zeros(eta.shape[1])
    worst = -np.inf
    for k in idx:
        f = model.step if model.time == "discrete" else model.rhs
        f0 = f(a[k], eta[k], zero)
        h = 1e-6 * max(1.0, float(np.abs(a[k]).max()))
        J = np.column_stack([(f(a[k] + h * e, eta[k], zero) - f0) / h for e in np.eye(model.n_modes)])
        ev = np.linalg.eigvals(J)
        worst = max(worst, float(np.abs(ev).max() if model.time == "discrete" else ev.real.max()))
    bound = 10.0 * float(np.abs(a).max())
    bounded = True
    for k in idx[:: max(1, n_points // 4)]:
        held = np.repeat(eta[k][None, :], steps, axis=0)
        resp = model.rollout(held, a[k], model.dt)
        if not (np.all(np.isfinite(resp)) and np.abs(resp).max() < bound):
            bounded = False
            break
    key = "max_spectral_radius" if model.time == "discrete" else "max_real_eigenvalue"
    return {key: worst, "free_response_bounded": bounded, "n_points": int(n_points)}


def build(train, n_modes: int | None = None, *, energy: float = DEFAULT_ENERGY, time: str = "discrete",
          terms=DEFAULT_TERMS, force_terms=DEFAULT_FORCE_TERMS, regularization: dict | None = None,
          validation=None, holdout: float = DEFAULT_HOLDOUT, discard: float = DEFAULT_DISCARD,
          fixed: dict | None = None, motion: str | None = None, grid=tuple(10.0 ** np.arange(-10, 1))) -> ROM:
    """Build a ROM from a parent result or an HDF5 snapshot file.

    Parameters
    ----------
    train : fightersim.uvlm.Result, Snapshots or str
        The training run (a parent snapshot file, or an external CFD file with ``motion``).
    n_modes : int, optional
        POD modes; None chooses them by ``energy``.
    energy : float
        Energy share kept when ``n_modes`` is None.
    time : {"discrete", "continuous"}
        Discrete time at the training step (primary), or continuous time (RK4).
    terms : sequence of str
        Modal-ODE feature blocks (:data:`fightersim.rom.features.TERMS`).
    force_terms : sequence of str
        Force-model blocks (:data:`fightersim.rom.features.FORCE_TERMS`).
    regularization : dict, optional
        Tikhonov weights per block or group (``{"linear": 1e-8, "quadratic": 1e-4}``);
        None searches them on held-out data.
    validation : Result, Snapshots or str, optional
        A second record (same mesh) on which the weights are chosen; default the last
        ``holdout`` of ``train``.
    holdout : float
        Share of ``train`` held out when there is no ``validation``.
    discard : float
        Seconds of the start of each record left out [s].
    fixed : dict, optional
        Operational variables held constant in training and absent from its motion.
    motion : str, optional
        Motion CSV of an external CFD snapshot file.
    grid : sequence of float
        Relative weights the search tries per group.

    Returns
    -------
    ROM
    """
    t_start = _time.perf_counter()
    if time not in ("discrete", "continuous"):
        raise InputError(f"time={time!r} is not known; accepted: discrete, continuous")
    if not (0.0 < holdout < 0.9):
        raise InputError(f"holdout={holdout!r} is invalid; a share in (0, 0.9) is accepted")
    full = _with_fixed(read(train, motion), fixed)
    if full.n_steps < 3:
        raise InputError(f"{full.source}: {full.n_steps} snapshots; at least 3 are needed")
    dt = full.dt
    k0 = int(round(float(discard) / dt)) if discard else 0
    if k0 >= full.n_steps - 2:
        raise InputError(f"discard={discard!r} s leaves {max(full.n_steps - k0, 0)} of {full.n_steps} snapshots; "
                         "a shorter discard or a longer record is needed")
    snaps = full.slice(k0)
    basis = pod(snaps.pressure, snaps.areas, n_modes, energy)
    r = basis.n_modes
    a = basis.project(snaps.pressure)
    g_full = physical_variables(full.motion, full.ref, full.source)
    lo, hi = g_full[k0:].min(axis=0), g_full[k0:].max(axis=0)
    center = 0.5 * (lo + hi)
    half = 0.5 * (hi - lo)
    scale = np.where(half > 1e-12 * np.maximum(1.0, np.abs(center)), half, 1.0)
    eta_full = (g_full - center) / scale
    rate_full = _rates(eta_full, dt, time)
    eta, rate = eta_full[k0:], rate_full[k0:]
    ranges = {v: (float(np.min(full.motion[v][k0:])), float(np.max(full.motion[v][k0:]))) for v in VARIABLES}
    blocks = feature_blocks(tuple(terms), r, len(VARIABLES))
    n_feat = blocks[-1][2]

    def problem(a_, eta_, rate_):
        if time == "discrete":
            return Problem(features(a_[:-1], eta_[1:], rate_[1:], terms), a_[1:], blocks)
        return Problem(features(a_, eta_, rate_, terms), np.gradient(a_, dt, axis=0), blocks)

    # force model on the projected training amplitudes (eq. 5)
    names = [c for c in COEFFICIENTS if c in snaps.coefficients]
    if names:
        C = np.column_stack([snaps.coefficients[c] for c in names])
    else:  # an external file without coefficients: fit the integrated loads
        body = a @ modal_loads(basis.modes, snaps.areas, snaps.normals, snaps.arms, snaps.ref).T
        w = wind_axes(body, np.radians(snaps.motion["alpha_deg"]), np.radians(snaps.motion["beta_deg"]))
        names = list(COEFFICIENTS)
        C = np.column_stack([w[c] for c in names])
    F = fit_force_model(a, eta, C, tuple(force_terms))
    info = {"mesh_fingerprint": full.fingerprint, "source": str(full.source), "n_snapshots": int(snaps.n_steps),
            "discard_s": float(k0 * dt), "energy_fraction": basis.energy_fraction, "a_mean": a.mean(axis=0),
            "parent_settings": full.settings, "n_features": int(n_feat)}
    model = ROM(modes=basis.modes, areas=snaps.areas, normals=snaps.normals, arms=snaps.arms, energy=basis.energy,
                O=np.zeros((r, n_feat)), terms=terms, F=F, force_terms=force_terms, coefficient_names=names,
                center=center, scale=scale, ranges=ranges, dt=dt, time=time, ref=snaps.ref, info=info)

    # held-out record: a validation run, or the last share of the training run
    if validation is not None:
        val = _with_fixed(read(validation), fixed)
        check_mesh(model, val)
        if abs(val.dt - dt) > 1e-9 * dt:
            raise InputError(f"{val.source}: dt={val.dt:g} s but the training step is {dt:g} s")
        kv = min(k0, val.n_steps - 3)
        eta_v = model.normalize(val.motion, val.source)[kv:]
        q_v = val.pressure[kv:]
        fit = problem(a, eta, rate)
        held = "validation record " + str(val.source)
    else:
        split = int(round((1.0 - holdout) * snaps.n_steps))
        if split < 3 or snaps.n_steps - split < 3:
            raise InputError(f"{full.source}: {snaps.n_steps} snapshots are too few to hold out {holdout:g} of "
                             "them; a longer record or a validation record is needed")
        eta_v, q_v = eta[split:], snaps.pressure[split:]
        fit = problem(a[:split], eta[:split], rate[:split])
        held = f"last {holdout:g} of the training record"
    a_v = basis.project(q_v)
    den = float(np.sum(q_v ** 2 * snaps.areas))
    floor = float(np.sum((q_v - basis.reconstruct(a_v)) ** 2 * snaps.areas))
    bound = 100.0 * float(np.abs(a).max())

    def heldout_error(O) -> float:
        model.O = O
        with np.errstate(all="ignore"):
            pred = model.rollout(eta_v, a_v[0], dt)
        if not np.all(np.isfinite(pred)) or np.abs(pred).max() > bound:
            return float("inf")
        return 100.0 * float(np.sqrt((np.sum((pred - a_v) ** 2) + floor) / den))

    whole = problem(a, eta, rate)
    if regularization is None:
        table = search(fit, heldout_error, grid)
    else:
        table = [(heldout_error(fit.solve(regularization)), dict(regularization))]
    # the best held-out weights whose refit model is stable over the training envelope
    # (linearization inside the unit circle / left half plane, bounded held free responses)
    checked = []
    for err, reg in table[:MAX_STABILITY_CHECKS]:
        if not np.isfinite(err):
            break
        model.O = whole.solve(reg)
        st = stability(model, eta, a)
        checked.append((err, reg, st))
        if st["free_response_bounded"] and _stable(st):
            break
    good = [c for c in checked if c[2]["free_response_bounded"] and _stable(c[2])]
    if good:
        err, reg, st = good[0]
    elif checked:  # none stable: the least unstable of those checked, flagged in info["stability"]
        err, reg, st = min(checked, key=lambda c: (not c[2]["free_response_bounded"], _margin(c[2])))
    else:
        err, reg = table[0]
        model.O = whole.solve(reg)
        st = stability(model, eta, a)
    model.O = whole.solve(reg)
    st = dict(st, stable=bool(st["free_response_bounded"] and _stable(st)))
    info.update(regularization=reg, heldout=held, heldout_error_pct=err, pod_floor_heldout_pct=100.0 * np.sqrt(
        floor / den), training_residual=whole.residual(model.O), stability=st,
        search=[{"error_pct": e, **g} for e, g in table], time=time)
    info["build_s"] = _time.perf_counter() - t_start
    model.info = info
    return model
