"""JupyterLab: every notebook runs in a real kernel and its sliders redraw."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
try:
    from lab_server import NOTEBOOKS, LabError, lab_server, open_and_run, shutdown_kernel
finally:
    sys.path.pop(0)


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """JupyterLab on 127.0.0.1 with a token, over a copy of the notebooks
    (:func:`lab_server.lab_server`, which the benchmarks share)."""
    try:
        with lab_server(tmp_path_factory.mktemp("lab"), NOTEBOOKS) as server:
            yield server
    except LabError as exc:
        pytest.fail(str(exc))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_notebook_runs_and_slider_redraws(lab, watched, screenshot, path):
    view = watched(lab.base)
    page = view.page
    page.set_default_timeout(120_000)
    state = open_and_run(page, lab, path.name, timeout=180)
    assert state and not state["errors"], f"{path.name}: {state['errors']}"
    assert not state["missing"], f"{path.name}: cells not run in 180 s: {state['missing']}"
    # The first explorer: move its first slider with the keyboard, see the figure change.
    explorer = page.locator(".widget-vbox:has(.widget-slider):has(.widget-image)").first
    explorer.scroll_into_view_if_needed()
    image = explorer.locator(".widget-image").first
    before = image.get_attribute("src")
    handle = explorer.locator(".widget-slider .noUi-handle").first
    handle.focus()
    for _ in range(25):
        page.keyboard.press("ArrowRight")
    page.wait_for_function("([el, src]) => el.getAttribute('src') !== src",
                           arg=[image.element_handle(), before])
    assert image.get_attribute("src") != before
    screenshot(page, f"jupyterlab-{path.stem}")
    shutdown_kernel(page)
    assert not view.foreign, f"JupyterLab asked other origins: {view.foreign[:5]}"
