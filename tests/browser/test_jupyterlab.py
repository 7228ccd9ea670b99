"""JupyterLab: every notebook runs in a real kernel and its sliders redraw."""

import os
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def _free_port():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """JupyterLab on 127.0.0.1 with a token, over a copy of the notebooks."""
    workdir = tmp_path_factory.mktemp("lab")
    for nb in NOTEBOOKS:
        shutil.copy(nb, workdir / nb.name)
    port, token = _free_port(), secrets.token_hex(16)
    env = {**os.environ, "JUPYTER_CONFIG_DIR": str(workdir / ".jupyter"),
           "JUPYTER_RUNTIME_DIR": str(workdir / ".runtime")}
    log = open(workdir / "lab.log", "w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "jupyterlab", "--no-browser", "--ip=127.0.0.1",
         f"--port={port}", f"--IdentityProvider.token={token}",
         f"--ServerApp.root_dir={workdir}", "--LabApp.expose_app_in_browser=True",
         "--LabApp.news_url=None",
         "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
         "--LabApp.extension_manager=readonly", "--allow-root"],
        stdout=log, stderr=subprocess.STDOUT, env=env)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(120):
            try:
                urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2)
                break
            except OSError:
                if proc.poll() is not None:
                    pytest.fail("JupyterLab exited: " + (workdir / "lab.log").read_text()[-2000:])
                time.sleep(0.5)
        else:
            pytest.fail("JupyterLab did not start within 60 s")
        yield base, token
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


ERRORS_JS = """() => {
  const panel = window.jupyterapp.shell.currentWidget;
  const cells = panel.content.model.cells;
  const errors = [], missing = [];
  for (let i = 0; i < cells.length; i++) {
    const cell = cells.get(i);
    if (cell.type !== 'code') continue;
    if (cell.executionCount === null) missing.push(i);
    for (let j = 0; j < cell.outputs.length; j++) {
      const out = cell.outputs.get(j).toJSON();
      if (out.output_type === 'error') errors.push(i + ': ' + out.ename + ': ' + out.evalue);
    }
  }
  return {errors, missing, busy: panel.sessionContext.kernelDisplayStatus};
}"""


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[nb.stem for nb in NOTEBOOKS])
def test_notebook_runs_and_slider_redraws(lab, watched, screenshot, path):
    base, token = lab
    view = watched(base)
    page = view.page
    page.set_default_timeout(120_000)
    # A workspace of its own, reset, so that no earlier notebook is restored.
    page.goto(f"{base}/lab/workspaces/{path.stem}/tree/{path.name}?token={token}&reset")
    page.wait_for_function("(name) => window.jupyterapp && window.jupyterapp.shell.currentWidget"
                           " && window.jupyterapp.shell.currentWidget.context"
                           " && window.jupyterapp.shell.currentWidget.context.path === name",
                           arg=path.name)
    page.wait_for_function("() => window.jupyterapp.shell.currentWidget.sessionContext"
                           " && window.jupyterapp.shell.currentWidget.sessionContext.session"
                           " && window.jupyterapp.shell.currentWidget.sessionContext.session.kernel")
    page.wait_for_function("() => window.jupyterapp.shell.currentWidget.sessionContext"
                           ".kernelDisplayStatus === 'idle'")
    page.evaluate("window.jupyterapp.commands.execute('notebook:run-all-cells')")
    deadline = time.monotonic() + 180
    state = None
    while time.monotonic() < deadline:
        time.sleep(1.0)
        state = page.evaluate(ERRORS_JS)
        if state["errors"] or (not state["missing"] and state["busy"] == "idle"):
            break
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
    page.evaluate("window.jupyterapp.shell.currentWidget.sessionContext.shutdown()")
    assert not view.foreign, f"JupyterLab asked other origins: {view.foreign[:5]}"
