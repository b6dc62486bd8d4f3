// The example deck's script: slide navigation, and the embedded page driven by postMessage.
const slides = [...document.querySelectorAll(".slide")];
let current = 0;
// `?print`: every slide at once, each frame loaded, for a handout (print it, or save as PDF).
const handout = new URLSearchParams(location.search).has("print");
if (handout) {
  document.body.classList.add("handout");
  for (const f of document.querySelectorAll("iframe")) f.loading = "eager";
}

function show(i) {
  const before = current;
  current = Math.max(0, Math.min(slides.length - 1, i));
  slides.forEach((s, k) => (s.hidden = !handout && k !== current));
  // As reveal.js does: the frame of the slide left sleeps, the one shown wakes.
  if (before !== current) {
    for (const f of slides[before].querySelectorAll("iframe")) f.contentWindow?.postMessage("slide:stop", "*");
  }
  for (const f of slides[current].querySelectorAll("iframe")) f.contentWindow?.postMessage("slide:start", "*");
  document.getElementById("counter").textContent = `${current + 1} / ${slides.length}`;
}

function frame() {
  return slides[current].querySelector("iframe");
}

// Only our own pages answer: messages go to the iframe's origin (here, the deck's own).
function send(message) {
  frame().contentWindow.postMessage(message, window.location.origin === "null" ? "*" : window.location.origin);
}

document.getElementById("prev").addEventListener("click", () => show(current - 1));
document.getElementById("next").addEventListener("click", () => show(current + 1));
for (const b of document.querySelectorAll("[data-send]")) {
  b.addEventListener("click", () => send({ type: b.dataset.send }));
}

// The keys a remote sent while a frame had the focus: the frame relays them (`qp:key`).
function onKey(key) {
  if (key === "PageDown") show(current + 1);
  if (key === "PageUp") show(current - 1);
}

window.addEventListener("message", (event) => {
  const m = event.data;
  if (!m || typeof m.type !== "string" || !m.type.startsWith("qp:")) return;
  if (m.type === "qp:key") {
    if (slides.some((s) => [...s.querySelectorAll("iframe")].some((f) => f.contentWindow === event.source))) onKey(m.key);
    return;
  }
  document.getElementById("status").textContent = `${m.type}${m.request ? ` (${m.request})` : ""}`;
});

// Page Up / Page Down (what presentation clickers send) change slides; keys inside a slide go to it.
document.addEventListener("keydown", (e) => onKey(e.key));

show(0);
