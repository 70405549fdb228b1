//! The memory budget: a command estimates its peak memory from the request before it
//! starts, and refuses a request above the budget with the estimate and the largest
//! request that fits, rather than be killed by the operating system halfway.
//!
//! The budget is `--max-memory` (bytes, or with a K, M or G suffix), by default half of
//! the memory the system reports available (`MemAvailable` of `/proc/meminfo`; 4 GiB
//! where that cannot be read). The estimates are per element of the largest structure
//! a command builds, rounded up from peak resident sizes measured with
//! `/usr/bin/time -f %M` on `limitsurf shape torus-12x8` refined 4 levels (24 576 faces):
//! `refine -n 1..3` 250–280 bytes per output face, `tessellate --method exact -n 2, 3`
//! 1.2 kB per triangle, `eval` 1.4 kB per face of the evaluator's isolating level.

use anyhow::Result;
use limitsurf::mesh::{PolyMesh, INFINITELY_SHARP};
use std::sync::OnceLock;

/// Bytes per face of a refined level (plan, positions, output).
const PER_REFINED_FACE: f64 = 512.0;
/// Bytes per triangle of a polygonization (parameter mesh, samples, output, metrics).
const PER_TRIANGLE: f64 = 1536.0;
/// Bytes per face of the evaluator's isolating level.
const PER_ISOLATED_FACE: f64 = 1536.0;
/// Bytes per sample of the renderer's supersampled frame (depth, colour, normal).
const PER_SAMPLE: f64 = 32.0;
/// Levels beyond which the polygonizations refuse by themselves.
const MAX_POLYGONIZATION_LEVELS: u32 = 12;
/// The budget when the available memory cannot be read.
const FALLBACK: u64 = 4 << 30;

static BUDGET: OnceLock<(u64, String)> = OnceLock::new();

/// Set the budget from `--max-memory` (or the default when `None`).
pub fn set(max_memory: Option<&str>) -> Result<()> {
    let budget = match max_memory {
        Some(text) => (parse_size(text)?, "--max-memory".to_string()),
        None => match available() {
            Some(bytes) => (
                bytes / 2,
                "half the available memory; --max-memory to change it".to_string(),
            ),
            None => (
                FALLBACK,
                "the default, the available memory being unknown; --max-memory to change it"
                    .to_string(),
            ),
        },
    };
    let _ = BUDGET.set(budget);
    Ok(())
}

fn budget() -> &'static (u64, String) {
    BUDGET.get_or_init(|| (FALLBACK, "the default".to_string()))
}

/// Refuse `what` if `bytes` exceed the budget; `fits` names the largest request that
/// would fit, when there is one.
pub fn check(what: &str, bytes: f64, fits: Option<String>) -> Result<()> {
    let (limit, source) = budget();
    if bytes <= *limit as f64 {
        return Ok(());
    }
    let fits = fits.map(|f| format!("; {f} would fit")).unwrap_or_default();
    Err(limitsurf::Error::Unsupported(format!(
        "{what} needs about {} (estimated), over the memory budget of {} ({source}){fits}",
        human(bytes),
        human(*limit as f64)
    ))
    .into())
}

/// `refine` to `levels` levels.
pub fn check_refine(mesh: &PolyMesh, levels: usize) -> Result<()> {
    use limitsurf::refine::RefineOptions;
    let over_limit = refined_faces(mesh, levels) > RefineOptions::DEFAULT_MAX_FACES as f64;
    if levels > RefineOptions::MAX_LEVELS || over_limit {
        return Ok(()); // refused by the refinement itself, with its own reason
    }
    let bytes = |l: usize| refined_faces(mesh, l) * PER_REFINED_FACE;
    let fits = largest_fitting(levels, bytes).map(|l| format!("--levels {l}"));
    check(&format!("refining to level {levels}"), bytes(levels), fits)
}

/// The exact evaluator of `mesh` (its isolating refinement).
pub fn check_evaluator(mesh: &PolyMesh) -> Result<()> {
    check("exact evaluation of this cage", evaluator_bytes(mesh), None)
}

/// A polygonization at `levels` levels (and its evaluator).
pub fn check_polygonization(mesh: &PolyMesh, levels: u32) -> Result<()> {
    if levels > MAX_POLYGONIZATION_LEVELS {
        return Ok(()); // refused by the polygonization itself, with its own reason
    }
    let bytes =
        |n: usize| evaluator_bytes(mesh) + 2.0 * refined_faces(mesh, n.max(1)) * PER_TRIANGLE;
    let fits = largest_fitting(levels as usize, bytes).map(|n| format!("--levels {n}"));
    check(
        &format!("a polygonization at level {levels}"),
        bytes(levels as usize),
        fits,
    )
}

/// A rendered frame of `width` × `height` pixels at `supersample`² samples each.
pub fn check_frame(width: u32, height: u32, supersample: u32) -> Result<()> {
    let samples = f64::from(width) * f64::from(height) * f64::from(supersample).powi(2);
    check(
        &format!("a {width}×{height} frame at {supersample}×{supersample} samples per pixel"),
        samples * PER_SAMPLE,
        None,
    )
}

/// Faces after `levels` uniform steps.
fn refined_faces(mesh: &PolyMesh, levels: usize) -> f64 {
    if levels == 0 {
        return mesh.face_count() as f64;
    }
    mesh.face_vertices.len() as f64 * 4f64.powi(levels as i32 - 1)
}

/// The evaluator's isolating level is at least 1, and at least the levels semi-sharp
/// sharpness takes to run out.
fn evaluator_bytes(mesh: &PolyMesh) -> f64 {
    let tags = &mesh.tags;
    let sharpness = tags
        .creases
        .iter()
        .map(|c| c.sharpness)
        .chain(tags.corners.iter().map(|c| c.sharpness))
        .filter(|&s| s > 0.0 && s < INFINITELY_SHARP)
        .fold(0.0f32, f32::max);
    let levels = (sharpness.ceil() as usize).max(1);
    refined_faces(mesh, levels) * PER_ISOLATED_FACE
}

/// The largest of `0..requested` whose estimate fits the budget.
fn largest_fitting(requested: usize, bytes: impl Fn(usize) -> f64) -> Option<usize> {
    let limit = budget().0 as f64;
    (0..requested).rev().find(|&l| bytes(l) <= limit)
}

fn available() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// Bytes from `4G`, `512M`, `100K` or a plain number.
fn parse_size(text: &str) -> Result<u64> {
    let t = text.trim();
    let (number, scale) = match t.chars().last().map(|c| c.to_ascii_uppercase()) {
        Some('G') => (&t[..t.len() - 1], 1u64 << 30),
        Some('M') => (&t[..t.len() - 1], 1 << 20),
        Some('K') => (&t[..t.len() - 1], 1 << 10),
        _ => (t, 1),
    };
    let value: f64 = number.parse().map_err(|_| {
        limitsurf::Error::invalid(
            "--max-memory",
            format!("'{text}' is not a size; give bytes or a number with K, M or G"),
        )
    })?;
    if !(value.is_finite() && value > 0.0) {
        return Err(limitsurf::Error::invalid(
            "--max-memory",
            format!("'{text}': the budget must be positive"),
        )
        .into());
    }
    Ok((value * scale as f64).min(u64::MAX as f64) as u64)
}

fn human(bytes: f64) -> String {
    const UNITS: [&str; 5] = ["B", "KiB", "MiB", "GiB", "TiB"];
    let mut v = bytes;
    let mut unit = 0;
    while v >= 1024.0 && unit + 1 < UNITS.len() {
        v /= 1024.0;
        unit += 1;
    }
    format!("{v:.1} {}", UNITS[unit])
}
