//! Building the static site (`dist/`) and measuring it.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{cargo, root, run};

/// Builds the release page into `dist/` and returns its path.
/// The single-file page for classrooms without network, written next to `index.html` in `dist/`.
pub const OFFLINE_FILE: &str = "quaternion-playground-offline.html";

pub fn build_dist() -> Result<PathBuf, String> {
    build_dist_with(|cmd| cmd)
}

/// [`build_dist`], with `prepare` applied to the release build's cargo command first.
pub fn build_dist_with(
    prepare: impl FnOnce(&mut Command) -> &mut Command,
) -> Result<PathBuf, String> {
    let root = root();
    run(prepare(cargo().args([
        "build",
        "--release",
        "--package",
        "qp-web",
        "--target",
        "wasm32-unknown-unknown",
    ])))?;
    let target_dir =
        std::env::var("CARGO_TARGET_DIR").map_or_else(|_| root.join("target"), PathBuf::from);
    let wasm = target_dir.join("wasm32-unknown-unknown/release/qp_web.wasm");
    let dist = root.join("dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist).map_err(|e| format!("cannot clean dist/: {e}"))?;
    }
    let pkg = dist.join("pkg");
    std::fs::create_dir_all(&pkg).map_err(|e| format!("cannot create dist/pkg: {e}"))?;
    // wasm-opt runs on rustc's output, before wasm-bindgen: Debian 12's binaryen (108)
    // reads externref as anyref, so optimising wasm-bindgen's output (which has an
    // externref table) yields a module the browser rejects.
    let opt_dir = target_dir.join("qp-wasm-opt");
    std::fs::create_dir_all(&opt_dir)
        .map_err(|e| format!("cannot create {}: {e}", opt_dir.display()))?;
    let opt = opt_dir.join("qp_web.wasm");
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    // wasm-opt takes minutes on 2 cores: reuse its output while rustc's is unchanged.
    let up_to_date = matches!((modified(&opt), modified(&wasm)), (Some(o), Some(w)) if o >= w);
    if up_to_date {
        eprintln!("wasm-opt output is up to date: {}", opt.display());
    } else {
        run(Command::new("wasm-opt")
            .arg(&wasm)
            .args([
                "-Oz",
                "--enable-bulk-memory",
                "--enable-nontrapping-float-to-int",
                "--enable-sign-ext",
                "--enable-mutable-globals",
                "--enable-reference-types",
                "--enable-multivalue",
                "--enable-simd",
                "-o",
            ])
            .arg(&opt))?;
    }
    run(Command::new("wasm-bindgen")
        .arg(&opt)
        .args(["--target", "web", "--no-typescript", "--out-dir"])
        .arg(&pkg))?;
    write_index(&root, &dist)?;
    copy_dir(&root.join("web"), &dist.join("web"))?;
    write_service_worker(&root, &dist)?;
    write_offline_page(&root, &dist)?;
    eprintln!("dist/ written: {}", dist.display());
    Ok(dist)
}

/// The page, with the link preview's image made absolute when `QP_SITE_URL` names where the
/// site is published (chat apps want an absolute `og:image`; a relative one serves any origin).
fn write_index(root: &Path, dist: &Path) -> Result<(), String> {
    let mut index = read_text(&root.join("index.html"))?;
    if let Ok(site) = std::env::var("QP_SITE_URL") {
        let site = if site.ends_with('/') {
            site
        } else {
            format!("{site}/")
        };
        if !(site.starts_with("https://") || site.starts_with("http://")) {
            return Err(format!(
                "QP_SITE_URL must start with https:// or http://: {site}"
            ));
        }
        if site.contains('"') || site.contains('<') {
            return Err(format!("QP_SITE_URL cannot hold \" or <: {site}"));
        }
        index = splice(
            &index,
            "<meta property=\"og:image\" content=\"web/preview.png\">",
            &format!(
                "<meta property=\"og:url\" content=\"{site}\">\n  \
                 <meta property=\"og:image\" content=\"{site}web/preview.png\">"
            ),
        )?;
        index = splice(
            &index,
            "<meta name=\"twitter:image\" content=\"web/preview.png\">",
            &format!("<meta name=\"twitter:image\" content=\"{site}web/preview.png\">"),
        )?;
    }
    let out = dist.join("index.html");
    std::fs::write(&out, index).map_err(|e| format!("cannot write {}: {e}", out.display()))
}

fn read_text(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// The most the page's bundle (wasm and bindings, each gzipped) may weigh, bytes.
pub const BUNDLE_BUDGET: usize = 2_050_000;
/// The most the offline single file may weigh, bytes.
pub const OFFLINE_BUDGET: usize = 3_500_000;

/// The bundle's size gzipped (wasm and bindings, as a server sends them) and the offline
/// file's size, bytes.
pub fn sizes(dist: &Path) -> Result<(usize, usize), String> {
    let mut bundle = 0;
    for name in ["qp_web_bg.wasm", "qp_web.js"] {
        let bytes =
            std::fs::read(dist.join("pkg").join(name)).map_err(|e| format!("{name}: {e}"))?;
        bundle += gzip(&bytes)?.len();
    }
    let offline = std::fs::metadata(dist.join(OFFLINE_FILE)).map_err(|e| e.to_string())?;
    Ok((bundle, offline.len() as usize))
}

/// `bytes` gzipped at the best compression.
pub fn gzip(bytes: &[u8]) -> Result<Vec<u8>, String> {
    use std::io::Write as _;
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(bytes).map_err(|e| e.to_string())?;
    encoder.finish().map_err(|e| e.to_string())
}

/// Standard base64 (RFC 4648, with padding): the wasm inlined in the offline page.
fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(char::from(ALPHABET[(n >> (18 - 6 * i)) as usize & 63]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// Replaces `from` in `page` by `to`; an error if `from` is not there (the shell changed).
fn splice(page: &str, from: &str, to: &str) -> Result<String, String> {
    if page.contains(from) {
        Ok(page.replacen(from, to, 1))
    } else {
        Err(format!(
            "index.html no longer contains {from:?}: update write_offline_page"
        ))
    }
}

/// The files the service worker keeps, relative to `dist/` (`./` is the page): what the page
/// loads, and the home-screen icons.
pub const OFFLINE_FILES: [&str; 11] = [
    "./",
    "web/loader.js",
    "web/strings.js",
    "web/style.css",
    "web/favicon.svg",
    "web/manifest.webmanifest",
    "web/icon-192.png",
    "web/icon-512.png",
    "web/icon-maskable-512.png",
    "pkg/qp_web.js",
    "pkg/qp_web_bg.wasm",
];

/// The version of a set of files: FNV-1a (64 bits) over their names, lengths and bytes.
fn version_of(files: &[(&str, Vec<u8>)]) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for (name, bytes) in files {
        let length = (bytes.len() as u64).to_le_bytes();
        for &b in name
            .as_bytes()
            .iter()
            .chain(&[0u8])
            .chain(&length)
            .chain(bytes)
        {
            hash ^= u64::from(b);
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
    }
    format!("{hash:016x}")
}

/// Writes `dist/sw.js` (at the site's root, so that it serves the whole site) from
/// `web/sw.js`, with the version of this build's files: a new build is a new cache.
fn write_service_worker(root: &Path, dist: &Path) -> Result<(), String> {
    let mut files = Vec::new();
    for name in OFFLINE_FILES {
        let path = dist.join(if name == "./" { "index.html" } else { name });
        let bytes = std::fs::read(&path)
            .map_err(|e| format!("cannot read {} for the service worker: {e}", path.display()))?;
        files.push((name, bytes));
    }
    let template = read_text(&root.join("web/sw.js"))?;
    let list = OFFLINE_FILES.map(|f| format!("\"{f}\"")).join(", ");
    let worker = splice(
        &template,
        "const VERSION = \"unbuilt\";",
        &format!("const VERSION = \"{}\";", version_of(&files)),
    )
    .and_then(|w| splice(&w, "const FILES = [];", &format!("const FILES = [{list}];")))
    .map_err(|_| {
        "web/sw.js no longer declares `const VERSION = \"unbuilt\";` and `const FILES = [];`"
            .to_owned()
    })?;
    // The template itself is not served: a second worker would be a second cache.
    let _ = std::fs::remove_file(dist.join("web/sw.js"));
    let out = dist.join("sw.js");
    std::fs::write(&out, worker).map_err(|e| format!("cannot write {}: {e}", out.display()))
}

/// Writes one HTML file holding the page, its style, its scripts and its wasm: it works
/// opened from `file://`, for classrooms without network and decks shipped as files.
fn write_offline_page(root: &Path, dist: &Path) -> Result<(), String> {
    let index = read_text(&root.join("index.html"))?;
    let style = read_text(&root.join("web/style.css"))?;
    let loader = read_text(&root.join("web/loader.js"))?;
    let strings = read_text(&root.join("web/strings.js"))?;
    let bindings = read_text(&dist.join("pkg/qp_web.js"))?;
    let icon = read_text(&root.join("web/favicon.svg"))?;
    let wasm = std::fs::read(dist.join("pkg/qp_web_bg.wasm"))
        .map_err(|e| format!("cannot read the wasm: {e}"))?;
    for (name, text) in [
        ("loader.js", &loader),
        ("strings.js", &strings),
        ("qp_web.js", &bindings),
    ] {
        if text.contains("</script") {
            return Err(format!("{name} contains </script and cannot be inlined"));
        }
    }
    // An inline module has no URL to import `./strings.js` from: its text takes the
    // import's place, a plain `const` in the loader's own scope.
    let strings =
        splice(&strings, "export const loaderText", "const loaderText").map_err(|_| {
            "web/strings.js no longer exports `const loaderText`: update write_offline_page"
                .to_owned()
        })?;
    let loader = splice(&loader, "import { loaderText } from \"./strings.js\";\n", &strings)
        .map_err(|_| "web/loader.js no longer imports loaderText from \"./strings.js\": update write_offline_page".to_owned())?;
    let mut page = splice(
        &index,
        "<link rel=\"stylesheet\" href=\"web/style.css\">",
        &format!("<style>\n{style}</style>"),
    )?;
    // A file has no home screen to be added to, and no manifest to fetch.
    page = splice(
        &page,
        "  <link rel=\"manifest\" href=\"web/manifest.webmanifest\">\n  <link rel=\"apple-touch-icon\" href=\"web/icon-192.png\">\n",
        "",
    )?;
    page = splice(
        &page,
        "href=\"web/favicon.svg\"",
        &format!(
            "href=\"data:image/svg+xml;base64,{}\"",
            base64(icon.as_bytes())
        ),
    )?;
    // Gzipped, then base64: the browser's DecompressionStream unpacks them (the file is
    // less than half the size of the raw wasm in base64).
    page = splice(
        &page,
        "<script type=\"module\" src=\"web/loader.js\"></script>",
        &format!(
            "<script id=\"qp-inline-bindings\" type=\"application/gzip\">{}</script>\n  \
             <script id=\"qp-inline-wasm\" type=\"application/gzip\">{}</script>\n  \
             <script type=\"module\">\n{loader}</script>",
            base64(&gzip(bindings.as_bytes())?),
            base64(&gzip(&wasm)?)
        ),
    )?;
    let out = dist.join(OFFLINE_FILE);
    std::fs::write(&out, page).map_err(|e| format!("cannot write {}: {e}", out.display()))
}

fn copy_file(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::copy(from, to)
        .map(|_| ())
        .map_err(|e| format!("cannot copy {} to {}: {e}", from.display(), to.display()))
}

fn copy_dir(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::create_dir_all(to).map_err(|e| format!("cannot create {}: {e}", to.display()))?;
    let entries =
        std::fs::read_dir(from).map_err(|e| format!("cannot read {}: {e}", from.display()))?;
    for entry in entries {
        let entry = entry.map_err(|e| e.to_string())?;
        let path = entry.path();
        if path.is_dir() {
            copy_dir(&path, &to.join(entry.file_name()))?;
        } else {
            copy_file(&path, &to.join(entry.file_name()))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{base64, version_of};

    #[test]
    fn a_changed_file_is_a_new_version() {
        let a = version_of(&[("./", b"page".to_vec()), ("x.js", b"1".to_vec())]);
        let b = version_of(&[("./", b"page".to_vec()), ("x.js", b"2".to_vec())]);
        let moved = version_of(&[("./", b"pagex".to_vec()), (".js", b"1".to_vec())]);
        assert_ne!(a, b);
        assert_ne!(a, moved);
        assert_eq!(
            a,
            version_of(&[("./", b"page".to_vec()), ("x.js", b"1".to_vec())])
        );
    }

    #[test]
    fn base64_matches_rfc_4648() {
        for (input, output) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(input.as_bytes()), output);
        }
    }
}
