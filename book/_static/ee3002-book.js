// Display formulas wider than their column scroll sideways (the theme's
// `div.math mjx-container {overflow: auto}`; on a phone, many do).  A
// keyboard user must be able to focus a scrolling formula to scroll it,
// and only those: the others stay out of the tab order.  This is what the
// theme's own script does for code blocks and cell outputs, run at the
// same moments (load, resize) so that the layout is read once.
(function () {
  "use strict";
  function update() {
    document.querySelectorAll('div.math mjx-container[display="true"]').forEach(function (box) {
      var scrolls = box.scrollWidth > box.clientWidth + 1;
      if (scrolls && !box.hasAttribute("tabindex")) {
        box.setAttribute("tabindex", "0");
        box.setAttribute("role", "group");
        box.setAttribute("aria-label", "formula, scrolls sideways");
      } else if (!scrolls && box.getAttribute("tabindex") === "0") {
        box.removeAttribute("tabindex");
        box.removeAttribute("role");
        box.removeAttribute("aria-label");
      }
    });
  }
  var timer = 0;
  window.addEventListener("resize", function () {
    clearTimeout(timer);
    timer = setTimeout(update, 300);
  });
  if (document.readyState === "complete") update();
  else window.addEventListener("load", update);
  // the formulas' web fonts can arrive after load and widen a formula
  if (document.fonts && document.fonts.ready) document.fonts.ready.then(update);
})();
