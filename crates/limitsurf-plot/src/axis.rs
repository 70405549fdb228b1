//! Axis ranges, tick positions and tick labels (linear, integer and logarithmic).
//!
//! Tick choice is driven by pixel spacing: the caller gives the axis length in pixels and
//! the smallest acceptable distance between two labelled ticks, so labels never crowd.

/// One axis: a data range, its scale and its ticks.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Axis {
    /// Lower end of the drawn range (data units; > 0 for a log axis).
    pub lo: f64,
    /// Upper end of the drawn range (data units; > lo).
    pub hi: f64,
    /// Logarithmic (base 10) scale.
    pub log: bool,
    /// Labelled ticks: position (data units) and label.
    pub major: Vec<(f64, String)>,
    /// Unlabelled grid positions (data units), drawn as light grid lines.
    pub minor: Vec<f64>,
}

impl Axis {
    /// Position of `v` along the axis, 0 at `lo`, 1 at `hi` (outside [0, 1] when out of range;
    /// NaN for a non-positive value on a log axis).
    pub fn t(&self, v: f64) -> f64 {
        if self.log {
            (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }

    /// Linear axis over `[lo, hi]` with "nice" steps (1, 2 or 5 times a power of ten) at
    /// least `min_gap` pixels apart on an axis `len` pixels long.
    pub fn linear(lo: f64, hi: f64, len: f64, min_gap: f64) -> Axis {
        let (lo, hi) = ordered(lo, hi);
        let raw = (hi - lo) * min_gap / len.max(1.0);
        let step = nice_step_at_least(raw);
        Axis {
            lo,
            hi,
            log: false,
            major: linear_ticks(lo, hi, step),
            minor: Vec::new(),
        }
    }

    /// Linear axis whose ticks are integers (step 1, 2, 5, 10, ...).
    pub fn integer(lo: f64, hi: f64, len: f64, min_gap: f64) -> Axis {
        let (lo, hi) = ordered(lo, hi);
        let raw = ((hi - lo) * min_gap / len.max(1.0)).max(1.0);
        let step = nice_step_at_least(raw).max(1.0);
        Axis {
            lo,
            hi,
            log: false,
            major: linear_ticks(lo, hi, step),
            minor: Vec::new(),
        }
    }

    /// Logarithmic axis over `[lo, hi]` (both > 0). Labelled ticks are the densest of
    /// {1..9}×10^k, {1, 2, 5}×10^k, 10^k, every m-th decade, whose labels stay `min_gap` pixels
    /// apart; a range too narrow to hold two of those falls back to linear nice ticks.
    pub fn logarithmic(lo: f64, hi: f64, len: f64, min_gap: f64) -> Axis {
        let (lo, hi) = ordered(lo, hi);
        let (l0, l1) = (lo.log10(), hi.log10());
        let px_per_decade = len.max(1.0) / (l1 - l0);
        let kmin = l0.floor() as i32 - 1;
        let kmax = l1.ceil() as i32 + 1;
        let in_range = |v: f64| v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9);
        let candidates = |mantissas: &[f64], every: i32| -> Vec<(f64, f64, i32)> {
            let mut out = Vec::new();
            for k in kmin..=kmax {
                if every > 1 && k.rem_euclid(every) != 0 {
                    continue;
                }
                for &m in mantissas {
                    let v = m * 10f64.powi(k);
                    if in_range(v) {
                        out.push((v, m, k));
                    }
                }
            }
            out
        };
        let min_spacing = |ticks: &[(f64, f64, i32)]| -> f64 {
            ticks
                .windows(2)
                .map(|w| (w[1].0.log10() - w[0].0.log10()) * px_per_decade)
                .fold(f64::INFINITY, f64::min)
        };
        let sets: [&[f64]; 3] = [
            &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
            &[1.0, 2.0, 5.0],
            &[1.0],
        ];
        let mut chosen: Option<Vec<(f64, f64, i32)>> = None;
        for set in sets {
            let ticks = candidates(set, 1);
            if ticks.len() >= 2 && min_spacing(&ticks) >= min_gap {
                chosen = Some(ticks);
                break;
            }
        }
        if chosen.is_none() {
            // Thin whole decades until they fit.
            let decades = candidates(&[1.0], 1);
            if decades.len() >= 2 {
                let mut every = 2;
                loop {
                    let ticks = candidates(&[1.0], every);
                    if ticks.len() < 2 || min_spacing(&ticks) >= min_gap || every > 1000 {
                        if ticks.len() >= 2 {
                            chosen = Some(ticks);
                        }
                        break;
                    }
                    every += 1;
                }
            }
        }
        let (major, minor) = match chosen {
            Some(ticks) => {
                let major = ticks
                    .iter()
                    .map(|&(v, m, k)| (v, log_label(m, k)))
                    .collect::<Vec<_>>();
                // Light grid: 1..9 per decade when a decade is wide enough, else decades.
                let minor_set: &[f64] = if px_per_decade >= 40.0 {
                    &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
                } else {
                    &[1.0]
                };
                let minor = candidates(minor_set, 1)
                    .into_iter()
                    .map(|(v, _, _)| v)
                    .filter(|v| !major.iter().any(|(u, _)| (u / v - 1.0).abs() < 1e-9))
                    .collect();
                (major, minor)
            }
            None => {
                // Narrow range (within a factor of a few): linear nice ticks in data units,
                // spaced using the smallest local pixel density (at the top of the range).
                let px_per_unit = px_per_decade / (hi * std::f64::consts::LN_10);
                let step = nice_step_at_least(min_gap / px_per_unit);
                (linear_ticks(lo, hi, step), Vec::new())
            }
        };
        Axis {
            lo,
            hi,
            log: true,
            major,
            minor,
        }
    }
}

/// `[min, max]` widened by `frac` of its span on each side (a degenerate range is widened
/// around its value).
pub(crate) fn padded_linear(min: f64, max: f64, frac: f64) -> (f64, f64) {
    let (min, max) = ordered_raw(min, max);
    // Stay within ±1e300 so that spans stay finite.
    let (min, max) = (min.clamp(-1e300, 1e300), max.clamp(-1e300, 1e300));
    let span = max - min;
    if span > 0.0 {
        (min - frac * span, max + frac * span)
    } else {
        let d = if min == 0.0 { 1.0 } else { min.abs() * 0.1 };
        (min - d, max + d)
    }
}

/// `[min, max]` (both > 0) widened by `frac` of its span in log10 units on each side.
pub(crate) fn padded_log(min: f64, max: f64, frac: f64) -> (f64, f64) {
    let (min, max) = ordered_raw(min, max);
    let (l0, l1) = (min.log10(), max.log10());
    let span = l1 - l0;
    let pad = if span > 0.0 { frac * span } else { 0.2 };
    // Stay within normal, finite doubles so that log10 of the ends is finite.
    (
        10f64.powf(l0 - pad).clamp(1e-300, 1e300),
        10f64.powf(l1 + pad).clamp(1e-300, 1e300),
    )
}

fn ordered_raw(a: f64, b: f64) -> (f64, f64) {
    if a <= b {
        (a, b)
    } else {
        (b, a)
    }
}

/// Ordered range with a non-zero span.
fn ordered(a: f64, b: f64) -> (f64, f64) {
    let (a, b) = ordered_raw(a, b);
    if b > a {
        (a, b)
    } else {
        padded_linear(a, b, 0.0)
    }
}

/// Smallest of 1, 2, 5 times a power of ten that is >= `raw` (raw > 0).
fn nice_step_at_least(raw: f64) -> f64 {
    if !(raw > 0.0 && raw.is_finite()) {
        return 1.0;
    }
    let e = raw.log10().floor();
    let base = 10f64.powf(e);
    for m in [1.0, 2.0, 5.0, 10.0] {
        let s = m * base;
        if s >= raw * (1.0 - 1e-12) {
            return s;
        }
    }
    10.0 * base
}

/// Multiples of `step` inside `[lo, hi]`, labelled with as many decimals as `step` needs.
fn linear_ticks(lo: f64, hi: f64, step: f64) -> Vec<(f64, String)> {
    let mut out = Vec::new();
    if !(lo.is_finite() && hi.is_finite() && step.is_finite() && step > 0.0) {
        return out;
    }
    let first = (lo / step - 1e-9).ceil();
    let last = (hi / step + 1e-9).floor();
    if last < first || last - first > 10_000.0 {
        return out;
    }
    let mag = lo.abs().max(hi.abs());
    for i in 0..=((last - first) as i64) {
        let v = (first + i as f64) * step;
        let v = if v.abs() < step * 1e-9 { 0.0 } else { v };
        out.push((v, format_linear(v, step, mag)));
    }
    out
}

/// Tick label for `v` on a linear axis with tick spacing `step` and magnitude `mag`.
fn format_linear(v: f64, step: f64, mag: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    if mag >= 1e6 || step < 1e-4 {
        let exp = v.abs().log10().floor();
        let mstep = step / 10f64.powf(exp);
        let d = (-(mstep.log10() + 1e-9).floor()).clamp(0.0, 6.0) as usize;
        return sci(v, d);
    }
    let d = (-(step.log10() + 1e-9).floor()).clamp(0.0, 8.0) as usize;
    format!("{v:.d$}")
}

/// Scientific notation like `1.5e-5` (no `+`, no leading zeros in the exponent).
fn sci(v: f64, decimals: usize) -> String {
    format!("{v:.decimals$e}")
}

/// Label for `m × 10^k` on a log axis: plain decimals for moderate exponents.
fn log_label(m: f64, k: i32) -> String {
    if (-4..=5).contains(&k) {
        let v = m * 10f64.powi(k);
        if k >= 0 {
            format!("{}", v.round() as i64)
        } else {
            let d = (-k) as usize;
            format!("{v:.d$}")
        }
    } else {
        format!("{}e{}", m as i64, k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps() {
        assert_eq!(nice_step_at_least(0.3), 0.5);
        assert_eq!(nice_step_at_least(1.0), 1.0);
        assert_eq!(nice_step_at_least(1.2), 2.0);
        assert_eq!(nice_step_at_least(60.0), 100.0);
    }

    #[test]
    fn linear_labels() {
        let a = Axis::linear(-1.1, 1.1, 400.0, 60.0);
        let labels: Vec<&str> = a.major.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(labels, ["-1.0", "-0.5", "0", "0.5", "1.0"]);
        let a = Axis::linear(9000.0, 10700.0, 700.0, 80.0);
        assert_eq!(a.major[0].1, "9000");
    }

    #[test]
    fn log_labels() {
        let a = Axis::logarithmic(1.5, 40.0, 450.0, 30.0);
        let labels: Vec<&str> = a.major.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(labels, ["2", "5", "10", "20"]);
        let a = Axis::logarithmic(1e-12, 1.0, 300.0, 30.0);
        assert!(a.major.len() >= 2 && a.major.len() <= 11);
        assert!(a.major.iter().any(|(_, s)| s.contains('e')));
        // Narrow range: linear fallback, still at least two ticks.
        let a = Axis::logarithmic(11.0, 14.0, 400.0, 30.0);
        assert!(a.major.len() >= 2);
    }

    #[test]
    fn integer_ticks() {
        let a = Axis::integer(0.6, 6.4, 700.0, 60.0);
        let labels: Vec<&str> = a.major.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(labels, ["1", "2", "3", "4", "5", "6"]);
    }
}
