// The monkey in the page: random events from a fixed seed on the built page in Chromium —
// clicks and drags anywhere, the wheel, clicks on the labelled widgets and typing into them,
// keys, lesson and language switches by the address, window resizes. After every event: no
// error screen, no page error, no NaN or infinity in the link or in the values the page tells
// a host (`qp:get`). Every CHECK_EVERY events and at the end, the page is paused and its link
// opened in a second page: it must open without a note and give the same link back.
// The native monkey (tests/tests/integration/monkey.rs) runs far more events and also compares
// pictures; this one checks the web glue (address, history, messages, resizes of the canvas).
// `QP_BROWSER_MONKEY_EVENTS` and `QP_MONKEY_SEED` change the count and the seed.
import { launch, watch, waitForFrames, selfAsk, assert } from "./lib.mjs";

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

/** Two animation frames: the page has taken the event in and drawn. */
const settle = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

const widgets = (page) => page.evaluate(() => JSON.parse(document.getElementById("qp-canvas").dataset.widgets || "{}"));

/** Draws one event and performs it; returns what it did, for the failure message. */
async function act(page, random, lessons, size) {
  const pick = (list) => list[Math.floor(random() * list.length)];
  const [w, h] = size.current;
  const at = () => [Math.floor(random() * w), Math.floor(random() * h)];
  const kind = random();
  if (kind < 0.2) {
    const [x, y] = at();
    await page.mouse.click(x, y);
    return `click ${x},${y}`;
  }
  if (kind < 0.32) {
    const [[x0, y0], [x1, y1]] = [at(), at()];
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    await page.mouse.move(x1, y1, { steps: 3 });
    await page.mouse.up();
    return `drag ${x0},${y0} → ${x1},${y1}`;
  }
  if (kind < 0.37) {
    const [x, y] = at();
    const dy = Math.round((random() - 0.5) * 800);
    await page.mouse.move(x, y);
    await page.mouse.wheel(0, dy);
    return `wheel ${dy} at ${x},${y}`;
  }
  const labelled = Object.entries(await widgets(page));
  if (kind < 0.55 && labelled.length > 0) {
    const [label, [x, y, bw, bh]] = pick(labelled);
    await page.mouse.click(x + bw / 2, y + bh / 2);
    return `press ${JSON.stringify(label)}`;
  }
  if (kind < 0.72) {
    const text = pick(TYPED);
    if (labelled.length > 0 && random() < 0.5) {
      const [label, [x, y, bw, bh]] = pick(labelled);
      await page.mouse.click(x + bw / 2, y + bh / 2);
      await page.keyboard.press("Control+A");
      await page.keyboard.type(text);
      await page.keyboard.press("Enter");
      return `type ${JSON.stringify(text.slice(0, 20))} into ${JSON.stringify(label)}`;
    }
    await page.keyboard.type(text);
    return `type ${JSON.stringify(text.slice(0, 20))}`;
  }
  if (kind < 0.86) {
    const key = pick(KEYS);
    await page.keyboard.press(key);
    return `key ${key}`;
  }
  if (kind < 0.92) {
    const id = pick(lessons);
    await page.evaluate((id) => (location.hash = `#v=1&l=${id}`), id);
    return `lesson ${id}`;
  }
  if (kind < 0.95) {
    const lang = pick(["en", "fr"]);
    await page.evaluate((lang) => {
      const hash = location.hash.slice(1);
      location.hash = "#" + (/(^|&)lang=/.test(hash) ? hash.replace(/(^|&)lang=[^&]*/, `$1lang=${lang}`) : `${hash}&lang=${lang}`);
    }, lang);
    return `language ${lang}`;
  }
  size.current = pick(SIZES);
  await page.setViewportSize({ width: size.current[0], height: size.current[1] });
  return `resize ${size.current.join("×")}`;
}

export async function monkeySuite(URL_BASE, check) {
  const browser = await launch("webgl2", { width: 800, height: 500 });
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, new URL(URL_BASE).origin);
    await check(`monkey: ${EVENTS} random events in the page (seed ${SEED}) break nothing, and its link reopens as itself`, async () => {
      await page.goto(`${URL_BASE}#v=1&l=rotate&p=1`);
      await waitForFrames(page, 2);
      const lessons = (await page.getAttribute("#qp-canvas", "data-lessons")).split(",");
      const random = generator(SEED);
      const size = { current: [800, 500] };
      const log = [];
      const started = Date.now();
      let reopened = 0;
      const fail = (what) => {
        throw new Error(`${what}\n#   seed ${SEED}, events so far:\n${log.map((e, i) => `#   ${i + 1}. ${e}`).slice(-CHECK_EVERY).join("\n")}`);
      };
      for (let i = 1; i <= EVENTS; i++) {
        const t0 = Date.now();
        log.push(await act(page, random, lessons, size));
        await settle(page);
        if (process.env.QP_DEBUG) console.log(`# ${i}. ${log[log.length - 1]} (${Date.now() - t0} ms)`);
        if ((await page.evaluate(() => document.body.dataset.state)) === "error") fail(`the page shows its error screen: ${(await page.textContent("#qp-error")).replace(/\s+/g, " ").trim()}`);
        if (problems.pageErrors.length > 0) fail(`page error: ${problems.pageErrors[0]}`);
        const state = await selfAsk(page, { type: "qp:get" });
        if (NOT_FINITE.test(state.link)) fail(`a non-finite number in the link: ${state.link}`);
        const bad = state.values.find((v) => NOT_FINITE.test(v));
        if (bad) fail(`a non-finite number in the values: ${bad}`);
        if (i % CHECK_EVERY === 0 || i === EVENTS) {
          const { link } = await selfAsk(page, { type: "qp:pause" });
          const again = await browser.context.newPage();
          const notes = [];
          again.on("console", (m) => m.text().includes("share link") && notes.push(m.text()));
          await again.setViewportSize({ width: size.current[0], height: size.current[1] });
          await again.goto(`${URL_BASE}#${link}`);
          await waitForFrames(again, 2);
          const back = (await selfAsk(again, { type: "qp:get" })).link;
          await again.close();
          if (notes.length > 0) fail(`the link ${link} reopens with notes: ${notes.join("; ")}`);
          if (back !== link) fail(`the link ${link} reopens as ${back}`);
          reopened++;
        }
      }
      const seconds = (Date.now() - started) / 1000;
      console.log(`# monkey (page): ${EVENTS} events in ${seconds.toFixed(1)} s (${(EVENTS / seconds).toFixed(1)} events/s), seed ${SEED}, ${reopened} links reopened, 0 failures`);
      assert(problems.consoleErrors.length === 0, `console errors: ${problems.consoleErrors.slice(0, 3)}`);
    });
  } finally {
    await browser.close();
  }
}
