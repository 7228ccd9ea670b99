"""What a notebook page displays besides figures: formulas and self-checks.

The notebooks call these two so that a cell reads like a sentence of the
page: ``show("G(s) =", G)`` typesets a result, ``check("✓ ...")`` states a
self-check that the cell has just asserted.
"""

from __future__ import annotations

import sympy as sp
from IPython.display import Markdown, Math, display

from ee3002.derive import s
from ee3002.printing import latex, rational_latex

__all__ = ["show", "check"]


def show(label, expr):
    """Display the LaTeX `label` followed by the sympy `expr`.

    A rational function of ``s`` prints as numerator over denominator, each
    in descending powers of ``s`` with collected coefficients
    (:func:`ee3002.printing.rational_latex`, broken over lines when long);
    anything else as :func:`ee3002.printing.latex` prints it.

    Parameters
    ----------
    label : str
        LaTeX of the left-hand side, e.g. ``r"\\frac{V(s)}{U(s)} ="``.
    expr : sympy.Expr or object
        The result to show.
    """
    if isinstance(expr, sp.Expr) and expr.has(s) and expr.is_rational_function(s):
        lhs = label.rstrip().removesuffix("=").rstrip()
        display(Math(rational_latex(expr, lhs=lhs)))
    else:
        display(Math(label + latex(expr)))


def check(sentence):
    """Display a self-check's result as a sentence of the page.

    Parameters
    ----------
    sentence : str
        Markdown, e.g. ``"✓ the same as the slide's $\\Theta(s)/T_c(s)$"``;
        the cell asserts the fact before it calls this.
    """
    display(Markdown(sentence))
