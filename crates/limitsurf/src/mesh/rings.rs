//! Counter-clockwise vertex rings, built by walking from face to face across edges.
//!
//! Each vertex is walked independently, so the walk runs in parallel over blocks of
//! vertices; every vertex writes into its own pre-sized slots, so the result does not
//! depend on the number of threads.

use super::INVALID;
use crate::{Error, Result};
use rayon::prelude::*;

/// Vertices per parallel block.
const BLOCK: usize = 8192;

/// The adjacency a ring walk needs.
pub(super) struct Incidence<'a> {
    pub vertex_count: usize,
    pub face_offsets: &'a [u32],
    pub face_vertices: &'a [u32],
    pub face_edges: &'a [u32],
    pub edge_faces: &'a [[u32; 2]],
}

/// Rings in CSR form; a boundary vertex has one more edge than faces, and its face and
/// corner arrays carry [`INVALID`] in the last slot.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Rings {
    pub(crate) offsets: Vec<u32>,
    pub(crate) edges: Vec<u32>,
    pub(crate) faces: Vec<u32>,
    pub(crate) corners: Vec<u32>,
    pub(crate) boundary: Vec<bool>,
}

pub(super) fn build(inc: &Incidence) -> Result<Rings> {
    let corner_face = corner_faces(inc.face_offsets);
    let (vc_offsets, vc) = vertex_corners(inc.vertex_count, inc.face_vertices);
    let incident = |v: usize| &vc[vc_offsets[v] as usize..vc_offsets[v + 1] as usize];
    let is_boundary_edge = |e: u32| inc.edge_faces[e as usize][1] == INVALID;
    let boundary: Vec<bool> = (0..inc.vertex_count)
        .into_par_iter()
        .map(|v| {
            incident(v)
                .iter()
                .any(|&c| is_boundary_edge(inc.face_edges[c as usize]))
        })
        .collect();
    let mut offsets = Vec::with_capacity(inc.vertex_count + 1);
    offsets.push(0u32);
    for v in 0..inc.vertex_count {
        let len = incident(v).len() + usize::from(boundary[v]);
        offsets.push(offsets[v] + len as u32);
    }
    let total = offsets[inc.vertex_count] as usize;
    let (mut edges, mut faces, mut corners) = (
        vec![0u32; total],
        vec![INVALID; total],
        vec![INVALID; total],
    );
    let walker = Walker {
        inc,
        corner_face: &corner_face,
    };
    let blocks = split_blocks(&offsets, &mut edges, &mut faces, &mut corners);
    let first_error = blocks
        .into_par_iter()
        .filter_map(|block| {
            block
                .run(&walker, &offsets, &boundary, |v| incident(v))
                .err()
        })
        .min_by_key(|(v, _)| *v);
    if let Some((_, e)) = first_error {
        return Err(e);
    }
    Ok(Rings {
        offsets,
        edges,
        faces,
        corners,
        boundary,
    })
}

/// A block of consecutive vertices and their slots in the three ring arrays.
struct Block<'a> {
    first: usize,
    last: usize,
    edges: &'a mut [u32],
    faces: &'a mut [u32],
    corners: &'a mut [u32],
}

impl Block<'_> {
    fn run<'c>(
        self,
        walker: &Walker,
        offsets: &[u32],
        boundary: &[bool],
        incident: impl Fn(usize) -> &'c [u32],
    ) -> std::result::Result<(), (usize, Error)> {
        let base = offsets[self.first] as usize;
        for v in self.first..self.last {
            let (a, b) = (offsets[v] as usize - base, offsets[v + 1] as usize - base);
            let slots = Slots {
                edges: &mut self.edges[a..b],
                faces: &mut self.faces[a..b],
                corners: &mut self.corners[a..b],
            };
            walker
                .walk(v as u32, incident(v), boundary[v], slots)
                .map_err(|e| (v, e))?;
        }
        Ok(())
    }
}

fn split_blocks<'a>(
    offsets: &[u32],
    mut edges: &'a mut [u32],
    mut faces: &'a mut [u32],
    mut corners: &'a mut [u32],
) -> Vec<Block<'a>> {
    let n = offsets.len() - 1;
    let mut blocks = Vec::with_capacity(n / BLOCK + 1);
    let mut first = 0;
    while first < n {
        let last = (first + BLOCK).min(n);
        let len = (offsets[last] - offsets[first]) as usize;
        let (e, e_rest) = std::mem::take(&mut edges).split_at_mut(len);
        let (f, f_rest) = std::mem::take(&mut faces).split_at_mut(len);
        let (c, c_rest) = std::mem::take(&mut corners).split_at_mut(len);
        (edges, faces, corners) = (e_rest, f_rest, c_rest);
        blocks.push(Block {
            first,
            last,
            edges: e,
            faces: f,
            corners: c,
        });
        first = last;
    }
    blocks
}

/// The ring slots of one vertex.
struct Slots<'a> {
    edges: &'a mut [u32],
    faces: &'a mut [u32],
    corners: &'a mut [u32],
}

struct Walker<'a> {
    inc: &'a Incidence<'a>,
    corner_face: &'a [u32],
}

impl Walker<'_> {
    /// Walk the fan of `v` from its first boundary edge (or any face inside).
    fn walk(&self, v: u32, incident: &[u32], boundary: bool, out: Slots) -> Result<()> {
        if incident.is_empty() {
            return Ok(());
        }
        let inc = self.inc;
        let start = if boundary {
            let outgoing_on_boundary =
                |c: &&u32| inc.edge_faces[inc.face_edges[**c as usize] as usize][1] == INVALID;
            match incident.iter().find(outgoing_on_boundary) {
                Some(&c) => c,
                None => return Err(Error::Internal(format!("vertex {v}: no boundary corner"))),
            }
        } else {
            incident[0]
        };
        let mut corner = start;
        let mut count = 0;
        loop {
            let f = self.corner_face[corner as usize];
            let first = inc.face_offsets[f as usize];
            let k = inc.face_offsets[f as usize + 1] - first;
            let i = corner - first;
            out.edges[count] = inc.face_edges[corner as usize];
            out.faces[count] = f;
            out.corners[count] = i;
            count += 1;
            let incoming = inc.face_edges[(first + (i + k - 1) % k) as usize];
            let [f0, f1] = inc.edge_faces[incoming as usize];
            let next_face = if f0 == f { f1 } else { f0 };
            if next_face == INVALID {
                out.edges[count] = incoming;
                break;
            }
            corner = self.corner_of_vertex(next_face as usize, v)?;
            if corner == start {
                break;
            }
            if count == incident.len() {
                return Err(non_manifold_vertex(
                    v,
                    &out.faces[..count],
                    incident.len() + 1,
                ));
            }
        }
        if count != incident.len() {
            return Err(non_manifold_vertex(v, &out.faces[..count], incident.len()));
        }
        Ok(())
    }

    fn corner_of_vertex(&self, f: usize, v: u32) -> Result<u32> {
        let (a, b) = (
            self.inc.face_offsets[f] as usize,
            self.inc.face_offsets[f + 1] as usize,
        );
        match self.inc.face_vertices[a..b].iter().position(|&w| w == v) {
            Some(i) => Ok((a + i) as u32),
            None => Err(Error::Internal(format!(
                "face {f} is adjacent to vertex {v} but does not contain it"
            ))),
        }
    }
}

fn non_manifold_vertex(v: u32, fan: &[u32], total: usize) -> Error {
    Error::invalid(
        format!("vertex {v}"),
        format!(
            "non-manifold vertex: its {total} faces form more than one fan \
             (the fan through faces {fan:?} misses the others); split the vertex"
        ),
    )
}

/// The face of every corner.
fn corner_faces(face_offsets: &[u32]) -> Vec<u32> {
    let mut out = vec![0u32; *face_offsets.last().unwrap_or(&0) as usize];
    for (f, w) in face_offsets.windows(2).enumerate() {
        out[w[0] as usize..w[1] as usize].fill(f as u32);
    }
    out
}

/// All corners of every vertex, as CSR (offsets, corners), by counting sort.
fn vertex_corners(vertex_count: usize, fv: &[u32]) -> (Vec<u32>, Vec<u32>) {
    let mut counts = vec![0u32; vertex_count + 1];
    for &v in fv {
        counts[v as usize + 1] += 1;
    }
    for i in 0..vertex_count {
        counts[i + 1] += counts[i];
    }
    let mut fill = counts.clone();
    let mut corners = vec![0u32; fv.len()];
    for (c, &v) in fv.iter().enumerate() {
        corners[fill[v as usize] as usize] = c as u32;
        fill[v as usize] += 1;
    }
    (counts, corners)
}
