//! Mesh file formats: bit-exact round trips, reading and writing by extension, one test
//! per error kind (each asserting that the message names the culprit), and no panics on
//! arbitrary input.

use limitsurf::io::{
    read_mesh, read_mesh_bytes, read_obj, read_off, read_ply, write_mesh, write_mesh_to, write_obj,
    write_off, write_ply, write_ply_with, MeshFormat, PlyEncoding, PropertyValues, VertexProperty,
};
use limitsurf::mesh::PolyMesh;
use limitsurf::Error;
use std::path::PathBuf;
use std::time::Instant;

/// Two triangles, a quad and a pentagon, with coordinates that only survive a bit-exact
/// float round trip.
fn mixed_mesh(with_normals: bool) -> PolyMesh {
    let third = 1.0 / 3.0;
    let positions = [
        [0.0, 0.0, 0.0],
        [1.0, 0.1, -0.0],
        [1e-300, 1.0, third],
        [-2.5e17, 2.0, 0.1 + 0.2],
        [third, -third, 5e-324],
        [1e16, 123456789.12345679, -1.0],
        [f64::MAX, f64::MIN_POSITIVE, 0.5],
        [7.0, 8.0, 9.0],
    ];
    let faces = vec![
        vec![0, 1, 2],
        vec![2, 1, 3],
        vec![0, 2, 4, 5],
        vec![3, 4, 5, 6, 7],
    ];
    let mut mesh = PolyMesh::from_faces(&positions, &faces);
    if with_normals {
        let normals = (0..positions.len())
            .flat_map(|v| {
                let a = v as f64 * 0.7;
                [a.cos() * 0.6, a.sin() * 0.6, 0.8]
            })
            .collect();
        mesh.normals = Some(normals);
    }
    mesh
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

fn assert_same(read: &PolyMesh, expected: &PolyMesh, what: &str) {
    assert_eq!(
        bits(&read.positions),
        bits(&expected.positions),
        "{what}: positions"
    );
    assert_eq!(read.face_sizes, expected.face_sizes, "{what}: face sizes");
    assert_eq!(
        read.face_vertices, expected.face_vertices,
        "{what}: face vertices"
    );
    assert_eq!(
        read.normals.as_deref().map(bits),
        expected.normals.as_deref().map(bits),
        "{what}: normals"
    );
}

fn message(result: limitsurf::Result<PolyMesh>) -> String {
    match result {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

fn assert_mentions(msg: &str, parts: &[&str]) {
    for part in parts {
        assert!(
            msg.contains(part),
            "message {msg:?} should mention {part:?}"
        );
    }
}

/// A fresh directory under the system temp dir, unique to this process and test.
fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("limitsurf-io-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("create temp dir");
    dir
}

// ---------------------------------------------------------------------------------------
// Round trips

#[test]
fn obj_round_trip() {
    for with_normals in [false, true] {
        let mesh = mixed_mesh(with_normals);
        let mut out = Vec::new();
        write_obj(&mesh, &mut out).expect("write");
        let text = String::from_utf8(out).expect("utf8");
        assert_eq!(text.contains("//"), with_normals);
        let read = read_obj(&text).expect("read");
        assert_same(&read, &mesh, &format!("obj, normals {with_normals}"));
    }
}

#[test]
fn off_round_trip() {
    for with_normals in [false, true] {
        let mesh = mixed_mesh(with_normals);
        let mut out = Vec::new();
        write_off(&mesh, &mut out).expect("write");
        let text = String::from_utf8(out).expect("utf8");
        assert!(text.starts_with(if with_normals { "NOFF\n" } else { "OFF\n" }));
        let read = read_off(&text).expect("read");
        assert_same(&read, &mesh, &format!("off, normals {with_normals}"));
    }
}

#[test]
fn ply_round_trip_all_encodings() {
    let encodings = [
        PlyEncoding::Ascii,
        PlyEncoding::BinaryLittleEndian,
        PlyEncoding::BinaryBigEndian,
    ];
    for encoding in encodings {
        for with_normals in [false, true] {
            let mesh = mixed_mesh(with_normals);
            let mut out = Vec::new();
            write_ply(&mesh, &mut out, encoding).expect("write");
            let read = read_ply(&out).expect("read");
            assert_same(
                &read,
                &mesh,
                &format!("ply {encoding:?}, normals {with_normals}"),
            );
        }
    }
}

/// Extra vertex properties are declared after the coordinates and normals, in every
/// encoding; readers that do not know them (ours included) skip them; a property of the
/// wrong length is not written.
#[test]
fn ply_extra_vertex_properties() {
    let mesh = mixed_mesh(true);
    let n = mesh.vertex_count();
    let ids: Vec<u32> = (0..n as u32).map(|i| 7 * i).collect();
    let weights: Vec<f64> = (0..n).map(|i| 1.0 / (i as f64 + 3.0)).collect();
    let props = [
        VertexProperty {
            name: "face",
            values: PropertyValues::Uint(&ids),
        },
        VertexProperty {
            name: "w",
            values: PropertyValues::Double(&weights),
        },
        VertexProperty {
            name: "short",
            values: PropertyValues::Double(&weights[1..]),
        },
    ];
    for encoding in [
        PlyEncoding::Ascii,
        PlyEncoding::BinaryLittleEndian,
        PlyEncoding::BinaryBigEndian,
    ] {
        let mut out = Vec::new();
        write_ply_with(&mesh, &props, &mut out, encoding).expect("write");
        let text = String::from_utf8_lossy(&out);
        assert!(
            text.contains(
                "property double nz\nproperty uint face\nproperty double w\nelement face"
            ),
            "{encoding:?}"
        );
        assert_same(
            &read_ply(&out).expect("read"),
            &mesh,
            &format!("{encoding:?}"),
        );
        if encoding == PlyEncoding::Ascii {
            let first = text
                .lines()
                .skip_while(|l| *l != "end_header")
                .nth(1)
                .unwrap();
            assert!(first.ends_with(&format!(" 0 {}", weights[0])), "{first}");
        }
    }
}

#[test]
fn ply_round_trip_large_face() {
    // More than 255 corners forces a `uint` list count.
    let n = 300u32;
    let positions: Vec<[f64; 3]> = (0..n)
        .map(|i| [f64::from(i).cos(), f64::from(i).sin(), 0.0])
        .collect();
    let mesh = PolyMesh::from_faces(&positions, &[(0..n).collect()]);
    for encoding in [PlyEncoding::Ascii, PlyEncoding::BinaryBigEndian] {
        let mut out = Vec::new();
        write_ply(&mesh, &mut out, encoding).expect("write");
        assert_same(&read_ply(&out).expect("read"), &mesh, "ply large face");
    }
}

#[test]
fn read_and_write_by_extension() {
    let dir = temp_dir("by-extension");
    for with_normals in [false, true] {
        let mesh = mixed_mesh(with_normals);
        for name in ["mesh.obj", "mesh.PLY", "mesh.Off"] {
            let path = dir.join(name);
            write_mesh(&path, &mesh).expect("write_mesh");
            let read = read_mesh(&path).expect("read_mesh");
            assert_same(&read, &mesh, name);
        }
    }
    // `write_mesh` writes PLY as binary little-endian.
    let ply = std::fs::read(dir.join("mesh.PLY")).expect("read back");
    assert!(ply.starts_with(b"ply\nformat binary_little_endian 1.0\n"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn in_memory_entry_points_agree_with_files() {
    let mesh = mixed_mesh(true);
    for format in [MeshFormat::Obj, MeshFormat::Ply, MeshFormat::Off] {
        let mut out = Vec::new();
        write_mesh_to(&mut out, &mesh, format).expect("write");
        let read = read_mesh_bytes(&out, format).expect("read");
        assert_same(&read, &mesh, &format!("{format:?}"));
    }
}

#[test]
fn extension_and_os_errors() {
    let err = read_mesh(std::path::Path::new("mesh.stl")).expect_err("unsupported");
    assert!(matches!(err, Error::Unsupported(_)));
    assert_mentions(&err.to_string(), &["mesh.stl", ".obj", ".ply", ".off"]);

    let dir = temp_dir("os-errors");
    let missing = dir.join("missing.obj");
    match read_mesh(&missing) {
        Err(Error::Io { path, .. }) => assert!(path.contains("missing.obj")),
        other => panic!("expected an Io error, got {other:?}"),
    }
    // Parse errors carry the file name in front of the line.
    let bad = dir.join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nv 1 x 0\n").expect("write");
    assert_mentions(&message(read_mesh(&bad)), &["bad.obj:line 2:", "'x'"]);
    std::fs::remove_dir_all(&dir).ok();
}

// ---------------------------------------------------------------------------------------
// OBJ errors

const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

#[test]
fn obj_bad_number() {
    let msg = message(read_obj(&format!("{TRIANGLE}v 1 abc 2\nf 1 2 3\n")));
    assert_mentions(&msg, &["line 4", "vertex coordinate 'abc' is not a number"]);
}

#[test]
fn obj_non_finite_values_are_read() {
    let mesh = read_obj("v nan inf -inf\n").expect("non-finite values parse");
    assert!(mesh.positions[0].is_nan() && mesh.positions[1].is_infinite());
}

#[test]
fn obj_positive_index_out_of_range() {
    // Forward references are allowed, so the check happens at the end; it still names
    // the face's line and the final vertex count.
    let msg = message(read_obj(&format!("{TRIANGLE}f 1 2 9\nv 1 1 0\n")));
    assert_mentions(&msg, &["line 4", "face index 9 out of range", "4 vertices"]);
    assert!(read_obj(&format!("f 1 2 4\n{TRIANGLE}v 1 1 0\n")).is_ok());
}

#[test]
fn obj_negative_index_out_of_range() {
    let msg = message(read_obj(&format!("{TRIANGLE}f -1 -2 -4\nv 1 1 0\n")));
    assert_mentions(
        &msg,
        &["line 4", "face index -4 out of range", "3 vertices so far"],
    );
}

#[test]
fn obj_index_zero() {
    let msg = message(read_obj(&format!("{TRIANGLE}f 0 1 2\n")));
    assert_mentions(&msg, &["line 4", "face index 0"]);
}

#[test]
fn obj_face_with_two_vertices() {
    let msg = message(read_obj(&format!("{TRIANGLE}\n# comment\nf 1 2\n")));
    assert_mentions(
        &msg,
        &["line 6", "face has 2 vertices; a face needs at least 3"],
    );
}

#[test]
fn obj_ignores_everything_else() {
    let text = "mtllib a.mtl\r\no thing\r\ng group\r\nusemtl red\r\ns 1\r\nvt 0 0\r\n\
                v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nvn 0 0 1\r\n\
                f 1/1/1 2/1/1 \\\r\n 3/1/1 4/1/1\r\nl 1 2\r\np 1\r\n\
                t crease 2/1/0 1 2 4.0\r\nfrobnicate 7\r\n";
    let mesh = read_obj(text).expect("read");
    assert_eq!(mesh.face_sizes, [4]);
    assert_eq!(mesh.normals, Some([0.0, 0.0, 1.0].repeat(4)));
}

// ---------------------------------------------------------------------------------------
// PLY errors

fn ply_header(format: &str, vertices: &str, faces: &str) -> String {
    format!(
        "ply\nformat {format} 1.0\ncomment test\nelement vertex {vertices}\n\
         property float x\nproperty float y\nproperty float z\n\
         element face {faces}\nproperty list uchar int vertex_indices\nend_header\n"
    )
}

#[test]
fn ply_truncated_binary() {
    let mut bytes = ply_header("binary_little_endian", "3", "1").into_bytes();
    let body_start = bytes.len();
    for v in 0..3u8 {
        for k in 0..3u8 {
            bytes.extend_from_slice(&f32::from(v * 3 + k).to_le_bytes());
        }
    }
    bytes.push(3);
    bytes.extend_from_slice(&0i32.to_le_bytes());
    bytes.extend_from_slice(&1i32.to_le_bytes());
    bytes.extend_from_slice(&[2, 0]); // half of the last index
    let msg = message(read_ply(&bytes));
    let offset = body_start + 36 + 1 + 8;
    assert_mentions(
        &msg,
        &["face 0", "truncated", &format!("byte offset {offset}")],
    );
}

#[test]
fn ply_count_too_large_for_file() {
    for format in ["ascii", "binary_little_endian", "binary_big_endian"] {
        let start = Instant::now();
        let msg = message(read_ply(
            ply_header(format, "1000000000000", "0").as_bytes(),
        ));
        assert_mentions(&msg, &["line 4", "'vertex'", "1000000000000"]);
        let msg = message(read_ply(
            ply_header(format, "0", "1099511627776").as_bytes(),
        ));
        assert_mentions(&msg, &["line 8", "'face'", "1099511627776"]);
        assert!(
            start.elapsed().as_secs() < 2,
            "the size check must come before any work"
        );
    }
}

#[test]
fn ply_missing_coordinate() {
    let text = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float z\n\
                end_header\n0 0\n";
    let msg = message(read_ply(text.as_bytes()));
    assert_mentions(&msg, &["line 3", "'vertex'", "'y'"]);
}

#[test]
fn ply_unknown_format() {
    let text = ply_header("binary_middle_endian", "0", "0");
    let msg = message(read_ply(text.as_bytes()));
    assert_mentions(&msg, &["line 2", "binary_middle_endian"]);
}

#[test]
fn ply_bad_face_index() {
    let body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 -1 2\n";
    let msg = message(read_ply(
        format!("{}{body}", ply_header("ascii", "3", "2")).as_bytes(),
    ));
    assert_mentions(&msg, &["face 1", "-1", "negative"]);
    let body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
    let msg = message(read_ply(
        format!("{}{body}", ply_header("ascii", "3", "1")).as_bytes(),
    ));
    assert_mentions(&msg, &["face 0", "7", "out of range"]);
}

#[test]
fn ply_skips_other_elements_and_properties() {
    // A material element before the vertices, extra vertex and face properties, and
    // `vertex_index` as the list name, in every encoding.
    let header = |format: &str| {
        format!(
            "ply\nformat {format} 1.0\nobj_info made by hand\nelement material 2\n\
             property list ushort float32 weights\nproperty uint8 id\n\
             element vertex 3\nproperty int16 x\nproperty double red\nproperty uint y\n\
             property int8 z\nproperty list int int ring\n\
             element face 1\nproperty uchar flags\nproperty list uint16 uint32 vertex_index\n\
             property float quality\nend_header\n"
        )
    };
    let ascii = "2 0.5 0.25 7\n0 9\n-1 2 2 1 2 1 2\n0 0 0 0 0\n5 3 4 0 0\n1 3 0 1 2 0.5\n";
    let mut le = header("binary_little_endian").into_bytes();
    let mut be = header("binary_big_endian").into_bytes();
    let push = |le: &mut Vec<u8>, be: &mut Vec<u8>, l: &[u8], b: &[u8]| {
        le.extend_from_slice(l);
        be.extend_from_slice(b);
    };
    macro_rules! put {
        ($($v:expr),*) => { $( push(&mut le, &mut be, &$v.to_le_bytes(), &$v.to_be_bytes()); )* };
    }
    put!(2u16, 0.5f32, 0.25f32, 7u8, 0u16, 9u8);
    put!(-1i16, 2.0f64, 2u32, 1i8, 2i32, 1i32, 2i32);
    put!(0i16, 0.0f64, 0u32, 0i8, 0i32);
    put!(5i16, 3.0f64, 4u32, 0i8, 0i32);
    put!(1u8, 3u16, 0u32, 1u32, 2u32, 0.5f32);
    let expected = [-1.0, 2.0, 1.0, 0.0, 0.0, 0.0, 5.0, 4.0, 0.0];
    for bytes in [format!("{}{ascii}", header("ascii")).into_bytes(), le, be] {
        let mesh = read_ply(&bytes).expect("read");
        assert_eq!(mesh.positions, expected);
        assert_eq!(
            (mesh.face_sizes, mesh.face_vertices),
            (vec![3], vec![0, 1, 2])
        );
        assert_eq!(mesh.normals, None);
    }
}

// ---------------------------------------------------------------------------------------
// PLY details

mod ply_details {
    use super::*;

    fn err(text: &[u8]) -> String {
        read_ply(text)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default()
    }

    const XYZ: &str = "property float x\nproperty float y\nproperty float z\n";

    #[test]
    fn header_errors_name_the_line() {
        let cases = [
            ("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "line 3: a property before"),
            ("ply\nformat ascii 2.0\nend_header\n", "line 2: unsupported PLY version"),
            ("ply\nformat ascii 1.0\nelement vertex 0\nproperty quad x\n", "line 4: unknown property type 'quad'"),
            ("ply\nformat ascii 1.0\nelement vertex -1\n", "line 3: element count '-1'"),
            ("ply\nformat ascii 1.0\nelement vertex 0\nelement vertex 0\n", "line 4: a second 'vertex'"),
            ("ply\nformat ascii 1.0\nelement face 0\nproperty list int float vertex_indices\nend_header\n",
             "line 4: face vertex indices must have an integer type"),
            ("ply\nformat ascii 1.0\nelement vertex 0\nproperty list int float x\nend_header\n",
             "line 4: vertex 'x' must not be a list"),
            ("ply\nelement vertex 0\nend_header\n", "no 'format' line"),
            ("ply\nformat ascii 1.0\nbogus\n", "line 3: unknown header keyword 'bogus'"),
        ];
        for (text, expected) in cases {
            let msg = err(text.as_bytes());
            assert!(
                msg.contains(expected),
                "{msg:?} should contain {expected:?}"
            );
        }
    }

    #[test]
    fn reads_normals_and_crlf_header() {
        let text = format!(
            "ply\r\nformat ascii 1.0\r\nelement vertex 1\r\n{}property float nx\r\nproperty float ny\r\n\
             property float nz\r\nend_header\r\n1 2 3 0 0 1\r\n",
            XYZ.replace('\n', "\r\n")
        );
        let mesh = read_ply(text.as_bytes()).ok();
        assert_eq!(mesh.and_then(|m| m.normals), Some(vec![0.0, 0.0, 1.0]));
        // Only two of the three normal components: no normals.
        let text = format!("ply\nformat ascii 1.0\nelement vertex 1\n{XYZ}property float nx\nproperty float nz\nend_header\n1 2 3 4 5\n");
        assert_eq!(
            read_ply(text.as_bytes())
                .ok()
                .map(|m| (m.positions, m.normals)),
            Some((vec![1.0, 2.0, 3.0], None))
        );
    }

    #[test]
    fn binary_list_errors() {
        let header = |format: &str| {
            format!("ply\nformat {format} 1.0\nelement vertex 3\nproperty uchar x\nproperty uchar y\n\
                     property uchar z\nelement face 1\nproperty list char short vertex_indices\nend_header\n")
        };
        let mut bytes = header("binary_big_endian").into_bytes();
        bytes.extend([0; 9]);
        bytes.extend([0xff, 0, 0]); // count -1
        assert!(err(&bytes).contains("face 0: list length -1 is negative"));
        let mut bytes = header("binary_big_endian").into_bytes();
        bytes.extend([0; 9]);
        bytes.extend([3, 0, 0, 0, 1, 0xff, 0xfe]); // indices 0, 1, -2
        assert!(err(&bytes).contains("face 0: vertex index -2 is negative"));
        let mut bytes = header("binary_little_endian").into_bytes();
        bytes.extend([0; 9]);
        bytes.extend([120, 0, 0]); // a list that runs past the end
        assert!(err(&bytes).contains("face 0: the data is truncated"));
    }

    #[test]
    fn element_without_properties_is_not_looped_over() {
        let text = format!(
            "ply\nformat binary_little_endian 1.0\nelement nothing 1000000000000000\n\
                            element vertex 0\n{XYZ}end_header\n"
        );
        assert_eq!(
            read_ply(text.as_bytes()).ok().map(|m| m.vertex_count()),
            Some(0)
        );
    }
}

// ---------------------------------------------------------------------------------------
// OFF errors

#[test]
fn off_bad_header() {
    let msg = message(read_off("# a comment\nOFX\n3 1 0\n"));
    assert_mentions(&msg, &["line 2", "'OFX'"]);
}

#[test]
fn off_too_few_vertices() {
    let msg = message(read_off("OFF\n8 6 12\n0 0 0\n1 0 0\n0 1 0\n"));
    assert_mentions(&msg, &["line 2", "8 vertices", "only 3 lines"]);
}

#[test]
fn off_counts_on_header_line_and_colours() {
    let text = "COFF 3 1 3 # counts here\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n\
                3 0 1 2 0.5 0.5 0.5\n";
    let mesh = read_off(text).expect("read");
    assert_eq!(mesh.face_vertices, [0, 1, 2]);
    assert_eq!(mesh.positions.len(), 9);
}

// ---------------------------------------------------------------------------------------
// No panics on arbitrary input

mod fuzz {
    use super::*;
    use proptest::prelude::*;

    /// Bytes that start like a valid file, so that the fuzzing reaches past the header.
    fn with_prefix(prefix: &'static [u8]) -> impl Strategy<Value = Vec<u8>> {
        proptest::collection::vec(any::<u8>(), 0..400).prop_map(move |tail| {
            let mut bytes = prefix.to_vec();
            bytes.extend(tail);
            bytes
        })
    }

    proptest! {
        #[test]
        fn readers_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
            for format in [MeshFormat::Obj, MeshFormat::Ply, MeshFormat::Off] {
                let _ = read_mesh_bytes(&bytes, format);
            }
        }

        #[test]
        fn text_readers_never_panic(text in "[vfn0-9 /\\-\\.#\\\\\n\r]{0,300}") {
            let _ = read_obj(&text);
            let _ = read_off(&format!("OFF\n{text}"));
        }

        #[test]
        fn ply_binary_never_panics(bytes in with_prefix(
            b"ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty char x\n\
              property short y\nproperty double z\nelement face 2\n\
              property list uchar uint vertex_indices\nend_header\n")) {
            let _ = read_ply(&bytes);
        }

        #[test]
        fn ply_ascii_never_panics(tail in "[0-9 \\-\n]{0,200}") {
            let text = format!("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n\
                property float y\nproperty float z\nelement face 2\n\
                property list uchar int vertex_indices\nend_header\n{tail}");
            let _ = read_ply(text.as_bytes());
        }
    }
}

/// Creases, corners, holes and the rules survive OBJ and all three PLY encodings, and
/// OFF, which cannot carry them, refuses the mesh instead of dropping them.
#[test]
fn tags_round_trip_through_obj_and_ply() {
    use limitsurf::mesh::{
        BoundaryInterpolation, Corner, Crease, CreaseMethod, FileRules, SubdivisionTags,
        TriangleSubdivision,
    };
    let mut mesh = mixed_mesh(false);
    mesh.tags = SubdivisionTags {
        creases: vec![
            Crease {
                vertices: [0, 1],
                sharpness: 1.4,
            },
            Crease {
                vertices: [2, 3],
                sharpness: 10.0,
            },
        ],
        corners: vec![
            Corner {
                vertex: 1,
                sharpness: 2.7,
            },
            Corner {
                vertex: 4,
                sharpness: 0.3,
            },
        ],
        holes: vec![2],
        rules: FileRules {
            boundary: Some(BoundaryInterpolation::None),
            crease_method: Some(CreaseMethod::Chaikin),
            triangles: Some(TriangleSubdivision::Smooth),
            ..FileRules::default()
        },
    };
    let mut text = Vec::new();
    write_obj(&mesh, &mut text).unwrap();
    assert_eq!(
        read_obj(std::str::from_utf8(&text).unwrap()).unwrap().tags,
        mesh.tags
    );
    for encoding in [
        PlyEncoding::Ascii,
        PlyEncoding::BinaryLittleEndian,
        PlyEncoding::BinaryBigEndian,
    ] {
        let mut bytes = Vec::new();
        write_ply(&mesh, &mut bytes, encoding).unwrap();
        let back = read_ply(&bytes).unwrap();
        assert_eq!(back.tags, mesh.tags, "{encoding:?}");
        assert_same(&back, &mesh, &format!("{encoding:?}"));
    }
    let mut sink = Vec::new();
    let e = write_mesh_to(&mut sink, &mesh, MeshFormat::Off).unwrap_err();
    assert!(e.to_string().contains("OFF cannot carry"), "{e}");
    // A crease element without its sharpness, and an unknown rule comment, name the line.
    let bad = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
               property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
               element crease 1\nproperty int vertex1\nproperty int vertex2\nend_header\n\
               0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 1\n";
    assert_mentions(&message(read_ply(bad.as_bytes())), &["line 9", "sharpness"]);
    let bad = "ply\nformat ascii 1.0\ncomment limitsurf vertexedit 3\nelement vertex 0\n\
               property float x\nproperty float y\nproperty float z\nend_header\n";
    assert_mentions(
        &message(read_ply(bad.as_bytes())),
        &["line 3", "vertexedit"],
    );
}

/// Texture coordinates survive PLY in every encoding (per-corner `texcoord` lists,
/// shared values rebuilt), are read from per-vertex `s t`, and make OFF refuse.
#[test]
fn texture_coordinates_round_trip_through_ply() {
    use limitsurf::mesh::FaceVarying;
    let mut mesh = PolyMesh::from_faces(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [2.0, 0.5, 0.0],
        ],
        &[vec![0, 1, 2, 3], vec![1, 4, 2]],
    );
    // A seam along edge 1-2: the triangle has its own values there.
    mesh.uvs = Some(FaceVarying {
        values: vec![
            0.0, 0.0, 0.5, 0.0, 0.5, 0.5, 0.0, 0.5, 0.6, 0.0, 0.9, 0.2, 0.6, 0.5,
        ],
        indices: vec![0, 1, 2, 3, 4, 5, 6],
    });
    for encoding in [
        PlyEncoding::Ascii,
        PlyEncoding::BinaryLittleEndian,
        PlyEncoding::BinaryBigEndian,
    ] {
        let mut bytes = Vec::new();
        write_ply(&mesh, &mut bytes, encoding).unwrap();
        let back = read_ply(&bytes).unwrap();
        assert_eq!(back.uvs, mesh.uvs, "{encoding:?}");
    }
    let per_vertex =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                      property float z\nproperty float s\nproperty float t\nelement face 1\n\
                      property list uchar int vertex_indices\nend_header\n\
                      0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n";
    let back = read_ply(per_vertex.as_bytes()).unwrap();
    let uvs = back.uvs.expect("s t read");
    assert_eq!(uvs.indices, vec![0, 1, 2]);
    assert_eq!(uvs.values, vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0]);
    let mut out = Vec::new();
    let e =
        limitsurf::io::write_mesh_to(&mut out, &mesh, limitsurf::io::MeshFormat::Off).unwrap_err();
    assert!(e.to_string().contains("texture coordinates"), "{e}");
    let short = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                 property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
                 property list uchar float texcoord\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 4 0 0 1 0\n";
    let e = read_ply(short.as_bytes()).unwrap_err().to_string();
    assert!(e.contains("face 0") && e.contains("texcoord"), "{e}");
}
