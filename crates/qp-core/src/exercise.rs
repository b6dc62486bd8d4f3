//! Exercises with well-posed random numbers, and a checker that names the classic mistake
//! an answer matches.
//!
//! Every problem asks for a quaternion. For products −Q is a different number, so a wrong
//! sign is wrong; for rotations −Q is the same rotation (the double cover), so it is right.
//!
//! ```
//! use qp_core::exercise::{Kind, Mistake, Problem, Verdict};
//! let p = Problem::generate(Kind::Compose, 3);
//! assert_eq!(p.check(p.answer()), Verdict::Right);
//! assert_eq!(p.check(-p.answer()), Verdict::RightNegated);
//! let (q1, q2) = (p.operands[0], p.operands[1]);
//! assert_eq!(p.check(q1 * q2), Verdict::Wrong(Some(Mistake::ReversedOrder)));
//! ```

use crate::rng::SplitMix64;
use crate::{Quat, Unit, Vec3};

/// How close each component of a typed answer must be (answers are typed to 3 decimals).
pub const TOLERANCE: f64 = 2e-3;

/// The kinds of exercise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A product of two of i, j, k (ij, kj, ii, …).
    UnitProduct,
    /// A product Q·Q′ of two quaternions with small whole components.
    Product,
    /// The unit quaternion of a rotation given by an axis and an angle in degrees.
    AxisAngle,
    /// The quaternion of "R1, then R2", each given by an axis and an angle.
    Compose,
    /// Slerp half-way between two turns about one axis.
    Slerp,
}

impl Kind {
    /// Every kind, in the order the exercises list them.
    pub const ALL: [Self; 5] = [
        Self::UnitProduct,
        Self::Product,
        Self::AxisAngle,
        Self::Compose,
        Self::Slerp,
    ];

    /// Whether the answer is a rotation (so that −Q is the same answer).
    #[must_use]
    pub fn is_rotation(self) -> bool {
        matches!(self, Self::AxisAngle | Self::Compose | Self::Slerp)
    }
}

/// A classic mistake that a wrong answer matches exactly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mistake {
    /// The product in the other order (Q′·Q for Q·Q′; Q1·Q2 for "R1 then R2").
    ReversedOrder,
    /// i² = j² = k² = −1 taken as +1.
    SquareAsPlusOne,
    /// The scalar/vector product without the cross product V×V′.
    NoCrossProduct,
    /// Components multiplied one by one.
    ComponentWise,
    /// cos θ + sin θ N: the angle θ where the quaternion has θ/2 (Φ vs 2Φ).
    FullAngle,
    /// cos 2θ + sin 2θ N: the angle doubled instead of halved.
    DoubledAngle,
    /// The angle in degrees given to cos and sin as if in radians.
    DegreesAsRadians,
    /// The scalar written last, (x, y, z, w) for (w, x, y, z).
    ScalarLast,
    /// (q0 + q1)/2, the lerp left unnormalised: not a unit quaternion.
    NotNormalised,
    /// Slerp to −q1, the long way round.
    LongWay,
}

/// What the checker says of an answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The answer.
    Right,
    /// −Q for a rotation's Q: the same rotation.
    RightNegated,
    /// Not the answer, and the mistake it matches if any.
    Wrong(Option<Mistake>),
}

/// One exercise: its kind and its numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    /// The kind.
    pub kind: Kind,
    /// The quaternions the prompt shows: the two factors (unit products: two of i, j, k),
    /// or for rotations Q1 and Q2 (axis–angle: Q1 only, Q2 the identity; slerp: q0 and q1).
    pub operands: [Quat<f64>; 2],
    /// The rotations' unit axes (rotation kinds; unused otherwise).
    pub axes: [Vec3<f64>; 2],
    /// The rotations' angles, degrees (rotation kinds; unused otherwise).
    pub degrees: [f64; 2],
}

/// Whole-degree angles whose half-angle cosines and sines are tidy to type.
const ANGLES: [f64; 8] = [30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 180.0];

fn pick<T: Copy>(r: &mut SplitMix64, items: &[T]) -> T {
    items[(r.next_u64() % items.len() as u64) as usize]
}

fn axes() -> [Vec3<f64>; 6] {
    let s2 = std::f64::consts::FRAC_1_SQRT_2;
    let s3 = 1.0 / 3.0_f64.sqrt();
    [
        Vec3::X,
        Vec3::Y,
        Vec3::Z,
        Vec3::new(s2, s2, 0.0),
        Vec3::new(0.0, s2, -s2),
        Vec3::new(s3, s3, s3),
    ]
}

/// The quaternion cos(θ/2·k) + sin(θ/2·k)·N for an angle θ in degrees (k = 1: the right one).
fn turn(axis: Vec3<f64>, degrees: f64, half_factor: f64) -> Quat<f64> {
    let half = degrees.to_radians() / 2.0 * half_factor;
    Quat::from_scalar_vector(half.cos(), axis * half.sin())
}

/// Whether two quaternions agree to [`TOLERANCE`] in every component.
fn close(a: Quat<f64>, b: Quat<f64>) -> bool {
    (a - b).max_abs() <= TOLERANCE
}

impl Problem {
    /// The exercise of `kind` drawn from `seed` (the same seed gives the same numbers).
    #[must_use]
    pub fn generate(kind: Kind, seed: u64) -> Self {
        let mut r = SplitMix64::new(seed);
        let identity = Quat::identity();
        let mut problem = Self {
            kind,
            operands: [identity; 2],
            axes: [Vec3::Z; 2],
            degrees: [0.0; 2],
        };
        match kind {
            Kind::UnitProduct => {
                let units = [Unit::I, Unit::J, Unit::K];
                problem.operands = [
                    Quat::unit(pick(&mut r, &units)),
                    Quat::unit(pick(&mut r, &units)),
                ];
            }
            Kind::Product => {
                // Whole components in −3..=3, and factors that do not commute (V×V′ ≠ 0).
                loop {
                    let mut c = || (r.next_u64() % 7) as f64 - 3.0;
                    let a = Quat::new(c(), c(), c(), c());
                    let b = Quat::new(c(), c(), c(), c());
                    if a.vector().cross(b.vector()).length() > 0.5 {
                        problem.operands = [a, b];
                        break;
                    }
                }
            }
            Kind::AxisAngle => {
                problem.axes[0] = pick(&mut r, &axes());
                problem.degrees[0] = pick(&mut r, &ANGLES);
                problem.operands[0] = turn(problem.axes[0], problem.degrees[0], 1.0);
            }
            Kind::Compose => {
                // Two turns about different axes, so that the order matters.
                let all = axes();
                let first = (r.next_u64() % 3) as usize;
                let second = (first + 1 + (r.next_u64() % 2) as usize) % 3;
                problem.axes = [all[first], all[second]];
                problem.degrees = [
                    pick(&mut r, &[90.0, 180.0, 60.0]),
                    pick(&mut r, &[90.0, 120.0]),
                ];
                problem.operands = [
                    turn(problem.axes[0], problem.degrees[0], 1.0),
                    turn(problem.axes[1], problem.degrees[1], 1.0),
                ];
            }
            Kind::Slerp => {
                // Two turns about one axis, less than 180° apart: slerp's short way is the one
                // between them, and half-way is the mean angle (at 180° both ways are as short).
                let axis = pick(&mut r, &axes());
                let from = pick(&mut r, &[0.0, 30.0, 60.0, 90.0]);
                let to = from + pick(&mut r, &[60.0, 90.0, 120.0, 150.0]);
                problem.axes = [axis; 2];
                problem.degrees = [from, to];
                problem.operands = [turn(axis, from, 1.0), turn(axis, to, 1.0)];
            }
        }
        problem
    }

    /// The right answer.
    #[must_use]
    pub fn answer(&self) -> Quat<f64> {
        let [a, b] = self.operands;
        match self.kind {
            Kind::UnitProduct | Kind::Product => a * b,
            Kind::AxisAngle => a,
            // R1 then R2 is Q2·Q1.
            Kind::Compose => b * a,
            Kind::Slerp => crate::interp::slerp(a, b, 0.5, crate::Path::Shortest),
        }
    }

    /// The answers the classic mistakes give, in the order they are tried.
    fn mistakes(&self) -> Vec<(Mistake, Quat<f64>)> {
        let [a, b] = self.operands;
        let answer = self.answer();
        let mut out = Vec::new();
        match self.kind {
            Kind::UnitProduct => {
                out.push((Mistake::ReversedOrder, b * a));
                if close(a, b) {
                    out.push((Mistake::SquareAsPlusOne, Quat::identity()));
                }
            }
            Kind::Product => {
                out.push((Mistake::ReversedOrder, b * a));
                let (va, vb) = (a.vector(), b.vector());
                out.push((
                    Mistake::NoCrossProduct,
                    Quat::from_scalar_vector(a.w * b.w - va.dot(vb), vb * a.w + va * b.w),
                ));
                out.push((
                    Mistake::ComponentWise,
                    Quat::new(a.w * b.w, a.x * b.x, a.y * b.y, a.z * b.z),
                ));
            }
            Kind::Slerp => {
                out.push((Mistake::NotNormalised, (a + b) * 0.5));
                out.push((
                    Mistake::LongWay,
                    crate::interp::slerp(a, b, 0.5, crate::Path::Long),
                ));
                let [w, x, y, z] = answer.to_wxyz();
                out.push((Mistake::ScalarLast, Quat::new(x, y, z, w)));
            }
            Kind::AxisAngle | Kind::Compose => {
                if self.kind == Kind::Compose {
                    out.push((Mistake::ReversedOrder, a * b));
                } else {
                    let (axis, degrees) = (self.axes[0], self.degrees[0]);
                    out.push((Mistake::FullAngle, turn(axis, degrees, 2.0)));
                    out.push((Mistake::DoubledAngle, turn(axis, degrees, 4.0)));
                    // cos and sin of θ/2 with θ in degrees read as radians.
                    let half = degrees / 2.0;
                    out.push((
                        Mistake::DegreesAsRadians,
                        Quat::from_scalar_vector(half.cos(), axis * half.sin()),
                    ));
                }
                let [w, x, y, z] = answer.to_wxyz();
                out.push((Mistake::ScalarLast, Quat::new(x, y, z, w)));
            }
        }
        out
    }

    /// Right, or wrong with the mistake `typed` matches (a rotation's mistakes with either sign).
    #[must_use]
    pub fn check(&self, typed: Quat<f64>) -> Verdict {
        let answer = self.answer();
        if close(typed, answer) {
            return Verdict::Right;
        }
        let rotation = self.kind.is_rotation();
        if rotation && close(typed, -answer) {
            return Verdict::RightNegated;
        }
        let mistake = self
            .mistakes()
            .into_iter()
            .find(|&(_, wrong)| close(typed, wrong) || (rotation && close(typed, -wrong)))
            .map(|(m, _)| m);
        Verdict::Wrong(mistake)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_answer_is_right_and_every_mistake_is_named_for_every_kind_and_seed() {
        for kind in Kind::ALL {
            for seed in 0..2000 {
                let p = Problem::generate(kind, seed);
                assert_eq!(p.check(p.answer()), Verdict::Right, "{p:?}");
                let negated = if kind.is_rotation() {
                    Verdict::RightNegated
                } else {
                    Verdict::Wrong(None)
                };
                // −Q of a product is only a named mistake when a mistake gives it (i·i, …).
                if kind.is_rotation() || p.mistakes().iter().all(|(_, w)| !close(-p.answer(), *w)) {
                    assert_eq!(p.check(-p.answer()), negated, "{p:?}");
                }
                for (mistake, wrong) in p.mistakes() {
                    if close(wrong, p.answer()) || (kind.is_rotation() && close(wrong, -p.answer()))
                    {
                        // That mistake happens to give the answer here (i·i reversed, 180°…).
                        continue;
                    }
                    match p.check(wrong) {
                        Verdict::Wrong(Some(_)) => {}
                        other => panic!("{mistake:?} on {p:?} gave {other:?}"),
                    }
                }
                // An answer off by more than the tolerance is wrong.
                let off = p.answer() + Quat::new(0.01, 0.0, 0.0, 0.0);
                assert!(matches!(p.check(off), Verdict::Wrong(_)), "{p:?}");
            }
        }
    }

    #[test]
    fn the_classic_mistakes_by_name() {
        // ij = k; ji = −k is the reversed order; ii = −1, and +1 is the square taken as +1.
        let ij = Problem {
            kind: Kind::UnitProduct,
            operands: [Quat::unit(Unit::I), Quat::unit(Unit::J)],
            axes: [Vec3::Z; 2],
            degrees: [0.0; 2],
        };
        assert_eq!(ij.answer(), Quat::unit(Unit::K));
        assert_eq!(
            ij.check(-Quat::unit(Unit::K)),
            Verdict::Wrong(Some(Mistake::ReversedOrder))
        );
        let ii = Problem {
            operands: [Quat::unit(Unit::I); 2],
            ..ij
        };
        assert_eq!(
            ii.check(Quat::identity()),
            Verdict::Wrong(Some(Mistake::SquareAsPlusOne))
        );
        // 90° about z: Q = cos 45° + sin 45° k; cos 90° + sin 90° k = k is the full angle.
        let mut p = Problem::generate(Kind::AxisAngle, 0);
        p.axes[0] = Vec3::Z;
        p.degrees[0] = 90.0;
        p.operands[0] = turn(Vec3::Z, 90.0, 1.0);
        assert_eq!(
            p.check(Quat::unit(Unit::K)),
            Verdict::Wrong(Some(Mistake::FullAngle))
        );
        assert_eq!(
            p.check(-Quat::unit(Unit::K)),
            Verdict::Wrong(Some(Mistake::FullAngle))
        );
        let s = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(
            p.check(Quat::new(0.0, 0.0, s, s)),
            Verdict::Wrong(Some(Mistake::ScalarLast))
        );
        assert_eq!(
            p.check(Quat::new(45.0_f64.cos(), 0.0, 0.0, 45.0_f64.sin())),
            Verdict::Wrong(Some(Mistake::DegreesAsRadians))
        );
        assert_eq!(p.check(Quat::new(0.3, 0.1, 0.2, 0.4)), Verdict::Wrong(None));
        // Slerp from 0° to 90° about z: half-way is 45°; the plain average is not unit, and
        // the long way round ends half-way at 225°.
        let slerp = Problem {
            kind: Kind::Slerp,
            operands: [Quat::identity(), turn(Vec3::Z, 90.0, 1.0)],
            axes: [Vec3::Z; 2],
            degrees: [0.0, 90.0],
        };
        assert!(close(slerp.answer(), turn(Vec3::Z, 45.0, 1.0)));
        let average = (Quat::identity() + turn(Vec3::Z, 90.0, 1.0)) * 0.5;
        assert_eq!(
            slerp.check(average),
            Verdict::Wrong(Some(Mistake::NotNormalised))
        );
        assert_eq!(
            slerp.check(turn(Vec3::Z, 225.0, 1.0)),
            Verdict::Wrong(Some(Mistake::LongWay))
        );
    }
}
