"""Satellite attitude: a double integrator.

::

              Fc (thruster)
              |
              v
        +-----+-----+
        |     d     |      solar panels feel the disturbance moment Md
   =====|     o     |=====
        |   (I)     |      o: centre of mass, attitude theta
        +-----------+

Newton's law for rotation (slide "Satellite attitude control")::

    Fc d + Md = I theta''        Theta(s)/U(s) = (1/I) (1/s^2),  U = Fc d + Md

Defaults: I = 100 kg·m^2 and d = 1 m, the order of a small (about 100 kg,
1 m) spacecraft; cf. J. R. Wertz and W. J. Larson, *Space Mission Analysis
and Design* (3rd ed., 1999), ch. 11, on attitude-control sizing.
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import d, parameter, signal


def build():
    """The satellite-attitude model.

    Returns
    -------
    ee3002.system.Model
        Inputs ``Fc`` [N] (thruster, main) and ``Md`` [N·m] (disturbance);
        output ``theta`` [rad].
    """
    inertia = parameter("I", "I", 100, (1, 1000), "kg·m²", "moment of inertia")
    arm = parameter("d", "d", 1.0, (0.1, 5), "m", "thruster moment arm")
    fc = signal("Fc", "F_c", "N", "thruster force")
    md = signal("Md", "M_d", "N·m", "disturbance moment")
    theta = signal("theta", "theta", "rad", "attitude angle")
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [sp.Eq(fc.symbol * arm.symbol + md.symbol,
                           inertia.symbol * d(theta.symbol, 2))]
    return Model("satellite", "Satellite attitude", [inertia, arm], [fc, md], [theta],
                  equations, t_final=10.0, step_amplitude=1.0)
