//! Gaussian curvature of the Figure-1 surface (z = x² + ½y² on `shapes::figure_one(8, 4)`)
//! per ring of base faces around the EV, from exact evaluation on a 16 × 16 grid per face:
//! `cargo run --release -p limitsurf --example figure_one_curvature -- bounded-2ring:0.9`
//! (or `bounded-2ring:0.9,limit=catmull-clark`, `bounded:0.9`, `catmull-clark`).

use limitsurf::design::{BoundedTwoRing, LimitChoice};
use limitsurf::eval::{EvalOptions, Evaluator};
use limitsurf::mesh::Topology;
use limitsurf::scheme::{Bounded, CatmullClark, Scheme};

fn main() {
    let arg = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "bounded-2ring:0.9".into());
    let scheme: Box<dyn Scheme> = match arg.split_once(':') {
        Some(("bounded-2ring", l)) => {
            // `bounded-2ring:0.9,limit=catmull-clark` imposes Catmull-Clark's limit stencil.
            let (l, limit) = match l.split_once(",limit=") {
                Some((l, "catmull-clark")) => (l, LimitChoice::CatmullClark),
                _ => (l, LimitChoice::MinimalChange),
            };
            Box::new(
                BoundedTwoRing::new(l.parse().unwrap())
                    .unwrap()
                    .with_limit(limit),
            )
        }
        Some(("bounded", l)) => Box::new(Bounded::new(l.parse().unwrap()).unwrap()),
        _ => Box::new(CatmullClark),
    };
    let (n, m) = (8, 4);
    let mesh = limitsurf::shapes::figure_one(n, m);
    let topology = Topology::new(&mesh).unwrap();
    let eval = Evaluator::new(&mesh, scheme.as_ref(), &EvalOptions::default()).unwrap();
    let mut per_ring = vec![(f64::INFINITY, f64::NEG_INFINITY); m];
    for f in 0..topology.face_count() {
        // Ring of the face: the largest ring index of its corners (fan numbering is by
        // sector and grid position; read it off the planar radius instead).
        let r = topology
            .face(f)
            .iter()
            .map(|&v| {
                let p = mesh.position(v as usize);
                p[0].hypot(p[1])
            })
            .fold(0.0f64, f64::max);
        let ring = ((r * m as f64).round() as usize).clamp(1, m) - 1;
        for j in 0..16 {
            for i in 0..16 {
                let (u, v) = ((i as f64 + 0.5) / 16.0, (j as f64 + 0.5) / 16.0);
                let (k, _) = eval.evaluate(f, u, v).unwrap().curvatures();
                let e = &mut per_ring[ring];
                *e = (e.0.min(k), e.1.max(k));
            }
        }
    }
    for (ring, (lo, hi)) in per_ring.iter().enumerate() {
        println!("{arg}: base ring {}: K from {lo:.3} to {hi:.3}", ring + 1);
    }
}
