// Navigation-to-first-frame of the built page in headless Chromium, median of 5 fresh loads,
// with where the time goes (the loader's and the app's performance marks). "First frame":
// from navigation start to the next animation frame after the first was handed over.
//
// Each load is a new browser with a fresh profile (no cache), which navigates once the browser
// has settled: a Chromium just launched spends its first seconds starting its own UI. A trace
// of a load at once showed the main thread of its "WebUI Top Renderer" process (the omnibox
// popup's page) busy, never idle, for 0.92 s of the page's first 1.45 s on a machine with two
// cores; with the page opened 2 s after launch, that process had no sample left in the load.
// Sampled in /proc, that renderer (--top-chrome-webui) used 0.8 s of CPU in the first second
// after the launch, and no Chromium process used any from 1.5 s on. A user's browser is
// already running when they open a link. The loads at once are measured too, for comparison.
import { launch, waitForFrames } from "./lib.mjs";

const URL_BASE = process.env.QP_URL || "http://127.0.0.1:8080/";
const runs = Number(process.env.QP_RUNS || 5);
const SETTLE_MS = 3000;
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
// `?bare` is the same bundle showing one egui label and nothing of ours: eframe's, wgpu's
// and the browser's floor for any page built like this one.
const playground = {};
// QP_RUNS=0 leaves the first frame out (the tree's cost alone, below).
for (const [backend, query, what, settle] of runs === 0 ? [] : [
  ["webgl2", "", "the playground", true],
  ["webgl2", "?bare", "bare eframe page, one label", true],
  ["webgpu", "", "the playground", true],
  ["webgpu", "?bare", "bare eframe page, one label", true],
  ["webgl2", "", "the playground", false],
  ["webgpu", "", "the playground", false],
]) {
  const times = [];
  const parts = {};
  for (let i = 0; i < runs; i++) {
    const browser = await launch(backend);
    const page = await browser.context.newPage();
    if (settle) await page.waitForTimeout(SETTLE_MS);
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
  const when = settle ? `opened ${SETTLE_MS / 1000} s after the browser's launch` : "opened at the browser's launch";
  console.log(`first frame (${backend}, ${what}, ${when}): median ${median(times).toFixed(0)} ms over ${runs} loads [${times.map((t) => t.toFixed(0)).join(", ")}]`);
  for (const [name, xs] of Object.entries(parts)) console.log(`  ${name}: median ${median(xs).toFixed(0)} ms`);
  // The bare page follows the playground of its backend: their ratio, the issue's measure.
  if (query === "?bare" && playground[backend]) {
    console.log(`  the playground / the bare page (${backend}, same run): ${(playground[backend] / median(times)).toFixed(2)}x`);
  }
  if (query === "" && settle) playground[backend] = median(times);
}

// The browser's own share: a bare WebGL2 page (tests/browser/baseline/) measured the same way.
if (runs > 0) {
  const times = [];
  const baseline = new URL("./baseline/index.html", import.meta.url).href;
  for (let i = 0; i < runs; i++) {
    const browser = await launch("webgl2");
    const page = await browser.context.newPage();
    await page.waitForTimeout(SETTLE_MS);
    await page.goto(baseline);
    await waitForFrames(page, 2);
    times.push(await page.evaluate(() => performance.getEntriesByName("qp-second-ui")[0].startTime));
    await browser.close();
  }
  console.log(`first frame of a bare WebGL2 page (one triangle, file://, opened ${SETTLE_MS / 1000} s after the browser's launch): median ${median(times).toFixed(0)} ms [${times.map((t) => t.toFixed(0)).join(", ")}]`);
}

// Benchmark mode of the page: per-lesson CPU time per animated frame, and repaints while paused.
// A 640x400 window at device scale 1 (egui lays out 640x400 points into 640x400 pixels). A
// device scale below 1 does not shrink the canvas: eframe sizes it by the device-pixel box,
// which stays 640x400 here, and egui would lay out more points into the same pixels. The page
// first warms every lesson up unmeasured (crates/qp-web/src/bench.rs). It runs only when
// asked, with QP_BENCH_MODE=1.
//
// Two clocks per frame. The page's own (performance.now in wasm) is wall-clock: on two cores
// shared with SwiftShader's threads, a frame whose thread is put aside by the OS counts the
// time it waited. A Chrome trace of the run gives each animation frame's thread CPU time
// (`tdur` of FireAnimationFrame, the callback in which eframe runs the app and paints) between
// the page's marks qp-bench-start:<lesson> and qp-bench-end:<lesson>.
const percentile = (sorted, p) => sorted[Math.min(sorted.length - 1, Math.round((sorted.length - 1) * p))];

/** Reads a trace streamed by CDP (transferMode ReturnAsStream) into its events. */
async function readTrace(cdp, stream) {
  let text = "";
  for (;;) {
    const { data, eof, base64Encoded } = await cdp.send("IO.read", { handle: stream, size: 1 << 22 });
    text += base64Encoded ? Buffer.from(data, "base64").toString("utf8") : data;
    if (eof) break;
  }
  await cdp.send("IO.close", { handle: stream });
  const parsed = JSON.parse(text);
  return Array.isArray(parsed) ? parsed : parsed.traceEvents;
}

/** Per lesson: the animation frames' thread CPU and wall times (ms) between its two marks. */
function framesByLesson(events) {
  const marks = events.filter((e) => e.cat?.includes("blink.user_timing") && e.name?.startsWith("qp-bench-"));
  const out = {};
  for (const start of marks.filter((e) => e.name.startsWith("qp-bench-start:"))) {
    const lesson = start.name.slice("qp-bench-start:".length);
    const end = marks.find((e) => e.name === `qp-bench-end:${lesson}`);
    if (!end) continue;
    const frames = events.filter(
      (e) => e.name === "FireAnimationFrame" && e.ph === "X" && e.pid === start.pid && e.tid === start.tid && e.ts > start.ts && e.ts < end.ts,
    );
    const cpu = frames.map((e) => (e.tdur ?? NaN) / 1000).sort((a, b) => a - b);
    const wall = frames.map((e) => e.dur / 1000).sort((a, b) => a - b);
    out[lesson] = { cpu, wall };
  }
  return out;
}

// `&noa11y`: the same run without the page's accessibility tree, the floor of its cost.
// QP_TREE_ROUNDS=N alternates the two N times (with, without, with, …): one browser's
// median moves by more than the tree costs, the median of N rounds' differences less.
const tree = {};
const costs = {};
const rounds = Number(process.env.QP_TREE_ROUNDS || 1);
const pairs = Array.from({ length: rounds }, () => [["webgl2", false], ["webgl2", true]]).flat();
for (const [backend, floor] of process.env.QP_BENCH_MODE === "1" ? pairs : []) {
  const which = floor ? "without the accessibility tree" : "with the accessibility tree";
  const browser = await launch(backend, { width: 640, height: 400 });
  const page = await browser.context.newPage();
  await page.waitForTimeout(SETTLE_MS);
  const cdp = await browser.context.newCDPSession(page);
  const traced = new Promise((resolve) => cdp.on("Tracing.tracingComplete", (e) => resolve(e.stream)));
  await cdp.send("Tracing.start", {
    transferMode: "ReturnAsStream",
    traceConfig: {
      recordMode: "recordAsMuchAsPossible",
      includedCategories: ["devtools.timeline", "blink.user_timing"],
      excludedCategories: ["*"],
    },
  });
  await page.goto(`${URL_BASE}?bench${floor ? "&noa11y" : ""}`);
  await waitForFrames(page, 1);
  // The page publishes its results after each lesson: print each one as soon as it is there.
  let printed = 0;
  let report;
  for (;;) {
    const text = await page.getAttribute("#qp-canvas", "data-bench");
    report = text ? JSON.parse(text) : { done: false, lessons: [] };
    for (const r of report.lessons.slice(printed)) {
      console.log(
        `frame wall time in wasm (${backend}, 640x400, ${which}, ${r.lesson}): whole frame median ${r.median_ms.toFixed(2)} ms, p99 ${r.p99_ms.toFixed(2)} ms, max ${r.max_ms.toFixed(2)} ms over ${r.frames} frames; the app's pass median ${r.app_median_ms.toFixed(2)} ms, p99 ${r.app_p99_ms.toFixed(2)} ms; repaints in 3 s paused: ${r.paused_repaints} (rest began ${r.settle_ms} ms after the pause, after 1 s without a frame)${r.trees === undefined ? "" : `; accessibility mirror over the measured frames: ${r.trees} trees applied, ${r.changed_nodes} nodes changed, ${r.mirror_ms.toFixed(1)} ms`}`,
      );
    }
    printed = report.lessons.length;
    if (report.done) break;
    await page.waitForTimeout(2000);
  }
  await cdp.send("Tracing.end");
  const events = await readTrace(cdp, await traced);
  const byLesson = framesByLesson(events);
  for (const r of report.lessons) {
    const f = byLesson[r.lesson];
    if (!f || f.cpu.length === 0 || f.cpu.some(Number.isNaN)) {
      console.log(`frame CPU (${backend}, 640x400, ${which}, ${r.lesson}): not in the trace`);
      continue;
    }
    const ms = (xs, p) => percentile(xs, p).toFixed(2);
    const median = percentile(f.cpu, 0.5);
    if (floor && tree[r.lesson] !== undefined) {
      console.log(`  the accessibility tree's cost (${r.lesson}, same run): median frame CPU ${tree[r.lesson].toFixed(2)} ms with it, ${median.toFixed(2)} ms without: ${(tree[r.lesson] - median).toFixed(2)} ms`);
      (costs[r.lesson] ||= []).push(tree[r.lesson] - median);
    } else if (!floor) {
      tree[r.lesson] = median;
    }
    console.log(
      `frame CPU (${backend}, 640x400, ${which}, ${r.lesson}): thread CPU time per animation frame median ${ms(f.cpu, 0.5)} ms, p99 ${ms(f.cpu, 0.99)} ms, max ${ms(f.cpu, 1)} ms over ${f.cpu.length} frames (wall time of the same frames: median ${ms(f.wall, 0.5)} ms, p99 ${ms(f.wall, 0.99)} ms)`,
    );
  }
  await browser.close();
}
if (rounds > 1) {
  for (const [lesson, xs] of Object.entries(costs)) {
    console.log(`the accessibility tree's cost (${lesson}), median of ${xs.length} rounds: ${median(xs).toFixed(2)} ms [${xs.map((x) => x.toFixed(2)).join(", ")}]`);
  }
}
