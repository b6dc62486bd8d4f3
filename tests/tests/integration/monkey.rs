//! A monkey in every lesson: random clicks, drags, scrolls, typing into every text field,
//! keys, lesson and language switches and window resizes, from a fixed seed, on lavapipe.
//!
//! After every event: no panic, no `NaN` or `inf` in any text the AccessKit tree exposes or
//! in the link, and the link written by the page reopens, without a note, as the same link.
//! Every [`PICTURE_EVERY`] events the state reopened from its link must draw the same 3D view,
//! pixel for pixel, and show the same numbers in every field and slider. A failure is shrunk
//! to the shortest sequence of events that still fails.
//!
//! `cargo xtask test` runs [`EVENTS_PER_LESSON`] events per lesson; `cargo xtask monkey
//! --events N` runs N per lesson (`QP_MONKEY_EVENTS`) and `QP_MONKEY_SEED` changes the seed.

use std::fmt::Write as _;
use std::time::Instant;

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _, by};
use qp_app::i18n::Lang;
use qp_app::{GpuInfo, PlaygroundApp};

/// Events per lesson in the bounded run of `cargo xtask test`.
const EVENTS_PER_LESSON: usize = 300;
/// The picture check's period, in events (each check renders two frames on lavapipe).
const PICTURE_EVERY: usize = 300;
/// How far a pixel's channel may be off: text drawn from a glyph atlas filled in another
/// order is one or two levels off at a few edges.
const COLOUR_SLACK: u8 = 16;
/// How long a failure may be shrunk (each try replays the sequence from a fresh page).
const SHRINK_TIME: std::time::Duration = std::time::Duration::from_mins(2);
/// The seed when `QP_MONKEY_SEED` is not set.
const SEED: u64 = 0x005e_ed0f_aa11;

/// `SplitMix64`: tiny, and the same sequence on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
}

/// Window sizes the monkey resizes to: phone, phone on its side, tablet, desktop, tiny.
const SIZES: [(f32, f32); 5] = [
    (390.0, 844.0),
    (844.0, 390.0),
    (768.0, 1024.0),
    (1280.0, 800.0),
    (320.0, 240.0),
];

const KEYS: [egui::Key; 9] = [
    egui::Key::Space,
    egui::Key::ArrowLeft,
    egui::Key::ArrowRight,
    egui::Key::ArrowUp,
    egui::Key::ArrowDown,
    egui::Key::R,
    egui::Key::Tab,
    egui::Key::Escape,
    egui::Key::Enter,
];

/// What the monkey types: numbers of every size, the edge cases of parsing, words, nothing.
const TEXTS: [&str; 24] = [
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "90",
    "-720",
    "1e308",
    "-1e308",
    "1e-300",
    "1e39",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "∞",
    "",
    " ",
    "abc",
    "1,5",
    "3.14159265358979323846",
    "0x10",
    "--1",
    "1e",
];

/// One thing a user does. Widgets are picked by a fraction of the list found at that moment,
/// so a shortened sequence still replays (on whatever is there then).
#[derive(Clone, Debug)]
enum Event {
    Click(egui::Pos2),
    Drag(egui::Pos2, egui::Pos2),
    Scroll(egui::Pos2, egui::Vec2),
    /// Replaces the text of a field and presses Enter (or not).
    Type {
        field: f32,
        text: String,
        enter: bool,
    },
    /// Clicks a button, checkbox, radio button, link or combo box.
    Widget(f32),
    Key(egui::Key),
    Lesson(usize),
    Language,
    Resize(egui::Vec2),
}

fn random_event(rng: &mut Rng, size: egui::Vec2, lessons: usize) -> Event {
    let pos = |rng: &mut Rng| egui::pos2(rng.unit() * size.x, rng.unit() * size.y);
    match rng.below(100) {
        0..=14 => Event::Click(pos(rng)),
        15..=29 => Event::Drag(pos(rng), pos(rng)),
        30..=34 => Event::Scroll(pos(rng), egui::vec2(0.0, (rng.unit() - 0.5) * 400.0)),
        35..=59 => {
            // Mostly one of the list, sometimes a random number or a long string.
            let text = match rng.below(6) {
                0 => format!(
                    "{}",
                    (rng.unit() - 0.5) * 10f32.powi(i32::from(rng.below(12) as u8))
                ),
                1 => "9".repeat(1 + rng.below(400)),
                _ => rng.pick(&TEXTS).to_owned(),
            };
            Event::Type {
                field: rng.unit(),
                text,
                enter: rng.below(4) != 0,
            }
        }
        60..=79 => Event::Widget(rng.unit()),
        80..=91 => Event::Key(rng.pick(&KEYS)),
        92..=94 => Event::Lesson(rng.below(lessons)),
        95..=96 => Event::Language,
        _ => {
            let (w, h) = rng.pick(&SIZES);
            Event::Resize(egui::vec2(w, h))
        }
    }
}

fn is_clickable(role: egui::Role) -> bool {
    matches!(
        role,
        egui::Role::Button
            | egui::Role::CheckBox
            | egui::Role::RadioButton
            | egui::Role::Link
            | egui::Role::ComboBox
            | egui::Role::Tab
    )
}

fn is_field(role: egui::Role) -> bool {
    matches!(role, egui::Role::TextInput | egui::Role::SpinButton)
}

struct Monkey {
    h: Harness<'static, PlaygroundApp>,
    size: egui::Vec2,
    lessons: Vec<&'static str>,
    pictures_compared: usize,
}

impl Monkey {
    fn new(lesson: &str) -> Self {
        let render_state = qp_tests::lavapipe_render_state();
        let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
        let lessons = app.lesson_ids();
        assert!(app.select_lesson(lesson), "{lesson}");
        let size = egui::vec2(1000.0, 700.0);
        let mut h = qp_tests::app_harness(app, (size.x, size.y), render_state);
        h.run_steps(2);
        Self {
            h,
            size,
            lessons,
            pictures_compared: 0,
        }
    }

    fn pick_node(&self, fraction: f32, wanted: fn(egui::Role) -> bool) -> Option<egui::Rect> {
        let rects: Vec<egui::Rect> = self
            .h
            .query_all(by())
            .filter(|n| wanted(n.accesskit_node().role()))
            .map(|n| n.rect())
            .filter(|r| {
                r.is_positive()
                    && r.intersects(egui::Rect::from_min_size(egui::Pos2::ZERO, self.size))
            })
            .collect();
        let i = ((fraction * rects.len() as f32) as usize).min(rects.len().checked_sub(1)?);
        Some(rects[i])
    }

    fn click_at(&self, pos: egui::Pos2) {
        self.h.hover_at(pos);
        for pressed in [true, false] {
            self.h.event(egui::Event::PointerButton {
                pos,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: egui::Modifiers::default(),
            });
        }
    }

    fn apply(&mut self, event: &Event) {
        match event {
            Event::Click(pos) => self.click_at(*pos),
            Event::Drag(from, to) => qp_tests::drag(&mut self.h, *from, *to),
            Event::Scroll(pos, delta) => {
                self.h.hover_at(*pos);
                self.h.event(egui::Event::MouseWheel {
                    unit: egui::MouseWheelUnit::Point,
                    delta: *delta,
                    modifiers: egui::Modifiers::default(),
                    phase: egui::TouchPhase::Move,
                    source: egui::MouseWheelSource::Wheel,
                });
            }
            Event::Type { field, text, enter } => {
                if let Some(rect) = self.pick_node(*field, is_field) {
                    self.click_at(rect.center());
                    self.h.run_steps(1);
                    self.h
                        .key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
                    self.h.run_steps(1);
                    self.h.event(egui::Event::Text(text.clone()));
                    if *enter {
                        self.h.run_steps(1);
                        self.h.key_press(egui::Key::Enter);
                    }
                }
            }
            Event::Widget(fraction) => {
                if let Some(rect) = self.pick_node(*fraction, is_clickable) {
                    self.click_at(rect.center());
                }
            }
            Event::Key(key) => self.h.key_press(*key),
            Event::Lesson(i) => {
                let id = self.lessons[*i % self.lessons.len()];
                self.h.state_mut().select_lesson(id);
            }
            Event::Language => {
                let other = match self.h.state().lang() {
                    Lang::En => Lang::Fr,
                    Lang::Fr => Lang::En,
                };
                self.h.state_mut().set_lang(other);
            }
            Event::Resize(size) => {
                self.size = *size;
                self.h.set_size(*size);
            }
        }
        self.h.run_steps(2);
    }

    /// The checks made after every event.
    fn check(&mut self) -> Result<(), String> {
        for n in self.h.query_all(by()) {
            let node = n.accesskit_node();
            let role = node.role();
            // A field shows what was typed into it (the monkey types "NaN"); what the page
            // writes is in labels, and in the field once it is left.
            let typed = is_field(role) || role == egui::Role::TextRun;
            let texts = [node.label(), if typed { None } else { node.value() }];
            for text in texts.into_iter().flatten() {
                if shows_nan_or_infinity(&text) {
                    return Err(format!("{role:?} shows {text:?}"));
                }
            }
        }
        let app = self.h.state_mut();
        let link = app.link();
        if shows_nan_or_infinity(&link) {
            return Err(format!("the link holds a NaN or an infinity: {link}"));
        }
        let mut reopened = PlaygroundApp::new(Lang::En, GpuInfo::default());
        let notes = reopened.apply_link(&link);
        if !notes.is_empty() {
            return Err(format!("the page's own link gets notes {notes:?}: {link}"));
        }
        let again = reopened.link();
        if again != link {
            return Err(format!(
                "the link reopens as another state:\n  {link}\n  {again}"
            ));
        }
        Ok(())
    }

    /// The 3D view of the state reopened from the link is the same as the monkey's, pixel for
    /// pixel, and its fields show the same numbers.
    fn check_picture(&mut self) -> Result<(), String> {
        let was_playing = self.h.state().is_playing();
        self.h.state_mut().set_playing(false);
        // The page as it opens (no folded panel and its button over the picture): the
        // reader's arrangement is not the link's, and the monkey's is put back afterwards.
        let arranged = self.h.state().view_settings();
        let view = PlaygroundApp::new(Lang::En, GpuInfo::default()).view_settings();
        self.h.state_mut().set_view_settings(view);
        // No menu, no hover, no selection, no blinking cursor, no half-finished fade: the
        // picture of the state alone.
        egui::Popup::close_all(&self.h.ctx);
        self.h.ctx.memory_mut(|m| {
            if let Some(id) = m.focused() {
                m.surrender_focus(id);
            }
        });
        self.h
            .ctx
            .with_plugin(|l: &mut egui::text_selection::LabelSelectionState| l.clear_selection());
        self.h.event(egui::Event::PointerGone);
        self.h.run_steps(12);
        let link = self.h.state_mut().link();
        let ours = self.h.render().map_err(|e| format!("render: {e}"))?;
        let (_, central) = self.h.state().regions();
        let memory = self.h.ctx.memory(Clone::clone);

        // kittest wants a render state no harness has used.
        let render_state = qp_tests::lavapipe_render_state();
        let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
        app.apply_link(&link);
        app.set_view_settings(view);
        let mut other = qp_tests::app_harness(app, (self.size.x, self.size.y), render_state);
        // The same scroll positions, open menus and focus: only the lesson's state is the link's.
        other.ctx.memory_mut(|m| *m = memory);
        other.run_steps(12);
        // The fields show the state the picture is drawn from: a value refused or clamped in
        // one of them must not stay there while the link (and the picture) holds another.
        let (our_fields, their_fields) = (field_values(&self.h), field_values(&other));
        for (id, (what, ours)) in &our_fields {
            if let Some((_, theirs)) = their_fields.get(id)
                && !theirs.same_as(ours)
            {
                return Err(format!(
                    "{what} shows {ours}, and {theirs} once reopened from {link}"
                ));
            }
        }
        let theirs = other.render().map_err(|e| format!("render: {e}"))?;
        let (_, their_central) = other.state().regions();
        self.h.state_mut().set_playing(was_playing);
        self.h.state_mut().set_view_settings(arranged);
        if central != their_central {
            return Err(format!(
                "the picture is at {central:?}, reopened at {their_central:?}: {link}"
            ));
        }
        let ppp = ours.width() as f32 / self.size.x;
        let px = |v: f32, max: u32| ((v * ppp).round().max(0.0) as u32).min(max);
        let (x0, x1) = (
            px(central.min.x, ours.width()),
            px(central.max.x, ours.width()),
        );
        let (y0, y1) = (
            px(central.min.y, ours.height()),
            px(central.max.y, ours.height()),
        );
        let mut differ = 0;
        for y in y0..y1 {
            for x in x0..x1 {
                let (a, b) = (ours.get_pixel(x, y).0, theirs.get_pixel(x, y).0);
                if a.iter().zip(b).any(|(a, b)| a.abs_diff(b) > COLOUR_SLACK) {
                    differ += 1;
                }
            }
        }
        self.pictures_compared += 1;
        // As many stray pixels as a snapshot allows: the converter lesson computes in f64 and
        // its link carries f32, which can move an antialiased edge by a pixel.
        if differ > qp_tests::MAX_FAILED_PIXELS {
            if let Ok(dir) = std::env::var("QP_MONKEY_SHOTS") {
                let _ = ours.save(format!("{dir}/ours.png"));
                let _ = theirs.save(format!("{dir}/theirs.png"));
            }
            return Err(format!(
                "{differ} pixels of the picture differ once reopened from {link}"
            ));
        }
        Ok(())
    }
}

/// What a number field or slider shows: its text and its number.
#[derive(Debug)]
struct Shown(Option<String>, Option<f64>);

impl Shown {
    /// The same text and the same number (−0 is 0: both write "0").
    fn same_as(&self, other: &Self) -> bool {
        self.0 == other.0 && self.1 == other.1
    }
}

impl std::fmt::Display for Shown {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{:?} ({:?})",
            self.0.as_deref().unwrap_or_default(),
            self.1
        )
    }
}

/// What each number field and slider shows, by AccessKit id, with its role and label.
fn field_values(
    h: &Harness<'static, PlaygroundApp>,
) -> std::collections::BTreeMap<String, (String, Shown)> {
    h.query_all(by())
        .filter_map(|n| {
            let node = n.accesskit_node();
            let role = node.role();
            (is_field(role) || role == egui::Role::Slider).then(|| {
                let what = format!("{role:?} {:?}", node.label().unwrap_or_default());
                let shown = Shown(node.value(), node.numeric_value());
                (format!("{:?}", node.id()), (what, shown))
            })
        })
        .collect()
}

/// Whether a text writes a float that is not a number or is infinite, as Rust prints them.
fn shows_nan_or_infinity(text: &str) -> bool {
    text.split(|c: char| !c.is_alphanumeric())
        .any(|word| matches!(word, "NaN" | "inf"))
}

/// The index of the first event after which a check fails, with what failed.
struct Failure {
    at: usize,
    what: String,
}

fn run(lesson: &str, events: &[Event], picture_every: usize) -> Result<usize, Failure> {
    let _quiet = QuietPanics::new();
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let mut monkey = Monkey::new(lesson);
        for (i, event) in events.iter().enumerate() {
            let step = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                monkey.apply(event);
                monkey.check()?;
                if (i + 1) % picture_every == 0 || i + 1 == events.len() {
                    monkey.check_picture()?;
                }
                Ok::<(), String>(())
            }));
            match step {
                Ok(Ok(())) => {}
                Ok(Err(what)) => return Err(Failure { at: i, what }),
                Err(panic) => {
                    return Err(Failure {
                        at: i,
                        what: format!("panic: {}", panic_text(&panic)),
                    });
                }
            }
        }
        Ok(monkey.pictures_compared)
    }));
    outcome.unwrap_or_else(|panic| {
        Err(Failure {
            at: 0,
            what: format!("panic while starting: {}", panic_text(&panic)),
        })
    })
}

/// Silences the panic messages of this thread while it lives (the failure report carries
/// them, and a shrink replays the panic hundreds of times); other tests' threads still print.
struct QuietPanics;

impl QuietPanics {
    fn new() -> Self {
        let me = std::thread::current().id();
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if std::thread::current().id() != me {
                previous(info);
            }
        }));
        Self
    }
}

impl Drop for QuietPanics {
    fn drop(&mut self) {
        // Back to the default hook, which is what libtest installs.
        drop(std::panic::take_hook());
    }
}

fn panic_text(panic: &Box<dyn std::any::Any + Send>) -> String {
    panic
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
        .unwrap_or_default()
}

/// The shortest sequence found (removing ever smaller chunks) that still fails the same way.
fn shrink(lesson: &str, events: &[Event], failure: &Failure, picture_every: usize) -> Vec<Event> {
    let kind = |what: &str| what.split(':').next().unwrap_or("").to_owned();
    let wanted = kind(&failure.what);
    let fails = |seq: &[Event]| {
        run(lesson, seq, picture_every)
            .err()
            .is_some_and(|f| kind(&f.what) == wanted)
    };
    let mut seq = events[..=failure.at].to_vec();
    let mut chunk = seq.len().div_ceil(2);
    let started = Instant::now();
    while chunk >= 1 && started.elapsed() < SHRINK_TIME {
        let mut start = 0;
        while start < seq.len() && started.elapsed() < SHRINK_TIME {
            let end = (start + chunk).min(seq.len());
            let mut shorter = seq[..start].to_vec();
            shorter.extend_from_slice(&seq[end..]);
            if !shorter.is_empty() && fails(&shorter) {
                seq = shorter;
            } else {
                start = end;
            }
        }
        if chunk == 1 {
            break;
        }
        chunk = chunk.div_ceil(2);
    }
    seq
}

fn env_number(name: &str) -> Option<u64> {
    std::env::var(name).ok().and_then(|v| {
        let v = v.trim();
        v.strip_prefix("0x")
            .map_or_else(|| v.parse().ok(), |hex| u64::from_str_radix(hex, 16).ok())
    })
}

#[test]
fn a_monkey_in_every_lesson_breaks_nothing() {
    let events = env_number("QP_MONKEY_EVENTS").map_or(EVENTS_PER_LESSON, |n| n as usize);
    let seed = env_number("QP_MONKEY_SEED").unwrap_or(SEED);
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let mut report = String::new();
    let mut failures = Vec::new();
    let (mut total, start) = (0, Instant::now());
    let only = std::env::var("QP_MONKEY_LESSON").ok();
    for (k, id) in ids.iter().enumerate() {
        if only.as_deref().is_some_and(|o| o != *id) {
            continue;
        }
        let mut rng = Rng(seed ^ (k as u64).wrapping_mul(0x9e37_79b9));
        let mut sequence = Vec::with_capacity(events);
        let mut size = egui::vec2(1000.0, 700.0);
        for _ in 0..events {
            let event = random_event(&mut rng, size, ids.len());
            if let Event::Resize(s) = event {
                size = s;
            }
            sequence.push(event);
        }
        let t = Instant::now();
        match run(id, &sequence, PICTURE_EVERY) {
            Ok(pictures) => {
                total += events;
                let line = format!(
                    "monkey: {id}: {events} events, {pictures} pictures compared, {:.0} events/s",
                    events as f64 / t.elapsed().as_secs_f64()
                );
                eprintln!("{line}");
                let _ = writeln!(report, "{line}");
            }
            Err(failure) => {
                eprintln!(
                    "monkey: {id}: failed after event {}: {}; shrinking",
                    failure.at + 1,
                    failure.what
                );
                let short = shrink(id, &sequence, &failure, PICTURE_EVERY);
                failures.push(format!(
                    "{id}, seed {seed:#x}: after event {} of {events}: {}\n  shortest sequence ({} events): {short:?}",
                    failure.at + 1,
                    failure.what,
                    short.len()
                ));
            }
        }
    }
    println!(
        "{report}monkey: {total} events in {} lessons, seed {seed:#x}, {} failures, {:.0} events/s",
        ids.len(),
        failures.len(),
        total as f64 / start.elapsed().as_secs_f64()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
