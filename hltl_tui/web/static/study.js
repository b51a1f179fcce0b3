/* The participant's page, a little quicker by keyboard and exact about time; every page
   works without it.  Keys 1-9 choose an option, Enter goes on; a timed question counts
   down and closes itself; the browser's own time (first paint to the click) goes with
   the answer; the finish page returns to the panel after a few seconds. */
(function () {
  "use strict";
  var form = document.getElementById("step-form");
  var link = document.getElementById("completion-link");
  if (link) {
    link.focus();
    window.setTimeout(function () { window.location.assign(link.href); }, 1000 * Number(link.dataset.goAfter));
  }
  if (!form) { return; }
  var first = form.querySelector("[autofocus]") || form.querySelector("input:not([type=hidden]), button");
  if (first && document.activeElement !== first) { first.focus(); }
  var choices = form.querySelectorAll("input[name=choice]");
  var sent = false;

  function paintedAt() {
    var paint = performance.getEntriesByName("first-contentful-paint")[0];
    return paint ? paint.startTime : 0;
  }
  function go() {
    if (sent) { return; }
    if (choices.length && !form.querySelector("input[name=choice]:checked") && !form.timeout.value) {
      form.reportValidity();
      return;
    }
    sent = true;
    if (form.browser_ms) { form.browser_ms.value = String(Math.round(performance.now() - paintedAt())); }
    form.submit();
  }
  form.addEventListener("submit", function (event) {
    if (!choices.length) { return; }  // a page's buttons post their own value
    event.preventDefault();
    go();
  });
  document.addEventListener("keydown", function (event) {
    if (event.ctrlKey || event.metaKey || event.altKey || !choices.length) { return; }
    var number = Number(event.key);
    if (number >= 1 && number <= choices.length && event.key.length === 1) {
      choices[number - 1].checked = true;
      choices[number - 1].focus();
      event.preventDefault();
    } else if (event.key === "Enter" && event.target.tagName !== "BUTTON") {
      event.preventDefault();
      go();
    }
  });
  var remaining = form.dataset.remainingMs;
  if (remaining !== undefined) {
    var deadline = performance.now() + Number(remaining);
    var shown = document.getElementById("countdown");
    var tick = window.setInterval(function () {
      var left = Math.max(0, Math.ceil((deadline - performance.now()) / 1000));
      var text = left > 0 ? left + " seconds left" : "Time's up";
      if (shown.textContent !== text) { shown.textContent = text; }
      if (left === 0) {
        window.clearInterval(tick);
        form.timeout.value = "1";
        go();
      }
    }, 250);
  }
}());
