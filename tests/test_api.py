"""The public surface the notebooks and the book rely on."""

import control
import matplotlib.pyplot as plt
import numpy as np
import pytest
import sympy as sp

import ee3002
from ee3002.metrics import step_metrics

CONTRACT = {
    "cruise_control": (("u",), ("v", "x"), ("m", "b")),
    "quarter_car": (("r",), ("y", "x"), ("m1", "m2", "b", "ks", "kw")),
    "pendulum": (("Tc",), ("theta",), ("m", "l", "g")),
    "satellite": (("Fc", "Md"), ("theta",), ("I", "d")),
    "disk_drive": (("Mc", "Md"), ("theta2", "theta1"), ("I1", "I2", "k", "b")),
    "bridged_tee": (("vi",), ("v3", "v2"), ("R1", "R2", "C1", "C2")),
    "opamp_summer": (("v1", "v2"), ("vo",), ("R1", "R2", "Rf")),
    "opamp_integrator": (("vin",), ("vo",), ("Rin", "C")),
    "dc_motor": (("va",), ("theta", "omega", "ia"), ("Jm", "b", "Kt", "Ke", "Ra", "La")),
    "gear_motor": (("va",), ("theta_load", "omega_load"),
                   ("Jm", "b", "Kt", "Ke", "Ra", "La", "N", "JL", "bL")),
    # ./dev new-example adds entries above this line
}


def contract(name):
    """The hand-written contract of model `name`, or a failure saying where to add it."""
    if name not in CONTRACT:
        pytest.fail(f"model {name!r} has no API contract: add "
                    f'"{name}": ((inputs...), (outputs...), (parameters...)) to CONTRACT in '
                    f"tests/test_api.py")
    return CONTRACT[name]


def test_every_contract_names_a_catalog_model():
    stale = [name for name in CONTRACT if name not in ee3002.models()]
    assert not stale, (f"CONTRACT in tests/test_api.py lists {stale}, which the catalog "
                       f"(src/ee3002/catalog.py, CATALOG) does not hold: remove them")


@pytest.mark.parametrize("name", ee3002.models())
def test_signals_and_parameters_follow_the_contract(name):
    inputs, outputs, params = contract(name)
    m = ee3002.model(name)
    assert m.inputs == inputs
    assert m.outputs[:len(outputs)] == outputs
    assert tuple(m.parameters) == params
    for p in m.parameters.values():
        assert isinstance(p.symbol, sp.Symbol) and p.unit is not None and p.description
        assert p.bounds[0] <= p.default <= p.bounds[1]
    assert all(isinstance(eq, sp.Equality) for eq in m.equations)


def test_lecture_defaults_of_the_pendulum():
    values = ee3002.model("pendulum").values()
    assert values == {"m": 1.0, "l": 1.0, "g": 9.81}


def test_tf_ss_step_types_and_defaults():
    m = ee3002.model("quarter_car")
    g = m.tf("y", "r", m2=300.0)
    assert isinstance(g, control.TransferFunction)
    assert g.input_labels == ["r"] and g.output_labels == ["y"]
    sys = m.ss(m2=300.0)
    assert isinstance(sys, control.StateSpace)
    assert sys.input_labels == ["r"] and sys.output_labels == ["y", "x"]
    resp = m.step()
    assert isinstance(resp, control.TimeResponseData)
    assert resp.time[0] == 0 and resp.time[-1] == m.t_final and resp.outputs.shape == (1001,)
    # Defaults: main output and input.
    np.testing.assert_array_equal(resp.outputs, m.step(output="y", input="r").outputs)


@pytest.mark.parametrize("name", ee3002.models())
def test_ss_and_tf_agree_on_the_imaginary_axis(name):
    """Two derivations (state space by solving for the highest derivatives,
    transfer function by Laplace) give the same frequency response."""
    m = ee3002.model(name)
    sys = m.ss()
    for o in m.outputs:
        for i in m.inputs:
            g = m.tf(o, i)
            h = sys[m.outputs.index(o), m.inputs.index(i)]
            for w in (0.37, 3.1, 290.0, 4.1e4):
                np.testing.assert_allclose(g(1j * w), h(1j * w), rtol=1e-6)


def test_state_space_symbolic_equals_transfer_function():
    """C (sI - A)^-1 B + D equals the Laplace-derived G(s), symbolically."""
    for name in ("cruise_control", "pendulum", "bridged_tee", "dc_motor", "opamp_integrator"):
        m = ee3002.model(name)
        form = m.state_space()
        n = form.A.shape[0]
        g = form.C * (ee3002.s * sp.eye(n) - form.A).inv() * form.B + form.D
        for k, o in enumerate(m.outputs):
            for j, i in enumerate(m.inputs):
                assert sp.simplify(g[k, j] - m.transfer_function(o, i)) == 0


def test_bridged_tee_state_is_the_bridging_capacitor_voltage():
    form = ee3002.model("bridged_tee").state_space()
    assert form.state_names == ("v3 - vi", "v2")
    assert form.D[0, 0] == 1  # C2 couples vi straight to v3


def test_equations_latex_uses_the_lecture_notation():
    text = ee3002.model("dc_motor").equations_latex()
    assert r"\dot{i}_{a}" in text and r"\ddot{\theta}" in text and "(t)" not in text


def test_metrics_of_a_first_order_step():
    t = np.linspace(0, 10, 100001)
    m = step_metrics(t, 2 * (1 - np.exp(-t)))
    assert m["settled"]
    assert abs(m["rise_time"] - np.log(9)) < 1e-3       # 10 % to 90 %: ln 9 time constants
    # 2 % band around the final sample y(10) = 2 (1 - e^-10): about ln 50.
    tail = np.exp(-10.0)
    assert abs(m["settling_time"] + np.log(0.02 * (1 - tail) + tail)) < 1e-4
    assert m["overshoot"] == 0 and abs(m["final"] - 2) < 1e-4


def test_metrics_of_an_underdamped_step():
    zeta, wn = 0.3, 2.0
    sys = control.tf([wn**2], [1, 2 * zeta * wn, wn**2])
    resp = control.step_response(sys, timepts=np.linspace(0, 30, 30001))
    m = step_metrics(resp.time, resp.outputs)
    expected = 100 * np.exp(-zeta * np.pi / np.sqrt(1 - zeta**2))
    assert abs(m["overshoot"] - expected) < 0.01


def test_metrics_of_an_integrator_is_not_settled():
    t = np.linspace(0, 1, 101)
    assert step_metrics(t, t)["settled"] is False


@pytest.mark.parametrize("name", ee3002.models())
def test_explorer_slider_per_parameter_and_redraw_in_place(name):
    from ee3002.explorer import step_explorer

    before = plt.get_fignums()
    model = ee3002.model(name)
    ex = step_explorer(model, tie=False)  # tied, Ke's own slider would do nothing
    assert set(ex.sliders) == set(model.parameters) | set(model.inputs)
    figure, lines = ex.figure, list(ex.lines)
    matters = model.transfer_function().free_symbols
    for pname, p in model.parameters.items():
        slider = ex.sliders[pname]
        assert p.unit in slider.description
        assert abs(slider.value - p.default) <= 1e-12 * abs(p.default)
        for end in (p.bounds[0], p.bounds[1]):
            image, y_before = ex.image.value, lines[0].get_ydata().copy()
            t_before = lines[0].get_xdata().copy()
            slider.value = end
            t, y = lines[0].get_xdata(), lines[0].get_ydata()
            assert np.all(np.isfinite(y))
            assert ex.figure is figure and ex.lines == lines
            if p.symbol in matters and end != p.default:
                # the window follows the dynamics: a first-order lag's curve
                # keeps its shape on a window of 6 tau, so the curve is (t, y)
                assert not (np.array_equal(y, y_before) and np.array_equal(t, t_before)), \
                    (name, pname, end)
                visible = np.max(np.abs(y - y_before)) > 1e-2 * np.max(np.abs(y_before))
                assert ex.image.value != image or not visible, (name, pname, end)
        ex.reset()
        assert abs(slider.value - p.default) <= 1e-12 * abs(p.default)
    assert plt.get_fignums() == before


def test_bode_phase_starts_on_the_low_frequency_branch():
    from ee3002 import plots

    cases = {("disk_drive", "theta2", "Mc"): (-180.0, -270.0),  # 1/s^2, then (b s + k)/s^4
             ("opamp_integrator", "vo", "vin"): (90.0, 90.0),   # -1/(R C s) = +90 deg
             ("cruise_control", "v", "u"): (0.0, -90.0)}
    for (name, o, i), (low, high) in cases.items():
        fig = plots.bode_figure(ee3002.model(name), pairs=[(o, i)])
        phase = fig.axes[1].lines[0].get_ydata()
        assert abs(phase[0] - low) < 1.0 and abs(phase[-1] - high) < 6.0, (name, phase[[0, -1]])
