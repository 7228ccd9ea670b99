"""Book build: a clean ``jupyter-book build`` and a rebuild with nothing changed.

The book is built in a copy of the working tree (the files git tracks or
would track, as they are on disk now) under ``CLONE`` (default
``/tmp/ee3002-bench-clone``), never in the repository's own ``_build``.  The
copy uses the repository's ``.venv``, with ``PYTHONPATH`` pointing at the
copy's ``src`` so that the notebooks import the copied package, and a link
to the repository's ``node_modules`` (the maths typesetter).  The clean build
executes every notebook (``execute_notebooks: cache`` with an empty cache);
the rebuild finds everything cached.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from pathlib import Path

from common import CLONE, ROOT, VENV_BIN, Row

CLEAN_GOAL = 120.0
REBUILD_GOAL = 15.0
BUILD = ["build", "-W", "-n", "--keep-going"]


def copy_tree(target=CLONE):
    """Copy the working tree's tracked and untracked-but-not-ignored files
    (and a link to node_modules) into `target`, replacing what was there except ``_build``."""
    listing = subprocess.run(["git", "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], cwd=ROOT, check=True,
                             capture_output=True).stdout.decode().split("\0")
    if target.exists():
        for child in target.iterdir():
            if child.name != "_build":
                shutil.rmtree(child) if child.is_dir() and not child.is_symlink() \
                    else child.unlink()
    target.mkdir(parents=True, exist_ok=True)
    for name in filter(None, listing):
        source = ROOT / name
        if not source.is_file():
            continue  # deleted in the working tree
        destination = target / name
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(source, destination)
    # the build typesets maths with the npm packages (book/_ext/typeset_math.js)
    modules = ROOT / "node_modules"
    if not (modules / "temml").is_dir():
        raise RuntimeError("node_modules is missing: run ./dev setup first")
    (target / "node_modules").symlink_to(modules, target_is_directory=True)
    return target


def build(target=CLONE, log=print):
    """Run jupyter-book on `target`; returns (seconds, exit status); the
    whole output goes to ``_build/bench-build.log``."""
    env = {**os.environ, "PYTHONPATH": str(target / "src"), "MPLBACKEND": "Agg"}
    start = time.perf_counter()
    done = subprocess.run([str(VENV_BIN / "jupyter-book"), *BUILD, str(target)], cwd=target,
                          env=env, capture_output=True, text=True, check=False)
    seconds = time.perf_counter() - start
    output = done.stdout + done.stderr
    (target / "_build").mkdir(exist_ok=True)
    (target / "_build" / "bench-build.log").write_text(output, encoding="utf-8")
    if done.returncode:
        log("\n".join(output.strip().splitlines()[-15:]))
    return seconds, done.returncode


def executed(target=CLONE):
    """``{notebook: seconds}`` of execution, from the build's jupyter-cache."""
    try:
        from jupyter_cache import get_cache

        records = get_cache(str(target / "_build" / ".jupyter_cache")).list_cache_records()
    except (ImportError, OSError, ValueError, RuntimeError):  # no cache, or another layout
        return {}
    return {Path(r.uri).stem: float(r.data.get("execution_seconds") or 0.0) for r in records}


def run(log=print, clean=True):
    rows, notes = [], []
    copy_tree()
    if clean:
        shutil.rmtree(CLONE / "_build", ignore_errors=True)
        log(f"book: clean build in {CLONE} ...")
        seconds, status = build(log=log)
        notebooks = executed()
        rows.append(Row("4", "book build, clean (executes all notebooks)", "whole book",
                        f"{seconds:.0f} s" + ("" if status == 0 else f" (FAILED, exit {status})"),
                        "≤ 120 s", status == 0 and seconds <= CLEAN_GOAL))
        log(f"book: clean build {seconds:.1f} s, exit {status}")
        if notebooks:
            notes.append(f"clean build: notebooks executed in {sum(notebooks.values()):.0f} s "
                         "of it (" + ", ".join(f"{k} {v:.0f} s" for k, v in
                                               sorted(notebooks.items())) + ")")
    log("book: rebuild with nothing changed ...")
    seconds, status = build(log=log)
    rows.append(Row("4", "book rebuild, nothing changed (cache)", "whole book",
                    f"{seconds:.1f} s" + ("" if status == 0 else f" (FAILED, exit {status})"),
                    "≤ 15 s", status == 0 and seconds <= REBUILD_GOAL))
    log(f"book: rebuild {seconds:.1f} s, exit {status}")
    return rows, notes
