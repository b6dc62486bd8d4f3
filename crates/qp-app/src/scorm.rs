//! SCORM, the format a learning platform (Moodle's "SCORM package" activity) plays: the
//! package of an exercise set (a zip holding `imsmanifest.xml` and the self-contained page
//! with the set in it), and the run-time data-model values the page sets for each Check.
//!
//! Nothing here talks to a platform: `qp-web` finds the run-time's API and sets these values.

use crate::i18n::Lang;

/// The two SCORM versions a platform may speak.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    /// SCORM 1.2 (`window.API`), the one Moodle plays best.
    Scorm12,
    /// SCORM 2004 4th edition (`window.API_1484_11`).
    Scorm2004,
}

impl Version {
    /// Both, in the order the download offers them.
    pub const ALL: [Self; 2] = [Self::Scorm12, Self::Scorm2004];

    /// The name a teacher reads.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Scorm12 => "SCORM 1.2",
            Self::Scorm2004 => "SCORM 2004",
        }
    }

    /// The code the page's course settings use.
    fn code(self) -> &'static str {
        match self {
            Self::Scorm12 => "1.2",
            Self::Scorm2004 => "2004",
        }
    }

    /// The property of a window that holds this version's API object.
    #[must_use]
    pub fn api_object(self) -> &'static str {
        match self {
            Self::Scorm12 => "API",
            Self::Scorm2004 => "API_1484_11",
        }
    }

    /// The API's method names: initialise, get, set, commit, finish.
    #[must_use]
    pub fn methods(self) -> Methods {
        match self {
            Self::Scorm12 => Methods {
                initialize: "LMSInitialize",
                get: "LMSGetValue",
                set: "LMSSetValue",
                commit: "LMSCommit",
                finish: "LMSFinish",
            },
            Self::Scorm2004 => Methods {
                initialize: "Initialize",
                get: "GetValue",
                set: "SetValue",
                commit: "Commit",
                finish: "Terminate",
            },
        }
    }

    /// The data-model element of the attempt's link, read back on the next launch.
    #[must_use]
    pub fn suspend_key(self) -> &'static str {
        "cmi.suspend_data"
    }

    /// The data-model element that counts the interactions recorded so far.
    #[must_use]
    pub fn interaction_count_key(self) -> &'static str {
        "cmi.interactions._count"
    }

    /// The longest `suspend_data` the version allows, characters.
    #[must_use]
    pub fn suspend_limit(self) -> usize {
        match self {
            Self::Scorm12 => 4096,
            Self::Scorm2004 => 64_000,
        }
    }
}

/// A SCORM API's method names (see [`Version::methods`]).
#[derive(Clone, Copy, Debug)]
pub struct Methods {
    /// Starts the session (`LMSInitialize`, `Initialize`).
    pub initialize: &'static str,
    /// Reads a data-model element.
    pub get: &'static str,
    /// Writes a data-model element.
    pub set: &'static str,
    /// Asks the platform to store what was written.
    pub commit: &'static str,
    /// Ends the session (`LMSFinish`, `Terminate`).
    pub finish: &'static str,
}

/// When the platform records the set as passed: the teacher's choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PassRule {
    /// Passed once every exercise is right.
    AllRight,
    /// Decided once every exercise is checked: passed at `mastery` % right or more, else failed.
    AllTried {
        /// Percent of the exercises right that passes (0 to 100).
        mastery: u8,
    },
}

impl PassRule {
    /// The score (percent) that passes.
    #[must_use]
    pub fn mastery(self) -> u8 {
        match self {
            Self::AllRight => 100,
            Self::AllTried { mastery } => mastery.min(100),
        }
    }
}

/// What a package's page knows of its course: the version it was made for and its rule.
/// It travels in the page's `<meta name="qp-course">`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Course {
    /// The API the page looks for.
    pub version: Version,
    /// When the set counts as passed.
    pub rule: PassRule,
}

impl Course {
    /// The `<meta name="qp-course">` content: `scorm=1.2&pass=right` or `…&pass=tried&mastery=80`.
    #[must_use]
    pub fn encode(self) -> String {
        let rule = match self.rule {
            PassRule::AllRight => "pass=right".to_owned(),
            PassRule::AllTried { mastery } => format!("pass=tried&mastery={}", mastery.min(100)),
        };
        format!("scorm={}&{rule}", self.version.code())
    }

    /// Reads [`Self::encode`]'s text; `None` for anything else.
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        let field = |name: &str| {
            text.split('&')
                .find_map(|kv| kv.strip_prefix(name)?.strip_prefix('='))
        };
        let version = Version::ALL
            .into_iter()
            .find(|v| field("scorm") == Some(v.code()))?;
        let rule = match field("pass")? {
            "right" => PassRule::AllRight,
            "tried" => PassRule::AllTried {
                mastery: field("mastery")?.parse::<u8>().ok().filter(|m| *m <= 100)?,
            },
            _ => return None,
        };
        Some(Self { version, rule })
    }
}

/// How the set stands after a Check.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Progress {
    /// Exercises checked and right.
    pub right: usize,
    /// Exercises checked, right or not.
    pub tried: usize,
    /// Exercises in the set.
    pub total: usize,
}

impl Progress {
    /// The score, percent of the set right (0 to 100).
    #[must_use]
    pub fn percent(self) -> u32 {
        if self.total == 0 {
            return 0;
        }
        let right = self.right.min(self.total);
        u32::try_from((100 * right + self.total / 2) / self.total).unwrap_or(100)
    }
}

/// A student's answer, as SCORM names interactions' kinds.
#[derive(Clone, Debug, PartialEq)]
pub enum Answer {
    /// Numbers typed in fields (`fill-in`), as the fields show them.
    Numbers(Vec<String>),
    /// Yes (`true`) or no (`true-false`).
    YesNo(bool),
    /// One of the pictures A, B, C: 0 for A (`choice`).
    Choice(usize),
}

impl Answer {
    /// The letter of a picture: A for 0.
    fn letter(index: usize) -> String {
        char::from(b'A' + u8::try_from(index.min(25)).unwrap_or(25)).to_string()
    }
}

/// One Check, as the course records it.
#[derive(Clone, Debug, PartialEq)]
pub struct Checked {
    /// The exercise, e.g. `ex2-axis-angle` (its place in the set and its kind).
    pub id: String,
    /// The answer as typed or chosen.
    pub answer: Answer,
    /// Whether the answer is right (a quaternion's −Q counts).
    pub correct: bool,
    /// What the page said: the verdict, naming the mistake when it matched one.
    pub said: String,
    /// How the set stands after this Check.
    pub progress: Progress,
}

/// The values to set when the attempt starts, given the status the platform holds.
#[must_use]
pub fn values_on_start(version: Version, status: &str) -> Vec<(String, String)> {
    let (key, fresh) = match version {
        Version::Scorm12 => (
            "cmi.core.lesson_status",
            ["not attempted", ""].contains(&status),
        ),
        Version::Scorm2004 => (
            "cmi.completion_status",
            ["not attempted", "unknown", ""].contains(&status),
        ),
    };
    if fresh {
        vec![(key.to_owned(), "incomplete".to_owned())]
    } else {
        Vec::new()
    }
}

/// The status key that [`values_on_start`] reads.
#[must_use]
pub fn status_key(version: Version) -> &'static str {
    match version {
        Version::Scorm12 => "cmi.core.lesson_status",
        Version::Scorm2004 => "cmi.completion_status",
    }
}

/// Truncates `text` to at most `max` characters (the data model counts characters).
fn at_most(text: &str, max: usize) -> String {
    text.chars().take(max).collect()
}

/// `x` with at most four decimals and none that are zero (`0.5`, `1`): the data model's real.
fn decimal(x: f64) -> String {
    let text = format!("{x:.4}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// The values to set for `checked`, the `n`-th interaction of the attempt, under `rule`.
#[must_use]
pub fn values_on_check(
    version: Version,
    rule: PassRule,
    n: usize,
    checked: &Checked,
) -> Vec<(String, String)> {
    let p = checked.progress;
    let score = p.percent();
    let all_right = p.total > 0 && p.right >= p.total;
    let all_tried = p.total > 0 && p.tried >= p.total;
    let passed = match rule {
        PassRule::AllRight => all_right,
        PassRule::AllTried { mastery } => all_tried && score >= u32::from(mastery.min(100)),
    };
    let interaction = |field: &str| format!("cmi.interactions.{n}.{field}");
    let kind = match checked.answer {
        Answer::Numbers(_) => "fill-in",
        Answer::YesNo(_) => "true-false",
        Answer::Choice(_) => "choice",
    };
    let mut values = vec![
        (interaction("id"), at_most(&checked.id, 250)),
        (interaction("type"), kind.to_owned()),
    ];
    match version {
        Version::Scorm12 => {
            let response = match &checked.answer {
                Answer::YesNo(yes) => if *yes { "t" } else { "f" }.to_owned(),
                Answer::Choice(k) => Answer::letter(*k).to_ascii_lowercase(),
                Answer::Numbers(numbers) => numbers.join(","),
            };
            let status = match rule {
                _ if passed => "passed",
                PassRule::AllTried { .. } if all_tried => "failed",
                _ => "incomplete",
            };
            values.extend([
                (interaction("student_response"), at_most(&response, 255)),
                (
                    interaction("result"),
                    if checked.correct { "correct" } else { "wrong" }.to_owned(),
                ),
                ("cmi.core.score.min".to_owned(), "0".to_owned()),
                ("cmi.core.score.max".to_owned(), "100".to_owned()),
                ("cmi.core.score.raw".to_owned(), score.to_string()),
                ("cmi.core.lesson_status".to_owned(), status.to_owned()),
            ]);
        }
        Version::Scorm2004 => {
            let response = match &checked.answer {
                Answer::YesNo(yes) => if *yes { "true" } else { "false" }.to_owned(),
                Answer::Choice(k) => Answer::letter(*k),
                Answer::Numbers(numbers) => numbers
                    .iter()
                    .take(10)
                    .map(|r| at_most(r, 250))
                    .collect::<Vec<_>>()
                    .join("[,]"),
            };
            let completed = match rule {
                PassRule::AllRight => all_right,
                PassRule::AllTried { .. } => all_tried,
            };
            let success = match rule {
                _ if passed => "passed",
                PassRule::AllTried { .. } if all_tried => "failed",
                _ => "unknown",
            };
            let scaled = if p.total == 0 {
                0.0
            } else {
                #[allow(clippy::cast_precision_loss, reason = "at most 12 exercises")]
                let ratio = p.right.min(p.total) as f64 / p.total as f64;
                ratio
            };
            values.extend([
                (interaction("learner_response"), response),
                (
                    interaction("result"),
                    if checked.correct {
                        "correct"
                    } else {
                        "incorrect"
                    }
                    .to_owned(),
                ),
                (interaction("description"), at_most(&checked.said, 250)),
                ("cmi.score.min".to_owned(), "0".to_owned()),
                ("cmi.score.max".to_owned(), "100".to_owned()),
                ("cmi.score.raw".to_owned(), score.to_string()),
                ("cmi.score.scaled".to_owned(), decimal(scaled)),
                (
                    "cmi.completion_status".to_owned(),
                    if completed { "completed" } else { "incomplete" }.to_owned(),
                ),
                ("cmi.success_status".to_owned(), success.to_owned()),
            ]);
        }
    }
    values
}

/// SCORM 1.2 has no interaction description: the page's words for each Check go, one line
/// each, into `cmi.comments` (4 096 characters), which platforms show with the attempt.
#[must_use]
pub fn comment_line(version: Version, checked: &Checked) -> Option<String> {
    (version == Version::Scorm12).then(|| format!("{}: {}", checked.id, checked.said))
}

/// The comments with `line` added, the oldest lines dropped to stay within 4 096 characters.
#[must_use]
pub fn comments_with(previous: &str, line: &str) -> String {
    let mut lines: Vec<&str> = previous.lines().filter(|l| !l.is_empty()).collect();
    lines.push(line);
    loop {
        let text = lines.join("\n");
        if text.chars().count() <= 4096 || lines.len() == 1 {
            return at_most(&text, 4096);
        }
        lines.remove(0);
    }
}

/// The values to set as the page goes away: the time spent, and an exit that keeps the
/// attempt's `suspend_data` for the next launch.
#[must_use]
pub fn values_on_finish(version: Version, seconds: f64) -> Vec<(String, String)> {
    let seconds = if seconds.is_finite() {
        seconds.max(0.0)
    } else {
        0.0
    };
    #[allow(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "finite and non-negative, an attempt's length"
    )]
    let centis = (seconds * 100.0).round() as u64;
    let (h, m, s, c) = (
        centis / 360_000,
        centis / 6000 % 60,
        centis / 100 % 60,
        centis % 100,
    );
    match version {
        Version::Scorm12 => vec![
            (
                "cmi.core.session_time".to_owned(),
                format!("{:04}:{m:02}:{s:02}.{c:02}", h.min(9999)),
            ),
            ("cmi.core.exit".to_owned(), "suspend".to_owned()),
        ],
        Version::Scorm2004 => vec![
            (
                "cmi.session_time".to_owned(),
                format!("PT{h}H{m}M{s}.{c:02}S"),
            ),
            ("cmi.exit".to_owned(), "suspend".to_owned()),
        ],
    }
}

/// An exercise set made into a package.
#[derive(Clone, Debug, PartialEq)]
pub struct Package {
    /// The version and pass rule, written into the manifest and the page.
    pub course: Course,
    /// What the platform lists the activity as.
    pub title: String,
    /// The language of the set and of the manifest.
    pub lang: Lang,
    /// The set's link fragment (without `#`): the page opens on it.
    pub start: String,
}

/// Why a package could not be made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PackageError {
    /// The page given is not the playground's single-file page.
    NotThePage,
}

impl std::fmt::Display for PackageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotThePage => f.write_str("the offline page has no </head>"),
        }
    }
}

/// Escapes text for XML and HTML, in content and in quoted attributes.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            _ => out.push(c),
        }
    }
    out
}

/// The name of the package's page inside the zip.
pub const PAGE: &str = "index.html";

impl Package {
    /// A name for the zip, e.g. `quaternion-exercises-scorm12.zip`.
    #[must_use]
    pub fn file_name(&self) -> String {
        match self.course.version {
            Version::Scorm12 => "quaternion-exercises-scorm12.zip".to_owned(),
            Version::Scorm2004 => "quaternion-exercises-scorm2004.zip".to_owned(),
        }
    }

    /// An identifier of this set, the same for the same set and rule (a platform may use it
    /// to tell an update of an activity from a new one).
    fn identifier(&self) -> String {
        // FNV-1a, 64 bits: short and stable across builds.
        let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
        for byte in self.start.bytes().chain(self.course.encode().bytes()) {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
        format!("quaternion-playground-{hash:016x}")
    }

    /// `imsmanifest.xml`: one organisation, one item, one SCO (the page).
    #[must_use]
    pub fn manifest(&self) -> String {
        let id = self.identifier();
        let title = escape(&self.title);
        let lang = self.lang.code();
        let mastery = self.course.rule.mastery();
        // What differs between the versions: the schemas, how the item says what passes,
        // and the attribute's spelling.
        let (namespaces, schema, passes, scorm_type) = match self.course.version {
            Version::Scorm12 => (
                r#"xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd""#,
                "1.2",
                format!("<adlcp:masteryscore>{mastery}</adlcp:masteryscore>"),
                "adlcp:scormtype",
            ),
            Version::Scorm2004 => (
                r#"xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
  xmlns:adlseq="http://www.adlnet.org/xsd/adlseq_v1p3"
  xmlns:adlnav="http://www.adlnet.org/xsd/adlnav_v1p3"
  xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd""#,
                "2004 4th Edition",
                format!(
                    r#"<imsss:sequencing>
          <imsss:objectives>
            <imsss:primaryObjective objectiveID="{id}-set" satisfiedByMeasure="true">
              <imsss:minNormalizedMeasure>{:.2}</imsss:minNormalizedMeasure>
            </imsss:primaryObjective>
          </imsss:objectives>
        </imsss:sequencing>"#,
                    f64::from(mastery) / 100.0
                ),
                "adlcp:scormType",
            ),
        };
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="{id}" version="1"
  {namespaces}>
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>{schema}</schemaversion>
  </metadata>
  <organizations default="{id}-org">
    <organization identifier="{id}-org">
      <title>{title}</title>
      <item identifier="{id}-item" identifierref="{id}-page" isvisible="true">
        <title>{title}</title>
        {passes}
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="{id}-page" type="webcontent" {scorm_type}="sco" href="{PAGE}" xml:lang="{lang}">
      <file href="{PAGE}"/>
    </resource>
  </resources>
</manifest>
"#
        )
    }

    /// The single-file page `offline` with the set and the course in its head: it opens on
    /// the set and, inside a platform, reports to it.
    ///
    /// # Errors
    /// [`PackageError::NotThePage`] when `offline` has no `</head>`.
    pub fn page(&self, offline: &str) -> Result<String, PackageError> {
        let at = offline.find("</head>").ok_or(PackageError::NotThePage)?;
        let meta = format!(
            "  <meta name=\"qp-start\" content=\"{}\">\n  <meta name=\"qp-course\" content=\"{}\">\n",
            escape(&self.start),
            escape(&self.course.encode())
        );
        let mut page = String::with_capacity(offline.len() + meta.len());
        page.push_str(&offline[..at]);
        page.push_str(&meta);
        page.push_str(&offline[at..]);
        Ok(page)
    }

    /// The zip a platform takes: `imsmanifest.xml` and the page.
    ///
    /// # Errors
    /// As [`Self::page`].
    pub fn zip(&self, offline: &str) -> Result<Vec<u8>, PackageError> {
        let page = self.page(offline)?;
        let manifest = self.manifest();
        Ok(zip_stored(&[
            ("imsmanifest.xml", manifest.as_bytes()),
            (PAGE, page.as_bytes()),
        ]))
    }
}

/// CRC-32 (IEEE 802.3, the zip format's), bit by bit: a package is made once, on a click.
fn crc32(data: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &byte in data {
        crc ^= u32::from(byte);
        for _ in 0..8 {
            let mask = (crc & 1).wrapping_neg();
            crc = (crc >> 1) ^ (0xEDB8_8320 & mask);
        }
    }
    !crc
}

/// A zip archive of `files`, stored without compression (the page is mostly base64 of a
/// gzip already), dated 1 January 1980 so that one set gives one file.
fn zip_stored(files: &[(&str, &[u8])]) -> Vec<u8> {
    fn u16_le(out: &mut Vec<u8>, v: u16) {
        out.extend_from_slice(&v.to_le_bytes());
    }
    fn u32_le(out: &mut Vec<u8>, v: u32) {
        out.extend_from_slice(&v.to_le_bytes());
    }
    // DOS date of 1980-01-01, time 00:00; bit 11 of the flags: names are UTF-8.
    const DATE: u16 = 0x0021;
    const UTF8: u16 = 1 << 11;
    let mut out = Vec::new();
    let mut central = Vec::new();
    for (name, data) in files {
        let crc = crc32(data);
        let size = u32::try_from(data.len()).unwrap_or(u32::MAX);
        let name_len = u16::try_from(name.len()).unwrap_or(u16::MAX);
        let offset = u32::try_from(out.len()).unwrap_or(u32::MAX);
        u32_le(&mut out, 0x0403_4b50);
        for v in [10, UTF8, 0, 0, DATE] {
            u16_le(&mut out, v);
        }
        for v in [crc, size, size] {
            u32_le(&mut out, v);
        }
        u16_le(&mut out, name_len);
        u16_le(&mut out, 0);
        out.extend_from_slice(name.as_bytes());
        out.extend_from_slice(data);

        u32_le(&mut central, 0x0201_4b50);
        for v in [20, 10, UTF8, 0, 0, DATE] {
            u16_le(&mut central, v);
        }
        for v in [crc, size, size] {
            u32_le(&mut central, v);
        }
        for v in [name_len, 0, 0, 0, 0] {
            u16_le(&mut central, v);
        }
        u32_le(&mut central, 0);
        u32_le(&mut central, offset);
        central.extend_from_slice(name.as_bytes());
    }
    let central_at = u32::try_from(out.len()).unwrap_or(u32::MAX);
    let central_len = u32::try_from(central.len()).unwrap_or(u32::MAX);
    let count = u16::try_from(files.len()).unwrap_or(u16::MAX);
    out.extend_from_slice(&central);
    u32_le(&mut out, 0x0605_4b50);
    for v in [0, 0, count, count] {
        u16_le(&mut out, v);
    }
    u32_le(&mut out, central_len);
    u32_le(&mut out, central_at);
    u16_le(&mut out, 0);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checked(correct: bool, right: usize, tried: usize) -> Checked {
        Checked {
            id: "ex1-axis-angle".to_owned(),
            answer: Answer::Numbers(vec!["0.5".into(), "0.5".into(), "0.5".into(), "0.5".into()]),
            correct,
            said: "Not quite: this is cos θ + sin θ N, with the full angle.".to_owned(),
            progress: Progress {
                right,
                tried,
                total: 2,
            },
        }
    }

    fn value<'a>(values: &'a [(String, String)], key: &str) -> Option<&'a str> {
        values
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    #[test]
    fn crc32_matches_the_standard_check_value() {
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
    }

    #[test]
    fn the_course_settings_round_trip_and_refuse_the_rest() {
        for version in Version::ALL {
            for rule in [PassRule::AllRight, PassRule::AllTried { mastery: 80 }] {
                let course = Course { version, rule };
                assert_eq!(Course::parse(&course.encode()), Some(course));
            }
        }
        for bad in [
            "",
            "scorm=3&pass=right",
            "scorm=1.2&pass=tried",
            "scorm=1.2&pass=tried&mastery=101",
            "scorm=1.2&pass=maybe",
        ] {
            assert_eq!(Course::parse(bad), None, "{bad}");
        }
    }

    #[test]
    fn a_check_sets_the_interaction_the_score_and_the_status_in_both_versions() {
        let wrong = checked(false, 0, 1);
        let v = values_on_check(Version::Scorm12, PassRule::AllRight, 0, &wrong);
        assert_eq!(value(&v, "cmi.interactions.0.id"), Some("ex1-axis-angle"));
        assert_eq!(value(&v, "cmi.interactions.0.type"), Some("fill-in"));
        assert_eq!(
            value(&v, "cmi.interactions.0.student_response"),
            Some("0.5,0.5,0.5,0.5")
        );
        assert_eq!(value(&v, "cmi.interactions.0.result"), Some("wrong"));
        assert_eq!(value(&v, "cmi.core.score.raw"), Some("0"));
        assert_eq!(value(&v, "cmi.core.lesson_status"), Some("incomplete"));
        let right = checked(true, 2, 2);
        let v = values_on_check(Version::Scorm12, PassRule::AllRight, 3, &right);
        assert_eq!(value(&v, "cmi.interactions.3.result"), Some("correct"));
        assert_eq!(value(&v, "cmi.core.score.raw"), Some("100"));
        assert_eq!(value(&v, "cmi.core.lesson_status"), Some("passed"));

        let v = values_on_check(Version::Scorm2004, PassRule::AllRight, 1, &wrong);
        assert_eq!(
            value(&v, "cmi.interactions.1.learner_response"),
            Some("0.5[,]0.5[,]0.5[,]0.5")
        );
        assert_eq!(value(&v, "cmi.interactions.1.result"), Some("incorrect"));
        assert!(
            value(&v, "cmi.interactions.1.description").is_some_and(|d| d.contains("full angle"))
        );
        assert_eq!(value(&v, "cmi.completion_status"), Some("incomplete"));
        assert_eq!(value(&v, "cmi.success_status"), Some("unknown"));
        let v = values_on_check(Version::Scorm2004, PassRule::AllRight, 1, &right);
        assert_eq!(value(&v, "cmi.score.scaled"), Some("1"));
        assert_eq!(value(&v, "cmi.success_status"), Some("passed"));
        let half = checked(false, 1, 2);
        let v = values_on_check(Version::Scorm2004, PassRule::AllRight, 1, &half);
        assert_eq!(value(&v, "cmi.score.scaled"), Some("0.5"));
    }

    #[test]
    fn all_tried_passes_at_the_mastery_score_and_fails_below_it() {
        let rule = PassRule::AllTried { mastery: 50 };
        let half = checked(false, 1, 2);
        let v = values_on_check(Version::Scorm12, rule, 0, &half);
        assert_eq!(value(&v, "cmi.core.lesson_status"), Some("passed"));
        let rule = PassRule::AllTried { mastery: 80 };
        let v = values_on_check(Version::Scorm12, rule, 0, &half);
        assert_eq!(value(&v, "cmi.core.lesson_status"), Some("failed"));
        let v = values_on_check(Version::Scorm2004, rule, 0, &half);
        assert_eq!(value(&v, "cmi.completion_status"), Some("completed"));
        assert_eq!(value(&v, "cmi.success_status"), Some("failed"));
        let one = checked(true, 1, 1);
        let v = values_on_check(Version::Scorm12, rule, 0, &one);
        assert_eq!(value(&v, "cmi.core.lesson_status"), Some("incomplete"));
    }

    #[test]
    fn answers_take_each_versions_vocabulary() {
        let mut c = checked(true, 1, 1);
        c.answer = Answer::YesNo(false);
        let v = values_on_check(Version::Scorm12, PassRule::AllRight, 0, &c);
        assert_eq!(value(&v, "cmi.interactions.0.student_response"), Some("f"));
        let v = values_on_check(Version::Scorm2004, PassRule::AllRight, 0, &c);
        assert_eq!(
            value(&v, "cmi.interactions.0.learner_response"),
            Some("false")
        );
        c.answer = Answer::Choice(1);
        let v = values_on_check(Version::Scorm12, PassRule::AllRight, 0, &c);
        assert_eq!(value(&v, "cmi.interactions.0.student_response"), Some("b"));
        assert_eq!(value(&v, "cmi.interactions.0.type"), Some("choice"));
    }

    #[test]
    fn start_marks_a_fresh_attempt_incomplete_and_leaves_a_resumed_one() {
        assert_eq!(
            values_on_start(Version::Scorm12, "not attempted"),
            [("cmi.core.lesson_status".to_owned(), "incomplete".to_owned())]
        );
        assert!(values_on_start(Version::Scorm12, "passed").is_empty());
        assert_eq!(values_on_start(Version::Scorm2004, "unknown").len(), 1);
    }

    #[test]
    fn session_time_is_written_in_each_versions_format() {
        let v = values_on_finish(Version::Scorm12, 3725.5);
        assert_eq!(value(&v, "cmi.core.session_time"), Some("0001:02:05.50"));
        assert_eq!(value(&v, "cmi.core.exit"), Some("suspend"));
        let v = values_on_finish(Version::Scorm2004, 65.0);
        assert_eq!(value(&v, "cmi.session_time"), Some("PT0H1M5.00S"));
        let v = values_on_finish(Version::Scorm12, f64::NAN);
        assert_eq!(value(&v, "cmi.core.session_time"), Some("0000:00:00.00"));
    }

    #[test]
    fn comments_keep_the_newest_lines_within_the_limit() {
        let long = "x".repeat(3000);
        let once = comments_with("", &long);
        let twice = comments_with(&once, &long);
        assert_eq!(twice, long);
        assert_eq!(comments_with("a", "b"), "a\nb");
    }

    #[test]
    fn the_page_carries_the_set_and_the_course_escaped() {
        let package = Package {
            course: Course {
                version: Version::Scorm12,
                rule: PassRule::AllTried { mastery: 75 },
            },
            title: "Exercises <1> & \"2\"".to_owned(),
            lang: Lang::Fr,
            start: "v=1&l=exercises&n=2".to_owned(),
        };
        let page = package
            .page("<html><head><title>t</title></head><body></body></html>")
            .unwrap();
        assert!(page.contains(
            "<meta name=\"qp-start\" content=\"v=1&amp;l=exercises&amp;n=2\">\n  \
             <meta name=\"qp-course\" content=\"scorm=1.2&amp;pass=tried&amp;mastery=75\">\n</head>"
        ));
        assert_eq!(package.page("no head"), Err(PackageError::NotThePage));
        let manifest = package.manifest();
        assert!(manifest.contains("<title>Exercises &lt;1&gt; &amp; &quot;2&quot;</title>"));
        assert!(manifest.contains("adlcp:scormtype=\"sco\" href=\"index.html\""));
        assert!(manifest.contains("<adlcp:masteryscore>75</adlcp:masteryscore>"));
        let mut later = package.clone();
        later.course.version = Version::Scorm2004;
        let manifest = later.manifest();
        assert!(manifest.contains("adlcp:scormType=\"sco\""));
        assert!(manifest.contains("<imsss:minNormalizedMeasure>0.75</imsss:minNormalizedMeasure>"));
    }

    #[test]
    fn the_zip_lists_its_files_with_their_sizes_and_checksums() {
        let zip = zip_stored(&[("a.txt", b"hello"), ("b/c.html", b"")]);
        // Local header of the first file, then its name and its data.
        assert_eq!(&zip[..4], b"PK\x03\x04");
        assert_eq!(&zip[14..18], &crc32(b"hello").to_le_bytes());
        assert_eq!(&zip[30..35], b"a.txt");
        assert_eq!(&zip[35..40], b"hello");
        // The end record: two entries, the central directory right after the data.
        let end = zip.len() - 22;
        assert_eq!(&zip[end..end + 4], b"PK\x05\x06");
        assert_eq!(u16::from_le_bytes([zip[end + 10], zip[end + 11]]), 2);
        let central_at = u32::from_le_bytes(zip[end + 16..end + 20].try_into().unwrap()) as usize;
        assert_eq!(&zip[central_at..central_at + 4], b"PK\x01\x02");
    }
}
