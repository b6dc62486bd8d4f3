//! Procedural meshes: the asymmetric aeroplane, arrows and spheres.
//!
//! Body frame of the aeroplane (metres are arbitrary units, the plane is about 2 long):
//! nose along +x, left wing along +y, tail fin along +z. Port (left) wing red,
//! starboard (right) wing green, as on real aircraft, so a mirror image is never
//! mistaken for a rotation.

use bytemuck::{Pod, Zeroable};
use qp_core::Vec3;

use crate::colour::srgb_hex;

/// One mesh vertex: position and normal in body space, linear RGBA colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// Position in body space.
    pub position: [f32; 3],
    /// Outward unit normal in body space.
    pub normal: [f32; 3],
    /// Linear RGBA colour.
    pub color: [f32; 4],
}

/// A triangle list with 32-bit indices.
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    /// Vertices.
    pub vertices: Vec<Vertex>,
    /// Indices into `vertices`, three per triangle, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

impl Mesh {
    fn quad(&mut self, corners: [[f32; 3]; 4], normal: [f32; 3], color: [f32; 4]) {
        let base = self.vertices.len() as u32;
        for position in corners {
            self.vertices.push(Vertex {
                position,
                normal,
                color,
            });
        }
        self.indices
            .extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
    }

    /// Adds an axis-aligned box; `faces` colours +x, −x, +y, −y, +z, −z.
    pub fn add_box(&mut self, center: [f32; 3], half: [f32; 3], faces: [[f32; 4]; 6]) {
        let [cx, cy, cz] = center;
        let [hx, hy, hz] = half;
        let p = |sx: f32, sy: f32, sz: f32| [cx + sx * hx, cy + sy * hy, cz + sz * hz];
        self.quad(
            [
                p(1., -1., -1.),
                p(1., 1., -1.),
                p(1., 1., 1.),
                p(1., -1., 1.),
            ],
            [1., 0., 0.],
            faces[0],
        );
        self.quad(
            [
                p(-1., 1., -1.),
                p(-1., -1., -1.),
                p(-1., -1., 1.),
                p(-1., 1., 1.),
            ],
            [-1., 0., 0.],
            faces[1],
        );
        self.quad(
            [
                p(1., 1., -1.),
                p(-1., 1., -1.),
                p(-1., 1., 1.),
                p(1., 1., 1.),
            ],
            [0., 1., 0.],
            faces[2],
        );
        self.quad(
            [
                p(-1., -1., -1.),
                p(1., -1., -1.),
                p(1., -1., 1.),
                p(-1., -1., 1.),
            ],
            [0., -1., 0.],
            faces[3],
        );
        self.quad(
            [
                p(-1., -1., 1.),
                p(1., -1., 1.),
                p(1., 1., 1.),
                p(-1., 1., 1.),
            ],
            [0., 0., 1.],
            faces[4],
        );
        self.quad(
            [
                p(-1., 1., -1.),
                p(1., 1., -1.),
                p(1., -1., -1.),
                p(-1., -1., -1.),
            ],
            [0., 0., -1.],
            faces[5],
        );
    }

    /// Adds a truncated cone along `axis` (one of 0 = x, 1 = y, 2 = z) from `a` to `b`
    /// with radii `ra` and `rb`, including its caps.
    #[allow(
        clippy::too_many_arguments,
        reason = "a cone is described by this many numbers"
    )]
    pub fn add_cone(
        &mut self,
        axis: usize,
        a: f32,
        b: f32,
        ra: f32,
        rb: f32,
        segments: u32,
        color: [f32; 4],
    ) {
        // Local frame (u, v, w): w is the cone's axis; (u, v, w) is right-handed.
        let place = |u: f32, v: f32, w: f32| -> [f32; 3] {
            match axis {
                0 => [w, u, v],
                1 => [v, w, u],
                _ => [u, v, w],
            }
        };
        let slope = (ra - rb) / (b - a);
        let tau = std::f32::consts::TAU;
        for i in 0..segments {
            let t0 = tau * i as f32 / segments as f32;
            let t1 = tau * (i + 1) as f32 / segments as f32;
            let (s0, c0) = t0.sin_cos();
            let (s1, c1) = t1.sin_cos();
            let base = self.vertices.len() as u32;
            let n0 = normalize3(place(c0, s0, slope));
            let n1 = normalize3(place(c1, s1, slope));
            for (position, normal) in [
                (place(ra * c0, ra * s0, a), n0),
                (place(ra * c1, ra * s1, a), n1),
                (place(rb * c1, rb * s1, b), n1),
                (place(rb * c0, rb * s0, b), n0),
            ] {
                self.vertices.push(Vertex {
                    position,
                    normal,
                    color,
                });
            }
            self.indices
                .extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
            // Caps as fans around the axis.
            for (w, r, sign) in [(a, ra, -1.0_f32), (b, rb, 1.0)] {
                if r <= 0.0 {
                    continue;
                }
                let base = self.vertices.len() as u32;
                let normal = place(0.0, 0.0, sign);
                for position in [
                    place(0.0, 0.0, w),
                    place(r * c0, r * s0, w),
                    place(r * c1, r * s1, w),
                ] {
                    self.vertices.push(Vertex {
                        position,
                        normal,
                        color,
                    });
                }
                if sign > 0.0 {
                    self.indices.extend_from_slice(&[base, base + 1, base + 2]);
                } else {
                    self.indices.extend_from_slice(&[base, base + 2, base + 1]);
                }
            }
        }
    }

    /// Adds a UV sphere of radius `r` centred at the origin.
    pub fn add_sphere(&mut self, r: f32, rings: u32, segments: u32, color: [f32; 4]) {
        let base = self.vertices.len() as u32;
        for i in 0..=rings {
            let theta = std::f32::consts::PI * i as f32 / rings as f32;
            for j in 0..=segments {
                let phi = std::f32::consts::TAU * j as f32 / segments as f32;
                let n = [
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                ];
                self.vertices.push(Vertex {
                    position: [n[0] * r, n[1] * r, n[2] * r],
                    normal: n,
                    color,
                });
            }
        }
        let stride = segments + 1;
        for i in 0..rings {
            for j in 0..segments {
                let a = base + i * stride + j;
                let b = a + stride;
                self.indices
                    .extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
            }
        }
    }
}

fn normalize3(v: [f32; 3]) -> [f32; 3] {
    Vec3::from_array(v).normalize_or(Vec3::Z).to_array()
}

/// How finely curved surfaces are divided.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Detail {
    /// As drawn at full quality.
    Full,
    /// Half the segments around and along: about a quarter of a sphere's triangles, for
    /// software rendering, where each vertex costs CPU time.
    Coarse,
}

impl Detail {
    fn divide(self, full: u32) -> u32 {
        match self {
            Self::Full => full,
            Self::Coarse => (full / 2).max(3),
        }
    }
}

/// The mesh of `shape` at `detail`.
#[must_use]
pub fn for_shape(shape: crate::Shape, detail: Detail) -> Mesh {
    match shape {
        crate::Shape::Aeroplane => aeroplane(detail),
        crate::Shape::Arrow => arrow(detail),
        crate::Shape::Sphere => sphere(detail),
        crate::Shape::Dot => dot(detail),
        crate::Shape::Cylinder => cylinder(detail),
    }
}

/// The aeroplane: nose +x (orange), left wing +y (red), right wing −y (green), fin +z (yellow).
#[must_use]
pub fn aeroplane(detail: Detail) -> Mesh {
    let mut m = Mesh::default();
    let hull_top = srgb_hex(0xF2F2EE);
    let hull_side = srgb_hex(0xC9CCD3);
    let hull_belly = srgb_hex(0x5A6270);
    let port = srgb_hex(0xD8322E);
    let starboard = srgb_hex(0x2FA84F);
    let fin = srgb_hex(0xF4C20D);
    let nose = srgb_hex(0xF07A1A);
    let glass = srgb_hex(0x2B5BA8);
    let tailplane = srgb_hex(0x8FA3BF);
    m.add_box(
        [0.0, 0.0, 0.0],
        [0.8, 0.13, 0.13],
        [
            hull_side, hull_side, hull_side, hull_side, hull_top, hull_belly,
        ],
    );
    m.add_cone(0, 0.8, 1.18, 0.13, 0.0, detail.divide(24), nose);
    m.add_cone(0, -1.05, -0.8, 0.05, 0.13, detail.divide(24), hull_side);
    let wing = |c: [f32; 4]| [c, c, c, c, c, [c[0] * 0.6, c[1] * 0.6, c[2] * 0.6, 1.0]];
    m.add_box([0.05, 0.55, 0.0], [0.24, 0.42, 0.03], wing(port));
    m.add_box([0.05, -0.55, 0.0], [0.24, 0.42, 0.03], wing(starboard));
    m.add_box([-0.7, 0.0, 0.32], [0.16, 0.025, 0.2], [fin; 6]);
    m.add_box([-0.72, 0.0, 0.02], [0.11, 0.34, 0.02], [tailplane; 6]);
    m.add_box([0.42, 0.0, 0.15], [0.17, 0.09, 0.05], [glass; 6]);
    m
}

/// A unit arrow along +z from the origin: shaft and head, for axes and vectors.
#[must_use]
pub fn arrow(detail: Detail) -> Mesh {
    let mut m = Mesh::default();
    let white = [1.0, 1.0, 1.0, 1.0];
    m.add_cone(2, 0.0, 0.86, 0.018, 0.018, detail.divide(12), white);
    m.add_cone(2, 0.86, 1.0, 0.05, 0.0, detail.divide(16), white);
    m
}

/// A unit sphere, white (tinted per instance).
#[must_use]
pub fn sphere(detail: Detail) -> Mesh {
    let mut m = Mesh::default();
    m.add_sphere(
        1.0,
        detail.divide(24),
        detail.divide(48),
        [1.0, 1.0, 1.0, 1.0],
    );
    m
}

/// A coarse unit sphere, white: the joints of tubes, matching the cylinders' sides.
#[must_use]
pub fn dot(detail: Detail) -> Mesh {
    let mut m = Mesh::default();
    m.add_sphere(
        1.0,
        detail.divide(6),
        detail.divide(12),
        [1.0, 1.0, 1.0, 1.0],
    );
    m
}

/// A cylinder of radius 1 along +z from 0 to 1, white (tinted per instance).
#[must_use]
pub fn cylinder(detail: Detail) -> Mesh {
    let mut m = Mesh::default();
    m.add_cone(
        2,
        0.0,
        1.0,
        1.0,
        1.0,
        detail.divide(12),
        [1.0, 1.0, 1.0, 1.0],
    );
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn meshes_are_well_formed_and_coarse_ones_smaller() {
        for shape in crate::Shape::ALL {
            let [full, coarse] = [Detail::Full, Detail::Coarse].map(|d| for_shape(shape, d));
            assert!(
                shape == crate::Shape::Aeroplane && coarse.indices.len() < full.indices.len()
                    || coarse.indices.len() * 2 <= full.indices.len(),
                "{shape:?}: {} indices coarse, {} full",
                coarse.indices.len(),
                full.indices.len()
            );
        }
        for mesh in crate::Shape::ALL
            .into_iter()
            .flat_map(|s| [for_shape(s, Detail::Full), for_shape(s, Detail::Coarse)])
        {
            assert_eq!(mesh.indices.len() % 3, 0);
            assert!(
                mesh.indices
                    .iter()
                    .all(|&i| (i as usize) < mesh.vertices.len())
            );
            for v in &mesh.vertices {
                let n = Vec3::from_array(v.normal);
                assert!((n.length() - 1.0).abs() < 1e-4, "normal not unit: {n:?}");
            }
        }
    }

    #[test]
    fn aeroplane_is_asymmetric() {
        // Left (+y) and right (−y) wings differ in colour; the fin is only above.
        let m = aeroplane(Detail::Full);
        let colour_at = |pred: &dyn Fn([f32; 3]) -> bool| {
            m.vertices
                .iter()
                .find(|v| pred(v.position))
                .map(|v| v.color)
        };
        let left = colour_at(&|p| p[1] > 0.9).unwrap();
        let right = colour_at(&|p| p[1] < -0.9).unwrap();
        assert!(left.iter().zip(right).any(|(a, b)| (a - b).abs() > 0.1));
        assert!(m.vertices.iter().all(|v| v.position[2] > -0.2));
        assert!(m.vertices.iter().any(|v| v.position[2] > 0.5));
    }
}
