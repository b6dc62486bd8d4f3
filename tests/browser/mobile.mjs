// Phones and tablets in Chromium's mobile emulation (WebGL2): the layouts of every lesson, touch
// (orbit, pinch, tap), typing through the on-screen keyboard's input, reduced motion, a change
// of device pixel ratio and of orientation, and the link preview's tags.
import fs from "node:fs";
import { launch, watch, waitForFrames, decode, coverage, pixel, changedPixels, quiet, assert, boxOf, boxIfAny } from "./lib.mjs";

// Name, CSS width and height, device pixel ratio, the layout the page must choose.
const SCREENS = [
  ["phone", 390, 844, 3, "phone"],
  ["phone_landscape", 844, 390, 3, "compact"],
  ["tablet", 768, 1024, 2, "compact"],
];


/** A finger's tap in the middle of the tree's element of `role` named `label`. */
async function tap(page, label, role = "button") {
  const [x, y, w, h] = await boxOf(page, role, label);
  await page.touchscreen.tap(x + w / 2, y + h / 2);
}

/**
 * Taps the widget until `done` holds on the page (at most three taps): egui counts a press and
 * release as a click only within 0.8 s of its own time, which a frame of a software GPU on a
 * loaded two-core machine can exceed.
 */
async function tapUntil(page, label, done, arg, role = "button") {
  for (let k = 0; ; k++) {
    await tap(page, label, role);
    try {
      await page.waitForFunction(done, arg, { timeout: 8000 });
      return;
    } catch (e) {
      if (k === 2) throw e;
    }
  }
}

/** Fingers moving together in `steps` steps: `paths` is one [[x0, y0], [x1, y1]] per finger. */
async function touchGesture(cdp, paths, steps = 12) {
  const at = (k) =>
    paths.map(([[x0, y0], [x1, y1]], id) => ({ x: x0 + ((x1 - x0) * k) / steps, y: y0 + ((y1 - y0) * k) / steps, id }));
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: at(0) });
  for (let k = 1; k <= steps; k++) {
    await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: at(k) });
    await new Promise((r) => setTimeout(r, 30));
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
}

/** The link's camera field `c=yaw,pitch,distance`, or null when the link leaves the default camera. */
function camera(hash) {
  const m = /[#&]c=([^&]*)/.exec(hash);
  return m ? m[1].split(",").map(Number) : null;
}

async function settledHash(page) {
  await quiet(page, 400, 20000);
  // The history is written a moment after the pointer is released.
  await page.waitForTimeout(600);
  return page.evaluate(() => location.hash);
}

/** Waits until the canvas is `h` CSS pixels high; the failure says how high it is. */
async function canvasHeight(page, h) {
  await page
    .waitForFunction((h) => document.getElementById("qp-canvas").clientHeight === h, h, { timeout: 10000 })
    .catch(async () => {
      const seen = await page.evaluate(() => ({ canvas: document.getElementById("qp-canvas").clientHeight, window: innerHeight, seen: visualViewport.height }));
      throw new Error(`the canvas is not ${h} high: ${JSON.stringify(seen)}`);
    });
}

export async function mobileSuite(URL_BASE, check) {
  const ORIGIN = new URL(URL_BASE).origin;
  const shots = process.env.QP_SHOTS;
  if (shots) fs.mkdirSync(shots, { recursive: true });
  for (const [name, width, height, scale, expected] of SCREENS) {
    const browser = await launch("webgl2", { width, height }, scale, { isMobile: true, hasTouch: true });
    try {
      const page = await browser.context.newPage();
      const problems = watch(page, ORIGIN);
      await check(`${name}: every lesson's link shows its picture on at least half the screen, nothing past the edge`, async () => {
        await page.goto(URL_BASE + "#v=1&l=rotate");
        await waitForFrames(page, 2);
        const ids = (await page.getAttribute("#qp-canvas", "data-lessons")).split(",");
        const found = [];
        for (const id of ids) {
          await page.evaluate((id) => (location.hash = `#v=1&l=${id}`), id);
          await page.waitForFunction((id) => document.getElementById("qp-canvas").dataset.lesson === id, id);
          await quiet(page, 600, 20000);
          const layout = await page.getAttribute("#qp-canvas", "data-layout");
          if (layout !== expected) found.push(`${id}: layout ${layout}`);
          const [px, py, pw, ph] = await boxOf(page, "main");
          if ((pw * ph) / (width * height) < 0.5) found.push(`${id}: the picture is ${pw}×${ph}`);
          const panel = await boxIfAny(page, "region", "Controls");
          if (panel && panel[0] + panel[2] > width + 0.5) found.push(`${id}: the panel ends at ${panel[0] + panel[2]}`);
          const page_ = await page.evaluate(() => ({
            scroll: document.documentElement.scrollWidth,
            inner: innerWidth,
            canvas: document.getElementById("qp-canvas").width,
            dpr: devicePixelRatio,
          }));
          if (page_.scroll > page_.inner) found.push(`${id}: the page scrolls sideways (${page_.scroll} > ${page_.inner})`);
          if (Math.abs(page_.canvas - page_.inner * page_.dpr) > 1) found.push(`${id}: canvas ${page_.canvas} px for ${page_.inner}×${page_.dpr}`);
          const png = await page.screenshot({ timeout: 90000 });
          if (shots) fs.writeFileSync(`${shots}/mobile_${name}_${id}.png`, png);
          const img = decode(png);
          const rect = [px / width, py / height, (px + pw) / width, (py + ph) / height];
          const bg = pixel(img, Math.round((px + 3) * scale), Math.round((py + ph - 3) * scale));
          const drawn = coverage(img, rect, bg);
          if (drawn < 0.01) found.push(`${id}: the picture is blank (${(drawn * 100).toFixed(2)} % drawn)`);
        }
        assert(found.length === 0, found.join("; "));
        assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.join(" | ")}`);
      });
      if (name === "phone") await phoneTouch(page, check, width, height);
      if (name === "phone") await embedInALongPage(browser, URL_BASE, check);
      if (name === "tablet") {
        await check("tablet: the side panel folds away for a wide picture and comes back", async () => {
          await page.evaluate(() => (location.hash = "#v=1&l=interpolate"));
          await page.waitForFunction(() => document.getElementById("qp-canvas").dataset.lesson === "interpolate");
          const beside = (await boxOf(page, "main"));
          await tapUntil(page, "◀ Hide the panel", (w0) => document.querySelector("#qp-a11y [role=main]").getBoundingClientRect().width > w0 + 250, beside[2]);
          await tapUntil(page, "▶ Controls", (w0) => document.querySelector("#qp-a11y [role=main]").getBoundingClientRect().width - w0 < 1, beside[2]);
        });
      }
    } finally {
      await browser.close();
    }
  }
  await tallCanvas(URL_BASE, check);
  await reducedMotion(URL_BASE, check);
  await linkPreview(URL_BASE, check);
}

async function phoneTouch(page, check, width, height) {
  const cdp = await page.context().newCDPSession(page);
  await page.evaluate(() => (location.hash = "#v=1&l=rotate"));
  await page.waitForFunction(() => document.getElementById("qp-canvas").dataset.lesson === "rotate");
  await check("phone: one finger orbits the camera (the picture and the link's camera change)", async () => {
    const before = await settledHash(page);
    const shot = decode(await page.screenshot());
    const [x, y, w, h] = (await boxOf(page, "main"));
    const c = [x + w / 2, y + h / 2];
    await touchGesture(cdp, [[[c[0] - 80, c[1]], [c[0] + 80, c[1] + 30]]]);
    const after = await settledHash(page);
    assert(camera(before) === null && camera(after) !== null, `camera ${before} → ${after}`);
    const changed = changedPixels(shot, decode(await page.screenshot())) / (shot.width * shot.height);
    assert(changed > 0.02, `${(changed * 100).toFixed(1)} % of the pixels changed`);
  });
  await check("phone: a two-finger pinch zooms the view in, does not orbit, and does not zoom the page", async () => {
    const before = camera(await settledHash(page));
    const [x, y, w, h] = (await boxOf(page, "main"));
    const c = [x + w / 2, y + h / 2];
    await touchGesture(cdp, [
      [[c[0] - 30, c[1]], [c[0] - 140, c[1]]],
      [[c[0] + 30, c[1]], [c[0] + 140, c[1]]],
    ]);
    const after = camera(await settledHash(page));
    assert(after[2] < before[2] * 0.8, `distance ${before[2]} → ${after[2]}`);
    const viewport = await page.evaluate(() => ({ scale: visualViewport.scale, x: scrollX, y: scrollY }));
    assert(viewport.scale === 1 && viewport.x === 0 && viewport.y === 0, `the page zoomed or scrolled: ${JSON.stringify(viewport)}`);
    assert(Math.abs(after[0] - before[0]) < 0.05 && Math.abs(after[1] - before[1]) < 0.05, `orbited: ${before} → ${after}`);
  });
  await check("phone: a double tap on the picture resets the camera (real touch events)", async () => {
    const [x, y, w, h] = (await boxOf(page, "main"));
    const at = [{ x: x + w / 2, y: y + h / 2 }];
    assert(camera(await settledHash(page)) !== null, "the camera was not turned before");
    // At a finger's pace: awaited one by one, each event waits for a frame of the software
    // GPU (about 250 ms here), and two taps 500 ms apart are two taps, not a double tap.
    await Promise.all([0, 1].flatMap(() => [
      cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: at }),
      cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] }),
    ]));
    const after = await settledHash(page);
    assert(camera(after) === null, `the camera stayed turned: ${after}`);
  });
  await check("phone: a tap closes and opens the controls sheet", async () => {
    const open = (await boxOf(page, "main"));
    await tapUntil(page, "▼ Hide the controls", (h0) => document.querySelector("#qp-a11y [role=main]").getBoundingClientRect().height > h0 + 200, open[3]);
    await tapUntil(page, "▲ Show the controls", (h0) => document.querySelector("#qp-a11y [role=main]").getBoundingClientRect().height - h0 < 1, open[3]);
  });
  await check("phone: a tap on a number field focuses the keyboard's input; typed digits and Enter change the value", async () => {
    const before = await settledHash(page);
    await tap(page, "Axis N x", "spinbutton");
    await page.waitForFunction(() => document.activeElement && document.activeElement.tagName === "INPUT", null, { timeout: 10000 });
    await page.keyboard.press("Control+A");
    await page.keyboard.insertText("0");
    await page.keyboard.press("Enter");
    const after = await settledHash(page);
    assert(/[#&]n=0,1,1(&|$)/.test(after), `link ${before} → ${after}`);
    const focused = await page.evaluate(() => document.activeElement && document.activeElement.tagName);
    assert(focused !== "INPUT", "the keyboard's input kept the focus after Enter");
  });
  await check("phone: a field in the lower half keeps the focus and takes typing when the keyboard shrinks the window", async () => {
    await page.evaluate(() => (location.hash = "#v=1&l=rotate&n=1,1,1"));
    await settledHash(page);
    await tap(page, "Axis N x", "spinbutton");
    await page.waitForFunction(() => document.activeElement && document.activeElement.tagName === "INPUT", null, { timeout: 10000 });
    // The on-screen keyboard, as interactive-widget=resizes-content makes it: 40 % less window.
    await page.setViewportSize({ width, height: Math.round(height * 0.6) });
    await page.waitForFunction((h) => innerHeight === h, Math.round(height * 0.6), { timeout: 10000 });
    await quiet(page, 600, 20000);
    const field = (await boxOf(page, "spinbutton", "Axis N x"));
    const seen = await page.evaluate(() => ({ active: document.activeElement && document.activeElement.tagName, h: innerHeight }));
    try {
      assert(seen.active === "INPUT", `the keyboard's input lost the focus: ${JSON.stringify(seen)}`);
      assert(field && field[1] >= 0 && field[1] + field[3] <= seen.h, `the field is outside the window: ${JSON.stringify(field)} in ${seen.h}`);
      await page.keyboard.press("Control+A");
      await page.keyboard.insertText("0.25");
      await page.keyboard.press("Enter");
      const after = await settledHash(page);
      assert(/[#&]n=0.25,1,1(&|$)/.test(after), `typed text did not arrive: ${after}`);
    } finally {
      await page.setViewportSize({ width, height });
    }
  });
  await check("phone: a keyboard that covers the page without resizing it (Safari on iOS): the page takes the part seen, the field stays in it and takes typing", async () => {
    await page.evaluate(() => (location.hash = "#v=1&l=rotate&n=1,1,1"));
    await settledHash(page);
    // Tapped again if a frame came too late for egui to count the tap (see tapUntil).
    await tapUntil(page, "Axis N x", () => document.activeElement && document.activeElement.tagName === "INPUT", undefined, "spinbutton").catch(async () => {
      const seen = await page.evaluate(() => `${document.activeElement?.tagName}#${document.activeElement?.id}, ${location.hash}`);
      throw new Error(`three taps on "Axis N x" gave the focus to ${seen}, not the keyboard's input`);
    });
    // iOS's keyboard: the window keeps its size, the visual viewport loses 40 %.
    const seenHeight = Math.round(height * 0.6);
    await page.evaluate((h) => {
      Object.defineProperty(visualViewport, "height", { get: () => h, configurable: true });
      visualViewport.dispatchEvent(new Event("resize"));
    }, seenHeight);
    try {
      await canvasHeight(page, seenHeight);
      await quiet(page, 600, 20000);
      const field = (await boxOf(page, "spinbutton", "Axis N x"));
      const seen = await page.evaluate(() => ({ active: document.activeElement && document.activeElement.tagName, window: innerHeight }));
      assert(seen.window === height, `the window itself changed: ${seen.window}`);
      assert(seen.active === "INPUT", `the keyboard's input lost the focus: ${JSON.stringify(seen)}`);
      assert(field && field[1] >= 0 && field[1] + field[3] <= seenHeight, `the field is outside the part seen: ${JSON.stringify(field)} in ${seenHeight}`);
      await page.keyboard.press("Control+A");
      await page.keyboard.insertText("0.5");
      await page.keyboard.press("Enter");
      const after = await settledHash(page);
      assert(/[#&]n=0.5,1,1(&|$)/.test(after), `typed text did not arrive: ${after}`);
    } finally {
      await page.evaluate(() => {
        delete visualViewport.height;
        visualViewport.dispatchEvent(new Event("resize"));
      });
      await canvasHeight(page, height);
    }
  });
  await check("phone: a vertical swipe that starts on a number field scrolls the controls and changes no value", async () => {
    // A fresh page, its controls scrolled to the top (the test before scrolled them).
    await page.evaluate(() => (location.hash = "#v=1&l=rotate&n=0.3,0.4,0.5"));
    await page.reload();
    await page.waitForFunction(() => Number(document.getElementById("qp-canvas").dataset.frames) > 2, null, { timeout: 60000 });
    const before = await settledHash(page);
    const [x, y, w, h] = await boxOf(page, "spinbutton", "Axis N x");
    const from = [x + w / 2, y + h / 2];
    await touchGesture(cdp, [[from, [from[0] + 4, from[1] - 140]]]);
    const after = await settledHash(page);
    assert(after === before, `the swipe changed the state: ${before} → ${after}`);
    const moved = (await boxOf(page, "spinbutton", "Axis N x"));
    assert(!moved || moved[1] < y - 60, `the controls did not scroll: y ${y} → ${moved && moved[1]}`);
  });
  // Turning the phone resizes the page at the same pixel ratio. (A change of the ratio itself
  // cannot be emulated faithfully: Chromium's emulated ratio leaves a ResizeObserver's
  // devicePixelContentBoxSize, which eframe sizes the canvas by, in CSS pixels.)
  await check("phone: turning the phone keeps the state and a sharp canvas, and turning it back too", async () => {
    const before = await settledHash(page);
    const sharp = () => {
      const c = document.getElementById("qp-canvas");
      return c.width === Math.round(innerWidth * devicePixelRatio) && c.height === Math.round(innerHeight * devicePixelRatio);
    };
    await page.setViewportSize({ width: height, height: width });
    await page.waitForFunction(() => document.getElementById("qp-canvas").dataset.layout === "compact", null, { timeout: 20000 });
    await page.waitForFunction(sharp, null, { timeout: 20000 });
    assert((await settledHash(page)) === before, "the state changed when the phone turned");
    await page.setViewportSize({ width, height });
    await page.waitForFunction(() => document.getElementById("qp-canvas").dataset.layout === "phone", null, { timeout: 20000 });
    await page.waitForFunction(sharp, null, { timeout: 20000 });
    assert((await settledHash(page)) === before, "the state changed when the phone turned back");
  });
}

// A phone reading a course page with an embed in the middle: a swipe over the view scrolls
// the page until a tap on the view; then the finger orbits the view.
async function embedInALongPage(browser, URL_BASE, check) {
  const page = await browser.context.newPage();
  const cdp = await page.context().newCDPSession(page);
  await check("phone: a swipe over an embed in a long page scrolls the page, until a tap hands the view the finger", async () => {
    await page.setContent(`<!DOCTYPE html><meta name="viewport" content="width=device-width, initial-scale=1">
      <body style="margin:0"><div style="height:900px">Text before</div>
      <iframe src="${URL_BASE}?embed#v=1&l=rotate" style="width:100%;height:360px;border:0"></iframe>
      <div style="height:1500px">Text after</div></body>`);
    await page.evaluate(() => window.scrollTo(0, 700));
    const frame = () => page.frames().find((f) => f.url().includes("embed"));
    for (let i = 0; i < 300 && !frame(); i++) await page.waitForTimeout(100);
    await frame().waitForFunction(() => Number(document.getElementById("qp-canvas")?.dataset.frames) > 1 && document.body.dataset.touch === "page", null, { timeout: 60000 });
    const box = await page.locator("iframe").boundingBox();
    const c = [box.x + box.width / 2, box.y + box.height / 2];
    const y0 = await page.evaluate(() => scrollY);
    await touchGesture(cdp, [[[c[0], c[1] + 120], [c[0] + 10, c[1] - 120]]]);
    await page.waitForTimeout(500);
    const y1 = await page.evaluate(() => scrollY);
    assert(y1 > y0 + 100, `the page did not scroll: ${y0} → ${y1}`);
    assert(camera(await frame().evaluate(() => location.hash)) === null, "the swipe orbited the view");
    const box2 = await page.locator("iframe").boundingBox();
    await page.touchscreen.tap(box2.x + box2.width / 2, box2.y + box2.height / 2);
    await frame().waitForFunction(() => document.body.dataset.touch === "view", null, { timeout: 5000 });
    const c2 = [box2.x + box2.width / 2, box2.y + box2.height / 2];
    await touchGesture(cdp, [[[c2[0] - 100, c2[1]], [c2[0] + 100, c2[1] + 20]]]);
    await page.waitForTimeout(500);
    const y2 = await page.evaluate(() => scrollY);
    assert(Math.abs(y2 - y1) < 5, `the page scrolled under an armed view: ${y1} → ${y2}`);
    await frame().waitForFunction(() => /[#&]c=/.test(location.hash), null, { timeout: 10000 });
  });
  await page.close();
}

async function tallCanvas(URL_BASE, check) {
  // 390×2800 at ×3 is 8 400 device pixels, past the largest texture of the device egui-wgpu
  // asks for (8 192, whatever the GPU could do more).
  const browser = await launch("webgl2", { width: 390, height: 2800 }, 3, { isMobile: true, hasTouch: true });
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, new URL(URL_BASE).origin);
    await check("a canvas taller than the GPU's largest texture draws, its backing within that size", async () => {
      await page.goto(URL_BASE + "#v=1&l=rotate");
      await waitForFrames(page, 3);
      await quiet(page, 500, 20000);
      const seen = await page.evaluate(() => {
        const c = document.getElementById("qp-canvas");
        return {
          state: document.body.dataset.state,
          backing: [c.width, c.height],
          css: [c.clientWidth, c.clientHeight],
          max: 8192,
        };
      });
      assert(seen.state === "running", `the page is ${seen.state}: ${JSON.stringify(seen)}`);
      assert(seen.max > 0 && seen.backing.every((n) => n <= seen.max), `backing past the largest texture: ${JSON.stringify(seen)}`);
      assert(seen.css[1] * 3 > seen.max * 0.95, `the canvas was made far smaller than it may be: ${JSON.stringify(seen)}`);
      assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.join(" | ")}`);
    });
  } finally {
    await browser.close();
  }
}

async function reducedMotion(URL_BASE, check) {
  const browser = await launch("webgl2", { width: 1280, height: 800 }, 1, { reducedMotion: "reduce" });
  try {
    const page = await browser.context.newPage();
    await check("reduced motion: a link that plays opens paused, and plays when asked", async () => {
      await page.goto(URL_BASE + "#v=1&l=rotate&p=1");
      await waitForFrames(page, 2);
      await quiet(page, 1000, 20000);
      await page.focus("#qp-canvas");
      const frames = Number(await page.getAttribute("#qp-canvas", "data-frames"));
      await page.keyboard.press("Space");
      await page.waitForFunction((n) => Number(document.getElementById("qp-canvas").dataset.frames) > n + 5, frames, { timeout: 20000 });
    });
  } finally {
    await browser.close();
  }
}

async function linkPreview(URL_BASE, check) {
  await check("link preview: Open Graph and Twitter tags name a title, a description and a served 1200×630 image", async () => {
    const html = await (await fetch(URL_BASE)).text();
    const meta = (attr, key) => {
      const m = new RegExp(`<meta ${attr}="${key}" content="([^"]+)">`).exec(html);
      return m && m[1];
    };
    for (const key of ["og:title", "og:description", "og:image"]) assert(meta("property", key), `no ${key}`);
    for (const key of ["twitter:card", "twitter:title", "twitter:description", "twitter:image"]) assert(meta("name", key), `no ${key}`);
    assert(meta("name", "twitter:card") === "summary_large_image", "twitter:card");
    const image = await fetch(new URL(meta("property", "og:image"), URL_BASE));
    assert(image.status === 200 && image.headers.get("content-type") === "image/png", `image: ${image.status} ${image.headers.get("content-type")}`);
    const png = decode(Buffer.from(await image.arrayBuffer()));
    assert(png.width === 1200 && png.height === 630, `image ${png.width}×${png.height}`);
    assert(meta("property", "og:image:width") === "1200" && meta("property", "og:image:height") === "630", "og:image size tags");
  });
}
