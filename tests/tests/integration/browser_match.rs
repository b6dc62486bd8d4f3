//! The native renderer (`cargo xtask render`) draws a link as the browser does.
//!
//! The browser suite saves Chromium (WebGL2) screenshots of a few links into
//! `QP_BROWSER_SHOTS`; this test renders the same links on lavapipe and compares them with
//! the snapshot threshold. `cargo xtask test` runs it after the browser suite.

use std::path::PathBuf;

#[test]
#[ignore = "needs the browser suite's screenshots; `cargo xtask test` runs it with --ignored"]
fn render_matches_the_browser() {
    let dir = PathBuf::from(
        std::env::var("QP_BROWSER_SHOTS").expect("QP_BROWSER_SHOTS: the browser screenshots"),
    );
    let mut compared = 0;
    let mut failures = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("the screenshot folder") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "link") {
            continue;
        }
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("name")
            .to_owned();
        let link = std::fs::read_to_string(&path).expect("link");
        let shot = image::open(path.with_extension("png"))
            .expect("screenshot")
            .to_rgba8();
        let (before, fragment) = link.split_once('#').expect("a fragment");
        let embed = before.contains("embed");
        let frames = qp_render_link::render_link(
            fragment,
            (shot.width(), shot.height()),
            embed,
            1,
            25,
            false,
        )
        .expect("render");
        // Two rasterisers (Chromium's SwiftShader, Mesa's llvmpipe) antialias edges and blend
        // overlapping translucent ghosts differently (measured: 0.07% of the pixels for the
        // rotation view, 0.6% for composition, 1.7% for five interpolation views): the same
        // per-pixel threshold as the snapshots, with a budget of 3% of the pixels.
        let budget = (shot.width() * shot.height()) as usize * 3 / 100;
        let options = qp_tests::snapshot_options()
            .max_failed_pixels(budget)
            .output_path(&dir);
        // The browser's screenshot is the reference: kittest compares against `<name>.png` in `dir`.
        if let Err(e) = egui_kittest::try_image_snapshot_options(&frames[0].0, &name, &options) {
            failures.push(format!("{name}: {e}"));
        }
        compared += 1;
    }
    assert!(
        compared >= 3,
        "only {compared} screenshots in {}",
        dir.display()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
