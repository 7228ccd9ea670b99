"""Bad input gets a clear ValueError naming the thing, the value and what is valid."""

import math

import numpy as np
import pytest

import ee3002

PARAMS = [(name, p) for name in ee3002.models() for p in ee3002.model(name).parameters.values()]


@pytest.mark.parametrize("name,param", PARAMS, ids=[f"{n}-{p.name}" for n, p in PARAMS])
def test_non_physical_values_raise(name, param):
    model = ee3002.model(name)
    bad = [-1.0, -1e-12, math.nan, math.inf, -math.inf] + ([] if param.allow_zero else [0.0])
    for value in bad:
        for method in (model.tf, model.ss, model.step):
            with pytest.raises(ValueError) as info:
                method(**{param.name: value})
            message = str(info.value)
            assert param.name in message and param.unit in message
            assert ">= 0" in message if param.allow_zero else "> 0" in message
            assert repr(value) in message or str(value) in message


@pytest.mark.parametrize("name,param", PARAMS, ids=[f"{n}-{p.name}" for n, p in PARAMS])
def test_physical_values_outside_the_sliders_are_allowed(name, param):
    model = ee3002.model(name)
    response = model.step(**{param.name: param.bounds[1] * 3})
    assert np.all(np.isfinite(response.outputs))
    if param.allow_zero:
        assert np.all(np.isfinite(model.step(**{param.name: 0.0}).outputs))


def test_non_numbers_raise():
    with pytest.raises(ValueError, match="m .*real number"):
        ee3002.model("cruise_control").tf(m="heavy")


def test_unknown_model():
    with pytest.raises(ValueError, match="unknown model 'quartercar'.*quarter_car"):
        ee3002.model("quartercar")


def test_unknown_parameter():
    with pytest.raises(ValueError, match="unknown parameter 'mass'.*valid parameters: m, b"):
        ee3002.model("cruise_control").tf(mass=1.0)


@pytest.mark.parametrize("call", ["tf", "step", "transfer_function"])
def test_unknown_output_and_input(call):
    car = ee3002.model("quarter_car")
    with pytest.raises(ValueError, match="unknown output 'z'.*'y', 'x'"):
        getattr(car, call)(output="z")
    with pytest.raises(ValueError, match="unknown input 'u'.*'r'"):
        getattr(car, call)(input="u")


def test_bad_times_and_amplitudes():
    car = ee3002.model("cruise_control")
    for timepts in ([0.0], [0.0, 2.0, 1.0], [-1.0, 0.0, 1.0], [0.0, math.nan]):
        with pytest.raises(ValueError, match="timepts"):
            car.step(timepts=timepts)
    with pytest.raises(ValueError, match="t_final"):
        car.step(t_final=-1)
    with pytest.raises(ValueError, match="amplitude"):
        car.step(amplitude=math.inf)


def test_operating_point_errors():
    pend = ee3002.model("pendulum")
    with pytest.raises(ValueError, match="unknown signal 'phi'"):
        pend.linearize(phi=0.0)
    with pytest.raises(ValueError, match="not an equilibrium"):
        pend.linearize(theta=1.0, Tc=0.0)
    with pytest.raises(ValueError, match="finite"):
        pend.linearize(theta=math.nan)
