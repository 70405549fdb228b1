//! The faces within a few rings of a vertex, numbered canonically.
//!
//! Two regions get the same numbering exactly when their topologies are isomorphic
//! (for the same start face), because every choice in the numbering is topological:
//! faces are visited breadth-first across edges, starting with the vertex's own faces in
//! counter-clockwise order, and vertices are numbered in order of first appearance. The
//! evaluator relies on this twice: a region and its image one level finer get the same
//! numbering once the configuration is self-similar (the subdivision matrix is then the
//! same at every level), and isomorphic regions around different vertices share one
//! precomputed template.

use super::{PolyMesh, Topology, INVALID};
use std::collections::{HashMap, VecDeque};

/// A canonically numbered region of quads around a vertex.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Region {
    /// Source vertex of each canonical vertex; `[0]` is the centre.
    pub vertices: Vec<u32>,
    /// Ring distance of each canonical vertex from the centre (0 for the centre; 1 for the
    /// other corners of its faces; and so on).
    pub rho: Vec<u8>,
    /// Source face of each canonical face.
    pub faces: Vec<u32>,
    /// Ring of each canonical face (1 for the centre's faces).
    pub face_ring: Vec<u8>,
    /// Position, in the source face's own vertex list, of its canonical first corner.
    pub face_rot: Vec<u8>,
    /// Corners of each canonical face as canonical vertex indices, from its first corner.
    pub face_verts: Vec<[u32; 4]>,
}

impl Region {
    /// The region of faces within `rings` rings of `centre`, its faces numbered from ring
    /// face `start` of the centre. `None` when a face of the region is not a quad or the
    /// centre has no faces.
    pub fn around(t: &Topology, centre: usize, start: usize, rings: u8) -> Option<Region> {
        let face_ring = ring_distances(t, centre, rings)?;
        let ring = t.ring(centre);
        let k = ring.face_count();
        let mut region = Region {
            vertices: vec![centre as u32],
            rho: vec![0],
            faces: Vec::new(),
            face_ring: Vec::new(),
            face_rot: Vec::new(),
            face_verts: Vec::new(),
        };
        let mut vertex_index: HashMap<u32, u32> = HashMap::from([(centre as u32, 0)]);
        let mut seen: HashMap<u32, ()> = HashMap::new();
        let mut queue: VecDeque<(u32, u8)> = VecDeque::new();
        for i in 0..k {
            let j = if ring.boundary { i } else { (start + i) % k };
            let f = ring.faces[j];
            seen.insert(f, ());
            queue.push_back((f, ring.corners[j] as u8));
        }
        let rho_of = |v: u32, face_ring: &HashMap<u32, u8>| {
            let mut best = u8::MAX;
            for &f in t.ring(v as usize).faces {
                if let Some(&r) = face_ring.get(&f) {
                    best = best.min(r);
                }
            }
            best
        };
        while let Some((f, rot)) = queue.pop_front() {
            let face = t.face(f as usize);
            if face.len() != 4 {
                return None;
            }
            let mut corners = [0u32; 4];
            for (c, slot) in corners.iter_mut().enumerate() {
                let v = face[(rot as usize + c) % 4];
                let next = region.vertices.len() as u32;
                let idx = *vertex_index.entry(v).or_insert(next);
                if idx == next {
                    region.vertices.push(v);
                    region.rho.push(if v as usize == centre {
                        0
                    } else {
                        rho_of(v, &face_ring)
                    });
                }
                *slot = idx;
            }
            region.faces.push(f);
            region.face_ring.push(face_ring[&f]);
            region.face_rot.push(rot);
            region.face_verts.push(corners);
            let edges = t.face_edges(f as usize);
            for c in 0..4 {
                let e = edges[(rot as usize + c) % 4] as usize;
                let [a, b] = t.edge_faces(e);
                let g = if a == f { b } else { a };
                if g == INVALID || !face_ring.contains_key(&g) || seen.contains_key(&g) {
                    continue;
                }
                seen.insert(g, ());
                // The far face runs the shared edge the other way: its first corner is the
                // edge's end in this face's order.
                let end = face[(rot as usize + c + 1) % 4];
                let gface = t.face(g as usize);
                let grot = gface.iter().position(|&x| x == end)? as u8;
                queue.push_back((g, grot));
            }
        }
        region.sort_by_rho();
        Some(region)
    }

    /// Renumber faces and vertices stably by ring, so that those within r rings are a
    /// prefix (still canonical: the order only depends on the topology).
    fn sort_by_rho(&mut self) {
        let mut faces: Vec<usize> = (0..self.faces.len()).collect();
        faces.sort_by_key(|&i| self.face_ring[i]);
        self.faces = faces.iter().map(|&i| self.faces[i]).collect();
        self.face_ring = faces.iter().map(|&i| self.face_ring[i]).collect();
        self.face_rot = faces.iter().map(|&i| self.face_rot[i]).collect();
        self.face_verts = faces.iter().map(|&i| self.face_verts[i]).collect();
        let mut order: Vec<u32> = (0..self.vertices.len() as u32).collect();
        order.sort_by_key(|&i| self.rho[i as usize]);
        let mut new_index = vec![0u32; order.len()];
        for (new, &old) in order.iter().enumerate() {
            new_index[old as usize] = new as u32;
        }
        self.vertices = order.iter().map(|&o| self.vertices[o as usize]).collect();
        self.rho = order.iter().map(|&o| self.rho[o as usize]).collect();
        for corners in &mut self.face_verts {
            corners.iter_mut().for_each(|c| *c = new_index[*c as usize]);
        }
    }

    /// The region as a mesh of its own, vertex i being canonical vertex i, for stepping
    /// it with refinement code. A border vertex whose region faces form several fans
    /// (they touch it from both sides of a face outside) gets a copy per extra fan, so
    /// that the mesh is manifold; copies follow the canonical vertices, and the second
    /// result maps every mesh vertex to its canonical vertex.
    pub fn local_mesh(&self) -> (PolyMesh, Vec<u32>) {
        let n = self.vertices.len();
        let mut faces: Vec<Vec<u32>> = self.face_verts.iter().map(|f| f.to_vec()).collect();
        let mut around: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (f, corners) in self.face_verts.iter().enumerate() {
            for &c in corners {
                around[c as usize].push(f);
            }
        }
        let mut canonical: Vec<u32> = (0..n as u32).collect();
        for (v, fs) in around.iter().enumerate() {
            for fan in fans(&self.face_verts, v as u32, fs).iter().skip(1) {
                let copy = canonical.len() as u32;
                canonical.push(v as u32);
                for &f in fan {
                    faces[f]
                        .iter_mut()
                        .filter(|c| **c == v as u32)
                        .for_each(|c| *c = copy);
                }
            }
        }
        let positions = vec![[0.0; 3]; canonical.len()];
        (PolyMesh::from_faces(&positions, &faces), canonical)
    }

    /// Number of vertices within `r` rings (a prefix of the numbering).
    pub fn within(&self, r: u8) -> usize {
        self.rho.partition_point(|&x| x <= r)
    }

    /// Canonical index of each region vertex keyed by source vertex.
    pub fn index_of(&self) -> HashMap<u32, u32> {
        self.vertices
            .iter()
            .enumerate()
            .map(|(i, &v)| (v, i as u32))
            .collect()
    }

    /// Canonical index of each region face keyed by source face.
    pub fn face_index_of(&self) -> HashMap<u32, u32> {
        self.faces
            .iter()
            .enumerate()
            .map(|(i, &f)| (f, i as u32))
            .collect()
    }

    /// The topology-only key: two regions with equal keys are isomorphic with their
    /// numberings matching.
    pub fn key(&self) -> Vec<u32> {
        self.face_verts.iter().flatten().copied().collect()
    }
}

/// The faces around `v` (of those in `faces`) grouped into edge-connected fans.
fn fans(corners: &[[u32; 4]], v: u32, faces: &[usize]) -> Vec<Vec<usize>> {
    let neighbours = |f: usize| {
        let q = corners[f];
        let k = q.iter().position(|&c| c == v).expect("face contains v");
        [q[(k + 1) % 4], q[(k + 3) % 4]]
    };
    let mut group: Vec<usize> = (0..faces.len()).collect();
    fn root(group: &mut [usize], mut i: usize) -> usize {
        while group[i] != i {
            group[i] = group[group[i]];
            i = group[i];
        }
        i
    }
    for a in 0..faces.len() {
        for b in a + 1..faces.len() {
            let (na, nb) = (neighbours(faces[a]), neighbours(faces[b]));
            if na.iter().any(|x| nb.contains(x)) {
                let (ra, rb) = (root(&mut group, a), root(&mut group, b));
                group[ra] = rb;
            }
        }
    }
    let mut out: Vec<Vec<usize>> = Vec::new();
    let mut index_of_root: HashMap<usize, usize> = HashMap::new();
    for (i, &f) in faces.iter().enumerate() {
        let r = root(&mut group, i);
        let k = *index_of_root.entry(r).or_insert_with(|| {
            out.push(Vec::new());
            out.len() - 1
        });
        out[k].push(f);
    }
    out
}

/// Ring of every face within `rings` rings of `centre` (1 for the centre's own faces;
/// ring r + 1 for the unassigned faces at a vertex of a ring-r face).
fn ring_distances(t: &Topology, centre: usize, rings: u8) -> Option<HashMap<u32, u8>> {
    let mut face_ring: HashMap<u32, u8> = HashMap::new();
    let mut assigned: HashMap<u32, ()> = HashMap::from([(centre as u32, ())]);
    let mut frontier: Vec<u32> = vec![centre as u32];
    for r in 1..=rings {
        let mut faces = Vec::new();
        for &v in &frontier {
            for &f in t.ring(v as usize).faces {
                if let std::collections::hash_map::Entry::Vacant(e) = face_ring.entry(f) {
                    e.insert(r);
                    faces.push(f);
                }
            }
        }
        if r == 1 && faces.is_empty() {
            return None;
        }
        frontier.clear();
        for &f in &faces {
            for &v in t.face(f as usize) {
                if assigned.insert(v, ()).is_none() {
                    frontier.push(v);
                }
            }
        }
    }
    Some(face_ring)
}
