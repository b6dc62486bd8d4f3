//! `bench-web`: the bundle's size and the page's first frame in headless Chromium.

use std::io::Write as _;
use std::process::Command;

use crate::{root, run, serve, setup, web};

fn gzip_len(bytes: &[u8]) -> Result<usize, String> {
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    enc.write_all(bytes).map_err(|e| e.to_string())?;
    enc.finish().map(|v| v.len()).map_err(|e| e.to_string())
}

/// `bench-web`: bundle size (raw and gzip) and navigation-to-first-frame (median of 5) in headless Chromium.
pub fn bench_web() -> Result<(), String> {
    setup::ensure_test_tools()?;
    let dist = web::build_dist()?;
    let mut raw = 0;
    let mut gz = 0;
    for name in ["qp_web_bg.wasm", "qp_web.js"] {
        let bytes =
            std::fs::read(dist.join("pkg").join(name)).map_err(|e| format!("{name}: {e}"))?;
        let g = gzip_len(&bytes)?;
        println!("{name}: {} bytes raw, {g} bytes gzip", bytes.len());
        raw += bytes.len();
        gz += g;
    }
    println!(
        "bundle (wasm + js): {raw} bytes raw ({:.2} MB), {gz} bytes gzip ({:.2} MB)",
        raw as f64 / 1e6,
        gz as f64 / 1e6
    );
    let server = serve::spawn(&dist, 0)?;
    let result = run(Command::new("node")
        .arg("bench.mjs")
        .envs(setup::chromium().map(|c| ("QP_CHROMIUM", c)))
        .env("QP_URL", format!("http://127.0.0.1:{}/", server.port))
        .current_dir(root().join("tests/browser")));
    let _ = server;
    result
}
