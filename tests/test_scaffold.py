"""``./dev new-example``: a scaffolded example passes its checks as it stands,
and its placeholder references are real tests (they fail when the equations
change).  Each check runs in a throw-away copy of the repository, with that
copy's ``src`` first on the path of a fresh python."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from ee3002 import scaffold

ROOT = Path(__file__).resolve().parents[1]
#: One throw-away example per drawing kind.
TRIALS = {"circuit": "trial_circuit", "mechanical": "trial_sketch", "block": "trial_blocks"}


def copy_repository(target):
    """The repository's tracked files (or its tree without build products) at `target`."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True)
    if listed.returncode == 0 and listed.stdout:
        for name in listed.stdout.decode().split("\0"):
            if name and (ROOT / name).is_file():
                (target / name).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(ROOT / name, target / name)
    else:
        shutil.copytree(ROOT, target, dirs_exist_ok=True, ignore=shutil.ignore_patterns(
            ".venv", "_build", "node_modules", ".git", "test-artifacts", ".hypothesis"))
    return target


def run(copy, *args):
    """``python -m pytest ARGS`` in `copy`, importing the copy's ee3002."""
    env = {**os.environ, "PYTHONPATH": str(copy / "src")}
    return subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider",
                           "-p", "no:randomly", "-q", "-rf", *args],
                          cwd=copy, env=env, capture_output=True, text=True)


@pytest.fixture(scope="module")
def scaffolded(tmp_path_factory):
    """A copy of the repository with one example of each kind scaffolded."""
    copy = copy_repository(tmp_path_factory.mktemp("repo"))
    for kind, name in TRIALS.items():
        scaffold.new_example(copy, name, drawing=kind)
    env = {**os.environ, "PYTHONPATH": str(copy / "src")}
    subprocess.run([sys.executable, "-m", "ee3002.scaffold", "readme", "--root", str(copy)],
                   env=env, check=True, capture_output=True)
    return copy


def test_scaffold_writes_every_piece(scaffolded):
    name = TRIALS["circuit"]
    assert (scaffolded / "src/ee3002/examples" / f"{name}.py").exists()
    toc = (scaffolded / "_toc.yml").read_text()
    stems = [f"{n:02d}-{TRIALS[k].replace('_', '-')}" for n, k in
             zip((10, 11, 12), ("circuit", "mechanical", "block"))]
    for stem in stems:
        assert f"- file: notebooks/{stem}\n" in toc
        notebook = nbformat.read(scaffolded / "notebooks" / f"{stem}.ipynb", as_version=4)
        nbformat.validate(notebook)
        tags = [tag for cell in notebook.cells for tag in cell.metadata.get("tags", [])]
        assert "hide-input" in tags
        sources = "".join(cell.source for cell in notebook.cells)
        assert "step_explorer(model)" in sources and "{solution}" in sources
        assert "{glue:text}" in sources
    assert toc.index(stems[0]) > toc.index("09-gear-motor") and \
        toc.index(stems[2]) < toc.index("book/advanced-models")
    catalog = (scaffolded / "src/ee3002/catalog.py").read_text()
    assert f'Entry("{name}", "circuits", "{stems[0]}")' in catalog
    assert f"def {name}(model):" in (scaffolded / "src/ee3002/drawings/circuits.py").read_text()
    assert f"def trial_blocks(model):" in (scaffolded / "src/ee3002/drawings/blocks.py").read_text()
    intro = (scaffolded / "book/intro.md").read_text()
    assert f"10. {{doc}}`../notebooks/{stems[0]}`" in intro
    assert f"| `{name}` | `vs` [V] | `vc` [V], `i` [A] | `R`, `C` |" in \
        (scaffolded / "README.md").read_text()


def test_scaffolded_examples_pass_their_checks_as_they_stand(scaffolded):
    """What ``./dev check NAME`` runs before the build: package tests and nbval."""
    names = " or ".join(TRIALS.values())
    package = run(scaffolded, "-n", "2", "tests/", "--ignore=tests/browser",
                  "--ignore=tests/test_scaffold.py", "-k",
                  f"{names} or test_notebooks.py or catalog")
    assert package.returncode == 0, package.stdout[-4000:]
    assert "passed" in package.stdout and "failed" not in package.stdout
    notebooks = sorted(str(p.relative_to(scaffolded))
                       for p in (scaffolded / "notebooks").glob("1[0-2]-trial-*.ipynb"))
    assert len(notebooks) == 3
    executed = run(scaffolded, "--nbval-lax", *notebooks)
    assert executed.returncode == 0, executed.stdout[-4000:]


def test_placeholder_references_fail_when_the_equations_change(tmp_path):
    """Type a different circuit: the hand-written formula and ODE catch it, and a
    missing reference fails with a message naming the file and what to add."""
    copy = copy_repository(tmp_path)
    scaffold.new_example(copy, "trial_rlc", drawing="circuit")
    module = copy / "src/ee3002/examples/trial_rlc.py"
    text = module.read_text()
    assert "sp.Eq(R * i.symbol + vc.symbol, vs.symbol)" in text
    module.write_text(text.replace("sp.Eq(R * i.symbol + vc.symbol, vs.symbol)",
                                   "sp.Eq(2 * R * i.symbol + vc.symbol, vs.symbol)"))
    api = copy / "tests/test_api.py"
    api.write_text("".join(line for line in api.read_text().splitlines(keepends=True)
                           if not line.startswith('    "trial_rlc":')))
    result = run(copy, "tests/test_lecture_formulas.py", "tests/test_simulation.py",
                 "tests/test_api.py", "-k", "trial_rlc")
    assert result.returncode == 1, result.stdout[-4000:]
    failed = [line for line in result.stdout.splitlines() if line.startswith("FAILED")]
    assert any("test_lecture_formulas.py::test_trial_rlc" in line for line in failed), failed
    assert any("test_step_matches_independent_ode[trial_rlc-vc-vs]" in line
               for line in failed), failed
    assert "has no API contract: add" in result.stdout and "tests/test_api.py" in result.stdout
    # Everything else of the example still passes: only the references fail.
    assert all(("trial_rlc" in line) for line in failed)


def test_missing_hand_written_ode_names_the_file_and_function(tmp_path):
    copy = copy_repository(tmp_path)
    scaffold.new_example(copy, "trial_lag", drawing="block")
    simulation = copy / "tests/test_simulation.py"
    simulation.write_text(simulation.read_text().replace('    "trial_lag": trial_lag,\n', ""))
    result = run(copy, "tests/test_simulation.py", "-k", "trial_lag and off_defaults")
    assert result.returncode == 1
    assert ("has no hand-written ODE: in tests/test_simulation.py write a function "
            "trial_lag(p)") in result.stdout
    assert 'add "trial_lag": trial_lag to HAND' in result.stdout


@pytest.mark.parametrize("name,kwargs,message", [
    ("SeriesRLC", {}, "name must be lower-case"),
    ("series__rlc", {}, "name must be lower-case"),
    ("pendulum", {}, "is taken"),
    ("fresh", {"drawing": "hydraulic"}, "drawing must be one of mechanical, circuit, block"),
    ("fresh", {"number": 3}, "number must be 1 to 99 and free"),
    ("fresh", {"number": 100}, "number must be 1 to 99 and free"),
])
def test_bad_requests_are_refused_before_writing(tmp_path, name, kwargs, message):
    copy = copy_repository(tmp_path)
    before = {p: p.read_bytes() for p in copy.rglob("*") if p.is_file()}
    with pytest.raises(ValueError, match=message):
        scaffold.new_example(copy, name, **kwargs)
    assert {p: p.read_bytes() for p in copy.rglob("*") if p.is_file()} == before


def test_a_missing_marker_is_named(tmp_path):
    copy = copy_repository(tmp_path)
    api = copy / "tests/test_api.py"
    api.write_text(api.read_text().replace(scaffold.MARKERS["contract"] + "\n", ""))
    with pytest.raises(ValueError, match="test_api.py: expected the marker line"):
        scaffold.new_example(copy, "fresh", drawing="mechanical")


def test_number_places_the_notebook_in_the_middle(tmp_path):
    copy = copy_repository(tmp_path)
    (copy / "notebooks/09-gear-motor.ipynb").rename(copy / "notebooks/11-gear-motor.ipynb")
    toc = copy / "_toc.yml"
    toc.write_text(toc.read_text().replace("notebooks/09-gear-motor", "notebooks/11-gear-motor"))
    scaffold.new_example(copy, "fresh", drawing="mechanical", number=10)
    lines = toc.read_text().splitlines()
    k = lines.index("      - file: notebooks/10-fresh")
    assert lines[k - 1].endswith("08-dc-motor") and lines[k + 1].endswith("11-gear-motor")
    catalog = (copy / "src/ee3002/catalog.py").read_text()
    assert catalog.index('Entry("dc_motor"') < catalog.index('Entry("fresh"') \
        < catalog.index('Entry("gear_motor"')
    intro = (copy / "book/intro.md").read_text()
    assert intro.index("8. {doc}`../notebooks/08-dc-motor`") \
        < intro.index("9. {doc}`../notebooks/10-fresh`") \
        < intro.index("10. {doc}`../notebooks/09-gear-motor`")


def test_notebook_template_has_no_outputs():
    values = {key: "x" for key in ("title", "intro", "name", "slug", "output", "input",
                                   "Output", "Input", "output_tex", "sketch_caption",
                                   "sketch_alt")}
    notebook = scaffold._notebook(scaffold._template("notebook.tmpl"), values)
    nbformat.validate(nbformat.from_dict(notebook))
    assert json.loads(json.dumps(notebook))["cells"][1]["outputs"] == []
    assert all(cell.get("execution_count") is None for cell in notebook["cells"])


def test_clear_outputs_keeps_metadata_and_drops_outputs(tmp_path):
    path = tmp_path / "n.ipynb"
    cell = {"cell_type": "code", "id": "a", "execution_count": 3, "source": ["1 + 1"],
            "metadata": {"tags": ["hide-input"]},
            "outputs": [{"output_type": "execute_result", "execution_count": 3,
                         "data": {"text/plain": ["2"]}, "metadata": {}}]}
    path.write_text(json.dumps({"cells": [cell], "nbformat": 4, "nbformat_minor": 5,
                                "metadata": {"widgets": {"state": {}}}}))
    assert scaffold.clear_outputs(path) is True
    stored = json.loads(path.read_text())
    assert stored["cells"][0]["outputs"] == [] and stored["cells"][0]["execution_count"] is None
    assert stored["cells"][0]["metadata"] == {"tags": ["hide-input"]}
    assert "widgets" not in stored["metadata"]
    assert scaffold.clear_outputs(path) is False
