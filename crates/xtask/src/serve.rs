//! A small static file server for `dist/` on loopback (std only, one thread per connection).

use std::io::{BufRead as _, BufReader, Write as _};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};

use crate::{setup, web};

/// `serve [--port N]`: build the release page and serve it until interrupted.
pub fn run(args: &[String]) -> Result<(), String> {
    let mut port = 8080_u16;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--port" => {
                port = it
                    .next()
                    .and_then(|p| p.parse().ok())
                    .ok_or("--port needs a number, e.g. --port 8081")?;
            }
            other => return Err(format!("unknown option {other} (serve takes --port N)")),
        }
    }
    setup::ensure_web_tools()?;
    let dist = web::build_dist()?;
    let listener = TcpListener::bind(("127.0.0.1", port))
        .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e} (try --port)"))?;
    println!("Serving Quaternion Playground on http://127.0.0.1:{port}/  (Ctrl+C to stop)");
    accept_loop(&listener, &dist);
    Ok(())
}

/// A server running on a background thread; the port is chosen by the OS when asked for 0.
pub struct Server {
    /// The port it listens on.
    pub port: u16,
}

/// Starts serving `dir` in the background on `port` (0: any free port).
pub fn spawn(dir: &Path, port: u16) -> Result<Server, String> {
    let listener =
        TcpListener::bind(("127.0.0.1", port)).map_err(|e| format!("cannot listen: {e}"))?;
    let port = listener.local_addr().map_err(|e| e.to_string())?.port();
    let dir = dir.to_path_buf();
    std::thread::spawn(move || accept_loop(&listener, &dir));
    Ok(Server { port })
}

fn accept_loop(listener: &TcpListener, dir: &Path) {
    for stream in listener.incoming().flatten() {
        let dir = dir.to_path_buf();
        std::thread::spawn(move || {
            // A client that hangs up mid-request is not our problem.
            let _ = handle(&stream, &dir);
        });
    }
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("json") => "application/json",
        Some("webmanifest") => "application/manifest+json",
        _ => "application/octet-stream",
    }
}

/// The Content-Security-Policy every page of the site works under.
pub const CSP: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

fn resolve(dir: &Path, target: &str) -> Option<PathBuf> {
    let path = target.split(['?', '#']).next().unwrap_or("/");
    let mut out = dir.to_path_buf();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            // Never serve outside dist/.
            ".." => return None,
            p => out.push(p),
        }
    }
    if out.is_dir() {
        out.push("index.html");
    }
    out.is_file().then_some(out)
}

fn handle(stream: &TcpStream, dir: &Path) -> std::io::Result<()> {
    let mut reader = BufReader::new(stream.try_clone()?);
    loop {
        let mut request_line = String::new();
        if reader.read_line(&mut request_line)? == 0 {
            return Ok(());
        }
        let mut keep_alive = true;
        loop {
            let mut header = String::new();
            if reader.read_line(&mut header)? == 0 {
                return Ok(());
            }
            let h = header.trim();
            if h.is_empty() {
                break;
            }
            if h.eq_ignore_ascii_case("connection: close") {
                keep_alive = false;
            }
        }
        let mut parts = request_line.split_whitespace();
        let method = parts.next().unwrap_or("");
        let target = parts.next().unwrap_or("/");
        let mut out = stream;
        let found = if matches!(method, "GET" | "HEAD") {
            resolve(dir, target)
        } else {
            None
        };
        if let Some(path) = found {
            let body = std::fs::read(&path)?;
            // The page is served under the strict policy a course site may impose on it; the
            // offline file inlines its scripts and is meant for file://, where no header applies.
            let offline = path.file_name() == Some(std::ffi::OsStr::new(web::OFFLINE_FILE));
            write!(
                out,
                // Any origin may load the files, as from a static host: a frame sandboxed without
                // `allow-same-origin` has an opaque origin, and its module and wasm fetches are CORS.
                "HTTP/1.1 200 OK\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-cache\r\nAccess-Control-Allow-Origin: *\r\n{}\r\n",
                content_type(&path),
                body.len(),
                if offline {
                    String::new()
                } else {
                    format!("Content-Security-Policy: {CSP}\r\n")
                }
            )?;
            if method == "GET" {
                out.write_all(&body)?;
            }
        } else {
            let body = b"not found";
            write!(
                out,
                "HTTP/1.1 404 Not Found\r\nContent-Type: text/plain\r\nContent-Length: {}\r\n\r\n",
                body.len()
            )?;
            out.write_all(body)?;
        }
        out.flush()?;
        if !keep_alive {
            return Ok(());
        }
    }
}
