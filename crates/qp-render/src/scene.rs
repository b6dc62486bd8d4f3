//! What a frame shows: a camera and a list of shapes with their transforms.
//!
//! Lessons build a [`Scene`]; the renderer draws it. Nothing here knows about lessons.

use qp_core::{Mat3, Vec3};

use crate::math::Mat4;

/// The built-in shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shape {
    /// The asymmetric aeroplane (nose +x, left wing +y, fin +z).
    Aeroplane,
    /// A unit arrow along +z.
    Arrow,
    /// A unit sphere.
    Sphere,
    /// A coarse unit sphere (144 triangles instead of 2 304) for the joints of thin tubes.
    ///
    /// A path of 200 points drew 200 full spheres: most of a frame's triangles, a few
    /// pixels each, and most of the first frame's time in a software rasteriser.
    Dot,
    /// A cylinder of radius 1 from z = 0 to z = 1, for path segments and arcs.
    Cylinder,
}

impl Shape {
    /// Every shape, in the order the renderer uploads them.
    pub const ALL: [Self; 5] = [
        Self::Aeroplane,
        Self::Arrow,
        Self::Sphere,
        Self::Dot,
        Self::Cylinder,
    ];
}

/// One shape placed in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawItem {
    /// Which mesh.
    pub shape: Shape,
    /// Maps body coordinates to world coordinates.
    pub world_from_body: Mat4,
    /// Linear RGB multiplier and opacity (alpha < 1 draws after the opaque items).
    pub tint: [f32; 4],
    /// Whether the item is shaded by the light (false for axes and markers).
    pub lit: bool,
}

impl DrawItem {
    /// An arrow from `origin` along `direction` (any length > 0) with the given length and colour.
    #[must_use]
    pub fn arrow(origin: Vec3<f32>, direction: Vec3<f32>, length: f32, tint: [f32; 4]) -> Self {
        let z = direction.normalize_or(Vec3::Z);
        // Any vector not parallel to z gives the other two axes of the arrow's frame.
        let helper = if z.z.abs() < 0.9 { Vec3::Z } else { Vec3::X };
        let x = helper.cross(z).normalize_or(Vec3::Z);
        let y = z.cross(x);
        Self {
            shape: Shape::Arrow,
            world_from_body: Mat4::from_linear_translation(
                &Mat3::from_cols(x, y, z * length),
                origin,
            ),
            tint,
            lit: false,
        }
    }
}

impl DrawItem {
    /// A sphere of radius `r` centred at `center`.
    #[must_use]
    pub fn sphere(center: Vec3<f32>, r: f32, tint: [f32; 4], lit: bool) -> Self {
        Self {
            shape: Shape::Sphere,
            world_from_body: Mat4::from_translation(center)
                .mul(&Mat4::from_scale(Vec3::new(r, r, r))),
            tint,
            lit,
        }
    }

    /// A cylinder of radius `r` from `a` to `b` (nothing sensible if a = b: check before calling).
    #[must_use]
    pub fn segment(a: Vec3<f32>, b: Vec3<f32>, r: f32, tint: [f32; 4]) -> Self {
        let d = b - a;
        let mut item = Self::arrow(a, d, d.length(), tint);
        item.shape = Shape::Cylinder;
        // Scale the two radial axes (columns 0 and 1) to the radius.
        for c in 0..2 {
            for r_ in 0..3 {
                item.world_from_body.cols[c][r_] *= r;
            }
        }
        item
    }
}

/// The views' background as sRGB hex (a dark blue-grey; the 2D lessons paint the same).
pub const BACKGROUND: u32 = 0x1B1F27;

/// The world axes' colours as sRGB hex: x red, y green, z blue.
pub const WORLD_AXIS_COLOURS: [u32; 3] = [0xE5484D, 0x46A758, 0x3E7BFA];

/// An orbit camera around the origin; z is up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Angle around the world z axis, radians (0 looks from +x).
    pub yaw: f32,
    /// Elevation above the xy plane, radians, kept inside (−π/2, π/2).
    pub pitch: f32,
    /// Distance from the origin, world units.
    pub distance: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            yaw: 0.6,
            pitch: 0.45,
            distance: 5.0,
            fov_y: 0.75,
        }
    }
}

impl OrbitCamera {
    /// The largest |pitch|, radians: just short of the poles, where the view's "up" would flip.
    pub const PITCH_LIMIT: f32 = 1.5;
    /// The nearest distance, world units: the aeroplane (about 2.4 long) still fits the view.
    pub const DISTANCE_MIN: f32 = 1.5;
    /// The farthest distance, world units.
    pub const DISTANCE_MAX: f32 = 30.0;

    /// Turns the camera by `yaw` and `pitch` radians: yaw stays in [−π, π) (short share
    /// links), pitch within ±[`Self::PITCH_LIMIT`]; non-finite input changes nothing.
    pub fn orbit(&mut self, yaw: f32, pitch: f32) {
        if yaw.is_finite() && pitch.is_finite() {
            let pi = std::f32::consts::PI;
            self.yaw = (self.yaw + yaw + pi).rem_euclid(std::f32::consts::TAU) - pi;
            self.pitch = (self.pitch + pitch).clamp(-Self::PITCH_LIMIT, Self::PITCH_LIMIT);
        }
    }

    /// Multiplies the distance by `factor`, kept in [[`Self::DISTANCE_MIN`], [`Self::DISTANCE_MAX`]];
    /// a non-finite or non-positive factor changes nothing.
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance * factor).clamp(Self::DISTANCE_MIN, Self::DISTANCE_MAX);
        }
    }

    /// The camera position in world space.
    #[must_use]
    pub fn eye(&self) -> Vec3<f32> {
        let pitch = self.pitch.clamp(-Self::PITCH_LIMIT, Self::PITCH_LIMIT);
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = pitch.sin_cos();
        let d = self.distance.max(0.1);
        Vec3::new(d * cp * cy, d * cp * sy, d * sp)
    }

    /// The camera's right, up and towards-viewer unit vectors in world space (z is up).
    #[must_use]
    pub fn view_basis(&self) -> [Vec3<f32>; 3] {
        let back = self.eye().normalize_or(Vec3::Z);
        // As `look_at`: right = forward × up with forward = −back, then up = right × forward.
        let right = (-back).cross(Vec3::Z).normalize_or(Vec3::X);
        [right, right.cross(-back), back]
    }

    /// Maps world coordinates to clip coordinates for a viewport of the given aspect (width / height).
    #[must_use]
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        let view = Mat4::look_at(self.eye(), Vec3::ZERO, Vec3::Z);
        // Narrow viewports would crop the object: widen the vertical field instead.
        let fov = if aspect < 1.0 {
            2.0 * ((0.5 * self.fov_y).tan() / aspect).atan()
        } else {
            self.fov_y
        };
        let far = self.distance.max(0.1) * 4.0 + 10.0;
        Mat4::perspective(fov, aspect, 0.05, far).mul(&view)
    }

    /// The distance at which a ball of `radius` (world units) about the origin fits any view
    /// seen from any direction, a `margin` (a fraction of the view's half-size, in [0, 0.9])
    /// kept clear along its edges. Narrow views widen their vertical field (see
    /// [`Self::clip_from_world`]), so the view's aspect does not matter.
    #[must_use]
    pub fn fit_distance(&self, radius: f32, margin: f32) -> f32 {
        let half = (0.5 * self.fov_y).tan() * (1.0 - margin.clamp(0.0, 0.9));
        // The ball's outline, seen from `d`, reaches tan(asin(r / d)) = r / √(d² − r²).
        radius.max(0.0) * (1.0 + 1.0 / (half * half)).sqrt()
    }

    /// Where a world point lands in a viewport of this aspect, in normalised device coordinates
    /// (x right and y up, both in [−1, 1] when visible); `None` behind the camera.
    #[must_use]
    pub fn project(&self, world: Vec3<f32>, aspect: f32) -> Option<[f32; 2]> {
        let [x, y, _, w] = self.clip_from_world(aspect).transform_point4(world);
        (w > 1e-4 && x.is_finite() && y.is_finite()).then(|| [x / w, y / w])
    }
}

/// A short text pinned to a point of the scene (an axis name), drawn over the picture by the UI.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Where the text is centred, world coordinates.
    pub position: Vec3<f32>,
    /// The text.
    pub text: &'static str,
    /// Linear RGBA colour.
    pub tint: [f32; 4],
}

/// Everything one viewport draws in one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The camera.
    pub camera: OrbitCamera,
    /// Linear RGBA background.
    pub background: [f32; 4],
    /// Shapes to draw.
    pub items: Vec<DrawItem>,
    /// Texts over the picture (the renderer does not draw them; the UI does, at their projection).
    pub labels: Vec<Label>,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            camera: OrbitCamera::default(),
            background: crate::colour::srgb_hex(BACKGROUND),
            items: Vec::new(),
            labels: Vec::new(),
        }
    }
}

impl Scene {
    /// Adds a polyline through `points` as a tube of radius `r` (joints rounded by small spheres).
    pub fn add_polyline(&mut self, points: &[Vec3<f32>], r: f32, tint: [f32; 4]) {
        for w in points.windows(2) {
            if (w[1] - w[0]).length_squared() > 1e-12 {
                self.items.push(DrawItem::segment(w[0], w[1], r, tint));
                let mut joint = DrawItem::sphere(w[1], r, tint, false);
                joint.shape = Shape::Dot;
                self.items.push(joint);
            }
        }
    }

    /// Adds the three axes of a body frame (columns of `world_from_body`'s linear part): x red, y green, z blue, thinner and lighter than the world axes.
    pub fn add_body_axes(&mut self, world_from_body: &Mat4, length: f32) {
        let colours = [0xFF9A9D, 0x9BE3A6, 0x9DBBFF].map(crate::colour::srgb_hex);
        for (i, tint) in colours.into_iter().enumerate() {
            let dir = world_from_body.linear_col(i);
            let len = dir.length();
            if len > 1e-6 && len.is_finite() {
                let mut item = DrawItem::arrow(Vec3::ZERO, dir, length * len, tint);
                // Thinner: scale the radial axes.
                for col in 0..2 {
                    for row in 0..3 {
                        item.world_from_body.cols[col][row] *= 0.7;
                    }
                }
                self.items.push(item);
            }
        }
    }

    /// Adds the three world axes as arrows, x red, y green, z blue, each named at its tip.
    pub fn add_world_axes(&mut self, length: f32) {
        let colours = WORLD_AXIS_COLOURS.map(crate::colour::srgb_hex);
        for (i, (tint, text)) in colours.into_iter().zip(["x", "y", "z"]).enumerate() {
            let dir = [Vec3::X, Vec3::Y, Vec3::Z][i];
            self.items
                .push(DrawItem::arrow(Vec3::ZERO, dir, length, tint));
            self.labels.push(Label {
                position: dir * (length * 1.1),
                text,
                tint,
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ball_at_its_fit_distance_stays_inside_the_margin_from_every_direction_and_aspect() {
        let (radius, margin) = (1.9, 0.15);
        for aspect in [0.4, 1.0, 1.6, 3.0] {
            for k in 0..24 {
                let camera = OrbitCamera {
                    yaw: k as f32 * 0.27 - 3.1,
                    pitch: (k as f32 * 0.13).sin() * OrbitCamera::PITCH_LIMIT,
                    ..OrbitCamera::default()
                };
                let camera = OrbitCamera {
                    distance: camera.fit_distance(radius, margin),
                    ..camera
                };
                let mut widest: f32 = 0.0;
                for i in 0..400 {
                    // Points spread over the ball's surface (a Fibonacci sphere).
                    let z = 1.0 - 2.0 * (i as f32 + 0.5) / 400.0;
                    let a = i as f32 * 2.399_963;
                    let r = (1.0 - z * z).sqrt();
                    let p = Vec3::new(r * a.cos(), r * a.sin(), z) * radius;
                    let [x, y] = camera.project(p, aspect).expect("in front");
                    widest = widest.max(x.abs()).max(y.abs());
                }
                assert!(
                    widest <= 1.0 - margin + 1e-4,
                    "aspect {aspect}, k {k}: {widest}"
                );
                // And not much smaller than it may be: the fit is tight from some direction.
                assert!(
                    widest > 1.0 - margin - 0.08,
                    "aspect {aspect}, k {k}: {widest}"
                );
            }
        }
    }

    #[test]
    fn the_view_basis_is_orthonormal_right_handed_and_matches_the_view_matrix() {
        for (yaw, pitch) in [(0.6, 0.45), (-3.0, 1.5), (2.0, -1.5), (0.0, 0.0)] {
            let camera = OrbitCamera {
                yaw,
                pitch,
                ..OrbitCamera::default()
            };
            let [r, u, b] = camera.view_basis();
            for v in [r, u, b] {
                assert!((v.length() - 1.0).abs() < 1e-5, "{v:?}");
            }
            assert!(r.dot(u).abs() < 1e-5 && r.dot(b).abs() < 1e-5 && u.dot(b).abs() < 1e-5);
            assert!(r.cross(u).dot(b) > 0.999, "right × up = towards the viewer");
            // The view matrix sends the eye's right and up to view-space x and y.
            let view = Mat4::look_at(camera.eye(), Vec3::ZERO, Vec3::Z);
            let o = view.transform_point(Vec3::ZERO);
            assert!((view.transform_point(r) - o).max_abs_diff(Vec3::X) < 1e-5);
            assert!((view.transform_point(u) - o).max_abs_diff(Vec3::Y) < 1e-5);
        }
    }

    #[test]
    #[allow(clippy::float_cmp, reason = "a clamped value is exactly its limit")]
    fn orbit_and_zoom_keep_the_camera_in_its_limits() {
        let mut camera = OrbitCamera::default();
        camera.orbit(100.0, 100.0);
        assert!((-std::f32::consts::PI..std::f32::consts::PI).contains(&camera.yaw));
        assert_eq!(camera.pitch, OrbitCamera::PITCH_LIMIT);
        camera.orbit(f32::NAN, 0.0);
        assert!(camera.yaw.is_finite());
        camera.zoom(1e9);
        assert_eq!(camera.distance, OrbitCamera::DISTANCE_MAX);
        camera.zoom(1e-9);
        assert_eq!(camera.distance, OrbitCamera::DISTANCE_MIN);
        camera.zoom(f32::INFINITY);
        camera.zoom(-1.0);
        assert_eq!(camera.distance, OrbitCamera::DISTANCE_MIN);
    }
}
