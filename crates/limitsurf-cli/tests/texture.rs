//! Texture coordinates on the command line: `refine`, `eval --texture` and `--fvar`.

mod common;

use common::{assert_bad_input, limitsurf, s, scratch, stderr};
use std::path::Path;

/// A 2 x 2 grid whose UVs split into two islands along its middle column of edges.
const SEAM_OBJ: &str = "\
v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0.3\nv 2 1 0\nv 0 2 0\nv 1 2 0\nv 2 2 0\n\
vt 0 0\nvt 0.5 0\nvt 0 0.5\nvt 0.5 0.5\nvt 0.6 0\nvt 1 0\nvt 0.6 0.5\nvt 1 0.5\n\
vt 0 1\nvt 0.5 1\nvt 0.6 1\nvt 1 1\n\
f 1/1 2/2 5/4 4/3\nf 2/5 3/6 6/8 5/7\nf 4/3 5/4 8/10 7/9\nf 5/7 6/8 9/12 8/11\n";

fn seam_cage(dir: &Path) -> std::path::PathBuf {
    let path = dir.join("seam.obj");
    std::fs::write(&path, SEAM_OBJ).expect("write cage");
    path
}

#[test]
fn refine_writes_texture_coordinates_per_corner() {
    let dir = scratch("texture-refine");
    let cage = seam_cage(&dir);
    for (fvar, limit) in [("none", false), ("boundaries", true), ("all", false)] {
        let out = dir.join(format!("refined-{fvar}.obj"));
        let mut args = vec!["refine", s(&cage), "-n", "2", "--fvar", fvar, "-o", s(&out)];
        if limit {
            args.push("--limit");
        }
        let o = limitsurf(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let text = std::fs::read_to_string(&out).expect("output");
        let mesh = limitsurf::io::read_obj(&text).expect("reads back");
        let uvs = mesh.uvs.clone().expect("texture coordinates written");
        assert_eq!(uvs.indices.len(), mesh.face_vertices.len());
        assert_eq!(mesh.face_count(), 64);
        // The seam stays a seam: values at u = 0.5 and u = 0.6 both exist.
        let us: Vec<f64> = uvs.values.chunks(2).map(|p| p[0]).collect();
        assert!(us.iter().any(|&u| (u - 0.5).abs() < 1e-12), "{fvar}");
        assert!(us.iter().any(|&u| (u - 0.6).abs() < 1e-12), "{fvar}");
    }
}

#[test]
fn eval_prints_texture_coordinates_and_derivatives() {
    let dir = scratch("texture-eval");
    let cage = seam_cage(&dir);
    let points = dir.join("points.txt");
    std::fs::write(&points, "0 0.5 0.5\n1 0.25 0.75\n").expect("points");
    let o = limitsurf(&[
        "eval",
        s(&cage),
        "-p",
        s(&points),
        "--texture",
        "--fvar",
        "none",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).expect("utf-8");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .map(|l| l.split(' ').map(|x| x.parse().expect("number")).collect())
        .collect();
    assert_eq!(rows.len(), 2);
    assert!(rows.iter().all(|r| r.len() == 15));
    // OpenSubdiv's face-varying patch of face 0 at (0.5, 0.5) under `none` gives
    // (0.25, 0.25347222222222221) (osd_oracle fvar, tests/osd_face_varying.rs).
    assert!(
        (rows[0][9] - 0.25).abs() < 1e-12 && (rows[0][10] - 0.253_472_222_222_222_2).abs() < 1e-12
    );
}

#[test]
fn texture_options_are_checked() {
    let dir = scratch("texture-bad");
    let cage = seam_cage(&dir);
    let out = dir.join("x.obj");
    let o = limitsurf(&[
        "refine",
        s(&cage),
        "-n",
        "1",
        "--fvar",
        "linear",
        "-o",
        s(&out),
    ]);
    assert_bad_input(&o, &["--fvar", "unknown value 'linear'", "corners-plus1"]);
    let plain = dir.join("plain.obj");
    std::fs::write(&plain, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").expect("write");
    let points = dir.join("p.txt");
    std::fs::write(&points, "0 0.5 0.5\n").expect("points");
    let o = limitsurf(&["eval", s(&plain), "-p", s(&points), "--texture"]);
    assert_bad_input(&o, &["no texture coordinates"]);
    let mixed = dir.join("mixed.obj");
    std::fs::write(
        &mixed,
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1 3 4\n",
    )
    .expect("write");
    let o = limitsurf(&["refine", s(&mixed), "-n", "1", "-o", s(&out)]);
    assert_bad_input(&o, &["line 7", "texture coordinates"]);
    let nan = dir.join("nan.obj");
    std::fs::write(
        &nan,
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt nan 0\nf 1/1 2/1 3/1 4/1\n",
    )
    .expect("write");
    let o = limitsurf(&["refine", s(&nan), "-n", "1", "-o", s(&out)]);
    assert_bad_input(&o, &["texture coordinate 0", "finite"]);
    assert!(!out.exists(), "a failed refine leaves no output");
}

#[test]
fn tessellate_writes_texture_coordinates_in_every_format() {
    let dir = scratch("texture-tessellate");
    let cage = seam_cage(&dir);
    for ext in ["obj", "ply"] {
        let out = dir.join(format!("t.{ext}"));
        let o = limitsurf(&[
            "tessellate",
            s(&cage),
            "--method",
            "exact",
            "-n",
            "2",
            "-o",
            s(&out),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let mesh = limitsurf::io::read_mesh(&out).expect("reads back");
        let uvs = mesh.uvs.expect("texture coordinates written");
        assert_eq!(uvs.indices.len(), mesh.face_vertices.len(), "{ext}");
        assert!(uvs.values.iter().all(|x| x.is_finite()), "{ext}");
    }
    let out = dir.join("t.off");
    let o = limitsurf(&["tessellate", s(&cage), "--method", "exact", "-o", s(&out)]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("texture coordinates"), "{}", stderr(&o));
    assert!(!out.exists());
}
