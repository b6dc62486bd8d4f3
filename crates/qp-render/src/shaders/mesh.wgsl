// Lit, coloured meshes for the 3D viewport.
// Lighting is done in linear colour; the result is stored gamma-encoded (sRGB)
// in an Rgba8Unorm target so that the blit can match any surface format.

struct Frame {
    clip_from_world: mat4x4<f32>,
    // xyz: direction *towards* the light, in world space.
    light_dir: vec4<f32>,
    // xyz: camera position in world space (for the specular term).
    eye: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    // world_from_body, column by column.
    @location(3) m0: vec4<f32>,
    @location(4) m1: vec4<f32>,
    @location(5) m2: vec4<f32>,
    @location(6) m3: vec4<f32>,
    // rgb multiplies the vertex colour; a is the opacity; tint.a < 0 is never produced.
    @location(7) tint: vec4<f32>,
    // x: 1.0 lit, 0.0 unlit (flat colour, for axes and markers).
    @location(8) params: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) lit: f32,
};

// Normals stay normal under shear or scale with the inverse transpose of the 3x3 part.
// For columns a, b, c that is [b×c, c×a, a×b] / det: the normal is renormalised in the
// fragment shader, so only the sign of det is kept. A singular block (det ≈ 0, e.g. a
// scale of 0) keeps the body's normals rather than producing zero or NaN.
fn normal_from(a: vec3<f32>, b: vec3<f32>, c: vec3<f32>) -> mat3x3<f32> {
    let det = dot(a, cross(b, c));
    if abs(det) < 1e-12 {
        return mat3x3<f32>(vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 1.0, 0.0), vec3<f32>(0.0, 0.0, 1.0));
    }
    return mat3x3<f32>(cross(b, c), cross(c, a), cross(a, b)) * sign(det);
}

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    let world_from_body = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let normal_from_body = normal_from(v.m0.xyz, v.m1.xyz, v.m2.xyz);
    let world = world_from_body * vec4<f32>(v.position, 1.0);
    var out: VertexOut;
    out.clip = frame.clip_from_world * world;
    out.world_pos = world.xyz;
    out.normal = normal_from_body * v.normal;
    out.color = vec4<f32>(v.color.rgb * v.tint.rgb, v.color.a * v.tint.a);
    out.lit = v.params.x;
    return out;
}

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let cutoff = c < vec3<f32>(0.0031308);
    let lower = c * 12.92;
    let higher = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(higher, lower, cutoff);
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal);
    // Thin or open parts (wings, fins) are seen from both sides: light the side we see.
    if !front {
        n = -n;
    }
    let l = normalize(frame.light_dir.xyz);
    let view = normalize(frame.eye.xyz - in.world_pos);
    let h = normalize(l + view);
    let diffuse = max(dot(n, l), 0.0);
    let specular = pow(max(dot(n, h), 0.0), 32.0) * 0.25;
    // A second, weaker light from below keeps the underside readable.
    let fill = max(dot(n, -l), 0.0) * 0.2;
    let shade = 0.28 + 0.72 * diffuse + fill;
    let lit_rgb = in.color.rgb * shade + vec3<f32>(specular);
    let rgb = mix(in.color.rgb, lit_rgb, in.lit);
    return vec4<f32>(linear_to_srgb(clamp(rgb, vec3<f32>(0.0), vec3<f32>(1.0))), in.color.a);
}
