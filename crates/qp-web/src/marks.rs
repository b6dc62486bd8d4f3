//! The page's performance marks, read by `cargo xtask bench-web` and the benchmark mode.

/// A `performance.mark`, so `cargo xtask bench-web` can show where the first frame's time goes.
pub fn mark(name: &str) {
    if let Some(p) = web_sys::window().and_then(|w| w.performance()) {
        let _ = p.mark(name);
    }
}
