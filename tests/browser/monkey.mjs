// The monkey in the page: random events from a fixed seed on the built page — clicks and
// drags anywhere, the wheel, clicks on the widgets of the accessibility tree and typing into them, keys, lesson
// and language switches by the address, window resizes. After every event: no error screen,
// no page error, no NaN or infinity in the link or in the values the page tells a host
// (`qp:get`). Every CHECK_EVERY events and at the end, the page is paused and its link opened
// in a second tab: it must open without a note and give the same link back.
// It runs in Chromium (run.mjs, through Playwright) and, shorter, in Firefox and WebKit
// (other-engines.mjs, through engines.mjs): one `act` for all, over a small driver.
// The native monkey (tests/tests/integration/monkey.rs) runs far more events and also compares
// pictures; this one checks the web glue (address, history, messages, resizes of the canvas).
// `QP_BROWSER_MONKEY_EVENTS` and `QP_MONKEY_SEED` change the count and the seed.
import { launch, watch, assert, mouseDrag, treeBoxes } from "./lib.mjs";

const EVENTS = Number(process.env.QP_BROWSER_MONKEY_EVENTS || 50);
const SEED = Number(process.env.QP_MONKEY_SEED || 0x5eed);
const CHECK_EVERY = 40;
const TYPED = ["0", "-0", "1", "-1", "0.5", "90", "-180", "360", "1e308", "-1e308", "1e-300", "NaN", "inf", "-inf", "∞", "1,5", "0x10", "abc", "", "9".repeat(60), "3.14159", "45°", " 2 "];
const KEYS = ["Space", "ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "r", "Tab", "Escape", "Enter", "Backspace"];
const SIZES = [[1024, 640], [800, 600], [640, 400], [390, 844], [844, 390], [360, 640], [320, 480]];
const NOT_FINITE = /\bNaN\b|\binf(inity)?\b|∞/i;


/** mulberry32: a small seeded generator, the same sequence on every machine. */
function generator(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The page's state after an event, from inside it: asked through `qp:get`, as a host would. */
const ASK_STATE = `
  const c = document.getElementById("qp-canvas");
  const seen = { state: document.body.dataset.state || "", errors: window.qpMonkeyErrors || [], lessons: (c && c.dataset.lessons) || "",
    widgets: (${treeBoxes})(document), frames: Number((c && c.dataset.frames) || 0),
    error: (document.getElementById("qp-error") || {}).textContent || "" };
  if (seen.state === "error") return seen;
  const message = arguments[0];
  return new Promise((resolve) => {
    const id = Math.random();
    const timer = setTimeout(() => resolve({ ...seen, answer: null }), 5000);
    window.addEventListener("message", function onMessage(e) {
      if (e.data && e.data.id === id && (e.data.type === "qp:state" || e.data.type === "qp:done")) {
        window.removeEventListener("message", onMessage);
        clearTimeout(timer);
        resolve({ ...seen, answer: e.data });
      }
    });
    window.postMessage({ ...message, id }, location.origin);
  });`;

/** Records the page's uncaught errors where ASK_STATE finds them (engines without a page-error event). */
const WATCH_ERRORS = `
  window.qpMonkeyErrors = window.qpMonkeyErrors || [];
  addEventListener("error", (e) => window.qpMonkeyErrors.push(String(e.message || e)));
  addEventListener("unhandledrejection", (e) => window.qpMonkeyErrors.push(String(e.reason)));`;

/** Two animation frames: the page has taken the event in and drawn. */
const SETTLE = `return new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));`;

/** Draws one event and performs it through `driver`; returns what it did, for the failure message. */
async function act(driver, random, lessons, size, every) {
  const pick = (list) => list[Math.floor(random() * list.length)];
  const [w, h] = size.current;
  // A widget scrolled out of the window cannot be pressed (W3C WebDriver refuses to move
  // a pointer there): only those whose middle is in the window.
  const labelled = every.filter(([, [x, y, bw, bh]]) => x + bw / 2 >= 0 && y + bh / 2 >= 0 && x + bw / 2 < w && y + bh / 2 < h);
  const at = () => [Math.floor(random() * w), Math.floor(random() * h)];
  const kind = random();
  if (kind < 0.2) {
    const [x, y] = at();
    await driver.click(x, y);
    return `click ${x},${y}`;
  }
  if (kind < 0.32) {
    const [[x0, y0], [x1, y1]] = [at(), at()];
    await driver.drag(x0, y0, x1, y1);
    return `drag ${x0},${y0} → ${x1},${y1}`;
  }
  if (kind < 0.37) {
    const [x, y] = at();
    const dy = Math.round((random() - 0.5) * 800);
    await driver.wheel(x, y, dy);
    return `wheel ${dy} at ${x},${y}`;
  }
  if (kind < 0.55 && labelled.length > 0) {
    const [label, [x, y, bw, bh]] = pick(labelled);
    await driver.click(x + bw / 2, y + bh / 2);
    return `press ${JSON.stringify(label)}`;
  }
  if (kind < 0.72) {
    const text = pick(TYPED);
    if (labelled.length > 0 && random() < 0.5) {
      const [label, [x, y, bw, bh]] = pick(labelled);
      await driver.click(x + bw / 2, y + bh / 2);
      await driver.press("Control+A");
      await driver.type(text);
      await driver.press("Enter");
      return `type ${JSON.stringify(text.slice(0, 20))} into ${JSON.stringify(label)}`;
    }
    await driver.type(text);
    return `type ${JSON.stringify(text.slice(0, 20))}`;
  }
  if (kind < 0.86) {
    const key = pick(KEYS);
    await driver.press(key);
    return `key ${key}`;
  }
  if (kind < 0.92) {
    const id = pick(lessons);
    await driver.run(`location.hash = "#v=1&l=" + arguments[0];`, id);
    return `lesson ${id}`;
  }
  if (kind < 0.95) {
    const lang = pick(["en", "fr"]);
    await driver.run(
      `const lang = arguments[0], hash = location.hash.slice(1);
       location.hash = "#" + (/(^|&)lang=/.test(hash) ? hash.replace(/(^|&)lang=[^&]*/, "$1lang=" + lang) : hash + "&lang=" + lang);`,
      lang,
    );
    return `language ${lang}`;
  }
  const wanted = pick(SIZES);
  // A window manager's frame can leave the page less than the window: the driver says.
  size.current = (await driver.resize(...wanted)) || wanted;
  return `resize ${wanted.join("×")}`;
}

/** Waits until the page in `driver` has drawn `frames` frames (or shows its error screen). */
async function framesDrawn(driver, frames) {
  const end = Date.now() + 60000;
  for (;;) {
    const s = await driver.run(`const c = document.getElementById("qp-canvas");
      return { state: document.body ? document.body.dataset.state || "" : "", frames: Number((c && c.dataset.frames) || 0) };`).catch(() => null);
    if (s && (s.state === "error" || s.frames >= frames)) return;
    if (Date.now() > end) throw new Error(`no frame after 60 s: ${JSON.stringify(s)}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

/**
 * The monkey itself, in any browser: `driver` is `{ go, run, click, drag, wheel, press, type,
 * resize }` (run takes a function body and awaits the promise it returns) and `openTab()`
 * gives a second driver (with `close`) for reopening links. Returns a line for the log.
 */
export async function monkeyRun({ driver, openTab, url, events, seed, checkEvery = CHECK_EVERY, extraErrors = () => [] }) {
  await driver.go(url);
  await framesDrawn(driver, 2);
  await driver.run(WATCH_ERRORS);
  const random = generator(seed);
  const size = { current: driver.size };
  const log = [];
  const started = Date.now();
  let reopened = 0;
  const links = new Set();
  let seen = await driver.run(ASK_STATE, { type: "qp:get" });
  const lessons = seen.lessons.split(",");
  const fail = (what) => {
    throw new Error(`${what}\n#   seed ${seed}, events so far:\n${log.map((e, i) => `#   ${i + 1}. ${e}`).slice(-checkEvery).join("\n")}`);
  };
  for (let i = 1; i <= events; i++) {
    const t0 = Date.now();
    log.push(await act(driver, random, lessons, size, Object.entries(seen.widgets)));
    await driver.run(SETTLE);
    if (process.env.QP_DEBUG) console.log(`# ${i}. ${log[log.length - 1]} (${Date.now() - t0} ms)`);
    seen = await driver.run(ASK_STATE, { type: "qp:get" });
    if (seen.state === "error") fail(`the page shows its error screen: ${seen.error.replace(/\s+/g, " ").trim()}`);
    const errors = [...extraErrors(), ...seen.errors];
    if (errors.length > 0) fail(`page error: ${errors[0]}`);
    if (!seen.answer) fail("the page did not answer qp:get within 5 s");
    links.add(seen.answer.link);
    if (NOT_FINITE.test(seen.answer.link)) fail(`a non-finite number in the link: ${seen.answer.link}`);
    const bad = seen.answer.values.find((v) => NOT_FINITE.test(v));
    if (bad) fail(`a non-finite number in the values: ${bad}`);
    if (i % checkEvery === 0 || i === events) {
      const { answer } = await driver.run(ASK_STATE, { type: "qp:pause" });
      const link = answer.link;
      const again = await openTab(size.current);
      try {
        await again.go(`${url.replace(/#.*$/, "")}#${link}`);
        await framesDrawn(again, 2);
        const back = await again.run(ASK_STATE, { type: "qp:get" });
        if (back.state === "error") fail(`the link ${link} reopens on the error screen: ${back.error}`);
        // A link's notes are console warnings: seen where the driver hears the console.
        if (again.notes && again.notes.length > 0) fail(`the link ${link} reopens with notes: ${again.notes.join("; ")}`);
        if (!back.answer || back.answer.link !== link) fail(`the link ${link} reopens as ${back.answer && back.answer.link}`);
      } finally {
        await again.close();
      }
      reopened++;
    }
  }
  // Events that reach the page change its state: a run whose link never moved drove nothing.
  if (events >= 10 && links.size < 3) fail(`the events reached ${links.size} link(s) only`);
  const seconds = (Date.now() - started) / 1000;
  return `${links.size} links, ${events} events in ${seconds.toFixed(1)} s (${(events / seconds).toFixed(1)} events/s), seed ${seed}, ${reopened} links reopened, 0 failures`;
}

/** A monkey driver over a Playwright page. */
function playwrightDriver(page, size) {
  return {
    size,
    notes: [],
    go: (url) => page.goto(url),
    run: (body, ...args) => page.evaluate(`(function () {${body}}).apply(null, ${JSON.stringify(args)})`),
    click: (x, y) => page.mouse.click(x, y),
    drag: (x0, y0, x1, y1) => mouseDrag(page.mouse, x0, y0, x1, y1),
    async wheel(x, y, dy) {
      await page.mouse.move(x, y);
      await page.mouse.wheel(0, dy);
    },
    press: (key) => page.keyboard.press(key),
    type: (text) => page.keyboard.type(text),
    resize: (width, height) => page.setViewportSize({ width, height }),
    close: () => page.close(),
  };
}

export async function monkeySuite(URL_BASE, check) {
  const browser = await launch("webgl2", { width: 800, height: 500 });
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, new URL(URL_BASE).origin);
    await check(`monkey: ${EVENTS} random events in the page (seed ${SEED}) break nothing, and its link reopens as itself`, async () => {
      const line = await monkeyRun({
        driver: playwrightDriver(page, [800, 500]),
        async openTab([width, height]) {
          const again = await browser.context.newPage();
          await again.setViewportSize({ width, height });
          const driver = playwrightDriver(again, [width, height]);
          again.on("console", (m) => m.text().includes("share link") && driver.notes.push(m.text()));
          return driver;
        },
        url: `${URL_BASE}#v=1&l=rotate&p=1`,
        events: EVENTS,
        seed: SEED,
        extraErrors: () => problems.pageErrors,
      });
      console.log(`# monkey (page): ${line}`);
      assert(problems.consoleErrors.length === 0, `console errors: ${problems.consoleErrors.slice(0, 3)}`);
    });
  } finally {
    await browser.close();
  }
}
