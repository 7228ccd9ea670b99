"""Key numbers of a step response as control engineers define them.

The steady state comes from the transfer functions (final value theorem:
the sum over the inputs of ``step * G(0)``), not from a sample, and exists
only when every pole lies left of the imaginary axis (``Re p < -eps``,
:func:`pole_tolerance`).  Rise time (10-90 %), settling time (2 %) and
overshoot are python-control's ``step_info`` on the samples with that final
value given; the peak is the sample farthest from zero, signed.  Where a
response has no steady state, :func:`key_numbers` says what it does instead:
``"grows"`` (poles at s = 0: the final rate, or acceleration, of the
output), ``"oscillates"`` (poles on the jω axis: the frequency),
``"unstable"`` (a pole in the right half plane); ``"static"`` for a gain
with no dynamics, ``"flat"`` for no step at all, ``"saturates"`` when the
output reaches a supply rail.  The page's ``explorer.js`` ports this module
(``keyNumbers``), and the tests compare the two.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

__all__ = ["key_numbers", "pole_tolerance", "modes", "step_metrics", "SETTLING_BAND", "RISE_LIMITS",
           "POLE_TOLERANCE"]

#: Settling band, as a fraction of the final value.
SETTLING_BAND = 0.02
#: Rise-time limits, as fractions of the final value.
RISE_LIMITS = (0.1, 0.9)
#: Poles closer to the imaginary axis than this fraction of the largest
#: pole's size count as on it (numerical roots of an undamped system come
#: out at Re p = ±1e-16 times their size).
POLE_TOLERANCE = 1e-9
#: Overshoot below this [%] is rounding, not overshoot.
OVERSHOOT_FLOOR = 1e-6


def pole_tolerance(poles):
    """The distance from the imaginary axis [rad/s] within which a pole is on it.

    Parameters
    ----------
    poles : sequence of complex

    Returns
    -------
    float
        ``POLE_TOLERANCE`` times the largest ``|p|`` (0 without poles).
    """
    return POLE_TOLERANCE * max((abs(complex(p)) for p in poles), default=0.0)


def _at_zero(poles, eps):
    return sum(1 for p in poles if abs(p) <= eps)


def modes(poles):
    """Each real pole's time constant, each complex pair's ωn and ζ.

    Parameters
    ----------
    poles : sequence of complex
        [rad/s].

    Returns
    -------
    list of dict
        ``{"pole": p, "tau": 1/|p|}`` for a real pole off zero (``tau``
        [s]), ``{"pole": p, "wn": |p|, "zeta": -Re p / |p|}`` for the
        upper pole of a complex pair, ``{"pole": 0j}`` for a pole at zero;
        in the order of the poles.
    """
    poles = [complex(p) for p in poles]
    eps = pole_tolerance(poles)
    result = []
    for p in poles:
        if abs(p) <= eps:
            result.append({"pole": 0j})
        elif abs(p.imag) <= eps:
            result.append({"pole": complex(p.real, 0.0), "tau": 1.0 / abs(p.real)})
        elif p.imag > 0:
            result.append({"pole": p, "wn": abs(p), "zeta": -p.real / abs(p)})
    return result


def _sorted_poles(poles):
    return sorted((complex(p) for p in poles), key=lambda p: (abs(p), p.imag))


def key_numbers(time, y, systems, steps, rails=None, stopped=None):
    """The key numbers of one output's step response.

    Parameters
    ----------
    time : array_like
        Sample times [s], uniform from 0.
    y : array_like
        The plotted response [output unit] (clipped to `rails` if any).
    systems : sequence of (str, control.TransferFunction)
        ``(input name, G)`` from each input to this output, the main input
        first.
    steps : dict
        ``{input name: step size}`` in each input's unit.
    rails : tuple of float, optional
        ``(low, high)`` the output is clipped to.
    stopped : float, optional
        Time [s] at which a nonlinear curve was stopped (the model's
        ``explorer_stop``); the samples after it are NaN.

    Returns
    -------
    dict
        ``behaviour`` (``"settles"``, ``"static"``, ``"grows"``,
        ``"oscillates"``, ``"unstable"``, ``"saturates"`` or ``"flat"``),
        ``steady_state`` (final value theorem, over every input's step;
        ``None`` when there is none), ``settled`` (bool), ``rise_time``
        [s], ``settling_time`` [s] and ``overshoot`` [%] (``step_info``
        with the steady state given; ``None`` where undefined), ``peak``
        (signed), ``peak_time`` [s], ``jump`` (the value at ``t = 0``,
        non-zero through a direct feed-through, else ``None``),
        ``dc_gain`` (of the main input; ``None`` if infinite), ``poles``
        and ``zeros`` (complex, of what is plotted, by size),
        ``final_rate`` and ``rate_order`` (a growing response's final
        ``d^n y / dt^n``, ``n = rate_order``), ``frequency`` [rad/s] (an
        undamped oscillation's), ``saturated`` (bool),
        ``saturation_time`` [s], ``stop_time`` [s] (where a nonlinear curve
        was stopped, else ``None``) and ``t_final`` [s] (the window).
    """
    import control

    time = np.asarray(time, dtype=float)
    y = np.asarray(y, dtype=float)
    main = systems[0][1]
    active = [(name, g) for name, g in systems if steps.get(name, 0.0) != 0.0]
    # each active system's poles once (python-control's poles() builds a
    # common denominator first: about 0.1 ms a call)
    of = {id(g): np.asarray(g.poles()) for _, g in (active or systems[:1])}
    poles = _sorted_poles(np.concatenate(list(of.values())))
    zeros = _sorted_poles(main.zeros())
    with warnings.catch_warnings(), np.errstate(divide="ignore", invalid="ignore"):
        warnings.simplefilter("ignore")
        dc = complex(np.squeeze(control.dcgain(main)))
    result = {"behaviour": "flat", "steady_state": None, "settled": None, "rise_time": None,
              "settling_time": None, "overshoot": None, "peak": None, "peak_time": None,
              "jump": None, "dc_gain": dc.real if math.isfinite(dc.real) and dc.imag == 0
              else None, "poles": poles, "zeros": zeros, "final_rate": None,
              "rate_order": None, "frequency": None, "saturated": False,
              "saturation_time": None, "stop_time": stopped, "t_final": float(time[-1])}
    finite = bool(np.all(np.isfinite(y)))
    if not active or (finite and not np.any(y)):
        return result
    if finite:
        k = int(np.argmax(np.abs(y)))
        result.update(peak=float(y[k]), peak_time=float(time[k]),
                      jump=float(y[0]) if y[0] != 0 else None)
    eps = pole_tolerance(poles)
    if rails is not None:
        low, high = rails
        at_rail = np.nonzero((y <= low) | (y >= high))[0]
        if at_rail.size:
            result.update(saturated=True, saturation_time=float(time[at_rail[0]]))
    if not poles:
        result.update(behaviour="static", settled=True,
                      steady_state=sum(steps[n] * float(np.real(g.dcgain())) for n, g in active))
    elif any(p.real > eps for p in poles):
        result.update(behaviour="unstable", settled=False)
    elif any(abs(p.real) <= eps < abs(p.imag) for p in poles):
        result.update(behaviour="oscillates", settled=False,
                      frequency=min(abs(p.imag) for p in poles if abs(p.real) <= eps < abs(p.imag)))
    elif _at_zero(poles, eps):
        order = max(_at_zero(of[id(g)], eps) for _, g in active)
        rate = 0.0
        for name, g in active:
            if _at_zero(of[id(g)], eps) == order:
                num, den = np.asarray(g.num[0][0], float), np.asarray(g.den[0][0], float)
                rate += steps[name] * num[-1] / den[len(den) - 1 - order]
        result.update(behaviour="grows", settled=False, final_rate=float(rate), rate_order=order)
    else:
        final = sum(steps[n] * float(np.real(g.dcgain())) for n, g in active)
        result.update(behaviour="settles", steady_state=final)
        if final != 0 and finite:
            try:
                info = control.step_info(y, time, yfinal=final,
                                         SettlingTimeThreshold=SETTLING_BAND,
                                         RiseTimeLimits=RISE_LIMITS)
            except IndexError:  # never reached 10 % inside the window
                info = {"RiseTime": math.nan, "SettlingTime": math.nan, "Overshoot": math.nan}
            settle = info["SettlingTime"]
            overshoot = info["Overshoot"]
            result.update(
                settled=math.isfinite(settle),
                rise_time=info["RiseTime"] if math.isfinite(info["RiseTime"]) else None,
                settling_time=settle if math.isfinite(settle) else None,
                overshoot=(0.0 if overshoot < OVERSHOOT_FLOOR else float(overshoot))
                if math.isfinite(overshoot) else None)
        else:
            result.update(settled=True)
    if result["saturated"]:
        low, high = rails
        ss = result["steady_state"]
        rate = result["final_rate"]
        beyond = (ss is not None and not low < ss < high) or (rate is not None and rate != 0)
        if beyond:
            rail = high if (ss if ss is not None else rate) > 0 else low
            result.update(behaviour="saturates", steady_state=rail, settled=None,
                          rise_time=None, settling_time=None, overshoot=None)
    return result


# Numbers read off the samples alone (the last sample as the final value);
# kept for code that has no model at hand; the explorers use key_numbers.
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
