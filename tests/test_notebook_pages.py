"""The notebook pages show what teaches: few visible code lines, answers inside solutions.

Counted from the cell tags, as the book renders them (myst-nb): a code cell
tagged ``remove-input``, ``remove-cell``, ``hide-input`` or ``hide-cell``
shows no code on the page (hidden cells are collapsed), and a code cell
between ``solution-start`` and ``solution-end`` sits in a closed dropdown.
Every other code line is visible. Issue 10 sets the goal: at most 60 visible
code lines on a page, the median page at most 40.
"""

import json
import re
import statistics
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
HIDING_TAGS = {"remove-input", "remove-cell", "hide-input", "hide-cell"}
REMOVED_TAGS = {"remove-input", "remove-cell"}


def cells(path):
    return json.loads(path.read_text())["cells"]


def source(cell):
    return "".join(cell["source"])


def tags(cell):
    return set(cell.get("metadata", {}).get("tags", []))


def in_solution(path):
    """For each cell, whether it lies inside a gated solution (solution-start ... solution-end)."""
    inside, flags = False, []
    for cell in cells(path):
        text = source(cell) if cell["cell_type"] == "markdown" else ""
        if "{solution-start}" in text:
            inside = True
        flags.append(inside)
        if "{solution-end}" in text:
            inside = False
    return flags


def visible_code_lines(path):
    """Lines of code a reader sees on the book page of one notebook."""
    count = 0
    for cell, hidden_in_solution in zip(cells(path), in_solution(path)):
        if cell["cell_type"] != "code" or hidden_in_solution or tags(cell) & HIDING_TAGS:
            continue
        count += len([line for line in source(cell).splitlines() if line.strip()])
    return count


def test_visible_code_lines_are_few():
    counts = {path.stem: visible_code_lines(path) for path in NOTEBOOKS}
    print("visible code lines per page:", counts)   # shown with pytest -s
    too_many = {name: n for name, n in counts.items() if n > 60}
    assert not too_many, f"pages with more than 60 visible code lines: {too_many}"
    assert statistics.median(counts.values()) <= 40, counts


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_checks_of_exercises_sit_inside_their_solution(path):
    """The code cells that check a solution are inside its dropdown, or off the page.

    The old pattern, a ``{solution}`` directive followed by a ``hide-input``
    cell, printed the answer below the closed dropdown. A code cell that
    follows a plain ``{solution}`` (before the next markdown cell) must be
    removed from the page; checks that show something go between
    ``solution-start`` and ``solution-end``.
    """
    after_plain_solution = False
    for cell in cells(path):
        text = source(cell)
        if cell["cell_type"] == "markdown":
            after_plain_solution = bool(re.search(r"\{solution\}", text))
        elif after_plain_solution:
            assert "remove-cell" in tags(cell), (
                f"{path.name}: a code cell below a solution shows its output outside "
                f"the dropdown:\n{text[:200]}")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_gated_solutions_are_closed_dropdowns_and_balanced(path):
    starts = ends = 0
    for cell in cells(path):
        text = source(cell)
        if cell["cell_type"] != "markdown":
            continue
        for match in re.finditer(r"\{solution-start\}[^\n]*\n((?::[^\n]*\n)*)", text):
            assert ":class: dropdown" in match.group(1), f"{path.name}: open solution"
            starts += 1
        ends += text.count("{solution-end}")
        assert not re.search(r"\{solution\}", text) or ":class: dropdown" in text, path.name
    assert starts == ends, f"{path.name}: {starts} solution-start, {ends} solution-end"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_no_visible_cell_ends_in_a_bare_comparison(path):
    """A visible self-check reads as a sentence, never a bare ``True``."""
    for cell, inside in zip(cells(path), in_solution(path)):
        if cell["cell_type"] != "code" or tags(cell) & REMOVED_TAGS:
            continue
        lines = [line for line in source(cell).splitlines() if line.strip()]
        if not lines:
            continue
        last = lines[-1]
        # a last expression that is a comparison or a tuple of comparisons displays True/False
        assert not re.search(r"(==|!=|np\.allclose\(|sp\.simplify\([^=]*\)\s*==)", last) or \
            last.lstrip().startswith(("assert", "print", "display", "if ", "check")), (
                f"{path.name}: cell ends in a bare comparison:\n{source(cell)}")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_code_on_the_page_fits_the_column(path):
    """The book's code column holds 77 characters at 1280 px, 76 inside a
    dropdown or a collapsed cell (measured in Chromium); 72 leaves a margin."""
    for cell in cells(path):
        if cell["cell_type"] != "code" or tags(cell) & REMOVED_TAGS:
            continue
        for line in source(cell).splitlines():
            assert len(line) <= 72, f"{path.name}: {len(line)} characters: {line}"


def test_block_diagram_alt_text_is_the_drawings_own():
    """A drawn block diagram's alt text is the one ``blockdiagram.draw`` writes
    from the diagram's description, carried in the SVG's ``<title>`` (applied
    by the book's ``ee3002_figures`` extension); no cell metadata overrides it,
    so it cannot go stale."""
    import ee3002
    from ee3002 import blockdiagram

    diagrams = {"pendulum_diagram": "pendulum", "satellite_diagram": "satellite",
                "cruise_control_diagram": "cruise_control"}
    found = set()
    for path in NOTEBOOKS:
        for cell in cells(path):
            text = source(cell)
            for function, name in diagrams.items():
                if cell["cell_type"] == "code" and f"blockdiagram.{function}(" in text:
                    found.add(function)
                    meta = cell["metadata"].get("mystnb", {})
                    assert "alt" not in meta.get("image", {}), (
                        f"{path.name}: a typed alt text overrides the drawing's own")
                    options = {"linear": False} if "linear=False" in text else {}
                    diagram = getattr(blockdiagram, function)(ee3002.model(name), **options)
                    drawn = blockdiagram.draw(diagram)
                    assert drawn.alt_text() == diagram.alt
                    assert drawn.to_svg().count(f"<title>{diagram.alt}</title>") == 1
    assert found == set(diagrams), f"block diagrams not drawn on any page: {set(diagrams) - found}"
