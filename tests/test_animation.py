"""Animations: self-contained HTML players with the requested frames."""

import re

import matplotlib.pyplot as plt
import numpy as np
import pytest

import ee3002
from ee3002 import animation

PENDULUM = ee3002.model("pendulum")
CAR = ee3002.model("quarter_car")


def frame_count(html):
    return len(re.findall(r"frames\[\d+\] = \"data:image/png;base64,", html))


@pytest.fixture(autouse=True)
def no_pyplot_figures():
    plt.close("all")
    yield
    assert plt.get_fignums() == []


def test_pendulum_animation_default_is_small_and_offline():
    html = animation.pendulum_animation(PENDULUM, amplitude=1.0).data
    assert frame_count(html) == 60
    assert not re.search(r"https?://", html)
    assert len(html) < 1_000_000
    assert "fa fa-" not in html            # icons replaced, no icon font needed


@pytest.mark.parametrize("linear", [True, False])
def test_pendulum_animation_frames(linear):
    html = animation.pendulum_animation(PENDULUM, amplitude=8.0, linear=linear, frames=7,
                                        t_final=3.0, l=0.5).data
    assert frame_count(html) == 7
    assert not re.search(r"https?://", html)


@pytest.mark.parametrize("road", ["step", "bump"])
def test_quarter_car_animation_frames(road):
    html = animation.quarter_car_animation(CAR, road=road, frames=9, b=500.0).data
    assert frame_count(html) == 9
    assert not re.search(r"https?://", html)
    assert len(html) < 500_000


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
