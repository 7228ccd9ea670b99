"""Physical parameters and signals of a lecture model.

A :class:`Parameter` carries everything a notebook, a slider or a validator
needs to know about one physical constant: its sympy symbol, default value,
slider range, unit and meaning.  The symbols never carry values; numbers live
in mappings keyed by the parameter's name (the pydy way).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

__all__ = ["Parameter", "Signal"]


@dataclass(frozen=True)
class Parameter:
    """One physical parameter of a model.

    Parameters
    ----------
    name : str
        Keyword used in the API, e.g. ``"m1"`` in ``model.tf(m1=40.0)``.
    symbol : sympy.Symbol
        Symbol used in the equations (positive, real).
    default : float
        Default value, in `unit`.
    bounds : tuple of float
        ``(low, high)`` slider range, in `unit`.  Values outside it are
        allowed as long as they are physical.
    unit : str
        SI unit, e.g. ``"kg"`` or ``"N·s/m"``.
    description : str
        What the parameter is, in a few words.
    allow_zero : bool, optional
        ``True`` for friction, damping and inductance (``>= 0`` is
        physical); ``False`` (default) for masses, lengths, resistances and
        the like, which must be ``> 0``.
    """

    name: str
    symbol: sp.Symbol
    default: float
    bounds: tuple[float, float]
    unit: str
    description: str
    allow_zero: bool = False

    def __post_init__(self):
        low, high = self.bounds
        if not (low <= self.default <= high):
            raise ValueError(
                f"default of {self.name} = {self.default} {self.unit} lies outside "
                f"its bounds [{low}, {high}] {self.unit}"
            )
        self.validate(low)

    @property
    def valid_range(self) -> str:
        """Human-readable physical range, e.g. ``'> 0 kg'``."""
        return f"{'>=' if self.allow_zero else '>'} 0 {self.unit}".rstrip()

    def validate(self, value) -> float:
        """Return `value` as a float, or raise if it is not physical.

        Parameters
        ----------
        value : float
            Proposed value, in ``self.unit``.

        Returns
        -------
        float
            The value, converted to ``float``.

        Raises
        ------
        ValueError
            If the value is not a real number, is NaN or infinite, or is
            below the physical limit (``<= 0``, or ``< 0`` when
            ``allow_zero``).  The message names the parameter, the value,
            the valid range and the unit.
        """
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise ValueError(
                f"{self.name} ({self.description}) must be a real number "
                f"{self.valid_range}; got {value!r}"
            ) from None
        too_small = number < 0 if self.allow_zero else number <= 0
        if not math.isfinite(number) or too_small:
            low, high = self.bounds
            raise ValueError(
                f"{self.name} = {value!r} {self.unit} is not physical: "
                f"{self.name} ({self.description}) must be finite and "
                f"{self.valid_range} (slider range {low:g} to {high:g} {self.unit})"
            )
        return number


@dataclass(frozen=True)
class Signal:
    """An input, output or internal signal of a model.

    Parameters
    ----------
    name : str
        Name used in the API, e.g. ``"theta"``.
    symbol : sympy.Function
        The signal as an undefined function of time, e.g. ``theta(t)``.
    unit : str
        SI unit of the signal.
    description : str
        What the signal is, in a few words.
    """

    name: str
    symbol: sp.Expr
    unit: str
    description: str

    @property
    def label(self) -> str:
        """LaTeX label with unit, e.g. ``'$\\theta$ [rad]'``."""
        return f"${sp.latex(sp.Symbol(self.symbol.func.__name__))}$ [{self.unit}]"
