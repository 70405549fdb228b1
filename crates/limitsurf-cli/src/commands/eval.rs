//! `limitsurf eval MESH --points FILE|- [--scheme S] [--boundary B] [--normals]
//! [--texture [--fvar F]] [-o FILE|-]`.
//!
//! Input: one point per line, `face u v` (0-based base face; `#` starts a comment, blank
//! lines are skipped). Output: one line per point, `x y z dux duy duz dvx dvy dvz`
//! (`nx ny nz` appended with `--normals`; with `--texture`, the limit of the cage's
//! texture coordinates and their derivatives `s t ds/du dt/du ds/dv dt/dv`), each
//! number with 17 significant digits.

use crate::scheme_arg::parse_scheme;
use anyhow::{Context, Result};
use clap::Args;
use limitsurf::eval::{EvalOptions, Evaluator, LimitSample, TextureEvaluator};
use limitsurf::Error;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Arguments of `eval`.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// Mesh file (.obj, .ply, .off).
    pub mesh: PathBuf,
    /// Points file, `face u v` per line, or `-` for standard input.
    #[arg(long, short = 'p')]
    pub points: PathBuf,
    /// Subdivision scheme: catmull-clark (cc), bounded, bounded:lambda=X, file:PATH.
    #[arg(long, default_value = "catmull-clark")]
    pub scheme: String,
    #[command(flatten)]
    pub rules: crate::cage_arg::RuleArgs,
    /// Append the unit normal to each line.
    #[arg(long)]
    pub normals: bool,
    /// Append the texture coordinates' limit and derivatives, `s t ds/du dt/du ds/dv
    /// dt/dv` (the cage's `vt`, under `--fvar`).
    #[arg(long)]
    pub texture: bool,
    /// Output file, or `-` (the default) for standard output.
    #[arg(long, short = 'o', default_value = "-")]
    pub output: PathBuf,
}

/// Run `eval`.
pub fn run(args: &EvalArgs) -> Result<()> {
    let scheme = parse_scheme(&args.scheme)?;
    let name = args.points.display().to_string();
    crate::outputs::input(&args.points);
    let text = read_points_text(&args.points)?;
    let (points, lines) = limitsurf::io::parse_points(&text, &name)?;
    let mesh_name = args.mesh.display().to_string();
    let crate::cage_arg::Cage {
        mesh,
        topology,
        rules,
    } = crate::cage_arg::read_cage(&args.mesh, &args.rules)?;
    crate::budget::check_evaluator(&mesh)?;
    let options = EvalOptions::default().with_rules(&rules);
    crate::scheme_arg::warn_about_shape(scheme.as_ref(), &topology);
    crate::progress::phase(format!(
        "building the exact evaluator of {} faces under {}",
        mesh.face_count(),
        scheme.name()
    ));
    let evaluator =
        Evaluator::new(&mesh, scheme.as_ref(), &options).map_err(|e| e.in_file(&mesh_name))?;
    let texture = if args.texture {
        Some(texture_evaluator(
            &mesh,
            &topology,
            scheme.as_ref(),
            &rules,
            &mesh_name,
        )?)
    } else {
        None
    };
    crate::progress::phase(format!("evaluating {} points", points.len()));
    let mut texture_samples = texture
        .as_ref()
        .map(|t| t.evaluate_many(&points).into_iter());
    // Every point is checked before anything is written: a bad point leaves no partial
    // output behind.
    let mut text = String::with_capacity(200 * points.len());
    for (sample, line) in evaluator.evaluate_many(&points).into_iter().zip(&lines) {
        let at = |e: Error| e.in_file(&format!("{name}: line {line}"));
        let s = sample.map_err(at)?;
        text.push_str(&format_sample(&s, args.normals));
        if let Some(t) = texture_samples.as_mut().and_then(Iterator::next) {
            let t = t.map_err(at)?;
            for x in [t.uv[0], t.uv[1], t.du[0], t.du[1], t.dv[0], t.dv[1]] {
                text.push(' ');
                text.push_str(&g17(x));
            }
        }
        text.push('\n');
    }
    crate::progress::finish();
    if args.output == Path::new("-") {
        crate::outputs::print(&text)
    } else {
        crate::outputs::bytes(&args.output, text.as_bytes())
    }
}

/// The exact evaluator of the cage's texture coordinates.
fn texture_evaluator(
    mesh: &limitsurf::mesh::PolyMesh,
    topology: &limitsurf::mesh::Topology,
    scheme: &dyn limitsurf::scheme::Scheme,
    rules: &limitsurf::refine::RefineOptions,
    mesh_name: &str,
) -> Result<TextureEvaluator> {
    Ok(TextureEvaluator::new(mesh, topology, scheme, rules)
        .map_err(|e| e.in_file(mesh_name))?
        .ok_or_else(|| {
            Error::invalid(
                mesh_name,
                "--texture: the cage has no texture coordinates (OBJ vt with f v/vt)",
            )
        })?)
}

fn read_points_text(path: &Path) -> Result<String> {
    let mut text = String::new();
    if path == Path::new("-") {
        std::io::stdin()
            .read_to_string(&mut text)
            .context("reading points from standard input")?;
    } else {
        text = std::fs::read_to_string(path).map_err(|e| {
            Error::invalid(
                path.display().to_string(),
                format!("cannot read points: {e}"),
            )
        })?;
    }
    Ok(text)
}

fn format_sample(s: &LimitSample, normals: bool) -> String {
    let mut values: Vec<f64> = s
        .position
        .iter()
        .chain(&s.du)
        .chain(&s.dv)
        .copied()
        .collect();
    if normals {
        values.extend(s.normal);
    }
    values.iter().map(|&x| g17(x)).collect::<Vec<_>>().join(" ")
}

/// `x` with 17 significant digits in C's `%.17g` style (enough to round-trip).
fn g17(x: f64) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "nan".into()
        } else if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    let sci = format!("{x:.16e}");
    let (mantissa, exp) = sci.split_once('e').expect("scientific format");
    let exp: i32 = exp.parse().expect("exponent");
    let trim = |s: &str| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if x == 0.0 {
        return if x.is_sign_negative() {
            "-0".into()
        } else {
            "0".into()
        };
    }
    if !(-5..17).contains(&exp) {
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", trim(mantissa), exp.abs())
    } else {
        let decimals = (16 - exp).max(0) as usize;
        trim(&format!("{x:.decimals$}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g17_matches_c() {
        for (x, s) in [
            (0.1, "0.10000000000000001"),
            (1.0, "1"),
            (-2.5, "-2.5"),
            (1e-7, "9.9999999999999995e-08"),
            (123456789012345680.0, "1.2345678901234568e+17"),
            (0.0, "0"),
            (1.0 / 3.0, "0.33333333333333331"),
        ] {
            assert_eq!(g17(x), s);
        }
        for x in [0.1, 1e-300, 5e-324, f64::MAX, -1.0 / 7.0, 12345.678] {
            assert_eq!(g17(x).parse::<f64>().unwrap(), x);
        }
    }
}
