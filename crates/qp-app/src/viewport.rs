//! The 3D viewport widget: an egui rectangle painted by the renderer through a wgpu paint callback.

use egui_wgpu::wgpu;
use qp_render::{OrbitCamera, Scene, ViewportRenderer};

use crate::i18n::Strings;

/// Registers the renderer in egui-wgpu's callback resources; call once per render state.
pub fn install_renderer(render_state: &egui_wgpu::RenderState) {
    let renderer = ViewportRenderer::new(
        &render_state.device,
        &render_state.adapter,
        render_state.target_format,
    );
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
}

/// Has the renderer draw each of its pipelines once, off screen (see [`ViewportRenderer::warm_up`]).
pub fn warm_up(render_state: &egui_wgpu::RenderState) {
    if let Some(renderer) = render_state
        .renderer
        .write()
        .callback_resources
        .get_mut::<ViewportRenderer>()
    {
        renderer.warm_up(&render_state.device, &render_state.queue);
    }
}

/// What a paint callback asks the renderer to draw.
enum ViewportCallback {
    /// A 3D viewport: `scene` drawn offscreen at `size_px`, then copied.
    Scene {
        id: u64,
        size_px: [u32; 2],
        scene: Scene,
        /// Reduced quality: no MSAA and coarse meshes.
        reduced: bool,
    },
    /// A flat background, gamma-encoded RGBA.
    Fill([f32; 4]),
}

impl egui_wgpu::CallbackTrait for ViewportCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        _queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Self::Scene {
            id,
            size_px,
            scene,
            reduced,
        } = self
            && let Some(renderer) = resources.get_mut::<ViewportRenderer>()
        {
            renderer.set_msaa(device, !*reduced);
            renderer.set_detail(if *reduced {
                qp_render::mesh::Detail::Coarse
            } else {
                qp_render::mesh::Detail::Full
            });
            renderer.prepare(*id, *size_px, scene);
        }
        Vec::new()
    }

    fn finish_prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        // Every view's prepare has run: the first callback to get here draws them all.
        if let Some(renderer) = resources.get_mut::<ViewportRenderer>() {
            renderer.flush(device, queue, encoder);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(renderer) = resources.get::<ViewportRenderer>() else {
            return;
        };
        match self {
            Self::Scene { id, .. } => {
                renderer.paint(pass, *id);
            }
            Self::Fill(rgba) => renderer.paint_fill(pass, *rgba),
        }
    }
}

/// A background rectangle of one opaque `color`: the renderer's flat fill when `gpu` is true.
///
/// egui's own rectangles are textured and blended; in Chromium without a GPU (`SwiftShader`)
/// a window-sized one took about 190 ms a frame at 1280×800, this flat fill about 3 ms.
/// Without the renderer, or for a translucent colour, this is egui's rectangle.
pub fn background(rect: egui::Rect, color: egui::Color32, gpu: bool) -> egui::Shape {
    if gpu && color.is_opaque() {
        egui_wgpu::Callback::new_paint_callback(
            rect,
            ViewportCallback::Fill(color.to_normalized_gamma_f32()),
        )
        .into()
    } else {
        egui::Shape::rect_filled(rect, 0.0, color)
    }
}

/// How much of each axis's resolution the 3D views get with reduced quality: a quarter of
/// the pixels to fill; the UI and the axis letters stay sharp.
pub const REDUCED_SCALE: f32 = 0.5;

fn reduced_id() -> egui::Id {
    egui::Id::unique("qp_viewport_reduced")
}

/// Draws the views of the frames that follow with reduced quality (no MSAA, half the
/// resolution, for software rendering) or full quality.
pub fn set_reduced(ctx: &egui::Context, reduced: bool) {
    ctx.data_mut(|d| d.insert_temp(reduced_id(), reduced));
}

fn no_scenes_id() -> egui::Id {
    egui::Id::unique("qp_viewport_no_scenes")
}

/// Leaves the 3D pictures out of the views of the frames that follow (their labels stay):
/// the floor the page's frame rate is measured against (`?no3d`).
pub fn set_scenes_drawn(ctx: &egui::Context, drawn: bool) {
    ctx.data_mut(|d| d.insert_temp(no_scenes_id(), !drawn));
}

fn focused_view_id() -> egui::Id {
    egui::Id::unique("qp_viewport_focused")
}

/// Whether a 3D view has the keyboard's focus (its arrows turn it: they do not step the
/// lesson's animation).
#[must_use]
pub fn has_keyboard(ctx: &egui::Context) -> bool {
    let focused = ctx.memory(egui::Memory::focused);
    focused.is_some() && focused == ctx.data(|d| d.get_temp::<egui::Id>(focused_view_id()))
}

/// A turn of the view per arrow key press, radians.
const KEY_TURN: f32 = std::f32::consts::PI / 12.0;
/// The distance's factor per + press (− divides by it).
const KEY_ZOOM: f32 = 0.85;

/// The focused view's keys: the arrows orbit as a drag the same way would, + and − zoom,
/// 0 goes back to the default camera (held keys repeat).
fn turn_by_keys(ui: &egui::Ui, response: &egui::Response, camera: &mut OrbitCamera) {
    use egui::Key;
    ui.data_mut(|d| d.insert_temp(focused_view_id(), response.id));
    // The arrows are the view's while it has the focus: egui would move the focus with them.
    ui.memory_mut(|m| {
        m.set_focus_lock_filter(
            response.id,
            egui::EventFilter {
                horizontal_arrows: true,
                vertical_arrows: true,
                ..Default::default()
            },
        );
    });
    let presses = |keys: &[egui::Key]| {
        ui.input(|i| {
            i.events
                .iter()
                .filter(|e| {
                    matches!(e, egui::Event::Key { key, pressed: true, .. } if keys.contains(key))
                })
                .count() as f32
        })
    };
    let right = presses(&[Key::ArrowRight]) - presses(&[Key::ArrowLeft]);
    let down = presses(&[Key::ArrowDown]) - presses(&[Key::ArrowUp]);
    let closer = presses(&[Key::Plus, Key::Equals]) - presses(&[Key::Minus]);
    if right != 0.0 || down != 0.0 {
        camera.orbit(-right * KEY_TURN, down * KEY_TURN);
    }
    if closer != 0.0 {
        camera.zoom(KEY_ZOOM.powf(closer));
    }
    if presses(&[Key::Num0]) > 0.0 {
        *camera = OrbitCamera::default();
    }
}

fn locked_id() -> egui::Id {
    egui::Id::unique("qp_viewport_locked")
}

/// Locks every view of the frames that follow: the pointer no longer moves the camera or
/// what a lesson lets a reader drag (an embed's `lock=1`).
pub fn set_locked(ctx: &egui::Context, locked: bool) {
    ctx.data_mut(|d| d.insert_temp(locked_id(), locked));
}

/// What a view senses: drags and clicks, or nothing but hovering when locked.
#[must_use]
pub fn sense(ui: &egui::Ui) -> egui::Sense {
    if ui.data(|d| d.get_temp(locked_id())).unwrap_or(false) {
        egui::Sense::hover()
    } else {
        egui::Sense::click_and_drag()
    }
}

/// Shows a 3D viewport filling `size`, with orbit (drag), zoom (wheel, pinch) and reset (double-click).
///
/// `id` distinguishes viewports that are on screen together. Returns the widget's response.
pub fn show(
    ui: &mut egui::Ui,
    s: &Strings,
    id: u64,
    size: egui::Vec2,
    camera: &mut OrbitCamera,
    scene: Scene,
) -> egui::Response {
    View::new(s, id, size).show(ui, camera, scene)
}

/// A view about to be shown: [`show`], with options.
pub struct View<'a> {
    s: &'a Strings,
    id: u64,
    size: egui::Vec2,
    caption: Option<(&'a str, egui::Color32, f32)>,
}

impl<'a> View<'a> {
    /// A view filling `size`; `id` distinguishes views that are on screen together.
    #[must_use]
    pub fn new(s: &'a Strings, id: u64, size: egui::Vec2) -> Self {
        Self {
            s,
            id,
            size,
            caption: None,
        }
    }

    /// A caption in `colour`, in a band `band` points high above the picture (see
    /// [`caption_band`]), for the small views of a grid: nothing is drawn under the caption,
    /// and the picture is framed so that the scene's labels, and the arrows they name, stay
    /// inside it from every direction at the camera's default distance.
    #[must_use]
    pub fn caption(mut self, text: &'a str, colour: egui::Color32, band: f32) -> Self {
        self.caption = Some((text, colour, band));
        self
    }

    /// Adds the view; its response.
    pub fn show(self, ui: &mut egui::Ui, camera: &mut OrbitCamera, scene: Scene) -> egui::Response {
        let Some((text, colour, band)) = self.caption else {
            let fit = fit(ui.ctx(), self.size, &scene);
            return show_framed(ui, &self, camera, scene, fit, 0.0);
        };
        let band = band.min(self.size.y * 0.5);
        let (band_rect, _) =
            ui.allocate_exact_size(egui::vec2(self.size.x, band), egui::Sense::hover());
        let mut band_ui =
            ui.new_child(egui::UiBuilder::new().max_rect(band_rect.shrink2(CAPTION_MARGIN)));
        band_ui.add(
            egui::Label::new(
                egui::RichText::new(text)
                    .font(caption_font(ui.ctx()))
                    .color(colour),
            )
            .wrap(),
        );
        let picture = Self {
            size: egui::vec2(self.size.x, (self.size.y - band).max(1.0)),
            ..self
        };
        let fit = fit(ui.ctx(), picture.size, &scene);
        show_framed(ui, &picture, camera, scene, fit, 0.0)
    }
}

/// How much farther than the camera's distance a view of `size` is seen from, so that the
/// scene's labels (and the arrows they name) stay inside it from every direction at the
/// default distance, with room for the letters themselves (at least 1).
fn fit(ctx: &egui::Context, size: egui::Vec2, scene: &Scene) -> f32 {
    let label_half = 0.5 * label_font(ctx).size + 4.0;
    let margin = (label_half / (0.5 * size.min_elem().max(1.0))).min(0.4);
    let radius = scene
        .labels
        .iter()
        .map(|l| l.position.length())
        .fold(0.0, f32::max);
    let default = OrbitCamera::default();
    (default.fit_distance(radius, margin) / default.distance).max(1.0)
}

/// The height of the band [`View::caption`] needs for the longest of `captions` in views
/// `width` points wide (wrapped, never cut).
#[must_use]
pub fn caption_band(ui: &egui::Ui, width: f32, captions: &[&str]) -> f32 {
    let font = caption_font(ui.ctx());
    let wrap = (width - 2.0 * CAPTION_MARGIN.x).max(1.0);
    let tallest = captions
        .iter()
        .map(|text| {
            ui.fonts_mut(|f| {
                f.layout((*text).to_owned(), font.clone(), egui::Color32::WHITE, wrap)
                    .size()
                    .y
            })
        })
        .fold(0.0, f32::max);
    tallest + 2.0 * CAPTION_MARGIN.y
}

/// Room around a caption in its band, points.
const CAPTION_MARGIN: egui::Vec2 = egui::vec2(10.0, 5.0);

fn caption_font(ctx: &egui::Context) -> egui::FontId {
    crate::style::view_font(ctx, 15.0)
}

/// The view, the picture seen from `zoom_out` times the camera's distance, labels kept at
/// least `label_top` points below the picture's top edge.
fn show_framed(
    ui: &mut egui::Ui,
    view: &View<'_>,
    camera: &mut OrbitCamera,
    mut scene: Scene,
    zoom_out: f32,
    label_top: f32,
) -> egui::Response {
    let View { s, id, size, .. } = *view;
    let sense = sense(ui);
    let (rect, response) = ui.allocate_exact_size(size, sense);
    let label = s.viewport;
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, label));
    // In a list, a finger scrolls the list until a tap on the picture hands it the finger.
    let gated = crate::touch::pressed_by_finger(ui.ctx()) && crate::touch::in_a_list(ui);
    let armed_id = response.id.with("armed");
    let mut armed = ui.data(|d| d.get_temp::<bool>(armed_id)).unwrap_or(false);
    if gated && response.clicked() {
        armed = true;
    } else if response.clicked_elsewhere() {
        armed = false;
    }
    ui.data_mut(|d| d.insert_temp(armed_id, armed));
    let gated = gated && !armed;
    if gated && response.dragged() {
        crate::touch::scroll_list(ui, &response);
    }
    // Two fingers zoom: the first finger's drag is not also an orbit.
    let pinching = ui.input(|i| i.multi_touch().is_some());
    if response.dragged() && !pinching && !gated {
        let delta = response.drag_delta();
        camera.orbit(-delta.x * 0.01, delta.y * 0.01);
    }
    if response.hovered() && sense.senses_drag() && !gated {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let factor = (-scroll * 0.002).exp() / zoom;
        if (factor - 1.0).abs() > f32::EPSILON {
            camera.zoom(factor);
        }
    }
    if response.double_clicked() {
        *camera = OrbitCamera::default();
    }
    // egui's focus, whether or not the canvas has the page's: in the page the keyboard is
    // in the accessibility tree's element for the view (`Response::has_focus` needs both).
    if ui.memory(|m| m.has_focus(response.id)) && sense.senses_drag() {
        turn_by_keys(ui, &response, camera);
    }
    let seen_from = OrbitCamera {
        distance: camera.distance * zoom_out,
        ..*camera
    };
    scene.camera = seen_from;
    let labels = std::mem::take(&mut scene.labels);
    let reduced: bool = ui.data(|d| d.get_temp(reduced_id())).unwrap_or(false);
    let ppp = ui.ctx().pixels_per_point() * if reduced { REDUCED_SCALE } else { 1.0 };
    let size_px = [
        (rect.width() * ppp).round().max(1.0) as u32,
        (rect.height() * ppp).round().max(1.0) as u32,
    ];
    // Left out for the benchmarks' floor (`?no3d`).
    if !ui.data(|d| d.get_temp(no_scenes_id())).unwrap_or(false) {
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(
            rect,
            ViewportCallback::Scene {
                id,
                size_px,
                scene,
                reduced,
            },
        ));
    }
    paint_labels(ui, rect, &seen_from, &labels, label_top);
    let touch_screen = ui.input(egui::InputState::has_touch_screen);
    if touch_screen && crate::touch::in_a_list(ui) && !armed && sense.senses_drag() {
        ui.painter_at(rect).text(
            rect.center_bottom() - egui::vec2(0.0, 6.0),
            egui::Align2::CENTER_BOTTOM,
            s.viewport_tap_to_turn,
            crate::style::view_font(ui.ctx(), crate::style::BODY_SIZE),
            ui.visuals().weak_text_color(),
        );
    }
    response.on_hover_text(s.viewport_hint)
}

fn label_font(ctx: &egui::Context) -> egui::FontId {
    crate::style::view_font(ctx, crate::style::BODY_SIZE + 3.0)
}

/// The scene's labels over the picture, each at its point's projection (in front of the camera only).
fn paint_labels(
    ui: &egui::Ui,
    rect: egui::Rect,
    camera: &OrbitCamera,
    labels: &[qp_render::Label],
    top: f32,
) {
    // Room for a label inside the margins below; a frame hidden by its slide has none.
    if rect.width() < 40.0 || rect.height() < 60.0 {
        return;
    }
    let painter = ui.painter_at(rect);
    let font = label_font(ui.ctx());
    for label in labels {
        let Some([x, y]) = camera.project(label.position, rect.aspect_ratio()) else {
            continue;
        };
        let at = rect.center() + egui::vec2(x * rect.width(), -y * rect.height()) * 0.5;
        // Kept whole inside the view (captions are above it, see `View::caption`).
        let at = at.clamp(
            rect.min + egui::vec2(10.0, top.max(10.0)),
            rect.max - egui::vec2(10.0, 10.0),
        );
        let [r, g, b, _] = label.tint;
        // Lighter than the arrow, so the letter reads on the dark background.
        let color = egui::Color32::from(egui::Rgba::from_rgb(r, g, b))
            .lerp_to_gamma(egui::Color32::WHITE, 0.35);
        painter.text(
            at,
            egui::Align2::CENTER_CENTER,
            label.text,
            font.clone(),
            color,
        );
    }
}
