//! The characteristic map of an interior extraordinary vertex: the planar limit surface
//! of the subdominant (λ) eigenvectors of the scheme's own step (Reif 1995), the domain
//! in which TR-689's rings scale by exactly λ per level.
//!
//! The two real right eigenvectors of the 2-ring step for λ are taken as x and y
//! coordinates of a control net; evaluated with the vertex's template it gives the map,
//! exactly and at any depth, with χ(u/2, v/2) = λ χ(u, v) at the vertex's corner. The
//! eigenvectors are normalised so that the net's spoke neighbours lie on the unit circle
//! at the angles 2πi/n, counter-clockwise: for a rotationally symmetric scheme this is
//! the map with the n-fold symmetry, spokes as straight rays.

use super::template::{Row, Template};
use crate::analysis::{spectrum, LocalMatrix};
use crate::scheme::Reach;
use crate::{Error, Result};

/// The control net of the characteristic map over a template's 2-ring.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CharacteristicNet {
    /// The subdominant eigenvalue.
    pub lambda: f64,
    /// (x, y, 0) of each vertex within two rings.
    pub rows: Vec<[f64; 3]>,
}

/// The characteristic net of `t`, or `None` unless its centre is an interior vertex
/// whose subdominant eigenvalue is real and double (the case of every symmetric scheme).
pub(crate) fn characteristic_net(t: &Template) -> Result<Option<CharacteristicNet>> {
    let n = t.face_ring.iter().filter(|&&r| r == 1).count();
    let spokes: Vec<usize> = (0..n).map(|i| t.corners[i][1] as usize).collect();
    if !t.interior {
        return Ok(None);
    }
    let n2 = t.n2;
    // In the order of Reach::TwoRing a symmetric scheme's step is rotation-symmetric and
    // decomposes frequency by frequency (valence 360 in milliseconds, not a dense
    // eigendecomposition of 2161 × 2161); the canonical order is kept where the 2-ring
    // cannot be gathered.
    let order = reach_order(t, n).unwrap_or_else(|| (0..n2).collect());
    let mut position = vec![0usize; n2];
    for (k, &c) in order.iter().enumerate() {
        position[c] = k;
    }
    let mut data = vec![0.0; n2 * n2];
    for (i, row) in t.a32[..n2].iter().enumerate() {
        for &(j, w) in row {
            data[position[i] * n2 + position[j as usize]] = w;
        }
    }
    let m = LocalMatrix::from_dense(n, Reach::TwoRing, &data)?;
    let s = spectrum(&m)?;
    // Eigenvectors back in the canonical order.
    let canonical =
        |v: Vec<(f64, f64)>| -> Vec<(f64, f64)> { (0..n2).map(|c| v[position[c]]).collect() };
    let (a, b) = (s.values[1], s.values[2]);
    let lambda = a.re;
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1.0);
    if a.im.abs() > 1e-9
        || b.im.abs() > 1e-9
        || !close(a.re, b.re)
        || lambda.is_nan()
        || lambda <= 0.0
    {
        return Ok(None);
    }
    // A real basis of the eigenspace from the two vectors' real and imaginary parts.
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for v in [&canonical(s.right(1)), &canonical(s.right(2))] {
        for part in [0, 1] {
            let mut c: Vec<f64> = v
                .iter()
                .map(|&(re, im)| if part == 0 { re } else { im })
                .collect();
            for q in &basis {
                let dot: f64 = c.iter().zip(q).map(|(x, y)| x * y).sum();
                c.iter_mut().zip(q).for_each(|(x, y)| *x -= dot * y);
            }
            let norm = c.iter().map(|x| x * x).sum::<f64>().sqrt();
            if norm > 1e-8 && basis.len() < 2 {
                c.iter_mut().for_each(|x| *x /= norm);
                basis.push(c);
            }
        }
    }
    if basis.len() < 2 {
        // The solver gave (numerically) parallel vectors for the double eigenvalue: the
        // eigenspace is the null space of A − λI.
        match right_null_plane(&m, lambda)? {
            Some(plane) => {
                basis = plane
                    .iter()
                    .map(|v| (0..n2).map(|c| v[position[c]]).collect())
                    .collect()
            }
            None => return Ok(None),
        }
    }
    // M taking the spoke neighbours to the unit circle at 2πi/n, by least squares.
    let (mut cx, mut xx) = ([[0.0; 2]; 2], [[0.0; 2]; 2]);
    for (i, &e) in spokes.iter().enumerate() {
        let x = [basis[0][e], basis[1][e]];
        let theta = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
        let c = [theta.cos(), theta.sin()];
        for r in 0..2 {
            for k in 0..2 {
                cx[r][k] += c[r] * x[k];
                xx[r][k] += x[r] * x[k];
            }
        }
    }
    let det = xx[0][0] * xx[1][1] - xx[0][1] * xx[1][0];
    if det.abs() < 1e-300 {
        return Err(Error::Internal(
            "characteristic map: degenerate spokes".into(),
        ));
    }
    let inv = [
        [xx[1][1] / det, -xx[0][1] / det],
        [-xx[1][0] / det, xx[0][0] / det],
    ];
    let m: [[f64; 2]; 2] = std::array::from_fn(|r| {
        std::array::from_fn(|k| cx[r][0] * inv[0][k] + cx[r][1] * inv[1][k])
    });
    let rows = (0..n2)
        .map(|j| {
            let x = [basis[0][j], basis[1][j]];
            [
                m[0][0] * x[0] + m[0][1] * x[1],
                m[1][0] * x[0] + m[1][1] * x[1],
                0.0,
            ]
        })
        .collect();
    Ok(Some(CharacteristicNet { lambda, rows }))
}

/// The template's 2-ring (canonical vertex indices) in the order of
/// [`Reach::TwoRing`], gathered from its faces within two rings; `None` when they do not
/// form a regular 2-ring.
fn reach_order(t: &Template, n: usize) -> Option<Vec<usize>> {
    let faces: Vec<Vec<u32>> = t.corners.iter().map(|c| c.to_vec()).collect();
    let positions: Vec<[f64; 3]> = (0..t.n2).map(|i| [i as f64, 0.0, 0.0]).collect();
    let mesh = crate::mesh::PolyMesh::from_faces(&positions, &faces);
    let options = crate::mesh::TopologyOptions::default().with_max_valence(n.max(4));
    let topology = crate::mesh::Topology::with_options(&mesh, &options).ok()?;
    let hood = crate::refine::gather(&topology, 0, Reach::TwoRing)?;
    (hood.points.len() == t.n2).then(|| hood.points.iter().map(|&p| p as usize).collect())
}

/// The two right singular vectors of A − λI with the smallest singular values, when
/// both are (numerically) zero: the plane of a double, semisimple eigenvalue.
fn right_null_plane(m: &LocalMatrix, lambda: f64) -> Result<Option<[Vec<f64>; 2]>> {
    let size = m.size;
    let d = m.to_dense();
    let a = faer::Mat::<f64>::from_fn(size, size, |i, j| {
        d[i * size + j] - if i == j { lambda } else { 0.0 }
    });
    let svd = a
        .svd()
        .map_err(|e| Error::Internal(format!("characteristic map: SVD failed: {e:?}")))?;
    let (s, v) = (svd.S().column_vector(), svd.V());
    if s[size - 2] > 1e-8 * s[0].max(1.0) {
        return Ok(None);
    }
    let column = |k: usize| (0..size).map(|i| v[(i, k)]).collect::<Vec<f64>>();
    Ok(Some([column(size - 1), column(size - 2)]))
}

/// The net widened to three rings at the same level: (A₃₂ R) / λ.
pub(crate) fn widened(t: &Template, net: &CharacteristicNet) -> Vec<[f64; 3]> {
    t.a32
        .iter()
        .map(|row: &Row| {
            let mut acc = [0.0; 3];
            for &(j, w) in row {
                let p = &net.rows[j as usize];
                (0..3).for_each(|k| acc[k] += w * p[k] / net.lambda);
            }
            acc
        })
        .collect()
}
