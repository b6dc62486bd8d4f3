//! The lessons: one file each, implementing [`Lesson`], registered once in [`registry`].

mod common;

pub use common::take_worst_unit_error;

use crate::i18n::Strings;
use crate::lesson::{Lesson, Registered};

/// Declares each lesson's module, says its id, its title (a field of [`Strings`]) and its
/// animation (a [`crate::timeline::Timeline`] field, for the lessons that play), and lists
/// the lessons in `registry()`: one line per lesson.
macro_rules! lessons {
    ($($module:ident::$lesson:ident: $id:literal, $title:ident $(, $timeline:ident)?;)+) => {
        $(
            mod $module;

            impl Registered for $module::$lesson {
                fn id(&self) -> &'static str {
                    $id
                }

                fn title(&self, s: &'static Strings) -> &'static str {
                    s.$title
                }

                $(
                    fn timeline(&self) -> Option<&crate::timeline::Timeline> {
                        Some(&self.$timeline)
                    }

                    fn timeline_mut(&mut self) -> Option<&mut crate::timeline::Timeline> {
                        Some(&mut self.$timeline)
                    }
                )?
            }
        )+

        /// Every lesson, in the order the side panel lists them.
        #[must_use]
        pub fn registry() -> Vec<Box<dyn Lesson>> {
            vec![$(Box::new($module::$lesson::default())),+]
        }
    };
}

// Adding a lesson is one line here: its file `lessons/<module>.rs`, its link id, its title,
// `timeline` when it plays (its strings in i18n.rs).
lessons! {
    complex2d::ComplexLesson: "complex", complex_title, timeline;
    algebra::AlgebraLesson: "algebra", algebra_title;
    rotation::RotationLesson: "rotate", rotation_title, timeline;
    polar::PolarLesson: "polar", polar_title;
    composition::CompositionLesson: "compose", composition_title, timeline;
    interpolation::InterpolationLesson: "interpolate", interpolation_title, timeline;
    represent::RepresentLesson: "represent", represent_title, timeline;
    sphere3::Sphere3Lesson: "sphere3", sphere3_title, timeline;
    cost::CostLesson: "cost", cost_title;
    stability::StabilityLesson: "stability", stability_title;
    exercises::ExercisesLesson: "exercises", ex_title;
}
