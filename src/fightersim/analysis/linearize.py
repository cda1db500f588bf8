"""Linearization of the F-16 about a trim point (Carlson et al. 2015, eq. 13-14).

``A = df/dx``, ``B = df/du``, ``C = dy/dx``, ``D = dy/du`` are computed column by column by
central differences; each perturbation is shrunk (by 4 each time) until two successive
estimates of the column agree, which is the iterative scheme of the Carlson paper.  The
LOFI and HIFI tables are piecewise linear, so inside one table cell the central difference
is exact up to the smooth kinematics, and on a breakpoint it converges to the mean of the
two one-sided slopes.

State options
-------------
``engine="power"``
    The textbook power-lag state ``power`` (%) is kept and the input is ``throttle``.
``engine="static"``
    No engine state; the power follows ``tgear(throttle)`` at once.
``engine="thrust"``
    No engine state; the input is ``thrust_lbf`` and the thrust does not change with
    speed or altitude (the nlplant convention: thrust is a direct input).
``actuators=True``
    Adds first-order surface states ``elevator_act``, ``aileron_act``, ``rudder_act`` (deg,
    bandwidths from ``aircraft.actuators``; 20.2 1/s in the textbook) and, with
    ``engine="thrust"``, ``thrust_act`` (lbf, bandwidth 1 1/s, as in the nlplant report); the
    surface inputs are then commands.
``lef="frozen"`` (HIFI)
    The leading-edge flap is held at its trim deflection and appears as an extra input
    ``lef_deg``; ``lef="scheduled"`` lets it follow its static schedule with alpha, qbar, ps.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from ..errors import InputError
from ..validity import check_range_policy

__all__ = ["LinearModel", "linearize", "LinearizationWarning", "LONGITUDINAL_STATES", "LATERAL_STATES"]
LONGITUDINAL_STATES = ("vt", "alpha", "theta", "q")
LATERAL_STATES = ("beta", "phi", "p", "r")
_EXTRA_OUTPUTS = (("nx", "g"), ("ny", "g"), ("nz", "g"), ("alpha_deg", "deg"), ("beta_deg", "deg"),
                  ("p_deg", "deg/s"), ("q_deg", "deg/s"), ("r_deg", "deg/s"), ("mach", "-"),
                  ("qbar", "lbf/ft^2"), ("thrust_lbf", "lbf"), ("gamma_deg", "deg"))
#: initial perturbation of each base state (units of the state)
_H0_STATE = dict(vt=0.5, alpha=1e-3, beta=1e-3, phi=1e-3, theta=1e-3, psi=1e-3, p=1e-3, q=1e-3, r=1e-3,
                 north=10.0, east=10.0, alt=10.0, power=0.5, elevator_act=0.05, aileron_act=0.05,
                 rudder_act=0.05, thrust_act=5.0)
_H0_INPUT = dict(throttle=1e-3, thrust_lbf=5.0, elevator_deg=0.05, aileron_deg=0.05, rudder_deg=0.05, lef_deg=0.05)
_RTOD = 180.0 / math.pi
#: the signals behind the extra outputs: (output, signal, scale)
_OUTPUT_SIGNALS = {"nx": ("nx", 1.0), "ny": ("ny", 1.0), "nz": ("nz", 1.0), "alpha_deg": ("alpha", _RTOD),
                   "beta_deg": ("beta", _RTOD), "p_deg": ("p", _RTOD), "q_deg": ("q", _RTOD), "r_deg": ("r", _RTOD),
                   "mach": ("mach", 1.0), "qbar": ("qbar", 1.0), "thrust_lbf": ("thrust_lbf", 1.0),
                   "gamma_deg": ("gamma_deg", 1.0), "lef_deg": ("lef_deg", 1.0)}


@dataclass
class LinearModel:
    """A linear time-invariant model ``dx = A dx + B du``, ``dy = C dx + D du`` about a trim.

    Attributes
    ----------
    A, B, C, D : ndarray
        State, input, output and feedthrough matrices (units of the named signals).
    state_names, input_names, output_names : tuple of str
        Signal names; ``state_units``, ``input_units``, ``output_units`` give their units.
    x0, u0, y0 : ndarray
        Operating point of the states, inputs and outputs.
    trim_point : TrimPoint or None
        The trim the model was taken about.
    info : dict
        How it was made: ``aero``, ``xcg``, ``engine``, ``actuators``, ``lef``, step sizes
        and convergence of every column, and ``extrapolated`` (the variables of the
        operating point outside the aircraft's validity range; empty inside it).
    dt : float or None
        None for a continuous-time model; the sample period (s) of a discrete-time one
        (``x[k+1] = A x[k] + B u[k]``: a sampled-data closed loop).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_names: tuple
    input_names: tuple
    output_names: tuple
    state_units: tuple = ()
    input_units: tuple = ()
    output_units: tuple = ()
    x0: np.ndarray | None = None
    u0: np.ndarray | None = None
    y0: np.ndarray | None = None
    trim_point: object = None
    info: dict = field(default_factory=dict)
    dt: float | None = None

    # -- structure ---------------------------------------------------------------------
    @property
    def n_states(self) -> int:
        """Number of states."""
        return self.A.shape[0]

    def _index(self, names: Sequence[str], pool: Sequence[str], what: str) -> list[int]:
        idx = []
        for n in names:
            if n not in pool:
                raise InputError(f"{what} {n!r} is not in this model; accepted: {', '.join(pool)}")
            idx.append(pool.index(n))
        return idx

    def select(self, states: Sequence[str], inputs: Sequence[str] | None = None,
               outputs: Sequence[str] | None = None) -> "LinearModel":
        """The sub-model on the named states, inputs and outputs (truncation).

        Parameters
        ----------
        states : sequence of str
            States to keep, in this order.
        inputs : sequence of str, optional
            Inputs to keep (all when omitted).
        outputs : sequence of str, optional
            Outputs to keep (all when omitted).

        Returns
        -------
        LinearModel
            ``A[s][:, s]``, ``B[s][:, i]``, ``C[o][:, s]``, ``D[o][:, i]``: the couplings to the
            dropped states are discarded (exact when they vanish, as between longitudinal
            and lateral motion in wings-level flight).
        """
        si = self._index(states, self.state_names, "state")
        ii = self._index(inputs if inputs is not None else self.input_names, self.input_names, "input")
        oi = self._index(outputs if outputs is not None else self.output_names, self.output_names, "output")

        def pick(seq, ix):
            return tuple(seq[i] for i in ix) if seq else ()

        return LinearModel(
            A=self.A[np.ix_(si, si)].copy(), B=self.B[np.ix_(si, ii)].copy(), C=self.C[np.ix_(oi, si)].copy(),
            D=self.D[np.ix_(oi, ii)].copy(), state_names=pick(self.state_names, si),
            input_names=pick(self.input_names, ii), output_names=pick(self.output_names, oi),
            state_units=pick(self.state_units, si), input_units=pick(self.input_units, ii),
            output_units=pick(self.output_units, oi),
            x0=None if self.x0 is None else self.x0[si].copy(), u0=None if self.u0 is None else self.u0[ii].copy(),
            y0=None if self.y0 is None else self.y0[oi].copy(), trim_point=self.trim_point, info=dict(self.info),
            dt=self.dt)

    def longitudinal(self, altitude: bool = False) -> "LinearModel":
        """Longitudinal model ``[vt, alpha, theta, q]`` with inputs throttle and elevator.

        Parameters
        ----------
        altitude : bool
            Also carry ``alt`` (ft), as the nlplant report's longitudinal model does.

        Returns
        -------
        LinearModel
            States ``[vt, alpha, theta, q]`` (+ ``alt``) plus the engine and elevator
            actuator states when the full model has them; inputs the throttle (or thrust)
            and elevator; outputs those states and ``nx, nz, alpha_deg, q_deg, gamma_deg,
            mach, qbar, thrust_lbf``.
        """
        states = list(LONGITUDINAL_STATES) + (["alt"] if altitude else [])
        states += [s for s in ("power", "thrust_act", "elevator_act") if s in self.state_names]
        inputs = [i for i in ("throttle", "thrust_lbf", "elevator_deg") if i in self.input_names]
        outputs = [o for o in list(states) + ["nx", "nz", "alpha_deg", "q_deg", "gamma_deg", "mach", "qbar",
                                              "thrust_lbf"] if o in self.output_names]
        return self.select(states, inputs, list(dict.fromkeys(outputs)))

    def lateral(self) -> "LinearModel":
        """Lateral-directional model ``[beta, phi, p, r]`` with inputs aileron and rudder.

        Returns
        -------
        LinearModel
            States ``[beta, phi, p, r]`` plus the aileron and rudder actuator states when
            the full model has them; outputs those states and ``ny, beta_deg, p_deg, r_deg``.
        """
        states = list(LATERAL_STATES) + [s for s in ("aileron_act", "rudder_act") if s in self.state_names]
        inputs = ["aileron_deg", "rudder_deg"]
        outputs = [o for o in states + ["ny", "beta_deg", "p_deg", "r_deg"] if o in self.output_names]
        return self.select(states, inputs, outputs)

    # -- analysis ----------------------------------------------------------------------
    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of ``A``.

        Returns
        -------
        ndarray of complex
            The poles (1/s), sorted by real part then imaginary part.
        """
        ev = np.linalg.eigvals(self.A)
        return ev[np.lexsort((ev.imag, ev.real))]

    def continuous_equivalent(self) -> "LinearModel":
        """A discrete-time model's continuous equivalent ``A_c = logm(A) / dt`` (itself if continuous).

        Its eigenvalues are ``log(z) / dt``: the modes a sampled-data loop flies.

        Returns
        -------
        LinearModel
        """
        if self.dt is None:
            return self
        from scipy.linalg import logm

        Ac = np.real_if_close(logm(self.A) / self.dt, tol=1e6)
        return LinearModel(A=np.real(Ac), B=self.B, C=self.C, D=self.D, state_names=self.state_names,
                           input_names=self.input_names, output_names=self.output_names,
                           state_units=self.state_units, input_units=self.input_units,
                           output_units=self.output_units, x0=self.x0, u0=self.u0, y0=self.y0,
                           trim_point=self.trim_point, info=dict(self.info, equivalent_of_dt=self.dt))

    def modes(self, category: str | None = None, flight_class: str = "IV", flight_phase: str | None = None):
        """Eigen-decomposition with the modes named and measured.

        Parameters
        ----------
        category : {"A", "B", "C"}, optional
            Flight-phase category; when given, each mode with a MIL-F-8785C requirement
            gets its flying-qualities ``level``.
        flight_class : str
            Aircraft class (``"IV"``: high-manoeuvrability fighter).
        flight_phase : str, optional
            Flight phase within the category for the levels (e.g. ``"CO"``).

        Returns
        -------
        list of Mode
            One entry per real pole and per complex pair (positive imaginary part), see
            :func:`fightersim.analysis.modes.identify_modes`, with levels from
            :func:`fightersim.analysis.flying_qualities.assign_levels`.
        """
        from .modes import identify_modes

        model = self.continuous_equivalent()
        modes = identify_modes(model)
        if category is not None:
            from .flying_qualities import assign_levels

            assign_levels(modes, model, category=category, flight_class=flight_class, flight_phase=flight_phase)
        return modes

    def to_control(self):
        """The model as a python-control ``StateSpace`` with named signals.

        Returns
        -------
        control.StateSpace
            Same A, B, C, D; states, inputs and outputs carry this model's names.
        """
        import control

        return control.ss(self.A, self.B, self.C, self.D, self.dt if self.dt is not None else 0,
                          states=list(self.state_names),
                          inputs=list(self.input_names), outputs=list(self.output_names),
                          name=f"f16_{self.info.get('aero', 'model')}")

    def to_dict(self) -> dict:
        """Matrices and names as plain lists (JSON-serialisable).

        Returns
        -------
        dict
            ``A, B, C, D`` (nested lists), the names and units, ``x0, u0`` and ``info``.
        """
        def lst(a):
            return None if a is None else np.asarray(a).tolist()

        info = {k: v for k, v in self.info.items() if isinstance(v, (str, int, float, bool, list, dict))}
        return {"A": lst(self.A), "B": lst(self.B), "C": lst(self.C), "D": lst(self.D),
                "state_names": list(self.state_names), "input_names": list(self.input_names),
                "output_names": list(self.output_names), "state_units": list(self.state_units),
                "input_units": list(self.input_units), "output_units": list(self.output_units),
                "x0": lst(self.x0), "u0": lst(self.u0), "info": info}

    def __repr__(self) -> str:
        return (f"LinearModel({self.A.shape[0]} states [{', '.join(self.state_names)}], "
                f"inputs [{', '.join(self.input_names)}], {len(self.output_names)} outputs)")


class _Composition:
    """A composition's ``X' = F(X, U)``, ``Y = G(X, U)`` as one vector function about an operating point."""

    def __init__(self, system, X0, U0, output_names, output_units):
        self.system = system
        self.X0, self.U0 = X0, U0
        self.n, self.m = system.n_states, len(system.external)
        self.output_names, self.output_units = tuple(output_names), tuple(output_units)
        cols, scales = [], []
        for name in self.output_names:
            sig, scale = (name, 1.0) if name in system.index else _OUTPUT_SIGNALS[name]
            cols.append(system.index[sig])
            scales.append(scale)
        self.cols, self.scales = np.array(cols, dtype=int), np.array(scales)
        self._xdot = np.empty(self.n)
        self._sig = np.empty(len(system.signals))
        self.H0 = system.held0.copy()
        self.nfev = 0

    def __call__(self, X, U, H=None) -> np.ndarray:
        """``[F(X, U); G(X, U)]`` as one vector (a fresh array); ``H``: held discrete outputs."""
        s = self.system
        s.module.evaluate(0.0, np.ascontiguousarray(X), self.H0 if H is None else np.ascontiguousarray(H),
                          np.ascontiguousarray(U), s.P, self._xdot, self._sig, True)
        self.nfev += 1
        return np.concatenate([self._xdot, self._sig[self.cols] * self.scales])


def _converged_column(fun, z0: np.ndarray, j: int, h0: float, rtol: float, max_halvings: int):
    """Column ``d fun / d z_j`` by differences, the perturbation shrunk until it converges.

    Central differences first; where they do not converge (the model jumps at the point, as
    the ADC atmosphere's temperature does at 35,000 ft) the second-order one-sided
    difference that converges: the one on the side the model takes at the point (the other
    straddles the jump).

    Returns ``(column, h, converged)``.
    """
    col, h, ok = _difference_column(fun, z0, j, h0, rtol, max_halvings, 0)
    for side in ((1, -1) if not ok else ()):
        c1, h1, ok1 = _difference_column(fun, z0, j, h0, rtol, max_halvings, side)
        if ok1:
            return c1, h1, True
    return col, h, ok


def _difference_column(fun, z0: np.ndarray, j: int, h0: float, rtol: float, max_halvings: int, side: int):
    """Central (``side=0``) or second-order one-sided (``side=+-1``) column; see _converged_column."""
    z = z0.copy()
    prev = None
    h = h0
    col = None
    f0 = fun(z) if side else None
    for _ in range(max_halvings + 1):
        if side:
            z[j] = z0[j] + side * h
            fp = fun(z)
            z[j] = z0[j] + side * 2.0 * h
            fm = fun(z)  # f(z0 +- 2h): -3 f0 + 4 f(h) - f(2h), over 2h
            z[j] = z0[j]
            col = side * (4.0 * fp - 3.0 * f0 - fm) / (2.0 * h)
        else:
            z[j] = z0[j] + h
            fp = fun(z)
            z[j] = z0[j] - h
            fm = fun(z)
            z[j] = z0[j]
            col = (fp - fm) / (2.0 * h)
        if prev is not None:
            # agreement to rtol, or to the rounding noise of the two evaluations
            noise = (4.0 if side else 1.0) * 64.0 * np.finfo(float).eps * (np.abs(fp) + np.abs(fm) + 1.0) / h
            if np.all(np.abs(col - prev) <= rtol * np.abs(col) + noise):
                return col, h, True
        prev = col
        h *= 0.25
    return col, h * 4.0, False


class LinearizationWarning(UserWarning):
    """A linear model was built, but about a doubtful point or with doubtful columns."""


#: states whose rates every trim condition zeroes (a turn turns psi, a pull-up theta, a
#: climb the altitude; these do not)
_STEADY_STATES = ("vt", "alpha", "beta", "p", "q", "r", "power")


def _warn_if_suspect(state_names, x0: np.ndarray, xdot0: np.ndarray, converged: dict) -> None:
    """Warn when the operating point is not an equilibrium or a column did not converge."""
    off = []
    for name, x, xd in zip(state_names, x0, xdot0):
        if name in _STEADY_STATES:
            scale = abs(x) if name == "vt" else (100.0 if name == "power" else 1.0)
            if abs(xd) > 1e-4 * max(scale, 1.0):
                off.append(f"d{name}/dt = {xd:.3g}")
    if off:
        warnings.warn("linearize: the operating point is not an equilibrium (" + ", ".join(off) + "); "
                      "the model holds about this point only (trim it first)", LinearizationWarning, stacklevel=3)
    bad = [k for k, ok in converged.items() if not ok]
    if bad:
        warnings.warn("linearize: central differences did not converge for " + ", ".join(bad) + " (a table "
                      "breakpoint or a limit at the operating point?); those columns are the last estimate, "
                      "see info['steps']", LinearizationWarning, stacklevel=3)


def linearize(aircraft, trim_point, *, engine: str = "power", actuators: bool = False, lef: str = "frozen",
              rtol: float = 1e-9, max_halvings: int = 8, controller=None, sensors=None,
              range_policy: str = "stop", aero=None) -> LinearModel:
    """Linearize the aircraft about a trim point by converged central differences.

    Parameters
    ----------
    aircraft : F16
        The plant the trim was found for.
    trim_point : TrimPoint
        Operating point (anything with ``.x`` (13,), ``.u`` and ``.thrust_lbf``; a HIFI
        point also needs ``.lef_deg``).
    engine : {"power", "static", "thrust"}
        Engine representation (see the module docstring): power-lag state with throttle
        input, power following the throttle at once, or thrust (lbf) as a direct input.
    actuators : bool
        Add first-order actuator states (surface commands become the inputs).
    lef : {"frozen", "scheduled"}
        HIFI leading-edge flap held at its trim deflection (and offered as input
        ``lef_deg``) or following its static schedule.  Ignored for LOFI.
    rtol : float
        Relative agreement of two successive column estimates that stops the shrinking.
    max_halvings : int
        Largest number of perturbation reductions (by 4 each) per column.
    controller : object, optional
        A controller (``fs.control.lqr``/``lqi``) closing the loop: the model is then the
        closed loop, with the controller's own states (integrators) after the aircraft's,
        and its inputs the injections after the controller (0 at the trim) on the channels
        it drives.  A controller with a rate gives the sampled-data loop (a discrete-time
        model with ``dt`` its period).
    sensors : fightersim.sensors.Sensors, optional
        Sensor models between the aircraft and the controller (their lags are states).
    range_policy : {"stop", "extrapolate"}
        An operating point outside the aircraft's validity range (``aircraft.validity_range``:
        Mach, altitude, alpha, beta, throttle, surfaces) raises an OutOfRangeError
        (``"stop"``, default) or is linearized anyway, listed in ``info["extrapolated"]``.
    aero : AeroProvider, optional
        Aerodynamics in place of the aircraft's tables (``aircraft.with_aero``): a
        reduced-order model enters with its modes at rest at each condition.

    Returns
    -------
    LinearModel
        Full model on the textbook states (``power`` only with ``engine="power"``) plus any
        actuator states; outputs the states and ``nx, ny, nz`` (g), ``alpha_deg, beta_deg,
        p_deg, q_deg, r_deg, mach, qbar, thrust_lbf, gamma_deg`` (and ``lef_deg`` for HIFI).

    Raises
    ------
    InputError
        For unknown options or a trim point of the wrong shape.
    OutOfRangeError
        With ``range_policy="stop"``, for an operating point outside the validity range.

    Examples
    --------
    >>> import fightersim as fs
    >>> f16 = fs.F16(xcg=0.35)
    >>> lin = fs.linearize(f16, fs.trim(f16, vt=502.0, alt=0.0))
    >>> [m.name for m in lin.longitudinal().modes()][:2]  # doctest: +SKIP
    ['short period', 'phugoid']
    """
    if engine not in ("power", "static", "thrust"):
        raise InputError(f"engine={engine!r} is not known; accepted: power, static, thrust")
    if lef not in ("frozen", "scheduled"):
        raise InputError(f"lef={lef!r} is not known; accepted: frozen, scheduled")
    if not isinstance(actuators, (bool, np.bool_)):
        raise InputError(f"actuators={actuators!r} must be True or False")
    x = getattr(trim_point, "x", None)
    u = getattr(trim_point, "u", None)
    if x is None or u is None or np.asarray(x).shape != (13,) or np.asarray(u).shape[0] not in (4, 5):
        raise InputError("trim_point must have .x (13,) and .u (4,) or (5,), e.g. a TrimPoint from fs.trim")
    if aircraft.aero == "hifi" and np.asarray(u).shape[0] == 5 and lef == "scheduled":
        raise InputError("this trim holds the HIFI flap fixed (u has 5 elements); use lef='frozen'")
    if not (rtol > 0 and max_halvings >= 1):
        raise InputError("rtol must be > 0 and max_halvings >= 1")
    x = np.ascontiguousarray(x, dtype=np.float64)
    u = np.ascontiguousarray(u, dtype=np.float64)
    range_policy = check_range_policy(range_policy)
    if aero is not None:
        aircraft = aircraft.with_aero(aero)
    rng = getattr(aircraft, "validity_range", None)
    extrapolated = () if rng is None else rng.check(
        aircraft.range_values(x, u), range_policy, where=f"the operating point vt={x[0]:g} ft/s, alt={x[11]:g} ft")
    out = aircraft.outputs(x, u)
    thrust = float(getattr(trim_point, "thrust_lbf", out["thrust_lbf"]))
    lef_trim = float(getattr(trim_point, "lef_deg", out["lef_deg"]))
    extra = controller.components(None, dt=None, open_loop={}) if controller is not None else []
    if sensors is not None and extra:
        extra = sensors.components() + sensors.rewire(extra)
    system = aircraft.analysis_system(engine=engine, actuators="linear" if actuators else "direct", lef=lef,
                                      extra=extra)
    values = dict(zip(aircraft.state_names, x))
    values.update({"elevator_act": u[1], "aileron_act": u[2], "rudder_act": u[3], "thrust_act": thrust})
    values.update({n: v for c in extra for n, v in c.initial.items()})
    X0 = np.array([values.get(n, 0.0) for n in system.state_names])
    lags = [(k, n[len("sensor_"):]) for k, n in enumerate(system.state_names) if n.startswith("sensor_")]
    rates = {c.rate_hz for c in system.compiled_discrete}
    if len(rates) > 1 or system.python_discrete:
        raise InputError("linearize: the composition has discrete components at several rates or in Python; "
                         "a sampled-data model is built for compiled components at one rate")
    driven = {o[4:] for c in extra for o in c.output_names if o.startswith("ctl_")}
    trim_inputs = {"throttle": u[0], "thrust_lbf": thrust, "elevator_deg": u[1], "aileron_deg": u[2],
                   "rudder_deg": u[3], "lef_deg": u[4] if u.size > 4 else lef_trim}
    # an input a controller drives is an injection after it: zero at the operating point
    # and a controller's own channels (a pilot's stick, a command path) are 0 there too
    U0 = np.array([0.0 if n in driven else trim_inputs.get(n, 0.0) for n in system.external_names])
    for _ in range(3 if lags else 0):  # the sensor lags in equilibrium at the operating point
        _, sig = system.evaluate(X0, U0)
        for k, name in lags:
            X0[k] = sig[system.index[name]]
    units = dict(zip(aircraft.state_names, aircraft.state_units))
    state_units = [units.get(n, system.units[n]) for n in system.state_names]
    extras = [(n, unit) for n, unit in _EXTRA_OUTPUTS] + ([("lef_deg", "deg")] if aircraft.aero == "hifi" else [])
    output_names = list(system.state_names) + [n for n, _ in extras]
    output_units = state_units + [unit for _, unit in extras]
    plant = _Composition(system, X0, U0, output_names, output_units)
    plant.state_names = tuple(system.state_names)
    plant.input_names = tuple(system.external_names)
    plant.state_units = tuple(state_units)
    plant.input_units = tuple(unit for _, unit in system.external)
    n, m = plant.n, plant.m
    X0, U0 = plant.X0, plant.U0
    y0 = plant(X0, U0)
    p = len(y0) - n
    J = np.empty((n + p, n + m))
    steps, conv = {}, {}
    for j, name in enumerate(plant.state_names):
        col, h, ok = _converged_column(lambda X: plant(X, U0), X0, j, _H0_STATE.get(name, 1e-3), rtol, max_halvings)
        J[:, j] = col
        steps[name], conv[name] = h, ok
    for j, name in enumerate(plant.input_names):
        col, h, ok = _converged_column(lambda U: plant(X0, U), U0, j, _H0_INPUT.get(name, 1e-3), rtol, max_halvings)
        J[:, n + j] = col
        steps[name], conv[name] = h, ok
    _warn_if_suspect(plant.state_names, X0, y0[:n], conv)
    dt_model = None
    A, B, C, D = J[:n, :n], J[:n, n:], J[n:, :n], J[n:, n:]
    state_names, state_units, x0_model = plant.state_names, plant.state_units, X0
    if system.compiled_discrete:
        A, B, C, D, dt_model, state_names, state_units, x0_model = _sampled_data(
            system, plant, X0, U0, A, B, C, D, rtol, max_halvings, steps, conv)
    info = {"aero": aircraft.aero, "xcg": float(aircraft.xcg), "engine": engine, "actuators": bool(actuators),
            "lef": lef if aircraft.aero == "hifi" else "none", "steps": steps, "converged": conv,
            "nfev": plant.nfev, "rtol": rtol, "controller": repr(controller) if controller is not None else None,
            "extrapolated": extrapolated}
    return LinearModel(
        A=A.copy(), B=B.copy(), C=C.copy(), D=D.copy(),
        state_names=state_names, input_names=plant.input_names, output_names=plant.output_names,
        state_units=state_units, input_units=plant.input_units, output_units=plant.output_units,
        x0=np.asarray(x0_model).copy(), u0=U0.copy(), y0=y0[n:].copy(), trim_point=trim_point, info=info,
        dt=dt_model)


def _sampled_data(system, plant, X0, U0, A, B, C, D, rtol, max_halvings, steps, conv):
    """The sampled-data loop of a composition with discrete components at one rate.

    Between frames the held outputs ``h`` enter the continuous part as inputs; over one
    period ``T`` the zero-order hold gives ``x[k+1] = Phi x[k] + G_h h[k] + G_u u[k]``.  The
    frame at ``t_k`` makes ``h[k]`` and the next discrete state from ``x[k]`` and ``xd[k]``
    (its Jacobians by the same converged differences).  The model's state is ``[x; xd]``
    at the instants just before the frames.
    """
    from scipy.linalg import expm

    T = 1.0 / system.compiled_discrete[0].rate_hz
    mod = system.module
    n, m = A.shape[0], B.shape[1]
    H0 = plant.H0
    nh, nd = H0.size, system.xd0.size
    # the held outputs as inputs of the continuous part (the frame's outputs at the trim)
    Bh = np.empty((n + C.shape[0], nh))
    for j in range(nh):
        col, h, ok = _converged_column(lambda H: plant(X0, U0, H), H0, j, 1e-3, rtol, max_halvings)
        Bh[:, j] = col
        steps[system.held_names[j]], conv[system.held_names[j]] = h, ok
    # one frame: (x, xd) -> (h, xd_next)
    due = np.ones(len(system.compiled_discrete), dtype=np.bool_)
    XD0 = system.xd0.copy()

    def frame(Z):
        x, xd = np.ascontiguousarray(Z[:n]), np.ascontiguousarray(Z[n:]).copy()
        held, prev, eff = H0.copy(), H0.copy(), H0.copy()
        mod.discrete_update(0.0, x, xd, held, prev, eff, np.ascontiguousarray(U0), system.P, due)
        return np.concatenate([held, xd])

    def frame_of_input(U):
        held, prev, eff, xd = H0.copy(), H0.copy(), H0.copy(), XD0.copy()
        mod.discrete_update(0.0, X0, xd, held, prev, eff, np.ascontiguousarray(U), system.P, due)
        return np.concatenate([held, xd])

    Z0 = np.concatenate([X0, XD0])
    F = np.empty((nh + nd, n + nd))
    for j in range(n + nd):
        F[:, j], _, _ = _converged_column(frame, Z0, j, 1e-3 * max(1.0, abs(Z0[j])), rtol, max_halvings)
    # the frame reads the external inputs too (a pilot's channels into a controller)
    Fu = np.empty((nh + nd, m))
    for j in range(m):
        Fu[:, j], _, _ = _converged_column(frame_of_input, U0, j, 1e-3 * max(1.0, abs(U0[j])), rtol, max_halvings)
    # zero-order hold over T of [A, Bh, Bu]
    M = np.zeros((n + nh + m, n + nh + m))
    M[:n, :n], M[:n, n:n + nh], M[:n, n + nh:] = A, Bh[:n], B
    E = expm(M * T)
    Phi, Gh, Gu = E[:n, :n], E[:n, n:n + nh], E[:n, n + nh:]
    Hx, Hd = F[:nh, :n], F[:nh, n:]
    Dx, Dd = F[nh:, :n], F[nh:, n:]
    Hu, Du = Fu[:nh], Fu[nh:]
    Ad = np.block([[Phi + Gh @ Hx, Gh @ Hd], [Dx, Dd]])
    Bd = np.vstack([Gu + Gh @ Hu, Du])
    Ch = Bh[n:]
    Cd = np.hstack([C + Ch @ Hx, Ch @ Hd])
    D = D + Ch @ Hu
    names = tuple(plant.state_names) + tuple(system.discrete_state_names)
    units = tuple(plant.state_units) + tuple("-" for _ in system.discrete_state_names)
    return Ad, Bd, Cd, D, T, names, units, Z0
