//! The WebAssembly entry point of Quaternion Playground.
//!
//! The page's loader (`web/loader.js`) fetches the wasm with a progress bar, then
//! calls [`WebHandle::start`]. Everything here is browser-only; on native targets
//! the crate is empty so the workspace still builds and lints as a whole.

#[cfg(target_arch = "wasm32")]
mod a11y;
#[cfg(target_arch = "wasm32")]
mod bench;
#[cfg(target_arch = "wasm32")]
mod course;
#[cfg(target_arch = "wasm32")]
mod marks;
#[cfg(target_arch = "wasm32")]
mod soak;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(target_arch = "wasm32")]
pub use web::WebHandle;
