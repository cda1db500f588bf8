"""The user-facing F-16: ``fs.F16(aero="lofi"|"hifi", xcg=0.35, ...)``."""

from __future__ import annotations

import os
import numpy as np

from ...atmosphere import ATMOSPHERES, air_data_scalar
from ...checks import finite_vector
from ...component import EXTERNAL
from ...errors import InputError
from ...rigid_body import inertia_constants
from ...simulation.system import System
from . import constants as K
from .aero import HifiAero, LofiAero
from .composition import analysis_components, simulation_plant
from .constants import A_BANDWIDTH, A_IDEAL, A_POS_MAX, A_POS_MIN, A_RATE
from .engine import ENGINE_TABLES, tgear
from .hifi import HIFI_VARIANTS, hifi_variant_params
from .hifi_data import load_hifi_tables, pack_hifi_tables
from .lef_law import lef_static_schedule
from .layout import CONTROL_NAMES, CONTROL_UNITS, STATE_NAMES, STATE_UNITS
from .lofi import LOFI_ALPHA_RANGE_DEG, LOFI_BETA_RANGE_DEG

__all__ = ["F16", "STATE_NAMES", "CONTROL_NAMES", "STATE_UNITS", "CONTROL_UNITS"]

AERO_MODELS = ("lofi", "hifi")
HIFI_ALPHA_RANGE_DEG = (-20.0, 90.0)
HIFI_BETA_RANGE_DEG = (-30.0, 30.0)


class F16:
    """The nonlinear 6-DOF F-16 of Stevens & Lewis with a LOFI or HIFI aerodynamic database.

    Parameters
    ----------
    aero : {"lofi", "hifi"}
        ``"lofi"``: the Stevens & Lewis textbook tables (alpha -10..45 deg), built in.
        ``"hifi"``: the NASA TP 1538 tables (alpha -20..90 deg, leading-edge flap), read
        from ``hifi_data`` or ``$FIGHTERSIM_HIFI_DATA``.
    xcg : float
        Centre-of-gravity position, fraction of the mean aerodynamic chord (0.35 textbook).
    hifi_data : str or path, optional
        Directory of the HIFI ``.dat`` tables (only with ``aero="hifi"``).
    atmosphere : {"adc", "ussa76"}
        The textbook air-data computer (default, reproduces published figures) or the 1976
        U.S. Standard Atmosphere.
    inertia : {"textbook", "exact"}
        ``"textbook"`` uses the rounded c1..c9 printed with the model (the published check
        case needs them); ``"exact"`` computes them from Ixx, Iyy, Izz, Ixz.
    mass : float
        Aircraft mass (slug); default 1/1.57e-3 = 636.94 slug.
    engine_momentum : float
        Engine angular momentum along body x (slug ft^2/s); 160 in the textbook.
    variant : {None, "corrected", "nlplant2003"}
        The HIFI build-up (only with ``aero="hifi"``).  ``None`` or ``"corrected"``: nlplant's
        two slips fixed (default).  ``"nlplant2003"``: the build-up of the nlplant.c of
        Russell's 2003 report, slips included (``docs/hifi.md``), to reproduce results made
        with that code.

    Examples
    --------
    >>> import fightersim as fs
    >>> f16 = fs.F16()
    >>> tp = fs.trim(f16, vt=502.0, alt=0.0)
    >>> xdot = f16.derivatives(tp.x, tp.u)
    """

    state_names = STATE_NAMES
    state_units = STATE_UNITS

    def __init__(self, aero: str = "lofi", xcg: float = 0.35, hifi_data: str | os.PathLike | None = None,
                 atmosphere: str = "adc", inertia: str = "textbook", mass: float = K.MASS,
                 engine_momentum: float = K.HX, variant: str | None = None):
        if not isinstance(aero, str) or aero.lower() not in AERO_MODELS:
            raise InputError(f"aero={aero!r} is not a known aerodynamic model; accepted: {', '.join(AERO_MODELS)}")
        if variant is not None and aero.lower() != "hifi":
            raise InputError(f"variant={variant!r} is only used with aero='hifi' (HIFI build-ups: "
                             f"{', '.join(HIFI_VARIANTS)}); the LOFI model has one build-up")
        if aero.lower() == "hifi":
            variant = "corrected" if variant is None else variant
            hifi_variant_params(variant)  # a bad name fails before the tables are read
        if atmosphere not in ATMOSPHERES:
            raise InputError(f"atmosphere={atmosphere!r} is not known; accepted: {', '.join(ATMOSPHERES)}")
        if inertia not in ("textbook", "exact"):
            raise InputError(f"inertia={inertia!r} is not known; accepted: textbook, exact")
        for name, val, lo, hi in (("xcg", xcg, -1.0, 2.0), ("mass", mass, 1e-6, 1e9)):
            if not np.isfinite(val) or not lo < float(val) < hi:
                raise InputError(f"{name}={val!r} is out of range; accepted: {lo} < {name} < {hi}")
        if not np.isfinite(engine_momentum):
            raise InputError(f"engine_momentum={engine_momentum!r} must be finite")
        self._analysis: dict = {}
        self.aero = aero.lower()
        self.xcg = float(xcg)
        self.atmosphere = atmosphere
        self.inertia = inertia
        self.mass = float(mass)
        #: the HIFI build-up (``"corrected"`` or ``"nlplant2003"``); None for LOFI
        self.variant = variant
        if self.aero == "hifi":
            #: the HIFI tables as loaded (named arrays), and packed for the compiled plant
            self.hifi_data_tables = load_hifi_tables(hifi_data)
            self.hifi_tables = pack_hifi_tables(self.hifi_data_tables)
            self.alpha_range_deg, self.beta_range_deg = HIFI_ALPHA_RANGE_DEG, HIFI_BETA_RANGE_DEG
        else:
            if hifi_data is not None:
                raise InputError("hifi_data= is only used with aero='hifi'")
            self.hifi_data_tables = None
            self.hifi_tables = None
            self.alpha_range_deg, self.beta_range_deg = LOFI_ALPHA_RANGE_DEG, LOFI_BETA_RANGE_DEG
        #: inertia constants c1..c9 of the rigid body
        self.inertia_constants = tuple(K.C_TEXTBOOK if inertia == "textbook"
                                       else inertia_constants(K.IXX, K.IYY, K.IZZ, K.IXZ))
        self.engine_momentum = float(engine_momentum)
        #: multiplies the engine's thrust (0 switches it off, e.g. for energy-conservation checks)
        self.thrust_scale = 1.0
        #: reference geometry (ft, ft^2) and gravity (ft/s^2) of the textbook model
        self.wing_area, self.span, self.chord, self.g = K.S, K.B, K.CBAR, K.G
        #: the engine's thrust tables (read-only; the compiled engine uses the textbook's)
        self.engine_tables = ENGINE_TABLES
        #: a simulation stops on ground contact below this altitude (ft); None: no ground (a study
        #: of the dynamics alone, as the source papers' simulators had no terrain)
        self.ground_altitude_ft = 0.0
        #: actuator parameters, one row per surface (elevator, aileron, rudder, lef); see ``A``
        self.actuators = K.ACTUATOR_DEFAULTS.copy()

    # -- configuration ---------------------------------------------------------------
    @property
    def n_controls(self) -> int:
        """4 for LOFI; 5 for HIFI (the fifth, leading-edge flap, is optional)."""
        return 5 if self.aero == "hifi" else 4

    @property
    def control_names(self) -> tuple:
        return CONTROL_NAMES[: self.n_controls]

    def set_actuators(self, ideal: bool | None = None, **surfaces) -> "F16":
        """Change actuator models for simulation; returns ``self``.

        Parameters
        ----------
        ideal : bool, optional
            Make every surface ideal (``True``: no lag or rate limit) or real (``False``).
        **surfaces : dict
            Per surface (``elevator``, ``aileron``, ``rudder``, ``lef``) a dict of any of
            ``bandwidth`` (1/s), ``pos_min``, ``pos_max`` (deg), ``rate`` (deg/s), ``ideal``.
        """
        self._analysis.clear()  # compositions carry the actuator parameters
        fields = {"bandwidth": A_BANDWIDTH, "pos_min": A_POS_MIN, "pos_max": A_POS_MAX, "rate": A_RATE,
                  "ideal": A_IDEAL}
        if ideal is not None:
            self.actuators[:, A_IDEAL] = 1.0 if ideal else 0.0
        for name, spec in surfaces.items():
            if name not in K.ACTUATOR_NAMES:
                raise InputError(f"actuator {name!r} is not known; accepted: {', '.join(K.ACTUATOR_NAMES)}")
            if not isinstance(spec, dict):
                raise InputError(f"actuator {name!r} takes a dict of {', '.join(fields)}, got {spec!r}")
            row = K.ACTUATOR_NAMES.index(name)
            for key, val in spec.items():
                if key not in fields:
                    raise InputError(f"actuator {name!r} field {key!r} is not known; accepted: {', '.join(fields)}")
                if not np.isfinite(float(val)):
                    raise InputError(f"actuator {name!r} field {key!r} is {val!r}; must be finite")
                self.actuators[row, fields[key]] = float(val)
        return self

    #: attributes the compositions are built from: setting one drops the cached compositions
    _COMPOSITION_INPUTS = ("mass", "xcg", "wing_area", "span", "chord", "g", "thrust_scale", "engine_momentum",
                           "inertia_constants", "atmosphere", "variant")

    def __setattr__(self, name, value):
        super().__setattr__(name, value)
        if name in self._COMPOSITION_INPUTS and "_analysis" in self.__dict__:
            self._analysis.clear()

    # -- the components ------------------------------------------------------------
    def aero_provider(self):
        """The aircraft's table aerodynamics as a provider (``fightersim.aero`` protocol), or
        the provider of :meth:`with_aero`."""
        if self.__dict__.get("_aero_override") is not None:
            return self._aero_override
        if self.aero == "hifi":
            return HifiAero(self.hifi_tables, self.xcg, self.variant)
        return LofiAero(self.xcg, self.span, self.chord)

    def with_aero(self, provider) -> "F16":
        """A copy of this aircraft with ``provider`` in place of its tables, for trim and linearization.

        A provider with a steady form (a reduced-order model with modal states:
        ``provider.steady_form()``) enters in it, its states at rest at each condition;
        mass, inertia, engine and actuators stay this aircraft's, and so does everything
        but the aerodynamics' range (the provider's replaces the tables').

        Parameters
        ----------
        provider : AeroProvider
            The aerodynamics (``fightersim.aero`` protocol).

        Returns
        -------
        F16
        """
        import copy

        if not hasattr(provider, "component"):
            raise InputError(f"aero={provider!r} is not an aerodynamics provider (it has no component())")
        new = copy.copy(self)
        object.__setattr__(new, "_analysis", {})
        new.actuators = self.actuators.copy()
        new._aero_override = provider.steady_form() if hasattr(provider, "steady_form") else provider
        return new

    def simulation_plant(self, x, u, aero=None, lef: str | None = None):
        """The components a simulation flies from ``x`` (13) and ``u`` (see ``composition``).

        Parameters
        ----------
        x, u : array_like
            Textbook state and controls.
        aero : AeroProvider, optional
            Replaces the tables.
        lef : {"scheduled", "commanded", "none"}, optional
            The flap's source; by default its law (HIFI) or none (LOFI).

        Returns
        -------
        fightersim.simulation.plant.Plant
        """
        provider = aero if aero is not None else self.aero_provider()
        if lef is None:
            lef = "scheduled" if self.aero == "hifi" else "none"
        if self.aero != "hifi" or not provider.uses_flap:
            lef = "none"
        return simulation_plant(self, x, u, provider, lef)

    def analysis_system(self, engine: str = "power", actuators: str = "direct", lef: str = "scheduled",
                        aero=None, u=None, extra=()) -> System:
        """The textbook interface as a composition (cached per option set for the tables).

        Parameters
        ----------
        engine : {"power", "static", "thrust"}
            Engine representation.
        actuators : {"direct", "linear", "model"}
            Surfaces at their commands, linear lags, or the aircraft's actuator models.
        lef : {"scheduled", "frozen"}
            The HIFI flap on its steady schedule or an input (ignored for LOFI).
        aero : AeroProvider, optional
            Replaces the tables.
        u : sequence, optional
            Trim controls, the commands' values when ``extra`` components drive them.
        extra : sequence of Component
            Further components (a controller); the command channels they drive
            (``ctl_<channel>`` outputs) are then theirs.

        Returns
        -------
        System
            States: the textbook states (``power`` only with its lag), then the
            actuator and extra states; external inputs: the command channels.
        """
        from ...simulation.plant import command_component

        if self.aero != "hifi":
            lef = "none"
        key = (engine, actuators, lef)
        if aero is None and not extra and key in self._analysis:
            return self._analysis[key]
        provider = aero if aero is not None else self.aero_provider()
        if not provider.uses_flap:
            lef = "none"
        comps, cmds, constants = analysis_components(self, provider, engine=engine, actuators=actuators, lef=lef,
                                                     u=u)
        driven = {o for c in extra for o in c.output_names}
        comps += [command_component(c, f"ctl_{c.channel}" if f"ctl_{c.channel}" in driven else None) for c in cmds]
        external = [(c.channel, c.unit) for c in cmds]
        for c in extra:  # a controller's own external inputs (a pilot's channels) are the model's too
            external += [(i[len(EXTERNAL):], "-") for i in c.inputs
                         if i.startswith(EXTERNAL) and i[len(EXTERNAL):] not in {n for n, _ in external}]
        system = System(comps + list(extra), external=external, constants=constants,
                        name=f"F-16 {self.aero.upper()} ({engine}, {actuators}, flap {lef})")
        if aero is None and not extra:
            self._analysis[key] = system
        return system

    def surface_limits(self) -> dict:
        """Position limits (deg) of the surfaces, by command channel (``elevator_deg``, ...)."""
        names = ("elevator_deg", "aileron_deg", "rudder_deg", "lef_deg")
        return {n: (float(self.actuators[k, A_POS_MIN]), float(self.actuators[k, A_POS_MAX]))
                for k, n in enumerate(names)}

    def steady_power(self, throttle: float) -> float:
        """Engine power (%) the throttle settles to (the textbook's ``tgear``; plain Python).

        Parameters
        ----------
        throttle : float
            Throttle 0..1.
        """
        return tgear.py_func(float(throttle))

    def lef_schedule(self, x) -> float:
        """The flap's steady schedule (deg) at state ``x`` (0 for LOFI).

        Parameters
        ----------
        x : array_like (13,)
            Textbook state.
        """
        if self.aero != "hifi":
            return 0.0
        _, qbar, _, ps, _ = self.air_data(x[0], x[11])
        return float(lef_static_schedule.py_func(float(np.degrees(x[1])), qbar, ps))

    def air_data(self, vt: float, alt: float) -> tuple:
        """``(mach, qbar, rho, ps, temperature)`` of the aircraft's atmosphere (plain Python).

        Parameters
        ----------
        vt : float
            True airspeed (ft/s).
        alt : float
            Altitude (ft).
        """
        return air_data_scalar(ATMOSPHERES[self.atmosphere], vt, alt)

    # -- the textbook interface ------------------------------------------------------
    def check(self, x, u) -> tuple:
        """``x`` (13,) and ``u`` (4,) or (5,) as finite float arrays, or an InputError.

        Parameters
        ----------
        x : array_like
            State (see :meth:`derivatives`).
        u : array_like
            Controls (see :meth:`derivatives`).

        Returns
        -------
        tuple of ndarray
        """
        x = finite_vector(x, "x", (13,), STATE_NAMES)
        u = finite_vector(u, "u", (4, 5) if self.aero == "hifi" else (4,), CONTROL_NAMES)
        if x[0] <= 0.0:
            raise InputError(f"x[0] (vt) is {x[0]} ft/s; the airspeed must be positive")
        return x, u

    def derivatives(self, x, u) -> np.ndarray:
        """State derivative of the 13-state textbook model.

        Parameters
        ----------
        x : array_like (13,)
            ``[vt ft/s, alpha rad, beta rad, phi, theta, psi rad, p, q, r rad/s, north ft,
            east ft, alt ft, power %]``.
        u : array_like (4,) or (5,)
            ``[throttle 0..1, elevator deg, aileron deg, rudder deg]``; HIFI takes an
            optional fifth element, leading-edge flap deg, else the flap follows its static
            schedule.

        Returns
        -------
        ndarray (13,)
            ``xdot``, with element 11 the altitude rate (up positive).
        """
        x, u = self.check(x, u)
        return self.rates(x, u).copy()

    def rates(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """:meth:`derivatives` without the checks, into a buffer reused by the next call.

        For solvers that validated their arrays (trim): ``x`` (13,) and ``u`` (4,) or (5,)
        contiguous float64.

        Parameters
        ----------
        x : ndarray
            State.
        u : ndarray
            Controls.

        Returns
        -------
        ndarray (13,)
            The derivative (overwritten by the next call; copy it to keep it).
        """
        sys_, xdot, sig = self._textbook(u.shape[0])
        sys_.module.evaluate(0.0, x, sys_.held0, u, sys_.P, xdot, sig, False)
        return xdot

    def _textbook(self, n_u: int):
        key = ("textbook", n_u)
        if key not in self._analysis:
            s = self.analysis_system(lef="frozen" if n_u > 4 else "scheduled")
            self._analysis[key] = (s, np.empty(s.n_states), np.empty(len(s.signals)))
        return self._analysis[key]

    def outputs(self, x, u) -> dict:
        """Outputs a flight-test engineer reads at a state: load factors, air data, thrust, flap.

        Parameters
        ----------
        x : array_like (13,)
            State (see :meth:`derivatives`).
        u : array_like (4,) or (5,)
            Controls (see :meth:`derivatives`).

        Returns
        -------
        dict
            ``nx, ny, nz`` (g, body axes, ``nz`` positive up), ``mach``, ``qbar`` and ``ps``
            (lbf/ft^2), ``thrust_lbf``, ``gamma_deg``, ``alpha_deg``, ``beta_deg``, ``lef_deg``
            and the six aerodynamic coefficients ``Cx Cy Cz Cl Cm Cn``.
        """
        x, u = self.check(x, u)
        sys_, xdot, sig = self._textbook(u.shape[0])
        sys_.module.evaluate(0.0, x, sys_.held0, u, sys_.P, xdot, sig, True)
        i = sys_.index
        out = {k: sig[i[k]] for k in ("nx", "ny", "nz", "mach", "qbar", "ps", "thrust_lbf", "gamma_deg", "lef_deg")}
        out["alpha_deg"], out["beta_deg"] = np.degrees(x[1]), np.degrees(x[2])
        out.update({name: sig[i[name.lower()]] for name in ("Cx", "Cy", "Cz", "Cl", "Cm", "Cn")})
        return {k: float(v) for k, v in out.items()}

    # -- the stated validity range (aircraft/f16/validity.py) ------------------------------
    @property
    def validity_range(self):
        """The range over which the aerodynamic, engine and atmosphere data hold (``ValidityRange``)."""
        from .validity import f16_validity_range

        rng = f16_validity_range(self.aero, self.atmosphere)
        return rng if self.__dict__.get("_aero_override") is None else rng.without("aero")

    def range_values(self, x, u=None) -> dict:
        """The variables :attr:`validity_range` bounds, at state ``x`` and controls ``u``.

        Parameters
        ----------
        x : array_like (13,)
            Textbook state.
        u : array_like (4,) or (5,), optional
            Controls.

        Returns
        -------
        dict
            ``mach``, ``alt``, ``alpha_deg``, ``beta_deg`` (and, with ``u``, ``throttle`` and
            the surfaces in deg).
        """
        from .validity import condition_values

        return condition_values(self, x, u)

    def __repr__(self) -> str:
        variant = f", variant={self.variant!r}" if self.aero == "hifi" else ""
        return (f"F16(aero={self.aero!r}, xcg={self.xcg}, atmosphere={self.atmosphere!r}, "
                f"inertia={self.inertia!r}{variant})")
