//! The GPU the app draws with: what it is, whether it is a software rasteriser, and why
//! the page chose its backend.

use crate::{link, viewport};

/// What the app knows about the GPU it draws with.
#[derive(Clone, Debug, Default)]
pub struct GpuInfo {
    /// The wgpu backend, e.g. "Vulkan", "WebGPU" or "WebGL2"; `None` when there is no GPU renderer.
    pub backend: Option<String>,
    /// The adapter's name, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    pub adapter: String,
    /// MSAA sample count of the 3D viewport at full quality.
    pub msaa: u32,
    /// The adapter draws in software (a CPU device, `SwiftShader`, llvmpipe…): the app
    /// lowers the 3D views' quality unless told otherwise.
    pub software: bool,
    /// The window's target stores gamma-encoded colours (not an sRGB format), so a clear
    /// colour in egui's colour space is drawn as is.
    pub gamma_target: bool,
    /// Why the page draws with this backend, when it did not simply take the browser's
    /// first (the side panel says it under the backend).
    pub why: Option<BackendWhy>,
}

/// Why the page draws with the backend it has.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BackendWhy {
    /// The link's `gpu` asked for it.
    Chosen(link::GpuApi),
    /// WebGL2, chosen by the page in Safari's engine.
    WebKit,
    /// WebGL2, after WebGPU failed at start in the way the text says.
    FellBack(String),
}

/// Whether an adapter draws in software, from what it says of itself.
#[must_use]
pub fn is_software_adapter(info: &wgpu::AdapterInfo) -> bool {
    let name = info.name.to_lowercase();
    info.device_type == wgpu::DeviceType::Cpu
        || [
            "swiftshader",
            "llvmpipe",
            "lavapipe",
            "softpipe",
            "basic render",
        ]
        .iter()
        .any(|s| name.contains(s))
}

impl GpuInfo {
    /// Installs the 3D renderer into `render_state` and describes it.
    #[must_use]
    pub fn install(render_state: &egui_wgpu::RenderState) -> Self {
        viewport::install_renderer(render_state);
        let info = render_state.adapter.get_info();
        let backend = match info.backend {
            wgpu::Backend::BrowserWebGpu => "WebGPU".to_owned(),
            wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => "WebGL2".to_owned(),
            wgpu::Backend::Gl => "OpenGL".to_owned(),
            other => format!("{other:?}"),
        };
        let msaa = render_state
            .renderer
            .read()
            .callback_resources
            .get::<qp_render::ViewportRenderer>()
            .map_or(1, qp_render::ViewportRenderer::sample_count);
        Self {
            backend: Some(backend),
            software: is_software_adapter(&info),
            adapter: info.name,
            msaa,
            gamma_target: !render_state.target_format.is_srgb(),
            why: None,
        }
    }
}
