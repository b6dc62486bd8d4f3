// Into the course: the exercises' Moodle (SCORM) package, played in a frame under a real
// SCORM run-time (scorm-again, 1.2 and 2004), and the page after one visit with no network.
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import { launch, watch, waitForFrames, press, serve, assert, stillShot, pixel, coverage } from "./lib.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const DIST = process.env.QP_DIST || path.resolve(here, "../../dist");
const RUNTIME = path.join(here, "node_modules/scorm-again/dist");
const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
// The exercise the share suite answers too (tests/browser/exercise.json, written natively).
const FIXTURE = JSON.parse(fs.readFileSync(path.join(here, "exercise.json"), "utf8"));

/** The centre of the element of `role` named `name` in `frame`'s accessibility tree, clicked. */
async function pressIn(page, frame, name, role = "button") {
  const el = frame.locator("#qp-a11y").getByRole(role, { name, exact: true }).first();
  await el.waitFor({ state: "attached", timeout: 30000 });
  const b = await el.boundingBox();
  assert(b, `${role} "${name}" has no box`);
  await page.mouse.click(b.x + b.width / 2, b.y + b.height / 2);
}

/** Types the quaternion `numbers` into the fields 1, i, j, k of `frame`, then presses Check. */
async function answer(page, frame, numbers) {
  for (const [label, value] of [["1", numbers[0]], ["i", numbers[1]], ["j", numbers[2]], ["k", numbers[3]]]) {
    await pressIn(page, frame, label, "spinbutton");
    await page.keyboard.press("Control+A");
    await page.keyboard.type(value);
    await page.keyboard.press("Enter");
    await page.waitForTimeout(100);
  }
  await pressIn(page, frame, "Check");
}

/** Waits until `frame`'s accessibility tree holds the text `text`. */
async function treeSays(frame, text, timeout = 15000) {
  await frame.locator("#qp-a11y").getByText(text, { exact: false }).first().waitFor({ state: "attached", timeout });
}

/** Downloads the set's package with the teacher's choices pressed in `choices`; unzipped. */
async function downloadPackage(browser, urlBase, choices) {
  const page = await browser.context.newPage();
  await page.setViewportSize({ width: 1280, height: 1400 });
  await page.goto(`${urlBase}#${FIXTURE.link}`);
  await waitForFrames(page, 2);
  for (const [name, role] of choices) {
    await press(page, name, role);
    // The tree's boxes are the new layout's after its catch-up frame (up to 500 ms).
    await page.waitForTimeout(700);
  }
  const [download] = await Promise.all([page.waitForEvent("download", { timeout: 30000 }), press(page, "Download for Moodle (SCORM)")]);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "qp-scorm-"));
  const zip = path.join(dir, download.suggestedFilename());
  await download.saveAs(zip);
  // "Saved: <file>" under the button, in the tree as on the screen.
  await page.locator("#qp-a11y").getByText(`Saved: ${download.suggestedFilename()}`, { exact: false }).first().waitFor({ state: "attached", timeout: 10000 });
  await page.close();
  const listing = execFileSync("unzip", ["-l", zip], { encoding: "utf8" });
  execFileSync("unzip", ["-t", "-q", zip]);
  const out = path.join(dir, "package");
  execFileSync("unzip", ["-q", zip, "-d", out]);
  return { zip, name: download.suggestedFilename(), listing, dir: out, manifest: fs.readFileSync(path.join(out, "imsmanifest.xml"), "utf8") };
}

/** The platform's page: the run-time as `window.API` (1.2) or `API_1484_11` (2004), the package's page in a frame. */
function lmsPage(version) {
  const script = version === "1.2" ? "scorm12.min.js" : "scorm2004.min.js";
  return () => `<!DOCTYPE html><html><head><title>LMS</title>
<script src="/runtime/${script}"></script>
<script src="/lms.js"></script></head>
<body style="margin:0"><iframe id="sco" title="SCO" style="width:1260px;height:980px;border:0"></iframe></body></html>`;
}

// The platform's side: a fresh run-time per launch, loaded with what the last one kept, as
// an LMS does between a student's sessions.
const LMS_JS = `
window.qpLaunch = (version, kept) => {
  const Api = version === "1.2" ? Scorm12API : Scorm2004API;
  const api = new Api({ autocommit: false, logLevel: 5 });
  if (kept) api.loadFromJSON(kept, "");
  if (version === "1.2") window.API = api; else window.API_1484_11 = api;
  window.qpApi = api;
  document.getElementById("sco").src = "/pkg/index.html";
};
window.qpRecorded = () => JSON.parse(JSON.stringify(window.qpApi.cmi));
window.qpLeave = () => new Promise((resolve) => {
  const frame = document.getElementById("sco");
  frame.addEventListener("load", () => resolve(), { once: true });
  frame.src = "about:blank";
});
`;

/** The frame of the package's page once it has drawn. */
async function scoFrame(page) {
  const handle = await page.waitForSelector("#sco");
  let frame;
  for (let i = 0; i < 300 && !(frame = await handle.contentFrame()); i++) await page.waitForTimeout(100);
  await frame.waitForFunction(() => Number(document.getElementById("qp-canvas")?.dataset.frames || 0) >= 2, null, { timeout: 60000 });
  return frame;
}

export async function courseSuite(urlBase, check) {
  const browser = await launch("webgl2", { width: 1280, height: 1000 });
  try {
    let p12;
    await check("course: Download for Moodle gives a zip that unzip opens, with the manifest Moodle reads and the page", async () => {
      p12 = await downloadPackage(browser, urlBase, []);
      assert(p12.name === "quaternion-exercises-scorm12.zip", p12.name);
      assert(/imsmanifest\.xml/.test(p12.listing) && /index\.html/.test(p12.listing), p12.listing);
      const m = p12.manifest;
      for (const [what, re] of [
        ["identifier", /<manifest identifier="quaternion-playground-[0-9a-f]{16}"/],
        ["schema version", /<schemaversion>1\.2<\/schemaversion>/],
        ["organizations' default", /<organizations default="([^"]+)">\s*<organization identifier="\1">/],
        ["item", /<item identifier="[^"]+" identifierref="([^"]+)"/],
        ["mastery score", /<adlcp:masteryscore>100<\/adlcp:masteryscore>/],
        ["SCO resource", /<resource identifier="[^"]+" type="webcontent" adlcp:scormtype="sco" href="index.html"/],
        ["title", /<title>Quaternion exercises<\/title>/],
      ]) assert(re.test(m), `the manifest has no ${what}:\n${m}`);
      const item = m.match(/identifierref="([^"]+)"/)[1];
      assert(m.includes(`<resource identifier="${item}"`), "the item's resource is not in the manifest");
      const pageText = fs.readFileSync(path.join(p12.dir, "index.html"), "utf8");
      const start = (pageText.match(/<meta name="qp-start" content="([^"]*)"/) || [])[1] || "";
      const fields = new Set(start.split("&amp;"));
      // The kinds' flags are written at their full width: 00010 is 000100000000.
      const expected = ["v=1", "l=exercises", "lang=en", ...FIXTURE.link.split("&")].map((f) => (f.startsWith("ex=") ? f.padEnd(15, "0") : f));
      for (const f of expected) assert(fields.has(f), `the page opens on ${start}, without ${f}`);
      assert(![...fields].some((f) => /^(ck|a\d+)=/.test(f)), `the package keeps the teacher's answers: ${start}`);
      assert(/<meta name="qp-course" content="scorm=1\.2&amp;pass=right">/.test(pageText), "no course settings in the page");
    });

    const server = await serve({
      pages: { "/lms12.html": lmsPage("1.2"), "/lms2004.html": lmsPage("2004"), "/lms.js": () => LMS_JS },
      dirs: { "/runtime/": RUNTIME, "/pkg/": p12 ? p12.dir : DIST },
    });
    const [httpServer, origin] = server;
    try {
      const page = await browser.context.newPage();
      const problems = watch(page, origin);
      await page.goto(`${origin}/lms12.html`);
      await page.evaluate(() => window.qpLaunch("1.2"));
      let frame;
      await check("course: in the platform's frame the page finds SCORM 1.2's API, opens on the set and says it is connected", async () => {
        frame = await scoFrame(page);
        await treeSays(frame, "Connected to the course: each Check is recorded.");
        await treeSays(frame, "Right so far: 0 of 1");
        const cmi = await page.evaluate(() => window.qpRecorded());
        assert(cmi.core.lesson_status === "incomplete", `status on start: ${cmi.core.lesson_status}`);
        assert(await frame.locator("#qp-a11y").getByRole("button", { name: "Download for Moodle (SCORM)" }).count() === 0, "a student is offered the package");
      });
      let recorded;
      await check("course: a Check with a named mistake, then a right one, are two interactions, the score and the status", async () => {
        await answer(page, frame, FIXTURE.mistake);
        await treeSays(frame, "Right so far: 0 of 1");
        let cmi = await page.evaluate(() => window.qpRecorded());
        assert(cmi.core.score.raw === "0" && cmi.core.lesson_status === "incomplete", `after the mistake: ${JSON.stringify(cmi.core)}`);
        await answer(page, frame, FIXTURE.answer);
        await treeSays(frame, "Right so far: 1 of 1");
        cmi = await page.evaluate(() => window.qpRecorded());
        recorded = cmi;
        const interactions = Object.values(cmi.interactions.childArray || cmi.interactions);
        const seen = interactions.map((i) => `${i.id} ${i.type} [${i.student_response}] ${i.result}`);
        console.log(`# SCORM 1.2 recorded: interactions ${JSON.stringify(seen)}; score ${cmi.core.score.raw} (${cmi.core.score.min}–${cmi.core.score.max}); status ${cmi.core.lesson_status}; comments ${JSON.stringify(cmi.comments)}; suspend_data ${cmi.suspend_data}`);
        assert(seen.length === 2, `interactions: ${JSON.stringify(seen)}`);
        assert(seen[0] === `ex1-compose fill-in [${FIXTURE.mistake.map(Number).join(",")}] wrong`, seen[0]);
        assert(seen[1] === `ex1-compose fill-in [${FIXTURE.answer.map(Number).join(",")}] correct`, seen[1]);
        assert(cmi.core.score.raw === "100" && cmi.core.score.min === "0" && cmi.core.score.max === "100", JSON.stringify(cmi.core.score));
        assert(cmi.core.lesson_status === "passed", `status: ${cmi.core.lesson_status}`);
        const named = FIXTURE.mistake_says[1].replace(/^1\. /, "");
        assert(cmi.comments.includes(`ex1-compose: ${named}`), `comments: ${cmi.comments}`);
        assert(/l=exercises/.test(cmi.suspend_data) && /ck=1/.test(cmi.suspend_data), `suspend_data: ${cmi.suspend_data}`);
      });
      await check("course: leaving the page finishes the attempt, kept for later; the next launch resumes it", async () => {
        await page.evaluate(() => window.qpLeave());
        const left = await page.evaluate(() => window.qpRecorded());
        assert(left.core.exit === "suspend", `exit: ${left.core.exit}`);
        // The run-time keeps it as HH:MM:SS.SS.
        assert(/^\d{2,4}:\d\d:\d\d(\.\d{1,2})?$/.test(left.core.session_time) && !/^0+:00:00(\.0+)?$/.test(left.core.session_time), `session time: ${left.core.session_time}`);
        assert(await page.evaluate(() => window.qpApi.isTerminated()), "the run-time was not finished");
        await page.evaluate((kept) => window.qpLaunch("1.2", { suspend_data: kept.suspend_data, comments: kept.comments, core: { lesson_status: kept.core.lesson_status, entry: "resume" } }), left);
        frame = await scoFrame(page);
        await treeSays(frame, "Right so far: 1 of 1");
        await treeSays(frame, "Connected to the course: each Check is recorded.");
        const again = await page.evaluate(() => window.qpRecorded());
        assert(again.core.lesson_status === "passed", `a resumed attempt's status: ${again.core.lesson_status}`);
      });
      await check("course: no console error or page error in the package's page", async () => {
        const errors = [...problems.consoleErrors, ...problems.pageErrors];
        assert(errors.length === 0, errors.join(" | "));
        assert(recorded, "nothing was recorded");
      });
      await page.close();

      await check("course: SCORM 2004, decided when every exercise is checked: the named mistake as the interaction's description, failed then passed", async () => {
        const p04 = await downloadPackage(browser, urlBase, [["SCORM 2004", "radio"], ["Decided when every exercise is checked", "radio"]]);
        assert(p04.name === "quaternion-exercises-scorm2004.zip", p04.name);
        assert(/<schemaversion>2004 4th Edition<\/schemaversion>/.test(p04.manifest) && /adlcp:scormType="sco"/.test(p04.manifest), p04.manifest);
        assert(/<imsss:minNormalizedMeasure>0\.80<\/imsss:minNormalizedMeasure>/.test(p04.manifest), "no mastery in the 2004 manifest");
        fs.cpSync(p04.dir, p12.dir, { recursive: true });
        const lms = await browser.context.newPage();
        await lms.goto(`${origin}/lms2004.html`);
        await lms.evaluate(() => window.qpLaunch("2004"));
        const f = await scoFrame(lms);
        await treeSays(f, "Connected to the course: each Check is recorded.");
        await answer(lms, f, FIXTURE.mistake);
        await treeSays(f, "Right so far: 0 of 1");
        let cmi = await lms.evaluate(() => window.qpRecorded());
        const first = Object.values(cmi.interactions.childArray || cmi.interactions)[0];
        console.log(`# SCORM 2004 after the mistake: ${JSON.stringify({ id: first.id, type: first.type, learner_response: first.learner_response, result: first.result, description: first.description, completion: cmi.completion_status, success: cmi.success_status, score: cmi.score })}`);
        assert(first.result === "incorrect" && first.description.includes("the product in the other order"), JSON.stringify(first));
        assert(cmi.completion_status === "completed" && cmi.success_status === "failed" && Number(cmi.score.scaled) === 0, JSON.stringify([cmi.completion_status, cmi.success_status, cmi.score]));
        await answer(lms, f, FIXTURE.answer);
        await treeSays(f, "Right so far: 1 of 1");
        cmi = await lms.evaluate(() => window.qpRecorded());
        assert(cmi.success_status === "passed" && cmi.score.raw === "100", JSON.stringify([cmi.success_status, cmi.score]));
        await lms.close();
      });
    } finally {
      httpServer.close();
    }

    await check("course: a broken run-time, and none at all (the page opened from disk): a plain set that says it is not connected", async () => {
      const [broken, brokenOrigin] = await serve({
        pages: { "/lms.html": () => `<!DOCTYPE html><html><head><script src="/broken.js"></script></head><body><iframe id="sco" src="/pkg/index.html" style="width:1200px;height:900px"></iframe></body></html>`, "/broken.js": () => `window.API = { LMSInitialize() { throw new Error("the platform is down"); } };` },
        dirs: { "/pkg/": p12.dir },
      });
      try {
        const page = await browser.context.newPage();
        await page.goto(`${brokenOrigin}/lms.html`);
        const frame = await scoFrame(page);
        await treeSays(frame, "Not connected to the course: these exercises work, but nothing is recorded.");
        await answer(page, frame, FIXTURE.answer);
        await treeSays(frame, "Right so far: 1 of 1");
        await page.close();
      } finally {
        broken.close();
      }
      const page = await browser.context.newPage();
      const problems = watch(page, "file://");
      await page.goto(`file://${path.join(p12.dir, "index.html")}`);
      await waitForFrames(page, 2);
      await treeSays(page, "Not connected to the course: these exercises work, but nothing is recorded.");
      await treeSays(page, "Right so far: 0 of 1");
      // The set's one exercise, its prompt and its fields.
      const exercise = page.locator("#qp-a11y").getByRole("group", { name: "Exercise 1" });
      assert((await exercise.count()) === 1, "the set's exercise is not on the page");
      assert((await exercise.getByRole("spinbutton").count()) === 4, "the exercise has not its four fields");
      assert(problems.pageErrors.length === 0, problems.pageErrors.join(" | "));
      await page.close();
    });
  } finally {
    await browser.close();
  }
}

/** A copy of dist/ served with the page's Content-Security-Policy, whose files a test may change. */
async function servedCopy() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "qp-site-"));
  fs.cpSync(DIST, dir, { recursive: true });
  const [server, origin] = await serve({ dirs: { "/": dir }, headers: { "Content-Security-Policy": CSP, "Cache-Control": "no-cache" } });
  return { dir, server, origin };
}

/** Polls the async predicate `f(arg)` in `page` until it is true; throws after `timeout` ms. */
async function until(page, f, timeout, arg) {
  const end = Date.now() + timeout;
  while (!(await page.evaluate(f, arg))) {
    if (Date.now() > end) throw new Error(`not true after ${timeout / 1000} s: ${f}`);
    await page.waitForTimeout(200);
  }
}

async function drawsLesson(page, id) {
  await waitForFrames(page, 2);
  const lesson = await page.getAttribute("#qp-canvas", "data-lesson");
  assert(lesson === id, `the page shows ${lesson}, not ${id}`);
  const shot = await stillShot(page);
  const bg = pixel(shot, shot.width - 5, shot.height - 5);
  assert(coverage(shot, [0.35, 0.1, 0.95, 0.9], bg) > 0.02, `${id} is not drawn`);
}

export async function offlineSuite(check) {
  let browser = await launch("webgl2", { width: 1000, height: 700 }, 1, { serviceWorkers: "allow" });
  const site = await servedCopy();
  try {
    const cacheNames = (page) => page.evaluate(() => caches.keys());
    let version;
    await check("offline: after one visit, a link reloads and another lesson's link opens with no network", async () => {
      const page = await browser.context.newPage();
      const problems = watch(page, site.origin);
      await page.goto(`${site.origin}/#v=1&l=compose&r=1,0,0,90;0,0,1,90&t=1.5`);
      await waitForFrames(page, 2);
      await until(page, async () => (await navigator.serviceWorker.getRegistration())?.active?.state === "activated", 60000);
      const names = await cacheNames(page);
      assert(names.length === 1 && /^qp-[0-9a-f]{16}$/.test(names[0]), `caches: ${names}`);
      version = names[0];
      await browser.context.setOffline(true);
      try {
        await page.reload();
        await drawsLesson(page, "compose");
        const other = await browser.context.newPage();
        await other.goto(`${site.origin}/?embed#v=1&l=interpolate&lang=fr`);
        await drawsLesson(other, "interpolate");
        assert((await other.evaluate(() => document.documentElement.lang)) === "fr", "not in French");
        await other.close();
      } finally {
        await browser.context.setOffline(false);
      }
      const errors = [...problems.consoleErrors, ...problems.pageErrors];
      assert(errors.length === 0, errors.join(" | "));
      await page.close();
    });
    await check("offline: a new build replaces the old cache on the next visit, with none of the old files", async () => {
      // In a browser of its own, never offline (Playwright's offline state can outlive
      // setOffline(false) in a service worker): a first visit keeps the build.
      await browser.close();
      browser = await launch("webgl2", { width: 1000, height: 700 }, 1, { serviceWorkers: "allow" });
      const first = await browser.context.newPage();
      await first.goto(`${site.origin}/#v=1&l=rotate`);
      await waitForFrames(first, 2);
      await until(first, async (kept) => (await caches.keys()).includes(kept), 60000, version);
      await first.close();
      // A new build: another version in sw.js, and a changed page.
      const worker = fs.readFileSync(path.join(site.dir, "sw.js"), "utf8");
      fs.writeFileSync(path.join(site.dir, "sw.js"), worker.replace(/const VERSION = "([0-9a-f]{16})";/, 'const VERSION = "00000000000000aa";'));
      const index = fs.readFileSync(path.join(site.dir, "index.html"), "utf8");
      fs.writeFileSync(path.join(site.dir, "index.html"), index.replace("<body>", '<body data-build="new">'));
      let seen = "";
      for (let visit = 0; visit < 20 && seen !== "new"; visit++) {
        const page = await browser.context.newPage();
        await page.goto(`${site.origin}/#v=1&l=rotate`);
        await waitForFrames(page, 2);
        seen = (await page.evaluate(() => document.body.dataset.build)) || "";
        if (seen !== "new") {
          // The new version installs beside the open page, and takes over once it is closed.
          await until(page, async () => {
            const r = await navigator.serviceWorker.getRegistration();
            return Boolean(r && (r.waiting || (await caches.keys()).includes("qp-00000000000000aa")));
          }, 30000).catch(() => {});
        } else {
          const names = await cacheNames(page);
          assert(names.length === 1 && names[0] === "qp-00000000000000aa", `caches after the update: ${names} (was ${version})`);
        }
        await page.close();
      }
      assert(seen === "new", "the page never updated");
    });
  } finally {
    site.server.close();
    await browser.close();
  }
}
