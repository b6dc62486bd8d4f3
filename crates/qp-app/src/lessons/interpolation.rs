//! Interpolation between orientations: slerp against nlerp, lerp, Euler-angle lerp and matrix lerp;
//! squad through keyframes.

use qp_core::interp::{self, Method};
use qp_core::{EulerSequence, Mat3, Quat, Squad, Vec3};
use qp_render::{DrawItem, OrbitCamera, Scene};

use super::common::{self, AxisAngleInput};
use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::plot::{self, Series};
use crate::timeline::Timeline;
use crate::viewport;

/// Euler convention used by the naive Euler-angle lerp (aerospace yaw–pitch–roll).
const EULER: EulerSequence = EulerSequence::ZYX;
/// Samples of each curve (paths and plots).
const SAMPLES: usize = 64;
/// The least width and height of one view of the grid (points): smaller, and the lesson
/// shows one view at a time with a selector (a phone held upright).
const MIN_VIEW: f32 = 160.0;

/// One method shown by the lesson.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shown {
    /// Spherical linear interpolation.
    Slerp,
    /// Normalised lerp.
    Nlerp,
    /// Unnormalised lerp (the object scales).
    Lerp,
    /// Lerp of ZYX Euler angles.
    Euler,
    /// Element-wise matrix lerp (the object shears and shrinks).
    Matrix,
}

impl Shown {
    const ALL: [Self; 5] = [
        Self::Slerp,
        Self::Nlerp,
        Self::Lerp,
        Self::Euler,
        Self::Matrix,
    ];

    fn name(self, s: &'static Strings) -> &'static str {
        match self {
            Self::Slerp => s.m_slerp,
            Self::Nlerp => s.m_nlerp,
            Self::Lerp => s.m_lerp,
            Self::Euler => s.m_euler,
            Self::Matrix => s.m_matrix,
        }
    }

    fn color(self) -> egui::Color32 {
        use crate::style::palette;
        match self {
            Self::Slerp => palette::SLERP,
            Self::Nlerp => palette::NLERP,
            Self::Lerp => palette::LERP,
            Self::Euler => palette::EULER_LERP,
            Self::Matrix => palette::MATRIX_LERP,
        }
    }

    fn method(self) -> Method {
        match self {
            Self::Slerp => Method::Slerp,
            Self::Nlerp => Method::Nlerp,
            Self::Lerp => Method::Lerp,
            Self::Euler => Method::EulerLerp(EULER),
            Self::Matrix => Method::MatrixLerp,
        }
    }
}

/// An orientation as (axis, degrees).
type Turn = ([f32; 3], f32);

fn presets(s: &'static Strings) -> [(&'static str, Turn, Turn); 4] {
    [
        (
            s.preset_quarter_turns,
            ([1.0, 0.0, 0.0], 90.0),
            ([0.0, 1.0, 0.0], 90.0),
        ),
        (
            s.preset_big_turn,
            ([0.0, 0.0, 1.0], 0.0),
            ([1.0, 1.0, 0.0], 170.0),
        ),
        (
            s.preset_antipodal,
            ([0.0, 0.0, 1.0], 10.0),
            ([0.0, 0.0, 1.0], 350.0),
        ),
        (
            s.preset_tumble,
            ([1.0, 0.0, 0.0], -60.0),
            ([0.3, 1.0, 0.6], 140.0),
        ),
    ]
}

/// Every method's curves: they depend on the endpoints and the path toggle, not on t, so
/// they are computed when those change instead of at every frame of the animation.
#[derive(Default)]
struct Curves {
    /// Start, end and `long_path` they were computed for (`None`: never computed).
    key: Option<(Quat<f32>, Quat<f32>, bool)>,
    /// The nose's path on the sphere as the viewport draws it (tube pieces), per method.
    paths: [Vec<DrawItem>; 5],
    /// Angle travelled from the start (°) against t, per method.
    angles: [Vec<[f32; 2]>; 5],
    /// Angular speed (° per unit of t) against t, per method.
    speeds: [Vec<[f32; 2]>; 5],
}

/// State of the interpolation lesson.
pub struct InterpolationLesson {
    /// The one method shown where the grid would be too small (not in the link: the layout's).
    page: Shown,
    /// The method the last picture showed alone, if it paged (then only its values are listed).
    paged: Option<Shown>,
    start: AxisAngleInput,
    end: AxisAngleInput,
    shown: [bool; 5],
    long_path: bool,
    overlay: bool,
    keyframe_mode: bool,
    keys: Vec<AxisAngleInput>,
    pub(super) timeline: Timeline,
    camera: OrbitCamera,
    curves: Curves,
    /// "Predict, then reveal": slerp's q(1/2) and the in-between pictures hidden until predicted.
    predict: common::Prediction<4>,
}

impl Default for InterpolationLesson {
    fn default() -> Self {
        Self {
            start: AxisAngleInput::new([1.0, 0.0, 0.0], -60.0),
            end: AxisAngleInput::new([0.3, 1.0, 0.6], 140.0),
            shown: [true, true, true, true, true],
            long_path: false,
            overlay: false,
            keyframe_mode: false,
            keys: vec![
                AxisAngleInput::new([0.0, 0.0, 1.0], 0.0),
                AxisAngleInput::new([0.0, 0.0, 1.0], 90.0),
                AxisAngleInput::new([1.0, 0.0, 0.0], 90.0),
                AxisAngleInput::new([0.0, 1.0, 1.0], 160.0),
            ],
            timeline: Timeline::new(1.0, 0.25, 0.05),
            camera: OrbitCamera::default(),
            curves: Curves::default(),
            predict: common::Prediction::default(),
            page: Shown::Slerp,
            paged: None,
        }
    }
}

impl InterpolationLesson {
    /// One method's view under a row of buttons choosing which, filling the lesson's area.
    fn one_view_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>, methods: &[Shown], t: f32) {
        if !methods.contains(&self.page) {
            self.page = methods[0];
        }
        ui.horizontal_wrapped(|ui| {
            for &m in methods {
                let text = egui::RichText::new(m.name(cx.s)).color(m.color());
                if ui.selectable_label(self.page == m, text).clicked() {
                    self.page = m;
                }
            }
        });
        let size = ui.available_size();
        let scene = self.method_scene(&[self.page], t);
        let view = viewport::show(ui, cx.s, 0, size, &mut self.camera, scene);
        crate::a11y::describe_view(ui, cx.s, &view, || self.told(cx.s, &[self.page], t));
    }

    /// What a view of `methods` at `t` shows, in words.
    fn told(&self, s: &'static Strings, methods: &[Shown], t: f32) -> String {
        if self.timeline.playing {
            let names: Vec<&str> = methods.iter().map(|m| m.name(s)).collect();
            return s.interp_told_playing.replace("{methods}", &names.join(", "));
        }
        if self.predict.hides() {
            return s.interp_told_hidden.to_owned();
        }
        let degrees = |a: f64| format!("{}°", crate::num::fixed(s, a.to_degrees(), 1));
        let (q0, _) = self.endpoints();
        methods
            .iter()
            .map(|&m| {
                let angle = interp::rotation_angle_between(q0, self.rotation_at(m, f64::from(t)));
                let total = interp::rotation_angle_between(q0, self.rotation_at(m, 1.0));
                let mut told = s
                    .interp_told
                    .replace("{method}", m.name(s))
                    .replace("{t}", &crate::num::fixed(s, t, 2))
                    .replace("{angle}", &degrees(angle))
                    .replace("{total}", &degrees(total));
                // Lerp and the matrix lerp change the aeroplane's size: a cube root of volume.
                let size = self.matrix_at(m, f64::from(t)).determinant().cbrt();
                if (size - 1.0).abs() > 0.005 {
                    told.push_str(
                        &s.interp_told_size
                            .replace("{size}", &crate::num::fixed(s, size, 2)),
                    );
                }
                told
            })
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The keyframe view at `t`, in words.
    fn told_keys(&self, s: &Strings, t: f32) -> String {
        let Some(spline) = self.squad() else {
            return String::new();
        };
        let last = (self.keys.len() - 1) as f64;
        let u = f64::from(t) * last;
        let from = (u.floor() as usize).min(self.keys.len() - 2) + 1;
        s.interp_told_keys
            .replace("{k}", &self.keys.len().to_string())
            .replace("{t}", &crate::num::fixed(s, t, 2))
            .replace("{from}", &from.to_string())
            .replace("{to}", &(from + 1).to_string())
            .replace("{pose}", &common::told_pose(s, spline.eval(u).cast()))
    }

    fn endpoints(&self) -> (Quat<f64>, Quat<f64>) {
        (self.start.quat.cast(), self.end.quat.cast())
    }

    /// The core's method for `shown`, with the endpoints it runs between (the long way when asked).
    fn method_between(&self, shown: Shown) -> (Method, Quat<f64>, Quat<f64>) {
        let (q0, q1) = self.endpoints();
        let (method, q1) = if self.long_path {
            shown.method().long_way(q1)
        } else {
            (shown.method(), q1)
        };
        (method, q0, q1)
    }

    /// The matrix of `shown` at `t` (not always a rotation: that is the point).
    fn matrix_at(&self, shown: Shown, t: f64) -> Mat3<f32> {
        let (method, q0, q1) = self.method_between(shown);
        let m = method.eval_mat3(q0, q1, t).cast::<f32>();
        if m.is_finite() { m } else { Mat3::identity() }
    }

    fn rotation_at(&self, shown: Shown, t: f64) -> Quat<f64> {
        let (method, q0, q1) = self.method_between(shown);
        method.eval(q0, q1, t)
    }

    fn squad(&self) -> Option<Squad<f64>> {
        let keys: Vec<Quat<f64>> = self.keys.iter().map(|k| k.quat.cast()).collect();
        Squad::new(&keys).ok()
    }

    /// Recomputes [`Curves`] if the endpoints or the path toggle changed since last time.
    fn refresh_curves(&mut self) {
        let key = Some((self.start.quat, self.end.quat, self.long_path));
        if self.curves.key == key {
            return;
        }
        let (q0, _) = self.endpoints();
        let at = |i: usize| i as f64 / SAMPLES as f64;
        let mut curves = Curves {
            key,
            ..Curves::default()
        };
        for m in Shown::ALL {
            let nose: Vec<Vec3<f32>> = (0..=SAMPLES)
                .map(|i| common::nose(&common::world_from_matrix(&self.matrix_at(m, at(i)))))
                .collect();
            let mut path = Scene::default();
            path.add_polyline(&nose, 0.014, common::rgba(m.color()));
            curves.paths[m as usize] = path.items;
            curves.angles[m as usize] = (0..=SAMPLES)
                .map(|i| {
                    let q = self.rotation_at(m, at(i));
                    [
                        at(i) as f32,
                        interp::rotation_angle_between(q0, q).to_degrees() as f32,
                    ]
                })
                .collect();
            let (method, a, b) = self.method_between(m);
            curves.speeds[m as usize] = method
                .speed_profile(a, b, SAMPLES + 1)
                .iter()
                .enumerate()
                .map(|(i, v)| [at(i) as f32, v.to_degrees() as f32])
                .collect();
        }
        self.curves = curves;
    }

    fn enabled(&self) -> Vec<Shown> {
        Shown::ALL
            .into_iter()
            .zip(self.shown)
            .filter_map(|(m, on)| on.then_some(m))
            .collect()
    }

    fn method_scene(&self, methods: &[Shown], t: f32) -> Scene {
        let mut scene = Scene::default();
        scene.add_world_axes(1.7);
        common::add_sphere_shell(&mut scene);
        let (q0, q1) = (self.start.quat, self.end.quat);
        scene
            .items
            .push(common::aeroplane(common::world_from_body(q0), 0.18));
        scene
            .items
            .push(common::aeroplane(common::world_from_body(q1), 0.18));
        if self.predict.hides() {
            return scene;
        }
        let solo = methods.len() == 1;
        for &m in methods {
            scene
                .items
                .extend_from_slice(&self.curves.paths[m as usize]);
            let now = common::world_from_matrix(&self.matrix_at(m, f64::from(t)));
            scene.items.push(if solo {
                common::aeroplane(now, 1.0)
            } else {
                common::tinted_aeroplane(now, m.color(), 1.0)
            });
            if solo {
                scene.add_body_axes(&now, 1.3);
            }
        }
        scene
    }

    fn keyframe_scene(&self, t: f32) -> Scene {
        let mut scene = Scene::default();
        scene.add_world_axes(1.7);
        common::add_sphere_shell(&mut scene);
        let Some(spline) = self.squad() else {
            return scene;
        };
        let last = (self.keys.len() - 1) as f64;
        for k in spline.keys() {
            scene
                .items
                .push(common::aeroplane(common::world_from_body(k.cast()), 0.18));
        }
        let n = SAMPLES * self.keys.len();
        let squad_path: Vec<Vec3<f32>> = (0..=n)
            .map(|i| spline.eval(i as f64 / n as f64 * last))
            .map(|q| common::nose(&common::world_from_body(q.cast())))
            .collect();
        scene.add_polyline(&squad_path, 0.016, common::rgba(Shown::Slerp.color()));
        // Piecewise slerp through the same keys: continuous, but with a kink at every key.
        let keys = spline.keys();
        let piecewise: Vec<Vec3<f32>> = (0..=n)
            .map(|i| {
                let u = i as f64 / n as f64 * last;
                let j = (u.floor() as usize).min(keys.len() - 2);
                interp::slerp(keys[j], keys[j + 1], u - j as f64, qp_core::Path::Shortest)
            })
            .map(|q| common::nose(&common::world_from_body(q.cast())))
            .collect();
        scene.add_polyline(
            &piecewise,
            0.01,
            common::rgba(crate::style::palette::PIECEWISE_PATH),
        );
        let now = spline.eval(f64::from(t) * last);
        let m = common::world_from_body(now.cast());
        scene.items.push(common::aeroplane(m, 1.0));
        scene.add_body_axes(&m, 1.3);
        scene
    }

    fn plots(&self, ui: &mut egui::Ui, s: &'static Strings) {
        let methods = self.enabled();
        let series = |curves: &[Vec<[f32; 2]>; 5]| -> Vec<Series<'_>> {
            methods
                .iter()
                .map(|&m| Series {
                    name: m.name(s),
                    color: m.color(),
                    points: curves[m as usize].clone(),
                })
                .collect()
        };
        let t_axis = plot::Axis {
            title: "t",
            scale: plot::Scale::Linear(""),
        };
        let angle_series = series(&self.curves.angles);
        ui.label(s.plot_angle);
        plot::line_plot(
            ui,
            s,
            &plot::Plot {
                label: s.plot_angle,
                x: t_axis,
                y: plot::Axis {
                    title: s.plot_angle_y,
                    scale: plot::Scale::Linear("°"),
                },
                height: 130.0,
                x_range: (0.0, 1.0),
                cursor: Some(self.timeline.t),
                y_ceiling: None,
            },
            &angle_series,
        );
        let speed_series = series(&self.curves.speeds);
        ui.label(s.plot_speed);
        // Matrix lerp's rotation part can spin many times faster than slerp mid-way: the plot
        // stops at three times slerp's speed so the other curves stay readable.
        let (q0, q1) = self.endpoints();
        let path = if self.long_path {
            qp_core::Path::Long
        } else {
            qp_core::Path::Shortest
        };
        let ceiling = (3.0 * interp::slerp_speed(q0, q1, path).to_degrees() as f32).max(30.0);
        plot::line_plot(
            ui,
            s,
            &plot::Plot {
                label: s.plot_speed,
                x: t_axis,
                y: plot::Axis {
                    title: s.plot_speed_y,
                    scale: plot::Scale::Linear("°"),
                },
                height: 130.0,
                x_range: (0.0, 1.0),
                cursor: Some(self.timeline.t),
                y_ceiling: Some(ceiling),
            },
            &speed_series,
        );
        for curve in &speed_series {
            let top = curve.points.iter().map(|p| p[1]).fold(0.0_f32, f32::max);
            if top > ceiling {
                ui.label(
                    s.plot_above
                        .replace("{name}", curve.name)
                        .replace("{max}", &crate::num::fixed(s, top, 0)),
                );
            }
        }
    }
}

impl Lesson for InterpolationLesson {
    fn key_values(&self, s: &'static Strings) -> Vec<egui::RichText> {
        let t = self.timeline.t;
        let mut lines = vec![egui::RichText::new(format!(
            "t = {}",
            crate::num::fixed(s, t, 3)
        ))];
        if self.predict.hides() && !self.keyframe_mode {
            return lines;
        }
        if self.keyframe_mode {
            if let Some(spline) = self.squad() {
                let last = (self.keys.len() - 1) as f64;
                let q = spline.eval(f64::from(t) * last).cast::<f32>();
                lines.push(egui::RichText::new(format!(
                    "{} q(t) = {}",
                    s.tag(s.keyframes),
                    common::format_quat(s, q)
                )));
            }
            return lines;
        }
        let methods = self.paged.map_or_else(|| self.enabled(), |m| vec![m]);
        for m in methods {
            // Matrix lerp has no quaternion: its determinant says how far from a rotation it is.
            let text = if m == Shown::Matrix {
                format!(
                    "{} det = {}",
                    s.tag(m.name(s)),
                    crate::num::fixed(s, self.matrix_at(m, f64::from(t)).determinant(), 3)
                )
            } else {
                let q = self.rotation_at(m, f64::from(t)).cast::<f32>();
                format!("{} q(t) = {}", s.tag(m.name(s)), common::format_quat(s, q))
            };
            lines.push(egui::RichText::new(text).color(m.color()));
        }
        lines
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.interpolation_intro);
        ui.horizontal_wrapped(|ui| {
            ui.selectable_value(&mut self.keyframe_mode, false, s.two_orientations);
            ui.selectable_value(&mut self.keyframe_mode, true, s.keyframes);
        });
        // Controls first, so Play and t stay in view above the long method list.
        self.timeline.ui(ui, s, "t");
        ui.separator();
        if self.keyframe_mode {
            self.keyframe_panel(ui, s);
        } else {
            self.two_panel(ui, s);
        }
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        if !cx.has_renderer {
            ui.centered_and_justified(|ui| ui.label(cx.s.no_gpu));
            return;
        }
        let t = self.timeline.t;
        let size = ui.available_size();
        self.paged = None;
        if self.keyframe_mode {
            let scene = self.keyframe_scene(t);
            let view = viewport::show(ui, cx.s, 0, size, &mut self.camera, scene);
            crate::a11y::describe_view(ui, cx.s, &view, || self.told_keys(cx.s, t));
            return;
        }
        self.refresh_curves();
        let methods = self.enabled();
        if self.overlay || methods.len() <= 1 {
            let scene = self.method_scene(&methods, t);
            let view = viewport::show(ui, cx.s, 0, size, &mut self.camera, scene);
            crate::a11y::describe_view(ui, cx.s, &view, || self.told(cx.s, &methods, t));
            return;
        }
        // Side by side: a grid with one viewport per method, sharing one camera; upright
        // views stack. Where the grid's cells would be thumbnails, one view at a time and a
        // selector of the methods instead.
        let n = methods.len();
        let cols = if size.x >= size.y {
            n.min(3)
        } else if n <= 3 {
            1
        } else {
            2
        };
        let rows = n.div_ceil(cols);
        let cell = egui::vec2(size.x / cols as f32, size.y / rows as f32);
        if cell.min_elem() < MIN_VIEW {
            self.one_view_ui(ui, cx, &methods, t);
            self.paged = Some(self.page);
            return;
        }
        let origin = ui.cursor().min;
        let mut camera = self.camera;
        // One band height for all, so that the pictures of a row line up.
        let names: Vec<&str> = methods.iter().map(|m| m.name(cx.s)).collect();
        let band = viewport::caption_band(ui, cell.x, &names);
        for (k, &m) in methods.iter().enumerate() {
            let pos = origin + egui::vec2((k % cols) as f32 * cell.x, (k / cols) as f32 * cell.y);
            let rect = egui::Rect::from_min_size(pos, cell);
            let scene = self.method_scene(&[m], t);
            let mut child = ui.new_child(egui::UiBuilder::new().max_rect(rect));
            let view = viewport::View::new(cx.s, k as u64, cell)
                .caption(m.name(cx.s), m.color(), band)
                .show(&mut child, &mut camera, scene);
            crate::a11y::describe_view(&child, cx.s, &view, || self.told(cx.s, &[m], t));
        }
        self.camera = camera;
        ui.allocate_rect(
            egui::Rect::from_min_size(origin, size),
            egui::Sense::hover(),
        );
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        common::visit_turn(v, "a", &mut self.start);
        common::visit_turn(v, "b", &mut self.end);
        v.flags("m", &mut self.shown);
        // On a small screen one method's view at a time: which one is part of what is shown.
        let mut page = Shown::ALL.iter().position(|m| *m == self.page).unwrap_or(0) as u64;
        v.uint("view", &mut page, 0..=Shown::ALL.len() as u64 - 1);
        self.page = Shown::ALL[usize::try_from(page).unwrap_or(0).min(Shown::ALL.len() - 1)];
        v.flag("long", &mut self.long_path);
        v.flag("ov", &mut self.overlay);
        v.flag("kf", &mut self.keyframe_mode);
        common::visit_turns(v, "k", &mut self.keys, 3..=crate::link::MAX_TURNS);
        self.timeline.visit_link(v);
        crate::lesson::visit_camera(v, "c", &mut self.camera);
        self.predict.visit(v);
    }
}

impl InterpolationLesson {
    fn two_panel(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(s.presets);
            egui::ComboBox::from_id_salt("interp_presets")
                .selected_text(s.choose)
                .show_ui(ui, |ui| {
                    for (name, a, b) in presets(s) {
                        if ui.selectable_label(false, name).clicked() {
                            self.start = AxisAngleInput::new(a.0, a.1);
                            self.end = AxisAngleInput::new(b.0, b.1);
                        }
                    }
                })
                .response
                .labelled_by(label.id);
        });
        ui.strong(s.start_orientation);
        self.start.ui(ui, s, "start", &self.camera);
        ui.strong(s.end_orientation);
        self.end.ui(ui, s, "end", &self.camera);
        ui.checkbox(&mut self.long_path, s.long_path);
        let dot = self.start.quat.dot(self.end.quat);
        ui.small(format!(
            "q0·q1 = {}  {}",
            crate::num::signed(s, dot, 3),
            if dot < 0.0 { s.dot_negative } else { "" }
        ));
        self.predict.toggle_ui(ui, s);
        let half = self.rotation_at(Shown::Slerp, 0.5).cast::<f32>();
        let (q0, q1) = (self.start.quat.cast::<f64>(), self.end.quat.cast::<f64>());
        let (path, other) = if self.long_path {
            (qp_core::Path::Long, qp_core::Path::Shortest)
        } else {
            (qp_core::Path::Shortest, qp_core::Path::Long)
        };
        // The averaged endpoints, signed as the chosen path takes them, left unnormalised.
        let toward = if (q0.dot(q1) < 0.0) == (path == qp_core::Path::Shortest) {
            -q1
        } else {
            q1
        };
        let mistakes = [
            (((q0 + toward) * 0.5).cast::<f32>().to_wxyz(), s.predict_not_normalised),
            (
                interp::slerp(q0, q1, 0.5, other).cast::<f32>().to_wxyz(),
                s.predict_other_path,
            ),
        ];
        self.predict.ui(
            ui,
            s,
            "slerp q(1/2)",
            &["1", "i", "j", "k"],
            common::Answer {
                numbers: half.to_wxyz(),
                mistakes: &mistakes,
            },
            common::same_rotation_numbers,
        );
        ui.separator();
        for (i, m) in Shown::ALL.into_iter().enumerate() {
            ui.horizontal_wrapped(|ui| {
                ui.checkbox(&mut self.shown[i], m.name(s));
                let (rect, _) =
                    ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
                ui.painter().rect_filled(rect, 3.0, m.color());
            });
        }
        ui.checkbox(&mut self.overlay, s.overlay);
        let t = f64::from(self.timeline.t);
        for m in self.enabled() {
            let mat = self.matrix_at(m, t);
            ui.small(format!(
                "{} det = {}, ‖RᵀR − I‖ = {}",
                s.tag(m.name(s)),
                crate::num::fixed(s, mat.determinant(), 3),
                crate::num::fixed(s, mat.orthogonality_error(), 3)
            ));
        }
        ui.separator();
        self.refresh_curves();
        self.plots(ui, s);
    }

    fn keyframe_panel(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        ui.label(s.keyframes_intro);
        let mut remove = None;
        let mut swap = None;
        let n = self.keys.len();
        for i in 0..n {
            ui.horizontal_wrapped(|ui| {
                ui.strong(format!("{} {}", s.key, i + 1));
                if ui
                    .add_enabled(i > 0, egui::Button::new(s.move_up))
                    .clicked()
                {
                    swap = Some((i - 1, i));
                }
                if ui
                    .add_enabled(i + 1 < n, egui::Button::new(s.move_down))
                    .clicked()
                {
                    swap = Some((i, i + 1));
                }
                if ui.add_enabled(n > 3, egui::Button::new(s.remove)).clicked() {
                    remove = Some(i);
                }
            });
            self.keys[i].ui(ui, s, &format!("key{i}"), &self.camera);
        }
        if let Some((a, b)) = swap {
            self.keys.swap(a, b);
        }
        if let Some(i) = remove {
            self.keys.remove(i);
        }
        if ui
            .add_enabled(n < crate::link::MAX_TURNS, egui::Button::new(s.add_key))
            .clicked()
        {
            self.keys.push(AxisAngleInput::new([0.0, 1.0, 0.0], 45.0));
        }
        ui.small(s.keyframes_legend);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_method_starts_and_ends_at_the_endpoints() {
        let lesson = InterpolationLesson::default();
        for m in Shown::ALL {
            let a = lesson.matrix_at(m, 0.0);
            let b = lesson.matrix_at(m, 1.0);
            assert!(
                a.max_abs_diff(&lesson.start.quat.to_mat3()) < 1e-4,
                "{m:?} at 0"
            );
            assert!(
                b.max_abs_diff(&lesson.end.quat.to_mat3()) < 1e-4,
                "{m:?} at 1"
            );
        }
    }

    #[test]
    fn matrix_lerp_is_not_a_rotation_midway() {
        let lesson = InterpolationLesson::default();
        let mid = lesson.matrix_at(Shown::Matrix, 0.5);
        assert!(mid.orthogonality_error() > 0.05);
        let slerp = lesson.matrix_at(Shown::Slerp, 0.5);
        assert!(slerp.orthogonality_error() < 1e-4);
    }
}
