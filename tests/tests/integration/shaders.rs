//! Every WGSL shader in the repository parses, validates, and translates to GLSL ES 3.00 (WebGL2).

use std::path::{Path, PathBuf};

fn wgsl_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy();
        if path.is_dir() {
            if name != "target"
                && name != "node_modules"
                && !name.starts_with('.')
                && name != "dist"
            {
                wgsl_files(&path, out);
            }
        } else if name.ends_with(".wgsl") {
            out.push(path);
        }
    }
}

fn translate(path: &Path) -> Result<usize, String> {
    let source = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let module = naga::front::wgsl::parse_str(&source).map_err(|e| e.emit_to_string(&source))?;
    let info = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .map_err(|e| e.emit_to_string(&source))?;
    let mut count = 0;
    for ep in &module.entry_points {
        let options = naga::back::glsl::Options {
            version: naga::back::glsl::Version::Embedded {
                version: 300,
                is_webgl: true,
            },
            ..naga::back::glsl::Options::default()
        };
        let pipeline = naga::back::glsl::PipelineOptions {
            shader_stage: ep.stage,
            entry_point: ep.name.clone(),
            multiview: None,
        };
        let mut glsl = String::new();
        let mut writer = naga::back::glsl::Writer::new(
            &mut glsl,
            &module,
            &info,
            &options,
            &pipeline,
            naga::proc::BoundsCheckPolicies::default(),
        )
        .map_err(|e| format!("{}: {e}", ep.name))?;
        writer.write().map_err(|e| format!("{}: {e}", ep.name))?;
        assert!(glsl.starts_with("#version 300 es"), "{}", ep.name);
        count += 1;
    }
    Ok(count)
}

#[test]
fn every_wgsl_shader_validates_and_translates_to_glsl_es_300() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let mut files = Vec::new();
    wgsl_files(&root.join("crates"), &mut files);
    assert!(
        files.len() >= 2,
        "expected the mesh and blit shaders, found {files:?}"
    );
    let mut errors = Vec::new();
    for f in &files {
        match translate(f) {
            Ok(n) => assert!(n > 0, "{} has no entry point", f.display()),
            Err(e) => errors.push(format!("{}:\n{e}", f.display())),
        }
    }
    assert!(errors.is_empty(), "{}", errors.join("\n\n"));
}

#[test]
fn a_broken_shader_is_rejected() {
    // The check above must be able to fail: a type error has to be caught by validation.
    let dir = std::env::temp_dir().join("qp-naga-negative");
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.wgsl");
    std::fs::write(
        &bad,
        "@fragment fn fs() -> @location(0) vec4<f32> { let x: f32 = vec2<f32>(1.0); return vec4<f32>(x); }",
    )
    .unwrap();
    assert!(translate(&bad).is_err());
}
