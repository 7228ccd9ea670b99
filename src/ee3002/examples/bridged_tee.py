"""Bridged-tee RC network: Kirchhoff's current law at two nodes.

::

                     C2
         +-----------||-----------+
         |                        |
   vi  (1)---[ R1 ]---(2)---[ R2 ]---(3)  v3
         |             |          |
         +             = C1       |
        ---            |          |
   (4) ---------------+-----------+----  ground, v4 = 0

Currents leaving each node (slide "Bridged tee circuit"; the slide calls the
2-3 resistor R3 at node 2 and R2 at node 3: there is one, R2)::

    node 2:  (v2 - v1)/R1 + (v2 - v3)/R2 + C1 v2' = 0
    node 3:  (v3 - v2)/R2 + C2 (v3' - v1')        = 0,   v1 = vi

The slide's homework, V3(s)/Vi(s), is derived here.

Defaults: R1 = R2 = 10 kΩ, C1 = 100 nF, C2 = 10 nF, E12-series parts that
put the notch near 500 Hz (A. S. Sedra and K. C. Smith, *Microelectronic
Circuits*, discuss the bridged-T notch).
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import d, parameter, signal


def build():
    """The bridged-tee model.

    Returns
    -------
    ee3002.system.Model
        Input ``vi`` [V]; outputs ``v3`` [V] (main) and ``v2`` [V].
    """
    r1 = parameter("R1", "R1", 10e3, (100, 1e6), "Ω", "input-side resistor (nodes 1-2)")
    r2 = parameter("R2", "R2", 10e3, (100, 1e6), "Ω", "output-side resistor (nodes 2-3)")
    c1 = parameter("C1", "C1", 100e-9, (1e-9, 1e-5), "F", "capacitor, node 2 to ground")
    c2 = parameter("C2", "C2", 10e-9, (1e-9, 1e-5), "F", "bridging capacitor, nodes 3-1")
    vi = signal("vi", "v_i", "V", "input voltage (node 1)")
    v3 = signal("v3", "v_3", "V", "output voltage (node 3)")
    v2 = signal("v2", "v_2", "V", "middle node voltage (node 2)")
    V1, V2, V3 = vi.symbol, v2.symbol, v3.symbol
    R1, R2, C1, C2 = (p.symbol for p in (r1, r2, c1, c2))
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [
            sp.Eq((V2 - V1) / R1 + (V2 - V3) / R2 + C1 * d(V2), 0),
            sp.Eq((V3 - V2) / R2 + C2 * (d(V3) - d(V1)), 0),
        ]
    return Model("bridged_tee", "Bridged-tee circuit", [r1, r2, c1, c2], [vi], [v3, v2],
                  equations, t_final=10e-3, step_amplitude=1.0)
