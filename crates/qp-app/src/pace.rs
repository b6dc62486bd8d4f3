//! Quality from the frames: while the 3D views animate, the time between frames decides
//! whether they are drawn at full or reduced quality. An adapter's name cannot: `WebKit` calls
//! every adapter "Apple GPU", a software rasteriser too.

/// A median frame above this lowers the quality, in seconds (under 25 frames per second).
pub const SLOW_FRAME: f64 = 0.040;
/// A median frame below this, at the reduced quality slow frames chose, raises it again
/// once, in seconds (50 frames per second or more: full quality may have room).
pub const FAST_FRAME: f64 = 0.020;
/// How long the views animate before the frames are judged, in seconds.
pub const WINDOW: f64 = 2.0;
/// A gap longer than this is not a frame of an animation (a background tab, a breakpoint).
const GAP: f64 = 0.5;

/// What the frames said.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// Slow at full quality: reduced.
    Slow {
        /// The median time between frames, in seconds.
        median: f64,
    },
    /// Fast at the reduced quality slow frames chose: full again.
    Fast {
        /// The median time between frames, in seconds.
        median: f64,
    },
}

impl Verdict {
    /// Whether the views are drawn at reduced quality after this verdict.
    #[must_use]
    pub fn reduced(self) -> bool {
        matches!(self, Self::Slow { .. })
    }

    /// The median time between frames that decided, in milliseconds.
    #[must_use]
    pub fn median_ms(self) -> f64 {
        match self {
            Self::Slow { median } | Self::Fast { median } => median * 1000.0,
        }
    }
}

/// Watches the time between the frames of an animation (see the module's documentation).
#[derive(Clone, Debug, Default)]
pub struct Pace {
    /// The intervals of the current window, in seconds.
    intervals: Vec<f64>,
    /// When the last animated frame began, in seconds.
    last: Option<f64>,
    /// The latest verdict.
    verdict: Option<Verdict>,
    /// How many times slow frames lowered the quality: the second time is final (raising
    /// again would only lower again).
    lowered: u8,
}

impl Pace {
    /// Notes a frame that began at `time` (seconds), whether the views are animating in it,
    /// and whether the adapter's name says it draws in software; returns a new verdict when
    /// this frame ends a window that changes the quality. A software adapter's name is
    /// trusted (full quality there is slower by construction); a hardware name is not (`WebKit`
    /// gives every adapter one).
    pub fn frame(&mut self, time: f64, animating: bool, named_software: bool) -> Option<Verdict> {
        let judged = !named_software && self.lowered < 2;
        if !animating || !judged {
            // A pause ends the window: only frames of one animation are judged together.
            self.last = None;
            self.intervals.clear();
            return None;
        }
        let last = self.last.replace(time);
        let interval = time - last?;
        if !(0.0..=GAP).contains(&interval) {
            self.intervals.clear();
            return None;
        }
        self.intervals.push(interval);
        if self.intervals.iter().sum::<f64>() < WINDOW {
            return None;
        }
        let median = median(&mut self.intervals);
        self.intervals.clear();
        let reduced = self.verdict.is_some_and(Verdict::reduced);
        let verdict = match (reduced, median) {
            (false, m) if m > SLOW_FRAME => {
                self.lowered += 1;
                Verdict::Slow { median }
            }
            (true, m) if m < FAST_FRAME => Verdict::Fast { median },
            _ => return None,
        };
        self.verdict = Some(verdict);
        Some(verdict)
    }

    /// The latest verdict that changed the quality, if any.
    #[must_use]
    pub fn verdict(&self) -> Option<Verdict> {
        self.verdict
    }
}

/// The median of `values` (reordered), which is not empty.
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let mid = values.len() / 2;
    if values.len().is_multiple_of(2) {
        f64::midpoint(values[mid - 1], values[mid])
    } else {
        values[mid]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Frames `dt` apart for `seconds`, from `start`; the verdicts given on the way.
    fn play(pace: &mut Pace, start: f64, dt: f64, seconds: f64, software: bool) -> Vec<Verdict> {
        let mut verdicts = Vec::new();
        let frames = (seconds / dt).round() as usize;
        for k in 0..=frames {
            verdicts.extend(pace.frame(start + k as f64 * dt, true, software));
        }
        verdicts
    }

    #[test]
    fn slow_frames_lower_the_quality_fast_ones_raise_it_once_and_the_second_lowering_is_final() {
        let mut pace = Pace::default();
        assert!(play(&mut pace, 0.0, 0.050, 1.9, false).is_empty());
        let verdicts = play(&mut pace, 1.95, 0.050, 0.3, false);
        assert_eq!(verdicts.len(), 1, "{verdicts:?}");
        assert!(verdicts[0].reduced());
        assert!((verdicts[0].median_ms() - 50.0).abs() < 1e-6);
        // Reduced, then fast: full again.
        let verdicts = play(&mut pace, 5.0, 0.010, 2.5, false);
        assert_eq!(verdicts.len(), 1, "{verdicts:?}");
        assert!(!verdicts[0].reduced());
        // Slow again: reduced, and fast frames no longer raise it.
        assert!(play(&mut pace, 10.0, 0.1, 2.5, false)[0].reduced());
        assert!(play(&mut pace, 20.0, 0.010, 5.0, false).is_empty());
        assert!(pace.verdict().is_some_and(Verdict::reduced));
    }

    #[test]
    fn a_software_adapter_s_name_is_trusted_whatever_the_frames() {
        let mut pace = Pace::default();
        assert!(play(&mut pace, 0.0, 1.0 / 60.0, 5.0, true).is_empty());
        assert!(play(&mut pace, 10.0, 0.1, 5.0, true).is_empty());
        assert_eq!(pace.verdict(), None);
    }

    #[test]
    fn frames_in_between_change_nothing() {
        let mut pace = Pace::default();
        assert!(play(&mut pace, 0.0, 0.030, 10.0, false).is_empty());
        assert!(play(&mut pace, 20.0, 1.0 / 60.0, 10.0, false).is_empty());
        assert_eq!(pace.verdict(), None);
        // Reduced by slow frames, frames of 30 ms do not raise it.
        assert!(play(&mut pace, 40.0, 0.050, 2.5, false)[0].reduced());
        assert!(play(&mut pace, 50.0, 0.030, 10.0, false).is_empty());
    }

    #[test]
    fn pauses_and_long_gaps_are_not_frames() {
        let mut pace = Pace::default();
        // Frames of 50 ms with a 0.2 s pause in between, then a 3 s gap: never two seconds
        // of one animation.
        for k in 0..30 {
            assert_eq!(pace.frame(f64::from(k) * 0.050, true, false), None);
        }
        assert_eq!(pace.frame(1.6, false, false), None);
        for k in 0..30 {
            assert_eq!(pace.frame(1.8 + f64::from(k) * 0.050, true, false), None);
        }
        assert_eq!(pace.frame(6.0, true, false), None);
        assert_eq!(pace.verdict(), None);
        // A clock going back (a test harness, a tab restored) is no frame either.
        assert_eq!(pace.frame(5.0, true, false), None);
    }
}
