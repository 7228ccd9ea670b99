"""The equation printer: declared equations as the slides write them,
derived results in canonical form, deviations, line breaking."""

import re

import pytest
import sympy as sp

import ee3002
from ee3002 import printing
from ee3002.derive import s, t

#: Every model's declared equations, typed from the slides
#: (/work/shared/lecture/README.md), in the lecture's dot notation.
SLIDES = {
    "cruise_control": [r"m \ddot{x} + b \dot{x} = u", r"v = \dot{x}"],
    "quarter_car": [
        r"b \left(\dot{y} - \dot{x}\right) + k_{s} \left(y - x\right) - k_{w} \left(x - r\right)"
        r" = m_{1} \ddot{x}",
        r"- k_{s} \left(y - x\right) - b \left(\dot{y} - \dot{x}\right) = m_{2} \ddot{y}"],
    "pendulum": [r"T_{c} - m g l \sin{\theta} = m l^{2} \ddot{\theta}"],
    "satellite": [r"F_{c} d + M_{d} = I \ddot{\theta}"],
    "disk_drive": [
        r"I_{1} \ddot{\theta}_{1} + b \left(\dot{\theta}_{1} - \dot{\theta}_{2}\right)"
        r" + k \left(\theta_{1} - \theta_{2}\right) = M_{c} + M_{d}",
        r"I_{2} \ddot{\theta}_{2} + b \left(\dot{\theta}_{2} - \dot{\theta}_{1}\right)"
        r" + k \left(\theta_{2} - \theta_{1}\right) = 0"],
    "bridged_tee": [
        r"\frac{v_{2} - v_{i}}{R_{1}} + \frac{v_{2} - v_{3}}{R_{2}} + C_{1} \dot{v}_{2} = 0",
        r"\frac{v_{3} - v_{2}}{R_{2}} + C_{2} \left(\dot{v}_{3} - \dot{v}_{i}\right) = 0"],
    "opamp_summer": [r"\frac{v_{1}}{R_{1}} + \frac{v_{2}}{R_{2}} + \frac{v_{o}}{R_{f}} = 0"],
    "opamp_integrator": [r"\frac{v_{in}}{R_{in}} + C \dot{v}_{o} = 0"],
    "dc_motor": [r"L_{a} \dot{i}_{a} + R_{a} i_{a} = v_{a} - K_{e} \dot{\theta}",
                 r"J_{m} \ddot{\theta} + b \dot{\theta} = K_{t} i_{a}",
                 r"\omega = \dot{\theta}"],
    "gear_motor": [r"L_{a} \dot{i}_{a} + R_{a} i_{a} = v_{a} - K_{e} \dot{\theta}_{m}",
                   r"J_{m} \ddot{\theta}_{m} + b \dot{\theta}_{m} = K_{t} i_{a} - \tau",
                   r"J_{L} \ddot{\theta}_{L} + b_{L} \dot{\theta}_{L} = N \tau",
                   r"\theta_{m} = N \theta_{L}",
                   r"\omega_{L} = \dot{\theta}_{L}"],
}


def _rows(tex):
    body = tex.removeprefix(r"\begin{aligned}").removesuffix(r"\end{aligned}")
    return [row.replace("&", "").replace(r"\quad", "").strip()
            for row in body.split(r" \\ ")]


def test_every_model_has_its_slide_equations():
    assert set(SLIDES) == set(ee3002.models())


@pytest.mark.parametrize("name", sorted(SLIDES))
def test_declared_equations_print_as_the_slides_write_them(name):
    model = ee3002.model(name)
    assert [printing.equation_latex(eq) for eq in model.declared_equations] == SLIDES[name]
    # the page's block: one row per equation, the same text
    assert [re.sub(" +", " ", r) for r in _rows(model.equations_latex())] == SLIDES[name]


def _independent_residuals(name, sym):
    """Each slide equation as lhs - rhs, typed again with evaluation on."""
    D = lambda f, n=1: sp.Derivative(f, (t, n))  # noqa: E731
    g = sym
    table = {
        "cruise_control": lambda: [g["m"] * D(g["x"], 2) + g["b"] * D(g["x"]) - g["u"],
                           g["v"] - D(g["x"])],
        "quarter_car": lambda: [
            g["b"] * (D(g["y"]) - D(g["x"])) + g["ks"] * (g["y"] - g["x"])
            - g["kw"] * (g["x"] - g["r"]) - g["m1"] * D(g["x"], 2),
            -g["ks"] * (g["y"] - g["x"]) - g["b"] * (D(g["y"]) - D(g["x"]))
            - g["m2"] * D(g["y"], 2)],
        "pendulum": lambda: [g["Tc"] - g["m"] * g["g"] * g["l"] * sp.sin(g["theta"])
                     - g["m"] * g["l"] ** 2 * D(g["theta"], 2)],
        "satellite": lambda: [g["Fc"] * g["d"] + g["Md"] - g["I"] * D(g["theta"], 2)],
        "disk_drive": lambda: [
            g["I1"] * D(g["theta1"], 2) + g["b"] * (D(g["theta1"]) - D(g["theta2"]))
            + g["k"] * (g["theta1"] - g["theta2"]) - g["Mc"] - g["Md"],
            g["I2"] * D(g["theta2"], 2) + g["b"] * (D(g["theta2"]) - D(g["theta1"]))
            + g["k"] * (g["theta2"] - g["theta1"])],
        "bridged_tee": lambda: [
            (g["v2"] - g["vi"]) / g["R1"] + (g["v2"] - g["v3"]) / g["R2"]
            + g["C1"] * D(g["v2"]),
            (g["v3"] - g["v2"]) / g["R2"] + g["C2"] * (D(g["v3"]) - D(g["vi"]))],
        "opamp_summer": lambda: [g["v1"] / g["R1"] + g["v2"] / g["R2"] + g["vo"] / g["Rf"]],
        "opamp_integrator": lambda: [g["vin"] / g["Rin"] + g["C"] * D(g["vo"])],
        "dc_motor": lambda: [
            g["La"] * D(g["ia"]) + g["Ra"] * g["ia"] - g["va"] + g["Ke"] * D(g["theta"]),
            g["Jm"] * D(g["theta"], 2) + g["b"] * D(g["theta"]) - g["Kt"] * g["ia"],
            g["omega"] - D(g["theta"])],
        "gear_motor": lambda: [
            g["La"] * D(g["ia"]) + g["Ra"] * g["ia"] - g["va"]
            + g["Ke"] * D(g["theta_motor"]),
            g["Jm"] * D(g["theta_motor"], 2) + g["b"] * D(g["theta_motor"])
            - g["Kt"] * g["ia"] + g["tau"],
            g["JL"] * D(g["theta_load"], 2) + g["bL"] * D(g["theta_load"])
            - g["N"] * g["tau"],
            g["theta_motor"] - g["N"] * g["theta_load"],
            g["omega_load"] - D(g["theta_load"])],
    }
    return table[name]()


@pytest.mark.parametrize("name", sorted(SLIDES))
def test_declared_form_equals_the_equations_sympy_uses(name):
    model = ee3002.model(name)
    for declared, used, typed in zip(model.declared_equations, model.equations,
                                     _independent_residuals(name, model.symbols)):
        assert printing.evaluated(declared) == used
        assert sp.expand(used.lhs - used.rhs - typed) == 0
        # the declared (unevaluated) tree is the same mathematics
        assert sp.expand(declared.lhs.doit() - declared.rhs.doit() - typed) == 0


def _terms_descending(poly_tex):
    """Powers of s in a printed polynomial, in print order."""
    powers = []
    for term in re.split(r" [+-] (?![^(]*\\right\))", poly_tex):
        m = re.search(r"s\^\{(\d+)\}(?!.*s\^)", term)
        powers.append(int(m.group(1)) if m else (1 if re.search(r"\bs\b", term) else 0))
    return powers


def test_transfer_functions_are_polynomials_in_descending_powers():
    car = ee3002.model("quarter_car")
    tex = car.transfer_function_latex()
    # long: broken into P(s)/Q(s), each row short
    assert r"\frac{Y(s)}{R(s)} &= \frac{P(s)}{Q(s)}" in tex
    rows = _rows(tex)
    assert rows[1] == r"P(s) = b k_{w} s + k_{s} k_{w}"
    assert rows[2].startswith(r"Q(s) = m_{1} m_{2} s^{4} + b \left(m_{1} + m_{2}\right) s^{3}")
    assert all(printing.visible_length(row) <= printing.MAX_LINE for row in rows)
    # the printed polynomial is the derived one
    den = sp.fraction(sp.cancel(car.transfer_function()))[1]
    assert sp.Poly(den, s).all_coeffs()[0] == car.symbols["m1"] * car.symbols["m2"]
    assert ee3002.model("dc_motor").transfer_function_latex() == (
        r"\frac{\Theta(s)}{V_{a}(s)} = \frac{K_{t}}{J_{m} L_{a} s^{3} + \left(J_{m} R_{a}"
        r" + b L_{a}\right) s^{2} + \left(K_{t} K_{e} + b R_{a}\right) s}")
    assert ee3002.model("cruise_control").transfer_function_latex() == \
        r"\frac{V(s)}{U(s)} = \frac{1}{m s + b}"
    assert ee3002.model("opamp_integrator").transfer_function_latex() == \
        r"\frac{V_{o}(s)}{V_{in}(s)} = - \frac{1}{R_{in} C s}"


@pytest.mark.parametrize("name", sorted(SLIDES))
def test_printed_transfer_function_is_the_derived_one(name):
    """Parse the printed numerator and denominator back: same function."""
    model = ee3002.model(name)
    g = model.transfer_function()
    num, den = sp.fraction(sp.cancel(g))
    p_num = printing.polynomial(num)
    p_den = printing.polynomial(den)
    assert sp.simplify(printing.evaluated(p_num) / printing.evaluated(p_den) - g) == 0
    for p in (p_num, p_den):
        tex = printing.latex(p, order="none")
        powers = _terms_descending(tex)
        assert powers == sorted(powers, reverse=True), tex


def test_laplace_forms_collect_each_signal_highest_power_first():
    rows = _rows(ee3002.model("quarter_car").laplace_latex())
    assert rows == [
        r"\left(m_{1} s^{2} + b s + k_{s} + k_{w}\right) X(s) - \left(b s + k_{s}\right) Y(s)"
        r" = k_{w} R(s)",
        r"\left(m_{2} s^{2} + b s + k_{s}\right) Y(s) - \left(b s + k_{s}\right) X(s) = 0"]
    assert _rows(ee3002.model("pendulum").laplace_latex()) == [
        r"\left(m l^{2} s^{2} + m l g\right) \Theta(s) = T_{c}(s)"]


def test_linearisation_prints_highest_derivative_first_and_deviations():
    pend = ee3002.model("pendulum")
    # about theta = 0 the deviation is the signal itself: no delta
    assert _rows(pend.linear.equations_latex()) == [
        r"m l^{2} \ddot{\theta} + m l g \theta = T_{c}"]
    up = pend.linearize(theta=sp.pi)
    assert up.deviations and not pend.linear.deviations
    assert _rows(up.equations_latex()) == [
        r"m l^{2} \delta\ddot{\theta} - m l g \delta\theta = \delta T_{c}"]
    assert up.transfer_function_latex() == \
        r"\frac{\delta\Theta(s)}{\delta T_{c}(s)} = \frac{1}{m l^{2} s^{2} - m l g}"
    # the API's names stay
    assert up.inputs == ("Tc",) and up.outputs == ("theta",)
    # the printed equation is the linearisation: m l^2 th'' - m g l th = Tc
    m, l, g = (pend.symbols[k] for k in "mlg")
    th, tc = pend.symbols["theta"], pend.symbols["Tc"]
    eq = up.equations[0]
    assert sp.expand(eq.lhs - eq.rhs - (-m * l**2 * sp.Derivative(th, (t, 2))
                                        + m * g * l * th + tc)) == 0 or \
        sp.expand(eq.lhs - eq.rhs + (-m * l**2 * sp.Derivative(th, (t, 2))
                                     + m * g * l * th + tc)) == 0


def test_aligned_breaks_long_sums_between_terms():
    x = sp.symbols("x0:12")
    with sp.evaluate(False):
        long = sp.Add(*[sp.Mul(sp.Symbol("a"), xi) for xi in x])
    tex = printing.aligned("y", long, width=30)
    rows = _rows(tex)
    assert len(rows) > 1
    assert all(printing.visible_length(r) <= 30 for r in rows)
    joined = " ".join(rows).replace("y = ", "")
    assert joined == printing.latex(printing._flatten(long), order="none")


def test_dots_sit_on_the_base_letter():
    assert printing.latex(sp.Derivative(sp.Function("theta_m")(t), (t, 2))) == \
        r"\ddot{\theta}_{m}"
    assert printing.latex(sp.Derivative(sp.Function("i_a")(t), t)) == r"\dot{i}_{a}"
