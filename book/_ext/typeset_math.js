// Typeset the book's TeX at build time (MathJax 3 in node, CHTML output with
// assistive MathML), so that no page loads MathJax's 1.16 MB tex-chtml.js.
//
// stdin: JSON {pages: {name: {fontURL: "...", items: [[tex, display], ...]}}}
// stdout: JSON {pages: {name: {html: [...], css: "..."}}}
// One stylesheet per page, holding only the characters that page uses.
'use strict';
const {mathjax} = require('mathjax-full/js/mathjax.js');
const {TeX} = require('mathjax-full/js/input/tex.js');
const {CHTML} = require('mathjax-full/js/output/chtml.js');
const {liteAdaptor} = require('mathjax-full/js/adaptors/liteAdaptor.js');
const {RegisterHTMLHandler} = require('mathjax-full/js/handlers/html.js');
const {AssistiveMmlHandler} = require('mathjax-full/js/a11y/assistive-mml.js');
const {AllPackages} = require('mathjax-full/js/input/tex/AllPackages.js');

const input = JSON.parse(require('fs').readFileSync(0, 'utf8'));
const adaptor = liteAdaptor();
AssistiveMmlHandler(RegisterHTMLHandler(adaptor));
const packages = AllPackages.filter((name) => !['bussproofs', 'autoload', 'require'].includes(name));

const out = {};
for (const [name, {fontURL, items}] of Object.entries(input.pages)) {
  // a fresh document per page, so that its stylesheet lists only its characters
  const tex = new TeX({packages, formatError: (jax, err) => { throw new Error(`${name}: ${err.message}`); }});
  const chtml = new CHTML({fontURL, adaptiveCSS: true});
  const doc = mathjax.document('', {InputJax: tex, OutputJax: chtml});
  const html = items.map(([source, display]) =>
    adaptor.outerHTML(doc.convert(source, {display, em: 16, ex: 8, containerWidth: 80 * 16})));
  out[name] = {html, css: adaptor.textContent(chtml.styleSheet(doc))};
}
process.stdout.write(JSON.stringify({pages: out}));
