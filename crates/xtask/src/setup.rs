//! Installs what the commands need, idempotently and quickly when already present.

use std::process::Command;

use crate::{root, run};

const WASM_TARGET: &str = "wasm32-unknown-unknown";

/// What `serve` and `dist` need: the wasm target, wasm-bindgen at the locked version, wasm-opt.
pub fn ensure_web_tools() -> Result<(), String> {
    ensure_wasm_target()?;
    ensure_debian(&["binaryen"])?;
    ensure_wasm_bindgen()
}

/// Everything `test` needs on top of the web tools: lavapipe, Chromium, playwright-core, and
/// poppler's `pdftoppm` (the print test reads the printed deck's pictures).
pub fn ensure_test_tools() -> Result<(), String> {
    ensure_wasm_target()?;
    ensure_debian(&[
        "binaryen",
        "mesa-vulkan-drivers",
        "libvulkan1",
        "chromium",
        "poppler-utils",
    ])?;
    ensure_wasm_bindgen()?;
    ensure_rust_components()?;
    ensure_other_engines()?;
    ensure_npm()
}

/// Safari's engine on Linux (`WebKitWebDriver` and `MiniBrowser`), Firefox ESR, Xvfb for
/// their windows, and the npm packages that drive Firefox (`loads.mjs`, `other-engines.mjs`).
pub fn ensure_other_engines() -> Result<(), String> {
    // xdotool turns a real mouse wheel in their windows (the wheel test).
    ensure_debian(&[
        "webkit2gtk-driver",
        "firefox-esr",
        "xvfb",
        "xauth",
        "xdotool",
    ])?;
    ensure_npm()
}

/// What `render` needs: Mesa's lavapipe.
pub fn ensure_render_tools() -> Result<(), String> {
    ensure_debian(&["mesa-vulkan-drivers", "libvulkan1"])
}

fn ensure_wasm_target() -> Result<(), String> {
    let out = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .current_dir(root())
        .output()
        .map_err(|e| format!("rustup is needed to add the {WASM_TARGET} target: {e}"))?;
    if String::from_utf8_lossy(&out.stdout)
        .lines()
        .any(|l| l.trim() == WASM_TARGET)
    {
        return Ok(());
    }
    run(Command::new("rustup")
        .args(["target", "add", WASM_TARGET])
        .current_dir(root()))
}

fn ensure_rust_components() -> Result<(), String> {
    let out = Command::new("rustup")
        .args(["component", "list", "--installed"])
        .current_dir(root())
        .output()
        .map_err(|e| format!("cannot run rustup: {e}"))?;
    let installed = String::from_utf8_lossy(&out.stdout).into_owned();
    for component in ["rustfmt", "clippy"] {
        if !installed.lines().any(|l| l.starts_with(component)) {
            run(Command::new("rustup")
                .args(["component", "add", component])
                .current_dir(root()))?;
        }
    }
    Ok(())
}

/// The version of the `wasm-bindgen` crate recorded in Cargo.lock.
pub fn locked_wasm_bindgen_version() -> Result<String, String> {
    let lock = std::fs::read_to_string(root().join("Cargo.lock"))
        .map_err(|e| format!("cannot read Cargo.lock: {e}"))?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line.trim() == "name = \"wasm-bindgen\""
            && let Some(v) = lines
                .next()
                .and_then(|l| l.trim().strip_prefix("version = \""))
        {
            return Ok(v.trim_end_matches('"').to_owned());
        }
    }
    Err("Cargo.lock has no wasm-bindgen package".into())
}

fn ensure_wasm_bindgen() -> Result<(), String> {
    let want = locked_wasm_bindgen_version()?;
    let have = Command::new("wasm-bindgen")
        .arg("--version")
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned());
    if have.as_deref() == Some(&format!("wasm-bindgen {want}")) {
        return Ok(());
    }
    eprintln!(
        "wasm-bindgen {want} is needed (found {}); building it from crates.io (a few minutes, once)",
        have.as_deref().unwrap_or("none")
    );
    // Not --locked: its lock pins a crate the registry snapshot here lacks. At opt-level 1
    // it builds faster and binds our wasm as fast, byte for byte the same (BENCHMARKS.md).
    run(
        Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .args(["install", "wasm-bindgen-cli", "--version", &want, "--force"])
            .env("CARGO_PROFILE_RELEASE_OPT_LEVEL", "1"),
    )
}

fn dpkg_installed(package: &str) -> bool {
    Command::new("dpkg-query")
        .args(["-W", "-f=${Status}", package])
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("install ok installed"))
}

/// Debian packages whose tool may already be on PATH, from any source: then nothing is installed.
const TOOL_OF_PACKAGE: [(&str, &str); 7] = [
    ("binaryen", "wasm-opt"),
    ("chromium", "chromium"),
    ("firefox-esr", "firefox-esr"),
    ("poppler-utils", "pdftoppm"),
    ("webkit2gtk-driver", "WebKitWebDriver"),
    ("xvfb", "xvfb-run"),
    ("xdotool", "xdotool"),
];

/// Whether `command` is an executable file in a directory of PATH.
fn on_path(command: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|path| std::env::split_paths(&path).any(|dir| dir.join(command).is_file()))
}

/// The Chromium the browser tests drive: `CHROMIUM` or `CHROME` if set, else `chromium` on PATH.
#[must_use]
pub fn chromium() -> Option<std::path::PathBuf> {
    for var in ["CHROMIUM", "CHROME"] {
        if let Some(path) = std::env::var_os(var).map(std::path::PathBuf::from)
            && path.is_file()
        {
            return Some(path);
        }
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|dir| dir.join("chromium"))
        .find(|p| p.is_file())
}

/// Whether a package's work is done already: its tool found (PATH, or `CHROMIUM`/`CHROME`),
/// or dpkg has it.
fn satisfied(package: &str) -> bool {
    let tool = TOOL_OF_PACKAGE
        .iter()
        .find(|(p, _)| *p == package)
        .map(|(_, t)| *t);
    match tool {
        Some("chromium") if chromium().is_some() => true,
        Some(t) if on_path(t) => true,
        // Without dpkg there is no way to ask; the tests say what is missing (lavapipe's check).
        _ => !on_path("dpkg-query") || dpkg_installed(package),
    }
}

fn ensure_debian(packages: &[&str]) -> Result<(), String> {
    let missing: Vec<&str> = packages.iter().copied().filter(|p| !satisfied(p)).collect();
    if missing.is_empty() {
        return Ok(());
    }
    if !on_path("apt-get") {
        return Err(format!(
            "missing: {} (Debian package names). Without apt, install them with your \
             system's package manager: wasm-opt comes with binaryen; for the browser tests \
             set CHROMIUM to a Chromium or Chrome binary; lavapipe is Mesa's Vulkan driver \
             (mesa-vulkan-drivers on Debian, mesa-vulkan-drivers or vulkan-swrast elsewhere)",
            missing.join(" ")
        ));
    }
    eprintln!("installing Debian packages: {}", missing.join(" "));
    let is_root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    let apt = |args: &[&str]| {
        let mut c = if is_root {
            Command::new("apt-get")
        } else {
            let mut c = Command::new("sudo");
            c.arg("apt-get");
            c
        };
        c.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        c
    };
    run(&mut apt(&["update", "-qq"]))?;
    let mut install = apt(&["install", "-y", "-qq", "--no-install-recommends"]);
    install.args(&missing);
    run(&mut install)
}

/// `npm ci` unless `node_modules` was installed from this very lock file (its content, not
/// its time: a fresh clone's files all have the clone's time).
fn ensure_npm() -> Result<(), String> {
    let dir = root().join("tests/browser");
    let stamp = dir.join("node_modules/.qp-lock-hash");
    let lock = std::fs::read(dir.join("package-lock.json"))
        .map_err(|e| format!("cannot read tests/browser/package-lock.json: {e}"))?;
    let hash = format!("{:016x}", fnv1a(&lock));
    if std::fs::read_to_string(&stamp).is_ok_and(|s| s.trim() == hash) {
        return Ok(());
    }
    run(Command::new("npm")
        .args(["ci", "--no-audit", "--no-fund"])
        .current_dir(&dir))?;
    std::fs::write(&stamp, &hash).map_err(|e| format!("cannot write {}: {e}", stamp.display()))
}

/// The 64-bit FNV-1a hash of `bytes` (a content stamp, not a security measure).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

#[cfg(test)]
mod tests {
    use super::fnv1a;

    #[test]
    fn the_lock_stamp_is_fnv1a() {
        // The published FNV-1a 64 test vectors.
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_ne!(fnv1a(b"lock 1"), fnv1a(b"lock 2"));
    }
}
