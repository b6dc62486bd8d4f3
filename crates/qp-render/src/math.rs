//! The few 4×4 transforms the renderer needs, in f32, column-major as WGSL expects.
//!
//! The rotation mathematics of the playground lives in `qp-core`; this module
//! only builds camera and model matrices for the GPU.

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

    /// A transform from a row-major 3×3 linear part (`m[row][col]`) and a translation.
    #[must_use]
    pub fn from_linear_translation(m: [[f32; 3]; 3], t: [f32; 3]) -> Self {
        Self {
            cols: [
                [m[0][0], m[1][0], m[2][0], 0.0],
                [m[0][1], m[1][1], m[2][1], 0.0],
                [m[0][2], m[1][2], m[2][2], 0.0],
                [t[0], t[1], t[2], 1.0],
            ],
        }
    }

    /// A uniform or per-axis scale.
    #[must_use]
    pub fn from_scale(s: [f32; 3]) -> Self {
        let mut m = Self::IDENTITY;
        m.cols[0][0] = s[0];
        m.cols[1][1] = s[1];
        m.cols[2][2] = s[2];
        m
    }

    /// A translation.
    #[must_use]
    pub fn from_translation(t: [f32; 3]) -> Self {
        let mut m = Self::IDENTITY;
        m.cols[3] = [t[0], t[1], t[2], 1.0];
        m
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
    pub fn transform_point(&self, p: [f32; 3]) -> [f32; 3] {
        let c = &self.cols;
        [
            c[0][0] * p[0] + c[1][0] * p[1] + c[2][0] * p[2] + c[3][0],
            c[0][1] * p[0] + c[1][1] * p[1] + c[2][1] * p[2] + c[3][1],
            c[0][2] * p[0] + c[1][2] * p[1] + c[2][2] * p[2] + c[3][2],
        ]
    }

    /// Transforms a point (w = 1) and returns all four homogeneous components.
    #[must_use]
    pub fn transform_point4(&self, p: [f32; 3]) -> [f32; 4] {
        let c = &self.cols;
        core::array::from_fn(|r| c[0][r] * p[0] + c[1][r] * p[1] + c[2][r] * p[2] + c[3][r])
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

    /// A right-handed view matrix looking from `eye` to `target` with `up` roughly up.
    #[must_use]
    pub fn look_at(eye: [f32; 3], target: [f32; 3], up: [f32; 3]) -> Self {
        let f = normalize(sub(target, eye));
        let s = normalize(cross(f, up));
        let u = cross(s, f);
        Self {
            cols: [
                [s[0], u[0], -f[0], 0.0],
                [s[1], u[1], -f[1], 0.0],
                [s[2], u[2], -f[2], 0.0],
                [-dot(s, eye), -dot(u, eye), dot(f, eye), 1.0],
            ],
        }
    }
}

pub(crate) fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn normalize(a: [f32; 3]) -> [f32; 3] {
    let len = dot(a, a).sqrt();
    if len > 0.0 && len.is_finite() {
        [a[0] / len, a[1] / len, a[2] / len]
    } else {
        [0.0, 0.0, 1.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn product_applies_right_operand_first() {
        let t = Mat4::from_translation([1.0, 0.0, 0.0]);
        let s = Mat4::from_scale([2.0, 2.0, 2.0]);
        // Scale then translate: (1,0,0) -> (2,0,0) -> (3,0,0).
        let p = t.mul(&s).transform_point([1.0, 0.0, 0.0]);
        assert!(
            (p[0] - 3.0).abs() < 1e-6 && p[1].abs() < 1e-6 && p[2].abs() < 1e-6,
            "{p:?}"
        );
    }

    #[test]
    fn look_at_puts_target_in_front() {
        let v = Mat4::look_at([0.0, -5.0, 0.0], [0.0; 3], [0.0, 0.0, 1.0]);
        let p = v.transform_point([0.0, 0.0, 0.0]);
        assert!(
            (p[2] + 5.0).abs() < 1e-6,
            "target is 5 units along -z in view space: {p:?}"
        );
    }
}
