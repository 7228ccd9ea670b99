"""Derived models against independent simulations and analytic solutions.

The ODEs below are written by hand from the physics, separately from the
models' sympy equations, and integrated with scipy's ``solve_ivp`` (LSODA,
which switches to a stiff method where needed; tight tolerances).  Every (output, input) pair of every
model is compared through two routes: the derived state space
(``model.step``) and the derived transfer function (``model.tf``).
"""

import math

import control
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import ee3002


# Each entry: (state derivative f(x, u, p), outputs g(x, u, p) -> {name: value}, n states).
def cruise(p):
    return (lambda x, u: [x[1], (u["u"] - p["b"] * x[1]) / p["m"]],
            lambda x, u: {"x": x[0], "v": x[1]}, 2)


def quarter_car(p):
    def f(x, u):
        xw, vw, yb, vb = x
        fs = p["ks"] * (yb - xw) + p["b"] * (vb - vw)
        return [vw, (fs - p["kw"] * (xw - u["r"])) / p["m1"], vb, -fs / p["m2"]]
    return f, (lambda x, u: {"x": x[0], "y": x[2]}), 4


def pendulum_linear(p):
    return (lambda x, u: [x[1], u["Tc"] / (p["m"] * p["l"] ** 2) - p["g"] / p["l"] * x[0]],
            lambda x, u: {"theta": x[0]}, 2)


def satellite(p):
    return (lambda x, u: [x[1], (u["Fc"] * p["d"] + u["Md"]) / p["I"]],
            lambda x, u: {"theta": x[0]}, 2)


def disk_drive(p):
    def f(x, u):
        t1, w1, t2, w2 = x
        coupling = p["k"] * (t1 - t2) + p["b"] * (w1 - w2)
        return [w1, (u["Mc"] + u["Md"] - coupling) / p["I1"], w2, coupling / p["I2"]]
    return f, (lambda x, u: {"theta1": x[0], "theta2": x[2]}), 4


def bridged_tee(p):
    # States: capacitor voltages vC1 = v2 and vC2 = v3 - v1 (continuous at the step).
    def f(x, u):
        v2, vc2 = x
        v3 = vc2 + u["vi"]
        i_r2 = (v2 - v3) / p["R2"]
        return [((u["vi"] - v2) / p["R1"] - i_r2) / p["C1"], i_r2 / p["C2"]]
    return f, (lambda x, u: {"v2": x[0], "v3": x[1] + u["vi"]}), 2


def opamp_summer(p):
    return (lambda x, u: [],
            lambda x, u: {"vo": -p["Rf"] * (u["v1"] / p["R1"] + u["v2"] / p["R2"])}, 0)


def opamp_integrator(p):
    return (lambda x, u: [-u["vin"] / (p["Rin"] * p["C"])], lambda x, u: {"vo": x[0]}, 1)


def dc_motor(p):
    def f(x, u):
        theta, omega, ia = x
        return [omega, (p["Kt"] * ia - p["b"] * omega) / p["Jm"],
                (u["va"] - p["Ra"] * ia - p["Ke"] * omega) / p["La"]]
    return f, (lambda x, u: {"theta": x[0], "omega": x[1], "ia": x[2]}), 3


def gear_motor(p):
    # Motor and load coupled through an ideal gear: the load inertia and
    # friction reflected to the motor shaft are JL/N^2 and bL/N^2.
    j = p["Jm"] + p["JL"] / p["N"] ** 2
    bb = p["b"] + p["bL"] / p["N"] ** 2

    def f(x, u):
        theta_m, omega_m, ia = x
        return [omega_m, (p["Kt"] * ia - bb * omega_m) / j,
                (u["va"] - p["Ra"] * ia - p["Ke"] * omega_m) / p["La"]]
    return f, (lambda x, u: {"theta_motor": x[0], "theta_load": x[0] / p["N"],
                             "omega_load": x[1] / p["N"], "ia": x[2]}), 3


# ./dev new-example adds hand-written ODEs above this line


#: Model name -> its hand-written ODE (above).
HAND = {
    "cruise_control": cruise, "quarter_car": quarter_car, "pendulum": pendulum_linear,
    "satellite": satellite, "disk_drive": disk_drive, "bridged_tee": bridged_tee,
    "opamp_summer": opamp_summer, "opamp_integrator": opamp_integrator,
    "dc_motor": dc_motor, "gear_motor": gear_motor,
    # ./dev new-example adds entries above this line
}


def hand(name):
    """The hand-written ODE of model `name`, or a failure saying where to add it."""
    if name not in HAND:
        pytest.fail(f"model {name!r} has no hand-written ODE: in tests/test_simulation.py "
                    f"write a function {name}(p) returning (f(x, u), g(x, u), n_states) "
                    f"from the physics, and add \"{name}\": {name} to HAND")
    return HAND[name]


def test_every_hand_written_ode_names_a_catalog_model():
    stale = [name for name in HAND if name not in ee3002.models()]
    assert not stale, (f"HAND in tests/test_simulation.py lists {stale}, which the catalog "
                       f"(src/ee3002/catalog.py, CATALOG) does not hold: remove them")


def hand_step(name, output, input, amplitude, timepts, params):
    f, g, n = hand(name)(params)
    model = ee3002.model(name)
    u = {i: (amplitude if i == input else 0.0) for i in model.inputs}
    if n == 0:
        return np.full_like(timepts, g([], u)[output])
    sol = solve_ivp(lambda _t, x: f(x, u), (0, timepts[-1]), np.zeros(n), method="LSODA",
                    t_eval=timepts, rtol=1e-10, atol=1e-14)
    assert sol.success
    return np.array([g(x, u)[output] for x in sol.y.T])


PAIRS = [(name, o, i) for name in ee3002.models()
         for o in ee3002.model(name).outputs for i in ee3002.model(name).inputs]


def scale(y):
    return max(np.max(np.abs(y)), 1e-300)


@pytest.mark.parametrize("name,output,input", PAIRS)
def test_step_matches_independent_ode(name, output, input):
    model = ee3002.model(name)
    params = model.values()
    amplitude = model.step_amplitude
    t = model.default_timepts()
    reference = hand_step(name, output, input, amplitude, t, params)
    by_ss = model.step(output=output, input=input, amplitude=amplitude).outputs
    np.testing.assert_allclose(by_ss, reference, rtol=1e-6, atol=1e-7 * scale(reference))
    by_tf = amplitude * control.step_response(model.tf(output, input), timepts=t).outputs
    np.testing.assert_allclose(by_tf, reference, rtol=1e-6, atol=1e-7 * scale(reference))


@pytest.mark.parametrize("name", ee3002.models())
def test_step_matches_ode_off_defaults(name):
    """Same check at a point away from the defaults, inside the bounds."""
    model = ee3002.model(name)
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    params = {n: float(np.exp(rng.uniform(np.log(max(p.bounds[0], p.bounds[1] * 1e-3)),
                                          np.log(p.bounds[1]))))
              for n, p in model.parameters.items() if n != "La"}
    t = model.default_timepts()
    values = model.values(**params)
    for output in model.outputs:
        reference = hand_step(name, output, model.inputs[0], 1.0, t, values)
        got = model.step(output=output, **params).outputs
        np.testing.assert_allclose(got, reference, rtol=1e-6, atol=1e-7 * scale(reference))


def test_cruise_control_analytic_first_order():
    car = ee3002.model("cruise_control")
    m, b, u = 1200.0, 60.0, 500.0
    resp = car.step(amplitude=u, m=m, b=b)
    analytic = (u / b) * (1 - np.exp(-b * resp.time / m))
    np.testing.assert_allclose(resp.outputs, analytic, rtol=1e-9, atol=1e-12)


def test_linear_pendulum_analytic_lecture_exercise():
    """theta'' = -9.81 theta + 1: theta = (1/9.81)(1 - cos(sqrt(9.81) t))."""
    pend = ee3002.model("pendulum")
    resp = pend.step(amplitude=1.0)
    assert resp.time[-1] == 10.0
    analytic = (1 / 9.81) * (1 - np.cos(np.sqrt(9.81) * resp.time))
    np.testing.assert_allclose(resp.outputs, analytic, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("input", ["Md", "Fc"])
def test_satellite_analytic_parabola(input):
    sat = ee3002.model("satellite")
    resp = sat.step(input=input, I=250.0, d=0.8)
    gain = 0.8 if input == "Fc" else 1.0
    np.testing.assert_allclose(resp.outputs, gain * resp.time**2 / (2 * 250.0),
                               rtol=1e-9, atol=1e-12)


def test_opamp_integrator_ramp():
    integ = ee3002.model("opamp_integrator")
    resp = integ.step(amplitude=0.5, Rin=47e3, C=2.2e-6)
    np.testing.assert_allclose(resp.outputs, -0.5 * resp.time / (47e3 * 2.2e-6), rtol=1e-9)


def test_timepts_are_returned_exactly():
    t = np.array([0.0, 0.1, 0.25, 1.0, 3.0])
    resp = ee3002.model("quarter_car").step(timepts=t)
    np.testing.assert_array_equal(resp.time, t)


def test_stiff_motor_step_is_exact():
    """La = 3e-6 H beside a 60 rad/s mechanical pole: exact, not integrated."""
    motor = ee3002.model("dc_motor")
    t = np.linspace(0, 0.1, 1001)
    params = dict(La=3e-6)
    values = motor.values(**params)
    for output in ("theta", "omega", "ia"):
        reference = hand_step("dc_motor", output, "va", 1.0, t, values)
        got = motor.step(timepts=t, output=output, **params).outputs
        np.testing.assert_allclose(got, reference, rtol=1e-6, atol=1e-8 * scale(reference))
    # And it is indistinguishable from the La = 0 model in speed (the
    # electrical pole is 1e6 times faster) but not identical.
    omega = motor.step(timepts=t, output="omega", **params).outputs
    short = motor.step(timepts=t, output="omega", La=0).outputs
    assert 0 < np.max(np.abs(omega - short)) < 1e-3 * np.max(np.abs(short))


def test_dc_motor_steady_speed_final_value_theorem():
    motor = ee3002.model("dc_motor")
    p = motor.values()
    omega = motor.step(output="omega", t_final=1.0).outputs
    expected = p["Kt"] / (p["b"] * p["Ra"] + p["Kt"] * p["Ke"])
    assert omega[-1] == pytest.approx(expected, rel=1e-9)


# ------------------------------------------------------------ nonlinear pendulum
def nonlinear_reference(amplitude, t, m=1.0, l=1.0, g=9.81):
    """Runge-Kutta DOP853 at rtol 1e-13: another family of methods than the
    model's (LSODA, Adams multistep, ee3002.integrate), at a tolerance ten
    times tighter."""
    def f(_t, x):
        return [x[1], amplitude / (m * l**2) - g / l * math.sin(x[0])]
    sol = solve_ivp(f, (0, t[-1]), [0.0, 0.0], method="DOP853", t_eval=t, rtol=1e-13,
                    atol=1e-14)
    return sol.y[0]


@pytest.mark.parametrize("amplitude", [1.0, 8.0, 15.0])
def test_nonlinear_pendulum_accurate_to_1e_6(amplitude):
    pend = ee3002.model("pendulum")
    resp = pend.step(amplitude=amplitude, linear=False)
    reference = nonlinear_reference(amplitude, resp.time)
    assert np.max(np.abs(resp.outputs - reference)) < 1e-6


@pytest.mark.parametrize(("amplitude", "m", "l", "g", "relative"), [
    (1.0, 2.0, 0.5, 9.81, 1e-8), (15.0, 2.0, 0.5, 9.81, 1e-8),
    # Every corner of the sliders (m, l, g, step); the fastest, m = l = 0.1
    # and 20 N·m, spins ~1.6e5 revolutions in 10 s, about 5e6 right-hand-side
    # evaluations (10 to 20 s) whose local errors add up.
    *[(20.0, m, l, g, 1e-6) for m in (0.1, 10.0) for l in (0.1, 5.0) for g in (1.0, 25.0)],
    # (a step of 0 is rest: the energy is exactly 0)
    (0.0, 0.1, 0.1, 25.0, 1e-6)])
def test_nonlinear_pendulum_conserves_energy(amplitude, m, l, g, relative):
    """(1/2) m l^2 w^2 - Tc theta + m g l (1 - cos theta) = 0 along the motion."""
    pend = ee3002.model("pendulum")
    resp = pend.step(amplitude=amplitude, linear=False, m=m, l=l, g=g)
    theta, omega = resp.states
    energy = 0.5 * m * l**2 * omega**2 - amplitude * theta + m * g * l * (1 - np.cos(theta))
    work = amplitude * np.max(np.abs(theta))
    assert np.max(np.abs(energy)) < relative * max(work, 1.0)


def test_nonlinear_approaches_linear_for_small_steps():
    pend = ee3002.model("pendulum")
    errors = []
    for amplitude in (1e-1, 1e-2, 1e-3):
        lin = pend.step(amplitude=amplitude).outputs
        non = pend.step(amplitude=amplitude, linear=False).outputs
        errors.append(np.max(np.abs(non - lin)) / np.max(np.abs(lin)))
    # The relative error of the linearisation shrinks with the step, roughly
    # as amplitude^2 (the next term of sin is theta^3 / 6).
    assert errors[0] < 0.01
    assert errors[1] < errors[0] / 50 and errors[2] < errors[1] / 50


def test_nonlinear_differs_visibly_for_a_large_step():
    pend = ee3002.model("pendulum")
    lin = pend.step(amplitude=15.0).outputs
    non = pend.step(amplitude=15.0, linear=False).outputs
    # 15 N·m exceeds m g l = 9.81 N·m: the pendulum goes over the top.
    assert np.max(non) > 2 * math.pi
    assert np.max(np.abs(non - lin)) > 1.0


def test_explorer_stop_ends_a_spinning_pendulum_two_turns_in():
    """Over the top the nonlinear curve stops where |theta| reaches 4 pi; until
    then it is the full integration's, and where it swings nothing changes."""
    pend = ee3002.model("pendulum")
    stop = pend.explorer_stop
    assert stop.output == "theta" and stop.bound == pytest.approx(4 * math.pi)
    full = pend.step(amplitude=15.0, linear=False)
    stopped = pend.step(amplitude=15.0, linear=False, stop=stop)
    crossing = np.interp(4 * math.pi, full.outputs, full.time)  # theta rises monotonically here
    assert stopped.stopped == pytest.approx(crossing, abs=1e-4)
    kept = stopped.time < stopped.stopped
    np.testing.assert_allclose(stopped.outputs[kept], full.outputs[kept], rtol=1e-9, atol=1e-12)
    assert np.all(np.isnan(stopped.outputs[~kept])) and np.all(np.isnan(stopped.states[:, ~kept]))
    assert "over the top" in stopped.note and f"t = {stopped.stopped:.3g} s" in stopped.note
    # The fastest corner: two turns within 0.04 s, not 10^6 rad.
    corner = pend.step(amplitude=20.0, linear=False, stop=stop, m=0.1, l=0.1, g=25.0)
    assert 0.0 < corner.stopped < 0.05 and np.nanmax(np.abs(corner.outputs)) < 4 * math.pi
    # A swing that never goes over: no stop, the same curve.
    swing = pend.step(amplitude=4.0, linear=False, stop=stop)
    assert swing.stopped is None and swing.note is None
    # (integrated in pieces of 16, 32, ... samples: the same to the tolerance)
    np.testing.assert_allclose(swing.outputs, pend.step(amplitude=4.0, linear=False).outputs,
                               rtol=0, atol=1e-9)
    assert pend.step(amplitude=15.0, stop=stop).stopped is None  # linear: ignored


def test_pendulum_explorer_stops_its_nonlinear_curve_and_says_why():
    import matplotlib

    matplotlib.use("Agg")
    from ee3002.explorer import Explorer

    pend = ee3002.model("pendulum")
    explorer = Explorer(pend, curves={"linearised": {}, "nonlinear": {"linear": False}})
    assert "over the top" not in explorer.numbers.value  # 1 N·m swings
    explorer.set(Tc=15.0)
    linear, nonlinear = (np.asarray(line.get_ydata(), dtype=float) for line in explorer.lines)
    stopped = pend.step(amplitude=15.0, linear=False, stop=pend.explorer_stop).stopped
    assert np.all(np.isfinite(linear))
    np.testing.assert_array_equal(np.isnan(nonlinear), explorer.result["time"] > stopped)
    assert np.nanmax(nonlinear) < 4 * math.pi
    assert (f"nonlinear: over the top: it spins on, faster every turn: it stops at "
            f"t = {stopped:.3g} s") in explorer.numbers.value
    assert explorer.step_axes[0].get_ylim()[1] <= 20  # fits the two turns, not 722 rad


def test_stop_is_validated():
    pend = ee3002.model("pendulum")
    with pytest.raises(ValueError, match="unknown output 'omega'"):
        pend.step(linear=False, stop=ee3002.system.Stop("omega", 1.0, "x"))
    with pytest.raises(ValueError, match=r"stop bound = -1.0 rad must be finite and > 0"):
        pend.step(linear=False, stop=ee3002.system.Stop("theta", -1.0, "x"))
    with pytest.raises(ValueError, match="must be an ee3002.system.Stop"):
        pend.step(linear=False, stop=("theta", 1.0))


def test_inverted_pendulum_is_unstable():
    pend = ee3002.model("pendulum")
    up = pend.linearize(theta=math.pi)
    poles = np.sort(up.tf().poles().real)
    np.testing.assert_allclose(poles, [-math.sqrt(9.81), math.sqrt(9.81)], rtol=1e-12)
    down = pend.linearize()
    np.testing.assert_allclose(np.sort(down.tf().poles().imag),
                               [-math.sqrt(9.81), math.sqrt(9.81)], rtol=1e-12)


def test_holding_torque_equilibrium():
    pend = ee3002.model("pendulum")
    tilted = pend.linearize(theta=math.pi / 6)
    m, l, g = (pend.symbols[n] for n in "mlg")
    import sympy as sp
    assert sp.simplify(tilted.operating_point["Tc"] - m * g * l / 2) == 0
    # Small oscillations about a tilted equilibrium: w^2 = (g/l) cos(theta0).
    poles = tilted.tf().poles()
    np.testing.assert_allclose(np.abs(poles.imag), math.sqrt(9.81 * math.cos(math.pi / 6)),
                               rtol=1e-12)


def test_timepts_need_not_start_at_zero_and_the_step_is_at_zero():
    car = ee3002.model("quarter_car")
    full = car.step(timepts=np.linspace(0, 3, 301))
    late = car.step(timepts=np.linspace(1, 3, 201))
    np.testing.assert_allclose(late.outputs, full.outputs[100:], rtol=1e-9, atol=1e-15)
    pend = ee3002.model("pendulum")
    late = pend.step(timepts=[2.0, 5.0], linear=False)
    full = pend.step(timepts=np.linspace(0, 5, 6), linear=False)
    np.testing.assert_allclose(late.outputs, full.outputs[[2, 5]], atol=1e-8)


@pytest.mark.parametrize("name,output,input", PAIRS)
def test_step_matches_python_control_forced_response(name, output, input):
    """Our exact sampling equals python-control's matrix-exponential route."""
    model = ee3002.model(name)
    t = model.default_timepts()
    sys = model.ss()
    u = np.zeros((len(model.inputs), len(t)))
    u[model.inputs.index(input)] = 2.5
    reference = control.forced_response(sys, t, u).outputs
    reference = np.atleast_2d(reference)[model.outputs.index(output)]
    got = model.step(output=output, input=input, amplitude=2.5).outputs
    np.testing.assert_allclose(got, reference, rtol=1e-9, atol=1e-12 * scale(reference))


def test_expm_matches_a_40_digit_reference():
    """scipy's expm (which ee3002 uses) on the stiff disk drive and random
    matrices; step_samples' repeated squaring against mpmath's exp(M k dt)."""
    import mpmath
    from scipy.linalg import expm

    from ee3002.expm import step_samples

    mpmath.mp.dps = 40
    rng = np.random.default_rng(7)
    model = ee3002.model("disk_drive")
    a, b, *_ = model.ss_matrices(I1=1.5557873905699793e-06, I2=4.3134716642223634e-07,
                                 k=4765.859288466391, b=0.009909153975280619)
    stiff = np.zeros((5, 5))
    stiff[:4, :4], stiff[:4, 4] = a * 2e-6, b[:, 1] * 2e-6
    # Random matrices of norm near 1000 (exp ~ 1e140, far from any A dt of
    # the lecture): scipy is within 3.8e-10 elementwise (the removed balanced
    # Padé copy was within 1e-11); everywhere else, the stiff case included,
    # within 1e-11.
    cases = [(stiff, 1e-11)] + [(rng.standard_normal((n, n)) * size / n,
                                 1e-9 if size > 100 else 1e-11)
                                for n in (1, 2, 3, 5, 7) for size in (1e-6, 1e-2, 1.0, 30.0, 1e3)]
    for m, rtol in cases:
        exact = np.array(mpmath.expm(mpmath.matrix(m.tolist())).tolist(), dtype=float)
        tol = 1e-13 * np.max(np.abs(exact))
        np.testing.assert_allclose(expm(m), exact, rtol=rtol, atol=tol)
    samples = step_samples(a, b[:, 1], 2e-6, 1001)
    for k in (1, 7, 100, 1000):
        exact = mpmath.expm(mpmath.matrix((stiff * k).tolist()))
        column = np.array([float(exact[i, 4]) for i in range(4)])
        np.testing.assert_allclose(samples[:, k], column, rtol=1e-9,
                                   atol=1e-12 * np.max(np.abs(column)))
