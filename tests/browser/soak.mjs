// The page's soak: `?soak=N` plays every animated lesson for N frames, each asked for at once
// (crates/qp-web/src/soak.rs checks each frame's rotations and t, and reads the wasm memory and
// the JS heap after a warm-up, at the middle and at the end). Chromium runs without its frame
// rate cap, so "at once" is as fast as this machine draws.
// `cargo xtask test` plays SUITE_FRAMES of SUITE_LESSON (the native soak plays every lesson);
// `cargo xtask soak` plays QP_SOAK_FRAMES of every animated lesson, or of QP_SOAK_LESSON alone.
import { launch, watch, assert } from "./lib.mjs";

const SUITE_FRAMES = 600;
const SUITE_LESSON = "rotate";
/** How much the wasm memory and the (collected) JS heap may grow from the first reading to the last. */
const GROWTH_MAX = 16 << 20;
/** Uncapped frames, and `gc()` for the page to collect before it reads the JS heap. */
const FLAGS = ["--disable-frame-rate-limit", "--disable-gpu-vsync", "--js-flags=--expose-gc", "--enable-precise-memory-info"];


const mib = (b) => (b / (1 << 20)).toFixed(1);

export async function soakSuite(URL_BASE, check) {
  const long = Boolean(process.env.QP_SOAK_FRAMES);
  const frames = Number(process.env.QP_SOAK_FRAMES || SUITE_FRAMES);
  const lesson = long ? process.env.QP_SOAK_LESSON : SUITE_LESSON;
  // Small, so that the software rasteriser of these tests keeps up; QP_SOAK_SIZE=WxH another.
  const [width, height] = (process.env.QP_SOAK_SIZE || "320x200").split("x").map(Number);
  const browser = await launch("webgl2", { width, height }, 1, {}, FLAGS);
  try {
    const page = await browser.context.newPage();
    const problems = watch(page, new URL(URL_BASE).origin);
    await check(`soak: ${lesson ? `the ${lesson} lesson plays` : "every animated lesson plays"} ${frames} frames in the page with unit rotations, t in range and flat memory`, async () => {
      await page.goto(`${URL_BASE}?soak=${frames}${lesson ? `&lesson=${lesson}` : ""}`);
      let report = null;
      let shown = 0;
      // Slow machines: at least 20 frames/s, and a minute to start.
      const deadline = Date.now() + 60000 + (frames / 20) * 1000 * (lesson ? 1 : 6);
      while (Date.now() < deadline) {
        const state = await page.evaluate(() => document.body.dataset.state);
        assert(state !== "error", `the page shows its error screen: ${await page.textContent("#qp-error").catch(() => "")}`);
        const json = await page.getAttribute("#qp-canvas", "data-soak").catch(() => null);
        if (json) {
          report = JSON.parse(json);
          // The long run prints each lesson as it ends.
          for (const l of report.lessons.filter((l) => l.frames >= frames || l.failure).slice(shown)) {
            const memory = l.memory.map(([wasm, heap]) => `${mib(wasm)}/${mib(heap)}`).join(", ");
            console.log(`# soak: ${l.lesson}: ${l.frames} frames in ${(l.ms / 1000).toFixed(1)} s (${((l.frames * 1000) / l.ms).toFixed(0)} frames/s), worst |‖q‖ − 1| = ${l.worst_unit_error}, ${l.restarts} restarts, wasm memory/JS heap (MiB) at start, middle, end: ${memory}`);
            shown++;
          }
          if (report.done) break;
        }
        await page.waitForTimeout(1000);
      }
      assert(report && report.done, `the soak did not finish in time: ${JSON.stringify(report)}`);
      assert(report.lessons.length >= (lesson ? 1 : 6), `${report.lessons.length} lessons played`);
      for (const l of report.lessons) {
        assert(l.failure === null, `${l.lesson}: ${l.failure}`);
        assert(l.frames === frames, `${l.lesson}: ${l.frames} frames`);
        assert(l.worst_unit_error <= 1e-6, `${l.lesson}: |‖q‖ − 1| = ${l.worst_unit_error}`);
        assert(l.memory.length >= 2, `${l.lesson}: ${l.memory.length} memory readings`);
        const [first, last] = [l.memory[0], l.memory[l.memory.length - 1]];
        assert(last[0] > 0 && last[1] > 0, `${l.lesson}: no memory figures (${JSON.stringify(l.memory)})`);
        assert(last[0] - first[0] <= GROWTH_MAX, `${l.lesson}: the wasm memory grew from ${mib(first[0])} to ${mib(last[0])} MiB`);
        assert(last[1] - first[1] <= GROWTH_MAX, `${l.lesson}: the JS heap grew from ${mib(first[1])} to ${mib(last[1])} MiB`);
      }
      assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.slice(0, 3)}`);
      assert(problems.consoleErrors.length === 0, `console errors: ${problems.consoleErrors.slice(0, 3)}`);
    });
  } finally {
    await browser.close();
  }
}
