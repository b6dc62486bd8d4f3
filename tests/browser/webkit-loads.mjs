// Fresh page loads in WebKitGTK (Debian's MiniBrowser driven by WebKitWebDriver), counting
// the loads that end on the page's crash screen, and the starts that stopped before their
// first frame and were started again by the page (its one restart; docs/testing.md).
//
//   QP_URL=http://127.0.0.1:8080/ xvfb-run -a node tests/browser/webkit-loads.mjs 200
//
// Each load is about:blank, then a lesson link (`#v=1&l=<lesson>`, the lessons in turn), then
// waits for `data-frames` on the canvas (drawn) or `data-state="error"` on the body (the crash
// screen). Plain W3C WebDriver over HTTP: no dependency. Exits 1 if any load ended on the
// crash screen or drew nothing.
// Env: QP_URL (the page), QP_WEBKIT_DRIVER, QP_MINIBROWSER (the binaries), QP_LESSONS (comma
// separated ids), QP_LOAD_TIMEOUT_MS (per load, default 60000), QP_FRAMES (frames to wait for,
// default 1), QP_NEW_SESSION_EVERY (a new browser every K loads, default 0: one for all; a new
// browser per load hung at session creation in two of three runs, so the default keeps one).
// Env knobs of JavaScriptCore (JSC_*) reach the web process through the driver's environment.
import { spawn } from "node:child_process";
import fs from "node:fs";
import net from "node:net";

const BASE = process.env.QP_URL || "http://127.0.0.1:8080/";
const N = Number(process.argv[2] || 30);
const DRIVER = process.env.QP_WEBKIT_DRIVER || "/usr/bin/WebKitWebDriver";
const MINIBROWSER =
  process.env.QP_MINIBROWSER ||
  ["/usr/lib/x86_64-linux-gnu/webkitgtk-6.0/MiniBrowser", "/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser"].find((p) =>
    fs.existsSync(p),
  );
// The registry's ids (crates/qp-app/src/lessons/mod.rs); the canvas's data-lessons says them too.
const LESSONS = (process.env.QP_LESSONS || "rotate,complex,algebra,polar,compose,interpolate,represent,sphere3,cost,stability,exercises").split(",");
const LOAD_TIMEOUT_MS = Number(process.env.QP_LOAD_TIMEOUT_MS || 60000);
const FRAMES = Number(process.env.QP_FRAMES || 1);
const NEW_SESSION_EVERY = Number(process.env.QP_NEW_SESSION_EVERY || 0);

if (!Number.isInteger(N) || N < 1) {
  console.error("usage: node webkit-loads.mjs N   (QP_URL=http://host:port/)");
  process.exit(2);
}
if (!MINIBROWSER) {
  console.error("no MiniBrowser found: apt-get install webkit2gtk-driver (or set QP_MINIBROWSER)");
  process.exit(2);
}
if (!process.env.DISPLAY && !process.env.WAYLAND_DISPLAY) {
  console.error("no display: run under xvfb-run -a");
  process.exit(2);
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
    s.on("error", reject);
  });
}

const port = await freePort();
const driverLog = fs.createWriteStream(process.env.QP_DRIVER_LOG || "/dev/null");
const driver = spawn(DRIVER, [`--port=${port}`, "--host=127.0.0.1"], { stdio: ["ignore", "pipe", "pipe"] });
driver.stdout.pipe(driverLog);
driver.stderr.pipe(driverLog);
const wd = `http://127.0.0.1:${port}`;

async function call(method, path, body) {
  const r = await fetch(wd + path, {
    method,
    headers: { "Content-Type": "application/json" },
    body: body === undefined ? undefined : JSON.stringify(body),
    // A browser that never answers fails the load instead of hanging the loop.
    signal: AbortSignal.timeout(LOAD_TIMEOUT_MS + 30000),
  });
  const json = await r.json().catch(() => ({}));
  if (!r.ok) throw new Error(`${method} ${path}: HTTP ${r.status} ${JSON.stringify(json.value || json).slice(0, 300)}`);
  return json.value;
}

async function waitForDriver() {
  for (let i = 0; i < 100; i++) {
    try {
      await call("GET", "/status");
      return;
    } catch (_) {
      await sleep(100);
    }
  }
  throw new Error("WebKitWebDriver did not start");
}

async function newSession() {
  const value = await call("POST", "/session", {
    capabilities: {
      alwaysMatch: {
        "webkitgtk:browserOptions": { binary: MINIBROWSER, args: ["--automation"] },
      },
    },
  });
  return value.sessionId;
}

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
  await call("POST", `/session/${session}/url`, { url: "about:blank" });
  const start = Date.now();
  await call("POST", `/session/${session}/url`, { url });
  for (let failures = 0; ; ) {
    let p;
    try {
      p = await call("POST", `/session/${session}/execute/sync`, { script: PROBE, args: [] });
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
  await waitForDriver();
  console.log(`WebKitWebDriver on ${wd}, ${MINIBROWSER}, ${N} loads of ${BASE}`);
  const jsc = Object.entries(process.env).filter(([k]) => k.startsWith("JSC_"));
  if (jsc.length) console.log(`JSC knobs: ${jsc.map(([k, v]) => `${k}=${v}`).join(" ")}`);
  for (let i = 0; i < N; i++) {
    if (!session || (NEW_SESSION_EVERY && i % NEW_SESSION_EVERY === 0)) {
      if (session) await call("DELETE", `/session/${session}`).catch(() => {});
      session = await newSession();
    }
    const lesson = LESSONS[i % LESSONS.length];
    const url = `${BASE.replace(/#.*$/, "")}#v=1&l=${lesson}`;
    let r;
    try {
      r = await load(session, url);
    } catch (e) {
      // The web process itself may have died: count it, and go on in a fresh browser.
      r = { ok: false, ms: 0, state: "driver-error", detail: String(e.message || e), frames: 0 };
      await call("DELETE", `/session/${session}`).catch(() => {});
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
  if (session) await call("DELETE", `/session/${session}`).catch(() => {});
  driver.kill();
}
const seconds = ((Date.now() - started) / 1000).toFixed(0);
console.log(
  `done: ${N} loads, ${drawn} drawn, ${restarted} restarted at start, ${crashes.length} crashes, ${timeouts.length} timeouts in ${seconds} s (backend ${[...backends].join(",") || "?"})`,
);
process.exit(crashes.length || timeouts.length ? 1 : 0);
