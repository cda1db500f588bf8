"""Pre-trim on the tables and real trim on the flow solver (the COMSAC trim sequence).

1. **Pre-trim** (:func:`pre_trim`): the aircraft trimmed on its own tables at the test
   condition (``fs.trim``), the expected trim.
2. **Wake settling**: the flow solver started at the pre-trim and marched at a fixed
   attitude (no rates) until its loads stop changing (:func:`settle`).
3. **Real trim** (:func:`real_trim`): angle of attack, sideslip, throttle and the three
   surface trims (the FLCS's trims: the pilot's stick and pedal stay at zero) varied by
   Newton steps with a finite-difference Jacobian (Broyden updates between rebuilds) on the
   steady 6-DOF accelerations computed with the flow solver's coefficients; every
   evaluation restores the last settled flow state and lets the wake settle again at the
   new point, at the flight's own step, so the trim is an equilibrium of the coupled
   discrete-time loop.  The flap sits on the FLCS's steady schedule at each alpha.
   Stops when the body accelerations are below ``accel_tol_g`` and the angular
   accelerations below ``rate_tol`` (rad/s^2; the rates themselves are zero in a steady
   trim, and a hands-off flight from the restart shows what builds up, see
   :func:`fightersim.vft.restart.verify_restart`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, TrimError
from .accelerations import AccelerationResidual, SteadyAccelerations

__all__ = ["RealTrim", "pre_trim", "settle", "real_trim", "ACCEL_TOL_G", "RATE_TOL"]

#: the issue's thresholds: body accelerations (g) and angular accelerations (rad/s^2)
ACCEL_TOL_G, RATE_TOL = 1e-3, 1e-4

#: the trim's unknowns
UNKNOWNS = ("alpha", "beta", "throttle", "elevator_deg", "aileron_deg", "rudder_deg")
#: their finite-difference steps (rad, rad, 0..1, deg, deg, deg)
_STEPS = np.array([2e-4, 2e-4, 2e-3, 0.02, 0.02, 0.02])


def pre_trim(aircraft, mach: float = 0.6, alt: float = 10000.0, **trim_kwargs):
    """The tables' trim at a Mach number and altitude (wings level, unaccelerated).

    Parameters
    ----------
    aircraft : F16
        The aircraft on its tables (``fs.F16(aero="hifi")``).
    mach : float
        Mach number.
    alt : float
        Altitude (ft).
    **trim_kwargs : dict
        Passed to :func:`fightersim.trim`.

    Returns
    -------
    TrimPoint
    """
    from ..analysis.trim import trim

    if not (np.isfinite(mach) and 0.0 < mach):
        raise InputError(f"pre_trim: mach={mach!r} is invalid; a positive Mach number is accepted")
    speed_of_sound = 1.0 / aircraft.air_data(1.0, alt)[0]
    return trim(aircraft, vt=mach * speed_of_sound, alt=alt, **trim_kwargs)


@dataclass
class RealTrim:
    """The flow solver's trim, with what it took and what it changed.

    Attributes
    ----------
    x : ndarray (13,)
        Textbook state (power at its steady value).
    u : ndarray (5,)
        ``throttle, elevator, aileron, rudder, lef`` (deg); the flap on the FLCS's schedule.
    outputs : dict
        ``nz, ny, nx, qbar, ps, mach, thrust_lbf`` at the trim (what the FLCS reads).
    coefficients : ndarray (6,)
        The flow solver's settled ``Cx, Cy, Cz, Cl, Cm, Cn`` there.
    residual : AccelerationResidual
        The accelerations with those coefficients.
    pretrim : TrimPoint
        The tables' trim it started from.
    dt : float
        The step the wake was settled with (the flights' plant step).
    iterations, evaluations : int
        Newton iterations and flow-solver evaluations (each one a wake settling).
    steps : int
        Flow-solver steps marched in all.
    history : list of dict
        Per iteration: the unknowns and the largest residuals.
    aero : str
        The tables' name (the FLCS reads it to know the airframe has a flap).
    """

    x: np.ndarray
    u: np.ndarray
    outputs: dict
    coefficients: np.ndarray
    residual: AccelerationResidual
    pretrim: object
    dt: float
    iterations: int = 0
    evaluations: int = 0
    steps: int = 0
    history: list = field(default_factory=list)
    aero: str = "hifi"

    @property
    def lef_deg(self) -> float:
        """The flap at the trim (deg)."""
        return float(self.u[4])

    def changes(self) -> dict:
        """Pre-trim -> real trim, per quantity: ``(pre-trim, real trim, change)``.

        Returns
        -------
        dict of str -> (float, float, float)
            ``alpha_deg, beta_deg, theta_deg, throttle, elevator_deg, aileron_deg,
            rudder_deg, lef_deg, thrust_lbf, nz`` (deg, 0..1, lbf, g).
        """
        p = self.pretrim
        pre = {"alpha_deg": np.degrees(p.x[1]), "beta_deg": np.degrees(p.x[2]), "theta_deg": np.degrees(p.x[4]),
               "throttle": p.u[0], "elevator_deg": p.u[1], "aileron_deg": p.u[2], "rudder_deg": p.u[3],
               "lef_deg": p.outputs["lef_deg"], "thrust_lbf": p.thrust_lbf, "nz": p.outputs["nz"]}
        real = {"alpha_deg": np.degrees(self.x[1]), "beta_deg": np.degrees(self.x[2]),
                "theta_deg": np.degrees(self.x[4]), "throttle": self.u[0], "elevator_deg": self.u[1],
                "aileron_deg": self.u[2], "rudder_deg": self.u[3], "lef_deg": self.u[4],
                "thrust_lbf": self.outputs["thrust_lbf"], "nz": self.outputs["nz"]}
        return {k: (float(pre[k]), float(real[k]), float(real[k] - pre[k])) for k in pre}

    def table(self) -> str:
        """The changes and residuals as text."""
        lines = [f"{'quantity':<14}{'pre-trim':>12}{'real trim':>12}{'change':>12}"]
        for k, (a, b, d) in self.changes().items():
            lines.append(f"{k:<14}{a:>12.5g}{b:>12.5g}{d:>+12.4g}")
        r = self.residual
        lines.append(f"residual: body accelerations {np.array2string(r.linear_g, precision=2)} g (limit "
                     f"{ACCEL_TOL_G:g}), angular {np.array2string(r.angular, precision=2)} rad/s^2 "
                     f"(limit {RATE_TOL:g})")
        lines.append(f"{self.iterations} Newton iterations, {self.evaluations} wake settlings, {self.steps} "
                     f"flow-solver steps at dt = {self.dt:g} s")
        return "\n".join(lines)


def settle(aero, x, u, dt: float, max_steps: int = 400, min_steps: int = 3, tol: float = 1e-9):
    """March a flow-solver callback at a fixed attitude until its loads stop changing.

    Parameters
    ----------
    aero : FlowSolverAero
        The callback (its solver is advanced in place).
    x : array_like (13,)
        The state held (vt, alpha, beta; the rates are taken as zero).
    u : array_like (5,)
        Throttle, surfaces and flap (deg).
    dt : float
        Step (s).
    max_steps : int
        At most this many steps.
    min_steps : int
        At least this many.
    tol : float
        Largest change of any coefficient over one step that counts as settled.

    Returns
    -------
    (ndarray (6,), int, float)
        The last coefficients, the steps taken and the last step's largest change.
    """
    prev, change = None, np.inf
    for k in range(1, max_steps + 1):
        c = np.array(aero(0.0, dt, x[0], x[1], x[2], 0.0, 0.0, 0.0, u[1], u[2], u[3], lef_deg=u[4]))
        if prev is not None:
            change = float(np.max(np.abs(c - prev)))
            if k >= min_steps and change < tol:
                return c, k, change
        prev = c
    return c, max_steps, change


def _state(aircraft, base_x, z):
    x = np.array(base_x, dtype=float)
    x[1], x[2] = z[0], z[1]
    x[3], x[4] = 0.0, z[0]  # wings level, level flight: theta = alpha
    x[6:9] = 0.0
    x[12] = aircraft.steady_power(float(np.clip(z[2], 0.0, 1.0)))
    return x


def _controls(aircraft, x, z):
    return np.array([z[2], z[3], z[4], z[5], aircraft.lef_schedule(x)])


def real_trim(aircraft, aero, pretrim, dt: float, accel_tol_g: float = ACCEL_TOL_G, rate_tol: float = RATE_TOL,
              max_iter: int = 12, settle_steps: int = 400, settle_tol: float = 1e-9, margin: float = 0.05,
              start_state: dict | None = None, progress=None) -> RealTrim:
    """Trim the aircraft on a flow solver's loads, starting from a pre-trim.

    Parameters
    ----------
    aircraft : F16
        The aircraft (mass, inertia, engine, flap schedule).
    aero : FlowSolverAero
        The flow solver as aerodynamics; on return its state is the settled trim (save it
        with :meth:`~fightersim.aero.FlowSolverAero.save_state`).
    pretrim : TrimPoint
        The tables' trim (:func:`pre_trim`): the start and the condition (speed, altitude).
    dt : float
        The plant step the flights will use (s): the wake is settled with it.
    accel_tol_g : float
        Body-acceleration threshold (g).
    rate_tol : float
        Angular-acceleration threshold (rad/s^2).
    max_iter : int
        Newton iterations before giving up.
    settle_steps : int
        Most flow-solver steps per settling.
    settle_tol : float
        Coefficient change per step counted as settled.
    margin : float
        Iterate until the residuals are below ``margin`` times the thresholds (then stop
        early only if a step no longer reduces them).
    start_state : dict, optional
        A settled flow state (``aero.save_state()``) to start from instead of settling at
        the pre-trim first.
    progress : callable, optional
        Called with a one-line message after each iteration.

    Returns
    -------
    RealTrim

    Raises
    ------
    TrimError
        When the thresholds are not met after ``max_iter`` iterations; the message gives
        the residuals and ``best`` the best :class:`RealTrim` found.
    """
    for name, v in (("dt", dt), ("accel_tol_g", accel_tol_g), ("rate_tol", rate_tol)):
        if not (np.isfinite(v) and v > 0):
            raise InputError(f"real_trim: {name}={v!r} is invalid; a positive number is accepted")
    acc = SteadyAccelerations(aircraft)
    scale = np.array([accel_tol_g] * 3 + [rate_tol] * 3)
    stats = {"evaluations": 0, "steps": 0}
    z = np.array([pretrim.x[1], pretrim.x[2], pretrim.u[0], pretrim.u[1], pretrim.u[2], pretrim.u[3]], dtype=float)

    def evaluate(zz, base):
        x = _state(aircraft, pretrim.x, zz)
        u = _controls(aircraft, x, zz)
        if base is not None:
            aero.restore_state(base)
        c, n, _ = settle(aero, x, u, dt, settle_steps, tol=settle_tol)
        stats["evaluations"] += 1
        stats["steps"] += n
        res = acc.evaluate(x, u, c)
        return np.concatenate([res.linear_g, res.angular]) / scale, res, c, x, u

    if start_state is not None:
        aero.restore_state(start_state)
    r, res, c, x, u = evaluate(z, None)
    base = aero.save_state()
    history = [{"z": z.copy(), "max_linear_g": res.max_linear_g, "max_angular": res.max_angular}]
    best = (np.max(np.abs(r)), z.copy(), res, c, x, u, base)
    J = None
    it = 0
    for it in range(1, max_iter + 1):
        if np.max(np.abs(r)) < margin:
            break
        if J is None or it % 4 == 0:  # rebuild the Jacobian now and then; Broyden between
            J = np.empty((6, 6))
            for j in range(6):
                zp = z.copy()
                zp[j] += _STEPS[j]
                J[:, j] = (evaluate(zp, base)[0] - r) / _STEPS[j]
        try:
            dz = -np.linalg.solve(J, r)
        except np.linalg.LinAlgError:
            dz = -np.linalg.lstsq(J, r, rcond=None)[0]
        lam, accepted = 1.0, False
        for _ in range(5):  # halve the step until the residual falls
            zn = z + lam * dz
            rn, resn, cn, xn, un = evaluate(zn, base)
            if np.max(np.abs(rn)) < np.max(np.abs(r)):
                accepted = True
                break
            lam *= 0.5
        if not accepted:
            break
        J = J + np.outer((rn - r) - J @ (zn - z), zn - z) / float((zn - z) @ (zn - z))
        z, r, res, c, x, u = zn, rn, resn, cn, xn, un
        base = aero.save_state()
        history.append({"z": z.copy(), "max_linear_g": res.max_linear_g, "max_angular": res.max_angular})
        if np.max(np.abs(r)) < best[0]:
            best = (np.max(np.abs(r)), z.copy(), res, c, x, u, base)
        if progress is not None:
            progress(f"real trim iteration {it}: |a| {res.max_linear_g:.2e} g, |dw/dt| {res.max_angular:.2e} rad/s^2")
    _, z, res, c, x, u, base = best
    aero.restore_state(base)
    outputs = dict(res.outputs)
    rt = RealTrim(x=x, u=u, outputs=outputs, coefficients=c, residual=res, pretrim=pretrim, dt=float(dt),
                  iterations=it, evaluations=stats["evaluations"], steps=stats["steps"], history=history,
                  aero=getattr(pretrim, "aero", "hifi"))
    if res.max_linear_g >= accel_tol_g or res.max_angular >= rate_tol:
        raise TrimError(f"real trim did not converge in {it} iterations: body accelerations "
                        f"{np.array2string(res.linear_g, precision=3)} g (accepted below {accel_tol_g:g} g), angular "
                        f"accelerations {np.array2string(res.angular, precision=3)} rad/s^2 (accepted below "
                        f"{rate_tol:g}); best point alpha {np.degrees(x[1]):.4f} deg, throttle {u[0]:.4f}, "
                        f"elevator {u[1]:.4f} deg", best=rt,
                        cost=float(max(res.max_linear_g / accel_tol_g, res.max_angular / rate_tol)))
    return rt
