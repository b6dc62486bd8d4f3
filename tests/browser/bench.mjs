// Navigation-to-first-frame of the built page in headless Chromium (WebGL2), median of 5 fresh loads.
import { launch, waitForFrames } from "./lib.mjs";

const URL_BASE = process.env.QP_URL || "http://127.0.0.1:8080/";
const runs = Number(process.env.QP_RUNS || 5);
const times = [];
for (const backend of ["webgl2", "webgpu"]) {
  times.length = 0;
  for (let i = 0; i < runs; i++) {
    const browser = await launch(backend);
    const page = await browser.context.newPage();
    await page.goto(URL_BASE);
    await waitForFrames(page, 1);
    // performance.now() is measured from navigation start.
    const ms = await page.evaluate(() => performance.now());
    times.push(ms);
    await browser.close();
  }
  times.sort((a, b) => a - b);
  const median = times[Math.floor(times.length / 2)];
  console.log(`first frame (${backend}): median ${median.toFixed(0)} ms over ${runs} loads [${times.map((t) => t.toFixed(0)).join(", ")}]`);
}

// Benchmark mode of the page: per-lesson CPU time per animated frame, and repaints while paused.
// A small window: SwiftShader draws every pixel in software, and 600 frames per lesson must
// not take minutes; the figure measured is the CPU time of the app's frame, not of drawing.
// Headless SwiftShader draws only a few frames per second here, so this part takes many
// minutes: it runs only when asked, with QP_BENCH_MODE=1.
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
        `frame CPU (${backend}, ${r.lesson}): whole frame median ${r.median_ms.toFixed(2)} ms, p99 ${r.p99_ms.toFixed(2)} ms, max ${r.max_ms.toFixed(2)} ms over ${r.frames} frames; the app's pass median ${r.app_median_ms.toFixed(2)} ms, p99 ${r.app_p99_ms.toFixed(2)} ms; repaints in 3 s paused: ${r.paused_repaints}`,
      );
    }
    printed = report.lessons.length;
    if (report.done) break;
    await page.waitForTimeout(2000);
  }
  await browser.close();
}
