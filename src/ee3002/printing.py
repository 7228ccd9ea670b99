"""LaTeX in the lecture's notation: dots for time derivatives, no ``(t)``.

``sympy.latex`` writes ``\\frac{d^{2}}{d t^{2}} \\theta{\\left(t \\right)}``;
the slides write :math:`\\ddot\\theta`.  :func:`latex` prints the latter.
"""

from __future__ import annotations

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter

from ee3002.derive import s, t

__all__ = ["latex", "symbol_parts", "html_symbol"]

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



def symbol_parts(symbol):
    """``(base, subscript)`` of a symbol, Greek names as letters.

    Parameters
    ----------
    symbol : sympy.Symbol, sympy.Function or str
        A parameter symbol, a signal ``f(t)`` or a symbol name, following
        sympy's naming convention (``base_sub`` or trailing digits).

    Returns
    -------
    tuple of str

    Examples
    --------
    >>> symbol_parts("k_s"), symbol_parts("theta_L"), symbol_parts("I1")
    (('k', 's'), ('θ', 'L'), ('I', '1'))
    """
    from sympy.printing.conventions import split_super_sub
    from sympy.printing.pretty.pretty_symbology import greek_unicode

    if not isinstance(symbol, str):
        symbol = symbol.func.__name__ if getattr(symbol, "args", None) else str(symbol)
    base, sups, subs = split_super_sub(symbol)
    greek = lambda text: greek_unicode.get(text, text)  # noqa: E731
    return greek(base) + "".join(sups), "".join(greek(sub) for sub in subs)


def html_symbol(symbol):
    """HTML for a symbol: ``k_s`` -> ``k<sub>s</sub>``.

    Parameters
    ----------
    symbol : sympy.Symbol, sympy.Function or str
        As for :func:`symbol_parts`.

    Returns
    -------
    str
        Escaped base with the subscript in ``<sub>``.

    Examples
    --------
    >>> html_symbol("k_s"), html_symbol("theta_L")
    ('k<sub>s</sub>', 'θ<sub>L</sub>')
    """
    import html

    base, sub = symbol_parts(symbol)
    text = html.escape(base)
    return f"{text}<sub>{html.escape(sub)}</sub>" if sub else text
