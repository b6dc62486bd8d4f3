//! Build helper for Quaternion Playground (the cargo-xtask pattern).
//!
//! `cargo xtask serve | dist | test | bench-web | update-snapshots | update-aria | render | fuzz-links | monkey | soak | webkit-loads | firefox-loads | chromium-loads`. Each command
//! installs what it lacks (rustup target, wasm-bindgen CLI at the locked version,
//! Debian packages, npm packages from the lock file) and skips that quickly when present.

mod bench;
// Read only by its test, which keeps the crates free of module cycles.
#[cfg(test)]
mod modules;
mod serve;
mod setup;
mod test;
mod web;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn usage() -> &'static str {
    "usage: cargo xtask <command>\n\
     \n\
     commands:\n\
     \x20 serve [--port N]     build the page (release) into dist/ and serve it on http://127.0.0.1:8080\n\
     \x20 dist                 build the deployable static site into dist/\n\
     \x20 test                 every test, fmt and clippy; ends with `N passed, N failed`\n\
     \x20 bench-web            bundle size and time to first frame in headless Chromium\n\
     \x20 update-snapshots     re-render the golden snapshot PNGs on lavapipe and web/strings.js\n\
     \x20 update-aria          rewrite the kept accessibility trees (tests/browser/aria) in Chromium\n\
     \x20 render LINK --out D  render a share link to PNG frames (or a GIF) on lavapipe\n\
     \x20 fuzz-links [N]       the link decoder's garbage test with N cases (default 10^6)\n\
     \x20 monkey [--events N] [--seed S] [--page | --page-only]\n\
     \x20                      N random events in every lesson on lavapipe (default 10 000);\n\
     \x20                      --page: N more in the page in Chromium\n\
     \x20 webkit-loads [N]     N fresh loads of the lessons in WebKitGTK (default 200): no crash\n\
     \x20                      screen, the page's restarts at start counted\n\
     \x20 chromium-loads [N]   the same in Chromium (WebGL2)\n\
     \x20 soak [--frames N] [--lesson ID] [--native | --page]\n\
     \x20                      N frames of play in every animated lesson or one (default 200 000),\n\
     \x20                      natively and in the page\n"
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("serve") => serve::run(&args[1..]),
        Some("dist") => setup::ensure_web_tools().and_then(|()| web::build_dist().map(|_| ())),
        Some("test") => test::run(),
        Some("bench-web") => bench::bench_web(),
        Some("update-snapshots") => test::update_snapshots(),
        Some("update-aria") => setup::ensure_test_tools()
            .and_then(|()| browser_suite("a11y", &[("QP_UPDATE_ARIA", "1".to_owned())])),
        Some("render") => setup::ensure_render_tools().and_then(|()| {
            run(test::test_env(
                cargo()
                    .args([
                        "run",
                        "--quiet",
                        "-p",
                        "qp-render-link",
                        "--bin",
                        "render-link",
                        "--",
                    ])
                    .args(&args[1..]),
            ))
        }),
        Some("monkey") => monkey(&args[1..]),
        Some("soak") => soak(&args[1..]),
        Some("webkit-loads") => loads(Engine::WebKit, args.get(1).map_or("200", String::as_str)),
        Some("firefox-loads") => loads(Engine::Firefox, args.get(1).map_or("200", String::as_str)),
        Some("chromium-loads") => {
            loads(Engine::Chromium, args.get(1).map_or("200", String::as_str))
        }
        Some("fuzz-links") => fuzz_links(args.get(1).map_or("1000000", String::as_str)),
        Some("-h" | "--help" | "help") => {
            print!("{}", usage());
            Ok(())
        }
        _ => Err(format!("unknown command\n\n{}", usage())),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The long run of the link decoder's garbage test (the test suite runs 20 000 cases).
fn fuzz_links(cases: &str) -> Result<(), String> {
    if cases.parse::<u64>().is_err() {
        return Err(format!("fuzz-links: {cases:?} is not a number of cases"));
    }
    run(cargo()
        .current_dir(root())
        .env("QP_LINK_CASES", cases)
        .args([
            "test",
            "--release",
            "-p",
            "qp-app",
            "--test",
            "app",
            "link::garbled",
        ]))
}

/// The long run of the monkey test (the test suite runs a few hundred events per lesson),
/// natively on lavapipe and then, with `--page` or alone with `--page-only`, in Chromium.
fn monkey(args: &[String]) -> Result<(), String> {
    let mut events = "10000".to_owned();
    let mut seed = None;
    let (mut native, mut page, mut engines) = (true, false, false);
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--page" => page = true,
            "--engines" => engines = true,
            "--page-only" => (native, page) = (false, true),
            "--events" | "--seed" => {
                let value = it
                    .next()
                    .filter(|v| v.parse::<u64>().is_ok() || v.starts_with("0x"))
                    .ok_or_else(|| format!("monkey: {arg} needs a number"))?;
                if arg == "--events" {
                    events.clone_from(value);
                } else {
                    seed = Some(value.clone());
                }
            }
            _ => {
                return Err(format!(
                    "monkey: expected --events N, --seed S, --page, --page-only or --engines, got {arg:?}"
                ));
            }
        }
    }
    setup::ensure_test_tools()?;
    if native {
        let mut env = vec![("QP_MONKEY_EVENTS", events.clone())];
        env.extend(seed.clone().map(|s| ("QP_MONKEY_SEED", s)));
        integration_test("monkey::", &env)?;
    }
    // The page's generator takes a 32-bit number.
    let page_seed = seed
        .map(|seed| {
            seed.strip_prefix("0x")
                .map_or_else(|| seed.parse::<u64>(), |h| u64::from_str_radix(h, 16))
                .map(|n| (n & 0xffff_ffff).to_string())
                .map_err(|e| format!("monkey: seed {seed}: {e}"))
        })
        .transpose()?;
    if page {
        let mut env = vec![("QP_BROWSER_MONKEY_EVENTS", events.clone())];
        env.extend(page_seed.clone().map(|s| ("QP_MONKEY_SEED", s)));
        browser_suite("monkey", &env)?;
    }
    if engines {
        setup::ensure_web_tools()?;
        setup::ensure_other_engines()?;
        let dist = web::build_dist()?;
        let server = serve::spawn(&dist, 0)?;
        run(Command::new("xvfb-run")
            .args(["-a", "node", "other-engines.mjs"])
            .env("QP_URL", format!("http://127.0.0.1:{}/", server.port))
            .env("QP_DIST", &dist)
            .env("QP_ONLY", "monkey")
            .env("QP_ENGINES_MONKEY_EVENTS", &events)
            .envs(page_seed.map(|s| ("QP_MONKEY_SEED", s)))
            .current_dir(root().join("tests/browser")))?;
    }
    Ok(())
}

/// The long run of the soak test: natively, alone in its process so that its memory figures
/// are its own, then in the page in Chromium (`--native` or `--page` keeps one of them).
fn soak(args: &[String]) -> Result<(), String> {
    let mut frames = "200000".to_owned();
    let mut lesson = None;
    let (mut native, mut page) = (true, true);
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--native" => page = false,
            "--page" => native = false,
            "--frames" => {
                frames.clone_from(
                    it.next()
                        .filter(|v| v.parse::<u64>().is_ok())
                        .ok_or("soak: --frames needs a number")?,
                );
            }
            "--lesson" => lesson = Some(it.next().ok_or("soak: --lesson needs an id")?.clone()),
            _ => {
                return Err(format!(
                    "soak: expected --frames N, --lesson ID, --native or --page, got {arg:?}"
                ));
            }
        }
    }
    setup::ensure_test_tools()?;
    let mut env = vec![("QP_SOAK_FRAMES", frames)];
    env.extend(lesson.map(|l| ("QP_SOAK_LESSON", l)));
    if native {
        integration_test("soak::", &env)?;
    }
    if page {
        browser_suite("soak", &env)?;
    }
    Ok(())
}

/// The browsers `loads` runs in.
#[derive(Clone, Copy)]
enum Engine {
    /// Safari's engine: `MiniBrowser` driven by `WebKitWebDriver`, under Xvfb.
    WebKit,
    /// Firefox ESR driven over `WebDriver BiDi`, under Xvfb.
    Firefox,
    /// Debian's Chromium, headless.
    Chromium,
}

/// Fresh loads of every lesson (`tests/browser/loads.mjs`): none may end on the crash
/// screen; starts the page had to make again are counted.
fn loads(engine: Engine, loads: &str) -> Result<(), String> {
    if loads.parse::<u32>().map_or(true, |n| n == 0) {
        return Err(format!("expected a number of loads, got {loads:?}"));
    }
    setup::ensure_web_tools()?;
    match engine {
        Engine::WebKit | Engine::Firefox => setup::ensure_other_engines()?,
        Engine::Chromium => setup::ensure_test_tools()?,
    }
    let dist = web::build_dist()?;
    let server = serve::spawn(&dist, 0)?;
    match engine {
        Engine::WebKit => run(&mut webkit_loads_command(server.port, loads)),
        Engine::Firefox => {
            run(webkit_loads_command(server.port, loads).env("QP_ENGINE", "firefox"))
        }
        Engine::Chromium => run(Command::new("node")
            .args(["loads.mjs", loads])
            .env("QP_ENGINE", "chromium")
            .envs(setup::chromium().map(|c| ("QP_CHROMIUM", c)))
            .env("QP_URL", format!("http://127.0.0.1:{}/", server.port))
            .current_dir(root().join("tests/browser"))),
    }
}

/// `xvfb-run node loads.mjs N` in `WebKit` (`QP_ENGINE` changes it), against the page
/// served on `port`.
#[must_use]
pub fn webkit_loads_command(port: u16, loads: &str) -> Command {
    let mut cmd = Command::new("xvfb-run");
    cmd.args(["-a", "node", "loads.mjs", loads])
        .env("QP_URL", format!("http://127.0.0.1:{port}/"))
        .current_dir(root().join("tests/browser"));
    cmd
}

/// Runs the integration tests matching `filter` natively on lavapipe, with their output.
fn integration_test(filter: &str, env: &[(&str, String)]) -> Result<(), String> {
    let mut cmd = cargo();
    cmd.args([
        "test",
        "--workspace",
        "--test",
        "integration",
        filter,
        "--",
        "--nocapture",
    ])
    .envs(env.iter().map(|(k, v)| (*k, v)));
    run(test::test_env(&mut cmd))
}

/// Builds the page, serves it and runs one suite of `tests/browser/run.mjs` (`QP_ONLY`).
fn browser_suite(only: &str, env: &[(&str, String)]) -> Result<(), String> {
    setup::ensure_web_tools()?;
    let dist = web::build_dist()?;
    let server = serve::spawn(&dist, 0)?;
    let mut cmd = Command::new("node");
    cmd.arg("run.mjs")
        .envs(setup::chromium().map(|c| ("QP_CHROMIUM", c)))
        .env("QP_URL", format!("http://127.0.0.1:{}/", server.port))
        .env("QP_DIST", &dist)
        .env("QP_ONLY", only)
        .envs(env.iter().map(|(k, v)| (*k, v)))
        .current_dir(root().join("tests/browser"));
    run(&mut cmd)
}

/// The workspace root (the parent of `crates/`).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("xtask lives in crates/xtask")
        .to_path_buf()
}

/// Runs `cmd`, echoing it; an error if it cannot start or exits non-zero.
fn run(cmd: &mut Command) -> Result<(), String> {
    eprintln!("$ {}", describe(cmd));
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {}: {e}", describe(cmd)))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{} failed ({status})", describe(cmd)))
    }
}

fn describe(cmd: &Command) -> String {
    let mut s = cmd.get_program().to_string_lossy().into_owned();
    for a in cmd.get_args() {
        s.push(' ');
        s.push_str(&a.to_string_lossy());
    }
    s
}

/// `cargo`, as the one running us (respects rustup toolchains).
fn cargo() -> Command {
    let mut c = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    c.current_dir(root());
    c
}
