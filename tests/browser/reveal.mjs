// A real slide framework on another origin: a reveal.js deck (from npm) served by a small
// Node server on its own port embeds three share links, the first loaded at once, the other
// two lazily (reveal.js's data-src, which it also unloads when their slide is left).
import path from "node:path";
import { fileURLToPath } from "node:url";
import { launch, settles, watch, assert, serve } from "./lib.mjs";
import { checkPrinted } from "./print.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const REVEAL = path.join(here, "node_modules/reveal.js/dist");


function deck(play) {
  const frame = (attr, link) =>
    `<iframe ${attr}="${play}?embed#${link}" width="640" height="360" style="border:0" title="Quaternion Playground"></iframe>`;
  return `<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>Deck</title>
<link rel="stylesheet" href="/reveal/reveal.css"><link rel="stylesheet" href="/reveal/theme/black.css"></head>
<body><div class="reveal"><div class="slides">
<section><h3>Rotation</h3>${frame("src", "v=1&l=rotate&n=0,0,1&a=90")}</section>
<section><h3>Composition</h3>${frame("data-src", "v=1&l=compose&r=1,0,0,90;0,0,1,90&t=1")}</section>
<section><h3>Interpolation</h3>${frame("data-src", "v=1&l=interpolate&t=0.5")}</section>
</div></div>
<script>
// What the embeds tell the deck, for the tests: message types, and qp:key's keys.
addEventListener("message", (e) => {
  const d = e.data;
  (window.qpSeen ||= []).push(typeof d === "string" ? d : d && d.type === "qp:key" ? "qp:key " + d.key : d && d.type);
});
</script>
<script type="module">
import Reveal from "/reveal/reveal.mjs";
window.Reveal = Reveal;
// Printed (?print-pdf), reveal.js loads no lazy frame unless told to preload them.
Reveal.initialize({ hash: false, transition: "none", preloadIframes: location.search.includes("print-pdf") || null }).then(() => (document.body.dataset.ready = "1"));
</script></body></html>`;
}

/** Serves the deck and reveal.js's files on localhost; resolves to the server and its origin. */
export function serveDeck(play) {
  return serve({ pages: { "/deck.html": () => deck(play) }, dirs: { "/reveal/": REVEAL }, host: "localhost" });
}

export async function revealSuite(URL_BASE, check) {
  const [server, origin] = await serveDeck(URL_BASE);
  const browser = await launch("webgl2");
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, origin);
    const frameOf = (part) => page.frames().find((f) => f.url().includes(part));
    const frames = (part) => frameOf(part).evaluate(() => Number(document.getElementById("qp-canvas").dataset.frames));
    const slide = () => page.evaluate(() => window.Reveal.getIndices().h);
    await check("reveal.js on another origin: an embed takes no focus, plays on Space, and the remote's Page Down turns the page", async () => {
      await page.goto(`${origin}/deck.html`);
      await page.waitForFunction(() => document.body.dataset.ready === "1", null, { timeout: 30000 });
      for (let i = 0; i < 600 && !frameOf("l=rotate"); i++) await page.waitForTimeout(100);
      await frameOf("l=rotate").waitForFunction(() => Number(document.getElementById("qp-canvas")?.dataset.frames) > 1, null, { timeout: 60000 });
      await page.waitForTimeout(500);
      assert(!(await frameOf("l=rotate").evaluate(() => document.hasFocus())), "the embed took the focus on load");
      const box = await page.locator("iframe").first().boundingBox();
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      await page.keyboard.press("Space");
      let n = await frames("l=rotate");
      await page.waitForTimeout(800);
      assert((await frames("l=rotate")) > n + 3, "Space in the embed did not play");
      await page.keyboard.press("PageDown");
      await page.waitForFunction(() => window.Reveal.getIndices().h === 1, null, { timeout: 5000 });
    });
    await check("reveal.js on another origin: the embed sleeps off its slide and plays on when back; a lazy embed loads in its link's state", async () => {
      await frameOf("l=rotate").waitForFunction(() => document.body.dataset.asleep.includes("slide"), null, { timeout: 5000 });
      await settles(() => frames("l=rotate"), "the embed of the slide left still draws");
      let n;
      for (let i = 0; i < 300 && !frameOf("l=compose"); i++) await page.waitForTimeout(100);
      await frameOf("l=compose").waitForFunction(() => Number(document.getElementById("qp-canvas")?.dataset.frames) > 1, null, { timeout: 60000 });
      assert((await frameOf("l=compose").evaluate(() => location.hash)).includes("t=1"), "the lazy embed lost its state");
      await page.keyboard.press("PageUp");
      await page.waitForFunction(() => window.Reveal.getIndices().h === 0, null, { timeout: 5000 });
      await frameOf("l=rotate").waitForFunction(() => document.body.dataset.asleep === "", null, { timeout: 5000 });
      n = await frames("l=rotate");
      await page.waitForTimeout(800);
      assert((await frames("l=rotate")) > n + 3, "the embed did not play on when its slide came back");
    });
    await check("reveal.js on another origin: Escape in an embed gives the keyboard back to the deck", async () => {
      const box = await page.locator("iframe").first().boundingBox();
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      assert(await frameOf("l=rotate").evaluate(() => document.hasFocus()), "a click did not give the embed the focus");
      await page.keyboard.press("Escape");
      await page.waitForFunction(() => document.hasFocus(), null, { timeout: 5000 });
      assert(!(await frameOf("l=rotate").evaluate(() => document.hasFocus())), "the embed kept the focus");
      // The deck's own key handling now gets the keys.
      await page.keyboard.press("ArrowRight");
      await page.waitForFunction(() => window.Reveal.getIndices().h === 1, null, { timeout: 5000 });
      assert((await slide()) === 1, "the deck did not move");
      assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.join(" | ")}`);
    });
    await check("reveal.js on another origin: the deck printed to PDF (?print-pdf) shows each embed's picture", async () => {
      await page.goto(`${origin}/deck.html?print-pdf`);
      await page.waitForFunction(() => document.body.dataset.ready === "1", null, { timeout: 30000 });
      const report = await checkPrinted(page, ".pdf-page", { preferCSSPageSize: true });
      console.log(`  printed reveal.js deck: ${report}`);
    });
  } finally {
    await browser.close();
    server.close();
  }
}
