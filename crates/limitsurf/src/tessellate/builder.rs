//! From quad cells in parameter space to a crack-free triangle mesh.
//!
//! A method lists the leaf cells of every domain (a uniform grid, or a grid refined
//! further towards some corners). Cell corners become vertices keyed by
//! [`PointKey`], so a point shared by two cells or two domains is one vertex. A cell
//! whose edge carries corners of finer cells next to it (a level transition) is split
//! by a fixed template: a fan from its centre through every vertex on its boundary, so
//! no vertex ever lies inside another triangle's edge (no T-junction). Other cells are
//! split along one diagonal.

use super::domain::{Domains, Fixed, PointKey, FULL};
use super::fast_hash::{self, FastMap};
use rayon::prelude::*;

/// A square cell of a domain: [a, a + size] × [b, b + size], size = FULL >> level.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cell {
    pub domain: u32,
    pub level: u32,
    pub a: Fixed,
    pub b: Fixed,
}

impl Cell {
    fn size(&self) -> Fixed {
        FULL >> self.level
    }

    /// The four children, corner c's child at index c.
    pub fn children(&self) -> [Cell; 4] {
        let h = self.size() / 2;
        let child = |a: Fixed, b: Fixed| Cell {
            domain: self.domain,
            level: self.level + 1,
            a,
            b,
        };
        [
            child(self.a, self.b),
            child(self.a + h, self.b),
            child(self.a + h, self.b + h),
            child(self.a, self.b + h),
        ]
    }

    /// Corners counter-clockwise from (a, b).
    pub fn corners(&self) -> [(Fixed, Fixed); 4] {
        let s = self.size();
        [
            (self.a, self.b),
            (self.a + s, self.b),
            (self.a + s, self.b + s),
            (self.a, self.b + s),
        ]
    }
}

/// A vertex of the parameter mesh: a point of one domain that names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParamVertex {
    pub domain: u32,
    pub a: Fixed,
    pub b: Fixed,
}

/// Triangles over parameter-space vertices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ParamMesh {
    pub vertices: Vec<ParamVertex>,
    pub triangles: Vec<[u32; 3]>,
    /// The domain of each triangle.
    pub triangle_domain: Vec<u32>,
    /// Each triangle's corners in its own domain's coordinates (a shared vertex's
    /// [`ParamVertex`] may name it from another domain).
    pub triangle_corners: Vec<[(Fixed, Fixed); 3]>,
    /// The polygon each triangle belongs to: one per cell (its two triangles, or its
    /// transition fan), one per patch triangle. The edges between different polygons
    /// are the polygonization's own edges; the others are triangulation diagonals.
    pub triangle_polygon: Vec<u32>,
}

/// Triangles a method places itself inside one domain (over points of that domain);
/// their points are shared by key like cell corners, so cells beside them see the
/// points on their edges and join them with transition templates.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Patch {
    pub domain: u32,
    pub points: Vec<(Fixed, Fixed)>,
    pub triangles: Vec<[u32; 3]>,
}

/// Deepest level a transition search looks for finer points along an edge.
const MAX_LEVEL: u32 = 58;

/// The crack-free triangulation of `cells` (leaf cells of all domains) and `patches`;
/// none may overlap another.
pub fn triangulate(domains: &Domains, cells: &[Cell], patches: &[Patch]) -> ParamMesh {
    if patches.is_empty() {
        if let Some(grids) = whole_grids(domains, cells) {
            return triangulate_grids(domains, &grids);
        }
    }
    triangulate_general(domains, cells, patches)
}

/// [`triangulate`] of any cells and patches: corners by key, transitions by search.
fn triangulate_general(domains: &Domains, cells: &[Cell], patches: &[Patch]) -> ParamMesh {
    triangulate_keyed(domains, cells, patches, true)
}

/// [`triangulate_general`]; with `shortcut`, the cells deep inside a domain that is one
/// whole uniform grid skip the keys and the search (their corners are private to the
/// domain and no finer cell is beside them), with the same triangles in the same order.
fn triangulate_keyed(
    domains: &Domains,
    cells: &[Cell],
    patches: &[Patch],
    shortcut: bool,
) -> ParamMesh {
    let key = |d: u32, a: Fixed, b: Fixed| domains.list[d as usize].key(d, a, b);
    let inner = if shortcut {
        inner_cells(domains, cells)
    } else {
        vec![None; cells.len()]
    };
    // Every cell corner but the inner cells', once: its key and the domain point that
    // introduced it.
    let corner_keys: Vec<(PointKey, ParamVertex)> = cells
        .par_iter()
        .zip(&inner)
        .filter(|(_, inner)| inner.is_none())
        .map(|(c, _)| c)
        .flat_map_iter(|c| {
            c.corners().map(|(a, b)| {
                (
                    key(c.domain, a, b),
                    ParamVertex {
                        domain: c.domain,
                        a,
                        b,
                    },
                )
            })
        })
        .collect();
    let mut index: FastMap<PointKey, u32> = fast_hash::with_capacity(corner_keys.len() / 3);
    let mut mesh = ParamMesh::default();
    let patch_keys = patches.iter().flat_map(|p| {
        p.points.iter().map(|&(a, b)| {
            let v = ParamVertex {
                domain: p.domain,
                a,
                b,
            };
            (key(p.domain, a, b), v)
        })
    });
    for (k, v) in corner_keys.into_iter().chain(patch_keys) {
        index.entry(k).or_insert_with(|| {
            mesh.vertices.push(v);
            (mesh.vertices.len() - 1) as u32
        });
    }
    // The points deep inside whole-grid domains (off the two outer rings of points),
    // numbered directly: per domain the first id and the grid's side.
    let mut deep: Vec<Option<(u32, usize)>> = vec![None; domains.list.len()];
    for (c, inner) in cells.iter().zip(&inner) {
        let Some(g) = inner else { continue };
        let slot = &mut deep[c.domain as usize];
        if slot.is_none() {
            *slot = Some((mesh.vertices.len() as u32, g.side));
            let size = FULL >> c.level;
            for j in 2..=g.side - 2 {
                for i in 2..=g.side - 2 {
                    mesh.vertices.push(ParamVertex {
                        domain: c.domain,
                        a: i as Fixed * size,
                        b: j as Fixed * size,
                    });
                }
            }
        }
    }
    let id_of = |c: &Cell, i: usize, j: usize, p: (Fixed, Fixed)| match deep[c.domain as usize] {
        Some((first, side)) if (2..=side - 2).contains(&i) && (2..=side - 2).contains(&j) => {
            first + ((j - 2) * (side - 3) + (i - 2)) as u32
        }
        _ => index[&key(c.domain, p.0, p.1)],
    };
    // Boundary of each cell: its corners and the finer corners on its edges, in order.
    let boundaries: Vec<Vec<(u32, (Fixed, Fixed))>> = cells
        .par_iter()
        .zip(&inner)
        .map(|(c, inner)| {
            let mut ring = Vec::with_capacity(8);
            let corners = c.corners();
            if let Some(g) = inner {
                const STEPS: [(usize, usize); 4] = [(0, 0), (1, 0), (1, 1), (0, 1)];
                for (p, (di, dj)) in corners.into_iter().zip(STEPS) {
                    ring.push((id_of(c, g.i + di, g.j + dj, p), p));
                }
                return ring;
            }
            for e in 0..4 {
                let (p, q) = (corners[e], corners[(e + 1) % 4]);
                ring.push((index[&key(c.domain, p.0, p.1)], p));
                edge_points(&index, &key, c.domain, p, q, c.level, &mut ring);
            }
            ring
        })
        .collect();
    let push = |mesh: &mut ParamMesh, domain: u32, t: [(u32, (Fixed, Fixed)); 3], polygon: u32| {
        mesh.triangles.push(t.map(|x| x.0));
        mesh.triangle_corners.push(t.map(|x| x.1));
        mesh.triangle_domain.push(domain);
        mesh.triangle_polygon.push(polygon);
    };
    let mut polygons = 0u32;
    for p in patches {
        let ids: Vec<u32> = p
            .points
            .iter()
            .map(|&(a, b)| index[&key(p.domain, a, b)])
            .collect();
        for t in &p.triangles {
            push(
                &mut mesh,
                p.domain,
                t.map(|k| (ids[k as usize], p.points[k as usize])),
                polygons,
            );
            polygons += 1;
        }
    }
    for ((c, ring), inner) in cells.iter().zip(&boundaries).zip(&inner) {
        if inner.is_some() {
            // No corner of an inner cell is a base vertex, so none is a fold.
            let r = |i: usize| ring[i];
            push(&mut mesh, c.domain, [r(0), r(1), r(2)], polygons);
            push(&mut mesh, c.domain, [r(0), r(2), r(3)], polygons);
        } else if ring.len() == 4 {
            // Along the diagonal from corner 0, unless another corner is a fold (an
            // interior valence-2 vertex): then through it, since the two faces at a
            // fold share both its edges and would otherwise each make the triangle
            // (fold, its two neighbours), back to back.
            let corners = c.corners();
            let k = (0..4)
                .find(|&k| {
                    let (a, b) = corners[k];
                    matches!(key(c.domain, a, b), PointKey::Vertex(v) if domains.folds[v as usize])
                })
                .unwrap_or(0);
            let r = |i: usize| ring[(k + i) % 4];
            push(&mut mesh, c.domain, [r(0), r(1), r(2)], polygons);
            push(&mut mesh, c.domain, [r(0), r(2), r(3)], polygons);
        } else {
            let h = c.size() / 2;
            let at = (c.a + h, c.b + h);
            mesh.vertices.push(ParamVertex {
                domain: c.domain,
                a: at.0,
                b: at.1,
            });
            let centre = ((mesh.vertices.len() - 1) as u32, at);
            for k in 0..ring.len() {
                push(
                    &mut mesh,
                    c.domain,
                    [centre, ring[k], ring[(k + 1) % ring.len()]],
                    polygons,
                );
            }
        }
        polygons += 1;
    }
    mesh
}

/// One domain's complete uniform grid of cells: its domain, level and cells (row by
/// row, as `grid_cells` lists them).
struct Grid<'a> {
    domain: u32,
    level: u32,
    cells: &'a [Cell],
}

/// `cells` as whole uniform grids, one per domain, all to the same depth below the
/// base mesh (so that no border point of one lies inside a cell edge of another), or
/// `None` when they are anything else (refined towards a corner, or in another order).
fn whole_grids<'a>(domains: &Domains, cells: &'a [Cell]) -> Option<Vec<Grid<'a>>> {
    let mut grids = Vec::new();
    let mut depth = None;
    for run in cells.chunk_by(|x, y| x.domain == y.domain) {
        let level = run[0].level;
        if level > 12 || run.len() != 1 << (2 * level) {
            return None;
        }
        let below_base = level + domains.list[run[0].domain as usize].level();
        if *depth.get_or_insert(below_base) != below_base {
            return None;
        }
        let size = FULL >> level;
        let side = 1usize << level;
        let in_order = run.iter().enumerate().all(|(k, c)| {
            c.level == level
                && c.a == (k % side) as Fixed * size
                && c.b == (k / side) as Fixed * size
        });
        if !in_order {
            return None;
        }
        grids.push(Grid {
            domain: run[0].domain,
            level,
            cells: run,
        });
    }
    Some(grids)
}

/// [`triangulate`] of whole uniform grids: the same triangles without the general
/// search. No cell has finer neighbours, so every cell is split along a diagonal; only
/// the points on a domain's border (shared with other domains) are looked up by key,
/// the interior ones are numbered directly.
fn triangulate_grids(domains: &Domains, grids: &[Grid<'_>]) -> ParamMesh {
    let cells: usize = grids.iter().map(|g| g.cells.len()).sum();
    let mut mesh = ParamMesh {
        vertices: Vec::with_capacity(cells + cells / 8 + 16),
        triangles: Vec::with_capacity(2 * cells),
        triangle_domain: Vec::with_capacity(2 * cells),
        triangle_corners: Vec::with_capacity(2 * cells),
        triangle_polygon: Vec::with_capacity(2 * cells),
    };
    let mut border: FastMap<PointKey, u32> = fast_hash::with_capacity(cells / 4 + 16);
    let mut ids: Vec<u32> = Vec::new();
    let mut polygon = 0u32;
    for g in grids {
        let dom = &domains.list[g.domain as usize];
        let side = 1usize << g.level;
        let size = FULL >> g.level;
        let at = |i: usize| i as Fixed * size;
        // This domain's grid points, row by row: border points by key, once.
        ids.clear();
        for j in 0..=side {
            for i in 0..=side {
                let (a, b) = (at(i), at(j));
                let vertex = ParamVertex {
                    domain: g.domain,
                    a,
                    b,
                };
                let on_border = i == 0 || j == 0 || i == side || j == side;
                let id = if on_border {
                    *border
                        .entry(dom.key(g.domain, a, b))
                        .or_insert_with(|| push_vertex(&mut mesh.vertices, vertex))
                } else {
                    push_vertex(&mut mesh.vertices, vertex)
                };
                ids.push(id);
            }
        }
        let id = |i: usize, j: usize| ids[j * (side + 1) + i];
        let fold = |i: usize, j: usize| {
            (i == 0 || i == side)
                && (j == 0 || j == side)
                && {
                    matches!(dom.key(g.domain, at(i), at(j)), PointKey::Vertex(v) if domains.folds[v as usize])
                }
        };
        for j in 0..side {
            for i in 0..side {
                let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
                // As the general path: along the diagonal from corner 0, unless another
                // corner is a fold.
                let k = (0..4)
                    .find(|&k| fold(corners[k].0, corners[k].1))
                    .unwrap_or(0);
                let r = |m: usize| {
                    let (x, y) = corners[(k + m) % 4];
                    (id(x, y), (at(x), at(y)))
                };
                for t in [[r(0), r(1), r(2)], [r(0), r(2), r(3)]] {
                    mesh.triangles.push(t.map(|x| x.0));
                    mesh.triangle_corners.push(t.map(|x| x.1));
                    mesh.triangle_domain.push(g.domain);
                    mesh.triangle_polygon.push(polygon);
                }
                polygon += 1;
            }
        }
    }
    mesh
}

fn push_vertex(vertices: &mut Vec<ParamVertex>, v: ParamVertex) -> u32 {
    vertices.push(v);
    (vertices.len() - 1) as u32
}

/// Where an inner cell lies in its domain's grid: the grid's side (cells per row) and
/// the cell's column and row.
#[derive(Debug, Clone, Copy)]
struct GridCell {
    side: usize,
    i: usize,
    j: usize,
}

/// Per cell, its place when it lies in a domain covered by one whole uniform grid and
/// off the grid's outer ring of cells (so none of its corners is on the domain's
/// border, nor a corner of a cell that is not inner, unless it is one of the points
/// next to the ring, which the ring's cells key).
fn inner_cells(domains: &Domains, cells: &[Cell]) -> Vec<Option<GridCell>> {
    let mut out = vec![None; cells.len()];
    let mut start = 0;
    for run in cells.chunk_by(|x, y| x.domain == y.domain) {
        let whole = whole_grids(domains, run).is_some_and(|g| g.len() == 1);
        let side = 1usize << run[0].level.min(31);
        if whole && side >= 4 {
            for (k, slot) in out[start..start + run.len()].iter_mut().enumerate() {
                let (i, j) = (k % side, k / side);
                if (1..side - 1).contains(&i) && (1..side - 1).contains(&j) {
                    *slot = Some(GridCell { side, i, j });
                }
            }
        }
        start += run.len();
    }
    out
}

/// Append, in order from `p` to `q`, the existing vertices strictly inside the cell
/// edge p–q (the corners of finer cells beside it), by bisection.
fn edge_points(
    index: &FastMap<PointKey, u32>,
    key: &impl Fn(u32, Fixed, Fixed) -> PointKey,
    domain: u32,
    p: (Fixed, Fixed),
    q: (Fixed, Fixed),
    level: u32,
    out: &mut Vec<(u32, (Fixed, Fixed))>,
) {
    if level >= MAX_LEVEL {
        return;
    }
    let m = ((p.0 + q.0) / 2, (p.1 + q.1) / 2);
    if let Some(&v) = index.get(&key(domain, m.0, m.1)) {
        edge_points(index, key, domain, p, m, level + 1, out);
        out.push((v, m));
        edge_points(index, key, domain, m, q, level + 1, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Topology;

    /// The whole-grid path makes the general path's triangles: the same points (by key),
    /// corners, domains and polygons, triangle by triangle, on quads, n-gons and a fold.
    #[test]
    fn grids_triangulate_as_the_general_path() {
        let meshes = [
            crate::shapes::fan(5, 2),
            crate::shapes::prism(6),
            crate::shapes::pyramid(5),
            crate::shapes::folded_grid(),
        ];
        for mesh in &meshes {
            let topology = Topology::new(mesh).unwrap();
            let domains = Domains::new(&topology);
            for n in 1..=3 {
                let cells = super::super::grid_cells(&domains, n);
                let grids = whole_grids(&domains, &cells).expect("whole grids");
                let fast = triangulate_grids(&domains, &grids);
                let general = triangulate_general(&domains, &cells, &[]);
                assert_same(&domains, &fast, &general);
            }
        }
    }

    /// The shortcut through inner cells of whole-grid domains changes nothing: the
    /// characteristic-map method's cells and patches (refined towards the EV, whole grids
    /// elsewhere) make the same triangles, points, corners and polygons either way.
    #[test]
    fn inner_cells_triangulate_as_the_general_path() {
        use crate::eval::{EvalOptions, Evaluator};
        for mesh in [crate::shapes::fan(5, 4), crate::shapes::pole(5, 3)] {
            let topology = Topology::new(&mesh).unwrap();
            let domains = Domains::new(&topology);
            let evaluator =
                Evaluator::new(&mesh, &crate::scheme::CatmullClark, &EvalOptions::default())
                    .unwrap();
            for n in [3, 4] {
                let cells = super::super::grid_cells(&domains, n);
                let (cells, patches, _) = super::super::exact::exact_patches(
                    &domains,
                    &evaluator,
                    cells,
                    super::super::exact::Style::Exact,
                    2,
                )
                .unwrap();
                let inner = inner_cells(&domains, &cells);
                assert!(inner.iter().any(Option::is_some), "n = {n}: no inner cell");
                let fast = triangulate_keyed(&domains, &cells, &patches, true);
                let slow = triangulate_keyed(&domains, &cells, &patches, false);
                assert_same(&domains, &fast, &slow);
            }
        }
    }

    /// The same triangles (their points by key), corners, domains and polygons.
    fn assert_same(domains: &Domains, fast: &ParamMesh, slow: &ParamMesh) {
        assert_eq!(fast.vertices.len(), slow.vertices.len());
        assert_eq!(fast.triangle_corners, slow.triangle_corners);
        assert_eq!(fast.triangle_domain, slow.triangle_domain);
        assert_eq!(fast.triangle_polygon, slow.triangle_polygon);
        let key_of = |m: &ParamMesh, i: u32| {
            let v = m.vertices[i as usize];
            domains.list[v.domain as usize].key(v.domain, v.a, v.b)
        };
        for (f, g) in fast.triangles.iter().zip(&slow.triangles) {
            assert_eq!(f.map(|i| key_of(fast, i)), g.map(|i| key_of(slow, i)));
        }
    }

    /// Cells refined towards a corner are not whole grids.
    #[test]
    fn refined_cells_take_the_general_path() {
        let mesh = crate::shapes::fan(5, 2);
        let topology = Topology::new(&mesh).unwrap();
        let domains = Domains::new(&topology);
        let mut cells = super::super::grid_cells(&domains, 1);
        let first = cells.remove(0);
        cells.splice(0..0, first.children());
        assert!(whole_grids(&domains, &cells).is_none());
    }
}
