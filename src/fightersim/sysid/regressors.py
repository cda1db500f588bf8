"""Regressor columns of an equation-error model, built from a flight record's channels.

A regressor is named by a channel of the record (in that channel's units: ``alpha`` per
rad, ``alpha_deg`` per deg), by a nondimensional rate ``p_hat = p b / (2 vt)``,
``q_hat = q cbar / (2 vt)``, ``r_hat = r b / (2 vt)``, or by a product of those with
``*`` and integer powers with ``^`` (``"alpha^2"``, ``"alpha*elevator_deg"``), the usual
candidates of a stepwise search.  The bias column is named ``"bias"``.
"""

from __future__ import annotations

import re

import numpy as np

from ..errors import InputError
from .records import channel

__all__ = ["regressor_matrix", "regressor_column", "source_channels", "NONDIMENSIONAL_RATES", "BIAS"]

#: name -> (rate channel, reference length attribute of AircraftConstants)
NONDIMENSIONAL_RATES = {"p_hat": ("p", "span"), "q_hat": ("q", "chord"), "r_hat": ("r", "span")}
BIAS = "bias"
_POWER = re.compile(r"^(.+)\^(\d+)$")


def regressor_column(record, name: str, constants=None, where: str = "regressor") -> np.ndarray:
    """One regressor's values along the record.

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight record.
    name : str
        A channel, ``p_hat``/``q_hat``/``r_hat``, a product ``"a*b"`` or a power ``"a^2"``.
    constants : AircraftConstants, optional
        Needed by the nondimensional rates (span, chord).
    where : str
        Prefix of the error message.

    Returns
    -------
    ndarray (n,)
    """
    if not isinstance(name, str) or not name.strip():
        raise InputError(f"{where}: regressor {name!r} is invalid; a channel name, p_hat, q_hat, r_hat, a product "
                         f"'a*b' or a power 'a^2' is accepted")
    name = name.strip()
    if "*" in name:
        out = np.ones(1)
        for factor in name.split("*"):
            out = out * regressor_column(record, factor, constants, where)
        return out
    m = _POWER.match(name)
    if m:
        return regressor_column(record, m.group(1), constants, where) ** int(m.group(2))
    if name in NONDIMENSIONAL_RATES:
        rate, length = NONDIMENSIONAL_RATES[name]
        if constants is None:
            raise InputError(f"{where}: regressor {name!r} needs the aircraft's span and chord; pass aircraft=")
        vt = channel(record, "vt", where)
        return channel(record, rate, where) * getattr(constants, length) / (2.0 * vt)
    return channel(record, name, where)


def source_channels(regressors) -> tuple:
    """The record channels a list of regressors reads (``q_hat`` reads ``q`` and ``vt``).

    Parameters
    ----------
    regressors : sequence of str
        Regressor names (see :func:`regressor_column`).

    Returns
    -------
    tuple of str
    """
    out = []
    for name in ([regressors] if isinstance(regressors, str) else regressors):
        for factor in str(name).split("*"):
            m = _POWER.match(factor.strip())
            base = m.group(1) if m else factor.strip()
            base = (NONDIMENSIONAL_RATES[base][0], "vt") if base in NONDIMENSIONAL_RATES else (base,)
            out += [b for b in base if b not in out]
    return tuple(out)


def regressor_matrix(record, regressors, constants=None, bias: bool = True, where: str = "regressor") -> tuple:
    """The regressor matrix X of a model, columns in the order named (bias first).

    Parameters
    ----------
    record : TimeHistory or mapping
        The flight record.
    regressors : sequence of str
        Regressor names (see :func:`regressor_column`).
    constants : AircraftConstants, optional
        Needed by the nondimensional rates.
    bias : bool
        Include a column of ones named ``"bias"`` first.
    where : str
        Prefix of the error message.

    Returns
    -------
    tuple
        ``(X, names)``: ndarray (n, n_p) and the column names.
    """
    if isinstance(regressors, str):
        raise InputError(f"{where}: regressors must be a list of names, got the string {regressors!r}; "
                         f"e.g. ['alpha', 'q_hat', 'elevator_deg']")
    names = [str(r).strip() if isinstance(r, str) else r for r in regressors]
    seen = set()
    for n in names:
        if n in seen or n == BIAS:
            raise InputError(f"{where}: regressor {n!r} is given twice (the bias term is always named 'bias' "
                             f"and added with bias=True)")
        seen.add(n)
    cols = [regressor_column(record, n, constants, where) for n in names]
    if bias:
        n_samples = cols[0].size if cols else channel(record, "t", where).size
        cols.insert(0, np.ones(n_samples))
        names.insert(0, BIAS)
    if not cols:
        raise InputError(f"{where}: the model has no regressor and no bias; name at least one")
    sizes = {c.size for c in cols}
    if len(sizes) > 1:
        raise InputError(f"{where}: regressors of different lengths: "
                         + ", ".join(f"{n} ({c.size})" for n, c in zip(names, cols)))
    return np.column_stack(cols), tuple(names)
