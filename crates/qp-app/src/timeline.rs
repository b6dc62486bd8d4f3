//! Animation controls shared by every lesson: play/pause, speed, scrub, loop, step.

use crate::command::Command;
use crate::i18n::Strings;
use crate::link::Visitor;

/// A time parameter running over `[0, end]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Timeline {
    /// Current time, in lesson units (e.g. t of an interpolation, or phases of a composition).
    pub t: f32,
    /// Length of the timeline in the same units.
    pub end: f32,
    /// Whether time advances.
    pub playing: bool,
    /// Lesson units per second.
    pub speed: f32,
    /// Start again at 0 after the end (otherwise stop there).
    pub looping: bool,
    /// Size of one step (arrow keys, step buttons).
    pub step: f32,
}

impl Timeline {
    /// A paused timeline over `[0, end]`, advancing `speed` units per second when played.
    #[must_use]
    pub fn new(end: f32, speed: f32, step: f32) -> Self {
        Self {
            t: 0.0,
            end,
            playing: false,
            speed,
            looping: true,
            step,
        }
    }

    /// Obeys a command from the keyboard or the host page (reset is the lesson's job).
    pub fn command(&mut self, command: Command) {
        match command {
            Command::TogglePlay => self.toggle(),
            Command::Play => {
                if !self.playing {
                    self.toggle();
                }
            }
            Command::Pause => self.playing = false,
            Command::Seek(t) => {
                self.playing = false;
                if t.is_finite() {
                    self.t = t.clamp(0.0, self.end);
                }
            }
            Command::Step(n) => self.step_marks(n),
            Command::Reset => {}
        }
    }

    /// The timeline's part of a share link: t, play state, speed, loop.
    pub fn visit_link(&mut self, v: &mut dyn Visitor) {
        v.float("t", &mut self.t, 0.0..=self.end);
        v.flag("p", &mut self.playing);
        v.float("sp", &mut self.speed, 0.05..=2.0);
        v.flag("lp", &mut self.looping);
    }

    /// Advances by `dt` seconds; returns true while playing.
    pub fn tick(&mut self, dt: f32) -> bool {
        if self.playing {
            let next = self.t + self.speed * dt;
            if next > self.end {
                if self.looping {
                    self.t = next - self.end * (next / self.end).floor();
                } else {
                    self.t = self.end;
                    self.playing = false;
                }
            } else {
                self.t = next;
            }
        }
        if !self.t.is_finite() {
            self.t = 0.0;
        }
        self.playing
    }

    /// Play / pause; playing from the end of a non-looping timeline starts again from 0.
    pub fn toggle(&mut self) {
        if !self.playing && !self.looping && self.t >= self.end {
            self.t = 0.0;
        }
        self.playing = !self.playing;
    }

    /// Moves by `delta` (clamped to the timeline) and pauses.
    pub fn step_by(&mut self, delta: f32) {
        self.playing = false;
        self.t = (self.t + delta).clamp(0.0, self.end);
    }

    /// Moves `n` steps to the next (or, for n < 0, previous) multiple of the step, and pauses:
    /// from between two marks, one step reaches the nearer mark in that direction.
    pub fn step_marks(&mut self, n: i32) {
        self.playing = false;
        if n == 0 || self.step.is_nan() || self.step <= 0.0 {
            return;
        }
        // A tolerance of a thousandth of a step: t = 0.999 999 is at the mark 1.
        let at = self.t / self.step;
        let mark = if n > 0 {
            (at + 1e-3).floor() + n as f32
        } else {
            (at - 1e-3).ceil() + n as f32
        };
        self.t = (mark * self.step).clamp(0.0, self.end);
    }

    /// The play/pause, step, scrub, speed and loop controls.
    pub fn ui(&mut self, ui: &mut egui::Ui, s: &Strings, t_label: &str) {
        ui.horizontal_wrapped(|ui| {
            let label = if self.playing { s.pause } else { s.play };
            if ui.button(label).clicked() {
                self.toggle();
            }
            if ui
                .button(s.step_back)
                .on_hover_text(s.step_back_hint)
                .clicked()
            {
                self.step_marks(-1);
            }
            if ui
                .button(s.step_forward)
                .on_hover_text(s.step_forward_hint)
                .clicked()
            {
                self.step_marks(1);
            }
            ui.checkbox(&mut self.looping, s.looping);
        });
        crate::num::add(
            ui,
            s,
            crate::num::slider(s, &mut self.t, 0.0..=self.end)
                .text(t_label)
                .max_decimals(3),
        );
        crate::num::add(
            ui,
            s,
            crate::num::slider(s, &mut self.speed, 0.05..=2.0)
                .logarithmic(true)
                .text(s.speed)
                .max_decimals(2),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loops_and_stops() {
        let mut tl = Timeline::new(1.0, 1.0, 0.1);
        tl.playing = true;
        tl.tick(1.25);
        assert!((tl.t - 0.25).abs() < 1e-6);
        tl.looping = false;
        tl.tick(2.0);
        assert!((tl.t - 1.0).abs() < 1e-6 && !tl.playing);
        tl.toggle();
        assert!(tl.playing && tl.t == 0.0);
    }

    #[test]
    fn steps_go_to_the_next_mark() {
        let mut tl = Timeline::new(3.0, 1.0, 1.0);
        tl.t = 0.4;
        tl.command(Command::Step(1));
        assert!((tl.t - 1.0).abs() < 1e-6);
        tl.command(Command::Step(1));
        assert!((tl.t - 2.0).abs() < 1e-6);
        tl.t = 1.5;
        tl.command(Command::Step(-1));
        assert!((tl.t - 1.0).abs() < 1e-6);
        tl.command(Command::Step(-1));
        assert!(tl.t.abs() < 1e-6);
        tl.command(Command::Step(5));
        assert!((tl.t - 3.0).abs() < 1e-6);
    }

    #[test]
    fn steps_pause_and_clamp() {
        let mut tl = Timeline::new(1.0, 1.0, 0.3);
        tl.playing = true;
        tl.command(Command::Step(-1));
        assert!(!tl.playing && tl.t == 0.0);
        tl.command(Command::Seek(f32::NAN));
        assert!(tl.t.abs() < f32::EPSILON);
        tl.command(Command::Seek(7.0));
        assert!((tl.t - 1.0).abs() < f32::EPSILON);
    }
}
