//! Scheme files: the shipped examples reproduce the built-in schemes, files round-trip,
//! and bad files are refused with the culprit named.

use limitsurf::analysis::{
    export_scheme, load_scheme, parse_scheme_file, write_scheme_file, FileFormat,
};
use limitsurf::limit::LimitPlan;
use limitsurf::mesh::Topology;
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::{Bounded, CatmullClark, Reach, Scheme};
use std::path::{Path, PathBuf};

fn shipped(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../schemes")
        .join(name)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("limitsurf-schemes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Refined positions and limit normals of a few meshes with EVs of valence 3, 5–8.
fn run(scheme: &dyn Scheme) -> Vec<Vec<f64>> {
    run_on(scheme, false)
}

/// As [`run`]; `isolated` uses fans, whose single EV has a regular 2-ring at every level
/// (where rules of 2-ring reach apply everywhere the 1-ring rules do).
fn run_on(scheme: &dyn Scheme, isolated: bool) -> Vec<Vec<f64>> {
    let meshes = if isolated {
        vec![
            limitsurf::shapes::fan(3, 3),
            limitsurf::shapes::fan(5, 3),
            limitsurf::shapes::fan(8, 3),
        ]
    } else {
        vec![
            limitsurf::shapes::pole(5, 2),
            limitsurf::shapes::fan(8, 2),
            limitsurf::shapes::cube(),
            limitsurf::shapes::pole(7, 1),
        ]
    };
    let mut out = Vec::new();
    for mesh in meshes {
        let t = Topology::new(&mesh).unwrap();
        let options = RefineOptions::default();
        let plan = RefinementPlan::new(&t, scheme, 3, &options).unwrap();
        let p = plan.refine_positions(&mesh.positions).unwrap();
        let frame = LimitPlan::new(plan.topology(3), scheme, &options)
            .unwrap()
            .apply(&p)
            .unwrap();
        out.extend([p, frame.positions, frame.normals]);
    }
    out
}

fn assert_same(a: &[Vec<f64>], b: &[Vec<f64>], what: &str) {
    for (x, y) in a.iter().zip(b) {
        let d = x
            .iter()
            .zip(y)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max);
        assert!(d < 1e-12, "{what}: differs by {d:e}");
    }
}

#[test]
fn shipped_files_reproduce_the_built_in_schemes() {
    let (cc, reports) = load_scheme(&shipped("catmull-clark.toml")).unwrap();
    assert_eq!(
        reports.iter().map(|r| r.valence).collect::<Vec<_>>(),
        vec![3, 5, 6, 7, 8]
    );
    assert_same(&run(&cc), &run(&CatmullClark), "catmull-clark.toml");
    let (tuned, reports) = load_scheme(&shipped("bounded-0.8.toml")).unwrap();
    for r in &reports {
        assert!(
            (r.lambda - 0.8).abs() < 1e-10 && (r.mu - 0.64).abs() < 1e-10,
            "{r:?}"
        );
    }
    assert_same(
        &run(&tuned),
        &run(&Bounded::new(0.8).unwrap()),
        "bounded-0.8.toml",
    );
}

#[test]
fn shipped_files_are_regenerable() {
    for (file, scheme, name) in [
        (
            "catmull-clark.toml",
            Box::new(CatmullClark) as Box<dyn Scheme>,
            "catmull-clark-written-out",
        ),
        (
            "bounded-0.8.toml",
            Box::new(Bounded::new(0.8).unwrap()),
            "bounded-lambda-0.8",
        ),
    ] {
        let fresh = export_scheme(scheme.as_ref(), name, &[3, 5, 6, 7, 8], Reach::OneRing).unwrap();
        let path = scratch(file);
        write_scheme_file(&fresh, &path).unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            std::fs::read_to_string(shipped(file)).unwrap(),
            "{file}: regenerate with `limitsurf scheme export`"
        );
    }
}

#[test]
fn files_round_trip_in_both_formats_and_both_reaches() {
    let scheme = Bounded::new(0.9).unwrap();
    for reach in [Reach::OneRing, Reach::TwoRing] {
        let file = export_scheme(&scheme, "round-trip", &[3, 5, 7, 8], reach).unwrap();
        for ext in ["toml", "json"] {
            let path = scratch(&format!("rt-{reach:?}.{ext}"));
            write_scheme_file(&file, &path).unwrap();
            let text = std::fs::read_to_string(&path).unwrap();
            let back = parse_scheme_file(&text, FileFormat::of(&path).unwrap()).unwrap();
            assert_eq!(back, file, "{ext} {reach:?}");
            let (loaded, _) = load_scheme(&path).unwrap();
            let isolated = reach == Reach::TwoRing;
            let what = format!("{ext} {reach:?}");
            assert_same(
                &run_on(&loaded, isolated),
                &run_on(&scheme, isolated),
                &what,
            );
        }
    }
}

fn refused(text: &str, ext: &str) -> String {
    let path = scratch(&format!("bad-{}.{ext}", text.len()));
    std::fs::write(&path, text).unwrap();
    let e = load_scheme(&path).unwrap_err();
    assert!(e.is_user_error(), "{e}");
    e.to_string()
}

#[test]
fn bad_files_name_the_culprit() {
    let ok3 = "vertex = [0.4166666666666667, 0.16666666666666669, 0.16666666666666669, 0.16666666666666669, 0.027777777777777776, 0.027777777777777776, 0.027777777777777776]";
    let cases = [
        ("name = \"x\"\n[[valence]]\nn = 3\nvertex = [0.5, 0.5]\n", vec!["valence 3", "2 weights", "7 points"]),
        ("name = \"x\"\n[[valence]]\nn = 3\nvertex = [1, 1, 0, 0, 0, 0, 0]\n", vec!["valence 3", "sum to 2"]),
        ("name = \"x\"\n[[valence]]\nn = 4\n", vec!["valence 4", "regular"]),
        ("name = \"x\"\nfoo = 1\n", vec!["line 2", "foo"]),
        ("name = \"x\"\n[[valence]]\nn = 3\nvertex = [0.5,\n", vec!["line"]),
        ("name = \"x\"\nreach = \"three-ring\"\n[[valence]]\nn = 3\n", vec!["three-ring"]),
        ("name = \"x\"\n[[valence]]\nn = 3\nring_edges = []\n", vec!["two-ring"]),
        ("name = \"x\"\n[[valence]]\nn = 3\nsymmetric = true\nvertex = [0.4, 0.2, 0.15, 0.15, 0.03333333333333333, 0.03333333333333333, 0.03333333333333334]\n", vec!["symmetric", "vertex"]),
        ("name = \"x\"\n[[valence]]\nn = 3\nvertex = [3.0, -2.0, 0, 0, 0, 0, 0]\n", vec!["valence 3", "dominant eigenvalue"]),
    ];
    for (text, parts) in cases {
        let e = refused(text, "toml");
        for p in parts {
            assert!(e.contains(p), "{e:?} lacks {p:?} (file: {text})");
        }
    }
    let dup = format!("name = \"x\"\n[[valence]]\nn = 3\n{ok3}\n[[valence]]\nn = 3\n{ok3}\n");
    assert!(refused(&dup, "toml").contains("listed twice"));
    let json = refused(
        "{\"name\": \"x\",\n \"valence\": [ {\"n\": 3, \"vertex\": [1]} ]\n",
        "json",
    );
    assert!(json.contains("line"), "{json}");
    assert!(load_scheme(&scratch("x.yaml"))
        .unwrap_err()
        .to_string()
        .contains(".toml or .json"));
}
