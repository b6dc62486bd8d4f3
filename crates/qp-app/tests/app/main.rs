//! The app's own tests, one binary (each test binary links egui and wgpu again).

mod i18n;
mod link;
mod lists;
