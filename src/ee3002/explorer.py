"""The step-response explorer: a slider for every parameter, a live plot.

In JupyterLab the explorer is a kernel-backed ipywidgets box whose figure
is redrawn in place (one matplotlib ``Figure``, never registered with
pyplot, rendered into one ``Image`` widget).  Its rich display also carries
a ``text/html`` part, the in-page explorer of :mod:`ee3002.web`, which the
static course book shows instead: the same sliders and numbers, computed in
the browser.
"""

from __future__ import annotations

import collections
import math
import struct
import zlib

import numpy as np

from ee3002.metrics import step_metrics
from ee3002.printing import html_symbol, symbol_parts

__all__ = ["Explorer", "step_explorer", "controls", "slider_positions", "split_curve",
           "describe_metrics"]

#: Ratio ``high / low`` from which a slider is logarithmic.
LOG_RATIO = 20.0
#: Ratio ``high / default`` from which a slider that starts at 0 is
#: logarithmic above its first position (``"log0"``).
LOG0_RATIO = 50.0
#: Slider positions; position 0 is the lower bound, ``STEPS`` the upper.
STEPS = 1000
#: Rendered y axes kept per explorer, by y limits (about 1 MB each).
AXIS_LAYERS = 8


def _scale(low, high, default):
    if low > 0 and high / low >= LOG_RATIO:
        return "log", None
    if low == 0 and default > 0 and high / default >= LOG0_RATIO:
        return "log0", 10.0 ** (math.floor(math.log10(default)) - 1)
    return "linear", None


def controls(model, amplitude=None):
    """Descriptions of the explorer's sliders: parameters, then step size.

    Both explorers (ipywidgets in JupyterLab, the in-page one of
    :mod:`ee3002.web`) are built from this one description.

    Parameters
    ----------
    model : ee3002.system.Model
        The model.
    amplitude : float, optional
        Default step size, in the main input's unit; defaults to
        ``model.step_amplitude``.

    Returns
    -------
    list of dict
        One per slider: ``name``, ``symbol`` (``(base, subscript)``),
        ``html`` (the symbol as HTML), ``unit``, ``description``,
        ``default``, ``min``, ``max`` and ``scale``: ``"linear"``;
        ``"log"`` (through ``log10`` of the value, when ``min > 0`` and
        ``max / min >= 20``); or ``"log0"`` for a range from 0 whose
        default is small (``La``: 2.75 µH in 0 to 1 H): position 0 is
        exactly 0 and the others run logarithmically from ``min_positive``
        (a decade below the default's) to ``max``.  The last entry, named
        ``"amplitude"``, is the step size, over ``model.step_bounds``.
    """
    items = []
    for name, p in model.parameters.items():
        low, high = p.bounds
        scale, min_positive = _scale(low, high, p.default)
        items.append(dict(name=name, symbol=symbol_parts(p.symbol), html=html_symbol(p.symbol),
                          unit=p.unit, description=p.description, default=p.default,
                          min=low, max=high, scale=scale, min_positive=min_positive))
    main = model.signals[model.inputs[0]]
    low, high = model.step_bounds
    default = model.step_amplitude if amplitude is None else float(amplitude)
    items.append(dict(name="amplitude", symbol=symbol_parts(main.symbol),
                      html=f"step in {html_symbol(main.symbol)}", unit=main.unit,
                      description=f"size of the step in the {main.description}",
                      default=default, min=min(low, default), max=max(high, default),
                      scale="linear", min_positive=None))
    return items


def slider_positions(control):
    """The value at each of the ``STEPS + 1`` slider positions.

    Parameters
    ----------
    control : dict
        One entry of :func:`controls`.

    Returns
    -------
    numpy.ndarray
        Increasing values from ``min`` to ``max``, in the control's unit.
    """
    low, high = control["min"], control["max"]
    f = np.arange(STEPS + 1) / STEPS
    if control["scale"] == "log":
        return 10.0 ** (math.log10(low) + f * (math.log10(high) - math.log10(low)))
    if control["scale"] == "log0":
        tiny = math.log10(control["min_positive"])
        g = (np.arange(1, STEPS + 1) - 1) / (STEPS - 1)
        return np.concatenate([[0.0], 10.0 ** (tiny + g * (math.log10(high) - tiny))])
    return low + f * (high - low)


def split_curve(overrides):
    """Split a curve's overrides into the simulation flag and parameter values.

    Parameters
    ----------
    overrides : dict
        As in ``curves`` of :func:`step_explorer`: parameter values by name,
        and optionally ``"linear": False`` for the nonlinear simulation.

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


def describe_metrics(metrics, unit):
    """One line of text for the key numbers of a step response.

    Parameters
    ----------
    metrics : dict
        As returned by :func:`ee3002.metrics.step_metrics`.
    unit : str
        Unit of the response.

    Returns
    -------
    str
        E.g. ``"steady state 10 m/s, rise time 43.9 s, settling time 78.2 s,
        overshoot 0 %"``.
    """
    if not metrics["settled"]:
        return (f"not settled within the window (integrating or undamped): "
                f"final value {metrics['final']:.4g} {unit}, peak {metrics['peak']:.4g} {unit}")
    return (f"steady state {metrics['final']:.4g} {unit}, "
            f"rise time {metrics['rise_time']:.3g} s, "
            f"settling time (2 %) {metrics['settling_time']:.3g} s, "
            f"overshoot {metrics['overshoot']:.3g} %")


class Explorer:
    """Live step response of a model under a slider for each parameter.

    Parameters
    ----------
    model : ee3002.system.Model
        The model to explore.
    output, input : str, optional
        Signals to plot; default to the model's main pair.
    curves : dict, optional
        ``{label: overrides}``, one curve each.  Overrides replace slider
        values (``{"La": 0.0}``) or select the nonlinear simulation
        (``{"linear": False}``).  Default: one curve, no overrides.
    t_final : float, optional
        Plotted duration [s]; defaults to ``model.t_final``.
    amplitude : float, optional
        Default step size, in the input's unit; defaults to
        ``model.step_amplitude``.

    Attributes
    ----------
    sliders : dict
        ``{name: ipywidgets slider}`` for every parameter, and
        ``"amplitude"`` for the step size.
    reset_button : ipywidgets.Button
        Restores every slider's default.
    figure : matplotlib.figure.Figure
        The one figure, redrawn in place.
    lines : list of matplotlib.lines.Line2D
        One per curve.
    numbers : ipywidgets.HTML
        The key numbers, as text.
    widget : ipywidgets.VBox
        Everything, ready to display.
    """

    def __init__(self, model, output=None, input=None, curves=None, t_final=None,
                 amplitude=None):
        import ipywidgets as widgets
        from matplotlib.figure import Figure
        from matplotlib.ticker import MaxNLocator

        self.model = model
        self.output = model._check_signal(output, "output")
        self.input = model._check_signal(input, "input")
        self.curves = dict(curves or {"step response": {}})
        for overrides in self.curves.values():
            model.values(**split_curve(overrides)[1])
        self.timepts = model.default_timepts(t_final)
        self.controls = controls(model, amplitude)
        self.sliders = {c["name"]: self._slider(widgets, c) for c in self.controls}
        self.reset_button = widgets.Button(description="Reset", icon="undo",
                                           tooltip="restore the default values")
        self.reset_button.on_click(lambda _button: self.reset())
        self.figure = Figure(figsize=(7.0, 3.6), dpi=96)
        # Fixed layout; with several curves, room above the plot for the legend.
        self.figure.subplots_adjust(left=0.13, right=0.97, bottom=0.14,
                                    top=0.95 if len(self.curves) == 1 else 0.9)
        self.axes = self.figure.add_subplot()
        out = model.signals[self.output]
        self.axes.set_xlabel("time t [s]")
        self.axes.set_ylabel(f"{out.name} [{out.unit}]")
        self.axes.grid(True, alpha=0.3)
        # About five intervals, as the in-page explorer: each tick label costs
        # ~1 ms whenever the y range changes (see _render).
        self.axes.yaxis.set_major_locator(MaxNLocator(nbins=5, steps=[1, 2, 2.5, 5, 10]))
        self.lines = [self.axes.plot(self.timepts, np.zeros_like(self.timepts), label=label)[0]
                      for label in self.curves]
        if len(self.lines) > 1:
            # Above the plot, right-aligned, as in the in-page explorer: it
            # never hides a curve and is drawn once, with the static layer.
            self.axes.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), ncols=len(self.lines),
                             frameon=False, borderaxespad=0.2)
        self._canvas = self._static = self._static_key = None
        self._axis_layers = collections.OrderedDict()
        self.image = widgets.Image(format="png", layout=widgets.Layout(max_width="100%"))
        self.numbers = widgets.HTML()
        for slider in self.sliders.values():
            slider.observe(self.update, names="value")
        self.widget = widgets.VBox([
            widgets.HTML(f"<b>{model.title}</b>: step response of {out.name}"),
            *self.sliders.values(), self.reset_button, self.image, self.numbers])
        self.update()

    @staticmethod
    def _slider(widgets, control):
        label = f"{control['html']} [{control['unit']}]" if control["unit"] else control["html"]
        common = dict(description=label, description_allow_html=True, continuous_update=True,
                      style={"description_width": "9em"}, layout=widgets.Layout(width="34em"),
                      tooltip=control["description"])
        low, high = control["min"], control["max"]
        if control["scale"] == "log0":
            grid = sorted(set(slider_positions(control).tolist()) | {control["default"]})
            return widgets.SelectionSlider(options=[(f"{v:.3g}", v) for v in grid],
                                           value=control["default"], **common)
        if control["scale"] == "log":
            return widgets.FloatLogSlider(value=control["default"], base=10,
                                          min=math.log10(low), max=math.log10(high),
                                          step=math.log10(high / low) / STEPS,
                                          readout_format=".3g", **common)
        return widgets.FloatSlider(value=control["default"], min=low, max=high,
                                   step=(high - low) / STEPS, readout_format=".3g", **common)

    def values(self):
        """Current parameter values from the sliders.

        Returns
        -------
        dict
            ``{name: float}`` for every parameter (not the step size).
        """
        return {n: s.value for n, s in self.sliders.items() if n != "amplitude"}

    def responses(self):
        """Step responses at the current slider values, one per curve.

        Returns
        -------
        list of control.TimeResponseData
        """
        values = self.values()
        result = []
        for overrides in self.curves.values():
            linear, params = split_curve(overrides)
            result.append(self.model.step(
                timepts=self.timepts, output=self.output, input=self.input,
                amplitude=self.sliders["amplitude"].value, linear=linear,
                stop=None if linear else self.model.explorer_stop, **{**values, **params}))
        return result

    def update(self, change=None):
        """Recompute every curve and redraw the figure in place."""
        unit = self.model.signals[self.output].unit
        lines = []
        for line, label, resp in zip(self.lines, self.curves, self.responses()):
            y = np.asarray(resp.outputs, dtype=float)
            line.set_ydata(y)
            note = resp.note or describe_metrics(step_metrics(resp.time, y), unit)
            lines.append(f"<li>{label}: {note}</li>")
        self.axes.set_ylim(*self._round_limits())
        self.image.value = self._render()
        self.numbers.value = f"<ul aria-live='polite'>{''.join(lines)}</ul>"

    # ------------------------------------------------------------- drawing
    # A full matplotlib draw of this figure is mostly the layout and
    # rasterising of text (~1 ms a tick label), and PIL's PNG encoder spends
    # longer on its adaptive row filters than on compressing.  So the figure
    # is drawn in layers: everything but the y axis, curves and spines once
    # (x axis, labels, legend); the y axis over it once per y range (rounded
    # to ticks, the last AXIS_LAYERS kept); then, every update, the curves
    # and spines on a copy of that layer.  The pixels are those of a full
    # draw, in matplotlib's z-order.

    def _round_limits(self):
        """y limits on tick marks around every curve (as in the in-page
        explorer), so that the axis stays put under small slider moves."""
        finite = [y[np.isfinite(y)] for y in
                  (np.asarray(line.get_ydata(), dtype=float) for line in self.lines)]
        finite = [y for y in finite if y.size]
        if not finite:
            return -1.0, 1.0
        locator = self.axes.yaxis.get_major_locator()
        lo, hi = locator.nonsingular(min(float(y.min()) for y in finite),
                                     max(float(y.max()) for y in finite))
        ticks = locator.tick_values(lo, hi)
        return float(ticks[0]), float(ticks[-1])

    def _render(self):
        """The figure as PNG bytes, redrawn through the cached layers."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        if self._canvas is None:
            self._canvas = FigureCanvasAgg(self.figure)
        canvas, axes = self._canvas, self.axes
        static_key = (tuple(self.figure.bbox.size), axes.get_xlim())
        if self._static_key != static_key:
            layered = [axes.yaxis, *self.lines, *axes.spines.values()]
            for artist in layered:
                artist.set_visible(False)
            try:
                canvas.draw()
            finally:
                for artist in layered:
                    artist.set_visible(True)
            self._static = canvas.copy_from_bbox(self.figure.bbox)
            self._static_key = static_key
            self._axis_layers.clear()
        axis_key = axes.get_ylim()
        if axis_key in self._axis_layers:
            self._axis_layers.move_to_end(axis_key)
            canvas.restore_region(self._axis_layers[axis_key])
        else:
            canvas.restore_region(self._static)
            axes.draw_artist(axes.yaxis)
            self._axis_layers[axis_key] = canvas.copy_from_bbox(self.figure.bbox)
            if len(self._axis_layers) > AXIS_LAYERS:
                self._axis_layers.popitem(last=False)
        for line in self.lines:
            axes.draw_artist(line)
        for spine in axes.spines.values():
            axes.draw_artist(spine)
        return _png(np.asarray(canvas.buffer_rgba()))

    def reset(self):
        """Restore every slider to its default; the plot follows."""
        for control in self.controls:
            self.sliders[control["name"]].value = control["default"]

    def spec(self):
        """The in-page explorer's description (see :mod:`ee3002.web`)."""
        from ee3002.web import explorer_spec

        return explorer_spec(self.model, output=self.output, input=self.input,
                             curves=self.curves, t_final=float(self.timepts[-1]),
                             amplitude=self.controls[-1]["default"])

    def _repr_mimebundle_(self, **kwargs):
        from ee3002.web import explorer_html

        bundle = self.widget._repr_mimebundle_(**kwargs)
        bundle["text/html"] = explorer_html(self.spec())
        return bundle


def _png(rgba, level=1):
    """PNG bytes of an ``(h, w, 4)`` uint8 RGBA image: no row filters, zlib
    level 1.  A plot is mostly flat colour, so this is about as small as
    PIL's default PNG (~30 kB against ~25 kB) in a quarter of the time."""
    height, width, _ = rgba.shape
    rows = np.empty((height, 4 * width + 1), dtype=np.uint8)
    rows[:, 0] = 0
    rows[:, 1:] = rgba.reshape(height, 4 * width)

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data)))

    return (b"\x89PNG\r\n\x1a\n"
            + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows.tobytes(), level)) + chunk(b"IEND", b""))


def step_explorer(model, output=None, input=None, curves=None, t_final=None, amplitude=None):
    """Sliders for every parameter of `model` and a live step-response plot.

    Parameters
    ----------
    model : ee3002.system.Model or str
        The model, or its name.
    output, input : str, optional
        Signals to plot; default to the model's main pair.
    curves : dict, optional
        ``{label: overrides}``; e.g. ``{"linearised": {}, "nonlinear":
        {"linear": False}}`` for the pendulum, ``{"with La": {}, "La = 0":
        {"La": 0.0}}`` for the DC motor.
    t_final : float, optional
        Plotted duration [s].
    amplitude : float, optional
        Default step size, in the input's unit.

    Returns
    -------
    Explorer
        Displays as live widgets in JupyterLab and as the in-page
        explorer in the static book.
    """
    if isinstance(model, str):
        from ee3002.catalog import model as lookup

        model = lookup(model)
    return Explorer(model, output=output, input=input, curves=curves, t_final=t_final,
                    amplitude=amplitude)
