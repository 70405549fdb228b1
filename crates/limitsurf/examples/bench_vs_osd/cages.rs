//! The cages of the isolation-memory rows, each checked to be a valid closed manifold
//! before use.

use super::common::Error;
use limitsurf::mesh::{PolyMesh, Topology};
use limitsurf::shapes::{pole, torus};

/// One memory case: a key for `--memory-child`, a name, and the bound on limitsurf's
/// isolating refinement (`None`: `EvalOptions::default()`'s).
pub struct Case {
    pub key: &'static str,
    pub name: &'static str,
    pub max_faces: Option<u64>,
}

pub const CASES: [Case; 4] = [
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
        key: "ev-cage",
        name: "torus 320×320 with 256 edge rotations (1 024 EVs), max_faces 2²³",
        max_faces: Some(1 << 23),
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
/// shared edge of 256 pairs of quads, on a 16 × 16 lattice 20 faces apart, rotated.
/// Quads (i, j) and (i + 1, j) are [h0 h1 h4 h5] and [h1 h2 h3 h4] for the hexagon
/// h0..h5 counter-clockwise (the torus's own orientation); they become [h0 h1 h2 h5]
/// and [h2 h3 h4 h5], so h1 and h4 drop to valence 3 and h2 and h5 rise to 5.
fn ev_cage() -> Result<PolyMesh, Error> {
    let base = torus(EV_GRID, EV_GRID);
    let mut faces: Vec<Vec<u32>> = base.faces().map(<[u32]>::to_vec).collect();
    let vertex = |i: usize, j: usize| ((i % EV_GRID) * EV_GRID + j % EV_GRID) as u32;
    for a in 0..ROTATIONS {
        for b in 0..ROTATIONS {
            let (i, j) = (SPACING * a, SPACING * b);
            let h = [
                vertex(i, j),
                vertex(i + 1, j),
                vertex(i + 2, j),
                vertex(i + 2, j + 1),
                vertex(i + 1, j + 1),
                vertex(i, j + 1),
            ];
            let (fa, fb) = (i * EV_GRID + j, (i + 1) * EV_GRID + j);
            // The torus numbers face (i, j) as i * minor + j, corners as below.
            if faces[fa] != [h[0], h[1], h[4], h[5]] || faces[fb] != [h[1], h[2], h[3], h[4]] {
                return Err("ev_cage: the torus's faces are not laid out as assumed".into());
            }
            faces[fa] = vec![h[0], h[1], h[2], h[5]];
            faces[fb] = vec![h[2], h[3], h[4], h[5]];
        }
    }
    let positions: Vec<[f64; 3]> = (0..base.vertex_count()).map(|v| base.position(v)).collect();
    let mesh = PolyMesh::from_faces(&positions, &faces);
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

/// Base vertex, edge and face counts, the irregular vertices (valence ≠ 4 inside,
/// ≠ 3 on the boundary) with their valences, and the vertex count after `levels`
/// uniform Catmull-Clark steps (V' = V + E + F, E' = 2E + corners, F' = corners).
pub struct CageFacts {
    pub vertices: usize,
    pub faces: usize,
    pub irregular: usize,
    pub max_valence: usize,
    topology: (usize, usize, usize, usize),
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
            topology: (
                t.vertex_count(),
                t.edge_count(),
                t.face_count(),
                t.corner_count(),
            ),
        })
    }

    /// Vertices after `levels` uniform steps.
    pub fn vertices_at(&self, levels: usize) -> usize {
        let (mut v, mut e, mut f, mut corners) = self.topology;
        for _ in 0..levels {
            (v, e, f) = (v + e + f, 2 * e + corners, corners);
            corners = 4 * f;
        }
        v
    }
}
