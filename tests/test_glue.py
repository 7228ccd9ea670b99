"""glue.numbers against closed forms; the formatters."""

import math

import numpy as np
import pytest

import ee3002
from ee3002 import glue


def test_cruise_control_numbers_are_the_first_order_closed_forms():
    car = ee3002.model("cruise_control")
    n = glue.numbers("car", car, glue=False)
    m, b, u = 1000.0, 50.0, 500.0
    tau = m / b
    assert n["poles"].value == pytest.approx([-b / m])
    assert n["time_constant"].value == pytest.approx(tau)
    assert n["dc_gain"].value == pytest.approx(1 / b)
    assert n["final"].value == pytest.approx(u / b)
    assert n["overshoot"].value == 0
    # 10-90 %: tau ln 9; 2 % band: tau ln 50 (sampled every 5 ms)
    assert n["rise_time"].value == pytest.approx(tau * math.log(9), abs=0.01)
    assert n["settling_time"].value == pytest.approx(tau * math.log(50), abs=0.01)
    assert n["settling_time"].text == "78.2 s" and n["final"].text == "10 m/s"
    assert n["amplitude"].text == "500 N" and n["dc_gain"].text == "0.02 m/s/N"


def test_undamped_pendulum_peak_is_twice_the_static_angle():
    pend = ee3002.model("pendulum")
    n = glue.numbers("pend", pend, glue=False)
    wn = math.sqrt(9.81)
    assert n["natural_frequency"].value == pytest.approx(wn)
    assert n["damping_ratio"].value == pytest.approx(0.0, abs=1e-12)
    assert n["peak"].value == pytest.approx(2 / 9.81, rel=1e-6)
    # undamped: every peak is as high; key_numbers takes the sample farthest
    # from zero, at an odd multiple of the half period pi/wn
    half_periods = n["peak_time"].value / (math.pi / wn)
    assert round(half_periods) % 2 == 1
    assert half_periods == pytest.approx(round(half_periods), abs=1e-2 * wn / math.pi)
    assert "settling_time" not in n and "final" not in n   # it never settles
    assert n["poles"].text == "±3.13j 1/s"


def test_disk_drive_flexible_mode():
    disk = ee3002.model("disk_drive")
    n = glue.numbers("disk", disk, glue=False)
    i1, i2, k, b = 5e-6, 1e-6, 526.0, 2.1e-3
    wn = math.sqrt(k * (1 / i1 + 1 / i2))
    zeta = b * (1 / i1 + 1 / i2) / (2 * wn)
    assert n["natural_frequency"].value == pytest.approx(wn, rel=1e-9)
    assert n["damping_ratio"].value == pytest.approx(zeta, rel=1e-9)
    assert n["dc_gain"].text == "∞" and "(×2)" in n["poles"].text


def test_final_values_against_closed_forms():
    """The bridged tee passes DC (final value 1 V); the DC motor's speed
    settles at Kt/(b Ra + Kt Ke) rad/s per volt without overshoot (two
    real poles)."""
    tee = ee3002.model("bridged_tee")
    n = glue.numbers("tee", tee, glue=False)
    assert n["final"].value == pytest.approx(1.0)
    assert n["dc_gain"].value == pytest.approx(1.0)
    motor = ee3002.model("dc_motor")
    w = glue.numbers("motor", motor, output="omega", glue=False)
    kt, ke, ra, b = 0.0274, 0.0274, 4.0, 3.5077e-6
    assert w["final"].value == pytest.approx(kt / (b * ra + kt * ke), rel=1e-9)
    assert w["overshoot"].value == pytest.approx(0.0, abs=1e-6)


def test_glue_calls_myst_nb(monkeypatch):
    import myst_nb

    seen = {}
    monkeypatch.setattr(myst_nb, "glue", lambda name, value, display=True:
                        seen.__setitem__(name, (value, display)))
    n = glue.numbers("car", ee3002.model("cruise_control"))
    # glued with a non-breaking space: a sentence never breaks 78.2 from s
    assert seen["car_settling_time"] == ("78.2\u00a0s", False)
    assert set(seen) == {f"car_{k}" for k in n}
    assert "| `car_settling_time` | 78.2 s |" in n._repr_markdown_()


@pytest.mark.parametrize("value, unit, text", [
    (0.0125, "s", "12.5 ms"), (2.5e-6, "s", "2.5 µs"), (1e-3, "N·m", "1 mN·m"),
    (4.7e-10, "F", "470 pF"), (1.0e4, "Ω", "10 kΩ"), (3.0, "rad/s", "3 rad/s"),
    (9.996, "s", "10 s"), (999.6, "s", "1 ks"), (-0.05, "m", "−50 mm")])
def test_si(value, unit, text):
    """glue.si is the explorer's formatter: the page and its explorer agree."""
    from ee3002.explorer_description import engineering

    assert glue.si(value, unit) == text == engineering(value, unit)


def test_numbers_are_the_explorers_key_numbers():
    """One definition of each number: glue.numbers quotes key_numbers."""
    from ee3002.metrics import key_numbers
    from ee3002.plots import step_timepts

    car = ee3002.model("quarter_car")
    n = glue.numbers("qcar", car, glue=False)
    t = step_timepts(car, min_points=10001)
    y = car.step(timepts=t, amplitude=car.step_amplitude).outputs
    key = key_numbers(t, y, [("r", car.tf("y", "r"))], {"r": car.step_amplitude})
    for name, value in (("final", "steady_state"), ("overshoot", "overshoot"),
                        ("rise_time", "rise_time"), ("settling_time", "settling_time"),
                        ("peak", "peak"), ("peak_time", "peak_time")):
        assert n[name].value == pytest.approx(key[value], rel=1e-12), name
    assert n["overshoot"].text == glue.si(key["overshoot"], "") + " %"


def test_text_formats_and_glues(monkeypatch):
    import myst_nb

    seen = {}
    monkeypatch.setattr(myst_nb, "glue", lambda name, value, display=True:
                        seen.__setitem__(name, (value, display)))
    assert glue.text("pend_period", 2 * math.pi / math.sqrt(9.81), "s") == "2.01 s"
    assert seen == {"pend_period": ("2.01\u00a0s", False)}
    with pytest.raises(ValueError, match="name = 'my period'"):
        glue.text("my period", 1.0, "s")


def test_bad_prefix_is_refused():
    with pytest.raises(ValueError, match="name_prefix"):
        glue.numbers("my car", ee3002.model("cruise_control"), glue=False)
