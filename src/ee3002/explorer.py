"""The step-response explorer: a slider for every parameter, a live plot.

In JupyterLab the explorer is a kernel-backed ipywidgets box whose figure
is redrawn in place (one matplotlib ``Figure``, never registered with
pyplot, rendered into one ``Image`` widget).  Its rich display also carries
a ``text/html`` part, the in-page explorer of :mod:`ee3002.web`, which the
static course book shows instead: the same sliders and numbers, computed in
the browser.
"""

from __future__ import annotations

import io
import math

import numpy as np

from ee3002.metrics import step_metrics
from ee3002.printing import html_symbol

__all__ = ["Explorer", "step_explorer", "controls", "describe_metrics"]

#: Ratio ``high / low`` from which a slider is logarithmic.
LOG_RATIO = 20.0
#: Slider positions across a linear range.
LINEAR_STEPS = 1000


def controls(model, amplitude=None):
    """Descriptions of the explorer's sliders: parameters, then step size.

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
        One per slider: ``name``, ``html`` (symbol as HTML), ``unit``,
        ``description``, ``default``, ``min``, ``max`` and ``log`` (the
        slider moves through ``log10`` of the value when
        ``min > 0 and max / min >= 20``).  The last entry, named
        ``"amplitude"``, is the step size.
    """
    items = []
    for name, p in model.parameters.items():
        low, high = p.bounds
        items.append(dict(name=name, html=html_symbol(p.symbol), unit=p.unit,
                          description=p.description, default=p.default, min=low, max=high,
                          log=bool(low > 0 and high / low >= LOG_RATIO)))
    main_input = model.signals[model.inputs[0]]
    low, high = model.step_bounds
    default = model.step_amplitude if amplitude is None else float(amplitude)
    items.append(dict(name="amplitude", html=f"step in {html_symbol(main_input.symbol)}",
                      unit=main_input.unit, description=f"size of the step in {main_input.name}",
                      default=default, min=min(low, default), max=max(high, default), log=False))
    return items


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

        self.model = model
        self.output = model._check_signal(output, "output")
        self.input = model._check_signal(input, "input")
        self.curves = dict(curves or {"step response": {}})
        for label, overrides in self.curves.items():
            model.values(**{k: v for k, v in overrides.items() if k != "linear"})
        self.timepts = model.default_timepts(t_final)
        self.controls = controls(model, amplitude)
        self.sliders = {c["name"]: self._slider(widgets, c) for c in self.controls}
        self.reset_button = widgets.Button(description="Reset", icon="undo",
                                           tooltip="restore the default values")
        self.reset_button.on_click(lambda _button: self.reset())
        self.figure = Figure(figsize=(7.0, 3.6), dpi=96, layout="constrained")
        self.axes = self.figure.add_subplot()
        out = model.signals[self.output]
        self.axes.set_xlabel("time t [s]")
        self.axes.set_ylabel(f"{out.name} [{out.unit}]")
        self.axes.grid(True, alpha=0.3)
        self.lines = [self.axes.plot(self.timepts, np.zeros_like(self.timepts), label=label)[0]
                      for label in self.curves]
        if len(self.lines) > 1:
            self.axes.legend(loc="best")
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
                      readout_format=".3g", style={"description_width": "9em"},
                      layout=widgets.Layout(width="34em"), tooltip=control["description"])
        if control["log"]:
            return widgets.FloatLogSlider(value=control["default"], base=10,
                                          min=math.log10(control["min"]),
                                          max=math.log10(control["max"]),
                                          step=math.log10(control["max"] / control["min"]) / 1000,
                                          **common)
        step = (control["max"] - control["min"]) / LINEAR_STEPS
        return widgets.FloatSlider(value=control["default"], min=control["min"],
                                   max=control["max"], step=step, **common)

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
            params = {**values, **{k: v for k, v in overrides.items() if k != "linear"}}
            result.append(self.model.step(
                timepts=self.timepts, output=self.output, input=self.input,
                amplitude=self.sliders["amplitude"].value,
                linear=overrides.get("linear", True), **params))
        return result

    def update(self, change=None):
        """Recompute every curve and redraw the figure in place."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        unit = self.model.signals[self.output].unit
        lines = []
        for line, label, resp in zip(self.lines, self.curves, self.responses()):
            y = np.asarray(resp.outputs, dtype=float)
            line.set_ydata(y)
            lines.append(f"<li>{label}: {describe_metrics(step_metrics(resp.time, y), unit)}</li>")
        self.axes.relim()
        self.axes.autoscale_view()
        buffer = io.BytesIO()
        FigureCanvasAgg(self.figure).print_png(buffer)
        self.image.value = buffer.getvalue()
        self.numbers.value = f"<ul aria-live='polite'>{''.join(lines)}</ul>"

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
