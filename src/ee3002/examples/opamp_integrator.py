"""Op-amp integrator (ideal op-amp).

::

                          +----||----+
                          |    C     |
    vin ---[ Rin ]---+----+          |
                     (-) ---|\\       |
                            | >------+---- vo
                     (+) ---|/
                      |
                     ---  ground

Ideal op-amp, v- = 0; Kirchhoff's current law at the inverting node,
iin + iout = 0 (slide "Op-amp integrator")::

    vin/Rin + C vo' = 0        Vo(s)/Vin(s) = -1/(Rin C s)

Defaults: Rin = 100 kΩ, C = 1 µF (Rin C = 0.1 s), a film capacitor and a
resistor in the range recommended for op-amp integrators (P. Horowitz and
W. Hill, *The Art of Electronics*, 3rd ed., ch. 4).  A real op-amp
saturates near its supply rails; the ideal model does not.
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import d, parameter, signal


def build():
    """The op-amp integrator model.

    Returns
    -------
    ee3002.system.Model
        Input ``vin`` [V]; output ``vo`` [V].
    """
    rin = parameter("Rin", "R_in", 100e3, (1e3, 1e6), "Ω", "input resistor")
    c = parameter("C", "C", 1e-6, (1e-9, 1e-5), "F", "feedback capacitor")
    vin = signal("vin", "v_in", "V", "input voltage")
    vo = signal("vo", "v_o", "V", "output voltage")
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [sp.Eq(vin.symbol / rin.symbol + c.symbol * d(vo.symbol), 0)]
    return Model("opamp_integrator", "Op-amp integrator", [rin, c], [vin], [vo], equations,
                  t_final=1.0, step_amplitude=1.0)


# --- explorer defaults (read by ee3002.explorer_description.model_defaults) ---
EXPLORER = {"rails": {"vo": (-15.0, 15.0)}}  # a ±15 V supply
# --- end of explorer defaults ---
