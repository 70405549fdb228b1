//! Nothing lost: a failing command leaves every existing file as it was, an output
//! never replaces an input without `--force`, and writing to standard output fails
//! with a message (a full device) or quietly (a closed pipe), never with a panic.

mod common;

use common::{assert_bad_input, limitsurf, s, scratch, stderr};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// Run with standard output sent to `/dev/full`.
fn to_full_device(args: &[&str]) -> Output {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    Command::new(env!("CARGO_BIN_EXE_limitsurf"))
        .args(args)
        .stdout(full)
        .output()
        .expect("run limitsurf")
}

/// The names in `dir`, sorted (temporary files would show up here).
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

fn cube(dir: &Path) -> PathBuf {
    let path = dir.join("cube.obj");
    let o = limitsurf(&["shape", "cube", "-o", s(&path)]);
    assert!(o.status.success(), "{}", stderr(&o));
    path
}

/// `eval -o existing.txt` with a bad point on the last line keeps the old file, bit for
/// bit, and leaves no temporary file; to standard output it prints nothing.
#[test]
fn a_failing_eval_keeps_its_output_file() {
    let dir = scratch("eval");
    let mesh = cube(&dir);
    let points = dir.join("points.txt");
    let mut text = String::new();
    for i in 0..999 {
        text.push_str(&format!("{} 0.5 0.5\n", i % 6));
    }
    text.push_str("3 0.5 7\n");
    std::fs::write(&points, text).unwrap();
    let out = dir.join("existing.txt");
    std::fs::write(&out, "what was there\n").unwrap();
    let before = listing(&dir);
    let o = limitsurf(&["eval", s(&mesh), "--points", s(&points), "-o", s(&out)]);
    assert_bad_input(&o, &["line 1000"]);
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "what was there\n");
    assert_eq!(listing(&dir), before, "a temporary file was left");
    let o = limitsurf(&["eval", s(&mesh), "--points", s(&points)]);
    assert_bad_input(&o, &["line 1000"]);
    assert!(o.stdout.is_empty(), "partial output on standard output");
}

/// A command with several outputs writes all or none: `tessellate` whose `--stats`
/// cannot be written leaves its mesh output as it was (here: absent, then present).
#[test]
fn a_failing_output_takes_the_others_with_it() {
    let dir = scratch("stats");
    let mesh = cube(&dir);
    let out = dir.join("tri.obj");
    let bad = dir.join("no-such-dir").join("stats.json");
    let args = |stats: &Path| {
        vec![
            "tessellate".to_string(),
            s(&mesh).to_string(),
            "--method".into(),
            "exact".into(),
            "-o".into(),
            s(&out).to_string(),
            "--stats".into(),
            s(stats).to_string(),
        ]
    };
    let run = |a: Vec<String>| limitsurf(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let o = run(args(&bad));
    assert_bad_input(&o, &["stats.json"]);
    assert!(
        !out.exists(),
        "the mesh was written although the command failed"
    );
    let good = dir.join("stats.json");
    let o = run(args(&good));
    assert!(o.status.success(), "{}", stderr(&o));
    let written = std::fs::read(&out).unwrap();
    let o = run(args(&bad));
    assert_bad_input(&o, &["stats.json"]);
    assert_eq!(
        std::fs::read(&out).unwrap(),
        written,
        "the old mesh was replaced"
    );
    assert_eq!(listing(&dir), ["cube.obj", "stats.json", "tri.obj"]);
}

/// An output that is one of the command's inputs is refused (the input is kept) unless
/// `--force` is given.
#[test]
fn outputs_do_not_replace_inputs_without_force() {
    let dir = scratch("force");
    let mesh = cube(&dir);
    let before = std::fs::read(&mesh).unwrap();
    let o = limitsurf(&["refine", s(&mesh), "-n", "1", "-o", s(&mesh)]);
    assert_bad_input(&o, &["cube.obj", "--force"]);
    assert_eq!(std::fs::read(&mesh).unwrap(), before);
    let o = limitsurf(&["tessellate", s(&mesh), "--method", "limit", "-o", s(&mesh)]);
    assert_bad_input(&o, &["--force"]);
    let o = limitsurf(&["refine", s(&mesh), "-n", "1", "-o", s(&mesh), "--force"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_ne!(std::fs::read(&mesh).unwrap(), before);
}

/// Standard output on a full device: one line naming the problem, exit 2, no panic.
#[test]
fn a_full_standard_output_is_an_error_not_a_panic() {
    let dir = scratch("full");
    let mesh = cube(&dir);
    let cases: Vec<Vec<&str>> = vec![
        vec!["info", s(&mesh)],
        vec!["info", s(&mesh), "--json"],
        vec!["compare", s(&mesh), "-n", "1", "--json"],
        vec!["scheme", "analyze", "--valence", "5"],
        vec!["shape", "--list"],
    ];
    for args in cases {
        let o = to_full_device(&args);
        assert_bad_input(&o, &["writing standard output"]);
    }
}

/// A reader that stops reading (`| head -1`) ends the command quietly: nothing on
/// standard error, exit status 141 as for a tool that SIGPIPE stopped.
#[test]
fn a_closed_pipe_ends_quietly() {
    let dir = scratch("pipe");
    let mesh = cube(&dir);
    let points = dir.join("points.txt");
    let text: String = (0..200_000)
        .map(|i| format!("{} 0.25 0.5\n", i % 6))
        .collect();
    std::fs::write(&points, text).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_limitsurf"))
        .args(["eval", s(&mesh), "--points", s(&points)])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(141), "stderr: {}", stderr(&o));
    assert!(o.stderr.is_empty(), "stderr: {}", stderr(&o));
}

/// A file that starts with a UTF-8 byte-order mark reads as without it.
#[test]
fn a_byte_order_mark_is_skipped() {
    let dir = scratch("bom");
    let mesh = cube(&dir);
    let mut bytes = b"\xEF\xBB\xBF".to_vec();
    bytes.extend(std::fs::read(&mesh).unwrap());
    let bom = dir.join("bom.obj");
    std::fs::write(&bom, bytes).unwrap();
    let plain = limitsurf(&["info", s(&mesh), "--json"]);
    let marked = limitsurf(&["info", s(&bom), "--json"]);
    assert!(marked.status.success(), "{}", stderr(&marked));
    let key = |o: &Output| -> serde_json::Value {
        let mut v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v.as_object_mut().unwrap().remove("file");
        v
    };
    assert_eq!(key(&plain), key(&marked));
}

/// Requests whose estimated peak memory exceeds the budget are refused before any work,
/// with the estimate, the budget and the largest request that fits.
#[test]
fn requests_over_the_memory_budget_are_refused_with_what_fits() {
    let dir = scratch("budget");
    let mesh = cube(&dir);
    let out = dir.join("out.obj");
    let o = limitsurf(&[
        "tessellate",
        s(&mesh),
        "--method",
        "exact",
        "-n",
        "12",
        "-o",
        s(&out),
        "--max-memory",
        "1G",
    ]);
    assert_bad_input(
        &o,
        &[
            "level 12",
            "memory budget of 1.0 GiB",
            "--levels",
            "would fit",
        ],
    );
    assert!(!out.exists());
    let o = limitsurf(&[
        "refine",
        s(&mesh),
        "-n",
        "10",
        "-o",
        s(&out),
        "--max-memory",
        "1G",
    ]);
    assert_bad_input(&o, &["refining to level 10", "--levels 9 would fit"]);
    let png = dir.join("big.png");
    let o = limitsurf(&[
        "render",
        s(&mesh),
        "--width",
        "8000",
        "--height",
        "8000",
        "--supersample",
        "8",
        "-o",
        s(&png),
        "--max-memory",
        "4G",
    ]);
    assert_bad_input(&o, &["8000×8000", "memory budget"]);
    let refine_within = |budget: &str| {
        limitsurf(&[
            "refine",
            s(&mesh),
            "-n",
            "1",
            "-o",
            s(&out),
            "--max-memory",
            budget,
        ])
    };
    let o = refine_within("lots");
    assert_bad_input(&o, &["--max-memory", "not a size"]);
    let o = refine_within("64M");
    assert!(o.status.success(), "{}", stderr(&o));
}

/// One λ range for the tuned families, checked once and so refused alike by every
/// command (`eval` used to accept λ = 0.9999999 and put a cube's corner at 3.5e5);
/// up to that limit the characteristic-map methods work (rings 58 to 84 levels deep at
/// λ = 0.95), refuse a map that folds (valence 3 at 0.95) with the analysis that shows
/// it, and refuse a ring density the 2⁻¹²⁰ grid cannot hold with the largest that fits.
#[test]
fn tuned_lambda_has_one_range_and_the_tessellators_cover_it() {
    let dir = scratch("lambda");
    let fan = dir.join("fan.obj");
    let o = limitsurf(&["shape", "fan-8", "-o", s(&fan)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let cube = cube(&dir);
    let points = dir.join("p.txt");
    std::fs::write(&points, "0 0.5 0.5\n").unwrap();
    let out = dir.join("x.obj");
    for scheme in [
        "bounded:lambda=0.9999999",
        "bounded:lambda=0.96",
        "bounded-2ring:lambda=0.97",
    ] {
        let family = scheme.split(':').next().unwrap();
        for args in [
            vec!["eval", s(&cube), "-p", s(&points)],
            vec!["tessellate", s(&fan), "-m", "exact", "-o", s(&out)],
            vec!["tessellate", s(&fan), "-m", "uniform", "-o", s(&out)],
            vec!["refine", s(&cube), "-n", "1", "-o", s(&out)],
            vec!["compare", s(&fan)],
            vec!["scheme", "analyze", "--valence", "5"],
        ] {
            let mut args = args.clone();
            args.extend(["--scheme", scheme]);
            let o = limitsurf(&args);
            let err = stderr(&o);
            assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
            assert!(
                err.contains("is out of range")
                    && err.contains(&format!("{family} takes λ in"))
                    && err.contains("0.95]"),
                "{args:?}: {err}"
            );
        }
    }
    assert!(!out.exists());
    for method in ["exact", "bezier-spokes", "bezier-triangles"] {
        for density in ["1", "4"] {
            let o = limitsurf(&[
                "tessellate",
                s(&fan),
                "--method",
                method,
                "--scheme",
                "bounded:lambda=0.95",
                "--ring-density",
                density,
                "-n",
                "2",
                "-o",
                s(&out),
            ]);
            let err = stderr(&o);
            assert!(o.status.success(), "{method} {density}: {err}");
            assert!(err.contains(", watertight)"), "{method} {density}: {err}");
        }
        let o = limitsurf(&[
            "tessellate",
            s(&cube),
            "--method",
            method,
            "--scheme",
            "bounded:lambda=0.95",
            "-o",
            s(&out),
        ]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{err}");
        let last = err.trim_end().lines().last().unwrap_or_default();
        assert!(
            last.contains("valence 3 is not injective") && last.contains("scheme analyze"),
            "{err}"
        );
    }
    let o = limitsurf(&[
        "tessellate",
        s(&fan),
        "--method",
        "exact",
        "--scheme",
        "bounded:lambda=0.95",
        "--ring-density",
        "16",
        "-n",
        "6",
        "-o",
        s(&out),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("ring density of at most 14"), "{err}");
    let o = limitsurf(&[
        "compare",
        s(&cube),
        "--scheme",
        "bounded:lambda=0.95",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["refused"].as_array().unwrap().len(), 3, "{v}");
    assert_eq!(v["methods"].as_array().unwrap().len(), 3, "{v}");
}

/// Ctrl-C (SIGINT) stops a command with exit status 130, a one-line notice and no file
/// written or left behind.
#[test]
fn an_interrupt_leaves_no_files() {
    let dir = scratch("interrupt");
    let mesh = cube(&dir);
    let out = dir.join("big.ply");
    let child = Command::new(env!("CARGO_BIN_EXE_limitsurf"))
        .args([
            "tessellate",
            s(&mesh),
            "--method",
            "exact",
            "-n",
            "8",
            "-o",
            s(&out),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    // Through the shell's own `kill`, present wherever `sh` is.
    let kill = Command::new("sh")
        .args(["-c", &format!("kill -INT {}", child.id())])
        .status()
        .unwrap();
    assert!(kill.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "stderr: {}", stderr(&o));
    assert!(stderr(&o).contains("interrupted"), "{}", stderr(&o));
    assert_eq!(listing(&dir), ["cube.obj"], "files were left behind");
}

/// Long steps announce themselves: on a terminal as an indicatif line (here through
/// `script`, which gives the command a pseudo-terminal), as plain lines with
/// `LIMITSURF_PROGRESS=lines`, and not at all when standard error is a pipe.
#[test]
fn progress_shows_on_a_terminal_and_on_request_only() {
    let dir = scratch("progress");
    let fan = dir.join("fan.obj");
    let o = limitsurf(&["shape", "fan-8", "-o", s(&fan)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = dir.join("x.obj");
    let args = [
        "tessellate",
        s(&fan),
        "-m",
        "exact",
        "-n",
        "2",
        "-o",
        s(&out),
    ];
    let piped = limitsurf(&args);
    assert!(piped.status.success(), "{}", stderr(&piped));
    assert!(
        !stderr(&piped).contains("polygonizing"),
        "{}",
        stderr(&piped)
    );
    let lines = Command::new(env!("CARGO_BIN_EXE_limitsurf"))
        .args(args)
        .env("LIMITSURF_PROGRESS", "lines")
        .output()
        .unwrap();
    let err = stderr(&lines);
    for step in [
        "limitsurf: building the exact evaluator of 72 faces",
        "limitsurf: polygonizing by exact at level 2…",
        "limitsurf: writing ",
    ] {
        assert!(err.contains(step), "{err}");
    }
    // A dense analysis long enough for the spinner to draw, on a pseudo-terminal.
    let command = format!(
        "{} scheme analyze --valence 200 --scheme bounded:lambda=0.9 > /dev/null",
        env!("CARGO_BIN_EXE_limitsurf")
    );
    let tty = Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .output()
        .expect("`script` (util-linux) runs a command on a pseudo-terminal");
    let screen = String::from_utf8_lossy(&tty.stdout);
    assert!(tty.status.success(), "{screen}");
    assert!(
        screen.contains("analysing bounded:lambda=0.9 at valence 200"),
        "{screen}"
    );
}

/// Valid input that used to be refused or to run for minutes: a pillow (two quads back
/// to back, a closed and consistently oriented manifold) refines and polygonizes; a
/// valence-512 fan refines, renders and is analysed (the analysis is per Fourier
/// block, not a dense eigenproblem of the 3073 × 3073 local matrix).
#[test]
fn a_pillow_and_a_valence_512_fan_are_accepted() {
    let dir = scratch("unusual");
    let pillow = dir.join("pillow.obj");
    std::fs::write(
        &pillow,
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 4 3 2 1\n",
    )
    .unwrap();
    let out = dir.join("out.obj");
    for args in [
        vec!["refine", s(&pillow), "-n", "2", "-o", s(&out)],
        vec!["tessellate", s(&pillow), "-m", "limit", "-o", s(&out)],
    ] {
        let o = limitsurf(&args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    }
    let fan = dir.join("fan.obj");
    let o = limitsurf(&["shape", "fan-512x2", "-o", s(&fan)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let png = dir.join("fan.png");
    for args in [
        vec!["refine", s(&fan), "-n", "1", "-o", s(&out)],
        vec![
            "refine",
            s(&fan),
            "-n",
            "1",
            "--scheme",
            "bounded:lambda=0.9",
            "-o",
            s(&out),
        ],
        vec![
            "render",
            s(&fan),
            "--width",
            "64",
            "--height",
            "48",
            "-o",
            s(&png),
        ],
        vec![
            "scheme",
            "analyze",
            "--valence",
            "512",
            "--scheme",
            "bounded:lambda=0.9",
        ],
    ] {
        let o = limitsurf(&args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    }
}

/// `render` of a cube at 1e-100 or 1e200 draws the unit cube's picture, byte for byte,
/// in the default view and in the close-up of an EV (whose radius used to underflow to
/// an empty picture, or overflow to a refusal).
#[test]
fn render_draws_every_scale_alike() {
    let dir = scratch("scales");
    let unit = cube(&dir);
    let text = std::fs::read_to_string(&unit).unwrap();
    let scaled = |factor: f64| {
        let path = dir.join(format!("cube-{factor:e}.obj"));
        let body: String = text
            .lines()
            .map(|l| match l.strip_prefix("v ") {
                Some(xyz) => {
                    let v: Vec<String> = xyz
                        .split_whitespace()
                        .map(|t| format!("{:?}", t.parse::<f64>().unwrap() * factor))
                        .collect();
                    format!("v {}\n", v.join(" "))
                }
                None => format!("{l}\n"),
            })
            .collect();
        std::fs::write(&path, body).unwrap();
        path
    };
    for view in ["three-quarter", "close-up"] {
        let picture = |mesh: &Path, name: &str| {
            let png = dir.join(format!("{name}-{view}.png"));
            let o = limitsurf(&[
                "render",
                s(mesh),
                "--method",
                "exact",
                "-n",
                "2",
                "--view",
                view,
                "--width",
                "96",
                "--height",
                "72",
                "-o",
                s(&png),
            ]);
            assert!(o.status.success(), "{name} {view}: {}", stderr(&o));
            std::fs::read(&png).unwrap()
        };
        let reference = picture(&unit, "unit");
        for factor in [1e-100, 1e200] {
            let mesh = scaled(factor);
            assert!(
                picture(&mesh, &format!("{factor:e}")) == reference,
                "{view} at {factor:e} differs from the unit cube's"
            );
        }
    }
}
