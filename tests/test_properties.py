"""Property tests over the slider bounds of every model (hypothesis)."""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ee3002

SETTINGS = settings(max_examples=15, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])


def inside_bounds(model):
    """Values inside each slider range, log-uniform for wide ranges."""
    strategies = {}
    for name, p in model.parameters.items():
        low, high = p.bounds
        if low > 0 and high / low >= 20:
            strategies[name] = st.floats(math.log(low), math.log(high)).map(math.exp)
        else:
            strategies[name] = st.floats(low, high)
    return st.fixed_dictionaries(strategies)


@pytest.mark.parametrize("name", ee3002.models())
def test_every_response_is_finite_inside_the_bounds(name):
    model = ee3002.model(name)

    @SETTINGS
    @given(params=inside_bounds(model),
           amplitude=st.floats(*model.step_bounds))
    def check(params, amplitude):
        for output in model.outputs:
            for input in model.inputs:
                y = model.step(output=output, input=input, amplitude=amplitude,
                               **params).outputs
                assert y.shape == (1001,) and np.all(np.isfinite(y))
        if not model.is_linear:
            y = model.step(amplitude=amplitude, linear=False, **params).outputs
            assert np.all(np.isfinite(y))

    check()


@pytest.mark.parametrize("name", ee3002.models())
def test_every_non_physical_value_raises(name):
    model = ee3002.model(name)
    names = list(model.parameters)

    @SETTINGS
    @given(which=st.sampled_from(names),
           value=st.one_of(st.floats(max_value=0.0, allow_nan=False),
                           st.sampled_from([math.nan, math.inf, -math.inf])))
    def check(which, value):
        p = model.parameters[which]
        if p.allow_zero and value == 0.0:
            return
        with pytest.raises(ValueError, match=which):
            model.step(**{which: value})

    check()
