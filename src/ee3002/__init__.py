"""ee3002: dynamic models of physical systems, derived, simulated, explored.

>>> import ee3002
>>> car = ee3002.model("cruise_control")
>>> car.transfer_function("v", "u")
1/(b + m*s)
"""

from ee3002.catalog import model, models
from ee3002.derive import s, t
from ee3002.explorer import step_explorer
from ee3002.system import Model
from ee3002.parameter import Parameter, Signal
from ee3002.printing import latex

__all__ = ["Model", "Parameter", "Signal", "latex", "model", "models", "s", "step_explorer", "t"]
__version__ = "0.1.0"
