"""LaTeX in the lecture's notation: dots for time derivatives, no ``(t)``.

``sympy.latex`` writes ``\\frac{d^{2}}{d t^{2}} \\theta{\\left(t \\right)}``;
the slides write :math:`\\ddot\\theta`.  :func:`latex` prints the latter.

Two forms of an equation are printed:

- **declared** (:func:`equation_latex`): a model's own equations in the
  arrangement, term order and factor order of its file, which types them
  from the slide (``T_c - m g l sin θ = m l² θ̈``).  The model files build
  them under ``sympy.evaluate(False)``; :func:`evaluated` gives the
  equation sympy computes with, and the tests check that both are equal.
- **canonical** (:func:`canonical_equation`, :func:`rational_latex`):
  derived results, with the unknowns on the left, highest derivative (or
  power of ``s``) first, coefficients collected, inputs on the right.

Long results are broken over lines by construction (:func:`aligned`,
:func:`rational_latex`): MathJax 3 does not break display maths itself.
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.conventions import split_super_sub
from sympy.printing.latex import LatexPrinter

from ee3002.derive import s, t

__all__ = ["latex", "equation_latex", "evaluated", "canonical_equation", "polynomial",
           "rational_latex", "aligned", "visible_length", "symbol_parts", "html_symbol",
           "MAX_LINE"]

_DOTS = {1: r"\dot", 2: r"\ddot", 3: r"\dddot"}

#: Longest display line, in characters as :func:`visible_length` counts them:
#: about 600 px of MathJax at the book's font size (the column is 688 px).
MAX_LINE = 52


class _LecturePrinter(LatexPrinter):
    """Print signals ``x(t)`` as ``x`` and their time derivatives with dots.

    The extra setting ``deviations`` (names of signals) prints those
    signals as deviations from an operating point, ``\\delta\\theta``.
    """

    _default_settings = {**LatexPrinter._default_settings, "deviations": frozenset()}

    def _signal(self, name, dots=0):
        base, sups, subs = split_super_sub(name)
        text = self._print(sp.Symbol(base))
        if dots:
            text = rf"{_DOTS[dots]}{{{text}}}"
        if subs:
            text += "_{" + " ".join(self._print(sp.Symbol(sub)) for sub in subs) + "}"
        if sups:
            text += "^{" + " ".join(self._print(sp.Symbol(sup)) for sup in sups) + "}"
        if name in self._settings["deviations"]:
            text = r"\delta " + text if text[0] != "\\" else r"\delta" + text
        return text

    def _print_Function(self, expr, exp=None):
        if isinstance(expr, AppliedUndef) and expr.args in ((t,), (s,)):
            text = self._signal(expr.func.__name__)
            if expr.args == (s,):
                text = rf"{text}(s)"
            return rf"{text}^{{{exp}}}" if exp else text
        if (isinstance(expr, sp.Function) and len(expr.args) == 1
                and isinstance(expr.args[0], AppliedUndef) and expr.args[0].args == (t,)
                and expr.func.__name__ in ("sin", "cos", "tan")):
            # sin θ, as the slides write it
            name = rf"\{expr.func.__name__}"
            name = rf"{name}^{{{exp}}}" if exp else name
            return rf"{name}{{{self._print(expr.args[0])}}}"
        return super()._print_Function(expr, exp)

    def _print_Derivative(self, expr):
        f = expr.expr
        n = expr.derivative_count
        if isinstance(f, AppliedUndef) and f.args == (t,) and n in _DOTS:
            return self._signal(f.func.__name__, dots=n)
        return super()._print_Derivative(expr)


def latex(expr, **settings):
    """LaTeX of a sympy expression in the lecture's notation.

    Parameters
    ----------
    expr : sympy.Basic
        Expression, equation or matrix.
    **settings
        Passed to :class:`sympy.printing.latex.LatexPrinter`; also
        ``deviations``, a set of signal names printed as ``\\delta x``.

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
    >>> latex(sp.Function("theta1")(t).diff(t))
    '\\\\dot{\\\\theta}_{1}'
    """
    if "deviations" in settings:
        settings["deviations"] = frozenset(settings["deviations"])
    return _LecturePrinter(settings).doprint(expr)


# ------------------------------------------------------------ declared form
def _flatten(expr):
    """The same unevaluated expression with nested sums (products) merged,
    so that ``a + b + c`` built as ``(a + b) + c`` prints without brackets."""
    if not expr.args or isinstance(expr, AppliedUndef):
        return expr
    args = [_flatten(a) for a in expr.args]
    with sp.evaluate(False):
        if isinstance(expr, (sp.Add, sp.Mul)):
            flat = []
            for a in args:
                flat.extend(a.args if type(a) is type(expr) else (a,))
            return expr.func(*flat, evaluate=False)
        if isinstance(expr, sp.Equality):
            return sp.Eq(*args, evaluate=False)
        return expr.func(*args)


def evaluated(expr):
    """An expression built under ``sympy.evaluate(False)``, evaluated.

    Parameters
    ----------
    expr : sympy.Basic
        Expression or equation (an equation's sides are evaluated, the
        equation stays an equation).

    Returns
    -------
    sympy.Basic
        The expression sympy would have built with evaluation on.

    Examples
    --------
    >>> import sympy as sp
    >>> a, b = sp.symbols("a b")
    >>> with sp.evaluate(False):
    ...     e = b + a - a
    >>> evaluated(e)
    b
    """
    if isinstance(expr, sp.Equality):
        return sp.Eq(evaluated(expr.lhs), evaluated(expr.rhs), evaluate=False)
    if not expr.args or isinstance(expr, AppliedUndef):
        return expr
    return expr.func(*[evaluated(a) for a in expr.args])


def equation_latex(eq, **settings):
    """LaTeX of an equation in its declared term and factor order.

    Parameters
    ----------
    eq : sympy.Eq or sympy.Expr
        Built under ``sympy.evaluate(False)`` (a model's
        ``declared_equations``); an evaluated one prints in sympy's order.
    **settings
        As for :func:`latex`.

    Returns
    -------
    str

    Examples
    --------
    >>> import sympy as sp
    >>> from ee3002.derive import t
    >>> m, g, l = sp.symbols("m g l")
    >>> Tc, th = sp.Function("T_c")(t), sp.Function("theta")(t)
    >>> with sp.evaluate(False):
    ...     eq = sp.Eq(Tc - m * g * l * sp.sin(th), m * l**2 * sp.Derivative(th, (t, 2)))
    >>> equation_latex(eq)
    'T_{c} - m g l \\\\sin{\\\\theta} = m l^{2} \\\\ddot{\\\\theta}'
    """
    return latex(_flatten(eq), **{"order": "none", **settings})


# ------------------------------------------------------------ canonical form
def _rank_key(rank):
    def key(factor):
        base = factor.base if isinstance(factor, sp.Pow) else factor
        if base == s:
            return (3, 0, "")
        if isinstance(base, (AppliedUndef, sp.Derivative)):
            return (4, 0, "")
        if base in rank:
            return (1, rank[base], "")
        return (2, 0, sp.default_sort_key(base))
    return key


def _arrange(expr, rank):
    """Unevaluated copy with each product's factors in parameter order
    (numbers first, then `rank`'s order, other symbols, ``s``, signals)."""
    if isinstance(expr, sp.Add):
        terms = [_arrange(a, rank) for a in expr.as_ordered_terms()]
        return sp.Add(*terms, evaluate=False)
    if isinstance(expr, sp.Mul):
        coeff, rest = expr.as_coeff_mul()
        factors = sorted((_arrange(f, rank) for f in rest), key=_rank_key(rank))
        if coeff == -1:
            return sp.Mul(sp.S.NegativeOne, *factors, evaluate=False)
        if coeff != 1:
            factors.insert(0, coeff)
        return sp.Mul(*factors, evaluate=False) if len(factors) > 1 else factors[0]
    if isinstance(expr, sp.Pow):
        return sp.Pow(_arrange(expr.base, rank), expr.exp, evaluate=False)
    return expr


def _negative(expr):
    return sp.Poly(expr, s).LC().could_extract_minus_sign() if expr.has(s) else \
        expr.could_extract_minus_sign()


def polynomial(expr, var=s, rank=None):
    """A polynomial in descending powers of `var` with collected coefficients.

    Parameters
    ----------
    expr : sympy.Expr
        Polynomial in `var`.
    var : sympy.Symbol, optional
        Default :data:`ee3002.derive.s`.
    rank : dict, optional
        ``{symbol: position}``: the order of factors in each coefficient
        (a model's parameter order); default sympy's.

    Returns
    -------
    sympy.Expr
        Unevaluated; print it with ``order="none"`` (:func:`latex`).

    Examples
    --------
    >>> import sympy as sp
    >>> m, b, k = sp.symbols("m b k")
    >>> latex(polynomial(sp.expand((m * s + b) * s + k + b * s)), order="none")
    'm s^{2} + 2 b s + k'
    """
    rank = rank or {}
    poly = sp.Poly(sp.expand(expr), var)
    terms = []
    degree = poly.degree()
    for k, c in enumerate(poly.all_coeffs()):
        if c == 0:
            continue
        power = degree - k
        c = sp.factor(c)
        negative = c.could_extract_minus_sign()
        if negative:
            c = -c
        factors = [] if c == 1 else [_arrange(c, rank)]
        if power:
            factors.append(var if power == 1 else sp.Pow(var, power, evaluate=False))
        term = (sp.Mul(*factors, evaluate=False) if len(factors) > 1 else
                factors[0] if factors else sp.S.One)
        if isinstance(term, sp.Mul) and factors and isinstance(factors[0], sp.Mul):
            term = sp.Mul(*factors[0].args, *factors[1:], evaluate=False)
        terms.append(sp.Mul(sp.S.NegativeOne, term, evaluate=False) if negative else term)
    if not terms:
        return sp.S.Zero
    return sp.Add(*terms, evaluate=False) if len(terms) > 1 else terms[0]


def _atoms(expr):
    """Signals, their derivatives and their transforms in `expr`."""
    found = set(expr.atoms(sp.Derivative))
    found |= {f for f in expr.atoms(AppliedUndef) if f.args in ((t,), (s,))}
    return found


def canonical_equation(eq, unknowns, inputs=(), rank=None):
    """A linear equation with unknowns on the left, inputs on the right.

    Terms are collected per signal: in the time domain highest derivative
    first, in the Laplace domain each transform's coefficient a polynomial
    in ``s`` (descending powers); the first coefficient is made positive.

    Parameters
    ----------
    eq : sympy.Eq
        Linear in the signals.
    unknowns, inputs : sequence of sympy.Function
        Signals ``f(t)`` or transforms ``F(s)``, in printing order.
    rank : dict, optional
        ``{parameter symbol: position}`` for the factor order.

    Returns
    -------
    sympy.Eq
        Unevaluated; print with :func:`equation_latex`.
    """
    rank = rank or {}
    residual = sp.expand(eq.lhs - eq.rhs)
    order = {f: k for k, f in enumerate([*unknowns, *inputs])}

    def key(atom):
        f, n = (atom.expr, atom.derivative_count) if isinstance(atom, sp.Derivative) \
            else (atom, 0)
        return (f in inputs, -n, order.get(f, len(order)))

    atoms = list(_atoms(residual))
    collected = sp.collect(residual, atoms, evaluate=False)

    def degree(atom):
        c = collected.get(atom, sp.S.Zero)
        return sp.degree(c, s) if c != 0 and c.has(s) else 0

    # highest derivative (power of s) first, then the given signal order
    atoms.sort(key=lambda a: (key(a)[0], key(a)[1] - degree(a), key(a)[2]))
    rest = sp.expand(residual - sum(collected.get(a, 0) * a for a in atoms))
    left, right = [], []
    for atom in atoms:
        c = collected.get(atom, sp.S.Zero)
        if c == 0:
            continue
        (right if key(atom)[0] else left).append((atom, c if not key(atom)[0] else -c))
    if rest != 0:
        right.append((sp.S.One, -rest))
    flip = bool(left) and _negative(left[0][1])
    sides = []
    for side in (left, right):
        terms = []
        for atom, c in side:
            c = -c if flip else c
            coeff = polynomial(c, s, rank) if c.has(s) else _arrange(sp.factor(c), rank)
            negative = (c.could_extract_minus_sign() if not c.has(s) else _negative(c))
            if negative:
                coeff = polynomial(-c, s, rank) if c.has(s) else _arrange(sp.factor(-c), rank)
            factors = [f for f in (coeff, atom) if f != 1]
            term = sp.Mul(*factors, evaluate=False) if len(factors) > 1 else \
                (factors[0] if factors else sp.S.One)
            if isinstance(coeff, sp.Mul) and atom != 1 and not coeff.args[0] == -1:
                term = sp.Mul(*coeff.args, atom, evaluate=False)
            terms.append(sp.Mul(sp.S.NegativeOne, term, evaluate=False) if negative else term)
        sides.append(sp.Add(*terms, evaluate=False) if len(terms) > 1 else
                     terms[0] if terms else sp.S.Zero)
    return sp.Eq(*sides, evaluate=False)


# ------------------------------------------------------------- line breaking
def visible_length(tex):
    """Rough width of LaTeX in characters of the typeset result.

    Commands count one character (``\\theta``), sub- and superscripts half,
    ``+``, ``-`` and ``=`` two and a half (their spaces), ``\\frac{a}{b}``
    the longer of its parts.

    Parameters
    ----------
    tex : str

    Returns
    -------
    float
    """
    text = re.sub(r"\\(left|right|,|;|quad|qquad|displaystyle)\b", "", tex)
    # fractions: count the longer part
    frac = re.compile(r"\\frac\{([^{}]*(?:\{[^{}]*\}[^{}]*)*)\}\{([^{}]*(?:\{[^{}]*\}[^{}]*)*)\}")
    while True:
        m = frac.search(text)
        if not m:
            break
        a, b = m.group(1), m.group(2)
        longer = a if visible_length(a) >= visible_length(b) else b
        text = text[:m.start()] + longer + text[m.end():]
    scripts = re.findall(r"[_^]\{([^{}]*)\}|[_^](\\?\w)", text)
    script_len = sum(len(re.sub(r"\\[a-zA-Z]+", "x", a or b)) for a, b in scripts)
    text = re.sub(r"[_^]\{[^{}]*\}|[_^]\\?\w", "", text)
    text = re.sub(r"\\[a-zA-Z]+", "x", text)
    text = re.sub(r"[{}\s&]", "", text)
    # binary operators and relations carry wide spaces
    operators = len(re.findall(r"[-+=]", text))
    return len(text) + 1.5 * operators + 0.5 * script_len


def _split_terms(expr):
    """Top-level terms of an unevaluated sum, each with its sign."""
    expr = _flatten(expr)
    return list(expr.args) if isinstance(expr, sp.Add) else [expr]


def aligned(lhs, rhs, width=MAX_LINE, **settings):
    """``lhs = rhs`` as a LaTeX ``aligned`` block, `rhs` broken over lines.

    Parameters
    ----------
    lhs : str
        LaTeX of the left-hand side.
    rhs : sympy.Expr
        Printed with ``order="none"``; a sum is broken between its terms
        so that no line is longer than `width`.
    width : float, optional
        Line length as :func:`visible_length` counts it.
    **settings
        As for :func:`latex`.

    Returns
    -------
    str
        ``\\begin{aligned} ... \\end{aligned}``.
    """
    return r"\begin{aligned}" + r" \\ ".join(
        _rows(lhs, rhs, width, **settings)) + r"\end{aligned}"


def _rows(lhs, rhs, width, **settings):
    settings = {"order": "none", **settings}
    rows, line = [], ""
    first = True
    for term in _split_terms(rhs):
        text = latex(term, **settings)
        if line and not text.startswith("-"):
            text = "+ " + text
        candidate = f"{line} {text}".strip()
        # the first row carries "lhs =", the others a quad (two characters)
        used = visible_length(f"{lhs} = {candidate}") if first else \
            2 + visible_length(candidate)
        if line and used > width:
            rows.append(line)
            first, line = False, text
        else:
            line = candidate
    rows.append(line)
    return [f"{lhs} &= {rows[0]}"] + [rf"&\quad {row}" for row in rows[1:]]


def rational_latex(expr, lhs=None, var=s, rank=None, width=MAX_LINE, **settings):
    """A rational function of `var` as numerator over denominator, each a
    polynomial in descending powers with collected coefficients.

    Parameters
    ----------
    expr : sympy.Expr
        Rational function of `var`.
    lhs : str, optional
        LaTeX of the left-hand side (e.g. ``\\frac{Y(s)}{R(s)}``).
    var : sympy.Symbol, optional
        Default :data:`ee3002.derive.s`.
    rank : dict, optional
        Factor order, as for :func:`polynomial`.
    width : float, optional
        Longest line.  A longer result is written
        ``lhs = P(s)/Q(s)`` with ``P(s)`` and ``Q(s)`` on their own
        lines, broken between terms (``N`` and ``D`` would clash with a
        gear ratio or a disturbance).
    **settings
        As for :func:`latex`.

    Returns
    -------
    str
        LaTeX (an ``aligned`` block when it breaks).

    Examples
    --------
    >>> import sympy as sp
    >>> m, b = sp.symbols("m b", positive=True)
    >>> rational_latex(1 / (m * s + b), lhs=r"\\frac{V(s)}{U(s)}")
    '\\\\frac{V(s)}{U(s)} = \\\\frac{1}{m s + b}'
    """
    settings = {"order": "none", **settings}
    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    if sp.Poly(den, var).LC().could_extract_minus_sign():
        num, den = -num, -den
    n, d = polynomial(num, var, rank), polynomial(den, var, rank)
    negative = n.could_extract_minus_sign() if not n.has(var) else _negative(num)
    if negative:
        n = polynomial(-num, var, rank)
    sign = "- " if negative else ""
    n_tex, d_tex = latex(n, **settings), latex(d, **settings)
    body = rf"{sign}\frac{{{n_tex}}}{{{d_tex}}}" if den != 1 else f"{sign}{n_tex}"
    line = f"{lhs} = {body}" if lhs else body
    if visible_length(line) <= width or den == 1:
        return line
    rows = [f"{lhs or 'G(s)'} &= {sign}" + r"\frac{P(s)}{Q(s)}"]
    rows += _rows("P(s)", n, width, **settings)
    rows += _rows("Q(s)", d, width, **settings)
    return r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"


# ------------------------------------------------------------------ symbols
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
