//! Build helper for Quaternion Playground (the cargo-xtask pattern).
//!
//! `cargo xtask serve | dist | test | bench-web | update-snapshots | render | fuzz-links | monkey | soak`. Each command
//! installs what it lacks (rustup target, wasm-bindgen CLI at the locked version,
//! Debian packages, npm packages from the lock file) and skips that quickly when present.

mod bench;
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
     \x20 render LINK --out D  render a share link to PNG frames (or a GIF) on lavapipe\n\
     \x20 fuzz-links [N]       the link decoder's garbage test with N cases (default 10^6)\n\
     \x20 monkey [--events N] [--seed S]\n\
     \x20                      N random events in every lesson on lavapipe (default 10 000)\n\
     \x20 soak [--frames N] [--lesson ID]\n\
     \x20                      N frames of play in every animated lesson, or one (default 200 000)\n"
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("serve") => serve::run(&args[1..]),
        Some("dist") => setup::ensure_web_tools().and_then(|()| web::build_dist().map(|_| ())),
        Some("test") => test::run(),
        Some("bench-web") => bench::bench_web(),
        Some("update-snapshots") => test::update_snapshots(),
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

/// The long run of the monkey test (the test suite runs a few hundred events per lesson).
fn monkey(args: &[String]) -> Result<(), String> {
    let mut events = "10000".to_owned();
    let mut seed = None;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let value = it
            .next()
            .filter(|v| v.parse::<u64>().is_ok() || v.starts_with("0x"));
        match (arg.as_str(), value) {
            ("--events", Some(v)) => events.clone_from(v),
            ("--seed", Some(v)) => seed = Some(v.clone()),
            _ => {
                return Err(format!(
                    "monkey: expected --events N and/or --seed S, got {arg:?}"
                ));
            }
        }
    }
    setup::ensure_test_tools()?;
    let mut cmd = cargo();
    cmd.env("QP_MONKEY_EVENTS", &events).args([
        "test",
        "--workspace",
        "--test",
        "integration",
        "monkey::",
        "--",
        "--nocapture",
    ]);
    if let Some(seed) = seed {
        cmd.env("QP_MONKEY_SEED", seed);
    }
    run(test::test_env(&mut cmd))
}

/// The long run of the soak test, alone in its process so that its memory figures are its own.
fn soak(args: &[String]) -> Result<(), String> {
    let mut frames = "200000".to_owned();
    let mut lesson = None;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match (arg.as_str(), it.next()) {
            ("--frames", Some(v)) if v.parse::<u64>().is_ok() => frames.clone_from(v),
            ("--lesson", Some(v)) => lesson = Some(v.clone()),
            _ => {
                return Err(format!(
                    "soak: expected --frames N and/or --lesson ID, got {arg:?}"
                ));
            }
        }
    }
    setup::ensure_test_tools()?;
    let mut cmd = cargo();
    cmd.env("QP_SOAK_FRAMES", &frames).args([
        "test",
        "--workspace",
        "--test",
        "integration",
        "soak::",
        "--",
        "--nocapture",
    ]);
    if let Some(lesson) = lesson {
        cmd.env("QP_SOAK_LESSON", lesson);
    }
    run(test::test_env(&mut cmd))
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
