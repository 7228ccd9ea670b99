/* ee3002 in-page step-response explorer: a dependency-free runtime (ES2017).
 *
 * A spec (made by python's ee3002.web.explorer_spec) carries the sliders and
 * the model's numerics as JavaScript source printed by sympy.  This file
 * evaluates it: linear curves exactly, by the matrix exponential of
 * [[A, B], [0, 0]] dt (Pade 13, scaling and squaring, as scipy's expm);
 * nonlinear curves by an adaptive Dormand-Prince 8(5,3) integrator (as
 * python's); key numbers by a port of ee3002.metrics.step_metrics.  mount()
 * builds the sliders, an SVG plot and a text alternative.  No network, no
 * fonts, no libraries.
 */
(function () {
  "use strict";

  // ------------------------------------------------------------ linear algebra
  // Square matrices are row-major Float64Arrays of n * n numbers.
  function matmul(a, b, n) {
    const c = new Float64Array(n * n);
    for (let i = 0; i < n; i++) {
      for (let k = 0; k < n; k++) {
        const aik = a[i * n + k];
        if (aik === 0) continue;
        for (let j = 0; j < n; j++) c[i * n + j] += aik * b[k * n + j];
      }
    }
    return c;
  }

  function combine(terms, n, identity) {
    // sum of coefficient * matrix, plus identity * I
    const c = new Float64Array(n * n);
    for (const [coef, m] of terms) for (let i = 0; i < n * n; i++) c[i] += coef * m[i];
    for (let i = 0; i < n; i++) c[i * n + i] += identity;
    return c;
  }

  function solve(a, b, n) {
    // a X = b by LU with partial pivoting; a and b are overwritten.
    for (let k = 0; k < n; k++) {
      let piv = k;
      for (let i = k + 1; i < n; i++) if (Math.abs(a[i * n + k]) > Math.abs(a[piv * n + k])) piv = i;
      if (piv !== k) {
        for (let j = 0; j < n; j++) {
          let t = a[k * n + j]; a[k * n + j] = a[piv * n + j]; a[piv * n + j] = t;
          t = b[k * n + j]; b[k * n + j] = b[piv * n + j]; b[piv * n + j] = t;
        }
      }
      const d = a[k * n + k];
      for (let i = k + 1; i < n; i++) {
        const f = a[i * n + k] / d;
        if (f === 0) continue;
        for (let j = k; j < n; j++) a[i * n + j] -= f * a[k * n + j];
        for (let j = 0; j < n; j++) b[i * n + j] -= f * b[k * n + j];
      }
    }
    for (let k = n - 1; k >= 0; k--) {
      const d = a[k * n + k];
      for (let j = 0; j < n; j++) {
        let s = b[k * n + j];
        for (let i = k + 1; i < n; i++) s -= a[k * n + i] * b[i * n + j];
        b[k * n + j] = s / d;
      }
    }
    return b;
  }

  const PADE13 = [64764752532480000, 32382376266240000, 7771770303897600, 1187353796428800,
    129060195264000, 10559470521600, 670442572800, 33522128640, 1323241920, 40840800, 960960,
    16380, 182, 1];
  const THETA13 = 5.371920351148152;

  function balance(a, n) {
    // Diagonal similarity by powers of 2 (Parlett-Reinsch, as LAPACK's
    // dgebal) so that badly scaled states (rad next to rad/s at 1e5 rad/s)
    // need fewer squarings; a is overwritten by D^-1 a D, D is returned.
    const d = new Float64Array(n).fill(1);
    for (let done = false; !done;) {
      done = true;
      for (let i = 0; i < n; i++) {
        let c = 0, r = 0;
        for (let j = 0; j < n; j++) {
          if (j !== i) { c += Math.abs(a[j * n + i]); r += Math.abs(a[i * n + j]); }
        }
        if (c === 0 || r === 0) continue;
        const total = c + r;
        let f = 1;
        while (c < r / 2) { f *= 2; c *= 4; }
        while (c >= r * 2) { f /= 2; c /= 4; }
        if ((c + r) / f < 0.95 * total) {
          done = false;
          d[i] *= f;
          for (let j = 0; j < n; j++) { a[i * n + j] /= f; a[j * n + i] *= f; }
        }
      }
    }
    return d;
  }

  /** exp(a) of an n x n row-major matrix: balancing, then Pade 13 with
   * scaling and squaring (Higham 2005). */
  function expm(a, n) {
    a = Float64Array.from(a);
    const d = balance(a, n);
    let norm = 0;
    for (let j = 0; j < n; j++) {
      let s = 0;
      for (let i = 0; i < n; i++) s += Math.abs(a[i * n + j]);
      norm = Math.max(norm, s);
    }
    const squarings = norm > THETA13 ? Math.ceil(Math.log2(norm / THETA13)) : 0;
    const scale = Math.pow(2, -squarings);
    const b = PADE13;
    const A = a.map(v => v * scale);
    const A2 = matmul(A, A, n), A4 = matmul(A2, A2, n), A6 = matmul(A4, A2, n);
    const u1 = matmul(A6, combine([[b[13], A6], [b[11], A4], [b[9], A2]], n, 0), n);
    const U = matmul(A, combine([[1, u1], [b[7], A6], [b[5], A4], [b[3], A2]], n, b[1]), n);
    const v1 = matmul(A6, combine([[b[12], A6], [b[10], A4], [b[8], A2]], n, 0), n);
    const V = combine([[1, v1], [b[6], A6], [b[4], A4], [b[2], A2]], n, b[0]);
    let X = solve(combine([[1, V], [-1, U]], n, 0), combine([[1, V], [1, U]], n, 0), n);
    for (let k = 0; k < squarings; k++) X = matmul(X, X, n);
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) X[i * n + j] *= d[i] / d[j];
    return X;
  }

  // ---------------------------------------------------------------- responses
  function timeGrid(tFinal, count) {
    // numpy.linspace(0, tFinal, count), bit for bit
    const step = tFinal / (count - 1), t = new Float64Array(count);
    for (let k = 0; k < count; k++) t[k] = k * step;
    t[count - 1] = tFinal;
    return t;
  }

  function linearResponse(abcd, u, dt, count) {
    const [A, B, C, D] = abcd, n = B.length, y = new Float64Array(count);
    if (n === 0) return y.fill(D * u);
    const m = n + 1, M = new Float64Array(m * m);
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) M[i * m + j] = A[i][j] * dt;
      M[i * m + n] = B[i] * dt;
    }
    const E = expm(M, m);
    let x = new Float64Array(n), next = new Float64Array(n);
    const du = D * u;
    y[0] = du;
    for (let k = 1; k < count; k++) {
      let out = du;
      for (let i = 0; i < n; i++) {
        let s = E[i * m + n] * u;
        for (let j = 0; j < n; j++) s += E[i * m + j] * x[j];
        next[i] = s;
        out += C[i] * s;
      }
      [x, next] = [next, x];
      y[k] = out;
    }
    return y;
  }

  // Dormand-Prince 8(5,3) (Hairer, Norsett and Wanner, Solving Ordinary
  // Differential Equations I, II.10).  Its tableau comes with the spec
  // (spec.nonlinear.tableau), python's own (ee3002.integrate, scipy's
  // DOP853): a[s - 1] combines the stages before stage s, its last row is
  // the 8th-order solution; e5 and e3 give the 5th- and 3rd-order error
  // estimates.
  // Far below what the plot shows (1e-4) and than agreement with python
  // needs (1e-6; python's tolerances: rtol 1e-11, atol 1e-14).
  const RTOL = 1e-9, ATOL = 1e-12;

  /** Source of one DOP853 step attempt for n states: the tableau's non-zero
   * coefficients written out as literals (twice as fast as loops over it).
   * k holds 13 stages of n derivatives, k[0..n) = rhs(x) on entry; the
   * function writes the stages and the new state xn and returns the error
   * norm (scipy's: the 5th-order estimate damped by the 3rd-order one). */
  function stepSource(n, tableau) {
    const sum = (coefs, m) => coefs.map((a, j) => (a ? `${a} * k[${j * n + m}]` : ""))
      .filter(Boolean).join(" + ");
    let src = "";
    tableau.a.forEach((row, i) => {
      const s = i + 1, into = s < 12 ? "stage" : "xn";
      for (let m = 0; m < n; m++) src += `${into}[${m}] = x[${m}] + h * (${sum(row, m)});\n`;
      src += `rhs(${into}, c, k, ${s * n});\n`;  // stage 12 is rhs(xn), the next step's first
    });
    src += "let e5 = 0, e3 = 0, scale, d5, d3;\n";
    for (let m = 0; m < n; m++) {
      src += `scale = ${ATOL} + ${RTOL} * Math.max(Math.abs(x[${m}]), Math.abs(xn[${m}]));\n` +
        `d5 = (${sum(tableau.e5, m)}) / scale;\nd3 = (${sum(tableau.e3, m)}) / scale;\n` +
        "e5 += d5 * d5;\ne3 += d3 * d3;\n";
    }
    return src + `return e5 === 0 && e3 === 0 ? 0 : h * e5 / Math.sqrt((e5 + 0.01 * e3) * ${n});`;
  }

  /** Integrate the autonomous x' = rhs(x, c) from x0 through the sample
   * times, calling sample(k, x) at each; adaptive DOP853 with every step
   * ending on a sample (as python's, so samples are never interpolated).
   * False if the step size collapsed or the step budget ran out. */
  function integrate(code, c, x0, times, sample) {
    const n = x0.length, k = new Float64Array(13 * n), stage = new Float64Array(n);
    let x = Float64Array.from(x0), xn = new Float64Array(n);
    let t = times[0], h = (times[1] - times[0]) / 4, budget = 1e6;
    code.rhs(x, c, k, 0);
    sample(0, x);
    for (let i = 1; i < times.length; i++) {
      const ti = times[i];
      while (t < ti) {
        const last = t + h >= ti, hs = last ? ti - t : h;
        const err = code.step(code.rhs, c, x, xn, stage, k, hs);
        // err^(-1/8) by square roots: Math.pow took a sixth of the time
        const factor = 0.9 / Math.sqrt(Math.sqrt(Math.sqrt(err)));
        if (--budget < 0) return false;
        if (!(err <= 1)) {  // rejected (or NaN): shrink and retry
          h = hs * (Number.isFinite(err) ? Math.max(0.2, factor) : 0.2);
          if (!(h > 1e-14 * Math.max(Math.abs(t), Math.abs(ti)))) return false;
          continue;
        }
        const grow = err === 0 ? 10 : Math.min(10, factor);
        const old = x;
        x = xn;
        xn = old;
        for (let j = 0; j < n; j++) k[j] = k[12 * n + j];
        t = last ? ti : t + hs;
        h = last ? Math.max(h, hs * grow) : hs * grow;
      }
      sample(i, x);
    }
    return true;
  }

  const compiled = new WeakMap();

  function compile(spec) {
    let c = compiled.get(spec);
    if (!c) {
      /* eslint-disable no-new-func */
      const nl = spec.nonlinear;
      c = {
        linear: spec.linear.variants.map(v => new Function("p", v.code)),
        constants: nl && new Function("u", "p", nl.constants),
        rhs: nl && new Function("x", "c", "out", "o", nl.rhs),
        // one per spec, so that its calls of rhs stay monomorphic (inlined)
        step: nl && new Function("rhs", "c", "x", "xn", "stage", "k", "h", stepSource(nl.n_states, nl.tableau)),
        output: nl && new Function("x", "u", "p", nl.output),
        initial: nl && new Function("p", nl.initial),
        time: timeGrid(spec.t_final, spec.n_points),
      };
      compiled.set(spec, c);
    }
    return c;
  }

  /** Step response of one curve of a spec.
   * params: {name: value} (defaults fill the rest, the curve's overrides
   * win); amplitude in the input's unit (default: the spec's).  Returns
   * {time [s], y [output unit]} as Float64Arrays. */
  function stepResponse(spec, params, amplitude, curveIndex) {
    return {time: compile(spec).time.slice(), y: response(spec, params, amplitude, curveIndex)};
  }

  function response(spec, params, amplitude, curveIndex) {
    const code = compile(spec), curve = spec.curves[curveIndex || 0];
    const p = {};
    for (const s of spec.parameters) p[s.name] = s.default;
    Object.assign(p, params || {}, curve.overrides);
    const u = amplitude == null ? spec.amplitude.default : Number(amplitude);
    const time = code.time, count = time.length;
    if (curve.linear) {
      const key = spec.linear.allow_zero.filter(name => p[name] === 0).join(",");
      const abcd = code.linear[spec.linear.select[key]](p);
      return linearResponse(abcd, u, spec.t_final / (count - 1), count);
    }
    const [x0, u0] = code.initial(p), inputs = u0.slice(), y = new Float64Array(count);
    inputs[spec.nonlinear.input_index] += u;
    const ok = integrate(code, code.constants(inputs, p), x0, time,
      (k, x) => { y[k] = code.output(x, inputs, p); });
    if (!ok) y.fill(NaN);
    return y;
  }

  // ------------------------------------------------------------------ metrics
  const SETTLING_BAND = 0.02, RISE_LIMITS = [0.1, 0.9];

  /** Port of ee3002.metrics.step_metrics: same keys, same definitions. */
  function metrics(time, y) {
    const len = y.length, yf = y[len - 1], change = yf;
    let kPeak = 0, best = -Infinity, finite = true;
    for (let i = 0; i < len; i++) {
      const a = Math.abs(y[i]);
      if (!Number.isFinite(y[i])) finite = false;
      if (Number.isNaN(a)) { if (best === best) { kPeak = i; best = NaN; } } else if (a > best) { kPeak = i; best = a; }
    }
    const result = {final: yf, peak: y[kPeak], settled: false,
      rise_time: null, settling_time: null, overshoot: null};
    if (change === 0 || !finite) return result;
    const band = SETTLING_BAND * Math.abs(change);
    for (let i = len - Math.max(2, Math.floor(len / 10)); i < len; i++) {
      if (Math.abs(y[i] - yf) > band) return result;
    }
    // One pass over the fractions y / change, as python's: the first
    // crossings of the rise limits, their maximum, the last sample outside
    // the band.
    let low = -1, high = -1, top = -Infinity, lastOut = -1;
    for (let i = 0; i < len; i++) {
      const f = y[i] / change;
      if (low < 0 && f >= RISE_LIMITS[0]) low = i;
      if (high < 0 && f >= RISE_LIMITS[1]) high = i;
      if (f > top) top = f;
      if (Math.abs(y[i] - yf) > band) lastOut = i;
    }
    const kSettle = lastOut < 0 ? 0 : Math.min(lastOut + 1, len - 1);
    result.settled = true;
    // never crossed: index 0, as numpy.argmax of an all-false array
    result.rise_time = time[Math.max(high, 0)] - time[Math.max(low, 0)];
    result.settling_time = time[kSettle] - time[0];
    result.overshoot = Math.max(0, top - 1) * 100;
    return result;
  }

  // ----------------------------------------------------------------------- UI
  const SVG = "http://www.w3.org/2000/svg", W = 560, H = 330;
  const BOX = {left: 64, right: 16, top: 30, bottom: 46};
  const STEPS = 1000;  // slider positions
  const CSS = `
.ee3002-explorer{--ee-accent:#1f6fb4;--ee-c0:#1f77b4;--ee-c1:#d95f02;--ee-c2:#2ca02c;--ee-c3:#9467bd;
 max-width:46rem;margin:1em 0;padding:.75em 1em;border:1px solid rgba(127,127,127,.45);border-radius:.4em}
html[data-theme=dark] .ee3002-explorer{--ee-accent:#6cb4f0;--ee-c0:#5fb0ec;--ee-c1:#f28e2b;--ee-c2:#59c259;--ee-c3:#b89ae0;
 color-scheme:dark;background:var(--pst-color-on-background,#1e1e1e);color:var(--pst-color-text-base,#ced6dd)}
.ee3002-explorer .ee-title{font-weight:600;margin:0 0 .5em}
.ee3002-explorer .ee-controls{display:grid;grid-template-columns:max-content minmax(8em,1fr) minmax(8em,max-content);gap:.2em .8em;align-items:center}
.ee3002-explorer label{white-space:nowrap}
.ee3002-explorer input[type=range]{width:100%;margin:0;accent-color:var(--ee-accent)}
.ee3002-explorer input:focus-visible,.ee3002-explorer button:focus-visible{outline:2px solid var(--ee-accent);outline-offset:2px}
.ee3002-explorer output{font-variant-numeric:tabular-nums;white-space:nowrap}
.ee3002-explorer button{font:inherit;margin:.5em 0 0;padding:.15em .9em;color:inherit;background:transparent;border:1px solid currentColor;border-radius:.3em;cursor:pointer}
.ee3002-explorer svg{display:block;width:100%;height:auto;margin-top:.5em}
.ee3002-explorer svg text{fill:currentColor;font-size:13px}
.ee3002-explorer .ee-axis{stroke:currentColor;fill:none}
.ee3002-explorer .ee-grid{stroke:currentColor;stroke-opacity:.15;stroke-linecap:butt}
.ee3002-explorer .ee-curve{fill:none;stroke-width:2;stroke-linejoin:round}
.ee3002-explorer .ee-c0{stroke:var(--ee-c0)}.ee3002-explorer .ee-c1{stroke:var(--ee-c1);stroke-dasharray:8 4}
.ee3002-explorer .ee-c2{stroke:var(--ee-c2);stroke-dasharray:2 3}.ee3002-explorer .ee-c3{stroke:var(--ee-c3);stroke-dasharray:9 3 2 3}
.ee3002-explorer .ee-metrics{margin:.5em 0 0;padding-left:1.2em}
.ee3002-explorer .ee-box{margin:0;padding:0;border:0}.ee3002-explorer .ee-body{display:flow-root}
.ee3002-explorer .ee-sized{contain:size layout}
@media print{.ee3002-explorer .ee-box{contain:none;height:auto!important}}`;

  function fmt(v) {
    if (v === 0) return "0";
    if (!Number.isFinite(v)) return String(v);
    const a = Math.abs(v);
    if (a >= 1e-3 && a < 1e5) return String(Number(v.toPrecision(3)));
    return v.toExponential(2).replace(/\.?0+e/, "e").replace("e+", "e");
  }

  function niceStep(span) {
    const p = Math.pow(10, Math.floor(Math.log10(span))), f = span / p;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
  }

  function superscript(n) {
    return String(n).replace(/[-0-9]/g, c => "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"["-0123456789".indexOf(c)]);
  }

  function el(doc, tag, attrs, children, ns) {
    const e = ns ? doc.createElementNS(ns, tag) : doc.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    for (const c of children || []) e.append(c);
    return e;
  }

  function symbolNodes(doc, symbol, ns) {
    // [base, subscript] as text plus <sub> (HTML) or a shifted <tspan> (SVG)
    const [base, sub] = symbol;
    if (!sub) return [base];
    if (!ns) return [base, el(doc, "sub", {}, [sub])];
    return [base, el(doc, "tspan", {"baseline-shift": "sub", "font-size": "10px"}, [sub], ns),
      el(doc, "tspan", {"baseline-shift": "0"}, ["\u200b"], ns)];
  }

  // Slider positions 0..STEPS, as ee3002.explorer.slider_positions: "linear",
  // "log" (log10 of the value) or "log0" (0 at position 0, then log10 from
  // min_positive at position 1 to max).
  function toValue(s, pos) {
    if (pos <= 0) return s.min;
    if (pos >= STEPS) return s.max;
    const lg = Math.log10;
    if (s.scale === "log") return Math.pow(10, lg(s.min) + (pos / STEPS) * (lg(s.max) - lg(s.min)));
    if (s.scale === "log0") {
      const g = (pos - 1) / (STEPS - 1);
      return Math.pow(10, lg(s.min_positive) + g * (lg(s.max) - lg(s.min_positive)));
    }
    return s.min + (pos / STEPS) * (s.max - s.min);
  }

  function toPosition(s, v) {
    const lg = Math.log10, clamp = f => Math.min(1, Math.max(0, f));
    if (s.scale === "log") return Math.round(clamp((lg(v) - lg(s.min)) / (lg(s.max) - lg(s.min))) * STEPS);
    if (s.scale === "log0") {
      if (v <= 0) return 0;
      return 1 + Math.round(clamp((lg(v) - lg(s.min_positive)) / (lg(s.max) - lg(s.min_positive))) * (STEPS - 1));
    }
    return Math.round(clamp((v - s.min) / (s.max - s.min)) * STEPS);
  }

  // y coordinates with one decimal as text, by tenths (0 to H): turning
  // fractional numbers into text was most of the cost of a curve's points.
  let tenthsText = null;

  function tenths() {
    if (!tenthsText) tenthsText = Array.from({length: 10 * H + 1}, (_, i) => String(i / 10));
    return tenthsText;
  }

  let mounted = 0;

  /** Build the explorer UI for spec inside element (its content is
   * replaced); returns {update, reset, values}, values() giving
   * {params, amplitude}. */
  function mount(element, spec) {
    const doc = element.ownerDocument;
    if (!doc.getElementById("ee3002-explorer-style")) {
      doc.head.append(el(doc, "style", {id: "ee3002-explorer-style"}, [CSS]));
    }
    const uid = (element.id || "ee3002-explorer") + "-" + (++mounted);
    element.classList.add("ee3002-explorer");
    element.textContent = "";
    // box > body: see the ResizeObserver below.
    const box = el(doc, "div", {class: "ee-box"}), body = el(doc, "div", {class: "ee-body"});
    box.append(body);
    element.append(box);
    const out = spec.output, inp = spec.input, unit = u => (u ? " [" + u + "]" : "");
    body.append(el(doc, "p", {class: "ee-title"},
      [spec.title + ": step response of the " + out.description + " to a step in the " + inp.description]));

    const sliders = spec.parameters.concat([Object.assign({}, spec.amplitude, {amplitude: true})]);
    const values = [], inputs = [], readouts = [], nParams = spec.parameters.length;
    const controls = el(doc, "div", {class: "ee-controls", role: "group", "aria-label": "parameters"});
    sliders.forEach((s, i) => {
      const id = uid + "-" + i;
      const label = el(doc, "label", {for: id, title: s.description},
        (s.amplitude ? ["step "] : []).concat(symbolNodes(doc, s.symbol), [unit(s.unit)]));
      const input = el(doc, "input", {type: "range", id, min: 0, max: STEPS, step: 1,
        "aria-describedby": id + "-out"});
      const readout = doc.createTextNode("");
      input.addEventListener("input", () => {
        values[i] = toValue(s, Number(input.value));
        show(i);
        update();
      });
      inputs.push(input);
      readouts.push(readout);
      controls.append(label, input, el(doc, "output", {id: id + "-out", for: id}, [readout]));
    });
    function show(i) {
      const s = sliders[i], text = fmt(values[i]) + (s.unit ? " " + s.unit : "");
      readouts[i].data = text;
      inputs[i].setAttribute("aria-valuetext", text);
    }
    const resetButton = el(doc, "button", {type: "button"}, ["Reset"]);
    resetButton.addEventListener("click", reset);

    const time = compile(spec).time, tf = spec.t_final;
    const tScale = tf <= 5e-5 ? 1e6 : tf <= 0.05 ? 1e3 : 1;
    const tUnit = {1: "s", 1e3: "ms", 1e6: "µs"}[tScale];
    const svg = el(doc, "svg", {viewBox: `0 0 ${W} ${H}`, role: "img",
      "aria-label": `Plot of ${out.name}${unit(out.unit)} against time t [${tUnit}]; key numbers below`},
      [], SVG);
    const x0 = BOX.left, x1 = W - BOX.right, y0 = H - BOX.bottom, y1 = BOX.top;
    // The time axis, the frame and the labels never change; the y ticks are
    // a pool of line + label pairs, updated in place when the range changes.
    const yGrid = el(doc, "g", {}, [], SVG), frame = el(doc, "g", {}, [], SVG);
    const tStep = niceStep(tf * tScale / 5);
    const tDecimals = Math.max(0, -Math.floor(Math.log10(tStep) + 1e-9));
    for (let v = 0, k = 0; v <= tf * tScale * (1 + 1e-9); v = (++k) * tStep) {
      const x = x0 + v / (tf * tScale) * (x1 - x0);
      frame.append(el(doc, "line", {class: "ee-grid", x1: x, x2: x, y1: y0, y2: y1}, [], SVG),
        el(doc, "text", {x, y: y0 + 16, "text-anchor": "middle"}, [v.toFixed(tDecimals)], SVG));
    }
    const yUnit = doc.createTextNode("");
    frame.append(el(doc, "rect", {class: "ee-axis", x: x0, y: y1, width: x1 - x0, height: y0 - y1}, [], SVG),
      el(doc, "text", {x: (x0 + x1) / 2, y: H - 6, "text-anchor": "middle"}, [`time t [${tUnit}]`], SVG),
      el(doc, "text", {transform: `translate(14 ${(y0 + y1) / 2}) rotate(-90)`, "text-anchor": "middle"},
        symbolNodes(doc, out.symbol, SVG).concat([yUnit]), SVG));
    const legend = el(doc, "g", {}, [], SVG);
    svg.append(yGrid, frame, legend);
    let legendX = BOX.left;
    const lines = spec.curves.map((c, i) => {
      const cls = "ee-curve ee-c" + (i % 4);
      legend.append(el(doc, "line", {class: cls, x1: legendX, x2: legendX + 24, y1: 12, y2: 12}, [], SVG),
        el(doc, "text", {x: legendX + 30, y: 16}, [c.label], SVG));
      legendX += 48 + 7 * c.label.length;
      return el(doc, "polyline", {class: cls}, [], SVG);
    });
    svg.append.apply(svg, lines);
    const text = el(doc, "ul", {class: "ee-metrics", "aria-live": "polite"});
    const items = spec.curves.map(() => {
      const item = doc.createTextNode("");
      text.append(el(doc, "li", {}, [item]));
      return item;
    });
    body.append(controls, resetButton, svg, text);

    // Size containment makes the box a relayout boundary: a slider move then
    // lays out the explorer alone, not the whole page (on a book page that
    // was most of the layout time).  The box's height follows its content
    // through a ResizeObserver, whose callback runs before the frame is
    // painted, so the page never shows a stale height.
    if (typeof ResizeObserver === "function") {
      new ResizeObserver(entries => {
        box.style.height = entries[entries.length - 1].contentRect.height + "px";
        box.classList.add("ee-sized");
      }).observe(body);
    }

    // x text of every sample ("x," with one decimal), as the time grid is fixed
    const sx = (x1 - x0) / tf, xText = Array.from(time, (t, k) =>
      (k ? " " : "") + Math.round((x0 + t * sx) * 10) / 10 + ",");
    const rows = new Float64Array(time.length);  // y of the samples, in tenths
    const drawn = [];  // the points of each curve
    const yTicks = [];  // {line, label, text, y}: a grid line and its label
    let axis = null;  // the y range shown: {lo, hi, step}

    function yAxis(ys) {
      // Keep the range while all the data lie in it and fill at least 40 %
      // of it, so that small moves redraw the curve only.
      let lo = 0, hi = 0;
      for (const y of ys) for (const v of y) if (Number.isFinite(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
      if (axis && lo >= axis.lo && hi <= axis.hi && hi - lo >= 0.4 * (axis.hi - axis.lo)) return axis;
      if (hi - lo === 0) { hi = 1; lo = -1; }
      const step = niceStep((hi - lo) / 5);
      return {lo: Math.floor(lo / step + 1e-9) * step, hi: Math.ceil(hi / step - 1e-9) * step, step};
    }

    // Enough for any range of yAxis (at most 10 ticks).  Unused ticks are
    // emptied, not removed (inserting or removing nodes makes the browser
    // recheck the page's :has() rules; the book theme has some) nor hidden
    // by a presentation attribute (that restyles them): a zero-length line
    // and an empty label at y = 0, the same whatever came before.
    const MAX_TICKS = 11;

    function setTick(k, y, label) {
      let tick = yTicks[k];
      if (!tick) {
        const text = doc.createTextNode("");
        tick = {line: el(doc, "line", {class: "ee-grid", x1: x0, x2: x0, y1: 0, y2: 0}, [], SVG),
          label: el(doc, "text", {x: x0 - 6, y: 0, "text-anchor": "end"}, [text], SVG),
          text, y: 0, shown: false};
        yTicks.push(tick);
        yGrid.append(tick.line, tick.label);
      }
      const shown = label !== "";
      if (tick.shown !== shown) {
        tick.shown = shown;
        tick.line.setAttribute("x2", shown ? x1 : x0);
      }
      if (tick.y !== y) {  // attributes are only written when they change
        tick.y = y;
        tick.line.setAttribute("y1", y);
        tick.line.setAttribute("y2", y);
        tick.label.setAttribute("y", shown ? y + 4 : 0);
      }
      if (tick.text.data !== label) tick.text.data = label;
    }

    function drawYAxis({lo, hi, step}) {
      const big = Math.max(Math.abs(lo), Math.abs(hi));
      const exp = big < 1e-2 || big >= 1e4 ? 3 * Math.floor(Math.log10(big) / 3) : 0;
      const yDecimals = Math.max(0, -Math.floor(Math.log10(step / Math.pow(10, exp)) + 1e-9));
      let k = 0;
      for (let v = lo; v <= hi + step / 2; v = lo + (++k) * step) {
        setTick(k, y0 - (v - lo) / (hi - lo) * (y0 - y1),
          (v / Math.pow(10, exp)).toFixed(yDecimals).replace(/^-(0\.?0*)$/, "$1"));
      }
      for (; k < Math.max(MAX_TICKS, yTicks.length); k++) setTick(k, 0, "");  // hidden, in a fixed state
      const text = " [" + (exp ? "×10" + superscript(exp) + (out.unit ? " " : "") : "") + out.unit + "]";
      if (yUnit.data !== text) yUnit.data = text;
    }

    function update() {
      const {params, amplitude} = current();
      const ys = spec.curves.map((c, i) => response(spec, params, amplitude, i));
      const next = yAxis(ys);
      if (next !== axis) {
        if (!axis || next.lo !== axis.lo || next.hi !== axis.hi || next.step !== axis.step) drawYAxis(next);
        axis = next;
      }
      const {lo, hi} = axis, sy = (y0 - y1) / (hi - lo), yText = tenths(), last = time.length - 1;
      const point = k => xText[k] + (yText[rows[k]] || String(rows[k] / 10));
      ys.forEach((y, i) => {
        for (let k = 0; k <= last; k++) {
          const v = Number.isFinite(y[k]) ? Math.min(hi, Math.max(lo, y[k])) : lo;
          rows[k] = Math.round((y0 - (v - lo) * sy) * 10);
        }
        // The inner points of a horizontal run draw nothing: left out.
        let points = point(0);
        for (let k = 1; k < last; k++) {
          if (rows[k] !== rows[k - 1] || rows[k] !== rows[k + 1]) points += point(k);
        }
        points += point(last);
        if (points !== drawn[i]) lines[i].setAttribute("points", drawn[i] = points);
        const m = metrics(time, y), u = out.unit ? " " + out.unit : "";
        const s = spec.curves[i].label + ": " + (!Number.isFinite(m.final)
          ? "no result (the numbers overflowed or the integration did not finish)"
          : m.settled
          ? `steady state ${fmt(m.final)}${u}, rise time ${fmt(m.rise_time)} s, ` +
            `settling time (2 %) ${fmt(m.settling_time)} s, overshoot ${fmt(m.overshoot)} %`
          : `not settled within t_final (integrating or undamped): ` +
            `t_final = ${fmt(tf)} s, last sample ${fmt(m.final)}${u}, peak ${fmt(m.peak)}${u}`);
        if (items[i].data !== s) items[i].data = s;
      });
    }

    function reset() {
      sliders.forEach((s, i) => {
        values[i] = s.default;
        inputs[i].value = toPosition(s, s.default);
        show(i);
      });
      axis = null;  // the initial range, whatever the moves before
      update();
    }

    function current() {
      const params = {};
      spec.parameters.forEach((s, i) => { params[s.name] = values[i]; });
      return {params, amplitude: values[nParams]};
    }

    reset();
    return {update, reset, values: current};
  }

  const api = {mount, stepResponse, metrics, expm, toValue, toPosition};
  if (typeof module === "object" && module.exports) module.exports = api;
  if (typeof window !== "undefined") window.ee3002Explorer = api;
})();
