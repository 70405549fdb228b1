//! Sharp features against OpenSubdiv 3.5: semi-sharp and infinitely sharp creases,
//! corners, darts, creases through and meeting at EVs, holes, both crease methods, the
//! smooth-triangle rule, every boundary rule, folds and faces back to back. For each case, levels 1–4: the refined
//! positions equal OpenSubdiv's to 1e-12 relative (matched by position, since the two
//! libraries number vertices differently) and the faces that have a surface are the
//! same faces. Test meshes are our own (`limitsurf::shapes`).
//!
//! The limit positions of every level are compared with OpenSubdiv's `Limit` wherever
//! that is exact (not at darts, interior valence-2 vertices or where semi-sharp
//! sharpness is left; a vertex with sharpness left is compared through its descendant
//! at the level where the sharpness has run out), to 1e-12 relative, and the normals
//! to 1e-10 rad except at creases and wide boundaries, where OpenSubdiv's cross tangent
//! is an approximation (reported). Not compared here, because limitsurf does not serve
//! tagged meshes there yet: exact evaluation and polygonizations (they refuse tags with
//! an error).

mod common;

use common::oracle::{
    match_points, max_rel_diff, oracle_eval_tagged, oracle_refine_tagged, require_oracle,
    same_faces, OracleLevel, OracleOptions, OracleTags,
};
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::{
    BoundaryInterpolation, Corner, Crease, CreaseMethod, PolyMesh, SubdivisionTags, Topology,
    TriangleSubdivision,
};
use limitsurf::refine::{ChildLayout, RefineOptions, RefinementPlan, SharpRule};
use limitsurf::scheme::CatmullClark;
use limitsurf::shapes;

const TOL: f64 = 1e-12;
const LEVELS: usize = 4;

/// One case: a cage, its tags and the options, as both libraries take them.
struct Case {
    name: &'static str,
    mesh: PolyMesh,
    options: RefineOptions,
}

fn points(flat: &[f64]) -> Vec<[f64; 3]> {
    flat.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect()
}

fn oracle_tags(tags: &SubdivisionTags) -> OracleTags {
    OracleTags {
        creases: tags
            .creases
            .iter()
            .map(|c| (c.vertices[0], c.vertices[1], c.sharpness))
            .collect(),
        corners: tags
            .corners
            .iter()
            .map(|c| (c.vertex, c.sharpness))
            .collect(),
        holes: tags.holes.clone(),
        ..Default::default()
    }
}

fn oracle_options(options: &RefineOptions) -> OracleOptions {
    OracleOptions {
        boundary: Some(options.boundary.name()),
        crease_method: Some(options.crease_method.name()),
        triangles: Some(match options.triangles {
            TriangleSubdivision::CatmullClark => "catmark",
            TriangleSubdivision::Smooth => "smooth",
        }),
    }
}

/// OpenSubdiv's levels 1 to [`LEVELS`] of `mesh` (its tags included) under `options`.
fn oracle_levels(name: &str, mesh: &PolyMesh, options: &RefineOptions) -> Vec<OracleLevel> {
    let faces: Vec<Vec<u32>> = mesh.faces().map(|f| f.to_vec()).collect();
    oracle_refine_tagged(
        &points(&mesh.positions),
        &faces,
        &oracle_tags(&mesh.tags),
        LEVELS as u32,
        &oracle_options(options),
    )
    .unwrap_or_else(|e| panic!("{name}: oracle failed: {e}"))
}

/// What the limit comparison of one case found.
#[derive(Debug, Default)]
struct LimitReport {
    /// Worst relative difference of limit positions where OpenSubdiv is exact.
    worst: f64,
    /// Worst normal angle (radians) where both are exact and agree by construction.
    worst_normal: f64,
    /// Worst normal angle at crease vertices (OpenSubdiv's cross tangent is Biermann
    /// et al.'s, ours the exact one: reported, not required).
    crease_normal: f64,
    /// Vertices compared directly, through a descendant, skipped as darts, skipped with
    /// sharpness still left at the last level.
    direct: usize,
    descendant: usize,
    darts: usize,
    undecided: usize,
}

/// Limit positions and normals of every level against OpenSubdiv's `Limit`, which is
/// exact only where no semi-sharp sharpness is left at the vertex, away from darts and
/// interior valence-2 vertices. A vertex with sharpness left is compared through its
/// vertex child at the first level where its sharpness has run out (the same limit
/// point), when that level is within the ones refined.
fn compare_limits(
    case: &Case,
    plan: &RefinementPlan,
    ours: &[Vec<f64>],
    theirs: &[OracleLevel],
    maps: &[Vec<usize>],
) -> LimitReport {
    let mut report = LimitReport::default();
    for (level, positions) in ours.iter().enumerate().skip(1) {
        let what = format!("{} level {level}", case.name);
        let frame = LimitPlan::for_level(plan, level, &CatmullClark, &case.options)
            .unwrap_or_else(|e| panic!("{what}: limit plan: {e}"))
            .apply(positions)
            .unwrap();
        let limit = points(&frame.positions);
        let normals = points(&frame.normals);
        let rule =
            |l: usize, v: usize| plan.vertex_rule(l, v).unwrap_or((SharpRule::Smooth, false));
        // Points that share a position (the two sheets of faces back to back) match
        // either of OpenSubdiv's copies: their normals cannot be paired.
        let key = |p: [f64; 3]| p.map(|x| (x * 1e9).round() as i64);
        let refined = points(positions);
        let mut count: std::collections::HashMap<[i64; 3], usize> = Default::default();
        for &p in &refined {
            *count.entry(key(p)).or_default() += 1;
        }
        let shared = |v: usize| count[&key(refined[v])] > 1;
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for v in 0..limit.len() {
            let (mut l, mut w) = (level, v);
            while rule(l, w).1 && l < LEVELS {
                w = ChildLayout::of(plan.topology(l)).vertex_point(w) as usize;
                l += 1;
            }
            let (r, semi) = rule(l, w);
            let t = plan.topology(l);
            if semi {
                report.undecided += 1;
                continue;
            }
            if r == SharpRule::Dart {
                report.darts += 1;
                continue;
            }
            if !t.is_boundary_vertex(w) && t.ring(w).valence() == 2 {
                continue;
            }
            let osd = &theirs[l - 1];
            let j = maps[l - 1][w];
            a.push(limit[v]);
            b.push(osd.limit[j]);
            if l > level {
                report.descendant += 1;
                continue;
            }
            report.direct += 1;
            if shared(v) {
                continue;
            }
            let their_normal = cross(osd.tan1[j], osd.tan2[j]);
            let scale = norm(osd.tan1[j]).max(norm(osd.tan2[j]));
            if norm(their_normal) <= 1e-8 * scale * scale {
                // OpenSubdiv's tangents are parallel or vanish (the folded sheets of
                // faces back to back): it has no normal to compare.
                continue;
            }
            let angle = angle(normals[v], their_normal);
            let wide_boundary = t.is_boundary_vertex(w) && t.ring(w).face_count() > 2;
            if r == SharpRule::Crease || wide_boundary {
                report.crease_normal = report.crease_normal.max(angle);
            } else {
                assert!(
                    angle < 1e-10,
                    "{what}: vertex {v} normal differs by {angle:e} rad: ours {:?}, theirs {:?} {:?}",
                    normals[v],
                    osd.tan1[j],
                    osd.tan2[j]
                );
                report.worst_normal = report.worst_normal.max(angle);
            }
        }
        let identity: Vec<usize> = (0..a.len()).collect();
        let d = max_rel_diff(&a, &b, &identity);
        assert!(d <= TOL, "{what}: limit positions differ by {d:e}");
        report.worst = report.worst.max(d);
    }
    report
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The angle between two directions (0 when either is zero, where neither library
/// has a normal).
fn angle(a: [f64; 3], b: [f64; 3]) -> f64 {
    let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let c = cross(a, b);
    let s = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    if s == 0.0 && dot == 0.0 {
        return 0.0;
    }
    s.atan2(dot)
}

/// Refine `case` with both libraries and return the worst relative position difference
/// and the limit comparison.
fn compare(case: &Case) -> (f64, LimitReport) {
    let mesh = &case.mesh;
    let topology = Topology::new(mesh).unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let plan = RefinementPlan::new(&topology, &CatmullClark, LEVELS, &case.options).unwrap();
    let ours = plan.refine_all(&mesh.positions).unwrap();
    let theirs = oracle_levels(case.name, mesh, &case.options);
    let mut worst = 0.0f64;
    let mut maps = Vec::new();
    for level in 1..=LEVELS {
        let what = format!("{} level {level}", case.name);
        let osd = &theirs[level - 1];
        let our_pos = points(&ours[level]);
        let map =
            match_points(&our_pos, &osd.positions, TOL).unwrap_or_else(|e| panic!("{what}: {e}"));
        maps.push(map.clone());
        let d = max_rel_diff(&our_pos, &osd.positions, &map);
        assert!(d <= TOL, "{what}: positions differ by {d:e}");
        worst = worst.max(d);
        let t = plan.topology(level);
        let holes = plan.holes(level);
        let our_faces: Vec<Vec<u32>> = (0..t.face_count())
            .filter(|&f| !holes.is_some_and(|h| h[f]))
            .map(|f| t.face(f).to_vec())
            .collect();
        let their_faces: Vec<Vec<u32>> = osd
            .faces
            .iter()
            .zip(&osd.hole)
            .filter(|(_, &h)| !h)
            .map(|(f, _)| f.clone())
            .collect();
        assert_same_faces(
            &what,
            (&our_faces, &our_pos),
            (&their_faces, &osd.positions),
            &map,
        );
    }
    let limits = compare_limits(case, &plan, &ours, &theirs, &maps);
    (worst, limits)
}

/// A regular `n`-gon and its reverse: a closed cage of two faces back to back.
fn back_to_back(n: usize) -> PolyMesh {
    let p: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            [a.cos(), a.sin(), 0.1 * (3.0 * a).sin()]
        })
        .collect();
    let face: Vec<u32> = (0..n as u32).collect();
    let back: Vec<u32> = face.iter().rev().copied().collect();
    PolyMesh::from_faces(&p, &[face, back])
}

/// The same faces, matched through `map`; where coincident points make that matching
/// ambiguous (faces back to back, degenerate edges), by their corners' positions.
fn assert_same_faces(
    what: &str,
    (our_faces, our_pos): (&[Vec<u32>], &[[f64; 3]]),
    (their_faces, their_pos): (&[Vec<u32>], &[[f64; 3]]),
    map: &[usize],
) {
    if let Err(e) = same_faces(our_faces, their_faces, map) {
        let ours = faces_by_position(our_faces, our_pos);
        let theirs = faces_by_position(their_faces, their_pos);
        if let Some(i) = (0..ours.len().max(theirs.len())).find(|&i| ours.get(i) != theirs.get(i)) {
            panic!(
                "{what}: {e}; by position, face {i} differs: {:?} vs {:?}",
                ours.get(i),
                theirs.get(i)
            );
        }
    }
}

/// Each face as its corners' positions (to 1e-8, far above the 1e-12 agreement and far
/// below the distance of distinct points here), in its smallest rotation, sorted.
fn faces_by_position(faces: &[Vec<u32>], positions: &[[f64; 3]]) -> Vec<Vec<[i64; 3]>> {
    let mut out: Vec<Vec<[i64; 3]>> = faces
        .iter()
        .map(|f| {
            let corners: Vec<[i64; 3]> = f
                .iter()
                // The offset keeps the rounding boundaries off the dyadic values
                // refinement produces.
                .map(|&v| positions[v as usize].map(|x| (x * 1e8 + 0.271_828).round() as i64))
                .collect();
            // The smallest rotation (corners may repeat a position).
            (0..corners.len())
                .map(|k| {
                    let mut r = corners.clone();
                    r.rotate_left(k);
                    r
                })
                .min()
                .unwrap_or_default()
        })
        .collect();
    out.sort();
    out
}

fn with(mesh: PolyMesh, tags: SubdivisionTags) -> PolyMesh {
    PolyMesh { tags, ..mesh }
}

fn crease(a: u32, b: u32, sharpness: f32) -> Crease {
    Crease {
        vertices: [a, b],
        sharpness,
    }
}

/// The edges of face `f` of `mesh` as creases of the given sharpnesses (cycled).
fn face_loop(mesh: &PolyMesh, f: usize, sharpness: &[f32]) -> Vec<Crease> {
    let face: Vec<u32> = mesh.faces().nth(f).unwrap().to_vec();
    (0..face.len())
        .map(|i| {
            crease(
                face[i],
                face[(i + 1) % face.len()],
                sharpness[i % sharpness.len()],
            )
        })
        .collect()
}

/// Spokes of `shapes::fan(n, m)`'s EV (vertex 0) to the given ring-1 neighbours.
fn spokes(mesh: &PolyMesh, to: &[usize], sharpness: f32) -> Vec<Crease> {
    let topology = Topology::new(mesh).unwrap();
    let ring = topology.ring(0);
    to.iter()
        .map(|&i| crease(0, topology.other_end(ring.edges[i] as usize, 0), sharpness))
        .collect()
}

fn cases() -> Vec<Case> {
    let d = RefineOptions::default;
    let cube = shapes::cube;
    let fan5 = shapes::fan(5, 3);
    let grid = shapes::grid(4, 4);
    let tags = |creases: Vec<Crease>| SubdivisionTags {
        creases,
        ..Default::default()
    };
    let mut out = vec![
        Case {
            name: "cube, infinitely sharp loop",
            mesh: with(cube(), tags(face_loop(&cube(), 0, &[10.0]))),
            options: d(),
        },
        Case {
            name: "cube, semi-sharp 0.5 1 1.5 2.7 and 10",
            mesh: with(cube(), {
                let mut c = face_loop(&cube(), 0, &[0.5, 1.0, 1.5, 2.7]);
                c.extend(face_loop(&cube(), 1, &[10.0, 2.7, 1.4, 0.3]));
                tags(c)
            }),
            options: d(),
        },
        Case {
            name: "cube, corners 1.4, 3 and 10",
            mesh: with(
                cube(),
                SubdivisionTags {
                    corners: vec![
                        Corner {
                            vertex: 0,
                            sharpness: 1.4,
                        },
                        Corner {
                            vertex: 5,
                            sharpness: 3.0,
                        },
                        Corner {
                            vertex: 7,
                            sharpness: 10.0,
                        },
                    ],
                    ..Default::default()
                },
            ),
            options: d(),
        },
        Case {
            name: "grid, darts (a semi-sharp chain ending inside)",
            mesh: with(
                grid.clone(),
                tags(vec![crease(6, 7, 2.5), crease(7, 8, 2.5)]),
            ),
            options: d(),
        },
        Case {
            name: "valence-5 fan, crease through the EV",
            mesh: with(fan5.clone(), tags(spokes(&fan5, &[0, 2], 10.0))),
            options: d(),
        },
        Case {
            name: "valence-5 fan, three semi-sharp creases meeting at the EV",
            mesh: with(fan5.clone(), tags(spokes(&fan5, &[0, 2, 3], 1.7))),
            options: d(),
        },
        Case {
            name: "valence-5 fan, holes next to the EV",
            mesh: with(
                fan5.clone(),
                SubdivisionTags {
                    holes: vec![0, 7],
                    ..Default::default()
                },
            ),
            options: d(),
        },
        Case {
            name: "cube, Chaikin with varying sharpness",
            mesh: with(cube(), {
                let mut c = face_loop(&cube(), 0, &[1.0, 2.0, 3.0, 2.0]);
                c.extend(face_loop(&cube(), 2, &[0.6, 4.0, 1.3, 2.2]));
                tags(c)
            }),
            options: d().with_crease_method(CreaseMethod::Chaikin),
        },
        Case {
            name: "valence-5 fan, Chaikin at the EV",
            mesh: with(fan5.clone(), tags(spokes(&fan5, &[0, 1, 3], 2.3))),
            options: d().with_crease_method(CreaseMethod::Chaikin),
        },
        Case {
            name: "folded cube (an interior valence-2 vertex), a sharp edge at the fold",
            mesh: with(shapes::folded_cube(), tags(vec![crease(4, 8, 2.0)])),
            options: d(),
        },
        Case {
            name: "two quads back to back",
            mesh: back_to_back(4),
            options: d(),
        },
        Case {
            name: "two hexagons back to back, a semi-sharp edge",
            mesh: with(back_to_back(6), tags(vec![crease(0, 1, 1.5)])),
            options: d(),
        },
        Case {
            name: "pyramid, smooth triangles",
            mesh: shapes::pyramid(5),
            options: d().with_triangles(TriangleSubdivision::Smooth),
        },
        Case {
            name: "tetrahedron, smooth triangles and a semi-sharp edge",
            mesh: with(shapes::tetrahedron(), tags(vec![crease(0, 1, 1.5)])),
            options: d().with_triangles(TriangleSubdivision::Smooth),
        },
    ];
    for boundary in [
        BoundaryInterpolation::None,
        BoundaryInterpolation::EdgeOnly,
        BoundaryInterpolation::EdgeAndCorner,
    ] {
        out.push(Case {
            name: match boundary {
                BoundaryInterpolation::None => "grid, boundary none",
                BoundaryInterpolation::EdgeOnly => "grid, boundary edge-only",
                BoundaryInterpolation::EdgeAndCorner => "grid, boundary edge-and-corner",
            },
            mesh: with(grid.clone(), tags(vec![crease(5, 6, 1.5)])),
            options: d().with_boundary(boundary),
        });
    }
    // Under `none`, a boundary vertex keeps its faces when its rim edges are tagged
    // infinitely sharp: tag the bottom row of the grid's rim.
    out.push(Case {
        name: "grid, boundary none with a sharp rim edge row",
        mesh: with(
            grid.clone(),
            tags((0..4).map(|i| crease(i, i + 1, 10.0)).collect()),
        ),
        options: d().with_boundary(BoundaryInterpolation::None),
    });
    out
}

#[test]
fn sharp_features_refine_as_in_opensubdiv() {
    if require_oracle().is_none() {
        return;
    }
    for case in cases() {
        let (worst, l) = compare(&case);
        println!(
            "{:<60} refined {worst:.1e}  limit {:.1e} ({} direct, {} through a descendant; \
             skipped: {} darts, {} with sharpness left at level {LEVELS})  normals {:.1e} rad, \
             at creases {:.1e} rad",
            case.name,
            l.worst,
            l.direct,
            l.descendant,
            l.darts,
            l.undecided,
            l.worst_normal,
            l.crease_normal
        );
    }
}

/// Pages of quads around the axis from (0,0,0) to (1,0,0): `pages` quads sharing that
/// edge (a fin for 3, a book beyond), each `rows` quads deep, optionally the axis split
/// in two edges (a non-manifold crease through its middle vertex).
fn book(pages: usize, split_axis: bool) -> PolyMesh {
    let axis: Vec<[f64; 3]> = if split_axis {
        vec![[0.0, 0.0, 0.0], [0.5, 0.0, 0.02], [1.0, 0.0, 0.0]]
    } else {
        vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    };
    let mut p = axis.clone();
    let mut faces = Vec::new();
    for k in 0..pages {
        let a = 2.0 * std::f64::consts::PI * k as f64 / pages as f64 + 0.1;
        let base = p.len() as u32;
        for (i, q) in axis.iter().enumerate() {
            p.push([q[0] + 0.1 * i as f64, a.cos(), a.sin()]);
        }
        for i in 0..axis.len() - 1 {
            let (i0, i1) = (i as u32, i as u32 + 1);
            faces.push(vec![i0, i1, base + i1, base + i0]);
        }
    }
    PolyMesh::from_faces(&p, &faces)
}

/// A cap of `n` quads (r_i, r_{i+1}, p, p) around a pole p, each repeating the pole, and
/// a ring of ordinary quads outside it.
fn degenerate_pole(n: usize) -> PolyMesh {
    let mut p = vec![[0.0, 0.0, 1.0]];
    for r in 1..=2 {
        for i in 0..n {
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            let rad = 0.5 * r as f64;
            p.push([rad * a.cos(), rad * a.sin(), 1.0 - 0.3 * r as f64]);
        }
    }
    let ring = |r: usize, i: usize| (1 + (r - 1) * n + i % n) as u32;
    let mut faces = Vec::new();
    for i in 0..n {
        faces.push(vec![ring(1, i), ring(1, i + 1), 0, 0]);
        faces.push(vec![ring(2, i), ring(2, i + 1), ring(1, i + 1), ring(1, i)]);
    }
    PolyMesh::from_faces(&p, &faces)
}

/// Two cubes touching at one vertex (a bowtie inside a closed cage).
fn two_cubes() -> PolyMesh {
    let a = shapes::cube();
    let mut positions: Vec<[f64; 3]> = a
        .positions
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut faces: Vec<Vec<u32>> = a.faces().map(|f| f.to_vec()).collect();
    // The second cube shares the first's vertex 7 at (1, 1, 1), its own vertex 0.
    let offset = positions.len() as u32 - 1;
    for p in &a
        .positions
        .chunks_exact(3)
        .skip(1)
        .map(|p| [p[0] + 2.0, p[1] + 2.0, p[2] + 2.0])
        .collect::<Vec<_>>()
    {
        positions.push(*p);
    }
    for f in a.faces() {
        faces.push(
            f.iter()
                .map(|&v| if v == 0 { 7 } else { v + offset })
                .collect(),
        );
    }
    PolyMesh::from_faces(&positions, &faces)
}

#[test]
fn non_manifold_cages_refine_as_in_opensubdiv() {
    use limitsurf::refine::GluedPlan;
    if require_oracle().is_none() {
        return;
    }
    let quad_pair = |p: &[[f64; 3]]| PolyMesh::from_faces(p, &[vec![0, 1, 2, 3], vec![0, 4, 5, 6]]);
    let bowtie_points = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.1],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.2],
        [-1.0, 0.0, 0.1],
        [-1.0, -1.0, 0.0],
        [0.0, -1.0, -0.1],
    ];
    let cases: Vec<(&str, PolyMesh)> = vec![
        ("a fin: three quads on one edge", book(3, false)),
        ("an edge of six faces", book(6, false)),
        (
            "a non-manifold crease: three sheets along a line of two edges",
            book(3, true),
        ),
        (
            "two quads touching at one vertex",
            quad_pair(&bowtie_points),
        ),
        ("two cubes touching at one vertex", two_cubes()),
        ("a pole of degenerate quads (f a b p p)", degenerate_pole(6)),
        (
            "a degenerate quad beside a quad",
            PolyMesh::from_faces(
                &[
                    [0.0, 0.0, 0.0],
                    [1.0, 0.0, 0.1],
                    [1.0, 1.0, 0.0],
                    [0.0, 1.0, -0.1],
                    [2.0, 2.0, 0.5],
                ],
                &[vec![3, 2, 4, 4], vec![0, 1, 2, 3]],
            ),
        ),
        (
            "a fin with a semi-sharp edge and a corner",
            with(
                book(3, true),
                SubdivisionTags {
                    creases: vec![crease(0, 3, 1.5)],
                    corners: vec![Corner {
                        vertex: 4,
                        sharpness: 2.0,
                    }],
                    ..Default::default()
                },
            ),
        ),
    ];
    for (name, mesh) in cases {
        let options = RefineOptions::default();
        let plan = GluedPlan::new(&mesh, &CatmullClark, LEVELS, &options)
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .unwrap_or_else(|| panic!("{name}: the cage is manifold"));
        let ours = plan.refine_all(&mesh.positions).unwrap();
        let theirs = oracle_levels(name, &mesh, &options);
        let (mut worst, mut limit_worst) = (0.0f64, 0.0f64);
        for level in 1..=LEVELS {
            let what = format!("{name} level {level}");
            let osd = &theirs[level - 1];
            let our_pos = points(&ours[level]);
            let map = match_points(&our_pos, &osd.positions, TOL)
                .unwrap_or_else(|e| panic!("{what}: {e}"));
            let d = max_rel_diff(&our_pos, &osd.positions, &map);
            assert!(d <= TOL, "{what}: positions differ by {d:e}");
            worst = worst.max(d);
            assert_same_faces(
                &what,
                (&plan.faces(level), &our_pos),
                (&osd.faces, &osd.positions),
                &map,
            );
            if level == LEVELS {
                // No sharpness is left at level 4 and no vertex is a dart: OpenSubdiv's
                // Limit is exact there.
                let limit = plan
                    .limit(&mesh.positions, &CatmullClark, &options)
                    .unwrap();
                let theirs: Vec<[f64; 3]> = map.iter().map(|&j| osd.limit[j]).collect();
                let identity: Vec<usize> = (0..map.len()).collect();
                let d = max_rel_diff(&points(&limit.positions), &theirs, &identity);
                assert!(d <= TOL, "{what}: limit positions differ by {d:e}");
                limit_worst = d;
            }
        }
        let eval_worst = evaluation_difference(name, &mesh, &RefineOptions::default());
        println!(
            "{name:<60} worst relative difference {worst:.1e}, limit at level {LEVELS} \
             {limit_worst:.1e}, evaluation {eval_worst:.1e}"
        );
    }
}

/// Points of every face with a surface: a grid over each quad (or each sub-face of an
/// n-gon) including its edges, where creases run, but not its corners, where irregular
/// vertices sit.
fn face_points(mesh: &PolyMesh) -> Vec<(usize, f64, f64)> {
    const AT: [f64; 6] = [0.0, 0.125, 0.3, 0.5, 0.77, 1.0];
    let mut out = Vec::new();
    for (f, face) in mesh.faces().enumerate() {
        let n = face.len();
        let tiles: Vec<(f64, f64, f64)> = if n == 4 {
            vec![(0.0, 0.0, 1.0)]
        } else {
            let d = if n < 5 {
                2
            } else if n < 10 {
                3
            } else {
                1 + ((n - 1) as f64).sqrt() as usize
            };
            (0..n)
                .map(|i| ((i % d) as f64, (i / d) as f64, 0.5))
                .collect()
        };
        for (a, b, scale) in tiles {
            for &s in &AT {
                for &t in &AT {
                    let corner = (s == 0.0 || s == 1.0) && (t == 0.0 || t == 1.0);
                    if !corner {
                        out.push((f, a + scale * s, b + scale * t));
                    }
                }
            }
        }
    }
    out
}

/// Exact evaluation of every tagged case against OpenSubdiv's patch table isolated to
/// level 10 (exact on infinitely sharp features with `useInfSharpPatch`, and wherever
/// the isolation has passed the semi-sharp features): positions and first derivatives
/// to 1e-12 relative to the cage, away from the faces' corners; points on holes have no
/// surface in either.
#[test]
fn sharp_features_evaluate_as_opensubdivs_patch_table() {
    if require_oracle().is_none() {
        return;
    }
    let mut all = 0.0f64;
    for case in cases() {
        let worst = evaluation_difference(case.name, &case.mesh, &case.options);
        println!("{:<60} positions and derivatives {worst:.1e}", case.name);
        all = all.max(worst);
    }
    println!("worst: {all:.1e}");
}

/// The worst difference, relative to the cage's size, of positions and first
/// derivatives between our evaluator and OpenSubdiv's patch table at level 10, over
/// [`face_points`]; asserts 1e-12 for positions and 1e-11 for derivatives, and that
/// both libraries agree on which points have no surface.
fn evaluation_difference(name: &str, mesh: &PolyMesh, rules: &RefineOptions) -> f64 {
    use limitsurf::eval::{EvalOptions, Evaluator};
    let queries = face_points(mesh);
    let options = EvalOptions::default().with_rules(rules);
    let eval =
        Evaluator::new(mesh, &CatmullClark, &options).unwrap_or_else(|e| panic!("{name}: {e}"));
    let faces: Vec<Vec<u32>> = mesh.faces().map(|f| f.to_vec()).collect();
    let theirs = oracle_eval_tagged(
        &points(&mesh.positions),
        &faces,
        &oracle_tags(&mesh.tags),
        &queries,
        "patch",
        Some(10),
        &oracle_options(rules),
    )
    .unwrap_or_else(|e| panic!("{name}: oracle: {e}"));
    let scale = size(mesh);
    let (mut p, mut d) = (0.0f64, 0.0f64);
    for (&(f, u, v), theirs) in queries.iter().zip(&theirs) {
        let ours = eval.evaluate(f, u, v);
        let (Some(t), Ok(o)) = (theirs, &ours) else {
            assert!(
                theirs.is_none() && ours.is_err(),
                "{name}: face {f} ({u}, {v}): one has a surface, the other not: {ours:?}"
            );
            continue;
        };
        for k in 0..3 {
            p = p.max((o.position[k] - t[k]).abs() / scale);
            d = d.max((o.du[k] - t[3 + k]).abs() / scale);
            d = d.max((o.dv[k] - t[6 + k]).abs() / scale);
        }
    }
    assert!(
        p < TOL && d < 1e-11,
        "{name}: positions {p:e}, derivatives {d:e}"
    );
    p.max(d)
}

/// The cage's size: the largest extent of its bounding box.
fn size(mesh: &PolyMesh) -> f64 {
    let (lo, hi) = mesh.bounding_box().unwrap();
    (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max)
}

/// At every corner of every face the evaluator's point is the vertex's limit point, as
/// the limit stencils compute it independently (`LimitPlan` on the tagged cage: crease,
/// corner and dart stencils from the vertex's own 1-ring); OpenSubdiv's patch table
/// agrees there too except at darts and where it ends in approximating end caps.
#[test]
fn sharp_features_evaluate_at_vertices_as_the_limit_stencils() {
    use limitsurf::eval::{EvalOptions, Evaluator};
    let mut worst = 0.0f64;
    for case in cases() {
        let mesh = &case.mesh;
        let options = EvalOptions::default().with_rules(&case.options);
        let eval = Evaluator::new(mesh, &CatmullClark, &options)
            .unwrap_or_else(|e| panic!("{}: {e}", case.name));
        let topology = Topology::new(mesh).unwrap();
        let frame = LimitPlan::new(&topology, &CatmullClark, &case.options)
            .unwrap()
            .apply(&mesh.positions)
            .unwrap();
        let limit = points(&frame.positions);
        let scale = size(mesh);
        for (f, face) in mesh.faces().enumerate() {
            let n = face.len();
            for (i, &v) in face.iter().enumerate() {
                let (u, w) = if n == 4 {
                    [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)][i]
                } else {
                    let d = if n < 5 {
                        2
                    } else if n < 10 {
                        3
                    } else {
                        1 + ((n - 1) as f64).sqrt() as usize
                    };
                    ((i % d) as f64, (i / d) as f64)
                };
                let Ok(s) = eval.evaluate(f, u, w) else {
                    continue; // a hole
                };
                let d = (0..3)
                    .map(|k| (s.position[k] - limit[v as usize][k]).abs() / scale)
                    .fold(0.0, f64::max);
                assert!(
                    d < TOL,
                    "{}: face {f} corner {i} (vertex {v}): {d:e}",
                    case.name
                );
                worst = worst.max(d);
            }
        }
    }
    println!("evaluator at face corners against the limit stencils: worst {worst:.1e}");
}
