"""Small self-contained animations: the swinging pendulum, the bouncing car.

Each function simulates the model and returns an
:class:`IPython.display.HTML` object holding a JavaScript player made by
:meth:`matplotlib.animation.Animation.to_jshtml`: the frames are embedded as
PNG images, so the page needs no network and no kernel.  Figures are small
(72 dpi) and at most :data:`MAX_FRAMES` frames long, so each animation stays
well under 1 MB.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["pendulum_animation", "quarter_car_animation", "road_input", "road_response",
           "road_figure", "STEP_HEIGHT", "BUMP_HEIGHT", "BUMP_DURATION", "MAX_FRAMES"]

#: Height of the road step [m] (the quarter car's default step).
STEP_HEIGHT = 0.05
#: Height [m] and duration [s] of the road bump.
BUMP_HEIGHT = 0.1
BUMP_DURATION = 0.2
#: Upper limit on the number of frames (page size).
MAX_FRAMES = 60
#: Resolution of the frames [dots per inch].
DPI = 72
#: Driving speed used only to draw the road profile moving under the car [m/s].
ROAD_SPEED = 5.0


def road_input(kind, time, height=None, duration=BUMP_DURATION, start=0.0):
    """Road level under the wheel: a step or a smooth bump.

    Parameters
    ----------
    kind : {"step", "bump"}
        ``"step"``: the road rises by `height` at `start` and stays up.
        ``"bump"``: a raised-cosine bump ``height (1 - cos(2 pi tau /
        duration)) / 2`` for ``0 <= tau = t - start <= duration``, zero
        elsewhere; smooth (no jump in level or slope).
    time : array_like or float
        Times [s].
    height : float, optional
        Height of the step or bump [m]; defaults to :data:`STEP_HEIGHT`
        (0.05 m) or :data:`BUMP_HEIGHT` (0.1 m).
    duration : float, optional
        Length of the bump in time [s] (ignored for a step).
    start : float, optional
        When the wheel meets the step or bump [s].

    Returns
    -------
    numpy.ndarray
        Road level r(t) [m], the shape of `time`.

    Raises
    ------
    ValueError
        For an unknown kind or non-finite / non-positive sizes.

    Examples
    --------
    >>> road_input("bump", [0.0, 0.1, 0.2])
    array([0. , 0.1, 0. ])
    >>> road_input("step", [-0.1, 0.0, 1.0])
    array([0.  , 0.05, 0.05])
    """
    if kind not in ("step", "bump"):
        raise ValueError(f"road kind {kind!r} is not one of 'step', 'bump'")
    height = (STEP_HEIGHT if kind == "step" else BUMP_HEIGHT) if height is None \
        else float(height)
    duration, start = float(duration), float(start)
    if not math.isfinite(height):
        raise ValueError(f"height = {height!r} m must be finite")
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration = {duration!r} s must be finite and > 0 s")
    if not math.isfinite(start):
        raise ValueError(f"start = {start!r} s must be finite")
    tau = np.asarray(time, dtype=float) - start
    if kind == "step":
        return np.where(tau >= 0, height, 0.0)
    inside = (tau >= 0) & (tau <= duration)
    return np.where(inside, 0.5 * height * (1 - np.cos(2 * np.pi * tau / duration)), 0.0)


def road_response(model, road="step", timepts=None, t_final=None, height=None,
                  duration=BUMP_DURATION, start=0.0, **params):
    """Body and wheel response of the quarter car to a road profile.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``quarter_car`` model.
    road : {"step", "bump"}, optional
        Road profile, see :func:`road_input`.
    timepts : array_like, optional
        Evenly spaced times [s] from 0; default 1001 points up to
        `t_final`.
    t_final : float, optional
        End time [s]; defaults to the model's (3 s).
    height, duration, start : float, optional
        As for :func:`road_input` [m, s, s].
    **params : float
        ``m1``, ``m2`` [kg], ``b`` [N·s/m], ``ks``, ``kw`` [N/m].

    Returns
    -------
    control.TimeResponseData
        From :func:`control.forced_response` of ``model.ss(**params)``:
        ``.outputs`` has rows ``y`` (body) and ``x`` (wheel) [m],
        ``.inputs`` is r [m].

    Raises
    ------
    ValueError
        For another model, a bad road or parameter.
    """
    import control

    if model.name != "quarter_car":
        raise ValueError(f"expected the 'quarter_car' model, got {model.name!r}")
    if timepts is None:
        timepts = model.default_timepts(t_final)
    timepts = np.asarray(timepts, dtype=float)
    r = road_input(road, timepts, height=height, duration=duration, start=start)
    return control.forced_response(model.ss(**params), timepts, r)


def road_figure(model, roads=("step", "bump"), t_final=None, **params):
    """Road, wheel and body against time, one panel per road profile.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``quarter_car`` model.
    roads : sequence of {"step", "bump"}, optional
        One panel each, side by side.
    t_final : float, optional
        End time [s]; defaults to the model's (3 s).
    **params : float
        Parameter values by name; defaults fill the rest.

    Returns
    -------
    matplotlib.figure.Figure
        Not registered with pyplot; displacements in cm.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(3.4 * len(roads) + 0.6, 3.4), dpi=96, layout="constrained")
    axes = np.atleast_1d(fig.subplots(1, len(roads), sharey=True))
    for ax, road in zip(axes, roads):
        resp = road_response(model, road, t_final=t_final, **params)
        labels = list(resp.output_labels)
        ax.plot(resp.time, 100 * np.ravel(resp.inputs), color="0.45", lw=1.2, ls="--",
                label="road r")
        ax.plot(resp.time, 100 * resp.outputs[labels.index("x")], color="C1", lw=1.4,
                label="wheel x")
        ax.plot(resp.time, 100 * resp.outputs[labels.index("y")], color="C0", lw=2.0,
                label="body y")
        ax.set_title(f"road {road}")
        ax.set_xlabel("time t [s]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("displacement [cm]")
    axes[-1].legend(loc="best")
    fig.suptitle(f"{model.title}: body and wheel over a road "
                 + " and a ".join(roads))
    return fig


def _check_frames(frames):
    if not isinstance(frames, (int, np.integer)) or not 2 <= frames <= MAX_FRAMES:
        raise ValueError(f"frames = {frames!r} must be an integer from 2 to {MAX_FRAMES}")
    return int(frames)


#: Plain-text stand-ins for the player's Font Awesome icons, whose
#: stylesheet matplotlib loads from a CDN (removed: pages work offline).
#: Only the triangles of Unicode's Geometric Shapes block, which every
#: common font has; the buttons keep their titles and ARIA labels.
_ICONS = {"fa fa-minus": "\u2212", "fa fa-fast-backward": "|\u25c0\u25c0",
          "fa fa-step-backward": "|\u25c0", "fa fa-play fa-flip-horizontal": "\u25c0",
          "fa fa-pause": "||", "fa fa-play": "\u25b6", "fa fa-step-forward": "\u25b6|",
          "fa fa-fast-forward": "\u25b6\u25b6|", "fa fa-plus": "+"}
#: Colours per frame after quantisation (line drawings need few).
PALETTE = 64


def _small_png(match):
    """Re-encode one embedded PNG frame with a palette (about 4x smaller)."""
    import base64
    import io

    from PIL import Image

    data = "".join(match.group(1).replace("\\", "").split())
    image = Image.open(io.BytesIO(base64.b64decode(data))).convert("RGB")
    buffer = io.BytesIO()
    image.quantize(colors=PALETTE, method=Image.Quantize.FASTOCTREE).save(buffer,
                                                                          format="png")
    return "data:image/png;base64," + base64.b64encode(buffer.getvalue()).decode("ascii")


def _offline(html):
    """The player without network references and with smaller frames."""
    import re

    html = re.sub(r"<link[^>]*font-awesome[^>]*>", "", html)
    for icon, text in _ICONS.items():
        html = html.replace(f'<i class="{icon}"></i>', text)
    # matplotlib breaks the base64 text into lines ending in a backslash
    html = re.sub(r"data:image/png;base64,([A-Za-z0-9+/=\\\s]+)", _small_png, html)
    if re.search(r"https?://", html):
        raise RuntimeError("the animation player still refers to the network")
    return html


def _to_html(fig, update, frames, interval):
    """Render `frames` calls of `update` into a self-contained HTML player."""
    import matplotlib
    from IPython.display import HTML
    from matplotlib.animation import FuncAnimation

    anim = FuncAnimation(fig, update, frames=frames, interval=interval, blit=False,
                         repeat=True)
    with matplotlib.rc_context({"animation.embed_limit": 8.0,
                                "animation.frame_format": "png"}):
        html = anim.to_jshtml(fps=1000.0 / interval, default_mode="loop")
    return HTML(_offline(html))


def pendulum_animation(model, amplitude=1.0, linear=False, frames=MAX_FRAMES, t_final=None,
                       **params):
    """The pendulum swinging after a torque step, as an HTML player.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``pendulum`` model.
    amplitude : float, optional
        Torque step Tc [N·m].
    linear : bool, optional
        ``False`` (default) integrates the nonlinear equation; ``True``
        animates the linearisation about theta = 0.
    frames : int, optional
        Number of frames, 2 to 60, spread evenly over the response.
    t_final : float, optional
        Duration [s]; defaults to the model's (10 s).
    **params : float
        ``m`` [kg], ``l`` [m], ``g`` [m/s²].

    Returns
    -------
    IPython.display.HTML
        A JavaScript player with the frames embedded; played at real
        speed.

    Raises
    ------
    ValueError
        For another model, a bad parameter or a bad frame count.
    """
    from matplotlib.figure import Figure

    if model.name != "pendulum":
        raise ValueError(f"expected the 'pendulum' model, got {model.name!r}")
    frames = _check_frames(frames)
    values = model.values(**params)
    t_final = float(model.default_timepts(t_final)[-1])
    fine = 10           # simulated points per frame, for the trace behind the mass
    timepts = np.linspace(0.0, t_final, (frames - 1) * fine + 1)
    resp = model.step(timepts=timepts, amplitude=amplitude, linear=linear, **params)
    theta = np.asarray(resp.outputs, dtype=float)
    length = values["l"]
    fig = Figure(figsize=(3.2, 3.4), dpi=DPI)
    ax = fig.add_axes((0.02, 0.02, 0.96, 0.84))
    ax.set_xlim(-1.2 * length, 1.2 * length)
    ax.set_ylim(-1.2 * length, 1.2 * length)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.plot([-0.3 * length, 0.3 * length], [0, 0], color="black", lw=2)
    ax.plot([0, 0], [0, -1.15 * length], color="0.6", lw=0.8, ls="--")
    rod, = ax.plot([], [], color="black", lw=2)
    bob, = ax.plot([], [], "o", color="0.25", ms=12)
    path, = ax.plot([], [], color="C0", lw=0.8)
    title = fig.suptitle("", fontsize=10)
    kind = "linearised" if linear else "nonlinear"

    def update(k):
        i = k * fine
        x, y = length * np.sin(theta[i]), -length * np.cos(theta[i])
        rod.set_data([0, x], [0, y])
        bob.set_data([x], [y])
        recent = theta[max(0, i - 2 * fine):i + 1]
        path.set_data(length * np.sin(recent), -length * np.cos(recent))
        title.set_text(f"{kind}, Tc = {amplitude:g} N·m\n"
                       f"t = {timepts[i]:4.1f} s,  θ = {theta[i]:6.2f} rad")
        return rod, bob, path, title

    interval = 1000.0 * t_final / (frames - 1)
    return _to_html(fig, update, frames, interval)


class _QuarterCarDrawing:
    """The quarter car drawn once, then moved: road r, wheel x, body y [m]."""

    WHEEL, BODY = 0.35, 0.95      # rest levels of the wheel and body bottoms [m]
    TIRE = dict(coils=3, width=0.07, lead=0.04)
    SPRING = dict(coils=4, width=0.07, lead=0.05)

    def __init__(self, ax, spans):
        from matplotlib.patches import Polygon

        from ee3002.drawings.mechanical import damper, mass, spring

        self.spans = spans
        ax.set_xlim(-0.8, 0.8)
        ax.set_ylim(-0.15, 1.55)
        ax.set_aspect("equal")
        ax.set_axis_off()
        self.road_fill = ax.add_patch(Polygon(np.zeros((3, 2)), closed=True, color="0.85",
                                              lw=0))
        self.road, = ax.plot([], [], color="black", lw=1.5)
        self.tire = spring(ax, (0, 0), (0, self.WHEEL), **self.TIRE)
        self.wheel = mass(ax, -0.3, self.WHEEL, 0.6, 0.2, "wheel", fontsize=8)
        self.spring = spring(ax, (-0.15, self.WHEEL + 0.2), (-0.15, self.BODY), **self.SPRING)
        self.damper = damper(ax, (0.15, self.WHEEL + 0.2), (0.15, self.BODY), width=0.07)
        self.body = mass(ax, -0.45, self.BODY, 0.9, 0.35, "body", fontsize=8)
        for level in (self.BODY, self.WHEEL):
            ax.plot([0.55, 0.75], [level, level], color="0.35", lw=1.0, ls="--")

    def update(self, r, x, y, profile):
        from ee3002.drawings.mechanical import damper_points, spring_points

        wheel, body = self.WHEEL + x, self.BODY + y
        self.road.set_data(self.spans, profile)
        self.road_fill.set_xy(np.column_stack((
            np.concatenate((self.spans, [self.spans[-1], self.spans[0]])),
            np.concatenate((profile, [-0.15, -0.15])))))
        self.tire.set_data(*spring_points((0, r), (0, wheel), **self.TIRE).T)
        for (box, text), bottom, height in ((self.wheel, wheel, 0.2), (self.body, body, 0.35)):
            box.set_y(bottom)
            text.set_y(bottom + height / 2)
        self.spring.set_data(*spring_points((-0.15, wheel + 0.2), (-0.15, body),
                                            **self.SPRING).T)
        for line, pts in zip(self.damper, damper_points((0.15, wheel + 0.2), (0.15, body),
                                                        width=0.07)):
            line.set_data(*pts.T)


def quarter_car_animation(model, road="step", frames=MAX_FRAMES, t_final=None, **params):
    """The quarter car riding over a road step or bump, as an HTML player.

    The response is the linear model's (``control.forced_response`` of
    ``model.ss()``) to :func:`road_input` starting 0.25 s into the clip;
    the drawing is to scale in metres, and the road profile drifts under
    the wheel as if the car drove at :data:`ROAD_SPEED`.

    Parameters
    ----------
    model : ee3002.system.Model
        The ``quarter_car`` model.
    road : {"step", "bump"}, optional
        A 0.05 m step or a 0.1 m, 0.2 s raised-cosine bump.
    frames : int, optional
        Number of frames, 2 to 60.
    t_final : float, optional
        Duration [s]; defaults to the model's (3 s).
    **params : float
        ``m1``, ``m2`` [kg], ``b`` [N·s/m], ``ks``, ``kw`` [N/m].

    Returns
    -------
    IPython.display.HTML
        A JavaScript player with the frames embedded; played at real
        speed, with r, x and y printed above the car.

    Raises
    ------
    ValueError
        For another model, a bad road kind, parameter or frame count.
    """
    from matplotlib.figure import Figure

    if model.name != "quarter_car":
        raise ValueError(f"expected the 'quarter_car' model, got {model.name!r}")
    frames = _check_frames(frames)
    t_final = float(model.default_timepts(t_final)[-1])
    start = 0.25
    fine = 10
    timepts = np.linspace(0.0, t_final, (frames - 1) * fine + 1)
    resp = road_response(model, road, timepts=timepts, start=start, **params)
    r = np.ravel(resp.inputs)
    outputs = {name: np.asarray(resp.outputs[k]) for k, name in enumerate(resp.output_labels)}
    y, x = outputs["y"], outputs["x"]
    spans = np.linspace(-0.8, 0.8, 161)

    fig = Figure(figsize=(3.4, 3.4), dpi=DPI)
    car_ax = fig.add_axes((0.0, 0.0, 1.0, 0.82))
    title = fig.suptitle("", fontsize=9, linespacing=1.4)
    drawing = _QuarterCarDrawing(car_ax, spans)

    def update(k):
        i = k * fine
        profile = road_input(road, timepts[i] + spans / ROAD_SPEED, start=start)
        drawing.update(r[i], x[i], y[i], profile)
        title.set_text(f"road {road}, t = {timepts[i]:4.2f} s\n"
                       f"r = {100 * r[i]:5.1f} cm, x = {100 * x[i]:5.1f} cm, "
                       f"y = {100 * y[i]:5.1f} cm")
        return ()

    interval = 1000.0 * t_final / (frames - 1)
    return _to_html(fig, update, frames, interval)
