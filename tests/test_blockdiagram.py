"""Block-diagram ("Simulink") models against the models and closed forms."""

import numpy as np
import pytest

import ee3002
from ee3002 import blockdiagram as bd

PENDULUM = ee3002.model("pendulum")
SATELLITE = ee3002.model("satellite")


@pytest.mark.parametrize("linear, torque", [(True, 1.0), (True, 15.0), (False, 1.0),
                                            (False, 8.0)])
def test_pendulum_loop_matches_model_step(linear, torque):
    """1 N·m stays near theta = 0; 8 and 15 N·m exceed m g l = 9.81 N·m at
    the top of the swing or throughout, so the nonlinear pendulum goes over."""
    loop = bd.pendulum_loop(PENDULUM, linear=linear)
    resp = bd.simulate(loop, t_final=10.0, amplitude=torque)
    ref = PENDULUM.step(t_final=10.0, amplitude=torque, linear=linear)
    np.testing.assert_allclose(resp.time, ref.time)
    np.testing.assert_allclose(resp.outputs, ref.outputs, rtol=0, atol=1e-6)


def test_linear_loop_is_the_lecture_exercise():
    """theta'' = -9.81 theta + 1: theta = (1 - cos(sqrt(9.81) t)) / 9.81."""
    resp = bd.simulate(bd.pendulum_loop(PENDULUM, linear=True), t_final=10.0, amplitude=1.0)
    t = resp.time
    np.testing.assert_allclose(resp.outputs, (1 - np.cos(np.sqrt(9.81) * t)) / 9.81,
                               rtol=0, atol=1e-8)


@pytest.mark.parametrize("torque", [1.0, 4.0])
def test_nonlinear_loop_conserves_energy(torque):
    """With a constant torque, m l^2 w^2 / 2 + m g l (1 - cos th) - Tc th = 0."""
    m, l, g = 2.0, 0.5, 9.81
    loop = bd.pendulum_loop(PENDULUM, linear=False, m=m, l=l, g=g)
    resp = bd.simulate(loop, t_final=10.0, amplitude=torque)
    labels = list(resp.state_labels)
    theta = resp.states[labels.index("integrator_2_x[0]")]
    omega = resp.states[labels.index("integrator_1_x[0]")]
    np.testing.assert_allclose(theta, resp.outputs, rtol=0, atol=1e-12)
    energy = 0.5 * m * l**2 * omega**2 + m * g * l * (1 - np.cos(theta)) - torque * theta
    np.testing.assert_allclose(energy, 0.0, rtol=0, atol=1e-6 * torque * max(1, theta.max()))


def test_linear_loop_transfer_function_equals_model():
    import control

    loop = bd.pendulum_loop(PENDULUM, linear=True, m=2.0, l=0.5)
    g = control.ss2tf(loop)
    ref = PENDULUM.tf(m=2.0, l=0.5)
    w = np.array([0.5, 1.0, 3.0, 10.0])
    np.testing.assert_allclose(g(1j * w), ref(1j * w), rtol=1e-12)
    np.testing.assert_allclose(np.sort_complex(g.poles()),
                               np.sort_complex([-1j, 1j]) * np.sqrt(9.81 / 0.5),
                               rtol=1e-10)


def test_pendulum_loop_parameters_are_validated():
    with pytest.raises(ValueError, match="l = -1"):
        bd.pendulum_loop(PENDULUM, l=-1.0)
    with pytest.raises(ValueError, match="unknown parameter"):
        bd.pendulum_loop(PENDULUM, length=1.0)
    with pytest.raises(ValueError, match="pendulum"):
        bd.pendulum_loop(SATELLITE)


def test_pendulum_loop_with_parameters_matches_model():
    # not powers of two, so that the two right-hand sides round differently
    loop = bd.pendulum_loop("pendulum", linear=False, m=1.3, l=0.7, g=3.71)
    resp = bd.simulate(loop, t_final=10.0, amplitude=2.0)
    ref = PENDULUM.step(t_final=10.0, amplitude=2.0, linear=False, m=1.3, l=0.7, g=3.71)
    np.testing.assert_allclose(resp.outputs, ref.outputs, rtol=0, atol=1e-6)


@pytest.mark.parametrize("inertia, arm", [(100.0, 1.0), (40.0, 2.5)])
def test_satellite_thruster_step_is_a_parabola(inertia, arm):
    sat = bd.satellite_double_integrator(SATELLITE, I=inertia, d=arm)
    resp = bd.simulate(sat, t_final=10.0, amplitude=1.0, input="Fc")
    t = resp.time
    np.testing.assert_allclose(resp.outputs, arm * t**2 / (2 * inertia), rtol=0, atol=1e-9)
    ref = SATELLITE.step(t_final=10.0, input="Fc", I=inertia, d=arm)
    np.testing.assert_allclose(resp.outputs, ref.outputs, rtol=0, atol=1e-9)


def test_satellite_disturbance_and_superposition():
    sat = bd.satellite_double_integrator(SATELLITE)
    md = bd.simulate(sat, t_final=10.0, amplitude=0.5, input="Md")
    ref = SATELLITE.step(t_final=10.0, input="Md", amplitude=0.5)
    np.testing.assert_allclose(md.outputs, ref.outputs, rtol=0, atol=1e-9)
    t = md.time
    np.testing.assert_allclose(md.outputs, 0.5 * t**2 / (2 * 100.0), rtol=0, atol=1e-9)
    both = bd.simulate(sat, t_final=10.0, amplitude={"Fc": 2.0, "Md": -0.5})
    fc = SATELLITE.step(t_final=10.0, input="Fc", amplitude=2.0)
    np.testing.assert_allclose(both.outputs, fc.outputs - ref.outputs, rtol=0, atol=1e-9)
    np.testing.assert_allclose(both.outputs, (2.0 * 1.0 - 0.5) * t**2 / 200.0, rtol=0,
                               atol=1e-9)


def test_simulate_rejects_bad_input():
    sat = bd.satellite_double_integrator(SATELLITE)
    with pytest.raises(ValueError, match="unknown input 'Tc'"):
        bd.simulate(sat, input="Tc")
    with pytest.raises(ValueError, match="finite"):
        bd.simulate(sat, amplitude=float("nan"))
    with pytest.raises(ValueError, match="evenly spaced"):
        bd.simulate(sat, timepts=[0.0, 1.0, 3.0])
    with pytest.raises(ValueError, match="t_final"):
        bd.simulate(sat, t_final=-1.0)


def test_response_figure_draws_every_response():
    import matplotlib.pyplot as plt

    sat = bd.satellite_double_integrator(SATELLITE)
    resp = bd.simulate(sat, t_final=2.0)
    t = resp.time
    fig = bd.response_figure({"block diagram": resp, "closed form": (t, t**2 / 200)},
                             title="satellite", ylabel="θ [rad]",
                             styles={"closed form": {"ls": "--"}})
    assert plt.get_fignums() == []
    lines = fig.axes[0].lines
    assert [line.get_label() for line in lines] == ["block diagram", "closed form"]
    np.testing.assert_allclose(lines[0].get_ydata(), lines[1].get_ydata(), atol=1e-12)
    assert lines[1].get_linestyle() == "--"


# ------------------------------------------------- one description, two uses
CRUISE = ee3002.model("cruise_control")
DIAGRAMS = {
    "pendulum": lambda: bd.pendulum_diagram(PENDULUM),
    "pendulum_linear": lambda: bd.pendulum_diagram(PENDULUM, linear=True),
    "satellite": lambda: bd.satellite_diagram(SATELLITE),
    "cruise_control": lambda: bd.cruise_control_diagram(CRUISE),
}


@pytest.mark.parametrize("name", sorted(DIAGRAMS))
def test_drawing_and_interconnect_have_the_same_blocks_and_wiring(name):
    import matplotlib.pyplot as plt

    diagram = DIAGRAMS[name]()
    fig = bd.draw(diagram)
    system = bd.interconnect(diagram)
    assert plt.get_fignums() == []
    assert set(fig.blocks) == {sub.name for sub in system.syslist}
    assert fig.wires == bd.wiring(system)
    # every block but the sums is a box with its label in the picture
    texts = [t.get_text() for t in fig.findobj(__import__("matplotlib.text").text.Text)]
    for block, tex in fig.blocks.items():
        if diagram.block(block).kind != "sum":
            assert "$" + tex.replace(r"\frac", r"\dfrac") + "$" in texts, (block, tex)
    assert fig.get_label().startswith("Block diagram of")
    assert fig.caption.startswith("Block diagram of")
    svg = fig._repr_svg_()
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg


def test_block_labels_are_the_models_symbols():
    fig = bd.draw(bd.pendulum_diagram(PENDULUM))
    assert fig.blocks["input_gain"] == r"\frac{1}{m l^{2}}"
    assert fig.blocks["integrator_1"] == r"\frac{1}{s}"
    assert fig.blocks["gravity"] == r"-\frac{g}{l} \sin{\left(\cdot \right)}"
    cruise = bd.draw(bd.cruise_control_diagram(CRUISE))
    assert cruise.blocks["friction"] == r"\frac{b}{m}"
    assert cruise.wires >= {("integrator_v", "friction"), ("friction", "sum")}


@pytest.mark.parametrize("params", [{}, {"m": 1500.0, "b": 120.0}])
def test_cruise_control_loop_simulates_the_models_step(params):
    loop = bd.cruise_control_loop(CRUISE, **params)
    resp = bd.simulate(loop, t_final=100.0, amplitude=500.0)
    for k, out in enumerate(("v", "x")):
        ref = CRUISE.step(t_final=100.0, amplitude=500.0, output=out, **params)
        np.testing.assert_allclose(resp.outputs[k], ref.outputs, rtol=0,
                                   atol=1e-7 * np.max(np.abs(ref.outputs)))
    # closed form v = (u/b)(1 - exp(-b t/m))
    m, b = params.get("m", 1000.0), params.get("b", 50.0)
    np.testing.assert_allclose(resp.outputs[0], 500.0 / b * (1 - np.exp(-b * resp.time / m)),
                               rtol=0, atol=1e-7)


def test_diagram_alt_text_names_every_block():
    alt = bd.satellite_diagram(SATELLITE).alt
    assert alt.startswith("Block diagram of the satellite")
    assert alt.count("a block that") == 5 and "integrates θ̈" in alt
