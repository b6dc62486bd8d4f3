//! Draws every [`Scene`] of a frame offscreen in one render pass (MSAA, depth), each in its
//! own region of one image, and copies each region into a host render pass.

use std::collections::HashMap;

use bytemuck::{Pod, Zeroable};
use wgpu::util::DeviceExt as _;

use crate::mesh::{self, Detail, Mesh, Vertex};
use crate::scene::{Scene, Shape};

/// Colour format of the offscreen image: gamma-encoded values in a plain unorm texture.
const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Depth format available on every backend, WebGL2 included.
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// Largest side of an offscreen image; bigger requests are clamped (and scaled by the blit).
const MAX_SIDE: u32 = 4096;

/// Per-frame uniforms, laid out as `Frame` in `mesh.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct FrameUniforms {
    clip_from_world: [[f32; 4]; 4],
    light_dir: [f32; 4],
    eye: [f32; 4],
}

/// Per-instance data, locations 3..=8 in `mesh.wgsl` (which derives the normal matrix).
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Instance {
    world_from_body: [[f32; 4]; 4],
    tint: [f32; 4],
    params: [f32; 4],
}

/// Per-view uniforms of the copy, laid out as `Blit` in `blit.wgsl`: where the view's
/// region is in the image, in texture coordinates.
#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct BlitUniforms {
    /// uv of the region's top-left corner, then its size.
    offset_scale: [f32; 4],
    /// Sampling stays within half a texel of the region, so no neighbour bleeds in.
    clamp: [f32; 4],
}

/// Dynamic uniform offsets must be multiples of this on every backend (WebGPU's default).
const UNIFORM_SLOT: u64 = 256;

struct ShapeRange {
    first_index: u32,
    index_count: u32,
}

/// A view asked for this frame, waiting for [`ViewportRenderer::flush`].
struct PendingView {
    id: u64,
    size: [u32; 2],
    /// Sorted: opaque by shape, then translucent in the scene's order.
    instances: Vec<(Shape, bool, Instance)>,
    uniforms: FrameUniforms,
    /// Gamma-encoded RGBA.
    clear: [f32; 4],
}

/// Where a view of the last flush is: its uniform slot (also its copy's).
struct PlacedView {
    slot: u32,
}

/// The one offscreen image every view of a frame is drawn into.
struct Atlas {
    size: [u32; 2],
    msaa_view: Option<wgpu::TextureView>,
    resolve_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
}

/// Buffers shared by the views of a frame, grown as needed.
struct FrameBuffers {
    instances: wgpu::Buffer,
    instance_capacity: usize,
    /// One `FrameUniforms` per view, every [`UNIFORM_SLOT`] bytes.
    uniforms: wgpu::Buffer,
    /// One `BlitUniforms` per view, every [`UNIFORM_SLOT`] bytes.
    blit_uniforms: wgpu::Buffer,
    slot_capacity: usize,
    uniform_bind_group: wgpu::BindGroup,
}

/// GPU state shared by every viewport: pipelines, meshes, and the offscreen image all views
/// of a frame are drawn into.
pub struct ViewportRenderer {
    opaque_pipeline: wgpu::RenderPipeline,
    translucent_pipeline: wgpu::RenderPipeline,
    /// A view's background where it differs from the pass's clear colour.
    clear_pipeline: wgpu::RenderPipeline,
    fill_module: wgpu::ShaderModule,
    fill_layout: wgpu::PipelineLayout,
    blit_pipeline: wgpu::RenderPipeline,
    fill_pipeline: wgpu::RenderPipeline,
    target_format: wgpu::TextureFormat,
    target_is_srgb: bool,
    uniform_layout: wgpu::BindGroupLayout,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    shapes: HashMap<(Shape, Detail), ShapeRange>,
    /// The meshes drawn: coarse ones with reduced quality.
    detail: Detail,
    atlas: Option<Atlas>,
    buffers: Option<FrameBuffers>,
    /// Names the atlas and the buffers: made again with either.
    blit_bind_group: Option<wgpu::BindGroup>,
    pending: Vec<PendingView>,
    placed: HashMap<u64, PlacedView>,
    sample_count: u32,
    /// The most samples the adapter offers for our formats (the count with MSAA on).
    max_sample_count: u32,
    mesh_module: wgpu::ShaderModule,
    mesh_layout: wgpu::PipelineLayout,
}

/// The mesh shader source (validated by the naga test).
pub const MESH_WGSL: &str = include_str!("shaders/mesh.wgsl");
/// The blit shader source (validated by the naga test).
pub const BLIT_WGSL: &str = include_str!("shaders/blit.wgsl");
/// The flat fill shader source (validated by the naga test).
pub const FILL_WGSL: &str = include_str!("shaders/fill.wgsl");

impl ViewportRenderer {
    /// Creates pipelines and uploads meshes; `target_format` is the format of the pass `paint` draws into.
    #[must_use]
    #[allow(
        clippy::too_many_lines,
        reason = "wgpu pipeline descriptors are long but read top to bottom"
    )]
    pub fn new(
        device: &wgpu::Device,
        adapter: &wgpu::Adapter,
        target_format: wgpu::TextureFormat,
    ) -> Self {
        let sample_count = pick_sample_count(adapter);
        let mesh_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("qp mesh shader"),
            source: wgpu::ShaderSource::Wgsl(MESH_WGSL.into()),
        });
        let blit_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("qp blit shader"),
            source: wgpu::ShaderSource::Wgsl(BLIT_WGSL.into()),
        });
        let uniform_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("qp frame uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: true,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("qp blit"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        multisampled: false,
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: true,
                        min_binding_size: None,
                    },
                    count: None,
                },
            ],
        });
        let mesh_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("qp mesh layout"),
            bind_group_layouts: &[Some(&uniform_layout)],
            immediate_size: 0,
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("qp blit layout"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });
        let fill_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("qp fill shader"),
            source: wgpu::ShaderSource::Wgsl(FILL_WGSL.into()),
        });
        let fill_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("qp fill layout"),
            bind_group_layouts: &[],
            immediate_size: 0,
        });
        let [opaque_pipeline, translucent_pipeline, clear_pipeline] = offscreen_pipelines(
            device,
            &mesh_layout,
            &mesh_module,
            &fill_layout,
            &fill_module,
            sample_count,
        );
        // Pipelines that draw one screen-covering triangle into the host's pass.
        let host_pipeline = |label: &str,
                             layout: &wgpu::PipelineLayout,
                             module: &wgpu::ShaderModule,
                             fragment_entry: &str,
                             blend: Option<wgpu::BlendState>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some("vs_main"),
                    buffers: &[],
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some(fragment_entry),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: target_format,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let blit_pipeline = host_pipeline(
            "qp blit",
            &blit_pipeline_layout,
            &blit_module,
            if target_format.is_srgb() {
                "fs_srgb_target"
            } else {
                "fs_gamma_target"
            },
            None,
        );
        // out = shader's 1 × blend constant + destination × 0: the constant is the colour.
        let fill_pipeline = host_pipeline(
            "qp fill",
            &fill_layout,
            &fill_module,
            "fs_main",
            Some(CONSTANT_BLEND),
        );
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("qp blit sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..wgpu::SamplerDescriptor::default()
        });

        let mut all = Mesh::default();
        let mut shapes = HashMap::new();
        for (shape, detail) in Shape::ALL
            .into_iter()
            .flat_map(|s| [(s, Detail::Full), (s, Detail::Coarse)])
        {
            let m = mesh::for_shape(shape, detail);
            let base = all.vertices.len() as u32;
            let first_index = all.indices.len() as u32;
            all.vertices.extend_from_slice(&m.vertices);
            all.indices.extend(m.indices.iter().map(|i| i + base));
            shapes.insert(
                (shape, detail),
                ShapeRange {
                    first_index,
                    index_count: m.indices.len() as u32,
                },
            );
        }
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("qp vertices"),
            contents: bytemuck::cast_slice(&all.vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("qp indices"),
            contents: bytemuck::cast_slice(&all.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        Self {
            opaque_pipeline,
            translucent_pipeline,
            clear_pipeline,
            fill_module,
            fill_layout,
            blit_pipeline,
            fill_pipeline,
            target_format,
            target_is_srgb: target_format.is_srgb(),
            uniform_layout,
            blit_layout,
            sampler,
            vertices,
            indices,
            shapes,
            detail: Detail::Full,
            atlas: None,
            buffers: None,
            blit_bind_group: None,
            pending: Vec::new(),
            placed: HashMap::new(),
            sample_count,
            max_sample_count: sample_count,
            mesh_module,
            mesh_layout,
        }
    }

    /// Turns MSAA on (the adapter's most samples) or off; the offscreen pipelines and
    /// image are made again when that changes the sample count.
    pub fn set_msaa(&mut self, device: &wgpu::Device, on: bool) {
        let count = if on { self.max_sample_count } else { 1 };
        if count == self.sample_count {
            return;
        }
        [
            self.opaque_pipeline,
            self.translucent_pipeline,
            self.clear_pipeline,
        ] = offscreen_pipelines(
            device,
            &self.mesh_layout,
            &self.mesh_module,
            &self.fill_layout,
            &self.fill_module,
            count,
        );
        self.sample_count = count;
        self.atlas = None;
        self.blit_bind_group = None;
    }

    /// How many views the last flush drew, all in one render pass.
    #[must_use]
    pub fn views_drawn(&self) -> usize {
        self.placed.len()
    }

    /// Draws the coarse meshes (about a quarter of the triangles) or the full ones: for a
    /// software rasteriser, where vertices cost CPU time.
    pub fn set_detail(&mut self, detail: Detail) {
        self.detail = detail;
    }

    /// Size in pixels of the offscreen image all views are drawn into (`None` before the first flush).
    #[must_use]
    pub fn atlas_size(&self) -> Option<[u32; 2]> {
        self.atlas.as_ref().map(|a| a.size)
    }

    /// MSAA sample count in use (1 when the backend offers none for our formats, or MSAA is off).
    #[must_use]
    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    /// Draws each pipeline once into 1×1 images and submits, so that a driver compiling its
    /// shaders on first use (`SwiftShader` in Chromium) does it now, while the CPU lays out the
    /// first frame, rather than inside that frame.
    pub fn warm_up(&mut self, device: &wgpu::Device, queue: &wgpu::Queue) {
        const WARM_UP_ID: u64 = u64::MAX;
        let mut scene = Scene::default();
        scene.items.push(crate::scene::DrawItem::sphere(
            qp_core::Vec3::ZERO,
            0.5,
            [1.0; 4],
            true,
        ));
        scene.items.push(crate::scene::DrawItem::sphere(
            qp_core::Vec3::ZERO,
            0.5,
            [1.0, 1.0, 1.0, 0.5],
            true,
        ));
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("qp warm-up"),
        });
        // Two views of different backgrounds: the second one's is the clear pipeline's.
        self.prepare(WARM_UP_ID, [1, 1], &scene);
        scene.background = [0.5, 0.5, 0.5, 1.0];
        self.prepare(WARM_UP_ID - 1, [1, 1], &scene);
        self.flush(device, queue, &mut encoder);
        let host = device
            .create_texture(&wgpu::TextureDescriptor {
                label: Some("qp warm-up host"),
                size: wgpu::Extent3d {
                    width: 1,
                    height: 1,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: self.target_format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
            .create_view(&wgpu::TextureViewDescriptor::default());
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("qp warm-up host"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &host,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                    depth_slice: None,
                })],
                ..wgpu::RenderPassDescriptor::default()
            });
            self.paint_fill(&mut pass, [0.0, 0.0, 0.0, 1.0]);
            self.paint(&mut pass, WARM_UP_ID);
        }
        queue.submit([encoder.finish()]);
        self.placed.clear();
    }

    /// Asks for `scene` to be drawn as viewport `id`, sized `size_px`, at the next [`Self::flush`].
    ///
    /// Items whose transform or tint is not finite are skipped, so a NaN never reaches the GPU.
    /// A second request for the same `id` before the flush replaces the first.
    pub fn prepare(&mut self, id: u64, size_px: [u32; 2], scene: &Scene) {
        let size = [size_px[0].clamp(1, MAX_SIDE), size_px[1].clamp(1, MAX_SIDE)];
        let mut instances: Vec<(Shape, bool, Instance)> = scene
            .items
            .iter()
            .filter(|item| {
                item.world_from_body.is_finite() && item.tint.iter().all(|v| v.is_finite())
            })
            .map(|item| {
                let translucent = item.tint[3] < 0.999;
                (
                    item.shape,
                    translucent,
                    Instance {
                        world_from_body: item.world_from_body.cols,
                        tint: item.tint,
                        params: [if item.lit { 1.0 } else { 0.0 }, 0.0, 0.0, 0.0],
                    },
                )
            })
            .collect();
        // Opaque first, then translucent ones without depth writes, so ghosts never hide what
        // is behind them. Opaque ones are grouped by shape (the depth test makes their order
        // irrelevant) so that each group is one instanced draw; translucent ones keep the
        // scene's order, which blending depends on.
        instances.sort_by_key(|(shape, translucent, _)| {
            (*translucent, if *translucent { None } else { Some(*shape) })
        });
        let aspect = size[0] as f32 / size[1] as f32;
        let eye = scene.camera.eye();
        let uniforms = FrameUniforms {
            clip_from_world: scene.camera.clip_from_world(aspect).cols,
            // The key light comes from over the viewer's shoulder, slightly from above.
            light_dir: [eye.x * 0.6 + 1.0, eye.y * 0.6 - 1.5, eye.z * 0.6 + 3.0, 0.0],
            eye: [eye.x, eye.y, eye.z, 1.0],
        };
        // The colour image stores gamma-encoded values, so encode the background too.
        let bg = scene.background.map(|c| {
            if c.is_finite() {
                c.clamp(0.0, 1.0)
            } else {
                0.0
            }
        });
        let clear = [
            crate::colour::srgb_from_linear(bg[0]),
            crate::colour::srgb_from_linear(bg[1]),
            crate::colour::srgb_from_linear(bg[2]),
            bg[3],
        ];
        self.pending.retain(|v| v.id != id);
        self.pending.push(PendingView {
            id,
            size,
            instances,
            uniforms,
            clear,
        });
    }

    /// Draws every view asked for since the last flush into its region of the offscreen
    /// image, in one render pass recorded into `encoder`; [`Self::paint`] then copies them.
    ///
    /// Does nothing when no view was asked for (egui-wgpu calls it once per callback).
    pub fn flush(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
    ) {
        if self.pending.is_empty() {
            return;
        }
        let pending = std::mem::take(&mut self.pending);
        let sizes: Vec<[u32; 2]> = pending.iter().map(|v| v.size).collect();
        let packing = pack(&sizes, MAX_SIDE);
        let instance_count: usize = pending.iter().map(|v| v.instances.len()).sum();
        let new_buffers = self.ensure_buffers(device, instance_count, pending.len());
        let new_atlas = self.ensure_atlas(device, packing.size);
        if new_buffers || new_atlas || self.blit_bind_group.is_none() {
            self.blit_bind_group = self.create_blit_bind_group(device);
        }
        let (Some(atlas), Some(buffers)) = (&self.atlas, &self.buffers) else {
            return;
        };

        let instances: Vec<Instance> = pending
            .iter()
            .flat_map(|v| v.instances.iter().map(|(_, _, i)| *i))
            .collect();
        queue.write_buffer(&buffers.instances, 0, bytemuck::cast_slice(&instances));
        let slot = UNIFORM_SLOT as usize;
        let mut frame_bytes = vec![0_u8; pending.len() * slot];
        let mut blit_bytes = vec![0_u8; pending.len() * slot];
        let [aw, ah] = atlas.size.map(|v| v as f32);
        for (k, (view, rect)) in pending.iter().zip(&packing.rects).enumerate() {
            let uniforms = bytemuck::bytes_of(&view.uniforms);
            frame_bytes[k * slot..k * slot + uniforms.len()].copy_from_slice(uniforms);
            let [x, y, w, h] = rect.map(|v| v as f32);
            let blit = BlitUniforms {
                offset_scale: [x / aw, y / ah, w / aw, h / ah],
                clamp: [
                    (x + 0.5) / aw,
                    (y + 0.5) / ah,
                    (x + w - 0.5) / aw,
                    (y + h - 0.5) / ah,
                ],
            };
            let blit = bytemuck::bytes_of(&blit);
            blit_bytes[k * slot..k * slot + blit.len()].copy_from_slice(blit);
        }
        queue.write_buffer(&buffers.uniforms, 0, &frame_bytes);
        queue.write_buffer(&buffers.blit_uniforms, 0, &blit_bytes);

        let first_clear = pending[0].clear;
        let (view, resolve) = match &atlas.msaa_view {
            Some(msaa) => (msaa, Some(&atlas.resolve_view)),
            None => (&atlas.resolve_view, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("qp viewports"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color {
                        r: f64::from(first_clear[0]),
                        g: f64::from(first_clear[1]),
                        b: f64::from(first_clear[2]),
                        a: f64::from(first_clear[3]),
                    }),
                    store: wgpu::StoreOp::Store,
                },
                depth_slice: None,
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &atlas.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            ..wgpu::RenderPassDescriptor::default()
        });
        pass.set_vertex_buffer(0, self.vertices.slice(..));
        pass.set_vertex_buffer(1, buffers.instances.slice(..));
        pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
        self.placed.clear();
        let mut base = 0_u32;
        for (k, (view, rect)) in pending.iter().zip(&packing.rects).enumerate() {
            let [x, y, w, h] = *rect;
            pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
            pass.set_scissor_rect(x, y, w, h);
            if view.clear.map(f32::to_bits) != first_clear.map(f32::to_bits) {
                pass.set_pipeline(&self.clear_pipeline);
                let [r, g, b, a] = view.clear.map(f64::from);
                pass.set_blend_constant(wgpu::Color { r, g, b, a });
                pass.draw(0..3, 0..1);
            }
            pass.set_bind_group(
                0,
                &buffers.uniform_bind_group,
                &[k as u32 * UNIFORM_SLOT as u32],
            );
            let mut bound = None;
            // One instanced draw per run of consecutive instances of the same shape and kind.
            let mut first = 0;
            while first < view.instances.len() {
                let (shape, translucent, _) = view.instances[first];
                let run = view.instances[first..]
                    .iter()
                    .take_while(|(s, t, _)| *s == shape && *t == translucent)
                    .count();
                if bound != Some(translucent) {
                    pass.set_pipeline(if translucent {
                        &self.translucent_pipeline
                    } else {
                        &self.opaque_pipeline
                    });
                    bound = Some(translucent);
                }
                let range = &self.shapes[&(shape, self.detail)];
                let start = base + first as u32;
                pass.draw_indexed(
                    range.first_index..range.first_index + range.index_count,
                    0,
                    start..start + run as u32,
                );
                first += run;
            }
            base += view.instances.len() as u32;
            self.placed.insert(view.id, PlacedView { slot: k as u32 });
        }
        // WebGL2 resolves the MSAA image at the pass's end under the current scissor: make it
        // the whole image, or only the last view would be resolved.
        pass.set_scissor_rect(0, 0, atlas.size[0], atlas.size[1]);
    }

    /// Draws the image of viewport `id` from the last flush into `pass`, filling its current viewport.
    ///
    /// Does nothing if the last flush did not draw `id`.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>, id: u64) {
        if let (Some(placed), Some(bind_group)) = (self.placed.get(&id), &self.blit_bind_group) {
            pass.set_pipeline(&self.blit_pipeline);
            pass.set_bind_group(0, bind_group, &[placed.slot * UNIFORM_SLOT as u32]);
            pass.draw(0..3, 0..1);
        }
    }

    /// Fills the current viewport of `pass` with `rgba`, gamma-encoded sRGB in 0–1 (egui's colour space).
    ///
    /// For large backgrounds: a software rasteriser draws this flat fill several times faster
    /// than a textured, blended rectangle. Non-finite components count as 0.
    pub fn paint_fill(&self, pass: &mut wgpu::RenderPass<'_>, rgba: [f32; 4]) {
        let [r, g, b, a] = rgba.map(|c| {
            if c.is_finite() {
                c.clamp(0.0, 1.0)
            } else {
                0.0
            }
        });
        // Blending happens before an sRGB target encodes, so it wants linear values.
        let encode = |c: f32| {
            if self.target_is_srgb {
                f64::from(crate::colour::linear_from_srgb(c))
            } else {
                f64::from(c)
            }
        };
        pass.set_pipeline(&self.fill_pipeline);
        pass.set_blend_constant(wgpu::Color {
            r: encode(r),
            g: encode(g),
            b: encode(b),
            a: f64::from(a),
        });
        pass.draw(0..3, 0..1);
    }

    /// Makes the offscreen image again when `needed` does not fit it, or fills less than a
    /// quarter of it (a window made smaller); sides are rounded up to 64 pixels so that a
    /// window resized by a few pixels keeps its image. Returns whether it was made again.
    fn ensure_atlas(&mut self, device: &wgpu::Device, needed: [u32; 2]) -> bool {
        let fits = self.atlas.as_ref().is_some_and(|a| {
            let [w, h] = a.size;
            needed[0] <= w
                && needed[1] <= h
                && u64::from(needed[0]) * u64::from(needed[1]) * 4 >= u64::from(w) * u64::from(h)
        });
        if fits {
            return false;
        }
        let round = |v: u32| v.div_ceil(64).saturating_mul(64).min(MAX_SIDE).max(v);
        self.atlas = Some(self.create_atlas(device, [round(needed[0]), round(needed[1])]));
        true
    }

    /// Grows the shared buffers to hold `instances` instances and `views` views; returns
    /// whether they were made again.
    fn ensure_buffers(&mut self, device: &wgpu::Device, instances: usize, views: usize) -> bool {
        let (have_instances, have_slots) = self
            .buffers
            .as_ref()
            .map_or((0, 0), |b| (b.instance_capacity, b.slot_capacity));
        if self.buffers.is_some() && instances <= have_instances && views <= have_slots {
            return false;
        }
        let instance_capacity = instances.max(have_instances).max(64).next_power_of_two();
        let slot_capacity = views.max(have_slots).max(8).next_power_of_two();
        self.buffers = Some(self.create_buffers(device, instance_capacity, slot_capacity));
        true
    }

    fn create_buffers(
        &self,
        device: &wgpu::Device,
        instance_capacity: usize,
        slot_capacity: usize,
    ) -> FrameBuffers {
        let instances = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("qp instances"),
            size: (instance_capacity * std::mem::size_of::<Instance>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniform_buffer = |label: &str| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: slot_capacity as u64 * UNIFORM_SLOT,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        let uniforms = uniform_buffer("qp frame uniforms");
        let blit_uniforms = uniform_buffer("qp blit uniforms");
        let uniform_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("qp frame uniforms"),
            layout: &self.uniform_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &uniforms,
                    offset: 0,
                    size: wgpu::BufferSize::new(std::mem::size_of::<FrameUniforms>() as u64),
                }),
            }],
        });
        FrameBuffers {
            instances,
            instance_capacity,
            uniforms,
            blit_uniforms,
            slot_capacity,
            uniform_bind_group,
        }
    }

    fn create_atlas(&self, device: &wgpu::Device, size: [u32; 2]) -> Atlas {
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label: &str, format, samples, usage| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let resolve_view = texture(
            "qp viewports colour",
            COLOR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let msaa_view = (self.sample_count > 1).then(|| {
            texture(
                "qp viewports colour msaa",
                COLOR_FORMAT,
                self.sample_count,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
        });
        let depth_view = texture(
            "qp viewports depth",
            DEPTH_FORMAT,
            self.sample_count,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        Atlas {
            size,
            msaa_view,
            resolve_view,
            depth_view,
        }
    }

    /// The copy's bind group: the image, its sampler and the per-view copy uniforms.
    fn create_blit_bind_group(&self, device: &wgpu::Device) -> Option<wgpu::BindGroup> {
        let (atlas, buffers) = (self.atlas.as_ref()?, self.buffers.as_ref()?);
        Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("qp blit"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&atlas.resolve_view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer: &buffers.blit_uniforms,
                        offset: 0,
                        size: wgpu::BufferSize::new(std::mem::size_of::<BlitUniforms>() as u64),
                    }),
                },
            ],
        }))
    }
}

/// Where each view goes in the offscreen image: `[x, y, width, height]` in pixels.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Packing {
    /// The image's size that holds them all.
    pub size: [u32; 2],
    /// One rectangle per view, in the order given; none overlaps another.
    pub rects: Vec<[u32; 4]>,
}

/// Packs views of the given sizes into shelves no wider than the widest view (or
/// `max_side`), tallest first; views are scaled down together when the shelves would be
/// taller than `max_side` (the copy scales them back up).
#[must_use]
pub fn pack(sizes: &[[u32; 2]], max_side: u32) -> Packing {
    let max_side = max_side.max(1);
    let mut scaled: Vec<[u32; 2]> = sizes
        .iter()
        .map(|s| [s[0].clamp(1, max_side), s[1].clamp(1, max_side)])
        .collect();
    loop {
        let packing = shelves(&scaled, max_side);
        if packing.size[1] <= max_side {
            return packing;
        }
        // Shrink by the ratio of the heights' excess, at least one pixel each time.
        let f = f64::from(max_side) / f64::from(packing.size[1]);
        let f = f.sqrt().min(0.99);
        for s in &mut scaled {
            *s = s.map(|v| ((f64::from(v) * f).floor() as u32).max(1));
        }
    }
}

fn shelves(sizes: &[[u32; 2]], max_side: u32) -> Packing {
    let mut order: Vec<usize> = (0..sizes.len()).collect();
    order.sort_by_key(|&k| std::cmp::Reverse(sizes[k][1]));
    let limit = sizes.iter().map(|s| s[0]).max().unwrap_or(1).min(max_side);
    let mut rects = vec![[0; 4]; sizes.len()];
    let (mut x, mut y, mut shelf_height, mut width) = (0_u32, 0_u32, 0_u32, 1_u32);
    for k in order {
        let [w, h] = sizes[k];
        if x > 0 && x + w > limit {
            y += shelf_height;
            x = 0;
            shelf_height = 0;
        }
        rects[k] = [x, y, w, h];
        x += w;
        width = width.max(x);
        shelf_height = shelf_height.max(h);
    }
    Packing {
        size: [width, (y + shelf_height).max(1)],
        rects,
    }
}

/// out = shader's 1 × blend constant + destination × 0: the constant is the colour.
const CONSTANT_BLEND: wgpu::BlendState = {
    let constant = wgpu::BlendComponent {
        src_factor: wgpu::BlendFactor::Constant,
        dst_factor: wgpu::BlendFactor::Zero,
        operation: wgpu::BlendOperation::Add,
    };
    wgpu::BlendState {
        color: constant,
        alpha: constant,
    }
};

/// The offscreen pipelines for `sample_count` samples: opaque meshes, translucent meshes,
/// and a view's background (a flat fill that leaves the depth as cleared).
fn offscreen_pipelines(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    fill_layout: &wgpu::PipelineLayout,
    fill_module: &wgpu::ShaderModule,
    sample_count: u32,
) -> [wgpu::RenderPipeline; 3] {
    let vertex_layout = wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<Vertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4],
    };
    let instance_layout = wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<Instance>() as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes: &wgpu::vertex_attr_array![
            3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4,
            7 => Float32x4, 8 => Float32x4
        ],
    };
    // Every offscreen pipeline: the image's formats and sample count, differing in what they draw.
    let pipeline = |label: &str,
                    layout: &wgpu::PipelineLayout,
                    module: &wgpu::ShaderModule,
                    buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
                    primitive: wgpu::PrimitiveState,
                    depth: (bool, wgpu::CompareFunction),
                    blend: wgpu::BlendState| {
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(label),
            layout: Some(layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some("vs_main"),
                buffers,
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            },
            primitive,
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(depth.0),
                depth_compare: Some(depth.1),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: sample_count,
                mask: !0,
                alpha_to_coverage_enabled: false,
            },
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some("fs_main"),
                targets: &[Some(wgpu::ColorTargetState {
                    format: COLOR_FORMAT,
                    blend: Some(blend),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            }),
            multiview_mask: None,
            cache: None,
        })
    };
    let meshes = [Some(vertex_layout), Some(instance_layout)];
    let triangles = wgpu::PrimitiveState {
        topology: wgpu::PrimitiveTopology::TriangleList,
        // Thin parts are two-sided; the shader flips back-face normals.
        cull_mode: None,
        ..wgpu::PrimitiveState::default()
    };
    let mesh_pipeline = |label: &str, depth_write: bool| {
        pipeline(
            label,
            layout,
            module,
            &meshes,
            triangles,
            (depth_write, wgpu::CompareFunction::LessEqual),
            wgpu::BlendState::ALPHA_BLENDING,
        )
    };
    [
        mesh_pipeline("qp opaque meshes", true),
        mesh_pipeline("qp translucent meshes", false),
        // A view's background: a flat fill that leaves the depth as cleared.
        pipeline(
            "qp view background",
            fill_layout,
            fill_module,
            &[],
            wgpu::PrimitiveState::default(),
            (false, wgpu::CompareFunction::Always),
            CONSTANT_BLEND,
        ),
    ]
}

/// 4× MSAA when both formats support it on this adapter, otherwise none.
fn pick_sample_count(adapter: &wgpu::Adapter) -> u32 {
    let ok = |format: wgpu::TextureFormat| {
        adapter
            .get_texture_format_features(format)
            .flags
            .sample_count_supported(4)
    };
    if ok(COLOR_FORMAT) && ok(DEPTH_FORMAT) {
        4
    } else {
        1
    }
}

#[cfg(test)]
mod tests {
    use super::pack;

    fn overlaps(a: [u32; 4], b: [u32; 4]) -> bool {
        a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3]
    }

    fn check(sizes: &[[u32; 2]], max_side: u32) -> super::Packing {
        let p = pack(sizes, max_side);
        assert_eq!(p.rects.len(), sizes.len());
        assert!(p.size[0] <= max_side && p.size[1] <= max_side, "{p:?}");
        for (i, a) in p.rects.iter().enumerate() {
            assert!(
                a[0] + a[2] <= p.size[0] && a[1] + a[3] <= p.size[1],
                "{a:?} in {p:?}"
            );
            assert!(a[2] >= 1 && a[3] >= 1);
            for b in &p.rects[i + 1..] {
                assert!(!overlaps(*a, *b), "{a:?} and {b:?} overlap");
            }
        }
        p
    }

    #[test]
    fn views_that_fit_keep_their_size_and_waste_little() {
        // The interpolation lesson: one large view and four small ones.
        let sizes = [[600, 300], [150, 120], [150, 120], [150, 120], [150, 120]];
        let p = check(&sizes, 4096);
        for (rect, size) in p.rects.iter().zip(&sizes) {
            assert_eq!([rect[2], rect[3]], *size);
        }
        assert_eq!(p.size, [600, 420], "the small ones share one shelf");
        // Five equal views: one column, no waste.
        let p = check(&[[320, 200]; 5], 4096);
        assert_eq!(p.size, [320, 1000]);
        // One view is the whole image.
        assert_eq!(pack(&[[7, 9]], 4096).rects, vec![[0, 0, 7, 9]]);
    }

    #[test]
    fn views_too_large_together_are_scaled_down_to_fit() {
        let p = check(&[[4096, 4096]; 3], 4096);
        for r in &p.rects {
            assert!(r[2] < 4096 && r[2] > 1000, "{r:?}");
        }
        check(&[[5000, 1]; 40], 4096);
        check(&[[1, 9000]; 3], 64);
        check(&[[0, 0], [u32::MAX, u32::MAX]], 4096);
        assert_eq!(check(&[], 4096).size, [1, 1]);
    }
}
