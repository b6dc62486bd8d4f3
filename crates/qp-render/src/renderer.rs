//! Draws a [`Scene`] offscreen (MSAA, depth) and copies the result into a host render pass.

use std::collections::HashMap;

use bytemuck::{Pod, Zeroable};
use wgpu::util::DeviceExt as _;

use crate::mesh::{self, Mesh, Vertex};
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

struct ShapeRange {
    first_index: u32,
    index_count: u32,
}

struct Target {
    size: [u32; 2],
    msaa_view: Option<wgpu::TextureView>,
    resolve_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    blit_bind_group: wgpu::BindGroup,
    instances: wgpu::Buffer,
    instance_capacity: usize,
    uniforms: wgpu::Buffer,
    uniform_bind_group: wgpu::BindGroup,
}

/// GPU state shared by every viewport: pipelines, meshes, and one offscreen target per viewport id.
pub struct ViewportRenderer {
    opaque_pipeline: wgpu::RenderPipeline,
    translucent_pipeline: wgpu::RenderPipeline,
    blit_pipeline: wgpu::RenderPipeline,
    fill_pipeline: wgpu::RenderPipeline,
    target_format: wgpu::TextureFormat,
    target_is_srgb: bool,
    uniform_layout: wgpu::BindGroupLayout,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    shapes: HashMap<Shape, ShapeRange>,
    targets: HashMap<u64, Target>,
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
                    has_dynamic_offset: false,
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
        let [opaque_pipeline, translucent_pipeline] =
            mesh_pipelines(device, &mesh_layout, &mesh_module, sample_count);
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
        let fill_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("qp fill shader"),
            source: wgpu::ShaderSource::Wgsl(FILL_WGSL.into()),
        });
        let fill_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("qp fill layout"),
            bind_group_layouts: &[],
            immediate_size: 0,
        });
        // out = shader's 1 × blend constant + destination × 0: the constant is the colour.
        let constant = wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::Constant,
            dst_factor: wgpu::BlendFactor::Zero,
            operation: wgpu::BlendOperation::Add,
        };
        let fill_pipeline = host_pipeline(
            "qp fill",
            &fill_layout,
            &fill_module,
            "fs_main",
            Some(wgpu::BlendState {
                color: constant,
                alpha: constant,
            }),
        );
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("qp blit sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..wgpu::SamplerDescriptor::default()
        });

        let mut all = Mesh::default();
        let mut shapes = HashMap::new();
        for shape in Shape::ALL {
            let m = match shape {
                Shape::Aeroplane => mesh::aeroplane(),
                Shape::Arrow => mesh::arrow(),
                Shape::Sphere => mesh::sphere(),
                Shape::Dot => mesh::dot(),
                Shape::Cylinder => mesh::cylinder(),
            };
            let base = all.vertices.len() as u32;
            let first_index = all.indices.len() as u32;
            all.vertices.extend_from_slice(&m.vertices);
            all.indices.extend(m.indices.iter().map(|i| i + base));
            shapes.insert(
                shape,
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
            targets: HashMap::new(),
            sample_count,
            max_sample_count: sample_count,
            mesh_module,
            mesh_layout,
        }
    }

    /// Turns MSAA on (the adapter's most samples) or off; the mesh pipelines and the
    /// offscreen targets are made again when that changes the sample count.
    pub fn set_msaa(&mut self, device: &wgpu::Device, on: bool) {
        let count = if on { self.max_sample_count } else { 1 };
        if count == self.sample_count {
            return;
        }
        [self.opaque_pipeline, self.translucent_pipeline] =
            mesh_pipelines(device, &self.mesh_layout, &self.mesh_module, count);
        self.sample_count = count;
        self.targets.clear();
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
        self.prepare(device, queue, &mut encoder, WARM_UP_ID, [1, 1], &scene);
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
        self.targets.remove(&WARM_UP_ID);
    }

    /// Renders `scene` into the offscreen image of viewport `id`, sized `size_px`, recording into `encoder`.
    ///
    /// Items whose transform is not finite are skipped, so a NaN never reaches the GPU.
    #[allow(clippy::too_many_lines, reason = "one render pass, recorded in order")]
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        id: u64,
        size_px: [u32; 2],
        scene: &Scene,
    ) {
        let size = [size_px[0].clamp(1, MAX_SIDE), size_px[1].clamp(1, MAX_SIDE)];
        let needs_new = self.targets.get(&id).is_none_or(|t| t.size != size);
        if needs_new {
            let target = self.create_target(device, size, 64);
            self.targets.insert(id, target);
        }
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
        if self.targets[&id].instance_capacity < instances.len() {
            let capacity = instances.len().next_power_of_two();
            let target = self.create_target(device, size, capacity);
            self.targets.insert(id, target);
        }
        let target = &self.targets[&id];
        let data: Vec<Instance> = instances.iter().map(|(_, _, i)| *i).collect();
        queue.write_buffer(&target.instances, 0, bytemuck::cast_slice(&data));
        let aspect = size[0] as f32 / size[1] as f32;
        let eye = scene.camera.eye();
        let uniforms = FrameUniforms {
            clip_from_world: scene.camera.clip_from_world(aspect).cols,
            // The key light comes from over the viewer's shoulder, slightly from above.
            light_dir: [eye.x * 0.6 + 1.0, eye.y * 0.6 - 1.5, eye.z * 0.6 + 3.0, 0.0],
            eye: [eye.x, eye.y, eye.z, 1.0],
        };
        queue.write_buffer(&target.uniforms, 0, bytemuck::bytes_of(&uniforms));

        let bg = scene.background.map(|c| {
            if c.is_finite() {
                c.clamp(0.0, 1.0)
            } else {
                0.0
            }
        });
        // The colour target stores gamma-encoded values, so encode the clear colour too.
        let clear = wgpu::Color {
            r: f64::from(linear_to_srgb(bg[0])),
            g: f64::from(linear_to_srgb(bg[1])),
            b: f64::from(linear_to_srgb(bg[2])),
            a: f64::from(bg[3]),
        };
        let (view, resolve) = match &target.msaa_view {
            Some(msaa) => (msaa, Some(&target.resolve_view)),
            None => (&target.resolve_view, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("qp viewport"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(clear),
                    store: wgpu::StoreOp::Store,
                },
                depth_slice: None,
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &target.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            ..wgpu::RenderPassDescriptor::default()
        });
        pass.set_bind_group(0, &target.uniform_bind_group, &[]);
        pass.set_vertex_buffer(0, self.vertices.slice(..));
        pass.set_vertex_buffer(1, target.instances.slice(..));
        pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
        let mut translucent_bound = false;
        pass.set_pipeline(&self.opaque_pipeline);
        // One instanced draw per run of consecutive instances of the same shape and kind.
        let mut first = 0;
        while first < instances.len() {
            let (shape, translucent, _) = instances[first];
            let run = instances[first..]
                .iter()
                .take_while(|(s, t, _)| *s == shape && *t == translucent)
                .count();
            if translucent && !translucent_bound {
                pass.set_pipeline(&self.translucent_pipeline);
                translucent_bound = true;
            }
            let range = &self.shapes[&shape];
            pass.draw_indexed(
                range.first_index..range.first_index + range.index_count,
                0,
                first as u32..(first + run) as u32,
            );
            first += run;
        }
    }

    /// Draws the offscreen image of viewport `id` into `pass`, filling its current viewport.
    ///
    /// Does nothing if `prepare` was never called for `id`.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>, id: u64) {
        if let Some(target) = self.targets.get(&id) {
            pass.set_pipeline(&self.blit_pipeline);
            pass.set_bind_group(0, &target.blit_bind_group, &[]);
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
                f64::from(srgb_to_linear(c))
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

    /// Forgets the offscreen images of viewports not in `keep`, freeing their memory.
    pub fn retain_viewports(&mut self, keep: &[u64]) {
        self.targets.retain(|id, _| keep.contains(id));
    }

    fn create_target(
        &self,
        device: &wgpu::Device,
        size: [u32; 2],
        instance_capacity: usize,
    ) -> Target {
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
            "qp viewport colour",
            COLOR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let msaa_view = (self.sample_count > 1).then(|| {
            texture(
                "qp viewport colour msaa",
                COLOR_FORMAT,
                self.sample_count,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
        });
        let depth_view = texture(
            "qp viewport depth",
            DEPTH_FORMAT,
            self.sample_count,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let blit_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("qp blit"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&resolve_view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        let instances = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("qp instances"),
            size: (instance_capacity.max(1) * std::mem::size_of::<Instance>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("qp frame uniforms"),
            size: std::mem::size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniform_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("qp frame uniforms"),
            layout: &self.uniform_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        Target {
            size,
            msaa_view,
            resolve_view,
            depth_view,
            blit_bind_group,
            instances,
            instance_capacity: instance_capacity.max(1),
            uniforms,
            uniform_bind_group,
        }
    }
}

fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// The opaque and the translucent mesh pipelines for `sample_count` samples.
fn mesh_pipelines(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    sample_count: u32,
) -> [wgpu::RenderPipeline; 2] {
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
    let mesh_pipeline = |label: &str, depth_write: bool| {
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(label),
            layout: Some(layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some("vs_main"),
                buffers: &[Some(vertex_layout.clone()), Some(instance_layout.clone())],
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                // Thin parts are two-sided; the shader flips back-face normals.
                cull_mode: None,
                ..wgpu::PrimitiveState::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(depth_write),
                depth_compare: Some(wgpu::CompareFunction::LessEqual),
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
                    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            }),
            multiview_mask: None,
            cache: None,
        })
    };
    [
        mesh_pipeline("qp opaque meshes", true),
        mesh_pipeline("qp translucent meshes", false),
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
