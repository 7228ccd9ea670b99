"""Scaffold a new lecture example: ``./dev new-example NAME``.

:func:`new_example` writes everything a new example needs, as a small
working placeholder (a first-order lag of the chosen kind) that passes
every test as it stands:

- the model module ``src/ee3002/examples/<name>.py`` (ASCII sketch, the
  equations, the defaults' source) and its line in the catalog;
- its drawing, appended to ``src/ee3002/drawings/<kind module>.py``: a
  mechanical sketch (matplotlib), a circuit schematic or a block diagram
  (schemdraw);
- the notebook ``notebooks/NN-kebab-name.ipynb`` in the house style
  (first cell, drawing, equations, transfer function, poles, step response
  with glued numbers, explorer, an exercise with a hidden, checked
  solution) and its ``_toc.yml`` entry;
- the placeholder's independent references, written by hand in the
  templates: its transfer function (``tests/test_lecture_formulas.py``),
  its ODE (``tests/test_simulation.py``), its API contract
  (``tests/test_api.py``) and the labels its drawing must show;
- its line in the book's example list (``book/intro.md``), its row in the
  recap table (``book/recap.md``) and the README's model table.

The references are real tests of the placeholder: once the instructor
types the real equations they fail until they are updated too.

The templates are package data in ``ee3002/templates``: one file per
drawing kind (``circuit.tmpl``, ``mechanical.tmpl``, ``block.tmpl``),
sections separated by ``@@ <piece>`` lines, and ``notebook.tmpl``, cells
separated by ``%% <markdown|code> [metadata JSON]`` lines.  ``{{key}}``
is replaced by the example's name, title, slug and the kind's variables.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import textwrap
from importlib import resources
from pathlib import Path

__all__ = ["new_example", "readme_model_table", "update_readme", "clear_outputs", "KINDS",
           "MARKERS"]

#: ``--drawing`` choices and the module of :mod:`ee3002.drawings` each appends to.
KINDS = {"mechanical": "mechanical", "circuit": "circuits", "block": "blocks"}

#: Drawing test file and the marker line that new ``EXPECTED`` entries go above.
_EXPECTED_FILE = {"mechanical": "tests/test_drawings_mechanical.py",
                  "circuits": "tests/test_drawings_circuits.py",
                  "blocks": "tests/test_drawings_circuits.py"}

#: Marker lines in the files the scaffold inserts into (each must occur once).
MARKERS = {
    "catalog": "    # ./dev new-example adds entries above this line",
    "contract": "    # ./dev new-example adds entries above this line",
    "hand": "    # ./dev new-example adds entries above this line",
    "ode": "# ./dev new-example adds hand-written ODEs above this line",
    "expected": "    # ./dev new-example adds entries above this line",
}

_NAME = re.compile(r"[a-z][a-z0-9]*(_[a-z0-9]+)*")
_NOTEBOOK = re.compile(r"(\d\d)-[a-z0-9]+(-[a-z0-9]+)*\.ipynb")
_KEY = re.compile(r"\{\{(\w+)\}\}")


def _template(filename):
    return resources.files("ee3002").joinpath("templates", filename).read_text("utf-8")


def _sections(text, marker="@@ "):
    """``{piece: text}`` of a kind template (``@@ piece`` lines start sections)."""
    sections, key, lines = {}, None, []
    for line in text.splitlines(keepends=True):
        if line.startswith(marker):
            if key is not None:
                sections[key] = "".join(lines)
            key, lines = line[len(marker):].strip(), []
        else:
            lines.append(line)
    if key is not None:
        sections[key] = "".join(lines)
    return sections


def _fill(text, values):
    def replace(match):
        key = match.group(1)
        if key not in values:
            raise KeyError(f"template key {{{{{key}}}}} has no value")
        return values[key]
    return _KEY.sub(replace, text)


def _insert_above(path, marker, text):
    """Insert `text` just above the one line equal to `marker` in `path`."""
    lines = path.read_text("utf-8").splitlines(keepends=True)
    hits = [k for k, line in enumerate(lines) if line.rstrip("\n") == marker]
    if len(hits) != 1:
        raise ValueError(f"{path}: expected the marker line {marker.strip()!r} exactly once, "
                         f"found it {len(hits)} times; put it back where new entries go")
    lines.insert(hits[0], text if text.endswith("\n") else text + "\n")
    path.write_text("".join(lines), "utf-8")


def _notebook_numbers(root):
    numbers = {}
    for nb in sorted((root / "notebooks").glob("*.ipynb")):
        match = _NOTEBOOK.fullmatch(nb.name)
        if match:
            numbers[int(match.group(1))] = nb.stem
    return numbers


def _notebook(text, values):
    """An nbformat-4 notebook (dict) from the notebook template."""
    cells = []
    for chunk in re.split(r"^%% ", _fill(text, values), flags=re.M)[1:]:
        head, _, body = chunk.partition("\n")
        kind, _, meta = head.partition(" ")
        cell = {"cell_type": kind, "id": f"cell-{len(cells):02d}",
                "metadata": json.loads(meta) if meta.strip() else {},
                "source": body.rstrip("\n").splitlines(keepends=True)}
        if kind == "code":
            cell.update(execution_count=None, outputs=[])
        elif kind != "markdown":
            raise ValueError(f"notebook template: unknown cell kind {kind!r}")
        cells.append(cell)
    return {"cells": cells, "nbformat": 4, "nbformat_minor": 5,
            "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python",
                                        "name": "python3"},
                         "language_info": {"name": "python"}}}


def _add_to_all(path, name):
    """Add `name` to the ``__all__ = [...]`` list of module `path`."""
    text = path.read_text("utf-8")
    match = re.search(r"^__all__ = \[(.*?)\]", text, flags=re.M | re.S)
    if match is None:
        return
    names = re.findall(r'"([^"]+)"', match.group(1)) + [name]
    body = textwrap.fill(", ".join(f'"{n}"' for n in names), width=90,
                         initial_indent="__all__ = [", subsequent_indent=" " * 11,
                         break_on_hyphens=False) + "]"
    path.write_text(text[:match.start()] + body + text[match.end():], "utf-8")


def _insert_toc(root, stem, previous):
    """Add ``notebooks/<stem>`` to _toc.yml after ``notebooks/<previous>``
    (or before the first notebook when `previous` is None)."""
    path = root / "_toc.yml"
    lines = path.read_text("utf-8").splitlines(keepends=True)
    entries = [k for k, line in enumerate(lines) if line.strip().startswith("- file: notebooks/")]
    if not entries:
        raise ValueError(f"{path}: no '- file: notebooks/...' entry to place {stem} next to")
    if previous is None:
        at, template = entries[0], lines[entries[0]]
    else:
        after = [k for k in entries if lines[k].strip() == f"- file: notebooks/{previous}"]
        at = (after or entries[-1:])[0] + 1
        template = lines[at - 1]
    indent = template[:len(template) - len(template.lstrip())]
    lines.insert(at, f"{indent}- file: notebooks/{stem}\n")
    path.write_text("".join(lines), "utf-8")


def _insert_intro(root, stem, previous, item):
    """Add `item` to the numbered example list of book/intro.md, after the
    item of `previous`, and renumber the list."""
    path = root / "book" / "intro.md"
    lines = path.read_text("utf-8").splitlines(keepends=True)
    first = next(k for k, line in enumerate(lines)
                 if re.match(r"1\. \{doc\}`\.\./notebooks/", line))
    items, k = [], first
    while k < len(lines) and (re.match(r"\d+\. ", lines[k]) or lines[k].startswith("   ")):
        if re.match(r"\d+\. ", lines[k]):
            items.append([lines[k]])
        else:
            items[-1].append(lines[k])
        k += 1
    position = len(items)
    for n, block in enumerate(items):
        if previous is not None and f"notebooks/{previous}`" in block[0]:
            position = n + 1
        if previous is None:
            position = 0
    items.insert(position, [item if item.endswith("\n") else item + "\n"])
    renumbered = []
    for n, block in enumerate(items, start=1):
        renumbered.append(re.sub(r"^\d+\. ", f"{n}. ", block[0]))
        renumbered += block[1:]
    path.write_text("".join(lines[:first] + renumbered + lines[k:]), "utf-8")


def _insert_recap(root, stem, previous, row):
    """Add `row` to the recap table after the last row of `previous`."""
    path = root / "book" / "recap.md"
    lines = path.read_text("utf-8").splitlines(keepends=True)
    rows = [k for k, line in enumerate(lines) if line.startswith("| {doc}`../notebooks/")]
    if not rows:
        raise ValueError(f"{path}: no example table rows to place {stem} next to")
    if previous is None:
        at = rows[0]
    else:
        mine = [k for k in rows if f"notebooks/{previous}`" in lines[k]]
        at = (mine or rows)[-1] + 1
    lines.insert(at, row if row.endswith("\n") else row + "\n")
    path.write_text("".join(lines), "utf-8")


def new_example(root, name, drawing="mechanical", number=None, title=None):
    """Scaffold a working placeholder example called `name` in the repository `root`.

    Parameters
    ----------
    root : str or pathlib.Path
        The repository's top directory (holding ``_toc.yml``).
    name : str
        The model's name, lower-case with underscores (``series_rlc``); also
        the module, drawing function and (kebab-cased) notebook name.
    drawing : {"mechanical", "circuit", "block"}
        The kind of drawing, and of placeholder: a spring and damper, an RC
        low-pass or a first-order lag block.
    number : int, optional
        The notebook's number NN (1 to 99, not taken); default after the
        last example.
    title : str, optional
        The model's title; default from the name (``"Series rlc"``).

    Returns
    -------
    list of pathlib.Path
        Every file written or changed, relative to `root`.

    Raises
    ------
    ValueError
        If `name` is not a valid new name, `drawing` not a kind, `number`
        taken or out of range, or a file to insert into lacks its marker.
    """
    root = Path(root)
    if not _NAME.fullmatch(name or ""):
        raise ValueError(f"name must be lower-case letters, digits and single underscores, "
                         f"starting with a letter (like series_rlc); got {name!r}")
    if drawing not in KINDS:
        raise ValueError(f"drawing must be one of {', '.join(KINDS)}; got {drawing!r}")
    module_path = root / "src" / "ee3002" / "examples" / f"{name}.py"
    catalog_path = root / "src" / "ee3002" / "catalog.py"
    if module_path.exists() or f'Entry("{name}",' in catalog_path.read_text("utf-8"):
        raise ValueError(f"name {name!r} is taken: {module_path.relative_to(root)} or its "
                         f"catalog entry exists")
    numbers = _notebook_numbers(root)
    if number is None:
        number = max(numbers, default=0) + 1
    if not 1 <= int(number) <= 99 or int(number) in numbers:
        raise ValueError(f"number must be 1 to 99 and free (taken: "
                         f"{', '.join(f'{n:02d}' for n in numbers)}); got {number!r}")
    number = int(number)
    previous = max((n for n in numbers if n < number), default=None)
    previous = numbers.get(previous)
    slug = name.replace("_", "-")
    stem = f"{number:02d}-{slug}"
    kind_module = KINDS[drawing]
    values = {"name": name, "slug": slug, "stem": stem,
              "title": title or name.replace("_", " ").capitalize(),
              "rule": "-" * max(4, 74 - len(name)), "n": str(number)}
    pieces = _sections(_template(f"{drawing}.tmpl"))
    values.update({key[4:]: _fill(text.strip("\n"), values)
                   for key, text in pieces.items() if key.startswith("var ")})

    changed = []

    def note(path):
        changed.append(Path(path).relative_to(root))

    module_path.write_text(_fill(pieces["model"], values), "utf-8")
    note(module_path)

    # Catalog: after the last model of the previous notebook.
    entry = f'    Entry("{name}", "{kind_module}", "{stem}"),\n'
    text = catalog_path.read_text("utf-8")
    if previous is not None and f'"{previous}"),' in text:
        lines = text.splitlines(keepends=True)
        last = max(k for k, line in enumerate(lines) if f'"{previous}"),' in line)
        lines.insert(last + 1, entry)
        catalog_path.write_text("".join(lines), "utf-8")
    else:
        _insert_above(catalog_path, MARKERS["catalog"], entry)
    note(catalog_path)

    drawing_path = root / "src" / "ee3002" / "drawings" / f"{kind_module}.py"
    drawing_path.write_text(drawing_path.read_text("utf-8").rstrip("\n") + "\n"
                            + _fill(pieces["drawing"], values), "utf-8")
    _add_to_all(drawing_path, name)
    note(drawing_path)

    notebook_path = root / "notebooks" / f"{stem}.ipynb"
    notebook = _notebook(_template("notebook.tmpl"), values)
    notebook_path.write_text(json.dumps(notebook, indent=1, ensure_ascii=False) + "\n",
                             "utf-8")
    note(notebook_path)
    _insert_toc(root, stem, previous)
    note(root / "_toc.yml")

    tests = root / "tests"
    formulas = tests / "test_lecture_formulas.py"
    formulas.write_text(formulas.read_text("utf-8").rstrip("\n") + "\n"
                        + _fill(pieces["formula"], values), "utf-8")
    note(formulas)
    simulation = tests / "test_simulation.py"
    _insert_above(simulation, MARKERS["ode"], _fill(pieces["ode"], values).lstrip("\n")
                  + "\n\n")
    _insert_above(simulation, MARKERS["hand"], f'    "{name}": {name},')
    note(simulation)
    api = tests / "test_api.py"
    _insert_above(api, MARKERS["contract"], _fill(pieces["contract"], values))
    note(api)
    expected = root / _EXPECTED_FILE[kind_module]
    _insert_above(expected, MARKERS["expected"], _fill(pieces["expected"], values))
    note(expected)

    _insert_intro(root, stem, previous, _fill(pieces["intro"], values).strip("\n"))
    note(root / "book" / "intro.md")
    _insert_recap(root, stem, previous, _fill(pieces["recap"], values).strip("\n"))
    note(root / "book" / "recap.md")
    return changed


# --------------------------------------------------------------- README table
def _signals(model, names):
    """```a`, `b` [unit]`` groups of consecutive signals sharing a unit."""
    groups = []
    for n in names:
        unit = model.signals[n].unit
        if groups and groups[-1][1] == unit:
            groups[-1][0].append(n)
        else:
            groups.append(([n], unit))
    return ", ".join(", ".join(f"`{n}`" for n in group) + f" [{unit}]"
                     for group, unit in groups)


def readme_model_table(names=None):
    """The README's model table, from the catalog's models.

    Parameters
    ----------
    names : sequence of str, optional
        Models to list; default every model, in lecture order.

    Returns
    -------
    str
        A Markdown table: model (nonlinear ones marked), inputs, outputs
        with units, parameters.

    Examples
    --------
    >>> readme_model_table(["cruise_control"]).splitlines()[2]
    '| `cruise_control` | `u` [N] | `v` [m/s], `x` [m] | `m`, `b` |'
    """
    from ee3002.catalog import model, models

    rows = ["| model | inputs | outputs | parameters |", "|---|---|---|---|"]
    for name in (models() if names is None else names):
        m = model(name)
        label = f"`{name}`" + ("" if m.is_linear else " (nonlinear)")
        rows.append(f"| {label} | {_signals(m, m.inputs)} | {_signals(m, m.outputs)} | "
                    + ", ".join(f"`{p}`" for p in m.parameters) + " |")
    return "\n".join(rows) + "\n"


def readme_table_span(text):
    """``(start, end)`` character offsets of the model table in the README's `text`."""
    start = text.index("| model | inputs | outputs | parameters |")
    end = start
    for line in text[start:].splitlines(keepends=True):
        if not line.startswith("|"):
            break
        end += len(line)
    return start, end


def update_readme(root):
    """Rewrite the model table of ``README.md`` in `root` from the catalog.

    Parameters
    ----------
    root : str or pathlib.Path
        The repository's top directory.

    Returns
    -------
    bool
        Whether the README changed.
    """
    path = Path(root) / "README.md"
    text = path.read_text("utf-8")
    start, end = readme_table_span(text)
    new = text[:start] + readme_model_table() + text[end:]
    if new != text:
        path.write_text(new, "utf-8")
    return new != text


def clear_outputs(path):
    """Store a notebook the house way: no outputs, no execution counts, no widget state.

    Parameters
    ----------
    path : str or pathlib.Path
        The ``.ipynb`` file, rewritten in place; cell metadata (tags,
        captions, alt text) is kept.

    Returns
    -------
    bool
        Whether the file changed.
    """
    path = Path(path)
    text = path.read_text("utf-8")
    notebook = json.loads(text)
    for cell in notebook["cells"]:
        if cell["cell_type"] == "code":
            cell["outputs"], cell["execution_count"] = [], None
    notebook.get("metadata", {}).pop("widgets", None)
    new = json.dumps(notebook, indent=1, ensure_ascii=False) + "\n"
    if new != text:
        path.write_text(new, "utf-8")
    return new != text


def main(argv=None):
    """Command line: ``python -m ee3002.scaffold new NAME [--drawing KIND]``,
    ``python -m ee3002.scaffold readme`` or ``python -m ee3002.scaffold clear NOTEBOOK...``."""
    parser = argparse.ArgumentParser(prog="./dev new-example",
                                     description="Scaffold a new lecture example.")
    sub = parser.add_subparsers(dest="command", required=True)
    new = sub.add_parser("new", help="scaffold an example")
    new.add_argument("name", help="the model's name, e.g. series_rlc")
    new.add_argument("--drawing", choices=list(KINDS), default="mechanical",
                     help="mechanical sketch, circuit schematic or block diagram")
    new.add_argument("--number", type=int, help="notebook number NN (default: next)")
    new.add_argument("--title", help="the model's title (default from the name)")
    new.add_argument("--root", default=".", help="the repository (default: .)")
    readme = sub.add_parser("readme", help="rewrite the README's model table")
    readme.add_argument("--root", default=".")
    clear = sub.add_parser("clear", help="strip outputs, execution counts and widget state")
    clear.add_argument("notebooks", nargs="+")
    args = parser.parse_args(argv)
    try:
        if args.command == "clear":
            for path in args.notebooks:
                print(f"{path}: " + ("cleared" if clear_outputs(path) else "already clean"))
        elif args.command == "new":
            for path in new_example(args.root, args.name, args.drawing, args.number,
                                    args.title):
                print(path)
        else:
            print("README.md model table " + ("updated" if update_readme(args.root)
                                               else "already up to date"))
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
