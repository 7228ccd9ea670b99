"""Inverting op-amp summer (ideal op-amp).

::

    v1 ---[ R1 ]---+
                   |      +---[ Rf ]---+
    v2 ---[ R2 ]---+------+            |
                   (-) ---|\\           |
                          | >----------+---- vo
                   (+) ---|/
                    |
                   ---  ground

Ideal op-amp: no input current, v- = v+ = 0.  Kirchhoff's current law at
the inverting node, i1 + i2 + io = 0 with i1 = v1/R1, i2 = v2/R2,
io = vo/Rf (slide "Op-amp summer")::

    vo = -(Rf/R1) v1 - (Rf/R2) v2

Defaults: R1 = 10 kΩ, R2 = 20 kΩ, Rf = 20 kΩ (gains -2 and -1), standard
E12 values in the 1 kΩ-1 MΩ range recommended for general-purpose op-amps
(P. Horowitz and W. Hill, *The Art of Electronics*, 3rd ed., ch. 4).
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import parameter, signal


def build():
    """The op-amp summer model.

    Returns
    -------
    ee3002.system.Model
        Inputs ``v1`` [V] (main) and ``v2`` [V]; output ``vo`` [V].  A
        static model: no states.
    """
    r1 = parameter("R1", "R1", 10e3, (1e3, 1e6), "Ω", "input resistor of v1")
    r2 = parameter("R2", "R2", 20e3, (1e3, 1e6), "Ω", "input resistor of v2")
    rf = parameter("Rf", "R_f", 20e3, (1e3, 1e6), "Ω", "feedback resistor")
    v1 = signal("v1", "v_1", "V", "first input voltage")
    v2 = signal("v2", "v_2", "V", "second input voltage")
    vo = signal("vo", "v_o", "V", "output voltage")
    R1, R2, RF = (p.symbol for p in (r1, r2, rf))
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [sp.Eq(v1.symbol / R1 + v2.symbol / R2 + vo.symbol / RF, 0)]
    return Model("opamp_summer", "Op-amp summer", [r1, r2, rf], [v1, v2], [vo], equations,
                  t_final=1.0, step_amplitude=1.0)


# --- explorer defaults (read by ee3002.explorer_description.model_defaults) ---
EXPLORER = {"rails": {"vo": (-15.0, 15.0)}}  # a ±15 V supply
# --- end of explorer defaults ---
