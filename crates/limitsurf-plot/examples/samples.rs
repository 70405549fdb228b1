//! Write sample plots with realistic data to a directory (default `/tmp/plot-samples`).
//!
//! `cargo run -p limitsurf-plot --example samples [-- DIR]`

use std::path::PathBuf;

use limitsurf_plot::{
    curvature_png, fidelity_png, spectrum_png, spoke_ratio_png, CurvaturePlot, FidelityPlot,
    FidelityPoint, PlotSize, Series, SpectrumPlot, SpokePlot,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "/tmp/plot-samples".to_string()),
    );
    std::fs::create_dir_all(&dir)?;
    let size = PlotSize::default();

    let mut eig = vec![(1.0, 0.0), (0.9, 0.0), (0.9, 0.0)];
    eig.extend([(0.81, 0.0); 3]);
    eig.extend([(0.3657, 0.0); 2]);
    eig.extend([(0.25, 0.0); 2]);
    eig.extend([(0.125, 0.0); 4]);
    eig.extend([(0.0625, 0.0); 3]);
    eig.extend([(0.2, 0.15), (0.2, -0.15)]);
    let spectrum = SpectrumPlot {
        title: "Loop subdivision, valence 8: spectrum".to_string(),
        eigenvalues: eig,
        lambda: 0.9,
        mu: 0.81,
    };
    std::fs::write(dir.join("spectrum.png"), spectrum_png(&spectrum, size)?)?;

    let xs: Vec<f64> = (0..=300).map(|i| i as f64 * 0.001).collect();
    let ray = |k: usize| {
        let ph = k as f64 * 0.9;
        let g: Vec<(f64, f64)> = xs
            .iter()
            .map(|&x| (x, 2.0 + 0.5 * (40.0 * x + ph).sin() - 0.8 * x * k as f64))
            .collect();
        let h: Vec<(f64, f64)> = xs
            .iter()
            .map(|&x| (x, 1.4 + 0.2 * (25.0 * x + ph).cos() + 0.3 * x))
            .collect();
        (g, h)
    };
    let mut gaussian = Vec::new();
    let mut mean = Vec::new();
    for k in 0..3 {
        let (g, h) = ray(k);
        gaussian.push(Series::new(format!("ray {k}"), g));
        mean.push(Series::new(format!("ray {k}"), h));
    }
    let curvature = CurvaturePlot {
        title: "Curvature along rays from the EV (valence 8)".to_string(),
        x_label: "distance from EV".to_string(),
        gaussian: gaussian.clone(),
        mean: mean.clone(),
    };
    std::fs::write(dir.join("curvature.png"), curvature_png(&curvature, size)?)?;

    // The same with a huge outlier near the EV, to show the clipped y range.
    let mut gaussian_outlier = gaussian;
    gaussian_outlier[1].points[0].1 = 450.0;
    gaussian_outlier[1].points[1].1 = 120.0;
    let curvature_outlier = CurvaturePlot {
        title: "Curvature along rays (with an outlier at the EV)".to_string(),
        gaussian: gaussian_outlier,
        ..curvature
    };
    std::fs::write(
        dir.join("curvature-outlier.png"),
        curvature_png(&curvature_outlier, size)?,
    )?;

    // Geometrically spaced samples towards the EV (as from exact evaluation over 12
    // levels), with curvature that grows near the EV.
    let geo = |k: usize| -> (Series, Series) {
        let d: Vec<f64> = (0..97).map(|i| 0.3 * 0.5f64.powf(i as f64 / 8.0)).collect();
        let g = d
            .iter()
            .map(|&x| (x, 1.5 + 0.2 * k as f64 + 0.05 / x.powf(0.6)))
            .collect();
        let h = d
            .iter()
            .map(|&x| (x, 1.2 + 0.1 * k as f64 + 0.02 * x.ln()))
            .collect();
        (
            Series::new(format!("ray {k}"), g),
            Series::new(format!("ray {k}"), h),
        )
    };
    let (gg, hh): (Vec<Series>, Vec<Series>) = (0..3).map(geo).unzip();
    let curvature_geo = CurvaturePlot {
        title: "Curvature towards the EV (12 levels, geometric spacing)".to_string(),
        x_label: "distance from EV".to_string(),
        gaussian: gg,
        mean: hh,
    };
    std::fs::write(
        dir.join("curvature-geometric.png"),
        curvature_png(&curvature_geo, PlotSize::new(1100, 550))?,
    )?;

    let methods = [
        ("uniform", 9216.0, 30.3, 4.0),
        ("limit", 9216.0, 19.9, 1.8),
        ("adaptive", 10560.0, 8.7, 2.0),
        ("bezier-spokes", 9344.0, 10.0, 1.8),
        ("exact", 9856.0, 11.9, 2.0),
        ("bezier-triangles", 9856.0, 14.9, 2.2),
    ];
    let fidelity = FidelityPlot {
        title: "Normal fidelity of polygonizations".to_string(),
        points: methods
            .iter()
            .map(|&(m, t, mx, rms)| FidelityPoint {
                method: m.to_string(),
                triangles: t,
                max_deviation_deg: mx,
                rms_deviation_deg: rms,
            })
            .collect(),
    };
    std::fs::write(dir.join("fidelity.png"), fidelity_png(&fidelity, size)?)?;

    // Several refinement levels per method: log x axis and joining lines.
    let mut sweep = Vec::new();
    for (k, &(m, t, mx, rms)) in methods.iter().enumerate() {
        for level in 0..4 {
            let f = 4f64.powi(level);
            sweep.push(FidelityPoint {
                method: m.to_string(),
                triangles: t * f / 16.0,
                max_deviation_deg: mx * 4.0 / 2f64.powi(level) * (1.0 + 0.05 * k as f64),
                rms_deviation_deg: rms * 4.0 / 2f64.powi(level),
            });
        }
    }
    let fidelity_sweep = FidelityPlot {
        title: "Normal fidelity against mesh size".to_string(),
        points: sweep,
    };
    std::fs::write(
        dir.join("fidelity-sweep.png"),
        fidelity_png(&fidelity_sweep, size)?,
    )?;

    let levels = 1..=6;
    let pred = |lambda: f64| -> Vec<(f64, f64)> {
        levels
            .clone()
            .map(|n| (n as f64, (lambda / 0.5f64).powi(n)))
            .collect()
    };
    let meas = |lambda: f64, f: f64| -> Vec<(f64, f64)> {
        pred(lambda).into_iter().map(|(n, r)| (n, r * f)).collect()
    };
    let spoke = SpokePlot {
        title: "Spoke/edge length ratio at a valence-8 vertex".to_string(),
        measured: vec![
            Series::new("Loop, measured", meas(0.9, 0.95)),
            Series::new("Catmull-Clark, measured", meas(0.611, 0.97)),
        ],
        predicted: vec![
            Series::new("Loop, predicted (λ/½)ⁿ, λ = 0.900", pred(0.9)),
            Series::new("Catmull-Clark, predicted (λ/½)ⁿ, λ = 0.611", pred(0.611)),
        ],
    };
    std::fs::write(dir.join("spoke-ratio.png"), spoke_ratio_png(&spoke, size)?)?;

    // A smaller and a larger size, to check the scaling of the layout.
    std::fs::write(
        dir.join("spectrum-small.png"),
        spectrum_png(&spectrum, PlotSize::new(480, 320))?,
    )?;
    std::fs::write(
        dir.join("fidelity-large.png"),
        fidelity_png(&fidelity, PlotSize::new(1600, 1000))?,
    )?;
    println!("wrote samples to {}", dir.display());
    Ok(())
}
