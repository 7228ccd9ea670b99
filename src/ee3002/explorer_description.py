"""What an explorer shows, independent of how: sliders, inputs, curves, views, window.

Both front-ends are built from :func:`describe`: the ipywidgets explorer of
:mod:`ee3002.explorer` (JupyterLab) and the in-page one of :mod:`ee3002.web`
(the static book, computed in JavaScript).  Neither owns this module; the
rules that both must apply identically live here (slider scales and
positions, the time window that follows the dynamics, engineering notation)
and are ported to ``web/explorer.js`` line by line, with tests that compare.
"""

from __future__ import annotations

import importlib
import math

import numpy as np

from ee3002.metrics import modes, pole_tolerance
from ee3002.printing import html_symbol, symbol_parts

__all__ = ["describe", "sliders", "slider_positions", "split_curve", "model_defaults",
           "time_window", "nice_ceil", "engineering", "VIEWS", "STEPS", "N_POINTS"]

#: Ratio ``high / low`` from which a slider is logarithmic.
LOG_RATIO = 20.0
#: Ratio ``high / default`` from which a slider that starts at 0 is
#: logarithmic above its first position (``"log0"``).
LOG0_RATIO = 50.0
#: Slider positions; position 0 is the lower bound, ``STEPS`` the upper.
STEPS = 1000
#: Samples of every response, uniform from 0 to the window's end.
N_POINTS = 1001
#: Views an explorer can show, in the order they are laid out.
VIEWS = ("step", "poles", "bode")
#: The window shows this many of the slowest stable time constants
#: (``1 - e^-6``: 99.75 % of a first-order response), rounded up by
#: :func:`nice_ceil`.
WINDOW_TIME_CONSTANTS = 6.0
#: ... and this many periods of the slowest undamped oscillation.
WINDOW_PERIODS = 4.0
#: SI prefixes by power of 1000.
PREFIXES = {-4: "p", -3: "n", -2: "µ", -1: "m", 0: "", 1: "k", 2: "M", 3: "G"}


def _scale(low, high, default):
    if low > 0 and high / low >= LOG_RATIO:
        return "log", None
    if low == 0 and default > 0 and high / default >= LOG0_RATIO:
        return "log0", 10.0 ** (math.floor(math.log10(default)) - 1)
    return "linear", None


def model_defaults(model):
    """The explorer defaults a model's module declares (its ``EXPLORER``).

    Parameters
    ----------
    model : ee3002.system.Model

    Returns
    -------
    dict
        Possibly empty: ``outputs`` (tuple of output names shown by
        default), ``rails`` (``{output: (low, high)}`` in the output's unit,
        e.g. an op-amp's ±15 V supply), ``tie`` (``(a, b)``: two parameters
        that physics makes equal in SI units, ``Kt = Ke``).
    """
    try:
        module = importlib.import_module(f"ee3002.examples.{model.name}")
    except ImportError:
        return {}
    return dict(getattr(module, "EXPLORER", {}))


def sliders(model, steps=None, tie=None):
    """Descriptions of the explorer's sliders: parameters, then one step per input.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    steps : dict, optional
        ``{input name: default step size}``, in each input's unit; the main
        input defaults to ``model.step_amplitude``, the others to 0.
    tie : tuple of str, optional
        ``(a, b)``: the slider of `a` also sets `b` while tied (the page and
        the widgets offer a way to untie them).

    Returns
    -------
    list of dict
        One per slider: ``name`` (a parameter's, or an input's for its step
        size), ``kind`` (``"parameter"`` or ``"step"``), ``symbol``
        (``(base, subscript)``), ``html``, ``unit``, ``description``,
        ``default``, ``min``, ``max``, ``scale`` (``"linear"``; ``"log"``
        when ``min > 0`` and ``max / min >= 20``; ``"log0"`` for a range
        from 0 whose default is small, as ``La`` (2.75 µH in 0 to 1 H):
        position 0 is exactly 0, the others logarithmic from
        ``min_positive``, a decade below the default's, to ``max``), and
        ``tied_to`` (the parameter it also sets while tied, else ``None``).

    Raises
    ------
    ValueError
        For an unknown input in `steps`, a non-finite step, or a `tie` of
        unknown parameters.
    """
    steps = dict(steps or {})
    unknown = set(steps) - set(model.inputs)
    if unknown:
        raise ValueError(f"steps: unknown input {sorted(unknown)[0]!r} of model {model.name!r}; "
                         "valid inputs: " + ", ".join(model.inputs))
    if tie is not None and not (len(tie) == 2 and set(tie) <= set(model.parameters)):
        raise ValueError(f"tie = {tie!r} must name two parameters of model {model.name!r}")
    items = []
    for name, p in model.parameters.items():
        low, high = p.bounds
        scale, min_positive = _scale(low, high, p.default)
        items.append(dict(name=name, kind="parameter", symbol=list(symbol_parts(p.symbol)),
                          html=html_symbol(p.symbol), unit=p.unit, description=p.description,
                          default=p.default, min=low, max=high, scale=scale,
                          min_positive=min_positive,
                          tied_to=tie[1] if tie and name == tie[0] else None))
    reach = 4.0 * abs(model.step_amplitude)
    for k, name in enumerate(model.inputs):
        sig = model.signals[name]
        if k == 0:
            low, high = model.step_bounds
            default = float(steps.get(name, model.step_amplitude))
        else:
            low, high = -reach, reach
            default = float(steps.get(name, 0.0))
        if not math.isfinite(default):
            raise ValueError(f"step in {name} = {default!r} {sig.unit} must be finite")
        items.append(dict(name=name, kind="step", symbol=list(symbol_parts(sig.symbol)),
                          html=f"step in {html_symbol(sig.symbol)}", unit=sig.unit,
                          description=f"size of the step in the {sig.description}",
                          default=default, min=min(low, default), max=max(high, default),
                          scale="linear", min_positive=None, tied_to=None))
    return items


def slider_positions(slider):
    """The value at each of the ``STEPS + 1`` slider positions.

    Parameters
    ----------
    slider : dict
        One entry of :func:`sliders`.

    Returns
    -------
    numpy.ndarray
        Increasing values from ``min`` to ``max``, in the slider's unit.
    """
    low, high = slider["min"], slider["max"]
    f = np.arange(STEPS + 1) / STEPS
    if slider["scale"] == "log":
        return 10.0 ** (math.log10(low) + f * (math.log10(high) - math.log10(low)))
    if slider["scale"] == "log0":
        tiny = math.log10(slider["min_positive"])
        g = (np.arange(1, STEPS + 1) - 1) / (STEPS - 1)
        return np.concatenate([[0.0], 10.0 ** (tiny + g * (math.log10(high) - tiny))])
    return low + f * (high - low)


def split_curve(overrides):
    """Split a curve's overrides into the simulation flag and parameter values.

    Parameters
    ----------
    overrides : dict
        Parameter values by name, and optionally ``"linear": False`` for
        the nonlinear simulation.

    Returns
    -------
    linear : bool
        ``False`` when the curve integrates the nonlinear equations.
    params : dict
        The parameter overrides, ``{name: value}``.

    Examples
    --------
    >>> split_curve({"linear": False, "m": 2.0})
    (False, {'m': 2.0})
    """
    params = {k: v for k, v in overrides.items() if k != "linear"}
    return bool(overrides.get("linear", True)), params


def _signal(model, name):
    sig = model.signals[name]
    return {"name": name, "unit": sig.unit, "description": sig.description,
            "symbol": list(symbol_parts(sig.symbol)), "html": html_symbol(sig.symbol)}


def describe(model, outputs=None, curves=None, t_final=None, steps=None, views=None,
             rails=None, tie=None):
    """The UI-neutral description of a step-response explorer.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    outputs : str or sequence of str, optional
        Outputs shown, the first one's key numbers first; default the
        model's ``EXPLORER["outputs"]``, else its main output.  Outputs of
        one unit share a plot.
    curves : dict, optional
        ``{label: overrides}``, one curve each: parameter values replacing
        the sliders' (``{"La": 0.0}``) or ``{"linear": False}`` for the
        nonlinear simulation.  Default one curve, no overrides.
    t_final : float, optional
        A fixed window [s]; default ``None``: the window follows the
        dynamics (:func:`time_window`).
    steps : dict, optional
        Default step size of each input (see :func:`sliders`).
    views : sequence of str, optional
        Any of :data:`VIEWS`; default ``("step", "poles")``.
    rails : dict, optional
        ``{output: (low, high)}`` limits the output is clipped to (supply
        rails); default the model's ``EXPLORER["rails"]``; ``{}`` for none.
    tie : tuple of str or False, optional
        Parameters offered tied (one slider); default the model's
        ``EXPLORER["tie"]``; ``False`` for none.

    Returns
    -------
    dict
        JSON-serialisable: ``model``, ``title``, ``outputs`` and ``inputs``
        (signal dicts: name, unit, description, symbol parts, html),
        ``plots`` (output names grouped by unit, one step plot each),
        ``sliders`` (:func:`sliders`), ``curves`` (label, ``linear``,
        ``overrides``), ``views``, ``rails``, ``tie``, ``t_final`` (fixed
        window or ``None``), ``stop`` (where a nonlinear curve ends:
        ``output``, ``bound``, ``meaning``; ``None``), ``model_t_final`` [s]
        (the model's own scale,
        for responses that never settle) and ``n_points``.

    Raises
    ------
    ValueError
        For an unknown output, parameter, input or view, a non-physical
        override, or a non-positive `t_final`.
    """
    defaults = model_defaults(model)
    if outputs is None:
        outputs = defaults.get("outputs", (model.outputs[0],))
    if isinstance(outputs, str):
        outputs = (outputs,)
    outputs = [model.signal(name, "output") for name in outputs]
    if not outputs or len(set(outputs)) != len(outputs):
        raise ValueError(f"outputs = {outputs!r} must name distinct outputs of {model.name!r}")
    if t_final is not None:
        t_final = float(t_final)
        if not (math.isfinite(t_final) and t_final > 0):
            raise ValueError(f"t_final = {t_final!r} s must be finite and > 0 s")
    views = tuple(views or ("step", "poles"))
    bad = [v for v in views if v not in VIEWS]
    if bad or "step" not in views:
        raise ValueError(f"views = {views!r}: each must be one of {VIEWS}, with 'step'")
    rails = defaults.get("rails", {}) if rails is None else dict(rails)
    for name, (low, high) in rails.items():
        model.signal(name, "output")
        if not low < high:
            raise ValueError(f"rails of {name}: low {low} must be below high {high}")
    tie = defaults.get("tie") if tie is None else (tie or None)
    curve_list = []
    for label, overrides in (curves or {"step response": {}}).items():
        linear, changed = split_curve(overrides)
        values = model.values(**changed)  # validates names and values
        curve_list.append({"label": str(label), "linear": linear or model.is_linear,
                           "overrides": {n: values[n] for n in changed}})
    plots = []
    for name in outputs:
        unit = model.signals[name].unit
        for group in plots:
            if model.signals[group[0]].unit == unit:
                group.append(name)
                break
        else:
            plots.append([name])
    return {
        "model": model.name,
        "title": model.title,
        "outputs": [_signal(model, n) for n in outputs],
        "inputs": [_signal(model, n) for n in model.inputs],
        "plots": plots,
        "sliders": sliders(model, steps, tie),
        "curves": curve_list,
        "views": [v for v in VIEWS if v in views],
        "rails": {n: [float(lo), float(hi)] for n, (lo, hi) in rails.items()},
        "tie": list(tie) if tie else None,
        "stop": _stop(model, outputs, curve_list),
        "t_final": t_final,
        "model_t_final": model.t_final,
        "n_points": N_POINTS,
    }


def _stop(model, outputs, curves):
    """The model's ``explorer_stop`` for nonlinear curves, as plain data."""
    stop = getattr(model, "explorer_stop", None)
    if stop is None or all(c["linear"] for c in curves) or stop.output not in outputs:
        return None
    return {"output": stop.output, "bound": float(stop.bound), "meaning": stop.meaning}


def nice_ceil(x):
    """The smallest of 1, 2, 5 times a power of ten at or above `x`.

    A tolerance of 1e-9 relative keeps values computed two ways (numpy,
    the page's JavaScript) on the same side of a boundary.

    Examples
    --------
    >>> nice_ceil(120.0), nice_ceil(0.3), nice_ceil(5.0)
    (200.0, 0.5, 5.0)
    """
    x = float(x) * (1 - 1e-9)
    exponent = math.floor(math.log10(x))
    for m in (1.0, 2.0, 5.0, 10.0):
        if m * 10.0 ** exponent >= x:
            return float(f"{m * 10.0 ** exponent:.12g}")
    return float(f"{10.0 ** (exponent + 1):.12g}")  # pragma: no cover


def time_window(poles, model_t_final, eps=None):
    """The plotted duration [s] for a response with the given poles.

    Parameters
    ----------
    poles : sequence of complex
        Poles of what is plotted [rad/s].
    model_t_final : float
        The model's own scale [s], for responses with nothing to settle.
    eps : float, optional
        Distance from the imaginary axis below which a pole counts as on
        it; default :func:`ee3002.metrics.pole_tolerance`.

    Returns
    -------
    float
        ``nice_ceil`` of the larger of six times the slowest stable time
        constant (``1 / |Re p|``) and four periods of the slowest undamped
        oscillation; the model's scale when there are neither (a static
        gain, a pure integrator) or a pole lies in the right half plane.
    """
    poles = [complex(p) for p in poles]
    eps = pole_tolerance(poles) if eps is None else eps
    if any(p.real > eps for p in poles):
        return float(model_t_final)
    spans = [WINDOW_TIME_CONSTANTS / -p.real for p in poles if p.real < -eps]
    spans += [WINDOW_PERIODS * 2 * math.pi / abs(p.imag) for p in poles
              if abs(p.real) <= eps and abs(p.imag) > eps]
    return nice_ceil(max(spans)) if spans else float(model_t_final)


def _superscript(n):
    return str(n).translate(str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"))


def engineering(value, unit="", digits=3):
    """A number as people read it: SI prefix, else engineering notation.

    Parameters
    ----------
    value : float
        The number, in `unit`.
    unit : str, optional
        SI unit.  Units that take a prefix get one (``100 nF``, ``2.75
        µH``, ``200 kN/m``, ``4.6 ms``); units that start with ``kg`` or
        carry none get ``× 10ⁿ`` outside 0.001 to 10 000
        (``3.23 × 10⁻⁶ kg·m²``).
    digits : int, optional
        Significant digits.

    Returns
    -------
    str

    Examples
    --------
    >>> engineering(1e-7, "F"), engineering(2e5, "N/m"), engineering(3.2284e-6, "kg·m²")
    ('100 nF', '200 kN/m', '3.23 × 10⁻⁶ kg·m²')
    >>> engineering(0.0046, "s"), engineering(35.833, "rad/s"), engineering(-2, "V")
    ('4.6 ms', '35.8 rad/s', '−2 V')
    """
    value = float(value)
    space = " " if unit else ""
    if value == 0 or not math.isfinite(value):
        text = "0" if value == 0 else ("∞" if value > 0 else "−∞") if math.isinf(value) else "—"
        return f"{text}{space}{unit}"
    power = math.floor(math.log10(abs(float(f"{abs(value):.{digits - 1}e}"))))
    group = math.floor(power / 3)
    prefixed = bool(unit) and not unit.startswith(("kg", "%", "°")) and group in PREFIXES
    if prefixed:
        mantissa, suffix = value / 10.0 ** (3 * group), f" {PREFIXES[group]}{unit}"
    elif -3 <= power < 4:
        mantissa, suffix = value, f"{space}{unit}"
    else:
        mantissa = value / 10.0 ** (3 * group)
        suffix = f" × 10{_superscript(3 * group)}{space}{unit}"
    text = f"{mantissa:.{digits}g}" if abs(mantissa) < 10 ** digits else f"{mantissa:.0f}"
    if "e" in text:  # 999.6 rounds to 1e+03: one group up
        return engineering(float(f"{value:.{digits - 1}e}"), unit, digits)
    return text.replace("-", "−") + suffix


# --------------------------------------------------------------- the views
def log_polar_frame(points):
    """Decades spanned by the pole-zero map's rings.

    The map is log-polar: a point's angle is its true angle (the left half
    plane stays left, ``ζ = cos`` of the angle from the negative real
    axis), its distance from the centre grows by one ring a decade, so
    poles decades apart (the DC motor's -59 and -1.45·10⁶ rad/s) are all
    readable; ``s = 0`` is the centre.

    Parameters
    ----------
    points : sequence of complex
        Poles and zeros [rad/s].

    Returns
    -------
    (int, int)
        ``(low, high)``: the innermost and outermost rings are
        ``10**low`` and ``10**high`` rad/s, ``high > low``.
    """
    sizes = [abs(complex(p)) for p in points]
    big = max(sizes, default=0.0)
    sizes = [a for a in sizes if a > 1e-9 * big]
    if not sizes:
        return -1, 1
    low = math.floor(math.log10(min(sizes)) + 1e-9)
    high = math.ceil(math.log10(max(sizes)) - 1e-9)
    return low, max(high, low + 1)


#: Radius of the innermost ring of the log-polar map (the centre is s = 0).
LOG_POLAR_INNER = 0.2


def log_polar(point, frame):
    """Map coordinates ``(x, y)`` of a point in a :func:`log_polar_frame`.

    Parameters
    ----------
    point : complex
        [rad/s].
    frame : (int, int)

    Returns
    -------
    (float, float)
        Within the unit disk: radius ``LOG_POLAR_INNER`` at ring ``low``,
        1 at ring ``high``, 0 for ``s = 0``.
    """
    low, high = frame
    p = complex(point)
    size = abs(p)
    if size <= 1e-300 or math.log10(size) < low - 1:
        return 0.0, 0.0
    r = LOG_POLAR_INNER + (1 - LOG_POLAR_INNER) * (math.log10(size) - low) / (high - low)
    r = max(0.0, r)
    return r * p.real / size, r * p.imag / size


def bode_frequencies(points, count=200):
    """Frequencies [rad/s] of the Bode view: a decade beyond the poles and zeros.

    Parameters
    ----------
    points : sequence of complex
        Poles and zeros.
    count : int, optional

    Returns
    -------
    numpy.ndarray
        Log-spaced from ``10**(low - 1)`` to ``10**(high + 1)``
        (:func:`log_polar_frame`).
    """
    low, high = log_polar_frame(points)
    return np.logspace(low - 1, high + 1, count)


def unwrapped_phase(response):
    """Phase [°] of a frequency response, continuous, starting in (-270°, 90°].

    So a double integrator starts at -180°, an inverting integrator at +90°.
    """
    phase = np.degrees(np.unwrap(np.angle(np.asarray(response, dtype=complex))))
    if phase.size and np.isfinite(phase[0]):
        phase = phase - 360.0 * math.ceil((phase[0] - 90.0) / 360.0)
    return phase


def axis_scale(big, unit):
    """Factor and unit for an axis whose numbers reach `big`: an SI prefix
    where the unit takes one (``mrad``), else ``×10ⁿ``.

    Returns
    -------
    (float, str)
        Multiply the data by the factor; label the axis with the unit.

    Examples
    --------
    >>> axis_scale(0.0021, "rad"), axis_scale(3e-6, "kg·m²")
    ((1000.0, 'mrad'), (1000000.0, '×10⁻⁶ kg·m²'))
    """
    if not big > 0:
        return 1.0, unit
    group = math.floor(math.log10(big * (1 + 1e-9)) / 3)
    if group == 0 or group not in PREFIXES:
        return 1.0, unit
    factor = 10.0 ** (-3 * group)
    if unit and not unit.startswith(("kg", "%", "°")):
        return factor, PREFIXES[group] + unit
    return factor, f"×10{_superscript(3 * group)}" + (f" {unit}" if unit else "")


# -------------------------------------------------------- the key numbers in words
def rate_unit(unit, order):
    """Unit of the ``order``-th time derivative: ``rad`` -> ``rad/s``,
    ``rad/s`` -> ``rad/s²``."""
    if order <= 0:
        return unit
    if unit.endswith("/s"):
        return unit + "²" if order == 1 else unit + _superscript(order + 1)
    return f"{unit}/s" + ("" if order == 1 else _superscript(order))


def plain(value):
    """A number with 3 significant digits, ``·10ⁿ`` outside 0.001 to 99 999.

    Examples
    --------
    >>> plain(-59.23), plain(-1.45e6), plain(25100.0), plain(0.0)
    ('−59.2', '−1.45·10⁶', '25100', '0')
    """
    value = float(value)
    if value == 0:
        return "0"
    if 1e-3 <= abs(value) < 1e5:
        return f"{float(f'{value:.3g}'):g}".replace("-", "−")
    mantissa, exponent = f"{value:.2e}".split("e")
    mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa}·10{_superscript(int(exponent))}".replace("-", "−")


def pole_text(p):
    """A pole in words: ``"−59 (τ = 17 ms)"``, ``"−3 ± 4j (ωn = 5 rad/s, ζ = 0.6)"``."""
    p = complex(p)
    mode = modes([p, p.conjugate()])[0] if p.imag else modes([p])[0]
    if "tau" in mode:
        return f"{plain(p.real)} (τ = {engineering(mode['tau'], 's')})"
    if "wn" in mode:
        return (f"{plain(p.real)} ± {plain(abs(p.imag))}j "
                f"(ωn = {engineering(mode['wn'], 'rad/s')}, ζ = {engineering(mode['zeta'])})")
    return "0"


def sentences(numbers, unit, input_unit, meaning=None):
    """The key numbers as short sentences, the same in both front-ends.

    Parameters
    ----------
    numbers : dict
        From :func:`ee3002.metrics.key_numbers`.
    unit, input_unit : str
        Units of the output and of the main input.
    meaning : str, optional
        What a stopped nonlinear curve did (the description's
        ``stop["meaning"]``).

    Returns
    -------
    list of str
        What the response does (steady state and its timing, or what it
        does instead), then the poles, zeros and DC gain.
    """
    n, e = numbers, engineering
    kind = n["behaviour"]
    dt = n["t_final"] / (N_POINTS - 1)   # the sample interval [s]
    out = []
    if kind == "flat":
        out.append(f"no step: the output stays at {e(0, unit)}")
    elif kind == "static":
        out.append(f"static gain: the output is {e(n['steady_state'], unit)} at once "
                   "(no dynamics: no rise or settling time)")
    elif kind == "settles":
        text = f"steady state {e(n['steady_state'], unit)}"
        if n["jump"] is not None and n["rise_time"] == 0:
            text += (f"; jumps at t = 0 to {e(n['jump'], unit)} (direct feed-through: "
                     "no rise time)")
        elif n["rise_time"] == 0:
            text += f"; rises within one sample interval (< {e(dt, 's')})"
        elif n["rise_time"] is not None:
            text += f"; rise time (10–90 %) {e(n['rise_time'], 's')}"
        if n["settled"] and n["settling_time"] is not None:
            text += f"; settling time (2 %) {e(n['settling_time'], 's')}"
        elif n["steady_state"] != 0:
            text += f"; not yet within 2 % at the end of the {e(n['t_final'], 's')} window"
        if n["overshoot"] is not None:
            text += f"; overshoot {e(n['overshoot'])} %"
        out.append(text)
    elif kind == "grows":
        what = "rate" if n["rate_order"] == 1 else "acceleration" if n["rate_order"] == 2 \
            else f"derivative of order {n['rate_order']}"
        out.append(f"grows without bound (pole at s = 0): final {what} "
                   f"{e(n['final_rate'], rate_unit(unit, n['rate_order']))}")
    elif kind == "oscillates":
        out.append(f"oscillates without decaying (poles on the jω axis) at "
                   f"{e(n['frequency'], 'rad/s')} ({e(n['frequency'] / (2 * math.pi), 'Hz')})")
    elif kind == "unstable":
        out.append("unstable: a pole in the right half plane, the response grows without bound")
    elif kind == "saturates":
        out.append(f"saturates: reaches the {e(n['steady_state'], unit)} rail at "
                   f"t = {e(n['saturation_time'], 's')} and stays there")
    if kind not in ("flat", "static") and n["peak"] is not None:
        if 0 < n["peak_time"] <= dt * (1 + 1e-9):
            # a peak faster than the grid (the motor's current, τ = 688 ns on a
            # 200 µs grid): the samples do not say when within the interval
            out[-1] += f"; peak {e(n['peak'], unit)} within the first sample interval (t ≤ {e(dt, 's')})"
        else:
            out[-1] += f"; peak {e(n['peak'], unit)} at t = {e(n['peak_time'], 's')}"
    if n.get("stop_time") is not None:
        # what the linearisation's poles say (an oscillation) is not what
        # this nonlinear curve does: say only what it does
        out[-1] = (f"{meaning or 'the curve left its bound'}: it stops at "
                   f"t = {e(n['stop_time'], 's')}")
    upper = [p for p in n["poles"] if complex(p).imag >= 0]
    if upper:
        out.append("poles: s = " + ", ".join(pole_text(p) for p in upper) + " rad/s")
    else:
        out.append("no poles")
    zeros = [p for p in n["zeros"] if complex(p).imag >= 0]
    if zeros:
        out.append("zeros: s = " + ", ".join(pole_text(p).split(" (")[0] for p in zeros)
                   + " rad/s")
    if n["dc_gain"] is not None:
        out.append(f"DC gain {e(n['dc_gain'], unit)} per {input_unit}".rstrip())
    return out
