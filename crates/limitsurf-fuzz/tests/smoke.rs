//! The fuzz targets' smoke run, on the stable toolchain: for each target, every file of
//! `fuzz/corpus/<target>/` and `fuzz/regressions/<target>/`, then a seeded mutation loop
//! over them for a short time budget. A panic in a target fails the test by itself.
//!
//! `LIMITSURF_FUZZ_SECONDS` sets the budget per target (default 2, replay included, and
//! at least half of it for mutants; a time budget, not a bound the test asserts: the
//! replay always runs to the end). The long runs are cargo-fuzz's: see `fuzz/README.md`.

use limitsurf_fuzz::{Target, TARGETS};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz")
}

/// The files of `dir`, sorted by name (none when it does not exist).
fn files(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            (p, bytes)
        })
        .collect()
}

/// xorshift64*: a small seeded generator, so that a failing loop can be replayed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }

    fn byte(&mut self) -> u8 {
        // Mostly random bytes; sometimes one of the bytes parsers care about.
        const INTERESTING: &[u8] = b"0123456789 \n\t-+.eE#/\\{}[]=,\"'\r\x00\xff\x7f\x80";
        if self.below(4) == 0 {
            INTERESTING[self.below(INTERESTING.len())]
        } else {
            self.next() as u8
        }
    }
}

/// One to four mutations of `input`: flip bits, set bytes, insert or delete runs,
/// duplicate a run, or splice in a piece of another corpus entry.
fn mutate(rng: &mut Rng, input: &[u8], corpus: &[Vec<u8>]) -> Vec<u8> {
    const MAX_LEN: usize = 8192;
    let mut out = input.to_vec();
    for _ in 0..1 + rng.below(4) {
        let len = out.len();
        match rng.below(7) {
            0 if len > 0 => {
                let i = rng.below(len);
                out[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let i = rng.below(len);
                out[i] = rng.byte();
            }
            2 => {
                let at = rng.below(len + 1);
                let run: Vec<u8> = (0..1 + rng.below(8)).map(|_| rng.byte()).collect();
                out.splice(at..at, run);
            }
            3 if len > 0 => {
                let at = rng.below(len);
                let end = (at + 1 + rng.below(16)).min(len);
                out.drain(at..end);
            }
            4 if len > 0 => {
                let at = rng.below(len);
                let end = (at + 1 + rng.below(32)).min(len);
                let run = out[at..end].to_vec();
                let to = rng.below(out.len() + 1);
                out.splice(to..to, run);
            }
            5 if !corpus.is_empty() => {
                let other = &corpus[rng.below(corpus.len())];
                if !other.is_empty() {
                    let a = rng.below(other.len());
                    let b = (a + 1 + rng.below(64)).min(other.len());
                    let at = rng.below(len + 1);
                    let cut = (at + rng.below(64)).min(len);
                    out.splice(at..cut, other[a..b].iter().copied());
                }
            }
            6 if len > 0 => {
                // A number made big: a digit run repeated.
                let i = rng.below(len);
                if out[i].is_ascii_digit() {
                    let digits = vec![out[i]; 1 + rng.below(24)];
                    out.splice(i..i, digits);
                }
            }
            _ => {}
        }
    }
    out.truncate(MAX_LEN);
    out
}

fn budget() -> Duration {
    let seconds = std::env::var("LIMITSURF_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .filter(|s| s.is_finite() && *s >= 0.0)
        .unwrap_or(2.0);
    Duration::from_secs_f64(seconds)
}

fn smoke(name: &str, target: Target) {
    let dir = fuzz_dir();
    let corpus = files(&dir.join("corpus").join(name));
    let regressions = files(&dir.join("regressions").join(name));
    assert!(
        !corpus.is_empty(),
        "no seed corpus in fuzz/corpus/{name}/ (see fuzz/README.md)"
    );
    // The budget counts the replay too: mutants fill whatever time it leaves.
    let start = Instant::now();
    for (path, bytes) in corpus.iter().chain(&regressions) {
        eprintln!("{name}: {}", path.display());
        target(bytes);
    }
    let inputs: Vec<Vec<u8>> = corpus.into_iter().map(|(_, b)| b).collect();
    // A fixed seed per target: the same mutants every run, so a failure reproduces.
    let seed = name.bytes().fold(0x9E37_79B9_7F4A_7C15u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01B3)
    });
    let mut rng = Rng(seed | 1);
    let mut runs = 0u64;
    // Mutants until the budget is spent, and for at least half of it after a long replay.
    let deadline = (start + budget()).max(Instant::now() + budget() / 2);
    while Instant::now() < deadline {
        let input = &inputs[rng.below(inputs.len())];
        let mutant = mutate(&mut rng, input, &inputs);
        let caught = std::panic::catch_unwind(|| target(&mutant));
        if let Err(panic) = caught {
            let path = std::env::temp_dir().join(format!("limitsurf-fuzz-{name}-crash"));
            let _ = std::fs::write(&path, &mutant);
            std::panic::resume_unwind(Box::new(format!(
                "{name}: mutant {runs} panicked (input saved to {}): {:?}",
                path.display(),
                panic
                    .downcast_ref::<String>()
                    .map(String::as_str)
                    .or_else(|| panic.downcast_ref::<&str>().copied())
            )));
        }
        runs += 1;
    }
    eprintln!("{name}: {runs} mutants in {:.1?}", start.elapsed());
}

#[test]
fn obj() {
    smoke("obj", limitsurf_fuzz::obj);
}

#[test]
fn ply() {
    smoke("ply", limitsurf_fuzz::ply);
}

#[test]
fn off() {
    smoke("off", limitsurf_fuzz::off);
}

#[test]
fn scheme_file() {
    smoke("scheme_file", limitsurf_fuzz::scheme_file);
}

#[test]
fn points() {
    smoke("points", limitsurf_fuzz::points);
}

#[test]
fn pipeline() {
    smoke("pipeline", limitsurf_fuzz::pipeline);
}

/// Every target has a test above, and a `fuzz/fuzz_targets/<name>.rs`.
#[test]
fn every_target_is_smoked_and_has_a_fuzz_target() {
    let names: Vec<&str> = TARGETS.iter().map(|(n, _)| *n).collect();
    assert_eq!(
        names,
        ["obj", "ply", "off", "scheme_file", "points", "pipeline"]
    );
    for name in names {
        let path = fuzz_dir().join("fuzz_targets").join(format!("{name}.rs"));
        assert!(path.is_file(), "missing {}", path.display());
    }
}
