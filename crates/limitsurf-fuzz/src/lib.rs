//! The bodies of limitsurf's fuzz targets, as plain functions of the input bytes.
//!
//! `fuzz/` (a cargo-fuzz crate outside the workspace) wraps each in a `fuzz_target!`,
//! and `tests/smoke.rs` replays the corpora and runs a short mutation loop over them on
//! the stable toolchain. Every body must return normally on any input: the library
//! answers bad input with an `Err`, which is fine; a panic (an `assert!` on an invariant
//! here included) is a bug. See `fuzz/README.md` for what each target checks.

mod checks;
mod mesh_files;
mod pipeline;
mod points;
mod scheme_file;

pub use mesh_files::{obj, off, ply};
pub use pipeline::{pipeline, PipelineCase};
pub use points::points;
pub use scheme_file::scheme_file;

/// A target body.
pub type Target = fn(&[u8]);

/// Every target, by the name of its `fuzz/fuzz_targets/<name>.rs` and corpus directory.
pub const TARGETS: [(&str, Target); 6] = [
    ("obj", obj),
    ("ply", ply),
    ("off", off),
    ("scheme_file", scheme_file),
    ("points", points),
    ("pipeline", pipeline),
];

/// The target called `name`.
pub fn target(name: &str) -> Option<Target> {
    TARGETS.iter().find(|(n, _)| *n == name).map(|&(_, t)| t)
}
