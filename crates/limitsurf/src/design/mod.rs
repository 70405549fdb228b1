//! Scheme design: tuned families built from their eigenvectors rather than found by
//! searching over stencil weights.
//!
//! [`BoundedTwoRing`] (`--scheme bounded-2ring:lambda=X`) is the bounded-curvature
//! family whose rules read the EV's 2-ring. Its design follows
//! `research/bounded-2ring.md`: the characteristic map, the cup and the saddles are
//! chosen first, as symmetric vectors over the 2-ring ([`modes`]); their limit over the
//! characteristic annulus is evaluated exactly before any matrix exists
//! ([`eigen_net`]); the cup and saddles are fitted so that, in characteristic-map
//! coordinates, their Hessians are as close as possible to those of x² + y², x² − y²
//! and 2xy ([`fit`]), and the map is searched to make the worst deviation small
//! ([`search`]); finally the 2-ring matrix is completed with the smallest change from
//! Catmull-Clark's that has these eigenvectors ([`completion`]).
//!
//! Exactness: the matrix has the designed eigenpairs to rounding (its spectrum is
//! checked when it is built). The search is local (Nelder–Mead from three starts): a
//! valence it reports as unreachable is not proven impossible.

pub mod completion;
pub mod eigen_net;
pub mod fit;
pub mod modes;
mod reproduction;
pub mod search;
mod tune;
mod two_ring;

pub use search::{design_eigenvectors, Eigenvectors, MIN_JACOBIAN_RATIO};
pub use tune::{cup_ratio, tune_two_ring, TwoRingTuned, GRID};
pub use two_ring::{BoundedTwoRing, LimitChoice, TwoRingDesign, TUNED_LAMBDA_2RING};
