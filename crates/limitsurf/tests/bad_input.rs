//! One test per kind of bad mesh: validation refuses it with a message that names the
//! culprit, and nothing panics.

use limitsurf::mesh::{PolyMesh, Topology, TopologyOptions};
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::CatmullClark;
use limitsurf::Error;

fn square_grid_points() -> Vec<[f64; 3]> {
    (0..9)
        .map(|i| [(i % 3) as f64, (i / 3) as f64, 0.0])
        .collect()
}

fn message(mesh: &PolyMesh) -> String {
    match Topology::new(mesh) {
        Ok(_) => panic!("mesh accepted"),
        Err(e) => {
            assert!(e.is_user_error(), "{e}");
            e.to_string()
        }
    }
}

fn has_all(text: &str, parts: &[&str]) {
    for p in parts {
        assert!(text.contains(p), "message {text:?} lacks {p:?}");
    }
}

#[test]
fn face_index_out_of_range() {
    let m = PolyMesh::from_faces(
        &square_grid_points(),
        &[vec![0, 1, 4, 3], vec![1, 2, 12, 4]],
    );
    has_all(&message(&m), &["face 1", "vertex 12", "9 vertices"]);
}

#[test]
fn face_with_fewer_than_three_vertices() {
    let m = PolyMesh::from_faces(&square_grid_points(), &[vec![0, 1, 4, 3], vec![1, 2]]);
    has_all(&message(&m), &["face 1", "2 vertices", "at least 3"]);
}

#[test]
fn face_with_a_repeated_vertex() {
    let m = PolyMesh::from_faces(&square_grid_points(), &[vec![0, 1, 4, 1]]);
    has_all(&message(&m), &["face 0", "vertex 1 appears twice"]);
}

#[test]
fn duplicate_faces() {
    let m = PolyMesh::from_faces(&square_grid_points(), &[vec![0, 1, 4, 3], vec![1, 4, 3, 0]]);
    has_all(&message(&m), &["face 1", "duplicates face 0"]);
    // A face and its reverse are two faces back to back, which OpenSubdiv accepts; a
    // third copy is a duplicate again.
    let pair = [vec![0, 1, 4, 3], vec![4, 1, 0, 3]];
    let m = PolyMesh::from_faces(&square_grid_points(), &pair);
    assert!(limitsurf::mesh::Topology::new(&m).is_ok());
    let mut triple = pair.to_vec();
    triple.push(vec![3, 0, 1, 4]);
    let m = PolyMesh::from_faces(&square_grid_points(), &triple);
    has_all(&message(&m), &["face 2", "duplicates face 0"]);
}

#[test]
fn non_finite_coordinates() {
    let mut p = square_grid_points();
    p[4][2] = f64::NAN;
    let m = PolyMesh::from_faces(&p, &[vec![0, 1, 4, 3]]);
    has_all(&message(&m), &["vertex 4", "not finite"]);
    p[4][2] = f64::INFINITY;
    let m = PolyMesh::from_faces(&p, &[vec![0, 1, 4, 3]]);
    has_all(&message(&m), &["vertex 4", "inf"]);
}

#[test]
fn edge_shared_by_three_faces() {
    let mut p = square_grid_points();
    p.push([0.5, 0.5, 1.0]);
    let m = PolyMesh::from_faces(&p, &[vec![0, 1, 4, 3], vec![1, 0, 6, 7], vec![0, 1, 9]]);
    has_all(
        &message(&m),
        &["edge 0-1", "non-manifold edge", "more than two faces"],
    );
}

#[test]
fn vertex_where_two_fans_meet() {
    // Two quads touching only at vertex 4 (a bow tie).
    let m = PolyMesh::from_faces(&square_grid_points(), &[vec![0, 1, 4, 3], vec![4, 5, 8, 7]]);
    has_all(
        &message(&m),
        &["vertex 4", "non-manifold vertex", "more than one fan"],
    );
}

#[test]
fn inconsistently_oriented_neighbours() {
    let m = PolyMesh::from_faces(&square_grid_points(), &[vec![0, 1, 4, 3], vec![1, 4, 5, 2]]);
    has_all(
        &message(&m),
        &["faces 0 and 1", "inconsistently oriented", "1->4"],
    );
}

#[test]
fn empty_mesh() {
    has_all(
        &message(&PolyMesh::default()),
        &["empty", "0 vertices", "0 faces"],
    );
    let points_only = PolyMesh::from_faces(&square_grid_points(), &[]);
    has_all(&message(&points_only), &["empty", "9 vertices"]);
}

#[test]
fn mismatched_arrays() {
    let mut m = PolyMesh::from_faces(&square_grid_points(), &[vec![0, 1, 4, 3]]);
    m.face_sizes = vec![5];
    has_all(&message(&m), &["5 corners", "4 face vertex indices"]);
    m.face_sizes = vec![4];
    m.positions.push(1.0);
    has_all(&message(&m), &["not a multiple of 3"]);
}

#[test]
fn absurd_valence_is_refused_with_the_limit() {
    let fan = limitsurf::shapes::fan(600, 1);
    let e = Topology::new(&fan).unwrap_err();
    assert!(matches!(e, Error::Unsupported(_)));
    has_all(&e.to_string(), &["vertex 0", "valence 600", "512"]);
    // A caller who knows what they do may raise the limit.
    let options = TopologyOptions::default().with_max_valence(1000);
    assert!(Topology::with_options(&fan, &options).is_ok());
}

#[test]
fn too_many_levels_and_wrong_position_counts() {
    let cube = limitsurf::shapes::cube();
    let t = Topology::new(&cube).unwrap();
    let e = RefinementPlan::new(&t, &CatmullClark, 40, &RefineOptions::default()).unwrap_err();
    has_all(&e.to_string(), &["40 levels", "at most 16"]);
    let plan = RefinementPlan::new(&t, &CatmullClark, 1, &RefineOptions::default()).unwrap();
    let e = plan.refine_positions(&[0.0; 9]).unwrap_err();
    has_all(&e.to_string(), &["9 values", "needs 24"]);
    let mut nan = cube.positions.clone();
    nan[7] = f64::NAN;
    has_all(
        &plan.refine_positions(&nan).unwrap_err().to_string(),
        &["vertex 2", "not finite"],
    );
}

#[test]
fn levels_that_would_overflow_indices_are_refused() {
    let mesh = limitsurf::shapes::torus(100, 100);
    let t = Topology::new(&mesh).unwrap();
    let e = RefinementPlan::new(&t, &CatmullClark, 10, &RefineOptions::default()).unwrap_err();
    has_all(
        &e.to_string(),
        &["10 levels", "10000 faces", "fewer levels"],
    );
    let roomy = RefineOptions::default().with_max_faces(u64::MAX);
    let e = RefinementPlan::new(&t, &CatmullClark, 16, &roomy).unwrap_err();
    has_all(&e.to_string(), &["32 bits", "fewer levels"]);
}

use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    /// Arbitrary face lists (sizes 0–6, indices partly out of range, repeated, flipped)
    /// never panic: validation either refuses them with a user error or accepts them,
    /// and an accepted mesh refines and goes to the limit.
    #[test]
    fn arbitrary_meshes_never_panic(
        vertex_count in 0usize..12,
        faces in prop::collection::vec(prop::collection::vec(0u32..14, 0..7), 0..10),
        poison in prop::option::of(0usize..40),
    ) {
        let mut positions: Vec<[f64; 3]> = (0..vertex_count)
            .map(|i| [(i % 3) as f64, (i / 3) as f64, ((i * 7) % 5) as f64 * 0.1])
            .collect();
        if let (Some(p), false) = (poison, positions.is_empty()) {
            let n = positions.len();
            positions[p % n][p % 3] = f64::NAN;
        }
        let mesh = PolyMesh::from_faces(&positions, &faces);
        match Topology::new(&mesh) {
            Err(e) => prop_assert!(e.is_user_error(), "{e}"),
            Ok(t) => {
                let plan = RefinementPlan::new(&t, &CatmullClark, 2, &RefineOptions::default());
                let plan = plan.expect("a valid mesh refines");
                let refined = plan.refine_positions(&mesh.positions).expect("positions");
                let limit = limitsurf::limit::LimitPlan::new(plan.topology(2), &CatmullClark, &RefineOptions::default())
                    .expect("limit plan");
                let frame = limit.apply(&refined).expect("limit");
                prop_assert!(frame.positions.iter().all(|x| x.is_finite()));
            }
        }
    }
}

/// One random edit of a valid mesh.
#[derive(Debug, Clone)]
enum Edit {
    Reverse(usize),
    Remove(usize),
    Duplicate(usize),
    Reindex(usize, usize, u32),
    Add(Vec<u32>),
}

fn edit_strategy() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (0usize..1000).prop_map(Edit::Reverse),
        (0usize..1000).prop_map(Edit::Remove),
        (0usize..1000).prop_map(Edit::Duplicate),
        (0usize..1000, 0usize..8, 0u32..300).prop_map(|(f, c, v)| Edit::Reindex(f, c, v)),
        prop::collection::vec(0u32..300, 3..6).prop_map(Edit::Add),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// Edited asset meshes (faces flipped, removed, duplicated, re-indexed, added) are
    /// either refused with a user error or refine and go to the limit; nothing panics.
    #[test]
    fn edited_meshes_never_panic(which in 0usize..30, edits in prop::collection::vec(edit_strategy(), 1..4)) {
        let suite = limitsurf::shapes::asset_suite();
        let mesh = &suite[which % suite.len()].1;
        let mut faces: Vec<Vec<u32>> = mesh.faces().map(|f| f.to_vec()).collect();
        let positions: Vec<[f64; 3]> = (0..mesh.vertex_count()).map(|v| mesh.position(v)).collect();
        for edit in edits {
            let n = faces.len().max(1);
            match edit {
                Edit::Reverse(f) if !faces.is_empty() => faces[f % n].reverse(),
                Edit::Remove(f) if !faces.is_empty() => { faces.remove(f % n); }
                Edit::Duplicate(f) if !faces.is_empty() => { let g = faces[f % n].clone(); faces.push(g); }
                Edit::Reindex(f, c, v) if !faces.is_empty() => {
                    let face = &mut faces[f % n];
                    let k = face.len();
                    face[c % k] = v % (positions.len() as u32 + 2);
                }
                Edit::Add(face) => faces.push(face.iter().map(|v| v % positions.len() as u32).collect()),
                _ => {}
            }
        }
        let edited = PolyMesh::from_faces(&positions, &faces);
        match Topology::new(&edited) {
            Err(e) => prop_assert!(e.is_user_error(), "{e}"),
            Ok(t) => {
                let options = RefineOptions::default();
                let plan = RefinementPlan::new(&t, &CatmullClark, 1, &options).expect("plan");
                let refined = plan.refine_positions(&edited.positions).expect("positions");
                let limit = limitsurf::limit::LimitPlan::new(plan.topology(1), &CatmullClark, &options)
                    .expect("limit plan");
                prop_assert!(limit.apply(&refined).expect("limit").positions.iter().all(|x| x.is_finite()));
            }
        }
    }
}
