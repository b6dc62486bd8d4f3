// Fills the pass's viewport (egui sets it to the callback rectangle) with one colour.
// The colour is the pipeline's blend constant (src × constant + dst × 0), so the fill
// needs no buffer and no texture: on a software rasteriser (SwiftShader in Chromium) this
// is several times cheaper per pixel than egui's textured, blended rectangles.

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    // (-1,-1), (3,-1), (-1,3): one triangle covering clip space.
    let xy = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(xy * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0);
}
