//! What makes a cage unusable for refinement today, counted element by element, for
//! `limitsurf info` to describe a mesh that [`super::Topology::new`] refuses: edges with
//! more than two faces, vertices whose faces form several fans (bowties), faces that
//! repeat a vertex, faces over the same vertices as another (back-to-back pairs among
//! them), and edges whose two faces disagree in orientation.

use super::PolyMesh;
use serde::Serialize;
use std::collections::HashMap;

/// Counts of the elements that are not a manifold, consistently oriented polygon mesh.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct NonManifoldReport {
    /// Vertices.
    pub vertices: usize,
    /// Faces.
    pub faces: usize,
    /// Distinct edges.
    pub edges: usize,
    /// Edges used by more than two faces.
    pub non_manifold_edges: usize,
    /// Vertices whose faces form more than one fan: bowties, and the ends of edges with
    /// more than two faces.
    pub non_manifold_vertices: usize,
    /// Faces that name a vertex twice.
    pub degenerate_faces: usize,
    /// Faces over the same vertices as an earlier face.
    pub duplicate_faces: usize,
    /// Edges whose two faces traverse it in the same direction.
    pub inconsistent_edges: usize,
}

impl NonManifoldReport {
    /// Count `mesh`'s non-manifold elements. Indices must be in range (the readers
    /// check); out-of-range corners are skipped.
    pub fn of(mesh: &PolyMesh) -> Self {
        let nv = mesh.vertex_count();
        let mut report = NonManifoldReport {
            vertices: nv,
            faces: mesh.face_count(),
            ..Default::default()
        };
        // (low, high) → uses as (face, runs low → high).
        let mut uses: HashMap<(u32, u32), Vec<(usize, bool)>> = HashMap::new();
        let mut seen: HashMap<Vec<u32>, usize> = HashMap::new();
        for (f, face) in mesh.faces().enumerate() {
            let mut key = face.to_vec();
            key.sort_unstable();
            let distinct = {
                let mut k = key.clone();
                k.dedup();
                k.len()
            };
            if distinct < face.len() {
                report.degenerate_faces += 1;
            }
            if seen.insert(key, f).is_some() {
                report.duplicate_faces += 1;
            }
            for i in 0..face.len() {
                let (a, b) = (face[i], face[(i + 1) % face.len()]);
                if a == b || a as usize >= nv || b as usize >= nv {
                    continue;
                }
                uses.entry((a.min(b), a.max(b)))
                    .or_default()
                    .push((f, a < b));
            }
        }
        report.edges = uses.len();
        let mut fans: HashMap<u32, Vec<(usize, usize)>> = HashMap::new();
        for (&(a, b), list) in &uses {
            match list.len() {
                0 | 1 => {}
                2 => {
                    if list[0].1 == list[1].1 {
                        report.inconsistent_edges += 1;
                    }
                    for v in [a, b] {
                        fans.entry(v).or_default().push((list[0].0, list[1].0));
                    }
                }
                _ => report.non_manifold_edges += 1,
            }
        }
        // A vertex's faces joined through its two-face edges: more than one group is a
        // bowtie.
        let mut faces_at: HashMap<u32, Vec<usize>> = HashMap::new();
        for (f, face) in mesh.faces().enumerate() {
            for &v in face {
                let list = faces_at.entry(v).or_default();
                if !list.contains(&f) {
                    list.push(f);
                }
            }
        }
        for (v, faces) in &faces_at {
            let links = fans.get(v).map(Vec::as_slice).unwrap_or(&[]);
            if groups(faces, links) > 1 {
                report.non_manifold_vertices += 1;
            }
        }
        report
    }

    /// True when nothing here stops refinement.
    pub fn is_clean(&self) -> bool {
        self.non_manifold_edges
            + self.non_manifold_vertices
            + self.degenerate_faces
            + self.duplicate_faces
            + self.inconsistent_edges
            == 0
    }
}

/// Connected groups of `faces` under the joins `links`.
fn groups(faces: &[usize], links: &[(usize, usize)]) -> usize {
    let mut parent: Vec<usize> = (0..faces.len()).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let at = |f: usize| faces.iter().position(|&g| g == f);
    for &(f, g) in links {
        if let (Some(i), Some(j)) = (at(f), at(g)) {
            let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
            parent[ri] = rj;
        }
    }
    (0..faces.len())
        .filter(|&i| find(&mut parent, i) == i)
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_fins_bowties_degenerate_and_back_to_back_faces() {
        let p = [[0.0; 3]; 9];
        // Three quads on the edge 0–1 (a fin), and a bowtie at vertex 7.
        let fin = PolyMesh::from_faces(
            &p,
            &[
                vec![0, 1, 2, 3],
                vec![1, 0, 4, 5],
                vec![0, 1, 6, 7],
                vec![7, 8, 2],
            ],
        );
        let r = NonManifoldReport::of(&fin);
        assert_eq!(r.non_manifold_edges, 1);
        assert!(r.non_manifold_vertices >= 1, "{r:?}");
        let back =
            PolyMesh::from_faces(&p, &[vec![0, 1, 2, 3], vec![3, 2, 1, 0], vec![4, 3, 5, 5]]);
        let r = NonManifoldReport::of(&back);
        assert_eq!((r.duplicate_faces, r.degenerate_faces), (1, 1));
        assert!(!r.is_clean());
        let quad = PolyMesh::from_faces(&p, &[vec![0, 1, 2, 3]]);
        assert!(NonManifoldReport::of(&quad).is_clean());
    }
}
