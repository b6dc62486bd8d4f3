// Draws the home-screen icons of web/manifest.webmanifest from web/favicon.svg, in Chromium:
// `node make-icons.mjs` (QP_CHROMIUM: the browser) rewrites web/icon-*.png.
import fs from "node:fs";
import { chromium } from "playwright-core";

const svg = fs.readFileSync(new URL("../../web/favicon.svg", import.meta.url), "utf8");
const browser = await chromium.launch({ executablePath: process.env.QP_CHROMIUM || "/usr/bin/chromium" });
const page = await browser.newPage();
// A maskable icon is cut to a circle or a squircle by the phone: the drawing keeps to the
// middle 70 %, on the icon's own background to the edges.
for (const [name, size, inset] of [["icon-192.png", 192, 0], ["icon-512.png", 512, 0], ["icon-maskable-512.png", 512, 0.15]]) {
  await page.setViewportSize({ width: size, height: size });
  const inner = Math.round(size * (1 - 2 * inset));
  const background = inset > 0 ? "#1b1f27" : "transparent";
  await page.setContent(`<html><body style="margin:0;background:${background};display:grid;place-items:center;height:${size}px">
    <div style="width:${inner}px;height:${inner}px">${svg.replace("<svg ", `<svg width="${inner}" height="${inner}" `)}</div></body></html>`);
  await page.screenshot({ path: new URL(`../../web/${name}`, import.meta.url).pathname, omitBackground: inset === 0 });
}
await browser.close();
