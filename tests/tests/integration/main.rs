//! The integration tests, one binary: every file here links egui, wgpu and kittest, and
//! linking them once instead of six times is minutes off a clean CI run.

mod browser_match;
mod course;
mod described;
mod devices;
mod embed;
mod layout;
mod lessons;
mod monkey;
mod represent;
mod shaders;
mod share;
mod snapshots;
mod soak;
