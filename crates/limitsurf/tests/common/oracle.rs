//! Harness around the OpenSubdiv oracle (`tests/oracle/osd_oracle.cpp`).
//!
//! Std only and independent of the `limitsurf` API (meshes are plain arrays),
//! so it can be included from integration tests via `mod common;` and from
//! examples via `#[path = "../tests/common/oracle.rs"] mod oracle;`.
//! Not every includer uses every helper, hence the blanket allow.
#![allow(dead_code)]

use std::collections::HashMap;
use std::ffi::OsString;
use std::fmt::Write as _;
use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::OnceLock;
use std::time::{SystemTime, UNIX_EPOCH};

const INSTALL_HINT: &str = "(install libosd-dev: apt-get install -y libosd-dev)";

/// One refinement level as reported by OpenSubdiv, in OpenSubdiv's order.
///
/// `limit`, `tan1` and `tan2` come from `Far::PrimvarRefiner::Limit`, which
/// is not the true limit at vertices that still have semi-sharp sharpness
/// left at this level, at darts and at interior valence-2 vertices (see the
/// oracle's header comment); compare those with a deep `patch` evaluation.
#[derive(Debug, Clone, Default)]
pub struct OracleLevel {
    pub positions: Vec<[f64; 3]>,
    /// Every refined face, holes included (so the child numbering is the
    /// same with and without holes); see `hole`.
    pub faces: Vec<Vec<u32>>,
    /// `hole[f]`: refined face `f` is a hole (OpenSubdiv refines it, but it
    /// has no surface): a child of a `t hole` face, or of a boundary face
    /// that boundary `none` excludes.  Same length as `faces`.
    pub hole: Vec<bool>,
    pub limit: Vec<[f64; 3]>,
    pub tan1: Vec<[f64; 3]>,
    pub tan2: Vec<[f64; 3]>,
}

/// Sharpness tags and scheme options for the `*_tagged` functions, written
/// into the cage's OBJ file as OpenSubdiv's regression-shape `t` lines, so
/// tests need no tag support in limitsurf.  All indices are 0-based, into
/// the `positions` and `faces` passed alongside.
///
/// Sharpness is `f32` because OpenSubdiv stores it so (1.4 is
/// 1.39999998); values `<= 0` are smooth (negative ones are raised to 0 as
/// OpenSubdiv's regression harness does), `>= 10` infinitely sharp.  A later
/// entry for the same edge or vertex overrides an earlier one.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OracleTags {
    /// `(v0, v1, sharpness)`: the edge between base vertices `v0` and `v1`,
    /// which must be an edge of some face (the oracle rejects it otherwise).
    pub creases: Vec<(u32, u32, f32)>,
    /// `(vertex, sharpness)`.
    pub corners: Vec<(u32, f32)>,
    /// Base faces that are holes: refined, but without a surface.
    pub holes: Vec<u32>,
    /// Scheme options stored in the file as `t interpolateboundary`,
    /// `t creasemethod` and `t smoothtriangles` lines (same values as
    /// [`OracleOptions`]); options given to the call override them.
    pub file_options: OracleOptions,
    /// Lines appended verbatim after the generated tags, e.g. raw `t` lines
    /// for testing the oracle's reader.
    pub extra_lines: Vec<String>,
}

/// Scheme options passed on the oracle's command line; `None` leaves the
/// choice to the file's tags, and failing those to OpenSubdiv's regression
/// defaults: boundary edge-only, uniform creases, Catmark triangles.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct OracleOptions {
    /// `"none"`, `"edge-only"` or `"edge-and-corner"`.  Under `"none"`
    /// boundary faces at non-sharp boundary vertices become holes.
    pub boundary: Option<&'static str>,
    /// `"uniform"` (OpenSubdiv's `CREASE_UNIFORM`, tag value `normal`) or
    /// `"chaikin"`.
    pub crease_method: Option<&'static str>,
    /// `"catmark"` or `"smooth"` (`TRI_SUB_SMOOTH`).
    pub triangles: Option<&'static str>,
}

impl OracleOptions {
    /// The `--boundary`, `--crease-method` and `--triangles` flags for the
    /// options that are set; the oracle validates the values.
    fn flags(&self) -> Vec<OsString> {
        let mut out = Vec::new();
        for (flag, value) in [
            ("--boundary", self.boundary),
            ("--crease-method", self.crease_method),
            ("--triangles", self.triangles),
        ] {
            if let Some(v) = value {
                out.push(flag.into());
                out.push(v.into());
            }
        }
        out
    }

    /// The options as `t` lines (values checked here, since the tag
    /// spellings differ from the flags').
    fn tag_lines(&self) -> Result<Vec<String>, String> {
        let mut out = Vec::new();
        if let Some(b) = self.boundary {
            let n = match b {
                "none" => 0,
                "edge-and-corner" => 1,
                "edge-only" => 2,
                _ => return Err(format!("unknown boundary rule {b:?}")),
            };
            out.push(format!("t interpolateboundary 1/0/0 {n}"));
        }
        if let Some(c) = self.crease_method {
            let name = match c {
                "uniform" => "normal",
                "chaikin" => "chaikin",
                _ => return Err(format!("unknown crease method {c:?}")),
            };
            out.push(format!("t creasemethod 0/0/1 {name}"));
        }
        if let Some(t) = self.triangles {
            if t != "catmark" && t != "smooth" {
                return Err(format!("unknown triangle subdivision {t:?}"));
            }
            out.push(format!("t smoothtriangles 0/0/1 {t}"));
        }
        Ok(out)
    }
}

impl OracleTags {
    /// The OBJ `t` lines for these tags: one `t crease 2k/k/0 ...` line
    /// with a sharpness per pair, one `t corner k/k/0 ...`, one
    /// `t hole k/0/0 ...`, then `file_options` and `extra_lines`.
    /// Sharpness is printed in Rust's shortest round-trip form for `f32`,
    /// which the oracle reads back with `strtof` bit-exactly.
    pub fn tag_lines(&self) -> Result<Vec<String>, String> {
        let mut out = Vec::new();
        if !self.creases.is_empty() {
            let mut line = format!(
                "t crease {}/{}/0",
                2 * self.creases.len(),
                self.creases.len()
            );
            for &(a, b, _) in &self.creases {
                let _ = write!(line, " {a} {b}");
            }
            for &(_, _, s) in &self.creases {
                let _ = write!(line, " {s:?}");
            }
            out.push(line);
        }
        if !self.corners.is_empty() {
            let mut line = format!("t corner {}/{}/0", self.corners.len(), self.corners.len());
            for &(v, _) in &self.corners {
                let _ = write!(line, " {v}");
            }
            for &(_, s) in &self.corners {
                let _ = write!(line, " {s:?}");
            }
            out.push(line);
        }
        if !self.holes.is_empty() {
            let mut line = format!("t hole {}/0/0", self.holes.len());
            for &f in &self.holes {
                let _ = write!(line, " {f}");
            }
            out.push(line);
        }
        out.extend(self.file_options.tag_lines()?);
        out.extend(self.extra_lines.iter().cloned());
        Ok(out)
    }
}

fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn oracle_source() -> PathBuf {
    manifest_dir().join("tests/oracle/osd_oracle.cpp")
}

/// Directory of the compiled oracle; also holds the harness' scratch files.
fn oracle_dir() -> PathBuf {
    manifest_dir().join("../../target/osd-oracle")
}

fn oracle_output() -> PathBuf {
    oracle_dir().join("osd_oracle")
}

/// A name no other thread or process will pick: pid separates test
/// binaries, the counter separates threads, the clock separates reruns.
fn unique_suffix() -> String {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let nanos = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    format!("{}-{n}-{nanos}", std::process::id())
}

fn mtime(p: &Path) -> Option<SystemTime> {
    fs::metadata(p).and_then(|m| m.modified()).ok()
}

fn binary_is_fresh(bin: &Path, src: &Path) -> bool {
    match (mtime(bin), mtime(src)) {
        (Some(b), Some(s)) => b >= s,
        _ => false,
    }
}

/// Compiles to a private temp name and renames into place: rename is atomic,
/// so concurrent test binaries never see (or run) a half-written executable
/// and no lock file is needed; the last finisher simply wins.
fn compile_oracle(src: &Path, bin: &Path) -> Result<(), String> {
    let dir = bin.parent().ok_or("oracle output path has no parent")?;
    fs::create_dir_all(dir).map_err(|e| {
        format!(
            "OpenSubdiv oracle unavailable: cannot create {}: {e}",
            dir.display()
        )
    })?;
    let tmp = dir.join(format!("osd_oracle.tmp-{}", unique_suffix()));
    let out = Command::new("g++")
        .args(["-O2", "-std=c++14"])
        .arg(src)
        .arg("-o")
        .arg(&tmp)
        .arg("-losdCPU")
        .output()
        .map_err(|e| {
            format!("OpenSubdiv oracle unavailable: cannot run g++: {e} (install g++ and libosd-dev: apt-get install -y g++ libosd-dev)")
        })?;
    if !out.status.success() {
        let _ = fs::remove_file(&tmp);
        let stderr = String::from_utf8_lossy(&out.stderr);
        return Err(format!(
            "OpenSubdiv oracle unavailable: g++ failed: {} {INSTALL_HINT}",
            stderr.trim()
        ));
    }
    fs::rename(&tmp, bin).map_err(|e| {
        let _ = fs::remove_file(&tmp);
        format!(
            "OpenSubdiv oracle unavailable: cannot install {}: {e}",
            bin.display()
        )
    })
}

fn build_oracle() -> Result<PathBuf, String> {
    let src = oracle_source();
    let bin = oracle_output();
    if !src.exists() {
        return Err(format!(
            "OpenSubdiv oracle unavailable: source {} is missing",
            src.display()
        ));
    }
    if !binary_is_fresh(&bin, &src) {
        compile_oracle(&src, &bin)?;
    }
    Ok(bin)
}

/// Path of the compiled oracle, building it at most once per process and
/// only when the binary is missing or older than its source.
pub fn oracle_binary() -> Result<PathBuf, String> {
    static BINARY: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    BINARY.get_or_init(build_oracle).clone()
}

/// The oracle, or a panic explaining what to install.  `LIMITSURF_SKIP_OSD=1`
/// turns the panic into a skip for machines that cannot install OpenSubdiv;
/// skipping must be an explicit choice so CI cannot silently lose coverage.
pub fn require_oracle() -> Option<PathBuf> {
    match oracle_binary() {
        Ok(p) => Some(p),
        Err(e) if std::env::var("LIMITSURF_SKIP_OSD").as_deref() == Ok("1") => {
            eprintln!("skipping: {e}");
            None
        }
        Err(e) => panic!("{e}"),
    }
}

// ------------------------------------------------------------ running ---

/// Removes a temp file however the caller exits (including `?`).
pub struct TempFile(pub PathBuf);

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.0);
    }
}

/// A fresh, unused path `target/osd-oracle/{stem}-{unique}.{ext}` (the
/// directory is created), removed again when the guard is dropped.  For
/// files handed to the oracle, e.g. a mesh written with
/// `limitsurf::io::write_mesh`.
pub fn scratch_file(stem: &str, ext: &str) -> Result<TempFile, String> {
    let dir = oracle_dir();
    fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    Ok(TempFile(
        dir.join(format!("{stem}-{}.{ext}", unique_suffix())),
    ))
}

fn write_obj(positions: &[[f64; 3]], faces: &[Vec<u32>]) -> Result<TempFile, String> {
    write_tagged_obj(positions, faces, &OracleTags::default())
}

/// Writes `positions` and `faces` (0-based) as an OBJ file followed by the
/// `t` lines of `tags` (see [`OracleTags::tag_lines`]) to a fresh temp file,
/// removed when the guard is dropped.  For reusing one tagged cage across
/// several oracle runs, e.g. with [`oracle_eval_file`].
pub fn write_tagged_obj(
    positions: &[[f64; 3]],
    faces: &[Vec<u32>],
    tags: &OracleTags,
) -> Result<TempFile, String> {
    let tag_lines = tags.tag_lines()?;
    let path = std::env::temp_dir().join(format!("limitsurf-osd-{}.obj", unique_suffix()));
    let guard = TempFile(path);
    let file = fs::File::create(&guard.0)
        .map_err(|e| format!("cannot create {}: {e}", guard.0.display()))?;
    let mut w = BufWriter::new(file);
    // `{:?}` prints the shortest string that round-trips, so OpenSubdiv
    // starts from bit-identical coordinates.
    let mut write_all = || -> std::io::Result<()> {
        for p in positions {
            writeln!(w, "v {:?} {:?} {:?}", p[0], p[1], p[2])?;
        }
        for f in faces {
            write!(w, "f")?;
            for &i in f {
                write!(w, " {}", u64::from(i) + 1)?;
            }
            writeln!(w)?;
        }
        for line in &tag_lines {
            writeln!(w, "{line}")?;
        }
        w.flush()
    };
    write_all().map_err(|e| format!("cannot write {}: {e}", guard.0.display()))?;
    Ok(guard)
}

/// Runs `osd_oracle {mode} {args..}`; a non-zero exit (2 for input the
/// oracle rejected) becomes an error carrying its stderr.
fn run_oracle_args(mode: &str, args: &[OsString]) -> Result<String, String> {
    let bin = oracle_binary()?;
    let out = Command::new(&bin)
        .arg(mode)
        .args(args)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
    if !out.status.success() {
        return Err(format!(
            "osd_oracle {mode} failed ({}): {}",
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    String::from_utf8(out.stdout).map_err(|e| format!("osd_oracle output is not UTF-8: {e}"))
}

fn run_oracle(
    mode: &str,
    obj: &Path,
    levels: u32,
    boundary: &str,
    extra: &[String],
) -> Result<String, String> {
    let mut args: Vec<OsString> = vec![obj.into()];
    for a in ["--levels", &levels.to_string(), "--boundary", boundary] {
        args.push(a.into());
    }
    args.extend(extra.iter().map(OsString::from));
    run_oracle_args(mode, &args)
}

/// The oracle's benchmark modes print exactly one JSON object on one line.
fn single_json_line(mode: &str, text: &str) -> Result<String, String> {
    let line = text.trim();
    if line.starts_with('{') && line.ends_with('}') && !line.contains('\n') {
        Ok(line.to_string())
    } else {
        Err(format!(
            "osd_oracle {mode} printed unexpected output: {line:?}"
        ))
    }
}

/// Refines with OpenSubdiv; element `k` of the result is level `k + 1`.
/// `boundary` is `"edge-only"`, `"edge-and-corner"` or `"none"` (under
/// which boundary faces become holes, flagged in [`OracleLevel::hole`]).
pub fn oracle_refine(
    positions: &[[f64; 3]],
    faces: &[Vec<u32>],
    levels: u32,
    boundary: &str,
) -> Result<Vec<OracleLevel>, String> {
    let obj = write_obj(positions, faces)?;
    let text = run_oracle("refine", &obj.0, levels, boundary, &[])?;
    parse_refine_output(&text, levels)
}

/// Refines a tagged cage with OpenSubdiv; element `k` of the result is level
/// `k + 1`, as for [`oracle_refine`].  `tags` go into the OBJ file as `t`
/// lines, `options` onto the command line (overriding the file's scheme
/// tags).  Non-manifold cages go to OpenSubdiv unchanged; if it refuses one,
/// the error carries its messages.  Each level's `hole` flags say which
/// refined faces are holes.
pub fn oracle_refine_tagged(
    positions: &[[f64; 3]],
    faces: &[Vec<u32>],
    tags: &OracleTags,
    levels: u32,
    options: &OracleOptions,
) -> Result<Vec<OracleLevel>, String> {
    let obj = write_tagged_obj(positions, faces, tags)?;
    let mut args: Vec<OsString> = vec![obj.0.as_os_str().into()];
    args.push("--levels".into());
    args.push(levels.to_string().into());
    args.extend(options.flags());
    let text = run_oracle_args("refine", &args)?;
    parse_refine_output(&text, levels)
}

/// Runs `osd_oracle bench` and returns its single JSON line verbatim.
pub fn oracle_bench(
    positions: &[[f64; 3]],
    faces: &[Vec<u32>],
    levels: u32,
    reps: u32,
    boundary: &str,
) -> Result<String, String> {
    let obj = write_obj(positions, faces)?;
    let extra = ["--reps".to_string(), reps.to_string()];
    let text = run_oracle("bench", &obj.0, levels, boundary, &extra)?;
    single_json_line("bench", &text)
}

/// Writes `face u v` lines (shortest round-trip form) for `osd_oracle eval`.
fn write_points(points: &[(usize, f64, f64)]) -> Result<TempFile, String> {
    let guard = scratch_file("points", "txt")?;
    let file = fs::File::create(&guard.0)
        .map_err(|e| format!("cannot create {}: {e}", guard.0.display()))?;
    let mut w = BufWriter::new(file);
    let mut write_all = || -> std::io::Result<()> {
        for &(f, u, v) in points {
            writeln!(w, "{f} {u:?} {v:?}")?;
        }
        w.flush()
    };
    write_all().map_err(|e| format!("cannot write {}: {e}", guard.0.display()))?;
    Ok(guard)
}

fn eval_args(
    mesh_obj: &Path,
    points_file: &Path,
    boundary: &str,
    method: &str,
    level: Option<u32>,
) -> Vec<OsString> {
    let mut args: Vec<OsString> = vec![mesh_obj.into(), "--points".into(), points_file.into()];
    for a in ["--boundary", boundary, "--method", method] {
        args.push(a.into());
    }
    if let Some(l) = level {
        args.push("--level".into());
        args.push(l.to_string().into());
    }
    args
}

/// Evaluates OpenSubdiv's limit surface of the mesh in `mesh_obj` (an OBJ
/// file, e.g. written by `limitsurf::io::write_mesh`) at `points`, each
/// `(base face, u, v)` in Bfr's parameterization of that face: the unit
/// square for quads, Bfr's sub-face layout for other sizes (see
/// [`oracle_param`]).  Row `i` is `[P, dP/du, dP/dv]` (x, y, z each) at
/// `points[i]`.
///
/// `boundary` is `"edge-only"` or `"edge-and-corner"` (`"none"` is accepted
/// but makes points on boundary faces errors: they have no surface, see
/// [`oracle_eval_tagged`]); `method` is `"bfr"`
/// (`Bfr::Surface<double>`; `level` sets its smooth and sharp approximation
/// levels, `None` keeps OpenSubdiv's defaults 2 and 6) or `"patch"` (a
/// double-precision `Far::PatchTable` with Gregory end caps after adaptive
/// refinement to isolation `level`, `None` = 10).  Faces out of range and
/// points outside their face's domain are errors.
pub fn oracle_eval(
    mesh_obj: &Path,
    points: &[(usize, f64, f64)],
    boundary: &str,
    method: &str,
    level: Option<u32>,
) -> Result<Vec<[f64; 9]>, String> {
    let file = write_points(points)?;
    let text = run_oracle_args(
        "eval",
        &eval_args(mesh_obj, &file.0, boundary, method, level),
    )?;
    parse_eval_output(&text, points.len())
}

/// Evaluates OpenSubdiv's limit surface of a tagged cage at `points`, as
/// [`oracle_eval`] does (same `(face, u, v)` convention, `method` and
/// `level`), with `tags` written into the OBJ file and `options` on the
/// command line.  Row `i` is `None` when `points[i]` lies on a face without a
/// limit surface: a hole, or a boundary face that boundary `"none"`
/// excludes.  The `"patch"` table is built with `useInfSharpPatch`, exact on
/// infinitely sharp features; Bfr is the weaker reference with Chaikin
/// creases and next to darts.
pub fn oracle_eval_tagged(
    positions: &[[f64; 3]],
    faces: &[Vec<u32>],
    tags: &OracleTags,
    points: &[(usize, f64, f64)],
    method: &str,
    level: Option<u32>,
    options: &OracleOptions,
) -> Result<Vec<Option<[f64; 9]>>, String> {
    let obj = write_tagged_obj(positions, faces, tags)?;
    oracle_eval_file(&obj.0, points, method, level, options)
}

/// [`oracle_eval_tagged`] for an OBJ file that may carry `t` lines itself
/// (e.g. from [`write_tagged_obj`]); `options` override its scheme tags.
pub fn oracle_eval_file(
    mesh_obj: &Path,
    points: &[(usize, f64, f64)],
    method: &str,
    level: Option<u32>,
    options: &OracleOptions,
) -> Result<Vec<Option<[f64; 9]>>, String> {
    let file = write_points(points)?;
    let mut args: Vec<OsString> = vec![mesh_obj.into(), "--points".into(), file.0.clone().into()];
    args.push("--method".into());
    args.push(method.into());
    if let Some(l) = level {
        args.push("--level".into());
        args.push(l.to_string().into());
    }
    args.extend(options.flags());
    let text = run_oracle_args("eval", &args)?;
    parse_eval_rows(&text, points.len())
}

/// Runs `osd_oracle eval --reps reps` over the same inputs as
/// [`oracle_eval`] and returns its single JSON line verbatim.  Keys:
/// `setup_s` (median seconds to build the refiner and Bfr factory, or the
/// adaptively refined patch table with its refined and local points),
/// `eval_s` (median seconds to evaluate all points; for Bfr including the
/// creation of each face's surface on first use), for Bfr also
/// `eval_cached_s` / `points_per_s_cached` (surfaces built beforehand, only
/// `Surface::Evaluate` timed), and `points`, `points_per_s`, `reps`,
/// `method`, `approx_level_smooth` / `approx_level_sharp` (Bfr) or
/// `isolation_level` (patch), `precision`.
pub fn oracle_eval_bench(
    mesh_obj: &Path,
    points: &[(usize, f64, f64)],
    boundary: &str,
    method: &str,
    level: Option<u32>,
    reps: u32,
) -> Result<String, String> {
    if reps == 0 {
        return Err("oracle_eval_bench needs reps >= 1".to_string());
    }
    let file = write_points(points)?;
    let mut args = eval_args(mesh_obj, &file.0, boundary, method, level);
    args.push("--reps".into());
    args.push(reps.to_string().into());
    let text = run_oracle_args("eval", &args)?;
    single_json_line("eval", &text)
}

/// Runs `osd_oracle memory` on the mesh in `mesh_obj` and returns its single JSON
/// line verbatim: the peak-RSS growth (`peak_rss_delta_bytes`, first rep) and the
/// median time (`seconds`) of `TopologyRefinerFactory::Create` + `RefineAdaptive` +
/// `PatchTableFactory::Create` with the options of [`oracle_eval`]'s `"patch"`
/// method (Gregory end caps, isolation `level`, `None` = 10), and the same with the
/// refined and local points evaluation also needs (`with_points_*`); `clear_refs`
/// says whether the peak could be reset before the build (else it is the peak since
/// the oracle started, less the resident set before the build).
pub fn oracle_memory(
    mesh_obj: &Path,
    boundary: &str,
    level: Option<u32>,
    reps: u32,
) -> Result<String, String> {
    let mut args: Vec<OsString> = vec![mesh_obj.into(), "--boundary".into(), boundary.into()];
    if let Some(l) = level {
        args.push("--level".into());
        args.push(l.to_string().into());
    }
    args.push("--reps".into());
    args.push(reps.max(1).to_string().into());
    let text = run_oracle_args("memory", &args)?;
    single_json_line("memory", &text)
}

/// Bfr's parameterization of an `n`-gon under Catmull-Clark: the `(u, v)`
/// of each corner vertex (`Parameterization::GetVertexCoord`) and of the
/// face centre (`GetCenterCoord`).  For `n != 4` corner `i` is the origin of
/// sub-face `i`, the half-unit square whose opposite corner is the centre.
pub fn oracle_param(n: usize) -> Result<(Vec<[f64; 2]>, [f64; 2]), String> {
    let text = run_oracle_args("param", &[n.to_string().into()])?;
    parse_param_output(&text, n)
}

// ------------------------------------------------------------ parsing ---

/// Line cursor that keeps line numbers for error messages.
struct Lines<'a> {
    iter: std::iter::Enumerate<std::str::Lines<'a>>,
}

impl<'a> Lines<'a> {
    /// The next line, split into its tag and the remaining fields.
    fn next_tagged(&mut self, tag: &str) -> Result<(usize, Vec<&'a str>), String> {
        let (i, line) = self
            .iter
            .next()
            .ok_or_else(|| format!("oracle output ended early, expected '{tag}' line"))?;
        let mut fields = line.split_ascii_whitespace();
        if fields.next() != Some(tag) {
            return Err(format!(
                "oracle output line {}: expected '{tag}', got {line:?}",
                i + 1
            ));
        }
        Ok((i + 1, fields.collect()))
    }
}

fn parse_nums<T: std::str::FromStr>(
    fields: &[&str],
    n: usize,
    line: usize,
) -> Result<Vec<T>, String> {
    if fields.len() != n {
        return Err(format!(
            "oracle output line {line}: expected {n} numbers, got {}",
            fields.len()
        ));
    }
    fields
        .iter()
        .map(|s| {
            s.parse()
                .map_err(|_| format!("oracle output line {line}: bad number {s:?}"))
        })
        .collect()
}

fn point(v: &[f64]) -> [f64; 3] {
    [v[0], v[1], v[2]]
}

fn parse_face(fields: &[&str], line: usize, nv: usize) -> Result<Vec<u32>, String> {
    let n: usize = parse_nums(fields.get(..1).unwrap_or(&[]), 1, line)?[0];
    let face: Vec<u32> = parse_nums(&fields[1..], n, line)?;
    match face.iter().find(|&&i| i as usize >= nv) {
        Some(i) => Err(format!(
            "oracle output line {line}: vertex {i} out of range ({nv})"
        )),
        None => Ok(face),
    }
}

/// `holes K f_1 .. f_K` (increasing face indices) as one flag per face.
fn parse_holes(fields: &[&str], line: usize, nf: usize) -> Result<Vec<bool>, String> {
    let k: usize = parse_nums(fields.get(..1).unwrap_or(&[]), 1, line)?[0];
    let list: Vec<usize> = parse_nums(&fields[1..], k, line)?;
    let mut hole = vec![false; nf];
    for f in list {
        match hole.get_mut(f) {
            Some(h) if !*h => *h = true,
            _ => {
                return Err(format!(
                    "oracle output line {line}: bad hole face {f} ({nf} faces)"
                ))
            }
        }
    }
    Ok(hole)
}

fn parse_level(lines: &mut Lines, expect_level: u32) -> Result<OracleLevel, String> {
    let (ln, head) = lines.next_tagged("level")?;
    let head: Vec<usize> = parse_nums(&head, 3, ln)?;
    if head[0] != expect_level as usize {
        return Err(format!(
            "oracle output line {ln}: expected level {expect_level}, got {}",
            head[0]
        ));
    }
    let (nv, nf) = (head[1], head[2]);
    let mut lvl = OracleLevel::default();
    for _ in 0..nv {
        let (ln, f) = lines.next_tagged("v")?;
        lvl.positions.push(point(&parse_nums::<f64>(&f, 3, ln)?));
    }
    for _ in 0..nf {
        let (ln, f) = lines.next_tagged("f")?;
        lvl.faces.push(parse_face(&f, ln, nv)?);
    }
    let (ln, f) = lines.next_tagged("holes")?;
    lvl.hole = parse_holes(&f, ln, nf)?;
    for _ in 0..nv {
        let (ln, f) = lines.next_tagged("l")?;
        let v = parse_nums::<f64>(&f, 9, ln)?;
        lvl.limit.push(point(&v[0..3]));
        lvl.tan1.push(point(&v[3..6]));
        lvl.tan2.push(point(&v[6..9]));
    }
    Ok(lvl)
}

fn parse_refine_output(text: &str, levels: u32) -> Result<Vec<OracleLevel>, String> {
    let mut lines = Lines {
        iter: text.lines().enumerate(),
    };
    let result = (1..=levels)
        .map(|l| parse_level(&mut lines, l))
        .collect::<Result<Vec<_>, _>>()?;
    match lines.iter.next() {
        Some((i, l)) => Err(format!(
            "oracle output line {}: unexpected trailing {l:?}",
            i + 1
        )),
        None => Ok(result),
    }
}

/// Rows of `osd_oracle eval`: nine numbers, or `none` (no limit surface).
fn parse_eval_rows(text: &str, n: usize) -> Result<Vec<Option<[f64; 9]>>, String> {
    let rows = text
        .lines()
        .enumerate()
        .map(|(i, line)| {
            let fields: Vec<&str> = line.split_ascii_whitespace().collect();
            if fields == ["none"] {
                return Ok(None);
            }
            let v = parse_nums::<f64>(&fields, 9, i + 1)?;
            let mut row = [0.0; 9];
            row.copy_from_slice(&v);
            Ok(Some(row))
        })
        .collect::<Result<Vec<_>, String>>()?;
    if rows.len() == n {
        Ok(rows)
    } else {
        Err(format!(
            "osd_oracle eval printed {} rows for {n} points",
            rows.len()
        ))
    }
}

/// As [`parse_eval_rows`], for callers that expect a surface everywhere.
fn parse_eval_output(text: &str, n: usize) -> Result<Vec<[f64; 9]>, String> {
    parse_eval_rows(text, n)?
        .into_iter()
        .enumerate()
        .map(|(i, r)| r.ok_or_else(|| format!("osd_oracle eval: point {i} has no limit surface")))
        .collect()
}

fn parse_param_output(text: &str, n: usize) -> Result<(Vec<[f64; 2]>, [f64; 2]), String> {
    let mut lines = Lines {
        iter: text.lines().enumerate(),
    };
    let mut verts = Vec::with_capacity(n);
    for i in 0..n {
        let (ln, f) = lines.next_tagged(&i.to_string())?;
        let uv = parse_nums::<f64>(&f, 2, ln)?;
        verts.push([uv[0], uv[1]]);
    }
    let (ln, f) = lines.next_tagged("center")?;
    let c = parse_nums::<f64>(&f, 2, ln)?;
    match lines.iter.next() {
        Some((i, l)) => Err(format!(
            "oracle output line {}: unexpected trailing {l:?}",
            i + 1
        )),
        None => Ok((verts, [c[0], c[1]])),
    }
}

// ----------------------------------------------------------- matching ---

/// Tolerances are relative to the model size, but never tighter than
/// absolute `rel_tol` so tiny models near the origin are not over-strict.
fn point_scale(pts: &[[f64; 3]]) -> f64 {
    pts.iter()
        .flat_map(|p| p.iter())
        .fold(1.0_f64, |m, &c| m.max(c.abs()))
}

fn dist(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

type Cell = (i64, i64, i64);

/// Uniform grid whose cells are wider than the tolerance, so every partner
/// within tolerance lies in the query cell or one of its 26 neighbours.
struct Grid {
    cell: f64,
    buckets: HashMap<Cell, Vec<usize>>,
}

impl Grid {
    fn new(pts: &[[f64; 3]], tol: f64) -> Grid {
        let mut g = Grid {
            cell: 4.0 * tol,
            buckets: HashMap::with_capacity(pts.len()),
        };
        for (i, p) in pts.iter().enumerate() {
            let c = g.cell_of(p);
            g.buckets.entry(c).or_default().push(i);
        }
        g
    }

    fn cell_of(&self, p: &[f64; 3]) -> Cell {
        // `as` saturates (and maps NaN to 0), which is harmless: such
        // points just fail the distance test later.
        let k = |x: f64| (x / self.cell).floor() as i64;
        (k(p[0]), k(p[1]), k(p[2]))
    }

    fn neighbours(&self, p: &[f64; 3]) -> impl Iterator<Item = usize> + '_ {
        let (x, y, z) = self.cell_of(p);
        (-1..=1)
            .flat_map(move |dx| (-1..=1).flat_map(move |dy| (-1..=1).map(move |dz| (dx, dy, dz))))
            .filter_map(move |(dx, dy, dz)| {
                let c = (
                    x.saturating_add(dx),
                    y.saturating_add(dy),
                    z.saturating_add(dz),
                );
                self.buckets.get(&c)
            })
            .flatten()
            .copied()
    }
}

/// Nearest point of `theirs` to `p` by brute force; only used to make the
/// "no partner" error message useful.
fn nearest(p: &[f64; 3], theirs: &[[f64; 3]]) -> Option<(usize, f64)> {
    theirs
        .iter()
        .enumerate()
        .map(|(j, q)| (j, dist(p, q)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

fn no_partner_error(i: usize, p: &[f64; 3], theirs: &[[f64; 3]], tol: f64) -> String {
    let mut msg = format!("ours[{i}] = {p:?} has no partner within {tol:e}");
    if let Some((j, d)) = nearest(p, theirs) {
        let _ = write!(
            msg,
            "; nearest is theirs[{j}] = {:?} at distance {d:e}",
            theirs[j]
        );
    }
    msg
}

/// Among the candidates within `tol`, the nearest one not yet taken (so
/// coincident points in `theirs` still pair up one-to-one), else the nearest
/// taken one so the caller can report the collision.
fn best_candidate(
    p: &[f64; 3],
    theirs: &[[f64; 3]],
    grid: &Grid,
    owner: &[Option<usize>],
    tol: f64,
) -> Option<(usize, bool)> {
    let mut best: Option<(bool, f64, usize)> = None;
    for j in grid.neighbours(p) {
        let d = dist(p, &theirs[j]);
        let taken = owner[j].is_some();
        let better = best.is_none_or(|(bt, bd, _)| (taken, d) < (bt, bd));
        if d <= tol && better {
            best = Some((taken, d, j));
        }
    }
    best.map(|(taken, _, j)| (j, taken))
}

/// Order-independent bijection: `map[i]` is the index in `theirs` of the
/// point matching `ours[i]` within `rel_tol * max(1, max |coord of theirs|)`.
pub fn match_points(
    ours: &[[f64; 3]],
    theirs: &[[f64; 3]],
    rel_tol: f64,
) -> Result<Vec<usize>, String> {
    if ours.len() != theirs.len() {
        return Err(format!(
            "point counts differ: ours {} vs theirs {}",
            ours.len(),
            theirs.len()
        ));
    }
    let tol = rel_tol * point_scale(theirs);
    if !(tol > 0.0 && tol.is_finite()) {
        return Err(format!("invalid tolerance {tol} (rel_tol {rel_tol})"));
    }
    let grid = Grid::new(theirs, tol);
    let mut owner: Vec<Option<usize>> = vec![None; theirs.len()];
    let mut map = Vec::with_capacity(ours.len());
    for (i, p) in ours.iter().enumerate() {
        match best_candidate(p, theirs, &grid, &owner, tol) {
            None => return Err(no_partner_error(i, p, theirs, tol)),
            Some((j, true)) => {
                let k = owner[j].unwrap_or(usize::MAX);
                return Err(format!(
                    "not a bijection: ours[{k}] and ours[{i}] = {p:?} both match only theirs[{j}] = {:?}",
                    theirs[j]
                ));
            }
            Some((j, false)) => {
                owner[j] = Some(i);
                map.push(j);
            }
        }
    }
    Ok(map)
}

/// Largest `|a[i] - b[map[i]]|`, relative to the same scale `match_points`
/// uses (`max(1, max |coord of b|)`).
pub fn max_rel_diff(a: &[[f64; 3]], b: &[[f64; 3]], map: &[usize]) -> f64 {
    assert_eq!(
        a.len(),
        map.len(),
        "max_rel_diff: map length differs from a"
    );
    let scale = point_scale(b);
    a.iter()
        .zip(map)
        .map(|(p, &j)| dist(p, &b[j]) / scale)
        .fold(0.0, f64::max)
}

/// Rotation of `face` that is lexicographically smallest: equal for all
/// cyclic rotations, different for the reversed orientation.
fn canonical_rotation(face: &[u32]) -> Vec<u32> {
    let n = face.len();
    let rotated = |r: usize| {
        face[r..]
            .iter()
            .chain(&face[..r])
            .copied()
            .collect::<Vec<u32>>()
    };
    (0..n).map(rotated).min().unwrap_or_default()
}

fn map_face(face: &[u32], map: &[usize], fi: usize) -> Result<Vec<u32>, String> {
    face.iter()
        .map(|&v| match map.get(v as usize) {
            Some(&m) => u32::try_from(m).map_err(|_| format!("mapped index {m} exceeds u32")),
            None => Err(format!(
                "ours face {fi} {face:?}: vertex {v} outside map (len {})",
                map.len()
            )),
        })
        .collect()
}

/// Per canonical face: how often it occurs in ours and theirs, and one
/// occurrence of each for the error message.
#[derive(Default)]
struct FaceTally {
    ours: usize,
    theirs: usize,
    ours_example: Option<(usize, Vec<u32>)>,
    theirs_example: Option<usize>,
}

fn describe_mismatch(key: &[u32], t: &FaceTally) -> String {
    let ours = match &t.ours_example {
        Some((i, f)) => format!(", e.g. ours face {i} {f:?}"),
        None => String::new(),
    };
    let theirs = match t.theirs_example {
        Some(i) => format!(", e.g. theirs face {i}"),
        None => String::new(),
    };
    format!(
        "face {key:?} (in theirs' numbering) occurs {} times in ours{ours} but {} times in theirs{theirs}",
        t.ours, t.theirs
    )
}

/// After renumbering ours through `map`, both face lists must be equal as
/// multisets of faces up to cyclic rotation (orientation included).
pub fn same_faces(ours: &[Vec<u32>], theirs: &[Vec<u32>], map: &[usize]) -> Result<(), String> {
    let mut tally: HashMap<Vec<u32>, FaceTally> = HashMap::with_capacity(theirs.len());
    let mut order: Vec<Vec<u32>> = Vec::new();
    for (i, f) in ours.iter().enumerate() {
        let key = canonical_rotation(&map_face(f, map, i)?);
        let t = tally.entry(key.clone()).or_default();
        t.ours += 1;
        t.ours_example.get_or_insert_with(|| (i, f.clone()));
        order.push(key);
    }
    for (i, f) in theirs.iter().enumerate() {
        let key = canonical_rotation(f);
        let t = tally.entry(key.clone()).or_default();
        t.theirs += 1;
        t.theirs_example.get_or_insert(i);
        order.push(key);
    }
    // Walk in input order so the reported face is deterministic.
    match order.iter().find(|k| tally[*k].ours != tally[*k].theirs) {
        Some(k) => Err(format!(
            "face lists differ (ours {} faces, theirs {}): {}",
            ours.len(),
            theirs.len(),
            describe_mismatch(k, &tally[k])
        )),
        None => Ok(()),
    }
}

// ------------------------------------------------------------- face-varying ---

/// One level of `osd_oracle fvar`: per refined face (holes included, flagged in
/// `hole`), its corners' positions, face-varying values and their
/// `LimitFaceVarying`.
#[derive(Debug, Clone, Default)]
pub struct OracleFvarLevel {
    pub positions: Vec<Vec<[f64; 3]>>,
    pub values: Vec<Vec<[f64; 2]>>,
    pub limit: Vec<Vec<[f64; 2]>>,
    pub hole: Vec<bool>,
}

fn parse_pairs(fields: &[&str], line: usize, width: usize) -> Result<Vec<Vec<f64>>, String> {
    let n: usize = fields
        .get(1)
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| format!("oracle fvar line {line}: no corner count"))?;
    let nums = parse_nums::<f64>(&fields[2..], n * width, line)?;
    Ok(nums.chunks(width).map(<[f64]>::to_vec).collect())
}

/// The levels of `osd_oracle fvar`, and its patch evaluation at the points
/// (`[u, v, du_u, du_v, dv_u, dv_v]`, `None` on a hole).
pub type FvarOutput = (Vec<OracleFvarLevel>, Vec<Option<[f64; 6]>>);

/// Runs `osd_oracle fvar` on an OBJ file with `vt` corners (and `t` lines), `levels`
/// levels under face-varying rule `fvar` (CLI spelling) and `options`; with `points`,
/// also the channel's patch evaluation there: `[u, v, du_u, du_v, dv_u, dv_v]` or
/// `None` on a hole.
pub fn oracle_fvar_file(
    mesh_obj: &Path,
    levels: u32,
    fvar: &str,
    options: &OracleOptions,
    points: &[(usize, f64, f64)],
) -> Result<FvarOutput, String> {
    let mut args: Vec<OsString> = vec![
        mesh_obj.into(),
        "--levels".into(),
        levels.to_string().into(),
    ];
    args.push("--fvar".into());
    args.push(fvar.into());
    args.extend(options.flags());
    let file = write_points(points)?;
    if !points.is_empty() {
        args.push("--points".into());
        args.push(file.0.clone().into());
    }
    let text = run_oracle_args("fvar", &args)?;
    let mut out: Vec<OracleFvarLevel> = Vec::new();
    let mut evals = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let level = out.last_mut();
        match (fields.first().copied(), level) {
            (Some("fvlevel"), _) => out.push(OracleFvarLevel::default()),
            (Some("fp"), Some(l)) => l.positions.push(
                parse_pairs(&fields, i + 1, 3)?
                    .iter()
                    .map(|p| [p[0], p[1], p[2]])
                    .collect(),
            ),
            (Some("fv"), Some(l)) => l.values.push(
                parse_pairs(&fields, i + 1, 2)?
                    .iter()
                    .map(|p| [p[0], p[1]])
                    .collect(),
            ),
            (Some("fl"), Some(l)) => l.limit.push(
                parse_pairs(&fields, i + 1, 2)?
                    .iter()
                    .map(|p| [p[0], p[1]])
                    .collect(),
            ),
            (Some("holes"), Some(l)) => {
                let nf = l.values.len();
                l.hole = parse_holes(&fields[1..], i + 1, nf)?;
            }
            (Some("none"), _) => evals.push(None),
            (Some(_), _) => {
                let v = parse_nums::<f64>(&fields, 6, i + 1)?;
                evals.push(Some([v[0], v[1], v[2], v[3], v[4], v[5]]));
            }
            (None, _) => {}
        }
    }
    if out.len() != levels as usize || evals.len() != points.len() {
        return Err(format!(
            "oracle fvar printed {} levels and {} points, expected {levels} and {}",
            out.len(),
            evals.len(),
            points.len()
        ));
    }
    Ok((out, evals))
}
