// The page as a screen reader and a keyboard reach it, in Chromium: the accessibility tree
// (qp-web's mirror of egui's AccessKit tree) found by role and name, never by coordinates.
//
// - every lesson, in English and French: its tree (`ariaSnapshot`) is the reviewed text in
//   tests/browser/aria/<lesson>.<lang>.yml (QP_UPDATE_ARIA=1 rewrites them; review the diff),
//   and axe-core finds no critical or serious violation;
// - `<html lang>` and the title follow the language and the lesson;
// - the rotation lesson by the tree alone: the axis field typed into, the angle set, Play and
//   Pause pressed (and said in the live region), and the view's description telling the state;
// - the keyboard alone: Tab walks the controls in reading order, a slider takes the arrows;
// - an exercise by the tree alone: a wrong answer's named mistake, then the right answer,
//   in the tree and said in the live region.
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";
import { launch, watch, waitForFrames, quiet, assert, decode } from "./lib.mjs";

const ARIA_DIR = path.join(path.dirname(new URL(import.meta.url).pathname), "aria");
const AXE = createRequire(import.meta.url).resolve("axe-core/axe.min.js");

/** The link of `lesson` in `lang`, paused where the lesson can be (the tree is then still). */
const link = (base, lesson, lang) => `${base}#v=1&l=${lesson}&lang=${lang}`;

/** The lines of the tree that differ from the kept snapshot, for the failure message. */
function differences(kept, now) {
  const a = kept.split("\n");
  const b = now.split("\n");
  const out = [];
  for (let i = 0; i < Math.max(a.length, b.length) && out.length < 6; i++) {
    if (a[i] !== b[i]) out.push(`line ${i + 1}: kept ${JSON.stringify(a[i])}, now ${JSON.stringify(b[i])}`);
  }
  return out.join("; ");
}

export async function a11ySuite(URL_BASE, check) {
  const browser = await launch("webgl2", { width: 1280, height: 800 });
  const page = await browser.context.newPage();
  const problems = watch(page, new URL(URL_BASE).origin);
  const open = async (url) => {
    await page.goto("about:blank");
    await page.goto(url);
    await waitForFrames(page, 3);
    await quiet(page, 300, 20000);
  };
  try {
    const lessons = await (async () => {
      await open(link(URL_BASE, "rotate", "en"));
      return (await page.getAttribute("#qp-canvas", "data-lessons")).split(",");
    })();
    const update = process.env.QP_UPDATE_ARIA === "1";
    await check(`accessibility: every lesson's tree, in English and French, is its reviewed snapshot (tests/browser/aria)${update ? ", rewritten" : ""}, and axe-core finds no critical or serious violation there`, async () => {
      fs.mkdirSync(ARIA_DIR, { recursive: true });
      const changed = [];
      const violations = [];
      for (const lesson of lessons) {
        for (const lang of ["en", "fr"]) {
          await open(link(URL_BASE, lesson, lang));
          const now = (await page.locator("#qp-a11y").ariaSnapshot()) + "\n";
          const file = path.join(ARIA_DIR, `${lesson}.${lang}.yml`);
          if (update) {
            fs.writeFileSync(file, now);
          } else {
            const kept = fs.existsSync(file) ? fs.readFileSync(file, "utf8") : "";
            if (kept !== now) changed.push(`${lesson}.${lang}: ${kept ? differences(kept, now) : "no snapshot kept"}`);
          }
          // Evaluated, not a script tag: the page's CSP allows no inline script.
          await page.evaluate(fs.readFileSync(AXE, "utf8"));
          const found = await page.evaluate(async () => {
            const result = await window.axe.run(document, { resultTypes: ["violations"] });
            return result.violations
              .filter((v) => v.impact === "critical" || v.impact === "serious")
              .map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 2).map((n) => n.target.join(" ")).join(", ")}`);
          });
          for (const v of found) violations.push(`${lesson}.${lang} ${v}`);
        }
      }
      assert(changed.length === 0, `trees unlike their snapshots (cargo xtask update-aria rewrites them): ${changed.join(" | ")}`);
      assert(violations.length === 0, `axe-core: ${violations.slice(0, 6).join(" | ")}`);
    });
    await check("accessibility: <html lang> and the title follow the page's language and lesson", async () => {
      await open(link(URL_BASE, "compose", "fr"));
      const fr = await page.evaluate(() => [document.documentElement.lang, document.title]);
      assert(fr[0] === "fr" && fr[1] === "Composition Q2·Q1 — Quaternion Playground", JSON.stringify(fr));
      await page.evaluate(() => (location.hash = "#v=1&l=interpolate&lang=en"));
      await page.waitForFunction(() => document.documentElement.lang === "en", null, { timeout: 10000 });
      const en = await page.evaluate(() => document.title);
      assert(en === "Interpolation — Quaternion Playground", en);
    });
    await check("accessibility: the rotation lesson in French by its tree alone — the axis typed, 2Φ set to 90°, Play and Pause, the view told", async () => {
      await open(link(URL_BASE, "rotate", "fr"));
      const x = page.getByRole("spinbutton", { name: "Axe N x" });
      await x.fill("0");
      await x.press("Enter");
      await page.getByRole("spinbutton", { name: "Axe N y" }).fill("0");
      await page.getByRole("spinbutton", { name: "Axe N y" }).press("Enter");
      const angle = page.getByRole("spinbutton", { name: "Angle de rotation 2Φ" });
      await angle.fill("90");
      await angle.press("Enter");
      await quiet(page, 300, 20000);
      const view = page.getByRole("img", { name: "Vue 3D" });
      // French spacing: a no-break space before each semicolon, read here as a space.
      const told = (await view.getAttribute("aria-description")).replace(/\u00a0/g, " ");
      assert(told === "L'avion a tourné de 90,0° autour de N = (+0,000 ; +0,000 ; +1,000) ; U = (+0,00 ; +1,30 ; +0,50) devient U′ = (−1,300 ; +0,000 ; +0,500). Quand la vue a le focus, les flèches la tournent, + et − zooment, 0 la remet de face.", `the view says ${told}`);
      assert(/[#&]n=0,0,1(&|$)/.test(await page.evaluate(() => location.hash)), "the link did not follow the typed axis");
      const said = page.getByRole("status");
      await page.getByRole("button", { name: "Lecture" }).press("Enter");
      await page.getByRole("button", { name: "Pause" }).waitFor({ timeout: 10000 });
      assert((await said.textContent()).trim() === "En lecture", `the live region says ${await said.textContent()}`);
      assert(/^En lecture/.test(await view.getAttribute("aria-description")), "the view does not say it plays");
      await page.getByRole("button", { name: "Pause" }).press("Space");
      await page.getByRole("button", { name: "Lecture" }).waitFor({ timeout: 10000 });
      await quiet(page, 300, 20000);
      assert((await said.textContent()).trim() === "En pause", `the live region says ${await said.textContent()}`);
      const after = await view.getAttribute("aria-description");
      assert(/^L'avion a tourné de /.test(after) && after !== told, `after a pause the view says ${after}`);
    });
    await check("accessibility: Tab walks the controls in reading order, a slider takes the arrow keys, Enter presses the control the DOM's focus is on", async () => {
      await open(link(URL_BASE, "rotate", "en"));
      await page.getByRole("button", { name: "Help" }).focus();
      const names = [];
      for (let i = 0; i < 24; i++) {
        await page.keyboard.press("Tab");
        await page.waitForTimeout(50);
        // The focused element as the tree names it: `- spinbutton "Axis N x": 1.00` → Axis N x.
        const inMirror = await page.evaluate(() => Boolean(document.activeElement && document.activeElement.closest("#qp-a11y")));
        const seen = inMirror ? await page.locator("#qp-a11y :focus").ariaSnapshot() : "(outside the tree)";
        names.push((/"([^"]*)"/.exec(seen) || [, seen])[1]);
      }
      const expected = ["Large text", "2D: unit complex numbers", "Quaternion algebra", "Rotation by a quaternion"];
      assert(JSON.stringify(names.slice(0, 4)) === JSON.stringify(expected), `Tab visited ${names.slice(0, 6).join(" → ")}`);
      assert(names.includes("Axis N x") && names.indexOf("Axis N x") < names.indexOf("Axis N y"), `Tab visited ${names.join(" → ")}`);
      // A slider takes the arrow keys: the speed goes up one step, and the link says so.
      const speed = page.getByRole("slider", { name: "Speed" });
      await speed.focus();
      await speed.press("ArrowRight");
      await page.waitForFunction(() => /[#&]sp=46(&|$)/.test(location.hash), null, { timeout: 10000 }).catch(async () => {
        throw new Error(`ArrowRight on the speed slider: link ${await page.evaluate(() => location.hash)}`);
      });
      // The 3D view takes the focus, and its keys turn and zoom it (not the animation).
      const param = (hash, key) => (new RegExp(`[#&]${key}=([^&]*)`).exec(hash) || [, ""])[1];
      const before = await page.evaluate(() => location.hash);
      const view = page.getByRole("img", { name: "3D viewport" });
      await view.focus();
      await view.press("ArrowRight");
      await view.press("+");
      await page.waitForFunction((b) => location.hash !== b, before, { timeout: 10000 }).catch(() => {
        throw new Error(`ArrowRight and + on the focused view left the link as it was: ${before}`);
      });
      const turned = await page.evaluate(() => location.hash);
      assert(param(turned, "c") !== param(before, "c"), `the camera did not move: ${turned}`);
      assert(param(turned, "a") === param(before, "a"), `the arrow moved the animation: ${before} → ${turned}`);
      assert(await page.evaluate(() => document.activeElement?.getAttribute("role") === "img"), "the view lost the focus to its keys");
      // egui's focus is where the DOM's is: Enter on the focused lesson button opens it.
      await page.getByRole("button", { name: "Composition Q2·Q1" }).focus();
      await page.keyboard.press("Enter");
      await page.waitForFunction(() => document.getElementById("qp-canvas").dataset.lesson === "compose", null, { timeout: 10000 });
    });
    await check("accessibility: an exercise by its tree alone — a wrong answer typed and checked names the mistake, the right one says so", async () => {
      const exercise = JSON.parse(fs.readFileSync(new URL("./exercise.json", import.meta.url), "utf8"));
      await open(`${URL_BASE}#${exercise.link}`);
      const group = page.getByRole("group", { name: "Exercise 1" });
      const answer = async (values) => {
        for (const [name, value] of ["1", "i", "j", "k"].map((n, k) => [n, values[k]])) {
          const field = group.getByRole("spinbutton", { name, exact: true });
          await field.fill(value);
          await field.press("Enter");
        }
        await group.getByRole("button", { name: "Check" }).press("Enter");
        await quiet(page, 300, 20000);
      };
      // The tree as a screen reader would read it once it says all of `says` (it may
      // follow the picture by up to the page's 500 ms between trees), or after 3 s.
      const tree = async (says) => {
        let snapshot = "";
        for (let i = 0; i < 30; i++) {
          snapshot = await page.locator("#qp-a11y").ariaSnapshot();
          if (says.every((s) => snapshot.includes(s))) break;
          await page.waitForTimeout(100);
        }
        return snapshot;
      };
      // What the host hears (exercise.json) numbers each verdict; the tree shows it under
      // the exercise's numbered prompt.
      const told = (says) => says.replace(/^\d+\. /, "");
      const said = async () => (await page.getByRole("status").textContent()).replace(/\u00a0/g, " ").trim();
      await answer(exercise.mistake);
      const wrong = await tree(exercise.mistake_says.map(told));
      assert((await said()) === exercise.mistake_says[1], `the live region says ${await said()}`);
      for (const says of exercise.mistake_says.map(told)) assert(wrong.includes(says), `after the wrong answer the tree does not say ${JSON.stringify(says)}`);
      await answer(exercise.answer);
      const right = await tree(exercise.answer_says.map(told));
      for (const says of exercise.answer_says.map(told)) assert(right.includes(says), `after the right answer the tree does not say ${JSON.stringify(says)}`);
      assert(!right.includes(told(exercise.mistake_says[1])), "the mistake is still named after the right answer");
      assert((await said()) === exercise.answer_says[1], `the live region says ${await said()}`);
    });
    await check("accessibility: an embedded lesson tells its view and shows its strip and values in the tree", async () => {
      await open(`${URL_BASE}?embed#v=1&l=rotate&lang=fr&n=0,0,1&a=90&vals=1&strip=1`);
      const tree = (await page.locator("#qp-a11y").ariaSnapshot()).replace(/\u00a0/g, " ");
      assert(tree.includes("2Φ = 90,0°, Φ = 45,0°"), `the overlay's values are not in the tree:\n${tree}`);
      assert(/button "Lecture"/.test(tree) && /slider /.test(tree), `the strip is not in the tree:\n${tree}`);
      const told = await page.getByRole("img").first().getAttribute("aria-description");
      assert(/^L'avion a tourné de 90,0° autour de N = \(\+0,000/.test(told || ""), `the embedded view says ${told}`);
    });
    await check("accessibility: prefers-contrast: more whitens the body text; forced colours leave the drawing as it is and the tree unseen", async () => {
      // The brightest pixel of the lesson's first sentence (body text), found by its text.
      const brightest = async () => {
        const box = await page.locator("#qp-a11y").getByText(/^The unit quaternion cos Φ/).boundingBox();
        const shot = decode(await page.screenshot({ clip: box }));
        let max = 0;
        for (let i = 0; i < shot.data.length; i += 4) max = Math.max(max, Math.min(shot.data[i], shot.data[i + 1], shot.data[i + 2]));
        return max;
      };
      await page.emulateMedia({ contrast: "no-preference", forcedColors: "none" });
      await open(link(URL_BASE, "rotate", "en"));
      const usual = await brightest();
      await page.emulateMedia({ contrast: "more" });
      await open(link(URL_BASE, "rotate", "en"));
      const more = await brightest();
      assert(usual < 215 && more >= 245, `the text's brightest pixel: ${usual} usually, ${more} with more contrast`);
      await page.emulateMedia({ contrast: "no-preference", forcedColors: "active" });
      await open(link(URL_BASE, "rotate", "en"));
      const seen = await page.evaluate(() => getComputedStyle(document.getElementById("qp-a11y")).opacity);
      assert(seen === "0", `with forced colours the tree's opacity is ${seen}`);
      assert((await brightest()) < 215, "forced colours changed the drawn text");
      await page.emulateMedia({ contrast: "no-preference", forcedColors: "none" });
    });
    await check("accessibility: no page error on the way", async () => {
      assert(problems.pageErrors.length === 0, `page errors: ${problems.pageErrors.slice(0, 3)}`);
    });
  } finally {
    await browser.close();
  }
}
