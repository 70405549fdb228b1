//! Nelder–Mead minimisation in a few dimensions (the tuners' and the designer's search).

use crate::Result;

/// Minimise `f` from `start` with an initial simplex of size `step` along each axis,
/// stopping after `budget` evaluations (at least N + 1). Returns the best point and its
/// value. Non-finite values count as worse than any finite one.
pub fn nelder_mead<const N: usize>(
    f: impl Fn(&[f64; N]) -> Result<f64>,
    start: [f64; N],
    step: f64,
    budget: usize,
) -> Result<([f64; N], f64)> {
    let score = |p: &[f64; N]| -> Result<f64> {
        let v = f(p)?;
        Ok(if v.is_nan() { f64::INFINITY } else { v })
    };
    let mut simplex: Vec<([f64; N], f64)> = Vec::with_capacity(N + 1);
    simplex.push((start, score(&start)?));
    for k in 0..N {
        let mut p = start;
        p[k] += step;
        simplex.push((p, score(&p)?));
    }
    let mut evaluations = simplex.len();
    let combine = |a: &[f64; N], b: &[f64; N], t: f64| -> [f64; N] {
        std::array::from_fn(|i| a[i] + t * (b[i] - a[i]))
    };
    while evaluations < budget.max(N + 1) {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let worst = simplex[N];
        let centroid: [f64; N] =
            std::array::from_fn(|i| simplex[..N].iter().map(|s| s.0[i]).sum::<f64>() / N as f64);
        let reflected = combine(&centroid, &worst.0, -1.0);
        let fr = score(&reflected)?;
        evaluations += 1;
        if fr < simplex[0].1 {
            let expanded = combine(&centroid, &worst.0, -2.0);
            let fe = score(&expanded)?;
            evaluations += 1;
            simplex[N] = if fe < fr {
                (expanded, fe)
            } else {
                (reflected, fr)
            };
        } else if fr < simplex[N - 1].1 {
            simplex[N] = (reflected, fr);
        } else {
            let contracted = combine(&centroid, &worst.0, 0.5);
            let fc = score(&contracted)?;
            evaluations += 1;
            if fc < worst.1 {
                simplex[N] = (contracted, fc);
            } else {
                let best = simplex[0].0;
                for s in simplex.iter_mut().skip(1) {
                    s.0 = combine(&best, &s.0, 0.5);
                    s.1 = score(&s.0)?;
                    evaluations += 1;
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    Ok(simplex[0])
}

#[cfg(test)]
mod tests {
    #[test]
    fn finds_the_minimum_of_a_quadratic() {
        let f = |p: &[f64; 2]| Ok((p[0] - 1.0).powi(2) + 3.0 * (p[1] + 2.0).powi(2));
        let (p, v) = super::nelder_mead(f, [0.0, 0.0], 0.5, 400).unwrap();
        assert!((p[0] - 1.0).abs() < 1e-5 && (p[1] + 2.0).abs() < 1e-5 && v < 1e-9);
    }
}
