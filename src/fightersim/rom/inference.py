"""Operator inference: the modal ODE's operators by regularized least squares.

The opinf package is not installable here, so the least squares is written out: with the
feature matrix ``D`` (one row of :func:`fightersim.rom.features.features` per sample) and the
targets ``Y`` (the next step's amplitudes in discrete time, their time derivatives in
continuous time), the operators ``O`` solve

    min_O  || D O^T - Y ||^2  +  sum_blocks  lambda_block^2 || O_block ||^2

(Tikhonov, one weight per feature block).  Columns are scaled to unit RMS before the solve,
so a weight means the same for every block whatever the units; ``O`` is returned for the
unscaled features.  The weights are chosen on held-out data by :func:`search`, never on the
training residual (which always prefers the smallest weight).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError

__all__ = ["Problem", "GROUPS", "block_weights", "rollout", "search"]

#: the regularization groups the search tunes: the linear terms, the quadratic terms of the
#: operational variables, and the nonlinear terms of the state (a a, a eta), which alone can
#: make the model unstable and so want a weight of their own
GROUPS = {"const": "linear", "eta": "linear", "eta_rate": "linear", "a": "linear",
          "eta2": "input2", "eta_rate2": "input2", "a2": "state2", "a_eta": "state2"}
#: a weight given for ``"quadratic"`` applies to both nonlinear groups
ALIASES = {"input2": "quadratic", "state2": "quadratic"}


def block_weights(blocks, regularization: dict) -> np.ndarray:
    """The Tikhonov weight of every feature column.

    Parameters
    ----------
    blocks : list of (str, int, int)
        :func:`fightersim.rom.features.feature_blocks`.
    regularization : dict
        Weight per block name, or per group (``"linear"``, ``"quadratic"``); a block's own
        entry wins.

    Returns
    -------
    ndarray (n_features,)
    """
    n = blocks[-1][2]
    w = np.zeros(n)
    for name, a, b in blocks:
        if name in regularization:
            w[a:b] = regularization[name]
        elif GROUPS[name] in regularization:
            w[a:b] = regularization[GROUPS[name]]
        elif ALIASES.get(GROUPS[name]) in regularization:
            w[a:b] = regularization[ALIASES[GROUPS[name]]]
        else:
            raise InputError(f"regularization has no weight for block {name!r} (or its group "
                             f"{GROUPS[name]!r}); given: {sorted(regularization)}")
    if np.any(~np.isfinite(w)) or np.any(w < 0):
        raise InputError(f"regularization weights must be finite and >= 0, got {regularization}")
    return w


@dataclass
class Problem:
    """Normal equations of one least-squares fit, formed once for many weights.

    Parameters
    ----------
    D : ndarray (samples, n_features)
        Features.
    Y : ndarray (samples, n_modes)
        Targets.
    blocks : list of (str, int, int)
        The feature blocks.
    """

    D: np.ndarray
    Y: np.ndarray
    blocks: list

    def __post_init__(self):
        if self.D.shape[0] != self.Y.shape[0]:
            raise InputError(f"features have {self.D.shape[0]} samples, targets {self.Y.shape[0]}")
        rms = np.sqrt(np.mean(self.D ** 2, axis=0))
        self.col_scale = np.where(rms > 0, rms, 1.0)
        Ds = self.D / self.col_scale
        self.G = Ds.T @ Ds
        self.H = Ds.T @ self.Y
        self.n = self.D.shape[0]

    def solve(self, regularization: dict) -> np.ndarray:
        """Operators ``O`` (n_modes, n_features) for the weights given.

        Parameters
        ----------
        regularization : dict
            See :func:`block_weights`; weights are relative (``lambda^2 = weight * samples``).

        Returns
        -------
        ndarray (n_modes, n_features)
        """
        w = block_weights(self.blocks, regularization) * self.n
        A = self.G + np.diag(w)
        try:
            Os = np.linalg.solve(A, self.H)
        except np.linalg.LinAlgError:
            Os = np.linalg.lstsq(A, self.H, rcond=None)[0]
        return np.ascontiguousarray((Os / self.col_scale[:, None]).T)

    def residual(self, O: np.ndarray) -> float:
        """RMS of ``D O^T - Y``.

        Parameters
        ----------
        O : ndarray (n_modes, n_features)
        """
        return float(np.sqrt(np.mean((self.D @ O.T - self.Y) ** 2)))


def rollout(step, a0: np.ndarray, n: int, bound: float) -> np.ndarray | None:
    """Iterate ``a_{k+1} = step(k, a_k)`` for ``n`` steps; None when ``|a|`` passes ``bound``.

    Parameters
    ----------
    step : callable (int, ndarray) -> ndarray
        One step from step index k.
    a0 : ndarray (r,)
        Start.
    n : int
        Steps.
    bound : float
        Largest amplitude taken as still bounded.

    Returns
    -------
    ndarray (n + 1, r) or None
    """
    out = np.empty((n + 1, a0.size))
    out[0] = a0
    a = a0
    for k in range(n):
        a = step(k, a)
        if not np.all(np.abs(a) < bound):
            return None
        out[k + 1] = a
    return out


#: where the search starts: light on the linear and input terms, heavy on the state's nonlinear
#: terms (a start with them light diverges for every single change at 28 modes)
START = {"linear": 1e-6, "input2": 1e-8, "state2": 1e-1}


def search(problem: Problem, evaluate, grid=tuple(10.0 ** np.arange(-10, 1)), sweeps: int = 2,
           start: dict | None = None) -> list:
    """Held-out errors of regularization weights, best first (coordinate search over the groups).

    Starting from ``start`` (or, when its model diverges on the held-out data, from the best
    single weight for all groups), each sweep tries every value of ``grid`` for one group at a
    time with the others held at their best so far.

    Parameters
    ----------
    problem : Problem
        The fit.
    evaluate : callable (O) -> float
        Held-out error of operators (inf when the rollout diverges).
    grid : sequence of float
        Relative weights tried for each group.
    sweeps : int
        Passes over the groups.
    start : dict, optional
        Initial weight of every group (default :data:`START`).

    Returns
    -------
    list of (float, dict)
        ``(held-out error, regularization)`` of every pair tried, sorted by error.
    """
    groups = list(dict.fromkeys(GROUPS[name] for name, _, _ in problem.blocks))
    tried: dict = {}

    def run(reg):
        key = tuple(float(reg[g]) for g in groups)
        if key not in tried:
            tried[key] = (evaluate(problem.solve(reg)), dict(reg))
        return tried[key][0]

    start = START if start is None else start
    best = {g: float(start[g]) for g in groups}
    best_err = run(best)
    if not np.isfinite(best_err):
        # a start that diverges gives coordinate steps nothing to compare: scan the same weight
        # for every group first
        for value in grid:
            trial = {g: float(value) for g in groups}
            e = run(trial)
            if e < best_err:
                best, best_err = trial, e
    for _ in range(int(sweeps)):
        for g in groups:
            for value in grid:
                trial = {**best, g: float(value)}
                e = run(trial)
                if e < best_err:
                    best, best_err = trial, e
    return sorted(tried.values(), key=lambda e: e[0])
