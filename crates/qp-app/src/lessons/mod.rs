//! The lessons: one file each, implementing [`Lesson`], registered once in [`registry`].

mod common;

pub use common::take_worst_unit_error;

use crate::lesson::Lesson;

/// Declares each lesson's module and lists the lessons in `registry()`: one line per lesson.
macro_rules! lessons {
    ($($module:ident::$lesson:ident),+ $(,)?) => {
        $(mod $module;)+

        /// Every lesson, in the order the side panel lists them.
        #[must_use]
        pub fn registry() -> Vec<Box<dyn Lesson>> {
            vec![$(Box::new($module::$lesson::default())),+]
        }
    };
}

// Adding a lesson is one line here (its file `lessons/<module>.rs`, its strings in i18n.rs).
lessons! {
    complex2d::ComplexLesson,
    algebra::AlgebraLesson,
    rotation::RotationLesson,
    polar::PolarLesson,
    composition::CompositionLesson,
    interpolation::InterpolationLesson,
    represent::RepresentLesson,
    sphere3::Sphere3Lesson,
    cost::CostLesson,
    stability::StabilityLesson,
    exercises::ExercisesLesson,
}
