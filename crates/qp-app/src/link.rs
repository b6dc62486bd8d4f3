//! The share-link format: the whole state of the page in the URL fragment.
//!
//! This module is the only place that knows the syntax. A link looks like
//!
//! ```text
//! #v=1&l=compose&r=1,0,0,90;0,0,1,90&t=1.5
//! ```
//!
//! - `v` — the format version ([`VERSION`]); `l` — the lesson id; `lang` — `en` or `fr`;
//!   `big=1` — large text; and how an embed shows the lesson ([`EmbedOptions`]: `full=0`,
//!   `fs=0`, `lock=1`, `strip=1`, `vals=1`); `fast=0|1` — the 3D views' quality; and
//!   `gpu=webgl2|webgpu` — the browser's graphics interface ([`GpuApi`]). These are the
//!   [`Envelope`], the same for every lesson; an absent one means its default, so a link
//!   says the whole presentation.
//! - Every other key belongs to the lesson named by `l`; lessons declare their keys by
//!   visiting their state with a [`Visitor`] (see `Lesson::visit_link`), so one method per
//!   lesson serves writing, reading and the property tests alike.
//! - Only values that differ from the lesson's defaults are written: a link says what the
//!   teacher changed, which keeps typical links short.
//! - Numbers are written with the fewest digits that read back to the same `f32`
//!   (Rust's shortest round-trip formatting), so a link restores the exact state.
//! - Value kinds: a number (`40`, `-0.25`); a list of numbers (`1,0,0`); a flag (`0`/`1`);
//!   a set of flags (`10110`); a whole number (`300`); a list of rotations, each
//!   `x,y,z,degrees` (axis and angle) or `qw,x,y,z` (a quaternion, normalised on reading),
//!   separated by `;`.
//!
//! Reading never fails as a whole: what cannot be read is listed as [`Note`]s and keeps its
//! default, and nothing read is non-finite or out of its declared range.

use std::ops::RangeInclusive;

use qp_core::{AxisAngle, Quat};

use crate::i18n::Lang;

/// The version this build writes; links with a higher version are read as far as possible.
pub const VERSION: u32 = 1;

/// Longer fragments are ignored as a whole (a link is a few hundred bytes; this is a typo or an attack).
pub const MAX_LINK_BYTES: usize = 8 * 1024;

/// The longest list of rotations a link may hold.
pub const MAX_TURNS: usize = 16;

/// A rotation as a link stores it: an axis (not necessarily unit) and an angle in degrees.
pub type Turn = ([f32; 3], f32);

/// Something a link asked for that the page could not do; shown to the user as plain text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Note {
    /// The fragment is longer than [`MAX_LINK_BYTES`] and was ignored.
    TooLong {
        /// Its length in bytes.
        bytes: usize,
    },
    /// The link was made by a newer version of the page.
    FutureVersion(String),
    /// The version field is not a number.
    BadVersion(String),
    /// The lesson id is not one of ours.
    UnknownLesson(String),
    /// A key no lesson uses.
    UnknownKey(String),
    /// A value that is not in the expected form (text, NaN, infinity, wrong count).
    Unreadable(String),
    /// A number outside the range the lesson accepts.
    OutOfRange(String),
    /// A quaternion that was not unit and was normalised.
    Normalised(String),
    /// An axis that is the zero vector, which names no direction.
    ZeroAxis(String),
    /// A key given twice (the last one is used).
    Repeated(String),
}

impl Note {
    /// The note as a sentence in the user's language.
    #[must_use]
    pub fn text(&self, s: &crate::i18n::Strings) -> String {
        match self {
            Self::TooLong { bytes } => format!("{} ({bytes} {}).", s.note_too_long, s.bytes),
            Self::FutureVersion(v) => format!("{} (v={v}).", s.note_future_version),
            Self::BadVersion(v) => format!("{} {v}", s.tag(s.note_bad_version)),
            Self::UnknownLesson(id) => format!("{} {id}", s.tag(s.note_unknown_lesson)),
            Self::UnknownKey(k) => format!("{} {k}", s.tag(s.note_unknown_key)),
            Self::Unreadable(k) => format!("{} {}", s.note_unreadable, s.quote(k)),
            Self::OutOfRange(k) => format!("{} {}", s.note_out_of_range, s.quote(k)),
            Self::Normalised(k) => format!("{} {}", s.note_normalised, s.quote(k)),
            Self::ZeroAxis(k) => format!("{} {}", s.note_zero_axis, s.quote(k)),
            Self::Repeated(k) => format!("{} {k}", s.tag(s.note_repeated)),
        }
    }
}

/// Shortens and cleans text taken from a link before it is shown (it is only ever shown as text).
#[must_use]
pub fn printable(raw: &str) -> String {
    let mut out: String = raw
        .chars()
        .take(24)
        .map(|c| {
            if c.is_ascii_graphic() || c == ' ' {
                c
            } else {
                '?'
            }
        })
        .collect();
    if raw.chars().count() > 24 {
        out.push_str("...");
    }
    out
}

/// One method per kind of value: a lesson calls these on its own fields.
///
/// A reader sets the field when the link holds a valid value (and leaves it alone otherwise);
/// a writer records it; a randomiser (tests) sets a random valid value.
pub trait Visitor {
    /// A number in `range`.
    fn float(&mut self, key: &'static str, value: &mut f32, range: RangeInclusive<f32>);
    /// A fixed-size list of numbers, each in `range`.
    fn floats(&mut self, key: &'static str, values: &mut [f32], range: RangeInclusive<f32>);
    /// A flag.
    fn flag(&mut self, key: &'static str, value: &mut bool);
    /// An axis: three numbers in `range`, not all zero (a reader refuses a zero one, with a
    /// note, and keeps the field as it was).
    fn axis(&mut self, key: &'static str, value: &mut [f32; 3], range: RangeInclusive<f32>);
    /// A fixed-size set of flags.
    fn flags(&mut self, key: &'static str, values: &mut [bool]);
    /// A set of flags that grows at its end as the page gains options (exercise kinds): a
    /// reader takes a shorter set, from an older link, as the first flags and the rest off.
    fn growing_flags(&mut self, key: &'static str, values: &mut [bool]) {
        self.flags(key, values);
    }
    /// A whole number in `range`.
    fn uint(&mut self, key: &'static str, value: &mut u64, range: RangeInclusive<u64>);
    /// A unit quaternion (w, x, y, z); a reader normalises a non-unit one, with a note.
    fn unit_quat(&mut self, key: &'static str, value: &mut [f32; 4]);
    /// The same for a quaternion kept in f64, which the link then carries to the last digit.
    ///
    /// By default through [`Visitor::unit_quat`] (f32), changed only if the f32 value changed.
    fn unit_quat_f64(&mut self, key: &'static str, value: &mut [f64; 4]) {
        #[allow(
            clippy::cast_possible_truncation,
            reason = "the default goes through f32"
        )]
        let before = value.map(|c| c as f32);
        let mut q = before;
        self.unit_quat(key, &mut q);
        if q.map(f32::to_bits) != before.map(f32::to_bits) {
            *value = q.map(f64::from);
        }
    }
    /// A fixed-size list of numbers kept in f64, each in `range`, carried to the last digit.
    ///
    /// By default through [`Visitor::floats`] (f32), changed only if the f32 values changed.
    fn floats_f64(&mut self, key: &'static str, values: &mut [f64], range: RangeInclusive<f64>) {
        #[allow(
            clippy::cast_possible_truncation,
            reason = "the default goes through f32"
        )]
        let (before, range) = (
            values.iter().map(|&v| v as f32).collect::<Vec<f32>>(),
            (*range.start() as f32)..=(*range.end() as f32),
        );
        let mut now = before.clone();
        self.floats(key, &mut now, range);
        if now
            .iter()
            .map(|v| v.to_bits())
            .ne(before.iter().map(|v| v.to_bits()))
        {
            for (v, n) in values.iter_mut().zip(now) {
                *v = f64::from(n);
            }
        }
    }
    /// A list of rotations with a length in `len` and angles (degrees) in `degrees`.
    fn turns(
        &mut self,
        key: &'static str,
        values: &mut Vec<Turn>,
        len: RangeInclusive<usize>,
        degrees: RangeInclusive<f32>,
    );
}

/// `"0110"` as flags; `None` for any other character.
fn parse_bits(text: &str) -> Option<Vec<bool>> {
    text.chars()
        .map(|c| match c {
            '1' => Some(true),
            '0' => Some(false),
            _ => None,
        })
        .collect()
}

fn encode_float(v: f32) -> String {
    // Display is the shortest text that parses back to the same f32. Adding +0 turns −0 into
    // 0: a negative zero means nothing in any lesson and must never come back on screen.
    format!("{}", v + 0.0)
}

fn encode_floats(values: &[f32]) -> String {
    values
        .iter()
        .map(|&v| encode_float(v))
        .collect::<Vec<_>>()
        .join(",")
}

/// Records every field as link text (key order is the lesson's visiting order).
#[derive(Default)]
pub struct Collector {
    /// `(key, value)` pairs, in visiting order.
    pub fields: Vec<(&'static str, String)>,
}

impl Visitor for Collector {
    fn float(&mut self, key: &'static str, value: &mut f32, _range: RangeInclusive<f32>) {
        self.fields.push((key, encode_float(*value)));
    }

    fn floats(&mut self, key: &'static str, values: &mut [f32], _range: RangeInclusive<f32>) {
        self.fields.push((key, encode_floats(values)));
    }

    fn axis(&mut self, key: &'static str, value: &mut [f32; 3], _range: RangeInclusive<f32>) {
        self.fields.push((key, encode_floats(value)));
    }

    fn flag(&mut self, key: &'static str, value: &mut bool) {
        self.fields
            .push((key, if *value { "1" } else { "0" }.to_owned()));
    }

    fn flags(&mut self, key: &'static str, values: &mut [bool]) {
        let text = values.iter().map(|&b| if b { '1' } else { '0' }).collect();
        self.fields.push((key, text));
    }

    fn uint(&mut self, key: &'static str, value: &mut u64, _range: RangeInclusive<u64>) {
        self.fields.push((key, value.to_string()));
    }

    fn unit_quat(&mut self, key: &'static str, value: &mut [f32; 4]) {
        self.fields.push((key, encode_floats(value)));
    }

    fn unit_quat_f64(&mut self, key: &'static str, value: &mut [f64; 4]) {
        self.floats_f64(key, value, -1.0..=1.0);
    }

    fn floats_f64(&mut self, key: &'static str, values: &mut [f64], _range: RangeInclusive<f64>) {
        // Display is the shortest text that parses back to the same f64; +0 as in `encode_float`.
        let text: Vec<String> = values.iter().map(|v| format!("{}", v + 0.0)).collect();
        self.fields.push((key, text.join(",")));
    }

    fn turns(
        &mut self,
        key: &'static str,
        values: &mut Vec<Turn>,
        _len: RangeInclusive<usize>,
        _degrees: RangeInclusive<f32>,
    ) {
        let text = values
            .iter()
            .map(|(axis, deg)| encode_floats(&[axis[0], axis[1], axis[2], *deg]))
            .collect::<Vec<_>>()
            .join(";");
        self.fields.push((key, text));
    }
}

/// How an embed (`?embed`) shows its lesson; the full page keeps them in its links only.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(
    clippy::struct_excessive_bools,
    reason = "independent switches of an embed"
)]
pub struct EmbedOptions {
    /// The *Open in the full playground* link (`full=0` hides it).
    pub full_link: bool,
    /// The full-screen button, where the frame may go full screen (`fs=0` hides it).
    pub fullscreen: bool,
    /// The picture stays as prepared: no drag, wheel, pinch or double-click, no R and no
    /// arrows (`lock=1`); Space, the strip and the host's messages still play and pause.
    pub locked: bool,
    /// A strip below the picture: play/pause, step back and forward, and t (`strip=1`).
    pub strip: bool,
    /// The lesson's key values over the picture (`vals=1`).
    pub values: bool,
}

impl Default for EmbedOptions {
    fn default() -> Self {
        Self {
            full_link: true,
            fullscreen: true,
            locked: false,
            strip: false,
            values: false,
        }
    }
}

impl EmbedOptions {
    /// Each option with its link key, in the order links write them.
    fn fields(&mut self) -> [(&'static str, &mut bool); 5] {
        [
            ("full", &mut self.full_link),
            ("fs", &mut self.fullscreen),
            ("lock", &mut self.locked),
            ("strip", &mut self.strip),
            ("vals", &mut self.values),
        ]
    }

    /// The options that differ from the defaults, as `&key=0|1` pairs.
    #[must_use]
    pub fn encode(mut self) -> String {
        let mut defaults = Self::default();
        let defaults = defaults.fields().map(|(_, v)| *v);
        let mut out = String::new();
        for ((key, value), default) in self.fields().into_iter().zip(defaults) {
            if *value != default {
                out.push('&');
                out.push_str(key);
                out.push_str(if *value { "=1" } else { "=0" });
            }
        }
        out
    }
}

/// The browser graphics interface a link asks for (`gpu`); without one the page chooses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GpuApi {
    /// WebGL2 only (`gpu=webgl2`).
    WebGl2,
    /// WebGPU where the browser starts it, WebGL2 otherwise, Safari included (`gpu=webgpu`).
    WebGpu,
}

impl GpuApi {
    /// The link's value for this interface.
    #[must_use]
    pub fn code(self) -> &'static str {
        match self {
            Self::WebGl2 => "webgl2",
            Self::WebGpu => "webgpu",
        }
    }

    /// The interface a link's value names, if any.
    #[must_use]
    pub fn from_code(code: &str) -> Option<Self> {
        [Self::WebGl2, Self::WebGpu]
            .into_iter()
            .find(|api| api.code() == code)
    }

    /// The interface `fragment` asks for; `None` when it names none it knows (the app's
    /// own reading of the link notes a wrong value). The page reads it before the app starts.
    #[must_use]
    pub fn asked_by(fragment: &str) -> Option<Self> {
        Reader::parse(fragment)
            .take("gpu")
            .and_then(|code| Self::from_code(&code))
    }
}

/// The app-wide part of a link: which lesson, in which language, at which text size.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Envelope<'a> {
    /// The lesson's id (`l`).
    pub lesson: &'a str,
    /// The language (`lang`).
    pub lang: Lang,
    /// Large text (`big=1`, written only when on).
    pub large_text: bool,
    /// How an embed shows the lesson (written where they differ from the defaults).
    pub embed: EmbedOptions,
    /// The 3D views' quality when chosen (`fast=1` reduced, `fast=0` full; absent: as the
    /// adapter suggests).
    pub reduced_quality: Option<bool>,
    /// The graphics interface when chosen (`gpu`; absent: the page's choice).
    pub gpu: Option<GpuApi>,
}

/// What a link says about the lesson it is for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LinkLesson {
    /// No `l`: the link is for the lesson already shown.
    Unnamed,
    /// A registered lesson's id.
    Named(String),
    /// An id no lesson has (a [`Note`] says so); the lessons' keys are not read.
    Unknown,
}

/// What [`Reader::take_envelope`] found; an absent or unreadable field is `None`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EnvelopeRead {
    /// The lesson the link is for.
    pub lesson: LinkLesson,
    /// The language, when the link names a known one.
    pub lang: Option<Lang>,
    /// The text size, when the link says (`big` absent means normal text).
    pub large_text: Option<bool>,
    /// The quality: `Some(None)` when `fast` is absent (as the adapter suggests), `None`
    /// when it is unreadable.
    pub reduced_quality: Option<Option<bool>>,
    /// The graphics interface: `Some(None)` when `gpu` is absent, `None` when unreadable.
    pub gpu: Option<Option<GpuApi>>,
}

/// The fragment (without `#`) that opens the lesson `id` at its defaults in `lang`.
#[must_use]
pub fn lesson_fragment(id: &str, lang: Lang) -> String {
    format!("v={VERSION}&l={id}&lang={}", lang.code())
}

/// The whole fragment (without `#`): the envelope, then the lesson's fields that differ
/// from its defaults (see [`encode_changes`]).
#[must_use]
pub fn write(envelope: &Envelope<'_>, default: &Collector, state: &Collector) -> String {
    format!(
        "v={VERSION}&l={}&lang={}{}{}{}{}{}",
        envelope.lesson,
        envelope.lang.code(),
        if envelope.large_text { "&big=1" } else { "" },
        match envelope.reduced_quality {
            Some(true) => "&fast=1",
            Some(false) => "&fast=0",
            None => "",
        },
        envelope
            .gpu
            .map_or_else(String::new, |api| format!("&gpu={}", api.code())),
        envelope.embed.encode(),
        encode_changes(default, state)
    )
}

/// Writes the fields of `state` that differ from `default` as `&key=value` pairs.
#[must_use]
pub fn encode_changes(default: &Collector, state: &Collector) -> String {
    let mut out = String::new();
    for (key, value) in &state.fields {
        let unchanged = default.fields.iter().any(|(k, v)| k == key && v == value);
        if !unchanged {
            out.push('&');
            out.push_str(key);
            out.push('=');
            out.push_str(value);
        }
    }
    out
}

/// A parsed fragment: its fields, which of them were used, and what could not be read.
#[derive(Debug, Default)]
pub struct Reader {
    fields: Vec<(String, String, bool)>,
    /// What could not be read so far.
    pub notes: Vec<Note>,
}

impl Reader {
    /// Splits `fragment` (with or without its leading `#`) into fields; never fails.
    #[must_use]
    pub fn parse(fragment: &str) -> Self {
        let mut reader = Self::default();
        let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
        if fragment.len() > MAX_LINK_BYTES {
            reader.notes.push(Note::TooLong {
                bytes: fragment.len(),
            });
            return reader;
        }
        for pair in fragment.split('&').filter(|p| !p.is_empty()) {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            if let Some(old) = reader.fields.iter_mut().find(|(k, _, _)| k == key) {
                reader.notes.push(Note::Repeated(printable(key)));
                value.clone_into(&mut old.1);
            } else {
                reader
                    .fields
                    .push((key.to_owned(), value.to_owned(), false));
            }
        }
        reader
    }

    /// Reads the app-wide fields (`v`, `big`, `lang`, `l`), noting what is wrong with them;
    /// `is_lesson` tells which ids are registered lessons.
    pub fn take_envelope(&mut self, is_lesson: impl Fn(&str) -> bool) -> EnvelopeRead {
        if let Some(v) = self.take("v") {
            match v.parse::<u32>() {
                Ok(v) if v > VERSION => self.notes.push(Note::FutureVersion(v.to_string())),
                Ok(_) => {}
                Err(_) => self.notes.push(Note::BadVersion(printable(&v))),
            }
        }
        // An absent `big` is normal text: a link without it asks for it.
        let large_text = match self.take("big").as_deref() {
            None | Some("0") => Some(false),
            Some("1") => Some(true),
            Some(_) => {
                self.notes.push(Note::Unreadable("big".to_owned()));
                None
            }
        };
        let reduced_quality = match self.take("fast").as_deref() {
            None => Some(None),
            Some("0") => Some(Some(false)),
            Some("1") => Some(Some(true)),
            Some(_) => {
                self.notes.push(Note::Unreadable("fast".to_owned()));
                None
            }
        };
        let gpu = match self.take("gpu") {
            None => Some(None),
            Some(code) => {
                let api = GpuApi::from_code(&code);
                if api.is_none() {
                    self.notes.push(Note::Unreadable("gpu".to_owned()));
                }
                api.map(Some)
            }
        };
        let lang = self.take("lang").and_then(|code| {
            let lang = Lang::from_code(&code);
            if lang.is_none() {
                self.notes.push(Note::Unreadable("lang".to_owned()));
            }
            lang
        });
        let lesson = match self.take("l") {
            None => LinkLesson::Unnamed,
            Some(id) if is_lesson(&id) => LinkLesson::Named(id),
            Some(id) => {
                self.notes.push(Note::UnknownLesson(printable(&id)));
                LinkLesson::Unknown
            }
        };
        EnvelopeRead {
            lesson,
            lang,
            large_text,
            reduced_quality,
            gpu,
        }
    }

    /// Reads the embed options into `options`: an absent one takes its default, a value
    /// other than `0` or `1` is noted and leaves that option as it was.
    pub fn take_embed_options(&mut self, options: &mut EmbedOptions) {
        let mut defaults = EmbedOptions::default();
        let defaults = defaults.fields().map(|(_, v)| *v);
        for ((key, value), default) in options.fields().into_iter().zip(defaults) {
            match self.take(key).as_deref() {
                None => *value = default,
                Some("0") => *value = false,
                Some("1") => *value = true,
                Some(_) => self.notes.push(Note::Unreadable(key.to_owned())),
            }
        }
    }

    /// Takes the raw value of `key` (marking it used).
    pub fn take(&mut self, key: &str) -> Option<String> {
        self.fields.iter_mut().find(|(k, _, _)| k == key).map(|f| {
            f.2 = true;
            f.1.clone()
        })
    }

    /// Whether the fragment held no field at all.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.fields.is_empty()
    }

    /// Notes every field nobody took as unknown.
    pub fn finish(&mut self) {
        for (key, _, used) in &self.fields {
            if !used {
                self.notes.push(Note::UnknownKey(printable(key)));
            }
        }
    }

    fn number(
        &mut self,
        key: &'static str,
        text: &str,
        range: &RangeInclusive<f32>,
    ) -> Option<f32> {
        match text.trim().parse::<f32>() {
            Ok(v) if v.is_finite() => {
                if range.contains(&v) {
                    // "-0" reads as 0 (see `encode_float`).
                    Some(v + 0.0)
                } else {
                    self.notes.push(Note::OutOfRange(key.to_owned()));
                    None
                }
            }
            _ => {
                self.notes.push(Note::Unreadable(key.to_owned()));
                None
            }
        }
    }

    fn numbers(
        &mut self,
        key: &'static str,
        text: &str,
        count: usize,
        range: &RangeInclusive<f32>,
    ) -> Option<Vec<f32>> {
        let parts: Vec<&str> = text.split(',').collect();
        if parts.len() != count {
            self.notes.push(Note::Unreadable(key.to_owned()));
            return None;
        }
        let mut out = Vec::with_capacity(count);
        for part in parts {
            out.push(self.number(key, part, range)?);
        }
        Some(out)
    }

    /// The unit quaternion of `wxyz` as a link wrote it, and whether it had to be normalised
    /// (with a note); `None` (with a note) for a (near-)zero or non-finite one, which names
    /// no rotation.
    fn unit(&mut self, key: &str, wxyz: [f32; 4]) -> Option<(Quat<f64>, bool)> {
        let q = Quat::from_wxyz(wxyz).cast::<f64>();
        let norm = q.norm();
        if !(norm > 1e-6 && norm.is_finite()) {
            self.notes.push(Note::Unreadable(key.to_owned()));
            return None;
        }
        let normalised = (norm - 1.0).abs() > 1e-4;
        if normalised {
            self.notes.push(Note::Normalised(key.to_owned()));
        }
        q.normalize().ok().map(|unit| (unit, normalised))
    }

    fn turn(
        &mut self,
        key: &'static str,
        text: &str,
        degrees: &RangeInclusive<f32>,
    ) -> Option<Turn> {
        if let Some(quat) = text.strip_prefix('q') {
            let q = self.numbers(key, quat, 4, &(-1e6..=1e6))?;
            let (q, _) = self.unit(key, [q[0], q[1], q[2], q[3]])?;
            // Q = cos Φ + sin Φ N turns by 2Φ about N; the sign as written picks 2Φ or 360° − 2Φ.
            let (axis, angle) = AxisAngle::as_written(q);
            let axis = axis.map_or([0.0, 0.0, 1.0], |n| n.cast::<f32>().to_array());
            let angle = angle.to_degrees() as f32;
            if !degrees.contains(&angle) {
                self.notes.push(Note::OutOfRange(key.to_owned()));
                return None;
            }
            return Some((axis, angle));
        }
        let v = self.numbers(key, text, 4, &(-1e3..=1e3))?;
        if v[..3].iter().all(|c| *c == 0.0) {
            self.notes.push(Note::Unreadable(key.to_owned()));
            return None;
        }
        if !degrees.contains(&v[3]) {
            self.notes.push(Note::OutOfRange(key.to_owned()));
            return None;
        }
        Some(([v[0], v[1], v[2]], v[3]))
    }
}

impl Visitor for Reader {
    fn float(&mut self, key: &'static str, value: &mut f32, range: RangeInclusive<f32>) {
        if let Some(text) = self.take(key)
            && let Some(v) = self.number(key, &text, &range)
        {
            *value = v;
        }
    }

    fn floats(&mut self, key: &'static str, values: &mut [f32], range: RangeInclusive<f32>) {
        if let Some(text) = self.take(key)
            && let Some(v) = self.numbers(key, &text, values.len(), &range)
        {
            values.copy_from_slice(&v);
        }
    }

    fn axis(&mut self, key: &'static str, value: &mut [f32; 3], range: RangeInclusive<f32>) {
        if let Some(text) = self.take(key)
            && let Some(v) = self.numbers(key, &text, 3, &range)
        {
            if v.iter().all(|c| *c == 0.0) {
                self.notes.push(Note::ZeroAxis(key.to_owned()));
            } else {
                value.copy_from_slice(&v);
            }
        }
    }

    fn floats_f64(&mut self, key: &'static str, values: &mut [f64], range: RangeInclusive<f64>) {
        let Some(text) = self.take(key) else { return };
        let numbers: Vec<f64> = text
            .split(',')
            .filter_map(|p| p.trim().parse::<f64>().ok())
            .filter(|v| v.is_finite())
            .collect();
        if text.split(',').count() != values.len() || numbers.len() != values.len() {
            self.notes.push(Note::Unreadable(key.to_owned()));
        } else if numbers.iter().any(|v| !range.contains(v)) {
            self.notes.push(Note::OutOfRange(key.to_owned()));
        } else {
            for (v, n) in values.iter_mut().zip(numbers) {
                // "-0" reads as 0 (see `encode_float`).
                *v = n + 0.0;
            }
        }
    }

    fn flag(&mut self, key: &'static str, value: &mut bool) {
        match self.take(key).as_deref() {
            None => {}
            Some("1") => *value = true,
            Some("0") => *value = false,
            Some(_) => self.notes.push(Note::Unreadable(key.to_owned())),
        }
    }

    fn flags(&mut self, key: &'static str, values: &mut [bool]) {
        let Some(text) = self.take(key) else { return };
        let bits = parse_bits(&text);
        match bits {
            Some(bits) if bits.len() == values.len() => values.copy_from_slice(&bits),
            _ => self.notes.push(Note::Unreadable(key.to_owned())),
        }
    }

    fn growing_flags(&mut self, key: &'static str, values: &mut [bool]) {
        let Some(text) = self.take(key) else { return };
        let bits = parse_bits(&text);
        match bits {
            Some(bits) if (1..=values.len()).contains(&bits.len()) => {
                values.fill(false);
                values[..bits.len()].copy_from_slice(&bits);
            }
            _ => self.notes.push(Note::Unreadable(key.to_owned())),
        }
    }

    fn uint(&mut self, key: &'static str, value: &mut u64, range: RangeInclusive<u64>) {
        let Some(text) = self.take(key) else { return };
        match text.parse::<u64>() {
            Ok(v) if range.contains(&v) => *value = v,
            Ok(_) => self.notes.push(Note::OutOfRange(key.to_owned())),
            Err(_) => self.notes.push(Note::Unreadable(key.to_owned())),
        }
    }

    fn unit_quat(&mut self, key: &'static str, value: &mut [f32; 4]) {
        let Some(text) = self.take(key) else { return };
        let Some(q) = self.numbers(key, &text, 4, &(-1e6..=1e6)) else {
            return;
        };
        let typed = [q[0], q[1], q[2], q[3]];
        if let Some((unit, normalised)) = self.unit(key, typed) {
            // Within the tolerance the link's digits are kept as they are.
            *value = if normalised {
                unit.cast::<f32>().to_wxyz()
            } else {
                typed
            };
        }
    }

    fn unit_quat_f64(&mut self, key: &'static str, value: &mut [f64; 4]) {
        let Some(text) = self.take(key) else { return };
        let parts: Vec<&str> = text.split(',').collect();
        let numbers: Vec<f64> = parts
            .iter()
            .filter_map(|p| p.trim().parse::<f64>().ok())
            .filter(|v| v.is_finite())
            .collect();
        if parts.len() != 4 || numbers.len() != 4 {
            self.notes.push(Note::Unreadable(key.to_owned()));
            return;
        }
        if numbers.iter().any(|v| v.abs() > 1e6) {
            self.notes.push(Note::OutOfRange(key.to_owned()));
            return;
        }
        let typed = [numbers[0], numbers[1], numbers[2], numbers[3]].map(|v| v + 0.0);
        let norm = Quat::from_wxyz(typed).norm();
        if !(norm > 1e-6 && norm.is_finite()) {
            self.notes.push(Note::Unreadable(key.to_owned()));
            return;
        }
        // Within the tolerance the link's digits are kept as they are.
        *value = if (norm - 1.0).abs() > 1e-4 {
            self.notes.push(Note::Normalised(key.to_owned()));
            typed.map(|v| v / norm)
        } else {
            typed
        };
    }

    fn turns(
        &mut self,
        key: &'static str,
        values: &mut Vec<Turn>,
        len: RangeInclusive<usize>,
        degrees: RangeInclusive<f32>,
    ) {
        let Some(text) = self.take(key) else { return };
        let parts: Vec<&str> = text.split(';').collect();
        if !len.contains(&parts.len()) {
            self.notes.push(Note::OutOfRange(key.to_owned()));
            return;
        }
        let mut out = Vec::with_capacity(parts.len());
        for part in parts {
            match self.turn(key, part, &degrees) {
                Some(t) => out.push(t),
                None => return,
            }
        }
        *values = out;
    }
}

/// Sets every field to a random valid value: the property tests' source of states.
pub struct Randomizer {
    rng: qp_core::rng::SplitMix64,
}

impl Randomizer {
    /// A randomiser with a fixed seed (tests are reproducible).
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self {
            rng: qp_core::rng::SplitMix64::new(seed),
        }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.rng.next_u64()
    }

    /// A number in `range`; often a "round" one, as a teacher would type.
    pub fn in_range(&mut self, range: &RangeInclusive<f32>) -> f32 {
        let u = (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32;
        let v = range.start() + (range.end() - range.start()) * u;
        let v = if self.next_u64().is_multiple_of(2) {
            v.round()
        } else {
            v
        };
        // Rounding a small negative value gives −0, which links never carry.
        v.clamp(*range.start(), *range.end()) + 0.0
    }
}

impl Visitor for Randomizer {
    fn float(&mut self, _key: &'static str, value: &mut f32, range: RangeInclusive<f32>) {
        *value = self.in_range(&range);
    }

    fn floats(&mut self, _key: &'static str, values: &mut [f32], range: RangeInclusive<f32>) {
        for v in values {
            *v = self.in_range(&range);
        }
    }

    fn axis(&mut self, _key: &'static str, value: &mut [f32; 3], range: RangeInclusive<f32>) {
        *value = [0.0; 3];
        while value.iter().all(|c| c.abs() < 1e-3) {
            *value = [(); 3].map(|()| self.in_range(&range));
        }
    }

    fn flag(&mut self, _key: &'static str, value: &mut bool) {
        *value = self.next_u64().is_multiple_of(2);
    }

    fn flags(&mut self, _key: &'static str, values: &mut [bool]) {
        for v in values {
            *v = self.next_u64().is_multiple_of(2);
        }
    }

    fn unit_quat(&mut self, _key: &'static str, value: &mut [f32; 4]) {
        loop {
            let q = Quat::from_wxyz([(); 4].map(|()| self.in_range(&(-1.0..=1.0)))).cast::<f64>();
            if q.norm() > 0.1
                && let Ok(unit) = q.normalize()
            {
                *value = unit.cast::<f32>().to_wxyz();
                return;
            }
        }
    }

    fn uint(&mut self, _key: &'static str, value: &mut u64, range: RangeInclusive<u64>) {
        // `span` is 0 when the range is all of u64 (it wrapped): then any value will do.
        let span = (range.end() - range.start()).wrapping_add(1);
        let r = self.next_u64();
        *value = if span == 0 {
            r
        } else {
            range.start() + r % span
        };
    }

    fn turns(
        &mut self,
        _key: &'static str,
        values: &mut Vec<Turn>,
        len: RangeInclusive<usize>,
        degrees: RangeInclusive<f32>,
    ) {
        let span = (len.end() - len.start() + 1) as u64;
        let n = len.start() + (self.next_u64() % span) as usize;
        *values = (0..n)
            .map(|_| {
                let mut axis = [0.0_f32; 3];
                while axis.iter().all(|c: &f32| c.abs() < 1e-3) {
                    axis = [(); 3].map(|()| self.in_range(&(-1.0..=1.0)));
                }
                (axis, self.in_range(&degrees))
            })
            .collect();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_set_of_embed_options_reads_back_and_a_bad_value_changes_nothing() {
        for bits in 0_u8..32 {
            let mut options = EmbedOptions::default();
            for (i, (_, value)) in options.fields().into_iter().enumerate() {
                *value = bits & (1 << i) != 0;
            }
            let text = options.encode();
            let mut reader = Reader::parse(&text);
            let mut read = EmbedOptions {
                locked: !options.locked,
                ..options
            };
            reader.take_embed_options(&mut read);
            reader.finish();
            assert_eq!(read, options, "{text}");
            assert!(reader.notes.is_empty(), "{text}: {:?}", reader.notes);
        }
        assert_eq!(EmbedOptions::default().encode(), "");
        let prepared = EmbedOptions {
            strip: true,
            ..EmbedOptions::default()
        };
        let mut options = prepared;
        let mut reader = Reader::parse("lock=yes&strip=1&vals=2");
        reader.take_embed_options(&mut options);
        assert_eq!(options, prepared);
        assert_eq!(
            reader.notes,
            [
                Note::Unreadable("lock".to_owned()),
                Note::Unreadable("vals".to_owned())
            ]
        );
    }

    #[test]
    fn the_envelope_reads_back_what_it_wrote_and_notes_what_is_wrong() {
        for (lang, large_text, reduced_quality, gpu) in [
            (Lang::En, false, None, None),
            (Lang::Fr, true, Some(true), Some(GpuApi::WebGl2)),
            (Lang::En, true, Some(false), Some(GpuApi::WebGpu)),
        ] {
            let envelope = Envelope {
                lesson: "rotate",
                lang,
                large_text,
                embed: EmbedOptions::default(),
                reduced_quality,
                gpu,
            };
            let fragment = write(&envelope, &Collector::default(), &Collector::default());
            let mut reader = Reader::parse(&fragment);
            let read = reader.take_envelope(|id| id == "rotate");
            assert_eq!(read.lesson, LinkLesson::Named("rotate".to_owned()));
            assert_eq!((read.lang, read.large_text), (Some(lang), Some(large_text)));
            assert_eq!(read.reduced_quality, Some(reduced_quality));
            assert_eq!(read.gpu, Some(gpu));
            assert_eq!(GpuApi::asked_by(&fragment), gpu);
            assert!(reader.notes.is_empty(), "{fragment}: {:?}", reader.notes);
        }
        let mut reader = Reader::parse("v=9&l=nope&lang=xx&big=2&fast=yes&gpu=vulkan");
        let read = reader.take_envelope(|id| id == "rotate");
        assert_eq!(
            read,
            EnvelopeRead {
                lesson: LinkLesson::Unknown,
                lang: None,
                large_text: None,
                reduced_quality: None,
                gpu: None,
            }
        );
        assert_eq!(GpuApi::asked_by("l=rotate&gpu=vulkan"), None);
        assert_eq!(
            reader.notes,
            [
                Note::FutureVersion("9".to_owned()),
                Note::Unreadable("big".to_owned()),
                Note::Unreadable("fast".to_owned()),
                Note::Unreadable("gpu".to_owned()),
                Note::Unreadable("lang".to_owned()),
                Note::UnknownLesson("nope".to_owned()),
            ]
        );
        let read = Reader::parse("t=1").take_envelope(|_| true);
        assert_eq!(read.lesson, LinkLesson::Unnamed);
    }

    #[test]
    fn numbers_use_only_the_digits_they_need_and_read_back_exactly() {
        assert_eq!(encode_float(40.0), "40");
        assert_eq!(encode_float(-0.25), "-0.25");
        assert_eq!(encode_float(0.1), "0.1");
        assert_eq!(encode_float(-0.0), "0");
        let mut r = Randomizer::new(7);
        for _ in 0..10_000 {
            let v = r.in_range(&(-1e3..=1e3));
            assert_eq!(
                encode_float(v).parse::<f32>().map(f32::to_bits),
                Ok(v.to_bits())
            );
        }
    }

    #[test]
    fn a_reader_refuses_nan_infinity_text_and_out_of_range_values() {
        let mut r = Reader::parse("#a=NaN&b=inf&c=abc&d=5&e=1,2&f=2");
        let mut v = [0.5_f32; 6];
        for (i, key) in ["a", "b", "c", "d"].into_iter().enumerate() {
            r.float(key, &mut v[i], 0.0..=1.0);
        }
        let mut pair = [0.0; 3];
        r.floats("e", &mut pair, 0.0..=9.0);
        let mut flag = false;
        r.flag("f", &mut flag);
        assert_eq!(v.map(f32::to_bits), [0.5_f32.to_bits(); 6]);
        assert_eq!(pair.map(f32::to_bits), [0.0_f32.to_bits(); 3]);
        assert!(!flag);
        assert_eq!(r.notes.len(), 6, "{:?}", r.notes);
        assert!(r.notes.contains(&Note::OutOfRange("d".into())));
    }

    #[test]
    fn quaternion_turns_are_normalised_with_a_note() {
        let mut r = Reader::parse("r=q2,0,0,2");
        let mut turns = vec![];
        r.turns("r", &mut turns, 1..=4, -720.0..=720.0);
        assert_eq!(r.notes, vec![Note::Normalised("r".into())]);
        let (axis, deg) = turns[0];
        assert!((deg - 90.0).abs() < 1e-4 && (axis[2] - 1.0).abs() < 1e-6);
        let mut r = Reader::parse("r=q0,0,0,0");
        r.turns("r", &mut turns, 1..=4, -720.0..=720.0);
        assert_eq!(r.notes, vec![Note::Unreadable("r".into())]);
    }

    #[test]
    fn huge_fragments_are_ignored_whole_and_unknown_keys_noted() {
        let huge = "a=1&".repeat(300_000);
        let r = Reader::parse(&huge);
        assert!(r.is_empty());
        assert!(matches!(r.notes[..], [Note::TooLong { .. }]));
        let mut r = Reader::parse("zz=1&x=2&x=3");
        assert_eq!(r.take("x").as_deref(), Some("3"));
        r.finish();
        assert_eq!(
            r.notes,
            vec![Note::Repeated("x".into()), Note::UnknownKey("zz".into())]
        );
    }

    #[test]
    fn printable_text_is_short_and_plain() {
        assert_eq!(printable("<script>\n"), "<script>?");
        assert_eq!(printable(&"a".repeat(40)), format!("{}...", "a".repeat(24)));
    }
}
