// Where a playing page's CPU time goes: every thread of every Chromium process, read from
// /proc before and after 5 s of playing, divided by the frames drawn (ms per frame).
// `node threads.mjs <url> [width] [height] [webgl2|webgpu]`, e.g. against `cargo xtask serve`:
// `node threads.mjs "http://127.0.0.1:8080/#v=1&l=rotate&p=1" 1280 800`.
import fs from "node:fs";
import { launch } from "./lib.mjs";

const [url, w = "1280", h = "800", backend = "webgl2"] = process.argv.slice(2);
const TICK_MS = 10; // USER_HZ on Linux

/** CPU ticks per "process type:pid:thread name" of every Chromium process. */
function ticks() {
  const out = {};
  for (const pid of fs.readdirSync("/proc").filter((p) => /^\d+$/.test(p))) {
    let cmd;
    try {
      cmd = fs.readFileSync(`/proc/${pid}/cmdline`, "utf8");
    } catch {
      continue;
    }
    if (!cmd.includes("chrom")) continue;
    const type = (cmd.match(/--type=([a-z-]+)/) || [null, "browser"])[1];
    let tasks = [];
    try {
      tasks = fs.readdirSync(`/proc/${pid}/task`);
    } catch {
      continue;
    }
    for (const t of tasks) {
      try {
        const stat = fs.readFileSync(`/proc/${pid}/task/${t}/stat`, "utf8");
        const name = stat.slice(stat.indexOf("(") + 1, stat.lastIndexOf(")"));
        const fields = stat.slice(stat.lastIndexOf(")") + 2).split(" ");
        const key = `${type}:${pid}:${name}`;
        out[key] = (out[key] || 0) + Number(fields[11]) + Number(fields[12]);
      } catch {
        // The thread ended between the listing and the read.
      }
    }
  }
  return out;
}

const browser = await launch(backend, { width: Number(w), height: Number(h) });
const page = await browser.context.newPage();
await page.goto(url);
const frames = () => page.evaluate(() => Number(document.getElementById("qp-canvas")?.dataset.frames || 0));
await page.waitForFunction(() => Number(document.getElementById("qp-canvas")?.dataset.frames) > 5, null, { timeout: 60000 });
await page.waitForTimeout(1500);
const [f0, t0] = [await frames(), ticks()];
await page.waitForTimeout(5000);
const [f1, t1] = [await frames(), ticks()];
await browser.close();
const n = f1 - f0;
console.log(`${(n / 5).toFixed(1)} frames/s at ${w}x${h} (${backend})`);
const rows = Object.entries(t1)
  .map(([k, v]) => [k, ((v - (t0[k] || 0)) * TICK_MS) / Math.max(n, 1)])
  .filter(([, ms]) => ms >= 0.5)
  .sort((a, b) => b[1] - a[1]);
for (const [k, ms] of rows) console.log(`${ms.toFixed(1).padStart(6)} ms/frame  ${k}`);
