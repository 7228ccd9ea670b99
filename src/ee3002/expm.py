"""Exact sampling of linear systems: matrix exponential and step samples.

``scipy.linalg.expm`` spends milliseconds on bookkeeping for the 2x2 to 6x6
matrices of the lecture models; a slider move cannot afford that.  This
module holds a compact scaling-and-squaring Padé-13 exponential (Higham,
SIAM J. Matrix Anal. Appl. 26(4), 2005, the algorithm behind scipy's) and the
exact step response of a state-space model on a uniform grid, vectorised by
repeated squaring instead of a Python loop over samples.
"""

from __future__ import annotations

import numpy as np

__all__ = ["expm", "step_samples"]

# Padé-13 coefficients b_0 .. b_13 (Higham 2005, table 10.4).
_B13 = np.array([
    64764752532480000.0, 32382376266240000.0, 7771770303897600.0, 1187353796428800.0,
    129060195264000.0, 10559470521600.0, 670442572800.0, 33522128640.0, 1323241920.0,
    40840800.0, 960960.0, 16380.0, 182.0, 1.0])
# Largest 1-norm for which Padé-13 is accurate to double precision.
_THETA13 = 5.371920351148152


def expm(a):
    """Matrix exponential by scaling and squaring with a Padé-13 approximant.

    Parameters
    ----------
    a : numpy.ndarray
        Square matrix (float), e.g. ``A dt`` with ``dt`` in seconds and
        ``A`` in 1/s.

    Returns
    -------
    numpy.ndarray
        ``exp(a)``, accurate to about 1e-15 relative to ``scipy.linalg.expm``
        for well-conditioned problems.

    Examples
    --------
    >>> import numpy as np
    >>> float(expm(np.array([[0.0, 1.0], [0.0, 0.0]]))[0, 1])
    1.0
    """
    a = np.asarray(a, dtype=float)
    n = a.shape[0]
    if n == 0:
        return a.copy()
    if not np.all(np.isfinite(a)):
        raise ValueError("matrix exponential of a matrix with non-finite entries")
    # Balance by exact powers of two, exp(A) = T exp(T^-1 A T) T^-1: the
    # lecture's matrices mix entries of 1 and 1e9 (the disk drive's tiny
    # inertias), which costs the unbalanced approximant 1e-7 of accuracy.
    a, scale = _balance(a)
    norm = np.max(np.sum(np.abs(a), axis=0))
    squarings = max(0, int(np.ceil(np.log2(norm / _THETA13)))) if norm > _THETA13 else 0
    a = a / 2.0**squarings
    eye = np.eye(n)
    a2 = a @ a
    a4 = a2 @ a2
    a6 = a4 @ a2
    b = _B13
    u = a @ (a6 @ (b[13] * a6 + b[11] * a4 + b[9] * a2)
             + b[7] * a6 + b[5] * a4 + b[3] * a2 + b[1] * eye)
    v = a6 @ (b[12] * a6 + b[10] * a4 + b[8] * a2) + b[6] * a6 + b[4] * a4 + b[2] * a2 \
        + b[0] * eye
    result = np.linalg.solve(v - u, v + u)
    for _ in range(squarings):
        result = result @ result
    return result * scale[:, None] / scale[None, :]


def _balance(a):
    """``(T^-1 A T, diag(T))`` with ``T`` a diagonal of powers of two."""
    from scipy.linalg import matrix_balance

    balanced, scaling = matrix_balance(a, permute=False, separate=True)
    return balanced, scaling[0]


def step_samples(a, b, dt, n_points):
    """States of ``x' = A x + B`` from rest, sampled every `dt`, exactly.

    The step input is constant between samples, so with the augmented
    matrix ``M = exp([[A, B], [0, 0]] dt)`` the state at sample ``k`` is
    the top-right column of ``M^k``; the powers are built by doubling
    (``log2(n_points)`` batched matrix products) rather than a Python loop.

    Parameters
    ----------
    a : numpy.ndarray
        ``(n, n)`` state matrix [1/s].
    b : numpy.ndarray
        ``(n,)`` input column, for a unit step.
    dt : float
        Sample interval [s].
    n_points : int
        Number of samples, the first at ``t = 0``.

    Returns
    -------
    numpy.ndarray
        ``(n, n_points)`` states for a unit step.
    """
    n = a.shape[0]
    augmented = np.zeros((n + 1, n + 1))
    augmented[:n, :n] = a
    augmented[:n, n] = np.ravel(b)
    step = expm(augmented * dt)
    powers = np.empty((n_points, n + 1, n + 1))
    powers[0] = np.eye(n + 1)
    filled, power = 1, step
    while filled < n_points:
        take = min(filled, n_points - filled)
        np.matmul(powers[:take], power, out=powers[filled:filled + take])
        filled += take
        power = power @ power
    return powers[:, :n, n].T.copy()
