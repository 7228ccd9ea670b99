"""The python contract of the explorer: step_explorer, set, values,
key_numbers; the window that follows the dynamics; every input; several
outputs; rails; tied parameters; words and units."""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest

import ee3002
from ee3002 import explorer_description as desc
from ee3002.explorer import step_explorer

KEYS = {"steady_state", "settled", "rise_time", "settling_time", "overshoot", "peak",
        "dc_gain", "poles", "t_final"}


@pytest.mark.parametrize("name", ee3002.models())
def test_contract_at_defaults(name):
    before = plt.get_fignums()
    model = ee3002.model(name)
    ex = step_explorer(name)
    assert KEYS <= set(ex.key_numbers)
    assert list(ex.values) == [*model.parameters, *model.inputs]
    assert ex.values[model.inputs[0]] == model.step_amplitude
    assert all(ex.values[i] == 0 for i in model.inputs[1:])
    assert all(isinstance(p, complex) for p in ex.key_numbers["poles"])
    assert ex.key_numbers["t_final"] == ex.result["time"][-1]
    assert ex.image.value[:8] == b"\x89PNG\r\n\x1a\n"
    assert plt.get_fignums() == before


def test_summer_sums_every_input():
    ex = step_explorer("opamp_summer")
    ex.set(v1=1.0, v2=0.5)
    # vo = -(Rf/R1) v1 - (Rf/R2) v2 = -2 - 0.5
    assert ex.key_numbers["steady_state"] == pytest.approx(-2.5)
    assert ex.key_numbers["behaviour"] == "static" and ex.key_numbers["rise_time"] is None
    assert ex.values["v2"] == 0.5
    ex.set(R2=10e3)
    assert ex.key_numbers["steady_state"] == pytest.approx(-3.0)
    ex.set(v1=0.0, v2=0.0)
    assert ex.key_numbers["behaviour"] == "flat" and ex.key_numbers["steady_state"] is None


def test_window_follows_the_dynamics():
    car = step_explorer("cruise_control")
    n = car.key_numbers
    assert n["t_final"] == 200.0 and n["steady_state"] == pytest.approx(10.0)
    car.set(m=2000.0)  # "double m: ... ends at the same speed"
    assert car.key_numbers["steady_state"] == pytest.approx(10.0)
    assert abs(car.result["y"][0][0][-1] - 10.0) < 0.05
    assert car.key_numbers["rise_time"] == pytest.approx(2 * n["rise_time"], abs=1.0)
    tee = step_explorer("bridged_tee")
    base = tee.key_numbers
    tee.set(R1=10 * tee.values["R1"], R2=10 * tee.values["R2"])
    assert tee.key_numbers["t_final"] == pytest.approx(10 * base["t_final"])
    assert tee.key_numbers["settling_time"] == pytest.approx(10 * base["settling_time"], rel=1e-3)
    assert tee.key_numbers["settled"]
    # the same values give the same window, whatever came before
    tee.set(R1=100.0)
    tee.reset()
    assert tee.key_numbers["t_final"] == base["t_final"]
    # the user can fix the span
    tee.set(span=0.5)
    assert tee.key_numbers["t_final"] == 0.5
    tee.set(span=None)
    assert tee.key_numbers["t_final"] == base["t_final"]


def test_slow_systems_settle_in_their_window():
    car = step_explorer("cruise_control")
    car.set(m=2000.0)
    assert car.key_numbers["settled"]
    tee = step_explorer("bridged_tee")
    tee.set(R1=100e3, R2=100e3)
    assert tee.key_numbers["settled"] and tee.key_numbers["steady_state"] == pytest.approx(1.0)
    gear = step_explorer("gear_motor", outputs="omega_load")
    gear.set(N=1.0)
    n = gear.key_numbers
    assert n["settled"] and abs(gear.result["y"][0][0][-1] - n["steady_state"]) < 0.01 * abs(
        n["steady_state"])
    motor = step_explorer("dc_motor", outputs=("omega", "ia"))
    # the tutorials' speed motor: a 3 s response, not 7 % of it
    motor.set(Jm=0.01, b=0.1, Kt=0.01, Ra=1.0, La=0.5)
    n = motor.key_numbers
    assert n["settled"] and n["t_final"] >= 3.0
    assert n["steady_state"] == pytest.approx(0.01 / (0.1 * 1.0 + 0.01 * 0.01), rel=1e-9)


def test_steady_states_the_pages_derive():
    car = step_explorer("cruise_control")
    assert car.key_numbers["steady_state"] == pytest.approx(500 / 50)
    motor = step_explorer("dc_motor", outputs="omega")
    p = ee3002.model("dc_motor").values()
    expected = p["Kt"] / (p["b"] * p["Ra"] + p["Kt"] * p["Ke"])
    assert motor.key_numbers["steady_state"] == pytest.approx(expected, rel=1e-12)
    assert round(expected, 2) == 35.83
    angle = step_explorer("dc_motor")
    assert angle.key_numbers["behaviour"] == "grows"
    assert angle.key_numbers["final_rate"] == pytest.approx(expected, rel=1e-9)
    tee = step_explorer("bridged_tee")
    assert tee.key_numbers["steady_state"] == 1.0
    assert tee.key_numbers["jump"] == pytest.approx(1.0)
    integrator = step_explorer("opamp_integrator")
    p = ee3002.model("opamp_integrator").values()
    assert integrator.key_numbers["final_rate"] == pytest.approx(-1 / (p["Rin"] * p["C"]))


def test_every_input_and_several_outputs():
    sat = step_explorer("satellite")
    sat.set(Fc=0.0, Md=1e-3)
    n = sat.key_numbers
    assert n["behaviour"] == "grows" and n["final_rate"] == pytest.approx(
        1e-3 / ee3002.model("satellite").values()["I"])
    disk = step_explorer("disk_drive")
    assert [o["name"] for o in disk.description["outputs"]] == ["theta2", "theta1"]
    assert len(disk.result["y"][0]) == 2
    disk.set(Mc=0.0, Md=1e-3)
    assert disk.key_numbers["behaviour"] == "grows"
    motor = step_explorer("dc_motor", outputs=("omega", "ia"))
    assert motor.description["plots"] == [["omega"], ["ia"]]
    ia = motor.result["numbers"][0][1]
    p = ee3002.model("dc_motor").values()
    omega = p["Kt"] / (p["b"] * p["Ra"] + p["Kt"] * p["Ke"])
    assert ia["steady_state"] == pytest.approx(p["b"] * omega / p["Kt"], rel=1e-9)


def test_rails_clip_and_say_so():
    ex = step_explorer("opamp_integrator")
    ex.set(vin=4.0, C=1e-7)  # slope -4 / (100 kΩ 100 nF) = -400 V/s
    n = ex.key_numbers
    assert n["behaviour"] == "saturates" and n["steady_state"] == -15.0
    assert np.min(ex.result["y"][0][0]) == -15.0
    assert abs(n["saturation_time"] - 15 / 400) <= n["t_final"] / 1000
    assert "saturates" in ex.numbers.value
    unclipped = step_explorer("opamp_integrator", rails={})
    unclipped.set(vin=4.0, C=1e-7)
    assert unclipped.key_numbers["behaviour"] == "grows"


def test_tied_parameters():
    motor = step_explorer("dc_motor")
    assert motor.description["tie"] == ["Kt", "Ke"]
    motor.set(Kt=0.05)
    assert motor.values["Ke"] == 0.05
    tied = motor.key_numbers["final_rate"]
    assert tied == pytest.approx(1 / 0.05, rel=1e-2)  # about 1/K with little friction
    motor.set(tied=False, Ke=0.1)
    assert motor.values["Kt"] == 0.05 and motor.values["Ke"] == 0.1
    assert motor.key_numbers["final_rate"] != pytest.approx(tied)
    motor.reset()
    assert motor.tie_box.value and motor.values["Ke"] == motor.values["Kt"]


def test_set_rejects_bad_values():
    ex = step_explorer("cruise_control")
    with pytest.raises(ValueError, match="nope"):
        ex.set(nope=1.0)
    with pytest.raises(ValueError, match="m"):
        ex.set(m=-1.0)
    with pytest.raises(ValueError, match="span"):
        ex.set(span=-1.0)


def test_words_use_symbols_and_si_prefixes():
    assert desc.engineering(1e-7, "F") == "100 nF"
    assert desc.engineering(2.75e-6, "H") == "2.75 µH"
    assert desc.engineering(2e5, "N/m") == "200 kN/m"
    assert desc.engineering(0.0046, "s") == "4.6 ms"
    assert desc.engineering(3.2284e-6, "kg·m²") == "3.23 × 10⁻⁶ kg·m²"
    motor = step_explorer("dc_motor", outputs="omega")
    text = motor.numbers.value
    assert "t_final" not in text and "τ = 16.9 ms" in text and "35.8 rad/s" in text
    tee = step_explorer("bridged_tee")
    assert "direct feed-through" in tee.numbers.value and "rise time (10" not in tee.numbers.value
    summer = step_explorer("opamp_summer")
    assert "static gain" in summer.numbers.value and "settling time (2" not in summer.numbers.value
    # the current peaks (τ = 688 ns) long before the first 200 µs sample:
    # the words do not claim a peak time the samples cannot give
    current = step_explorer("dc_motor", outputs="ia")
    assert current.key_numbers["peak_time"] == pytest.approx(current.key_numbers["t_final"] / 1000)
    assert "within the first sample interval (t ≤ 200 µs)" in current.numbers.value
    assert "peak 35.8 rad/s at t = 200 ms" in motor.numbers.value


def test_time_window_rules():
    assert desc.time_window([-0.05], 10.0) == 200.0
    assert desc.time_window([0j], 10.0) == 10.0                 # a pure integrator
    assert desc.time_window([0j, -59.0], 0.1) == 0.2           # the motor angle
    assert desc.time_window([3j, -3j], 1.0) == 10.0            # 4 periods of 2.09 s
    assert desc.time_window([1.0], 3.0) == 3.0                 # unstable: the model's scale
    assert desc.time_window([], 1.0) == 1.0                    # static gain
    assert desc.nice_ceil(100.0) == 100.0 and desc.nice_ceil(100.001) == 200.0


def test_log_polar_map_reads_across_decades():
    frame = desc.log_polar_frame([0j, -59.2, -1.45e6])
    assert frame == (1, 7)
    x1, y1 = desc.log_polar(-59.2, frame)
    x2, y2 = desc.log_polar(-1.45e6, frame)
    assert x2 < x1 < 0 and y1 == y2 == 0 and desc.log_polar(0j, frame) == (0.0, 0.0)
    r1 = math.hypot(x1, y1)
    assert r1 == pytest.approx(desc.LOG_POLAR_INNER + 0.8 * (math.log10(59.2) - 1) / 6)
    x, y = desc.log_polar(complex(-3, 4), frame)
    assert math.atan2(y, x) == pytest.approx(math.atan2(4, -3))  # true angle: zeta = cos


def test_bode_phase_starts_on_the_low_frequency_branch():
    for name, start in (("disk_drive", -180.0), ("opamp_integrator", 90.0),
                        ("cruise_control", 0.0)):
        ex = step_explorer(name, views=("step", "poles", "bode"))
        assert ex.bode_lines[1].get_ydata()[0] == pytest.approx(start, abs=6.0), name
    ex = step_explorer("opamp_integrator", views=("step", "bode"))
    w, mag = ex.bode_lines[0].get_data()
    slope = (mag[-1] - mag[0]) / (math.log10(w[-1]) - math.log10(w[0]))
    assert slope == pytest.approx(-20.0)


def test_nonlinear_curve_stops_over_the_top_and_says_so():
    pend = ee3002.model("pendulum")
    ex = step_explorer(pend, curves={"linearised": {}, "nonlinear": {"linear": False}})
    assert "over the top" not in ex.numbers.value  # 1 N·m swings
    ex.set(Tc=15.0)
    stopped = pend.step(timepts=ex.result["time"], amplitude=15.0, linear=False,
                        stop=pend.explorer_stop).stopped
    nonlinear = ex.result["y"][1][0]
    np.testing.assert_array_equal(np.isnan(nonlinear), ex.result["time"] > stopped)
    numbers = ex.result["numbers"][1][0]
    assert numbers["stop_time"] == stopped and numbers["peak"] is None
    assert "over the top: it spins on, faster every turn: it stops at" in ex.numbers.value
    assert np.all(np.isfinite(ex.result["y"][0][0]))


@pytest.mark.parametrize("name, moves", [
    ("dc_motor", [{"Jm": 0.05}, {"b": 0.5}, {"Ra": 40.0}, {"Jm": 0.01}, {"b": 0.1}]),
    ("bridged_tee", [{"R1": 1e5}, {"C2": 1e-6}, {"R1": 1e4}, {"vi": 0.0}, {"vi": 2.0}]),
    ("cruise_control", [{"m": 2000.0}, {"b": 5.0}, {"m": 1000.0}, {"b": 50.0}]),
])
def test_layered_redraw_gives_the_pixels_of_a_fresh_draw(name, moves):
    # Each update redraws only what changed over cached layers (an axis's
    # labels per set of its limits, the static frame); the picture must be
    # the one a new explorer draws from scratch at the same values, and the
    # one matplotlib draws of the whole figure.
    import io

    ex = step_explorer(name, views=("step", "poles", "bode"))
    for move in moves:
        ex.set(**move)
        fresh = step_explorer(name, views=("step", "poles", "bode"))
        fresh.set(**ex.values)
        ours, theirs = (plt.imread(io.BytesIO(e.image.value)) for e in (ex, fresh))
        assert ours.shape == theirs.shape
        assert np.array_equal(ours, theirs), f"{name} after {move}"
        # and the figure drawn whole by matplotlib, no layer at all
        layered = np.asarray(ex._canvas.buffer_rgba()).copy()
        ex._canvas.draw()
        whole = np.asarray(ex._canvas.buffer_rgba())
        assert np.array_equal(layered, whole), f"{name} after {move}: whole draw"
