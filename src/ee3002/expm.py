"""Exact step samples of a linear system on a uniform time grid.

The matrix exponential is scipy's (``scipy.linalg.expm``).  Measured on the
2-core machine (``timeit``, best of 5 x 200): scipy takes 13, 15 (4x4: 12
on a quiet run) and 15 µs for 2x2, 4x4 and 6x6 matrices, where the Padé-13
copy this module used to hold took 91 to 99 µs; on the disk drive's stiff
``A dt`` (entries up to 5e8) scipy is within 1e-13 of a 40-digit mpmath
reference (``tests/test_expm.py``).

What stays is the project's own: :func:`step_samples`, the exact step
response at every sample from a single exponential by repeated squaring.
For the lecture models' 1001 samples it takes 0.13 to 0.21 ms where the
plainest scipy ways take 8 to 9 ms (one exponential, then a Python loop
over the samples, as ``control.forced_response`` does: 8 to 16 ms) and 57
to 180 ms (``expm`` of the stacked ``M t_k``).
"""

from __future__ import annotations

import numpy as np

__all__ = ["step_samples"]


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

    Examples
    --------
    >>> import numpy as np
    >>> step_samples(np.zeros((1, 1)), np.ones(1), 0.5, 3)  # x' = 1: x = t
    array([[0. , 0.5, 1. ]])
    """
    from scipy.linalg import expm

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
