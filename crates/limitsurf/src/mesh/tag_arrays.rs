//! A cage's tags checked against its topology and laid out per element: one sharpness
//! per edge and per vertex, one hole flag per face.

use super::{SubdivisionTags, Topology};
use crate::{Error, Result};

/// Per-element tags of a base mesh ([`Topology::tags`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TagArrays {
    /// Sharpness of each edge as tagged (boundary edges are not sharpened here; the
    /// refinement's rules do that).
    pub edge_sharpness: Vec<f32>,
    /// Sharpness of each vertex as tagged.
    pub vertex_sharpness: Vec<f32>,
    /// True for each face tagged as a hole.
    pub holes: Vec<bool>,
}

impl TagArrays {
    /// Lay `tags` out over `topology`. Errors name the tag: a crease whose vertices
    /// share no edge, an index out of range, a sharpness that is not a number.
    pub fn of(tags: &SubdivisionTags, topology: &Topology) -> Result<Self> {
        let mut out = TagArrays {
            edge_sharpness: vec![0.0; topology.edge_count()],
            vertex_sharpness: vec![0.0; topology.vertex_count()],
            holes: vec![false; topology.face_count()],
        };
        let nv = topology.vertex_count();
        for (i, c) in tags.creases.iter().enumerate() {
            let what = || format!("crease {i}");
            check_sharpness(c.sharpness, &what)?;
            let [a, b] = c.vertices;
            if a as usize >= nv || b as usize >= nv {
                return Err(Error::invalid(
                    what(),
                    format!("names vertices {a} and {b}; the mesh has {nv} vertices"),
                ));
            }
            let e = topology
                .ring(a as usize)
                .edges
                .iter()
                .copied()
                .find(|&e| topology.other_end(e as usize, a) == b)
                .ok_or_else(|| {
                    Error::invalid(
                        what(),
                        format!("vertices {a} and {b} share no edge of the mesh"),
                    )
                })?;
            out.edge_sharpness[e as usize] = c.sharpness;
        }
        for (i, c) in tags.corners.iter().enumerate() {
            let what = || format!("corner {i}");
            check_sharpness(c.sharpness, &what)?;
            if c.vertex as usize >= nv {
                return Err(Error::invalid(
                    what(),
                    format!("names vertex {}; the mesh has {nv} vertices", c.vertex),
                ));
            }
            out.vertex_sharpness[c.vertex as usize] = c.sharpness;
        }
        let nf = topology.face_count();
        for (i, &f) in tags.holes.iter().enumerate() {
            if f as usize >= nf {
                return Err(Error::invalid(
                    format!("hole {i}"),
                    format!("names face {f}; the mesh has {nf} faces"),
                ));
            }
            out.holes[f as usize] = true;
        }
        Ok(out)
    }

    /// True when nothing is sharp and nothing is a hole.
    pub fn is_trivial(&self) -> bool {
        self.edge_sharpness.iter().all(|&s| s <= 0.0)
            && self.vertex_sharpness.iter().all(|&s| s <= 0.0)
            && !self.holes.contains(&true)
    }
}

fn check_sharpness(s: f32, what: &dyn Fn() -> String) -> Result<()> {
    if s.is_nan() {
        return Err(Error::invalid(what(), "sharpness is not a number"));
    }
    Ok(())
}
