//! Renders a share link headless on lavapipe: PNG frames, optionally an animated GIF.
//!
//! `cargo xtask render '<link>' --out dir/ [--size 1280x720] [--frames 1] [--fps 25] [--embed] [--gif]`
//!
//! The frames are what the browser shows for the same link at the same size (the test
//! `render_matches_the_browser` compares them). A link with `?embed`, or `--embed`, renders
//! the view alone, as a slide shows it. Frame files are `frame-0000.png`, … — the naming
//! LaTeX's `animate` package takes (`\animategraphics{25}{frame-}{0000}{0049}`). More than
//! one frame of a paused link plays its animation from the link's instant, and the frames
//! leave out the embed's "open in the full playground" link, which cannot be clicked there.

use std::path::PathBuf;
use std::process::ExitCode;

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame};

struct Options {
    link: String,
    out: PathBuf,
    size: (u32, u32),
    frames: u32,
    fps: u32,
    embed: bool,
    gif: bool,
}

const USAGE: &str = "usage: render-link '<share link or fragment>' --out DIR [--size WxH] [--frames N] [--fps N] [--embed] [--gif]";

fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        link: String::new(),
        out: PathBuf::new(),
        size: (1280, 720),
        frames: 1,
        fps: 25,
        embed: false,
        gif: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| it.next().cloned().ok_or(format!("{name} needs a value"));
        match a.as_str() {
            "--out" => o.out = PathBuf::from(value("--out")?),
            "--size" => {
                let v = value("--size")?;
                let (w, h) = v
                    .split_once('x')
                    .ok_or(format!("--size {v}: expected WxH"))?;
                let parse = |s: &str| s.parse::<u32>().ok().filter(|n| (16..=4096).contains(n));
                o.size = parse(w)
                    .zip(parse(h))
                    .ok_or(format!("--size {v}: each side from 16 to 4096"))?;
            }
            "--frames" => {
                o.frames = value("--frames")?
                    .parse()
                    .ok()
                    .filter(|n| (1..=10_000).contains(n))
                    .ok_or("--frames: a number from 1 to 10000")?;
            }
            "--fps" => {
                o.fps = value("--fps")?
                    .parse()
                    .ok()
                    .filter(|n| (1..=120).contains(n))
                    .ok_or("--fps: a number from 1 to 120")?;
            }
            "--embed" => o.embed = true,
            "--gif" => o.gif = true,
            s if s.starts_with("--") => return Err(format!("unknown option {s}\n{USAGE}")),
            s if o.link.is_empty() => s.clone_into(&mut o.link),
            s => return Err(format!("unexpected argument {s}\n{USAGE}")),
        }
    }
    if o.out.as_os_str().is_empty() {
        return Err(format!("--out is required\n{USAGE}"));
    }
    // A full URL: `?embed` in its query selects embed mode; the state is the fragment.
    let (before, fragment) = o.link.split_once('#').unwrap_or(("", o.link.as_str()));
    o.embed |= before.split(['?', '&']).any(|kv| kv == "embed");
    o.link = fragment.to_owned();
    Ok(o)
}

fn render(o: &Options) -> Result<(), String> {
    let frames = qp_render_link::render_link(&o.link, o.size, o.embed, o.frames, o.fps, true)?;
    std::fs::create_dir_all(&o.out)
        .map_err(|e| format!("cannot create {}: {e}", o.out.display()))?;
    for (i, (image, notes)) in frames.iter().enumerate() {
        if i == 0 {
            for note in notes {
                eprintln!("render-link: {note}");
            }
        }
        let path = o.out.join(format!("frame-{i:04}.png"));
        image
            .save(&path)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    eprintln!("{} frame(s) written to {}", frames.len(), o.out.display());
    if o.gif {
        let path = o.out.join("animation.gif");
        let file = std::fs::File::create(&path)
            .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
        let mut gif = GifEncoder::new_with_speed(file, 10);
        gif.set_repeat(Repeat::Infinite)
            .map_err(|e| e.to_string())?;
        let delay = Delay::from_numer_denom_ms(1000, o.fps);
        for (image, _) in frames {
            gif.encode_frame(Frame::from_parts(image, 0, 0, delay))
                .map_err(|e| format!("GIF: {e}"))?;
        }
        eprintln!("animated GIF written to {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match parse(&args).and_then(|o| render(&o)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("render-link: {e}");
            ExitCode::FAILURE
        }
    }
}
