//! What a frame shows: a camera and a list of shapes with their transforms.
//!
//! Lessons build a [`Scene`]; the renderer draws it. Nothing here knows about lessons.

use crate::math::{Mat4, cross, normalize};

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
    pub fn arrow(origin: [f32; 3], direction: [f32; 3], length: f32, tint: [f32; 4]) -> Self {
        let z = normalize(direction);
        // Any vector not parallel to z gives the other two axes of the arrow's frame.
        let helper = if z[2].abs() < 0.9 {
            [0.0, 0.0, 1.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let x = normalize(cross(helper, z));
        let y = cross(z, x);
        let linear = [
            [x[0], y[0], z[0] * length],
            [x[1], y[1], z[1] * length],
            [x[2], y[2], z[2] * length],
        ];
        Self {
            shape: Shape::Arrow,
            world_from_body: Mat4::from_linear_translation(linear, origin),
            tint,
            lit: false,
        }
    }
}

impl DrawItem {
    /// A sphere of radius `r` centred at `center`.
    #[must_use]
    pub fn sphere(center: [f32; 3], r: f32, tint: [f32; 4], lit: bool) -> Self {
        Self {
            shape: Shape::Sphere,
            world_from_body: Mat4::from_translation(center).mul(&Mat4::from_scale([r, r, r])),
            tint,
            lit,
        }
    }

    /// A cylinder of radius `r` from `a` to `b` (nothing sensible if a = b: check before calling).
    #[must_use]
    pub fn segment(a: [f32; 3], b: [f32; 3], r: f32, tint: [f32; 4]) -> Self {
        let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let mut item = Self::arrow(a, d, len, tint);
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
    /// The camera position in world space.
    #[must_use]
    pub fn eye(&self) -> [f32; 3] {
        let pitch = self.pitch.clamp(-1.55, 1.55);
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = pitch.sin_cos();
        let d = self.distance.max(0.1);
        [d * cp * cy, d * cp * sy, d * sp]
    }

    /// Maps world coordinates to clip coordinates for a viewport of the given aspect (width / height).
    #[must_use]
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        let view = Mat4::look_at(self.eye(), [0.0; 3], [0.0, 0.0, 1.0]);
        // Narrow viewports would crop the object: widen the vertical field instead.
        let fov = if aspect < 1.0 {
            2.0 * ((0.5 * self.fov_y).tan() / aspect).atan()
        } else {
            self.fov_y
        };
        let far = self.distance.max(0.1) * 4.0 + 10.0;
        Mat4::perspective(fov, aspect, 0.05, far).mul(&view)
    }

    /// Where a world point lands in a viewport of this aspect, in normalised device coordinates
    /// (x right and y up, both in [−1, 1] when visible); `None` behind the camera.
    #[must_use]
    pub fn project(&self, world: [f32; 3], aspect: f32) -> Option<[f32; 2]> {
        let [x, y, _, w] = self.clip_from_world(aspect).transform_point4(world);
        (w > 1e-4 && x.is_finite() && y.is_finite()).then(|| [x / w, y / w])
    }
}

/// A short text pinned to a point of the scene (an axis name), drawn over the picture by the UI.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Where the text is centred, world coordinates.
    pub position: [f32; 3],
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
            background: crate::mesh::srgb_hex(0x1B1F27),
            items: Vec::new(),
            labels: Vec::new(),
        }
    }
}

impl Scene {
    /// Adds a polyline through `points` as a tube of radius `r` (joints rounded by small spheres).
    pub fn add_polyline(&mut self, points: &[[f32; 3]], r: f32, tint: [f32; 4]) {
        for w in points.windows(2) {
            let d = [w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]];
            if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 1e-12 {
                self.items.push(DrawItem::segment(w[0], w[1], r, tint));
                let mut joint = DrawItem::sphere(w[1], r, tint, false);
                joint.shape = Shape::Dot;
                self.items.push(joint);
            }
        }
    }

    /// Adds the three axes of a body frame (columns of `world_from_body`'s linear part): x red, y green, z blue, thinner and lighter than the world axes.
    pub fn add_body_axes(&mut self, world_from_body: &Mat4, length: f32) {
        let colours = [0xFF9A9D, 0x9BE3A6, 0x9DBBFF].map(crate::mesh::srgb_hex);
        for (i, tint) in colours.into_iter().enumerate() {
            let c = world_from_body.cols[i];
            let dir = [c[0], c[1], c[2]];
            let len = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
            if len > 1e-6 && len.is_finite() {
                let mut item = DrawItem::arrow([0.0; 3], dir, length * len, tint);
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
        let colours = WORLD_AXIS_COLOURS.map(crate::mesh::srgb_hex);
        for (i, (tint, text)) in colours.into_iter().zip(["x", "y", "z"]).enumerate() {
            let mut dir = [0.0; 3];
            dir[i] = 1.0;
            self.items
                .push(DrawItem::arrow([0.0; 3], dir, length, tint));
            let mut position = [0.0; 3];
            position[i] = length * 1.1;
            self.labels.push(Label {
                position,
                text,
                tint,
            });
        }
    }
}
