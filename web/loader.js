// Page shell loader: fetches the wasm with a progress bar, starts the app,
// and replaces a blank or frozen canvas by a readable message on failure.
// The offline single-file page carries the bindings and the wasm inline (see `cargo xtask dist`).
// Its messages are generated from the app's translation tables (crates/qp-app/src/i18n.rs).
import { loaderText } from "./strings.js";

const inlineBindings = document.getElementById("qp-inline-bindings");
const inlineWasm = document.getElementById("qp-inline-wasm");
let init;
let WebHandle;

const fr = (navigator.language || "en").toLowerCase().startsWith("fr");
const text = fr ? loaderText.fr : loaderText.en;

const $ = (id) => document.getElementById(id);
let handle = null;
let failed = false;

function showError(title, what, tryThis, detail, reload = false) {
  if (failed) return;
  failed = true;
  $("qp-gpu-notice").hidden = true;
  $("qp-error-reload").hidden = !reload;
  $("qp-error-reload").textContent = text.reload;
  $("qp-error-reload").onclick = () => location.reload();
  $("qp-loading").hidden = true;
  $("qp-canvas").style.visibility = "hidden";
  $("qp-error-title").textContent = title;
  $("qp-error-what").textContent = what;
  $("qp-error-try").textContent = tryThis;
  $("qp-error-detail").textContent = detail || "";
  $("qp-error").hidden = false;
  document.body.dataset.state = "error";
}

// A start that stops before its first frame gets one more, in the same link, before the
// crash screen: WebKit's wasm engine corrupts about one start in a hundred (docs/testing.md).
const RESTART_KEY = "qp-restarted-at-start";

/** Whether this start is the second one of this link (and forgets it, so that a later
 * stop of the same link gets its own second chance); false where there is no storage. */
function takeRestartMark() {
  try {
    const second = sessionStorage.getItem(RESTART_KEY) === location.href;
    sessionStorage.removeItem(RESTART_KEY);
    return second;
  } catch (_) {
    return false;
  }
}
const secondStart = takeRestartMark();

function restartOnce() {
  if ($("qp-canvas").dataset.started || secondStart) return false;
  try {
    sessionStorage.setItem(RESTART_KEY, location.href);
  } catch (_) {
    return false; // No storage (an opaque origin): a reload could loop, so none.
  }
  console.warn("Quaternion Playground: the app stopped before its first frame; starting it again");
  location.reload();
  return true;
}

// WebGPU that fails at start (no picture, a lost device, a stop, a black first picture)
// gives way to WebGL2 for the rest of this page's life, in the same link; the side panel
// says why. A stop leaves the module unusable, so that start is a reload, told by this key.
const WEBGPU_FAILED_KEY = "qp-webgpu-failed";

/** How WebGPU failed at this link's last start (and forgets it), or null. */
function takeWebGpuFailure() {
  try {
    const mark = JSON.parse(sessionStorage.getItem(WEBGPU_FAILED_KEY) || "null");
    sessionStorage.removeItem(WEBGPU_FAILED_KEY);
    return mark && mark.href === location.href ? String(mark.why) : null;
  } catch (_) {
    return null;
  }
}
let webgpuFailed = takeWebGpuFailure();

/** Whether the app is on WebGPU and has not yet shown that its start went well. */
function startingOnWebGpu() {
  const canvas = $("qp-canvas");
  return canvas.dataset.backend === "WebGPU" && !canvas.dataset.started;
}

function reloadOnWebGl2(why) {
  try {
    sessionStorage.setItem(WEBGPU_FAILED_KEY, JSON.stringify({ href: location.href, why }));
  } catch (_) {
    return false;
  }
  console.warn(`Quaternion Playground: WebGPU failed at start (${why}); starting again on WebGL2`);
  location.reload();
  return true;
}

/** The app's one-line account of a stop: its panic message, else the browser's. */
function stopMessage(detail) {
  try {
    if (handle && handle.hasPanicked()) return handle.panicMessage() || String(detail);
  } catch (_) {
    // The module itself is broken: keep the browser's message.
  }
  return String(detail);
}

function crashed(detail) {
  if (!failed && startingOnWebGpu() && reloadOnWebGl2(stopMessage(detail).slice(0, 200))) {
    failed = true;
    return;
  }
  if (!failed && restartOnce()) {
    failed = true;
    return;
  }
  showError(text.crashTitle, text.crashWhat, text.crashTry, stopMessage(detail));
}

window.addEventListener("error", (e) => {
  // The browser's note that a resize was handled in the next frame is not an error.
  if (/ResizeObserver loop/.test(e.message || "")) return;
  crashed(e.message);
});
window.addEventListener("unhandledrejection", (e) => crashed(e.reason));

function formatBytes(n) {
  return n >= 1e6 ? `${(n / 1e6).toFixed(1)} MB` : `${Math.round(n / 1e3)} kB`;
}

// Reads the response body chunk by chunk so the bar shows bytes loaded.
async function fetchWithProgress(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  // Content-Length is the compressed size when the server gzips: then show bytes only.
  const encoded = response.headers.get("Content-Encoding");
  const total = encoded ? 0 : Number(response.headers.get("Content-Length")) || 0;
  const reader = response.body.getReader();
  const chunks = [];
  let loaded = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    loaded += value.length;
    const bar = $("qp-progress");
    if (total) {
      bar.max = total;
      bar.value = loaded;
      $("qp-progress-text").textContent = `${text.loading} ${formatBytes(loaded)} / ${formatBytes(total)}`;
    } else {
      bar.removeAttribute("value");
      $("qp-progress-text").textContent = `${text.loading} ${formatBytes(loaded)}`;
    }
  }
  const bytes = new Uint8Array(loaded);
  let offset = 0;
  for (const c of chunks) {
    bytes.set(c, offset);
    offset += c.length;
  }
  return bytes;
}

/** The bytes of an inline script of the offline page: base64 of gzip (see `cargo xtask dist`). */
async function inflate(script) {
  const packed = Uint8Array.from(atob(script.textContent.trim()), (c) => c.charCodeAt(0));
  const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream("gzip"));
  return new Response(stream).arrayBuffer();
}

async function main() {
  if (secondStart) {
    // This start is the second chance: say so until it draws.
    document.body.dataset.restartedAtStart = "1";
    $("qp-gpu-notice").textContent = text.restartedAtStart;
    $("qp-gpu-notice").hidden = false;
  }
  let bytes;
  try {
    performance.mark("qp-fetch-start");
    const bindings = inlineBindings
      ? await import(URL.createObjectURL(new Blob([await inflate(inlineBindings)], { type: "text/javascript" })))
      : await import("../pkg/qp_web.js");
    ({ default: init, WebHandle } = bindings);
    bytes = inlineWasm
      ? new Uint8Array(await inflate(inlineWasm))
      : await fetchWithProgress(new URL("../pkg/qp_web_bg.wasm", import.meta.url));
    performance.mark("qp-fetched");
    $("qp-progress-text").textContent = text.starting;
    await init({ module_or_path: bytes });
    performance.mark("qp-instantiated");
  } catch (e) {
    showError(text.loadTitle, text.loadWhat, text.loadTry, String(e));
    return;
  }
  handle = new WebHandle();
  try {
    await handle.start($("qp-canvas"), navigator.language || "en", webgpuFailed);
  } catch (e) {
    showError(text.noGpuTitle, text.noGpuWhat, text.noGpuTry, String(e && e.message ? e.message : e));
    return;
  }
  performance.mark("qp-started");
  $("qp-loading").hidden = true;
  document.body.dataset.state = "running";
  watchTheGpu($("qp-canvas"));
  followTheVisibleViewport();
  listenToAddress();
  listenToHost();
  if (window.parent !== window) behaveInAFrame();
  if (window.parent !== window) window.parent.postMessage({ type: "qp:ready", link: handle.link() }, "*");
  keepForOffline();
  // A panic inside an animation frame may not reach window.onerror in every browser: poll too.
  const watchdog = setInterval(() => {
    if (Number($("qp-canvas").dataset.frames || 0) > 0 && document.body.dataset.restartedAtStart === "1") {
      document.body.dataset.restartedAtStart = "drawn";
      setTimeout(() => {
        if (!restarting) $("qp-gpu-notice").hidden = true;
      }, 4000);
    }
    if (handle.hasPanicked()) {
      clearInterval(watchdog);
      crashed("panic");
    }
  }, 1000);
}

// After one visit the page opens with no network: its service worker (web/sw.js) keeps the
// page's files. Not for the single-file page, which has them all, nor from disk.
function keepForOffline() {
  if (inlineWasm || !/^https?:$/.test(location.protocol)) return;
  const noCopy = (e) => console.warn("no offline copy:", e);
  try {
    // A sandboxed frame (an opaque origin) throws on reading navigator.serviceWorker.
    if (!navigator.serviceWorker) return;
    navigator.serviceWorker.register(new URL("../sw.js", import.meta.url)).catch(noCopy);
  } catch (e) {
    noCopy(e);
  }
}

// Safari on iOS lays the page out behind its on-screen keyboard (it has no
// interactive-widget): only the visual viewport is seen. The page takes that part, so the
// app's focused field comes up above the keyboard as it does where the window shrinks.
function followTheVisibleViewport() {
  const seen = window.visualViewport;
  if (!seen) return;
  const root = document.documentElement.style;
  const fit = () => {
    // A pinch zoom is not a keyboard (the page cannot be zoomed, but a host page can).
    const covered = seen.scale < 1.01 && seen.height < innerHeight - 1;
    root.setProperty("--qp-seen-height", covered ? `${seen.height}px` : "");
    root.setProperty("--qp-seen-top", covered ? `${seen.offsetTop}px` : "");
  };
  seen.addEventListener("resize", fit);
  seen.addEventListener("scroll", fit);
  fit();
}

// A lost GPU (a driver update or reset, or the browser dropping the oldest of too many
// WebGL contexts) leaves eframe drawing into nothing. The page says so and starts the app
// again on a fresh canvas, in the state of its link, which holds the whole state; a GPU
// lost again and again (four times in a minute) gets the error screen and a Reload button.
let restarting = false;
// Puts an embed's touch gate (see behaveInAFrame) on a restarted app; gives touches back
// to the host page.
let gateTouches = () => {};
let touchesToPage = () => {};
const losses = [];

// The app tells of a lost WebGPU device and of a failed WebGPU start by events on its canvas.
function watchTheGpu(canvas) {
  // A canvas the page let go of (restarted, or parked) has nothing more to say.
  const current = () => !canvas.dataset.released;
  canvas.addEventListener(
    "webglcontextlost",
    (e) => {
      // Without this the browser refuses to restore the context.
      e.preventDefault();
      if (current()) recover("WebGL context lost");
    },
    { once: true },
  );
  canvas.addEventListener("qp-gpu-lost", (e) => {
    if (!current()) return;
    if (startingOnWebGpu()) fallBackToWebGl2(`device lost: ${e.detail}`);
    else recover(`WebGPU device lost (${e.detail})`);
  });
  canvas.addEventListener("qp-webgpu-failed", (e) => {
    if (current()) fallBackToWebGl2(e.detail);
  });
}

/** Starts the app again on WebGL2, on a fresh canvas, in the state of its link. */
async function fallBackToWebGl2(why) {
  if (restarting || failed) return;
  restarting = true;
  webgpuFailed = why;
  console.warn(`Quaternion Playground: WebGPU failed at start (${why}); starting again on WebGL2`);
  const link = handle.link();
  stopOnFreshCanvas();
  await startOn($("qp-canvas"), link);
}

async function recover(why) {
  if (restarting || failed) return;
  const now = Date.now();
  while (losses.length && now - losses[0] > 60000) losses.shift();
  losses.push(now);
  if (losses.length > 3) {
    showError(text.gpuLostTitle, text.gpuLostWhat, text.gpuLostTry, why, true);
    return;
  }
  restarting = true;
  console.warn(`Quaternion Playground: ${why}; restarting on a fresh canvas`);
  document.body.dataset.state = "recovering";
  $("qp-gpu-notice").textContent = text.gpuLost;
  $("qp-gpu-notice").hidden = false;
  const link = handle.link();
  stopOnFreshCanvas();
  if (!(await startOn($("qp-canvas"), link))) return;
  $("qp-gpu-notice").hidden = true;
  document.body.dataset.restarts = String(Number(document.body.dataset.restarts || 0) + 1);
}

/** Stops the app and puts a fresh canvas in its canvas's place; returns the old one. */
function stopOnFreshCanvas() {
  handle.destroy();
  const old = $("qp-canvas");
  old.dataset.released = "1";
  const fresh = document.createElement("canvas");
  fresh.id = old.id;
  fresh.setAttribute("aria-label", old.getAttribute("aria-label"));
  old.replaceWith(fresh);
  return old;
}

/** Starts the app on `canvas` in the state of `link`; false (and the error screen) if it cannot. */
async function startOn(canvas, link) {
  handle = new WebHandle();
  try {
    await handle.start(canvas, navigator.language || "en", webgpuFailed);
  } catch (e) {
    restarting = false;
    showError(text.gpuLostTitle, text.gpuLostWhat, text.gpuLostTry, String(e && e.message ? e.message : e), true);
    return false;
  }
  handle.applyLink(`#${link}`);
  gateTouches();
  restarting = false;
  document.body.dataset.state = "running";
  watchTheGpu(canvas);
  return true;
}

// A page with many embeds (a course page, a deck of twenty slides) would hold a GPU context
// per frame, and browsers keep only so many (Chromium 16 a process), dropping the oldest:
// a frame out of view for PARK_AFTER_MS gives its context back and starts again, in its
// state, when it comes back into view. Its still picture (for printing) stays.
const PARK_AFTER_MS = 4000;
let parked = null;

function park() {
  if (parked || restarting || failed) return;
  restarting = true;
  parked = { link: handle.link(), values: handle.keyValues() };
  const old = stopOnFreshCanvas();
  // Given back now, not when the old canvas is collected.
  const gl = old.getContext("webgl2");
  if (gl) gl.getExtension("WEBGL_lose_context")?.loseContext();
  restarting = false;
  document.body.dataset.state = "parked";
  document.body.dataset.parks = String(Number(document.body.dataset.parks || 0) + 1);
}

async function unpark() {
  if (!parked || restarting) return;
  const { link } = parked;
  restarting = true;
  parked = null;
  await startOn($("qp-canvas"), link);
}

// Records the canvas for `seconds` and downloads a WebM file (called by the app's video button).
window.qpRecordVideo = (seconds) => {
  const types = ["video/webm;codecs=vp9", "video/webm;codecs=vp8", "video/webm"];
  const type = window.MediaRecorder && types.find((t) => MediaRecorder.isTypeSupported(t));
  if (!type) {
    console.warn("Quaternion Playground: this browser cannot record video (no WebM MediaRecorder)");
    return;
  }
  const recorder = new MediaRecorder($("qp-canvas").captureStream(30), { mimeType: type });
  const chunks = [];
  recorder.ondataavailable = (e) => e.data.size && chunks.push(e.data);
  recorder.onstop = () => {
    const link = document.createElement("a");
    link.href = URL.createObjectURL(new Blob(chunks, { type: "video/webm" }));
    link.download = "quaternion-playground.webm";
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 60000);
  };
  recorder.start();
  setTimeout(() => recorder.stop(), seconds * 1000);
};

// Back, forward and an edited address restore the state in the fragment.
function listenToAddress() {
  const apply = () => {
    const notes = handle.applyLink(location.hash);
    if (notes) console.warn(`Quaternion Playground: ${notes}`);
  };
  window.addEventListener("popstate", apply);
  window.addEventListener("hashchange", apply);
}

// Keys a presentation remote sends (Logitech, Kensington and most others send Page Up /
// Page Down for previous / next, F5, Shift+F5 and Escape for start / stop, B or . for a
// black screen) that the playground does not use: in a frame they go to the host page,
// which cannot read a cross-origin frame's keys.
const REMOTE_KEYS = new Set(["PageUp", "PageDown", "F5", "Escape", "b", "B", "."]);
// What reveal.js understands when it arrives as a JSON string (its `postMessage` option).
const REVEAL = { PageDown: "next", PageUp: "prev", b: "togglePause", B: "togglePause", ".": "togglePause" };

// A playground in a slide or a page: relays the remote's keys, gives the focus back on
// Escape, never takes the focus by itself, and sleeps while its slide or itself is not shown.
function behaveInAFrame() {
  window.addEventListener(
    "keydown",
    (e) => {
      if (!REMOTE_KEYS.has(e.key) || e.ctrlKey || e.altKey || e.metaKey) return;
      // A letter typed in a number field is typing.
      if (e.key !== "Escape" && e.key.length === 1 && handle.wantsKeyboard()) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      const key = { type: "qp:key", key: e.key, code: e.code, shiftKey: e.shiftKey };
      window.parent.postMessage(key, "*");
      if (REVEAL[e.key]) window.parent.postMessage(JSON.stringify({ method: REVEAL[e.key], args: [] }), "*");
      if (e.key === "Escape") {
        if (document.activeElement) document.activeElement.blur();
        window.parent.focus();
      }
    },
    true,
  );
  // eframe focuses its hidden text input when it starts: in a frame that takes the deck's
  // keys before anyone touched the frame. Until the reader's first pointer or key in the
  // frame (a few seconds at most: then a focus is a keyboard user's Tab), the focus goes back.
  let guard = true;
  const release = () => (guard = false);
  for (const ev of ["pointerdown", "touchstart", "keydown"]) window.addEventListener(ev, release, true);
  setTimeout(release, 3000);
  const giveBack = () => {
    if (!guard || !document.hasFocus()) return;
    if (document.activeElement) document.activeElement.blur();
    window.parent.focus();
  };
  giveBack();
  document.addEventListener("focusin", giveBack, true);
  // On a touch screen a finger over the view scrolls the host page, until a tap on the view
  // hands the view the touches (orbit, pinch, buttons); leaving the frame hands them back.
  if (window.matchMedia("(pointer: coarse)").matches) {
    const gate = (on) => {
      handle.setTouchGated(on);
      $("qp-canvas").style.touchAction = on ? "pan-x pan-y" : "none";
      document.body.dataset.touch = on ? "page" : "view";
    };
    gateTouches = () => gate(document.body.dataset.touch !== "view");
    gate(true);
    let start = null;
    window.addEventListener("touchstart", (e) => {
      const t = e.touches[0];
      start = e.touches.length === 1 ? { x: t.clientX, y: t.clientY, at: Date.now() } : null;
    }, { capture: true, passive: true });
    window.addEventListener("touchend", (e) => {
      const t = e.changedTouches[0];
      const tap = start && Math.hypot(t.clientX - start.x, t.clientY - start.y) < 10 && Date.now() - start.at < 500;
      if (tap && document.body.dataset.touch === "page") gate(false);
      start = null;
    }, { capture: true, passive: true });
    touchesToPage = () => gate(true);
    window.addEventListener("blur", touchesToPage);
  }
  // Sleep while not shown: the slide left (reveal.js posts "slide:stop" / "slide:start" to a
  // slide's iframes, web/slides.js too), the tab hidden, the frame scrolled out of view. It
  // plays again on waking if it was playing when it fell asleep.
  const asleep = new Set();
  let wasPlaying = false;
  // Why it sleeps, on the page for the tests: "slide", "tab", "view".
  const report = () => (document.body.dataset.asleep = [...asleep].join(" "));
  const sleep = (why) => {
    if (asleep.has(why)) return;
    if (asleep.size === 0) wasPlaying = handle.isPlaying();
    asleep.add(why);
    report();
    if (wasPlaying) handle.pause();
  };
  const wake = (why) => {
    if (!asleep.delete(why)) return;
    report();
    if (asleep.size === 0 && wasPlaying) handle.play();
  };
  window.addEventListener("message", (e) => {
    if (e.data === "slide:stop") sleep("slide");
    if (e.data === "slide:start") wake("slide");
  });
  document.addEventListener("visibilitychange", () => (document.hidden ? sleep("tab") : wake("tab")));
  let parkTimer = null;
  new IntersectionObserver(async (entries) => {
    for (const entry of entries) {
      if (entry.isIntersecting) {
        clearTimeout(parkTimer);
        await unpark();
        wake("view");
      } else {
        sleep("view");
        touchesToPage();
        clearTimeout(parkTimer);
        parkTimer = setTimeout(park, PARK_AFTER_MS);
      }
    }
  }).observe(document.body);
  report();
  // qp:change: the state's link whenever it changes, for hosts that follow the state (as
  // GeoGebra's update listeners and Desmos's observe do). The address holds the link and is
  // written once per edit, a drag once at its end, a playing animation a few times a second.
  let lastLink = location.hash;
  setInterval(() => {
    if (location.hash === lastLink) return;
    lastLink = location.hash;
    window.parent.postMessage({ type: "qp:change", link: lastLink.slice(1) }, "*");
  }, 250);
}

// The postMessage API for a host page (a slide deck). See the README for the messages.
// The longest link qp:set takes: a share link is a few hundred characters.
const MAX_LINK = 65536;
const COMMANDS = {
  "qp:set": (m) => {
    if (typeof m.link !== "string") return "qp:set needs a string `link` (a share link or its fragment)";
    if (m.link.length > MAX_LINK) return `qp:set's link has ${m.link.length} characters, more than ${MAX_LINK}`;
    const hash = m.link.includes("#") ? m.link.slice(m.link.indexOf("#")) : m.link;
    const notes = handle.applyLink(hash);
    return { notes: notes ? notes.split("\n") : [] };
  },
  "qp:play": () => handle.play(),
  "qp:pause": () => handle.pause(),
  "qp:seek": (m) => {
    if (typeof m.t !== "number" || !Number.isFinite(m.t)) return "qp:seek needs a finite number `t`";
    handle.seek(m.t);
  },
  "qp:step": (m) => {
    const n = m.n === undefined ? 1 : m.n;
    if (!Number.isInteger(n) || Math.abs(n) > 1000) return "qp:step takes an integer `n` (default 1)";
    handle.step(n);
  },
  "qp:reset": () => handle.reset(),
  "qp:get": () => ({ link: handle.link(), values: handle.keyValues().split("\n").filter((line) => line) }),
};

// A request's id, as the answer carries it: a number or a short string (not a host's megabyte).
const replyId = (m) => (typeof m.id === "number" || (typeof m.id === "string" && m.id.length <= 256) ? m.id : undefined);

// A host sending the same mistake a thousand times a second must not bury the console.
const MAX_WARNINGS = 10;
let warnings = 0;
function warn(...what) {
  warnings++;
  if (warnings <= MAX_WARNINGS) console.warn("Quaternion Playground:", ...what);
  if (warnings === MAX_WARNINGS) console.warn(`Quaternion Playground: further ignored messages are not reported`);
}

function listenToHost() {
  window.addEventListener("message", async (event) => {
    const m = event.data;
    if (!m || typeof m !== "object" || typeof m.type !== "string" || !m.type.startsWith("qp:")) {
      // Not for us (other scripts use postMessage too): stay quiet unless it looks like an attempt.
      if (m && typeof m === "object" && "type" in m) warn(`ignored a message whose type is ${typeof m.type === "string" ? JSON.stringify(m.type.slice(0, 40)) : typeof m.type}`);
      return;
    }
    // Answers (ours, seen by a host in the same window) are not requests.
    if (["qp:done", "qp:state", "qp:ready", "qp:change", "qp:key"].includes(m.type)) return;
    const run = Object.hasOwn(COMMANDS, m.type) ? COMMANDS[m.type] : null;
    if (!run) {
      warn(`unknown message type ${JSON.stringify(m.type.slice(0, 40))}`);
      return;
    }
    // A parked frame (see park) tells its state as it was, and starts again to obey.
    if (parked && m.type === "qp:get") {
      const { link, values } = parked;
      const reply = { type: "qp:state", request: m.type, id: replyId(m), link, values: values.split("\n").filter((l) => l) };
      if (event.source) event.source.postMessage(reply, event.origin === "null" ? "*" : event.origin);
      return;
    }
    if (parked) await unpark();
    let result;
    try {
      result = run(m);
    } catch (e) {
      warn(`${m.type} failed: ${e}`);
      return;
    }
    if (typeof result === "string") {
      warn(`${result}; message ignored`);
      return;
    }
    // Every valid message is answered, so a host can wait for it.
    const reply = { type: "qp:done", request: m.type, id: replyId(m), link: handle.link(), ...(result || {}) };
    if (m.type === "qp:get") reply.type = "qp:state";
    if (event.source) event.source.postMessage(reply, event.origin === "null" ? "*" : event.origin);
  });
}

main();
