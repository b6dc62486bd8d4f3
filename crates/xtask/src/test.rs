//! `cargo xtask test`: every suite, then one line `N passed, N failed` over all of them.

use std::io::{BufRead as _, BufReader};
use std::process::{Command, Stdio};

use crate::{cargo, describe, root, setup, web};

#[derive(Default)]
struct Tally {
    passed: u64,
    failed: u64,
    failures: Vec<String>,
}

impl Tally {
    fn check(&mut self, name: &str, ok: bool) {
        if ok {
            self.passed += 1;
        } else {
            self.failed += 1;
            self.failures.push(name.to_owned());
        }
    }
}

/// Runs `cmd`, echoing its stdout line by line, and returns (success, stdout).
fn run_capture(cmd: &mut Command) -> (bool, String) {
    eprintln!("$ {}", describe(cmd));
    let started = std::time::Instant::now();
    let child = cmd.stdout(Stdio::piped()).stderr(Stdio::inherit()).spawn();
    let mut child = match child {
        Ok(c) => c,
        Err(e) => {
            eprintln!("cannot run {}: {e}", describe(cmd));
            return (false, String::new());
        }
    };
    let mut all = String::new();
    if let Some(out) = child.stdout.take() {
        for line in BufReader::new(out).lines().map_while(Result::ok) {
            println!("{line}");
            all.push_str(&line);
            all.push('\n');
        }
    }
    let ok = child.wait().is_ok_and(|s| s.success());
    // Each step's time, so a slower CI shows where it grew.
    eprintln!(
        "# {:.0} s: {}",
        started.elapsed().as_secs_f64(),
        describe(cmd)
    );
    (ok, all)
}

/// Sums libtest's `test result: ok. N passed; M failed; …` lines.
fn libtest_counts(out: &str) -> (u64, u64) {
    let mut passed = 0;
    let mut failed = 0;
    for line in out.lines().filter(|l| l.starts_with("test result:")) {
        let number_before = |word: &str| {
            line.split(';')
                .find_map(|part| part.trim().strip_suffix(word).map(str::trim))
                .and_then(|n| n.rsplit(' ').next())
                .and_then(|n| n.parse::<u64>().ok())
                .unwrap_or(0)
        };
        passed += number_before("passed");
        failed += number_before("failed");
    }
    (passed, failed)
}

/// Parses the browser suite's last line, `N passed, M failed`.
fn summary_counts(out: &str) -> Option<(u64, u64)> {
    let line = out
        .lines()
        .rev()
        .find(|l| l.contains(" passed, ") && l.ends_with(" failed"))?;
    let mut nums = line
        .split(|c: char| !c.is_ascii_digit())
        .filter(|s| !s.is_empty());
    Some((nums.next()?.parse().ok()?, nums.next()?.parse().ok()?))
}

pub fn test_env(cmd: &mut Command) -> &mut Command {
    let runtime = std::env::temp_dir().join("qp-xdg-runtime");
    let _ = std::fs::create_dir_all(&runtime);
    cmd.env("XDG_RUNTIME_DIR", runtime)
        // Force Mesa's software Vulkan: the snapshot tests assert they got llvmpipe.
        .env("WGPU_BACKEND", "vulkan")
}

/// Compiles the workspace's own crates with clippy's driver, which lints them (`-D warnings`)
/// and builds them like rustc: one build gives the lints and the test binaries, where
/// `cargo clippy` would first type-check every dependency a second time.
fn linted(cmd: &mut Command) -> &mut Command {
    let cargo = std::path::PathBuf::from(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    let driver = cargo
        .parent()
        .filter(|dir| !dir.as_os_str().is_empty())
        .map_or_else(|| "clippy-driver".into(), |dir| dir.join("clippy-driver"));
    // `CLIPPY_ARGS` is how `cargo clippy` hands its `-- …` arguments to the driver.
    cmd.env("RUSTC_WORKSPACE_WRAPPER", driver).env(
        "CLIPPY_ARGS",
        "-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__",
    )
}

/// What the other engines' checks gave: named checks, and the suite's own counts.
struct Engines {
    checks: Vec<(&'static str, bool)>,
    passed: u64,
    failed: u64,
}

/// `WebKitGTK`'s fresh loads, then the Firefox and `WebKitGTK` suite (`other-engines.mjs`), under Xvfb.
fn other_engines(port: u16, url: &str, dist: &std::path::Path, shots: &std::path::Path) -> Engines {
    let mut checks = Vec::new();
    // WebKit (every iPhone's engine): fresh loads of the lessons, none on the crash screen.
    // JavaScriptCore's own fault (docs/testing.md, about 1 load in 100 after the loader's
    // restart) may take one of them; a hang ends after 30 s, not 60.
    let (ok, _) = run_capture(
        crate::webkit_loads_command(port, "30")
            .env("QP_LOADS_ALLOWED", "1")
            .env("QP_LOAD_TIMEOUT_MS", "30000"),
    );
    checks.push((
        "WebKitGTK: 30 fresh loads, at most one on the crash screen",
        ok,
    ));
    // Firefox and WebKit: every lesson draws, Space, typing, sharpness, the offline file.
    let (ok, out) = run_capture(
        Command::new("xvfb-run")
            .args(["-a", "node", "other-engines.mjs"])
            .env("QP_URL", url)
            .env("QP_DIST", dist)
            .env("QP_SHOTS", shots)
            .current_dir(root().join("tests/browser")),
    );
    let (passed, failed) = if let Some((p, f)) = summary_counts(&out) {
        if !ok && f == 0 {
            checks.push(("Firefox and WebKit (exit status)", false));
        }
        (p, f)
    } else {
        checks.push(("Firefox and WebKit (did not report)", false));
        (0, 0)
    };
    Engines {
        checks,
        passed,
        failed,
    }
}

/// The whole test command.
pub fn run() -> Result<(), String> {
    setup::ensure_test_tools()?;
    let mut tally = Tally::default();

    let (ok, _) = run_capture(cargo().args(["fmt", "--all", "--check"]));
    tally.check("cargo fmt --check", ok);

    // The native tests are built with clippy's lints (every target, as `cargo clippy
    // --all-targets` checks), then run while the page builds, linted the same way for
    // wasm32: the release build's link-time optimisation and wasm-opt keep one core each,
    // the longest tests one too; `cargo doc` follows the tests there.
    let (ok, _) = run_capture(linted(test_env(cargo().args([
        "test",
        "--workspace",
        "--all-targets",
        "--no-run",
    ]))));
    tally.check("clippy (native) and the tests' build", ok);
    let page = std::thread::spawn(|| web::build_dist_with(linted));
    let (ok, out) = run_capture(linted(test_env(cargo().args(["test", "--workspace"]))));
    let (p, f) = libtest_counts(&out);
    tally.passed += p;
    tally.failed += f;
    if !ok && f == 0 {
        // Built but did not run, or crashed: count it so it is never silently green.
        tally.check("cargo test (build or crash)", false);
    }
    // Still beside the page's build, which takes longer than the tests: its link-time
    // optimisation and wasm-opt leave a core free.
    let (ok, _) = run_capture(
        cargo()
            .args(["doc", "-p", "qp-core", "-p", "qp-render", "--no-deps"])
            .env("RUSTDOCFLAGS", "-D warnings"),
    );
    tally.check("cargo doc (no warnings)", ok);

    match page
        .join()
        .unwrap_or_else(|_| Err("the page's build panicked".to_owned()))
    {
        Ok(dist) => {
            tally.check("clippy (wasm32) and the page's release build", true);
            match web::sizes(&dist) {
                Ok((bundle, offline)) => {
                    println!(
                        "bundle: {bundle} bytes gzip (budget {}); offline file: {offline} bytes (budget {})",
                        web::BUNDLE_BUDGET,
                        web::OFFLINE_BUDGET
                    );
                    tally.check("bundle within its budget", bundle <= web::BUNDLE_BUDGET);
                    tally.check(
                        "offline file within its budget",
                        offline <= web::OFFLINE_BUDGET,
                    );
                }
                Err(e) => {
                    eprintln!("{e}");
                    tally.check("bundle and offline sizes", false);
                }
            }
            let server = crate::serve::spawn(&dist, 0)?;
            let shots = root().join("target/qp-browser-shots");
            let _ = std::fs::remove_dir_all(&shots);
            let url = format!("http://127.0.0.1:{}/", server.port);
            // One suite at a time: side by side they saturate both cores, gain little, and
            // the checks of frame pacing fail under the load.
            let engines = other_engines(server.port, &url, &dist, &shots);
            let chromium = run_capture(
                Command::new("node")
                    .arg("run.mjs")
                    .envs(setup::chromium().map(|c| ("QP_CHROMIUM", c)))
                    .env("QP_URL", &url)
                    .env("QP_DIST", &dist)
                    .env("QP_SHOTS", &shots)
                    .current_dir(root().join("tests/browser")),
            );
            for (name, ok) in engines.checks {
                tally.check(name, ok);
            }
            tally.passed += engines.passed;
            tally.failed += engines.failed;
            // The native renderer against the browser's screenshots of the same links.
            let (ok_match, out_match) = run_capture(
                // `--workspace`, as above: `-p qp-tests` would unify features differently
                // and rebuild half the graph (minutes on a clean run).
                linted(test_env(cargo().args([
                    "test",
                    "--workspace",
                    "--test",
                    "integration",
                    "--",
                    "--ignored",
                    "browser_match::",
                ])))
                .env("QP_BROWSER_SHOTS", &shots),
            );
            let (p, f) = libtest_counts(&out_match);
            tally.passed += p;
            tally.failed += f;
            if !ok_match && f == 0 {
                tally.check("native render vs browser (build or crash)", false);
            }
            let (ok, out) = chromium;
            match summary_counts(&out) {
                Some((p, f)) => {
                    tally.passed += p;
                    tally.failed += f;
                    if !ok && f == 0 {
                        tally.check("browser suite (exit status)", false);
                    }
                }
                None => tally.check("browser suite (did not report)", false),
            }
        }
        Err(e) => {
            eprintln!("{e}");
            tally.check("clippy (wasm32) and the page's release build", false);
        }
    }

    if !tally.failures.is_empty() {
        eprintln!("failed checks: {}", tally.failures.join(", "));
    }
    println!("{} passed, {} failed", tally.passed, tally.failed);
    if tally.failed == 0 {
        Ok(())
    } else {
        Err(format!("{} failed", tally.failed))
    }
}

/// Re-renders the golden PNGs on lavapipe.
pub fn update_snapshots() -> Result<(), String> {
    setup::ensure_test_tools()?;
    crate::run(test_env(
        cargo()
            .args(["test", "--workspace", "--test", "integration"])
            .env("UPDATE_SNAPSHOTS", "1"),
    ))?;
    // The page loader's messages (web/strings.js), generated from the app's string table.
    crate::run(
        cargo()
            .args(["test", "-p", "qp-app", "--lib", "i18n"])
            .env("UPDATE_SNAPSHOTS", "1"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_libtest_lines() {
        let out = "test result: ok. 12 passed; 0 failed; 1 ignored\n\
                   noise\n\
                   test result: FAILED. 3 passed; 2 failed; 0 ignored\n";
        assert_eq!(libtest_counts(out), (15, 2));
    }

    #[test]
    fn reads_browser_summary() {
        assert_eq!(summary_counts("x\n7 passed, 1 failed"), Some((7, 1)));
        assert_eq!(summary_counts("nothing"), None);
    }
}
