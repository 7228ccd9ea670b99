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
    assert n["settling_time"].text == "78.2 s" and n["final"].text == "10.0 m/s"
    assert n["amplitude"].text == "500 N" and n["dc_gain"].text == "0.02 m/s/N"


def test_undamped_pendulum_peak_is_twice_the_static_angle():
    pend = ee3002.model("pendulum")
    n = glue.numbers("pend", pend, glue=False)
    wn = math.sqrt(9.81)
    assert n["natural_frequency"].value == pytest.approx(wn)
    assert n["damping_ratio"].value == pytest.approx(0.0, abs=1e-12)
    assert n["peak"].value == pytest.approx(2 / 9.81, rel=1e-6)
    assert n["peak_time"].value == pytest.approx(math.pi / wn, abs=1e-2)
    assert "settling_time" not in n and "final" not in n   # it never settles
    assert n["poles"].text == "0 ± j3.13 1/s"


def test_disk_drive_flexible_mode():
    disk = ee3002.model("disk_drive")
    n = glue.numbers("disk", disk, glue=False)
    i1, i2, k, b = 5e-6, 1e-6, 526.0, 2.1e-3
    wn = math.sqrt(k * (1 / i1 + 1 / i2))
    zeta = b * (1 / i1 + 1 / i2) / (2 * wn)
    assert n["natural_frequency"].value == pytest.approx(wn, rel=1e-9)
    assert n["damping_ratio"].value == pytest.approx(zeta, rel=1e-9)
    assert n["dc_gain"].text == "∞" and "(×2)" in n["poles"].text


def test_second_order_overshoot_against_the_closed_form():
    """Quarter car with the wheel made rigid is not available; use the DC
    motor's speed with La: two real poles, no overshoot, and the bridged
    tee's exact final value 1 V."""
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
    assert seen["car_settling_time"] == ("78.2 s", False)
    assert set(seen) == {f"car_{k}" for k in n}
    assert "| `car_settling_time` | 78.2 s |" in n._repr_markdown_()


@pytest.mark.parametrize("value, unit, text", [
    (0.0125, "s", "12.5 ms"), (2.5e-6, "s", "2.50 µs"), (1e-3, "N·m", "1.00 mN·m"),
    (4.7e-10, "F", "470 pF"), (1.0e4, "Ω", "10.0 kΩ"), (3.0, "rad/s", "3.00 rad/s"),
    (9.996, "s", "10.0 s"), (-0.05, "m", "−50.0 mm")])
def test_si(value, unit, text):
    assert glue.si(value, unit) == text


def test_bad_prefix_is_refused():
    with pytest.raises(ValueError, match="name_prefix"):
        glue.numbers("my car", ee3002.model("cruise_control"), glue=False)
