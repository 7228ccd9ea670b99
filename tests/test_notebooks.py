"""The notebooks and the table of contents stay consistent."""

import json
import re
from pathlib import Path

import pytest
import yaml

from ee3002 import catalog

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def toc_files():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [chapter["file"] for chapter in part["chapters"]]
    return files


def test_there_is_one_notebook_per_lecture_example():
    """The catalog names each model's notebook; no notebook is left out."""
    stems = [nb.stem for nb in NOTEBOOKS]
    for stem in catalog.notebooks():
        assert stem in stems, (f"the catalog (src/ee3002/catalog.py) says notebooks/{stem}.ipynb "
                               f"teaches a model, but there is no such notebook")
    for stem in stems:
        assert stem in catalog.notebooks(), (
            f"notebooks/{stem}.ipynb teaches no model of the catalog: add its model to "
            f"CATALOG in src/ee3002/catalog.py (./dev new-example does)")
    assert sorted(catalog.notebooks()) == list(catalog.notebooks()), \
        "the catalog's models are not in the order of their notebooks' numbers"


@pytest.mark.parametrize("name", catalog.models())
def test_notebook_uses_its_model(name):
    stem = catalog.entry(name).notebook
    cells = json.loads((ROOT / "notebooks" / f"{stem}.ipynb").read_text())["cells"]
    code = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
    assert f'"{name}"' in code or f"'{name}'" in code, (
        f"the catalog says notebooks/{stem}.ipynb teaches {name!r}, but no code cell names it "
        f"(ee3002.model(\"{name}\"))")


def test_toc_lists_the_examples_in_catalog_order():
    listed = [f.removeprefix("notebooks/") for f in toc_files() if f.startswith("notebooks/")]
    assert listed == list(catalog.notebooks()), (
        "_toc.yml's notebooks differ from the catalog's (src/ee3002/catalog.py): "
        f"{listed} != {list(catalog.notebooks())}")


def doc_links(text):
    return re.findall(r"\{doc\}`(?:[^`<]*<)?\.\./notebooks/([\w-]+)>?`", text)


def test_intro_lists_every_example_in_order():
    text = (ROOT / "book" / "intro.md").read_text()
    items = re.findall(r"^\d+\. \{doc\}`\.\./notebooks/([\w-]+)`", text, flags=re.M)
    assert items == list(catalog.notebooks()), (
        "book/intro.md's numbered list of examples differs from the catalog's notebooks: "
        f"{items} != {list(catalog.notebooks())}; add or remove the items")
    numbers = [int(n) for n in re.findall(r"^(\d+)\. \{doc\}`\.\./notebooks/", text, flags=re.M)]
    assert numbers == list(range(1, len(numbers) + 1)), f"book/intro.md numbers {numbers}"


def test_recap_table_has_every_example_in_order():
    text = (ROOT / "book" / "recap.md").read_text()
    rows = [line for line in text.splitlines() if line.startswith("| {doc}`../notebooks/")]
    firsts = list(dict.fromkeys(doc_links(row)[0] for row in rows))
    assert firsts == list(catalog.notebooks()), (
        "book/recap.md's table of transfer functions differs from the catalog's notebooks: "
        f"{firsts} != {list(catalog.notebooks())}; add a row per example")


def test_readme_model_table_is_generated_from_the_catalog():
    from ee3002.scaffold import readme_model_table, readme_table_span

    text = (ROOT / "README.md").read_text()
    start, end = readme_table_span(text)
    assert text[start:end] == readme_model_table(), (
        "README.md's model table is stale: regenerate it with "
        "`.venv/bin/python -m ee3002.scaffold readme`")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_notebook_is_stored_without_outputs(path):
    notebook = json.loads(path.read_text())
    for cell in notebook["cells"]:
        if cell["cell_type"] == "code":
            assert cell.get("outputs") == [], f"{path.name}: a cell has outputs"
            assert cell.get("execution_count") is None, f"{path.name}: execution count kept"
    assert "widgets" not in notebook.get("metadata", {}), f"{path.name}: widget state kept"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_every_figure_cell_has_caption_and_alt_text(path):
    notebook = json.loads(path.read_text())
    for cell in notebook["cells"]:
        figure = cell.get("metadata", {}).get("mystnb", {}).get("figure")
        if figure is not None:
            assert figure.get("caption"), f"{path.name}: figure without caption"
            assert figure.get("name"), f"{path.name}: figure without name"
            image = cell["metadata"]["mystnb"].get("image", {})
            if image.get("alt"):
                continue   # a hand-made drawing's description
            # else the figure computes its own alt text (ee3002.alt, the SVG's
            # <title>, applied by book/_ext/ee3002_figures.py): made by the package
            code = "".join(cell["source"])
            assert re.search(r"(plots\.(step|pole_zero|bode)_figure|plots\.new_figure|"
                             r"blockdiagram\.(draw|response_figure)|animation\.road_figure)\(",
                             code), f"{path.name}: figure {figure.get('name')} without alt text"


def test_notebooks_have_kebab_case_numbered_names():
    for nb in NOTEBOOKS:
        assert re.fullmatch(r"\d\d-[a-z0-9]+(-[a-z0-9]+)*\.ipynb", nb.name), nb.name


def test_every_toc_entry_exists_and_every_notebook_is_listed():
    files = toc_files()
    for entry in files:
        candidates = [ROOT / f"{entry}{ext}" for ext in (".md", ".ipynb")]
        assert any(c.exists() for c in candidates), f"_toc.yml entry {entry} has no file"
    listed = set(files)
    for nb in NOTEBOOKS:
        assert f"notebooks/{nb.stem}" in listed, f"{nb.name} is missing from _toc.yml"
    pages = sorted((ROOT / "book").glob("*.md"))
    for page in pages:
        assert f"book/{page.stem}" in listed, f"{page.name} is missing from _toc.yml"


def test_figure_names_are_unique_across_the_book():
    names = []
    for nb in NOTEBOOKS:
        for cell in json.loads(nb.read_text())["cells"]:
            figure = cell.get("metadata", {}).get("mystnb", {}).get("figure")
            if figure:
                names.append(figure["name"])
    assert len(names) == len(set(names))
