//! The few 4×4 transforms the renderer needs, in f32, column-major as WGSL expects.
//!
//! The rotation mathematics of the playground lives in `qp-core` (whose `Vec3` and `Mat3`
//! this module takes); this module only builds camera and model matrices for the GPU.

use qp_core::{Mat3, Vec3};

/// A 4×4 matrix stored column by column (`cols[c][r]`), as WGSL's `mat4x4<f32>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat4 {
    /// The four columns.
    pub cols: [[f32; 4]; 4],
}

impl Mat4 {
    /// The identity transform.
    pub const IDENTITY: Self = Self {
        cols: [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
    };

    /// A transform from a linear part and a translation.
    #[must_use]
    pub fn from_linear_translation(m: &Mat3<f32>, t: Vec3<f32>) -> Self {
        let [c0, c1, c2] = [0, 1, 2].map(|c| m.col(c));
        Self {
            cols: [
                [c0.x, c0.y, c0.z, 0.0],
                [c1.x, c1.y, c1.z, 0.0],
                [c2.x, c2.y, c2.z, 0.0],
                [t.x, t.y, t.z, 1.0],
            ],
        }
    }

    /// A per-axis scale.
    #[must_use]
    pub fn from_scale(s: Vec3<f32>) -> Self {
        let mut m = Self::IDENTITY;
        m.cols[0][0] = s.x;
        m.cols[1][1] = s.y;
        m.cols[2][2] = s.z;
        m
    }

    /// A translation.
    #[must_use]
    pub fn from_translation(t: Vec3<f32>) -> Self {
        let mut m = Self::IDENTITY;
        m.cols[3] = [t.x, t.y, t.z, 1.0];
        m
    }

    /// Column `c` of the linear part (the image of body axis `c`, scaled).
    #[must_use]
    pub fn linear_col(&self, c: usize) -> Vec3<f32> {
        let [x, y, z, _] = self.cols[c];
        Vec3::new(x, y, z)
    }

    /// The matrix product `self · rhs` (apply `rhs` first).
    #[must_use]
    pub fn mul(&self, rhs: &Self) -> Self {
        let mut out = [[0.0_f32; 4]; 4];
        for (c, col) in out.iter_mut().enumerate() {
            for (r, cell) in col.iter_mut().enumerate() {
                *cell = (0..4).map(|k| self.cols[k][r] * rhs.cols[c][k]).sum();
            }
        }
        Self { cols: out }
    }

    /// Transforms a point (w = 1) and returns its first three components (no perspective divide).
    #[must_use]
    pub fn transform_point(&self, p: Vec3<f32>) -> Vec3<f32> {
        let [x, y, z, _] = self.transform_point4(p);
        Vec3::new(x, y, z)
    }

    /// Transforms a point (w = 1) and returns all four homogeneous components.
    #[must_use]
    pub fn transform_point4(&self, p: Vec3<f32>) -> [f32; 4] {
        let c = &self.cols;
        core::array::from_fn(|r| c[0][r] * p.x + c[1][r] * p.y + c[2][r] * p.z + c[3][r])
    }

    /// True when every entry is finite: the renderer refuses to send NaN to the GPU.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.cols.iter().flatten().all(|v| v.is_finite())
    }

    /// A right-handed perspective projection to wgpu's clip space (depth 0..1).
    #[must_use]
    pub fn perspective(fov_y_radians: f32, aspect: f32, near: f32, far: f32) -> Self {
        let f = 1.0 / (0.5 * fov_y_radians).tan();
        let range = far / (near - far);
        Self {
            cols: [
                [f / aspect, 0.0, 0.0, 0.0],
                [0.0, f, 0.0, 0.0],
                [0.0, 0.0, range, -1.0],
                [0.0, 0.0, range * near, 0.0],
            ],
        }
    }

    /// A right-handed view matrix looking from `eye` to `target` with `up` roughly up
    /// (a degenerate direction falls back to +z rather than producing NaN).
    #[must_use]
    pub fn look_at(eye: Vec3<f32>, target: Vec3<f32>, up: Vec3<f32>) -> Self {
        let f = (target - eye).normalize_or(Vec3::Z);
        let s = f.cross(up).normalize_or(Vec3::Z);
        let u = s.cross(f);
        Self {
            cols: [
                [s.x, u.x, -f.x, 0.0],
                [s.y, u.y, -f.y, 0.0],
                [s.z, u.z, -f.z, 0.0],
                [-s.dot(eye), -u.dot(eye), f.dot(eye), 1.0],
            ],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_applies_right_operand_first() {
        let t = Mat4::from_translation(Vec3::X);
        let s = Mat4::from_scale(Vec3::new(2.0, 2.0, 2.0));
        // Scale then translate: (1,0,0) -> (2,0,0) -> (3,0,0).
        let p = t.mul(&s).transform_point(Vec3::X);
        assert!(p.max_abs_diff(Vec3::new(3.0, 0.0, 0.0)) < 1e-6, "{p:?}");
    }

    #[test]
    fn look_at_puts_target_in_front() {
        let v = Mat4::look_at(Vec3::new(0.0, -5.0, 0.0), Vec3::ZERO, Vec3::Z);
        let p = v.transform_point(Vec3::ZERO);
        assert!(
            (p.z + 5.0).abs() < 1e-6,
            "target is 5 units along -z in view space: {p:?}"
        );
    }
}
