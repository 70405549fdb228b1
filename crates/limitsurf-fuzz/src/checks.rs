//! Invariants the targets share: a mesh's well-formedness as the readers guarantee it,
//! write → read round trips, and the shape of a tessellation.

use limitsurf::io::{read_mesh_bytes, write_mesh_to, MeshFormat};
use limitsurf::mesh::{Corner, Crease, PolyMesh, SubdivisionTags};
use limitsurf::tessellate::TriMesh;
use std::collections::BTreeMap;

/// Every format, in the order the round trips try them.
pub const FORMATS: [MeshFormat; 3] = [MeshFormat::Obj, MeshFormat::Ply, MeshFormat::Off];

/// Equal as written numbers: the same bits, or both NaN (text writes every NaN as `NaN`,
/// dropping its sign and payload).
pub fn same_f64(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

fn same_f32(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

fn same_slice(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(&x, &y)| same_f64(x, y))
}

/// What the readers promise about a mesh they return (io/mod.rs: "well-formed syntax
/// and in-range face indices"), plus the array lengths `PolyMesh` documents.
pub fn assert_well_formed(mesh: &PolyMesh, what: &str) {
    assert_eq!(
        mesh.positions.len() % 3,
        0,
        "{what}: positions not xyz triples"
    );
    let corners: u64 = mesh.face_sizes.iter().map(|&s| u64::from(s)).sum();
    assert_eq!(
        corners,
        mesh.face_vertices.len() as u64,
        "{what}: face sizes do not add up to the corner list"
    );
    let nv = mesh.vertex_count();
    if let Some(i) = mesh.face_vertices.iter().find(|&&i| i as usize >= nv) {
        panic!("{what}: face index {i} out of range for {nv} vertices");
    }
    if let Some(n) = &mesh.normals {
        assert_eq!(
            n.len(),
            mesh.positions.len(),
            "{what}: normals array of the wrong length"
        );
    }
}

/// The tags as they mean something: negative sharpness as 0 (the OBJ reader clamps
/// it, and the topology treats it as smooth); the last sharpness of each corner, only
/// sharp (positive or NaN) in-range corners; holes in range, sorted, once each. (PLY
/// stores corners and holes per element, so it keeps exactly this much.)
fn canonical_tags(tags: &SubdivisionTags, vertices: usize, faces: usize) -> SubdivisionTags {
    let mut corners: BTreeMap<u32, f32> = BTreeMap::new();
    for c in &tags.corners {
        if (c.vertex as usize) < vertices {
            corners.insert(c.vertex, clamped(c.sharpness));
        }
    }
    let mut holes: Vec<u32> = tags
        .holes
        .iter()
        .copied()
        .filter(|&f| (f as usize) < faces)
        .collect();
    holes.sort_unstable();
    holes.dedup();
    let creases = tags.creases.iter().map(|c| Crease {
        vertices: c.vertices,
        sharpness: clamped(c.sharpness),
    });
    SubdivisionTags {
        creases: creases.collect(),
        corners: corners
            .into_iter()
            .filter(|&(_, s)| s > 0.0 || s.is_nan())
            .map(|(vertex, sharpness)| Corner { vertex, sharpness })
            .collect(),
        holes,
        rules: tags.rules,
    }
}

/// Negative sharpness (and -0) as 0; NaN kept.
fn clamped(s: f32) -> f32 {
    if s <= 0.0 {
        0.0
    } else {
        s
    }
}

/// True when some crease or corner has a NaN sharpness: the OBJ reader refuses such a
/// tag line where the PLY reader keeps it for the topology's check to name.
pub fn has_nan_sharpness(tags: &SubdivisionTags) -> bool {
    tags.creases.iter().any(|c| c.sharpness.is_nan())
        || tags.corners.iter().any(|c| c.sharpness.is_nan())
}

fn same_creases(a: &[Crease], b: &[Crease]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| x.vertices == y.vertices && same_f32(x.sharpness, y.sharpness))
}

fn same_tags(a: &SubdivisionTags, b: &SubdivisionTags) -> bool {
    same_creases(&a.creases, &b.creases)
        && a.corners.len() == b.corners.len()
        && a.corners
            .iter()
            .zip(&b.corners)
            .all(|(x, y)| x.vertex == y.vertex && same_f32(x.sharpness, y.sharpness))
        && a.holes == b.holes
        && a.rules == b.rules
}

/// Why `back` (read from what `format`'s writer made of `mesh`) is not the same mesh,
/// or `None` when it is.
pub fn difference(mesh: &PolyMesh, back: &PolyMesh, format: MeshFormat) -> Option<String> {
    if !same_slice(&mesh.positions, &back.positions) {
        return Some(format!(
            "positions differ: {:?} became {:?}",
            mesh.positions, back.positions
        ));
    }
    if mesh.face_sizes != back.face_sizes || mesh.face_vertices != back.face_vertices {
        return Some(format!(
            "faces differ: {:?} {:?} became {:?} {:?}",
            mesh.face_sizes, mesh.face_vertices, back.face_sizes, back.face_vertices
        ));
    }
    // Writers drop a normals array of the wrong length (io/mod.rs `usable_normals`).
    let normals = mesh
        .normals
        .as_deref()
        .filter(|n| n.len() == mesh.positions.len());
    let normals_ok = match (normals, back.normals.as_deref()) {
        (None, None) => true,
        (Some(a), Some(b)) => same_slice(a, b),
        // OBJ attaches normals to face corners: a vertex no face uses cannot keep one
        // (nor can a mesh without vertices tell an empty normals array from none).
        (Some(n), None) => format == MeshFormat::Obj && (n.is_empty() || has_unused_vertex(mesh)),
        (None, Some(_)) => false,
    };
    if !normals_ok {
        return Some(format!(
            "normals differ: {:?} became {:?}",
            mesh.normals, back.normals
        ));
    }
    if let Some(why) = uv_difference(mesh, back, format) {
        return Some(why);
    }
    let (nv, nf) = (mesh.vertex_count(), mesh.face_count());
    let (a, b) = (
        canonical_tags(&mesh.tags, nv, nf),
        canonical_tags(&back.tags, nv, nf),
    );
    if !same_tags(&a, &b) {
        return Some(format!("tags differ: {a:?} became {b:?}"));
    }
    None
}

/// Texture coordinates survive a round trip by meaning: the same (u, v) bits at every
/// face corner; OBJ also keeps the value indices as they are (PLY stores values per
/// corner, and its reader shares a value between corners of one vertex that agree).
/// Writers drop texture coordinates that do not name one in-range value per corner.
fn uv_difference(mesh: &PolyMesh, back: &PolyMesh, format: MeshFormat) -> Option<String> {
    let (a, b) = (mesh.usable_uvs(), back.uvs.as_ref());
    let same = match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) if b.indices.len() == a.indices.len() => {
            let corners = |t: &limitsurf::mesh::FaceVarying| -> Vec<f64> {
                (0..t.indices.len()).flat_map(|c| t.at_corner(c)).collect()
            };
            same_slice(&corners(a), &corners(b))
                && (format != MeshFormat::Obj
                    || (a.indices == b.indices && same_slice(&a.values, &b.values)))
        }
        _ => false,
    };
    (!same).then(|| {
        format!(
            "texture coordinates differ: {:?} became {:?}",
            mesh.uvs, back.uvs
        )
    })
}

fn has_unused_vertex(mesh: &PolyMesh) -> bool {
    let mut used = vec![false; mesh.vertex_count()];
    for &i in &mesh.face_vertices {
        if let Some(u) = used.get_mut(i as usize) {
            *u = true;
        }
    }
    used.contains(&false)
}

/// Write `mesh` in `format` and read it back; `None` when the writer refuses the mesh
/// (OFF cannot carry tags or texture coordinates), or when the reader refuses what was written and `strict`
/// is false (a cage with out-of-range indices, say, is written as it is and refused on
/// reading, rightly). With `strict`, the reader must accept it.
pub fn write_and_read(mesh: &PolyMesh, format: MeshFormat, strict: bool) -> Option<PolyMesh> {
    let mut bytes = Vec::new();
    if let Err(e) = write_mesh_to(&mut bytes, mesh, format) {
        // OFF has no place for tags or texture coordinates.
        let has_tags = mesh.tags != SubdivisionTags::default() || mesh.uvs.is_some();
        assert!(
            format == MeshFormat::Off && has_tags,
            "{format:?} writer refused a mesh: {e}"
        );
        return None;
    }
    match read_mesh_bytes(&bytes, format) {
        Ok(back) => Some(back),
        Err(_) if !strict => None,
        Err(_) if format == MeshFormat::Obj && has_nan_sharpness(&mesh.tags) => None,
        Err(e) => panic!(
            "{format:?} written by write_mesh_to does not read back: {e}\n--- file ---\n{}",
            String::from_utf8_lossy(&bytes)
        ),
    }
}

/// A mesh a reader returned writes and reads back as the same mesh in every format
/// that can hold it.
pub fn assert_round_trips(mesh: &PolyMesh) {
    for format in FORMATS {
        if let Some(back) = write_and_read(mesh, format, true) {
            if let Some(why) = difference(mesh, &back, format) {
                panic!("{format:?} round trip changed the mesh: {why}");
            }
        }
    }
}

/// True when every coordinate is finite and small enough that sums of a few hundred
/// weighted copies cannot overflow: then every refined or evaluated value must be finite.
pub fn moderate(positions: &[f64]) -> bool {
    positions.iter().all(|x| x.is_finite() && x.abs() <= 1e6)
}

/// The shape of a polygonization of a cage with `faces` faces: array lengths, indices in
/// range, and (for a moderate cage) finite positions and normals.
pub fn assert_tessellation(t: &TriMesh, faces: usize, moderate: bool) {
    assert_eq!(t.positions.len() % 3, 0, "positions not xyz triples");
    let nv = t.positions.len() / 3;
    assert_eq!(t.normals.len(), t.positions.len(), "one normal per vertex");
    assert_eq!(t.provenance.len(), nv, "one provenance per vertex");
    assert_eq!(t.same_point.len(), nv, "one same_point per vertex");
    let nt = t.triangles.len();
    assert_eq!(t.triangle_face.len(), nt, "one base face per triangle");
    assert_eq!(t.triangle_uv.len(), nt, "one uv triple per triangle");
    assert_eq!(t.near_ev.len(), nt, "one near_ev flag per triangle");
    assert_eq!(t.triangle_polygon.len(), nt, "one polygon per triangle");
    for (k, tri) in t.triangles.iter().enumerate() {
        assert!(
            tri.iter().all(|&i| (i as usize) < nv),
            "triangle {k} {tri:?} out of range for {nv} vertices"
        );
    }
    for (k, &f) in t.triangle_face.iter().enumerate() {
        assert!((f as usize) < faces, "triangle {k} on face {f} of {faces}");
    }
    for (k, p) in t.provenance.iter().enumerate() {
        assert!(
            (p.face as usize) < faces,
            "vertex {k} on face {} of {faces}",
            p.face
        );
    }
    for (k, &s) in t.same_point.iter().enumerate() {
        assert!((s as usize) < nv, "vertex {k} a copy of vertex {s} of {nv}");
    }
    if let Some(uvs) = &t.uvs {
        assert_eq!(uvs.len(), 2 * nv, "one (s, t) per vertex");
        assert!(
            !moderate || uvs.iter().all(|x| x.is_finite()),
            "non-finite tessellation texture coordinate from a moderate cage"
        );
    }
    if moderate {
        assert!(
            t.positions.iter().all(|x| x.is_finite()),
            "non-finite tessellation position from a moderate cage"
        );
        assert!(
            t.normals.iter().all(|x| x.is_finite()),
            "non-finite tessellation normal from a moderate cage"
        );
    }
}
