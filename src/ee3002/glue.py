"""Numbers for captions and sentences, computed and glued into the page.

A caption that says "settles in 78 s" goes stale when a default changes;
:func:`numbers` computes what pages quote (poles, DC gain, final value,
peak, overshoot, rise and settling time, time constant, natural frequency
and damping) from python-control (``poles``, ``dcgain``, ``step_info``,
``damp``) on the model's exact step response, formats each with its unit
(SI prefixes: ``12.5 ms``, ``1.45 MΩ``) and glues it with myst-nb's
``glue`` under ``<prefix>_<key>``, so the book writes
``{glue:text}`car_settling_time``` and the number is always the
computation's.  The same numbers are returned, and display as a small
table, so the notebook still reads in JupyterLab, where glue roles are not
rendered.

>>> import ee3002
>>> from ee3002 import glue
>>> n = glue.numbers("car", ee3002.model("cruise_control"), glue=False)
>>> n["time_constant"].text, n["final"].text, n["settling_time"].text
('20.0 s', '10.0 m/s', '78.2 s')
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

__all__ = ["Quantity", "Numbers", "numbers", "number", "si", "SETTLING_BAND"]

#: Settling band of :func:`numbers`: 2 % of the final value.
SETTLING_BAND = 0.02

#: Units that take an SI prefix (``12.5 ms``); others print as plain numbers.
_PREFIXED = {"s", "V", "A", "N", "N·m", "Ω", "F", "H", "Hz", "m", "W", "rad"}
_PREFIXES = [(1e-12, "p"), (1e-9, "n"), (1e-6, "µ"), (1e-3, "m"), (1.0, ""), (1e3, "k"),
             (1e6, "M"), (1e9, "G")]
_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def number(x, digits=3):
    """A number with `digits` significant digits, a typographic minus, and
    ``× 10ⁿ`` outside 1e-3 to 1e5.

    Parameters
    ----------
    x : float
    digits : int, optional

    Returns
    -------
    str

    Examples
    --------
    >>> number(-0.05), number(25092.08), number(1.45e6), number(0.0), number(float("inf"))
    ('−0.05', '25 100', '1.45 × 10⁶', '0', '∞')
    """
    x = float(x)
    if math.isinf(x):
        return "−∞" if x < 0 else "∞"
    if math.isnan(x):
        return "undefined"
    if x == 0:
        return "0"
    x = float(f"{x:.{digits}g}")
    exponent = math.floor(math.log10(abs(x)))
    sign = "−" if x < 0 else ""
    if -3 <= exponent < 5:
        decimals = max(0, digits - 1 - exponent)
        text = f"{abs(x):.{decimals}f}"
        if "." in text:
            text = text.rstrip("0").rstrip(".")
        whole, _, frac = text.partition(".")
        if len(whole) > 4:
            whole = f"{int(whole):,}".replace(",", " ")
        return sign + whole + ("." + frac if frac else "")
    mantissa = x / 10**exponent
    return f"{number(mantissa, digits)} × 10{str(exponent).translate(_SUPERSCRIPT)}"


def si(value, unit, digits=3):
    """A value with its unit, SI-prefixed where the unit takes one.

    Parameters
    ----------
    value : float
        In `unit`.
    unit : str
        E.g. ``"s"``, ``"N·m"``, ``"rad/s"``; empty for a pure number.
    digits : int, optional
        Significant digits.

    Returns
    -------
    str

    Examples
    --------
    >>> si(0.0125, "s"), si(1e-3, "N·m"), si(4.7e-10, "F"), si(3.0, "rad/s"), si(12, "")
    ('12.5 ms', '1.00 mN·m', '470 pF', '3.00 rad/s', '12.0')
    """
    value = float(value)
    if unit in _PREFIXED and math.isfinite(value) and value != 0:
        for factor, prefix in reversed(_PREFIXES):
            if abs(value) >= factor * (1 - 0.5 * 10 ** -digits):
                break
        scaled = value / factor
        return f"{_fixed(scaled, digits)} {prefix}{unit}"
    text = _fixed(value, digits) if math.isfinite(value) and (
        value == 0 or 1e-3 <= abs(value) < 1e5) else number(value, digits)
    return f"{text} {unit}" if unit else text


def _fixed(x, digits):
    """`digits` significant digits, trailing zeros kept (``1.00``)."""
    if x == 0:
        return "0"
    exponent = math.floor(math.log10(abs(x)))
    decimals = max(0, digits - 1 - exponent)
    text = f"{x:.{decimals}f}"
    if float(text) != 0 and math.floor(math.log10(abs(float(text)))) > exponent:
        text = f"{x:.{max(0, decimals - 1)}f}"    # 9.996 -> 10.0, not 10.00
    return text.replace("-", "−")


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
    from ee3002.plots import _groups

    parts = []
    for p, n in _groups(poles):
        if p.imag > 0:
            continue
        text = number(p.real) if abs(p.imag) < 1e-12 * max(1, abs(p)) else \
            f"{number(p.real)} ± j{number(abs(p.imag))}"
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
        integrator), ``amplitude``, ``peak`` and ``peak_time`` (largest
        ``|y|`` over ``model.t_final``, in the output's unit and s).  For a
        stable response with a finite DC gain also ``final``,
        ``overshoot`` [%], ``rise_time`` (10–90 %) and ``settling_time``
        (2 % band) [s], from :func:`control.step_info`.  With a real
        slowest pole ``time_constant`` [s]; with a complex one
        ``natural_frequency`` [rad/s] and ``damping_ratio`` of the
        slowest complex pair (:func:`control.damp`).

    Raises
    ------
    ValueError
        For an unknown signal or parameter, or a bad `name_prefix`.
    """
    import control

    from ee3002.plots import step_timepts

    if not (isinstance(name_prefix, str) and name_prefix.isidentifier()):
        raise ValueError(f"name_prefix = {name_prefix!r} must be a Python identifier, "
                         "e.g. 'car'")
    output = model._check_signal(output, "output")
    input = model._check_signal(input, "input")
    amplitude = float(model.step_amplitude if amplitude is None else amplitude)
    out_unit, in_unit = model.signals[output].unit, model.signals[input].unit
    g = model.tf(output, input, **params)
    poles = np.asarray(g.poles())
    result = Numbers()
    result.prefix = name_prefix
    result["poles"] = Quantity(poles, "1/s", _pole_text(poles))
    with np.errstate(divide="ignore", invalid="ignore"):
        dc = complex(np.squeeze(control.dcgain(g)))
    dc = dc.real if abs(dc.imag) < 1e-12 * max(1.0, abs(dc.real)) else float("nan")
    gain_unit = f"{out_unit}/{in_unit}" if in_unit else out_unit
    dc_finite = math.isfinite(dc) and abs(dc) < 1e300
    result["dc_gain"] = Quantity(dc if dc_finite else math.inf, gain_unit,
                                 f"{number(dc)} {gain_unit}" if dc_finite else "∞")
    result["amplitude"] = Quantity(amplitude, in_unit, si(amplitude, in_unit))
    timepts = step_timepts(model, **params)
    if len(timepts) < 20001:
        timepts = np.linspace(0.0, timepts[-1], 20001)
    resp = model.step(timepts=timepts, output=output, input=input, amplitude=amplitude,
                      **params)
    y = np.asarray(resp.outputs, dtype=float)
    k = int(np.argmax(np.abs(y)))
    result["peak"] = Quantity(float(y[k]), out_unit, si(y[k], out_unit))
    result["peak_time"] = Quantity(float(timepts[k]), "s", si(timepts[k], "s"))
    stable = poles.size == 0 or bool(np.all(poles.real < 0))
    if stable and dc_finite:
        final = amplitude * dc
        info = control.step_info(y, timepts, yfinal=final, SettlingTimeThreshold=SETTLING_BAND)
        result["final"] = Quantity(final, out_unit, si(final, out_unit))
        result["overshoot"] = Quantity(float(info["Overshoot"]), "%",
                                       f"{_fixed(info['Overshoot'], 3)} %"
                                       if info["Overshoot"] > 0 else "0 %")
        for key, name in (("rise_time", "RiseTime"), ("settling_time", "SettlingTime")):
            result[key] = Quantity(float(info[name]), "s", si(info[name], "s"))
    moving = poles[np.abs(poles) > 0]
    if moving.size:
        slowest = moving[np.argmin(np.abs(moving.real) + 1e-300 * np.abs(moving))]
        complex_poles = moving[np.abs(moving.imag) > 1e-12 * np.abs(moving)]
        if abs(slowest.imag) <= 1e-12 * abs(slowest) and slowest.real < 0:
            tau = -1.0 / slowest.real
            result["time_constant"] = Quantity(tau, "s", si(tau, "s"))
        if complex_poles.size:
            pair = complex_poles[np.argmin(np.abs(complex_poles.real))]
            wn, zeta = abs(pair), -pair.real / abs(pair)
            result["natural_frequency"] = Quantity(wn, "rad/s", si(wn, "rad/s"))
            result["damping_ratio"] = Quantity(zeta, "", _fixed(zeta, 3))
    if glue:
        from myst_nb import glue as myst_glue

        for key, q in result.items():
            myst_glue(f"{name_prefix}_{key}", q.text, display=False)
    return result
