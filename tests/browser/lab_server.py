"""JupyterLab for the browser tests and the benchmarks: one launcher, shared.

``tests/browser/test_jupyterlab.py`` (its ``lab`` fixture) and
``benchmarks/lab.py`` both start JupyterLab with :func:`lab_server` and open
and run a notebook in it with :func:`open_and_run`.  Nothing here imports
pytest: a failure to start raises :class:`LabError`, which the fixture turns
into a test failure.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


class LabError(RuntimeError):
    """JupyterLab exited or did not answer in time."""


class Lab(NamedTuple):
    """A running JupyterLab: its base URL, token and working directory."""

    base: str
    token: str
    workdir: Path


def free_port():
    """A TCP port free on 127.0.0.1 now."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@contextlib.contextmanager
def lab_server(workdir, notebooks=NOTEBOOKS, python=None, startup=60.0):
    """JupyterLab on 127.0.0.1 with a token, over a copy of `notebooks` in
    `workdir` (its config and runtime directories there too, so that no
    user setting or other server interferes); yields a :class:`Lab`.

    Raises :class:`LabError` if the server exits or does not answer
    ``/api/status`` within `startup` seconds; its log is ``workdir/lab.log``.
    The server is terminated (killed after 20 s) on exit.
    """
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    for nb in notebooks:
        shutil.copy(nb, workdir / Path(nb).name)
    port, token = free_port(), secrets.token_hex(16)
    env = {**os.environ, "JUPYTER_CONFIG_DIR": str(workdir / ".jupyter"),
           "JUPYTER_RUNTIME_DIR": str(workdir / ".runtime")}
    log_path = workdir / "lab.log"
    log = open(log_path, "w")
    proc = subprocess.Popen(
        [str(python or sys.executable), "-m", "jupyterlab", "--no-browser", "--ip=127.0.0.1",
         f"--port={port}", f"--IdentityProvider.token={token}",
         f"--ServerApp.root_dir={workdir}", "--LabApp.expose_app_in_browser=True",
         "--LabApp.news_url=None",
         "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
         "--LabApp.extension_manager=readonly", "--allow-root"],
        stdout=log, stderr=subprocess.STDOUT, env=env)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + startup
        while True:
            try:
                urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2)
                break
            except OSError:
                if proc.poll() is not None:
                    log.flush()
                    raise LabError("JupyterLab exited: " + log_path.read_text()[-2000:]) from None
                if time.monotonic() > deadline:
                    raise LabError(f"JupyterLab did not start within {startup:.0f} s") from None
                time.sleep(0.5)
        yield Lab(base, token, workdir)
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


#: The current notebook's cells: errors, cells not run, the kernel's status.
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

KERNEL_IDLE_JS = ("() => window.jupyterapp.shell.currentWidget.sessionContext"
                  ".kernelDisplayStatus === 'idle'")


def open_and_run(page, lab, name, timeout=180.0):
    """Open notebook `name` of `lab` in `page` (a workspace of its own, reset,
    so that no earlier notebook is restored), wait for its kernel, run all
    cells and wait until every code cell has run and the kernel is idle, or
    an error shows, or `timeout` seconds pass.  Returns :data:`ERRORS_JS`'s
    state (``errors``, ``missing``, ``busy``); the caller judges it.
    """
    stem = Path(name).stem
    page.goto(f"{lab.base}/lab/workspaces/{stem}/tree/{name}?token={lab.token}&reset")
    page.wait_for_function("(name) => window.jupyterapp && window.jupyterapp.shell.currentWidget"
                           " && window.jupyterapp.shell.currentWidget.context"
                           " && window.jupyterapp.shell.currentWidget.context.path === name",
                           arg=name)
    page.wait_for_function("() => window.jupyterapp.shell.currentWidget.sessionContext"
                           " && window.jupyterapp.shell.currentWidget.sessionContext.session"
                           " && window.jupyterapp.shell.currentWidget.sessionContext.session.kernel")
    page.wait_for_function(KERNEL_IDLE_JS)
    page.evaluate("window.jupyterapp.commands.execute('notebook:run-all-cells')")
    deadline = time.monotonic() + timeout
    state = None
    while time.monotonic() < deadline:
        time.sleep(1.0)
        state = page.evaluate(ERRORS_JS)
        if state["errors"] or (not state["missing"] and state["busy"] == "idle"):
            break
    return state


def shutdown_kernel(page):
    """Shut down the current notebook's kernel (frees its memory and CPU)."""
    page.evaluate("window.jupyterapp.shell.currentWidget.sessionContext.shutdown()")
