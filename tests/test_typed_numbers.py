"""No computed number is typed by hand into a caption, an alt text or a sentence.

Issue 10, item 6: a caption or alt text that quotes a computed number goes
stale when a default changes.  Captions take their numbers from myst-nb
``{glue:text}`` roles that the notebook computes; plots, pole-zero maps and
block diagrams carry their own alt text, computed from what they draw
(:mod:`ee3002.alt`, the SVG's ``<title>``), so a cell's ``mystnb.image.alt``
is only for hand-made drawings and never holds a number.

What may stay typed: the lecture's data and the models' parameter defaults
(``m = 1000`` kg, a 500 N step, ``g = 9.81``), step sizes and windows that
the cell itself passes to the model (the code of the figure's cell or of
the cells just before it), and small integers that count or name things
(node 1, ``N = 1 to 50``, ``2 %``, ``-180°``).  Every other number is
flagged.

Sentences (the prose of markdown cells, maths included) follow the same
rule: a computed number in a sentence comes from a ``{glue:text}`` role fed
by a hidden cell.  An exercise's own statement keeps its data typed; inside
a solution the answers are glued too, and the few typed constants of a
worked calculation (``ln 10 ≈ 2.3``) are listed in :data:`TYPED` with the
reason each stays, as is lecture or literature data that no model holds
(a 10 to 15 Hz design band, a citation's chapter).
"""

import json
import re
from pathlib import Path

import pytest

import ee3002

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
GLUE_ROLE = re.compile(r"\{glue(?::text)?\}`[^`]*`")
NUMBER = re.compile(r"(?<![\w.])[-−]?\d[\d\s]*(?:\.\d+)?(?:\s?[·×]\s?10\^?\{?[-−]?\d+\}?)?")
#: Counts, percentages of a definition, angles of the s-plane, exponents.
SMALL = {0, 1, 2, 3, 4, 5, 10, 63, 90, 180, 270, 360}


#: Typed numbers of the prose that are not computed, by page: ``{shown: why}``.
TYPED = {
    "01-cruise-control": {"2.3": "ln 10 in the worked solution, t = τ ln 10 ≈ 2.3 τ"},
    "02-quarter-car": {"15": "the designers' 10 to 15 Hz wheel-hop band (Gillespie)",
                       "18": "the animation's driving speed, 18 km/h"},
    "03-pendulum": {"15": "one of the torque steps of the table, 15 N·m"},
    "04-satellite": {"1·10^{-6}": "literature: disturbance moments 10⁻⁶ to 10⁻⁴ N·m",
                     "1·10^{-4}": "literature: disturbance moments 10⁻⁶ to 10⁻⁴ N·m"},
    "05-disk-drive": {"1·10^6": "1/I2 in the worked solution, √(526 (2·10⁵ + 10⁶))"},
    "06-bridged-tee": {"1.98": "the worked solution's C2 = 0.01 C1/1.98",
                       "19.8": "the worked solution's factor √19.8 (10 nF over C1/198)"},
    "linearisation": {**{a: "an angle the error table tabulates (a row, not a result)"
                         for a in ("0.10", "0.204", "0.245", "0.32", "0.50", "0.78", "1.00")},
                      "6": "the hint 'somewhere between 6 and 8 N·m' (an exercise finds it)",
                      "8": "the hint 'somewhere between 6 and 8 N·m' (an exercise finds it)"},
}
#: Parts of a markdown cell that quote no value: code, role targets, directive
#: options, headings, citations (years, chapters, editions).
_NOT_PROSE = [
    (re.compile(r"^```\{exercise\}.*?^```\s*$", re.M | re.S), ""),  # the exercise's own data
    (re.compile(r"^```\{solution-(?:start|end)\}.*?^```\s*$", re.M | re.S), ""),
    (re.compile(r"^```(?!\{).*?^```\s*$", re.M | re.S), ""),  # code blocks
    (re.compile(r"^:[\w-]+:.*$", re.M), ""),  # directive options
    (re.compile(r"\{(?:doc|ref|numref|eq|cite)\}`[^`]*`"), ""),
    (GLUE_ROLE, ""),
    (re.compile(r"`[^`]*`"), ""),  # code spans
    (re.compile(r"^#+ .*$", re.M), ""),  # headings
    (re.compile(r"\b(?:1[89]|20)\d\d\b|\b(?:chapter|ch\.)\s*\d+|\b\d+(?:st|nd|rd|th) ed\."), ""),
    (re.compile(r"\s*\\(?:cdot|times)\s*10\^"), "·10^"),  # LaTeX 5\cdot10^{-6}
    (re.compile(r"(?<![\d.·])10\^"), "1·10^"),  # a bare power of ten, 10^{-6}
]


def prose(source):
    """The text of a markdown cell that can quote a number."""
    for pattern, replacement in _NOT_PROSE:
        source = pattern.sub(replacement, source)
    return source


def _values(text):
    for match in NUMBER.finditer(GLUE_ROLE.sub("", text)):
        raw = re.sub(r"\s", "", match.group()).replace("−", "-")
        raw = re.sub(r"[·×]10\^?\{?(-?\d+)\}?", r"e\1", raw)
        try:
            yield match.group().strip(), float(raw)
        except ValueError:
            continue


def _allowed(model_values, code):
    """Parameter defaults, step sizes and every literal in the figure's code."""
    allowed = set(SMALL)
    for v in model_values:
        allowed |= {v, abs(v), v * 1e3, v * 1e2, v * 1e-3, v * 1e6, v * 1e9}
    for literal in re.findall(r"(?<![\w.])\d+(?:\.\d*)?(?:e[-+]?\d+)?", code):
        x = float(literal)
        allowed |= {x, x * 1e3, x * 1e2, x * 1e-3}
    return allowed


def _model_values():
    values = set()
    for name in ee3002.models():
        model = ee3002.model(name)
        values |= {float(v) for v in model.values().values()}
        values |= {float(model.step_amplitude), float(model.t_final)}
    return values


def typed_numbers(cells, model_values):
    """``(cell index, field, number)`` for every typed number not allowed."""
    found = []
    for k, cell in enumerate(cells):
        meta = cell.get("metadata", {}).get("mystnb", {})
        caption = meta.get("figure", {}).get("caption", "")
        alt = meta.get("image", {}).get("alt", "")
        if not (caption or alt):
            continue
        # an alt text in the metadata (a hand-made drawing's) names things
        # (node 1, θ 2) but quotes no value
        for shown, value in _values(alt):
            if abs(value) not in SMALL:
                found.append((k, "alt", shown))
        nearby = "".join("".join(c["source"]) for c in cells[max(0, k - 5):k + 1]
                         if c["cell_type"] == "code")
        allowed = _allowed(model_values, nearby)
        for shown, value in _values(caption):
            if not any(abs(abs(value) - a) <= 1e-9 * max(1.0, a) for a in allowed):
                found.append((k, "caption", shown))
    return found


def typed_in_sentences(cells, model_values, typed=(), near=3):
    """``(cell index, "text" or "solution", number)`` for every typed number
    in a markdown cell's prose that is neither allowed nor listed in `typed`.

    Allowed as for captions, with the literals of the code cells within
    `near` cells (a sentence describes the cell before or after it).
    """
    found = []
    in_solution = False
    for k, cell in enumerate(cells):
        if cell["cell_type"] != "markdown":
            continue
        source = "".join(cell["source"])
        in_solution = in_solution or "{solution-start}" in source
        code = "".join("".join(c["source"]) for c in cells[max(0, k - near):k + near + 1]
                       if c["cell_type"] == "code")
        allowed = _allowed(model_values, code)
        for shown, value in _values(prose(source)):
            if shown in typed:
                continue
            if not any(abs(abs(value) - a) <= 1e-9 * max(1.0, a) for a in allowed):
                found.append((k, "solution" if in_solution else "text", shown))
        in_solution = in_solution and "{solution-end}" not in source
    return found


@pytest.fixture(scope="module")
def model_values():
    return _model_values()


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_captions_and_alt_texts_hold_no_typed_computed_number(path, model_values):
    cells = json.loads(path.read_text())["cells"]
    found = typed_numbers(cells, model_values)
    assert not found, (f"{path.name}: numbers typed by hand (glue them, or let the figure "
                       f"describe itself): {found}")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_sentences_hold_no_typed_computed_number(path, model_values):
    cells = json.loads(path.read_text())["cells"]
    found = typed_in_sentences(cells, model_values, TYPED.get(path.stem, {}))
    assert not found, (f"{path.name}: numbers typed by hand in sentences (glue them from "
                       f"a hidden cell, or list typed data in TYPED with a reason): {found}")


BOOK_PAGES = sorted(p for p in (ROOT / "book").glob("*.md")
                    if "file_format: mystnb" in p.read_text().split("\n---", 1)[0])


@pytest.mark.parametrize("path", BOOK_PAGES, ids=[p.stem for p in BOOK_PAGES])
def test_book_pages_hold_no_typed_computed_number(path, model_values):
    """The book's executed pages (MyST markdown) follow the same rule."""
    text = path.read_text().split("\n---\n", 1)[1]  # after the front matter
    text = re.sub(r"^```\{code-cell\}.*?^```\s*$", "", text, flags=re.M | re.S)
    cells = [{"cell_type": "markdown", "source": [text]}]
    found = typed_in_sentences(cells, model_values, TYPED.get(path.stem, {}))
    assert found == [], f"{path.name}: numbers typed by hand in sentences: {found}"


def test_the_book_pages_are_checked():
    assert {p.stem for p in BOOK_PAGES} >= {"s-domain", "linearisation", "advanced-models"}


def test_the_sentence_check_catches_a_typed_number(model_values):
    """The check is real: a sentence quoting a computed value by hand fails it,
    in the main text and in a solution; an exercise's own data passes."""
    path = ROOT / "notebooks" / "03-pendulum.ipynb"
    cells = json.loads(path.read_text())["cells"]
    typed = TYPED[path.stem]
    assert typed_in_sentences(cells, model_values, typed) == []
    k = next(i for i, c in enumerate(cells) if "{glue:text}`pend_omega`" in "".join(c["source"]))
    source = "".join(cells[k]["source"])
    cells[k]["source"] = [source.replace("{glue:text}`pend_omega`", "3.13 rad/s")]
    assert typed_in_sentences(cells, model_values, typed) == [(k, "text", "3.13")]
    cells[k]["source"] = [source]
    j = next(i for i, c in enumerate(cells)
             if "{glue:text}`pend_critical_torque`" in "".join(c["source"]))
    solution = "".join(cells[j]["source"])
    cells[j]["source"] = [solution.replace("{glue:text}`pend_critical_torque`", "7.11 N·m")]
    assert typed_in_sentences(cells, model_values, typed) == [(j, "solution", "7.11")]
    cells[j]["source"] = [solution]
    e = next(i for i, c in enumerate(cells) if "{exercise}" in "".join(c["source"]))
    cells[e]["source"] = ["".join(cells[e]["source"]).replace(":label:", "Take 7.25 N·m.\n:label:")]
    assert typed_in_sentences(cells, model_values, typed) == []


def test_the_check_catches_a_typed_number(model_values):
    """The check is real: a caption quoting a computed value by hand fails it."""
    cells = json.loads((ROOT / "notebooks" / "08-dc-motor.ipynb").read_text())["cells"]
    k = next(i for i, c in enumerate(cells)
             if "motor_w_time_constant" in json.dumps(c.get("metadata", {})))
    caption = cells[k]["metadata"]["mystnb"]["figure"]["caption"]
    assert typed_numbers(cells, model_values) == []
    cells[k]["metadata"]["mystnb"]["figure"]["caption"] = caption.replace(
        "{glue:text}`motor_w_time_constant`", "about 17 ms")
    assert typed_numbers(cells, model_values) == [(k, "caption", "17")]
    cells[k]["metadata"]["mystnb"]["figure"]["caption"] = caption
    cells[k]["metadata"]["mystnb"]["image"] = {"alt": "a rise to about 36 rad/s"}
    assert typed_numbers(cells, model_values) == [(k, "alt", "36")]
    cells[k]["metadata"]["mystnb"]["image"] = {"alt": "the rotor m1 and node 2"}
    assert typed_numbers(cells, model_values) == []


def test_figures_carry_their_own_alt_text():
    """Plots describe their curves; the SVG carries it as <title> for the book."""
    from ee3002 import blockdiagram, plots

    motor = ee3002.model("dc_motor")
    fig = plots.step_figure(motor, output="omega")
    final = float(motor.tf("omega", "va").dcgain()) * motor.step_amplitude
    said = re.search(r"rises from 0 rad/s to ([\d.]+) rad/s", fig.alt_text())
    assert said and float(said.group(1)) == pytest.approx(final, rel=0.01)
    assert f"<title>{fig.alt_text()}</title>" in fig.to_svg()
    pz = plots.pole_zero_figure(motor)
    assert pz.alt_text().startswith("s-plane plot: poles (×) at −1.45·10⁶, −59.2 and 0")
    diagram = blockdiagram.pendulum_diagram(ee3002.model("pendulum"))
    drawn = blockdiagram.draw(diagram)
    assert drawn.alt_text() == diagram.alt and "<title>Block diagram" in drawn.to_svg()
