// Navigation-to-first-frame of the built page in headless Chromium, median of 5 fresh loads,
// with where the time goes (the loader's and the app's performance marks). "First frame":
// from navigation start to the next animation frame after the first was handed over.
import { launch, waitForFrames } from "./lib.mjs";

const URL_BASE = process.env.QP_URL || "http://127.0.0.1:8080/";
const runs = Number(process.env.QP_RUNS || 5);
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
// `?bare` is the same bundle showing one egui label and nothing of ours: eframe's, wgpu's
// and the browser's floor for any page built like this one.
for (const [backend, query, what] of [
  ["webgl2", "", "the playground"],
  ["webgl2", "?bare", "bare eframe page, one label"],
  ["webgpu", "", "the playground"],
  ["webgpu", "?bare", "bare eframe page, one label"],
]) {
  const times = [];
  const parts = {};
  for (let i = 0; i < runs; i++) {
    const browser = await launch(backend);
    const page = await browser.context.newPage();
    await page.goto(URL_BASE + query);
    await waitForFrames(page, 2);
    const m = await page.evaluate(() => ({
      marks: Object.fromEntries(performance.getEntriesByType("mark").map((e) => [e.name, e.startTime])),
      cpu: Number(document.getElementById("qp-canvas").dataset.firstFrameCpuMs),
    }));
    // From navigation start to the next animation frame after the first frame was handed
    // over (the app's mark at its second frame; measured in the page, no test-harness delay).
    times.push(m.marks["qp-second-ui"]);
    const add = (name, v) => (parts[name] ||= []).push(v);
    add("fetch (bindings and wasm)", m.marks["qp-fetched"] - m.marks["qp-fetch-start"]);
    add("compile and instantiate", m.marks["qp-instantiated"] - m.marks["qp-fetched"]);
    add("start (GPU device, renderer, app)", m.marks["qp-started"] - m.marks["qp-instantiated"]);
    add("first frame: the app's pass", m.marks["qp-first-ui-end"] - m.marks["qp-first-ui"]);
    add("first frame: CPU in wasm (app, tessellation, wgpu)", m.cpu);
    // WebGPU hands frames over without blocking, so this part can be nothing (never below 0).
    add("first frame to the next (GPU process, compositor)", Math.max(0, m.marks["qp-second-ui"] - m.marks["qp-first-ui"] - m.cpu));
    await browser.close();
  }
  console.log(`first frame (${backend}, ${what}): median ${median(times).toFixed(0)} ms over ${runs} loads [${times.map((t) => t.toFixed(0)).join(", ")}]`);
  for (const [name, xs] of Object.entries(parts)) console.log(`  ${name}: median ${median(xs).toFixed(0)} ms`);
}

// The browser's own share: a bare WebGL2 page (tests/browser/baseline/) measured the same way.
{
  const times = [];
  const baseline = new URL("./baseline/index.html", import.meta.url).href;
  for (let i = 0; i < runs; i++) {
    const browser = await launch("webgl2");
    const page = await browser.context.newPage();
    await page.goto(baseline);
    await waitForFrames(page, 2);
    times.push(await page.evaluate(() => performance.getEntriesByName("qp-second-ui")[0].startTime));
    await browser.close();
  }
  console.log(`first frame of a bare WebGL2 page (one triangle, file://): median ${median(times).toFixed(0)} ms [${times.map((t) => t.toFixed(0)).join(", ")}]`);
}

// Benchmark mode of the page: per-lesson CPU time per animated frame, and repaints while paused.
// A 640x400 window at device scale 1 (egui lays out 640x400 points into 640x400 pixels). A
// device scale below 1 does not shrink the canvas: eframe sizes it by the device-pixel box,
// which stays 640x400 here, and egui would lay out more points into the same pixels. The page
// first warms every lesson up unmeasured (crates/qp-web/src/bench.rs). It runs only when
// asked, with QP_BENCH_MODE=1.
for (const backend of process.env.QP_BENCH_MODE === "1" ? ["webgl2"] : []) {
  const browser = await launch(backend, { width: 640, height: 400 });
  const page = await browser.context.newPage();
  await page.goto(`${URL_BASE}?bench`);
  await waitForFrames(page, 1);
  // The page publishes its results after each lesson: print each one as soon as it is there.
  let printed = 0;
  for (;;) {
    const text = await page.getAttribute("#qp-canvas", "data-bench");
    const report = text ? JSON.parse(text) : { done: false, lessons: [] };
    for (const r of report.lessons.slice(printed)) {
      console.log(
        `frame CPU (${backend}, 640x400, ${r.lesson}): whole frame median ${r.median_ms.toFixed(2)} ms, p99 ${r.p99_ms.toFixed(2)} ms, max ${r.max_ms.toFixed(2)} ms over ${r.frames} frames; the app's pass median ${r.app_median_ms.toFixed(2)} ms, p99 ${r.app_p99_ms.toFixed(2)} ms; repaints in 3 s paused: ${r.paused_repaints} (rest began ${r.settle_ms} ms after the pause, after 1 s without a frame)`,
      );
    }
    printed = report.lessons.length;
    if (report.done) break;
    await page.waitForTimeout(2000);
  }
  await browser.close();
}
