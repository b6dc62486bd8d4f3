// Fresh page loads, counting the loads that end on the page's crash screen, and the starts
// that stopped before their first frame and were started again by the page (its one
// restart; docs/testing.md). In WebKitGTK (Debian's MiniBrowser driven by WebKitWebDriver,
// plain W3C WebDriver over HTTP), with QP_ENGINE=firefox in Debian's Firefox ESR
// (puppeteer-core over WebDriver BiDi, engines.mjs), or with QP_ENGINE=chromium in Debian's
// Chromium (Playwright, WebGL2 on SwiftShader).
//
//   QP_URL=http://127.0.0.1:8080/ xvfb-run -a node tests/browser/loads.mjs 200
//   QP_ENGINE=firefox QP_URL=http://127.0.0.1:8080/ xvfb-run -a node tests/browser/loads.mjs 200
//   QP_ENGINE=chromium QP_URL=http://127.0.0.1:8080/ node tests/browser/loads.mjs 200
//
// Each load is about:blank, then a lesson link (`#v=1&l=<lesson>`, the lessons in turn), then
// waits for `data-frames` on the canvas (drawn) or `data-state="error"` on the body (the crash
// screen). Exits 1 if any load ended on the crash screen or drew nothing.
// Env: QP_URL (the page), QP_ENGINE (webkit, the default, firefox or chromium), QP_WEBKIT_DRIVER and
// QP_MINIBROWSER (WebKit's binaries, webdriver.mjs), QP_CHROMIUM (lib.mjs), QP_LESSONS (comma
// separated ids), QP_LOAD_TIMEOUT_MS (per load, default 60000), QP_FRAMES (frames to wait for,
// default 1), QP_NEW_SESSION_EVERY (a new browser every K loads, default 0: one for all; a new
// WebKit per load hung at session creation in two of three runs, so the default keeps one).
// QP_LOADS_ALLOWED: how many loads may fail (crash screen or no frame) and the run still pass,
// default 0 (`cargo xtask test` allows 1 of 30 for WebKit's known fault, docs/testing.md).
// Env knobs of JavaScriptCore (JSC_*) reach WebKit's web process through the driver's environment.
import { MINIBROWSER, requireWebKit, sleep, startDriver } from "./webdriver.mjs";
import { CHROMIUM, launch } from "./lib.mjs";
import { openEngine } from "./engines.mjs";

const BASE = process.env.QP_URL || "http://127.0.0.1:8080/";
const N = Number(process.argv[2] || 30);
// The registry's ids in its order (crates/qp-app/src/lessons/mod.rs; a test of qp-app checks this list).
const LESSONS = (process.env.QP_LESSONS || "complex,algebra,rotate,polar,compose,interpolate,represent,sphere3,cost,stability,exercises").split(",");
const LOAD_TIMEOUT_MS = Number(process.env.QP_LOAD_TIMEOUT_MS || 60000);
const FRAMES = Number(process.env.QP_FRAMES || 1);
const NEW_SESSION_EVERY = Number(process.env.QP_NEW_SESSION_EVERY || 0);
const ENGINE = process.env.QP_ENGINE || "webkit";
const ALLOWED = Number(process.env.QP_LOADS_ALLOWED || 0);

if (!Number.isInteger(N) || N < 1) {
  console.error("usage: node loads.mjs N   (QP_URL=http://host:port/, QP_ENGINE=webkit|firefox|chromium)");
  process.exit(2);
}
if (!["webkit", "firefox", "chromium"].includes(ENGINE)) {
  console.error(`QP_ENGINE: webkit, firefox or chromium, not ${ENGINE}`);
  process.exit(2);
}
if (ENGINE === "webkit") requireWebKit();

// One browser, opened and closed per session, that goes to a URL and runs the probe.
async function webkitBrowser() {
  const driver = await startDriver(LOAD_TIMEOUT_MS + 30000);
  return {
    name: `WebKitWebDriver on ${driver.url}, ${MINIBROWSER}`,
    async open() {
      const session = await driver.newSession();
      return {
        go: (url) => driver.call("POST", `/session/${session}/url`, { url }),
        probe: () => driver.run(session, PROBE),
        close: () => driver.call("DELETE", `/session/${session}`).catch(() => {}),
      };
    },
    stop: () => driver.stop(),
  };
}

async function chromiumBrowser() {
  return {
    name: `${CHROMIUM} (WebGL2)`,
    async open() {
      const browser = await launch("webgl2");
      const page = await browser.context.newPage();
      return {
        go: (url) => page.goto(url, { timeout: LOAD_TIMEOUT_MS }),
        probe: () => page.evaluate(`(() => {${PROBE}})()`),
        close: () => browser.close().catch(() => {}),
      };
    },
    stop() {},
  };
}

async function firefoxBrowser() {
  let browser = null;
  return {
    name: "Firefox ESR (puppeteer-core over WebDriver BiDi)",
    async open() {
      browser = await openEngine("firefox", { timeoutMs: LOAD_TIMEOUT_MS + 30000 });
      const tab = await browser.tab();
      return {
        go: (url) => tab.go(url),
        probe: () => tab.run(PROBE),
        close: () => browser.stop(),
      };
    },
    stop() {},
  };
}

const engine = await { webkit: webkitBrowser, firefox: firefoxBrowser, chromium: chromiumBrowser }[ENGINE]();

const PROBE = `
  const c = document.getElementById("qp-canvas");
  const d = document.getElementById("qp-error-detail");
  return {
    href: location.href,
    state: document.body ? document.body.dataset.state || "" : "",
    frames: Number(c && c.dataset.frames || 0),
    backend: c ? c.dataset.backend || "" : "",
    detail: d ? d.textContent : "",
    // Set by a diagnostic script, when the page under test has one: the error's stack.
    stack: document.documentElement.dataset.qpStack || "",
    // The page's second start of this link (web/loader.js): the first stopped before drawing.
    restarted: document.body ? document.body.dataset.restartedAtStart || "" : "",
  };`;

async function load(session, url) {
  await session.go("about:blank");
  const start = Date.now();
  await session.go(url);
  for (let failures = 0; ; ) {
    let p;
    try {
      p = await session.probe();
      failures = 0;
    } catch (e) {
      // A probe that lands mid-navigation can fail ("Could not parse script result"): again.
      if (++failures > 20 || Date.now() - start > LOAD_TIMEOUT_MS) throw e;
      await sleep(100);
      continue;
    }
    const ms = Date.now() - start;
    if (p.state === "error") return { ok: false, ms, ...p };
    if (p.frames >= FRAMES) return { ok: true, ms, ...p };
    if (ms > LOAD_TIMEOUT_MS) return { ok: false, ms, timeout: true, ...p };
    await sleep(50);
  }
}

let session = null;
const crashes = [];
const timeouts = [];
let drawn = 0;
let restarted = 0;
const started = Date.now();
const backends = new Set();
try {
  console.log(`${engine.name}, ${N} loads of ${BASE}`);
  const jsc = Object.entries(process.env).filter(([k]) => k.startsWith("JSC_"));
  if (jsc.length) console.log(`JSC knobs: ${jsc.map(([k, v]) => `${k}=${v}`).join(" ")}`);
  for (let i = 0; i < N; i++) {
    if (!session || (NEW_SESSION_EVERY && i % NEW_SESSION_EVERY === 0)) {
      if (session) await session.close();
      session = await engine.open();
    }
    const lesson = LESSONS[i % LESSONS.length];
    const url = `${BASE.replace(/#.*$/, "")}#v=1&l=${lesson}`;
    let r;
    try {
      r = await load(session, url);
    } catch (e) {
      // The web process itself may have died: count it, and go on in a fresh browser.
      r = { ok: false, ms: 0, state: "driver-error", detail: String(e.message || e), frames: 0 };
      await session.close();
      session = null;
    }
    if (r.backend) backends.add(r.backend);
    if (r.restarted) {
      restarted++;
      console.log(`load ${i + 1} (${lesson}): stopped before its first frame, started again by the page`);
    }
    if (r.ok) {
      drawn++;
    } else if (r.timeout) {
      timeouts.push({ i, lesson, ...r });
      console.log(`load ${i + 1} (${lesson}): no frame after ${r.ms} ms (state "${r.state}")`);
    } else {
      crashes.push({ i, lesson, ...r });
      console.log(`load ${i + 1} (${lesson}): CRASH after ${r.ms} ms, frames ${r.frames}: ${r.detail}`);
      if (r.stack) console.log(`  stack:\n${r.stack.replace(/^/gm, "    ")}`);
    }
    if ((i + 1) % 10 === 0) {
      const s = ((Date.now() - started) / 1000).toFixed(0);
      console.log(`${i + 1}/${N} loads, ${restarted} restarted, ${crashes.length} crashes, ${timeouts.length} timeouts, ${s} s`);
    }
  }
} finally {
  if (session) await session.close();
  engine.stop();
}
const seconds = ((Date.now() - started) / 1000).toFixed(0);
console.log(
  `done: ${N} loads, ${drawn} drawn, ${restarted} restarted at start, ${crashes.length} crashes, ${timeouts.length} timeouts in ${seconds} s (backend ${[...backends].join(",") || "?"})`,
);
const failed = crashes.length + timeouts.length;
if (failed && failed <= ALLOWED) console.log(`${failed} failed load(s), within the ${ALLOWED} allowed (QP_LOADS_ALLOWED)`);
process.exit(failed > ALLOWED ? 1 : 0);
