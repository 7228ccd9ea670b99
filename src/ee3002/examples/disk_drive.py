"""Disk-drive read head with a flexible arm: two inertias, spring, damper.

::

     Mc + Md                 k
    ---->( I1 )----/\\/\\/\\/\\----( I2 )    head
          motor   |--[ b ]--|
         theta1              theta2

Newton's law for each inertia (slide "Flexible read/write head")::

    I1 theta1'' + b (theta1' - theta2') + k (theta1 - theta2) = Mc + Md
    I2 theta2'' + b (theta2' - theta1') + k (theta2 - theta1) = 0

With b = 0 and Md = 0 the slide gives::

    Theta2(s)/Mc(s) = k / (I1 I2 s^2 (s^2 + k/I1 + k/I2))
    Theta1(s)/Mc(s) = (I2 s^2 + k) / (I1 I2 s^2 (s^2 + k/I1 + k/I2))

Defaults: I1 = 5e-6 kg·m^2 (actuator and motor), I2 = 1e-6 kg·m^2 (arm
and head), k = 526 N·m/rad, giving a flexible mode at 4 kHz with 5 %
damping (b = 2.1e-3 N·m·s/rad): the inertias and the few-kHz first
resonance typical of voice-coil actuators, cf. A. Al Mamun, G. Guo and
C. Bi, *Hard Disk Drive: Mechatronics and Control* (CRC, 2007), ch. 2.
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import d, parameter, signal


def build():
    """The flexible disk-drive model.

    Returns
    -------
    ee3002.system.Model
        Inputs ``Mc`` [N·m] (control, main) and ``Md`` [N·m] (disturbance,
        on the motor side); outputs ``theta2`` [rad] (head, main) and
        ``theta1`` [rad] (motor).
    """
    i1 = parameter("I1", "I1", 5e-6, (1e-6, 1e-4), "kg·m²", "motor-side inertia")
    i2 = parameter("I2", "I2", 1e-6, (1e-7, 1e-5), "kg·m²", "head-side inertia")
    k = parameter("k", "k", 526.0, (10, 5000), "N·m/rad", "arm torsional stiffness")
    b = parameter("b", "b", 2.1e-3, (0, 0.01), "N·m·s/rad", "arm damping", allow_zero=True)
    mc = signal("Mc", "M_c", "N·m", "control torque")
    md = signal("Md", "M_d", "N·m", "disturbance torque")
    th2 = signal("theta2", "theta2", "rad", "head angle")
    th1 = signal("theta1", "theta1", "rad", "motor angle")
    T1, T2 = th1.symbol, th2.symbol
    I1, I2, K, B = (p.symbol for p in (i1, i2, k, b))
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [
            sp.Eq(I1 * d(T1, 2) + B * (d(T1) - d(T2)) + K * (T1 - T2), mc.symbol + md.symbol),
            sp.Eq(I2 * d(T2, 2) + B * (d(T2) - d(T1)) + K * (T2 - T1), 0),
        ]
    return Model("disk_drive", "Disk-drive read head", [i1, i2, k, b], [mc, md], [th2, th1],
                  equations, t_final=2e-3, step_amplitude=1e-3)


# --- explorer defaults (read by ee3002.explorer_description.model_defaults) ---
EXPLORER = {"outputs": ("theta2", "theta1")}  # the flexibility shows between θ1 and θ2
# --- end of explorer defaults ---
