"""Figures: typeset labels, SI-prefixed axes, pole-zero maps, Bode phase."""

import numpy as np
import pytest

import ee3002
from ee3002 import plots


def test_step_figure_axes_are_typeset_and_prefixed():
    fig = plots.step_figure(ee3002.model("disk_drive"))
    ax = fig.axes[0]
    assert ax.get_xlabel() == "time $t$ [ms]"
    assert ax.get_ylabel() == r"$\theta_{2}$ [µrad]"
    assert "$M_{c}$" in ax.get_title() and "1 mN·m" in ax.get_title()
    t = ax.lines[0].get_xdata()
    assert 2.0 <= t[-1] < 2.002               # 2e-3 s shown as 2 ms (grid: dt a power of 2)
    assert ax.get_xlim() == (0.0, 2.0)
    dt = np.diff(t * 1e-3)
    assert np.all(dt == dt[0]) and np.log2(dt[0]) == np.round(np.log2(dt[0]))
    ref = ee3002.model("disk_drive").step(timepts=t * 1e-3, amplitude=1e-3)
    np.testing.assert_allclose(ax.lines[0].get_ydata(), ref.outputs * 1e6, rtol=1e-12)
    assert "theta" not in ax.get_ylabel().replace(r"\theta", "")


def test_undamped_quarter_car_is_sampled_smoothly():
    car = ee3002.model("quarter_car")
    fig = plots.step_figure(car, b=0.0)
    t = fig.axes[0].lines[0].get_xdata()
    wheel_hop = np.max(np.abs(np.linalg.eigvals(car.ss_matrices(b=0.0)[0]).imag))
    assert wheel_hop == pytest.approx(np.sqrt((20000 + 200000) / 40), rel=0.05)
    period = 2 * np.pi / wheel_hop
    assert period / (t[1] - t[0]) >= 60


@pytest.mark.parametrize("t_end, unit, scale", [(100.0, "s", 1.0), (0.1, "ms", 1e-3),
                                                (2e-3, "ms", 1e-3), (5e-4, "µs", 1e-6)])
def test_time_axis_prefix(t_end, unit, scale):
    from matplotlib.figure import Figure

    ax = Figure().add_subplot()
    assert plots.time_axis(ax, t_end) == scale
    assert ax.get_xlabel() == f"time $t$ [{unit}]"


def test_pole_zero_map_of_poles_decades_apart():
    motor = ee3002.model("dc_motor")
    fig = plots.pole_zero_figure(motor)
    ax = fig.axes[0]
    assert ax.get_xscale() == "symlog"
    xs = ax.lines[2].get_xdata()          # after the two axis lines
    lo, hi = ax.get_xlim()
    assert lo < xs.min() and xs.max() < hi      # -1.45e6 and 0 both inside
    assert all(not line.get_clip_on() for line in ax.lines[2:])
    notes = [t.get_text() for t in ax.texts]
    assert any("10⁶" in n for n in notes) and any(n.startswith("−59") for n in notes)
    assert "$\\Theta(s)/V_{a}(s)$" in ax.get_title()


def test_pole_zero_map_marks_multiplicity():
    fig = plots.pole_zero_figure(ee3002.model("satellite"))
    ax = fig.axes[0]
    assert ax.get_legend().get_texts()[0].get_text() == "poles (2)"
    assert [t.get_text() for t in ax.texts] == ["×2  0"]


@pytest.mark.parametrize("name, output, input", [("disk_drive", "theta2", "Mc"),
                                                 ("disk_drive", "theta1", "Mc"),
                                                 ("quarter_car", "y", "r"),
                                                 ("opamp_integrator", "vo", "vin"),
                                                 ("dc_motor", "theta", "va")])
def test_bode_phase_is_the_sum_of_pole_and_zero_angles(name, output, input):
    """Independent of unwrapping: arg K + sum arg(jw - z) - sum arg(jw - p),
    each term continuous in w; equal to python-control's phase mod 360."""
    import control

    model = ee3002.model(name)
    fig = plots.bode_figure(model, pairs=[(output, input)])
    line = fig.axes[1].lines[0]
    w, phase = line.get_xdata(), line.get_ydata()
    g = model.tf(output, input)
    jw = 1j * w
    total = np.zeros_like(w)
    for z in g.zeros():
        total += np.angle(jw - z)
    for p in g.poles():
        total -= np.angle(jw - p) if abs(p) > 0 else np.pi / 2
    k = g.num[0][0][np.nonzero(g.num[0][0])[0][0]] / g.den[0][0][0]
    total = np.degrees(total) + (180.0 if k < 0 else 0.0)
    np.testing.assert_allclose(phase, total, atol=1e-6)
    ref = np.degrees(np.asarray(control.frequency_response(g, w).phase)).ravel()
    np.testing.assert_allclose(np.mod(phase - ref + 180, 360) - 180, 0, atol=1e-6)


def test_disk_drive_head_phase_dips_below_minus_270():
    """What the page's caption must say: -180 deg at low frequency, about
    -345 deg just past the resonance, -270 deg (b s + k over s^4) at the end."""
    fig = plots.bode_figure(ee3002.model("disk_drive"), pairs=[("theta2", "Mc")])
    phase = fig.axes[1].lines[0].get_ydata()
    assert phase[0] == pytest.approx(-180, abs=0.5)
    assert -350 < phase.min() < -340
    assert phase[-1] == pytest.approx(-270, abs=6)   # the zero k/b: 84 of its 90 deg


def test_figures_are_svg_with_a_white_card():
    fig = plots.step_figure(ee3002.model("cruise_control"))
    svg = fig._repr_svg_()
    assert "<svg" in svg and "#ffffff" in svg.lower()
