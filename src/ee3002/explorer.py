"""The step-response explorer in JupyterLab: sliders, live plots, key numbers.

Built from the UI-neutral description of :mod:`ee3002.explorer_description`
(which the in-page explorer of :mod:`ee3002.web` shares): a slider for every
parameter and for the step in every input, the step responses of one or
more outputs in a window that follows the dynamics, a log-polar pole-zero
map and, on request, a Bode view, with the key numbers of
:func:`ee3002.metrics.key_numbers` in words.  In JupyterLab it is a
kernel-backed ipywidgets box whose one matplotlib ``Figure`` (never
registered with pyplot) is redrawn in place into an ``Image`` widget; its
rich display also carries a ``text/html`` part, the in-page explorer, which
the static course book shows instead.
"""

from __future__ import annotations

import html
import math
import struct
import zlib

import numpy as np

from ee3002 import explorer_description as desc
from ee3002.blas import single_threaded
from ee3002.explorer_description import slider_positions, split_curve  # noqa: F401 (API)
from ee3002.metrics import key_numbers

__all__ = ["Explorer", "step_explorer", "evaluate"]

#: Curve colours, as the page's (light theme).
COLOURS = ("#1f77b4", "#d95f02", "#2ca02c", "#9467bd")
DASHES = ("-", "--", ":", "-.")
#: Rendered layers kept per group of pieces (an axis's labels, a plot's grid,
#: the pole-zero rings: see ``Explorer._render``), by what they depend on.
AXIS_LAYERS = 8
WIDEST_TICK = "\u22121000"   # what the layout leaves room for left of a plot
WIDEST_POWER = r"$\mathdefault{10^{-10}}$"   # and under a log axis


def parameter_values(description, values):
    """Parameter values from slider values, with a tie applied.

    Parameters
    ----------
    description : dict
        From :func:`ee3002.explorer_description.describe`.
    values : dict
        ``{slider name: value}``, plus ``"tied": bool``.

    Returns
    -------
    dict
        ``{parameter name: value}``.
    """
    params = {s["name"]: values[s["name"]] for s in description["sliders"]
              if s["kind"] == "parameter"}
    tie = description["tie"]
    if tie and values.get("tied", True):
        params[tie[1]] = params[tie[0]]
    return params


@single_threaded
def evaluate(model, description, values, span=None):
    """Every curve, output and key number of an explorer at given values.

    Parameters
    ----------
    model : ee3002.system.Model
    description : dict
        From :func:`ee3002.explorer_description.describe`.
    values : dict
        ``{slider name: value}`` (parameters, and each input's step by the
        input's name), plus ``"tied"`` (bool) when the description ties two
        parameters.
    span : float, optional
        Window [s]; default the description's ``t_final``, else the window
        that follows the dynamics (:func:`ee3002.explorer_description.time_window`).

    Returns
    -------
    dict
        ``time`` [s]; ``y``: ``[curve][output]`` arrays (clipped to the
        rails); ``numbers``: ``[curve][output]`` key-number dicts;
        ``systems``: ``[curve][output]`` lists of ``(input, control.TransferFunction)``;
        ``t_final`` [s].
    """
    params = parameter_values(description, values)
    steps = {s["name"]: float(values[s["name"]]) for s in description["sliders"]
             if s["kind"] == "step"}
    inputs = [i["name"] for i in description["inputs"]]
    outputs = [o["name"] for o in description["outputs"]]
    systems, windows = [], []
    for curve in description["curves"]:
        here = {**params, **curve["overrides"]}
        per_output = []
        for o in outputs:
            pairs = [(i, model.tf(o, i, **here)) for i in inputs]
            per_output.append(pairs)
            active = [g for i, g in pairs if steps[i] != 0] or [pairs[0][1]]
            poles = np.concatenate([np.asarray(g.poles()) for g in active])
            windows.append(desc.time_window(poles, description["model_t_final"]))
        systems.append(per_output)
    t_final = span or description["t_final"] or max(windows)
    time = np.linspace(0.0, float(t_final), description["n_points"])
    ys, numbers = [], []
    for curve, per_output in zip(description["curves"], systems):
        here = {**params, **curve["overrides"]}
        curve_y, curve_numbers = [], []
        for o, pairs in zip(outputs, per_output):
            stop = None
            if not curve["linear"]:
                # a curve that leaves the model's bound (the pendulum over the
                # top) ends there: NaN after, as the page's
                response = model.step(timepts=time, output=o, input=inputs[0],
                                      amplitude=steps[inputs[0]], linear=False,
                                      stop=getattr(model, "explorer_stop", None), **here)
                y = np.asarray(response.outputs, dtype=float)
                stop = response.stopped
            else:
                y = np.zeros_like(time)
                for i in inputs:
                    if steps[i] != 0:
                        y = y + np.asarray(model.step(timepts=time, output=o, input=i,
                                                      amplitude=steps[i], **here).outputs,
                                           dtype=float)
            rails = description["rails"].get(o)
            if rails:
                y = np.clip(y, rails[0], rails[1])
            curve_y.append(y)
            curve_numbers.append(key_numbers(time, y, pairs, steps, rails=rails, stopped=stop))
        ys.append(curve_y)
        numbers.append(curve_numbers)
    return {"time": time, "y": ys, "numbers": numbers, "systems": systems,
            "t_final": float(t_final)}


class Explorer:
    """Live step responses of a model under a slider for each parameter and input.

    Parameters
    ----------
    model : ee3002.system.Model
        The model to explore.
    outputs : str or sequence of str, optional
        Outputs shown (outputs of one unit share a plot); default the
        model's explorer default, else its main output.
    curves : dict, optional
        ``{label: overrides}``, one curve each: slider values replaced
        (``{"La": 0.0}``) or the nonlinear simulation (``{"linear": False}``).
    t_final : float, optional
        A fixed window [s]; default: the window follows the dynamics.
    steps : dict, optional
        ``{input: default step}``; the main input defaults to
        ``model.step_amplitude``, the others to 0.
    views : sequence of str, optional
        ``"step"``, ``"poles"``, ``"bode"``; default step and poles.
    rails, tie : optional
        As for :func:`ee3002.explorer_description.describe`.
    output : str, optional
        One output (the same as ``outputs=output``).
    amplitude : float, optional
        The main input's default step (the same as ``steps={main: amplitude}``).

    Attributes
    ----------
    description : dict
        The UI-neutral description both front-ends are built from.
    sliders : dict
        ``{name: ipywidgets slider}``: every parameter, then every input's step.
    values : dict
        Every slider's value, SI units (read-only view; use :meth:`set`).
    key_numbers : dict
        The first curve's first output's key numbers.
    figure : matplotlib.figure.Figure
        The one figure, redrawn in place.
    lines : list of matplotlib.lines.Line2D
        The step-response curves: per curve, per output shown.
    result : dict
        The last :func:`evaluate` (time, curves, key numbers of every curve
        and output).
    widget : ipywidgets.VBox
        Everything, ready to display.
    """

    def __init__(self, model, outputs=None, curves=None, t_final=None, steps=None, views=None,
                 rails=None, tie=None, output=None, amplitude=None):
        import ipywidgets as widgets

        if output is not None:
            outputs = output if outputs is None else outputs
        if amplitude is not None:
            steps = {model.inputs[0]: float(amplitude), **(steps or {})}
        self.model = model
        self.description = desc.describe(model, outputs=outputs, curves=curves, t_final=t_final,
                                          steps=steps, views=views, rails=rails, tie=tie)
        self.output = self.description["outputs"][0]["name"]
        self.span = None
        self.sliders = {s["name"]: self._slider(widgets, s) for s in self.description["sliders"]}
        tie = self.description["tie"]
        self.tie_box = None
        if tie:
            self.tie_box = widgets.Checkbox(value=True, indent=False,
                                            description=f"tie {tie[0]} = {tie[1]} (equal in SI units)")
            self.tie_box.observe(self._tie_changed, names="value")
        self.span_box = widgets.BoundedFloatText(value=0.0, min=0.0, max=1e6,
                                                 description="window [s]",
                                                 tooltip="0: follow the dynamics",
                                                 layout=widgets.Layout(width="16em"))
        self.span_box.observe(lambda change: self.set(span=change["new"] or None), names="value")
        self.reset_button = widgets.Button(description="Reset", icon="undo",
                                           tooltip="restore the default values")
        self.reset_button.on_click(lambda _button: self.reset())
        self._build_figure()
        self.image = widgets.Image(format="png", layout=widgets.Layout(max_width="100%"))
        self.numbers = widgets.HTML()
        self._quiet = False
        for slider in self.sliders.values():
            slider.observe(self.update, names="value")
        out_names = ", ".join(o["html"] for o in self.description["outputs"])
        extras = [self.tie_box] if self.tie_box else []
        # readouts in engineering notation (100 nF, 2.75 µH), not the widgets' own
        self.readouts = {n: widgets.HTML(layout=widgets.Layout(width="11em"))
                         for n in self.sliders}
        self._rows = {n: widgets.HBox([self.sliders[n], self.readouts[n]]) for n in self.sliders}
        self.widget = widgets.VBox([
            widgets.HTML(f"<b>{html.escape(model.title)}</b>: step response of {out_names}"),
            *self._rows.values(), *extras,
            widgets.HBox([self.reset_button, self.span_box]), self.image, self.numbers])
        self._tie_changed()
        self.update()

    # ------------------------------------------------------------- widgets
    @staticmethod
    def _slider(widgets, s):
        symbol = s["html"]
        label = f"{symbol} [{s['unit']}]" if s["unit"] else symbol
        common = dict(description=label, description_allow_html=True, continuous_update=True,
                      style={"description_width": "9em"}, layout=widgets.Layout(width="34em"),
                      tooltip=s["description"], readout=False)
        low, high = s["min"], s["max"]
        if s["scale"] == "log0":
            grid = sorted(set(slider_positions(s).tolist()) | {s["default"]})
            slider = widgets.SelectionSlider(options=[(desc.engineering(v, s["unit"]), v)
                                                      for v in grid],
                                             value=s["default"], **{**common, "readout": True})
        elif s["scale"] == "log":
            slider = widgets.FloatLogSlider(value=s["default"], base=10, min=math.log10(low),
                                            max=math.log10(high),
                                            step=math.log10(high / low) / desc.STEPS, **common)
        else:
            slider = widgets.FloatSlider(value=s["default"], min=low, max=high,
                                         step=(high - low) / desc.STEPS, **common)
        return slider

    def _tie_changed(self, change=None):
        tie = self.description["tie"]
        if not tie:
            return
        self._rows[tie[1]].layout.display = "none" if self.tie_box.value else None
        self.sliders[tie[0]].description = (
            f"{self.sliders[tie[0]].description.split(' = ')[0].split(' [')[0]}"
            + (" = " + self._html(tie[1]) if self.tie_box.value else "")
            + f" [{self.model.parameters[tie[0]].unit}]")
        if change is not None:
            self.update()

    def _html(self, name):
        return next(s["html"] for s in self.description["sliders"] if s["name"] == name)

    # ------------------------------------------------------------ contract
    @property
    def values(self):
        """Every slider's value, ``{name: float}`` in SI units (parameters,
        then each input's step by the input's name); a tied parameter shows
        the value it follows."""
        result = {n: float(s.value) for n, s in self.sliders.items()}
        tie = self.description["tie"]
        if tie and self.tie_box.value:
            result[tie[1]] = result[tie[0]]
        return result

    def set(self, **values):
        """Set sliders by name, then redraw once.

        Parameters
        ----------
        **values : float
            Parameters by name, each input's step by the input's name
            (``ex.set(v1=1.0, v2=0.5)``), ``tied=False`` to untie, and
            ``span`` (a fixed window [s], ``None`` to follow the dynamics).

        Raises
        ------
        ValueError
            For an unknown name or a non-physical value.
        """
        unknown = set(values) - set(self.sliders) - {"tied", "span"}
        if unknown:
            raise ValueError(f"unknown slider {sorted(unknown)[0]!r}; valid: "
                             + ", ".join([*self.sliders, "span"] + (["tied"] if self.tie_box else [])))
        params = {n: v for n, v in values.items() if n in self.model.parameters}
        self.model.values(**params)
        for n, v in values.items():
            if n in self.sliders and not math.isfinite(float(v)):
                raise ValueError(f"{n} = {v!r} must be finite")
        if "span" in values and values["span"] is not None:
            if not (math.isfinite(float(values["span"])) and float(values["span"]) > 0):
                raise ValueError(f"span = {values['span']!r} s must be finite and > 0 s")
        self._quiet = True
        try:
            if "tied" in values and self.tie_box:
                self.tie_box.value = bool(values["tied"])
            for n, v in values.items():
                if n not in self.sliders:
                    continue
                slider = self.sliders[n]
                if hasattr(slider, "options"):
                    options = [o[1] for o in slider.options]
                    if float(v) not in options:
                        slider.options = sorted(set(options) | {float(v)})
                        slider.options = [(desc.engineering(o, self.model.parameters[n].unit), o)
                                          for o in slider.options]
                slider.value = float(v)
                tie = self.description["tie"]
                if tie and n == tie[1] and self.tie_box.value and "tied" not in values:
                    self.tie_box.value = False
            if "span" in values:
                self.span = None if values["span"] is None else float(values["span"])
        finally:
            self._quiet = False
        self.update()

    @property
    def key_numbers(self):
        """The first curve's first output's key numbers
        (:func:`ee3002.metrics.key_numbers`)."""
        return self.result["numbers"][0][0]

    def responses(self):
        """The current curves: :func:`evaluate` at the sliders' values."""
        values = self.values
        if self.tie_box:
            values["tied"] = self.tie_box.value
        return evaluate(self.model, self.description, values, self.span)

    def update(self, change=None):
        """Recompute every curve and key number and redraw the figure in place."""
        if self._quiet:
            return
        self.result = self.responses()
        units = {s["name"]: s["unit"] for s in self.description["sliders"]}
        for name, value in self.values.items():
            text = desc.engineering(value, units[name])
            if self.readouts[name].value != text:
                self.readouts[name].value = text
        self._draw()
        self.image.value = self._render()
        self.numbers.value = self._numbers_html()

    def reset(self):
        """Restore every slider to its default (and tie, and the window)."""
        defaults = {s["name"]: s["default"] for s in self.description["sliders"]}
        extra = {"tied": True} if self.tie_box else {}
        self.set(**defaults, **extra, span=None)

    # ------------------------------------------------------------- drawing
    def _build_figure(self):
        from matplotlib.figure import Figure
        from matplotlib.ticker import MaxNLocator, NullLocator

        d = self.description
        views, plots = d["views"], d["plots"]
        rows = len(plots) + (1 if "bode" in views else 0)
        wide = "poles" in views
        self.figure = Figure(figsize=(9.6 if wide else 7.0, 0.5 + 2.5 * rows), dpi=96,
                             layout="constrained")
        grid = self.figure.add_gridspec(rows, 3 if wide else 2,
                                        width_ratios=[1.6, 1.6, 1.25][:3 if wide else 2])
        self.step_axes, self._curves, self._units, self._names = [], [], [], []
        self._grids, self._grid_limits = {}, {}   # {axes: grid}, {grid: its limits}
        signals = {o["name"]: o for o in d["outputs"]}
        for k, group in enumerate(plots):
            ax = self.figure.add_subplot(grid[k, :2], sharex=self.step_axes[0] if k else None)
            unit = signals[group[0]]["unit"]
            names = ", ".join(signals[n]["html"].replace("<sub>", "$_{").replace("</sub>", "}$")
                              for n in group)
            ax.set_ylabel(f"{names} [{unit}]" if unit else names)
            self._units.append(unit)
            self._names.append(names)
            ax.yaxis.set_major_locator(MaxNLocator(nbins=5, steps=[1, 2, 2.5, 5, 10]))
            self._add_grid(ax)
            for c, curve in enumerate(d["curves"]):
                for j, name in enumerate(group):
                    label = curve["label"] if len(group) == 1 else \
                        (f"{curve['label']}: " if len(d["curves"]) > 1 else "") + \
                        signals[name]["html"].replace("<sub>", "$_{").replace("</sub>", "}$")
                    line, = ax.plot([0, 1], [0, 0], color=COLOURS[(c + j) % 4],
                                    linestyle=DASHES[(c + 2 * j) % 4], lw=1.8, label=label,
                                    clip_on=False)
                    self._curves.append((line, c, d["outputs"].index(signals[name])))
            if len(d["curves"]) > 1 or len(group) > 1:
                ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), ncols=4, frameon=False,
                          borderaxespad=0.1, fontsize="small")
            self.step_axes.append(ax)
        self.step_axes[-1].set_xlabel("time t [s]")
        self.lines = [line for line, _, _ in self._curves]
        self.pz_axes = None
        if wide:
            ax = self.figure.add_subplot(grid[:len(plots), 2])
            ax.set_aspect("equal")
            ax.set_xlim(-1.08, 1.08)
            ax.set_ylim(-1.08, 1.08)
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title("poles × and zeros ○ (log-polar)", fontsize="small")
            self.pz_axes = ax
        self.bode_axes = None
        if "bode" in views:
            mag = self.figure.add_subplot(grid[-1, 0])
            phase = self.figure.add_subplot(grid[-1, 1], sharex=mag)
            for ax, label in ((mag, "|G(jω)| [dB]"), (phase, "phase [°]")):
                ax.set_xscale("log")
                ax.xaxis.set_minor_locator(NullLocator())  # minor lines: the grid's own
                ax.set_xlabel("ω [rad/s]")
                ax.set_ylabel(label)
                self._add_grid(ax)
            # phase ticks on multiples of 15°, 45° or 90°, as Bode plots are read
            phase.yaxis.set_major_locator(MaxNLocator(nbins=6, steps=[1, 1.5, 3, 4.5, 9, 10]))
            self.bode_axes = (mag, phase)
            self.bode_lines = (mag.plot([1, 10], [0, 0], color=COLOURS[0])[0],
                               phase.plot([1, 10], [0, 0], color=COLOURS[0])[0])
        self._canvas = None

    def _add_grid(self, ax):
        """Grid lines at the ticks, as one collection that :meth:`_draw`
        fills, and no tick marks: the grid marks the ticks, as the page's
        plots do.  With nothing of an axis inside the plot, an axis's
        labels, the other axis's and the grid are cached apart
        (:meth:`_render`), so a move that changes one axis's limits redraws
        that axis alone; and one collection draws in a fraction of the time
        of matplotlib's line per tick (the Bode axis's 2..9 lines of every
        decade: 11 ms an axis with them, 4-5 ms without).  Measured with
        every view, 20-40 slider moves across the ranges, median: bridged
        tee 46 to 24 ms, DC motor 58 to 31-37 ms, gear motor 57 to 39-49 ms
        (old and new run alternately on the 2-core machine)."""
        from matplotlib import rcParams
        from matplotlib.collections import LineCollection

        ax.tick_params(which="both", bottom=False, left=False)
        # 2 px more room under the plot than the default: the time labels'
        # region then stays clear of the lowest value label's, and each is
        # cached apart (the x labels' tops were 1.1 px from it)
        ax.tick_params(axis="x", which="both", pad=rcParams["xtick.major.pad"] + 1.5)
        grid = LineCollection([], colors=rcParams["grid.color"], alpha=0.3, zorder=0.5,
                              linewidths=rcParams["grid.linewidth"])
        ax.add_collection(grid, autolim=False)
        self._grids[ax] = grid

    def _set_grid(self, ax):
        """The grid lines at the major ticks of both axes (and, on a log
        axis, at 2..9 times each decade) within the limits."""
        from matplotlib.ticker import LogLocator

        (x0, x1), (y0, y1) = limits = ax.get_xlim(), ax.get_ylim()
        grid = self._grids[ax]
        if self._grid_limits.get(grid) == limits:
            return
        self._grid_limits[grid] = limits
        xs = list(ax.xaxis.get_majorticklocs())
        if ax.get_xscale() == "log":
            xs += list(LogLocator(subs="auto").tick_values(x0, x1))
        ys = ax.yaxis.get_majorticklocs()

        def within(values, lo, hi):
            tol = 1e-9 * abs(hi - lo)
            return [v for v in values if lo - tol <= v <= hi + tol]

        grid.set_segments(
            [((x, y0), (x, y1)) for x in within(xs, x0, x1)]
            + [((x0, y), (x1, y)) for y in within(ys, y0, y1)])

    def _draw(self):
        r = self.result
        t = r["time"]
        scale, t_unit = _time_scale(r["t_final"])
        for k, ax in enumerate(self.step_axes):
            ax.set_xlim(0, r["t_final"] * scale)
            mine = [(line, r["y"][c][o]) for line, c, o in self._curves if line.axes is ax]
            big = max(float(np.max(np.abs(y[np.isfinite(y)]), initial=0.0)) for _, y in mine)
            factor, unit = desc.axis_scale(big, self._units[k])
            for line, y in mine:
                line.set_data(t * scale, y * factor)
            ax.set_ylim(*_round_limits(ax, [y * factor for _, y in mine]))
            ax.set_ylabel(f"{self._names[k]} [{unit}]" if unit else self._names[k])
        self.step_axes[-1].set_xlabel(f"time t [{t_unit}]")
        numbers = r["numbers"][0][0]
        if self.pz_axes is not None:
            self._draw_pz(numbers["poles"], numbers["zeros"])
        if self.bode_axes is not None:
            g = r["systems"][0][0][0][1]
            w = desc.bode_frequencies(list(numbers["poles"]) + list(numbers["zeros"]))
            resp = np.asarray(g(1j * w), dtype=complex).ravel()
            with np.errstate(divide="ignore"):
                mag = 20 * np.log10(np.abs(resp))
            phase = desc.unwrapped_phase(resp)
            for line, data, ax in zip(self.bode_lines, (mag, phase), self.bode_axes):
                line.set_data(w, data)
                ax.set_xlim(w[0], w[-1])
                finite = data[np.isfinite(data)]
                if finite.size:  # on multiples of 20 dB or 45°: the ticks stay put
                    unit = 20.0 if ax is self.bode_axes[0] else 45.0
                    lo = math.floor(float(finite.min()) / unit - 0.05) * unit
                    hi = math.ceil(float(finite.max()) / unit + 0.05) * unit
                    ax.set_ylim(lo, hi)
        for ax in self._grids:
            self._set_grid(ax)

    def _draw_pz(self, poles, zeros):
        ax = self.pz_axes
        frame = desc.log_polar_frame(list(poles) + list(zeros))
        if frame != getattr(self, "_pz_frame", None):
            for artist in getattr(self, "_pz_rings", []):
                artist.remove()
            low, high = frame
            theta = np.linspace(0, 2 * np.pi, 121)
            rings = [ax.plot([-1.05, 1.05], [0, 0], color="0.6", lw=0.6)[0],
                     ax.plot([0, 0], [-1.05, 1.05], color="0.6", lw=0.6)[0]]
            for k in range(low, high + 1):
                r = desc.LOG_POLAR_INNER + (1 - desc.LOG_POLAR_INNER) * (k - low) / (high - low)
                rings.append(ax.plot(r * np.cos(theta), r * np.sin(theta), color="0.75",
                                     lw=0.6)[0])
                if (k - low) % math.ceil((high - low + 1) / 4) == 0 or k == high:
                    rings.append(ax.text(r * 0.71, r * 0.71, f"10$^{{{k}}}$", fontsize=8,
                                         color="0.35"))
            self._pz_rings, self._pz_frame = rings, frame
        if not hasattr(self, "_pz_markers"):
            # over the rings and their labels (text draws at zorder 3)
            self._pz_markers = [ax.plot([], [], linestyle="none", marker=m, ms=8, mfc="none",
                                        mew=2, color=c, zorder=4)[0]
                                for m, c in (("x", COLOURS[1]), ("o", COLOURS[0]))]
            self._pz_note = ax.text(-1.05, -1.07, "left half plane: stable\nrings: |s| in rad/s",
                                    fontsize=7, color="0.35", va="bottom")
        for marker, points in zip(self._pz_markers, (poles, zeros)):
            xy = np.array([desc.log_polar(p, frame) for p in points]).reshape(-1, 2)
            marker.set_data(xy[:, 0], xy[:, 1])

    def _pieces(self):
        """What the layers cache, each apart: every axis of the step and
        Bode plots (its tick labels and label), the grid inside each of
        those plots, and the pole-zero map (its rings, which follow the
        frame)."""
        axes = list(self.step_axes) + list(self.bode_axes or ())
        pieces = [p for ax in axes for p in (ax.xaxis, ax.yaxis, self._grids[ax])]
        if self.pz_axes is not None:
            pieces.append(self.pz_axes)
        return pieces

    def _piece_artists(self, piece):
        """A piece's artists in the order a whole draw draws them (by
        zorder, then as added): the pole-zero map's note, which the rings
        cross, is drawn with them."""
        if piece is not self.pz_axes:
            return [piece]
        mine = {*getattr(self, "_pz_rings", []), getattr(self, "_pz_note", None)}
        return sorted((a for a in piece.get_children() if a in mine), key=lambda a: a.zorder)

    def _piece_key(self, piece):
        """What a piece's pixels depend on: an axis's limits and label, a
        grid's limits, the pole-zero map's frame."""
        if piece is self.pz_axes:
            return getattr(self, "_pz_frame", None)
        if piece in self._grids.values():
            return self._grid_limits[piece]
        return tuple(piece.get_view_interval()), piece.label.get_text()

    def _piece_box(self, piece, renderer):
        """The region a piece draws in [px]: a grid's is its plot's (it is
        clipped to it)."""
        if piece in self._grids.values():
            return piece.axes.bbox
        return piece.get_tightbbox(renderer)

    def _dynamic(self):
        """Artists redrawn every update, in drawing order: curves, markers,
        then the frames (spines)."""
        lines = list(self.lines)
        if self.bode_axes:
            lines += list(self.bode_lines)
        if self.pz_axes is not None:
            lines += list(self._pz_markers)
        axes = list(self.step_axes) + list(self.bode_axes or ())
        spines = [sp for ax in axes for sp in ax.spines.values()]
        return lines, spines

    # The full draw of this figure is mostly the layout and rasterising of
    # text (~1 ms a tick label; 88 ms with step and poles views, measured).
    # So it is drawn in layers: everything that never changes once (titles,
    # legend); each piece (an axis's tick labels and label, a plot's grid,
    # the pole-zero map's rings) over it, once per value of what it depends
    # on (the last AXIS_LAYERS kept per group: a slider move mostly changes
    # some axes' limits, not all); then, every update, the curves and
    # spines.  Pieces whose regions overlap form one group, restored
    # together, so that restoring one never erases another.  The pixels
    # are those of a full draw.
    def _groups(self, renderer):
        from matplotlib.transforms import Bbox

        pieces = self._pieces()
        boxes = [Bbox.from_extents(b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y1 + 1) for b in
                 (self._piece_box(p, renderer) for p in pieces)]
        groups = [[k] for k in range(len(pieces))]
        merged = True
        while merged:
            merged = False
            for i in range(len(groups)):
                for j in range(i + 1, len(groups)):
                    a = Bbox.union([boxes[k] for k in groups[i]])
                    b = Bbox.union([boxes[k] for k in groups[j]])
                    if a.overlaps(b):
                        groups[i] += groups.pop(j)
                        merged = True
                        break
                if merged:
                    break
        fig = self.figure.bbox
        return [([pieces[k] for k in g],
                 Bbox.intersection(Bbox.union([boxes[k] for k in g]), fig) or fig)
                for g in groups]

    def _lay_out(self, canvas):
        """The constrained layout, once, then frozen with the axis labels
        pinned where it put them; returns :meth:`_groups`.

        Layout and groups are made with a tick label at each end of every
        axis, as wide as a plot can show (``WIDEST_TICK``: values are scaled
        to a prefix, so at most four digits and a sign; ``WIDEST_POWER`` on
        a log axis): no later tick label reaches an axis label, or reaches
        past the region that its group's layer restores (where a sliver of
        it would stay behind).  Pinning the labels spares matplotlib from
        measuring every tick label of an axis and its siblings to place them
        at each redraw: an axis with its tick labels draws in about half the
        time (dc_motor, every view: 20 to 10 ms a step axis, 15 to 8 ms a
        Bode axis, median of 9 draws, measured on the 2-core machine).
        """
        from matplotlib.ticker import FixedLocator, FuncFormatter

        axes = list(self.step_axes) + list(self.bode_axes or ())
        kept = [(axis, axis.get_major_locator(), axis.get_major_formatter())
                for ax in axes for axis in (ax.xaxis, ax.yaxis)]
        for axis, _, _ in kept:
            widest = WIDEST_POWER if axis.get_scale() == "log" else WIDEST_TICK
            axis.set_major_formatter(FuncFormatter(lambda value, position, w=widest: w))
            axis.set_major_locator(FixedLocator(axis.get_view_interval()))  # both ends
        canvas.draw()
        self.figure.set_layout_engine("none")  # the layout stays put
        groups = self._groups(canvas.get_renderer())
        for axis, locator, formatter in kept:
            axis.set_major_locator(locator)
            axis.set_major_formatter(formatter)
            label = axis.label                  # where that draw put it
            at = label.get_transform().transform(label.get_position())
            axis.set_label_coords(*axis.axes.transAxes.inverted().transform(at))
        return groups

    def _render(self):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        canvas = self._canvas
        if canvas is None:
            canvas = self._canvas = FigureCanvasAgg(self.figure)
            self._group_list = self._lay_out(canvas)
            self._static = None
            self._layers = [{} for _ in self._group_list]
        lines, spines = self._dynamic()
        if self._static is None:
            hidden = lines + spines + [a for p in self._pieces() for a in self._piece_artists(p)]
            for artist in hidden:
                artist.set_visible(False)
            try:
                canvas.draw()
            finally:
                for artist in hidden:
                    artist.set_visible(True)
            self._static = canvas.copy_from_bbox(self.figure.bbox)
        canvas.restore_region(self._static)
        for (pieces, bbox), layers in zip(self._group_list, self._layers):
            key = tuple(self._piece_key(p) for p in pieces)
            if key in layers:
                canvas.restore_region(layers[key])
                continue
            for piece in pieces:
                for artist in self._piece_artists(piece):
                    artist.axes.draw_artist(artist)
            layers[key] = canvas.copy_from_bbox(bbox)
            if len(layers) > AXIS_LAYERS:
                layers.pop(next(iter(layers)))
        for artist in lines + spines:
            artist.axes.draw_artist(artist)
        return _png(np.asarray(canvas.buffer_rgba()))

    def _numbers_html(self):
        d, r = self.description, self.result
        items = []
        input_unit = d["inputs"][0]["unit"]
        for c, curve in enumerate(d["curves"]):
            for o, out in enumerate(d["outputs"]):
                who = []
                if len(d["curves"]) > 1:
                    who.append(html.escape(curve["label"]))
                if len(d["outputs"]) > 1:
                    who.append(out["html"])
                words = desc.sentences(r["numbers"][c][o], out["unit"], input_unit,
                                       (d["stop"] or {}).get("meaning"))
                head = (", ".join(who) + ": ") if who else ""
                items.append(f"<li>{head}{html.escape('; '.join(words[:1]))}<br>"
                             f"<small>{html.escape('; '.join(words[1:]))}</small></li>")
        return f"<ul aria-live='polite'>{''.join(items)}</ul>"

    def spec(self):
        """The in-page explorer's spec (see :mod:`ee3002.web`)."""
        from ee3002.web import explorer_spec

        return explorer_spec(self.model, description=self.description)

    def _repr_mimebundle_(self, **kwargs):
        from ee3002.web import explorer_html

        bundle = self.widget._repr_mimebundle_(**kwargs)
        bundle["text/html"] = explorer_html(self.spec())
        return bundle


def _time_scale(t_final):
    """Factor and unit for the time axis: s, ms or µs."""
    if t_final <= 5e-5:
        return 1e6, "µs"
    if t_final <= 0.05:
        return 1e3, "ms"
    return 1.0, "s"


def _round_limits(ax, ys):
    """y limits on tick marks around every curve with a margin, so that a
    curve on a limit never hides under the frame."""
    finite = [y[np.isfinite(y)] for y in ys]
    finite = [y for y in finite if y.size]
    if not finite:
        return -1.0, 1.0
    lo = min(0.0, min(float(y.min()) for y in finite))
    hi = max(0.0, max(float(y.max()) for y in finite))
    if hi - lo == 0:
        lo, hi = -1.0, 1.0
    pad = 0.04 * (hi - lo)
    locator = ax.yaxis.get_major_locator()
    lo, hi = locator.nonsingular(lo - (pad if lo < 0 else 0), hi + (pad if hi > 0 else 0))
    ticks = locator.tick_values(lo, hi)
    return float(ticks[0]), float(ticks[-1])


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
            + chunk(b"IDAT", zlib.compress(rows, level)) + chunk(b"IEND", b""))


def step_explorer(model, outputs=None, curves=None, t_final=None, steps=None, views=None,
                  rails=None, tie=None, output=None, amplitude=None):
    """Sliders for every parameter and input of `model`, live plots and key numbers.

    Parameters
    ----------
    model : ee3002.system.Model or str
        The model, or its name.
    outputs : str or sequence of str, optional
        Outputs shown, e.g. ``("theta2", "theta1")`` for the disk drive.
    curves : dict, optional
        ``{label: overrides}``; e.g. ``{"linearised": {}, "nonlinear":
        {"linear": False}}`` for the pendulum, ``{"with La": {}, "La = 0":
        {"La": 0.0}}`` for the DC motor.
    t_final : float, optional
        A fixed window [s]; default: it follows the dynamics.
    steps : dict, optional
        Default step of each input, e.g. ``{"v2": 0.5}``.
    views : sequence of str, optional
        ``("step", "poles", "bode")`` or a part of it (with ``"step"``).
    rails : dict, optional
        ``{output: (low, high)}`` supply rails; ``{}`` for none.
    tie : tuple of str or False, optional
        Two parameters offered as one slider (``("Kt", "Ke")``).
    output : str, optional
        One output (as ``outputs=output``).
    amplitude : float, optional
        The main input's default step.

    Returns
    -------
    Explorer
        Displays as live widgets in JupyterLab and as the in-page explorer
        in the static book; ``ex.set(...)``, ``ex.values`` and
        ``ex.key_numbers`` hold the same numbers.
    """
    if isinstance(model, str):
        from ee3002.catalog import model as lookup

        model = lookup(model)
    return Explorer(model, outputs=outputs, curves=curves, t_final=t_final, steps=steps,
                    views=views, rails=rails, tie=tie, output=output, amplitude=amplitude)
