//! Between the exercises lesson and the course's platform: the Checks a lesson records, the
//! package a teacher asks for, and whether the page reports to a course. The page shell
//! (`qp-web`) takes the first two each frame and says the third.

use crate::i18n::Lang;
use crate::scorm::{Checked, Course, Package};

/// Whether the page reports to a course.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Connection {
    /// An ordinary page: no course to report to.
    #[default]
    None,
    /// A package's page, talking to its platform: every Check is recorded.
    Connected,
    /// A package's page that found no platform (opened from disk, or the platform's
    /// run-time failed): a plain set, nothing recorded.
    NotConnected,
}

/// A teacher's request for a package of the set shown.
#[derive(Clone, Debug, PartialEq)]
pub struct PackageRequest {
    /// The SCORM version and the pass rule the teacher chose.
    pub course: Course,
    /// The lesson the package opens (the exercises).
    pub lesson: &'static str,
    /// Its link fields that differ from its defaults, without the answers (`&n=2&seed=7…`,
    /// as [`crate::link::encode_changes`] writes them).
    pub changes: String,
}

impl PackageRequest {
    /// The package of this set, its page and title in `lang`.
    #[must_use]
    pub fn package(&self, lang: Lang) -> Package {
        Package {
            course: self.course,
            title: lang.strings().ex_scorm_title.to_owned(),
            lang,
            start: format!(
                "{}{}",
                crate::link::lesson_fragment(self.lesson, lang),
                self.changes
            ),
        }
    }
}

/// What became of the last package asked for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PackageStatus {
    /// Being made (the single-file page is being fetched).
    Making,
    /// Saved, under this file name.
    Saved(String),
    /// Not made, and why.
    Failed(String),
}

#[derive(Clone, Default)]
struct State {
    checks: Vec<Checked>,
    request: Option<PackageRequest>,
    status: Option<PackageStatus>,
    connection: Connection,
}

fn with<R>(ctx: &egui::Context, f: impl FnOnce(&mut State) -> R) -> R {
    ctx.data_mut(|d| f(d.get_temp_mut_or_default::<State>(egui::Id::unique("qp course"))))
}

/// Records a Check for the course (the page reports it when it is connected).
pub fn record(ctx: &egui::Context, checked: Checked) {
    with(ctx, |s| {
        if s.connection == Connection::Connected {
            s.checks.push(checked);
        }
    });
}

/// The Checks recorded since the last call.
#[must_use]
pub fn take_checks(ctx: &egui::Context) -> Vec<Checked> {
    with(ctx, |s| std::mem::take(&mut s.checks))
}

/// Asks the page for a package of the set.
pub fn request_package(ctx: &egui::Context, request: PackageRequest) {
    with(ctx, |s| {
        s.request = Some(request);
        s.status = Some(PackageStatus::Making);
    });
}

/// The package asked for, if any (taken once).
#[must_use]
pub fn take_package_request(ctx: &egui::Context) -> Option<PackageRequest> {
    with(ctx, |s| s.request.take())
}

/// Says what became of the package asked for.
pub fn set_package_status(ctx: &egui::Context, status: PackageStatus) {
    with(ctx, |s| s.status = Some(status));
    ctx.request_repaint();
}

/// What became of the last package asked for, if one was.
#[must_use]
pub fn package_status(ctx: &egui::Context) -> Option<PackageStatus> {
    with(ctx, |s| s.status.clone())
}

/// Says whether the page reports to a course.
pub fn set_connection(ctx: &egui::Context, connection: Connection) {
    with(ctx, |s| s.connection = connection);
    ctx.request_repaint();
}

/// Whether the page reports to a course.
#[must_use]
pub fn connection(ctx: &egui::Context) -> Connection {
    with(ctx, |s| s.connection.clone())
}
