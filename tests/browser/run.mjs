// Browser end-to-end suite: the built page (dist/) in Debian's headless Chromium, both backends.
// Prints one line per check and ends with `N passed, M failed`.
import { checks, launch, watch, waitForFrames, decode, coverage, pixel, changedPixels, frameCount, quiet, stillShot, playFor, assert, boxOf } from "./lib.mjs";
import { shareSuite } from "./share.mjs";
import { mobileSuite } from "./mobile.mjs";
import { revealSuite } from "./reveal.mjs";
import { printSuite } from "./print.mjs";
import { hostSuite } from "./host.mjs";
import { embedsSuite } from "./embeds.mjs";
import { soakSuite } from "./soak.mjs";
import { monkeySuite } from "./monkey.mjs";
import { a11ySuite } from "./a11y.mjs";
import { courseSuite, offlineSuite } from "./course.mjs";

const URL_BASE = process.env.QP_URL || "http://127.0.0.1:8080/";
const ORIGIN = new URL(URL_BASE).origin;
let skipRest = false;
const { check, counts, summary } = checks(() => skipRest);

async function suite(backend, expectedName) {
  const browser = await launch(backend);
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, ORIGIN);
    const favicon = [];
    page.on("response", (r) => {
      if (r.url().endsWith("favicon.svg")) favicon.push(r.status());
    });
    await check(`${backend}: first frame is drawn`, async () => {
      await page.goto(URL_BASE);
      try {
        await waitForFrames(page, 2);
      } catch (e) {
        skipRest = true;
        throw e;
      }
    });
    await check(`${backend}: the side panel's backend is ${expectedName}`, async () => {
      const b = await page.getAttribute("#qp-canvas", "data-backend");
      assert(b === expectedName, `data-backend is ${b}`);
    });
    await check(`${backend}: title, favicon, loading screen gone`, async () => {
      assert((await page.title()).includes("Quaternion Playground"), "title");
      assert(favicon.includes(200), `favicon responses ${favicon}`);
      assert(await page.isHidden("#qp-loading"), "loading overlay still shown");
      assert(await page.isHidden("#qp-error"), "error shown");
    });
    let first;
    await check(`${backend}: the aeroplane is visible`, async () => {
      first = await stillShot(page);
      const bg = pixel(first, first.width - 5, first.height - 5);
      const c = coverage(first, [0.5, 0.25, 0.9, 0.75], bg);
      assert(c > 0.03, `only ${(c * 100).toFixed(2)}% of the viewport's middle differs from the background ${bg}`);
    });
    await check(`${backend}: play (space) turns the aeroplane`, async () => {
      await page.focus("#qp-canvas");
      await playFor(page, 800);
      const after = await stillShot(page);
      const n = changedPixels(first, after);
      assert(n > 500, `only ${n} pixels changed`);
    });
    // Every other lesson of the registry (the page lists it on the canvas), opened by link and
    // played through the postMessage API, as a host page would.
    const lessons = (await page.getAttribute("#qp-canvas", "data-lessons")).split(",");
    const animated = new Set((await page.getAttribute("#qp-canvas", "data-animated-lessons")).split(","));
    const say = (type) => page.evaluate((type) => new Promise((resolve) => {
      addEventListener("message", function answer(e) {
        if (e.data && e.data.request === type) { removeEventListener("message", answer); resolve(e.data); }
      });
      postMessage({ type }, location.origin);
    }), type);
    for (const id of lessons.filter((l) => l !== "rotate")) {
      await check(`${backend}: ${id} lesson draws${animated.has(id) ? " and plays" : ""}`, async () => {
        await page.evaluate((id) => { location.hash = `#v=1&l=${id}`; }, id);
        await page.waitForFunction((id) => document.getElementById("qp-canvas").dataset.lesson === id, id, { timeout: 30000 });
        await page.mouse.move(5, 5);
        const shown = await stillShot(page);
        const bg = pixel(shown, shown.width - 5, shown.height - 5);
        const c = coverage(shown, [0.3, 0.05, 1.0, 0.95], bg);
        assert(c > 0.03, `only ${(c * 100).toFixed(2)}% of the viewport differs from the background`);
        assert(changedPixels(first, shown) > 2000, "the picture did not change when switching lesson");
        if (!animated.has(id)) return;
        const before = await frameCount(page);
        await say("qp:play");
        await page.waitForTimeout(800);
        await page.waitForFunction((n) => Number(document.getElementById("qp-canvas").dataset.frames) >= n, before + 3, { timeout: 30000 });
        await say("qp:pause");
        const played = await stillShot(page);
        const n = changedPixels(shown, played);
        assert(n > 500, `play changed only ${n} pixels`);
      });
    }
    await check(`${backend}: paused and idle means no repaint`, async () => {
      // The last lesson was paused above; nothing moves and the mouse rests outside the canvas widgets.
      await page.mouse.move(5, 5);
      // On a loaded machine the frames asked for by the last clicks (egui's hover and
      // selection fades) can still be in flight: first wait, at most 15 s, for a quiet second.
      // A page that repaints continuously never gets one and fails here.
      await quiet(page, 1000, 15000);
      const a = await frameCount(page);
      await page.waitForTimeout(2000);
      const b = await frameCount(page);
      assert(b - a === 0, `${b - a} frames drawn in 2 s while idle`);
    });
    await check(`${backend}: no console error, page error or foreign request`, async () => {
      assert(problems.consoleErrors.length === 0, `console: ${problems.consoleErrors.join(" | ")}`);
      assert(problems.pageErrors.length === 0, `page: ${problems.pageErrors.join(" | ")}`);
      assert(problems.foreign.length === 0, `requests: ${problems.foreign.join(" ")}`);
    });
    await gpuLost(browser, backend);
    if (backend === "webgpu") await backendChoice(browser);
  } finally {
    skipRest = false;
    await browser.close();
  }
}

// The test keeps every WebGPU device the page asks for, to lose the last one as a GPU reset would.
function keepWebGpuDevices(page, destroyAtOnce = false) {
  return page.addInitScript((destroyAtOnce) => {
    if (!window.GPUAdapter) return;
    const request = GPUAdapter.prototype.requestDevice;
    GPUAdapter.prototype.requestDevice = async function (...args) {
      const device = await request.apply(this, args);
      window.__qpTestDevice = device;
      if (destroyAtOnce && !window.__qpTestDestroyed) {
        window.__qpTestDestroyed = true;
        setTimeout(() => device.destroy(), 0);
      }
      return device;
    };
  }, destroyAtOnce);
}

// A lost GPU: the WebGL2 context lost (WEBGL_lose_context), the WebGPU device destroyed.
async function loseGpu(page, backend) {
  await page.waitForFunction(() => document.getElementById("qp-canvas").dataset.started === "1", null, { timeout: 30000 });
  await page.evaluate((backend) => {
    if (backend === "webgpu") window.__qpTestDevice.destroy();
    else document.getElementById("qp-canvas").getContext("webgl2").getExtension("WEBGL_lose_context").loseContext();
  }, backend);
}

const SAFARI_UA = "Mozilla/5.0 (iPhone; CPU iPhone OS 26_4 like Mac OS X) AppleWebKit/605.1.15 (KHTML, like Gecko) Version/26.4 Mobile/15E148 Safari/604.1";

// WebGPU where the browser has it, WebGL2 in Safari's engine or when the link asks, and
// WebGL2 again when WebGPU fails at start; the side panel says why.
async function backendChoice(browser) {
  const open = async (link, { userAgent, destroyAtOnce } = {}) => {
    const page = await browser.context.newPage();
    const problems = watch(page, ORIGIN);
    if (userAgent) {
      const cdp = await browser.context.newCDPSession(page);
      await cdp.send("Emulation.setUserAgentOverride", { userAgent });
    }
    if (destroyAtOnce) await keepWebGpuDevices(page, true);
    await page.goto(URL_BASE + link);
    await page.waitForFunction(() => document.getElementById("qp-canvas").dataset.started === "1", null, { timeout: 60000 });
    await waitForFrames(page, 2);
    const seen = await page.evaluate(() => {
      const c = document.getElementById("qp-canvas");
      return { backend: c.dataset.backend, why: c.dataset.backendWhy || "", hash: location.hash, state: document.body.dataset.state };
    });
    return { page, problems, seen };
  };
  const link = "#v=1&l=compose&r=1,0,0,90;0,0,1,90&t=1.5";
  await check("webgpu: a link's gpu=webgl2 draws on WebGL2, says so, and keeps the key in the link", async () => {
    const { page, seen } = await open(`${link}&gpu=webgl2`);
    assert(seen.backend === "WebGL2" && /chosen by the link \(gpu=webgl2\)/.test(seen.why), JSON.stringify(seen));
    assert(seen.hash.includes("gpu=webgl2"), `link: ${seen.hash}`);
    await page.close();
  });
  await check("webgpu: Safari's engine gets WebGL2 by itself, and WebGPU when its link asks", async () => {
    const safari = await open(link, { userAgent: SAFARI_UA });
    assert(safari.seen.backend === "WebGL2" && /Safari/.test(safari.seen.why), JSON.stringify(safari.seen));
    await safari.page.close();
    const asked = await open(`${link}&gpu=webgpu`, { userAgent: SAFARI_UA });
    assert(asked.seen.backend === "WebGPU" && /gpu=webgpu/.test(asked.seen.why), JSON.stringify(asked.seen));
    await asked.page.close();
  });
  await check("webgpu: WebGPU lost at start gives way to WebGL2 in the same link, the side panel says why", async () => {
    const plain = await open(link);
    assert(plain.seen.backend === "WebGPU" && plain.seen.why === "", JSON.stringify(plain.seen));
    await plain.page.mouse.move(5, 5);
    const before = await stillShot(plain.page);
    await plain.page.close();
    const { page, problems, seen } = await open(link, { destroyAtOnce: true });
    assert(seen.backend === "WebGL2" && /WebGPU failed at start \(device lost/.test(seen.why), JSON.stringify(seen));
    assert(seen.hash === plain.seen.hash && seen.state === "running", `${seen.hash} against ${plain.seen.hash}`);
    await page.mouse.move(5, 5);
    const after = await stillShot(page);
    // The picture only: the side panel now says why.
    const [x, y, w, h] = (await boxOf(page, "main")).map(Math.round);
    let changed = 0;
    for (let j = y; j < y + h; j++) {
      for (let i = x; i < x + w; i++) {
        const k = 4 * (j * before.width + i);
        if ([0, 1, 2].some((c) => Math.abs(before.data[k + c] - after.data[k + c]) > 12)) changed++;
      }
    }
    assert(changed / (w * h) < 0.01, `${((100 * changed) / (w * h)).toFixed(2)} % of the picture differs from WebGPU's`);
    assert(problems.pageErrors.length === 0, `page: ${problems.pageErrors.join(" | ")}`);
    await page.close();
  });
}

async function gpuLost(browser, backend) {
  const page = await browser.context.newPage();
  await keepWebGpuDevices(page);
  const problems = watch(page, ORIGIN);
  const link = "#v=1&l=compose&r=1,0,0,90;0,0,1,90&t=1.5&c=0.9,0.3,6";
  await check(`${backend}: a lost GPU shows a notice and comes back by itself to the same picture and link`, async () => {
    await page.goto(URL_BASE + link);
    await waitForFrames(page, 2);
    await page.mouse.move(5, 5);
    const before = await stillShot(page);
    const hash = await page.evaluate(() => location.hash);
    // The notice is on the page while the app starts again.
    await page.evaluate(() => {
      window.__qpNotice = false;
      new MutationObserver(() => {
        if (!document.getElementById("qp-gpu-notice").hidden) window.__qpNotice = true;
      }).observe(document.getElementById("qp-gpu-notice"), { attributes: true });
    });
    await loseGpu(page, backend);
    await page.waitForFunction(() => document.body.dataset.restarts === "1" && document.body.dataset.state === "running", null, { timeout: 60000 });
    await waitForFrames(page, 2);
    assert(await page.evaluate(() => window.__qpNotice), "no notice was shown");
    const after = await stillShot(page);
    const changed = changedPixels(before, after) / (before.width * before.height);
    assert(changed < 0.005, `${(changed * 100).toFixed(2)} % of the pixels differ after the restart`);
    assert((await page.evaluate(() => location.hash)) === hash, `link ${hash} → ${await page.evaluate(() => location.hash)}`);
  });
  await check(`${backend}: a GPU lost four times in a minute gets the error screen and Reload, which restores the state`, async () => {
    const hash = await page.evaluate(() => location.hash);
    for (let k = 2; k <= 3; k++) {
      await loseGpu(page, backend);
      await page.waitForFunction((k) => document.body.dataset.restarts === String(k) && document.body.dataset.state === "running", k, { timeout: 60000 });
      await waitForFrames(page, 2);
    }
    await loseGpu(page, backend);
    await page.waitForFunction(() => document.body.dataset.state === "error", null, { timeout: 30000 });
    const reload = page.locator("#qp-error-reload");
    assert(await reload.isVisible(), "no Reload button");
    await Promise.all([page.waitForNavigation(), reload.click()]);
    await waitForFrames(page, 2);
    assert((await page.evaluate(() => location.hash)) === hash, "Reload lost the state");
    assert(problems.pageErrors.length === 0, `page: ${problems.pageErrors.join(" | ")}`);
  });
  await page.close();
}

async function noBackend() {
  const browser = await launch("none");
  try {
    const page = await browser.context.newPage();
    await check("no graphics: a readable message instead of a blank canvas", async () => {
      await page.goto(URL_BASE);
      await page.waitForFunction(() => document.body.dataset.state === "error", null, { timeout: 60000 });
      const text = await page.textContent("#qp-error");
      assert(/WebGPU/.test(text) && /WebGL2/.test(text), `message: ${text}`);
      assert(await page.isHidden("#qp-loading"), "loading overlay still shown");
    });
  } finally {
    await browser.close();
  }
}

async function panicScreen() {
  const browser = await launch("webgl2");
  try {
    const page = await browser.context.newPage();
    await check("panic: a panic in the app shows a readable message instead of a frozen canvas", async () => {
      // `?panic-test` makes the app panic on purpose a few frames after it started.
      await page.goto(URL_BASE + "?panic-test");
      await page.waitForFunction(() => document.body.dataset.state === "error", null, { timeout: 60000 });
      const title = await page.textContent("#qp-error-title");
      const detail = await page.textContent("#qp-error-detail");
      const advice = await page.textContent("#qp-error-try");
      assert(title === "The app stopped", `title: ${title}`);
      assert(detail.includes("deliberate panic"), `detail: ${detail}`);
      assert(/Reload the page/.test(advice), `advice: ${advice}`);
      assert(await page.isVisible("#qp-error"), "the message is not visible");
      assert((await page.evaluate(() => getComputedStyle(document.getElementById("qp-canvas")).visibility)) === "hidden", "the frozen canvas is still shown");
    });
    await check("panic at start: the page starts the app once more in the same link, says so, and draws", async () => {
      const again = await browser.context.newPage();
      const link = "?panic-test=start-once#v=1&l=compose";
      await again.goto(URL_BASE + link);
      await again.waitForFunction(() => Number(document.getElementById("qp-canvas").dataset.frames || 0) > 2, null, { timeout: 60000 });
      const seen = await again.evaluate(() => ({
        navigation: performance.getEntriesByType("navigation")[0].type,
        restarted: document.body.dataset.restartedAtStart,
        state: document.body.dataset.state,
        notice: document.getElementById("qp-gpu-notice").textContent,
        lesson: document.getElementById("qp-canvas").dataset.lesson,
        href: location.href,
      }));
      assert(seen.navigation === "reload", `not restarted: ${JSON.stringify(seen)}`);
      assert(["1", "drawn"].includes(seen.restarted) && seen.state === "running", JSON.stringify(seen));
      assert(/started again/.test(seen.notice), `notice: ${seen.notice}`);
      assert(seen.lesson === "compose" && seen.href.includes("panic-test=start-once"), JSON.stringify(seen));
      await again.close();
    });
    await check("panic at start, later again: the same link in the same tab gets its second chance each time", async () => {
      const tab = await browser.context.newPage();
      const link = URL_BASE + "?panic-test=start-once#v=1&l=sphere3";
      for (const round of [1, 2]) {
        await tab.goto("about:blank");
        await tab.goto(link);
        // Leave as soon as it draws: the restart must not depend on the page living on.
        await tab.waitForFunction(() => Number(document.getElementById("qp-canvas").dataset.frames || 0) > 0 || document.body.dataset.state === "error", null, { timeout: 60000 });
        const seen = await tab.evaluate(() => ({ state: document.body.dataset.state, restarted: document.body.dataset.restartedAtStart || "" }));
        assert(seen.state === "running" && seen.restarted !== "", `round ${round}: ${JSON.stringify(seen)}`);
      }
      await tab.close();
    });
    await check("panic at start twice: after its one restart the page shows the crash screen", async () => {
      const twice = await browser.context.newPage();
      await twice.goto(URL_BASE + "?panic-test=start");
      await twice.waitForFunction(() => document.body.dataset.state === "error", null, { timeout: 60000 });
      const navigation = await twice.evaluate(() => performance.getEntriesByType("navigation")[0].type);
      const title = await twice.textContent("#qp-error-title");
      assert(navigation === "reload", `the crash screen came without a restart (${navigation})`);
      assert(title === "The app stopped", `title: ${title}`);
      await twice.close();
    });
  } finally {
    await browser.close();
  }
}

// The suites in order; QP_ONLY=<name>[,<name>…] runs only those, while working on them.
const SUITES = {
  webgl2: () => suite("webgl2", "WebGL2"),
  webgpu: () => suite("webgpu", "WebGPU"),
  "no-gpu": noBackend,
  panic: panicScreen,
  share: () => shareSuite(URL_BASE, check),
  mobile: () => mobileSuite(URL_BASE, check),
  reveal: () => revealSuite(URL_BASE, check),
  print: () => printSuite(URL_BASE, check),
  host: () => hostSuite(URL_BASE, check),
  embeds: () => embedsSuite(URL_BASE, check),
  soak: () => soakSuite(URL_BASE, check),
  monkey: () => monkeySuite(URL_BASE, check),
  a11y: () => a11ySuite(URL_BASE, check),
  course: () => courseSuite(URL_BASE, check),
  offline: () => offlineSuite(check),
};
const only = process.env.QP_ONLY ? process.env.QP_ONLY.split(",") : Object.keys(SUITES);
const unknown = only.filter((name) => !SUITES[name]);
if (unknown.length > 0) {
  console.log(`not ok - QP_ONLY names no suite: ${unknown.join(", ")} (the suites: ${Object.keys(SUITES).join(", ")})`);
  process.exit(1);
}
for (const name of only) await SUITES[name]();
console.log(summary());
process.exit(counts.failed === 0 ? 0 : 1);
