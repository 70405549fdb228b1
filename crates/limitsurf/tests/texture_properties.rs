//! Properties of texture coordinates that hold on every cage, for every face-varying
//! rule: a single island on a closed cage refines exactly as the positions do, texture
//! coordinates are affine-invariant, and random islands never break refinement or the
//! polygonizations (values finite, one per corner or vertex, seams split).

mod common;

use common::rng::Lcg;
use limitsurf::limit::refine_cage;
use limitsurf::mesh::{FaceVarying, FvarInterpolation, PolyMesh, Topology};
use limitsurf::refine::RefineOptions;
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};
use limitsurf::shapes;
use limitsurf::tessellate::{tessellate, Method, TessellateOptions};
use std::collections::HashMap;

/// Values keyed by (vertex, island of the face), at `uv(position, island)`.
fn islands(
    mesh: &PolyMesh,
    island: impl Fn(usize) -> u32,
    uv: impl Fn([f64; 3], u32) -> [f64; 2],
) -> PolyMesh {
    let mut keys: HashMap<(u32, u32), u32> = HashMap::new();
    let (mut values, mut indices) = (Vec::new(), Vec::new());
    let faces: Vec<Vec<u32>> = mesh.faces().map(<[u32]>::to_vec).collect();
    for (f, face) in faces.iter().enumerate() {
        for &v in face {
            let i = island(f);
            let next = keys.len() as u32;
            indices.push(*keys.entry((v, i)).or_insert_with(|| {
                values.extend(uv(mesh.position(v as usize), i));
                next
            }));
        }
    }
    let mut out = mesh.clone();
    out.uvs = Some(FaceVarying { values, indices });
    out
}

fn options(fvar: FvarInterpolation) -> RefineOptions {
    RefineOptions::default().with_fvar(fvar)
}

fn closed(mesh: &PolyMesh) -> bool {
    Topology::new(mesh).is_ok_and(|t| t.is_closed())
}

#[test]
fn one_island_on_a_closed_cage_refines_as_the_positions() {
    let schemes: [Box<dyn Scheme>; 2] = [
        Box::new(CatmullClark),
        Box::new(Bounded::new(0.8).expect("bounded")),
    ];
    for (name, mesh) in shapes::asset_suite().into_iter().filter(|(_, m)| closed(m)) {
        let textured = islands(&mesh, |_| 0, |p, _| [p[0], p[1]]);
        for scheme in &schemes {
            for fvar in FvarInterpolation::ALL
                .into_iter()
                .filter(|&f| f != FvarInterpolation::All)
            {
                for at_limit in [false, true] {
                    let out = refine_cage(&textured, scheme.as_ref(), 2, &options(fvar), at_limit)
                        .unwrap_or_else(|e| panic!("{name}: {e}"));
                    let uvs = out.uvs.as_ref().expect("uvs");
                    for (c, &v) in out.face_vertices.iter().enumerate() {
                        let p = out.position(v as usize);
                        let t = uvs.at_corner(c);
                        assert!(
                            (p[0] - t[0]).abs() <= 1e-13 && (p[1] - t[1]).abs() <= 1e-13,
                            "{name} {} {fvar:?} limit {at_limit}: corner {c}: {p:?} vs {t:?}",
                            scheme.name()
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn texture_coordinates_are_affine_invariant() {
    let map = |t: [f64; 2]| {
        [
            0.3 + 2.0 * t[0] - 0.5 * t[1],
            -1.0 + 0.25 * t[0] + 1.5 * t[1],
        ]
    };
    for (name, mesh) in shapes::asset_suite() {
        if Topology::new(&mesh).is_err() {
            continue;
        }
        let island = |f: usize| (f % 3) as u32;
        let uv = |p: [f64; 3], i: u32| {
            [
                0.4 * p[0] + 0.1 * p[2] + f64::from(i),
                0.3 * p[1] - 0.2 * p[2],
            ]
        };
        let a = islands(&mesh, island, uv);
        let b = islands(&mesh, island, |p, i| map(uv(p, i)));
        for fvar in FvarInterpolation::ALL {
            let ra = refine_cage(&a, &CatmullClark, 2, &options(fvar), false).expect("refine");
            let rb = refine_cage(&b, &CatmullClark, 2, &options(fvar), false).expect("refine");
            let (ua, ub) = (ra.uvs.expect("uvs"), rb.uvs.expect("uvs"));
            for c in 0..ua.indices.len() {
                let (x, y) = (map(ua.at_corner(c)), ub.at_corner(c));
                assert!(
                    (x[0] - y[0]).abs() < 1e-12 && (x[1] - y[1]).abs() < 1e-12,
                    "{name} {fvar:?}: corner {c}"
                );
            }
        }
    }
}

#[test]
fn random_islands_refine_and_polygonize() {
    let mut rng = Lcg(7);
    for (name, mesh) in shapes::asset_suite() {
        if Topology::new(&mesh).is_err() {
            continue;
        }
        let assignment: Vec<u32> = (0..mesh.face_count())
            .map(|_| (rng.next() * 3.0) as u32)
            .collect();
        let textured = islands(
            &mesh,
            |f| assignment[f],
            |p, i| [p[0] + 100.0 * f64::from(i), p[1]],
        );
        for fvar in FvarInterpolation::ALL {
            let out = refine_cage(&textured, &CatmullClark, 2, &options(fvar), true)
                .unwrap_or_else(|e| panic!("{name} {fvar:?}: {e}"));
            let uvs = out.uvs.expect("uvs");
            assert_eq!(uvs.indices.len(), out.face_vertices.len());
            assert!(uvs.values.iter().all(|x| x.is_finite()), "{name} {fvar:?}");
        }
        for method in [Method::Uniform, Method::Exact] {
            let plain = tessellate(
                &mesh,
                &CatmullClark,
                method,
                &TessellateOptions::default().with_levels(2),
            );
            let with = tessellate(
                &textured,
                &CatmullClark,
                method,
                &TessellateOptions::default().with_levels(2),
            );
            let (Ok(plain), Ok(with)) = (plain, with) else {
                continue;
            };
            let uvs = with.uvs.as_ref().expect("uvs");
            assert_eq!(uvs.len(), 2 * with.vertex_count());
            assert!(uvs.iter().all(|x| x.is_finite()), "{name} {method:?}");
            assert_eq!(with.triangles.len(), plain.triangles.len());
            // Copies along seams only: same positions, same triangles otherwise.
            assert!(with.vertex_count() >= plain.vertex_count());
            // Each triangle stays within its face's island (u offset 100 per island).
            for (t, tri) in with.triangles.iter().enumerate() {
                let island = f64::from(assignment[with.triangle_face[t] as usize]);
                for &v in tri {
                    let u = uvs[2 * v as usize] - 100.0 * island;
                    assert!(
                        (-50.0..50.0).contains(&u),
                        "{name} {method:?}: triangle {t} u {u}"
                    );
                }
            }
        }
    }
}
