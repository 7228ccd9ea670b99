"""Quarter-car suspension: wheel and body masses, fourth order.

::

          y  ^   +-----------+
             |   |    m2     |   car body (sprung mass)
                 +-----------+
                   |       |
                ks \\     [=] b       suspension spring and damper
                   /       |
                   |       |
          x  ^   +-----------+
             |   |    m1     |   wheel (unsprung mass)
                 +-----------+
                       |
                    kw \\           tire stiffness
                       /
          r  ^  ///////////////    road

Newton's law for each mass, displacements from equilibrium, gravity
omitted (slide "Car suspension")::

    b (y' - x') + ks (y - x) - kw (x - r) = m1 x''
    -ks (y - x) - b (y' - x')            = m2 y''

The slide leaves Y(s)/R(s) as a question: it is derived here.

Defaults: a passenger-car corner with body bounce near 1.3 Hz, wheel hop
near 12 Hz and a body damping ratio near 0.3, within the ranges given by
T. D. Gillespie, *Fundamentals of Vehicle Dynamics* (SAE, 1992), ch. 6:
m1 = 40 kg, m2 = 300 kg, ks = 20 kN/m, kw = 200 kN/m, b = 1500 N·s/m.
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import d, parameter, signal


def build():
    """The quarter-car model.

    Returns
    -------
    ee3002.system.Model
        Input ``r`` [m] (road); outputs ``y`` [m] (body, main) and ``x`` [m]
        (wheel).
    """
    m1 = parameter("m1", "m1", 40, (10, 100), "kg", "wheel (unsprung) mass")
    m2 = parameter("m2", "m2", 300, (100, 1000), "kg", "car body (sprung) mass")
    b = parameter("b", "b", 1500, (0, 10000), "N·s/m", "suspension damping",
                  allow_zero=True)
    ks = parameter("ks", "k_s", 20000, (5000, 100000), "N/m", "suspension spring stiffness")
    kw = parameter("kw", "k_w", 200000, (50000, 500000), "N/m", "tire stiffness")
    r = signal("r", "r", "m", "road level")
    y = signal("y", "y", "m", "body displacement")
    x = signal("x", "x", "m", "wheel displacement")
    X, Y, R = x.symbol, y.symbol, r.symbol
    M1, M2, B, KS, KW = (p.symbol for p in (m1, m2, b, ks, kw))
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [
            sp.Eq(B * (d(Y) - d(X)) + KS * (Y - X) - KW * (X - R), M1 * d(X, 2)),
            sp.Eq(-KS * (Y - X) - B * (d(Y) - d(X)), M2 * d(Y, 2)),
        ]
    return Model("quarter_car", "Quarter-car suspension", [m1, m2, b, ks, kw], [r], [y, x],
                  equations, t_final=3.0, step_amplitude=0.05)
