"""The in-page explorer: its spec, its HTML fragment, and its JavaScript
numerics (run under node) against python's: curves, key numbers, window,
poles, words."""

import contextlib
import json
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import ee3002
import ee3002.web
from ee3002 import explorer_description as desc
from ee3002.explorer import evaluate
from ee3002.web import explorer_html, explorer_spec
from ee3002.web.fragment import runtime_source

NODE = shutil.which("node")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
RUNTIME = Path(ee3002.web.__file__).parent / "explorer.js"
needs_node = pytest.mark.skipif(NODE is None, reason="node is not installed")
CURVES = {"pendulum": {"linearised": {}, "nonlinear": {"linear": False}},
          "dc_motor": {"with La": {}, "La = 0": {"La": 0.0}}}

#: Reads {specs, cases} and prints, per case, JS's evaluate() at the values.
DRIVER = r"""
const explorer = require(process.argv[2]);
const {specs, cases} = JSON.parse(require("fs").readFileSync(process.argv[3], "utf8"));
const results = cases.map(c => {
  const r = explorer.evaluate(specs[c.spec], c.values);
  return {t_final: r.t_final, time: Array.from(r.time), y: r.y.map(a => a.map(b => Array.from(b))),
          numbers: r.numbers,
          words: r.numbers.map((row, ci) => row.map((n, o) => explorer.sentences(n,
            specs[c.spec].outputs[o].unit, specs[c.spec].inputs[0].unit,
            specs[c.spec].stop && specs[c.spec].stop.meaning)))};
});
process.stdout.write(JSON.stringify(results));
"""


def run_node(tmp_path, specs, cases, driver=DRIVER):
    """Run every case in one node process; return its results."""
    script = tmp_path / "driver.js"
    script.write_text(driver, encoding="utf-8")
    data = tmp_path / "cases.json"
    data.write_text(json.dumps({"specs": specs, "cases": cases}), encoding="utf-8")
    done = subprocess.run([NODE, str(script), str(RUNTIME), str(data)], capture_output=True,
                          text=True, check=True, timeout=300)
    return json.loads(done.stdout)


def parameter_points(model, rng, n_random=4):
    """Defaults, both ends of every slider, each allowed zero alone, and
    random points (log-uniform on log sliders, exact zeros a third of the
    time where allowed).

    Returns
    -------
    list of (str, dict)
        ``(kind, {name: value})`` pairs.
    """
    defaults = model.values()
    points = [("defaults", dict(defaults)),
              ("low ends", {n: p.bounds[0] for n, p in model.parameters.items()}),
              ("high ends", {n: p.bounds[1] for n, p in model.parameters.items()})]
    points += [(f"{n} = 0", {**defaults, n: 0.0})
               for n, p in model.parameters.items() if p.allow_zero]
    for _ in range(n_random):
        point = {}
        for n, p in model.parameters.items():
            low, high = p.bounds
            if p.allow_zero and rng.random() < 1 / 3:
                point[n] = 0.0
            elif low > 0 and high / low >= 20:
                point[n] = float(10 ** rng.uniform(math.log10(low), math.log10(high)))
            else:
                point[n] = float(rng.uniform(low, high))
        points.append(("random", point))
    return points


def model_cases(name, n_random=4):
    """A spec showing every output, and cases: parameter points with random
    steps in every input, untied where the model ties two parameters."""
    model = ee3002.model(name)
    rng = np.random.default_rng(sum(map(ord, name)))
    description = desc.describe(model, outputs=model.outputs, curves=CURVES.get(name),
                                views=desc.VIEWS)
    spec = explorer_spec(model, description=description)
    cases = []
    steps = [s for s in description["sliders"] if s["kind"] == "step"]
    for kind, point in parameter_points(model, rng, n_random):
        values = {**point, **{s["name"]: s["default"] for s in steps}, "tied": False}
        if kind == "random":
            for s in steps:
                values[s["name"]] = float(rng.uniform(-s["max"], s["max"]))
            if not model.is_linear:  # swinging, or over the top (stopped two turns in)
                values[steps[0]["name"]] = float(rng.choice([1.0, 15.0]))
        py = evaluate(model, description, values)
        cases.append({"spec": 0, "values": values, "py": py, "what": f"{name} {kind} {values}"})
    return spec, cases


def assert_same_roots(expected, got, what):
    """Each root within 1e-9 of the largest root's size of one of `got`;
    a (nearly) double root, whose position double precision resolves only to
    about sqrt(1e-16) relative, within 3e-8."""
    expected, got = np.asarray(expected, complex), np.asarray(got, complex)
    assert expected.shape == got.shape, (what, expected, got)
    if not expected.size:
        return
    scale = max(1.0, float(np.max(np.abs(expected))))
    for k, r in enumerate(expected):
        others = np.delete(expected, k)
        double = others.size and np.min(np.abs(others - r)) <= 1e-4 * scale
        tol = (3e-8 if double else 1e-9) * scale
        assert np.min(np.abs(got - r)) <= tol, (what, expected, got)


def same_number(a, b, rel=1e-6, atol=0.0):
    if a is None or b is None:
        return a is None and b is None
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str):
        return a == b
    return abs(a - b) <= rel * max(abs(a), abs(b)) + atol


def assert_same_numbers(py, js, dt, what):
    """JS key numbers equal python's: values to 1e-6, times within one
    sample interval, poles and zeros to 1e-9 of the largest."""
    for key, value in py.items():
        other = js[key]
        if key in ("poles", "zeros"):
            assert_same_roots([complex(p) for p in value], [complex(*p) for p in other],
                              (what, key))
        elif key.endswith("time") or key == "t_final":
            assert same_number(value, other, 1e-9, 1.0001 * dt), (what, key, value, other)
        elif key == "overshoot":
            assert same_number(value, other, 1e-6, 1e-6), (what, key, value, other)
        else:
            assert same_number(value, other, 1e-6), (what, key, value, other)


@needs_node
@pytest.mark.parametrize("name", ee3002.models())
def test_js_evaluate_matches_python(name, tmp_path):
    """Curves, window, key numbers and their words: the page's equal python's
    at defaults, slider ends, zeros and random points with random steps."""
    spec, cases = model_cases(name)
    results = run_node(tmp_path, [spec], [{k: c[k] for k in ("spec", "values")} for c in cases])
    assert len(results) == len(cases)
    for case, result in zip(cases, results):
        py, what = case["py"], case["what"]
        assert result["t_final"] == py["t_final"], what
        np.testing.assert_array_equal(result["time"], py["time"], err_msg=what)
        dt = py["t_final"] / (len(py["time"]) - 1)
        for ci, curve in enumerate(py["y"]):
            for o, y in enumerate(curve):
                js = np.array([np.nan if v is None else v for v in result["y"][ci][o]])
                scale = float(np.max(np.abs(y))) if np.all(np.isfinite(y)) else 1.0
                np.testing.assert_allclose(js, y, rtol=1e-6, atol=1e-9 * scale or 1e-12,
                                           err_msg=what)
                numbers = py["numbers"][ci][o]
                assert_same_numbers(numbers, result["numbers"][ci][o], dt, what)
                words = desc.sentences(numbers, spec["outputs"][o]["unit"],
                                       spec["inputs"][0]["unit"],
                                       (spec["stop"] or {}).get("meaning"))
                if all(same_number(numbers[k], result["numbers"][ci][o][k], 1e-9, 1e-12)
                       for k in numbers if k not in ("poles", "zeros")):
                    assert result["words"][ci][o][0] == words[0], what


@needs_node
def test_js_roots_match_numpy(tmp_path):
    """The companion-matrix QR roots equal numpy's to 1e-9 of the largest,
    for every transfer function of the models at random points."""
    polys = [[1, 1.45e6 + 59.2, 1.45e6 * 59.2, 0], [1, 0, 0], [2, 3], [5.0], [1, 0, 1],
             [1, 2, 5, 0, 0], [0, 0, 1, 3, 2]]
    rng = np.random.default_rng(1)
    for name in ee3002.models():
        model = ee3002.model(name)
        for _, point in parameter_points(model, rng, 3):
            for o in model.outputs:
                for i in model.inputs:
                    g = model.tf(o, i, **point)
                    polys += [g.den[0][0].tolist(), g.num[0][0].tolist()]
    for _ in range(40):
        n = int(rng.integers(1, 9))
        polys.append(rng.normal(size=n + 1).tolist())
    script = ("const {roots} = require(process.argv[2]);\n"
              "const {specs} = JSON.parse(require('fs').readFileSync(process.argv[3], 'utf8'));\n"
              "process.stdout.write(JSON.stringify(specs.map(roots)));\n")
    results = run_node(tmp_path, polys, [], driver=script)
    for poly, js in zip(polys, results):
        assert_same_roots(np.roots(poly), [complex(*r) for r in js], poly)


@needs_node
def test_js_words_and_numbers_match_python(tmp_path):
    values = [0.0, 1e-7, 2e5, 3.2284e-6, 0.0046, 35.833, -2.0, 999.7, 1.45e6, 12345.0, 1000.0,
              -0.012, 0.995, 2.75e-6, 1e-12, 7.3e9, 0.5, 100.0, -59.23, 25100.0, 99999.9]
    units = ["", "F", "N/m", "kg·m²", "s", "rad/s", "V", "kg", "%", "N·m·s/rad", "Ω"]
    cases = [[v, u] for v in values for u in units]
    script = ("const e = require(process.argv[2]);\n"
              "const {specs} = JSON.parse(require('fs').readFileSync(process.argv[3], 'utf8'));\n"
              "process.stdout.write(JSON.stringify(specs.map(([v, u]) => [e.engineering(v, u),"
              " e.plain(v), e.niceCeil(Math.abs(v) || 1)])));\n")
    for (v, u), (eng, plain, nice) in zip(cases, run_node(tmp_path, cases, [], driver=script)):
        assert eng == desc.engineering(v, u), (v, u)
        assert plain == desc.plain(v), v
        assert nice == desc.nice_ceil(abs(v) or 1), v


def test_spec_sliders_follow_the_model():
    for name in ee3002.models():
        model = ee3002.model(name)
        spec = explorer_spec(model)
        json.dumps(spec, allow_nan=False)
        params = [s for s in spec["sliders"] if s["kind"] == "parameter"]
        steps = [s for s in spec["sliders"] if s["kind"] == "step"]
        assert [s["name"] for s in params] == list(model.parameters)
        assert [s["name"] for s in steps] == list(model.inputs)
        for s, p in zip(params, model.parameters.values()):
            assert (s["min"], s["max"]) == p.bounds
            assert s["default"] == p.default and s["unit"] == p.unit
            low, high = p.bounds
            expected = ("log" if low > 0 and high / low >= 20 else
                        "log0" if low == 0 and p.default > 0 and high / p.default >= 50 else
                        "linear")
            assert s["scale"] == expected, (name, p.name)
        assert steps[0]["default"] == model.step_amplitude
        assert (steps[0]["min"], steps[0]["max"]) == model.step_bounds
        assert all(s["default"] == 0 and s["min"] < 0 < s["max"] for s in steps[1:])
        assert spec["t_final"] is None and spec["model_t_final"] == model.t_final
        assert spec["n_points"] == 1001
        allowed = [n for n, p in model.parameters.items() if p.allow_zero]
        assert spec["linear"]["allow_zero"] == allowed
        assert len(spec["linear"]["select"]) == 2 ** len(allowed)
        assert len(spec["tf"]["code"]) == 2 ** len(allowed)
        assert spec["nonlinear"] is None


@needs_node
def test_js_slider_positions_match_python(tmp_path):
    """Each of the 1001 positions gives the same value in JS and python, and
    the default of a "log0" slider (La = 2.75 µH in 0 to 1 H) is reachable."""
    sliders = [s for name in ee3002.models() for s in explorer_spec(ee3002.model(name))["sliders"]]
    assert {s["scale"] for s in sliders} == {"linear", "log", "log0"}
    script = ("const e = require(process.argv[2]);\n"
              "const {specs} = JSON.parse(require('fs').readFileSync(process.argv[3], 'utf8'));\n"
              "process.stdout.write(JSON.stringify(specs.map(s => Array.from({length: 1001},"
              " (_, k) => e.toValue(s, k)).concat([e.toPosition(s, s.default)]))));\n")
    for slider, js in zip(sliders, run_node(tmp_path, sliders, [], driver=script)):
        python = desc.slider_positions(slider)
        np.testing.assert_allclose(js[:-1], python, rtol=1e-13, atol=0)
        nearest = python[js[-1]]
        assert abs(nearest - slider["default"]) <= 0.02 * abs(slider["default"]), slider["name"]


def test_spec_labels_and_variants():
    car = explorer_spec(ee3002.model("quarter_car"))
    html_names = {s["name"]: s["html"] for s in car["sliders"]}
    assert html_names["m1"] == "m<sub>1</sub>" and html_names["ks"] == "k<sub>s</sub>"
    gear = explorer_spec(ee3002.model("gear_motor"))
    assert gear["outputs"][0]["html"] == "θ<sub>L</sub>" and gear["tie"] == ["Kt", "Ke"]
    motor = explorer_spec(ee3002.model("dc_motor"), t_final=0.2, amplitude=2.0,
                          outputs=("omega", "ia"))
    select, variants = motor["linear"]["select"], motor["linear"]["variants"]
    assert variants[select[""]]["n_states"] == 3 and variants[select["La"]]["n_states"] == 2
    assert select["b"] == select[""] and select["b,La"] == select["La"]
    assert motor["t_final"] == 0.2 and motor["sliders"][-1]["default"] == 2.0
    assert motor["plots"] == [["omega"], ["ia"]]
    disk = explorer_spec(ee3002.model("disk_drive"))
    assert disk["plots"] == [["theta2", "theta1"]] and disk["outputs"][0]["name"] == "theta2"
    assert explorer_spec(ee3002.model("opamp_summer"))["rails"] == {"vo": [-15.0, 15.0]}
    pendulum = explorer_spec(ee3002.model("pendulum"), curves={"linear": {},
                                                              "nonlinear": {"linear": False}})
    assert [c["linear"] for c in pendulum["curves"]] == [True, False]
    assert "Math.sin" in pendulum["nonlinear"]["rhs"]
    # a linear model ignores linear=False
    assert explorer_spec(ee3002.model("satellite"),
                         curves={"a": {"linear": False}})["curves"][0]["linear"]


@pytest.mark.parametrize("kwargs", [
    {"curves": {"a": {"nope": 1.0}}},
    {"curves": {"a": {"La": -1.0}}},
    {"output": "nope"},
    {"t_final": 0.0},
    {"amplitude": float("nan")},
    {"views": ["step", "nope"]},
    {"steps": {"nope": 1.0}},
    {"outputs": ("omega", "omega")},
])
def test_spec_rejects_bad_arguments(kwargs):
    with pytest.raises(ValueError):
        explorer_spec(ee3002.model("dc_motor"), **kwargs)


def test_html_fragment_is_self_contained():
    spec = explorer_spec(ee3002.model("cruise_control"))
    first, second = explorer_html(spec), explorer_html(spec)
    ids = [re.search(r'<div id="([^"]+)" class="ee3002-explorer"', h).group(1)
           for h in (first, second)]
    assert ids[0] != ids[1]
    data = re.search(r'<script type="application/json" id="[^"]+-spec">(.*?)</script>',
                     first, re.S).group(1)
    assert json.loads(data) == spec
    assert first.count("</script>") == 3 and "if (!window.ee3002Explorer)" in first
    assert runtime_source() in first
    assert not re.search(r"https?://(?!www\.w3\.org/2000/svg)", first)


def test_runtime_is_small_and_offline():
    source = runtime_source()
    assert len(source.encode("utf-8")) < 50_000
    for word in ("fetch(", "XMLHttpRequest", "import(", "@import", "url(", "WebSocket"):
        assert word not in source



@needs_node
def test_js_expm_matches_scipy_on_stiff_systems(tmp_path):
    from scipy.linalg import expm

    matrices = []
    for name, params in [("dc_motor", {}), ("dc_motor", {"Jm": 1e-7, "Kt": 0.2, "Ke": 0.2,
                                                         "Ra": 0.1, "La": 1e-4}),
                         ("gear_motor", {}), ("quarter_car", {"b": 0.0}),
                         ("disk_drive", {"I2": 1e-7, "k": 5000.0}),
                         ("bridged_tee", {"R1": 100.0, "R2": 100.0, "C1": 1e-9, "C2": 1e-9})]:
        model = ee3002.model(name)
        a, b, _, _, _ = model.ss_matrices(**params)
        n, dt = a.shape[0], model.t_final / 1000
        m = np.zeros((n + 1, n + 1))
        m[:n, :n], m[:n, n] = a * dt, b[:, 0] * dt
        matrices.append(m)
    driver = tmp_path / "expm.js"
    driver.write_text(
        "const {expm} = require(process.argv[2]);\n"
        "const ms = JSON.parse(require('fs').readFileSync(process.argv[3], 'utf8'));\n"
        "process.stdout.write(JSON.stringify(ms.map(m => Array.from(expm(m.flat(), m.length)))));\n",
        encoding="utf-8")
    data = tmp_path / "matrices.json"
    data.write_text(json.dumps([m.tolist() for m in matrices]), encoding="utf-8")
    done = subprocess.run([NODE, str(driver), str(RUNTIME), str(data)], capture_output=True,
                          text=True, check=True, timeout=60)
    for m, flat in zip(matrices, json.loads(done.stdout)):
        expected = expm(m)
        js = np.reshape(flat, m.shape)
        np.testing.assert_allclose(js, expected, rtol=1e-9, atol=1e-15 * np.max(np.abs(expected)))



@contextlib.contextmanager
def browser_page(tmp_path, specs, width=1000):
    """A Playwright page (Debian's Chromium) showing the explorers of
    `specs`; page errors are collected in ``page.errors``."""
    sync_api = pytest.importorskip("playwright.sync_api")
    if CHROMIUM is None:
        pytest.skip("chromium is not installed")
    page_file = tmp_path / "explorers.html"
    page_file.write_text('<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>'
                         + "".join(explorer_html(s) for s in specs) + "</body></html>",
                         encoding="utf-8")
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=[
            "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
            "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage"])
        try:
            page = browser.new_page(viewport={"width": width, "height": 800})
            page.errors = []
            page.on("pageerror", lambda exc: page.errors.append(str(exc)))
            page.goto(page_file.as_uri())
            yield page
        finally:
            browser.close()



#: After random slider moves: every explorer's data-* contract, every
#: curve point drawn inside its frame (a curve is never hidden by it), and the
#: data-key values equal to a fresh evaluate() of the page's own values.
CONTRACT_PROBE = r"""
({moves}) => {
  const E = window.ee3002Explorer, problems = [];
  let seed = 12345;
  const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  document.querySelectorAll("div.ee3002-explorer").forEach((el, e) => {
    const spec = JSON.parse(document.getElementById(el.id + "-spec").textContent);
    if (el.dataset.explorer !== spec.model || el.dataset.output !== spec.outputs[0].name)
      problems.push(`explorer ${e}: data-explorer/data-output`);
    const inputs = Array.from(el.querySelectorAll("input[type=range]"));
    if (inputs.map(i => i.dataset.parameter).join() !== spec.sliders.map(s => s.name).join())
      problems.push(`explorer ${e}: data-parameter ${inputs.map(i => i.dataset.parameter)}`);
    for (let move = 0; move <= moves; move++) {
      if (move > 0) {
        const input = inputs.filter(i => !i.hidden)[move % inputs.filter(i => !i.hidden).length];
        input.value = String(Math.round(random() * 1000));
        input.dispatchEvent(new Event("input", {bubbles: true}));
      }
      const values = {};
      for (const i of inputs) values[i.dataset.parameter] = Number(i.dataset.value);
      const tie = el.querySelector("input[data-tie]");
      values.tied = tie ? tie.checked : true;
      const r = E.evaluate(spec, values);
      const first = el.querySelector("[data-key]");
      if (!first || first.dataset.key !== "behaviour") problems.push(`explorer ${e}: first data-key`);
      for (const d of el.querySelectorAll("[data-key]")) {
        const ci = spec.curves.findIndex(c => c.label === d.dataset.curve);
        const oi = spec.outputs.findIndex(o => o.name === d.dataset.output);
        let v = r.numbers[ci][oi][d.dataset.key];
        v = v === null ? "" : Array.isArray(v) ? JSON.stringify(v) : String(v);
        if (d.dataset.value !== v) problems.push(`explorer ${e} move ${move}: ${d.dataset.key} ${d.dataset.value} != ${v}`);
      }
      el.querySelectorAll("canvas").forEach(canvas => {
        const plot = canvas.eePlot;
        for (const xy of plot.curves) {
          if (!xy) { problems.push(`explorer ${e} move ${move}: a curve was not drawn`); continue; }
          const [xs, ys] = xy;
          const inside = plot.boxes.some(b => xs.every((x, k) => x >= b.x0 - 1e-9 && x <= b.x1 + 1e-9
            && ys[k] >= b.y1 - 1e-9 && ys[k] <= b.y0 + 1e-9));
          if (!inside) problems.push(`explorer ${e} move ${move}: a curve leaves its frame`);
        }
      });
    }
    el.querySelector("button").click();
  });
  return problems;
}
"""


def test_page_contract_and_curves_inside_frames(tmp_path):
    specs = [explorer_spec(ee3002.model("pendulum"),
                           curves={"linear": {}, "nonlinear": {"linear": False}}),
             explorer_spec(ee3002.model("dc_motor"), curves={"La": {}, "La = 0": {"La": 0.0}},
                           outputs=("omega", "ia"), views=desc.VIEWS),
             explorer_spec(ee3002.model("satellite")),
             explorer_spec(ee3002.model("opamp_summer"), steps={"v2": 1.0}),
             explorer_spec(ee3002.model("bridged_tee"), views=desc.VIEWS)]
    with browser_page(tmp_path, specs) as page:
        problems = page.evaluate(CONTRACT_PROBE, {"moves": 30})
        assert page.errors == []
    assert problems == []


def test_explorer_box_is_contained_and_as_tall_as_its_content(tmp_path):
    """The explorer lays out inside a size-contained box (a relayout
    boundary) whose height a ResizeObserver keeps equal to the content's."""
    spec = explorer_spec(ee3002.model("pendulum"), curves={"linear": {}, "nonlinear": {"linear": False}})
    state = """async () => {
      await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
      const box = document.querySelector(".ee-box"), body = box.firstElementChild;
      return {contain: getComputedStyle(box).contain, box: box.getBoundingClientRect().height,
              body: body.getBoundingClientRect().height};
    }"""
    with browser_page(tmp_path, [spec], width=1000) as page:
        wide = page.evaluate(state)
        assert "size" in wide["contain"] and "layout" in wide["contain"]
        assert wide["box"] == wide["body"] > 300
        page.set_viewport_size({"width": 360, "height": 800})
        narrow = page.evaluate(state)
        assert narrow["box"] == narrow["body"] != wide["body"]
        page.evaluate("""() => { const s = document.querySelector("input[type=range]");
                                 s.value = "0"; s.dispatchEvent(new Event("input")); }""")
        moved = page.evaluate(state)
        assert moved["box"] == moved["body"]
        page.emulate_media(media="print")  # no fixed height on paper
        assert page.evaluate(state)["contain"] == "none"
        assert page.errors == []


#: Each plot canvas: its width on screen, its backing store's and its
#: drawing units' (after two frames, so that the ResizeObservers have run).
CANVAS_SIZES = """async () => {
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  return Array.from(document.querySelectorAll("canvas")).map(c => ({
    shown: c.getBoundingClientRect().width, backing: c.width, units: Number(c.dataset.width)}));
}"""


def test_canvases_follow_their_size_and_print_at_three_times(tmp_path):
    """A plot's backing store is its width on screen (device pixels; never
    under its drawing units), three times that while the page prints, and
    follows a resize, drawn again each time; on a screen of two device
    pixels a CSS pixel it is twice as large."""
    spec = explorer_spec(ee3002.model("bridged_tee"), views=desc.VIEWS)

    def expected(sizes, factor):
        return [round(max(c["units"], c["shown"] * factor)) for c in sizes]

    pixels = "() => Array.from(document.querySelectorAll('canvas')).map(c => c.toDataURL())"
    with browser_page(tmp_path, [spec], width=1000) as page:
        screen = page.evaluate(CANVAS_SIZES)
        assert len(screen) == 3   # step response, pole-zero map, Bode
        assert [c["backing"] for c in screen] == pytest.approx(expected(screen, 1), abs=1)
        drawn = page.evaluate(pixels)
        page.evaluate("() => window.dispatchEvent(new Event('beforeprint'))")
        printed = page.evaluate(CANVAS_SIZES)
        assert [c["backing"] for c in printed] == pytest.approx(expected(screen, 3), abs=1)
        page.evaluate("() => window.dispatchEvent(new Event('afterprint'))")
        assert page.evaluate(CANVAS_SIZES) == screen and page.evaluate(pixels) == drawn
        page.set_viewport_size({"width": 920, "height": 800})   # under 15 %: no rebuild
        resized = page.evaluate(CANVAS_SIZES)
        assert [c["shown"] for c in resized] != [c["shown"] for c in screen]
        assert [c["backing"] for c in resized] == pytest.approx(expected(resized, 1), abs=1)
        assert page.errors == []
        # a screen of two device pixels a CSS pixel: twice the backing store
        sharp = page.context.browser.new_page(viewport={"width": 920, "height": 800},
                                              device_scale_factor=2)
        sharp.goto(page.url)
        double = sharp.evaluate(CANVAS_SIZES)
        assert [c["shown"] for c in double] == [c["shown"] for c in resized]
        assert [c["backing"] for c in double] == pytest.approx(expected(double, 2), abs=1)


def test_spec_nonlinear_code_computes_state_free_parts_once():
    import sympy as sp

    from ee3002.web.spec import _split_constants

    x, v = sp.symbols("x v")
    a, b, k, u = sp.symbols("a b k u", positive=True)
    exprs = [v, u / (a * b**2) - k * sp.sin(x) / b + a * v**2 * sp.cos(k * x + u)]
    rhs, constants = _split_constants(exprs, (x, v))
    assert all(not c.free_symbols & {x, v} for c in constants.values())
    assert [sp.simplify(r.xreplace(constants) - e) for r, e in zip(rhs, exprs)] == [0, 0]
    # lone symbols and numbers stay as they are
    assert set(constants.values()) == {u / (a * b**2), -k / b}
    nonlinear = explorer_spec(ee3002.model("pendulum"),
                              curves={"nonlinear": {"linear": False}})["nonlinear"]
    assert "Math.sin(x[0])" in nonlinear["rhs"] and "p[" not in nonlinear["rhs"]
    assert "Math.pow" not in nonlinear["rhs"] and "out[o + 1] = " in nonlinear["rhs"]


@needs_node
def test_js_nonlinear_pendulum_is_close_to_python(tmp_path):
    """The page's DOP853 integration agrees with python's far inside the
    1e-6 of the general test, swinging and going over the top (both stop two
    turns in, at the same sample)."""
    model = ee3002.model("pendulum")
    spec = explorer_spec(model, curves={"nonlinear": {"linear": False}}, t_final=model.t_final)
    points = [({}, 1.0), ({}, 15.0), ({"m": 0.5, "l": 0.3, "g": 20.0}, 2.0),
              ({"m": 2.0, "l": 2.0, "g": 1.5}, 20.0)]
    cases = []
    for params, amplitude in points:
        resp = model.step(amplitude=amplitude, linear=False, stop=model.explorer_stop, **params)
        cases.append({"spec": 0, "values": {**params, "Tc": amplitude},
                      "y": np.asarray(resp.outputs).tolist()})
    sent = [{k: c[k] for k in ("spec", "values")} for c in cases]
    for case, result in zip(cases, run_node(tmp_path, [spec], sent)):
        py = np.asarray(case["y"], dtype=float)  # NaN after the stop (over the top)
        js = np.array([np.nan if v is None else v for v in result["y"][0][0]])
        np.testing.assert_array_equal(np.isnan(js), np.isnan(py), err_msg=str(case["values"]))
        # python's odeint (LSODA) near zero is good to ~1e-11 of the swing
        np.testing.assert_allclose(js, py, rtol=1e-8, atol=1e-10 * np.nanmax(np.abs(py)),
                                   err_msg=str(case["values"]))


def test_spec_carries_pythons_integrator_tableau():
    """The page steps with the coefficients python's integrator uses."""
    from scipy.integrate import DOP853

    tableau = explorer_spec(ee3002.model("pendulum"),
                            curves={"nonlinear": {"linear": False}})["nonlinear"]["tableau"]
    assert [len(row) for row in tableau["a"]] == list(range(1, 13))
    for s, row in enumerate(tableau["a"][:-1], start=1):
        assert row == DOP853.A[s, :s].tolist()
    assert tableau["a"][-1] == DOP853.B.tolist()
    assert tableau["e5"] == DOP853.E5[:12].tolist() and DOP853.E5[12] == 0
    assert tableau["e3"] == DOP853.E3[:12].tolist() and DOP853.E3[12] == 0
