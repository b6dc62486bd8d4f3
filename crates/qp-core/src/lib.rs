//! # qp-core — the mathematics of "Quaternion Playground"
//!
//! A compact, executable companion to the lecture *Quaternions* (R. Chaine, Mathématiques
//! pour l'Image, Université Lyon 1). Each section below follows a slide; every number
//! quoted is checked by a test, and the cost tables are produced by running the code.
//!
//! ## 1. From complex numbers to quaternions
//!
//! A complex number of length 1, cos θ + i sin θ, rotates the plane about (0, 0) "par une
//! simple multiplication" ([`Complex`]). In 3D a triple is not enough: a quaternion is a
//! quadruple, a scalar plus a pure imaginary vector, Q = a + bi + cj + dk = a + V
//! ([`Quat`], scalar first), with
//!
//! > i² = j² = k² = ijk = −1.
//!
//! The resulting multiplication table of 1, i, j, k is [`UNIT_TABLE`]; it is not symmetric
//! (ij = k but ji = −k): the product is not commutative, "cohérent avec le fait que les
//! rotations ne sont pas commutatives".
//!
//! ## 2. The product
//!
//! In components (`Quat * Quat`, 16 mul + 12 add):
//!
//! > Q·Q′ = (aa′ − (bb′ + cc′ + dd′)) + (ab′ + ba′)i + (ac′ + ca′)j + (ad′ + da′)k
//! > + (cd′ − c′d)i + (db′ − d′b)j + (bc′ − cb′)k,
//!
//! and with Q = a + V, Q′ = a′ + V′ ([`Quat::mul_scalar_vector_form`]) the dot and cross
//! products of the vector parts appear:
//!
//! > Q·Q′ = (aa′ − V·V′) + (aV′ + a′V + V×V′),
//!
//! so Q·Q′ − Q′·Q = 2 V×V′. Conjugate Q* = a − V ([`Quat::conjugate`]), squared norm
//! ‖Q‖² = Q·Q* = a² + V² ([`Quat::norm_squared`]), inverse Q⁻¹ = Q*/‖Q‖²
//! ([`Quat::inverse`], an error for 0), and Q** = Q, (Q + Q′)* = Q* + Q′*,
//! (Q·Q′)* = Q′*·Q*, (Q·Q′)⁻¹ = Q′⁻¹·Q⁻¹. Unit quaternions also have [`Quat::exp`],
//! [`Quat::ln_unit`] and [`Quat::powf`].
//!
//! ## 3. Rotations
//!
//! A quaternion of norm q can be written Q = q(cos Φ + sin Φ N) with N a unit vector. The
//! rotation of U by 2Φ about N is
//!
//! > U′ = (cos Φ + sin Φ N)·(0 + U)·(cos Φ + sin Φ N)*
//!
//! ([`Quat::rotate_sandwich`]; faster equivalent formulas: [`Quat::mul_vec3`],
//! [`Quat::rotate_direct`], or the matrix [`Quat::to_mat3`]). Hence
//! [`Quat::from_axis_angle`] builds cos(θ/2) + sin(θ/2) N. Applying R1 (quaternion Q1)
//! then R2 (Q2) is **Q2·Q1**, exactly as matrices compose R2·R1. Q and −Q give the same
//! rotation (the unit quaternions cover the rotations twice); [`Quat::canonical`] picks
//! w ≥ 0 where a unique answer is needed, e.g. in [`Mat3::to_quat`] and
//! [`AxisAngle::from_quat`] (angle in [0, π]).
//!
//! Other representations, with exact conversions both ways: [`Mat3`] (row-major, acting
//! on column vectors, Shepperd's method back to a quaternion), [`AxisAngle`],
//! [`RotationVector`] (axis × angle, 3 numbers), [`euler`] angles in all 24 scipy
//! conventions with gimbal-lock detection, and [`Complex`] for the plane.
//!
//! ## 4. Why quaternions?
//!
//! "Les opérations sont numériquement plus stables que sur les matrices": see
//! [`stability`] — in f32, composing many rotations drifts the quaternion's norm less than
//! the matrix's orthogonality, and one cheap renormalisation repairs it; but the
//! orientation error itself is not smaller, which the tests state honestly.
//! "Utiles pour faire de l'interpolation entre 2 rotations": see [`interp`] — slerp moves
//! at constant angular speed, nlerp and the naive Euler/matrix lerps do not, squad joins
//! any number of keyframes smoothly.
//!
//! ## 5. Costs, measured
//!
//! Memory ([`cost::memory_table`], from `size_of`): matrix 9, quaternion 4, axis–angle 4,
//! rotation vector 3 numbers. Operations ([`cost::cost_table`]): the crate's generic code
//! run with the counting scalar [`Counted`] reproduces the lecture's tables — composing:
//! matrices 27 mul + 18 add = 45, quaternions 16 + 12 = 28; rotating a vector: matrix
//! 9 + 6 = 15, quaternion through its matrix 21 + 18 = 39, axis–angle 23 + 16 + 2 sin/cos
//! = 41 — and adds the better formulas (quaternion direct 15 + 15, n vectors through one
//! matrix 9n + 12 mul and 6n + 12 add, …).
//!
//! ```
//! use qp_core::cost;
//! let rows = cost::cost_table();
//! assert!(rows.iter().filter(|r| r.lecture.is_some()).all(|r| r.matches_lecture()));
//! println!("{}", cost::format_cost_table(&rows));
//! ```
//!
//! ## Conventions
//!
//! Radians everywhere; right-handed axes and right-hand-rule angles; quaternions scalar
//! first (`w, x, y, z`) with [`Quat::from_xyzw`]/[`Quat::to_xyzw`] for scalar-last
//! buffers; matrices `m[row][col]`. Everything is generic over [`Scalar`]: `f32` (the
//! GPU path), `f64` (the reference) and [`Counted`] (the tally). Fallible constructors
//! return [`RotationError`] instead of producing NaN.

mod axis_angle;
pub mod complex2;
pub mod cost;
pub mod count;
mod error;
pub mod euler;
pub mod exercise;
pub mod interp;
pub mod mat;
pub mod polar;
pub mod quat;
pub mod rng;
pub mod scalar;
pub mod stability;
mod util;
pub mod vec;

pub use axis_angle::{AxisAngle, RotationVector};
pub use complex2::Complex;
pub use count::{Counted, OpCounts, count_ops};
pub use error::RotationError;
pub use euler::{Axis, EulerAngles, EulerSequence};
pub use interp::{Path, Squad};
pub use mat::Mat3;
pub use polar::Polar;
pub use quat::{Quat, UNIT_TABLE, Unit};
pub use scalar::Scalar;
pub use vec::{Vec2, Vec3};
