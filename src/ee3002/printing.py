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


_GREEK = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε", "zeta": "ζ",
    "eta": "η", "theta": "θ", "kappa": "κ", "lambda": "λ", "mu": "μ", "nu": "ν", "xi": "ξ",
    "pi": "π", "rho": "ρ", "sigma": "σ", "tau": "τ", "phi": "φ", "chi": "χ", "psi": "ψ",
    "omega": "ω", "Theta": "Θ", "Omega": "Ω", "Delta": "Δ", "Phi": "Φ",
}


def html_symbol(symbol):
    """HTML for a symbol or signal name: ``m1`` -> ``<i>m</i><sub>1</sub>``.

    Parameters
    ----------
    symbol : sympy.Symbol, sympy.Function or str
        A parameter symbol, a signal ``f(t)`` or a symbol name.  Names
        follow sympy's convention: ``base_sub`` or trailing digits, Greek
        letters spelled out.

    Returns
    -------
    str
        Italic base (upright for Greek) with a subscript.

    Examples
    --------
    >>> html_symbol("k_s"), html_symbol("theta_L"), html_symbol("I1")
    ('<i>k</i><sub>s</sub>', 'θ<sub>L</sub>', '<i>I</i><sub>1</sub>')
    """
    if not isinstance(symbol, str):
        symbol = symbol.func.__name__ if hasattr(symbol, "func") and symbol.args else str(symbol)
    base, _, sub = symbol.partition("_")
    if not sub:
        digits = len(base) - len(base.rstrip("0123456789"))
        base, sub = (base[:-digits], base[-digits:]) if digits and digits < len(base) else (base, "")
    base = _GREEK.get(base, f"<i>{base}</i>")
    return f"{base}<sub>{_GREEK.get(sub, sub)}</sub>" if sub else base
