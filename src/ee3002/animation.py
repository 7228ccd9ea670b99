"""Light, accessible animations: the swinging pendulum, the bouncing car.

Each function simulates the model and returns an
:class:`IPython.display.HTML` object: an inline SVG drawing, the computed
trajectory as JSON (a few hundred numbers rounded to 4 significant
digits) and a small script that moves the drawing along it, about 10 kB
in all.  The page needs no network and no kernel, and the same output
plays in JupyterLab (trusted output runs its script) and in the static
book.  The player is accessible: the drawing is an ``img`` with a title,
the caption states in words what the motion does (computed from the
trajectory), and the controls are a Play/Pause button and a labelled time
slider, both usable by keyboard (Space or Enter, arrow keys, Home, End).
Nothing moves until the reader presses Play.

It replaces matplotlib's ``to_jshtml`` player, whose 45-60 embedded PNG
frames made the pendulum page 326 kB and whose images and inputs had no
text alternative or label.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math

import numpy as np

__all__ = ["pendulum_animation", "quarter_car_animation", "road_input", "road_response",
           "road_figure", "STEP_HEIGHT", "BUMP_HEIGHT", "BUMP_DURATION", "MAX_FRAMES"]

#: Height of the road step [m] (the quarter car's default step).
STEP_HEIGHT = 0.05
#: Height [m] and duration [s] of the road bump.
BUMP_HEIGHT = 0.1
BUMP_DURATION = 0.2
#: Upper limit on the number of frames (positions of the time slider).
MAX_FRAMES = 60
#: Trajectory samples per frame; the player interpolates linearly between samples.
SUBSAMPLES = 4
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
    ee3002.plots.SVGFigure
        Not registered with pyplot; displacements in cm; its alt text
        describes the curves it plots (:func:`ee3002.alt.describe`).
    """
    from ee3002.plots import new_figure

    fig = new_figure(3.4 * len(roads) + 0.6, 3.4)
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


#: The player, shared by both animations: reads the figure's JSON, moves
#: the SVG and keeps the slider, the button and the readout in step.
_PLAYER_JS = r"""
(function () {
  var root = document.getElementById("%(id)s");
  if (!root || root.dataset.ready) return;
  root.dataset.ready = "1";
  var d = JSON.parse(root.querySelector("script[type='application/json']").textContent);
  var q = function (name) { return root.querySelector("[data-part='" + name + "']"); };
  var slider = q("time"), button = q("play"), out = q("readout");
  var n = d.t.length, T = d.t[n - 1], frames = +slider.max;
  var at = function (a, u) {
    var i = Math.min(Math.floor(u), n - 2), f = u - i;
    return a[i] + (a[i + 1] - a[i]) * f;
  };
  var num = function (v, digits) { return v.toFixed(digits).replace("-", "\u2212"); };
  var Y = function (v) { return (d.top - v).toFixed(4); };
  var pts = function (xy) {
    return xy.map(function (p) { return p[0].toFixed(4) + "," + Y(p[1]); }).join(" ");
  };
  var zigzag = function (x, y0, y1, coils, width, lead) {
    var p = [[x, y0], [x, y0 + lead]], span = (y1 - y0 - 2 * lead) / (2 * coils);
    for (var k = 0; k < 2 * coils; k++)
      p.push([x + (k %% 2 ? -width : width) / 2, y0 + lead + (k + 0.5) * span]);
    p.push([x, y1 - lead], [x, y1]);
    return pts(p);
  };
  var set = function (name, attrs) {
    var el = q(name);
    for (var k in attrs) el.setAttribute(k, attrs[k]);
  };
  var draw = {
    pendulum: function (u) {
      var th = at(d.theta, u), x = d.l * Math.sin(th), y = -d.l * Math.cos(th);
      set("rod", {x2: x.toFixed(4), y2: Y(y)});
      set("bob", {cx: x.toFixed(4), cy: Y(y)});
      var trace = [], first = Math.max(0, Math.floor(u) - 2 * d.sub);
      for (var i = first; i <= Math.floor(u); i++)
        trace.push([d.l * Math.sin(d.theta[i]), -d.l * Math.cos(d.theta[i])]);
      trace.push([x, y]);
      set("trace", {points: pts(trace)});
      return "\u03b8 = " + num(th, 2) + " rad";
    },
    quarter_car: function (u, time) {
      var r = at(d.r, u), x = at(d.x, u), y = at(d.y, u);
      var wheel = d.wheel + x, body = d.body + y, road = [];
      for (var k = 0; k <= 40; k++) {
        var s = -0.8 + 0.04 * k, j = (time + s / d.speed - d.road_t0) / d.road_dt;
        var i = Math.max(0, Math.min(d.road.length - 2, Math.floor(j))), f = Math.max(0, Math.min(1, j - i));
        road.push([s, d.road[i] + (d.road[i + 1] - d.road[i]) * f]);
      }
      set("road", {points: pts(road)});
      set("ground", {points: pts(road.concat([[0.8, -0.15], [-0.8, -0.15]]))});
      set("tire", {points: zigzag(0, r, wheel, 3, 0.07, 0.04)});
      set("wheel", {y: Y(wheel + 0.2)});
      set("wheel-label", {y: Y(wheel + 0.1)});
      set("spring", {points: zigzag(-0.15, wheel + 0.2, body, 4, 0.07, 0.05)});
      var mid = (wheel + 0.2 + body) / 2;
      set("damper-rod", {y1: Y(body), y2: Y(mid + 0.02)});
      set("piston", {y1: Y(mid + 0.02), y2: Y(mid + 0.02)});
      set("cylinder", {points: pts([[0.115, mid + 0.08], [0.115, mid - 0.06], [0.185, mid - 0.06],
                                    [0.185, mid + 0.08]])});
      set("damper-foot", {y1: Y(wheel + 0.2), y2: Y(mid - 0.06)});
      set("body", {y: Y(body + 0.35)});
      set("body-label", {y: Y(body + 0.175)});
      return "road r = " + num(100 * r, 1) + " cm, wheel x = " + num(100 * x, 1) +
        " cm, body y = " + num(100 * y, 1) + " cm";
    }
  }[d.kind];
  var playing = false, start = 0, now = 0;
  var show = function (time) {
    now = Math.max(0, Math.min(T, time));
    var text = "t = " + num(now, 2) + " s, " + draw(now / T * (n - 1), now);
    out.textContent = text;
    slider.setAttribute("aria-valuetext", text);
  };
  var stop = function () {
    playing = false;
    button.textContent = "Play";
  };
  var tick = function (stamp) {
    if (!playing) return;
    if (!start) start = stamp - 1000 * now;
    var time = (stamp - start) / 1000;
    if (time > T) { start = stamp; time = 0; }
    show(time);
    slider.value = Math.round(now / T * frames);
    requestAnimationFrame(tick);
  };
  button.addEventListener("click", function () {
    if (playing) return stop();
    playing = true;
    start = 0;
    if (now >= T) now = 0;
    button.textContent = "Pause";
    requestAnimationFrame(tick);
  });
  slider.addEventListener("input", function () {
    stop();
    show(slider.value / frames * T);
  });
  show(0);
})();
"""

#: Styles of the player, scoped to its class; colours follow the page's
#: text colour, so the drawing reads in light and dark themes alike.
_PLAYER_CSS = """
.ee3002-anim{margin:0 0 1em;max-width:26rem}
.ee3002-anim svg{display:block;width:100%;height:auto;color:inherit}
.ee3002-anim .ee3002-anim-controls{display:flex;flex-wrap:wrap;align-items:center;gap:.25em .75em;margin:.4em 0}
.ee3002-anim button{min-width:4.5em;min-height:2.75em;padding:.25em .9em;border:1px solid currentColor;border-radius:.3em;background:transparent;color:inherit;font:inherit;cursor:pointer}
.ee3002-anim button:focus-visible,.ee3002-anim input:focus-visible{outline:3px solid #1a73e8;outline-offset:2px}
.ee3002-anim label{display:flex;align-items:center;gap:.5em;flex:1 1 12em}
.ee3002-anim input[type=range]{flex:1;min-width:8em;min-height:2.75em}
.ee3002-anim output{display:block;font-variant-numeric:tabular-nums;min-height:1.5em}
.ee3002-anim figcaption{color:inherit;text-align:left;font-size:.95em}
"""

_COUNTER = itertools.count(1)


def _rounded(values):
    """Values rounded to 4 significant digits (plain floats, for JSON)."""
    return [float(f"{v:.4g}") for v in np.asarray(values, dtype=float)]


def _player(kind, data, svg, title, caption, frames):
    """The HTML of one player: figure, SVG, controls, caption, data, script."""
    from html import escape

    from IPython.display import HTML

    payload = json.dumps(dict(data, kind=kind), separators=(",", ":"))
    digest = hashlib.sha1(payload.encode()).hexdigest()[:8]
    ident = f"ee3002-anim-{kind.replace('_', '-')}-{digest}-{next(_COUNTER)}"
    html = f"""<figure class="ee3002-anim" id="{ident}">
<style>{_PLAYER_CSS.strip()}</style>
<svg viewBox="{data['viewbox']}" role="img" aria-labelledby="{ident}-title" aria-describedby="{ident}-caption" fill="none" stroke="currentColor" stroke-linecap="round" stroke-linejoin="round">
<title id="{ident}-title">{escape(title)}</title>
{svg}
</svg>
<div class="ee3002-anim-controls">
<button type="button" data-part="play">Play</button>
<label>time <input type="range" data-part="time" min="0" max="{frames - 1}" step="1" value="0"></label>
</div>
<output data-part="readout" aria-live="off"></output>
<figcaption id="{ident}-caption">{escape(caption)}</figcaption>
<script type="application/json">{payload}</script>
<script>{_PLAYER_JS.strip() % {"id": ident}}</script>
</figure>"""
    return HTML(html)


def _samples(t_final, frames):
    """Evenly spaced times [s]: SUBSAMPLES per frame, from 0 to `t_final`."""
    return np.linspace(0.0, t_final, (frames - 1) * SUBSAMPLES + 1)


def _peak(time, values):
    k = int(np.argmax(values))
    return float(values[k]), float(time[k])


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
        Positions of the time slider, 2 to 60, spread evenly over the
        response; the trajectory is sampled :data:`SUBSAMPLES` times finer
        and the player interpolates between samples.
    t_final : float, optional
        Duration [s]; defaults to the model's (10 s).
    **params : float
        ``m`` [kg], ``l`` [m], ``g`` [m/s²].

    Returns
    -------
    IPython.display.HTML
        An SVG player (Play/Pause button, time slider, a caption stating
        the swing in words); played at real speed, looping.

    Raises
    ------
    ValueError
        For another model, a bad parameter or a bad frame count.
    """
    if model.name != "pendulum":
        raise ValueError(f"expected the 'pendulum' model, got {model.name!r}")
    frames = _check_frames(frames)
    values = model.values(**params)
    t_final = float(model.default_timepts(t_final)[-1])
    timepts = _samples(t_final, frames)
    resp = model.step(timepts=timepts, amplitude=amplitude, linear=linear, **params)
    theta = np.ravel(np.asarray(resp.outputs, dtype=float))
    length = float(values["l"])
    kind = "linearised" if linear else "nonlinear"
    top, width = 1.2 * length, 2.4 * length
    stroke = width / 120
    data = dict(t=_rounded(timepts), theta=_rounded(theta), l=length, sub=SUBSAMPLES, top=top,
                viewbox=f"{-top:.4g} 0 {width:.4g} {width:.4g}")
    svg = (f'<g stroke-width="{stroke:.4g}">'
           f'<line x1="{-0.3 * length:.4g}" y1="{top:.4g}" x2="{0.3 * length:.4g}" y2="{top:.4g}"'
           f' stroke-width="{2 * stroke:.4g}"/>'
           f'<line x1="0" y1="{top:.4g}" x2="0" y2="{top + 1.15 * length:.4g}" opacity="0.5"'
           f' stroke-dasharray="{3 * stroke:.4g} {3 * stroke:.4g}"/>'
           f'<polyline data-part="trace" stroke="#1f77b4" points=""/>'
           f'<line data-part="rod" x1="0" y1="{top:.4g}" x2="0" y2="{top + length:.4g}"'
           f' stroke-width="{2 * stroke:.4g}"/>'
           f'<circle data-part="bob" cx="0" cy="{top + length:.4g}" r="{0.07 * length:.4g}"'
           f' fill="currentColor"/></g>')
    high, t_high = _peak(timepts, theta)
    low = float(theta.min())
    title = f"Pendulum, {kind} model, after a torque step Tc = {amplitude:g} N·m"
    setting = (f"The pendulum ({kind} model; m = {values['m']:g} kg, l = {length:g} m, "
               f"g = {values['g']:g} m/s²) starts at rest hanging straight down; a torque "
               f"Tc = {amplitude:g} N·m is applied at t = 0. ")
    if max(abs(high), abs(low)) > math.pi:
        motion = (f"It swings over the top and keeps turning: θ reaches {high:.1f} rad "
                  f"({high / (2 * math.pi):.1f} turns) by t = {t_high:.2f} s. ")
    else:
        motion = (f"It swings between θ = {low:.2f} rad and θ = {high:.2f} rad "
                  f"({math.degrees(high):.0f}°), first reaching the largest angle at "
                  f"t = {t_high:.2f} s. ")
    caption = (setting + motion + f"The clip lasts {t_final:g} s; Play runs it at real speed, "
               "the time slider steps through it.")
    return _player("pendulum", data, svg, title, caption, frames)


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
        Positions of the time slider, 2 to 60; the trajectory is sampled
        :data:`SUBSAMPLES` times finer.
    t_final : float, optional
        Duration [s]; defaults to the model's (3 s).
    **params : float
        ``m1``, ``m2`` [kg], ``b`` [N·s/m], ``ks``, ``kw`` [N/m].

    Returns
    -------
    IPython.display.HTML
        An SVG player (Play/Pause button, time slider, readout of r, x and
        y, a caption stating the motion in words); played at real speed.

    Raises
    ------
    ValueError
        For another model, a bad road kind, parameter or frame count.
    """
    if model.name != "quarter_car":
        raise ValueError(f"expected the 'quarter_car' model, got {model.name!r}")
    frames = _check_frames(frames)
    t_final = float(model.default_timepts(t_final)[-1])
    start = 0.25
    timepts = _samples(t_final, frames)
    resp = road_response(model, road, timepts=timepts, start=start, **params)
    r = np.ravel(resp.inputs)
    outputs = {name: np.asarray(resp.outputs[k]) for k, name in enumerate(resp.output_labels)}
    y, x = outputs["y"], outputs["x"]
    # the road under the drawing (-0.8 m to 0.8 m) at ROAD_SPEED, in 4 cm steps
    ahead = 0.8 / ROAD_SPEED
    road_dt = 0.04 / ROAD_SPEED
    road_t = np.arange(-ahead, t_final + ahead + road_dt, road_dt)
    profile = road_input(road, road_t, start=start)
    wheel, body, top = 0.35, 0.95, 1.55
    data = dict(t=_rounded(timepts), r=_rounded(r), x=_rounded(x), y=_rounded(y),
                road=_rounded(profile), road_t0=float(f"{road_t[0]:.6g}"),
                road_dt=road_dt, speed=ROAD_SPEED, wheel=wheel, body=body, top=top,
                viewbox="-0.8 0 1.6 1.7")
    Y = lambda v: f"{top - v:.4g}"  # noqa: E731
    svg = ('<g stroke-width="0.012">'
           '<polygon data-part="ground" fill="currentColor" fill-opacity="0.15" stroke="none"'
           ' points=""/><polyline data-part="road" stroke-width="0.015" points=""/>'
           '<polyline data-part="tire" points=""/>'
           f'<rect data-part="wheel" x="-0.3" y="{Y(wheel + 0.2)}" width="0.6" height="0.2"'
           ' fill="currentColor" fill-opacity="0.12"/>'
           '<polyline data-part="spring" points=""/>'
           '<line data-part="damper-foot" x1="0.15" x2="0.15" y1="0" y2="0"/>'
           '<polyline data-part="cylinder" points=""/>'
           '<line data-part="piston" x1="0.125" x2="0.175" y1="0" y2="0"/>'
           '<line data-part="damper-rod" x1="0.15" x2="0.15" y1="0" y2="0"/>'
           f'<rect data-part="body" x="-0.45" y="{Y(body + 0.35)}" width="0.9" height="0.35"'
           ' fill="currentColor" fill-opacity="0.12"/>'
           f'<line x1="0.55" x2="0.75" y1="{Y(body)}" y2="{Y(body)}" opacity="0.6"'
           ' stroke-dasharray="0.02 0.02"/>'
           f'<line x1="0.55" x2="0.75" y1="{Y(wheel)}" y2="{Y(wheel)}" opacity="0.6"'
           ' stroke-dasharray="0.02 0.02"/></g>'
           '<g fill="currentColor" stroke="none" font-size="0.07" text-anchor="middle"'
           ' dominant-baseline="central">'
           f'<text data-part="wheel-label" x="0" y="{Y(wheel + 0.1)}">wheel</text>'
           f'<text data-part="body-label" x="0" y="{Y(body + 0.175)}">body</text></g>')
    x_peak, t_x = _peak(timepts, x)
    y_peak, t_y = _peak(timepts, y)
    size = {"step": f"a {100 * STEP_HEIGHT:g} cm step", "bump":
            f"a {100 * BUMP_HEIGHT:g} cm bump {BUMP_DURATION:g} s long"}[road]
    title = f"Quarter car over a road {road}"
    caption = (f"The quarter car meets {size} at t = {start:g} s: the wheel rises to "
               f"x = {100 * x_peak:.1f} cm at t = {t_x:.2f} s, the body to "
               f"y = {100 * y_peak:.1f} cm at t = {t_y:.2f} s, and at t = {t_final:g} s the "
               f"body is at y = {100 * y[-1]:.1f} cm (the road at r = {100 * r[-1]:.1f} cm). "
               f"Drawn to scale; Play runs it at real speed, the time slider steps through it.")
    return _player("quarter_car", data, svg, title, caption, frames)
