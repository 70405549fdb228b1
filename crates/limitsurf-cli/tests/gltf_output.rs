//! glTF from the command line: `refine`, `tessellate` and `render --save-mesh` write
//! `.glb` and `.gltf` files that the Khronos validator passes with no error and no
//! warning, holding what the same command writes as OBJ or as its provenance file; a
//! refused write leaves the file already there untouched.

mod common;
#[path = "../../limitsurf/tests/gltf_support/mod.rs"]
mod gltf_support;

use common::{assert_bad_input, limitsurf, s, scratch, stderr};
use gltf_support::{validate, Asset};
use std::path::{Path, PathBuf};

fn asset(name: &str) -> PathBuf {
    gltf_support::repo_root().join("assets").join(name)
}

fn run(args: &[&str]) {
    let o = limitsurf(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
}

fn f32s(values: &[f64]) -> Vec<f32> {
    values.iter().map(|&x| x as f32).collect()
}

/// A cube with texture coordinates and seams (OBJ `vt`): six faces over eight values.
const TEXTURED_CUBE: &str = "\
v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1
vt 0 0\nvt 0.5 0\nvt 0.5 0.5\nvt 0 0.5\nvt 0.5 1\nvt 0 1\nvt 1 0\nvt 1 0.5
f 5/1 6/2 7/3 8/4\nf 1/4 4/6 3/5 2/3\nf 1/1 2/2 6/3 5/4
f 2/2 3/7 7/8 6/3\nf 3/1 4/2 8/3 7/4\nf 4/2 1/7 5/8 8/3
";

#[test]
fn every_command_writes_valid_gltf() {
    let dir = scratch("gltf-commands");
    let textured = dir.join("textured.obj");
    std::fs::write(&textured, TEXTURED_CUBE).unwrap();
    let out = |name: &str| dir.join(name);
    // Each word is an argument; CUBE, PRISM, TEXTURED and DIR/ stand for paths.
    let commands = [
        "refine PRISM -n 2 -o DIR/refined.glb",
        "refine PRISM -n 2 --limit -o DIR/limit.gltf",
        "refine PRISM -n 2 -o DIR/refined.obj",
        "refine TEXTURED -n 1 -o DIR/textured.glb",
        "tessellate CUBE --method exact -o DIR/exact.gltf",
        "tessellate CUBE --method exact -o DIR/exact.glb --provenance DIR/exact.txt",
        "tessellate TEXTURED -m exact -n 2 -o DIR/tt.gltf",
        "render CUBE --method exact --width 64 --height 48 -o DIR/drawn.png \
         --save-mesh DIR/drawn.glb",
        "render PRISM --width 64 --height 48 -o DIR/cage.png --save-mesh DIR/cage.gltf",
    ];
    for command in commands {
        let args: Vec<PathBuf> = command
            .split_whitespace()
            .map(|word| match word {
                "CUBE" => asset("cube.obj"),
                "PRISM" => asset("prism-5.obj"),
                "TEXTURED" => textured.clone(),
                _ => word.strip_prefix("DIR/").map_or(word.into(), out),
            })
            .collect();
        run(&args.iter().map(|a| s(a)).collect::<Vec<_>>());
    }
    let written = [
        "refined.glb",
        "limit.gltf",
        "textured.glb",
        "exact.gltf",
        "exact.glb",
        "tt.gltf",
        "drawn.glb",
        "cage.gltf",
    ];
    let files: Vec<PathBuf> = written.iter().map(|n| out(n)).collect();
    for summary in validate(&files) {
        eprintln!("{summary}");
    }

    // The refined mesh is the OBJ's, to f32; with --limit it has unit normals.
    let obj = limitsurf::io::read_mesh(&out("refined.obj")).unwrap();
    let glb = Asset::read(&out("refined.glb"));
    assert_eq!(glb.floats("POSITION").unwrap(), f32s(&obj.positions));
    assert_eq!(
        glb.indices().len(),
        3 * 2 * obj.face_count(),
        "two per quad"
    );
    assert_eq!(
        Asset::read(&out("limit.gltf")).count("NORMAL"),
        Some(obj.vertex_count() as u64)
    );

    // The tessellation's provenance is the --provenance file's, to f32, in both forms.
    let text = std::fs::read_to_string(out("exact.txt")).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    for name in ["exact.glb", "exact.gltf", "drawn.glb"] {
        let a = Asset::read(&out(name));
        let faces: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let uv: Vec<f64> = rows.iter().flat_map(|r| [r[1], r[2]]).collect();
        assert_eq!(a.floats("_FACE").unwrap(), f32s(&faces), "{name}");
        assert_eq!(a.floats("_UV").unwrap(), f32s(&uv), "{name}");
    }

    // Texture coordinates survive refinement and tessellation, split at the seams.
    for name in ["textured.glb", "tt.gltf"] {
        let a = Asset::read(&out(name));
        let uv = a.floats("TEXCOORD_0").unwrap();
        assert_eq!(uv.len() as u64, 2 * a.count("POSITION").unwrap(), "{name}");
        assert!(
            uv.iter().all(|x| (-1e-6..=1.0 + 1e-6).contains(x)),
            "{name}"
        );
        assert!(seam_vertices(&a) > 0, "{name}: no vertex split at a seam");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// How many written vertices share their position with another one that has a different
/// texture coordinate: the copies made along seams.
fn seam_vertices(a: &Asset) -> usize {
    let p = a.floats("POSITION").unwrap();
    let t = a.floats("TEXCOORD_0").unwrap();
    let mut by_position: std::collections::HashMap<[u32; 3], Vec<[u32; 2]>> = Default::default();
    for (q, uv) in p.chunks_exact(3).zip(t.chunks_exact(2)) {
        let key = [q[0].to_bits(), q[1].to_bits(), q[2].to_bits()];
        by_position
            .entry(key)
            .or_default()
            .push([uv[0].to_bits(), uv[1].to_bits()]);
    }
    by_position
        .values()
        .filter(|uvs| uvs.iter().any(|uv| uv != &uvs[0]))
        .map(Vec::len)
        .sum()
}

/// A write glTF refuses (a cage with creases) fails with exit 2 and one line naming
/// the reason, and the file already at the path keeps its bytes; so does every other
/// output of the command. Reading glTF is refused too.
#[test]
fn a_refused_write_leaves_the_old_file() {
    let dir = scratch("gltf-refused");
    let old = dir.join("old.glb");
    let png = dir.join("old.png");
    for p in [&old, &png] {
        std::fs::write(p, b"before").unwrap();
    }
    let o = limitsurf(&["shape", "creased-torus-4x4", "-o", s(&old)]);
    assert_bad_input(&o, &["old.glb", "glTF cannot carry creases"]);
    let creased = asset("creased-cube.obj");
    let o = limitsurf(&[
        "render",
        s(&creased),
        "--width",
        "32",
        "--height",
        "24",
        "-o",
        s(&png),
        "--save-mesh",
        s(&old),
    ]);
    assert_bad_input(&o, &["glTF cannot carry creases"]);
    for p in [&old, &png] {
        assert_eq!(std::fs::read(p).unwrap(), b"before", "{}", p.display());
    }
    assert_only_files(&dir, &["old.glb", "old.png"]);
    let o = limitsurf(&["info", s(&old)]);
    assert_bad_input(&o, &["glTF is written, not read"]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// No temporary file is left behind.
fn assert_only_files(dir: &Path, names: &[&str]) {
    let mut left: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, names);
}
