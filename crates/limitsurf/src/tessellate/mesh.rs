//! The output of a polygonization: triangles with per-vertex normals and provenance,
//! and its writer (provenance as PLY vertex properties).

use super::builder::ParamMesh;
use super::domain::{Domains, FULL};
use super::fast_hash::{self, FastMap};
use crate::io::{write_ply_with, PlyEncoding, PropertyValues, VertexProperty};
use crate::mesh::PolyMesh;
use crate::Result;
use rayon::prelude::*;
use std::path::Path;

/// Where a vertex sits on the limit surface's parameterization.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Provenance {
    /// Base face.
    pub face: u32,
    /// Face parameters (OpenSubdiv Bfr's layout for n-gons).
    pub u: f64,
    pub v: f64,
}

/// A triangle mesh with per-vertex unit normals and provenance.
#[derive(Debug, Clone, PartialEq)]
pub struct TriMesh {
    /// xyz per vertex.
    pub positions: Vec<f64>,
    /// Unit normal per vertex, xyz.
    pub normals: Vec<f64>,
    /// Counter-clockwise triangles.
    pub triangles: Vec<[u32; 3]>,
    /// Parameters of each vertex (a vertex shared by several faces names one of them).
    pub provenance: Vec<Provenance>,
    /// Each triangle's base face, and its corners' (u, v) in that face.
    pub triangle_face: Vec<u32>,
    pub triangle_uv: Vec<[(f64, f64); 3]>,
    /// Per triangle: true inside the region of an extraordinary vertex (the level-n faces
    /// around it, i.e. the corner cells of side 2⁻ⁿ of its faces' domains).
    pub near_ev: Vec<bool>,
    /// The polygon of each triangle (a level-n or adaptive cell, or one triangle of a
    /// characteristic-map sector): see [`TriMesh::polygon_edges`].
    pub triangle_polygon: Vec<u32>,
    /// The vertex each vertex is a copy of: itself, except for the copies made along an
    /// infinitely sharp crease or at a corner, one per face, so that each side has its
    /// own normal (same position; [`TriMesh::edge_counts`] counts them as one vertex).
    pub same_point: Vec<u32>,
    /// Texture coordinates, u, v per vertex, when the cage has them: each vertex takes
    /// the limit of the cage's face-varying values at its (face, u, v), and vertices
    /// on a seam are copied, one per side, so that each side keeps its own values.
    pub uvs: Option<Vec<f64>>,
}

/// Counts of a triangle mesh's edges by the number of triangles using them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EdgeCounts {
    /// Edges of exactly two triangles, used once in each direction.
    pub manifold: usize,
    /// Edges of one triangle.
    pub boundary: usize,
    /// Edges of three or more triangles, or of two running the same way.
    pub bad: usize,
}

impl TriMesh {
    /// Place the parameter mesh's vertices at the samples.
    pub(crate) fn from_param(
        domains: &Domains,
        param: &ParamMesh,
        samples: super::VertexSamples,
        n: u32,
    ) -> Self {
        // Every per-vertex and per-triangle list in parallel: they are large (tens of
        // bytes per triangle), so filling them is as much page faults as arithmetic.
        let provenance = param
            .vertices
            .par_iter()
            .map(|v| {
                let d = &domains.list[v.domain as usize];
                let (u, w) = d.uv(v.a, v.b);
                Provenance {
                    face: d.face,
                    u,
                    v: w,
                }
            })
            .collect();
        let near_ev = param
            .triangle_corners
            .par_iter()
            .zip(&param.triangle_domain)
            .map(|(t, &d)| {
                let dom = &domains.list[d as usize];
                let side = FULL >> n.saturating_sub(dom.level());
                // The centroid, in domain units, within the corner square.
                let c = t;
                let (a, b) = (
                    (c[0].0 as f64 + c[1].0 as f64 + c[2].0 as f64) / 3.0,
                    (c[0].1 as f64 + c[1].1 as f64 + c[2].1 as f64) / 3.0,
                );
                let (full, side) = (FULL as f64, side as f64);
                let near = |x: f64, at_far: bool| if at_far { x > full - side } else { x < side };
                const FAR: [(bool, bool); 4] =
                    [(false, false), (true, false), (true, true), (false, true)];
                (0..4).any(|k| dom.extraordinary[k] && near(a, FAR[k].0) && near(b, FAR[k].1))
            })
            .collect();
        let triangle_face = param
            .triangle_domain
            .par_iter()
            .map(|&d| domains.list[d as usize].face)
            .collect();
        let triangle_uv = param
            .triangle_corners
            .par_iter()
            .zip(&param.triangle_domain)
            .map(|(c, &d)| c.map(|(a, b)| domains.list[d as usize].uv(a, b)))
            .collect();
        TriMesh {
            triangle_face,
            triangle_uv,
            positions: samples.positions,
            normals: samples.normals,
            triangles: param.triangles.clone(),
            provenance,
            near_ev,
            triangle_polygon: param.triangle_polygon.clone(),
            same_point: (0..param.vertices.len() as u32).collect(),
            uvs: None,
        }
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.provenance.len()
    }

    /// Vertex `i`'s position.
    pub fn position(&self, i: usize) -> [f64; 3] {
        [
            self.positions[3 * i],
            self.positions[3 * i + 1],
            self.positions[3 * i + 2],
        ]
    }

    /// The mesh as a [`PolyMesh`] with normals (and texture coordinates, one value per
    /// vertex), for writing.
    pub fn to_polymesh(&self) -> PolyMesh {
        let face_vertices: Vec<u32> = self.triangles.iter().flatten().copied().collect();
        let uvs = self.uvs.as_ref().map(|values| crate::mesh::FaceVarying {
            values: values.clone(),
            indices: face_vertices.clone(),
        });
        PolyMesh {
            positions: self.positions.clone(),
            face_sizes: vec![3; self.triangles.len()],
            face_vertices,
            normals: Some(self.normals.clone()),
            tags: Default::default(),
            uvs,
        }
    }

    /// Write the mesh by the path's extension (OBJ, PLY or OFF), with its normals and
    /// texture coordinates (OBJ `vt`, PLY vertex properties `s t`; OFF has none). PLY
    /// also carries each vertex's provenance as the vertex properties `face` (`uint`),
    /// `u` and `v` (`double`); OBJ and OFF have no place for it. glTF (`.glb`, `.gltf`)
    /// carries it as the attributes `_FACE` and `_UV` ([`crate::io::write_gltf_trimesh`]).
    pub fn write(&self, path: &Path) -> Result<()> {
        if crate::io::MeshFormat::from_path(path)?
            .gltf_form()
            .is_some()
        {
            return crate::io::write_gltf_trimesh(path, self);
        }
        let mut mesh = self.to_polymesh();
        if crate::io::MeshFormat::from_path(path)? != crate::io::MeshFormat::Ply {
            return crate::io::write_mesh(path, &mesh);
        }
        // Per vertex rather than per corner: seams are already split.
        mesh.uvs = None;
        let face: Vec<u32> = self.provenance.iter().map(|p| p.face).collect();
        let u: Vec<f64> = self.provenance.iter().map(|p| p.u).collect();
        let v: Vec<f64> = self.provenance.iter().map(|p| p.v).collect();
        let texture = self.uvs.as_deref().unwrap_or(&[]);
        let s: Vec<f64> = texture.iter().step_by(2).copied().collect();
        let t: Vec<f64> = texture.iter().skip(1).step_by(2).copied().collect();
        let texture_props = [
            VertexProperty {
                name: "s",
                values: PropertyValues::Double(&s),
            },
            VertexProperty {
                name: "t",
                values: PropertyValues::Double(&t),
            },
        ];
        let props = [
            VertexProperty {
                name: "face",
                values: PropertyValues::Uint(&face),
            },
            VertexProperty {
                name: "u",
                values: PropertyValues::Double(&u),
            },
            VertexProperty {
                name: "v",
                values: PropertyValues::Double(&v),
            },
        ];
        // A property list of the wrong length (no texture coordinates) is not written.
        let all: Vec<VertexProperty> = props.into_iter().chain(texture_props).collect();
        crate::io::write_atomically(path, |w| {
            write_ply_with(&mesh, &all, w, PlyEncoding::BinaryLittleEndian)
        })
    }

    /// The edges of the polygonization's own polygons, each once as (lower, higher)
    /// vertex index, sorted: triangle edges between two polygons, or on the boundary.
    /// The diagonals that split a quad cell and the spokes of a transition fan are left
    /// out, so `uniform` and `limit` show the level-n quads, as TR-689's figures do.
    pub fn polygon_edges(&self) -> Vec<[u32; 2]> {
        let mut sides: FastMap<[u32; 2], (u32, u32)> =
            fast_hash::with_capacity(self.triangles.len() * 3 / 2 + 16);
        for (t, &polygon) in self.triangles.iter().zip(&self.triangle_polygon) {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let e = [a.min(b), a.max(b)];
                let entry = sides.entry(e).or_insert((polygon, 0));
                if entry.0 != polygon {
                    entry.1 += 1;
                } else {
                    entry.1 += 2;
                }
            }
        }
        // Seen once (2), or by two different polygons (2 + 1): an edge to draw. Seen
        // twice by the same polygon (4): a diagonal.
        let mut edges: Vec<[u32; 2]> = sides
            .into_iter()
            .filter(|&(_, (_, count))| count != 4)
            .map(|(e, _)| e)
            .collect();
        edges.sort_unstable();
        edges
    }

    /// How the triangles share their edges.
    pub fn edge_counts(&self) -> EdgeCounts {
        let mut uses: FastMap<(u32, u32), (u32, u32)> =
            fast_hash::with_capacity(self.triangles.len() * 3 / 2 + 16);
        for t in &self.triangles {
            for k in 0..3 {
                let point = |i: u32| self.same_point.get(i as usize).copied().unwrap_or(i);
                let (a, b) = (point(t[k]), point(t[(k + 1) % 3]));
                let entry = uses.entry((a.min(b), a.max(b))).or_insert((0, 0));
                if a < b {
                    entry.0 += 1;
                } else {
                    entry.1 += 1;
                }
            }
        }
        let mut counts = EdgeCounts {
            manifold: 0,
            boundary: 0,
            bad: 0,
        };
        for (forward, backward) in uses.into_values() {
            match (forward, backward) {
                (1, 1) => counts.manifold += 1,
                (1, 0) | (0, 1) => counts.boundary += 1,
                _ => counts.bad += 1,
            }
        }
        counts
    }
}
