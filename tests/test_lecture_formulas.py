"""Every transfer function the lecture prints, reproduced by the derivation.

The references here are typed from the slides (``../shared/lecture``); the
models only hold the time-domain equations, so a pass means sympy derived
the slide's result.  Comparisons are symbolic: ``simplify(a - b) == 0``.
"""

import pytest
import sympy as sp

import ee3002
from ee3002 import s


@pytest.mark.parametrize("name", ee3002.models())
def test_every_model_has_a_lecture_formula_test(name):
    """The references are typed by hand: each model has a ``test_<name>...`` here."""
    tests = [key for key in globals() if key.startswith("test_")]
    if not any(key == f"test_{name}" or key.startswith(f"test_{name}_") for key in tests):
        pytest.fail(f"model {name!r} has no lecture-formula test: add a function "
                    f"test_{name}() to tests/test_lecture_formulas.py that compares "
                    f"model.transfer_function(output, input) with the formula the "
                    f"lecture prints, typed by hand")


def same(a, b):
    return sp.simplify(sp.cancel(a - b)) == 0


def sym(model, *names):
    return [model.symbols[n] for n in names]


def test_cruise_control():
    car = ee3002.model("cruise_control")
    m, b = sym(car, "m", "b")
    assert same(car.transfer_function("v", "u"), (1 / m) / (s + b / m))
    assert same(car.transfer_function("x", "u"), (1 / m) / (s * (s + b / m)))


def test_pendulum_linearised_about_zero():
    pend = ee3002.model("pendulum")
    m, l, g = sym(pend, "m", "l", "g")
    assert same(pend.transfer_function("theta", "Tc"), (1 / (m * l**2)) / (s**2 + g / l))


def test_pendulum_jacobian_about_zero_and_pi():
    pend = ee3002.model("pendulum")
    m, l, g = sym(pend, "m", "l", "g")
    down = pend.linearize(theta=0).state_space()
    up = pend.linearize(theta=sp.pi).state_space()
    assert sp.simplify(down.A - sp.Matrix([[0, 1], [-g / l, 0]])) == sp.zeros(2)
    assert sp.simplify(up.A - sp.Matrix([[0, 1], [g / l, 0]])) == sp.zeros(2)
    assert sp.simplify(up.B - sp.Matrix([[0], [1 / (m * l**2)]])) == sp.zeros(2, 1)


def test_satellite_double_integrator():
    sat = ee3002.model("satellite")
    inertia, d = sym(sat, "I", "d")
    # Theta(s)/U(s) = (1/I)(1/s^2) with U = Fc d + Md.
    assert same(sat.transfer_function("theta", "Md"), 1 / (inertia * s**2))
    assert same(sat.transfer_function("theta", "Fc"), d / (inertia * s**2))


@pytest.mark.parametrize("disturbance", ["Mc", "Md"])
def test_disk_drive_undamped_forms(disturbance):
    disk = ee3002.model("disk_drive")
    i1, i2, k = sym(disk, "I1", "I2", "k")
    undamped = disk._transfer_matrix(frozenset({"b"}))
    row = {o: disk.outputs.index(o) for o in disk.outputs}
    col = disk.inputs.index(disturbance)
    den = i1 * i2 * s**2 * (s**2 + k / i1 + k / i2)
    assert same(undamped[row["theta2"], col], k / den)
    assert same(undamped[row["theta1"], col], (i2 * s**2 + k) / den)
    # The same by substituting b = 0 into the general derivation.
    b = disk.symbols["b"]
    assert same(disk.transfer_function("theta2", disturbance).subs(b, 0), k / den)


def test_opamp_summer():
    summer = ee3002.model("opamp_summer")
    r1, r2, rf = sym(summer, "R1", "R2", "Rf")
    assert same(summer.transfer_function("vo", "v1"), -rf / r1)
    assert same(summer.transfer_function("vo", "v2"), -rf / r2)


def test_opamp_integrator():
    integ = ee3002.model("opamp_integrator")
    rin, c = sym(integ, "Rin", "C")
    assert same(integ.transfer_function("vo", "vin"), -1 / (rin * c * s))


def test_dc_motor_with_and_without_inductance():
    motor = ee3002.model("dc_motor")
    jm, b, kt, ke, ra, la = sym(motor, "Jm", "b", "Kt", "Ke", "Ra", "La")
    full = kt / (s * ((jm * s + b) * (la * s + ra) + kt * ke))
    short = (kt / ra) / (jm * s**2 + (b + kt * ke / ra) * s)
    assert same(motor.transfer_function("theta", "va"), full)
    assert same(motor.transfer_function("theta", "va").subs(la, 0), short)
    assert same(motor._transfer_matrix(frozenset({"La"}))[0, 0], short)


def test_dc_motor_la_zero_is_second_order():
    motor = ee3002.model("dc_motor")
    assert motor.ss(La=0).nstates == 2
    assert motor.ss().nstates == 3
    assert len(motor.tf(La=0).den[0][0]) == 3  # s^2 + a s + 0
    assert len(motor.tf().den[0][0]) == 4


def test_gear_motor_is_the_reflected_dc_motor():
    """Independent reference: the textbook reflected-inertia result."""
    gear = ee3002.model("gear_motor")
    jm, b, kt, ke, ra, la, n, jl, bl = sym(gear, "Jm", "b", "Kt", "Ke", "Ra", "La", "N",
                                           "JL", "bL")
    j_load, b_load = jm * n**2 + jl, b * n**2 + bl
    reference = n * kt / (s * ((j_load * s + b_load) * (la * s + ra) + n**2 * kt * ke))
    assert same(gear.transfer_function("theta_load", "va"), reference)
    assert same(gear.transfer_function("theta_motor", "va"), n * reference)
    assert same(gear.transfer_function("omega_load", "va"), s * reference)


def test_bridged_tee_against_impedance_nodal_analysis():
    """Independent reference: the nodal admittance matrix written in s."""
    tee = ee3002.model("bridged_tee")
    r1, r2, c1, c2 = sym(tee, "R1", "R2", "C1", "C2")
    vi = sp.Symbol("Vi")
    v2, v3 = sp.symbols("V2 V3")
    node2 = (v2 - vi) / r1 + (v2 - v3) / r2 + s * c1 * v2
    node3 = (v3 - v2) / r2 + s * c2 * (v3 - vi)
    solution = sp.solve([node2, node3], [v2, v3], dict=True)[0]
    assert same(tee.transfer_function("v3", "vi"), solution[v3] / vi)
    assert same(tee.transfer_function("v2", "vi"), solution[v2] / vi)


def test_quarter_car_against_the_slides_laplace_form():
    """The slide's Laplace-domain equations, solved independently."""
    car = ee3002.model("quarter_car")
    m1, m2, b, ks, kw = sym(car, "m1", "m2", "b", "ks", "kw")
    x, y, r = sp.symbols("X Y R")
    eqs = [
        s**2 * x + (b / m1) * s * (x - y) + (ks / m1) * (x - y) + (kw / m1) * x - (kw / m1) * r,
        s**2 * y + (b / m2) * s * (y - x) + (ks / m2) * (y - x),
    ]
    solution = sp.solve(eqs, [x, y], dict=True)[0]
    assert same(car.transfer_function("y", "r"), solution[y] / r)
    assert same(car.transfer_function("x", "r"), solution[x] / r)


@pytest.mark.parametrize("name", ee3002.models())
def test_laplace_rule_agrees_with_sympy_laplace_transform(name):
    """The zero-initial-condition rule equals sympy's own transform."""
    from ee3002.derive import t

    model = ee3002.model(name).linear
    for eq, ours in zip(model.equations, model.laplace_equations()):
        expr = eq.lhs - eq.rhs
        theirs = sp.laplace_transform(expr, t, s, noconds=True)
        at_rest = {f.subs(t, 0): 0 for f in model._all_signals}
        at_rest.update({sp.Subs(sp.Derivative(f, t), t, 0): 0 for f in model._all_signals})
        theirs = theirs.subs(at_rest)
        theirs = theirs.replace(
            lambda e: isinstance(e, sp.LaplaceTransform),
            lambda e: sp.Function(e.args[0].func.__name__[0].upper()
                                  + e.args[0].func.__name__[1:])(s))
        assert sp.simplify(theirs - (ours.lhs - ours.rhs)) == 0, (name, eq)
