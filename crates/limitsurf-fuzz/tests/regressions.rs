//! Inputs that once failed a fuzz target, each with what it broke. Inputs found by
//! cargo-fuzz are also kept as files in `fuzz/regressions/<target>/`, which
//! `tests/smoke.rs` replays; the ones here are small enough to read.

use limitsurf::io::{read_mesh_bytes, MeshFormat};

/// True when the PLY reader accepts `bytes` (so the target goes on to its round trips).
fn reads(bytes: &[u8]) -> bool {
    read_mesh_bytes(bytes, MeshFormat::Ply).is_ok()
}

/// NOFF with no vertices: its normals array is `Some([])`, which OBJ (normals only on
/// face corners) reads back as `None`. Broke the round-trip check of the `off` target,
/// which now accepts a lost normals array in OBJ when there is nothing to attach it to.
#[test]
fn off_without_vertices_keeps_no_normals_through_obj() {
    limitsurf_fuzz::off(b"NOFF\n0 0 0\n");
    // Found by the smoke loop. Everything after the counts `0 0 0` is ignored (the
    // reader stops after the last declared face), so this too is an empty mesh.
    let trailing = b"CNOFF\n\n0 0 0 0 0 1 140 0 1\n1 0 0 0 0 1 01\n3 0 1 2\n 10\n";
    let mesh = read_mesh_bytes(trailing, MeshFormat::Off).unwrap();
    assert_eq!((mesh.vertex_count(), mesh.face_count()), (0, 0));
    limitsurf_fuzz::off(trailing);
}

/// PLY creases of negative (and −0) sharpness: the PLY reader keeps the value, the OBJ
/// reader clamps it to 0, so the OBJ round trip changed the bits but not the meaning
/// (the topology treats sharpness ≤ 0 as smooth). Broke the `ply` round-trip check,
/// which now compares sharpness ≤ 0 as 0.
#[test]
fn ply_negative_crease_sharpness_round_trips_as_smooth() {
    for s in ["-1", "-0", "-1e300"] {
        let ply = format!(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
             property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
             element crease 1\nproperty int vertex1\nproperty int vertex2\n\
             property float sharpness\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 1 {s}\n"
        );
        assert!(reads(ply.as_bytes()), "{ply}");
        limitsurf_fuzz::ply(ply.as_bytes());
    }
}

/// A PLY crease of NaN sharpness: the PLY reader keeps it (for the topology to name),
/// the OBJ writer writes `NaN`, and the OBJ reader refuses the tag line. Not a crash of
/// the library: the round-trip check allows OBJ to refuse exactly this.
#[test]
fn ply_nan_crease_sharpness_is_refused_by_obj_not_a_crash() {
    let ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
               property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
               element crease 1\nproperty int vertex1\nproperty int vertex2\n\
               property float sharpness\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 1 nan\n";
    assert!(reads(ply.as_bytes()));
    limitsurf_fuzz::ply(ply.as_bytes());
}

/// The cube with face 0 a hole, refined a level: `RefinementPlan::refine` leaves hole
/// faces out, so the refined mesh has 20 faces where the level's topology has 24. Broke
/// the `pipeline` target's face-count check, which now subtracts the holes.
#[test]
fn pipeline_refined_holes_are_left_out() {
    // scheme CC, λ byte, no rule overrides, 1 refine level with `uniform`, ring density
    // 1, no points; the cube; one edit: op 8 (hole), face byte, hole face 0.
    let bytes = [0, 0, 0, 1, 3, 0, 0, 0, 8, 0, 0];
    let case = limitsurf_fuzz::PipelineCase::decode(&bytes);
    assert_eq!((case.mesh.face_count(), case.refine_levels), (6, 1));
    assert_eq!(case.mesh.tags.holes, [0]);
    limitsurf_fuzz::pipeline(&bytes);
}

/// Found by `cargo fuzz run pipeline` (`fuzz/regressions/pipeline/
/// eval-second-derivatives-overflow-near-ev`, minimised to these 8 bytes): the cube under
/// `bounded:lambda=0.888`, evaluated at (face 0, u = 1e-300, v = 0), next to a valence-3
/// EV. The sample is 998 levels deep; du ≈ 3e248 and duu, duv, dvv are ±inf, because the
/// true derivatives grow without bound there (λ > ½) and the evaluator lets them overflow
/// (eval/sampling.rs). Broke the target's "every field finite" check, now relaxed below
/// depth 64 to position and normal, which this asserts.
#[test]
fn pipeline_derivatives_may_overflow_next_to_an_ev_position_and_normal_do_not() {
    use limitsurf::eval::{EvalOptions, Evaluator};
    let bytes = [0x0c, 0xc8, 0x1e, 0x00, 0x07, 0x04, 0x00, 0xfa];
    let case = limitsurf_fuzz::PipelineCase::decode(&bytes);
    assert_eq!(case.points[0], (0, 1e-300, 0.0));
    limitsurf_fuzz::pipeline(&bytes);
    let scheme = limitsurf::scheme::Bounded::new(case.lambda).unwrap();
    let surface = Evaluator::new(&case.mesh, &scheme, &EvalOptions::default()).unwrap();
    let s = surface.evaluate(0, 1e-300, 0.0).unwrap();
    assert!(s.depth > 64, "{s:?}");
    assert!(
        s.position.iter().chain(&s.normal).all(|x| x.is_finite()),
        "{s:?}"
    );
}
