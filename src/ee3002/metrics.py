"""Key numbers of a sampled step response: steady state, rise, settling, overshoot.

The numbers are read off the samples alone (no poles, no interpolation), so
the in-page explorer computes exactly the same numbers in JavaScript.  A
response counts as *settled* when its last tenth stays within the 2 % band
around its final sample; integrating or undamped responses are reported as
not settled, and their rise/settling/overshoot are ``None``.  Every
response starts from rest at zero (the models' signals are deviations from
equilibrium), so changes are measured from 0, not from the first sample: a
direct feed-through (the bridged tee) jumps at ``t = 0``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["step_metrics", "SETTLING_BAND", "RISE_LIMITS"]

#: Settling band, as a fraction of the total change.
SETTLING_BAND = 0.02
#: Rise-time limits, as fractions of the total change.
RISE_LIMITS = (0.1, 0.9)


def step_metrics(time, y):
    """Key numbers of a step response, from its samples.

    Parameters
    ----------
    time : array_like
        Sample times [s], increasing.
    y : array_like
        Response samples, in the output's unit, from rest at zero.

    Returns
    -------
    dict
        ``final`` (last sample), ``peak`` (the sample farthest from
        zero, signed), ``settled`` (bool); when settled, also
        ``rise_time`` [s] (10 % to 90 % of the change), ``settling_time``
        [s] (last entry into the 2 % band) and ``overshoot`` [%]; else
        those three are ``None``.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 10, 1001)
    >>> m = step_metrics(t, 1 - np.exp(-t))
    >>> m["settled"], round(m["rise_time"], 2), round(m["settling_time"], 2)
    (True, 2.2, 3.92)
    """
    time = np.asarray(time, dtype=float)
    y = np.asarray(y, dtype=float)
    yf = y[-1]
    change = yf
    k_peak = int(np.argmax(np.abs(y)))
    result = {"final": float(yf), "peak": float(y[k_peak]), "settled": False,
              "rise_time": None, "settling_time": None, "overshoot": None}
    if change == 0 or not np.all(np.isfinite(y)):
        return result
    band = SETTLING_BAND * abs(change)
    tail = y[len(y) - max(2, len(y) // 10):]
    if np.max(np.abs(tail - yf)) > band:
        return result
    fraction = y / change
    low = int(np.argmax(fraction >= RISE_LIMITS[0]))
    high = int(np.argmax(fraction >= RISE_LIMITS[1]))
    outside = np.nonzero(np.abs(y - yf) > band)[0]
    k_settle = 0 if outside.size == 0 else min(int(outside[-1]) + 1, len(y) - 1)
    result.update(
        settled=True,
        rise_time=float(time[high] - time[low]),
        settling_time=float(time[k_settle] - time[0]),
        overshoot=float(max(0.0, np.max(fraction) - 1.0) * 100.0),
    )
    return result
