"""The machine and software the benchmarks ran on, for the top of the table."""

from __future__ import annotations

import datetime
import os
import platform
import re
import subprocess
from importlib import metadata

from common import CHROMIUM

PACKAGES = ("numpy", "scipy", "sympy", "control", "matplotlib", "ipywidgets", "jupyter-book",
            "sphinx", "myst-nb", "pydata-sphinx-theme", "playwright")


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as info:
            for line in info:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def chromium_version():
    if not CHROMIUM.exists():
        return "not installed"
    try:
        # Debian's wrapper script prints a shell warning on stderr; ignore it.
        out = subprocess.run([str(CHROMIUM), "--version"], capture_output=True, text=True,
                             timeout=30, check=False).stdout
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    match = re.search(r"Chromium\s+([\d.]+)", out)
    return match.group(1) if match else out.strip() or "unknown"


def describe():
    """``[(label, value)]`` describing this machine and run."""
    versions = []
    for name in PACKAGES:
        try:
            versions.append(f"{name} {metadata.version(name)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{name} (missing)")
    load = ", ".join(f"{v:.2f}" for v in os.getloadavg()) if hasattr(os, "getloadavg") else "?"
    return [
        ("date", datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")),
        ("CPU", f"{cpu_model()}, {os.cpu_count()} cores"),
        ("load average at start (1, 5, 15 min)", load),
        ("OS", f"{platform.system()} {platform.release()}"),
        ("Python", platform.python_version()),
        ("packages", ", ".join(versions)),
        ("Chromium", f"{chromium_version()} (headless, through Playwright)"),
    ]


def markdown():
    return "\n".join(f"- **{label}**: {value}" for label, value in describe())
