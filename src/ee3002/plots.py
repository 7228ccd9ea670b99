"""Static figures for the notebooks and the book: step, poles and zeros, Bode.

Each function returns a new :class:`matplotlib.figure.Figure` that is not
registered with pyplot, so nothing piles up; a notebook shows it as the
last expression of a cell.
"""

from __future__ import annotations

import numpy as np

__all__ = ["step_figure", "pole_zero_figure", "bode_figure", "SVGFigure", "new_figure",
           "time_axis", "value_axis", "style_axes", "step_timepts", "symbol_label", "FONT_SIZE"]

#: Base font size of every figure [pt]: a 6.4-inch figure shown 360 px wide
#: (a phone) keeps tick labels near 8 px and labels near 10 px.
FONT_SIZE = 13

from matplotlib.figure import Figure as _Figure  # noqa: E402


class SVGFigure(_Figure):
    """A matplotlib figure that a notebook shows as SVG.

    IPython's inline backend gives every figure a PNG; this class adds
    ``_repr_svg_``, which JupyterLab and the book (myst-nb prefers
    ``image/svg+xml`` to ``image/png``) show instead: vector graphics stay
    sharp at any width, a 360 px phone included.  The SVG has an opaque
    white background, a light card on a dark page.

    The figure's alt text travels inside the SVG as its ``<title>`` (the
    book's ``ee3002_figures`` extension makes it the image's ``alt``):
    the figure's label (``fig.set_label``) when one is set, as drawings,
    block diagrams and pole-zero maps do; otherwise, for a figure made by
    :func:`new_figure`, a description of its curves computed at display
    time (:func:`ee3002.alt.describe`), so a curve added after the figure
    was made is described too.
    """

    #: Describe the curves in the alt text when no label is set.
    describe_curves = False
    #: Width [CSS px] the SVG asks to be shown at (its ``width`` attribute),
    #: when narrower than the figure; ``None``: the figure's own width.  A
    #: narrow column still shrinks it (``max-width: 100%``).
    display_width = None

    def alt_text(self):
        """The figure's alt text.

        Returns
        -------
        str
            The label if set, else (``describe_curves``) the computed
            description of the curves, else ``""``.
        """
        if self.get_label():
            return self.get_label()
        if self.describe_curves:
            from ee3002.alt import describe

            return describe(self)
        return ""

    def to_svg(self):
        """The figure as SVG text (white background, no date stamp).

        Returns
        -------
        str
        """
        import io

        import matplotlib

        buf = io.StringIO()
        # Computer Modern maths, like the page's MathJax
        with matplotlib.rc_context({"mathtext.fontset": "cm", "svg.hashsalt": "ee3002"}):
            self.savefig(buf, format="svg", facecolor="white", metadata={"Date": None})
        svg = buf.getvalue()
        natural = self.get_figwidth() * 96.0
        if self.display_width is not None and self.display_width < natural:
            import re

            scale = self.display_width / natural
            # the root's size only; the viewBox keeps the drawing's coordinates
            svg = re.sub(r'(<svg [^>]*?)width="([\d.]+)pt" height="([\d.]+)pt"',
                         lambda m: (f'{m.group(1)}width="{float(m.group(2)) * 4 / 3 * scale:.1f}px" '
                                    f'height="{float(m.group(3)) * 4 / 3 * scale:.1f}px"'),
                         svg, count=1)
        alt = self.alt_text()
        if alt:
            from xml.sax.saxutils import escape

            # the first child of the root <svg>: the SVG's accessible name
            head, sep, rest = svg.partition("<svg ")
            tag_end = rest.index(">") + 1
            svg = (head + sep + rest[:tag_end] + f"\n <title>{escape(alt)}</title>"
                   + rest[tag_end:])
        return svg

    def _repr_svg_(self):
        return self.to_svg()


def new_figure(width=6.4, height=3.4, **kwargs):
    """A new :class:`SVGFigure` not registered with pyplot.

    Parameters
    ----------
    width, height : float, optional
        Size [inch] at 96 dpi.
    **kwargs
        Passed to :class:`matplotlib.figure.Figure` (default
        ``layout="constrained"``).

    Returns
    -------
    SVGFigure
    """
    fig = SVGFigure(figsize=(width, height), dpi=96, **{"layout": "constrained", **kwargs})
    fig.describe_curves = True
    return fig


def _figure(width=6.4, height=3.4):
    return new_figure(width, height)


#: SI prefixes for the time axis: (largest duration [s], prefix, scale).
_TIME_PREFIXES = ((1e-6, "ns", 1e-9), (1e-3, "µs", 1e-6), (1.0, "ms", 1e-3))


def time_axis(ax, t_end):
    """Label `ax`'s x axis as time with an SI prefix fitted to `t_end`.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    t_end : float
        Longest time shown [s].

    Returns
    -------
    float
        Seconds per axis unit: divide times [s] by it before plotting
        (``1e-3`` for ms).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot()
    >>> time_axis(ax, 2e-3), ax.get_xlabel()
    (0.001, 'time $t$ [ms]')
    """
    unit, scale = "s", 1.0
    for limit, prefix, factor in _TIME_PREFIXES:
        if t_end < limit:
            unit, scale = prefix, factor
            break
    ax.set_xlabel(f"time $t$ [{unit}]")
    ax.set_xlim(0.0, t_end / scale)
    return scale


def value_axis(ax, values, unit, symbol):
    """Label `ax`'s y axis ``symbol [unit]``, SI-prefixed to the values' size.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    values : array_like
        The values to plot, in `unit`.
    unit : str
        Their unit; prefixes apply to the units of :func:`ee3002.glue.si`
        (``mrad``, ``mm``, ``mV``...).
    symbol : str
        Mathtext of the quantity, e.g. ``"$\\theta_{2}$"``.

    Returns
    -------
    float
        Units per axis unit: divide the values by it before plotting.
    """
    from ee3002.glue import _PREFIXED, _PREFIXES

    peak = float(np.max(np.abs(values))) if np.size(values) else 0.0
    scale, prefix = 1.0, ""
    if unit in _PREFIXED and peak > 0 and (peak < 0.5 or peak >= 5e3):
        for factor, name in reversed(_PREFIXES):
            if peak >= 0.5 * factor:
                scale, prefix = factor, name
                break
    ax.set_ylabel(f"{symbol} [{prefix}{unit}]" if unit else symbol)
    return scale


def style_axes(ax):
    """Grid, tick and label sizes of every figure (:data:`FONT_SIZE`).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    """
    ax.grid(True, which="major", alpha=0.35)
    ax.tick_params(labelsize=FONT_SIZE - 1)
    ax.xaxis.label.set_size(FONT_SIZE)
    ax.yaxis.label.set_size(FONT_SIZE)
    ax.title.set_size(FONT_SIZE)


def symbol_label(model, name, unit=False):
    """Mathtext of a model's signal or parameter, for labels and legends.

    Parameters
    ----------
    model : ee3002.system.Model
    name : str
        Signal or parameter name (``"omega_load"``).
    unit : bool, optional
        Append `` [unit]``.

    Returns
    -------
    str
        E.g. ``"$\\omega_{L}$ [rad/s]"``.

    Raises
    ------
    ValueError
        For a name the model does not have.

    Examples
    --------
    >>> import ee3002
    >>> print(symbol_label(ee3002.model("gear_motor"), "omega_load", unit=True))
    $\\omega_{L}$ [rad/s]
    """
    from ee3002.printing import latex

    item = model.signals.get(name) or model.parameters.get(name)
    if item is None:
        raise ValueError(f"model {model.name!r} has no signal or parameter {name!r}; it "
                         f"has: {', '.join([*model.signals, *model.parameters])}")
    text = f"${latex(item.symbol)}$"
    return text + _unit(item.unit) if unit else text


def _tex(model, name):
    return symbol_label(model, name)


def _transform_tex(model, output, input):
    from ee3002.derive import _transform
    from ee3002.printing import latex

    y = latex(_transform(model.signals[output].symbol))
    u = latex(_transform(model.signals[input].symbol))
    return f"${y}/{u}$"


def _unit(unit):
    return f" [{unit}]" if unit else ""


def step_timepts(model, t_final=None, per_period=60, min_points=None, **params):
    """Time points dense enough to draw every oscillation smoothly.

    The spacing is a power of two [s], so that every sample ``k dt`` is
    exact and the grid is exactly uniform: :meth:`ee3002.system.Model.step`
    then takes its fast route (one matrix exponential; a ``linspace`` grid
    of 20001 points fails its uniformity test by rounding and costs 20000
    exponentials, 36 s against 0.1 s, measured on the cruise control).

    Parameters
    ----------
    model : ee3002.system.Model
    t_final : float, optional
        Duration [s]; defaults to ``model.t_final``.  The grid ends at or
        just past it.
    per_period : int, optional
        Samples per period of the fastest oscillating pole.
    min_points : int, optional
        At least this many points; default :data:`ee3002.system.N_TIMEPTS`.
    **params : float
        Parameter values by name.

    Returns
    -------
    numpy.ndarray
        ``dt * arange(n)``, about `min_points` to 20001 points.
    """
    from ee3002.system import N_TIMEPTS

    t_final = model.t_final if t_final is None else float(t_final)
    a = model.ss_matrices(**params)[0]
    freq = float(np.max(np.abs(np.linalg.eigvals(a).imag))) if a.size else 0.0
    wanted = t_final / ((min_points or N_TIMEPTS) - 1)
    if freq > 0:
        wanted = min(wanted, 2 * np.pi / freq / per_period)
    dt = 2.0 ** np.floor(np.log2(wanted))
    while np.ceil(t_final / dt) + 1 > 20001:
        dt *= 2.0
    return dt * np.arange(int(np.ceil(t_final / dt)) + 1)


def step_figure(model, output=None, input=None, amplitude=None, curves=None, t_final=None,
                **params):
    """Step response(s) of a model as a figure.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    output, input : str, optional
        Signals; default to the model's main pair.
    amplitude : float, optional
        Step size in the input's unit; defaults to ``model.step_amplitude``.
    curves : dict, optional
        ``{label: overrides}`` as for :func:`ee3002.explorer.step_explorer`.
    t_final : float, optional
        Duration [s]; defaults to ``model.t_final``.
    **params : float
        Parameter values by name; defaults fill the rest.

    Returns
    -------
    SVGFigure
        Time axis with an SI prefix, the output's symbol and unit on the y
        axis, sampled densely enough for the fastest oscillation
        (:func:`step_timepts`).
    """
    from ee3002.glue import si

    output = model._check_signal(output, "output")
    input = model._check_signal(input, "input")
    amplitude = model.step_amplitude if amplitude is None else amplitude
    t_final = model.t_final if t_final is None else float(t_final)
    fig = _figure()
    ax = fig.add_subplot()
    scale = time_axis(ax, t_final)
    from ee3002.explorer import split_curve

    responses = []
    for label, overrides in (curves or {None: {}}).items():
        linear, changed = split_curve(overrides)
        values = {**params, **changed}
        resp = model.step(timepts=step_timepts(model, t_final, **values), output=output,
                          input=input, amplitude=amplitude, linear=linear, **values)
        responses.append((label, resp))
    out, inp = model.signals[output], model.signals[input]
    y_scale = value_axis(ax, np.concatenate([r.outputs for _, r in responses]), out.unit,
                         _tex(model, output))
    for label, resp in responses:
        ax.plot(resp.time / scale, resp.outputs / y_scale, label=label)
    ax.set_title(f"{model.title}: {_tex(model, output)} after a "
                 f"{si(amplitude, inp.unit)} step in {_tex(model, input)}")
    style_axes(ax)
    if curves:
        ax.legend(loc="best", fontsize=FONT_SIZE - 2)
    return fig


def _groups(points, tol=1e-6):
    """Distinct points with their multiplicity."""
    groups = []
    for p in points:
        for g in groups:
            if abs(p - g[0]) <= tol * max(1.0, abs(g[0])):
                g[1] += 1
                break
        else:
            groups.append([complex(p), 1])
    return [(complex(p), n) for p, n in groups]


def pole_zero_figure(model, output=None, input=None, **params):
    """Poles (×) and zeros (○) of one transfer function in the s-plane.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    output, input : str, optional
        Signals; default to the model's main pair.
    **params : float
        Parameter values by name; defaults fill the rest.

    Returns
    -------
    SVGFigure
        Markers never clipped; a pole or zero of multiplicity ``n > 1``
        carries "×n"; when the magnitudes span more than two decades the
        axes are symmetric-logarithmic (linear near 0), so poles decades
        apart (the DC motor's -60 and -1.45e6 1/s) are both visible, and
        every pole and zero is labelled with its value.
    """
    from ee3002.glue import number

    g = model.tf(output, input, **params)
    poles, zeros = g.poles(), g.zeros()
    fig = _figure(5.6, 4.0)
    ax = fig.add_subplot()
    ax.axhline(0, color="0.5", lw=0.8, zorder=0)
    ax.axvline(0, color="0.5", lw=0.8, zorder=0)
    everything = np.concatenate([poles, zeros])
    mags = np.abs(everything[np.abs(everything) > 0])
    wide = mags.size > 1 and mags.max() / mags.min() > 100
    for points, marker, name in ((poles, "x", "poles"), (zeros, "o", "zeros")):
        if not len(points):
            continue
        groups = _groups(points)
        xs = np.array([p.real for p, _ in groups])
        ys = np.array([p.imag for p, _ in groups])
        style = {"ms": 11, "mew": 2.2, "clip_on": False, "zorder": 3, "ls": "none"}
        if marker == "o":
            style["mfc"] = "none"
        ax.plot(xs, ys, marker, label=f"{name} ({len(points)})", **style)
        for (p, n), x, y in zip(groups, xs, ys):
            text = (f"×{n}  " if n > 1 else "") + (number(p.real) if abs(p.imag) < 1e-12
                                                  else f"{number(p.real)} ± j{number(abs(p.imag))}")
            if wide or n > 1:
                if y < 0 and any(abs(q.imag + y) < 1e-9 and q.imag > 0 for q, _ in groups):
                    continue  # label the pair once
                ax.annotate(text, (x, y), xytext=(6, 8), textcoords="offset points",
                            fontsize=FONT_SIZE - 2, clip_on=False)
    if wide:
        lin = 10.0 ** np.floor(np.log10(float(mags.min())) - 1)
        ax.set_xscale("symlog", linthresh=lin, linscale=0.4)
        if np.any(np.abs(everything.imag) > 0):
            ax.set_yscale("symlog", linthresh=lin, linscale=0.4)
        top = int(np.ceil(np.log10(float(mags.max()))))
        step = max(1, (top - int(np.log10(lin))) // 3)
        decades = [10.0 ** k for k in range(top, int(np.log10(lin)), -step)]
        if np.any(everything.real < 0):
            ax.set_xticks(sorted([-d for d in decades] + [0.0]
                                 + [d for d in decades if np.any(everything.real > 0)]))
        note = f"symmetric log scale (linear for |value| < {number(lin)})"
        ax.text(0.01, 0.01, note, transform=ax.transAxes, fontsize=FONT_SIZE - 4,
                color="0.3", va="bottom")
    ax.margins(0.15)
    if not np.any(np.abs(everything.imag) > 0):
        ax.set_ylim(-1.0, 1.0)          # all on the real axis
        ax.set_yticks([0.0])
    if not np.any(np.abs(everything) > 0):
        ax.set_xlim(-1.0, 1.0)          # all at the origin
    ax.set_xlabel(r"real part $\sigma$ [1/s]")
    ax.set_ylabel(r"imaginary part $\omega$ [rad/s]")
    ax.set_title(f"{model.title}: poles and zeros of "
                 f"{_transform_tex(model, g.output_labels[0], g.input_labels[0])}")
    style_axes(ax)
    ax.legend(loc="best", fontsize=FONT_SIZE - 2)
    from ee3002.alt import pole_zero_text

    fig.set_label(pole_zero_text(poles, zeros))
    return fig


def _phase(g, omega, response):
    """Unwrapped phase [deg], on the branch set by the low-frequency form.

    At low frequency ``G(jω) ~ K / (jω)^n`` with ``n`` the excess of poles
    over zeros at the origin, so the phase starts at ``-90 n`` degrees, plus
    180 when ``K < 0``; ``np.unwrap`` alone starts wherever ``np.angle``
    happens to land (+180 for a double integrator instead of -180).  The
    tests check it against the sum of the zeros' and poles' angles.
    """
    tiny = 1e-9 * max(1.0, float(omega[0]))
    n = int(np.sum(np.abs(g.poles()) < tiny)) - int(np.sum(np.abs(g.zeros()) < tiny))
    low = response[0] * (1j * omega[0]) ** n
    start = -90.0 * n + (180.0 if low.real < 0 else 0.0)
    phase = np.degrees(np.unwrap(np.angle(response)))
    return phase + 360.0 * np.round((start - phase[0]) / 360.0)


def bode_figure(model, pairs=None, omega=None, curves=None, **params):
    """Bode magnitude (and phase) of one or more transfer functions.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    pairs : sequence of (output, input), optional
        Transfer functions to plot; default the main pair.
    omega : array_like, optional
        Frequencies [rad/s]; default spans two decades beyond the poles.
    curves : dict, optional
        ``{label: overrides}`` of parameter values, one curve per label
        and pair.
    **params : float
        Parameter values by name; defaults fill the rest.

    Returns
    -------
    SVGFigure
        Magnitude (log scale) over the unwrapped phase in degrees, which
        starts on the low-frequency branch (:func:`_phase`).
    """
    pairs = pairs or [(None, None)]
    curves = curves or {"": {}}
    systems = [(f"{label} " if label else "", model.tf(o, i, **{**params, **over}))
               for label, over in curves.items() for o, i in pairs]
    if omega is None:
        poles = np.concatenate([np.abs(g.poles()) for _, g in systems] + [np.array([])])
        poles = poles[poles > 0]
        low, high = (poles.min(), poles.max()) if poles.size else (1.0, 1.0)
        omega = np.logspace(np.log10(low) - 2, np.log10(high) + 2, 2000)
    omega = np.asarray(omega, dtype=float)
    fig = _figure(6.4, 5.2)
    mag_ax, phase_ax = fig.subplots(2, 1, sharex=True)
    for label, g in systems:
        response = g(1j * omega)
        name = f"{label}{_transform_tex(model, g.output_labels[0], g.input_labels[0])}"
        mag_ax.loglog(omega, np.abs(response), label=name)
        phase_ax.semilogx(omega, _phase(g, omega, response), label=name)
    mag_ax.set_ylabel(r"magnitude $|G(j\omega)|$")
    phase_ax.set_ylabel(r"phase $\angle G(j\omega)$ [°]")
    phase_ax.set_xlabel(r"frequency $\omega$ [rad/s]")
    phase_ax.yaxis.set_major_locator(__import__("matplotlib.ticker", fromlist=["x"])
                                     .MultipleLocator(90))
    mag_ax.set_title(f"{model.title}: frequency response")
    for ax in (mag_ax, phase_ax):
        style_axes(ax)
        ax.grid(True, which="both", alpha=0.25)
    mag_ax.legend(loc="best", fontsize=FONT_SIZE - 2)
    return fig
