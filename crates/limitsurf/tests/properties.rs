//! Properties every refinement must have, on the whole asset suite: stencils are affine
//! combinations, refinement commutes with affine maps, planes stay planes, limit masks
//! are left eigenvectors, and the scheme seam reproduces Catmull-Clark when a scheme
//! writes its rules out explicitly.

use limitsurf::limit::LimitPlan;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::refine::{child_topology, ChildLayout, RefineOptions, RefinementPlan};
use limitsurf::scheme::{
    BoundaryInterpolation, CatmullClark, LimitMasks, NeighbourhoodLimit, NeighbourhoodRules, Reach,
    Scheme, VertexConfig,
};
use limitsurf::shapes::{asset_suite, grid};
use proptest::prelude::*;
use std::sync::Arc;

fn both_rules() -> [RefineOptions; 2] {
    [
        RefineOptions::default(),
        RefineOptions::default().with_boundary(BoundaryInterpolation::EdgeAndCorner),
    ]
}

#[test]
fn every_stencil_row_sums_to_one() {
    for (name, mesh) in asset_suite() {
        let topology = Topology::new(&mesh).unwrap();
        for options in both_rules() {
            let plan = RefinementPlan::new(&topology, &CatmullClark, 2, &options).unwrap();
            for step in 0..2 {
                for table in plan.step_stencils(step) {
                    for r in 0..table.rows() {
                        let sum: f64 = table.row(r).1.iter().sum();
                        assert!(
                            (sum - 1.0).abs() < 1e-14,
                            "{name} step {step} row {r}: {sum}"
                        );
                    }
                }
            }
        }
    }
}

fn affine(p: &[f64], m: &[[f64; 3]; 3], t: [f64; 3]) -> Vec<f64> {
    p.chunks_exact(3)
        .flat_map(|x| (0..3).map(move |i| m[i][0] * x[0] + m[i][1] * x[1] + m[i][2] * x[2] + t[i]))
        .collect()
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn refinement_and_limit_commute_with_affine_maps(
        m in prop::array::uniform3(prop::array::uniform3(-2.0f64..2.0)),
        t in prop::array::uniform3(-10.0f64..10.0),
        which in 0usize..21,
    ) {
        let suite = asset_suite();
        let (name, mesh) = &suite[which % suite.len()];
        let topology = Topology::new(mesh).unwrap();
        let options = RefineOptions::default();
        let plan = RefinementPlan::new(&topology, &CatmullClark, 2, &options).unwrap();
        let limit = LimitPlan::new(plan.topology(2), &CatmullClark, &options).unwrap();
        let moved = affine(&mesh.positions, &m, t);
        let a = affine(&plan.refine_positions(&mesh.positions).unwrap(), &m, t);
        let b = plan.refine_positions(&moved).unwrap();
        let scale = 1.0 + b.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        prop_assert!(max_abs_diff(&a, &b) <= 1e-12 * scale, "{}", name);
        let la = affine(&limit.apply(&plan.refine_positions(&mesh.positions).unwrap()).unwrap().positions, &m, t);
        let lb = limit.apply(&b).unwrap().positions;
        prop_assert!(max_abs_diff(&la, &lb) <= 1e-12 * scale, "{}", name);
    }
}

#[test]
fn a_planar_grid_stays_planar_at_every_level_and_in_the_limit() {
    let mut mesh = grid(5, 4);
    // Flatten, then tilt into the plane n·x = 0.3 with n = (1, 2, 2)/3.
    let n = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
    for p in mesh.positions.chunks_exact_mut(3) {
        let (u, v) = (p[0], p[1]);
        let e1 = [2.0 / 3.0, -2.0 / 3.0, 1.0 / 3.0];
        let e2 = [2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0];
        for k in 0..3 {
            p[k] = 0.3 * n[k] + u * e1[k] + v * e2[k];
        }
    }
    for options in both_rules() {
        let topology = Topology::new(&mesh).unwrap();
        let plan = RefinementPlan::new(&topology, &CatmullClark, 4, &options).unwrap();
        let levels = plan.refine_all(&mesh.positions).unwrap();
        let off_plane = |p: &[f64]| {
            p.chunks_exact(3)
                .map(|x| (n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - 0.3).abs())
                .fold(0.0, f64::max)
        };
        for (level, positions) in levels.iter().enumerate() {
            assert!(off_plane(positions) < 1e-13, "level {level}");
        }
        let frame = LimitPlan::new(plan.topology(4), &CatmullClark, &options)
            .unwrap()
            .apply(&levels[4])
            .unwrap();
        assert!(off_plane(&frame.positions) < 1e-13);
        for normal in frame.normals.chunks_exact(3) {
            let cos = normal[0] * n[0] + normal[1] * n[1] + normal[2] * n[2];
            assert!((cos - 1.0).abs() < 1e-12, "normal {normal:?}");
        }
    }
}

/// Apply the limit masks at a vertex before and after one step: the position must not
/// move and each tangent must scale by its eigenvalue.
#[test]
fn limit_masks_are_left_eigenvectors() {
    use limitsurf::scheme::VertexRule;
    for (name, mesh) in asset_suite() {
        let base = Topology::new(&mesh).unwrap();
        let options = RefineOptions::default();
        // Level 1 is all quads; compare its vertices with their children at level 2.
        let plan = RefinementPlan::new(&base, &CatmullClark, 2, &options).unwrap();
        let levels = plan.refine_all(&mesh.positions).unwrap();
        let (l1, l2) = (plan.topology(1), plan.topology(2));
        let f1 = LimitPlan::new(l1, &CatmullClark, &options)
            .unwrap()
            .apply(&levels[1])
            .unwrap();
        let f2 = LimitPlan::new(l2, &CatmullClark, &options)
            .unwrap()
            .apply(&levels[2])
            .unwrap();
        let layout = ChildLayout::of(l1);
        assert_eq!(
            child_topology(l1).unwrap().vertex_count(),
            l2.vertex_count()
        );
        for v in 0..l1.vertex_count() {
            let c = layout.vertex_point(v) as usize;
            let config = limitsurf::refine::vertex_config(l1, v, options.boundary);
            let p = |f: &[f64], i: usize| [f[3 * i], f[3 * i + 1], f[3 * i + 2]];
            let scale = 1.0
                + p(&f1.positions, v)
                    .iter()
                    .fold(0.0f64, |s, x| s.max(x.abs()));
            let d = max_abs_diff(&p(&f1.positions, v), &p(&f2.positions, c));
            assert!(d < 1e-13 * scale, "{name}: vertex {v} limit moved by {d:e}");
            let sigmas = match config.rule {
                VertexRule::Smooth if config.edges > 2 => {
                    let l = limitsurf::scheme::catmull_clark_subdominant(config.edges);
                    [l, l]
                }
                VertexRule::Crease if config.faces >= 2 => [
                    0.5,
                    limitsurf::scheme::catmull_clark_boundary_subdominant(config.faces),
                ],
                _ => continue,
            };
            for (k, sigma) in sigmas.iter().enumerate() {
                let (t1, t2) = if k == 0 {
                    (&f1.tangents1, &f2.tangents1)
                } else {
                    (&f1.tangents2, &f2.tangents2)
                };
                let before = p(t1, v).map(|x| x * sigma);
                let d = max_abs_diff(&before, &p(t2, c));
                let size = 1.0 + before.iter().fold(0.0f64, |s, x| s.max(x.abs()));
                assert!(
                    d < 1e-12 * size,
                    "{name}: vertex {v} ({config:?}) tangent {k} off by {d:e}"
                );
            }
        }
    }
}

/// Catmull-Clark everywhere, except for the EV rules `rules` returns through the seam
/// tuned schemes use.
#[derive(Debug)]
struct WithRules {
    rules: fn(usize) -> NeighbourhoodRules,
}

impl Scheme for WithRules {
    fn name(&self) -> String {
        "test-rules".into()
    }
    fn limit_masks(&self, config: &VertexConfig) -> limitsurf::Result<LimitMasks> {
        CatmullClark.limit_masks(config)
    }
    fn neighbourhood_rules(&self, n: usize) -> limitsurf::Result<Option<Arc<NeighbourhoodRules>>> {
        Ok(Some(Arc::new((self.rules)(n))))
    }
}

/// Catmull-Clark's EV rules written out over the 1-ring `[v, e_0.., f_0..]`.
fn explicit_catmull_clark(n: usize) -> NeighbourhoodRules {
    let len = 2 * n + 1;
    let (e, f) = (|i: usize| 1 + i % n, |i: usize| 1 + n + i % n);
    let nf = n as f64;
    let mut vertex = vec![0.0; len];
    vertex[0] = 1.0 - 7.0 / (4.0 * nf);
    for i in 0..n {
        vertex[e(i)] = 3.0 / (2.0 * nf * nf);
        vertex[f(i)] = 1.0 / (4.0 * nf * nf);
    }
    let spokes = (0..n)
        .map(|i| {
            let mut w = vec![0.0; len];
            w[0] = 3.0 / 8.0;
            w[e(i)] += 3.0 / 8.0;
            for j in [i + n - 1, i + 1] {
                w[e(j)] += 1.0 / 16.0;
            }
            for j in [i + n - 1, i] {
                w[f(j)] += 1.0 / 16.0;
            }
            w
        })
        .collect();
    let faces = (0..n)
        .map(|i| {
            let mut w = vec![0.0; len];
            for k in [0, e(i), e(i + 1), f(i)] {
                w[k] += 0.25;
            }
            w
        })
        .collect();
    NeighbourhoodRules {
        vertex: Some(vertex),
        spoke_edges: Some(spokes),
        faces: Some(faces),
        ..NeighbourhoodRules::standard(n, Reach::OneRing)
    }
}

/// Catmull-Clark written out over the 2-ring: every group of new points the seam can
/// replace, and the limit stencils, in the documented order of [`Reach::TwoRing`].
fn explicit_catmull_clark_two_ring(n: usize) -> NeighbourhoodRules {
    let len = 6 * n + 1;
    let e = |i: usize| 1 + i % n;
    let f = |i: usize| 1 + n + i % n;
    let r = |i: usize, k: usize| 1 + 2 * n + 4 * (i % n) + k;
    let prev = |i: usize| i + n - 1;
    let stencil = |terms: &[(usize, f64)]| {
        let mut w = vec![0.0; len];
        terms.iter().for_each(|&(p, x)| w[p] += x);
        w
    };
    // Face points of the quads around the ring, as lists of corners.
    let sector = |i: usize| [0, e(i), f(i), e(i + 1)];
    let outer_a = |i: usize| [e(i), f(prev(i)), r(prev(i), 3), r(i, 0)];
    let outer_b = |i: usize| [e(i), r(i, 0), r(i, 1), f(i)];
    let outer_c = |i: usize| [f(i), e(i + 1), r(i + 1, 0), r(i, 3)];
    let diagonal = |i: usize| [f(i), r(i, 1), r(i, 2), r(i, 3)];
    let face_terms = |quads: &[[usize; 4]], weight: f64| -> Vec<(usize, f64)> {
        quads.iter().flatten().map(|&p| (p, weight / 4.0)).collect()
    };
    let regular_vertex = |centre: usize, neighbours: [usize; 4], quads: [[usize; 4]; 4]| {
        let mut t = vec![(centre, 0.5)];
        t.extend(neighbours.iter().map(|&p| (p, 1.0 / 16.0)));
        t.extend(face_terms(&quads, 1.0 / 16.0));
        stencil(&t)
    };
    let edge = |a: usize, b: usize, q0: [usize; 4], q1: [usize; 4]| {
        let mut t = vec![(a, 0.25), (b, 0.25)];
        t.extend(face_terms(&[q0, q1], 0.25));
        stencil(&t)
    };
    let mut ring_vertices: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            regular_vertex(
                e(i),
                [0, f(prev(i)), r(i, 0), f(i)],
                [sector(i), sector(prev(i)), outer_a(i), outer_b(i)],
            )
        })
        .collect();
    ring_vertices.extend((0..n).map(|i| {
        regular_vertex(
            f(i),
            [e(i), e(i + 1), r(i, 1), r(i, 3)],
            [sector(i), outer_b(i), diagonal(i), outer_c(i)],
        )
    }));
    let ring_edges = (0..n)
        .flat_map(|i| {
            [
                edge(e(i), f(i), sector(i), outer_b(i)),
                edge(f(i), e(i + 1), sector(i), outer_c(i)),
            ]
        })
        .collect();
    let one = explicit_catmull_clark(n);
    let widen = |w: &Vec<f64>| {
        let mut out = w.clone();
        out.resize(len, 0.0);
        out
    };
    let masks = CatmullClark
        .limit_masks(&VertexConfig::interior(n))
        .unwrap();
    let flat = |m: &limitsurf::scheme::LimitMask| widen(&m.flat());
    NeighbourhoodRules {
        vertex: one.vertex.as_ref().map(widen),
        spoke_edges: one
            .spoke_edges
            .as_ref()
            .map(|g| g.iter().map(widen).collect()),
        faces: one.faces.as_ref().map(|g| g.iter().map(widen).collect()),
        ring_vertices: Some(ring_vertices),
        ring_edges: Some(ring_edges),
        limit: Some(NeighbourhoodLimit {
            position: flat(&masks.position),
            tangents: [flat(&masks.tangents[0]), flat(&masks.tangents[1])],
        }),
        ..NeighbourhoodRules::standard(n, Reach::TwoRing)
    }
}

/// Spoke edge points pulled 0.1 towards the EV (still affine), other rules standard.
fn shifted_spokes(n: usize) -> NeighbourhoodRules {
    let mut rules = explicit_catmull_clark(n);
    for w in rules.spoke_edges.as_mut().unwrap() {
        w[0] += 0.1;
        w[1 + n] -= 0.1;
    }
    rules.vertex = None;
    rules.faces = None;
    rules
}

#[test]
fn the_scheme_seam_reproduces_catmull_clark() {
    let rules: [fn(usize) -> NeighbourhoodRules; 2] =
        [explicit_catmull_clark, explicit_catmull_clark_two_ring];
    for (name, mesh) in asset_suite() {
        let topology = Topology::new(&mesh).unwrap();
        let options = RefineOptions::default();
        let a = RefinementPlan::new(&topology, &CatmullClark, 3, &options).unwrap();
        let pa = a.refine_positions(&mesh.positions).unwrap();
        let la = LimitPlan::new(a.topology(3), &CatmullClark, &options)
            .unwrap()
            .apply(&pa)
            .unwrap();
        let scale = 1.0 + pa.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        for rules in rules {
            let scheme = WithRules { rules };
            let b = RefinementPlan::new(&topology, &scheme, 3, &options).unwrap();
            let pb = b.refine_positions(&mesh.positions).unwrap();
            assert!(max_abs_diff(&pa, &pb) < 1e-14 * scale, "{name}");
            let lb = LimitPlan::new(b.topology(3), &scheme, &options)
                .unwrap()
                .apply(&pb)
                .unwrap();
            assert!(
                max_abs_diff(&la.positions, &lb.positions) < 1e-14 * scale,
                "{name}"
            );
            assert!(max_abs_diff(&la.normals, &lb.normals) < 1e-12, "{name}");
        }
    }
}

/// The 2-ring gatherer finds regular 2-rings where they exist (its ordering is checked
/// above: the written-out rules would differ from Catmull-Clark on any misplaced point).
#[test]
fn two_rings_are_found_around_isolated_evs() {
    let mesh = limitsurf::shapes::pole(8, 2);
    let topology = Topology::new(&mesh).unwrap();
    let plan = RefinementPlan::new(&topology, &CatmullClark, 1, &RefineOptions::default()).unwrap();
    let level1 = plan.topology(1);
    let mut found = 0;
    for v in 0..level1.vertex_count() {
        if level1.valence(v) == 8 {
            let hood =
                limitsurf::refine::gather(level1, v, Reach::TwoRing).expect("regular 2-ring");
            assert_eq!(hood.points.len(), 49);
            assert_eq!(hood.ring_edges.len(), 16);
            found += 1;
        }
    }
    assert_eq!(found, 2);
    // Rules over the 2-ring do apply (already on the base mesh, whose 2-rings are
    // regular too): perturbing the rule of the EVs' neighbours moves exactly their
    // vertex points (2 EVs × 16 neighbours) after one step.
    fn perturbed(n: usize) -> NeighbourhoodRules {
        let mut rules = explicit_catmull_clark_two_ring(n);
        for w in rules.ring_vertices.as_mut().unwrap() {
            w[0] += 0.01;
            w[1 + 2 * n] -= 0.01;
        }
        rules.limit = None;
        rules
    }
    let options = RefineOptions::default();
    let a = RefinementPlan::new(&topology, &CatmullClark, 1, &options).unwrap();
    let scheme = WithRules { rules: perturbed };
    let b = RefinementPlan::new(&topology, &scheme, 1, &options).unwrap();
    let (pa, pb) = (
        a.refine_positions(&mesh.positions).unwrap(),
        b.refine_positions(&mesh.positions).unwrap(),
    );
    let moved = (0..pa.len() / 3)
        .filter(|&i| max_abs_diff(&pa[3 * i..3 * i + 3], &pb[3 * i..3 * i + 3]) > 1e-9)
        .count();
    assert_eq!(moved, 32);
    // On the base cube the 2-ring of a corner folds onto the cube itself.
    let cube = limitsurf::shapes::cube();
    let t = Topology::new(&cube).unwrap();
    assert!(limitsurf::refine::gather(&t, 0, Reach::TwoRing).is_none());
    assert!(limitsurf::refine::gather(&t, 0, Reach::OneRing).is_some());
}

/// A scheme that changes the spoke edge rule at EVs must change the result there, and
/// only on levels where the EV is isolated (on the cube's base mesh every face holds
/// several EVs, so level 0 keeps the standard rules).
#[test]
fn tuned_rules_apply_only_where_evs_are_isolated() {
    let cube: PolyMesh = limitsurf::shapes::cube();
    let topology = Topology::new(&cube).unwrap();
    let options = RefineOptions::default();
    let one_a = RefinementPlan::new(&topology, &CatmullClark, 1, &options).unwrap();
    let one_b = RefinementPlan::new(
        &topology,
        &WithRules {
            rules: shifted_spokes,
        },
        1,
        &options,
    )
    .unwrap();
    assert_eq!(
        one_a.refine_positions(&cube.positions).unwrap(),
        one_b.refine_positions(&cube.positions).unwrap()
    );
    let two_a = RefinementPlan::new(&topology, &CatmullClark, 2, &options).unwrap();
    let two_b = RefinementPlan::new(
        &topology,
        &WithRules {
            rules: shifted_spokes,
        },
        2,
        &options,
    )
    .unwrap();
    let (pa, pb) = (
        two_a.refine_positions(&cube.positions).unwrap(),
        two_b.refine_positions(&cube.positions).unwrap(),
    );
    let layout = ChildLayout::of(two_a.topology(1));
    let level1 = two_a.topology(1);
    for e in 0..level1.edge_count() {
        let [a, b] = level1.edge(e);
        let touches_ev = [a, b].iter().any(|&v| level1.valence(v as usize) == 3);
        let i = layout.edge_point(e) as usize;
        let moved = max_abs_diff(&pa[3 * i..3 * i + 3], &pb[3 * i..3 * i + 3]) > 1e-3;
        assert_eq!(moved, touches_ev, "edge {e}");
    }
}

/// On a base mesh with triangles and n-gons the limit plan takes one step first; the
/// result equals the limit of each vertex's child point (which OpenSubdiv checks at
/// level 1 in `osd_refine.rs`).
#[test]
fn base_level_limits_of_non_quad_meshes_equal_their_children() {
    for name in ["tetrahedron", "octahedron", "prism-5", "pyramid-7"] {
        let mesh = asset_suite()
            .into_iter()
            .find(|(n, _)| n == name)
            .unwrap()
            .1;
        let options = RefineOptions::default();
        let base = Topology::new(&mesh).unwrap();
        let direct = LimitPlan::new(&base, &CatmullClark, &options)
            .unwrap()
            .apply(&mesh.positions)
            .unwrap();
        let plan = RefinementPlan::new(&base, &CatmullClark, 1, &options).unwrap();
        let level1 = plan.refine_positions(&mesh.positions).unwrap();
        let child = LimitPlan::new(plan.topology(1), &CatmullClark, &options)
            .unwrap()
            .apply(&level1)
            .unwrap();
        let layout = ChildLayout::of(&base);
        for v in 0..base.vertex_count() {
            let c = layout.vertex_point(v) as usize;
            let a = &direct.positions[3 * v..3 * v + 3];
            let b = &child.positions[3 * c..3 * c + 3];
            assert!(max_abs_diff(a, b) < 1e-15, "{name} vertex {v}");
            let (na, nb) = (
                &direct.normals[3 * v..3 * v + 3],
                &child.normals[3 * c..3 * c + 3],
            );
            assert!(max_abs_diff(na, nb) < 1e-15, "{name} vertex {v} normal");
        }
    }
}
