//! Renders a share link headless, as the page draws it: the same app, fonts, renderer and
//! layout, on whatever GPU wgpu finds (a software one first, Mesa's lavapipe here), with
//! no window and no browser. `cargo xtask render` runs the `render-link` binary.

use std::sync::{Arc, mpsc};
use std::time::Duration;

use egui_wgpu::{RenderState, ScreenDescriptor, wgpu};
use image::RgbaImage;
use qp_app::i18n::Lang;
use qp_app::{GpuInfo, PlaygroundApp};

/// How long to wait for the GPU: a software rasteriser may take seconds on a large frame.
const WAIT: Duration = Duration::from_secs(30);

/// A wgpu render state without a window, on the first CPU adapter (software rasteriser)
/// if there is one, so that frames are the same on every machine that has it.
///
/// # Errors
/// When no adapter or device can be created.
pub fn render_state() -> Result<RenderState, String> {
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    setup
        .instance_descriptor
        .backends
        .remove(wgpu::Backends::BROWSER_WEBGPU);
    setup.native_adapter_selector = Some(Arc::new(|adapters, _surface| {
        let mut adapters: Vec<_> = adapters.iter().collect();
        adapters.sort_by_key(|a| a.get_info().device_type != wgpu::DeviceType::Cpu);
        adapters
            .first()
            .map(|a| (*a).clone())
            .ok_or_else(|| "no graphics adapter found".to_owned())
    }));
    let setup = egui_wgpu::WgpuSetup::CreateNew(setup);
    let instance = pollster::block_on(setup.new_instance());
    pollster::block_on(RenderState::create(
        &egui_wgpu::WgpuConfiguration {
            wgpu_setup: setup,
            ..Default::default()
        },
        &instance,
        None,
        // The filter the tests' snapshots use, so a rendered link matches them.
        egui_wgpu::RendererOptions::PREDICTABLE,
    ))
    .map_err(|e| format!("cannot create a wgpu device: {e}"))
}

/// The app in a fixed-size window, stepped frame by frame and drawn off screen.
struct Headless {
    ctx: egui::Context,
    app: PlaygroundApp,
    render_state: RenderState,
    input: egui::RawInput,
    output: egui::FullOutput,
}

impl Headless {
    fn new(
        app: PlaygroundApp,
        ctx: egui::Context,
        render_state: RenderState,
        size: (u32, u32),
        dt: f32,
    ) -> Self {
        #[allow(clippy::cast_precision_loss, reason = "window sides are at most 4096")]
        let screen =
            egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(size.0 as f32, size.1 as f32));
        let mut input = egui::RawInput {
            screen_rect: Some(screen),
            predicted_dt: dt,
            ..Default::default()
        };
        if let Some(viewport) = input.viewports.get_mut(&egui::ViewportId::ROOT) {
            viewport.native_pixels_per_point = Some(1.0);
        }
        Self {
            ctx,
            app,
            render_state,
            input,
            output: egui::FullOutput::default(),
        }
    }

    /// One pass of the app, as the page runs one per animation frame.
    fn step(&mut self) {
        // No clock: egui advances its time by `predicted_dt` per pass, one frame of the animation.
        let input = self.input.clone();
        let app = &mut self.app;
        self.output = self.ctx.run_ui(input, |ui| app.ui(ui));
        let mut renderer = self.render_state.renderer.write();
        // In the order egui produced them: a texture's later update builds on its earlier one.
        for (id, deltas) in &self.output.textures_delta.set {
            for delta in deltas {
                renderer.update_texture(
                    &self.render_state.device,
                    &self.render_state.queue,
                    *id,
                    delta,
                );
            }
        }
        for id in &self.output.textures_delta.free {
            renderer.free_texture(id);
        }
        self.output.textures_delta.clear();
    }

    /// Draws the last pass into an image.
    fn render(&self) -> Result<RgbaImage, String> {
        let rs = &self.render_state;
        let ppp = self.output.pixels_per_point;
        let size = self.ctx.content_rect().size() * ppp;
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "a window of at most 4096 px"
        )]
        let (width, height) = (size.x.round() as u32, size.y.round() as u32);
        let screen = ScreenDescriptor {
            pixels_per_point: ppp,
            size_in_pixels: [width, height],
        };
        let primitives = self.ctx.tessellate(self.output.shapes.clone(), ppp);
        let texture = rs.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("render-link frame"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: rs.target_format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let mut encoder = rs
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
        let mut renderer = rs.renderer.write();
        let user =
            renderer.update_buffers(&rs.device, &rs.queue, &mut encoder, &primitives, &screen);
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("render-link pass"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &view,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                            store: wgpu::StoreOp::Store,
                        },
                        depth_slice: None,
                    })],
                    ..Default::default()
                })
                .forget_lifetime();
            renderer.render(&mut pass, &primitives, &screen);
        }
        drop(renderer);
        rs.queue
            .submit(user.into_iter().chain(std::iter::once(encoder.finish())));
        read_back(&rs.device, &rs.queue, &texture)
    }
}

/// Copies a 4-bytes-per-pixel texture into an image (rows padded as wgpu requires).
fn read_back(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
) -> Result<RgbaImage, String> {
    let (width, height) = (texture.width(), texture.height());
    let row = width * 4;
    let padded =
        row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("render-link read-back"),
        size: u64::from(padded) * u64::from(height),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: None,
            },
        },
        texture.size(),
    );
    let submission = queue.submit(std::iter::once(encoder.finish()));
    let slice = buffer.slice(..);
    let (sender, receiver) = mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| drop(sender.send(r)));
    device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(submission),
            timeout: Some(WAIT),
        })
        .map_err(|e| format!("the GPU did not finish: {e}"))?;
    receiver
        .recv()
        .map_err(|e| e.to_string())?
        .map_err(|e| format!("cannot read the frame back: {e}"))?;
    let mapped = slice
        .get_mapped_range()
        .map_err(|e| format!("cannot map the frame: {e}"))?;
    let pixels: Vec<u8> = mapped
        .chunks_exact(padded as usize)
        .flat_map(|r| &r[..row as usize])
        .copied()
        .collect();
    RgbaImage::from_raw(width, height, pixels).ok_or_else(|| "frame of the wrong size".to_owned())
}

/// Renders `fragment` (a share link's state) at `size` pixels.
///
/// Returns `frames` images taken `1/fps` s apart (the animation plays if the link says so),
/// each with the notes the link produced (in the link's language). `to_file`: frames for a
/// file, not the page: no link to click in them, and more than one frame of a paused link
/// plays its animation from the link's instant (a note says so).
///
/// # Errors
/// When no GPU device can be created or a frame cannot be rendered.
pub fn render_link(
    fragment: &str,
    size: (u32, u32),
    embed: bool,
    frames: u32,
    fps: u32,
    to_file: bool,
) -> Result<Vec<(RgbaImage, Vec<String>)>, String> {
    let render_state = render_state()?;
    let ctx = egui::Context::default();
    qp_app::setup_context(&ctx);
    // Frames are pictures of a state: no text cursor blinking, no easing between passes.
    ctx.all_styles_mut(|style| {
        style.visuals.text_cursor.blink = false;
        style.scroll_animation = egui::style::ScrollAnimation::none();
        style.animation_time = 0.0;
    });
    let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
    app.set_embed(embed);
    app.set_open_full_link(!to_file);
    let read = app.apply_link(fragment).to_vec();
    let mut notes: Vec<String> = read.iter().map(|n| n.text(app.lang().strings())).collect();
    #[allow(clippy::cast_precision_loss, reason = "fps is at most 120")]
    let dt = 1.0 / fps.max(1) as f32;
    let mut h = Headless::new(app, ctx, render_state, size, dt);
    // Three passes settle layout (egui sizes some widgets on its first pass), as the page's first frames do.
    for _ in 0..3 {
        h.step();
    }
    if to_file && frames > 1 && !h.app.is_playing() {
        h.app.set_playing(true);
        notes.push(h.app.lang().strings().render_plays_paused_link.to_owned());
        h.step();
    }
    let mut out = Vec::new();
    for _ in 0..frames {
        out.push((h.render()?, notes.clone()));
        h.step();
    }
    Ok(out)
}
