//! `bench-web`: the bundle's size and the page's first frame in headless Chromium.

use std::io::{BufRead as _, BufReader};
use std::process::{Command, Stdio};

use crate::{root, serve, setup, web};

fn gzip_len(bytes: &[u8]) -> Result<usize, String> {
    web::gzip(bytes).map(|v| v.len())
}

/// `bench-web`: bundle size (raw and gzip) and navigation-to-first-frame (median of 5) in
/// headless Chromium; with `QP_BENCH_MODE=1` also each animated lesson's frame times. The
/// figures are printed and written, with the date and the machine, into BENCHMARKS.md.
pub fn bench_web() -> Result<(), String> {
    setup::ensure_test_tools()?;
    let dist = web::build_dist()?;
    let mut report = Vec::new();
    let mut raw = 0;
    let mut gz = 0;
    for name in ["qp_web_bg.wasm", "qp_web.js"] {
        let bytes =
            std::fs::read(dist.join("pkg").join(name)).map_err(|e| format!("{name}: {e}"))?;
        let g = gzip_len(&bytes)?;
        report.push(format!("{name}: {} bytes raw, {g} bytes gzip", bytes.len()));
        raw += bytes.len();
        gz += g;
    }
    report.push(format!(
        "bundle (wasm + js): {raw} bytes raw ({:.2} MB), {gz} bytes gzip ({:.2} MB)",
        raw as f64 / 1e6,
        gz as f64 / 1e6
    ));
    let offline = std::fs::metadata(dist.join(web::OFFLINE_FILE)).map_err(|e| e.to_string())?;
    report.push(format!("offline single file: {} bytes", offline.len()));
    for line in &report {
        println!("{line}");
    }
    let server = serve::spawn(&dist, 0)?;
    let mut child = Command::new("node")
        .arg("bench.mjs")
        .envs(setup::chromium().map(|c| ("QP_CHROMIUM", c)))
        .env("QP_URL", format!("http://127.0.0.1:{}/", server.port))
        .current_dir(root().join("tests/browser"))
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run node bench.mjs: {e}"))?;
    // Printed as they come (a run takes minutes), kept for BENCHMARKS.md.
    if let Some(out) = child.stdout.take() {
        for line in BufReader::new(out).lines() {
            let line = line.map_err(|e| e.to_string())?;
            println!("{line}");
            report.push(line);
        }
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if !status.success() {
        return Err(format!("node bench.mjs failed ({status})"));
    }
    let frames = std::env::var("QP_BENCH_MODE").is_ok_and(|v| v == "1");
    let (marker, command) = if frames {
        ("bench-web-frames", "QP_BENCH_MODE=1 cargo xtask bench-web")
    } else {
        ("bench-web", "cargo xtask bench-web")
    };
    let path = root().join("BENCHMARKS.md");
    let doc = std::fs::read_to_string(&path).map_err(|e| format!("BENCHMARKS.md: {e}"))?;
    let block = format!(
        "Measured on {} (UTC) with `{command}`, on {}, {}:\n\n```text\n{}\n```",
        today(),
        machine(),
        chromium_version(),
        report.join("\n")
    );
    let doc = replace_block(&doc, marker, &block)?;
    std::fs::write(&path, doc).map_err(|e| format!("BENCHMARKS.md: {e}"))?;
    println!("figures written to BENCHMARKS.md ({marker})");
    Ok(())
}

/// `doc` with the text between `<!-- {marker} -->` and `<!-- /{marker} -->` replaced by `block`.
fn replace_block(doc: &str, marker: &str, block: &str) -> Result<String, String> {
    let (open, close) = (format!("<!-- {marker} -->"), format!("<!-- /{marker} -->"));
    let start = doc
        .find(&open)
        .ok_or(format!("BENCHMARKS.md has no {open} line"))?
        + open.len();
    let end = doc[start..]
        .find(&close)
        .ok_or(format!("BENCHMARKS.md has no {close} line"))?
        + start;
    Ok(format!("{}\n{block}\n{}", &doc[..start], &doc[end..]))
}

/// Today's date (UTC) as YYYY-MM-DD, from the system clock.
fn today() -> String {
    let days = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() / 86_400);
    let (y, m, d) = civil_from_days(i64::try_from(days).unwrap_or(0));
    format!("{y:04}-{m:02}-{d:02}")
}

/// The proleptic Gregorian date of a day count since 1970-01-01 (Hinnant's civil-from-days).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = u32::try_from(doy - (153 * mp + 2) / 5 + 1).unwrap_or(1);
    let m = u32::try_from(if mp < 10 { mp + 3 } else { mp - 9 }).unwrap_or(1);
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

/// The CPU model and core count (Linux's /proc/cpuinfo), or what is known elsewhere.
fn machine() -> String {
    let cores = std::thread::available_parallelism().map_or(0, std::num::NonZero::get);
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, m)| m.trim().to_owned())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_owned());
    format!("{model}, {cores} cores")
}

fn chromium_version() -> String {
    setup::chromium()
        .and_then(|c| Command::new(c).arg("--version").output().ok())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .filter(|v| !v.is_empty())
        .unwrap_or_else(|| "an unknown Chromium".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_from_day_counts() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
        assert_eq!(civil_from_days(20_803), (2026, 12, 16));
    }

    #[test]
    fn a_block_is_replaced_between_its_markers_only() {
        let doc = "a\n<!-- x -->\nold\n<!-- /x -->\nb\n";
        assert_eq!(
            replace_block(doc, "x", "new").unwrap(),
            "a\n<!-- x -->\nnew\n<!-- /x -->\nb\n"
        );
        assert!(replace_block(doc, "y", "new").is_err());
    }
}
