//! "Copy as code": the current rotation written for other libraries, in their conventions.
//!
//! The page's frame is right-handed with z up and its quaternions are scalar-first
//! (w, x, y, z). glam, three.js, Unity and `SciPy` are scalar-last; Unity is also
//! left-handed with y up, so its numbers are those of the same physical rotation after
//! the change of frame (x, y, z) → (x, z, y).

use crate::i18n::Strings;

/// A library the rotation can be copied for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Library {
    /// glam (Rust), `Quat::from_xyzw`.
    Glam,
    /// nalgebra (Rust), `UnitQuaternion` from `Quaternion::new(w, i, j, k)`.
    Nalgebra,
    /// three.js (JavaScript), `new THREE.Quaternion(x, y, z, w)`.
    Three,
    /// Unity (C#), `new Quaternion(x, y, z, w)` in Unity's left-handed, y-up frame.
    Unity,
    /// `SciPy` (Python), `Rotation.from_quat([x, y, z, w])` (scalar last).
    Scipy,
}

impl Library {
    /// Every library, in the menu's order.
    pub const ALL: [Self; 5] = [
        Self::Glam,
        Self::Nalgebra,
        Self::Three,
        Self::Unity,
        Self::Scipy,
    ];

    /// The library's name as the menu shows it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Glam => "glam (Rust)",
            Self::Nalgebra => "nalgebra (Rust)",
            Self::Three => "three.js",
            Self::Unity => "Unity (C#)",
            Self::Scipy => "SciPy (Python)",
        }
    }
}

/// `v` with `decimals` decimals, without trailing zeros (and never "-0").
#[must_use]
pub fn trimmed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

/// A number as snippets print it: nine decimals, enough for f32 and most f64 uses.
fn num(v: f64) -> String {
    trimmed(v, 9)
}

/// The rotation `q` = (w, x, y, z) of this page's frame, as code for `lib`, its comments in
/// the page's language.
#[must_use]
pub fn snippet(s: &Strings, lib: Library, q: [f64; 4]) -> String {
    let [w, x, y, z] = q.map(num);
    match lib {
        Library::Glam => {
            format!(
                "// {}\nlet q = glam::Quat::from_xyzw({x}, {y}, {z}, {w});",
                s.code_scalar_last
            )
        }
        Library::Nalgebra => format!(
            "// {}\nlet q = nalgebra::UnitQuaternion::from_quaternion(\n    nalgebra::Quaternion::new({w}, {x}, {y}, {z}),\n);",
            s.code_scalar_first
        ),
        Library::Three => format!(
            "// {}; {}\nconst q = new THREE.Quaternion({x}, {y}, {z}, {w});",
            s.code_scalar_last, s.code_three_axes
        ),
        Library::Unity => {
            // A change of frame by a reflection M (swap y and z) maps the rotation R to M R M,
            // whose quaternion is (w, −M·V): the axis follows M and the angle changes sign.
            let [_, qx, qy, qz] = q;
            let (ux, uy, uz) = (num(-qx), num(-qz), num(-qy));
            format!(
                "// {}\nvar q = new Quaternion({ux}, {uy}, {uz}, {w});",
                s.code_unity_frame
            )
        }
        Library::Scipy => format!(
            "from scipy.spatial.transform import Rotation\nr = Rotation.from_quat([{x}, {y}, {z}, {w}])  # {}",
            s.code_scalar_last
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use qp_core::{Quat, Vec3};

    /// The numbers of a snippet, in order (the comments hold none).
    fn numbers(code: &str) -> Vec<f64> {
        let code: String = code
            .lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .map(|l| l.split('#').next().unwrap_or(""))
            .collect::<Vec<_>>()
            .join("\n");
        code.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
            .filter(|t| t.chars().any(|c| c.is_ascii_digit()))
            .filter_map(|t| t.parse().ok())
            .collect()
    }

    #[test]
    fn each_snippet_reads_back_as_the_same_rotation() {
        let mut rng = qp_core::rng::SplitMix64::new(5);
        for _ in 0..200 {
            let axis = rng.unit_vec3();
            let q = Quat::from_axis_angle(axis, rng.uniform(-3.1, 3.1)).expect("unit axis");
            let wxyz = [q.w, q.x, q.y, q.z];
            for lib in Library::ALL {
                let n = numbers(&snippet(&crate::i18n::EN, lib, wxyz));
                assert_eq!(
                    n.len(),
                    4,
                    "{lib:?}: {}",
                    snippet(&crate::i18n::FR, lib, wxyz)
                );
                let back = match lib {
                    Library::Nalgebra => Quat::new(n[0], n[1], n[2], n[3]),
                    Library::Glam | Library::Three | Library::Scipy => {
                        Quat::new(n[3], n[0], n[1], n[2])
                    }
                    Library::Unity => {
                        // Unity's rotation of M·v must be M of the page's rotation of v.
                        let unity = Quat::new(n[3], n[0], n[1], n[2]);
                        let v = Vec3::new(0.3, -0.7, 0.5);
                        let page = q.mul_vec3(v);
                        let mapped = unity.mul_vec3(Vec3::new(v.x, v.z, v.y));
                        assert!(
                            (mapped - Vec3::new(page.x, page.z, page.y)).length() < 1e-7,
                            "{lib:?}"
                        );
                        continue;
                    }
                };
                assert!(back.same_rotation(q, 1e-8), "{lib:?}: {back:?} vs {q:?}");
            }
        }
    }

    #[test]
    fn numbers_are_short_and_never_negative_zero() {
        assert_eq!(num(0.5), "0.5");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(1.0), "1");
        assert_eq!(num(-1e-12), "0");
    }
}
