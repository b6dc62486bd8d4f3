// Frames per second of a playing lesson in WebKitGTK (MiniBrowser on whatever draws under
// Xvfb: llvmpipe here), with the page choosing the quality by itself and with each `fast`.
//
//   QP_URL=http://127.0.0.1:8080/ xvfb-run -a -s "-screen 0 1400x900x24" node tests/browser/webkit-fps.mjs
//
// Each variant is loaded fresh (`#v=1&l=<lesson>&p=1` plus its own keys), left to play for
// QP_SETTLE_S seconds (default 4: the page judges its frames after 2 s of play), then its
// canvas's `data-frames` is read over QP_MEASURE_S seconds (default 10). Prints one line per
// variant and run, then the median of QP_RUNS runs (default 3) in variant order.
// Env: QP_LESSON (default interpolate), QP_VARIANTS (comma separated, default "auto,fast=1,fast=0").
import { requireWebKit, sleep, startDriver } from "./webdriver.mjs";

const BASE = (process.env.QP_URL || "http://127.0.0.1:8080/").replace(/#.*$/, "");
const LESSON = process.env.QP_LESSON || "interpolate";
const VARIANTS = (process.env.QP_VARIANTS || "auto,fast=1,fast=0").split(",");
const SETTLE_S = Number(process.env.QP_SETTLE_S || 4);
const MEASURE_S = Number(process.env.QP_MEASURE_S || 10);
const RUNS = Number(process.env.QP_RUNS || 3);
requireWebKit();

const FRAMES = `const c = document.getElementById("qp-canvas");
  return { frames: Number(c && c.dataset.frames || 0), state: document.body.dataset.state || "",
           width: c ? c.width : 0, height: c ? c.height : 0, backend: c ? c.dataset.backend || "" : "" };`;

const driver = await startDriver(120000);
const session = await driver.newSession();
const rates = Object.fromEntries(VARIANTS.map((v) => [v, []]));
try {
  await driver.call("POST", `/session/${session}/window/rect`, { width: 1280, height: 800 }).catch(() => {});
  for (let run = 1; run <= RUNS; run++) {
    for (const variant of VARIANTS) {
      const keys = variant === "auto" ? "" : `&${variant}`;
      await driver.call("POST", `/session/${session}/url`, { url: "about:blank" });
      await driver.call("POST", `/session/${session}/url`, { url: `${BASE}#v=1&l=${LESSON}&p=1${keys}` });
      const start = Date.now();
      let p = { frames: 0 };
      while (p.frames < 1 && Date.now() - start < 60000) {
        await sleep(200);
        p = await driver.run(session, FRAMES).catch(() => ({ frames: 0 }));
        if (p.state === "error") throw new Error(`${variant}: the page stopped`);
      }
      await sleep(SETTLE_S * 1000);
      const a = await driver.run(session, FRAMES);
      const t0 = Date.now();
      await sleep(MEASURE_S * 1000);
      const b = await driver.run(session, FRAMES);
      const fps = (b.frames - a.frames) / ((Date.now() - t0) / 1000);
      rates[variant].push(fps);
      console.log(`run ${run} ${variant}: ${fps.toFixed(1)} frames/s (canvas ${b.width}x${b.height}, ${b.backend})`);
    }
  }
} finally {
  await driver.call("DELETE", `/session/${session}`).catch(() => {});
  driver.stop();
}
const median = (xs) => [...xs].sort((x, y) => x - y)[Math.floor(xs.length / 2)];
console.log(`median of ${RUNS} (${LESSON}): ${VARIANTS.map((v) => `${v} ${median(rates[v]).toFixed(1)}`).join(", ")} frames/s`);
