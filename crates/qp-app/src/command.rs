//! What the keyboard and the host page can ask of the current lesson.

/// An order from the keyboard or from the host page (the postMessage API).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// Play if paused, pause if playing.
    TogglePlay,
    /// Start the animation.
    Play,
    /// Stop the animation where it is.
    Pause,
    /// Go to this time of the lesson's timeline (and pause).
    Seek(f32),
    /// Move by this many steps (negative: back) and pause.
    Step(i32),
    /// Back to the state the lesson was opened with: the app obeys it (the link it was opened
    /// from, else the lesson's defaults) and never passes it to a lesson.
    Reset,
}
