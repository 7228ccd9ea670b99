// Typeset the book's TeX at build time as native MathML (Temml, npm), which
// the browser lays out itself (MathML Core) with a served OpenType MATH font
// (STIX Two Math, npm's @fontsource/stix-two-math, cut to the book's
// characters by ee3002_book.py).
//
// Why not MathJax's CHTML any more: every formula was there twice (CHTML
// boxes for the eye, assistive MathML for screen readers), 5-6k elements on a
// notebook page, and Lighthouse's trace of the notebook pages (mobile preset,
// 4x CPU slowdown) showed style and layout of those boxes as the largest
// main-thread cost after the explorers.  Native MathML is one element tree
// per formula that screen readers read as it is.
//
// Why Temml rather than MathJax's own TeX -> MathML: MathJax 3 writes MathML 3
// for browsers with full MathML, and Chromium implements MathML Core, which
// ignores `mathvariant` (\mathbf, \mathcal), `columnalign` (aligned,
// multline) and <menclose> (\boxed).  Temml writes MathML Core: those become
// Unicode mathematical letters, classes of its stylesheet and CSS borders.
// All 1312 formulas of the book (every math node of the doctrees) convert
// with throwOnError.
//
// stdin: JSON {pages: {name: {fontURL: "...", items: [[tex, display], ...]}}}
// stdout: JSON {pages: {name: {html: [...], css: "..."}}}
'use strict';
const fs = require('fs');
const path = require('path');
const temml = require('temml');

// Temml's stylesheet for STIX Two Math (its own, from the package), with the
// font served by the site: `fontURL` is the font file relative to the page.
// `font-display: swap`: text is never invisible while the font loads.
const STYLESHEET = fs.readFileSync(
  path.join(path.dirname(require.resolve('temml')), 'Temml-STIX2.css'), 'utf8')
  .replace(/\/\*[\s\S]*?\*\//g, '')
  .replace(/\n\s*\n/g, '\n');
if (!STYLESHEET.includes("url('./STIXTwoMath.woff2')"))
  throw new Error('Temml-STIX2.css no longer names ./STIXTwoMath.woff2: update typeset_math.js');

function stylesheet(fontURL) {
  return STYLESHEET.replace("url('./STIXTwoMath.woff2');",
    `url('${fontURL}') format('woff');\n  font-display: swap;`);
}

const input = JSON.parse(fs.readFileSync(0, 'utf8'));
const out = {};
for (const [name, {fontURL, items}] of Object.entries(input.pages)) {
  const html = items.map(([source, display]) => {
    try {
      return temml.renderToString(source, {displayMode: display, throwOnError: true});
    } catch (err) {
      throw new Error(`${name}: ${err.message} in ${JSON.stringify(source).slice(0, 200)}`);
    }
  });
  out[name] = {html, css: stylesheet(fontURL)};
}
process.stdout.write(JSON.stringify({pages: out}));
