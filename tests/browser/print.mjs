// Printing slides: the example deck's handout (`web/slides.html?print`) printed to PDF with
// Chromium's page.pdf(), each page rasterised by poppler's pdftoppm, and each embed's place
// on its page compared with the still picture the embed keeps for printing.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { decode, launch, watch, assert } from "./lib.mjs";


// A page of the PDF in CSS pixels (pdftoppm at 96 dpi gives one pixel each).
const PAGE = { width: 1280, height: 720 };
const GRID = [16, 9];

/** The mean colour of each cell of a GRID over the rectangle `[x, y, w, h]` of `img`. */
function cells(img, [x, y, w, h]) {
  const out = [];
  for (let gy = 0; gy < GRID[1]; gy++) {
    for (let gx = 0; gx < GRID[0]; gx++) {
      const sum = [0, 0, 0];
      let n = 0;
      const x0 = Math.floor(x + (gx * w) / GRID[0]);
      const x1 = Math.floor(x + ((gx + 1) * w) / GRID[0]);
      const y0 = Math.floor(y + (gy * h) / GRID[1]);
      const y1 = Math.floor(y + ((gy + 1) * h) / GRID[1]);
      for (let py = y0; py < y1; py++) {
        for (let px = x0; px < x1; px++) {
          const i = (py * img.width + px) * 4;
          for (let c = 0; c < 3; c++) sum[c] += img.data[i + c];
          n++;
        }
      }
      out.push(sum.map((v) => v / Math.max(n, 1)));
    }
  }
  return out;
}

/** Mean absolute difference of two cell lists (0–255). */
function difference(a, b) {
  let d = 0;
  for (let i = 0; i < a.length; i++) for (let c = 0; c < 3; c++) d += Math.abs(a[i][c] - b[i][c]);
  return d / (a.length * 3);
}

/** How much the cells vary (0–255): a blank or flat rectangle has none. */
function spread(a) {
  const mean = [0, 1, 2].map((c) => a.reduce((s, v) => s + v[c], 0) / a.length);
  return difference(a, a.map(() => mean));
}

/**
 * Prints `page` to PDF, rasterises it and compares, for each element matching `pageSelector`
 * (one printed page each, holding one embed), the embed's place on its page with the still
 * picture the embed keeps. Returns a line of figures; throws when a picture is missing.
 */
export async function checkPrinted(page, pageSelector, pdfOptions) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "qp-print-"));
  try {
    // The frames in page order (their addresses change: the app writes its canonical link).
    const frames = [];
    for (const handle of await page.locator(`${pageSelector} iframe`).elementHandles()) {
      let frame = null;
      for (let i = 0; i < 600 && !(frame = await handle.contentFrame())?.url().includes("?embed"); i++) await page.waitForTimeout(100);
      assert(frame?.url().includes("?embed"), `a frame did not load: ${await handle.evaluate((f) => f.getAttribute("src") || f.dataset.src)}`);
      frames.push(frame);
    }
    // Each frame draws, then keeps a still picture once its state has settled. Chromium draws
    // no cross-origin frame while it is off screen: each is scrolled into view once, as a
    // reader scrolling through the deck before printing does.
    const handles = await page.locator(`${pageSelector} iframe`).elementHandles();
    for (const [k, f] of frames.entries()) {
      await handles[k].scrollIntoViewIfNeeded();
      try {
        await f.waitForFunction(() => Number(document.body.dataset.stills) >= 1, null, { timeout: 60000 });
      } catch {
        const state = await f.evaluate(() => `${location.href} frames ${document.getElementById("qp-canvas")?.dataset.frames}, asleep "${document.body.dataset.asleep}"`);
        throw new Error(`frame ${k + 1} kept no still picture: ${state}`);
      }
    }
    await page.evaluate(() => window.scrollTo(0, 0));
    // Where each frame lands on its page of the print layout, and its still picture.
    await page.emulateMedia({ media: "print" });
    const places = await page.evaluate(
      (selector) =>
        [...document.querySelectorAll(selector)]
          .filter((s) => s.querySelector("iframe"))
          .map((s) => {
            const sheet = s.getBoundingClientRect();
            const frame = s.querySelector("iframe");
            const r = frame.getBoundingClientRect();
            return [r.left - sheet.left, r.top - sheet.top, r.width, r.height];
          }),
      pageSelector,
    );
    const stills = await Promise.all(frames.map((f) => f.evaluate(() => document.getElementById("qp-still").toDataURL("image/png"))));
    const pdf = path.join(dir, "deck.pdf");
    await page.pdf({ path: pdf, printBackground: true, ...pdfOptions });
    execFileSync("pdftoppm", ["-r", "96", "-png", pdf, path.join(dir, "page")]);
    const pages = fs.readdirSync(dir).filter((f) => f.startsWith("page")).sort();
    assert(pages.length === places.length, `${pages.length} printed pages for ${places.length} embeds`);
    const report = [];
    for (let k = 0; k < places.length; k++) {
      const printed = decode(fs.readFileSync(path.join(dir, pages[k])));
      const still = decode(Buffer.from(stills[k].split(",")[1], "base64"));
      const expected = cells(still, [0, 0, still.width, still.height]);
      const found = cells(printed, places[k].map((v) => Math.round(v)));
      const d = difference(found, expected);
      report.push(`${k + 1}: difference ${d.toFixed(1)}, picture spread ${spread(expected).toFixed(1)}`);
      assert(spread(expected) > 4, `page ${k + 1}: the still picture is flat (${report.join("; ")})`);
      // A blank canvas in the print differs by 3.5 to 14 here; a printed still by 0.1 to 0.2.
      assert(d < 1.5, `page ${k + 1}: the printed page does not show the embed's picture (${report.join("; ")})`);
    }
    await page.emulateMedia({ media: "screen" });
    return report.join("; ");
  } finally {
    if (!process.env.QP_KEEP) fs.rmSync(dir, { recursive: true, force: true });
    else console.log(`  kept ${dir}`);
  }
}

export async function printSuite(URL_BASE, check) {
  const browser = await launch("webgl2", PAGE);
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, new URL(URL_BASE).origin);
    await check("printing the deck: every embed's picture is in the PDF, in place of its blank live canvas", async () => {
      await page.goto(URL_BASE + "web/slides.html?print");
      assert((await page.locator("iframe").count()) >= 4, "the deck has fewer than four frames");
      const report = await checkPrinted(page, ".slide", { width: `${PAGE.width}px`, height: `${PAGE.height}px`, margin: { top: 0, right: 0, bottom: 0, left: 0 } });
      console.log(`  printed deck: ${report}`);
      assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.join(" | ")}`);
    });
  } finally {
    await browser.close();
  }
}
