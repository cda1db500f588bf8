"""The restart of a virtual flight test: the real trim with the flow solver's settled state.

Every maneuver of a study starts from one :class:`Restart`: the trimmed state and controls
(the flight control system is built in equilibrium there, ``F16FLCS(trim=restart.trim)``)
and a deep copy of the flow solver's state (wake, circulations, separation states, the
grids' kinematics) that :meth:`Restart.apply` restores into the solver before each flight,
so that two flights from the same restart are bit-identical.  :meth:`Restart.save` writes it
with :mod:`pickle` (numpy arrays and numbers only; load only restarts you wrote yourself).
"""

from __future__ import annotations

import copy
import pickle
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import DataError, InputError

__all__ = ["Restart", "verify_restart"]

_MAGIC = "fightersim-vft-restart-1"


@dataclass
class Restart:
    """A real trim and the flow state settled there.

    Attributes
    ----------
    trim : RealTrim
        The trim (state, controls with the flap, the FLCS's inputs).
    flow_state : dict
        ``FlowSolverAero.save_state()`` at the trim.
    description : str
        What was trimmed (mesh, condition).
    """

    trim: object
    flow_state: dict
    description: str = ""

    @property
    def x(self) -> np.ndarray:
        """Textbook state at the trim."""
        return self.trim.x

    @property
    def u(self) -> np.ndarray:
        """Controls at the trim (throttle, surfaces, flap)."""
        return self.trim.u

    def apply(self, aero) -> None:
        """Put the flow solver of ``aero`` back to the restart (a deep copy; the restart is kept).

        Parameters
        ----------
        aero : FlowSolverAero
            The callback whose solver flew the trim.
        """
        aero.restore_state(self.flow_state)

    def save(self, path) -> Path:
        """Write the restart (pickle).

        Parameters
        ----------
        path : str or Path
            The file.

        Returns
        -------
        Path
        """
        path = Path(path)
        try:
            with path.open("wb") as fh:
                pickle.dump({"magic": _MAGIC, "trim": self.trim, "flow_state": self.flow_state,
                             "description": self.description}, fh, protocol=pickle.HIGHEST_PROTOCOL)
        except OSError as exc:
            raise InputError(f"{path}: cannot write the restart ({exc.strerror})") from None
        return path

    @classmethod
    def load(cls, path) -> Restart:
        """Read a restart written by :meth:`save`.

        Parameters
        ----------
        path : str or Path
            The file.

        Returns
        -------
        Restart
        """
        path = Path(path)
        try:
            with path.open("rb") as fh:
                d = pickle.load(fh)
        except OSError as exc:
            raise DataError(f"{path}: cannot read the restart ({exc.strerror})") from None
        except (pickle.UnpicklingError, EOFError, AttributeError, ImportError) as exc:
            raise DataError(f"{path}: not a virtual-flight-test restart ({exc})") from None
        if not isinstance(d, dict) or d.get("magic") != _MAGIC:
            raise DataError(f"{path}: not a virtual-flight-test restart (header {_MAGIC!r} missing)")
        return cls(trim=d["trim"], flow_state=copy.deepcopy(d["flow_state"]), description=d.get("description", ""))

    def __repr__(self) -> str:
        x, u = self.trim.x, self.trim.u
        return (f"Restart(alpha {np.degrees(x[1]):.4f} deg, throttle {u[0]:.4f}, elevator {u[1]:.4f} deg, "
                f"lef {u[4]:.3f} deg; {self.description})")


def verify_restart(aircraft, restart, aero, t_final: float = 1.0, controller=None) -> dict:
    """Fly the restart hands off (the paper's check that no rates build up).

    Parameters
    ----------
    aircraft : F16
        The aircraft.
    restart : Restart
        The restart (restored into ``aero`` first).
    aero : FlowSolverAero
        The flow solver as aerodynamics.
    t_final : float
        Duration (s).
    controller : object, optional
        The flight control system (default ``F16FLCS(trim=restart.trim)``).

    Returns
    -------
    dict
        ``max_rate`` (rad/s), ``max_dalpha_deg``, ``max_dnz`` (g), ``max_dvt`` (ft/s) over the
        flight, and the history as ``th``.
    """
    from .flights import fly_restart

    th = fly_restart(aircraft, restart, aero, inputs={}, t_final=t_final, controller=controller)
    rates = np.abs(np.column_stack([th["p"], th["q"], th["r"]]))

    def drift(ch):
        return float(np.max(np.abs(th[ch] - th[ch][0])))

    return {"max_rate": float(rates.max()), "max_dalpha_deg": drift("alpha_deg"), "max_dnz": drift("nz"),
            "max_dvt": drift("vt"), "th": th}
