//! Write the seed corpora of the fuzz targets into `fuzz/corpus/<target>/seed-*`:
//! `cargo run -p limitsurf-fuzz --example seed_corpus`. Every seed is generated here,
//! from the library's own shapes and writers, or written out below by hand.

use limitsurf::analysis::export_scheme;
use limitsurf::io::{write_mesh_to, write_ply, MeshFormat, PlyEncoding};
use limitsurf::mesh::PolyMesh;
use limitsurf::scheme::{Bounded, CatmullClark, Reach};
use limitsurf::shapes;
use std::path::{Path, PathBuf};

fn corpus(target: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/corpus")
        .join(target);
    std::fs::create_dir_all(&dir).expect("corpus directory");
    dir
}

fn put(target: &str, name: &str, bytes: &[u8]) {
    let path = corpus(target).join(format!("seed-{name}"));
    std::fs::write(&path, bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
}

fn encoded(mesh: &PolyMesh, format: MeshFormat) -> Vec<u8> {
    let mut out = Vec::new();
    write_mesh_to(&mut out, mesh, format).expect("writing to memory");
    out
}

/// A mesh with per-vertex normals (the unit vectors from the origin).
fn with_normals(mut mesh: PolyMesh) -> PolyMesh {
    let normals = mesh
        .positions
        .chunks_exact(3)
        .flat_map(|p| {
            let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt().max(1e-9);
            [p[0] / l, p[1] / l, p[2] / l]
        })
        .collect();
    mesh.normals = Some(normals);
    mesh
}

fn meshes() -> Vec<(&'static str, PolyMesh)> {
    vec![
        ("cube", shapes::cube()),
        ("tetrahedron", shapes::tetrahedron()),
        ("fan-5", shapes::fan(5, 1)),
        ("grid-2x2", shapes::grid(2, 2)),
        ("pyramid-5", shapes::pyramid(5)),
        ("creased-cube", shapes::creased_cube()),
        ("cube-normals", with_normals(shapes::cube())),
        ("cube-uv-islands", with_uv_islands(shapes::cube())),
    ]
}

/// Texture coordinates with a seam between every pair of faces (one island per face).
fn with_uv_islands(mut mesh: PolyMesh) -> PolyMesh {
    let corners = mesh.face_vertices.len() as u32;
    let values = (0..corners)
        .flat_map(|c| [f64::from(c % 4) * 0.25, f64::from(c / 4) * 0.125])
        .collect();
    mesh.uvs = Some(limitsurf::mesh::FaceVarying {
        values,
        indices: (0..corners).collect(),
    });
    mesh
}

const OBJ_BY_HAND: &[(&str, &str)] = &[
    (
        "forms",
        "# index forms, groups, materials, texture coordinates\nmtllib x.mtl\no thing\n\
         v 0 0 0\nv 1 0 0\nv 1 1 0 1\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
         vn 0 0 1\ng a b\nusemtl m\ns 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\nl 1 2\np 3\n",
    ),
    (
        "negative",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf -4 -3 -2\nf -3//-1 -1 -2\r\nvn 0 0 1\n",
    ),
    (
        "continued",
        "v 0 0 \\\n 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n2 3\n# comment \\\nf 3 2 1\n",
    ),
    (
        "tags",
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n\
         t crease 2/1/0 0 1 2.5\nt corner 1/1/0 2 10\nt hole 1/0/0 0\n\
         t interpolateboundary 1/0/0 2\nt creasemethod 0/0/1 chaikin\n\
         t smoothtriangles 0/0/1 smooth\nt crease 4/2/0 0 1 1 2 1 3\n",
    ),
    (
        "hostile-numbers",
        "v 1e308 -1e308 nan\nv inf -inf 0x1p3\nv 1e-400 -0 +5\nf 1 2 3\nf 4 5 6\nf 0 1 2\n",
    ),
];

const PLY_BY_HAND: &[(&str, &str)] = &[
    (
        "ascii-types",
        "ply\nformat ascii 1.0\ncomment by hand\nobj_info x\nelement vertex 4\n\
         property float x\nproperty float y\nproperty float z\nproperty uchar red\n\
         property float nx\nproperty float ny\nproperty float nz\n\
         element face 1\nproperty list uchar int vertex_indices\nproperty uchar hole\n\
         element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n\
         0 0 0 255 0 0 1\n1 0 0 0 0 0 1\n1 1 0 9 0 0 1\n0 1 0 1 0 0 1\n4 0 1 2 3 0\n0 1\n",
    ),
    (
        "ascii-tags",
        "ply\nformat ascii 1.0\ncomment interpolateboundary 2\nelement vertex 3\n\
         property double x\nproperty double y\nproperty double z\nproperty double sharpness\n\
         element face 1\nproperty list int uint vertex_index\n\
         element crease 1\nproperty int vertex1\nproperty int vertex2\nproperty float sharpness\n\
         end_header\n0 0 0 0\n1 0 0 3\n0 1 0 0\n3 0 1 2\n0 1 2.5\n",
    ),
];

const OFF_BY_HAND: &[(&str, &str)] = &[
    (
        "coff",
        "COFF\n# colours\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n\
         0 1 0 9 9 9 255\n3 0 1 2 1 1 1\n3 0 2 3\n",
    ),
    (
        "cnoff",
        "CNOFF\n3 1 3\n0 0 0 0 0 1 1 0 0 1\n1 0 0 0 0 1 0 1 0 1\n0 1 0 0 0 1 0 0 1 1\n3 0 1 2\n",
    ),
    ("header-on-line", "OFF 3 1 0\n0 0 0 1 0 0 0 1 0 3 0 1 2\n"),
    ("empty", "OFF\n0 0 0\n"),
];

const POINTS_BY_HAND: &[(&str, &str)] = &[
    (
        "basic",
        "# face u v\n0 0.5 0.5\n\n3 1 0 # corner\n1 0.25 0.75\n",
    ),
    (
        "numbers",
        "0 1e-18 1e-18\n2 -0 1.0000000000000002\n4 +0.5 .5\r\n",
    ),
    (
        "edges",
        "0 0 0\n0 1 1\n5 0 1\n18446744073709551615 0.5 0.5\n",
    ),
];

fn scheme_seeds() {
    let cc = export_scheme(&CatmullClark, "cc", &[3, 5], Reach::OneRing).expect("export");
    let bounded = Bounded::new(0.8).expect("lambda");
    let one = export_scheme(&bounded, "bounded", &[3, 5], Reach::OneRing).expect("export");
    let two = export_scheme(&bounded, "bounded-2", &[3], Reach::TwoRing).expect("export");
    for (name, file) in [("cc", &cc), ("bounded", &one), ("bounded-two-ring", &two)] {
        let toml = toml::to_string(file).expect("toml");
        let json = serde_json::to_string(file).expect("json");
        put("scheme_file", &format!("{name}.toml"), toml.as_bytes());
        put("scheme_file", &format!("{name}.json"), json.as_bytes());
    }
    put(
        "scheme_file",
        "minimal.toml",
        b"name = \"m\"\n[[valence]]\nn = 3\nsymmetric = true\n",
    );
    put(
        "scheme_file",
        "vertex-only.json",
        br#"{"name":"v","reach":"one-ring","valence":[{"n":3,"vertex":[0.5,0.125,0.125,0.125,0.0417,0.0417,0.0416]}]}"#,
    );
}

/// Pipeline cases: parameter bytes, a shape byte and its size byte, then edits.
fn pipeline_seeds() {
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state as u8
    };
    for shape in 0u8..16 {
        for variant in 0u8..3 {
            let method = (shape + variant) % 6;
            let scheme = [0u8, 10, 12, 14][usize::from((shape + variant) % 4)];
            let levels = (method << 2) | (variant % 3) | if variant == 2 { 0x80 } else { 0 };
            let mut case = vec![scheme, 128, variant << 2, levels, 3, 2];
            case.extend([0, 64, 64, 1, 200, 30]);
            case.extend([shape, 5 + variant]);
            let extra = 12 + 8 * usize::from(variant);
            case.extend((0..extra).map(|_| next()));
            put("pipeline", &format!("{shape:02}-{variant}"), &case);
        }
    }
}

fn main() {
    for (name, mesh) in meshes() {
        if mesh.tags.is_empty() && mesh.uvs.is_none() {
            put(
                "off",
                &format!("{name}.off"),
                &encoded(&mesh, MeshFormat::Off),
            );
        }
        put(
            "obj",
            &format!("{name}.obj"),
            &encoded(&mesh, MeshFormat::Obj),
        );
        for (encoding, suffix) in [
            (PlyEncoding::Ascii, "ascii"),
            (PlyEncoding::BinaryLittleEndian, "le"),
            (PlyEncoding::BinaryBigEndian, "be"),
        ] {
            let mut out = Vec::new();
            write_ply(&mesh, &mut out, encoding).expect("writing to memory");
            put("ply", &format!("{name}-{suffix}.ply"), &out);
        }
    }
    for (name, text) in OBJ_BY_HAND {
        put("obj", &format!("{name}.obj"), text.as_bytes());
    }
    for (name, text) in PLY_BY_HAND {
        put("ply", &format!("{name}.ply"), text.as_bytes());
    }
    for (name, text) in OFF_BY_HAND {
        put("off", &format!("{name}.off"), text.as_bytes());
    }
    for (name, text) in POINTS_BY_HAND {
        put("points", name, text.as_bytes());
    }
    scheme_seeds();
    pipeline_seeds();
}
