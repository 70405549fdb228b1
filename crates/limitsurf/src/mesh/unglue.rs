//! Non-manifold cages as OpenSubdiv refines them, through a manifold copy.
//!
//! OpenSubdiv treats every non-manifold edge (more than two faces, or two faces that
//! disagree in orientation) as infinitely sharp and every non-manifold vertex (several
//! fans of faces, or on a non-manifold edge) as an infinitely sharp corner, except a
//! vertex inside a non-manifold crease (two non-manifold edges, no boundary edge, more
//! faces than edges), which follows the crease along those two edges. Cutting such a
//! cage apart at its non-manifold vertices, one copy of the vertex per fan, gives a
//! manifold cage whose refinement is OpenSubdiv's: the cut edges become boundary edges
//! (infinitely sharp, so their points are midpoints), the copies are tagged as corners
//! (or, in a non-manifold crease, are boundary vertices that follow the crease), and
//! all copies of a point land on the same position. [`Unglued::origin`] maps each copy
//! back to the original vertex.

use super::{Corner, Crease, PolyMesh, INFINITELY_SHARP};
use std::collections::HashMap;

/// One face's use of an edge: the face, the corner index of the edge's start, and
/// whether it runs from the lower vertex index to the higher.
type EdgeUse = (usize, usize, bool);

/// A manifold copy of a non-manifold cage.
#[derive(Debug, Clone, PartialEq)]
pub struct Unglued {
    /// The cut-apart cage, its tags carried over and the non-manifold vertices tagged.
    pub mesh: PolyMesh,
    /// The original vertex of each vertex of `mesh`.
    pub origin: Vec<u32>,
}

/// Cut `mesh` apart at its non-manifold vertices, or `None` when it has none (or names a
/// vertex out of range). A face that repeats a vertex gets one copy of it per corner,
/// unless other faces join those corners into one fan (then the copy still repeats the
/// vertex, and validation refuses it).
pub fn unglue(mesh: &PolyMesh) -> Option<Unglued> {
    let nv = mesh.vertex_count();
    let faces: Vec<Vec<u32>> = mesh.faces().map(|f| f.to_vec()).collect();
    // Corner ids: position of each corner in the flat corner list.
    let mut corner_base = Vec::with_capacity(faces.len());
    let mut total = 0usize;
    for f in &faces {
        corner_base.push(total);
        total += f.len();
    }
    // Uses of each undirected edge.
    let mut uses: HashMap<(u32, u32), Vec<EdgeUse>> = HashMap::new();
    // A face that repeats a vertex has a degenerate edge from the vertex to itself,
    // which OpenSubdiv counts as non-manifold: the vertex's corners there stay apart.
    let mut degenerate_at = vec![0usize; nv];
    for (f, face) in faces.iter().enumerate() {
        for i in 0..face.len() {
            let (a, b) = (face[i], face[(i + 1) % face.len()]);
            if a as usize >= nv || b as usize >= nv {
                return None;
            }
            if a == b {
                degenerate_at[a as usize] += 1;
                continue;
            }
            uses.entry((a.min(b), a.max(b)))
                .or_default()
                .push((f, i, a < b));
        }
    }
    let mut parent: Vec<usize> = (0..total).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let union = |p: &mut Vec<usize>, a: usize, b: usize| {
        let (ra, rb) = (find(p, a), find(p, b));
        p[ra] = rb;
    };
    let mut bad_edge_at = vec![0usize; nv];
    let mut boundary_at = vec![0usize; nv];
    let mut edges_at = vec![0usize; nv];
    for (&(lo, hi), list) in &uses {
        edges_at[lo as usize] += 1;
        edges_at[hi as usize] += 1;
        match list[..] {
            [_] => {
                boundary_at[lo as usize] += 1;
                boundary_at[hi as usize] += 1;
            }
            [(f, i, d), (g, j, e)] if d != e => {
                // The edge runs i → i+1 in f and j → j+1 in g, the other way round: f's
                // corner i meets g's corner j + 1 (same vertex), and f's i + 1 meets g's j.
                let next = |face: usize, k: usize| (k + 1) % faces[face].len();
                union(&mut parent, corner_base[f] + i, corner_base[g] + next(g, j));
                union(&mut parent, corner_base[f] + next(f, i), corner_base[g] + j);
            }
            _ => {
                bad_edge_at[lo as usize] += 1;
                bad_edge_at[hi as usize] += 1;
            }
        }
    }
    // Group each vertex's corners into fans.
    let mut fans: Vec<Vec<usize>> = vec![Vec::new(); nv]; // roots per vertex
    let mut faces_at = vec![0usize; nv];
    for (f, face) in faces.iter().enumerate() {
        for (i, &v) in face.iter().enumerate() {
            faces_at[v as usize] += 1;
            let r = find(&mut parent, corner_base[f] + i);
            if !fans[v as usize].contains(&r) {
                fans[v as usize].push(r);
            }
        }
    }
    let non_manifold: Vec<bool> = (0..nv)
        .map(|v| fans[v].len() > 1 || bad_edge_at[v] > 0 || degenerate_at[v] > 0)
        .collect();
    if !non_manifold.contains(&true) {
        return None;
    }
    // One vertex per fan: the first keeps the index, the others are appended.
    let mut origin: Vec<u32> = (0..nv as u32).collect();
    let mut positions = mesh.positions.clone();
    let mut copy_of_root: HashMap<usize, u32> = HashMap::new();
    for (v, roots) in fans.iter().enumerate() {
        for (k, &r) in roots.iter().enumerate() {
            let id = if k == 0 {
                v as u32
            } else {
                positions.extend_from_slice(&mesh.positions[3 * v..3 * v + 3]);
                origin.push(v as u32);
                (origin.len() - 1) as u32
            };
            copy_of_root.insert(r, id);
        }
    }
    let mut out = PolyMesh {
        positions,
        normals: None,
        ..PolyMesh::default()
    };
    for (f, face) in faces.iter().enumerate() {
        out.face_sizes.push(face.len() as u32);
        for i in 0..face.len() {
            let r = find(&mut parent, corner_base[f] + i);
            out.face_vertices.push(copy_of_root[&r]);
        }
    }
    out.tags = carried_tags(mesh, &out, &origin, &non_manifold, |v| {
        // Inside a non-manifold crease the copies follow the crease; elsewhere a
        // non-manifold vertex is an infinitely sharp corner.
        !(bad_edge_at[v] == 2 && boundary_at[v] == 0 && faces_at[v] > edges_at[v])
    });
    Some(Unglued { mesh: out, origin })
}

/// The tags of `mesh` on its cut-apart copy `out`, with the non-manifold vertices that
/// `corner` accepts made infinitely sharp corners.
fn carried_tags(
    mesh: &PolyMesh,
    out: &PolyMesh,
    origin: &[u32],
    non_manifold: &[bool],
    corner: impl Fn(usize) -> bool,
) -> super::SubdivisionTags {
    let mut tags = mesh.tags.clone();
    let mut sharpness: HashMap<u32, f32> = HashMap::new();
    for c in &mesh.tags.corners {
        sharpness.insert(c.vertex, c.sharpness);
    }
    tags.corners = (0..origin.len() as u32)
        .filter_map(|u| {
            let v = origin[u as usize] as usize;
            let s = if non_manifold[v] && corner(v) {
                INFINITELY_SHARP
            } else {
                *sharpness.get(&(v as u32))?
            };
            Some(Corner {
                vertex: u,
                sharpness: s,
            })
        })
        .collect();
    // A crease names original vertices: tag every edge of the copy between their copies.
    let mut by_pair: HashMap<(u32, u32), f32> = HashMap::new();
    for c in &mesh.tags.creases {
        let [a, b] = c.vertices;
        by_pair.insert((a.min(b), a.max(b)), c.sharpness);
    }
    let mut creases = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for face in out.faces() {
        for i in 0..face.len() {
            let (a, b) = (face[i], face[(i + 1) % face.len()]);
            let (oa, ob) = (origin[a as usize], origin[b as usize]);
            if let Some(&s) = by_pair.get(&(oa.min(ob), oa.max(ob))) {
                if seen.insert((a.min(b), a.max(b))) {
                    creases.push(Crease {
                        vertices: [a, b],
                        sharpness: s,
                    });
                }
            }
        }
    }
    tags.creases = creases;
    tags
}

/// The topology of `mesh`, or, when `mesh` is non-manifold, of its manifold copy
/// ([`unglue`]: the same faces in the same order, the same surface), returned with it.
/// The error is the manifold topology's refusal when no copy helps.
pub fn manifold_topology(mesh: &PolyMesh) -> crate::Result<(Option<PolyMesh>, super::Topology)> {
    match super::Topology::new(mesh) {
        Ok(t) => Ok((None, t)),
        Err(e) => match unglue(mesh) {
            Some(copy) => {
                let t = super::Topology::new(&copy.mesh)?;
                Ok((Some(copy.mesh), t))
            }
            None => Err(e),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fin_is_cut_into_three_fans_and_a_bowtie_into_two() {
        let p = [[0.0; 3]; 8];
        let fin = PolyMesh::from_faces(&p, &[vec![0, 1, 2, 3], vec![1, 0, 4, 5], vec![0, 1, 6, 7]]);
        let u = unglue(&fin).unwrap();
        // Vertices 0 and 1 each get three copies (one per face).
        assert_eq!(u.origin.len(), 8 + 4);
        assert!(u
            .mesh
            .tags
            .corners
            .iter()
            .all(|c| c.sharpness == INFINITELY_SHARP));
        assert_eq!(u.mesh.tags.corners.len(), 6);
        let bowtie = PolyMesh::from_faces(&p, &[vec![0, 1, 2], vec![0, 3, 4]]);
        let u = unglue(&bowtie).unwrap();
        assert_eq!(u.origin.len(), 9);
        let grid = PolyMesh::from_faces(&p, &[vec![0, 1, 2, 3]]);
        assert!(unglue(&grid).is_none());
    }
}
