//! The drawing layer of Quaternion Playground.
//!
//! A [`Scene`] (camera + shapes with `world_from_body` transforms) is drawn by a
//! [`ViewportRenderer`] into an offscreen image with depth and MSAA — every view of a
//! frame in its own region of one image, in one render pass — then copied into whatever
//! render pass hosts the viewport (egui's, in the app). The renderer
//! knows nothing about lessons: they only describe scenes.

pub mod colour;
pub mod math;
pub mod mesh;
mod renderer;
pub mod scene;

pub use math::Mat4;
pub use renderer::{BLIT_WGSL, FILL_WGSL, MESH_WGSL, Packing, ViewportRenderer, pack};
pub use scene::{BACKGROUND, DrawItem, Label, OrbitCamera, Scene, Shape, WORLD_AXIS_COLOURS};
/// The wgpu version the renderer is built on, re-exported so hosts use the same one.
pub use wgpu;
