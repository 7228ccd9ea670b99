"""DC gear motor: the DC motor driving a load through ideal gears.

::

       va         motor (Jm, b)     gears N:1        load (JL, bL)
    --(M)======[ rotor ]=====( N )      ( 1 )=====[ load ]
       ia           theta_m   \\________/  theta_L = theta_m / N

The lecture's exercise ("derive the model for the DC gear motor").
Ideal, lossless, rigid gears with ratio N = theta_m / theta_L: the mesh
torque tau acting against the motor is N tau at the load, and the
teeth keep theta_m = N theta_L::

    La ia' + Ra ia       = va - Ke theta_m'
    Jm theta_m'' + b theta_m' = Kt ia - tau
    JL theta_L'' + bL theta_L' = N tau
    theta_m              = N theta_L

Eliminating tau and theta_m gives the reflected-inertia form
(Jm N^2 + JL) theta_L'' + (b N^2 + bL) theta_L' = N Kt ia.

Defaults: the DC motor of :mod:`ee3002.examples.dc_motor` with a 10:1
gearbox driving JL = 5e-4 kg·m^2, bL = 1e-4 N·m·s/rad, so that the load's
inertia reflected to the motor, JL/N^2 = 5e-6 kg·m^2, is of the order of
the rotor's own, the case where the gear ratio matters most.
"""

import sympy as sp

from ee3002.system import Model
from ee3002.examples._build import d, parameter, signal
from ee3002.examples.dc_motor import armature_equation, motor_parameters


def build():
    """The DC gear-motor model.

    Returns
    -------
    ee3002.system.Model
        Input ``va`` [V]; outputs ``theta_load`` [rad] (main),
        ``omega_load`` [rad/s], ``theta_motor`` [rad] and ``ia`` [A];
        internal ``tau`` [N·m] (mesh torque on the motor shaft).
    """
    params = motor_parameters() + [
        parameter("N", "N", 10.0, (1, 100), "", "gear ratio theta_m/theta_L"),
        parameter("JL", "J_L", 5e-4, (1e-6, 1.0), "kg·m²", "load inertia"),
        parameter("bL", "b_L", 1e-4, (0, 1.0), "N·m·s/rad", "load viscous friction",
                  allow_zero=True),
    ]
    p = {q.name: q.symbol for q in params}
    va = signal("va", "v_a", "V", "armature voltage")
    theta_l = signal("theta_load", "theta_L", "rad", "load angle")
    omega_l = signal("omega_load", "omega_L", "rad/s", "load speed")
    theta_m = signal("theta_motor", "theta_m", "rad", "motor angle")
    ia = signal("ia", "i_a", "A", "armature current")
    tau = signal("tau", "tau", "N·m", "gear mesh torque on the motor shaft")
    tm, tl = theta_m.symbol, theta_l.symbol
    with sp.evaluate(False):  # keep the slide's term and factor order
        equations = [
            armature_equation(p, ia.symbol, va.symbol, tm),
            sp.Eq(p["Jm"] * d(tm, 2) + p["b"] * d(tm), p["Kt"] * ia.symbol - tau.symbol),
            sp.Eq(p["JL"] * d(tl, 2) + p["bL"] * d(tl), p["N"] * tau.symbol),
            sp.Eq(tm, p["N"] * tl),
            sp.Eq(omega_l.symbol, d(tl)),
        ]
    return Model("gear_motor", "DC gear motor", params, [va],
                  [theta_l, omega_l, theta_m, ia], equations, t_final=0.25, internal=[tau],
                  step_amplitude=1.0)


# --- explorer defaults (read by ee3002.explorer_description.model_defaults) ---
EXPLORER = {"tie": ("Kt", "Ke")}  # Kt = Ke in SI units (energy balance)
# --- end of explorer defaults ---
