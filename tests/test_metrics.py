"""Key numbers (ee3002.metrics.key_numbers) against closed forms and against
python-control's step_info on an independent, fine time grid."""

import math
import warnings

import control
import numpy as np
import pytest

import ee3002
from ee3002.explorer import step_explorer
from ee3002.metrics import key_numbers, modes, pole_tolerance


def numbers_of(g, t_final, step=1.0, n=1001, rails=None):
    t = np.linspace(0.0, t_final, n)
    y = step * np.asarray(control.step_response(g, timepts=t).outputs, dtype=float)
    if rails:
        y = np.clip(y, *rails)
    return t, y, key_numbers(t, y, [("u", g)], {"u": step}, rails=rails)


@pytest.mark.parametrize("tau", [0.02, 1.0, 20.0])
def test_first_order_closed_forms(tau):
    """Rise time tau ln 9, settling time tau ln 50 (to within a sample),
    steady state exactly the DC gain times the step, no overshoot."""
    t, _, n = numbers_of(control.tf([3.0], [tau, 1.0]), 10 * tau, step=2.0, n=100001)
    dt = t[1]
    assert n["behaviour"] == "settles" and n["settled"] is True
    assert n["steady_state"] == pytest.approx(6.0, rel=1e-12)
    assert abs(n["rise_time"] - tau * math.log(9)) <= dt
    assert abs(n["settling_time"] - tau * math.log(50)) <= dt
    assert n["overshoot"] == 0 and n["dc_gain"] == pytest.approx(3.0)
    assert n["poles"] == [pytest.approx(complex(-1 / tau, 0))]
    assert modes(n["poles"])[0]["tau"] == pytest.approx(tau)


@pytest.mark.parametrize("zeta, wn", [(0.1, 1.0), (0.3, 2.0), (0.7, 50.0)])
def test_second_order_overshoot_and_peak(zeta, wn):
    t, y, n = numbers_of(control.tf([wn**2], [1, 2 * zeta * wn, wn**2]), 60 / (zeta * wn),
                         n=200001)
    expected = 100 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2))
    assert n["overshoot"] == pytest.approx(expected, abs=1e-3)
    assert n["peak"] == pytest.approx(1 + expected / 100, abs=1e-5)
    # the peak time pi / (wn sqrt(1 - zeta^2)), within a sample
    assert abs(n["peak_time"] - math.pi / (wn * math.sqrt(1 - zeta**2))) <= t[1]
    mode = modes(n["poles"])[-1]
    assert mode["wn"] == pytest.approx(wn) and mode["zeta"] == pytest.approx(zeta)


def test_responses_without_a_steady_state():
    # integrator: grows; final rate = step times the gain
    _, _, n = numbers_of(control.tf([-10.0], [1.0, 0.0]), 1.0, step=0.5)
    assert n["behaviour"] == "grows" and n["steady_state"] is None and n["settled"] is False
    assert n["final_rate"] == pytest.approx(-5.0) and n["rate_order"] == 1
    assert n["dc_gain"] is None and n["rise_time"] is None
    # pole at 0 and a stable one: the final rate is the gain without s
    _, _, n = numbers_of(control.tf([6.0], [1.0, 3.0, 0.0]), 5.0)
    assert n["final_rate"] == pytest.approx(2.0)
    # double integrator: the final acceleration
    _, _, n = numbers_of(control.tf([0.4], [2.0, 0.0, 0.0]), 10.0, step=3.0)
    assert n["behaviour"] == "grows" and n["rate_order"] == 2
    assert n["final_rate"] == pytest.approx(0.6)
    # undamped: the frequency; dcgain alone would be finite
    _, _, n = numbers_of(control.tf([9.0], [1.0, 0.0, 9.0]), 10.0)
    assert n["behaviour"] == "oscillates" and n["frequency"] == pytest.approx(3.0)
    assert n["steady_state"] is None and n["dc_gain"] == pytest.approx(1.0)
    # unstable: dcgain is finite (-1) but there is no steady state
    _, _, n = numbers_of(control.tf([1.0], [1.0, -1.0]), 3.0)
    assert n["behaviour"] == "unstable" and n["steady_state"] is None


def test_static_gain_jump_zero_step_and_rails():
    _, _, n = numbers_of(control.tf([-2.0], [1.0]), 1.0, step=1.5)
    assert n["behaviour"] == "static" and n["steady_state"] == pytest.approx(-3.0)
    assert n["rise_time"] is None and n["settling_time"] is None and n["peak"] == -3.0
    # direct feed-through: the output jumps at t = 0, the rise time is 0
    _, _, n = numbers_of(control.tf([2.0, 2.1], [1.0, 1.0]), 8.0)
    assert n["jump"] == pytest.approx(2.0) and n["rise_time"] == 0
    assert n["steady_state"] == pytest.approx(2.1) and n["settled"]
    # a jump to half the final value: the rise time from 10 % (at t = 0) to 90 %
    _, _, n = numbers_of(control.tf([1.0, 2.0], [1.0, 1.0]), 8.0, n=80001)
    assert abs(n["rise_time"] - math.log(1 / 0.2)) <= 1e-4
    # no step: a flat line and no numbers, and no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _, y, n = numbers_of(control.tf([1.0], [1.0, 1.0]), 5.0, step=0.0)
    assert not np.any(y) and n["behaviour"] == "flat"
    assert all(n[k] is None for k in ("steady_state", "rise_time", "settling_time", "peak",
                                      "overshoot", "settled"))
    # rails: an integrator saturates
    t, _, n = numbers_of(control.tf([-10.0], [1.0, 0.0]), 1.0, step=4.0, rails=(-15.0, 15.0))
    assert n["behaviour"] == "saturates" and n["steady_state"] == -15.0 and n["saturated"]
    assert abs(n["saturation_time"] - 15.0 / 40.0) <= t[1]


def test_pole_tolerance_is_relative():
    """At b = 0 the quarter car's poles come out at Re p ~ 1e-16 of their
    size: undamped, not stable nor unstable."""
    car = ee3002.model("quarter_car")
    poles = car.tf("y", "r", b=0.0).poles()
    assert max(abs(p.real) for p in poles) <= pole_tolerance(poles)
    ex = step_explorer(car)
    ex.set(b=0.0)
    assert ex.key_numbers["behaviour"] == "oscillates" and ex.key_numbers["steady_state"] is None


def off_default_points(model):
    """Defaults and, for each parameter, a point at each slider end (where
    the response settles, they are checked)."""
    points = [{}]
    for name, p in model.parameters.items():
        low, high = p.bounds
        points += [{name: low if low > 0 else high / 100}, {name: high}]
    return points


@pytest.mark.parametrize("name", ee3002.models())
def test_key_numbers_match_step_info_on_a_fine_grid(name):
    """Every model, at defaults and off-default points: the explorer's
    numbers against control.step_info on a grid 20 times finer, from the
    model's state space (python-control's own simulation), with the final
    value given from its DC gain: times within one explorer sample (plus a
    fine one), overshoot within what the coarser sampling can miss."""
    model = ee3002.model(name)
    ex = step_explorer(model, views=("step",), rails={}, tie=False)
    main = model.inputs[0]
    checked = 0
    for point in off_default_points(model):
        ex.reset()
        ex.set(**point)
        n = ex.key_numbers
        values = model.values(**point)
        sys = model.ss(**values)[ex.output, main]
        step = ex.values[main]
        if n["behaviour"] != "settles":
            continue
        # the DC gain of the minimal realisation (the cruise car's position
        # state is an unobservable pole at 0 for the speed)
        dcg = complex(np.squeeze(control.minreal(control.ss2tf(sys), tol=1e-9, verbose=False).dcgain()))
        assert n["steady_state"] == pytest.approx(step * dcg.real, rel=1e-9, abs=1e-300)
        t_final = n["t_final"]
        fine = np.linspace(0.0, t_final, 20001)
        y = step * np.asarray(control.step_response(sys, timepts=fine).outputs, dtype=float)
        info = control.step_info(y, fine, yfinal=step * dcg.real)
        dt = t_final / 1000 + fine[1]
        assert abs(n["rise_time"] - info["RiseTime"]) <= dt, (name, point)
        if n["settled"]:
            assert abs(n["settling_time"] - info["SettlingTime"]) <= dt, (name, point)
        # the coarse grid can miss the peak by at most the slope times dt
        slope = float(np.max(np.abs(np.diff(y)))) / fine[1] * t_final / 1000
        assert abs(n["overshoot"] - info["Overshoot"]) <= 100 * slope / abs(step * dcg.real) + 1e-6
        checked += 1
    settles = {"cruise_control", "quarter_car", "bridged_tee"}
    assert checked >= (3 if name in settles else 0), name
