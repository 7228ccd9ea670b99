"""Alt text computed from what a figure plots, so that it cannot go stale.

A plot's alt text used to be typed into the notebook's cell metadata
("a rise to about 36 rad/s ... 17 ms") and went stale when a default
changed.  :func:`describe` reads the figure itself instead: each axes'
labels and range, and for each curve where it starts and ends, its
extremes and how often it swings, in the units on the axes.
:class:`ee3002.plots.SVGFigure` writes the text into the SVG as its
``<title>``, and the book's ``ee3002_figures`` extension makes it the
image's ``alt``.

>>> from ee3002 import plots
>>> import numpy as np
>>> fig = plots.new_figure()
>>> ax = fig.add_subplot(xlabel="time $t$ [s]", ylabel=r"$\\theta$ [rad]")
>>> t = np.linspace(0, 10, 1001)
>>> _ = ax.plot(t, 1 - np.exp(-t), label="step"); _ = ax.set_xlim(0, 10)
>>> print(describe(fig))  # doctest: +NORMALIZE_WHITESPACE
Plot of θ [rad] against time t [s] from 0 to 10 s. step: rises from 0 rad to 1 rad at 10 s, the end
of the plot.
"""

from __future__ import annotations

import re

import numpy as np

__all__ = ["describe", "plain_text", "curve_text", "pole_zero_text"]

#: mathtext commands and what a screen reader should hear.
_SYMBOLS = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "Delta": "Δ", "zeta": "ζ",
    "theta": "θ", "Theta": "Θ", "omega": "ω", "Omega": "Ω", "tau": "τ", "sigma": "σ",
    "mu": "µ", "pi": "π", "phi": "φ", "angle": "∠", "cdot": "·", "infty": "∞",
    "approx": "≈", "pm": "±", "times": "×", "left": "", "right": "", ",": " ", "/": "/",
}
#: A swing smaller than this fraction of a curve's range is ripple of the samples.
PROMINENCE = 0.05


def plain_text(label):
    """A matplotlib label without mathtext markup, as a screen reader reads it.

    Parameters
    ----------
    label : str
        E.g. ``"$\\\\omega_{L}$ [rad/s]"``.

    Returns
    -------
    str
        E.g. ``"ωL [rad/s]"``.

    Examples
    --------
    >>> plain_text(r"phase $\\angle G(j\\omega)$ [°]"), plain_text(r"$\\dot{\\theta}$")
    ('phase ∠G(jω) [°]', 'θ̇')
    """
    text = re.sub(r"\\dot\{([^{}]*)\}", lambda m: m.group(1) + "\u0307", label)
    text = re.sub(r"\\ddot\{([^{}]*)\}", lambda m: m.group(1) + "\u0308", text)
    text = re.sub(r"\\(?:mathrm|text|mathit)\{([^{}]*)\}", r"\1", text)
    text = re.sub(r"\\([A-Za-z]+|[,/])\s?", lambda m: _SYMBOLS.get(m.group(1), m.group(1)),
                  text)
    text = text.replace("$", "").replace("{", "").replace("}", "").replace("_", "")
    text = text.replace("^", "")
    return re.sub(r"\s+", " ", text).strip()


def _unit(axis_label):
    match = re.search(r"\[([^\]]*)\]\s*$", axis_label)
    return match.group(1) if match else ""


def _num(value, unit=""):
    from ee3002.explorer_description import plain

    text = plain(value)
    if unit == "°":
        return text + unit
    return f"{text} {unit}" if unit else text


def _swings(y):
    """Indices of the interior extremes that stand out by :data:`PROMINENCE`
    of the curve's range (a zigzag filter: sample ripple does not count)."""
    threshold = PROMINENCE * float(np.max(y) - np.min(y))
    extremes, direction, hi, lo, current = [], 0, 0, 0, 0
    for k in range(1, len(y)):
        if direction == 0:
            hi = k if y[k] > y[hi] else hi
            lo = k if y[k] < y[lo] else lo
            if y[hi] - y[lo] > threshold:
                direction = 1 if hi > lo else -1
                first, current = (lo, hi) if direction == 1 else (hi, lo)
                if first != 0:
                    extremes.append(first)
        elif direction == 1:
            if y[k] > y[current]:
                current = k
            elif y[current] - y[k] > threshold:
                extremes.append(current)
                direction, current = -1, k
        else:
            if y[k] < y[current]:
                current = k
            elif y[k] - y[current] > threshold:
                extremes.append(current)
                direction, current = 1, k
    return extremes


def curve_text(x, y, x_unit="", y_unit=""):
    """What one curve does, in words and numbers read off its samples.

    Parameters
    ----------
    x, y : array_like
        The plotted samples (in the axes' units, `x_unit` and `y_unit`).
    x_unit, y_unit : str, optional
        Units to print after the numbers.

    Returns
    -------
    str
        E.g. ``"rises from 0 m/s to 9.99 m/s at 200 s, the end of the plot"``, ``"starts at 0 mm, peaks at
        75.3 mm at 0.341 s, ..., ends at 50 mm"``, ``"oscillates between 0
        and 204 mrad, 5 peaks, ..."``; ``"no data"`` for an empty curve.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 10, 2001)
    >>> curve_text(t, 1 - np.cos(np.pi * t), "s", "rad")
    'oscillates between 0 and 2 rad, 5 peaks, the first 2 rad at 1 s, the last 2 rad at 9 s; ends at 0 rad'
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    if y.size == 0:
        return "no data"
    lo, hi = float(np.min(y)), float(np.max(y))
    if hi - lo <= 1e-12 * max(1.0, abs(hi)):
        return f"constant at {_num(hi, y_unit)}"
    extremes = _swings(y)
    start, end = _num(y[0], y_unit), _num(y[-1], y_unit)
    if not extremes:
        verb = "rises" if y[-1] > y[0] else "falls"
        # the last sample, at the end of the plotted window (a caption may
        # quote the final value, which the curve only approaches)
        return f"{verb} from {start} to {end} at {_num(x[-1], x_unit)}, the end of the plot"
    peaks = [k for k in extremes if k + 1 < len(y) and y[k] >= y[k + 1]]
    if len(extremes) >= 5 and peaks:
        first, last = peaks[0], peaks[-1]
        return (f"oscillates between {_num(lo)} and {_num(hi, y_unit)}, {len(peaks)} peaks, "
                f"the first {_num(y[first], y_unit)} at {_num(x[first], x_unit)}, the last "
                f"{_num(y[last], y_unit)} at {_num(x[last], x_unit)}; ends at {end}")
    parts = [f"starts at {start}"]
    for k in extremes:
        word = "peaks at" if k in peaks else "dips to"
        parts.append(f"{word} {_num(y[k], y_unit)} at {_num(x[k], x_unit)}")
    parts.append(f"ends at {end}")
    return ", ".join(parts)


def _line_text(line, x_unit, y_unit):
    label = line.get_label()
    named = label and not label.startswith("_")
    x, y = (np.asarray(v, float) for v in line.get_data())
    if line.get_linestyle() in ("None", "none", "") and line.get_marker() not in (None, "None"):
        return None   # markers only: described by the figure's own text
    if x.size == 2 and y.size == 2 and y[0] == y[1] and tuple(x) == (0.0, 1.0):
        what = f"a horizontal line at {_num(y[0], y_unit)}"
    elif x.size == 2 and y.size == 2 and x[0] == x[1] and tuple(y) == (0.0, 1.0):
        what = f"a vertical line at {_num(x[0], x_unit)}"
    else:
        what = curve_text(x, y, x_unit, y_unit)
    return f"{plain_text(label)}: {what}" if named else what


def describe(fig):
    """The alt text of a plot, read off the figure's own curves.

    Parameters
    ----------
    fig : matplotlib.figure.Figure

    Returns
    -------
    str
        One sentence per axes with curves: what is plotted against what
        over which range, then each curve (:func:`curve_text`), named by
        its legend label, and horizontal or vertical marker lines.
    """
    sentences = []
    for ax in fig.axes:
        lines = [line for line in ax.get_lines() if line.get_visible()]
        ylabel, xlabel = plain_text(ax.get_ylabel()), plain_text(ax.get_xlabel())
        if not xlabel and ax.get_shared_x_axes().get_siblings(ax):
            xlabel = next((plain_text(a.get_xlabel()) for a in
                           ax.get_shared_x_axes().get_siblings(ax) if a.get_xlabel()), "")
        x_unit, y_unit = _unit(xlabel), _unit(ylabel)
        texts = [t for t in (_line_text(line, x_unit, y_unit) for line in lines) if t]
        if not texts:
            continue
        x0, x1 = ax.get_xlim()
        scale = " (log scale)" if ax.get_xscale() == "log" else ""
        head = (f"Plot of {ylabel or 'a value'} against {xlabel or 'x'}{scale} "
                f"from {_num(x0)} to {_num(x1, x_unit)}")
        if ax.get_yscale() == "log":
            head += f", {ylabel or 'the value'} on a log scale"
        sentences.append(head + ". " + "; ".join(texts) + ".")
    return " ".join(sentences)


def pole_zero_text(poles, zeros, unit="1/s"):
    """An s-plane plot in words: where its poles and zeros lie.

    Parameters
    ----------
    poles, zeros : sequence of complex
        [rad/s].
    unit : str, optional

    Returns
    -------
    str
        E.g. ``"s-plane plot: poles (×) at 0 (double) and −1.45·10⁶ 1/s;
        no zeros (○)."``

    Examples
    --------
    >>> pole_zero_text([-0.05], [])
    's-plane plot: a pole (×) at −0.05 1/s; no zeros (○).'
    """
    from ee3002.plots import _groups

    def where(points):
        parts = []
        for p, n in _groups(points):
            if p.imag < 0:
                continue
            text = _num(p.real) if abs(p.imag) <= 1e-12 * max(1.0, abs(p)) else (
                f"{_num(p.real)} ± {_num(abs(p.imag))}j" if abs(p.real) > 1e-12 * abs(p)
                else f"±{_num(abs(p.imag))}j")
            if n > 1:
                text += " (double)" if n == 2 else f" ({n}-fold)"
            parts.append(text)
        if not parts:
            return ""
        return ", ".join(parts[:-1]) + (" and " if len(parts) > 1 else "") + parts[-1]

    poles, zeros = list(poles), list(zeros)
    out = []
    for points, one, many, mark in ((poles, "a pole", "poles", "×"),
                                    (zeros, "a zero", "zeros", "○")):
        if not points:
            out.append(f"no {many} ({mark})")
        else:
            out.append(f"{one if len(points) == 1 else many} ({mark}) at {where(points)} {unit}")
    return "s-plane plot: " + "; ".join(out) + "."
