//! Share links: decode(encode(s)) == s for random states of every lesson, and bad links are harmless.
//!
//! The garbage test runs `QP_LINK_CASES` cases (20 000 by default); the documented long run is
//! `cargo xtask fuzz-links`, which runs 1 000 000 in release mode.

use qp_app::i18n::Lang;
use qp_app::link::{Collector, EmbedOptions, Note, Randomizer};
use qp_app::{GpuInfo, PlaygroundApp};

fn app() -> PlaygroundApp {
    PlaygroundApp::new(Lang::En, GpuInfo::default())
}

/// Every field of the current lesson, as link text (the state a link can carry).
fn state(app: &mut PlaygroundApp) -> Vec<(&'static str, String)> {
    let mut c = Collector::default();
    app.visit_current(&mut c);
    c.fields
}

#[test]
fn decode_of_encode_is_the_same_state_for_random_states_of_every_lesson() {
    let ids = app().lesson_ids();
    for (n, id) in ids.iter().enumerate() {
        for seed in 0..300 {
            let mut a = app();
            assert!(a.select_lesson(id));
            a.visit_current(&mut Randomizer::new(seed * 31 + n as u64));
            // The embed options too, every combination in turn.
            let bits = seed + n as u64;
            a.set_embed_options(EmbedOptions {
                full_link: bits & 1 == 0,
                fullscreen: bits & 2 == 0,
                locked: bits & 4 != 0,
                strip: bits & 8 != 0,
                values: bits & 16 != 0,
            });
            let link = a.link();
            let mut b = app();
            let notes = b.apply_link(&link).to_vec();
            assert!(notes.is_empty(), "{id} seed {seed}: {link} → {notes:?}");
            assert_eq!(b.current_lesson(), *id);
            assert_eq!(state(&mut b), state(&mut a), "{id} seed {seed}: {link}");
            assert_eq!(b.embed_options(), a.embed_options(), "{link}");
            assert_eq!(b.link(), link);
        }
    }
}

#[test]
fn typical_links_are_short_and_readable() {
    let mut a = app();
    assert_eq!(a.link(), "v=1&l=rotate&lang=en");
    a.select_lesson("compose");
    a.apply_link("v=1&l=compose&r=1,0,0,90;0,0,1,90&t=1.5&c=0.9,0.3,6");
    let link = a.link();
    assert_eq!(
        link,
        "v=1&l=compose&lang=en&r=1,0,0,90;0,0,1,90&t=1.5&c=0.9,0.3,6"
    );
    assert!(link.len() < 200);
    // A teacher's interpolation: both ends, t, the camera turned, one method hidden.
    let mut b = app();
    assert!(
        b.apply_link("v=1&l=interpolate&a=1,0,0,-60&b=0.3,1,0.6,140&m=11101&t=0.35&c=1.2,0.5,6")
            .is_empty()
    );
    b.set_playing(true);
    let link = b.link();
    assert!(link.len() < 200, "{link}");
}

#[test]
fn a_link_sets_the_language_and_the_lesson() {
    let mut a = app();
    assert!(a.apply_link("#v=1&l=interpolate&lang=fr&t=0.5").is_empty());
    assert_eq!(a.lang(), Lang::Fr);
    assert_eq!(a.current_lesson(), "interpolate");
}

#[test]
fn each_kind_of_bad_link_gets_its_note_and_keeps_defaults() {
    let cases: [(&str, Note); 9] = [
        ("v=1&l=rotate&a=NaN", Note::Unreadable("a".into())),
        ("v=1&l=rotate&a=inf", Note::Unreadable("a".into())),
        ("v=1&l=rotate&a=9000", Note::OutOfRange("a".into())),
        ("v=1&l=rotate&a=forty", Note::Unreadable("a".into())),
        ("v=1&l=rotate&zzz=1", Note::UnknownKey("zzz".into())),
        ("v=2&l=rotate", Note::FutureVersion("2".into())),
        ("v=x&l=rotate", Note::BadVersion("x".into())),
        ("v=1&l=nope", Note::UnknownLesson("nope".into())),
        (
            "v=1&l=compose&r=q2,0,0,0;0,1,0,90",
            Note::Normalised("r".into()),
        ),
    ];
    for (link, note) in cases {
        let mut a = app();
        let notes = a.apply_link(link).to_vec();
        assert!(notes.contains(&note), "{link}: {notes:?}");
        // Whatever was refused, what is left can be linked again without a note.
        let again = a.link();
        assert!(app().apply_link(&again).is_empty(), "{link} → {again}");
    }
    let mut a = app();
    let huge = format!("v=1&l=compose&{}", "x".repeat(1 << 20));
    let notes = a.apply_link(&huge).to_vec();
    assert!(matches!(notes[..], [Note::TooLong { .. }]), "{notes:?}");
    assert_eq!(a.link(), "v=1&l=rotate&lang=en");
    // A truncated link keeps what it still says.
    let mut a = app();
    let _ = a.apply_link("v=1&l=compose&r=1,0,0,90;0,0,1,9");
    let notes = a.apply_link("v=1&l=compose&r=1,0,0,90;0,0").to_vec();
    assert_eq!(notes, vec![Note::Unreadable("r".into())]);
    assert_eq!(a.link(), "v=1&l=compose&lang=en");
}

/// Mutations of valid links: truncation, byte flips, NaN and huge numbers, repeated keys, random bytes.
fn garble(link: &str, r: &mut Randomizer) -> String {
    let bytes = link.as_bytes();
    let pick = |r: &mut Randomizer, n: usize| (r.next_u64() % (n.max(1) as u64)) as usize;
    let mut out: Vec<u8> = bytes.to_vec();
    for _ in 0..=pick(r, 4) {
        match pick(r, 8) {
            0 => out.truncate(pick(r, out.len() + 1)),
            1 if !out.is_empty() => {
                let i = pick(r, out.len());
                out[i] = (r.next_u64() & 0xFF) as u8;
            }
            2 => {
                let i = pick(r, out.len() + 1);
                let junk = [
                    "NaN", "inf", "-inf", "1e39", ",", ";", "&", "=", "q", "&a=", "&t=-1",
                    "\u{e9}", "%00",
                ];
                let j = junk[pick(r, junk.len())];
                out.splice(i..i, j.bytes());
            }
            3 => {
                let copy = out.clone();
                out.push(b'&');
                out.extend_from_slice(&copy);
            }
            4 => {
                out = (0..pick(r, 64))
                    .map(|_| (r.next_u64() % 96 + 32) as u8)
                    .collect();
            }
            5 => {
                let keys = [
                    "v", "l", "lang", "t", "p", "sp", "c", "n", "a", "r", "k", "m", "q", "cell",
                    "seed", "step", "th",
                ];
                let k = keys[pick(r, keys.len())];
                let v = format!("{}", f64::from_bits(r.next_u64()));
                out.extend_from_slice(format!("&{k}={v}").as_bytes());
            }
            6 => {
                let ids = [
                    "rotate",
                    "compose",
                    "interpolate",
                    "complex",
                    "algebra",
                    "cost",
                    "stability",
                    "x",
                ];
                out.extend_from_slice(format!("&l={}", ids[pick(r, ids.len())]).as_bytes());
            }
            _ => {
                let i = pick(r, out.len() + 1);
                out.splice(i..i, std::iter::repeat_n(b'9', pick(r, 50)));
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[test]
fn garbled_links_never_panic_and_leave_a_valid_state() {
    let cases: u64 = std::env::var("QP_LINK_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20_000);
    let ids = app().lesson_ids();
    let mut r = Randomizer::new(0xC0FFEE);
    // Valid links of every lesson are the seeds of the mutations.
    let seeds: Vec<String> = ids
        .iter()
        .enumerate()
        .map(|(i, id)| {
            let mut a = app();
            a.select_lesson(id);
            a.visit_current(&mut Randomizer::new(i as u64));
            a.set_embed_options(EmbedOptions {
                locked: i % 2 == 0,
                strip: true,
                ..EmbedOptions::default()
            });
            a.link()
        })
        .collect();
    let mut a = app();
    for case in 0..cases {
        let link = garble(&seeds[(case % seeds.len() as u64) as usize], &mut r);
        let _ = a.apply_link(&link);
        for (key, value) in state(&mut a) {
            for part in value.split([',', ';']) {
                if let Ok(v) = part.parse::<f32>() {
                    assert!(v.is_finite(), "{key}={value} from {link:?}");
                }
            }
        }
        // The state left behind is itself a clean link.
        let again = a.link();
        assert!(app().apply_link(&again).is_empty(), "{link:?} → {again}");
    }
}

#[test]
fn reset_returns_to_the_opened_link_and_the_defaults_stay_reachable() {
    use qp_app::command::Command;
    let opened = "v=1&l=compose&lang=fr&r=0,0,1,90;1,0,0,45&t=1.5";
    for embed in [true, false] {
        let mut a = app();
        a.set_embed(embed);
        assert!(a.apply_link(opened).is_empty());
        a.command(Command::Seek(0.25));
        a.command(Command::Step(1));
        assert_ne!(a.link(), opened);
        assert!(a.resets_to_link());
        a.command(Command::Reset);
        assert_eq!(a.link(), opened, "embed {embed}");
        // The full page's "Lesson defaults": the lesson's own start, not the slide's.
        a.reset_to_defaults();
        assert_eq!(a.link(), "v=1&l=compose&lang=fr");
        // A lesson no link opened resets to its defaults.
        assert!(a.select_lesson("interpolate"));
        assert!(!a.resets_to_link());
        a.command(Command::Seek(0.5));
        a.command(Command::Reset);
        assert_eq!(a.link(), "v=1&l=interpolate&lang=fr");
        // Back on the opened lesson, R finds the link again.
        assert!(a.select_lesson("compose"));
        a.command(Command::Reset);
        assert_eq!(a.link(), opened);
    }
    // A bad link's notice is not raised again by Reset once the reader closed it.
    let mut b = app();
    assert_eq!(b.apply_link("v=1&l=compose&r=1,0,0,abc;0,1,0,90").len(), 1);
    b.close_link_notes();
    b.command(Command::Reset);
    assert!(b.link_notes().is_empty());
}

#[test]
fn large_text_is_part_of_the_link() {
    let mut a = app();
    assert!(a.apply_link("v=1&l=rotate&big=1").is_empty());
    assert_eq!(a.link(), "v=1&l=rotate&lang=en&big=1");
    assert!(a.apply_link("v=1&l=rotate").is_empty());
    assert_eq!(a.link(), "v=1&l=rotate&lang=en");
    // A value that is not 0 or 1 is refused with a note and changes nothing.
    assert!(a.apply_link("v=1&l=rotate&big=1").is_empty());
    let notes = a.apply_link("v=1&l=rotate&big=yes").to_vec();
    assert_eq!(notes, [Note::Unreadable("big".to_owned())]);
    assert_eq!(a.link(), "v=1&l=rotate&lang=en&big=1");
}
