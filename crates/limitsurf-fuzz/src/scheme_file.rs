//! The scheme file target: TOML or JSON text for `--scheme file:PATH`.

use limitsurf::analysis::{parse_scheme_file, scheme_from_text, FileFormat};
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::refine::{RefineOptions, RefinementPlan};
use limitsurf::scheme::{Scheme, SchemeFile};

/// Valences above this are parsed and checked but not analysed: the dense eigen-analysis
/// of a valence-n neighbourhood without rotational symmetry costs O(n³). Measured in a
/// release build: 0.4 s for a two-ring file at valence 100, 1.8 s at 200, 34 s at 512 (a
/// 6 KB file, `fuzz/slow-inputs/`; reported in `fuzz/README.md`). Left in, it would turn
/// every run into a timeout.
pub const MAX_ANALYSED_VALENCE: usize = 40;

/// Largest valence whose loaded scheme is also used: a fan around one EV of that
/// valence refined a level, and its limit evaluated.
const MAX_USED_VALENCE: usize = 12;

/// Scheme file text, JSON when its first non-blank byte is `{` and TOML otherwise (no
/// TOML document starts with `{`): parse, check and analyse it as `load_scheme` does;
/// on success the parsed file must serialise back (in both formats) to the same file,
/// and the scheme must refine and evaluate a small cage without panicking.
pub fn scheme_file(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let format = if text.trim_start().starts_with('{') {
        FileFormat::Json
    } else {
        FileFormat::Toml
    };
    let Ok(file) = parse_scheme_file(&text, format) else {
        return;
    };
    if file.valence.iter().any(|v| v.n > MAX_ANALYSED_VALENCE) {
        // Still the cheap checks of the loader.
        let _ = limitsurf::scheme::CustomScheme::from_file(&file);
        return;
    }
    let Ok((scheme, reports)) = scheme_from_text(&text, format, "fuzz") else {
        return;
    };
    assert_eq!(
        reports.len(),
        scheme.valences().len(),
        "one report per valence"
    );
    assert_reserialises(&file);
    if let Some(&n) = scheme.valences().iter().find(|&&n| n <= MAX_USED_VALENCE) {
        use_scheme(&scheme, n);
    }
}

/// A parsed file that the loader accepted (so every weight is finite) writes back as
/// TOML and as JSON to the same file.
fn assert_reserialises(file: &SchemeFile) {
    let toml_text =
        toml::to_string(file).unwrap_or_else(|e| panic!("accepted file fails to encode: {e}"));
    let back = parse_scheme_file(&toml_text, FileFormat::Toml)
        .unwrap_or_else(|e| panic!("TOML written back does not parse: {e}\n{toml_text}"));
    assert_eq!(&back, file, "TOML round trip changed the file");
    let json_text = serde_json::to_string(file)
        .unwrap_or_else(|e| panic!("accepted file fails to encode as JSON: {e}"));
    let back = parse_scheme_file(&json_text, FileFormat::Json)
        .unwrap_or_else(|e| panic!("JSON written back does not parse: {e}\n{json_text}"));
    assert_eq!(&back, file, "JSON round trip changed the file");
}

/// Refine a fan around a valence-`n` EV one level with `scheme`, and evaluate its limit
/// at and near the EV. Errors are fine (weights may be huge); panics are not.
fn use_scheme(scheme: &dyn Scheme, n: usize) {
    let fan = limitsurf::shapes::fan(n, 1);
    let Ok(topology) = limitsurf::mesh::Topology::new(&fan) else {
        return;
    };
    let options = RefineOptions::default().with_max_faces(1 << 12);
    if let Ok(plan) = RefinementPlan::new(&topology, scheme, 1, &options) {
        let _ = plan.refine(&fan.positions);
    }
    let options = EvalOptions::default().with_max_faces(1 << 14);
    if let Ok(surface) = Evaluator::new(&fan, scheme, &options) {
        for (u, v) in [(0.0, 0.0), (1e-9, 1e-9), (0.5, 0.25)] {
            let _ = surface.evaluate(0, u, v);
        }
    }
}
