"""The notebooks and the table of contents stay consistent."""

import json
import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def toc_files():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [chapter["file"] for chapter in part["chapters"]]
    return files


def test_there_is_one_notebook_per_lecture_example():
    assert [nb.name for nb in NOTEBOOKS] == [
        "01-cruise-control.ipynb", "02-quarter-car.ipynb", "03-pendulum.ipynb",
        "04-satellite.ipynb", "05-disk-drive.ipynb", "06-bridged-tee.ipynb",
        "07-opamp-circuits.ipynb", "08-dc-motor.ipynb", "09-gear-motor.ipynb"]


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
            assert image.get("alt"), f"{path.name}: figure {figure.get('name')} without alt text"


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
