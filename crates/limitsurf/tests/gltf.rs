//! glTF 2.0 output: every file written here passes the Khronos validator with no error
//! and no warning, and reads back (by our own minimal reader) to the input rounded to
//! f32, with texture seams split and polygons fanned without folds.

mod gltf_support;

use gltf_support::{report, validate, Asset};
use limitsurf::io::{encode_gltf, read_mesh, write_mesh, GltfForm};
use limitsurf::mesh::{FaceVarying, PolyMesh, Topology};
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::CatmullClark;
use limitsurf::shapes;
use limitsurf::tessellate::{tessellate, Method, TessellateOptions, TriMesh};
use limitsurf::Error;
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("limitsurf-gltf-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A level-2 `exact` tessellation of the pentagonal prism (pentagons, quads, valence-3
/// EVs), with texture coordinates when asked (made up from the positions: what matters
/// here is that they are written).
fn tessellation(with_uvs: bool) -> TriMesh {
    let options = TessellateOptions::default().with_levels(2);
    let mut t = tessellate(&shapes::prism(5), &CatmullClark, Method::Exact, &options).unwrap();
    if with_uvs {
        let uvs = t
            .positions
            .chunks_exact(3)
            .flat_map(|p| [0.5 + 0.4 * p[0], 0.5 + 0.4 * p[1]]);
        t.uvs = Some(uvs.collect());
    }
    t
}

/// The prism refined once: all quads, no normals.
fn refined() -> PolyMesh {
    let cage = shapes::prism(5);
    let topology = Topology::new(&cage).unwrap();
    let plan = RefinementPlan::new(&topology, &CatmullClark, 1, &RefineOptions::default());
    plan.unwrap().refine(&cage.positions).unwrap()
}

/// Quads A and B side by side with a UV seam along their shared edge 1–2, a triangle on
/// A, a pentagon on B, and apart a dart (a non-convex quad whose reflex corner is its
/// second). Normals along +z, scaled, except a zero one (vertex 6) and a NaN (vertex 9).
fn polygons() -> PolyMesh {
    let points = [
        [0.0, 0.0],
        [1.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [0.5, 2.0],
        [3.0, -0.5],
        [4.0, 0.5],
        [3.0, 1.5], // pentagon
        [5.0, 0.0],
        [6.0, 0.3],
        [7.0, 0.0],
        [6.0, 1.0], // dart
    ];
    let positions: Vec<[f64; 3]> = points.iter().map(|&[x, y]| [x, y, 0.0]).collect();
    let faces = [
        vec![0, 1, 2, 3],
        vec![1, 4, 5, 2],
        vec![3, 2, 6],
        vec![4, 7, 8, 9, 5],
        vec![10, 11, 12, 13],
    ];
    let mut mesh = PolyMesh::from_faces(&positions, &faces);
    let mut normals: Vec<f64> = (0..points.len())
        .flat_map(|i| [0.0, 0.0, 1.0 + i as f64])
        .collect();
    normals[18..21].copy_from_slice(&[0.0; 3]);
    normals[27] = f64::NAN;
    mesh.normals = Some(normals);
    // Values: A's own 0-3, B's own 4-7 (its 1 and 2 differ from A's: the seam), then
    // the triangle's apex 8, the pentagon's 9-11, the dart's 12-15.
    let values = [
        [0.0, 0.0],
        [0.5, 0.0],
        [0.5, 0.5],
        [0.0, 0.5],
        [0.6, 0.0],
        [1.0, 0.0],
        [1.0, 0.5],
        [0.6, 0.5],
        [0.25, 1.0],
        [1.0, 0.1],
        [1.0, 0.2],
        [1.0, 0.3],
        [0.1, 0.9],
        [0.2, 0.9],
        [0.3, 0.9],
        [0.2, 1.0],
    ];
    let indices = [
        [0, 1, 2, 3].as_slice(),
        &[4, 5, 6, 7],
        &[3, 2, 8],
        &[5, 9, 10, 11, 6],
        &[12, 13, 14, 15],
    ];
    mesh.uvs = Some(FaceVarying {
        values: values.iter().flatten().copied().collect(),
        indices: indices.concat(),
    });
    mesh
}

fn f32s(values: impl IntoIterator<Item = f64>) -> Vec<f32> {
    values.into_iter().map(|x| x as f32).collect()
}

/// Write `mesh` as `stem.glb` and `stem.gltf` in `dir`.
fn write_both(dir: &Path, stem: &str, write: impl Fn(&Path)) -> Vec<PathBuf> {
    ["glb", "gltf"]
        .iter()
        .map(|ext| {
            let path = dir.join(format!("{stem}.{ext}"));
            write(&path);
            path
        })
        .collect()
}

/// Every kind of mesh in both forms, through the validator.
#[test]
fn every_written_file_passes_the_khronos_validator() {
    let dir = scratch("validate");
    let mut files = Vec::new();
    for (stem, uvs) in [("tessellation", false), ("tessellation-uv", true)] {
        let t = tessellation(uvs);
        files.extend(write_both(&dir, stem, |p| t.write(p).unwrap()));
    }
    let meshes = [
        ("refined", refined()),
        ("polygons", polygons()),
        (
            "polygons-no-uv-no-normals",
            PolyMesh {
                uvs: None,
                normals: None,
                ..polygons()
            },
        ),
        // 301 × 301 vertices: 32-bit indices.
        ("grid-300", shapes::grid(300, 300)),
    ];
    for (stem, mesh) in &meshes {
        files.extend(write_both(&dir, stem, |p| write_mesh(p, mesh).unwrap()));
    }
    let summaries = validate(&files);
    for (s, file) in summaries.iter().zip(&files) {
        eprintln!("{s}");
        // The only message: an info on texture coordinates no material uses.
        let textured = Asset::read(file).count("TEXCOORD_0").is_some();
        let codes: Vec<&str> = s["messages"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|m| m["code"].as_str())
            .collect();
        assert_eq!(
            codes,
            if textured {
                vec!["UNUSED_OBJECT"]
            } else {
                vec![]
            },
            "{s}"
        );
    }
    let grid = Asset::read(&dir.join("grid-300.glb"));
    let indices = grid.json["meshes"][0]["primitives"][0]["indices"]
        .as_u64()
        .unwrap();
    assert_eq!(
        grid.json["accessors"][indices as usize]["componentType"],
        5125
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A tessellation reads back to itself rounded to f32, vertex for vertex, with its
/// provenance, normals of unit length and (u, 1 − v) texture coordinates; the .glb and
/// the .gltf hold the same data.
#[test]
fn a_tessellation_reads_back_with_its_provenance() {
    let dir = scratch("tessellation");
    let t = tessellation(true);
    let n = t.vertex_count();
    let mut decoded = Vec::new();
    for path in write_both(&dir, "t", |p| t.write(p).unwrap()) {
        let a = Asset::read(&path);
        for name in ["POSITION", "NORMAL", "TEXCOORD_0", "_FACE", "_UV"] {
            assert_eq!(a.count(name), Some(n as u64), "{name}");
        }
        assert_eq!(
            a.floats("POSITION").unwrap(),
            f32s(t.positions.iter().copied())
        );
        let faces = a.floats("_FACE").unwrap();
        assert_eq!(faces, f32s(t.provenance.iter().map(|p| f64::from(p.face))));
        assert!(faces
            .iter()
            .zip(&t.provenance)
            .all(|(&f, p)| f as u32 == p.face));
        let uv = t.provenance.iter().flat_map(|p| [p.u, p.v]);
        assert_eq!(a.floats("_UV").unwrap(), f32s(uv));
        let uvs = t
            .uvs
            .as_ref()
            .unwrap()
            .chunks_exact(2)
            .flat_map(|c| [c[0], 1.0 - c[1]]);
        assert_eq!(a.floats("TEXCOORD_0").unwrap(), f32s(uvs));
        let normals = a.floats("NORMAL").unwrap();
        for (m, exact) in normals.chunks_exact(3).zip(t.normals.chunks_exact(3)) {
            let length = m.iter().map(|&x| f64::from(x).powi(2)).sum::<f64>().sqrt();
            assert!((length - 1.0).abs() < 1e-6);
            let gap = (0..3)
                .map(|k| (f64::from(m[k]) - exact[k]).abs())
                .fold(0.0, f64::max);
            assert!(gap < 1e-6, "{m:?} {exact:?}");
        }
        let triangles: Vec<u32> = t.triangles.iter().flatten().copied().collect();
        assert_eq!(a.indices(), triangles);
        decoded.push((a.floats("POSITION"), a.floats("_UV"), a.indices()));
    }
    assert!(decoded[0] == decoded[1], ".glb and .gltf differ");
    let plain = tessellation(false);
    let path = dir.join("plain.glb");
    plain.write(&path).unwrap();
    assert_eq!(Asset::read(&path).count("TEXCOORD_0"), None);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Polygons are fanned without folds (the triangles' areas add up to each polygon's,
/// every one positive, the dart's included), and each UV seam vertex is split into one
/// vertex per side, same position, different TEXCOORD_0.
#[test]
fn polygons_are_fanned_and_seams_split() {
    let dir = scratch("polygons");
    let mesh = polygons();
    let uvs = mesh.uvs.clone().unwrap();
    for path in write_both(&dir, "p", |p| write_mesh(p, &mesh).unwrap()) {
        let a = Asset::read(&path);
        let positions = a.floats("POSITION").unwrap();
        let texcoords = a.floats("TEXCOORD_0").unwrap();
        let pairs: std::collections::BTreeSet<(u32, u32)> = mesh
            .face_vertices
            .iter()
            .copied()
            .zip(uvs.indices.iter().copied())
            .collect();
        assert_eq!(a.count("POSITION"), Some(pairs.len() as u64));
        assert_eq!(
            pairs.len(),
            mesh.vertex_count() + 2,
            "vertices 1 and 2 split"
        );
        // Every face corner is a written vertex with its position and flipped value.
        let vertex = |i: usize| (&positions[3 * i..3 * i + 3], &texcoords[2 * i..2 * i + 2]);
        for &(v, t) in &pairs {
            let p = f32s(mesh.position(v as usize));
            let [s, w] = uvs.value(t as usize);
            let uv = f32s([s, 1.0 - w]);
            let found = (0..pairs.len())
                .filter(|&i| vertex(i) == (&p[..], &uv[..]))
                .count();
            assert_eq!(found, 1, "vertex {v} value {t}");
        }
        // The seam: two written vertices at vertex 1's position, with A's and B's values.
        let at_1: Vec<&[f32]> = (0..pairs.len())
            .filter(|&i| vertex(i).0 == [1.0, 0.0, 0.0])
            .map(|i| vertex(i).1)
            .collect();
        assert_eq!(at_1, [[0.5, 1.0], [0.6, 1.0]]);
        // Fans: 2 + 2 + 1 + 3 + 2 triangles, each counter-clockwise seen from +z.
        let indices = a.indices();
        assert_eq!(indices.len(), 3 * 10);
        let xy = |i: u32| {
            (
                f64::from(positions[3 * i as usize]),
                f64::from(positions[3 * i as usize + 1]),
            )
        };
        let areas: Vec<f64> = indices
            .chunks_exact(3)
            .map(|t| {
                let (a, b, c) = (xy(t[0]), xy(t[1]), xy(t[2]));
                ((b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1)) / 2.0
            })
            .collect();
        assert!(areas.iter().all(|&s| s > 0.0), "{areas:?}");
        let per_face = [
            &areas[0..2],
            &areas[2..4],
            &areas[4..5],
            &areas[5..8],
            &areas[8..10],
        ];
        let sums: Vec<f64> = per_face.iter().map(|a| a.iter().sum()).collect();
        let want = [1.0, 1.0, 0.5, 2.5, 0.7];
        for (s, w) in sums.iter().zip(want) {
            assert!((s - w).abs() < 1e-6, "{sums:?}");
        }
        // The zero and the NaN normal were replaced by the triangles' normal, +z.
        let normals = a.floats("NORMAL").unwrap();
        assert!(
            normals.chunks_exact(3).all(|n| n == [0.0, 0.0, 1.0]),
            "{normals:?}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A mesh without texture coordinates keeps its vertices and their order.
#[test]
fn a_refined_mesh_keeps_its_vertices() {
    let mesh = refined();
    let a = glb_asset(&mesh);
    assert_eq!(
        a.floats("POSITION").unwrap(),
        f32s(mesh.positions.iter().copied())
    );
    assert_eq!(a.count("NORMAL"), None);
    let quads: Vec<u32> = mesh
        .faces()
        .flat_map(|f| [f[0], f[1], f[2], f[0], f[2], f[3]])
        .collect();
    assert_eq!(a.indices(), quads, "convex quads fanned from corner 0");
}

fn glb_asset(mesh: &PolyMesh) -> Asset {
    let dir = scratch("asset");
    let path = dir.join("m.glb");
    std::fs::write(&path, encode_gltf(mesh, GltfForm::Binary).unwrap()).unwrap();
    let a = Asset::read(&path);
    let _ = std::fs::remove_dir_all(&dir);
    a
}

/// Bad data is an error naming what is wrong, and the file already at the path keeps
/// its bytes; glTF is not read; tags glTF cannot carry are refused.
#[test]
fn bad_data_is_refused_and_the_old_file_kept() {
    let dir = scratch("refused");
    let path = dir.join("out.glb");
    std::fs::write(&path, b"before").unwrap();
    let mut nan = refined();
    nan.positions[7] = f64::NAN;
    let mut huge = refined();
    huge.positions[0] = 1e300;
    let mut tagged = refined();
    tagged.tags.holes = vec![0];
    let mut empty = refined();
    empty.face_sizes.clear();
    empty.face_vertices.clear();
    let cases = [
        (nan, "vertex 2: coordinate NaN is not finite"),
        (huge, "too large for f32"),
        (tagged, "glTF cannot carry creases"),
        (empty, "no triangles"),
    ];
    for (mesh, want) in cases {
        for name in ["out.glb", "out.gltf"] {
            let e = write_mesh(&dir.join(name), &mesh).unwrap_err();
            assert!(e.to_string().contains(want), "{e}");
            assert!(!matches!(e, Error::Io { .. }), "{e:?}");
        }
        assert_eq!(std::fs::read(&path).unwrap(), b"before");
        assert!(!dir.join("out.gltf").exists());
    }
    let mut far = tessellation(false);
    far.provenance[3].face = (1 << 24) + 1;
    let e = far.write(&path).unwrap_err().to_string();
    assert!(e.contains("vertex 3") && e.contains("16777216"), "{e}");
    let mut bad_uvs = tessellation(false);
    bad_uvs.uvs = Some(vec![0.0; 3]);
    assert!(bad_uvs
        .write(&path)
        .unwrap_err()
        .to_string()
        .contains("texture coordinates"));
    assert_eq!(std::fs::read(&path).unwrap(), b"before");
    let read = read_mesh(&path).unwrap_err();
    assert!(matches!(read, Error::Unsupported(_)), "{read:?}");
    assert!(
        read.to_string().contains("glTF is written, not read"),
        "{read}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Why `_FACE` is a float: the validator refuses the same file with `_FACE` as
/// `UNSIGNED_INT`, and as a packed `UNSIGNED_SHORT` (the module docs' two codes).
#[test]
fn integer_face_attributes_are_refused_by_the_validator() {
    let dir = scratch("integer-faces");
    let path = dir.join("t.gltf");
    tessellation(false).write(&path).unwrap();
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    let face = json["meshes"][0]["primitives"][0]["attributes"]["_FACE"]
        .as_u64()
        .unwrap();
    let mut files = Vec::new();
    for (component, name) in [(5125, "uint.gltf"), (5123, "ushort.gltf")] {
        let mut variant = json.clone();
        variant["accessors"][face as usize]["componentType"] = component.into();
        let file = dir.join(name);
        std::fs::write(&file, serde_json::to_vec(&variant).unwrap()).unwrap();
        files.push(file);
    }
    let (summaries, passed) = report(&files);
    assert!(!passed);
    let codes: Vec<Vec<&str>> = summaries
        .iter()
        .map(|s| {
            let messages = s["messages"].as_array().unwrap();
            messages.iter().filter_map(|m| m["code"].as_str()).collect()
        })
        .collect();
    assert!(
        codes[0].contains(&"MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_UNSIGNED_INT"),
        "{codes:?}"
    );
    assert!(
        codes[1].contains(&"MESH_PRIMITIVE_ACCESSOR_UNALIGNED"),
        "{codes:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
