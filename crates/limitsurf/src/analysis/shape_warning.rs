//! Warnings about tuned schemes whose limit surface misbehaves at some valence.
//!
//! The test is the characteristic analysis ([`characteristic`]): a characteristic map
//! that is not injective means the surface is not even tangent-plane continuous there,
//! and a cup (frequency-0 μ eigenfunction) whose Gaussian curvature changes sign
//! strongly means the surface ripples around such vertices with a period of one
//! subdivision level (`tests/metrics.rs`, the λ = 0.9 ripple test) or folds (valence 3
//! at λ ≥ 0.7 on a cube). "Strongly": the most negative K exceeds
//! [`RIPPLE_RATIO`] of the largest positive one. This is a heuristic threshold read off
//! the Figure-1 measurements: λ = 0.8 at valence 8 (ratio 0.28) still polygonizes to
//! regular fidelity, λ = 0.9 (ratio 0.93) does not.

use super::characteristic;
use crate::mesh::Topology;
use crate::scheme::Scheme;
use std::collections::BTreeSet;
use std::fmt;

/// −K_min / K_max of the cup above which a sign change counts as a ripple.
pub const RIPPLE_RATIO: f64 = 0.5;

/// What is wrong at one valence.
#[derive(Debug, Clone, PartialEq)]
pub enum ShapeWarning {
    /// The characteristic map is not regular and injective.
    NotInjective { valence: usize },
    /// The cup's Gaussian curvature spans `[k_min, k_max]` with −k_min > RIPPLE_RATIO · k_max.
    Ripples {
        valence: usize,
        k_min: f64,
        k_max: f64,
    },
}

impl fmt::Display for ShapeWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShapeWarning::NotInjective { valence } => write!(
                f,
                "valence {valence}: the characteristic map is not injective, so the limit \
                 surface is not smooth at these vertices"
            ),
            ShapeWarning::Ripples {
                valence,
                k_min,
                k_max,
            } => write!(
                f,
                "valence {valence}: the cup's curvature changes sign (K from {k_min:.3e} to \
                 {k_max:.3e}), so the limit surface ripples or folds around these vertices"
            ),
        }
    }
}

impl ShapeWarning {
    /// The valence it concerns.
    pub fn valence(&self) -> usize {
        match self {
            ShapeWarning::NotInjective { valence } | ShapeWarning::Ripples { valence, .. } => {
                *valence
            }
        }
    }
}

/// The warnings for `scheme` at the given valences (those it cannot analyse are
/// skipped: refinement reports its own errors).
pub fn shape_warnings(
    scheme: &dyn Scheme,
    valences: impl IntoIterator<Item = usize>,
) -> Vec<ShapeWarning> {
    let mut out = Vec::new();
    for valence in valences {
        let Ok(c) = characteristic(scheme, valence) else {
            continue;
        };
        if !c.injective {
            out.push(ShapeWarning::NotInjective { valence });
        } else if !c.cup.one_sign && -c.cup.k_min > RIPPLE_RATIO * c.cup.k_max {
            out.push(ShapeWarning::Ripples {
                valence,
                k_min: c.cup.k_min,
                k_max: c.cup.k_max,
            });
        }
    }
    out
}

/// The interior valences other than 4 that `topology` has, ascending.
pub fn extraordinary_valences(topology: &Topology) -> BTreeSet<usize> {
    (0..topology.vertex_count())
        .filter(|&v| !topology.is_boundary_vertex(v))
        .map(|v| topology.valence(v))
        .filter(|&n| n != 4 && n >= 3)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scheme::{Bounded, CatmullClark};
    use crate::shapes;

    #[test]
    fn catmull_clark_and_moderate_lambda_are_quiet_and_lambda_0_9_warns() {
        assert_eq!(shape_warnings(&CatmullClark, 3..=16), vec![]);
        assert_eq!(
            shape_warnings(&Bounded::new(0.6).unwrap(), [3, 5, 8]),
            vec![]
        );
        let w = shape_warnings(&Bounded::new(0.9).unwrap(), [3, 5, 8]);
        let valences: Vec<usize> = w.iter().map(ShapeWarning::valence).collect();
        assert!(valences.contains(&3) && valences.contains(&8), "{w:?}");
        assert!(w[0].to_string().contains("ripples"), "{}", w[0]);
    }

    #[test]
    fn valences_of_a_mesh() {
        let cube = Topology::new(&shapes::cube()).unwrap();
        assert_eq!(extraordinary_valences(&cube), BTreeSet::from([3]));
        let fan = Topology::new(&shapes::fan(8, 3)).unwrap();
        assert_eq!(extraordinary_valences(&fan), BTreeSet::from([8]));
    }
}
