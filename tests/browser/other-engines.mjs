// The page in Firefox and in WebKitGTK (Safari's engine), on WebGL2: every lesson's link
// draws, Space plays, a typed number reaches the link, a real wheel notch (xdotool) zooms as
// far as Chromium's, Escape and Page Down in an embed reach a reveal.js deck on another
// origin, the accessibility tree (French, named controls, the view in words), the canvas is as sharp as the screen at devicePixelRatio 1 and 2, and the offline
// file opens from file://; and a short run of the page's monkey (monkey.mjs).
//
//   QP_URL=http://127.0.0.1:8080/ QP_DIST=dist xvfb-run -a node tests/browser/other-engines.mjs [firefox,webkit]
//   (QP_ONLY=monkey: only the checks whose name holds "monkey")
//
// Prints one line per check and ends with `N passed, M failed`. QP_SHOTS: where the rotation
// and interpolation lessons' screenshots go (<engine>-<lesson>.png).
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { openEngine } from "./engines.mjs";
import { serveDeck } from "./reveal.mjs";
import { monkeyRun } from "./monkey.mjs";
import { checks, decode, coverage, pixel, changedPixels, assert, treeBoxes } from "./lib.mjs";
import { sleep } from "./webdriver.mjs";

const BASE = (process.env.QP_URL || "http://127.0.0.1:8080/").replace(/#.*$/, "");
const DIST = process.env.QP_DIST;
const SHOTS = process.env.QP_SHOTS;
const ENGINES = (process.argv[2] || "firefox,webkit").split(",");
const { check: checkAll, counts, summary } = checks();
// QP_ONLY=<words>: only the checks whose name holds them (and the browser's start), while working.
const check = (name, fn) => (!process.env.QP_ONLY || name.includes(process.env.QP_ONLY) || name.endsWith("the browser starts") ? checkAll(name, fn) : undefined);
// The monkey's events per engine here (Chromium's run is longer); QP_ENGINES_MONKEY_EVENTS.
const MONKEY_EVENTS = Number(process.env.QP_ENGINES_MONKEY_EVENTS || 40);

const STATE = `
  const c = document.getElementById("qp-canvas");
  return {
    state: document.body ? document.body.dataset.state || "" : "",
    frames: Number((c && c.dataset.frames) || 0),
    started: Boolean(c && c.dataset.started),
    backend: (c && c.dataset.backend) || "",
    lesson: (c && c.dataset.lesson) || "",
    lessons: (c && c.dataset.lessons) || "",
    widgets: (${treeBoxes})(document),
    hash: location.hash,
    detail: (document.getElementById("qp-error-detail") || {}).textContent || "",
    canvas: c ? { width: c.width, height: c.height, css: [c.clientWidth, c.clientHeight] } : null,
    dpr: devicePixelRatio,
  };`;

/** Goes to `url` from about:blank and waits until the app started and drew `frames` frames. */
async function openOnce(tab, url, frames, timeoutMs) {
  await tab.go("about:blank");
  await tab.go(url);
  const end = Date.now() + timeoutMs;
  for (;;) {
    let s = null;
    try {
      s = await tab.run(STATE);
    } catch (_) {
      // Mid-navigation: ask again.
    }
    if (s && s.state === "error") throw Object.assign(new Error(`crash screen: ${s.detail}`), { crashScreen: true });
    if (s && s.started && s.frames >= frames) return s;
    if (Date.now() > end) throw new Error(`no frame after ${timeoutMs} ms: ${JSON.stringify(s)}`);
    await sleep(100);
  }
}

/**
 * [`openOnce`], and once more in a fresh tab when the browser's page stopped answering (its
 * web process died: WebKitGTK's, now and then, docs/testing.md). The crash screen is the
 * page's own failure: never tried again.
 */
async function open(tab, url, frames = 2, timeoutMs = 60000) {
  try {
    return await openOnce(tab, url, frames, timeoutMs);
  } catch (e) {
    if (e.crashScreen || !tab.renew) throw e;
    await tab.renew(String(e.message || e).slice(0, 160));
    return openOnce(tab, url, frames, timeoutMs);
  }
}

/** A tab that `renew` replaces by a fresh one; the renewals are counted and printed. */
async function renewableTab(engine, engineName) {
  let inner = await engine.tab();
  const tab = { renewals: 0 };
  for (const m of ["go", "run", "click", "move", "drag", "wheel", "press", "type", "resize", "screenshot", "close"]) tab[m] = (...args) => inner[m](...args);
  tab.renew = async (why) => {
    tab.renewals++;
    console.log(`# ${engineName}: the browser's page stopped answering (${why}); a fresh tab takes over`);
    await inner.close().catch(() => {});
    inner = await engine.tab();
  };
  return tab;
}

/** The share of the picture's pixels that differ from the picture's background. */
function drawnShare(img, widgets) {
  const [x, y, w, h] = widgets["qp:picture"];
  const box = [x / img.width, y / img.height, (x + w) / img.width, (y + h) / img.height];
  const bg = pixel(img, Math.round(x + w - 4), Math.round(y + h - 4));
  return coverage(img, box, bg);
}

/** Waits until the app has drawn more than `frames` frames and stays idle for a moment. */
async function settle(tab) {
  let last = -1;
  for (let i = 0; i < 40; i++) {
    const { frames } = await tab.run(STATE);
    if (frames === last) return;
    last = frames;
    await sleep(250);
  }
}

async function suite(engineName) {
  let engine;
  await check(`${engineName}: the browser starts`, async () => {
    engine = await openEngine(engineName);
    console.log(`# ${engineName}: ${engine.name}`);
  });
  if (!engine) return;
  const tab = await renewableTab(engine, engineName);
  try {
    let lessons = [];
    await check(`${engineName}: the page draws on WebGL2 at devicePixelRatio 1, its canvas as sharp as the screen`, async () => {
      const s = await open(tab, `${BASE}#v=1&l=rotate`);
      lessons = s.lessons.split(",");
      assert(s.backend === "WebGL2", `backend ${s.backend}`);
      const { width, height, css } = s.canvas;
      assert(s.dpr === 1 && width === Math.round(css[0] * s.dpr) && height === Math.round(css[1] * s.dpr), JSON.stringify(s.canvas) + ` at ${s.dpr}`);
    });
    await check(`${engineName}: every lesson's link draws`, async () => {
      const blank = [];
      for (const id of lessons) {
        const s = await open(tab, `${BASE}#v=1&l=${id}`);
        assert(s.lesson === id, `${id}: shows ${s.lesson}`);
        await settle(tab);
        const png = await tab.screenshot();
        const share = drawnShare(decode(png), s.widgets);
        if (share < 0.03) blank.push(`${id} (${(share * 100).toFixed(1)} % drawn)`);
        if (SHOTS && ["rotate", "interpolate"].includes(id)) {
          fs.mkdirSync(SHOTS, { recursive: true });
          fs.writeFileSync(path.join(SHOTS, `${engineName}-${id}.png`), png);
        }
      }
      assert(blank.length === 0, `blank pictures: ${blank.join(", ")}`);
    });
    await check(`${engineName}: Space plays the rotation, and the link follows`, async () => {
      const s = await open(tab, `${BASE}#v=1&l=rotate`);
      await settle(tab);
      const before = decode(await tab.screenshot());
      await tab.run(`document.getElementById("qp-canvas").focus();`);
      await tab.press("Space");
      await sleep(1000);
      await tab.press("Space");
      await settle(tab);
      const after = decode(await tab.screenshot());
      const { hash } = await tab.run(STATE);
      const n = changedPixels(before, after);
      assert(n > 500, `only ${n} pixels changed`);
      assert(hash !== s.hash, `the link stayed ${hash}`);
    });
    await check(`${engineName}: a number typed into a field reaches the link`, async () => {
      const s = await open(tab, `${BASE}#v=1&l=rotate`);
      const field = s.widgets["Axis N x"];
      assert(field, `no "Axis N x" among ${Object.keys(s.widgets).join(", ")}`);
      const [x, y, w, h] = field;
      await tab.click(x + w / 2, y + h / 2);
      await sleep(300);
      await tab.press("Control+A");
      await tab.type("0.25");
      await tab.press("Enter");
      await settle(tab);
      const { hash } = await tab.run(STATE);
      assert(hash !== s.hash && /0\.25/.test(hash), `link ${hash}`);
    });
    await check(`${engineName}: the accessibility tree speaks French for a French link, names the controls and tells the view`, async () => {
      const s = await open(tab, `${BASE}#v=1&l=rotate&lang=fr&n=0,0,1&a=90`);
      await settle(tab);
      const names = Object.keys((await tab.run(STATE)).widgets);
      const seen = await tab.run(`return {
        lang: document.documentElement.lang,
        title: document.title,
        told: [...document.querySelectorAll("#qp-a11y [role=img]")].map((el) => (el.getAttribute("aria-description") || "").replace(/\u00a0/g, " ")),
      };`);
      assert(s.lesson === "rotate" && seen.lang === "fr" && /Quaternion Playground/.test(seen.title), JSON.stringify(seen));
      for (const name of ["Axe N x", "Angle de rotation 2Φ", "Lecture", "Copier le lien"]) assert(names.includes(name), `no "${name}" among ${names.join(", ")}`);
      assert(seen.told.some((t) => t.startsWith("L'avion a tourné de 90,0° autour de N = (+0,000 ; +0,000 ; +1,000)")), `the pictures say ${seen.told.join(" | ")}`);
    });
    await check(`${engineName}: in a phone-sized window, a keyboard that covers the page without resizing it (as on iOS) leaves the focused field in the part seen, taking typing`, async () => {
      await tab.resize(400, 860);
      try {
        await tab.go("about:blank");
        const s = await open(tab, `${BASE}#v=1&l=rotate&n=1,1,1`);
        await settle(tab);
        const { widgets, inner } = await tab.run(`return { widgets: (${treeBoxes})(document), inner: innerHeight };`);
        const seenHeight = Math.round(inner * 0.6);
        const field = widgets["Axis N x"];
        assert(field && field[1] > seenHeight, `"Axis N x" is not where the keyboard would cover it: ${JSON.stringify(field)}, ${inner} high (${s.canvas.css})`);
        await tab.click(field[0] + field[2] / 2, field[1] + field[3] / 2);
        await sleep(300);
        await tab.run(
          `const h = arguments[0];
           Object.defineProperty(visualViewport, "height", { get: () => h, configurable: true });
           visualViewport.dispatchEvent(new Event("resize"));`,
          seenHeight,
        );
        await settle(tab);
        const seen = await tab.run(`const c = document.getElementById("qp-canvas");
          return { css: c.clientHeight, active: document.activeElement && document.activeElement.tagName, field: (${treeBoxes})(document)["Axis N x"] };`);
        assert(seen.css === seenHeight, `the canvas is ${seen.css} high, the part seen ${seenHeight}`);
        assert(seen.active === "INPUT", `the app's input lost the focus: ${JSON.stringify(seen)}`);
        assert(seen.field && seen.field[1] >= 0 && seen.field[1] + seen.field[3] <= seenHeight, `the field is outside the part seen: ${JSON.stringify(seen.field)} in ${seenHeight}`);
        await tab.press("Control+A");
        await tab.type("0.5");
        await tab.press("Enter");
        await settle(tab);
        const { hash } = await tab.run(STATE);
        assert(/[#&]n=0.5,1,1(&|$)/.test(hash), `typed text did not arrive: ${hash}`);
      } finally {
        await tab.resize(1280, 800);
      }
    });
    await check(`${engineName}: in a page that frames the playground, a click into a field types into it`, async () => {
      // A course page: our own example deck (same origin, so the test can read the frame),
      // its body replaced by one frame of the rotation lesson.
      await tab.go("about:blank");
      await tab.go(`${BASE}web/slides.html`);
      await tab.run(
        `document.body.innerHTML = '<iframe id="course" src="' + arguments[0] + '" width="800" height="600" style="position:absolute;left:30px;top:40px;border:0"></iframe>';`,
        `${BASE}#v=1&l=rotate&n=1,1,1`,
      );
      const inFrame = `const f = document.getElementById("course"), d = f.contentDocument, c = d && d.getElementById("qp-canvas");
        return c ? { frames: Number(c.dataset.frames || 0), widgets: (${treeBoxes})(d), hash: f.contentWindow.location.hash,
          at: [f.offsetLeft, f.offsetTop], active: d.activeElement && d.activeElement.tagName } : null;`;
      let seen = null;
      for (let i = 0; i < 600 && !(seen && seen.frames > 2 && seen.widgets["Axis N x"]); i++) {
        await sleep(100);
        seen = await tab.run(inFrame);
      }
      const field = seen && seen.widgets["Axis N x"];
      assert(field, `the framed page has no "Axis N x": ${JSON.stringify(seen && Object.keys(seen.widgets))}`);
      await tab.click(seen.at[0] + field[0] + field[2] / 2, seen.at[1] + field[1] + field[3] / 2);
      await sleep(300);
      assert((await tab.run(inFrame)).active === "INPUT", "the click did not give the framed page's input the focus");
      await tab.press("Control+A");
      await tab.type("0.75");
      await tab.press("Enter");
      let hash = "";
      for (let i = 0; i < 50 && !/[#&]n=0.75,1,1(&|$)/.test(hash); i++) {
        await sleep(100);
        hash = (await tab.run(inFrame)).hash;
      }
      assert(/[#&]n=0.75,1,1(&|$)/.test(hash), `typed text did not arrive in the frame: ${hash}`);
    });
    await check(`${engineName}: a real wheel notch zooms the view as far as Chromium's (within 10 %)`, async () => {
      // The camera's distance, from the link's c (yaw, pitch, distance): 4 at the start,
      // not the lesson's default, so that the link writes it before and after.
      const distance = (hash) => Number(/[#&]c=[^,&]*,[^,&]*,([^&]*)/.exec(hash)?.[1]);
      // How far one wheel event, then the view settled, moved the camera.
      const factor = async (wheel) => {
        const s = await open(tab, `${BASE}#v=1&l=rotate&c=0.6,0.45,4`);
        const [x, y, w, h] = s.widgets["qp:picture"];
        const at = [x + w / 2, y + h / 2];
        await tab.move(...at);
        await settle(tab);
        await wheel(at);
        await sleep(500);
        await settle(tab);
        return distance((await tab.run(STATE)).hash) / distance(s.hash);
      };
      // Chromium's notch under Xvfb is 120 pixels (docs/testing.md): as a pixel event here.
      const chromium = await factor(async (at) => {
        await tab.run(
          `const [x, y] = arguments;
           document.getElementById("qp-canvas").dispatchEvent(new WheelEvent("wheel", { deltaY: 120, deltaMode: 0, clientX: x, clientY: y, bubbles: true, cancelable: true }));`,
          ...at,
        );
      });
      // This engine's own notch: X's wheel button in its window, where the view is.
      const own = await factor(async (at) => {
        const [sx, sy] = await tab.run(
          `const [x, y] = arguments;
           return [Math.round(screenX + (outerWidth - innerWidth) / 2 + x), Math.round(screenY + (outerHeight - innerHeight) + y)];`,
          ...at,
        );
        execFileSync("xdotool", ["mousemove", String(sx), String(sy)]);
        await sleep(200);
        execFileSync("xdotool", ["click", "5"]);
      });
      console.log(`# ${engineName}: a notch zooms by ${own.toFixed(3)}, Chromium's by ${chromium.toFixed(3)}`);
      // The view zooms by e^(0.002 × points): e^0.24 for 120 pixels.
      assert(Math.abs(chromium - Math.exp(0.24)) < 0.02, `the 120-pixel wheel zoomed by ${chromium}`);
      assert(Math.abs(own / chromium - 1) < 0.1, `a notch zooms by ${own.toFixed(3)}, Chromium's by ${chromium.toFixed(3)}`);
    });
    await check(`${engineName}: in a reveal.js deck on another origin, Escape and Page Down in the embed reach the deck`, async () => {
      const [server, origin] = await serveDeck(BASE);
      try {
        await tab.go("about:blank").catch((e) => tab.renew(String(e.message || e).slice(0, 160)));
        await tab.go(`${origin}/deck.html`);
        const until = async (what, script) => {
          for (let i = 0; i < 600; i++) {
            if (await tab.run(script).catch(() => false)) return;
            await sleep(100);
          }
          throw new Error(`${what}; the deck heard ${JSON.stringify(await tab.run("return window.qpSeen || [];"))}`);
        };
        await until("the embed never said it was ready", `return document.body.dataset.ready === "1" && (window.qpSeen || []).includes("qp:ready");`);
        const [x, y, w, h] = await tab.run(`const r = document.querySelector("iframe").getBoundingClientRect(); return [r.x, r.y, r.width, r.height];`);
        await sleep(500);
        await tab.click(x + w / 2, y + h / 2);
        await sleep(300);
        await tab.press("Escape");
        await until("Escape did not reach the deck", `return (window.qpSeen || []).includes("qp:key Escape");`);
        await tab.click(x + w / 2, y + h / 2);
        await sleep(300);
        await tab.press("PageDown");
        await until("Page Down did not turn the slide", `return window.Reveal.getIndices().h === 1;`);
      } finally {
        server.close();
      }
    });
    await check(`${engineName}: the offline file draws from file://`, async () => {
      assert(DIST, "QP_DIST is not set");
      const file = `file://${path.resolve(DIST, "quaternion-playground-offline.html")}#v=1&l=compose`;
      const s = await open(tab, file);
      assert(s.lesson === "compose" && s.backend === "WebGL2", JSON.stringify({ lesson: s.lesson, backend: s.backend }));
      await settle(tab);
      const share = drawnShare(decode(await tab.screenshot()), s.widgets);
      assert(share > 0.03, `only ${(share * 100).toFixed(1)} % of the picture drawn`);
    });
    await check(`${engineName}: ${MONKEY_EVENTS} of the monkey's random events break nothing, and the link reopens as itself`, async () => {
      // The monkey's driver: the tab, its coordinates kept inside the page's viewport.
      const driver = async (t) => {
        const inner = () => t.run("return [innerWidth, innerHeight];");
        const d = { ...t, size: await inner() };
        d.resize = async (w, h) => {
          await t.resize(w, h);
          return inner();
        };
        return d;
      };
      await tab.go("about:blank");
      const line = await monkeyRun({
        driver: await driver(tab),
        // WebKitWebDriver keeps one session: the link reopens in the same tab, freshly loaded,
        // after the monkey's last event (checkEvery below).
        async openTab() {
          await tab.go("about:blank");
          return { ...(await driver(tab)), close: async () => {} };
        },
        url: `${BASE}#v=1&l=rotate&p=1`,
        events: MONKEY_EVENTS,
        seed: Number(process.env.QP_MONKEY_SEED || 0x5eed),
        checkEvery: MONKEY_EVENTS,
      });
      console.log(`# ${engineName} monkey: ${line}`);
    });
  } finally {
    if (tab.renewals) console.log(`# ${engineName}: ${tab.renewals} fresh tab(s) after the page stopped answering`);
    await tab.close();
    await engine.stop();
  }
  await check(`${engineName}: at devicePixelRatio 2 the canvas has twice the CSS size in pixels`, async () => {
    const sharp = await openEngine(engineName, { scale: 2 });
    try {
      const t = await sharp.tab();
      const s = await open(t, `${BASE}#v=1&l=rotate`);
      const { width, height, css } = s.canvas;
      assert(s.dpr === 2, `devicePixelRatio ${s.dpr}`);
      assert(width === Math.round(css[0] * 2) && height === Math.round(css[1] * 2), JSON.stringify(s.canvas));
      await t.close();
    } finally {
      await sharp.stop();
    }
  });
}

for (const engine of ENGINES) await suite(engine);
console.log(summary());
process.exit(counts.failed === 0 ? 0 : 1);
