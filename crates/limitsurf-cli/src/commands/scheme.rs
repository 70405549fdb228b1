//! `limitsurf scheme analyze --valence N [--scheme S] [--reach one-ring|two-ring] [--json]`.

use crate::scheme_arg::parse_scheme;
use anyhow::Result;
use clap::{Args, Subcommand};
use limitsurf::analysis::{tune, Analysis, Characteristic, Curvature};
use limitsurf::metrics::{data_sign, scheme_report, FanLayout, Quadratic, RingCurvature};
use limitsurf::scheme::Reach;

/// Arguments of `scheme`.
#[derive(Debug, Args)]
pub struct SchemeArgs {
    #[command(subcommand)]
    pub command: SchemeCommand,
}

/// Sub-commands of `scheme`.
#[derive(Debug, Subcommand)]
pub enum SchemeCommand {
    /// Spectrum, limit and tangent stencils of a scheme at one valence.
    Analyze(AnalyzeArgs),
    /// Tune the bounded family's lambda per valence (minimal cup-curvature variation).
    Tune(TuneArgs),
    /// Write a scheme's rules at some valences as a scheme file (.toml or .json).
    Export(ExportArgs),
}

/// Arguments of `scheme export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// The scheme to write out.
    #[arg(long, default_value = "catmull-clark")]
    pub scheme: String,
    /// Valences: a range like 3-8 or a list like 3,5,8 (4 is skipped).
    #[arg(long, default_value = "3-8")]
    pub valences: String,
    /// Neighbourhood of the stencils: one-ring or two-ring.
    #[arg(long, default_value = "one-ring")]
    pub reach: String,
    /// Name written into the file (default: the scheme's name).
    #[arg(long)]
    pub name: Option<String>,
    /// Output file (.toml or .json).
    #[arg(long, short = 'o')]
    pub output: std::path::PathBuf,
}

/// Arguments of `scheme tune`.
#[derive(Debug, Args)]
pub struct TuneArgs {
    /// Valences to tune: a range like 3-16, or a comma list like 3,5,8.
    #[arg(long, default_value = "3-16")]
    pub valences: String,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// The family tuned: bounded (the 1-ring family) or bounded-2ring (the
    /// eigenvector-designed 2-ring family; about 30 s per valence).
    #[arg(long, default_value = "bounded")]
    pub family: String,
    /// Instead of choosing lambda, keep --lambda fixed and tune the 2-ring rules.
    #[arg(long, requires = "lambda")]
    pub two_ring: bool,
    /// The fixed lambda of --two-ring.
    #[arg(long)]
    pub lambda: Option<f64>,
    /// Objective evaluations per valence for --two-ring.
    #[arg(long, default_value_t = limitsurf::analysis::MAX_EVALUATIONS)]
    pub evaluations: usize,
}

/// Arguments of `scheme analyze`.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// Valence of the extraordinary vertex (3 or more).
    #[arg(long)]
    pub valence: usize,
    /// Subdivision scheme: catmull-clark (cc), bounded, bounded:lambda=X, bounded-2ring,
    /// bounded-2ring:lambda=X or file:PATH.
    #[arg(long, default_value = "catmull-clark")]
    pub scheme: String,
    /// Neighbourhood of the local subdivision matrix: one-ring (2n+1), two-ring (6n+1),
    /// or auto (the 1-ring unless the scheme's rules read the 2-ring).
    #[arg(long, default_value = "auto")]
    pub reach: String,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Also plot the spectrum (of the 2-ring matrix: eigenvalues in the complex plane
    /// and sorted moduli, λ and μ marked) to this PNG.
    #[arg(long)]
    pub plot: Option<std::path::PathBuf>,
}

/// Run `scheme ...`.
pub fn run(args: &SchemeArgs) -> Result<()> {
    match &args.command {
        SchemeCommand::Analyze(a) => analyze_command(a),
        SchemeCommand::Tune(t) => tune_command(t),
        SchemeCommand::Export(e) => export_command(e),
    }
}

fn analyze_command(args: &AnalyzeArgs) -> Result<()> {
    let scheme = parse_scheme(&args.scheme)?;
    let reach = match args.reach.as_str() {
        "auto" => None,
        r => Some(parse_reach(r)?),
    };
    crate::progress::phase(format!(
        "analysing {} at valence {}",
        scheme.name(),
        args.valence
    ));
    let report = scheme_report(scheme.as_ref(), args.valence, reach)?;
    crate::progress::finish();
    if args.json {
        crate::say!("{}", serde_json::to_string(&report.to_json())?)?;
    } else {
        crate::outputs::print(&format!(
            "{}{}",
            text(&report.analysis, &scheme.name()),
            characteristic_text(&report.characteristic)
        ))?;
        for d in &report.data {
            crate::say!("  {}", data_text(d.layout, &d.data, &d.rings))?;
        }
    }
    if let Some(path) = &args.plot {
        let png = crate::commands::demo_plots::spectrum_plot(
            scheme.as_ref(),
            args.valence,
            &scheme.name(),
        )?;
        crate::outputs::bytes(path, &png)?;
        eprintln!("limitsurf: wrote {}", path.display());
    }
    Ok(())
}

fn data_text(layout: FanLayout, q: &Quadratic, rings: &[RingCurvature]) -> String {
    let max_abs = |r: &RingCurvature| r.k_min.abs().max(r.k_max.abs());
    let (first, last) = (&rings[0], &rings[rings.len() - 1]);
    let wrong = rings
        .iter()
        .filter(|r| r.k_min <= 0.0 && r.k_max >= 0.0)
        .count();
    format!(
        "data z = {:<12} {:<5} fan: K {} over rings {}-{} ({} rings with both signs); \
         max |K| {:.4e} in ring {}, {:.4e} in ring {}",
        q.name(),
        if layout == FanLayout::Star {
            "star"
        } else {
            "polar"
        },
        data_sign(rings),
        first.ring,
        last.ring,
        wrong,
        max_abs(first),
        first.ring,
        max_abs(last),
        last.ring,
    )
}

fn text(a: &Analysis, scheme: &str) -> String {
    let n = a.valence;
    let top: Vec<String> = a
        .spectrum
        .values
        .iter()
        .take(10)
        .map(|z| {
            if z.im.abs() < 1e-12 {
                format!("{:.6}", z.re)
            } else {
                format!("{:.6}{:+.6}i", z.re, z.im)
            }
        })
        .collect();
    let l = &a.stencils.limit;
    format!(
        "{scheme} at valence {n} ({} points)\n  lambda {:.12}  mu {:.12}  mu/lambda^2 {:.6}\n  \
         largest eigenvalues  {}\n  limit stencil        center {:.9}, edge {:.9}, face {:.9}\n",
        a.matrix.size,
        a.lambda,
        a.mu,
        a.mu / (a.lambda * a.lambda),
        top.join(", "),
        l[0],
        l[1],
        l[n + 1],
    )
}

fn curvature_text(c: &Curvature) -> String {
    if c.one_sign {
        format!(
            "K in [{:.4e}, {:.4e}], one sign, max/min {:.4}",
            c.k_min, c.k_max, c.ratio
        )
    } else {
        format!("K in [{:.4e}, {:.4e}], changes sign", c.k_min, c.k_max)
    }
}

fn characteristic_text(c: &Characteristic) -> String {
    format!(
        "  characteristic map   {}, {} (winding {}, Jacobian from {:.4} to {:.4} of its largest)\n  \
         1-ring shape         face/edge radius {:.4}{}\n  \
         cup curvature        {}\n  saddle curvature     {}\n                       {}\n",
        if c.regular { "regular" } else { "NOT regular" },
        if c.injective { "injective" } else { "NOT injective" },
        c.winding,
        c.jacobian_range[0],
        c.jacobian_range[1],
        c.ring_shape,
        if c.ring_shape < 1.0 { " (a star: face points inside the edge points)" } else { "" },
        curvature_text(&c.cup),
        curvature_text(&c.saddles[0]),
        curvature_text(&c.saddles[1]),
    )
}

fn parse_valences(text: &str) -> Result<Vec<usize>> {
    Ok(limitsurf::metrics::parse_valences(text)?)
}

fn tune_command(args: &TuneArgs) -> Result<()> {
    let valences = parse_valences(&args.valences)?;
    if let (true, Some(lambda)) = (args.two_ring, args.lambda) {
        return tune_ring_command(&valences, lambda, args.evaluations, args.json);
    }
    match args.family.as_str() {
        "bounded" => {}
        "bounded-2ring" => return tune_two_ring_command(&valences, args.json),
        other => {
            return Err(limitsurf::Error::invalid(
                "--family",
                format!("unknown family '{other}'; expected bounded or bounded-2ring"),
            )
            .into())
        }
    }
    let progress = crate::progress::counted("tuning λ of the 1-ring family", valences.len() as u64);
    let results = valences
        .iter()
        .map(|&n| {
            let t = tune(n);
            progress.inc();
            t
        })
        .collect::<Result<Vec<_>, _>>()?;
    crate::progress::finish();
    if args.json {
        let v = limitsurf::metrics::bounded_json(&results);
        crate::say!("{}", serde_json::to_string(&v)?)?;
        return Ok(());
    }
    let ratio = |x: f64| {
        if x.is_finite() {
            format!("{x:.4}")
        } else {
            "changes sign".into()
        }
    };
    crate::say!("| valence | tuned λ | cup max/min K | saddle max/min K | characteristic map | largest λ with convex cup |")?;
    crate::say!("|---:|---:|---:|---:|---|---:|")?;
    for t in &results {
        crate::say!(
            "| {} | {:.4} | {} | {} | {} | {} |",
            t.valence,
            t.lambda,
            ratio(t.cup_ratio),
            ratio(t.saddle_ratios[0].max(t.saddle_ratios[1])),
            if t.regular {
                "regular, injective"
            } else {
                "NOT regular"
            },
            t.largest_convex_lambda
                .map_or("none".into(), |l| format!("{l:.2}")),
        )?;
    }
    Ok(())
}

fn tune_two_ring_command(valences: &[usize], as_json: bool) -> Result<()> {
    let mut results = Vec::new();
    for (i, &n) in valences.iter().enumerate() {
        crate::progress::phase(format!(
            "tuning bounded-2ring at valence {n} ({} of {}; 20 to 40 s each)",
            i + 1,
            valences.len()
        ));
        let t = std::time::Instant::now();
        results.push(limitsurf::design::tune_two_ring(n)?);
        crate::progress::finish();
        eprintln!(
            "limitsurf: valence {n} tuned in {:.1} s",
            t.elapsed().as_secs_f64()
        );
    }
    if as_json {
        let v = limitsurf::metrics::two_ring_family_json(&results);
        crate::say!("{}", serde_json::to_string(&v)?)?;
        return Ok(());
    }
    crate::say!("| valence | tuned λ | cup max/min K | largest λ with convex cup |")?;
    crate::say!("|---:|---:|---:|---:|")?;
    for t in &results {
        crate::say!(
            "| {} | {:.3} | {} | {} |",
            t.valence,
            t.lambda,
            if t.cup_ratio.is_finite() {
                format!("{:.4}", t.cup_ratio)
            } else {
                "not convex".into()
            },
            t.largest_convex_lambda
                .map_or("none".into(), |l| format!("{l:.3}")),
        )?;
    }
    Ok(())
}

fn parse_reach(text: &str) -> Result<Reach> {
    match text {
        "one-ring" => Ok(Reach::OneRing),
        "two-ring" => Ok(Reach::TwoRing),
        other => Err(limitsurf::Error::invalid(
            "--reach",
            format!("unknown reach '{other}'; expected one-ring or two-ring"),
        )
        .into()),
    }
}

fn export_command(args: &ExportArgs) -> Result<()> {
    let scheme = parse_scheme(&args.scheme)?;
    let reach = parse_reach(&args.reach)?;
    let valences = parse_valences(&args.valences)?;
    let name = args.name.clone().unwrap_or_else(|| scheme.name());
    let file = limitsurf::analysis::export_scheme(scheme.as_ref(), &name, &valences, reach)?;
    crate::outputs::file(&args.output, |temp| {
        Ok(limitsurf::analysis::write_scheme_file(&file, temp)?)
    })?;
    eprintln!(
        "limitsurf: wrote {} ({}, valences {:?})",
        args.output.display(),
        name,
        file.valence.iter().map(|v| v.n).collect::<Vec<_>>()
    );
    Ok(())
}

fn tune_ring_command(valences: &[usize], lambda: f64, budget: usize, as_json: bool) -> Result<()> {
    let results = valences
        .iter()
        .enumerate()
        .map(|(i, &n)| {
            let progress = crate::progress::counted(
                format!(
                    "tuning the 2-ring rules at valence {n} ({} of {})",
                    i + 1,
                    valences.len()
                ),
                budget as u64 + 2,
            );
            limitsurf::analysis::tune_ring_reporting(n, lambda, budget, &|| progress.inc())
        })
        .collect::<Result<Vec<_>, _>>()?;
    crate::progress::finish();
    if as_json {
        let v = limitsurf::metrics::ring_rules_json(&results);
        crate::say!("{}", serde_json::to_string(&v)?)?;
        return Ok(());
    }
    crate::say!("| valence | λ | 2-ring parameters | cup max/min K | −K_min/K_max, tuned | −K_min/K_max, 1-ring family | largest other eigenvalue |")?;
    crate::say!("|---:|---:|---|---:|---:|---:|---:|")?;
    for t in &results {
        let cup = if t.cup_ratio.is_finite() {
            format!("{:.4}", t.cup_ratio)
        } else {
            "changes sign".into()
        };
        let negative = |o: f64| {
            if o >= 1e3 {
                format!("{:.4}", o - 1e3)
            } else {
                "0 (convex)".into()
            }
        };
        let p: Vec<String> = t.params.iter().map(|x| format!("{x:.4}")).collect();
        crate::say!(
            "| {} | {} | {} | {} | {} | {} | {:.4} |",
            t.valence,
            t.lambda,
            p.join(", "),
            cup,
            negative(t.objective),
            negative(t.objective_one_ring),
            t.largest_other
        )?;
    }
    Ok(())
}
