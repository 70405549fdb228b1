//! Texture coordinates against OpenSubdiv's face-varying channel: refinement
//! (`PrimvarRefiner::InterpolateFaceVarying`), limit points (`LimitFaceVarying`) and
//! limit evaluation (face-varying patches of an adaptive patch table), for every
//! `FvarInterpolation`, on cages of our own with seams, UV corners, darts, EVs on seams,
//! creases and n-gons.

mod common;

use common::oracle::{oracle_fvar_file, require_oracle, scratch_file, OracleOptions};
use limitsurf::mesh::{
    BoundaryInterpolation, Corner, Crease, CreaseMethod, FaceVarying, FvarInterpolation, PolyMesh,
};
use limitsurf::refine::RefineOptions;
use limitsurf::scheme::CatmullClark;
use limitsurf::shapes;
use std::collections::HashMap;

/// Texture coordinates keyed by (vertex, island): corners of faces in the same island
/// share a value at a vertex, different islands do not (a seam between them).
fn with_islands(mut mesh: PolyMesh, island: impl Fn(usize, usize) -> u32) -> PolyMesh {
    let mut key_to_value: HashMap<(u32, u32), u32> = HashMap::new();
    let mut values = Vec::new();
    let mut indices = Vec::new();
    let faces: Vec<Vec<u32>> = mesh.faces().map(<[u32]>::to_vec).collect();
    for (f, face) in faces.iter().enumerate() {
        for &v in face {
            let i = island(f, v as usize);
            let next = key_to_value.len() as u32;
            let value = *key_to_value.entry((v, i)).or_insert_with(|| {
                let p = mesh.position(v as usize);
                // A projection per island, offset so that islands do not overlap.
                values.extend_from_slice(&[
                    0.37 * p[0] + 0.11 * p[2] + 3.0 * f64::from(i),
                    0.29 * p[1] - 0.13 * p[2] + 0.5 * f64::from(i % 3),
                ]);
                next
            });
            indices.push(value);
        }
    }
    mesh.uvs = Some(FaceVarying { values, indices });
    mesh
}

fn bumped_grid(n: usize) -> PolyMesh {
    let mut g = shapes::grid(n, n);
    for (k, p) in g.positions.chunks_exact_mut(3).enumerate() {
        p[2] = 0.1 * ((k * 7) % 5) as f64;
    }
    g
}

struct Case {
    name: &'static str,
    mesh: PolyMesh,
    boundary: BoundaryInterpolation,
    crease_method: CreaseMethod,
}

fn case(name: &'static str, mesh: PolyMesh) -> Case {
    Case {
        name,
        mesh,
        boundary: BoundaryInterpolation::EdgeOnly,
        crease_method: CreaseMethod::Uniform,
    }
}

fn cases() -> Vec<Case> {
    let cube = shapes::cube();
    let grid = bumped_grid(4);
    let n = 5u32; // grid(4, 4) has 5 x 5 vertices
                  // A slit from the boundary to the grid's centre: a seam that ends inside (a dart).
    let slit = |f: usize, v: usize| {
        let (x, y) = (v as u32 % n, v as u32 / n);
        let face_left = (f % 4) < 2;
        u32::from(x == 2 && y < 2 && face_left)
    };
    let mut creased = with_islands(cube.clone(), |f, _| (f / 2) as u32);
    let cf: Vec<u32> = creased
        .faces()
        .next()
        .map(<[u32]>::to_vec)
        .unwrap_or_default();
    creased.tags.creases = vec![
        Crease {
            vertices: [cf[0], cf[1]],
            sharpness: 1.5,
        },
        Crease {
            vertices: [cf[1], cf[2]],
            sharpness: 2.0,
        },
        Crease {
            vertices: [cf[2], cf[3]],
            sharpness: 10.0,
        },
    ];
    creased.tags.corners = vec![Corner {
        vertex: cf[3],
        sharpness: 0.5,
    }];
    let mut chaikin = case("creased cube, chaikin", creased.clone());
    chaikin.crease_method = CreaseMethod::Chaikin;
    let mut corner_grid = case(
        "grid, edge-and-corner",
        with_islands(grid.clone(), |f, _| u32::from(f % 4 >= 2)),
    );
    corner_grid.boundary = BoundaryInterpolation::EdgeAndCorner;
    // A semi-sharp crease that ends at a seam from one side: under corners-plus1/2 the
    // other side's value depends on it.
    let two_islands = with_islands(grid.clone(), |f, _| u32::from(f % 4 >= 2));
    let mut ending = two_islands.clone();
    ending.tags.creases = vec![Crease {
        vertices: [11, 12],
        sharpness: 1.5,
    }];
    let mut ending_chaikin = case("grid, crease ending at a seam, chaikin", ending.clone());
    ending_chaikin.crease_method = CreaseMethod::Chaikin;
    let mut sharp_end = two_islands.clone();
    sharp_end.tags.creases = vec![
        Crease {
            vertices: [11, 12],
            sharpness: 10.0,
        },
        Crease {
            vertices: [6, 7],
            sharpness: 2.5,
        },
    ];
    sharp_end.tags.corners = vec![Corner {
        vertex: 17,
        sharpness: 1.2,
    }];
    let mut none_grid = case(
        "grid, boundary none",
        with_islands(grid.clone(), |f, _| u32::from(f >= 8)),
    );
    none_grid.boundary = BoundaryInterpolation::None;
    vec![
        case(
            "cube, one island per face",
            with_islands(cube.clone(), |f, _| f as u32),
        ),
        case(
            "cube, islands of two faces",
            with_islands(cube.clone(), |f, _| (f / 2) as u32),
        ),
        case("cube, one island", with_islands(cube.clone(), |_, _| 0)),
        case("grid with a slit", with_islands(grid.clone(), slit)),
        case(
            "grid, two islands",
            with_islands(grid.clone(), |f, _| u32::from(f % 4 >= 2)),
        ),
        corner_grid,
        none_grid,
        case("creased cube", creased),
        chaikin,
        case("grid, crease ending at a seam", ending),
        ending_chaikin,
        case("grid, sharp crease at a seam", sharp_end),
        case(
            "pyramid (EV, triangles)",
            with_islands(shapes::pyramid(5), |f, _| u32::from(f % 2 == 1)),
        ),
        case(
            "prism (n-gons)",
            with_islands(shapes::prism(5), |f, _| (f % 3) as u32),
        ),
        case(
            "fan of 5 with a seam",
            with_islands(shapes::fan(5, 2), |f, _| u32::from(f < 4)),
        ),
    ]
}

fn options(c: &Case, fvar: FvarInterpolation) -> RefineOptions {
    let mut o = RefineOptions::default();
    o.boundary = c.boundary;
    o.crease_method = c.crease_method;
    o.fvar = fvar;
    o
}

fn oracle_options(c: &Case) -> OracleOptions {
    OracleOptions {
        boundary: Some(c.boundary.name()),
        crease_method: Some(c.crease_method.name()),
        ..OracleOptions::default()
    }
}

fn centroid(corners: &[[f64; 3]]) -> [f64; 3] {
    let n = corners.len() as f64;
    let c = corners
        .iter()
        .fold([0.0; 3], |a, p| [a[0] + p[0], a[1] + p[1], a[2] + p[2]]);
    c.map(|x| x / n)
}

/// The item within 1e-9 of `p` (refined positions agree with OpenSubdiv's to rounding).
fn nearest(items: impl Iterator<Item = ([f64; 3], usize)>, p: [f64; 3]) -> Option<usize> {
    let d = |q: [f64; 3]| (0..3).map(|k| (q[k] - p[k]).abs()).fold(0.0, f64::max);
    items.filter(|&(q, _)| d(q) < 1e-9).map(|(_, i)| i).next()
}

/// Largest difference between limitsurf's and OpenSubdiv's values at the same face
/// corner (faces in the same order, holes left out; corners matched by position),
/// refined and at the limit, over levels 1..=levels.
fn refine_difference(c: &Case, fvar: FvarInterpolation, levels: u32) -> (f64, f64) {
    let file = scratch_file("fvar", "obj").expect("scratch file");
    limitsurf::io::write_mesh(&file.0, &c.mesh).expect("write cage");
    let (osd, _) = oracle_fvar_file(&file.0, levels, fvar.name(), &oracle_options(c), &[])
        .unwrap_or_else(|e| panic!("{}: {e}", c.name));
    let (mut refined_max, mut limit_max) = (0.0f64, 0.0f64);
    for (k, level) in osd.iter().enumerate() {
        let opts = options(c, fvar);
        let ours = limitsurf::limit::refine_cage(&c.mesh, &CatmullClark, k + 1, &opts, false)
            .unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let at_limit = limitsurf::limit::refine_cage(&c.mesh, &CatmullClark, k + 1, &opts, true)
            .unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let uvs = ours.uvs.as_ref().expect("refined uvs");
        let limit = at_limit.uvs.as_ref().expect("limit uvs");
        let kept = (0..level.values.len()).filter(|&f| !level.hole[f]);
        assert_eq!(
            kept.clone().count(),
            ours.face_count(),
            "{}: face count",
            c.name
        );
        // The two libraries order refined faces differently from level 2 on: match
        // them by centroid.
        let osd_faces: Vec<([f64; 3], usize)> =
            kept.map(|f| (centroid(&level.positions[f]), f)).collect();
        let mut corner = 0usize;
        for (f, face) in ours.faces().enumerate() {
            let corners: Vec<[f64; 3]> = face.iter().map(|&v| ours.position(v as usize)).collect();
            let of = nearest(osd_faces.iter().copied(), centroid(&corners))
                .unwrap_or_else(|| panic!("{}: level {} face {f}: no such face", c.name, k + 1));
            for &v in face {
                let at = level.positions[of].iter().enumerate().map(|(i, &p)| (p, i));
                let i = nearest(at, ours.position(v as usize)).unwrap_or_else(|| {
                    panic!("{}: level {} face {f}: corner not found", c.name, k + 1)
                });
                let (a, b) = (uvs.at_corner(corner), level.values[of][i]);
                refined_max = refined_max
                    .max((a[0] - b[0]).abs())
                    .max((a[1] - b[1]).abs());
                let (a, b) = (limit.at_corner(corner), level.limit[of][i]);
                limit_max = limit_max.max((a[0] - b[0]).abs()).max((a[1] - b[1]).abs());
                corner += 1;
            }
        }
    }
    (refined_max, limit_max)
}

#[test]
fn texture_coordinates_refine_as_in_opensubdiv() {
    if require_oracle().is_none() {
        return;
    }
    let mut failures = Vec::new();
    for c in cases() {
        for fvar in FvarInterpolation::ALL {
            let (refined, limit) = refine_difference(&c, fvar, 3);
            println!(
                "{:<28} {:<14} refined {refined:.2e} limit {limit:.2e}",
                c.name,
                fvar.name()
            );
            if refined > 1e-12 {
                failures.push(format!("{} / {}: {refined:.3e}", c.name, fvar.name()));
            }
            // LimitFaceVarying weights a crease value with 1/6 and 2/3 rounded to f32
            // (relative error 3.0e-8 in all); where no value is a smooth crease
            // (`boundaries`, `all`) it is exact.
            let scale = c
                .mesh
                .uvs
                .as_ref()
                .map_or(1.0, |t| t.values.iter().fold(1.0f64, |m, x| m.max(x.abs())));
            let bound = match fvar {
                FvarInterpolation::Boundaries | FvarInterpolation::All => 1e-12,
                _ => 3.0e-8 * scale,
            };
            if limit > bound {
                failures.push(format!(
                    "{} / {} limit: {limit:.3e} > {bound:.1e}",
                    c.name,
                    fvar.name()
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "refined values differ:\n{}",
        failures.join("\n")
    );
}

/// Points inside every face: three in a quad, two in each sub-face of an n-gon (Bfr's
/// layout: sub-face k is the tile (k mod d, k div d) of side ½).
fn face_points(mesh: &PolyMesh) -> Vec<(usize, f64, f64)> {
    let mut out = Vec::new();
    for (f, &n) in mesh.face_sizes.iter().enumerate() {
        if n == 4 {
            out.extend([(f, 0.5, 0.5), (f, 0.25, 0.75), (f, 0.9, 0.1)]);
            continue;
        }
        let d = if n < 5 {
            2
        } else if n < 10 {
            3
        } else {
            1 + ((n - 1) as f64).sqrt() as u32
        };
        for k in 0..n {
            let (i, j) = (f64::from(k % d), f64::from(k / d));
            out.extend([(f, i + 0.25, j + 0.25), (f, i + 0.15, j + 0.4)]);
        }
    }
    out
}

/// The exact limit of the texture coordinates at (face, u, v) against OpenSubdiv's
/// face-varying patches: every option on the quad cages (the cube's EVs on seams, the
/// slit grid, UV corners), and the bilinear `all` on the n-gon cages too.
#[test]
fn texture_coordinates_evaluate_as_opensubdivs_patches() {
    if require_oracle().is_none() {
        return;
    }
    use limitsurf::eval::TextureEvaluator;
    let mut worst = 0.0f64;
    for c in cases()
        .into_iter()
        .filter(|c| c.boundary != BoundaryInterpolation::None)
    {
        let quads = c.mesh.face_sizes.iter().all(|&n| n == 4);
        // OpenSubdiv's patches are approximate at semi-sharp features (as for positions).
        let semi = !c.mesh.tags.is_empty();
        let points = face_points(&c.mesh);
        for fvar in FvarInterpolation::ALL {
            if !(quads || fvar == FvarInterpolation::All)
                || (semi && fvar != FvarInterpolation::All)
            {
                continue;
            }
            let file = scratch_file("fvar-eval", "obj").expect("scratch file");
            limitsurf::io::write_mesh(&file.0, &c.mesh).expect("write cage");
            let (_, osd) = oracle_fvar_file(&file.0, 1, fvar.name(), &oracle_options(&c), &points)
                .unwrap_or_else(|e| panic!("{}: {e}", c.name));
            let opts = options(&c, fvar);
            let topology = limitsurf::mesh::Topology::new(&c.mesh).expect("topology");
            let eval = TextureEvaluator::new(&c.mesh, &topology, &CatmullClark, &opts)
                .expect("evaluator")
                .expect("has uvs");
            for (&(f, u, v), o) in points.iter().zip(&osd) {
                let o = o.expect("not a hole");
                let s = eval.evaluate(f, u, v).expect("evaluate");
                let ours = [s.uv[0], s.uv[1], s.du[0], s.du[1], s.dv[0], s.dv[1]];
                let d = (0..6)
                    .map(|k| (ours[k] - o[k]).abs())
                    .fold(0.0f64, f64::max);
                worst = worst.max(d);
                assert!(
                    d < 1e-10,
                    "{} / {} at ({f}, {u}, {v}): {d:.3e}\nours {ours:?}\nosd  {o:?}",
                    c.name,
                    fvar.name()
                );
            }
        }
    }
    println!("largest difference from OpenSubdiv's face-varying patches: {worst:.2e}");
}

/// Tessellations carry texture coordinates: one per vertex, seams split.
#[test]
fn tessellations_carry_texture_coordinates() {
    use limitsurf::tessellate::{tessellate, Method, TessellateOptions};
    let cube = with_islands(shapes::cube(), |f, _| f as u32);
    let plain = tessellate(
        &shapes::cube(),
        &CatmullClark,
        Method::Exact,
        &TessellateOptions::default(),
    )
    .expect("tessellate");
    for method in [Method::Uniform, Method::Limit, Method::Exact] {
        let out = tessellate(&cube, &CatmullClark, method, &TessellateOptions::default())
            .expect("tessellate");
        let uvs = out.uvs.as_ref().expect("uvs");
        assert_eq!(uvs.len(), 2 * out.vertex_count());
        assert!(uvs.iter().all(|x| x.is_finite()));
        if method == Method::Exact {
            // Every cube edge is a seam: its vertices are copied once per face.
            assert!(out.vertex_count() > plain.vertex_count());
        }
        // Each face's island is offset by 3 in u: a triangle's corners stay in one island.
        for (t, tri) in out.triangles.iter().enumerate() {
            let island = f64::from(out.triangle_face[t]) * 3.0;
            for &v in tri {
                let u = uvs[2 * v as usize] - island;
                assert!(
                    (-1.0..1.0).contains(&u),
                    "{method:?}: triangle {t} has u {u} outside its island"
                );
            }
        }
    }
}
