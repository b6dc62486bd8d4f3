//! What a lesson is: the [`Lesson`] trait the app drives, what it gets each frame, and the
//! helpers every lesson shares. The lessons themselves and their registry are in
//! [`crate::lessons`], which nothing here depends on.

use qp_render::OrbitCamera;

use crate::command::Command;
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::shortcuts::Shortcuts;
use crate::timeline::Timeline;

/// What a lesson gets from the app for drawing.
pub struct LessonContext<'a> {
    /// The current language's strings.
    pub s: &'static Strings,
    /// Whether a GPU renderer is installed (false: show a message instead of 3D).
    pub has_renderer: bool,
    /// Seconds since the previous frame (clamped, so a background tab does not jump).
    pub dt: f32,
    /// Keyboard shortcuts this frame, already filtered (none while a text field has focus).
    pub keys: Shortcuts,
    /// The phone's layout: the picture on top, the side panel's controls in a sheet below.
    pub phone: bool,
    /// Marker to keep the struct extensible without breaking lessons.
    pub _marker: std::marker::PhantomData<&'a ()>,
}

/// What the registry line of a lesson says of it (`lessons!` in `lessons/mod.rs` implements
/// it): its id, its title, and its animation when it has one.
pub trait Registered {
    /// A stable identifier (used in links).
    fn id(&self) -> &'static str;

    /// The title shown in the lesson list.
    fn title(&self, s: &'static Strings) -> &'static str;

    /// The lesson's animation, if it has one; [`Lesson`]'s defaults play, step and seek it.
    fn timeline(&self) -> Option<&Timeline> {
        None
    }

    /// The same, to change it.
    fn timeline_mut(&mut self) -> Option<&mut Timeline> {
        None
    }
}

/// One lesson of the playground.
pub trait Lesson: Registered {
    /// Controls and numbers, shown in the side panel.
    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>);

    /// The 3D view(s), shown in the central panel.
    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>);

    /// What the embed's strip calls the timeline's t.
    fn timeline_label(&self, _s: &'static Strings) -> &'static str {
        "t"
    }

    /// Advances animations by `cx.dt`; returns true while something moves (so the app keeps repainting).
    fn tick(&mut self, cx: &LessonContext<'_>) -> bool {
        self.timeline_mut().is_some_and(|t| t.tick(cx.dt))
    }

    /// Starts or stops the lesson's animation (used by the page's benchmark mode and by hosts).
    fn set_playing(&mut self, playing: bool) {
        if let Some(t) = self.timeline_mut() {
            t.playing = playing;
        }
    }

    /// Obeys a keyboard or host command (never Reset: the app's, see [`Command::Reset`]).
    fn command(&mut self, command: Command) {
        if let Some(t) = self.timeline_mut() {
            t.command(command);
        }
    }

    /// Visits every piece of state a share link carries (see [`crate::link`]).
    ///
    /// Called to write, to read and to randomise: after it returns, derived state must
    /// agree with the visited fields.
    fn visit_link(&mut self, v: &mut dyn Visitor);

    /// The few values an embed's overlay shows over the picture (`vals=1`), one line each.
    fn key_values(&self, _s: &'static Strings) -> Vec<egui::RichText> {
        Vec::new()
    }

    /// Whether the lesson has an animation at all (calculators and tables do not).
    fn animates(&self) -> bool {
        self.timeline().is_some()
    }
}

fn open_lesson_id() -> egui::Id {
    egui::Id::unique("qp_open_lesson")
}

/// Asks the app to open the lesson titled `title` in the page's language after this frame
/// (a hint's "see the … lesson"): the app, which holds the registry, finds it.
pub fn open_lesson(ctx: &egui::Context, title: &'static str) {
    ctx.data_mut(|d| d.insert_temp(open_lesson_id(), Some(title)));
}

/// The title of the lesson a lesson asked to open this frame, if any (taken once).
pub(crate) fn take_open_lesson(ctx: &egui::Context) -> Option<&'static str> {
    ctx.data_mut(|d| d.remove_temp::<Option<&'static str>>(open_lesson_id()))
        .flatten()
}

/// The camera of a viewport as a link stores it (`key` = yaw, pitch, distance).
pub fn visit_camera(v: &mut dyn Visitor, key: &'static str, camera: &mut OrbitCamera) {
    let mut c = [camera.yaw, camera.pitch, camera.distance];
    v.floats(key, &mut c, -7.0..=OrbitCamera::DISTANCE_MAX);
    // Per component, the viewport's own limits (a yaw beyond ±2π is still the same view).
    camera.yaw = c[0].clamp(-7.0, 7.0);
    camera.pitch = c[1].clamp(-OrbitCamera::PITCH_LIMIT, OrbitCamera::PITCH_LIMIT);
    camera.distance = c[2].clamp(OrbitCamera::DISTANCE_MIN, OrbitCamera::DISTANCE_MAX);
}
