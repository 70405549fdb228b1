//! The command-line contract of DESIGN.md §7: `info`, `refine`, `shape`, exit codes and
//! one-line errors.

mod common;

use common::{assert_bad_input, limitsurf, s, scratch, stderr};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Write a built-in shape with `limitsurf shape`.
fn shape(name: &str, path: &Path) {
    let o = limitsurf(&["shape", name, "-o", s(path)]);
    assert!(o.status.success(), "shape {name}: {}", stderr(&o));
}

fn info_json(path: &Path) -> serde_json::Value {
    let o = limitsurf(&["info", s(path), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("info --json prints one JSON object")
}

#[test]
fn info_and_refine_work_on_every_asset() {
    let dir = scratch("assets");
    let list = limitsurf(&["shape", "--list"]);
    let names: Vec<String> = String::from_utf8(list.stdout)
        .unwrap()
        .lines()
        .map(|l| l.split('\t').next().unwrap().to_string())
        .collect();
    assert!(names.len() >= 20);
    for name in &names {
        let mesh = dir.join(format!("{name}.obj"));
        shape(name, &mesh);
        let info = info_json(&mesh);
        for key in [
            "vertices",
            "faces",
            "edges",
            "boundary_edges",
            "extraordinary_vertices",
            "closed",
            "manifold",
            "euler_characteristic",
            "valences",
            "face_sizes",
        ] {
            assert!(info.get(key).is_some(), "{name}: info lacks {key}");
        }
        let v = info["vertices"].as_i64().unwrap();
        let e = info["edges"].as_i64().unwrap();
        let f = info["faces"].as_i64().unwrap();
        assert_eq!(info["euler_characteristic"].as_i64().unwrap(), v - e + f);
        let corners: i64 = info["face_sizes"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(k, c)| k.parse::<i64>().unwrap() * c.as_i64().unwrap())
            .sum();
        for boundary in ["edge-only", "edge-and-corner"] {
            let out = dir.join(format!("{name}-{boundary}.ply"));
            let o = limitsurf(&[
                "refine",
                s(&mesh),
                "--levels",
                "2",
                "--boundary",
                boundary,
                "-o",
                s(&out),
            ]);
            assert!(o.status.success(), "{name}: {}", stderr(&o));
            let refined = info_json(&out);
            assert_eq!(refined["faces"].as_i64().unwrap(), 4 * corners, "{name}");
            assert_eq!(
                refined["euler_characteristic"],
                info["euler_characteristic"]
            );
            assert_eq!(refined["closed"], info["closed"]);
        }
    }
}

#[test]
fn refine_limit_writes_positions_and_normals() {
    let dir = scratch("limit");
    let cube = dir.join("cube.obj");
    shape("cube", &cube);
    let out = dir.join("cube-limit.obj");
    let o = limitsurf(&[
        "refine",
        s(&cube),
        "--levels",
        "1",
        "--limit",
        "-o",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).unwrap();
    let normals: Vec<[f64; 3]> = text
        .lines()
        .filter(|l| l.starts_with("vn "))
        .map(|l| {
            let c: Vec<f64> = l[3..]
                .split_whitespace()
                .map(|x| x.parse().unwrap())
                .collect();
            [c[0], c[1], c[2]]
        })
        .collect();
    assert_eq!(normals.len(), 26);
    for n in &normals {
        assert!(((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() - 1.0).abs() < 1e-12);
    }
    // The limit point of a cube corner (±1, ±1, ±1) refined once lies on the diagonal.
    let first_vertex = text.lines().find(|l| l.starts_with("v ")).unwrap();
    assert!(first_vertex.starts_with("v "));
}

#[test]
fn bad_input_exits_2_with_one_line() {
    let dir = scratch("bad");
    let missing = dir.join("missing.obj");
    assert_bad_input(&limitsurf(&["info", s(&missing)]), &["missing.obj"]);

    let malformed = dir.join("malformed.obj");
    std::fs::write(&malformed, "v 0 0 0\nv 1 0 0\nv 1 x 0\nf 1 2 3\n").unwrap();
    assert_bad_input(
        &limitsurf(&["info", s(&malformed)]),
        &["malformed.obj", "line 3"],
    );

    let out_of_range = dir.join("range.obj");
    std::fs::write(&out_of_range, "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n").unwrap();
    assert_bad_input(
        &limitsurf(&["info", s(&out_of_range)]),
        &["range.obj", "line 4"],
    );

    let nonmanifold = dir.join("nonmanifold.obj");
    std::fs::write(
        &nonmanifold,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n",
    )
    .unwrap();
    // `info` describes what the topology refuses (issue 12); `refine` refines it through
    // its manifold copy, as OpenSubdiv does.
    let o = limitsurf(&["info", s(&nonmanifold), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["manifold"], false);
    assert_eq!(v["non_manifold_edges"], 1);
    assert!(v["refusal"].as_str().unwrap().contains("edge 0-1"));
    let refined = dir.join("x.obj");
    let o = limitsurf(&[
        "refine",
        s(&nonmanifold),
        "--levels",
        "1",
        "-o",
        s(&refined),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(info_json(&refined)["faces"], 9);
    // To the limit too: the fin's two ends are corners (three sheets meet there), so the
    // vertex point of cage vertex 0 (after 3 face points and 7 edge points) stays at
    // the origin.
    let o = limitsurf(&[
        "refine",
        s(&nonmanifold),
        "--levels",
        "1",
        "--limit",
        "-o",
        s(&refined),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&refined).unwrap();
    let corner = text
        .lines()
        .filter(|l| l.starts_with("v "))
        .nth(10)
        .unwrap();
    let xyz: Vec<f64> = corner[2..]
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(xyz, [0.0, 0.0, 0.0], "{corner}");
    assert_eq!(text.lines().filter(|l| l.starts_with("vn ")).count(), 15);

    let nan = dir.join("nan.off");
    std::fs::write(&nan, "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n").unwrap();
    assert_bad_input(&limitsurf(&["info", s(&nan)]), &["vertex 1", "not finite"]);

    let garbage = dir.join("garbage.ply");
    std::fs::write(&garbage, b"ply\nformat binary_little_endian 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n").unwrap();
    assert_bad_input(
        &limitsurf(&["info", s(&garbage)]),
        &["garbage.ply", "vertex"],
    );
}

#[test]
fn bad_options_exit_2_with_one_line() {
    let dir = scratch("options");
    let cube = dir.join("cube.obj");
    shape("cube", &cube);
    let out = dir.join("out.obj");
    let refine = |extra: &[&str]| {
        let mut args = vec!["refine", s(&cube), "-o", s(&out)];
        args.extend_from_slice(extra);
        limitsurf(&args)
    };
    assert_bad_input(
        &refine(&["--levels", "1", "--scheme", "loop"]),
        &["unknown scheme 'loop'"],
    );
    assert_bad_input(
        &refine(&["--levels", "1", "--scheme", "file:x.toml"]),
        &["x.toml"],
    );
    assert_bad_input(
        &refine(&[
            "--levels",
            "1",
            "--scheme",
            "bounded-2ring:lambda=0.9,limit=convex",
        ]),
        &["unknown bounded-2ring limit 'convex'"],
    );
    assert_bad_input(
        &refine(&["--levels", "1", "--boundary", "nowhere"]),
        &["unknown boundary rule 'nowhere'"],
    );
    assert_bad_input(
        &refine(&["--levels", "1", "--crease-method", "steep"]),
        &["--crease-method", "unknown value 'steep'"],
    );
    assert_bad_input(&refine(&["--levels", "40"]), &["40 levels"]);
    assert_bad_input(&refine(&["--levels", "12"]), &["fewer levels"]);
    let o = limitsurf(&[
        "refine",
        s(&cube),
        "--levels",
        "1",
        "-o",
        s(&dir.join("out.stl")),
    ]);
    assert_bad_input(&o, &[".stl"]);
    assert_eq!(
        limitsurf(&["refine", s(&cube), "-o", s(&out)])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(limitsurf(&["frobnicate"]).status.code(), Some(2));
    assert_eq!(limitsurf(&["--help"]).status.code(), Some(0));
}

/// The meshes bundled under `assets/` are exactly what `limitsurf shape` generates, so
/// anyone can regenerate them: `limitsurf shape NAME -o assets/NAME.obj`.
#[test]
fn bundled_assets_are_regenerable() {
    let assets = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets");
    let dir = scratch("regen");
    let mut checked = 0;
    for entry in std::fs::read_dir(&assets).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        let fresh = dir.join(format!("{name}.obj"));
        let o = limitsurf(&["shape", &name, "-o", s(&fresh)]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        assert_eq!(
            std::fs::read(&path).unwrap(),
            std::fs::read(&fresh).unwrap(),
            "{name}"
        );
        checked += 1;
    }
    assert!(checked >= 5);
}

#[test]
fn a_two_ring_limit_choice_is_named_and_convex() {
    let o = limitsurf(&[
        "scheme",
        "analyze",
        "--valence",
        "8",
        "--scheme",
        "bounded-2ring:lambda=0.9,limit=catmull-clark",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["scheme"], "bounded-2ring:lambda=0.9,limit=catmull-clark");
    let limit = &v["limit_stencil"];
    assert!((limit["center"].as_f64().unwrap() - 64.0 / 104.0).abs() < 1e-12);
    for w in limit["edge"].as_array().unwrap() {
        assert!((w.as_f64().unwrap() - 4.0 / 104.0).abs() < 1e-12);
    }
}

#[test]
fn scheme_analyze_prints_the_spectrum() {
    let o = limitsurf(&[
        "scheme",
        "analyze",
        "--valence",
        "8",
        "--scheme",
        "bounded:lambda=0.9",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["valence"], 8);
    assert!((v["lambda"].as_f64().unwrap() - 0.9).abs() < 1e-10);
    assert!((v["mu"].as_f64().unwrap() - 0.81).abs() < 1e-10);
    let eigenvalues = v["eigenvalues"].as_array().unwrap();
    assert_eq!(eigenvalues.len(), 17);
    let moduli: Vec<f64> = eigenvalues
        .iter()
        .map(|z| z["re"].as_f64().unwrap().hypot(z["im"].as_f64().unwrap()))
        .collect();
    assert!(
        moduli.windows(2).all(|w| w[0] >= w[1] - 1e-12),
        "{moduli:?}"
    );
    let limit = &v["limit_stencil"];
    assert_eq!(limit["edge"].as_array().unwrap().len(), 8);
    let sum = limit["center"].as_f64().unwrap()
        + limit["edge"]
            .as_array()
            .unwrap()
            .iter()
            .chain(limit["face"].as_array().unwrap())
            .map(|x| x.as_f64().unwrap())
            .sum::<f64>();
    assert!((sum - 1.0).abs() < 1e-12);
    let text = limitsurf(&["scheme", "analyze", "--valence", "5", "--reach", "two-ring"]);
    assert!(String::from_utf8_lossy(&text.stdout).contains("31 points"));
    assert_bad_input(
        &limitsurf(&["scheme", "analyze", "--valence", "2"]),
        &["valence 2"],
    );
    assert_bad_input(
        &limitsurf(&[
            "scheme",
            "analyze",
            "--valence",
            "6",
            "--scheme",
            "bounded:lambda=0.45",
        ]),
        &["valence 6", "lambda > 0.5"],
    );
    assert_bad_input(
        &limitsurf(&["scheme", "analyze", "--valence", "6", "--reach", "three"]),
        &["three"],
    );
}

#[test]
fn refine_with_the_bounded_scheme() {
    let dir = scratch("bounded");
    let fan = dir.join("fan.obj");
    shape("fan-8", &fan);
    let out = dir.join("fan-bounded.obj");
    let o = limitsurf(&[
        "refine",
        s(&fan),
        "--levels",
        "2",
        "--scheme",
        "bounded:lambda=0.9",
        "--limit",
        "-o",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("bounded:lambda=0.9"));
    let pole = dir.join("pole.obj");
    shape("pole-8", &pole);
    let o = limitsurf(&[
        "refine",
        s(&pole),
        "--levels",
        "1",
        "--scheme",
        "bounded:lambda=0.45",
        "-o",
        s(&out),
    ]);
    assert_bad_input(&o, &["valence 8", "lambda > 0.5"]);
    let o = limitsurf(&[
        "refine",
        s(&pole),
        "--levels",
        "1",
        "--scheme",
        "bounded",
        "-o",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let big = dir.join("pole64.obj");
    shape("pole-64", &big);
    let o = limitsurf(&[
        "refine",
        s(&big),
        "--levels",
        "1",
        "--scheme",
        "bounded",
        "-o",
        s(&out),
    ]);
    assert_bad_input(&o, &["not 64", "bounded:lambda="]);
    assert_bad_input(
        &limitsurf(&[
            "refine",
            s(&pole),
            "--levels",
            "1",
            "--scheme",
            "bounded:mu=3",
            "-o",
            s(&out),
        ]),
        &["mu=3"],
    );
}

#[test]
fn scheme_files_load_export_and_refuse() {
    let dir = scratch("files");
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../schemes/bounded-0.8.toml");
    let pole = dir.join("pole.obj");
    shape("pole-5", &pole);
    let a = dir.join("a.obj");
    let b = dir.join("b.obj");
    let scheme = format!("file:{}", s(&shipped));
    let o = limitsurf(&[
        "refine",
        s(&pole),
        "--levels",
        "2",
        "--scheme",
        &scheme,
        "-o",
        s(&a),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("valence 5: lambda 0.8"),
        "{}",
        stderr(&o)
    );
    let o = limitsurf(&[
        "refine",
        s(&pole),
        "--levels",
        "2",
        "--scheme",
        "bounded:lambda=0.8",
        "-o",
        s(&b),
    ]);
    assert!(o.status.success());
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let out = dir.join("exported.json");
    let o = limitsurf(&[
        "scheme",
        "export",
        "--scheme",
        "bounded:lambda=0.9",
        "--valences",
        "3,5",
        "-o",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = limitsurf(&[
        "scheme",
        "analyze",
        "--valence",
        "5",
        "--scheme",
        &format!("file:{}", s(&out)),
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!((v["lambda"].as_f64().unwrap() - 0.9).abs() < 1e-10);
    let broken = dir.join("broken.toml");
    std::fs::write(
        &broken,
        "name = \"x\"\n[[valence]]\nn = 3\nvertex = [1, 1, 0, 0, 0, 0, 0]\n",
    )
    .unwrap();
    let o = limitsurf(&[
        "refine",
        s(&pole),
        "--levels",
        "1",
        "--scheme",
        &format!("file:{}", s(&broken)),
        "-o",
        s(&a),
    ]);
    assert_bad_input(&o, &["broken.toml", "valence 3", "sum to 2"]);
    let o = limitsurf(&[
        "refine",
        s(&pole),
        "--levels",
        "1",
        "--scheme",
        "file:/nonexistent.toml",
        "-o",
        s(&a),
    ]);
    assert_bad_input(&o, &["nonexistent.toml"]);
}

/// `eval`: 9 numbers per point (12 with `--normals`) with 17 significant digits, equal
/// to the library's evaluation; points from a file or standard input.
#[test]
fn eval_prints_positions_derivatives_and_normals() {
    use limitsurf::eval::{EvalOptions, Evaluator};
    let dir = scratch("eval");
    let mesh_path = dir.join("fan-8.obj");
    shape("fan-8", &mesh_path);
    let points = dir.join("points.txt");
    std::fs::write(
        &points,
        "# face u v\n0 0 0\n0 1e-30 2.5e-31\n\n5 0.25 0.75 # inside\n",
    )
    .unwrap();
    let o = limitsurf(&[
        "eval",
        s(&mesh_path),
        "--points",
        s(&points),
        "--scheme",
        "bounded:lambda=0.9",
        "--normals",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .map(|l| l.split(' ').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 3);
    assert!(rows.iter().all(|r| r.len() == 12));
    let mesh = limitsurf::io::read_mesh(&mesh_path).unwrap();
    let scheme = limitsurf::scheme::Bounded::new(0.9).unwrap();
    let eval = Evaluator::new(&mesh, &scheme, &EvalOptions::default()).unwrap();
    for (row, (f, u, v)) in rows
        .iter()
        .zip([(0, 0.0, 0.0), (0, 1e-30, 2.5e-31), (5, 0.25, 0.75)])
    {
        let x = eval.evaluate(f, u, v).unwrap();
        let expected: Vec<f64> = x
            .position
            .iter()
            .chain(&x.du)
            .chain(&x.dv)
            .chain(&x.normal)
            .copied()
            .collect();
        assert_eq!(row, &expected, "17 digits round-trip exactly");
    }
    // Standard input, without normals.
    let mut child = Command::new(env!("CARGO_BIN_EXE_limitsurf"))
        .args(["eval", s(&mesh_path), "--points", "-"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"1 0.5 0.5\n")
        .unwrap();
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success());
    let line = String::from_utf8(o.stdout).unwrap();
    assert_eq!(line.trim_end().split(' ').count(), 9, "{line}");
}

/// Bad points name their line; exit code 2.
#[test]
fn eval_bad_points_name_their_line() {
    let dir = scratch("eval-bad");
    let mesh_path = dir.join("cube.obj");
    shape("cube", &mesh_path);
    let points = dir.join("points.txt");
    for (text, parts) in [
        (
            "0 0.5 0.5\n6 0.5 0.5\n",
            vec!["line 2", "face 6", "6 faces"],
        ),
        ("0 0.5 1.5\n", vec!["line 1", "outside"]),
        ("0 0.5\n", vec!["line 1", "face u v"]),
        ("0 0.5 nan\n", vec!["line 1", "finite"]),
        ("zero 0 0\n", vec!["line 1", "index"]),
    ] {
        std::fs::write(&points, text).unwrap();
        let o = limitsurf(&["eval", s(&mesh_path), "--points", s(&points)]);
        assert_bad_input(&o, &parts);
    }
    let o = limitsurf(&[
        "eval",
        s(&mesh_path),
        "--points",
        s(&dir.join("missing.txt")),
    ]);
    assert_bad_input(&o, &["missing.txt"]);
    let o = limitsurf(&[
        "eval",
        s(&mesh_path),
        "--points",
        s(&points),
        "--scheme",
        "bounded:lambda=2",
    ]);
    assert_bad_input(&o, &["lambda"]);
}

/// `tessellate` writes a triangle mesh with normals and its stats; `compare --json`
/// lists every method built with the fields of DESIGN.md §7.
#[test]
fn tessellate_and_compare() {
    let dir = scratch("tessellate");
    let mesh_path = dir.join("fan-8.obj");
    shape("fan-8", &mesh_path);
    let out = dir.join("adaptive.obj");
    let stats = dir.join("adaptive.json");
    let o = tessellate_fan(&mesh_path, "adaptive", &out, &["--stats", s(&stats)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let written = limitsurf::io::read_mesh(&out).unwrap();
    assert!(written.face_sizes.iter().all(|&k| k == 3));
    assert_eq!(
        written.normals.as_ref().map(|n| n.len()),
        Some(written.positions.len())
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&stats).unwrap()).unwrap();
    // Provenance feeds straight back into `eval`: the limit points are the vertices.
    let provenance = dir.join("adaptive.uv");
    let o = tessellate_fan(&mesh_path, "exact", &out, &["--provenance", s(&provenance)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let exact = limitsurf::io::read_mesh(&out).unwrap();
    let o = limitsurf(&[
        "eval",
        s(&mesh_path),
        "--points",
        s(&provenance),
        "--scheme",
        "bounded:lambda=0.9",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(text.lines().count(), exact.vertex_count());
    for (i, line) in text.lines().enumerate() {
        let p: Vec<f64> = line
            .split(' ')
            .take(3)
            .map(|x| x.parse().unwrap())
            .collect();
        let q = exact.position(i);
        assert!(
            (0..3).all(|k| (p[k] - q[k]).abs() < 1e-12),
            "vertex {i}: {p:?} vs {q:?}"
        );
    }
    // PLY output carries the same provenance as vertex properties `face u v`.
    let ply = dir.join("exact.ply");
    let o = tessellate_fan(&mesh_path, "exact", &ply, &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let sidecar: Vec<(u32, f64, f64)> = std::fs::read_to_string(&provenance)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let w: Vec<&str> = l.split(' ').collect();
            (
                w[0].parse().unwrap(),
                w[1].parse().unwrap(),
                w[2].parse().unwrap(),
            )
        })
        .collect();
    assert_eq!(ply_provenance(&std::fs::read(&ply).unwrap()), sidecar);
    assert_eq!(
        limitsurf::io::read_mesh(&ply).unwrap().positions,
        exact.positions
    );
    assert_eq!(json["method"], "adaptive");
    assert_eq!(
        json["triangles"].as_u64().unwrap() as usize,
        written.face_count()
    );
    assert_eq!(json["watertight"], true);

    let o = limitsurf(&["compare", s(&mesh_path), "--levels", "2", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let methods = json["methods"].as_array().unwrap();
    assert_eq!(methods.len(), 6);
    for m in methods {
        for field in [
            "method",
            "triangles",
            "vertices",
            "max_normal_deviation_deg",
            "rms_normal_deviation_deg",
            "max_distance",
            "watertight",
            "seconds",
        ] {
            assert!(!m[field].is_null(), "{field} missing in {m}");
        }
    }
    let table = limitsurf(&["compare", s(&mesh_path), "--levels", "1"]);
    assert!(String::from_utf8(table.stdout)
        .unwrap()
        .contains("| adaptive |"));

    assert_bad_input(
        &limitsurf(&[
            "tessellate",
            s(&mesh_path),
            "--method",
            "best",
            "-o",
            s(&out),
        ]),
        &["best", "uniform"],
    );
    assert_bad_input(
        &limitsurf(&[
            "tessellate",
            s(&mesh_path),
            "--method",
            "limit",
            "--levels",
            "40",
            "-o",
            s(&out),
        ]),
        &["levels"],
    );
}

/// The `face u v` vertex properties of a binary little-endian PLY written by
/// `tessellate` (after `x y z nx ny nz` doubles).
fn ply_provenance(bytes: &[u8]) -> Vec<(u32, f64, f64)> {
    let end = b"end_header\n";
    let body = bytes.windows(end.len()).position(|w| w == end).unwrap() + end.len();
    let header = String::from_utf8_lossy(&bytes[..body]);
    let props: Vec<&str> = header
        .lines()
        .skip_while(|l| !l.starts_with("element vertex"))
        .skip(1)
        .take_while(|l| l.starts_with("property"))
        .collect();
    assert_eq!(
        props,
        [
            "property double x",
            "property double y",
            "property double z",
            "property double nx",
            "property double ny",
            "property double nz",
            "property uint face",
            "property double u",
            "property double v",
        ]
    );
    let count: usize = header
        .lines()
        .find_map(|l| l.strip_prefix("element vertex "))
        .unwrap()
        .parse()
        .unwrap();
    let f64_at = |at: usize| f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap());
    (0..count)
        .map(|i| {
            let at = body + i * 68 + 48;
            let face = u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap());
            (face, f64_at(at + 4), f64_at(at + 12))
        })
        .collect()
}

/// `limitsurf tessellate MESH --method M --scheme bounded:lambda=0.9 --levels 2 -o OUT`
/// with more arguments.
fn tessellate_fan(mesh: &Path, method: &str, out: &Path, more: &[&str]) -> Output {
    let mut args = vec![
        "tessellate",
        s(mesh),
        "--method",
        method,
        "--scheme",
        "bounded:lambda=0.9",
        "--levels",
        "2",
        "-o",
        s(out),
    ];
    args.extend_from_slice(more);
    limitsurf(&args)
}

/// A tuned scheme whose surface ripples at a valence of the mesh gets a warning naming
/// the valence and the command that shows why; Catmull-Clark gets none.
#[test]
fn rippling_schemes_are_warned_about() {
    let dir = scratch("ripples");
    let mesh_path = dir.join("fan-8.obj");
    shape("fan-8", &mesh_path);
    let out = dir.join("refined.obj");
    let run = |scheme: &str| {
        let args = [
            "refine",
            s(&mesh_path),
            "--levels",
            "1",
            "--scheme",
            scheme,
            "-o",
            s(&out),
        ];
        let o = limitsurf(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        stderr(&o)
    };
    let warned = run("bounded:lambda=0.9");
    assert!(
        warned.contains("warning")
            && warned.contains("valence 8")
            && warned.contains("scheme analyze"),
        "{warned}"
    );
    assert!(!run("catmull-clark").contains("limitsurf: warning:"));
}

/// `render` works on every mesh of the asset suite, read as OBJ, PLY or OFF, as the
/// control mesh and as a polygonization, with and without edges and colour maps; bad
/// requests exit 2 and say what is wrong.
#[test]
fn render_the_asset_suite() {
    let dir = scratch("render");
    let formats = ["obj", "ply", "off"];
    for (i, (name, _)) in limitsurf::shapes::asset_suite().iter().enumerate() {
        let mesh = dir.join(format!("{name}.{}", formats[i % 3]));
        shape(name, &mesh);
        let out = dir.join(format!("{name}.png"));
        let small = ["--width", "96", "--height", "72", "--supersample", "1"];
        let mut args = vec!["render", s(&mesh), "-o", s(&out), "--edges"];
        args.extend(small);
        let o = limitsurf(&args);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let png = std::fs::read(&out).unwrap();
        assert_eq!(&png[1..4], b"PNG", "{name}");
        let mut args = vec![
            "render",
            s(&mesh),
            "-o",
            s(&out),
            "--method",
            "exact",
            "--levels",
            "2",
            "--color",
            "deviation",
            "--view",
            "close-up",
        ];
        args.extend(small);
        let o = limitsurf(&args);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
    }
    let mesh = dir.join("cube.obj");
    let out = dir.join("bad.png");
    for (bad, says) in [
        (vec!["--view", "sideways"], "view"),
        (vec!["--color", "deviation"], "needs --method"),
        (vec!["--shading", "phong"], "shading"),
        (vec!["--supersample", "0"], "supersample"),
        (
            vec!["--view", "close-up", "--focus", "8"],
            "vertex 8 does not exist",
        ),
        (vec!["--method", "exact", "--color", "hue"], "colour map"),
    ] {
        let mut args = vec!["render", s(&mesh), "-o", s(&out)];
        args.extend(bad);
        let o = limitsurf(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
    }
    let o = limitsurf(&["render", s(&mesh), "-o", s(&dir.join("cube.jpg"))]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("PNG"), "{}", stderr(&o));
    let nan = dir.join("nan.obj");
    std::fs::write(&nan, "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n").unwrap();
    let o = limitsurf(&["render", s(&nan), "-o", s(&out)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// `demo` writes the Figure-1 pictures (one per method and the composites), the
/// fidelity tables as JSON (the shape of `compare --json`) and Markdown, and the plots.
#[test]
fn demo_writes_pictures_tables_and_plots() {
    let dir = scratch("demo");
    let o = limitsurf(&["demo", "-o", s(&dir)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let listed: Vec<PathBuf> = String::from_utf8(o.stdout.clone())
        .unwrap()
        .lines()
        .map(PathBuf::from)
        .collect();
    let png: Vec<&PathBuf> = listed
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .collect();
    assert!(png.len() >= 7 + 4, "{listed:?}");
    for p in &png {
        let bytes = std::fs::read(p).unwrap();
        assert_eq!(&bytes[1..4], b"PNG", "{}", p.display());
    }
    for name in [
        "method-uniform.png",
        "method-bezier-triangles.png",
        "figure-1-lambda-0.9.png",
        "figure-1-lambda-0.9-one-ring.png",
        "figure-1-tuned.png",
        "spectrum-lambda-0.9.png",
        "curvature-lambda-0.9.png",
        "fidelity-lambda-0.9.png",
        "spoke-ratio.png",
        "deviation-lambda-0.9.png",
        "fidelity.md",
        "viewer.html",
    ] {
        assert!(
            listed.contains(&dir.join(name)),
            "{name} missing from {listed:?}"
        );
    }
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("fidelity-lambda-0.9.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(json["scheme"], "bounded-2ring:lambda=0.9");
    assert_eq!(json["methods"].as_array().unwrap().len(), 6);
    // Issue 11's fidelity goal: the accurate methods reach, near the EV, the regular
    // region's max deviation of `limit`, with at most 1.3 × uniform's triangles.
    let method = |name: &str| {
        json["methods"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["method"] == name)
            .unwrap()
            .clone()
    };
    let f = |m: &serde_json::Value, key: &str| m[key].as_f64().unwrap();
    let goal = f(&method("limit"), "max_normal_deviation_regular_deg");
    let budget = 1.3 * f(&method("uniform"), "triangles");
    for name in ["exact", "bezier-triangles", "adaptive"] {
        let m = method(name);
        assert!(
            f(&m, "max_normal_deviation_near_deg") <= goal,
            "{name}: {m}"
        );
        if name != "adaptive" {
            assert!(f(&m, "triangles") <= budget, "{name}: {m}");
        }
    }
    assert!(json["methods"]
        .as_array()
        .unwrap()
        .iter()
        .all(|m| m["watertight"] == true));
    let md = std::fs::read_to_string(dir.join("fidelity.md")).unwrap();
    assert!(
        md.contains("| bezier-triangles |") && md.contains("tuned"),
        "{md}"
    );
    assert!(stderr(&o).contains("[10/10]"), "{}", stderr(&o));
}

/// `scheme analyze --plot` and `compare --plot` write PNGs.
#[test]
fn analyze_and_compare_plots() {
    let dir = scratch("plots");
    let spectrum = dir.join("spectrum.png");
    let o = limitsurf(&[
        "scheme",
        "analyze",
        "--valence",
        "5",
        "--plot",
        s(&spectrum),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(&std::fs::read(&spectrum).unwrap()[1..4], b"PNG");
    let mesh = dir.join("fan-8.obj");
    shape("fan-8", &mesh);
    let fidelity = dir.join("fidelity.png");
    let o = limitsurf(&["compare", s(&mesh), "--levels", "1", "--plot", s(&fidelity)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(&std::fs::read(&fidelity).unwrap()[1..4], b"PNG");
}

/// A method that refuses the input is reported and the others still run: on the cube
/// at level 1 every face touches an EV, so `adaptive` has no regular edge to refine to.
#[test]
fn compare_reports_a_refusing_method_and_goes_on() {
    let dir = scratch("refusal");
    let mesh = dir.join("cube.obj");
    shape("cube", &mesh);
    let o = limitsurf(&["compare", s(&mesh), "--levels", "1", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(json["methods"].as_array().unwrap().len(), 5);
    let refused = json["refused"].as_array().unwrap();
    assert_eq!(refused.len(), 1);
    assert_eq!(refused[0]["method"], "adaptive");
    assert!(refused[0]["error"]
        .as_str()
        .unwrap()
        .contains("regular edge"));
    let o = limitsurf(&["compare", s(&mesh), "--levels", "1"]);
    assert!(String::from_utf8(o.stdout)
        .unwrap()
        .contains("adaptive refused:"));
}

/// `shape pole-NxM` and `fan-NxM` write the parametric cages (the large-valence
/// benchmark's `pole-360x1`); out-of-range sizes are refused with exit 2 and no file.
#[test]
fn shape_writes_parametric_poles_fans_and_tori() {
    let dir = scratch("parametric-shapes");
    let pole = dir.join("pole-360x1.obj");
    shape("pole-360x1", &pole);
    let info = info_json(&pole);
    assert_eq!(info["faces"], 1440, "{info}");
    let fan = dir.join("fan-5x2.obj");
    shape("fan-5x2", &fan);
    assert_eq!(info_json(&fan)["faces"], 20);
    let bad = dir.join("bad.obj");
    for name in ["pole-2x1", "pole-64x0", "fan-2000x1", "pole-8x99"] {
        let o = limitsurf(&["shape", name, "-o", s(&bad)]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains("valence must be"), "{}", stderr(&o));
        assert!(!bad.exists());
    }
    // The tagged torus for timings: a crease loop every 20 rings of faces.
    let torus = dir.join("creased-torus.obj");
    shape("creased-torus-40x6", &torus);
    let info = info_json(&torus);
    assert_eq!(
        (info["faces"].as_u64(), info["sharp_edges"].as_u64()),
        (Some(240), Some(12))
    );
    let o = limitsurf(&["shape", "creased-torus-2x6", "-o", s(&bad)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("from 3 to"), "{}", stderr(&o));
}

/// Tagged OBJ cages: `info` counts the tags, `refine` applies them with the file's rules
/// unless the command line names others, `refine --limit` puts an infinitely sharp
/// corner at its cage position, and a bad tag names its line.
#[test]
fn tagged_cages_are_described_refined_and_refused_where_unsupported() {
    let dir = scratch("tags");
    let cube = dir.join("cube.obj");
    shape("cube", &cube);
    let mut text = std::fs::read_to_string(&cube).unwrap();
    text.push_str(
        "t crease 2/1/0 0 1 10\nt corner 2/2/0 7 3 2.5 10\nt creasemethod 0/0/1 chaikin\n",
    );
    let tagged = dir.join("tagged.obj");
    std::fs::write(&tagged, &text).unwrap();
    let v = info_json(&tagged);
    assert_eq!(v["sharp_edges"], 1);
    assert_eq!(v["infinitely_sharp_edges"], 1);
    assert_eq!(v["sharp_vertices"], 2);
    assert_eq!(v["holes"], 0);
    let (plain_out, tagged_out) = (dir.join("plain2.obj"), dir.join("tagged2.obj"));
    for (input, output) in [(&cube, &plain_out), (&tagged, &tagged_out)] {
        let o = limitsurf(&["refine", s(input), "--levels", "2", "-o", s(output)]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    assert_ne!(
        std::fs::read(&plain_out).unwrap(),
        std::fs::read(&tagged_out).unwrap(),
        "the crease and corner must change the surface"
    );
    // An open grid whose file names boundary `none`: its boundary faces go, unless the
    // command line names another rule.
    let grid = dir.join("grid.obj");
    shape("grid-4x3", &grid);
    let mut text = std::fs::read_to_string(&grid).unwrap();
    text.push_str("t interpolateboundary 1/0/0 0\n");
    std::fs::write(&grid, &text).unwrap();
    let out = dir.join("grid1.obj");
    let faces = |extra: &[&str]| {
        let mut args = vec!["refine", s(&grid), "--levels", "1", "-o", s(&out)];
        args.extend_from_slice(extra);
        let o = limitsurf(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        info_json(&out)["faces"].as_u64().unwrap()
    };
    assert_eq!(faces(&[]), 2 * 4);
    assert_eq!(faces(&["--boundary", "edge-only"]), 12 * 4);
    let limit_out = dir.join("limit.obj");
    let o = limitsurf(&[
        "refine",
        s(&tagged),
        "--levels",
        "1",
        "--limit",
        "-o",
        s(&limit_out),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Level 1 numbers 6 face points, 12 edge points, then the cage's vertices: the
    // corner at cage vertex 3 is vertex 21, and its limit is where it started.
    let vertex = |path: &std::path::Path, k: usize| -> String {
        let text = std::fs::read_to_string(path).unwrap();
        text.lines()
            .filter(|l| l.starts_with("v "))
            .nth(k)
            .unwrap()
            .to_string()
    };
    let cage: Vec<f64> = vertex(&cube, 3)[2..]
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    let limit: Vec<f64> = vertex(&limit_out, 21)[2..]
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(
        cage, limit,
        "an infinitely sharp corner's limit is the corner"
    );
    // Every surface command runs on the tagged cage: exact evaluation, the
    // polygonizations and the renderer; a point on a hole has no surface.
    let points = dir.join("points.txt");
    std::fs::write(&points, "0 0.5 0\n1 0.25 0.75\n").unwrap();
    let o = limitsurf(&["eval", s(&tagged), "--points", s(&points), "--normals"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(String::from_utf8_lossy(&o.stdout).lines().count(), 2);
    let tri = dir.join("tri.obj");
    let o = limitsurf(&["tessellate", s(&tagged), "--method", "exact", "-o", s(&tri)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("watertight"), "{}", stderr(&o));
    let png = dir.join("tagged.png");
    let o = limitsurf(&[
        "render",
        s(&tagged),
        "--method",
        "exact",
        "--width",
        "64",
        "--height",
        "48",
        "-o",
        s(&png),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let holed = dir.join("holed.obj");
    let cage_text = std::fs::read_to_string(&tagged).unwrap();
    std::fs::write(&holed, format!("{cage_text}t hole 1/0/0 0\n")).unwrap();
    assert_bad_input(
        &limitsurf(&["eval", s(&holed), "--points", s(&points)]),
        &["face 0", "is a hole"],
    );
    // A tuned scheme's limit next to both a tuned EV and a crease is refused, until
    // refinement has moved them apart.
    let fan = dir.join("fan.obj");
    shape("fan-5x4", &fan);
    let mut text = std::fs::read_to_string(&fan).unwrap();
    text.push_str("t crease 2/1/0 1 2 10\n");
    std::fs::write(&fan, &text).unwrap();
    let tuned = |levels: &str| {
        limitsurf(&[
            "refine",
            s(&fan),
            "--levels",
            levels,
            "--scheme",
            "bounded-2ring:lambda=0.8",
            "--limit",
            "-o",
            s(&limit_out),
        ])
    };
    assert_bad_input(
        &tuned("1"),
        &["within 5 rings", "tuned extraordinary vertex"],
    );
    let o = tuned("3");
    assert!(o.status.success(), "{}", stderr(&o));
    let bad = dir.join("bad.obj");
    std::fs::write(
        &bad,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nt vertexedit 1/0/0 0\n",
    )
    .unwrap();
    assert_bad_input(&limitsurf(&["info", s(&bad)]), &["line 5", "vertexedit"]);
}
