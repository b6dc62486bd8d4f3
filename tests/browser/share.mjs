// Share links, embed mode, the postMessage API, the offline file and the strict CSP, in Chromium (WebGL2).
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { launch, watch, waitForFrames, decode, coverage, pixel, changedPixels, stillShot, quiet, press, settles, selfAsk, assert } from "./lib.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const DIST = process.env.QP_DIST || path.resolve(here, "../../dist");
const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";


// Records CSP violations from the first script on, in every frame.
async function recordViolations(context) {
  await context.addInitScript(() => {
    window.__qpViolations = [];
    document.addEventListener("securitypolicyviolation", (e) => window.__qpViolations.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
}

async function still(page) {
  await page.mouse.move(5, 5);
  return stillShot(page);
}

/** The page's own answer to `qp:get` (posted to itself, as a host would to its frame). */
const selfState = (page) => selfAsk(page, { type: "qp:get" });

/** Sends `message` from the host page to the first embedded playground and waits for its answer. */
async function ask(page, message) {
  return page.evaluate(
    (message) =>
      new Promise((resolve, reject) => {
        const frame = [...document.querySelectorAll("iframe")].find((f) => !f.closest("[hidden]"));
        const id = Math.random();
        const timer = setTimeout(() => reject(new Error(`no answer to ${message.type}`)), 5000);
        window.addEventListener("message", function onMessage(e) {
          if (e.data && e.data.id === id) {
            window.removeEventListener("message", onMessage);
            clearTimeout(timer);
            resolve(e.data);
          }
        });
        frame.contentWindow.postMessage({ ...message, id }, window.location.origin);
      }),
    message,
  );
}

// Links the native renderer must draw as the browser does (tests/tests/integration/browser_match.rs reads these),
// at full quality (`fast=0`): SwiftShader would otherwise get the reduced quality.
export const MATCH_LINKS = [
  ["compose_full", "#v=1&l=compose&fast=0&r=1,0,0,90;0,0,1,90&t=1.5&c=0.9,0.3,6", 1280, 800],
  ["interpolate_embed", "?embed#v=1&l=interpolate&lang=fr&fast=0&t=0.5", 640, 360],
  ["rotate_embed", "?embed#v=1&l=rotate&fast=0&n=0,0,1&a=90&neg=1", 480, 320],
];

export async function shareSuite(URL_BASE, check) {
  const ORIGIN = new URL(URL_BASE).origin;
  const browser = await launch("webgl2");
  await recordViolations(browser.context);
  try {
    const link = "#v=1&l=compose&r=1,0,0,90;0,0,1,90&t=1.5&c=0.9,0.3,6";
    let first;
    await check("link: the page is served with a strict Content-Security-Policy and breaks none of it", async () => {
      const page = await browser.context.newPage();
      const problems = watch(page, ORIGIN);
      const response = await page.goto(URL_BASE + link);
      assert(response.headers()["content-security-policy"] === CSP, `CSP header: ${response.headers()["content-security-policy"]}`);
      await waitForFrames(page, 2);
      first = await still(page);
      const violations = await page.evaluate(() => window.__qpViolations);
      assert(violations.length === 0, `violations: ${violations.join(", ")}`);
      assert(problems.consoleErrors.length === 0 && problems.pageErrors.length === 0, `errors: ${problems.consoleErrors} ${problems.pageErrors}`);
      assert(problems.foreign.length === 0, `foreign requests: ${problems.foreign}`);
      const hash = await page.evaluate(() => location.hash);
      assert(hash === "#v=1&l=compose&lang=en&r=1,0,0,90;0,0,1,90&t=1.5&c=0.9,0.3,6", `canonical fragment ${hash}`);
      await page.close();
    });
    await check("link: opening the same link again gives a pixel-identical picture", async () => {
      const page = await browser.context.newPage();
      await page.goto(URL_BASE + link);
      await waitForFrames(page, 2);
      const again = await still(page);
      const n = changedPixels(first, again, 0);
      assert(n === 0, `${n} pixels differ`);
      await page.close();
    });
    await check("link: for every lesson, the copied link opens on the same picture", async () => {
      // A changed field per lesson (the camera where there is one), then a keyboard step.
      const fieldsOf = {
        complex: "th=0.5,1",
        algebra: "cell=6&q=1,2,0,0.5",
        rotate: "c=1.1,0.3,6&a=75",
        polar: "c=1.1,0.3,6&inv=1",
        compose: "c=1.1,0.3,6",
        interpolate: "c=1.1,0.3,6&m=10111",
        represent: "c=1.1,0.3,6&seq=3",
        sphere3: "c=1.1,0.3,6&pk=0",
        cost: "",
        stability: "n=5000&rep=1",
        exercises: "n=2&seed=7&a0=0.5,0.5,0.5,0.5&ck=1",
      };
      // Every lesson of the registry (the page lists it on the canvas): a new one fails here
      // until it has its fields above.
      const probe = await browser.context.newPage();
      await probe.goto(URL_BASE);
      await waitForFrames(probe, 1);
      const registered = (await probe.getAttribute("#qp-canvas", "data-lessons")).split(",");
      await probe.close();
      const missing = registered.filter((id) => !(id in fieldsOf));
      assert(missing.length === 0, `no fields for ${missing.join(", ")} in this check`);
      const bad = [];
      for (const id of registered) {
        const fields = fieldsOf[id];
        // A smaller window than the other checks: two loads a lesson, each drawn in software.
        const page = await browser.context.newPage();
        await page.setViewportSize({ width: 900, height: 560 });
        await page.goto(URL_BASE + `#v=1&l=${id}&${fields}`);
        await waitForFrames(page, 2);
        // Give the canvas the keyboard (as a click would, without touching a widget), step with the arrow key, copy the address.
        await page.focus("#qp-canvas");
        await page.keyboard.press("ArrowRight");
        const before = await still(page);
        const link = await page.evaluate(() => location.href);
        await page.close();
        const again = await browser.context.newPage();
        await again.setViewportSize({ width: 900, height: 560 });
        await again.goto(link);
        await waitForFrames(again, 2);
        const after = await still(again);
        const n = changedPixels(before, after, 0);
        if (n !== 0) bad.push(`${id}: ${n} pixels differ (${link})`);
        await again.close();
      }
      assert(bad.length === 0, bad.join("; "));
    });
    await check("link: a step is a new history entry, and back restores the earlier state", async () => {
      const page = await browser.context.newPage();
      await page.goto(URL_BASE + link);
      await waitForFrames(page, 2);
      const before = await still(page);
      const length = await page.evaluate(() => history.length);
      await page.focus("#qp-canvas");
      await page.waitForTimeout(1100);
      await page.keyboard.press("ArrowRight");
      await page.waitForTimeout(300);
      const hash = await page.evaluate(() => location.hash);
      // A step is one phase of the composition: from 1.5 to the start of phase 2.
      assert(hash.includes("t=2&") || hash.endsWith("t=2"), `after a step the fragment is ${hash}`);
      assert((await page.evaluate(() => history.length)) === length + 1, "no new history entry");
      await page.goBack();
      await page.waitForTimeout(500);
      const back = await page.evaluate(() => location.hash);
      assert(back.includes("t=1.5"), `after back the fragment is ${back}`);
      const restored = await still(page);
      const n = changedPixels(before, restored, 0);
      assert(n === 0, `${n} pixels differ from the picture before the step`);
      await page.close();
    });
    await check("link: a garbled link opens the page with defaults and notes what it could not read", async () => {
      const page = await browser.context.newPage();
      const problems = watch(page, ORIGIN);
      const warnings = [];
      page.on("console", (m) => m.type() === "warning" && warnings.push(m.text()));
      await page.goto(URL_BASE + "#v=9&l=rotate&a=NaN&n=0,0&zz=%3Cscript%3Ealert(1)%3C/script%3E");
      await waitForFrames(page, 2);
      assert(await page.evaluate(() => document.body.dataset.state) === "running", "not running");
      const hash = await page.evaluate(() => location.hash);
      assert(hash === "#v=1&l=rotate&lang=en", `fragment ${hash}`);
      const text = warnings.join(" | ");
      for (const w of ["FutureVersion", "Unreadable(\"a\")", "Unreadable(\"n\")", "UnknownKey"]) assert(text.includes(w), `no ${w} in ${text}`);
      assert(problems.pageErrors.length === 0 && problems.consoleErrors.length === 0, "errors");
      await page.goto("about:blank");
      await page.goto(URL_BASE + "#v=1&l=compose&" + "r=".repeat(400000));
      await waitForFrames(page, 2);
      assert(await page.evaluate(() => document.body.dataset.state) === "running", "a 1 MB link stopped the page");
      await page.close();
    });
    await check("embed: no side panel, the view fills the frame without scrollbars, 320x200, 1280x720 and 4K", async () => {
      for (const [w, h] of [[320, 200], [1280, 720], [3840, 2160]]) {
        const page = await browser.context.newPage();
        await page.setViewportSize({ width: w, height: h });
        await page.goto(URL_BASE + "?embed" + link);
        await waitForFrames(page, 2);
        const size = await page.evaluate(() => {
          const e = document.scrollingElement;
          const c = document.getElementById("qp-canvas").getBoundingClientRect();
          return { sw: e.scrollWidth, sh: e.scrollHeight, iw: innerWidth, ih: innerHeight, cw: c.width, ch: c.height };
        });
        assert(size.sw <= size.iw && size.sh <= size.ih, `scrollable: ${JSON.stringify(size)}`);
        assert(size.cw === w && size.ch === h, `canvas ${size.cw}x${size.ch}`);
        const shot = await still(page);
        const bg = pixel(shot, 2, Math.floor(h / 2));
        // The left quarter, below the views' caption band, is 3D view (a side panel would be
        // a flat panel colour there).
        const left = coverage(shot, [0, 0.2, 0.25, 0.7], [27, 27, 27], 2);
        assert(left > 0.9, `left quarter looks like a panel (${left}, ${bg})`);
        assert(coverage(shot, [0.2, 0.1, 0.8, 0.9], bg) > 0.02, "nothing drawn in the middle");
        await page.close();
      }
    });
    await check("embed: the example deck embeds states and drives them by postMessage", async () => {
      const page = await browser.context.newPage();
      const problems = watch(page, ORIGIN);
      const warnings = [];
      page.on("console", (m) => m.type() === "warning" && warnings.push(m.text()));
      await page.goto(URL_BASE + "web/slides.html");
      const frame = () => page.frames().find((f) => f.url().includes("index.html"));
      await page.waitForFunction(() => document.querySelector("iframe").contentDocument?.getElementById("qp-canvas")?.dataset.frames > 1, null, { timeout: 60000 });
      let r = await ask(page, { type: "qp:get" });
      assert(r.type === "qp:state" && r.link.startsWith("v=1&l=rotate&lang=fr"), JSON.stringify(r));
      r = await ask(page, { type: "qp:set", link: "#v=1&l=compose&t=2" });
      assert(r.type === "qp:done" && r.link.includes("l=compose") && r.link.includes("t=2") && r.notes.length === 0, JSON.stringify(r));
      r = await ask(page, { type: "qp:seek", t: 0.5 });
      assert(r.link.includes("t=0.5"), JSON.stringify(r));
      // A step is one phase of the composition: from 0.5, two steps reach the start of phase 2.
      r = await ask(page, { type: "qp:step", n: 2 });
      assert(r.link.includes("t=2&") || r.link.endsWith("t=2"), JSON.stringify(r));
      r = await ask(page, { type: "qp:play" });
      await page.waitForTimeout(600);
      r = await ask(page, { type: "qp:pause" });
      assert(!/t=2(&|$)/.test(r.link), `play did not move t: ${r.link}`);
      r = await ask(page, { type: "qp:reset" });
      // Reset returns to the state the host set (the slide's), not to the lesson's defaults.
      assert(r.link === "v=1&l=compose&lang=fr&t=2", JSON.stringify(r));
      r = await ask(page, { type: "qp:set", link: "#v=1&l=rotate&a=NaN" });
      assert(r.notes.length === 1, JSON.stringify(r));
      // Malformed messages: a warning in the console, no answer, no error.
      await page.evaluate(() => {
        const w = document.querySelector("iframe").contentWindow;
        w.postMessage({ type: "qp:seek", t: "soon" }, location.origin);
        w.postMessage({ type: "qp:launch" }, location.origin);
        w.postMessage({ type: "qp:set" }, location.origin);
        w.postMessage("hello", location.origin);
        w.postMessage(null, location.origin);
      });
      const expected = ["qp:seek needs", "unknown message type", "qp:set needs"];
      for (let i = 0; i < 30 && !expected.every((w) => warnings.join(" | ").includes(w)); i++) await page.waitForTimeout(100);
      const text = warnings.join(" | ");
      for (const w of expected) assert(text.includes(w), `no warning ${w}: ${text}`);
      assert((await frame().evaluate(() => document.body.dataset.state)) === "running", "the embedded page stopped");
      const shot = decode(await page.screenshot());
      assert(coverage(shot, [0.2, 0.3, 0.8, 0.8], pixel(shot, 5, 5)) > 0.05, "the embedded view is blank");
      assert(problems.pageErrors.length === 0 && problems.consoleErrors.length === 0, `errors ${problems.consoleErrors}`);
      assert(problems.foreign.length === 0, `foreign: ${problems.foreign}`);
      await page.close();
    });
    await check("embed: in the deck, a frame takes no focus on load, tells of a change once (qp:change), relays the remote's keys, sleeps off its slide and gives the focus back on Escape", async () => {
      const page = await browser.context.newPage();
      const problems = watch(page, ORIGIN);
      await page.goto(URL_BASE + "web/slides.html");
      const first = () => page.frames().find((f) => f.url().includes("l=rotate&lang=fr&n=0,0,1"));
      await page.waitForFunction(() => document.querySelector("iframe").contentDocument?.getElementById("qp-canvas")?.dataset.frames > 1, null, { timeout: 60000 });
      await page.waitForTimeout(500);
      assert(!(await first().evaluate(() => document.hasFocus())), "the frame took the focus on load");
      const frames = () => first().evaluate(() => Number(document.getElementById("qp-canvas").dataset.frames));
      await page.evaluate(() => {
        window.__changes = [];
        addEventListener("message", (e) => e.data && e.data.type === "qp:change" && window.__changes.push(e.data.link));
      });
      // A click into the view and a step (→): one qp:change with the new link.
      const box = await page.locator("iframe").first().boundingBox();
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      const opened = await first().evaluate(() => location.hash.slice(1));
      await page.keyboard.press("ArrowRight");
      await page.waitForTimeout(1200);
      const changes = await page.evaluate(() => window.__changes);
      assert(changes.length === 1 && changes[0] !== opened && changes[0] === (await first().evaluate(() => location.hash.slice(1))), `qp:change: ${JSON.stringify(changes)} after ${opened}`);
      // Space: it plays.
      await page.keyboard.press("Space");
      let n = await frames();
      await page.waitForTimeout(800);
      assert((await frames()) > n + 3, "Space in the frame did not play");
      // The remote's Page Down, pressed while the frame has the focus, turns the deck's page.
      await page.keyboard.press("PageDown");
      await page.waitForFunction(() => document.getElementById("counter").textContent.startsWith("2 /"), null, { timeout: 5000 });
      await page.waitForFunction(() => document.querySelector("iframe").contentDocument.body.dataset.asleep.includes("slide"), null, { timeout: 5000 });
      await settles(frames, "the frame of the slide left still draws");
      // Back to it: it wakes and plays on.
      await page.evaluate(() => document.getElementById("prev").click());
      await page.waitForFunction(() => document.querySelector("iframe").contentDocument.body.dataset.asleep === "", null, { timeout: 5000 });
      n = await frames();
      await page.waitForTimeout(800);
      assert((await frames()) > n + 3, "the frame did not play on when its slide came back");
      // Escape gives the focus back to the deck.
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      assert(await first().evaluate(() => document.hasFocus()), "a click did not give the frame the focus");
      await page.keyboard.press("Escape");
      await page.waitForFunction(() => document.hasFocus() && !document.querySelector("iframe").contentDocument.hasFocus(), null, { timeout: 5000 });
      await page.keyboard.press("PageDown");
      await page.waitForFunction(() => document.getElementById("counter").textContent.startsWith("2 /"), null, { timeout: 5000 });
      assert(problems.pageErrors.length === 0 && problems.consoleErrors.length === 0, `errors ${problems.consoleErrors} ${problems.pageErrors}`);
      await page.close();
    });
    await check("embed: in a long page it sleeps scrolled out of view and plays on when back; a hidden tab sleeps too", async () => {
      const page = await browser.context.newPage();
      const problems = watch(page, ORIGIN);
      // A host page of our origin: a paragraph, the embed, and a long text below it.
      const host = `<!DOCTYPE html><p>Above</p><iframe src="${URL_BASE}?embed#v=1&l=rotate&p=1" width="640" height="360"></iframe><div style="height:4000px"></div>`;
      await page.route(URL_BASE + "long-page.html", (route) => route.fulfill({ contentType: "text/html", body: host }));
      await page.goto(URL_BASE + "long-page.html");
      for (let i = 0; i < 300 && !page.frames().some((f) => f.url().includes("?embed")); i++) await page.waitForTimeout(100);
      const frame = page.frames().find((f) => f.url().includes("?embed"));
      const frames = () => frame.evaluate(() => Number(document.getElementById("qp-canvas")?.dataset.frames || 0));
      await frame.waitForFunction(() => Number(document.getElementById("qp-canvas")?.dataset.frames) > 2, null, { timeout: 60000 });
      let n = await frames();
      await page.waitForTimeout(800);
      assert((await frames()) > n + 3, "the embed of a playing link does not play");
      await page.evaluate(() => window.scrollTo(0, 3000));
      await frame.waitForFunction(() => document.body.dataset.asleep.includes("view"), null, { timeout: 5000 });
      await settles(frames, "the embed scrolled out of view still draws");
      await page.evaluate(() => window.scrollTo(0, 0));
      await frame.waitForFunction(() => document.body.dataset.asleep === "", null, { timeout: 5000 });
      n = await frames();
      await page.waitForTimeout(800);
      assert((await frames()) > n + 3, "back in view, the embed did not play on");
      // Headless Chromium keeps every tab visible: the frame is told its tab is hidden as a
      // browser tells it (document.hidden and a visibilitychange event).
      await frame.evaluate(() => {
        Object.defineProperty(document, "hidden", { configurable: true, get: () => true });
        document.dispatchEvent(new Event("visibilitychange"));
      });
      await frame.waitForFunction(() => document.body.dataset.asleep.includes("tab"), null, { timeout: 5000 });
      await settles(frames, "the embed of a hidden tab still draws");
      await frame.evaluate(() => {
        Object.defineProperty(document, "hidden", { configurable: true, get: () => false });
        document.dispatchEvent(new Event("visibilitychange"));
      });
      await frame.waitForFunction(() => document.body.dataset.asleep === "", null, { timeout: 5000 });
      n = await frames();
      await page.waitForTimeout(800);
      assert((await frames()) > n + 3, "the tab shown again, the embed did not play on");
      assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.join(" | ")}`);
      await page.close();
    });
    await check("embed options: a locked view ignores a drag, the strip plays, the full-screen button goes full screen and back", async () => {
      const page = await browser.context.newPage();
      const problems = watch(page, ORIGIN);
      const link = "v=1&l=compose&lang=en&lock=1&strip=1&vals=1";
      await page.goto(URL_BASE + "?embed#" + link);
      await waitForFrames(page, 3);
      await quiet(page, 300, 15000);
      const box = await page.locator("#qp-canvas").boundingBox();
      await page.mouse.move(box.width / 3, box.height / 3);
      await page.mouse.down();
      for (let k = 1; k <= 5; k++) await page.mouse.move(box.width / 3 + 30 * k, box.height / 3 + 10 * k);
      await page.mouse.up();
      await page.waitForTimeout(1200);
      assert((await page.evaluate(() => location.hash.slice(1))) === link, `a drag changed a locked view: ${await page.evaluate(() => location.hash)}`);
      const until = async (what, f) => {
        try {
          await page.waitForFunction(f, null, { timeout: 5000 });
        } catch {
          throw new Error(`${what}: ${await page.evaluate(() => `${location.hash} ${document.fullscreenElement}`)}`);
        }
      };
      await press(page, "Play");
      // `p=1` as a key of its own (strip=1 ends the same way).
      await until("the strip's Play did not play", () => /[#&]p=1(&|$)/.test(location.hash));
      await press(page, "Pause");
      await until("the strip's Pause did not pause", () => !/[#&]p=1(&|$)/.test(location.hash));
      await press(page, "Full screen");
      await until("the button did not go full screen", () => document.fullscreenElement !== null);
      await press(page, "Exit full screen");
      await until("the button did not leave full screen", () => document.fullscreenElement === null);
      assert(problems.pageErrors.length === 0 && problems.consoleErrors.length === 0, `errors ${problems.consoleErrors} ${problems.pageErrors}`);
      await page.close();
    });
    await check("exercises: answers typed in the page are marked as natively, and the attempt link reopens with the same marks", async () => {
      // tests/browser/exercise.json is written by the native test that says what the native page shows.
      const fixture = JSON.parse(fs.readFileSync(path.join(here, "exercise.json"), "utf8"));
      await browser.context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: ORIGIN });
      const page = await browser.context.newPage();
      await page.goto(URL_BASE + "#" + fixture.link);
      await waitForFrames(page, 2);
      const values = async () => (await selfState(page)).values;
      const answer = async (numbers) => {
        for (const [label, value] of [["1", numbers[0]], ["i", numbers[1]], ["j", numbers[2]], ["k", numbers[3]]]) {
          await press(page, label, "spinbutton");
          await page.keyboard.press("Control+A");
          await page.keyboard.type(value);
          await page.keyboard.press("Enter");
          await page.waitForTimeout(100);
        }
        await press(page, "Check");
        await page.waitForTimeout(300);
      };
      await answer(fixture.mistake);
      const mistake = await values();
      assert(JSON.stringify(mistake) === JSON.stringify(fixture.mistake_says), `after the mistake: ${JSON.stringify(mistake)}`);
      await answer(fixture.answer);
      const right = await values();
      assert(JSON.stringify(right) === JSON.stringify(fixture.answer_says), `after the answer: ${JSON.stringify(right)}`);
      // What Copy link copies is the page's link; headless Chromium's clipboard may stay empty.
      await press(page, "Copy link");
      await page.waitForTimeout(300);
      const link = URL_BASE + "#" + (await selfState(page)).link;
      const clipboard = await page.evaluate(() => navigator.clipboard.readText().catch(() => ""));
      assert(clipboard === "" || clipboard.endsWith(link.slice(link.indexOf("#"))), `copied ${clipboard}, the page's link is ${link}`);
      const copied = link;
      assert(copied.includes("l=exercises") && copied.includes("ck=1"), `copied ${copied}`);
      await page.close();
      const again = await browser.context.newPage();
      await again.goto(copied);
      await waitForFrames(again, 2);
      const reopened = (await selfState(again)).values;
      assert(JSON.stringify(reopened) === JSON.stringify(fixture.answer_says), `reopened: ${JSON.stringify(reopened)}`);
      await again.close();
    });
    await check("render: browser screenshots of the links the native renderer is compared with", async () => {
      const dir = process.env.QP_SHOTS || path.resolve(here, "../../target/qp-browser-shots");
      fs.mkdirSync(dir, { recursive: true });
      for (const [name, link, w, h] of MATCH_LINKS) {
        const page = await browser.context.newPage();
        await page.setViewportSize({ width: w, height: h });
        await page.goto(URL_BASE + link);
        await waitForFrames(page, 3);
        // No mouse move: a hovering pointer would show the viewport's hint.
        await quiet(page, 300, 15000);
        fs.writeFileSync(path.join(dir, `${name}.png`), await page.screenshot({ timeout: 90000 }));
        fs.writeFileSync(path.join(dir, `${name}.link`), link);
        await page.close();
      }
    });
    await check("export: the view as PNG and the animation as WebM download from the page", async () => {
      const page = await browser.context.newPage();
      await page.setViewportSize({ width: 1280, height: 1000 });
      await page.goto(URL_BASE + "#v=1&l=rotate&a=90");
      await waitForFrames(page, 2);
      // Pressed where the settled layout drew them (the resize to 1000 high moves them): quiet
      // for longer than the accessibility tree's catch-up frame (up to 500 ms after the
      // last), so that the boxes read from the tree are the settled ones.
      await quiet(page, 700, 15000);
      // The buttons under "Share" at the foot of the rotation lesson's panel, found by label.
      let download = page.waitForEvent("download", { timeout: 15000 });
      await press(page, "Save PNG");
      const png = decode(fs.readFileSync(await (await download).path()));
      // The view right of the side panel (32 % of the window's width).
      assert(png.width > 820 && png.width < 900 && png.height === 1000, `PNG is ${png.width}x${png.height}, not the view`);
      assert(coverage(png, [0.2, 0.2, 0.8, 0.8], pixel(png, 2, png.height - 2)) > 0.03, "the PNG is blank");
      download = page.waitForEvent("download", { timeout: 20000 });
      await press(page, "Record WebM (4 s)");
      const webm = fs.readFileSync(await (await download).path());
      assert(webm.length > 2000 && webm.readUInt32BE(0) === 0x1a45dfa3, `not a WebM file (${webm.length} bytes)`);
      await page.close();
    });
    await check("offline: the single-file page works opened from file://", async () => {
      const page = await browser.context.newPage();
      const problems = watch(page, "null");
      await page.goto("file://" + path.join(DIST, "quaternion-playground-offline.html") + "#v=1&l=interpolate&t=0.5");
      await waitForFrames(page, 2);
      const shot = await still(page);
      assert(coverage(shot, [0.4, 0.2, 0.9, 0.8], pixel(shot, shot.width - 5, shot.height - 5)) > 0.03, "blank");
      const requests = problems.foreign.filter((u) => !u.startsWith("file://"));
      assert(requests.length === 0, `requests: ${requests}`);
      assert(problems.pageErrors.length === 0, `page errors ${problems.pageErrors}`);
      assert((await page.evaluate(() => location.hash)).includes("l=interpolate"), "link not applied");
      await page.close();
    });
  } finally {
    await browser.close();
  }
}
