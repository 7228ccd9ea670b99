"""First derivation, cold: every measurement in a fresh Python process.

(a) ``import ee3002`` (time around the import; median of ``IMPORTS``
    processes), with the slowest modules from ``python -X importtime``;
(b) every model's symbolic transfer functions, for every output/input pair,
    from the equations (median of ``DERIVATIONS`` processes), by model;
(c) the first ``step()`` of each model in its own fresh process (it derives
    the state space and lambdifies it), and the pendulum's first nonlinear
    step.
"""

from __future__ import annotations

import json
import subprocess

from common import PYTHON, ROOT, Row, median

IMPORT_GOAL = 1.5
DERIVE_GOAL = 2.0
IMPORTS = 5
DERIVATIONS = 3
STEPS = 2

_IMPORT = """
import json, time
start = time.perf_counter()
import ee3002
print(json.dumps(time.perf_counter() - start))
"""

_DERIVE = """
import json, time
import ee3002
times = {}
start = time.perf_counter()
for name in ee3002.models():
    t = time.perf_counter()
    m = ee3002.model(name)
    [m.transfer_function(o, i) for o in m.outputs for i in m.inputs]
    times[name] = time.perf_counter() - t
print(json.dumps({"total": time.perf_counter() - start, "models": times}))
"""

_STEP = """
import json, sys, time
import ee3002
name, linear = sys.argv[1], sys.argv[2] == "linear"
t = time.perf_counter()
import control  # step() returns a control.TimeResponseData: its import, apart
imported = time.perf_counter()
m = ee3002.model(name)
built = time.perf_counter()
m.step(linear=linear)
done = time.perf_counter()
print(json.dumps({"control": imported - t, "build": built - imported, "step": done - built}))
"""


def _python(code, *args):
    done = subprocess.run([str(PYTHON), "-c", code, *args], cwd=ROOT, capture_output=True,
                          text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def slowest_imports(count=4):
    """``[(package, seconds)]``: the packages with the largest cumulative
    import time under ``python -X importtime -c "import ee3002"``."""
    done = subprocess.run([str(PYTHON), "-X", "importtime", "-c", "import ee3002"], cwd=ROOT,
                          capture_output=True, text=True, check=True)
    packages = {}
    for line in done.stderr.splitlines():
        parts = line.removeprefix("import time:").split("|")
        if len(parts) != 3 or not parts[1].strip().isdigit():
            continue
        top = parts[2].strip().split(".")[0]
        packages[top] = max(packages.get(top, 0), int(parts[1]))
    packages.pop("ee3002", None)
    ranked = sorted(packages.items(), key=lambda kv: -kv[1])[:count]
    return [(name, micro / 1e6) for name, micro in ranked]


def run(log=print):
    import ee3002

    rows, notes = [], []
    imports = [_python(_IMPORT) for _ in range(IMPORTS)]
    t = median(imports)
    rows.append(Row("3a", f"`import ee3002`, cold (median of {IMPORTS} processes)", "—",
                    f"{t:.2f} s (range {min(imports):.2f}–{max(imports):.2f} s)", "≤ 1.5 s",
                    t <= IMPORT_GOAL))
    log(f"derive: import {t:.2f} s")
    heavy = slowest_imports()
    notes.append("import: largest cumulative imports: " + ", ".join(
        f"{name} {seconds:.2f} s" for name, seconds in heavy))
    runs = [_python(_DERIVE) for _ in range(DERIVATIONS)]
    total = median([r["total"] for r in runs])
    per_model = {name: median([r["models"][name] for r in runs]) for name in ee3002.models()}
    rows.append(Row("3b", f"all transfer functions from the equations, cold (median of "
                    f"{DERIVATIONS})", f"all {len(per_model)} models",
                    f"{total:.2f} s", "≤ 2 s", total <= DERIVE_GOAL))
    notes.append("transfer functions by model (median, cold, in lecture order, each after "
                 "the previous): " + ", ".join(f"{k} {v:.2f} s" for k, v in per_model.items()))
    log(f"derive: transfer functions {total:.2f} s")
    cases = [(name, "linear") for name in ee3002.models()] + [("pendulum", "nonlinear")]
    control_imports = []
    for name, kind in cases:
        results = [_python(_STEP, name, kind) for _ in range(STEPS)]
        step = median([r["step"] for r in results])
        build = median([r["build"] for r in results])
        control_imports.append(median([r["control"] for r in results]))
        label = name if kind == "linear" else f"{name} (`linear=False`)"
        rows.append(Row("3c", f"first `step()`, cold, after `import control` (median of "
                        f"{STEPS})", label, f"{step:.2f} s (+ building the model {build:.2f} s)",
                        "—", None))
        log(f"derive: first step {label}: {step:.2f} s")
    notes.append("first step(): `import control` (python-control, which imports scipy.signal, "
                 f"scipy.stats and matplotlib.pyplot) takes {median(control_imports):.2f} s "
                 "more in a fresh process (median over the step processes); a notebook pays "
                 "it once, and step() returns control.TimeResponseData, so it is needed.")
    return rows, notes
