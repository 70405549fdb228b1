//! The demo's plots: the data come from the library (analysis, exact evaluation,
//! metrics), the drawing from limitsurf-plot. Also used by `scheme analyze --plot`
//! and `compare --plot`.

use anyhow::Result;
use limitsurf::analysis::analyze;
use limitsurf::eval::Evaluator;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::metrics::{curvature_along_ray, measure, spoke_ratios, Fidelity, RayDirection};
use limitsurf::scheme::{CatmullClark, Reach, Scheme};
use limitsurf::tessellate::{tessellate, Method, TessellateOptions};
use limitsurf_plot::{
    curvature_png, fidelity_png, spectrum_png, spoke_ratio_png, CurvaturePlot, FidelityPlot,
    FidelityPoint, PlotSize, Series, SpectrumPlot, SpokePlot,
};
use std::path::{Path, PathBuf};

/// What the plots need of one scheme's run.
pub struct PlotRun<'a> {
    pub slug: &'a str,
    pub title: &'a str,
    pub scheme: &'a dyn Scheme,
    pub surface: &'a Evaluator,
    /// The six methods' fidelity, already measured at level `level`.
    pub fidelity: &'a [Fidelity],
    pub level: u32,
}

/// Levels of the spoke-ratio plot.
const SPOKE_LEVELS: u32 = 6;
/// Levels of the fidelity-against-triangles plot.
const FIDELITY_LEVELS: [u32; 3] = [2, 3, 4];

/// Write every plot of the demo; returns the paths.
pub fn write_plots(
    dir: &Path,
    mesh: &PolyMesh,
    topology: &Topology,
    ev: usize,
    runs: &[PlotRun],
) -> Result<Vec<PathBuf>> {
    let valence = topology.valence(ev);
    let mut out = Vec::new();
    for run in runs {
        let png = spectrum_plot(run.scheme, valence, run.title)?;
        out.push(write(dir, &format!("spectrum-{}.png", run.slug), &png)?);
        let png = curvature_plot(run.surface, topology, ev, run.title)?;
        out.push(write(dir, &format!("curvature-{}.png", run.slug), &png)?);
    }
    if let Some(first) = runs.first() {
        let known = (first.level, first.fidelity);
        let png = fidelity_plot(
            mesh,
            first.scheme,
            first.surface,
            &FIDELITY_LEVELS,
            known,
            first.title,
        )?;
        out.push(write(dir, &format!("fidelity-{}.png", first.slug), &png)?);
    }
    let mut schemes: Vec<(&str, &dyn Scheme)> = vec![("Catmull-Clark", &CatmullClark)];
    schemes.extend(runs.iter().map(|r| (r.title, r.scheme)));
    let png = spoke_plot(mesh, ev, &schemes)?;
    out.push(write(dir, "spoke-ratio.png", &png)?);
    Ok(out)
}

fn write(dir: &Path, name: &str, png: &[u8]) -> Result<PathBuf> {
    let path = dir.join(name);
    crate::outputs::bytes(&path, png)?;
    Ok(path)
}

/// The spectrum of `scheme`'s 2-ring subdivision matrix at `valence`.
pub fn spectrum_plot(scheme: &dyn Scheme, valence: usize, title: &str) -> Result<Vec<u8>> {
    let a = analyze(scheme, valence, Reach::TwoRing)?;
    let plot = SpectrumPlot {
        title: format!(
            "{title}: spectrum at valence {valence} (2-ring, {} points)",
            a.matrix.size
        ),
        eigenvalues: a.spectrum.values.iter().map(|e| (e.re, e.im)).collect(),
        lambda: a.lambda,
        mu: a.mu,
    };
    Ok(spectrum_png(&plot, PlotSize::default())?)
}

/// Gaussian and mean curvature along three rays from vertex `ev` in its first quad
/// face, from exact evaluation, over 12 levels.
pub fn curvature_plot(
    surface: &Evaluator,
    topology: &Topology,
    ev: usize,
    title: &str,
) -> Result<Vec<u8>> {
    let face = (0..topology.face_count())
        .find(|&f| topology.face(f).len() == 4 && topology.face(f).contains(&(ev as u32)))
        .ok_or_else(|| {
            limitsurf::Error::invalid("curvature plot", format!("vertex {ev} has no quad face"))
        })?;
    let (mut gaussian, mut mean) = (Vec::new(), Vec::new());
    for d in RayDirection::ALL {
        let ray = curvature_along_ray(surface, topology, ev, face, d, 12, 193)?;
        let finite = |v: f64| v.is_finite();
        let k = ray
            .iter()
            .filter(|s| finite(s.gaussian))
            .map(|s| (s.distance, s.gaussian))
            .collect();
        let h = ray
            .iter()
            .filter(|s| finite(s.mean))
            .map(|s| (s.distance, s.mean))
            .collect();
        gaussian.push(Series::new(format!("{} ray", d.name()), k));
        mean.push(Series::new(format!("{} ray", d.name()), h));
    }
    let plot = CurvaturePlot {
        title: format!("{title}: curvature along rays from the EV (exact evaluation)"),
        x_label: "distance from the EV".into(),
        gaussian,
        mean,
    };
    Ok(curvature_png(&plot, PlotSize::new(1100, 550))?)
}

/// Max and RMS normal deviation against triangle count, six methods at `levels`; the
/// rows of `known.0` are `known.1`, measured already.
pub fn fidelity_plot(
    mesh: &PolyMesh,
    scheme: &dyn Scheme,
    surface: &Evaluator,
    levels: &[u32],
    known: (u32, &[Fidelity]),
    title: &str,
) -> Result<Vec<u8>> {
    let mut rows: Vec<Fidelity> = Vec::new();
    for &n in levels {
        if n == known.0 {
            rows.extend_from_slice(known.1);
            continue;
        }
        let options = TessellateOptions::default().with_levels(n);
        for method in Method::ALL {
            let t = tessellate(mesh, scheme, method, &options)?;
            rows.push(measure(&t, surface, method.name(), 0.0, true)?);
        }
    }
    let lv: Vec<String> = levels.iter().map(|l| l.to_string()).collect();
    fidelity_rows_plot(
        &rows,
        &format!(
            "{title}: fidelity against triangles (levels {})",
            lv.join(", ")
        ),
    )
}

/// The fidelity plot of measured rows (e.g. `compare`'s).
pub fn fidelity_rows_plot(rows: &[Fidelity], title: &str) -> Result<Vec<u8>> {
    let points = rows
        .iter()
        .map(|f| FidelityPoint {
            method: f.method.clone(),
            triangles: f.triangles as f64,
            // The log axis needs positive values; a perfect polygonization shows at 1e-6°.
            max_deviation_deg: f.max_normal_deviation_deg.max(1e-6),
            rms_deviation_deg: f.rms_normal_deviation_deg.max(1e-6),
        })
        .collect();
    let plot = FidelityPlot {
        title: title.to_string(),
        points,
    };
    Ok(fidelity_png(&plot, PlotSize::default())?)
}

/// Spoke/edge ratio against level, measured by uniform refinement, against the
/// prediction c · (λ/½)ⁿ, c fitted at the finest level.
pub fn spoke_plot(mesh: &PolyMesh, ev: usize, schemes: &[(&str, &dyn Scheme)]) -> Result<Vec<u8>> {
    let valence = Topology::new(mesh)?.valence(ev);
    let (mut measured, mut predicted) = (Vec::new(), Vec::new());
    for (name, scheme) in schemes {
        let r = spoke_ratios(mesh, *scheme, ev, SPOKE_LEVELS)?;
        let lambda = analyze(*scheme, valence, Reach::TwoRing)?.lambda;
        measured.push(Series::new(
            format!("{name}: measured"),
            r.iter().map(|s| (s.level as f64, s.ratio)).collect(),
        ));
        // Anchored at the finest level: the prediction is asymptotic (the first steps
        // also carry the other eigencomponents), so compare slopes.
        let last = r[r.len() - 1];
        let start = last.ratio / (2.0 * lambda).powi(last.level as i32);
        predicted.push(Series::new(
            format!("c·(λ/½)ⁿ, λ = {lambda:.3}"),
            r.iter()
                .map(|s| (s.level as f64, start * (2.0 * lambda).powi(s.level as i32)))
                .collect(),
        ));
    }
    let plot = SpokePlot {
        title: format!("Spoke/edge ratio under uniform refinement, valence {valence}"),
        measured,
        predicted,
    };
    Ok(spoke_ratio_png(&plot, PlotSize::default())?)
}
