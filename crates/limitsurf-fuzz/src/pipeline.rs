//! The whole-pipeline target: bytes decoded into a small cage and parameters, then
//! read → validate → refine → limit → eval → tessellate.
//!
//! Every size is bounded (at most 16 vertices and about 40 faces before refinement, 2
//! refinement levels, tessellation levels 1–2, refinement and isolation capped at a few
//! thousand faces) so that one execution takes milliseconds whatever the bytes say.

use crate::checks::{assert_tessellation, difference, moderate, write_and_read, FORMATS};
use limitsurf::eval::{EvalOptions, Evaluator, LimitSample};
use limitsurf::io::MeshFormat;
use limitsurf::mesh::{
    BoundaryInterpolation, Corner, Crease, CreaseMethod, FaceVarying, FvarInterpolation, PolyMesh,
    SubdivisionTags, TriangleSubdivision, INFINITELY_SHARP,
};
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::{Bounded, CatmullClark, CustomScheme, Scheme};
use limitsurf::tessellate::{tessellate, Method, TessellateOptions};
use std::sync::OnceLock;

/// Most faces a refinement or the evaluator's isolation may make in one execution.
const MAX_FACES: u64 = 1 << 13;
/// Most vertices of a decoded cage.
const MAX_VERTICES: usize = 16;
/// Most faces of a decoded cage.
const MAX_CAGE_FACES: usize = 40;

/// The bytes, read one at a time; past the end every byte is 0.
struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    /// A byte modulo `n` (`n` > 0).
    fn below(&mut self, n: usize) -> usize {
        self.u8() as usize % n.max(1)
    }

    fn exhausted(&self) -> bool {
        self.at >= self.data.len()
    }
}

/// A coordinate: k/8 for k in −128..128, or a hostile value.
fn coordinate(b: u8) -> f64 {
    match b {
        0x7f => f64::NAN,
        0x7e => f64::INFINITY,
        0x7d => f64::NEG_INFINITY,
        0x7c => 1e300,
        0x7b => 5e-324,
        0x7a => -0.0,
        0x79 => 1e-200,
        _ => f64::from(b as i8) / 8.0,
    }
}

/// A face parameter: mostly in [0, 1], some just outside, some hostile.
fn parameter(b: u8) -> f64 {
    match b {
        0xff => f64::NAN,
        0xfe => f64::INFINITY,
        0xfd => -1e-3,
        0xfc => 1.0 + 1e-12,
        0xfb => 1e-18,
        0xfa => 1e-300,
        0xf9 => 1.0 - 1e-16,
        0xf8 => 2.5,
        _ => f64::from(b) / 247.0,
    }
}

/// A crease or corner sharpness: semi-sharp up to 3 (more would refine the evaluator's
/// isolation for many levels, bounded only by `MAX_FACES`), infinitely sharp, or bad.
fn sharpness(b: u8) -> f32 {
    const TABLE: [f32; 16] = [
        0.0,
        0.5,
        1.0,
        1.5,
        2.0,
        2.5,
        3.0,
        INFINITELY_SHARP,
        INFINITELY_SHARP,
        INFINITELY_SHARP,
        -1.0,
        f32::NAN,
        f32::INFINITY,
        1e30,
        0.25,
        0.75,
    ];
    TABLE[b as usize % 16]
}

/// A decoded case: the cage and everything done with it.
#[derive(Debug, Clone)]
pub struct PipelineCase {
    /// The cage.
    pub mesh: PolyMesh,
    /// Scheme choice: 0 Catmull-Clark, 1 bounded (tuned), 2 bounded:lambda=X, 3 the
    /// shipped `schemes/bounded-0.8.toml` file scheme.
    pub scheme: u8,
    /// λ of `bounded:lambda=X` (also out of range, for the error path).
    pub lambda: f64,
    /// Rules overriding the file's (`--boundary` and friends).
    pub boundary: Option<BoundaryInterpolation>,
    pub crease_method: Option<CreaseMethod>,
    pub triangles: Option<TriangleSubdivision>,
    /// Write the cage in this format and read it back before using it.
    pub through: Option<MeshFormat>,
    /// Uniform refinement levels, 0–2.
    pub refine_levels: usize,
    /// Tessellation method and levels (1–2), and ring density (1, 2, or invalid).
    pub method: Method,
    pub tessellate_levels: u32,
    pub ring_density: u32,
    /// Points `(face, u, v)` to evaluate.
    pub points: Vec<(usize, f64, f64)>,
    /// The face-varying rule of the cage's texture coordinates (when it has some).
    pub fvar: FvarInterpolation,
}

impl PipelineCase {
    /// Decode `data`. Every byte string is a case; the first bytes choose the
    /// parameters, the next the cage, the rest edit it.
    pub fn decode(data: &[u8]) -> PipelineCase {
        let mut b = Bytes { data, at: 0 };
        let scheme_byte = b.u8();
        let scheme = match scheme_byte % 16 {
            0..=9 => 0,
            10..=11 => 1,
            12..=13 => 2,
            _ => 3,
        };
        let lambda = 0.3 + 0.75 * f64::from(b.u8()) / 255.0;
        let rules = b.u8();
        let boundary = match rules & 3 {
            0 => None,
            1 => Some(BoundaryInterpolation::None),
            2 => Some(BoundaryInterpolation::EdgeOnly),
            _ => Some(BoundaryInterpolation::EdgeAndCorner),
        };
        let crease_method = match (rules >> 2) & 3 {
            0 | 1 => None,
            2 => Some(CreaseMethod::Uniform),
            _ => Some(CreaseMethod::Chaikin),
        };
        let triangles = match (rules >> 4) & 3 {
            0 | 1 => None,
            2 => Some(TriangleSubdivision::CatmullClark),
            _ => Some(TriangleSubdivision::Smooth),
        };
        let through = match rules >> 6 {
            0 => None,
            k => Some(FORMATS[k as usize - 1]),
        };
        let levels = b.u8();
        let refine_levels = levels as usize % 3;
        let method = Method::ALL[(levels as usize >> 2) % 6];
        let tessellate_levels = 1 + u32::from(levels >> 7);
        let ring_density = match b.u8() % 16 {
            0 => 0,
            1 => 2,
            2 => 17,
            _ => 1,
        };
        let count = b.below(5);
        let mut points: Vec<(usize, f64, f64)> = (0..count)
            .map(|_| {
                let face = b.below(MAX_CAGE_FACES + 2);
                (face, parameter(b.u8()), parameter(b.u8()))
            })
            .collect();
        let mut cage = Cage::decode(&mut b);
        while !b.exhausted() && cage.faces.len() <= MAX_CAGE_FACES {
            cage.edit(&mut b);
        }
        // The centre of each of the first faces, so that every case evaluates something.
        let nf = cage.faces.len();
        points.extend((0..nf.min(2)).map(|f| (f, 0.5, 0.5)));
        let mut mesh = cage.into_mesh();
        // The scheme byte's high bits (unused by the scheme choice) give texture
        // coordinates: islands of faces, placed from the positions (NaN included).
        if scheme_byte & 16 != 0 {
            with_islands(&mut mesh, 1 + u32::from(scheme_byte >> 5) % 3);
        }
        PipelineCase {
            mesh,
            scheme,
            lambda,
            boundary,
            crease_method,
            triangles,
            through,
            refine_levels,
            method,
            tessellate_levels,
            ring_density,
            points,
            fvar: FvarInterpolation::ALL[usize::from(scheme_byte >> 5) % 6],
        }
    }
}

/// Texture coordinates keyed by (vertex, island), the island of face f being f mod
/// `islands`: seams between islands, values from the positions.
fn with_islands(mesh: &mut PolyMesh, islands: u32) {
    let mut keys = std::collections::HashMap::new();
    let (mut values, mut indices) = (Vec::new(), Vec::new());
    let faces: Vec<Vec<u32>> = mesh.faces().map(<[u32]>::to_vec).collect();
    for (f, face) in faces.iter().enumerate() {
        let island = f as u32 % islands;
        for &v in face {
            let next = keys.len() as u32;
            indices.push(*keys.entry((v, island)).or_insert_with(|| {
                let p = mesh.positions.get(3 * v as usize..3 * v as usize + 3);
                let (x, y) = p.map_or((0.0, 0.0), |p| (p[0], p[1]));
                values.extend([x + 3.0 * f64::from(island), y]);
                next
            }));
        }
    }
    mesh.uvs = Some(FaceVarying { values, indices });
}

/// A cage being decoded: positions, faces and tags, edited in place.
struct Cage {
    positions: Vec<[f64; 3]>,
    faces: Vec<Vec<u32>>,
    tags: SubdivisionTags,
}

impl Cage {
    fn from_mesh(mesh: PolyMesh) -> Cage {
        let positions = mesh.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]);
        Cage {
            positions: positions.collect(),
            faces: mesh.faces().map(<[u32]>::to_vec).collect(),
            tags: mesh.tags,
        }
    }

    /// A small library shape, or faces straight from the bytes.
    fn decode(b: &mut Bytes) -> Cage {
        use limitsurf::shapes;
        let shape = b.u8();
        let k = b.u8() as usize;
        let mesh = match shape % 16 {
            0 => shapes::cube(),
            1 => shapes::tetrahedron(),
            2 => shapes::octahedron(),
            3 => shapes::fan(3 + k % 6, 1),
            4 => shapes::pole(3 + k % 4, 1),
            5 => shapes::boundary_fan(1 + k % 4, 1),
            6 => shapes::grid(1 + k % 3, 1 + (k / 3) % 3),
            7 => shapes::prism(3 + k % 4),
            8 => shapes::pyramid(3 + k % 5),
            9 => shapes::torus(3, 3),
            10 => shapes::creased_cube(),
            11 => shapes::folded_grid(),
            _ => return Cage::faces_from(b, k),
        };
        Cage::from_mesh(mesh)
    }

    /// Up to 12 vertices and 6 faces of 0–5 corners, indices possibly out of range.
    fn faces_from(b: &mut Bytes, k: usize) -> Cage {
        let nv = 3 + k % 10;
        let positions = (0..nv)
            .map(|_| [coordinate(b.u8()), coordinate(b.u8()), coordinate(b.u8())])
            .collect();
        let nf = 1 + (k / 10) % 6;
        let faces = (0..nf)
            .map(|_| {
                let s = b.u8();
                let size = if s >= 250 { s - 250 } else { 3 + s % 3 };
                (0..size).map(|_| Cage::index(b.u8(), nv)).collect()
            })
            .collect();
        Cage {
            positions,
            faces,
            tags: SubdivisionTags::default(),
        }
    }

    /// A vertex index from a byte: mostly in range, a few just past the end.
    fn index(byte: u8, nv: usize) -> u32 {
        if byte >= 250 {
            (nv + usize::from(byte - 250)) as u32
        } else {
            (byte as usize % nv.max(1)) as u32
        }
    }

    fn vertex(&self, b: &mut Bytes) -> u32 {
        Cage::index(b.u8(), self.positions.len())
    }

    /// One edit: move, delete, flip or rewire faces and vertices, or tag them.
    fn edit(&mut self, b: &mut Bytes) {
        let op = b.u8() % 12;
        let nf = self.faces.len();
        let f = b.below(nf.max(1));
        match op {
            0 => {
                let v = b.below(self.positions.len());
                if let Some(p) = self.positions.get_mut(v) {
                    *p = [coordinate(b.u8()), coordinate(b.u8()), coordinate(b.u8())];
                }
            }
            1 if nf > 0 => {
                self.faces.remove(f);
            }
            2 if nf > 0 => self.faces[f].reverse(),
            3 if nf > 0 => {
                let corner = b.below(self.faces[f].len());
                let v = self.vertex(b);
                if let Some(c) = self.faces[f].get_mut(corner) {
                    *c = v;
                }
            }
            4 => {
                let (from, to) = (self.vertex(b), self.vertex(b));
                for i in self.faces.iter_mut().flatten() {
                    if *i == from {
                        *i = to;
                    }
                }
            }
            5 if nf > 0 => {
                let mut copy = self.faces[f].clone();
                if b.u8() & 1 == 1 {
                    copy.reverse();
                }
                self.faces.push(copy);
            }
            6 => {
                let s = sharpness(b.u8());
                let corner = b.u8() as usize;
                let vertices = match self.faces.get(f) {
                    Some(face) if !face.is_empty() && corner & 0x80 == 0 => {
                        let i = corner % face.len();
                        [face[i], face[(i + 1) % face.len()]]
                    }
                    _ => [self.vertex(b), self.vertex(b)],
                };
                self.tags.creases.push(Crease {
                    vertices,
                    sharpness: s,
                });
            }
            7 => {
                let vertex = self.vertex(b);
                let sharpness = sharpness(b.u8());
                self.tags.corners.push(Corner { vertex, sharpness });
            }
            8 => self.tags.holes.push(b.below(nf + 1) as u32),
            9 if self.positions.len() < MAX_VERTICES => {
                let p = [coordinate(b.u8()), coordinate(b.u8()), coordinate(b.u8())];
                self.positions.push(p);
            }
            10 => {
                let r = b.u8();
                let rules = &mut self.tags.rules;
                rules.boundary = [
                    None,
                    Some(BoundaryInterpolation::None),
                    Some(BoundaryInterpolation::EdgeOnly),
                    Some(BoundaryInterpolation::EdgeAndCorner),
                ][usize::from(r & 3)];
                rules.crease_method = [None, Some(CreaseMethod::Chaikin)][usize::from(r >> 2 & 1)];
                rules.triangles =
                    [None, Some(TriangleSubdivision::Smooth)][usize::from(r >> 3 & 1)];
            }
            11 => {
                let size = 3 + b.below(3);
                let face = (0..size).map(|_| self.vertex(b)).collect();
                self.faces.push(face);
            }
            _ => {}
        }
    }

    fn into_mesh(self) -> PolyMesh {
        let mut mesh = PolyMesh::from_faces(&self.positions, &self.faces);
        mesh.tags = self.tags;
        mesh
    }
}

/// The shipped 1-ring scheme file (bounded, λ = 0.8 at valences 3 and 5–8), loaded once.
fn file_scheme() -> &'static CustomScheme {
    static SCHEME: OnceLock<CustomScheme> = OnceLock::new();
    SCHEME.get_or_init(|| {
        let text = include_str!("../../../schemes/bounded-0.8.toml");
        limitsurf::analysis::scheme_from_text(text, limitsurf::analysis::FileFormat::Toml, "x")
            .map(|(s, _)| s)
            .unwrap_or_else(|e| panic!("the shipped scheme file does not load: {e}"))
    })
}

/// Depth below which every field of a sample of a moderate cage must be finite. Deeper
/// (within 2⁻⁶⁴ of an extraordinary vertex in parameter) the derivatives may truly
/// exceed f64 where λ > ½: they grow like r^(log₂(1/λ) − 1) and r^(log₂(1/λ) − 2), and
/// the evaluator lets them overflow to ±inf then (eval/sampling.rs, "overflows only when
/// the derivative itself exceeds f64"); position and normal stay finite.
const FINITE_DERIVATIVES_DEPTH: u32 = 64;

/// The fields of a sample that must be finite for a moderate cage.
fn sample_is_finite(s: &LimitSample) -> bool {
    let finite = |v: &[[f64; 3]]| v.iter().flatten().all(|x| x.is_finite());
    finite(&[s.position, s.normal])
        && (s.depth > FINITE_DERIVATIVES_DEPTH || finite(&[s.du, s.dv, s.duu, s.duv, s.dvv]))
}

/// Decode `data` into a cage and parameters ([`PipelineCase::decode`]) and run it
/// through the library the way the CLI's `refine`, `eval` and `tessellate` do. Checks:
/// a written cage reads back the same; refinement has the planned counts; and for a
/// cage with moderate coordinates, refined and limit positions, evaluated samples and
/// tessellations are finite; a tessellation's indices are in range.
pub fn pipeline(data: &[u8]) {
    let case = PipelineCase::decode(data);
    run(&case);
}

fn run(case: &PipelineCase) {
    let mut mesh = case.mesh.clone();
    if let Some(format) = case.through {
        // A valid cage must read back; an invalid one may be refused.
        let valid = limitsurf::mesh::manifold_topology(&mesh).is_ok();
        if let Some(back) = write_and_read(&mesh, format, valid) {
            if let Some(why) = difference(&mesh, &back, format) {
                panic!("{format:?} round trip changed the cage: {why}");
            }
            mesh = back;
        }
    }
    let bounded;
    let scheme: &dyn Scheme = match case.scheme {
        0 => &CatmullClark,
        1 => {
            bounded = Bounded::tuned();
            &bounded
        }
        2 => match Bounded::new(case.lambda) {
            Ok(s) => {
                bounded = s;
                &bounded
            }
            Err(_) => return,
        },
        _ => file_scheme(),
    };
    let moderate = moderate(&mesh.positions);
    let mut rules = RefineOptions::default()
        .with_file_rules(&mesh.tags.rules)
        .with_max_faces(MAX_FACES);
    if let Some(b) = case.boundary {
        rules = rules.with_boundary(b);
    }
    if let Some(m) = case.crease_method {
        rules = rules.with_crease_method(m);
    }
    if let Some(t) = case.triangles {
        rules = rules.with_triangles(t);
    }
    rules = rules.with_fvar(case.fvar);
    if mesh.uvs.is_some() {
        // Texture coordinates refine with the cage (or are refused with it).
        if let Ok(out) =
            limitsurf::limit::refine_cage(&mesh, scheme, case.refine_levels, &rules, true)
        {
            let uvs = out
                .uvs
                .as_ref()
                .expect("a refined textured cage keeps its texture coordinates");
            assert_eq!(
                uvs.indices.len(),
                out.face_vertices.len(),
                "one value per refined corner"
            );
            assert!(
                !moderate || uvs.values.iter().all(|x| x.is_finite()),
                "non-finite texture coordinate from a moderate cage"
            );
        }
    }

    // Validate (with the commands' manifold fallback) and refine.
    if let Ok((copy, topology)) = limitsurf::mesh::manifold_topology(&mesh) {
        let base = copy.as_ref().unwrap_or(&mesh);
        assert_eq!(
            topology.face_count(),
            mesh.face_count(),
            "manifold copy keeps the faces"
        );
        let levels = case.refine_levels;
        if let Ok(plan) = RefinementPlan::new(&topology, scheme, levels, &rules) {
            if let Ok(refined) = plan.refine(&base.positions) {
                let last = plan.topology(levels);
                // Holes are left out of the refined mesh (`RefinementPlan::refine`).
                let holes = plan
                    .holes(levels)
                    .map_or(0, |h| h.iter().filter(|&&x| x).count());
                assert_eq!(
                    refined.face_count() + holes,
                    last.face_count(),
                    "refined faces"
                );
                assert_eq!(
                    refined.vertex_count(),
                    last.vertex_count(),
                    "refined vertices"
                );
                if moderate {
                    assert!(
                        refined.positions.iter().all(|x| x.is_finite()),
                        "non-finite refined position from a moderate cage"
                    );
                }
                if let Ok(limit) = limitsurf::limit::limit_points(&refined, scheme, &rules) {
                    if moderate {
                        assert!(
                            limit.positions.iter().all(|x| x.is_finite()),
                            "non-finite limit position from a moderate cage"
                        );
                    }
                }
            }
        }
    }

    // Evaluate.
    let options = EvalOptions::default()
        .with_rules(&rules)
        .with_max_faces(MAX_FACES);
    if let Ok(surface) = Evaluator::new(&mesh, scheme, &options) {
        for &(face, u, v) in &case.points {
            if let Ok(s) = surface.evaluate(face, u, v) {
                assert!(
                    !moderate || sample_is_finite(&s),
                    "non-finite sample at ({face}, {u}, {v}) of a moderate cage: {s:?}"
                );
            }
        }
    }

    // Polygonize.
    let options = TessellateOptions::default()
        .with_levels(case.tessellate_levels)
        .with_rules(&rules)
        .with_ring_density(case.ring_density);
    if let Ok(t) = tessellate(&mesh, scheme, case.method, &options) {
        assert_tessellation(&t, mesh.face_count(), moderate);
    }
}
