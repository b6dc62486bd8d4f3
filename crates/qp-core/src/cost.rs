//! The lecture's cost tables — memory and operation counts — produced by running the code.
//!
//! Slides "Coût mémoire" and "Performance". Every row of [`cost_table`] runs one of the
//! crate's real generic functions with `S = Counted` inside [`count_ops`]; nothing but the
//! lecture's own reference numbers is typed in, so the page shows what the code costs.

use core::fmt::Write as _;
use core::mem::size_of;

use crate::{AxisAngle, Counted, Mat3, OpCounts, Quat, RotationVector, Vec3, count_ops};

/// The `function` of the row composing two matrices.
pub const MAT3_MUL_MAT3: &str = "Mat3 * Mat3";
/// The `function` of the row composing two quaternions.
pub const QUAT_MUL_QUAT: &str = "Quat * Quat";
/// The `function` of the row rotating a vector by a matrix.
pub const MAT3_MUL_VEC3: &str = "Mat3::mul_vec3";
/// The `function` of the row rotating a vector by a quaternion, the playground's own way.
pub const QUAT_MUL_VEC3: &str = "Quat::mul_vec3";

/// Which of the lecture's comparisons a row belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CostGroup {
    /// "Comparaison de performances de la composition de rotations".
    Composition,
    /// "Comparaison de performances de la rotation de vecteurs".
    RotateVector,
    /// Conversions the rotation rows are built from.
    Conversion,
}

/// One measured row: what was run, its formula, the counted operations and the lecture's numbers if it has the row.
#[derive(Debug, Clone, PartialEq)]
pub struct CostRow {
    /// The comparison this row belongs to.
    pub group: CostGroup,
    /// Short name of the method.
    pub name: &'static str,
    /// The formula as implemented.
    pub formula: &'static str,
    /// The crate function that was run with `S = Counted`.
    pub function: &'static str,
    /// Operations counted while running it.
    pub counts: OpCounts,
    /// The lecture's (mul, add, sin/cos) for this method, when the lecture tabulates it.
    pub lecture: Option<OpCounts>,
    /// For a row the lecture does not have: the `function` of the lecture row it is another way to compute.
    pub alternative_to: Option<&'static str>,
}

/// How a row stands against the lecture, from the counted operations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standing {
    /// A lecture row; `matches` when the counts equal the lecture's.
    Lecture {
        /// The measured counts equal the lecture's.
        matches: bool,
    },
    /// Another way to compute a lecture row, with fewer operations in total.
    Fewer {
        /// The `function` of the lecture row.
        than: &'static str,
        /// Operations saved.
        by: u64,
    },
    /// Another way to compute a lecture row, with more operations in total.
    More {
        /// The `function` of the lecture row.
        than: &'static str,
        /// Extra operations.
        by: u64,
    },
    /// Another way to compute a lecture row, with as many operations in total.
    AsMany {
        /// The `function` of the lecture row.
        than: &'static str,
    },
    /// Nothing in the lecture to compare with (a conversion the other rows are built from).
    NoLectureRow,
}

/// The counted operations of the row that ran `function` (e.g. `"Quat * Quat"`), if `rows` has it.
#[must_use]
pub fn counts_of(rows: &[CostRow], function: &str) -> Option<OpCounts> {
    rows.iter()
        .find(|r| r.function == function)
        .map(|r| r.counts)
}

impl CostRow {
    /// `true` when the lecture has this row and the measured counts equal it.
    #[must_use]
    pub fn matches_lecture(&self) -> bool {
        self.lecture.is_some_and(|l| l == self.counts)
    }

    /// How this row compares with the lecture row it is an alternative to, found in `rows` by function name.
    #[must_use]
    pub fn standing(&self, rows: &[Self]) -> Standing {
        if self.lecture.is_some() {
            return Standing::Lecture {
                matches: self.matches_lecture(),
            };
        }
        let rival = self
            .alternative_to
            .and_then(|f| rows.iter().find(|r| r.function == f && r.lecture.is_some()));
        let Some(rival) = rival else {
            return Standing::NoLectureRow;
        };
        let (mine, theirs) = (self.counts.total(), rival.counts.total());
        let than = rival.function;
        match mine.cmp(&theirs) {
            core::cmp::Ordering::Less => Standing::Fewer {
                than,
                by: theirs - mine,
            },
            core::cmp::Ordering::Greater => Standing::More {
                than,
                by: mine - theirs,
            },
            core::cmp::Ordering::Equal => Standing::AsMany { than },
        }
    }
}

fn c(v: f64) -> Counted {
    Counted(v)
}

fn sample_quat(k: f64) -> Quat<Counted> {
    Quat::from_axis_angle(Vec3::new(0.3 + k, -0.5, 0.8), 0.9 + k)
        .unwrap_or(Quat::IDENTITY)
        .cast()
}

fn sample_vec() -> Vec3<Counted> {
    Vec3::new(c(0.2), c(-1.3), c(0.7))
}

fn sample_axis_angle() -> AxisAngle<Counted> {
    AxisAngle::new(Vec3::new(0.3, -0.5, 0.8), 0.9)
        .map(|a| AxisAngle {
            axis: a.axis.cast(),
            angle: c(a.angle),
        })
        .unwrap_or_default()
}

fn measure<R>(f: impl FnOnce() -> R) -> OpCounts {
    count_ops(f).1
}

/// Cost of rotating `n` vectors by one unit quaternion through [`Quat::rotate_vectors`] (matrix once, then n products).
///
/// The lecture's remark made exact: 12 mul + 12 add for the matrix, then 9n mul + 6n add.
#[must_use]
pub fn rotate_many_cost(n: usize) -> OpCounts {
    let q = sample_quat(0.0);
    let mut vs = vec![sample_vec(); n];
    measure(|| q.rotate_vectors(&mut vs))
}

/// Every cost row, measured now: the lecture's rows first in each group, then other formulas (see [`CostRow::standing`]).
#[must_use]
pub fn cost_table() -> Vec<CostRow> {
    let mut rows = composition_rows();
    rows.extend(rotation_rows());
    rows.extend(conversion_rows());
    rows
}

const fn lecture(mul: u64, add: u64, trig: u64) -> OpCounts {
    OpCounts::lecture(mul, add, trig)
}

fn composition_rows() -> Vec<CostRow> {
    let (q1, q2) = (sample_quat(0.0), sample_quat(0.4));
    let (m1, m2) = (q1.to_mat3(), q2.to_mat3());
    vec![
        CostRow {
            group: CostGroup::Composition,
            name: "Rotation matrices",
            formula: "(R₂R₁)ᵢⱼ = Σₖ R₂ᵢₖ R₁ₖⱼ",
            function: MAT3_MUL_MAT3,
            counts: measure(|| m2 * m1),
            lecture: Some(lecture(27, 18, 0)),
            alternative_to: None,
        },
        CostRow {
            group: CostGroup::Composition,
            name: "Quaternions",
            formula: "Q₂Q₁ = (w₂w₁ − x₂x₁ − y₂y₁ − z₂z₁) + (w₂x₁ + x₂w₁ + y₂z₁ − z₂y₁)i + …",
            function: QUAT_MUL_QUAT,
            counts: measure(|| q2 * q1),
            lecture: Some(lecture(16, 12, 0)),
            alternative_to: None,
        },
        CostRow {
            group: CostGroup::Composition,
            name: "Quaternions (scalar/vector form)",
            formula: "(aa′ − V·V′) + (aV′ + a′V + V×V′)",
            function: "Quat::mul_scalar_vector_form",
            counts: measure(|| q2.mul_scalar_vector_form(q1)),
            lecture: Some(lecture(16, 12, 0)),
            alternative_to: None,
        },
    ]
}

fn rotation_rows() -> Vec<CostRow> {
    let q1 = sample_quat(0.0);
    let m1 = q1.to_mat3();
    let v = sample_vec();
    let aa = sample_axis_angle();
    vec![
        CostRow {
            group: CostGroup::RotateVector,
            name: "Rotation matrix",
            formula: "v′ = R v",
            function: MAT3_MUL_VEC3,
            counts: measure(|| m1.mul_vec3(v)),
            lecture: Some(lecture(9, 6, 0)),
            alternative_to: None,
        },
        CostRow {
            group: CostGroup::RotateVector,
            name: "Quaternion (via its matrix)",
            formula: "R(Q), v′ = R(Q) v",
            function: "Quat::to_mat3 + Mat3::mul_vec3",
            counts: measure(|| q1.to_mat3().mul_vec3(v)),
            lecture: Some(lecture(21, 18, 0)),
            alternative_to: None,
        },
        CostRow {
            group: CostGroup::RotateVector,
            name: "Axis and angle (via Rodrigues' matrix)",
            formula: "R = cos θ I + sin θ [N]ₓ + (1 − cos θ) N Nᵀ, v′ = R v",
            function: "AxisAngle::rotate_textbook",
            counts: measure(|| aa.rotate_textbook(v)),
            lecture: Some(lecture(23, 16, 2)),
            alternative_to: None,
        },
        CostRow {
            group: CostGroup::RotateVector,
            name: "Quaternion, direct",
            formula: "v + 2r×(r×v + wv)",
            function: "Quat::rotate_direct",
            counts: measure(|| q1.rotate_direct(v)),
            lecture: None,
            alternative_to: Some("Quat::to_mat3 + Mat3::mul_vec3"),
        },
        CostRow {
            group: CostGroup::RotateVector,
            name: "Quaternion, direct (t = 2 r×v)",
            formula: "v + w t + r×t",
            function: QUAT_MUL_VEC3,
            counts: measure(|| q1.mul_vec3(v)),
            lecture: None,
            alternative_to: Some("Quat::to_mat3 + Mat3::mul_vec3"),
        },
        CostRow {
            group: CostGroup::RotateVector,
            name: "Quaternion sandwich",
            formula: "Q(0 + U)Q*",
            function: "Quat::rotate_sandwich",
            counts: measure(|| q1.rotate_sandwich(v)),
            lecture: None,
            alternative_to: Some("Quat::to_mat3 + Mat3::mul_vec3"),
        },
        CostRow {
            group: CostGroup::RotateVector,
            name: "Axis and angle (matrix, shared products)",
            formula: "R = c I + s [N]ₓ + (tN) Nᵀ, t = 1 − c, v′ = R v",
            function: "AxisAngle::rotate_via_matrix",
            counts: measure(|| aa.rotate_via_matrix(v)),
            lecture: None,
            alternative_to: Some("AxisAngle::rotate_textbook"),
        },
        CostRow {
            group: CostGroup::RotateVector,
            name: "Axis and angle (Rodrigues' vector formula)",
            formula: "v cos θ + (N×v) sin θ + N (N·v)(1 − cos θ)",
            function: "AxisAngle::rotate_rodrigues",
            counts: measure(|| aa.rotate_rodrigues(v)),
            lecture: None,
            alternative_to: Some("AxisAngle::rotate_textbook"),
        },
    ]
}

fn conversion_rows() -> Vec<CostRow> {
    let q1 = sample_quat(0.0);
    let v = sample_vec();
    let aa = sample_axis_angle();
    vec![
        CostRow {
            group: CostGroup::Conversion,
            name: "Quaternion → matrix",
            formula: "1 − 2(y²+z²), 2(xy − wz), …",
            function: "Quat::to_mat3",
            counts: measure(|| q1.to_mat3()),
            lecture: None,
            alternative_to: None,
        },
        CostRow {
            group: CostGroup::Conversion,
            name: "Axis and angle → matrix (textbook)",
            formula: "c + x²(1 − c), xy(1 − c) − z s, …",
            function: "AxisAngle::to_mat3_textbook",
            counts: measure(|| aa.to_mat3_textbook()),
            lecture: None,
            alternative_to: None,
        },
        CostRow {
            group: CostGroup::Conversion,
            name: "Axis and angle → matrix (shared products)",
            formula: "tx·x + c, tx·y − s z, …",
            function: "AxisAngle::to_mat3",
            counts: measure(|| aa.to_mat3()),
            lecture: None,
            alternative_to: None,
        },
        CostRow {
            group: CostGroup::Conversion,
            name: "Rotation vector → axis and angle",
            formula: "θ = ‖θN‖, N = θN/θ",
            function: "RotationVector::to_axis_angle",
            counts: measure(|| RotationVector::new(v).to_axis_angle()),
            lecture: None,
            alternative_to: None,
        },
    ]
}

/// One row of the memory table: numbers stored per rotation, measured with `size_of`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MemoryRow {
    /// Which representation.
    pub representation: Representation,
    /// Representation name.
    pub name: &'static str,
    /// Numbers stored: `size_of::<T<f32>>() / size_of::<f32>()`.
    pub numbers: usize,
    /// The lecture's number for it.
    pub lecture: usize,
}

/// The representations of a rotation the lecture's memory table compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Representation {
    /// A 3×3 rotation matrix.
    Matrix,
    /// A unit quaternion.
    Quaternion,
    /// An axis and an angle.
    AxisAngle,
    /// A rotation vector θN.
    RotationVector,
}

/// The lecture's memory table ("Coût mémoire"), measured: 9, 4, 4 and 3 numbers.
#[must_use]
pub fn memory_table() -> Vec<MemoryRow> {
    let n = |bytes: usize| bytes / size_of::<f32>();
    vec![
        MemoryRow {
            representation: Representation::Matrix,
            name: "Rotation matrix",
            numbers: n(size_of::<Mat3<f32>>()),
            lecture: 9,
        },
        MemoryRow {
            representation: Representation::Quaternion,
            name: "Quaternion",
            numbers: n(size_of::<Quat<f32>>()),
            lecture: 4,
        },
        MemoryRow {
            representation: Representation::AxisAngle,
            name: "Axis and angle",
            numbers: n(size_of::<AxisAngle<f32>>()),
            lecture: 4,
        },
        MemoryRow {
            representation: Representation::RotationVector,
            name: "Rotation vector (axis × angle)",
            numbers: n(size_of::<RotationVector<f32>>()),
            lecture: 3,
        },
    ]
}

/// The cost table as aligned plain text (what the `cost_table` example prints).
#[must_use]
pub fn format_cost_table(rows: &[CostRow]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<44} {:>4} {:>4} {:>7} {:>4} {:>5} {:>5}  {:<10} formula",
        "method", "mul", "add", "sin/cos", "div", "sqrt", "total", "lecture"
    );
    for r in rows {
        let lec = match r.lecture {
            Some(l) if l == r.counts => format!("= {}", l.total()),
            Some(l) => format!("≠ {}", l.total()),
            None => "—".to_string(),
        };
        let k = r.counts;
        let _ = writeln!(
            out,
            "{:<44} {:>4} {:>4} {:>7} {:>4} {:>5} {:>5}  {:<10} {}",
            r.name,
            k.mul,
            k.add,
            k.trig,
            k.div,
            k.sqrt,
            k.total(),
            lec,
            r.formula
        );
    }
    out
}
