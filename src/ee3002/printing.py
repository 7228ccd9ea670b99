"""LaTeX in the lecture's notation: dots for time derivatives, no ``(t)``.

``sympy.latex`` writes ``\\frac{d^{2}}{d t^{2}} \\theta{\\left(t \\right)}``;
the slides write :math:`\\ddot\\theta`.  :func:`latex` prints the latter.
"""

from __future__ import annotations

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter

from ee3002.derive import s, t

__all__ = ["latex"]

_DOTS = {1: r"\dot", 2: r"\ddot", 3: r"\dddot"}


class _LecturePrinter(LatexPrinter):
    """Print signals ``x(t)`` as ``x`` and their time derivatives with dots."""

    def _print_Function(self, expr, exp=None):
        if isinstance(expr, AppliedUndef) and expr.args in ((t,), (s,)):
            name = self._print(sp.Symbol(expr.func.__name__))
            text = name if expr.args == (t,) else rf"{name}(s)"
            return rf"{text}^{{{exp}}}" if exp else text
        return super()._print_Function(expr, exp)

    def _print_Derivative(self, expr):
        f = expr.expr
        n = expr.derivative_count
        if isinstance(f, AppliedUndef) and f.args == (t,) and n in _DOTS:
            return rf"{_DOTS[n]}{{{self._print(sp.Symbol(f.func.__name__))}}}"
        return super()._print_Derivative(expr)


def latex(expr, **settings):
    """LaTeX of a sympy expression in the lecture's notation.

    Parameters
    ----------
    expr : sympy.Basic
        Expression, equation or matrix.
    **settings
        Passed to :class:`sympy.printing.latex.LatexPrinter`.

    Returns
    -------
    str
        LaTeX without surrounding ``$``.

    Examples
    --------
    >>> import sympy as sp
    >>> from ee3002.derive import t
    >>> theta = sp.Function("theta")(t)
    >>> latex(theta.diff(t, 2) + theta)
    '\\\\theta + \\\\ddot{\\\\theta}'
    """
    return _LecturePrinter(settings).doprint(expr)
