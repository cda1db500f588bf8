"""Ordinary least squares with Cramer-Rao bounds, plain and corrected for coloured residuals.

For the model ``z = X theta + v`` (Morelli & Klein, Aircraft System Identification, ch. 5)::

    theta = (X'X)^-1 X'z              r = z - X theta
    s^2   = r'r / (N - n_p)           Cov = s^2 (X'X)^-1          (white residuals)

Equation-error residuals are seldom white (model-structure error, smoothed derivatives),
and the plain bounds are then too small.  With the residual autocorrelation estimate
``R(k) = (1/N) sum_i r(i) r(i+k)`` the corrected covariance is::

    Cov_c = (X'X)^-1 [ sum_i sum_j x(i) R(i-j) x(j)' ] (X'X)^-1

(computed here with FFTs, ``O(n_p N log N)``; see :func:`colored_residual_covariance`
for the lag window used by default).  ``R^2 = 1 - r'r / sum (z - mean z)^2``
and the fit error is ``s``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError

__all__ = ["LeastSquaresFit", "ordinary_least_squares", "colored_residual_covariance", "collinear_columns",
           "lagged_residual_product"]


@dataclass
class LeastSquaresFit:
    """An equation-error least-squares fit.

    Parameters
    ----------
    output : str
        The fitted quantity (``"Cm"``, ...).
    names : tuple of str
        Parameter (regressor) names, ``"bias"`` first when present.
    parameters : ndarray (n_p,)
        Estimates, per unit of each regressor.
    covariance : ndarray (n_p, n_p)
        ``s^2 (X'X)^-1``.
    covariance_colored : ndarray (n_p, n_p)
        The coloured-residual correction of the covariance.
    s2 : float
        Residual variance ``r'r / (N - n_p)``.
    r2 : float
        Coefficient of determination.
    z : ndarray (N,)
        The measured output fitted.
    y : ndarray (N,)
        The model's output ``X theta``.
    meta : dict
        What the fit was made from (regressors, aircraft constants, options), for
        :meth:`predict` and reports.
    """

    output: str
    names: tuple
    parameters: np.ndarray
    covariance: np.ndarray
    covariance_colored: np.ndarray
    s2: float
    r2: float
    z: np.ndarray
    y: np.ndarray
    meta: dict = field(default_factory=dict)

    @property
    def n(self) -> int:
        """Number of samples fitted."""
        return int(self.z.size)

    @property
    def residuals(self) -> np.ndarray:
        """``z - y``."""
        return self.z - self.y

    @property
    def fit_error(self) -> float:
        """The fit error ``s`` (units of the output)."""
        return float(np.sqrt(self.s2))

    @property
    def estimates(self) -> dict:
        """Parameter name -> estimate."""
        return dict(zip(self.names, map(float, self.parameters)))

    @property
    def std_errors(self) -> dict:
        """Parameter name -> standard error corrected for coloured residuals (the honest bound)."""
        return dict(zip(self.names, map(float, np.sqrt(np.diag(self.covariance_colored)))))

    @property
    def std_errors_white(self) -> dict:
        """Parameter name -> the plain Cramer-Rao bound ``sqrt(diag(s^2 (X'X)^-1))``."""
        return dict(zip(self.names, map(float, np.sqrt(np.diag(self.covariance)))))

    def predict(self, record=None, regressors: np.ndarray | None = None) -> np.ndarray:
        """The model's output along another record, or for a given regressor matrix.

        Parameters
        ----------
        record : TimeHistory or mapping, optional
            A flight record with the regressors' channels (needs the fit to have been
            made by :func:`~fightersim.sysid.equation_error`).
        regressors : ndarray (n, n_p), optional
            A regressor matrix with the fit's columns (bias column included).

        Returns
        -------
        ndarray (n,)
        """
        if (record is None) == (regressors is None):
            raise InputError("predict: give either a record or a regressor matrix, not both or neither")
        if regressors is None:
            builder = self.meta.get("builder")
            if builder is None:
                raise InputError("predict: this fit was made from a matrix, not a record; pass regressors=")
            regressors = builder(record)
        x = np.asarray(regressors, dtype=float)
        if x.ndim != 2 or x.shape[1] != len(self.names):
            raise InputError(f"predict: regressors must be (n, {len(self.names)}) with columns "
                             f"{', '.join(self.names)}; got shape {x.shape}")
        return x @ self.parameters

    def table(self, fmt: str = "text") -> str:
        """The estimates as a table: parameter, estimate, standard errors, percent error.

        Parameters
        ----------
        fmt : {"text", "markdown"}
            Plain aligned text or a Markdown table.

        Returns
        -------
        str
        """
        if fmt not in ("text", "markdown"):
            raise InputError(f"table: fmt={fmt!r} is not known; accepted: text, markdown")
        head = ("parameter", "estimate", "std error", "CRB (white)", "% error")
        rows = []
        se, se_w = self.std_errors, self.std_errors_white
        for name, value in self.estimates.items():
            pct = 100.0 * se[name] / abs(value) if value != 0.0 else float("inf")
            rows.append((name, f"{value:.5g}", f"{se[name]:.3g}", f"{se_w[name]:.3g}", f"{pct:.2f}"))
        foot = f"{self.output}: N = {self.n}, R^2 = {self.r2:.4f}, fit error s = {self.fit_error:.4g}"
        if fmt == "markdown":
            lines = ["| " + " | ".join(head) + " |", "|" + "|".join(["---"] + ["---:"] * 4) + "|"]
            lines += ["| " + " | ".join(r) + " |" for r in rows]
            return "\n".join(lines + ["", foot])
        widths = [max(len(r[i]) for r in rows + [head]) for i in range(len(head))]
        fmt_row = "  ".join(["{:<%d}" % widths[0]] + ["{:>%d}" % w for w in widths[1:]])
        return "\n".join([fmt_row.format(*head)] + [fmt_row.format(*r) for r in rows] + [foot])

    def __repr__(self) -> str:
        return f"LeastSquaresFit({self.output}: {', '.join(self.names)}; N={self.n}, R^2={self.r2:.4f})"


def collinear_columns(x: np.ndarray, names, rcond: float = 1e-10) -> list:
    """Groups of columns that are (nearly) linearly dependent.

    Columns are scaled to unit norm; each singular value below ``rcond`` times the
    largest gives one dependency, whose right singular vector names its columns
    (components above 10 % of its largest).

    Parameters
    ----------
    x : ndarray (N, n_p)
        Regressor matrix.
    names : sequence of str
        Column names.
    rcond : float
        Relative singular value below which columns count as dependent.

    Returns
    -------
    list of tuple of str
        One tuple per dependency; empty when the columns are independent.
    """
    norms = np.linalg.norm(x, axis=0)
    groups = [(names[i],) for i in np.flatnonzero(norms == 0.0)]
    keep = np.flatnonzero(norms > 0.0)
    if keep.size == 0:
        return groups
    xs = x[:, keep] / norms[keep]
    _, sv, vt = np.linalg.svd(xs, full_matrices=False)
    for k in np.flatnonzero(sv < rcond * sv[0]):
        v = np.abs(vt[k])
        groups.append(tuple(names[keep[i]] for i in np.flatnonzero(v > 0.1 * v.max())))
    return groups


def colored_residual_covariance(x: np.ndarray, residuals: np.ndarray, max_lag="auto") -> np.ndarray:
    """The covariance of least-squares estimates corrected for coloured residuals.

    ``(X'X)^-1 [sum_i sum_j x(i) w(i-j) R(i-j) x(j)'] (X'X)^-1`` with the biased residual
    autocorrelation ``R(k) = (1/N) sum_i r(i) r(i+k)``.  ``max_lag=None`` keeps every lag
    with ``w = 1``, Morelli & Klein's formula as printed.  Least-squares residuals sum to
    zero against every regressor, so the full sum of their sample autocorrelation is
    biased low: over 150 seeds of white and AR(1) noise (N = 1000..4000) it gave a bias
    term's bound 0.5 times, and slopes' 0.8 times, the scatter of the estimates.  The
    default ``"auto"`` keeps lags up to N/10 under Bartlett weights
    ``w(k) = 1 - |k| / (max_lag + 1)`` (Newey & West's, which keep the matrix positive
    semi-definite); it gave 0.8-1.1 times the scatter in the same trials.

    Parameters
    ----------
    x : ndarray (N, n_p)
        Regressor matrix.
    residuals : ndarray (N,)
        Least-squares residuals.
    max_lag : int, "auto" or None
        Largest lag kept, with Bartlett weights; ``"auto"`` (default) N/10; None every
        lag unweighted (Morelli & Klein's formula as printed).

    Returns
    -------
    ndarray (n_p, n_p)
    """
    x = np.asarray(x, dtype=float)
    xtx_inv = np.linalg.inv(x.T @ x)
    return xtx_inv @ lagged_residual_product(x, residuals, max_lag) @ xtx_inv


def lagged_residual_product(x, residuals, max_lag="auto") -> np.ndarray:
    """``sum_i sum_j x(i) w(i-j) R(i-j) x(j)'``, the middle of the coloured-residual covariance.

    ``R(k) = (1/N) sum_i r(i) r(i+k)`` is the residuals' biased autocorrelation and ``w`` the
    Bartlett lag window of :func:`colored_residual_covariance`; output error uses it with the
    output sensitivities in place of the regressors.

    Parameters
    ----------
    x : ndarray (N, n_p)
        Regressors (or sensitivities).
    residuals : ndarray (N,)
        Residuals.
    max_lag : int, "auto" or None
        Largest lag kept (``"auto"``: N/10), None every lag unweighted.

    Returns
    -------
    ndarray (n_p, n_p)
    """
    from scipy.signal import fftconvolve

    x = np.asarray(x, dtype=float)
    r = np.asarray(residuals, dtype=float)
    n = r.size
    nfft = 1 << int(np.ceil(np.log2(2 * n)))
    spec = np.fft.rfft(r, nfft)
    acf = np.fft.irfft(spec * np.conj(spec), nfft)[:n] / n  # R(0..N-1), biased
    if isinstance(max_lag, str) and max_lag == "auto":
        max_lag = max(1, n // 10)
    if max_lag is not None:
        if isinstance(max_lag, bool) or not isinstance(max_lag, (int, np.integer)) or max_lag < 0:
            raise InputError(f"colored_residual_covariance: max_lag={max_lag!r} is invalid; 'auto', None or an "
                             f"integer >= 0 is accepted")
        # Bartlett (triangular) weights keep the estimate positive semi-definite (Newey & West)
        acf = acf * np.clip(1.0 - np.arange(n) / (int(max_lag) + 1.0), 0.0, None)
    kernel = np.concatenate([acf[:0:-1], acf])  # R(-(N-1)..N-1)
    rx = fftconvolve(kernel[:, None], x, axes=0)[n - 1:2 * n - 1]  # (R X)(i) = sum_j R(i-j) x(j)
    middle = x.T @ rx
    return 0.5 * (middle + middle.T)


def ordinary_least_squares(x, z, names, output: str = "z", max_lag="auto",
                           rcond: float = 1e-10) -> LeastSquaresFit:
    """Least-squares estimates of ``z = X theta`` with their Cramer-Rao bounds.

    Parameters
    ----------
    x : array_like (N, n_p)
        Regressor matrix (include a column of ones for a bias term).
    z : array_like (N,)
        Measured output.
    names : sequence of str
        One name per column of ``x``.
    output : str
        Name of the output, for tables and messages.
    max_lag : int, "auto" or None
        Lags kept in the coloured-residual correction (see
        :func:`colored_residual_covariance`).
    rcond : float
        Columns whose scaled singular values fall below ``rcond`` times the largest are
        reported as collinear.

    Returns
    -------
    LeastSquaresFit
    """
    where = f"least squares for {output}"
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    names = tuple(names)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2 or z.ndim != 1:
        raise InputError(f"{where}: x must be (N, n_p) and z (N,), got shapes {x.shape} and {z.shape}")
    if x.shape[0] != z.size:
        raise InputError(f"{where}: the regressors have {x.shape[0]} samples and {output} has {z.size}; "
                         f"records of one length are accepted")
    if len(names) != x.shape[1]:
        raise InputError(f"{where}: {len(names)} names for {x.shape[1]} regressor columns")
    n, n_p = x.shape
    if n <= n_p:
        raise InputError(f"{where}: {n} samples for {n_p} parameters ({', '.join(names)}); more samples than "
                         f"parameters are needed (N > n_p)")
    for arr, label in ((z, output),) + tuple((x[:, i], names[i]) for i in range(n_p)):
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            raise InputError(f"{where}: {label!r} is non-finite at sample {bad[0]}; finite data are accepted")
    groups = collinear_columns(x, names, rcond)
    if groups:
        raise InputError(f"{where}: the regressor matrix is singular; collinear regressors: "
                         + "; ".join("{" + ", ".join(g) + "}" for g in groups)
                         + ". Drop one of each group or excite them independently")
    theta, *_ = np.linalg.lstsq(x, z, rcond=None)
    y = x @ theta
    r = z - y
    s2 = float(r @ r) / (n - n_p)
    cov = s2 * np.linalg.inv(x.T @ x)
    cov_c = colored_residual_covariance(x, r, max_lag)
    ss = float(np.sum((z - z.mean()) ** 2))
    r2 = 1.0 - float(r @ r) / ss if ss > 0.0 else float("nan")
    return LeastSquaresFit(output=output, names=names, parameters=theta, covariance=cov, covariance_colored=cov_c,
                           s2=s2, r2=r2, z=z, y=y)
