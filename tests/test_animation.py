"""Animations: light SVG players driven by the computed trajectory.

The embedded trajectory is checked against independent integrations of
the lecture's equations; the player's markup against what a screen reader
and a keyboard need (a titled image, a caption in words, a labelled
slider, a button).
"""

import json
import math
import re
from html.parser import HTMLParser

import matplotlib.pyplot as plt
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import ee3002
from ee3002 import animation

PENDULUM = ee3002.model("pendulum")
CAR = ee3002.model("quarter_car")


class Markup(HTMLParser):
    """Tags with their attributes, and the text of the figure caption."""

    def __init__(self, html):
        super().__init__()
        self.tags, self.caption, self._in_caption, self.data = [], "", False, None
        self._json = False
        self.feed(html)

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.append((tag, attrs))
        self._in_caption = self._in_caption or tag == "figcaption"
        self._json = tag == "script" and attrs.get("type") == "application/json"

    def handle_endtag(self, tag):
        if tag == "figcaption":
            self._in_caption = False
        self._json = False

    def handle_data(self, data):
        if self._in_caption:
            self.caption += data
        if self._json:
            self.data = json.loads(data)

    def find(self, tag, **attrs):
        return [a for t, a in self.tags if t == tag and all(a.get(k) == v for k, v in attrs.items())]


@pytest.fixture(autouse=True)
def no_pyplot_figures():
    plt.close("all")
    yield
    assert plt.get_fignums() == []


def check_player(html, frames):
    """The accessible structure every player has; returns its Markup."""
    markup = Markup(html)
    (figure,) = markup.find("figure")
    ident = figure["id"]
    (svg,) = markup.find("svg")
    assert svg["role"] == "img"
    assert svg["aria-describedby"] == f"{ident}-caption"
    assert markup.find("title", id=svg["aria-labelledby"])
    assert markup.find("figcaption", id=f"{ident}-caption")
    (button,) = markup.find("button")
    assert button["type"] == "button"
    (slider,) = markup.find("input", type="range")
    assert (slider["min"], slider["max"], slider["step"]) == ("0", str(frames - 1), "1")
    # the slider sits inside its <label>: the label's text names it
    names = [t for t, _ in markup.tags]
    assert names.index("label") < names.index("input")
    assert not re.search(r"https?://", html)
    assert "<img" not in html and "base64" not in html
    return markup


def pendulum_reference(t, amplitude, m=1.0, l=1.0, g=9.81, linear=False):
    """The slide's equation m l^2 theta'' = Tc - m g l sin(theta), typed in
    independently and integrated by scipy."""
    def rhs(_, state):
        theta, omega = state
        restoring = theta if linear else math.sin(theta)
        return [omega, (amplitude - m * g * l * restoring) / (m * l * l)]
    return solve_ivp(rhs, (0.0, t[-1]), [0.0, 0.0], t_eval=t, method="DOP853", rtol=1e-10,
                     atol=1e-12).y[0]


@pytest.mark.parametrize("linear", [True, False])
def test_pendulum_animation_follows_the_equation(linear):
    html = animation.pendulum_animation(PENDULUM, amplitude=8.0, linear=linear, frames=45,
                                        t_final=3.0, l=0.5).data
    markup = check_player(html, 45)
    data = markup.data
    assert data["kind"] == "pendulum" and data["l"] == 0.5
    t = np.array(data["t"])
    assert len(t) == 44 * animation.SUBSAMPLES + 1
    np.testing.assert_allclose(t, np.linspace(0.0, 3.0, len(t)), atol=5e-4)
    reference = pendulum_reference(np.linspace(0.0, 3.0, len(t)), 8.0, l=0.5, linear=linear)
    # 4 significant digits in the page
    np.testing.assert_allclose(data["theta"], reference, rtol=1e-3, atol=1e-4)
    assert len(html) < 30_000


def test_pendulum_caption_states_the_swing():
    """Linearised, Tc = 8 N·m: theta = (Tc/mgl)(1 - cos(w t)), w = sqrt(g/l):
    it swings between 0 and 2 Tc/(m g l) = 1.63 rad, first at t = pi/w."""
    html = animation.pendulum_animation(PENDULUM, amplitude=8.0, linear=True, frames=45,
                                        t_final=3.0).data
    caption = Markup(html).caption
    peak = 2 * 8.0 / 9.81
    assert f"θ = {peak:.2f} rad" in caption
    t_peak = math.pi / math.sqrt(9.81)
    assert abs(float(re.search(r"angle at t = ([0-9.]+) s", caption).group(1)) - t_peak) < 0.04
    assert "linearised" in caption and "Tc = 8 N·m" in caption


def test_pendulum_over_the_top_is_said_in_words():
    html = animation.pendulum_animation(PENDULUM, amplitude=8.0, frames=45, t_final=3.0).data
    markup = Markup(html)
    assert max(markup.data["theta"]) > math.pi
    assert "over the top" in markup.caption


@pytest.mark.parametrize("road", ["step", "bump"])
def test_quarter_car_animation_follows_the_response(road):
    html = animation.quarter_car_animation(CAR, road=road, frames=9, b=500.0).data
    markup = check_player(html, 9)
    data = markup.data
    t = np.linspace(0.0, 3.0, 8 * animation.SUBSAMPLES + 1)
    resp = animation.road_response(CAR, road, timepts=t, start=0.25, b=500.0)
    labels = list(resp.output_labels)
    for name in ("x", "y"):
        np.testing.assert_allclose(data[name], resp.outputs[labels.index(name)], rtol=1e-3,
                                   atol=1e-6)
    np.testing.assert_allclose(data["r"], np.ravel(resp.inputs), rtol=1e-3, atol=1e-6)
    # the road profile drawn under the car: r at the sampled times, 4 cm apart
    road_t = data["road_t0"] + data["road_dt"] * np.arange(len(data["road"]))
    np.testing.assert_allclose(data["road"], animation.road_input(road, road_t, start=0.25),
                               rtol=1e-3, atol=1e-6)
    assert road_t[0] <= -0.8 / animation.ROAD_SPEED and road_t[-1] >= 3.0 + 0.8 / 5.0 - 1e-9
    assert len(html) < 30_000


def test_quarter_car_caption_states_the_peaks():
    html = animation.quarter_car_animation(CAR, road="bump").data
    markup = Markup(html)
    y = np.array(markup.data["y"])
    assert f"y = {100 * y.max():.1f} cm" in markup.caption
    assert "10 cm bump 0.2 s long" in markup.caption


def test_players_have_distinct_ids():
    a = Markup(animation.quarter_car_animation(CAR, frames=3).data).find("figure")[0]["id"]
    b = Markup(animation.quarter_car_animation(CAR, frames=3).data).find("figure")[0]["id"]
    assert a != b


def test_animation_arguments_are_checked():
    with pytest.raises(ValueError, match="frames"):
        animation.pendulum_animation(PENDULUM, frames=61)
    with pytest.raises(ValueError, match="frames"):
        animation.quarter_car_animation(CAR, frames=1)
    with pytest.raises(ValueError, match="road kind 'pothole'"):
        animation.quarter_car_animation(CAR, road="pothole", frames=3)
    with pytest.raises(ValueError, match="m1 = -1"):
        animation.quarter_car_animation(CAR, frames=3, m1=-1.0)
    with pytest.raises(ValueError, match="pendulum"):
        animation.pendulum_animation(CAR, frames=3)
    with pytest.raises(ValueError, match="t_final"):
        animation.pendulum_animation(PENDULUM, frames=3, t_final=0.0)


def test_road_step_values():
    t = np.array([-1.0, 0.0, 0.5, 3.0])
    np.testing.assert_allclose(animation.road_input("step", t), [0, 0.05, 0.05, 0.05])
    np.testing.assert_allclose(animation.road_input("step", t, height=0.02, start=0.5),
                               [0, 0, 0.02, 0.02])


def test_road_bump_values():
    """Raised cosine, 0.1 m high, 0.2 s long: 0, h/2, h, h/2, 0 at quarters."""
    t = np.array([-0.1, 0.0, 0.05, 0.1, 0.15, 0.2, 0.3])
    np.testing.assert_allclose(animation.road_input("bump", t),
                               [0, 0, 0.05, 0.1, 0.05, 0, 0], atol=1e-15)
    shifted = animation.road_input("bump", t + 1.0, height=0.04, duration=0.4, start=1.0)
    np.testing.assert_allclose(shifted[[1, 5]], [0.0, 0.04])
    # smooth: the slope vanishes at both ends
    eps = 1e-6
    slopes = np.diff(animation.road_input("bump", [0, eps, 0.2 - eps, 0.2])) / eps
    np.testing.assert_allclose(slopes[[0, 2]], 0.0, atol=1e-4)


def test_road_input_rejects_bad_values():
    with pytest.raises(ValueError, match="duration"):
        animation.road_input("bump", [0.0], duration=0.0)
    with pytest.raises(ValueError, match="height"):
        animation.road_input("step", [0.0], height=float("inf"))


def lecture_quarter_car(t, state, road, m1, m2, b, ks, kw):
    """The slide's equations, typed in independently of the package."""
    x, xd, y, yd = state
    r = road(t)
    xdd = (b * (yd - xd) + ks * (y - x) - kw * (x - r)) / m1
    ydd = (-ks * (y - x) - b * (yd - xd)) / m2
    return [xd, xdd, yd, ydd]


def test_road_step_response_is_the_models_step():
    resp = animation.road_response(CAR, "step", b=800.0)
    for k, name in enumerate(resp.output_labels):
        ref = CAR.step(output=name, amplitude=animation.STEP_HEIGHT, b=800.0)
        np.testing.assert_allclose(resp.outputs[k], ref.outputs, rtol=0, atol=1e-12)


def test_road_bump_response_matches_the_lecture_equations():
    """forced_response (input linear between samples) against an adaptive
    integration of the slide's equations; 0.1 ms samples."""
    from scipy.integrate import solve_ivp

    params = dict(m1=35.0, m2=250.0, b=2000.0, ks=18000.0, kw=180000.0)
    timepts = np.linspace(0.0, 1.5, 15001)
    resp = animation.road_response(CAR, "bump", timepts=timepts, start=0.1, **params)
    sol = solve_ivp(lecture_quarter_car, (0.0, 1.5), [0.0] * 4, t_eval=timepts,
                    method="DOP853", rtol=1e-11, atol=1e-13, max_step=0.01,
                    args=(lambda t: float(animation.road_input("bump", t, start=0.1)),
                          *params.values()))
    labels = list(resp.output_labels)
    np.testing.assert_allclose(resp.outputs[labels.index("y")], sol.y[2], rtol=0, atol=1e-7)
    np.testing.assert_allclose(resp.outputs[labels.index("x")], sol.y[0], rtol=0, atol=1e-7)
    assert sol.y[0].max() > 0.08          # the wheel follows most of the 0.1 m bump


def test_road_figure_has_both_panels():
    fig = animation.road_figure(CAR)
    assert [ax.get_title() for ax in fig.axes] == ["road step", "road bump"]
    assert [line.get_label() for line in fig.axes[0].lines] == ["road r", "wheel x", "body y"]
    step = fig.axes[0].lines[2].get_ydata()
    np.testing.assert_allclose(step[-1], 100 * animation.STEP_HEIGHT, rtol=1e-3)
