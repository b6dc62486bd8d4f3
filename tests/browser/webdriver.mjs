// A W3C WebDriver client for WebKitGTK (Debian's WebKitWebDriver driving MiniBrowser), over
// plain HTTP: no dependency. Used by engines.mjs, loads.mjs and webkit-fps.mjs.
// Env: QP_WEBKIT_DRIVER, QP_MINIBROWSER (the binaries), QP_DRIVER_LOG (the driver's output).
import { spawn } from "node:child_process";
import fs from "node:fs";
import net from "node:net";

export const DRIVER = process.env.QP_WEBKIT_DRIVER || "/usr/bin/WebKitWebDriver";
export const MINIBROWSER =
  process.env.QP_MINIBROWSER ||
  ["/usr/lib/x86_64-linux-gnu/webkitgtk-6.0/MiniBrowser", "/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser"].find((p) =>
    fs.existsSync(p),
  );

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Exits with a usage message unless a MiniBrowser and a display are there.
export function requireWebKit() {
  if (!MINIBROWSER) {
    console.error("no MiniBrowser found: apt-get install webkit2gtk-driver (or set QP_MINIBROWSER)");
    process.exit(2);
  }
  if (!process.env.DISPLAY && !process.env.WAYLAND_DISPLAY) {
    console.error("no display: run under xvfb-run -a");
    process.exit(2);
  }
}

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
    s.on("error", reject);
  });
}

/// Starts WebKitWebDriver; `timeoutMs` bounds every command (a browser that never answers
/// fails the command instead of hanging the caller); `env` adds to the browser's environment.
export async function startDriver(timeoutMs, env = {}) {
  const port = await freePort();
  const log = fs.createWriteStream(process.env.QP_DRIVER_LOG || "/dev/null");
  const driver = spawn(DRIVER, [`--port=${port}`, "--host=127.0.0.1"], { stdio: ["ignore", "pipe", "pipe"], env: { ...process.env, ...env } });
  driver.stdout.pipe(log);
  driver.stderr.pipe(log);
  const url = `http://127.0.0.1:${port}`;
  async function call(method, path, body) {
    const r = await fetch(url + path, {
      method,
      headers: { "Content-Type": "application/json" },
      body: body === undefined ? undefined : JSON.stringify(body),
      signal: AbortSignal.timeout(timeoutMs),
    });
    const json = await r.json().catch(() => ({}));
    if (!r.ok) throw new Error(`${method} ${path}: HTTP ${r.status} ${JSON.stringify(json.value || json).slice(0, 300)}`);
    return json.value;
  }
  for (let i = 0; ; i++) {
    try {
      await call("GET", "/status");
      break;
    } catch (e) {
      if (i >= 100) {
        driver.kill();
        throw new Error("WebKitWebDriver did not start");
      }
      await sleep(100);
    }
  }
  return {
    url,
    call,
    async newSession() {
      const value = await call("POST", "/session", {
        capabilities: { alwaysMatch: { "webkitgtk:browserOptions": { binary: MINIBROWSER, args: ["--automation"] } } },
      });
      return value.sessionId;
    },
    /// Runs `script` (a function body) in the page; its return value.
    run(session, script) {
      return call("POST", `/session/${session}/execute/sync`, { script, args: [] });
    },
    stop() {
      driver.kill();
    },
  };
}
