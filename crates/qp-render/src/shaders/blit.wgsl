// Copies one view's region of the offscreen image into egui's render pass.
// egui sets the pass viewport to the callback rectangle, so one triangle
// covering clip space fills exactly that rectangle.

@group(0) @binding(0) var image: texture_2d<f32>;
@group(0) @binding(1) var image_sampler: sampler;

struct Blit {
    // xy: the region's top-left corner in uv, zw: its size.
    offset_scale: vec4<f32>,
    // The region inset by half a texel: the filter never reads a neighbouring view.
    clamp: vec4<f32>,
};
@group(0) @binding(2) var<uniform> blit: Blit;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    // (0,0), (2,0), (0,2) in uv: a triangle that covers the unit square.
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: VertexOut;
    out.clip = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = blit.offset_scale.xy + uv * blit.offset_scale.zw;
    return out;
}

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let cutoff = c < vec3<f32>(0.04045);
    let lower = c / 12.92;
    let higher = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(higher, lower, cutoff);
}

// The image is stored gamma-encoded; a non-sRGB target takes it as is.
fn sample_region(uv: vec2<f32>) -> vec4<f32> {
    return textureSample(image, image_sampler, clamp(uv, blit.clamp.xy, blit.clamp.zw));
}

@fragment
fn fs_gamma_target(in: VertexOut) -> @location(0) vec4<f32> {
    return sample_region(in.uv);
}

// An sRGB target encodes on write, so decode first to avoid encoding twice.
@fragment
fn fs_srgb_target(in: VertexOut) -> @location(0) vec4<f32> {
    let c = sample_region(in.uv);
    return vec4<f32>(srgb_to_linear(c.rgb), c.a);
}
