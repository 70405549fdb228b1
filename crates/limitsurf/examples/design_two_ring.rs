//! Design `bounded-2ring` at the given valences and λ and print what it reaches:
//! `cargo run --release -p limitsurf --example design_two_ring -- 0.9 5 8 12`; add
//! `limit=catmull-clark` anywhere to impose Catmull-Clark's limit stencil.

use limitsurf::analysis::characteristic;
use limitsurf::design::{BoundedTwoRing, LimitChoice};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let lambda: f64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(0.9);
    let valences: Vec<usize> = args.iter().skip(1).filter_map(|a| a.parse().ok()).collect();
    let limit = if args.iter().any(|a| a == "limit=catmull-clark") {
        LimitChoice::CatmullClark
    } else {
        LimitChoice::MinimalChange
    };
    let scheme = BoundedTwoRing::new(lambda)
        .expect("lambda in range")
        .with_limit(limit);
    for n in if valences.is_empty() {
        vec![8]
    } else {
        valences
    } {
        let t = std::time::Instant::now();
        match scheme.design(n) {
            Ok(d) => {
                let c = characteristic(&scheme, n).expect("analysable");
                println!(
                    "n {n} lambda {lambda}: chi {:?} deviation {:.3} share {:.3}/{:.3} next {:.3} max|dA| {:.3} min w {:.3} | cup {:?} saddles {:?} {:?} injective {} ({:.2} s)",
                    d.eigenvectors.chi, d.eigenvectors.deviation, d.cup_share, d.saddle_share, d.next_eigenvalue, d.max_change, d.min_weight,
                    c.cup, c.saddles[0].ratio, c.saddles[1].ratio, c.injective, t.elapsed().as_secs_f64()
                );
            }
            Err(e) => println!("n {n} lambda {lambda}: {e}"),
        }
    }
}
