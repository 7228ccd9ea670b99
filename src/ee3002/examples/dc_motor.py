"""Brushed DC motor: armature circuit and rotor (with or without La).

::

          Ra       La              +-------+
    +---/\\/\\/\\---mmmm---+          |       |  Jm, b
    |                   |  e = Ke theta'   -|  rotor|---- theta, omega
   (va)                (M)=========|       |
    |                   |  T = Kt ia +-------+
    +-------------------+
           ia ->

Kirchhoff's voltage law for the armature and Newton's law for the rotor
(slide "DC motor")::

    La ia' + Ra ia = va - Ke theta'
    Jm theta'' + b theta'  = Kt ia

    Theta(s)/Va(s) = Kt / (s [(Jm s + b)(La s + Ra) + Kt Ke])

With La = 0 (usual; pass ``La=0``) the model drops to second order::

    Theta(s)/Va(s) = (Kt/Ra) / (Jm s^2 + (b + Kt Ke/Ra) s)

Defaults: the small motor of the Control Tutorials for MATLAB and Simulink
(University of Michigan), "DC Motor Position: System Modeling":
Jm = 3.2284e-6 kg·m^2, b = 3.5077e-6 N·m·s, Kt = Ke = 0.0274 N·m/A,
Ra = 4 Ω, La = 2.75e-6 H: a 60 rad/s mechanical pole beside a
1.45e6 rad/s electrical one, so La = 0 is an excellent approximation.  The
slider ranges also reach the tutorials' "DC Motor Speed" motor (J = 0.01
kg·m^2, b = 0.1 N·m·s, K = 0.01, R = 1 Ω, L = 0.5 H), where it is not.
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import d, parameter, signal


def motor_parameters():
    """The six motor parameters, shared with the gear motor.

    Returns
    -------
    list of ee3002.parameter.Parameter
        ``Jm, b, Kt, Ke, Ra, La``.
    """
    return [
        parameter("Jm", "J_m", 3.2284e-6, (1e-7, 0.1), "kg·m²", "rotor inertia"),
        parameter("b", "b", 3.5077e-6, (0, 1.0), "N·m·s/rad", "rotor viscous friction",
                  allow_zero=True),
        parameter("Kt", "K_t", 0.0274, (1e-3, 1.0), "N·m/A", "torque constant"),
        parameter("Ke", "K_e", 0.0274, (1e-3, 1.0), "V·s/rad", "back-emf constant"),
        parameter("Ra", "R_a", 4.0, (0.1, 20), "Ω", "armature resistance"),
        parameter("La", "L_a", 2.75e-6, (0, 1.0), "H", "armature inductance",
                  allow_zero=True),
    ]


def armature_equation(p, ia, va, motor_angle):
    """Kirchhoff's voltage law round the armature: ``La ia' + Ra ia = va - Ke theta'``."""
    return sp.Eq(p["La"] * d(ia) + p["Ra"] * ia, va - p["Ke"] * d(motor_angle))


def build():
    """The DC-motor model.

    Returns
    -------
    ee3002.system.Model
        Input ``va`` [V]; outputs ``theta`` [rad] (main), ``omega``
        [rad/s] and ``ia`` [A].
    """
    params = motor_parameters()
    p = {q.name: q.symbol for q in params}
    va = signal("va", "v_a", "V", "armature voltage")
    theta = signal("theta", "theta", "rad", "rotor angle")
    omega = signal("omega", "omega", "rad/s", "rotor speed")
    ia = signal("ia", "i_a", "A", "armature current")
    th = theta.symbol
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [
            armature_equation(p, ia.symbol, va.symbol, th),
            sp.Eq(p["Jm"] * d(th, 2) + p["b"] * d(th), p["Kt"] * ia.symbol),
            sp.Eq(omega.symbol, d(th)),
        ]
    return Model("dc_motor", "DC motor", params, [va], [theta, omega, ia], equations,
                  t_final=0.1, step_amplitude=1.0)


# --- explorer defaults (read by ee3002.explorer_description.model_defaults) ---
EXPLORER = {"tie": ("Kt", "Ke")}  # Kt = Ke in SI units (energy balance)
# --- end of explorer defaults ---
