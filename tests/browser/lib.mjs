// Shared helpers for the browser suites: launching Debian's Chromium and reading screenshots.
import { chromium } from "playwright-core";
import { PNG } from "pngjs";
import fs from "node:fs";
import http from "node:http";
import os from "node:os";
import path from "node:path";

export const CHROMIUM = process.env.QP_CHROMIUM || "/usr/bin/chromium";

const BASE_FLAGS = [
  "--headless",
  "--no-sandbox",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

// WebGPU on SwiftShader: all five are needed, with only the first two the canvas stays blank.
const WEBGPU_FLAGS = [
  "--enable-unsafe-webgpu",
  "--use-webgpu-adapter=swiftshader",
  "--enable-features=Vulkan",
  "--use-vulkan=swiftshader",
  "--use-angle=swiftshader",
];

/**
 * Launches Chromium for `backend` ("webgl2", "webgpu" or "none") with a fresh profile (viewport in
 * CSS pixels); `device` adds Playwright's context options (`isMobile`, `hasTouch`, `reducedMotion`),
 * `flags` more command-line switches.
 */
export async function launch(backend, viewport = { width: 1280, height: 800 }, deviceScaleFactor = 1, device = {}, flags = []) {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), "qp-chromium-"));
  const args = [...BASE_FLAGS, ...flags];
  if (backend === "webgpu") args.push(...WEBGPU_FLAGS);
  if (backend === "none") args.push("--disable-3d-apis", "--disable-webgl", "--disable-webgpu");
  // Playwright's deviceScaleFactor alone changes devicePixelRatio but not the compositor's
  // scale: a ResizeObserver's devicePixelContentBoxSize (eframe's canvas size) stays in CSS
  // pixels, so the page would draw at a third of a phone's resolution. A real phone's scale:
  if (deviceScaleFactor !== 1) args.push(`--force-device-scale-factor=${deviceScaleFactor}`);
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args,
    viewport,
    deviceScaleFactor,
    // Each suite sees the server's files: the page's service worker (web/sw.js) is the
    // offline suite's, which allows it.
    serviceWorkers: "block",
    ...device,
  });
  return {
    context,
    async close() {
      await context.close();
      fs.rmSync(userDataDir, { recursive: true, force: true });
    },
  };
}

const TYPES = { ".html": "text/html; charset=utf-8", ".js": "text/javascript", ".mjs": "text/javascript", ".wasm": "application/wasm", ".css": "text/css", ".svg": "image/svg+xml", ".png": "image/png", ".webmanifest": "application/manifest+json" };

/**
 * The suites' one static server, on 127.0.0.1 with a port the OS chooses: `pages` maps a
 * path to a function giving the HTML it answers, `dirs` a path prefix to a directory whose
 * files it serves (nothing outside it; the prefix alone gives its index.html). Resolves to
 * the server and its origin, named by `host` ("localhost" is another origin than the
 * playground's 127.0.0.1 on the same machine); `headers` go with every answer.
 */
export function serve({ pages = {}, dirs = {}, host = "127.0.0.1", headers = {} }) {
  const roots = Object.entries(dirs).map(([prefix, dir]) => [prefix, path.resolve(dir)]);
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, "http://x");
    // Browsers ask every origin for one; a 404 would be a console error the suites count.
    if (url.pathname === "/favicon.ico") {
      res.writeHead(204);
      return res.end();
    }
    const page = pages[url.pathname];
    if (page) {
      res.writeHead(200, { "Content-Type": url.pathname.endsWith(".js") ? TYPES[".js"] : TYPES[".html"], ...headers });
      return res.end(page());
    }
    for (const [prefix, dir] of roots) {
      if (!url.pathname.startsWith(prefix)) continue;
      const file = path.join(dir, path.normalize("/" + (url.pathname.slice(prefix.length) || "index.html")));
      if (!file.startsWith(dir) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) continue;
      res.writeHead(200, { "Content-Type": TYPES[path.extname(file)] || "application/octet-stream", ...headers });
      return fs.createReadStream(file).pipe(res);
    }
    res.writeHead(404);
    res.end();
  });
  return new Promise((resolve) => server.listen(0, "127.0.0.1", () => resolve([server, `http://${host}:${server.address().port}`])));
}

/** Throws `message` unless `cond`. */
export function assert(cond, message) {
  if (!cond) throw new Error(message);
}

/**
 * A runner of named checks that prints `ok - name (t s)` or `not ok - name: why (t s)`;
 * `skip()` true fails a check without running it. `summary()` is the suite's last line.
 */
export function checks(skip = () => false) {
  const counts = { passed: 0, failed: 0 };
  async function check(name, fn) {
    if (skip()) {
      counts.failed++;
      console.log(`not ok - ${name}: skipped, the page did not start`);
      return;
    }
    const start = Date.now();
    const took = () => `(${((Date.now() - start) / 1000).toFixed(1)} s)`;
    try {
      await fn();
      counts.passed++;
      console.log(`ok - ${name} ${took()}`);
    } catch (e) {
      counts.failed++;
      console.log(`not ok - ${name}: ${e && e.message ? e.message : e} ${took()}`);
    }
  }
  return { check, counts, summary: () => `${counts.passed} passed, ${counts.failed} failed` };
}

/** Watches a page for console errors, page errors and requests to other origins. */
export function watch(page, origin) {
  const problems = { consoleErrors: [], pageErrors: [], foreign: [] };
  page.on("console", (m) => {
    if (m.type() === "error") problems.consoleErrors.push(m.text());
  });
  page.on("pageerror", (e) => problems.pageErrors.push(String(e)));
  page.on("request", (r) => {
    const u = new URL(r.url());
    if (!["data:", "blob:"].includes(u.protocol) && u.origin !== origin) problems.foreign.push(r.url());
  });
  return problems;
}

/** Waits until the app has drawn at least `n` frames. */
export async function waitForFrames(page, n, timeout = 60000) {
  // Resolves early on the error screen, so a broken page fails fast with its message.
  await page.waitForFunction(
    (n) =>
      document.body.dataset.state === "error" ||
      Number(document.getElementById("qp-canvas")?.dataset.frames || 0) >= n,
    n,
    { timeout },
  );
  const state = await page.evaluate(() => document.body.dataset.state);
  if (state === "error") {
    const text = await page.textContent("#qp-error");
    throw new Error(`the page shows its error screen: ${text.replace(/\s+/g, " ").trim()}`);
  }
}

/**
 * Where the page's accessibility tree (#qp-a11y, each element over its widget) has the
 * element of `role` named `name` (exactly; any name when omitted): [x, y, width, height] in
 * CSS pixels, waiting for it up to `timeout`. The lesson's pictures are `main`, its controls
 * the region "Controls".
 */
export async function boxOf(page, role, name, timeout = 30000) {
  const el = page.locator("#qp-a11y").getByRole(role, name === undefined ? {} : { name, exact: true }).first();
  await el.waitFor({ state: "attached", timeout });
  const b = await el.boundingBox();
  assert(b, `the tree's ${role} "${name}" has no box`);
  return [b.x, b.y, b.width, b.height];
}

/** The same, or null at once when the tree has no such element. */
export async function boxIfAny(page, role, name) {
  const el = page.locator("#qp-a11y").getByRole(role, name === undefined ? {} : { name, exact: true });
  return (await el.count()) ? boxOf(page, role, name) : null;
}

/**
 * Runs in the page (WebDriver's scripts, where there is no getByRole): each named element of
 * `doc`'s accessibility tree by its name as a screen reader reads it (aria-labelledby's
 * texts, aria-label or its text), with its box; "qp:picture" the `main` landmark and
 * "qp:panel" the controls region. Pass it as `(${treeBoxes})(document)`.
 */
export function treeBoxes(doc) {
  const out = {};
  const root = doc.getElementById("qp-a11y");
  if (!root) return out;
  const text = (el) => (el ? el.textContent.trim() : "");
  const nameOf = (el) => {
    const by = el.getAttribute("aria-labelledby");
    if (by) return by.split(" ").map((id) => text(doc.getElementById(id))).join(" ").trim();
    return el.getAttribute("aria-label") || text(el);
  };
  for (const el of root.querySelectorAll("button, input, [role=img], [role=main], [role=region]")) {
    const r = el.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) continue;
    const role = el.getAttribute("role");
    const key = role === "main" ? "qp:picture" : role === "region" ? "qp:panel" : nameOf(el);
    if (key && !(key in out)) out[key] = [r.x, r.y, r.width, r.height];
  }
  return out;
}

/** Clicks the middle of the tree's element of `role` named `label`, as a pointer would. */
export async function press(page, label, role = "button", timeout = 30000) {
  const [x, y, w, h] = await boxOf(page, role, label, timeout);
  await page.mouse.click(x + w / 2, y + h / 2);
}

export async function frameCount(page) {
  return Number(await page.getAttribute("#qp-canvas", "data-frames"));
}

/** Waits until the app has drawn no frame for `ms`; throws after `timeout`. */
export async function quiet(page, ms, timeout) {
  const end = Date.now() + timeout;
  let last = await frameCount(page);
  let since = Date.now();
  while (Date.now() - since < ms) {
    if (Date.now() > end) throw new Error(`still drawing after ${timeout / 1000} s without input`);
    await page.waitForTimeout(100);
    const now = await frameCount(page);
    if (now !== last) {
      last = now;
      since = Date.now();
    }
  }
}

/** A screenshot once the picture has settled (no frame for 300 ms). */
export async function stillShot(page) {
  await quiet(page, 300, 15000);
  return decode(await page.screenshot({ timeout: 90000 }));
}

/**
 * Space, at least `ms` of play with at least three new frames, Space again. Fails if play does not animate.
 * Paused before any screenshot: a software GPU drawing continuously can starve Chromium's
 * compositor on a loaded machine, and the picture to compare is the one that stays.
 */
export async function playFor(page, ms) {
  const before = await frameCount(page);
  await page.keyboard.press("Space");
  await page.waitForTimeout(ms);
  await page.waitForFunction(
    (n) => Number(document.getElementById("qp-canvas").dataset.frames) >= n,
    before + 3,
    { timeout: 30000 },
  );
  await page.keyboard.press("Space");
}
export function decode(pngBuffer) {
  return PNG.sync.read(pngBuffer);
}

/** Fraction of pixels in a rectangle (fractions of the image) that differ from `bg` by more than `tol`. */
export function coverage(img, [x0, y0, x1, y1], bg, tol = 12) {
  let differ = 0;
  let total = 0;
  for (let y = Math.floor(y0 * img.height); y < Math.floor(y1 * img.height); y++) {
    for (let x = Math.floor(x0 * img.width); x < Math.floor(x1 * img.width); x++) {
      const i = (y * img.width + x) * 4;
      total++;
      if (Math.abs(img.data[i] - bg[0]) > tol || Math.abs(img.data[i + 1] - bg[1]) > tol || Math.abs(img.data[i + 2] - bg[2]) > tol) differ++;
    }
  }
  return differ / total;
}

export function pixel(img, x, y) {
  const i = (y * img.width + x) * 4;
  return [img.data[i], img.data[i + 1], img.data[i + 2]];
}

/** Number of pixels that differ by more than `tol` in any channel between two same-size images. */
export function changedPixels(a, b, tol = 12) {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (Math.abs(a.data[i] - b.data[i]) > tol || Math.abs(a.data[i + 1] - b.data[i + 1]) > tol || Math.abs(a.data[i + 2] - b.data[i + 2]) > tol) n++;
  }
  return n;
}

/**
 * Waits until `count()` (a frame counter) stays the same for `ms`, then checks that it stays so
 * for `hold` more: what "it sleeps" means for a frame that may still finish a frame or two
 * (a pause, a hover fade, the still picture it keeps for printing, the accessibility tree a
 * last frame skipped, up to 500 ms later: hence `ms` above that). Throws with `what`.
 */
export async function settles(count, what, ms = 700, hold = 800, timeout = 6000) {
  const end = Date.now() + timeout;
  let last = await count();
  let since = Date.now();
  while (Date.now() - since < ms) {
    if (Date.now() > end) throw new Error(`${what}: frames still drawn after ${timeout / 1000} s`);
    await new Promise((r) => setTimeout(r, 100));
    const now = await count();
    if (now !== last) {
      last = now;
      since = Date.now();
    }
  }
  await new Promise((r) => setTimeout(r, hold));
  const after = await count();
  if (after > last) throw new Error(`${what}: ${last} → ${after} frames`);
}

/** Posts `message` to the page itself (as a host would to its frame) and resolves with its answer. */
export async function selfAsk(page, message) {
  return page.evaluate(
    (message) =>
      new Promise((resolve, reject) => {
        const id = Math.random();
        const timer = setTimeout(() => reject(new Error(`no answer to ${message.type}`)), 5000);
        window.addEventListener("message", function onMessage(e) {
          if (e.data && e.data.id === id && (e.data.type === "qp:state" || e.data.type === "qp:done")) {
            window.removeEventListener("message", onMessage);
            clearTimeout(timer);
            resolve(e.data);
          }
        });
        window.postMessage({ ...message, id }, window.location.origin);
      }),
    message,
  );
}

/** A mouse drag in three steps, with Playwright's or puppeteer's `page.mouse` (the same calls). */
export async function mouseDrag(mouse, x0, y0, x1, y1) {
  await mouse.move(x0, y0);
  await mouse.down();
  await mouse.move(x1, y1, { steps: 3 });
  await mouse.up();
}
