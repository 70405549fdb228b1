//! Sharp features against OpenSubdiv 3.5: semi-sharp and infinitely sharp creases,
//! corners, darts, creases through and meeting at EVs, holes, both crease methods, the
//! smooth-triangle rule, every boundary rule, folds and faces back to back. For each case, levels 1–4: the refined
//! positions equal OpenSubdiv's to 1e-12 relative (matched by position, since the two
//! libraries number vertices differently) and the faces that have a surface are the
//! same faces. Test meshes are our own (`limitsurf::shapes`).
//!
//! Not compared here, because limitsurf does not serve tagged meshes there yet: limit
//! positions, exact evaluation and polygonizations (they refuse tags with an error).

mod common;

use common::oracle::{
    match_points, max_rel_diff, oracle_refine_tagged, require_oracle, same_faces, OracleLevel,
    OracleOptions, OracleTags,
};
use limitsurf::mesh::{
    BoundaryInterpolation, Corner, Crease, CreaseMethod, PolyMesh, SubdivisionTags, Topology,
    TriangleSubdivision,
};
use limitsurf::refine::{RefineOptions, RefinementPlan};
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

/// Refine `case` with both libraries and return the worst relative position difference.
fn compare(case: &Case) -> f64 {
    let mesh = &case.mesh;
    let topology = Topology::new(mesh).unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let plan = RefinementPlan::new(&topology, &CatmullClark, LEVELS, &case.options).unwrap();
    let ours = plan.refine_all(&mesh.positions).unwrap();
    let theirs = oracle_levels(case.name, mesh, &case.options);
    let mut worst = 0.0f64;
    for level in 1..=LEVELS {
        let what = format!("{} level {level}", case.name);
        let osd = &theirs[level - 1];
        let our_pos = points(&ours[level]);
        let map =
            match_points(&our_pos, &osd.positions, TOL).unwrap_or_else(|e| panic!("{what}: {e}"));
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
    worst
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
        let worst = compare(&case);
        println!("{:<60} worst relative difference {worst:.1e}", case.name);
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
        let mut worst = 0.0f64;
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
        }
        println!("{name:<60} worst relative difference {worst:.1e}");
    }
}
