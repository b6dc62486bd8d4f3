// Frames per second of a lesson playing (the complex-numbers lesson unless L gives another
// link fragment), as a student sees it: the frames eframe draws in 5 s after 1.5 s of
// warm-up, median of 3 fresh browsers.
// Serve a dist first (`cargo xtask serve`), then
// `QP_URL=http://127.0.0.1:8080/ [W=1280 H=800] [B=webgl2] [L="#v=1&l=rotate&p=1"] node fps.mjs`.
import { launch, waitForFrames } from "./lib.mjs";
const url = process.env.QP_URL;
for (const backend of (process.env.B || "webgl2,webgpu").split(",")) {
  const rates = [];
  for (let run = 0; run < 3; run++) {
    const b = await launch(backend, { width: Number(process.env.W || 640), height: Number(process.env.H || 400) });
    const page = await b.context.newPage();
    await page.goto(url + (process.env.L || "#v=1&l=complex&p=1"));
    await waitForFrames(page, 5);
    await page.waitForTimeout(1500);
    const f0 = Number(await page.getAttribute("#qp-canvas", "data-frames"));
    await page.waitForTimeout(5000);
    const f1 = Number(await page.getAttribute("#qp-canvas", "data-frames"));
    rates.push((f1 - f0) / 5);
    console.log(`${backend} run ${run}: ${((f1 - f0) / 5).toFixed(1)} frames/s`);
    await b.close();
  }
  rates.sort((a, b) => a - b);
  console.log(`${backend}: median ${rates[1].toFixed(1)} frames/s`);
}
