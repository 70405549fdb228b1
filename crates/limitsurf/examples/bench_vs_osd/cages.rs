//! The cages of the isolation-memory rows, each checked to be a valid closed manifold
//! before use.

use super::common::Error;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::shapes::{pole, rotated_torus, torus};

/// One memory case: a key for `--memory-child`, a name, and the bound on limitsurf's
/// isolating refinement (`None`: `EvalOptions::default()`'s).
pub struct Case {
    pub key: &'static str,
    pub name: &'static str,
    pub max_faces: Option<u64>,
}

pub const CASES: [Case; 3] = [
    Case {
        key: "torus",
        name: "torus 100×100",
        max_faces: None,
    },
    Case {
        key: "ev-cage",
        name: "torus 320×320 with 256 edge rotations (1 024 EVs)",
        max_faces: None,
    },
    Case {
        key: "pole",
        name: "pole(360, 2)",
        max_faces: None,
    },
];

/// The cage of `key`.
pub fn cage(key: &str) -> Result<PolyMesh, Error> {
    let mesh = match key {
        "torus" => torus(100, 100),
        "ev-cage" => ev_cage()?,
        "pole" => pole(360, 2),
        _ => return Err(format!("unknown memory case {key:?}").into()),
    };
    let topology = Topology::new(&mesh)?;
    if !topology.is_closed() {
        return Err(format!("memory case {key}: the cage is not closed").into());
    }
    Ok(mesh)
}

const EV_GRID: usize = 320;
const ROTATIONS: usize = 16;
const SPACING: usize = 20;

/// About 100 000 quads with 1 024 extraordinary vertices: `torus(320, 320)` with the
/// shared edge of 256 pairs of quads, on a 16 × 16 lattice 20 faces apart, rotated
/// ([`rotated_torus`]).
fn ev_cage() -> Result<PolyMesh, Error> {
    let mesh = rotated_torus(EV_GRID, SPACING);
    // Validation: manifold, consistently oriented, closed, and exactly the EVs planned.
    let topology = Topology::new(&mesh)?;
    let evs = (0..topology.vertex_count())
        .filter(|&v| topology.valence(v) != 4)
        .count();
    let expected = 4 * ROTATIONS * ROTATIONS;
    if !topology.is_closed() || evs != expected || !topology.is_all_quads() {
        return Err(format!(
            "ev_cage: {evs} extraordinary vertices (expected {expected}), closed: {}",
            topology.is_closed()
        )
        .into());
    }
    Ok(mesh)
}

/// Base vertex and face counts, and the irregular vertices (valence ≠ 4 inside, ≠ 3 on
/// the boundary) with their largest valence.
pub struct CageFacts {
    pub vertices: usize,
    pub faces: usize,
    pub irregular: usize,
    pub max_valence: usize,
}

impl CageFacts {
    pub fn of(mesh: &PolyMesh) -> Result<CageFacts, Error> {
        let t = Topology::new(mesh)?;
        let regular = |v: usize| {
            if t.is_boundary_vertex(v) {
                3
            } else {
                4
            }
        };
        let irregular: Vec<usize> = (0..t.vertex_count())
            .filter(|&v| t.valence(v) != regular(v))
            .collect();
        Ok(CageFacts {
            vertices: t.vertex_count(),
            faces: t.face_count(),
            irregular: irregular.len(),
            max_valence: (0..t.vertex_count())
                .map(|v| t.valence(v))
                .max()
                .unwrap_or(0),
        })
    }
}
