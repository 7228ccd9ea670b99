// Display formulas wider than their column scroll sideways (native MathML:
// `div.math > math {overflow-x: auto}` in ee3002-book.css; on a phone, many
// do).  A keyboard user must be able to focus a scrolling formula to scroll
// it, and only those: the others stay out of the tab order.  The formula
// keeps its own role (math), which screen readers read on focus.
//
// Reading a formula's width lays it out, and the article's sections far from
// the viewport skip layout (content-visibility, ee3002-book.css): measured in
// a Lighthouse trace of a notebook page (4x CPU slowdown), checking every
// formula at once took 130-270 ms in one task, most of the page's blocking
// time.  So the check runs when the page is idle, a few formulas at a time,
// all reads before all writes; again after a resize or once the maths font
// has arrived (it widens formulas).
(function () {
  "use strict";
  var idle = window.requestIdleCallback || function (callback) {
    return setTimeout(function () { callback({timeRemaining: function () { return 8; }}); }, 1);
  };
  var queue = [], scheduled = false;
  function work(deadline) {
    scheduled = false;
    var changes = [];
    do {
      var box = queue.shift();
      if (box && box.isConnected) changes.push([box, box.scrollWidth > box.clientWidth + 1]);
    } while (queue.length && deadline.timeRemaining() > 2);
    changes.forEach(function (change) {
      var box = change[0];
      if (change[1] && !box.hasAttribute("tabindex")) box.setAttribute("tabindex", "0");
      else if (!change[1] && box.getAttribute("tabindex") === "0") box.removeAttribute("tabindex");
    });
    if (queue.length) schedule();
  }
  function schedule() {
    if (!scheduled) { scheduled = true; idle(work, {timeout: 2000}); }
  }
  function update() {
    queue = Array.prototype.slice.call(document.querySelectorAll('div.math > math[display="block"]'));
    schedule();
  }
  var timer = 0;
  window.addEventListener("resize", function () {
    clearTimeout(timer);
    timer = setTimeout(update, 300);
  });
  // Sections skipped while the page loaded (ee3002-book.css) are laid out
  // for good when the page is idle, one a task; then the formulas are checked.
  function layOut(deadline) {
    var section = document.querySelector(".bd-article > section > section:not(.ee3002-laid-out)");
    if (!section) { update(); return; }
    section.classList.add("ee3002-laid-out");
    void section.offsetHeight;
    idle(layOut, {timeout: 2000});
  }
  function start() { idle(layOut, {timeout: 2000}); }
  if (document.readyState === "complete") start();
  else window.addEventListener("load", start);
  if (document.fonts && document.fonts.ready) document.fonts.ready.then(function () {
    if (document.readyState === "complete" && !document.querySelector(
      ".bd-article > section > section:not(.ee3002-laid-out)")) update();
  });
})();
