"""ee3002.integrate: scipy's LSODA on sympy-printed right-hand sides, against analytic solutions."""

import math

import numpy as np
import pytest
import sympy as sp

from ee3002 import integrate

x, v, z, u, w, c = sp.symbols("x v z u w c")


def oscillator():
    """x'' = u - w^2 x (undamped spring-mass, unit mass); output x."""
    return integrate.lambdify_system([v, u - w**2 * x], [x], [x, v], [u], [w])


def test_oscillator_matches_the_analytic_solution():
    times = np.linspace(0.0, 20.0, 2001)
    states, outputs, evaluations, stopped = oscillator().simulate([0.0, 0.0], [2.0], [3.0],
                                                                 times, 1e-11, 1e-14)
    expected = 2.0 / 9.0 * (1 - np.cos(3.0 * times))
    np.testing.assert_allclose(outputs[:, 0], expected, rtol=0, atol=1e-11)
    np.testing.assert_allclose(states[:, 1], 2.0 / 3.0 * np.sin(3.0 * times), rtol=0,
                               atol=1e-11)
    assert stopped is None
    # steps no longer than a sample interval (2000 of them): LSODA takes
    # one or two evaluations a step, not millions
    assert len(times) - 1 < evaluations < 20_000


def test_three_states_nonlinear_output_and_initial_state():
    """x' = -c x, v' = x, z' = x v, from x0 = 1: closed forms for all three."""
    system = integrate.lambdify_system([-c * x, x, x * v], [x * v + z, sp.sin(z)],
                                      [x, v, z], [], [c])
    times = np.array([0.0, 0.1, 0.5, 1.0, 3.0])
    states, outputs, *_ = system.simulate([1.0, 0.0, 0.0], [], [0.7], times, 1e-12, 1e-15)
    xs = np.exp(-0.7 * times)
    vs = (1 - xs) / 0.7
    zs = (1 - xs) ** 2 / (2 * 0.7**2)  # z' = x v = v v' (v' = x): z = v^2 / 2
    np.testing.assert_allclose(states, np.column_stack([xs, vs, zs]), rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(outputs[:, 0], xs * vs + zs, rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(outputs[:, 1], np.sin(zs), rtol=1e-10, atol=1e-14)


def test_tighter_tolerance_is_more_accurate():
    times = np.linspace(0.0, 50.0, 51)  # long steps: the tolerance, not the sampling, decides
    expected = 1.0 / 4.0 * (1 - np.cos(2.0 * times))
    errors = []
    for rtol in (1e-6, 1e-9, 1e-12):
        _, y, *_ = oscillator().simulate([0.0, 0.0], [1.0], [2.0], times, rtol, rtol * 1e-3)
        errors.append(np.max(np.abs(y[:, 0] - expected)))
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-10


def test_blow_up_raises():
    """x' = x^2 from 1 leaves the finite numbers at t = 1."""
    system = integrate.lambdify_system([x**2], [x], [x], [], [])
    with pytest.raises(RuntimeError, match="integration failed"):
        system.simulate([1.0], [], [], np.linspace(0.0, 2.0, 21), 1e-10, 1e-12)


def test_up_to_the_blow_up_it_is_exact():
    system = integrate.lambdify_system([x**2], [x], [x], [], [])
    times = np.linspace(0.0, 0.9, 10)
    # LSODA's error grows with the solution (tenfold here): at rtol 1e-12 it
    # measured 2e-10 relative at t = 0.9, so it is asked for 1e-13.
    _, y, *_ = system.simulate([1.0], [], [], times, 1e-13, 1e-15)
    np.testing.assert_allclose(y[:, 0], 1 / (1 - times), rtol=1e-10)


def test_unknown_symbols_are_refused():
    with pytest.raises(ValueError, match=r"\['w'\] are neither states, inputs nor parameters"):
        integrate.lambdify_system([v, -(w**2) * x], [x], [x, v], [], [])


def test_pendulum_period_for_a_large_swing():
    """Released from rest at 2 rad (no torque): the period is 4 K(sin^2(1)) / w."""
    from scipy.special import ellipk

    system = integrate.lambdify_system([v, -(w**2) * sp.sin(x)], [x], [x, v], [], [w])
    period = 4 * ellipk(math.sin(1.0) ** 2) / 2.5
    times = np.array([0.0, period / 2, period, 3 * period])
    _, y, *_ = system.simulate([2.0, 0.0], [], [2.5], times, 1e-12, 1e-15)
    np.testing.assert_allclose(y[:, 0], [2.0, -2.0, 2.0, 2.0], rtol=0, atol=1e-9)


def test_stop_at_a_bound_finds_the_crossing():
    """x'' = u from rest: x = u t^2 / 2 reaches the bound 1 at t = sqrt(2 / u)."""
    system = integrate.lambdify_system([v, u], [x, v], [x, v], [u], [])
    times = np.linspace(0.0, 10.0, 1001)
    states, outputs, _, stopped = system.simulate([0.0, 0.0], [3.0], [], times, 1e-11, 1e-14,
                                                  stop=(0, 1.0))
    assert stopped == pytest.approx(math.sqrt(2 / 3.0), rel=1e-9)
    inside = times < stopped
    np.testing.assert_allclose(outputs[inside, 0], 1.5 * times[inside] ** 2, rtol=1e-10,
                               atol=1e-14)
    np.testing.assert_allclose(states[inside, 1], 3.0 * times[inside], rtol=1e-10, atol=1e-14)
    assert np.all(np.isnan(outputs[~inside])) and np.all(np.isnan(states[~inside]))


def test_stop_never_reached_changes_nothing_beyond_the_tolerance():
    times = np.linspace(0.0, 20.0, 2001)
    whole = oscillator().simulate([0.0, 0.0], [2.0], [3.0], times, 1e-11, 1e-14)
    pieces = oscillator().simulate([0.0, 0.0], [2.0], [3.0], times, 1e-11, 1e-14,
                                   stop=(0, 1.0))  # the swing peaks at 4/9
    assert pieces.stopped is None
    expected = 2.0 / 9.0 * (1 - np.cos(3.0 * times))
    np.testing.assert_allclose(pieces.outputs[:, 0], expected, rtol=0, atol=1e-11)
    np.testing.assert_allclose(pieces.outputs, whole.outputs, rtol=0, atol=2e-11)


def test_stop_on_a_negative_excursion_and_at_the_start():
    system = integrate.lambdify_system([u], [x], [x], [u], [])  # x = u t
    times = np.linspace(0.0, 1.0, 101)
    run = system.simulate([0.0], [-4.0], [], times, 1e-12, 1e-14, stop=(0, 2.0))
    assert run.stopped == pytest.approx(0.5, rel=1e-10)
    assert np.isnan(run.outputs[51:]).all() and np.isfinite(run.outputs[:50]).all()
    at_once = system.simulate([3.0], [1.0], [], times, 1e-12, 1e-14, stop=(0, 2.0))
    assert at_once.stopped == 0.0 and at_once.outputs[0, 0] == 3.0
    assert np.isnan(at_once.outputs[1:]).all()
