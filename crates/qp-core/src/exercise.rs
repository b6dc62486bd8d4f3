//! Exercises with well-posed random numbers, and a checker that names the classic mistake
//! an answer matches.
//!
//! An answer is up to four typed numbers whose meaning is the kind's [`Form`]: a quaternion,
//! an axis and an angle, Euler angles, yes or no, operation counts, or a pick among three
//! pictures. For products −Q is a different number, so a wrong sign is wrong; for rotations
//! −Q is the same rotation (the double cover), so it is right.
//!
//! ```
//! use qp_core::exercise::{Kind, Mistake, Problem, Verdict};
//! let p = Problem::generate(Kind::Compose, 3);
//! assert_eq!(p.check(p.answer()), Verdict::Right);
//! let [w, x, y, z] = p.answer();
//! assert_eq!(p.check([-w, -x, -y, -z]), Verdict::RightNegated);
//! let (q1, q2) = (p.operands[0], p.operands[1]);
//! assert_eq!(p.check((q1 * q2).to_wxyz()), Verdict::Wrong(Some(Mistake::ReversedOrder)));
//! ```

use crate::cost::{CostGroup, cost_table};
use crate::euler::EulerSequence;
use crate::interp::{Path, euler_lerp, rotation_angle_between, slerp};
use crate::rng::SplitMix64;
use crate::{Mat3, Quat, Unit, Vec3};

/// How close each component of a typed answer must be (answers are typed to 3 decimals).
pub const TOLERANCE: f64 = 2e-3;

/// How far, in degrees, a rotation given by an axis and an angle or by Euler angles may be
/// from the one asked (an axis typed as (1, 1, 0) is normalised first).
pub const TOLERANCE_DEGREES: f64 = 1.0;

/// The kinds of exercise, in the order links list them (new kinds go at the end).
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
    /// An axis N and an angle 2Φ that take the aeroplane onto a ghost.
    ReachGhost,
    /// Which of three pictures is "R1, then R2".
    PickComposition,
    /// Which of three paths between two orientations is slerp's.
    PickSlerpPath,
    /// The unit quaternion of a rotation matrix.
    FromMatrix,
    /// The Euler angles, in another convention, of turns given in one.
    Euler,
    /// Whether a 3×3 matrix is a rotation.
    IsRotation,
    /// The multiplications and additions of a row of the lecture's cost tables.
    Cost,
}

/// What the typed numbers of an answer mean.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// A quaternion (w, x, y, z).
    Quat,
    /// An axis (x, y, z), any non-zero length, and an angle in degrees.
    AxisDegrees,
    /// Three Euler angles in degrees.
    EulerDegrees,
    /// 1 for yes, 2 for no (0: nothing chosen).
    YesNo,
    /// Multiplications, then additions.
    Counts,
    /// 1, 2 or 3 for A, B or C (0: nothing chosen).
    Choice,
}

impl Form {
    /// How many numbers the answer has (the rest of the four are unused).
    #[must_use]
    pub fn numbers(self) -> usize {
        match self {
            Self::Quat | Self::AxisDegrees => 4,
            Self::EulerDegrees => 3,
            Self::Counts => 2,
            Self::YesNo | Self::Choice => 1,
        }
    }

    /// Whether the answer is a choice among buttons rather than typed numbers.
    #[must_use]
    pub fn is_choice(self) -> bool {
        matches!(self, Self::YesNo | Self::Choice)
    }
}

impl Kind {
    /// The kind's name where a record outlives the page (a course's interaction ids): it
    /// never changes, whatever the kinds' order or wording.
    #[must_use]
    pub fn id(self) -> &'static str {
        match self {
            Self::UnitProduct => "unit-product",
            Self::Product => "product",
            Self::AxisAngle => "axis-angle",
            Self::Compose => "compose",
            Self::Slerp => "slerp",
            Self::ReachGhost => "reach-ghost",
            Self::PickComposition => "pick-composition",
            Self::PickSlerpPath => "pick-slerp-path",
            Self::FromMatrix => "from-matrix",
            Self::Euler => "euler",
            Self::IsRotation => "is-rotation",
            Self::Cost => "cost",
        }
    }

    /// Every kind, in link order.
    pub const ALL: [Self; 12] = [
        Self::UnitProduct,
        Self::Product,
        Self::AxisAngle,
        Self::Compose,
        Self::Slerp,
        Self::ReachGhost,
        Self::PickComposition,
        Self::PickSlerpPath,
        Self::FromMatrix,
        Self::Euler,
        Self::IsRotation,
        Self::Cost,
    ];

    /// Whether the answer is a rotation's quaternion (so that −Q is the same answer).
    #[must_use]
    pub fn is_rotation(self) -> bool {
        matches!(
            self,
            Self::AxisAngle | Self::Compose | Self::Slerp | Self::FromMatrix
        )
    }

    /// What the answer's numbers mean.
    #[must_use]
    pub fn form(self) -> Form {
        match self {
            Self::UnitProduct
            | Self::Product
            | Self::AxisAngle
            | Self::Compose
            | Self::Slerp
            | Self::FromMatrix => Form::Quat,
            Self::ReachGhost => Form::AxisDegrees,
            Self::Euler => Form::EulerDegrees,
            Self::IsRotation => Form::YesNo,
            Self::Cost => Form::Counts,
            Self::PickComposition | Self::PickSlerpPath => Form::Choice,
        }
    }
}

/// What one of the three pictures of a pick exercise shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pick {
    /// R1 then R2: Q2·Q1.
    Composed,
    /// R2 then R1: Q1·Q2.
    Reversed,
    /// R1 alone.
    FirstOnly,
    /// Slerp, the shorter arc.
    Slerp,
    /// Slerp to −q1, the longer arc.
    LongWay,
    /// Each Euler angle interpolated on its own (intrinsic ZYX).
    EulerAngles,
}

/// What a matrix of an "is it a rotation?" exercise is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatrixCase {
    /// A rotation.
    Rotation,
    /// A rotation with one column negated: orthogonal, determinant −1.
    Reflection,
    /// A rotation with one column scaled: the columns are not unit.
    Scaled,
    /// A rotation with a column plus half of another: the columns are not orthogonal.
    Sheared,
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
    /// Half the rotation's angle: Φ typed where the aeroplane turns by 2Φ.
    HalfAngle,
    /// The inverse rotation: the other way round the axis.
    Inverse,
    /// An angle asked in degrees typed in radians.
    RadiansTyped,
    /// R1 alone, without R2.
    OneTurnOnly,
    /// The path of Euler angles interpolated one by one.
    EulerPath,
    /// The matrix read transposed: the inverse rotation, Q*.
    Transposed,
    /// The angles of the other convention: intrinsic and extrinsic swapped, order kept.
    ConventionSwapped,
    /// Orthogonal with determinant −1: a mirror, not a rotation.
    Reflection,
    /// Columns not orthonormal: not a rotation.
    NotOrthonormal,
    /// Multiplications and additions swapped.
    SwappedCounts,
    /// The counts of another method of the same table.
    OtherMethod,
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
    /// or for rotations Q1 and Q2 (a single rotation: Q1 only, Q2 the identity; slerp and
    /// its paths: q0 and q1).
    pub operands: [Quat<f64>; 2],
    /// The rotations' unit axes (rotation kinds; unused otherwise).
    pub axes: [Vec3<f64>; 2],
    /// The rotations' angles, degrees (rotation kinds; unused otherwise).
    pub degrees: [f64; 2],
    /// The matrix shown ([`Kind::FromMatrix`], [`Kind::IsRotation`]).
    pub matrix: Mat3<f64>,
    /// What the matrix of [`Kind::IsRotation`] is.
    pub matrix_case: MatrixCase,
    /// The convention [`Kind::Euler`] gives its turns in; the answer is asked in
    /// [`EulerSequence::reversed`].
    pub given: EulerSequence,
    /// The angles of those turns, degrees.
    pub euler_degrees: [f64; 3],
    /// What pictures A, B and C show (pick kinds).
    pub picks: [Pick; 3],
    /// The `function` of the cost-table row asked ([`Kind::Cost`]).
    pub cost_function: &'static str,
}

/// Whole-degree angles whose half-angle cosines and sines are tidy to type.
const ANGLES: [f64; 8] = [30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 180.0];

/// The cost-table rows a cost exercise asks about: the lecture's, one per distinct method
/// (the scalar/vector form of the product counts as the product).
pub const COST_FUNCTIONS: [&str; 5] = [
    crate::cost::MAT3_MUL_MAT3,
    crate::cost::QUAT_MUL_QUAT,
    crate::cost::MAT3_MUL_VEC3,
    "Quat::to_mat3 + Mat3::mul_vec3",
    "AxisAngle::rotate_textbook",
];

/// How far the Euler-angle path of a pick exercise strays from slerp's at least, degrees
/// (less and the two pictures are hard to tell apart).
const MIN_BEND_DEGREES: f64 = 12.0;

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

/// Whether two rotations are within [`TOLERANCE_DEGREES`] of each other.
fn same_turn(a: Quat<f64>, b: Quat<f64>) -> bool {
    rotation_angle_between(a, b).to_degrees() <= TOLERANCE_DEGREES
}

/// The rotation of an axis (any non-zero length) and an angle in degrees, if there is one.
fn axis_degrees(typed: [f64; 4]) -> Option<Quat<f64>> {
    let axis = Vec3::new(typed[0], typed[1], typed[2]).normalize().ok()?;
    typed[3].is_finite().then(|| turn(axis, typed[3], 1.0))
}

/// (multiplications, additions) of a cost-table row, counted by running it.
#[must_use]
pub fn cost_counts(function: &str) -> Option<[u64; 2]> {
    cost_table()
        .into_iter()
        .find(|row| row.function == function)
        .map(|row| [row.counts.mul, row.counts.add])
}

fn cost_group(function: &str) -> Option<CostGroup> {
    cost_table()
        .into_iter()
        .find(|row| row.function == function)
        .map(|row| row.group)
}

/// A rotation about a coordinate axis by a tidy angle, for matrices with readable entries.
fn tidy_matrix_rotation(r: &mut SplitMix64) -> Quat<f64> {
    let axis = pick(r, &[Vec3::X, Vec3::Y, Vec3::Z]);
    turn(
        axis,
        pick(r, &[30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0]),
        1.0,
    )
}

/// Three picks in an order drawn from `r`.
fn shuffled(r: &mut SplitMix64, mut picks: [Pick; 3]) -> [Pick; 3] {
    for i in (1..3).rev() {
        let j = (r.next_u64() % (i as u64 + 1)) as usize;
        picks.swap(i, j);
    }
    picks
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
            matrix: Mat3::IDENTITY,
            matrix_case: MatrixCase::Rotation,
            given: EulerSequence::ZYX,
            euler_degrees: [0.0; 3],
            picks: [Pick::Composed, Pick::Reversed, Pick::FirstOnly],
            cost_function: COST_FUNCTIONS[0],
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
            Kind::AxisAngle | Kind::ReachGhost => {
                problem.axes[0] = pick(&mut r, &axes());
                problem.degrees[0] = pick(&mut r, &ANGLES);
                problem.operands[0] = turn(problem.axes[0], problem.degrees[0], 1.0);
            }
            Kind::FromMatrix => {
                // No half turn: there w = 0 and the matrix does not give the sign of N.
                problem.axes[0] = pick(&mut r, &axes());
                problem.degrees[0] = pick(&mut r, &ANGLES[..7]);
                problem.operands[0] = turn(problem.axes[0], problem.degrees[0], 1.0);
                problem.matrix = problem.operands[0].to_mat3();
            }
            Kind::Compose | Kind::PickComposition => {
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
                problem.picks = shuffled(&mut r, [Pick::Composed, Pick::Reversed, Pick::FirstOnly]);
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
            Kind::PickSlerpPath => {
                // From the identity to a yaw and a pitch: the Euler path then bends away from
                // slerp's arc, and the long way is visibly long.
                loop {
                    let yaw = pick(&mut r, &[90.0, 120.0, -90.0, -120.0, 150.0, -150.0]);
                    let pitch = pick(&mut r, &[45.0, 60.0, 75.0, -45.0, -60.0, -75.0]);
                    problem.euler_degrees = [yaw, pitch, 0.0];
                    problem.operands[1] = Quat::from_euler(
                        EulerSequence::ZYX,
                        problem.euler_degrees.map(f64::to_radians),
                    );
                    if problem.euler_bend_degrees() >= MIN_BEND_DEGREES {
                        break;
                    }
                }
                problem.picks = shuffled(&mut r, [Pick::Slerp, Pick::LongWay, Pick::EulerAngles]);
            }
            Kind::Euler => {
                // Tait–Bryan turns with tidy angles, drawn again while the swapped convention
                // would give the same rotation (then that mistake could not be told apart).
                let sequences: Vec<EulerSequence> = EulerSequence::all()
                    .into_iter()
                    .filter(EulerSequence::is_tait_bryan)
                    .collect();
                loop {
                    problem.given = pick(&mut r, &sequences);
                    let outer = [30.0, 45.0, 60.0, 90.0, -30.0, -45.0, -60.0, 120.0];
                    problem.euler_degrees = [
                        pick(&mut r, &outer),
                        pick(&mut r, &[30.0, 45.0, 60.0, -30.0, -45.0]),
                        pick(&mut r, &outer),
                    ];
                    let target = problem.target();
                    let swapped = Quat::from_euler(
                        problem.given.reversed(),
                        problem.euler_degrees.map(f64::to_radians),
                    );
                    if rotation_angle_between(target, swapped).to_degrees() > 5.0 {
                        break;
                    }
                }
            }
            Kind::IsRotation => {
                let rotation = tidy_matrix_rotation(&mut r).to_mat3();
                let cases = [
                    MatrixCase::Rotation,
                    MatrixCase::Rotation,
                    MatrixCase::Reflection,
                    MatrixCase::Scaled,
                    MatrixCase::Sheared,
                ];
                problem.matrix_case = pick(&mut r, &cases);
                let j = (r.next_u64() % 3) as usize;
                let k = (j + 1) % 3;
                let mut cols = [rotation.col(0), rotation.col(1), rotation.col(2)];
                match problem.matrix_case {
                    MatrixCase::Rotation => {}
                    MatrixCase::Reflection => cols[j] = cols[j] * -1.0,
                    MatrixCase::Scaled => cols[j] = cols[j] * pick(&mut r, &[0.5, 1.5, 2.0]),
                    MatrixCase::Sheared => cols[j] += cols[k] * 0.5,
                }
                problem.matrix = Mat3::from_cols(cols[0], cols[1], cols[2]);
            }
            Kind::Cost => problem.cost_function = pick(&mut r, &COST_FUNCTIONS),
        }
        problem
    }

    /// The quaternion or rotation the exercise is about: the product, the rotation asked (the
    /// ghost), "R1 then R2", the end of the paths; the identity for matrices and costs.
    #[must_use]
    pub fn target(&self) -> Quat<f64> {
        let [a, b] = self.operands;
        match self.kind {
            Kind::UnitProduct | Kind::Product => a * b,
            Kind::AxisAngle | Kind::ReachGhost | Kind::FromMatrix => a,
            // R1 then R2 is Q2·Q1.
            Kind::Compose | Kind::PickComposition => b * a,
            Kind::Slerp => slerp(a, b, 0.5, Path::Shortest),
            Kind::PickSlerpPath => b,
            Kind::Euler => Quat::from_euler(self.given, self.euler_degrees.map(f64::to_radians)),
            Kind::IsRotation | Kind::Cost => Quat::identity(),
        }
    }

    /// The right answer, as the numbers of the kind's [`Form`] (unused ones 0).
    #[must_use]
    pub fn answer(&self) -> [f64; 4] {
        match self.kind.form() {
            Form::Quat => self.target().to_wxyz(),
            Form::AxisDegrees => {
                let n = self.axes[0];
                [n.x, n.y, n.z, self.degrees[0]]
            }
            // Intrinsic "ABC" (α, β, γ) is extrinsic "cba" (γ, β, α).
            Form::EulerDegrees => {
                let [a, b, c] = self.euler_degrees;
                [c, b, a, 0.0]
            }
            Form::YesNo => [
                if self.matrix_case == MatrixCase::Rotation {
                    1.0
                } else {
                    2.0
                },
                0.0,
                0.0,
                0.0,
            ],
            Form::Counts => {
                let [mul, add] = cost_counts(self.cost_function).unwrap_or([0, 0]);
                [mul as f64, add as f64, 0.0, 0.0]
            }
            Form::Choice => {
                let right = self
                    .picks
                    .iter()
                    .position(|p| matches!(p, Pick::Composed | Pick::Slerp))
                    .unwrap_or(0);
                [right as f64 + 1.0, 0.0, 0.0, 0.0]
            }
        }
    }

    /// How far, in degrees, the Euler-angle path strays from slerp's at its widest (t sampled
    /// every 1/8).
    #[must_use]
    pub fn euler_bend_degrees(&self) -> f64 {
        (1..8)
            .map(|i| {
                let t = f64::from(i) / 8.0;
                rotation_angle_between(
                    self.pick_at(Pick::Slerp, t),
                    self.pick_at(Pick::EulerAngles, t),
                )
                .to_degrees()
            })
            .fold(0.0, f64::max)
    }

    /// The orientation picture `pick` shows at `t` in [0, 1] (composition pictures: the end).
    #[must_use]
    pub fn pick_at(&self, pick: Pick, t: f64) -> Quat<f64> {
        let [a, b] = self.operands;
        match pick {
            Pick::Composed => b * a,
            Pick::Reversed => a * b,
            Pick::FirstOnly => a,
            Pick::Slerp => slerp(a, b, t, Path::Shortest),
            Pick::LongWay => slerp(a, b, t, Path::Long),
            Pick::EulerAngles => euler_lerp(
                EulerSequence::ZYX,
                [0.0; 3],
                self.euler_degrees.map(f64::to_radians),
                t,
            ),
        }
    }

    /// The rotation typed numbers describe, for kinds whose answer is a rotation given
    /// another way (an axis and an angle; Euler angles in the asked convention).
    #[must_use]
    pub fn typed_rotation(&self, typed: [f64; 4]) -> Option<Quat<f64>> {
        match self.kind.form() {
            Form::AxisDegrees => axis_degrees(typed),
            Form::EulerDegrees => typed[..3].iter().all(|v| v.is_finite()).then(|| {
                Quat::from_euler(
                    self.given.reversed(),
                    [typed[0], typed[1], typed[2]].map(f64::to_radians),
                )
            }),
            _ => None,
        }
    }

    /// Numbers a student making each classic mistake would type, in the order they are tried.
    #[must_use]
    pub fn mistaken_answers(&self) -> Vec<(Mistake, [f64; 4])> {
        let [a, b] = self.operands;
        let answer = self.answer();
        let scalar_last = [answer[1], answer[2], answer[3], answer[0]];
        let mut out: Vec<(Mistake, [f64; 4])> = Vec::new();
        let mut quat = |m, q: Quat<f64>| out.push((m, q.to_wxyz()));
        match self.kind {
            Kind::UnitProduct => {
                quat(Mistake::ReversedOrder, b * a);
                if close(a, b) {
                    quat(Mistake::SquareAsPlusOne, Quat::identity());
                }
            }
            Kind::Product => {
                quat(Mistake::ReversedOrder, b * a);
                let (va, vb) = (a.vector(), b.vector());
                // i² = j² = k² = +1 flips the sign of V·V′ in the scalar aa′ − V·V′ only.
                quat(
                    Mistake::SquareAsPlusOne,
                    Quat::from_scalar_vector(a.w * b.w + va.dot(vb), (a * b).vector()),
                );
                quat(
                    Mistake::NoCrossProduct,
                    Quat::from_scalar_vector(a.w * b.w - va.dot(vb), vb * a.w + va * b.w),
                );
                quat(
                    Mistake::ComponentWise,
                    Quat::new(a.w * b.w, a.x * b.x, a.y * b.y, a.z * b.z),
                );
            }
            Kind::Slerp => {
                quat(Mistake::NotNormalised, (a + b) * 0.5);
                quat(Mistake::LongWay, slerp(a, b, 0.5, Path::Long));
                out.push((Mistake::ScalarLast, scalar_last));
            }
            Kind::Compose => {
                quat(Mistake::ReversedOrder, a * b);
                out.push((Mistake::ScalarLast, scalar_last));
            }
            Kind::AxisAngle => {
                let (axis, degrees) = (self.axes[0], self.degrees[0]);
                quat(Mistake::FullAngle, turn(axis, degrees, 2.0));
                quat(Mistake::DoubledAngle, turn(axis, degrees, 4.0));
                // cos and sin of θ/2 with θ in degrees read as radians.
                let half = degrees / 2.0;
                quat(
                    Mistake::DegreesAsRadians,
                    Quat::from_scalar_vector(half.cos(), axis * half.sin()),
                );
                out.push((Mistake::ScalarLast, scalar_last));
            }
            Kind::FromMatrix => {
                quat(Mistake::Transposed, a.conjugate());
                out.push((Mistake::ScalarLast, scalar_last));
            }
            Kind::ReachGhost => {
                let [x, y, z, degrees] = answer;
                out.push((Mistake::Inverse, [x, y, z, -degrees]));
                out.push((Mistake::HalfAngle, [x, y, z, degrees / 2.0]));
                out.push((Mistake::RadiansTyped, [x, y, z, degrees.to_radians()]));
            }
            Kind::Euler => {
                let [alpha, beta, gamma] = self.euler_degrees;
                out.push((Mistake::ConventionSwapped, [alpha, beta, gamma, 0.0]));
                out.push((Mistake::RadiansTyped, answer.map(f64::to_radians)));
            }
            Kind::IsRotation => match self.matrix_case {
                MatrixCase::Rotation => {}
                MatrixCase::Reflection => out.push((Mistake::Reflection, [1.0, 0.0, 0.0, 0.0])),
                MatrixCase::Scaled | MatrixCase::Sheared => {
                    out.push((Mistake::NotOrthonormal, [1.0, 0.0, 0.0, 0.0]));
                }
            },
            Kind::Cost => {
                out.push((Mistake::SwappedCounts, [answer[1], answer[0], 0.0, 0.0]));
                let group = cost_group(self.cost_function);
                for other in COST_FUNCTIONS {
                    if other != self.cost_function
                        && cost_group(other) == group
                        && let Some([mul, add]) = cost_counts(other)
                    {
                        out.push((Mistake::OtherMethod, [mul as f64, add as f64, 0.0, 0.0]));
                    }
                }
            }
            Kind::PickComposition | Kind::PickSlerpPath => {
                for (i, p) in self.picks.iter().enumerate() {
                    let mistake = match p {
                        Pick::Composed | Pick::Slerp => continue,
                        Pick::Reversed => Mistake::ReversedOrder,
                        Pick::FirstOnly => Mistake::OneTurnOnly,
                        Pick::LongWay => Mistake::LongWay,
                        Pick::EulerAngles => Mistake::EulerPath,
                    };
                    out.push((mistake, [i as f64 + 1.0, 0.0, 0.0, 0.0]));
                }
            }
        }
        out
    }

    /// Whether typed numbers mean the same answer as `expected` for this kind: equal
    /// components (either sign for a rotation's quaternion), the same rotation within
    /// [`TOLERANCE_DEGREES`], or the same whole number or choice.
    fn agrees(&self, typed: [f64; 4], expected: [f64; 4]) -> bool {
        let n = self.kind.form().numbers();
        match self.kind.form() {
            Form::Quat => {
                let (t, e) = (Quat::from_wxyz(typed), Quat::from_wxyz(expected));
                close(t, e) || (self.kind.is_rotation() && close(t, -e))
            }
            Form::AxisDegrees | Form::EulerDegrees => {
                match (self.typed_rotation(typed), self.typed_rotation(expected)) {
                    (Some(t), Some(e)) => same_turn(t, e),
                    _ => false,
                }
            }
            Form::YesNo | Form::Counts | Form::Choice => typed[..n]
                .iter()
                .zip(&expected[..n])
                .all(|(t, e)| (t - e).abs() < 1e-6),
        }
    }

    /// The typed angles converted from radians to degrees (the axis left as typed).
    fn radians_to_degrees(&self, typed: [f64; 4]) -> [f64; 4] {
        match self.kind.form() {
            Form::AxisDegrees => [typed[0], typed[1], typed[2], typed[3].to_degrees()],
            Form::EulerDegrees => [
                typed[0].to_degrees(),
                typed[1].to_degrees(),
                typed[2].to_degrees(),
                0.0,
            ],
            _ => typed,
        }
    }

    /// Right, or wrong with the mistake `typed` matches (see [`Form`] for what the numbers mean).
    #[must_use]
    pub fn check(&self, typed: [f64; 4]) -> Verdict {
        let n = self.kind.form().numbers();
        if typed[..n].iter().any(|v| !v.is_finite()) {
            return Verdict::Wrong(None);
        }
        let answer = self.answer();
        if self.kind.form() == Form::Quat {
            // For a quaternion answer, say which sign was typed.
            let (t, a) = (Quat::from_wxyz(typed), Quat::from_wxyz(answer));
            if close(t, a) {
                return Verdict::Right;
            }
            if self.kind.is_rotation() && close(t, -a) {
                return Verdict::RightNegated;
            }
        } else if self.agrees(typed, answer) {
            return Verdict::Right;
        }
        let mistake = self
            .mistaken_answers()
            .into_iter()
            .find(|&(m, wrong)| {
                if m == Mistake::RadiansTyped {
                    // Compared as angles: read as degrees, radians are tiny turns that
                    // any small typed angle would be close to.
                    self.agrees(self.radians_to_degrees(typed), answer)
                } else {
                    self.agrees(typed, wrong)
                }
            })
            .map(|(m, _)| m);
        Verdict::Wrong(mistake)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_has_its_own_id() {
        let ids: std::collections::BTreeSet<&str> = Kind::ALL.iter().map(|k| k.id()).collect();
        assert_eq!(ids.len(), Kind::ALL.len());
        assert!(
            ids.iter()
                .all(|id| id.chars().all(|c| c.is_ascii_lowercase() || c == '-'))
        );
    }

    fn negated(a: [f64; 4]) -> [f64; 4] {
        a.map(|v| -v)
    }

    #[test]
    fn every_answer_is_right_and_every_mistake_is_named_for_every_kind_and_seed() {
        for kind in Kind::ALL {
            for seed in 0..300 {
                let p = Problem::generate(kind, seed);
                let answer = p.answer();
                assert_eq!(p.check(answer), Verdict::Right, "{p:?}");
                let mistakes = p.mistaken_answers();
                if kind.is_rotation() {
                    assert_eq!(p.check(negated(answer)), Verdict::RightNegated, "{p:?}");
                } else if kind.form() == Form::Quat
                    && mistakes.iter().all(|(_, w)| !p.agrees(negated(answer), *w))
                {
                    // −Q of a product is only a named mistake when a mistake gives it (i·i, …).
                    assert_eq!(p.check(negated(answer)), Verdict::Wrong(None), "{p:?}");
                }
                for &(mistake, wrong) in &mistakes {
                    if p.agrees(wrong, answer) {
                        // That mistake happens to give the answer here (i·i reversed, 180°…).
                        continue;
                    }
                    // The first mistake in the list that gives these numbers is the one named.
                    let first = mistakes
                        .iter()
                        .find(|(m, w)| {
                            p.agrees(wrong, *w) || (*m == Mistake::RadiansTyped && *m == mistake)
                        })
                        .map(|(m, _)| *m);
                    assert_eq!(
                        p.check(wrong),
                        Verdict::Wrong(first),
                        "{mistake:?} on {p:?}"
                    );
                }
                // An answer off by more than the tolerance is wrong.
                let off = match kind.form() {
                    Form::Quat => [answer[0] + 0.01, answer[1], answer[2], answer[3]],
                    Form::AxisDegrees => [answer[0], answer[1], answer[2], answer[3] + 3.0],
                    Form::EulerDegrees => [answer[0] + 3.0, answer[1], answer[2], 0.0],
                    Form::Counts => [answer[0] + 1.0, answer[1], 0.0, 0.0],
                    Form::YesNo => [3.0 - answer[0], 0.0, 0.0, 0.0],
                    Form::Choice => [answer[0] % 3.0 + 1.0, 0.0, 0.0, 0.0],
                };
                assert!(matches!(p.check(off), Verdict::Wrong(_)), "{p:?}");
                assert_eq!(p.check([f64::NAN; 4]), Verdict::Wrong(None));
            }
        }
    }

    #[test]
    fn rotations_typed_another_way_accept_every_equivalent_answer() {
        for seed in 0..200 {
            let p = Problem::generate(Kind::ReachGhost, seed);
            let [x, y, z, d] = p.answer();
            // Any length of axis, −N with −2Φ, and a whole turn more are the same rotation.
            for same in [
                [2.0 * x, 2.0 * y, 2.0 * z, d],
                [-x, -y, -z, -d],
                [x, y, z, d + 360.0],
                [x, y, z, d - 720.0],
            ] {
                assert_eq!(p.check(same), Verdict::Right, "{same:?} for {p:?}");
            }
            assert_eq!(p.check([0.0, 0.0, 0.0, d]), Verdict::Wrong(None));
            let e = Problem::generate(Kind::Euler, seed);
            let [g, b, a, _] = e.answer();
            // Tait–Bryan angles have a second solution: (α + 180°, 180° − β, γ + 180°).
            assert_eq!(
                e.check([g + 180.0, 180.0 - b, a + 180.0, 0.0]),
                Verdict::Right
            );
            assert_eq!(e.check([g + 360.0, b, a - 360.0, 0.0]), Verdict::Right);
        }
    }

    #[test]
    fn the_classic_mistakes_by_name() {
        let base = Problem::generate(Kind::UnitProduct, 0);
        // ij = k; ji = −k is the reversed order; ii = −1, and +1 is the square taken as +1.
        let ij = Problem {
            operands: [Quat::unit(Unit::I), Quat::unit(Unit::J)],
            ..base
        };
        assert_eq!(ij.check([0.0, 0.0, 0.0, 1.0]), Verdict::Right);
        assert_eq!(
            ij.check([0.0, 0.0, 0.0, -1.0]),
            Verdict::Wrong(Some(Mistake::ReversedOrder))
        );
        let ii = Problem {
            operands: [Quat::unit(Unit::I); 2],
            ..base
        };
        assert_eq!(
            ii.check([1.0, 0.0, 0.0, 0.0]),
            Verdict::Wrong(Some(Mistake::SquareAsPlusOne))
        );
        // Q·Q′ with aa′ + V·V′ as its scalar: the squares taken as +1 (the user test's case).
        let product = Problem {
            kind: Kind::Product,
            operands: [
                Quat::new(2.0, -1.0, -1.0, 1.0),
                Quat::new(0.0, -2.0, 2.0, 2.0),
            ],
            ..base
        };
        assert_eq!(product.check([-2.0, -8.0, 4.0, 0.0]), Verdict::Right);
        assert_eq!(
            product.check([2.0, -8.0, 4.0, 0.0]),
            Verdict::Wrong(Some(Mistake::SquareAsPlusOne))
        );
        // 90° about z: Q = cos 45° + sin 45° k; cos 90° + sin 90° k = k is the full angle.
        let mut p = Problem::generate(Kind::AxisAngle, 0);
        p.axes[0] = Vec3::Z;
        p.degrees[0] = 90.0;
        p.operands[0] = turn(Vec3::Z, 90.0, 1.0);
        let full = Verdict::Wrong(Some(Mistake::FullAngle));
        assert_eq!(p.check([0.0, 0.0, 0.0, 1.0]), full);
        assert_eq!(p.check([0.0, 0.0, 0.0, -1.0]), full);
        let s = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(
            p.check([0.0, 0.0, s, s]),
            Verdict::Wrong(Some(Mistake::ScalarLast))
        );
        assert_eq!(
            p.check([45.0_f64.cos(), 0.0, 0.0, 45.0_f64.sin()]),
            Verdict::Wrong(Some(Mistake::DegreesAsRadians))
        );
        assert_eq!(p.check([0.3, 0.1, 0.2, 0.4]), Verdict::Wrong(None));
        // The same turn as a ghost to reach: −90° is the inverse, 45° half of it, 1.571 radians.
        let ghost = Problem {
            kind: Kind::ReachGhost,
            ..p
        };
        assert_eq!(ghost.check([0.0, 0.0, 1.0, 90.0]), Verdict::Right);
        assert_eq!(
            ghost.check([0.0, 0.0, 1.0, -90.0]),
            Verdict::Wrong(Some(Mistake::Inverse))
        );
        assert_eq!(
            ghost.check([0.0, 0.0, -3.0, 90.0]),
            Verdict::Wrong(Some(Mistake::Inverse))
        );
        assert_eq!(
            ghost.check([0.0, 0.0, 1.0, 45.0]),
            Verdict::Wrong(Some(Mistake::HalfAngle))
        );
        assert_eq!(
            ghost.check([0.0, 0.0, 1.0, 1.571]),
            Verdict::Wrong(Some(Mistake::RadiansTyped))
        );
        // Its matrix read transposed is the inverse rotation, Q*.
        let matrix = Problem {
            kind: Kind::FromMatrix,
            matrix: p.operands[0].to_mat3(),
            ..p
        };
        assert_eq!(
            matrix.check([s, 0.0, 0.0, -s]),
            Verdict::Wrong(Some(Mistake::Transposed))
        );
        // Slerp from 0° to 90° about z: half-way is 45°; the plain average is not unit, and
        // the long way round ends half-way at 225°.
        let slerp = Problem {
            kind: Kind::Slerp,
            operands: [Quat::identity(), turn(Vec3::Z, 90.0, 1.0)],
            degrees: [0.0, 90.0],
            ..p
        };
        assert!(close(
            Quat::from_wxyz(slerp.answer()),
            turn(Vec3::Z, 45.0, 1.0)
        ));
        let average = (Quat::identity() + turn(Vec3::Z, 90.0, 1.0)) * 0.5;
        assert_eq!(
            slerp.check(average.to_wxyz()),
            Verdict::Wrong(Some(Mistake::NotNormalised))
        );
        assert_eq!(
            slerp.check(turn(Vec3::Z, 225.0, 1.0).to_wxyz()),
            Verdict::Wrong(Some(Mistake::LongWay))
        );
    }

    #[test]
    fn euler_angles_of_the_other_convention_are_the_same_angles_reversed() {
        // 30° about the body z, then 45° about the new y, then 60° about the new x
        // (intrinsic ZYX) is 60° about the fixed x, then 45° about y, then 30° about z.
        let p = Problem {
            kind: Kind::Euler,
            given: EulerSequence::ZYX,
            euler_degrees: [30.0, 45.0, 60.0],
            ..Problem::generate(Kind::Euler, 0)
        };
        assert_eq!(p.given.reversed().to_string(), "xyz");
        assert_eq!(p.check([60.0, 45.0, 30.0, 0.0]), Verdict::Right);
        assert_eq!(
            p.check([30.0, 45.0, 60.0, 0.0]),
            Verdict::Wrong(Some(Mistake::ConventionSwapped))
        );
        assert_eq!(
            p.check([1.047, 0.785, 0.524, 0.0]),
            Verdict::Wrong(Some(Mistake::RadiansTyped))
        );
        assert_eq!(p.check([0.0, 0.0, 0.0, 0.0]), Verdict::Wrong(None));
    }

    #[test]
    fn matrices_costs_and_pictures() {
        for seed in 0..200 {
            let p = Problem::generate(Kind::IsRotation, seed);
            let rotation = p.matrix.check_rotation(1e-9).is_ok();
            assert_eq!(rotation, p.matrix_case == MatrixCase::Rotation, "{p:?}");
            if p.matrix_case == MatrixCase::Reflection {
                assert!((p.matrix.determinant() + 1.0).abs() < 1e-9);
                assert!(p.matrix.orthogonality_error() < 1e-9);
            }
            assert_eq!(p.check([0.0; 4]), Verdict::Wrong(None), "nothing chosen");
            // The three pictures are three different orientations (or paths, half-way).
            for kind in [Kind::PickComposition, Kind::PickSlerpPath] {
                let p = Problem::generate(kind, seed);
                if kind == Kind::PickSlerpPath {
                    assert!(p.euler_bend_degrees() >= MIN_BEND_DEGREES, "{p:?}");
                    let long = rotation_angle_between(
                        p.pick_at(Pick::LongWay, 0.5),
                        p.pick_at(Pick::Slerp, 0.5),
                    );
                    assert!(long.to_degrees() > 90.0, "{p:?}");
                } else {
                    let end = p.picks.map(|pick| p.pick_at(pick, 1.0));
                    for i in 0..3 {
                        let j = (i + 1) % 3;
                        assert!(
                            rotation_angle_between(end[i], end[j]).to_degrees() > 10.0,
                            "{p:?}"
                        );
                    }
                }
                let end = p.picks.map(|pick| p.pick_at(pick, 1.0));
                if kind == Kind::PickSlerpPath {
                    assert!(end.iter().all(|&q| same_turn(q, p.target())), "{p:?}");
                }
            }
        }
        // The counts come from running the code: 16 mul + 12 add for a quaternion product,
        // and 27 + 18 (the matrices') is the other method of that table.
        let mut cost = Problem::generate(Kind::Cost, 0);
        cost.cost_function = crate::cost::QUAT_MUL_QUAT;
        assert_eq!(cost_counts(crate::cost::QUAT_MUL_QUAT), Some([16, 12]));
        assert_eq!(cost.check([16.0, 12.0, 0.0, 0.0]), Verdict::Right);
        assert_eq!(
            cost.check([12.0, 16.0, 0.0, 0.0]),
            Verdict::Wrong(Some(Mistake::SwappedCounts))
        );
        assert_eq!(
            cost.check([27.0, 18.0, 0.0, 0.0]),
            Verdict::Wrong(Some(Mistake::OtherMethod))
        );
        assert_eq!(cost.check([16.5, 12.0, 0.0, 0.0]), Verdict::Wrong(None));
    }
}
