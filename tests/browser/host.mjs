// A hostile host: a page on another origin floods an embedded playground with malformed,
// oversized, deeply nested, wrong-typed and rapid messages, while a second frame, sandboxed
// (`allow-scripts` alone: an opaque origin), must still start, draw and answer.
import { launch, watch, assert, serve } from "./lib.mjs";


const MAIN = "v=1&l=rotate&p=1";
const SANDBOXED = "v=1&l=compose&t=1";

function hostPage(play) {
  return `<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>Host</title></head><body>
<iframe id="main" src="${play}?embed#${MAIN}" width="640" height="360" style="border:0"></iframe>
<iframe id="boxed" sandbox="allow-scripts" src="${play}?embed#${SANDBOXED}" width="480" height="270" style="border:0"></iframe>
<script>
window.replies = { main: [], boxed: [] };
window.ready = { main: false, boxed: false };
const source = (w) => (w === document.getElementById("main").contentWindow ? "main" : w === document.getElementById("boxed").contentWindow ? "boxed" : "other");
window.addEventListener("message", (e) => {
  const from = source(e.source);
  if (from === "other" || !e.data || typeof e.data !== "object") return;
  if (e.data.type === "qp:ready") window.ready[from] = true;
  if (e.data.type === "qp:done" || e.data.type === "qp:state") window.replies[from].push(e.data);
});
</script></body></html>`;
}

/** In the host page: `seconds` of messages at `perSecond`, every 40th a well-formed request with an id. */
function flood({ seconds, perSecond }) {
  const target = document.getElementById("main").contentWindow;
  const big = "x".repeat(1 << 20);
  const nested = () => {
    let o = { type: "qp:set", link: "v=1" };
    for (let i = 0; i < 500; i++) o = { type: "qp:set", link: o };
    return o;
  };
  const junk = [
    () => null,
    () => 42,
    () => "qp:play",
    () => JSON.stringify({ type: "qp:play" }),
    () => [1, 2, 3],
    () => ({}),
    () => ({ type: 7 }),
    () => ({ type: "qp:" }),
    () => ({ type: "qp:__proto__" }),
    () => ({ type: "qp:toString" }),
    () => ({ type: "qp:constructor" }),
    () => ({ type: "qp:nope" }),
    () => ({ type: "qp:seek", t: "half" }),
    () => ({ type: "qp:seek", t: NaN }),
    () => ({ type: "qp:seek", t: Infinity }),
    () => ({ type: "qp:step", n: 1e9 }),
    () => ({ type: "qp:step", n: 0.5 }),
    () => ({ type: "qp:set" }),
    () => ({ type: "qp:set", link: 12 }),
    () => ({ type: "qp:set", link: { toString: "v=1" } }),
    () => ({ type: "qp:set", link: big }),
    () => ({ type: "junk", blob: big }),
    () => ({ type: "qp:done", request: "qp:get" }),
    () => nested(),
    () => ({ type: "qp:state", link: "v=1&l=cost" }),
    () => new Date(),
    () => new Uint8Array(1024),
  ];
  // Requests that leave the lesson playing, so the frame's pace is comparable throughout.
  const ok = [() => ({ type: "qp:get" })];
  const ids = [];
  let sent = 0;
  let bigSent = 0;
  return new Promise((resolve) => {
    const start = performance.now();
    const tick = () => {
      const due = Math.min(seconds, (performance.now() - start) / 1000) * perSecond;
      while (sent < due) {
        if (sent % 40 === 0) {
          const m = ok[(sent / 40) % ok.length]();
          m.id = `ok-${sent}`;
          ids.push(m.id);
          target.postMessage(m, "*");
        } else {
          const m = junk[sent % junk.length]();
          // The megabyte messages once a second each, not a thousand times (that is a memory test).
          if (m && (m.link === big || m.blob === big)) {
            if (bigSent >= seconds * 2) {
              sent++;
              continue;
            }
            bigSent++;
          }
          target.postMessage(m, "*");
        }
        sent++;
      }
      if (performance.now() - start < seconds * 1000) setTimeout(tick, 5);
      else resolve({ sent, ids, bigSent, ms: performance.now() - start });
    };
    tick();
  });
}

/** In the frame: the intervals between animation frames over `ms` (the page's own pace). */
function frameIntervals(ms) {
  return new Promise((resolve) => {
    const times = [];
    const end = performance.now() + ms;
    const step = (t) => {
      times.push(t);
      if (t < end) requestAnimationFrame(step);
      else resolve(times.slice(1).map((t, i) => t - times[i]));
    };
    requestAnimationFrame(step);
  });
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)] || 0;

export async function hostSuite(URL_BASE, check) {
  // On localhost: another origin than the playground's 127.0.0.1.
  const [server, hostOrigin] = await serve({ pages: { "/host.html": () => hostPage(URL_BASE) }, host: "localhost" });
  const hostUrl = `${hostOrigin}/host.html`;
  const browser = await launch("webgl2");
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, new URL(URL_BASE).origin);
    const warnings = [];
    page.on("console", (m) => {
      if (m.type() === "warning" && m.text().includes("Quaternion Playground")) warnings.push(m.text());
    });
    const frames = {};
    const frame = (link) => frames[link];
    let figures = {};
    await check("host: both frames start, the sandboxed one (an opaque origin) too", async () => {
      await page.goto(hostUrl);
      await page.waitForFunction(() => window.ready.main && window.ready.boxed, null, { timeout: 90000 });
      frames[MAIN] = await (await page.$("#main")).contentFrame();
      frames[SANDBOXED] = await (await page.$("#boxed")).contentFrame();
      for (const link of [MAIN, SANDBOXED]) {
        const f = frame(link);
        assert(f, `no frame for ${link}`);
        await f.waitForFunction(() => Number(document.getElementById("qp-canvas").dataset.frames) >= 2, null, { timeout: 60000 });
        assert(await f.isHidden("#qp-error"), `${link}: the error screen is shown`);
      }
    });
    await check("host: the sandboxed frame answers qp:get", async () => {
      await page.evaluate(() => document.getElementById("boxed").contentWindow.postMessage({ type: "qp:get", id: "boxed-1" }, "*"));
      await page.waitForFunction(() => window.replies.boxed.some((r) => r.id === "boxed-1"), null, { timeout: 10000 });
      const reply = await page.evaluate(() => window.replies.boxed.find((r) => r.id === "boxed-1"));
      assert(reply.type === "qp:state" && reply.link.includes("l=compose"), JSON.stringify(reply));
    });
    await check("host: 3 000 hostile messages at 1 000/s: every well-formed request answered, nothing else, the frame keeps its pace", async () => {
      const f = frame(MAIN);
      const within = (p, what) => Promise.race([p, new Promise((_, reject) => setTimeout(() => reject(new Error(`${what}: no answer in 60 s`)), 60000))]);
      const before = await within(f.evaluate(frameIntervals, 2000), "frame pace before");
      const [during, sent] = await Promise.all([
        within(f.evaluate(frameIntervals, 3000), "frame pace during"),
        within(page.evaluate(flood, { seconds: 3, perSecond: 1000 }), "flood"),
      ]);
      await page.waitForTimeout(1500);
      const replies = await page.evaluate(() => window.replies.main);
      const ids = new Set(sent.ids);
      const stray = replies.filter((r) => !ids.has(r.id));
      const answered = new Set(replies.map((r) => r.id));
      const missing = sent.ids.filter((id) => !answered.has(id));
      figures = { sent: sent.sent, wellFormed: sent.ids.length, megabyte: sent.bigSent, replies: replies.length, before: median(before), during: median(during), warnings: warnings.length };
      console.log(`# host: ${JSON.stringify(figures)}`);
      assert(stray.length === 0, `answered ${stray.length} malformed messages, e.g. ${String(JSON.stringify(stray[0])).slice(0, 200)}`);
      assert(missing.length === 0, `${missing.length} of ${sent.ids.length} well-formed requests unanswered`);
      assert(sent.sent >= 2900, `only ${sent.sent} messages sent`);
      // Frames keep coming at the page's pace: the median interval at most 1.5× (and 20 ms) longer.
      assert(during.length > 5, `${during.length} frames in 3 s of messages`);
      assert(figures.during <= 1.5 * figures.before + 20, `median frame interval ${figures.during.toFixed(1)} ms during, ${figures.before.toFixed(1)} ms before`);
      assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.slice(0, 3)}`);
      assert(problems.consoleErrors.length === 0, `console errors: ${problems.consoleErrors.slice(0, 3)}`);
      assert(await f.isHidden("#qp-error"), "the error screen is shown");
      // A console is for people: a few warnings, then one saying the rest are not reported.
      assert(warnings.length <= 12, `${warnings.length} warnings in the console`);
    });
    await check("host: a garbled qp:set behaves like opening that link", async () => {
      const garbled = "v=1&l=rotate&n=zz,1&a=4000&p=maybe&sp=-";
      await page.evaluate((link) => document.getElementById("main").contentWindow.postMessage({ type: "qp:set", link, id: "garbled" }, "*"), garbled);
      await page.waitForFunction(() => window.replies.main.some((r) => r.id === "garbled"), null, { timeout: 10000 });
      const reply = await page.evaluate(() => window.replies.main.find((r) => r.id === "garbled"));
      assert(reply.notes.length > 0, `no notes for ${garbled}`);
      const opened = await browser.context.newPage();
      await opened.goto(`${URL_BASE}#${garbled}`);
      await opened.waitForFunction(() => Number(document.getElementById("qp-canvas")?.dataset.frames || 0) >= 2, null, { timeout: 60000 });
      const state = await opened.evaluate(
        () =>
          new Promise((resolve) => {
            window.addEventListener("message", (e) => e.data && e.data.id === "own" && e.data.type === "qp:state" && resolve(e.data));
            window.postMessage({ type: "qp:get", id: "own" }, window.location.origin);
          }),
      );
      await opened.close();
      assert(state.link === reply.link, `qp:set gives ${reply.link}, opening the link gives ${state.link}`);
    });
  } finally {
    await browser.close();
    server.close();
  }
}
