"""Exact step samples of a linear system on a uniform time grid.

The matrix exponential is scipy's (``scipy.linalg.expm``), faster than the
scaling-and-squaring Padé-13 copy this module used to hold: ``timeit``, best
of 5 x 200, on 2x2, 4x4 and 6x6 random matrices, scipy 13, 56 and 15 µs
against 91, 92 and 99 µs (2-core machine at load average 5; at 16: 38, 93,
12 against 237, 164, 84 µs; quiet, per issue 13: 9.5, 11.9, 13.8 against
50, 55, 56 µs).  On the disk drive's stiff ``A dt`` (entries 2e-6 to 2.2e4)
scipy is within 1e-11 of a 40-digit mpmath reference
(``test_expm_matches_a_40_digit_reference`` in ``tests/test_simulation.py``).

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
