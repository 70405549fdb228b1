//! Eigen-analysis of a scheme at an extraordinary vertex: the local subdivision
//! matrix (1-ring, 2n + 1 points, or 2-ring, 6n + 1 points), its full complex spectrum
//! with left and right eigenvectors (faer's general eigendecomposition), and the limit
//! and tangent stencils derived from them.
//!
//! Exactness: the matrix is exact (assembled from the scheme's own rules by the
//! refinement code); eigenpairs are accurate to about 1e-13 for the well-conditioned
//! spectra of Catmull-Clark and the bounded family (the tests compare them with the
//! closed forms to 1e-12). Results are cached per (scheme name, valence, reach).

pub(crate) mod annulus;
mod characteristic;
mod fourier;
mod local_matrix;
pub(crate) mod nelder_mead;
pub(crate) mod patch;
mod ring_sampler;
mod ring_tuner;
mod scheme_file;
mod sector_grid;
mod shape_warning;
mod spectrum;
mod stencils;
mod symmetric_power;
mod tuner;

pub use annulus::{AnnulusPoint, SAMPLES};
pub use characteristic::{
    characteristic, characteristic_fields, characteristic_of, eigen_fan, ring_points, ring_samples,
    Characteristic, Curvature, RingSample, RING_FAN_SIZE,
};
pub use fourier::{is_rotation_symmetric, symmetric_spectrum};
pub use local_matrix::{local_matrix, LocalMatrix};
pub use ring_sampler::RingSampler;
pub use ring_tuner::{
    bounded_ring, standard_ring_stencils, tune_ring, tune_ring_reporting, tune_ring_with,
    RingTuned, MAX_EVALUATIONS,
};
pub use scheme_file::{
    export_scheme, load_scheme, parse_scheme_file, scheme_from_text, write_scheme_file, FileFormat,
    ValenceReport,
};
pub use shape_warning::{extraordinary_valences, shape_warnings, ShapeWarning, RIPPLE_RATIO};
pub use spectrum::{dense_spectrum, spectrum, Eigenvalue, Spectrum};
pub use stencils::{eigen_stencils, EigenStencils};
pub use symmetric_power::{RealMode, SymmetricPower};
pub use tuner::{tune, Tuned, TUNE_RANGE};

use crate::scheme::{Reach, Scheme};
use crate::Result;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Everything the analysis knows about a scheme at one valence.
#[derive(Debug, Clone)]
pub struct Analysis {
    /// Valence of the EV.
    pub valence: usize,
    /// The neighbourhood analysed.
    pub reach: Reach,
    /// The local subdivision matrix.
    pub matrix: LocalMatrix,
    /// Its spectrum.
    pub spectrum: Spectrum,
    /// Subdominant eigenvalue (modulus of the second eigenvalue).
    pub lambda: f64,
    /// Subsubdominant eigenvalue (modulus of the largest eigenvalue after the λ pair).
    pub mu: f64,
    /// Limit and tangent stencils.
    pub stencils: EigenStencils,
}

type Cache = Mutex<HashMap<(String, usize, Reach), Arc<Analysis>>>;

/// Analyse `scheme` at valence `n` over `reach` (cached per scheme name).
pub fn analyze(scheme: &dyn Scheme, n: usize, reach: Reach) -> Result<Arc<Analysis>> {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let key = (scheme.name(), n, reach);
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(a) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return Ok(a);
    }
    let analysis = Arc::new(analyze_uncached(scheme, n, reach)?);
    if let Ok(mut c) = cache.lock() {
        c.insert(key, analysis.clone());
    }
    Ok(analysis)
}

/// As [`analyze`], without the cache (for searches over many scheme parameters).
pub fn analyze_uncached(scheme: &dyn Scheme, n: usize, reach: Reach) -> Result<Analysis> {
    let matrix = local_matrix(scheme, n, reach)?;
    let spectrum = spectrum(&matrix)?;
    let stencils = eigen_stencils(&spectrum, &matrix, n, reach)?;
    Ok(Analysis {
        valence: n,
        reach,
        lambda: spectrum.values[1].modulus(),
        mu: spectrum.values[3].modulus(),
        matrix,
        spectrum,
        stencils,
    })
}
