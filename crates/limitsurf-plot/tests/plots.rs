//! Integration tests: valid PNGs of the requested size, determinism, errors on bad input,
//! text actually rendered, and no panics on odd data.
//!
//! Set `LIMITSURF_PLOT_SAMPLES=DIR` to also write the pictures drawn here to `DIR`.

use limitsurf_plot::{
    curvature_png, fidelity_png, spectrum_png, spoke_ratio_png, CurvaturePlot, FidelityPlot,
    FidelityPoint, PlotError, PlotSize, Series, SpectrumPlot, SpokePlot,
};

const SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];

struct Image {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Image {
    fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// Number of dark pixels (all channels < 100) in rows `y0..y1`.
    fn dark_in_rows(&self, y0: u32, y1: u32) -> usize {
        (y0..y1)
            .flat_map(|y| (0..self.width).map(move |x| (x, y)))
            .filter(|&(x, y)| self.pixel(x, y).iter().all(|&c| c < 100))
            .count()
    }
}

fn decode(bytes: &[u8]) -> Image {
    assert_eq!(&bytes[..8], &SIGNATURE, "PNG signature");
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("PNG header");
    let mut buf = vec![0; reader.output_buffer_size().expect("buffer size")];
    let info = reader.next_frame(&mut buf).expect("PNG data");
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    buf.truncate(info.buffer_size());
    Image {
        width: info.width,
        height: info.height,
        rgb: buf,
    }
}

fn save(name: &str, bytes: &[u8]) {
    if let Ok(dir) = std::env::var("LIMITSURF_PLOT_SAMPLES") {
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(std::path::Path::new(&dir).join(name), bytes).unwrap();
    }
}

fn spectrum() -> SpectrumPlot {
    let mut eig = vec![(1.0, 0.0), (0.9, 0.0), (0.9, 0.0)];
    eig.extend([(0.81, 0.0); 3]);
    eig.extend([(0.3657, 0.0); 2]);
    eig.extend([(0.25, 0.0); 2]);
    eig.extend([(0.125, 0.0); 4]);
    eig.extend([(0.0625, 0.0); 3]);
    eig.extend([(0.2, 0.15), (0.2, -0.15)]);
    SpectrumPlot {
        title: "Loop, valence 8".to_string(),
        eigenvalues: eig,
        lambda: 0.9,
        mu: 0.81,
    }
}

fn curvature() -> CurvaturePlot {
    let ray = |k: usize, f: fn(f64, f64) -> f64| {
        Series::new(
            format!("ray {k}"),
            (0..=100)
                .map(|i| {
                    let x = i as f64 * 0.003;
                    (x, f(x, k as f64))
                })
                .collect(),
        )
    };
    CurvaturePlot {
        title: "Curvature".to_string(),
        x_label: "distance from EV".to_string(),
        gaussian: (0..3)
            .map(|k| ray(k, |x, k| 2.0 + 0.5 * (40.0 * x + k).sin()))
            .collect(),
        mean: (0..3)
            .map(|k| ray(k, |x, k| 1.4 + 0.2 * (25.0 * x + k).cos()))
            .collect(),
    }
}

fn fidelity() -> FidelityPlot {
    let rows = [
        ("uniform", 9216.0, 30.3, 4.0),
        ("limit", 9216.0, 19.9, 1.8),
        ("adaptive", 10560.0, 8.7, 2.0),
        ("bezier-spokes", 9344.0, 10.0, 1.8),
        ("exact", 9856.0, 11.9, 2.0),
        ("bezier-triangles", 9856.0, 14.9, 2.2),
    ];
    FidelityPlot {
        title: "Fidelity".to_string(),
        points: rows
            .iter()
            .map(|&(m, t, mx, rms)| FidelityPoint {
                method: m.to_string(),
                triangles: t,
                max_deviation_deg: mx,
                rms_deviation_deg: rms,
            })
            .collect(),
    }
}

fn spoke() -> SpokePlot {
    let pred =
        |l: f64| -> Vec<(f64, f64)> { (1..=6).map(|n| (n as f64, (l / 0.5f64).powi(n))).collect() };
    let meas =
        |l: f64| -> Vec<(f64, f64)> { pred(l).into_iter().map(|(n, r)| (n, 0.95 * r)).collect() };
    SpokePlot {
        title: "Spoke ratio".to_string(),
        measured: vec![
            Series::new("Loop measured", meas(0.9)),
            Series::new("Catmull-Clark measured", meas(0.611)),
        ],
        predicted: vec![
            Series::new("Loop predicted", pred(0.9)),
            Series::new("Catmull-Clark predicted", pred(0.611)),
        ],
    }
}

/// Decode, check the size, check the title area has text, and return the image.
fn check_png(name: &str, bytes: &[u8], size: PlotSize) -> Image {
    save(name, bytes);
    let img = decode(bytes);
    assert_eq!((img.width, img.height), (size.width, size.height), "{name}");
    // The title is drawn in the top 8% of the image: glyph pixels there must be dark.
    let title_rows = (size.height as f64 * 0.08) as u32;
    assert!(
        img.dark_in_rows(0, title_rows) > 30,
        "{name}: no title text rendered"
    );
    // White background in the corners.
    assert_eq!(img.pixel(0, 0), [255, 255, 255]);
    assert_eq!(img.pixel(size.width - 1, size.height - 1), [255, 255, 255]);
    img
}

#[test]
fn spectrum_is_a_valid_png() {
    let size = PlotSize::default();
    assert_eq!((size.width, size.height), (900, 600));
    let bytes = spectrum_png(&spectrum(), size).unwrap();
    check_png("spectrum.png", &bytes, size);
}

#[test]
fn curvature_is_a_valid_png() {
    let size = PlotSize::new(800, 500);
    let bytes = curvature_png(&curvature(), size).unwrap();
    check_png("curvature.png", &bytes, size);
}

#[test]
fn fidelity_is_a_valid_png() {
    let size = PlotSize::default();
    let bytes = fidelity_png(&fidelity(), size).unwrap();
    check_png("fidelity.png", &bytes, size);
}

#[test]
fn spoke_ratio_is_a_valid_png() {
    let size = PlotSize::new(640, 480);
    let bytes = spoke_ratio_png(&spoke(), size).unwrap();
    check_png("spoke-ratio.png", &bytes, size);
}

#[test]
fn plots_are_deterministic() {
    let size = PlotSize::default();
    assert_eq!(
        spectrum_png(&spectrum(), size).unwrap(),
        spectrum_png(&spectrum(), size).unwrap()
    );
    assert_eq!(
        curvature_png(&curvature(), size).unwrap(),
        curvature_png(&curvature(), size).unwrap()
    );
    assert_eq!(
        fidelity_png(&fidelity(), size).unwrap(),
        fidelity_png(&fidelity(), size).unwrap()
    );
    assert_eq!(
        spoke_ratio_png(&spoke(), size).unwrap(),
        spoke_ratio_png(&spoke(), size).unwrap()
    );
}

#[test]
fn deterministic_across_threads() {
    let size = PlotSize::new(500, 400);
    let here = fidelity_png(&fidelity(), size).unwrap();
    let there = std::thread::spawn(move || fidelity_png(&fidelity(), size).unwrap())
        .join()
        .unwrap();
    assert_eq!(here, there);
}

#[test]
fn empty_data_is_an_error() {
    let size = PlotSize::default();
    let e = spectrum_png(
        &SpectrumPlot {
            eigenvalues: vec![],
            ..spectrum()
        },
        size,
    );
    assert!(matches!(e, Err(PlotError::NoData(_))), "{e:?}");
    let e = curvature_png(
        &CurvaturePlot {
            gaussian: vec![],
            mean: vec![],
            ..curvature()
        },
        size,
    );
    assert!(matches!(e, Err(PlotError::NoData(_))), "{e:?}");
    let mut c = curvature();
    c.mean[1].points.clear();
    let e = curvature_png(&c, size);
    assert_eq!(
        e,
        Err(PlotError::EmptySeries {
            series: "ray 1".to_string()
        })
    );
    let e = fidelity_png(
        &FidelityPlot {
            title: String::new(),
            points: vec![],
        },
        size,
    );
    assert!(matches!(e, Err(PlotError::NoData(_))), "{e:?}");
    let e = spoke_ratio_png(
        &SpokePlot {
            title: String::new(),
            measured: vec![],
            predicted: vec![],
        },
        size,
    );
    assert!(matches!(e, Err(PlotError::NoData(_))), "{e:?}");
}

#[test]
fn non_finite_data_is_an_error_naming_series_and_index() {
    let size = PlotSize::default();
    let mut s = spectrum();
    s.eigenvalues[4].1 = f64::NAN;
    match spectrum_png(&s, size) {
        Err(PlotError::NonFinite { series, index, .. }) => {
            assert_eq!((series.as_str(), index), ("eigenvalues", 4));
        }
        other => panic!("{other:?}"),
    }
    let mut s = spectrum();
    s.lambda = f64::INFINITY;
    assert!(matches!(
        spectrum_png(&s, size),
        Err(PlotError::InvalidParameter { name: "lambda", .. })
    ));

    let mut c = curvature();
    c.gaussian[2].points[17].1 = f64::INFINITY;
    match curvature_png(&c, size) {
        Err(e @ PlotError::NonFinite { .. }) => {
            let msg = e.to_string();
            assert!(msg.contains("ray 2") && msg.contains("17"), "{msg}");
        }
        other => panic!("{other:?}"),
    }

    let mut f = fidelity();
    f.points[3].rms_deviation_deg = f64::NAN;
    match fidelity_png(&f, size) {
        Err(PlotError::NonFinite { series, index, .. }) => {
            assert_eq!((series.as_str(), index), ("bezier-spokes", 3));
        }
        other => panic!("{other:?}"),
    }

    let mut p = spoke();
    p.predicted[1].points[0].0 = f64::NAN;
    match spoke_ratio_png(&p, size) {
        Err(PlotError::NonFinite { series, index, .. }) => {
            assert_eq!((series.as_str(), index), ("Catmull-Clark predicted", 0));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn non_positive_values_on_log_axes_are_errors() {
    let size = PlotSize::default();
    let mut f = fidelity();
    f.points[2].max_deviation_deg = 0.0;
    assert!(matches!(
        fidelity_png(&f, size),
        Err(PlotError::NonPositive {
            index: 2,
            quantity: "max deviation",
            ..
        })
    ));
    let mut p = spoke();
    p.measured[0].points[3].1 = -1.0;
    assert!(matches!(
        spoke_ratio_png(&p, size),
        Err(PlotError::NonPositive { index: 3, .. })
    ));
}

#[test]
fn unsupported_sizes_are_errors() {
    for size in [
        PlotSize::new(0, 0),
        PlotSize::new(100, 600),
        PlotSize::new(900, 100),
        PlotSize::new(100_000, 600),
    ] {
        assert!(matches!(
            spectrum_png(&spectrum(), size),
            Err(PlotError::InvalidSize { .. })
        ));
    }
}

#[test]
fn smallest_and_large_sizes_work() {
    for size in [
        PlotSize::new(PlotSize::MIN_WIDTH, PlotSize::MIN_HEIGHT),
        PlotSize::new(1800, 1200),
    ] {
        let tag = format!("{}x{}", size.width, size.height);
        let s = spectrum_png(&spectrum(), size).unwrap();
        check_png(&format!("spectrum-{tag}.png"), &s, size);
        let c = curvature_png(&curvature(), size).unwrap();
        check_png(&format!("curvature-{tag}.png"), &c, size);
        let f = fidelity_png(&fidelity(), size).unwrap();
        check_png(&format!("fidelity-{tag}.png"), &f, size);
        let p = spoke_ratio_png(&spoke(), size).unwrap();
        check_png(&format!("spoke-ratio-{tag}.png"), &p, size);
    }
}

#[test]
fn odd_but_valid_data_does_not_panic() {
    let size = PlotSize::new(600, 400);
    // Single eigenvalue, zero λ and μ, eigenvalues far outside the unit circle.
    for eig in [
        vec![(0.0, 0.0)],
        vec![(1e6, -3e6), (1e-300, 0.0)],
        vec![(1e300, 1e300)],
    ] {
        let p = SpectrumPlot {
            title: String::new(),
            eigenvalues: eig,
            lambda: 0.0,
            mu: 0.0,
        };
        let _ = spectrum_png(&p, size);
    }
    // Constant series, single points, huge outliers, extreme magnitudes.
    for pts in [
        vec![(0.0, 1.0)],
        vec![(0.0, 1.0), (1.0, 1.0)],
        vec![(0.0, -1e308), (1.0, 1e308)],
        vec![(5.0, 5.0), (5.0, 5.0)],
        (0..1000)
            .map(|i| (i as f64, if i == 500 { 1e9 } else { 1.0 }))
            .collect(),
    ] {
        let s = Series::new("s", pts);
        let c = CurvaturePlot {
            title: "t".to_string(),
            x_label: String::new(),
            gaussian: vec![s.clone()],
            mean: vec![],
        };
        let _ = curvature_png(&c, size);
    }
    for ratios in [vec![(1.0, 1e-300), (2.0, 1e300)], vec![(3.0, 2.0)]] {
        let p = SpokePlot {
            title: "t".to_string(),
            measured: vec![Series::new("m", ratios)],
            predicted: vec![],
        };
        spoke_ratio_png(&p, size).unwrap();
    }
    // Many methods (colours repeat with new shapes), wide triangle range (log axis).
    let points = (0..20)
        .flat_map(|m| {
            (0..3).map(move |k| FidelityPoint {
                method: format!("method {m}"),
                triangles: 100.0 * 10f64.powi(k),
                max_deviation_deg: 10.0 + m as f64,
                rms_deviation_deg: 1.0 + 0.1 * m as f64,
            })
        })
        .collect();
    let f = FidelityPlot {
        title: "many".to_string(),
        points,
    };
    let bytes = fidelity_png(&f, size).unwrap();
    save("fidelity-many.png", &bytes);
}

#[test]
fn errors_display() {
    let e = PlotError::NonFinite {
        series: "ray 0".to_string(),
        index: 3,
        x: 0.1,
        y: f64::NAN,
    };
    assert_eq!(
        e.to_string(),
        "series 'ray 0', point 3: non-finite value (0.1, NaN)"
    );
    let e = PlotError::InvalidSize {
        width: 1,
        height: 2,
    };
    assert!(e.to_string().contains("1x2"));
}
