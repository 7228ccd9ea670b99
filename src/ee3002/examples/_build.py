"""Small helpers that keep model modules declarative."""

from __future__ import annotations

import sympy as sp

from ee3002.derive import t
from ee3002.parameter import Parameter, Signal


def parameter(name, latex_name, default, bounds, unit, description, allow_zero=False):
    """A :class:`Parameter` whose symbol is ``Symbol(latex_name, positive=True)``."""
    symbol = sp.Symbol(latex_name, nonnegative=True) if allow_zero else \
        sp.Symbol(latex_name, positive=True)
    return Parameter(name, symbol, float(default), (float(bounds[0]), float(bounds[1])),
                     unit, description, allow_zero)


def signal(name, latex_name, unit, description):
    """A :class:`Signal` ``latex_name(t)``."""
    return Signal(name, sp.Function(latex_name, real=True)(t), unit, description)


def d(f, n=1):
    """``n``-th time derivative of a signal."""
    return sp.Derivative(f, (t, n))
