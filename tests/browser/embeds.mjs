// Many embeds: a long course page with 24 playgrounds, half of the page's origin and half of
// another (the playground server's port), each scrolled into view in turn. Chromium keeps 16
// WebGL contexts a process and drops the oldest beyond; frames out of view give theirs back
// (web/loader.js, park) and start again when scrolled back.
import path from "node:path";
import { launch, watch, assert, serve } from "./lib.mjs";


const LINKS = [
  "v=1&l=rotate&p=1",
  "v=1&l=compose&t=1",
  "v=1&l=interpolate&t=0.5",
  "v=1&l=sphere3",
  "v=1&l=complex",
  "v=1&l=represent",
];
const COUNT = 24;

function longPage(base, other) {
  const frames = Array.from({ length: COUNT }, (_, i) => {
    const origin = i % 2 === 0 ? base : other;
    return `<h2>Part ${i + 1}</h2><p style="height:400px">Text of the course.</p>
<iframe id="f${i}" loading="lazy" src="${origin}?embed#${LINKS[i % LINKS.length]}" width="480" height="270" style="border:0"></iframe>`;
  });
  return `<!DOCTYPE html><html><head><meta charset="utf-8"><title>Course</title></head><body>${frames.join("\n")}<div style="height:800px"></div></body></html>`;
}

/** The frame's document once it is the playground (a lazy frame starts as about:blank). */
async function playground(page, i) {
  const frame = await (await page.$(`#f${i}`)).contentFrame();
  return frame && frame.url().includes("?embed") ? frame : null;
}

/** Waits until frame `i` runs and has drawn twice (or shows its error screen); its state. */
async function drawn(page, i, timeout = 60000) {
  const end = Date.now() + timeout;
  let state = "none";
  while (Date.now() < end) {
    const frame = await playground(page, i);
    if (frame) {
      state = await frame
        .evaluate(() => (document.body.dataset.state === "running" && Number(document.getElementById("qp-canvas")?.dataset.frames || 0) < 2 ? "starting" : document.body.dataset.state || "loading"))
        .catch(() => "navigating");
      if (state === "running" || state === "error") return state;
    }
    await page.waitForTimeout(200);
  }
  return state;
}

/** The state of every frame loaded so far: "running", "parked", "recovering", "error"... */
async function states(page) {
  const out = [];
  for (let i = 0; i < COUNT; i++) {
    const frame = await playground(page, i);
    const state = frame
      ? await Promise.race([frame.evaluate(() => document.body.dataset.state || "loading").catch(() => "gone"), new Promise((r) => setTimeout(() => r("silent"), 2000))])
      : "none";
    out.push(state);
  }
  return out;
}

export async function embedsSuite(URL_BASE, check) {
  const dist = path.resolve(process.env.QP_DIST || "../../dist");
  // A course site on its own port (Chromium does not let a page that Playwright made up
  // load frames of another loopback origin): the long page, and dist/ beside it, so that
  // half the frames are of the page's origin and half of the playground server's.
  const [server, origin] = await serve({ pages: { "/course.html": () => longPage("/", URL_BASE) }, dirs: { "/": dist } });
  const course = `${origin}/`;
  const browser = await launch("webgl2");
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, new URL(course).origin);
    let live = [];
    await check(`embeds: ${COUNT} frames of two origins in a long page each draw when scrolled into view`, async () => {
      await page.goto(`${course}course.html`);
      for (let i = 0; i < COUNT; i++) {
        await page.evaluate((i) => document.getElementById(`f${i}`).scrollIntoView({ block: "center" }), i);
        const state = await drawn(page, i);
        if (process.env.QP_DEBUG) console.log(`# frame ${i + 1}: ${state}`);
        assert(state === "running", `frame ${i + 1} shows ${state}`);
        const now = await states(page);
        live.push(now.filter((s) => s === "running" || s === "recovering").length);
        assert(!now.includes("error"), `frame ${now.indexOf("error") + 1} shows its error screen after frame ${i + 1}`);
      }
      console.log(`# embeds: frames live (holding a GPU context) after each scroll: ${live.join(" ")}`);
      assert(Math.max(...live) <= 16, `${Math.max(...live)} frames hold a context at once`);
    });
    await check("embeds: scrolled back to the first, it starts again in its state and draws", async () => {
      await page.evaluate(() => document.getElementById("f0").scrollIntoView({ block: "center" }));
      const state = await drawn(page, 0);
      assert(state === "running", `the first frame shows ${state}`);
      const frame = await playground(page, 0);
      const parks = await frame.evaluate(() => Number(document.body.dataset.parks || 0));
      assert(parks >= 1, "the first frame never gave its context back");
      const restarts = await frame.evaluate(() => Number(document.body.dataset.restarts || 0));
      assert(restarts === 0, `the first frame lost its GPU ${restarts} times`);
      // It was playing when it went out of view: it plays on (the address says so).
      await frame.waitForFunction(() => location.hash.includes("l=rotate") && location.hash.includes("p=1"), null, { timeout: 10000 }).catch(() => {});
      const hash = await frame.evaluate(() => location.hash);
      assert(hash.includes("l=rotate") && hash.includes("p=1"), `back in view it is at ${hash}`);
      assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.slice(0, 3)}`);
    });
  } finally {
    await browser.close();
    server.close();
  }
}
