"""Cruise control: a car as a mass with viscous friction (first order).

::

        x, v = dx/dt  -->
       +-----------+
   u   |           |   b v
  ---->|     m     |<-----   (friction opposes the velocity)
       |           |
       +-----------+
    ====o=======o=====

Newton's law along the road (slide "Cruise control")::

    m x'' + b x' = u,    v = x'   =>   v' + (b/m) v = u/m
    V(s)/U(s) = (1/m) / (s + b/m)

Defaults: m = 1000 kg, b = 50 N·s/m, the values of Franklin, Powell &
Emami-Naeini, *Feedback Control of Dynamic Systems*, Example 2.1 (also
used by the Control Tutorials for MATLAB and Simulink, "Cruise Control:
System Modeling"), with their 500 N engine-force step.
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import d, parameter, signal


def build():
    """The cruise-control model.

    Returns
    -------
    ee3002.system.Model
        Input ``u`` [N]; outputs ``v`` [m/s] (main) and ``x`` [m].
    """
    m = parameter("m", "m", 1000, (100, 5000), "kg", "car mass")
    b = parameter("b", "b", 50, (0, 500), "N·s/m", "viscous friction coefficient",
                  allow_zero=True)
    u = signal("u", "u", "N", "engine force")
    v = signal("v", "v", "m/s", "velocity")
    x = signal("x", "x", "m", "position")
    M, B = m.symbol, b.symbol
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [
            sp.Eq(M * d(x.symbol, 2) + B * d(x.symbol), u.symbol),
            sp.Eq(v.symbol, d(x.symbol)),
        ]
    return Model("cruise_control", "Cruise control", [m, b], [u], [v, x], equations,
                  t_final=100.0, step_amplitude=500.0)
