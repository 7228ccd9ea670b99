"""Pendulum driven by a torque: nonlinear, linearised about any equilibrium.

::

          ////////
             O   <- pivot, torque Tc
              \\
               \\  l   (massless rod)
                \\
          theta  \\
                  (m)  point mass, weight m g

Newton's law for rotation about the pivot, I = m l^2 (slide "Pendulum")::

    Tc - m g l sin(theta) = m l^2 theta''

Linearised about theta = 0 (sin theta ~ theta)::

    Theta(s)/Tc(s) = (1/(m l^2)) / (s^2 + g/l)

Defaults are the lecture's exercise: m = 1 kg, l = 1 m, g = 9.81 m/s^2,
a 1 N·m step, 10 s.
"""

import math

import sympy as sp

from ee3002.system import Model, Stop
from ee3002.examples._build import d, parameter, signal


def build():
    """The (nonlinear) pendulum model.

    Returns
    -------
    ee3002.system.Model
        Input ``Tc`` [N·m]; output ``theta`` [rad].  ``tf``, ``ss`` and
        ``step`` use the linearisation about theta = 0;
        ``step(linear=False)`` integrates the nonlinear equation and
        ``linearize(theta=math.pi)`` gives the inverted pendulum.
    """
    m = parameter("m", "m", 1.0, (0.1, 10), "kg", "point mass")
    l = parameter("l", "l", 1.0, (0.1, 5), "m", "rod length")
    g = parameter("g", "g", 9.81, (1.0, 25.0), "m/s²", "gravitational acceleration")
    tc = signal("Tc", "T_c", "N·m", "applied torque")
    theta = signal("theta", "theta", "rad", "angle from the downward vertical")
    M, L, G = m.symbol, l.symbol, g.symbol
    th = theta.symbol
    equations = [sp.Eq(tc.symbol - M * G * L * sp.sin(th), M * L**2 * d(th, 2))]
    model = Model("pendulum", "Pendulum", [m, l, g], [tc], [theta], equations,
                  t_final=10.0, operating_point={"theta": 0}, step_amplitude=1.0,
                  step_bounds=(0.0, 20.0))
    # From rest under a constant torque, a pendulum that passes the top
    # (|theta| > pi) gains T_c 2 pi of energy a turn and never turns back: the
    # explorer stops its nonlinear curve two turns in instead of integrating
    # up to 10^6 rad (the sliders' fastest corner, 10 s of computing).
    model.explorer_stop = Stop("theta", 4 * math.pi,
                               "over the top: it spins on, faster every turn")
    return model
