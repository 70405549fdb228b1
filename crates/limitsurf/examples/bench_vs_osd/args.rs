//! The command line of `bench_vs_osd`.

use limitsurf::eval::Isolation;

pub const DEFAULT_REPS: u32 = 5;

/// A part of the comparison that `--only` can select.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Section {
    Refine,
    Eval,
    Memory,
    Tessellate,
}

impl Section {
    /// In the order they run and print.
    pub const ALL: [Section; 4] = [
        Section::Refine,
        Section::Eval,
        Section::Memory,
        Section::Tessellate,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Section::Refine => "refine",
            Section::Eval => "eval",
            Section::Memory => "memory",
            Section::Tessellate => "tessellate",
        }
    }

    fn parse(s: &str) -> Result<Section, String> {
        Section::ALL
            .into_iter()
            .find(|x| x.name() == s)
            .ok_or_else(|| {
                format!("--only: unknown section {s:?} (refine, eval, memory, tessellate)")
            })
    }
}

pub struct Args {
    pub reps: u32,
    pub json: bool,
    /// Sections to run, in [`Section::ALL`] order.
    pub only: Vec<Section>,
    /// Internal: measure one memory case in this (fresh) process and print its JSON
    /// line; the memory section re-runs this program with `--memory-child CASE`.
    pub memory_child: Option<String>,
    /// How limitsurf's evaluators isolate (`--isolation`, default adaptive).
    pub isolation: Isolation,
    /// `--profile-eval SET`: evaluate only this set (its label's first letter or the
    /// pole's valence), with limitsurf alone, on one thread, `reps` times, for a
    /// profiler (`perf record`, `valgrind --tool=callgrind`).
    pub profile_eval: Option<String>,
}

pub fn usage() -> String {
    format!(
        "usage: bench_vs_osd [--reps R] [--json] [--only SECTION[,SECTION]] \
         [--isolation adaptive|uniform]\n  \
         --reps R   runs per measurement, medians reported (default {DEFAULT_REPS})\n  \
         --json     print every row as one JSON object instead of Markdown tables\n  \
         --only S   run only these sections: refine, eval, memory, tessellate \
         (default: all)\n  \
         --isolation I   limitsurf's evaluators isolate adaptively (default) or uniformly\n  \
         --profile-eval SET   only limitsurf's evaluation of one set (a, b, c, d, e, pole8, \
         pole64, pole360), one thread, R times: for a profiler"
    )
}

/// The arguments, or `None` for `--help`.
pub fn parse() -> Result<Option<Args>, String> {
    let mut args = Args {
        reps: DEFAULT_REPS,
        json: false,
        only: Section::ALL.to_vec(),
        memory_child: None,
        isolation: Isolation::Adaptive,
        profile_eval: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut value = |flag: &str| it.next().ok_or_else(|| format!("{flag} needs a value"));
        match a.as_str() {
            "--reps" => {
                let v = value("--reps")?;
                args.reps = v
                    .parse()
                    .ok()
                    .filter(|&r| r > 0)
                    .ok_or_else(|| format!("--reps: expected a positive integer, got {v:?}"))?;
            }
            "--json" => args.json = true,
            "--only" => {
                let chosen = value("--only")?
                    .split(',')
                    .map(|s| Section::parse(s.trim()))
                    .collect::<Result<Vec<_>, _>>()?;
                args.only = Section::ALL
                    .into_iter()
                    .filter(|s| chosen.contains(s))
                    .collect();
            }
            "--memory-child" => args.memory_child = Some(value("--memory-child")?),
            "--profile-eval" => args.profile_eval = Some(value("--profile-eval")?),
            "--isolation" => {
                args.isolation = match value("--isolation")?.as_str() {
                    "adaptive" => Isolation::Adaptive,
                    "uniform" => Isolation::Uniform,
                    v => {
                        return Err(format!(
                            "--isolation: expected adaptive or uniform, got {v:?}"
                        ))
                    }
                };
                set_isolation(args.isolation);
            }
            "-h" | "--help" => return Ok(None),
            other => return Err(format!("unknown argument {other:?}\n{}", usage())),
        }
    }
    Ok(Some(args))
}

static ISOLATION: std::sync::OnceLock<Isolation> = std::sync::OnceLock::new();

fn set_isolation(isolation: Isolation) {
    // Parsed once per process; a repeated flag keeps the first value.
    let _ = ISOLATION.set(isolation);
}

/// The isolation `--isolation` chose (adaptive without the flag).
pub fn isolation() -> Isolation {
    ISOLATION.get().copied().unwrap_or_default()
}

/// The flag that passes the chosen isolation on to a child process.
pub fn isolation_flag() -> [&'static str; 2] {
    match isolation() {
        Isolation::Adaptive => ["--isolation", "adaptive"],
        Isolation::Uniform => ["--isolation", "uniform"],
    }
}
