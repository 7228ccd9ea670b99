"""Numbers for captions and sentences, computed and glued into the page.

A caption that says "settles in 78 s" goes stale when a default changes;
:func:`numbers` computes what pages quote (poles, DC gain, final value,
peak, overshoot, rise and settling time, time constant, natural frequency
and damping) from python-control (``poles``, ``dcgain``, ``step_info``,
``damp``) on the model's exact step response, formats each with its unit
(SI prefixes: ``12.5 ms``, ``1.45 MΩ``) and glues it with myst-nb's
``glue`` under ``<prefix>_<key>``, so the book writes
``{glue:text}`car_settling_time``` and the number is always the
computation's.  Each number is the explorer's (:func:`ee3002.metrics.key_numbers`,
:func:`ee3002.metrics.modes`) and each format too
(:func:`ee3002.explorer_description.engineering` and ``plain``): the page's
sentence, its explorer's readout and its caption cannot disagree.  The same numbers are returned, and display as a small
table, so the notebook still reads in JupyterLab, where glue roles are not
rendered.

>>> import ee3002
>>> from ee3002 import glue
>>> n = glue.numbers("car", ee3002.model("cruise_control"), glue=False)
>>> n["time_constant"].text, n["final"].text, n["settling_time"].text
('20 s', '10 m/s', '78.2 s')
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

__all__ = ["Quantity", "Numbers", "numbers", "number", "si", "text", "ratio", "poles",
           "SETTLING_BAND"]

from ee3002.metrics import SETTLING_BAND  # noqa: E402  (2 % of the final value)

#: Units that take an SI prefix (``12.5 ms``); others print as plain numbers.
_PREFIXED = {"s", "V", "A", "N", "N·m", "Ω", "F", "H", "Hz", "m", "W", "rad"}
_PREFIXES = [(1e-12, "p"), (1e-9, "n"), (1e-6, "µ"), (1e-3, "m"), (1.0, ""), (1e3, "k"),
             (1e6, "M"), (1e9, "G")]



def number(x, digits=3):
    """A plain number as the explorer prints it: 3 significant digits, a
    typographic minus, ``·10ⁿ`` outside 0.001 to 99 999
    (:func:`ee3002.explorer_description.plain`).

    Parameters
    ----------
    x : float
    digits : int, optional
        Significant digits; only 3 is supported (the explorer's).

    Returns
    -------
    str

    Raises
    ------
    ValueError
        For `digits` other than 3.

    Examples
    --------
    >>> number(-0.05), number(25092.08), number(1.45e6), number(0.0), number(float("inf"))
    ('−0.05', '25100', '1.45·10⁶', '0', '∞')
    """
    from ee3002.explorer_description import plain

    if digits != 3:
        raise ValueError(f"digits = {digits!r}: number() prints 3 significant digits, "
                         "as the explorer does; use si(value, unit, digits) for others")
    x = float(x)
    if math.isinf(x):
        return "−∞" if x < 0 else "∞"
    if math.isnan(x):
        return "undefined"
    return plain(x)


def si(value, unit, digits=3):
    """A value with its unit, SI-prefixed as the explorer prints it
    (:func:`ee3002.explorer_description.engineering`).

    Parameters
    ----------
    value : float
        In `unit`.
    unit : str
        E.g. ``"s"``, ``"N·m"``, ``"rad/s"``; empty for a pure number.
    digits : int, optional
        Significant digits (at least 1).

    Returns
    -------
    str

    Raises
    ------
    ValueError
        For `digits` below 1.

    Examples
    --------
    >>> si(0.0125, "s"), si(1e-3, "N·m"), si(4.7e-10, "F"), si(3.0, "rad/s"), si(12, "")
    ('12.5 ms', '1 mN·m', '470 pF', '3 rad/s', '12')
    """
    from ee3002.explorer_description import engineering

    if not (isinstance(digits, int) and digits >= 1):
        raise ValueError(f"digits = {digits!r} must be an integer >= 1 (significant digits)")
    return engineering(value, unit, digits)


def _check_name(name, example, parameter="name"):
    """A glue name must be a Python identifier: else a ValueError naming
    `parameter`, its value and an `example`."""
    if not (isinstance(name, str) and name.isidentifier()):
        raise ValueError(f"{parameter} = {name!r} must be a Python identifier, e.g. '{example}'")


def _glue(name, text):
    """Glue `text` under `name` (not displayed), its spaces non-breaking:
    a sentence never breaks a number from its unit ("5" at a line's end,
    "%" on the next) or "25 000" in two."""
    from myst_nb import glue as myst_glue

    myst_glue(name, text.replace(" ", "\u00a0"), display=False)


def text(name, value, unit="", digits=3, glue=True, prefix=True):
    """Format one computed value, glue it under `name` and return the text.

    For a caption's or a sentence's number that :func:`numbers` does not
    compute (a value read off a simulation, a formula's result).

    Parameters
    ----------
    name : str
        Glue name, a Python identifier, e.g. ``"pend_period"``.
    value : float
        In `unit`.
    unit : str, optional
        As for :func:`si`.
    digits : int, optional
        Significant digits.
    glue : bool, optional
        ``False`` only formats (outside a notebook, in tests).
    prefix : bool, optional
        ``False`` keeps the unit as it is, without an SI prefix (``0.204
        rad``, not ``204 mrad``), as a sentence that compares angles in
        radians reads best.  An angle in degrees (unit ``"°"``) takes no
        space: ``45°``.

    Returns
    -------
    str
        ``si(value, unit, digits)``, also glued (not displayed).

    Raises
    ------
    ValueError
        For a `name` that is not an identifier.

    Examples
    --------
    >>> text("pend_period", 2.006, "s", glue=False)
    '2.01 s'
    >>> text("pend_swing", 0.2039, "rad", glue=False, prefix=False), text("a", 44.7, "°", 2, False)
    ('0.204 rad', '45°')
    >>> text("notch", 503.3, "Hz", digits=1, glue=False), text("tau", 6.875e-7, "s", 1, False)
    ('500 Hz', '700 ns')
    """
    _check_name(name, "pend_period")
    value = float(value)
    if math.isfinite(value) and value != 0:
        # round first: the explorer's format keeps every digit left of the
        # point (687.5 ns at 1 digit would print "688 ns", not "700 ns")
        value = float(f"{value:.{digits - 1}e}")
    if unit == "°":
        result = si(value, "", digits) + "°"
    elif not prefix:
        result = si(value, "", digits) + (f" {unit}" if unit else "")
    else:
        result = si(value, unit, digits)
    if glue:
        _glue(name, result)
    return result


def ratio(name, value, digits=2, glue=True):
    """A large ratio as a sentence writes it, rounded and grouped in
    thousands ("some 25 000 times faster"), glued under `name`.

    Parameters
    ----------
    name : str
        Glue name, a Python identifier.
    value : float
        A positive ratio.
    digits : int, optional
        Significant digits.
    glue : bool, optional
        ``False`` only formats.

    Returns
    -------
    str

    Raises
    ------
    ValueError
        For a `name` that is not an identifier or a `value` that is not positive.

    Examples
    --------
    >>> ratio("r", 24560.2, glue=False), ratio("r", 16.9, glue=False), ratio("r", 9.2, glue=False)
    ('25 000', '17', '9.2')
    """
    _check_name(name, "pole_ratio")
    value = float(value)
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"value = {value!r} must be a positive ratio")
    rounded = round(value, digits - 1 - math.floor(math.log10(value)))
    result = (f"{rounded:,.0f}".replace(",", " ") if rounded >= 10 ** (digits - 1)
              else f"{rounded:g}")
    if glue:
        _glue(name, result)
    return result


def poles(name, points, unit="1/s", glue=True):
    """Format poles (or zeros) as the explorer writes them, glue the text under `name`.

    Parameters
    ----------
    name : str
        Glue name, a Python identifier, e.g. ``"qcar_bounce"``.
    points : sequence of complex
        Poles or zeros [`unit`]; a conjugate pair prints once, ``a ± bj``.
    unit : str, optional
        Default ``"1/s"``.
    glue : bool, optional
        ``False`` only formats.

    Returns
    -------
    str
        E.g. ``"−2.12 ± 7.61j 1/s"``; ``"none"`` without points.

    Raises
    ------
    ValueError
        For a `name` that is not an identifier.

    Examples
    --------
    >>> poles("p", [-2.12 + 7.61j, -2.12 - 7.61j, -59.2], glue=False)
    '−2.12 ± 7.61j, −59.2 1/s'
    """
    _check_name(name, "qcar_bounce")
    result = _pole_text(np.asarray(points, dtype=complex), unit)
    if glue:
        _glue(name, result)
    return result


class Quantity(NamedTuple):
    """A computed number: its value, unit and text for the page."""

    value: object
    unit: str
    text: str


class Numbers(dict):
    """``{key: Quantity}`` that a notebook shows as a table (JupyterLab)."""

    prefix = ""

    def _repr_markdown_(self):
        rows = [f"| `{self.prefix}_{k}` | {q.text} |" for k, q in self.items()]
        return "| glued name | value |\n|---|---|\n" + "\n".join(rows)

    def text(self, key):
        """The formatted text of one number."""
        return self[key].text


def _pole_text(poles, unit="1/s"):
    """The upper poles as the explorer writes them (``"−2.12 ± 7.61j"``),
    a repeated one with its multiplicity."""
    from ee3002.explorer_description import plain
    from ee3002.plots import _groups

    parts = []
    for p, n in _groups(poles):
        if p.imag < 0:
            continue
        if abs(p.imag) < 1e-12 * max(1, abs(p)):
            text = plain(p.real)
        elif abs(p.real) < 1e-12 * abs(p):
            text = f"±{plain(abs(p.imag))}j"
        else:
            text = f"{plain(p.real)} ± {plain(abs(p.imag))}j"
        parts.append(text + (f" (×{n})" if n > 1 else ""))
    return ", ".join(parts) + f" {unit}" if parts else "none"


def numbers(name_prefix, model, output=None, input=None, amplitude=None, glue=True,
            **params):
    """Compute, format and glue the numbers a page quotes about one response.

    Parameters
    ----------
    name_prefix : str
        Glue names are ``<name_prefix>_<key>``, e.g. ``car_settling_time``.
    model : ee3002.system.Model
        The model (a nonlinear one uses its linearisation).
    output, input : str, optional
        Signals; default to the main pair.
    amplitude : float, optional
        Step size in the input's unit; default ``model.step_amplitude``.
    glue : bool, optional
        ``False`` only computes (outside a notebook, in tests).
    **params : float
        Parameter values by name; defaults fill the rest.

    Returns
    -------
    Numbers
        ``{key: Quantity}``.  Always: ``poles`` (complex array, unit
        1/s), ``dc_gain`` (output unit per input unit; ``inf`` for an
        integrator), ``amplitude``, ``peak`` and ``peak_time`` (the sample
        farthest from zero over ``model.t_final``, in the output's unit
        and s).  For a response that settles also ``final`` (final value
        theorem), ``overshoot`` [%], ``rise_time`` (10–90 %) and
        ``settling_time`` (2 % band) [s].  With a real slowest pole
        ``time_constant`` [s]; with a complex pair ``natural_frequency``
        [rad/s] and ``damping_ratio`` of the pair closest to the imaginary
        axis.  Every number is :func:`ee3002.metrics.key_numbers`' or
        :func:`ee3002.metrics.modes`' on the exact step response, the
        explorer's own definitions.

    Raises
    ------
    ValueError
        For an unknown signal or parameter, or a bad `name_prefix`.
    """
    from ee3002.metrics import key_numbers, modes
    from ee3002.plots import step_timepts

    _check_name(name_prefix, "car", "name_prefix")
    output = model._check_signal(output, "output")
    input = model._check_signal(input, "input")
    amplitude = float(model.step_amplitude if amplitude is None else amplitude)
    out_unit, in_unit = model.signals[output].unit, model.signals[input].unit
    g = model.tf(output, input, **params)
    timepts = step_timepts(model, min_points=10001, **params)
    resp = model.step(timepts=timepts, output=output, input=input, amplitude=amplitude,
                      **params)
    key = key_numbers(timepts, np.asarray(resp.outputs, dtype=float), [(input, g)],
                      {input: amplitude})
    poles = np.asarray(g.poles())
    result = Numbers()
    result.prefix = name_prefix
    result["poles"] = Quantity(poles, "1/s", _pole_text(poles))
    gain_unit = f"{out_unit}/{in_unit}" if in_unit else out_unit
    dc = key["dc_gain"]
    result["dc_gain"] = Quantity(dc if dc is not None else math.inf, gain_unit,
                                 f"{number(dc)} {gain_unit}" if dc is not None else "∞")
    result["amplitude"] = Quantity(amplitude, in_unit, si(amplitude, in_unit))
    result["peak"] = Quantity(key["peak"], out_unit, si(key["peak"], out_unit))
    result["peak_time"] = Quantity(key["peak_time"], "s", si(key["peak_time"], "s"))
    if key["behaviour"] == "settles" and key["steady_state"] is not None:
        final = key["steady_state"]
        result["final"] = Quantity(final, out_unit, si(final, out_unit))
        if key["overshoot"] is not None:
            result["overshoot"] = Quantity(key["overshoot"], "%", f"{si(key['overshoot'], '')} %")
        for name in ("rise_time", "settling_time"):
            if key[name] is not None:
                result[name] = Quantity(key[name], "s", si(key[name], "s"))
    moving = [m for m in modes(poles) if "tau" in m or "wn" in m]
    if moving:
        # the slowest mode: the pole closest to the imaginary axis
        slowest = min(moving, key=lambda m: abs(m["pole"].real))
        if "tau" in slowest and slowest["pole"].real < 0:
            result["time_constant"] = Quantity(slowest["tau"], "s", si(slowest["tau"], "s"))
        pairs = [m for m in moving if "wn" in m]
        if pairs:
            pair = min(pairs, key=lambda m: abs(m["pole"].real))
            result["natural_frequency"] = Quantity(pair["wn"], "rad/s",
                                                   si(pair["wn"], "rad/s"))
            result["damping_ratio"] = Quantity(pair["zeta"], "", si(pair["zeta"], ""))
    if glue:
        for key, q in result.items():
            _glue(f"{name_prefix}_{key}", q.text)
    return result
