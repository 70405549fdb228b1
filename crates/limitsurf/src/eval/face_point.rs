//! A point of a face's parameter square held relative to its nearest corner.
//!
//! `(face, u, v)` in `f64` resolves a point near the corner u = v = 0 down to the
//! subnormal range, but near u = 1 or v = 1 only to 2⁻⁵³: a ring of the
//! characteristic-map polygonizations that lies 60 or 100 levels below its face (λ near 1
//! or a fine ring density) would collapse onto its neighbours there. A [`Coord`] keeps
//! each parameter as its distance to the nearer end of [0, 1], and every map the
//! evaluator applies on the way down (`2x − 1`, `1 − x`, swaps) is exact on that form,
//! so a [`FacePoint`] is as precise at any corner as `(face, u, v)` is at the origin.

use crate::{Error, Result};

/// A parameter in [0, 1], held as its distance from 0 or from 1 (exact either way).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coord {
    offset: f64,
    from_one: bool,
}

impl Coord {
    /// The parameter `x` (its distance from 0).
    pub fn new(x: f64) -> Coord {
        Coord {
            offset: x,
            from_one: false,
        }
    }

    /// The parameter 1 − `offset`, held exactly.
    pub fn from_one(offset: f64) -> Coord {
        Coord {
            offset,
            from_one: true,
        }
    }

    /// The parameter as a real (rounded where it is 1 − a tiny offset).
    pub fn value(self) -> f64 {
        if self.from_one {
            1.0 - self.offset
        } else {
            self.offset
        }
    }

    /// The parameter when it is held as its distance from 0 (then exactly its value).
    pub(crate) fn plain(self) -> Option<f64> {
        (!self.from_one).then_some(self.offset)
    }

    /// Whether it lies in [0, 1] (finite).
    pub fn in_unit(self) -> bool {
        (0.0..=1.0).contains(&self.offset)
    }

    /// It lies in the upper half [½, 1].
    pub(crate) fn upper(self) -> bool {
        if self.from_one {
            self.offset <= 0.5
        } else {
            self.offset >= 0.5
        }
    }

    /// 2x − 1 in the upper half, 2x in the lower one (each exact).
    pub(crate) fn double(self, upper: bool) -> Coord {
        match (upper, self.from_one) {
            (true, true) => Coord::from_one(2.0 * self.offset),
            // x ∈ [½, 1]: 2x − 1 is exact.
            (true, false) => Coord::new(2.0 * self.offset - 1.0),
            // 1 − offset with offset ∈ (½, 1]: exact.
            (false, true) => Coord::new(2.0 * (1.0 - self.offset)),
            (false, false) => Coord::new(2.0 * self.offset),
        }
    }

    /// 1 − x.
    pub(crate) fn flip(self) -> Coord {
        Coord {
            offset: self.offset,
            from_one: !self.from_one,
        }
    }
}

/// A point of base face `face`: of its unit square (a quad, `sub` = `None`), or of
/// quad sub-face `sub` of an n-gon (OpenSubdiv Bfr's sub-faces, whose corner 0 is the
/// n-gon's vertex `sub` and whose corner 2 its centre).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FacePoint {
    /// Base face.
    pub face: usize,
    /// Sub-face of an n-gon (n ≠ 4).
    pub sub: Option<usize>,
    /// First parameter of the (sub-)face's square.
    pub s: Coord,
    /// Second parameter.
    pub t: Coord,
}

impl FacePoint {
    /// The point at distances (`x`, `y`) from corner `corner` (0..4 at (0, 0), (1, 0),
    /// (1, 1), (0, 1)) of the square, along its s and t axes.
    pub fn near_corner(face: usize, sub: Option<usize>, corner: u8, x: f64, y: f64) -> Self {
        let (s, t) = match corner % 4 {
            0 => (Coord::new(x), Coord::new(y)),
            1 => (Coord::from_one(x), Coord::new(y)),
            2 => (Coord::from_one(x), Coord::from_one(y)),
            _ => (Coord::new(x), Coord::from_one(y)),
        };
        FacePoint { face, sub, s, t }
    }

    /// Check the point against a face of `size` sides.
    pub(crate) fn check(&self, size: usize) -> Result<()> {
        let bad = |why: String| Err(Error::invalid(format!("face {}", self.face), why));
        if !(self.s.in_unit() && self.t.in_unit()) {
            return bad(format!(
                "(s, t) = ({}, {}) is outside [0, 1]²",
                self.s.value(),
                self.t.value()
            ));
        }
        match (size == 4, self.sub) {
            (true, None) => Ok(()),
            (false, Some(sub)) if sub < size => Ok(()),
            (true, Some(sub)) => bad(format!("is a quad: it has no sub-face {sub}")),
            (false, None) => bad(format!("is a {size}-gon: name one of its {size} sub-faces")),
            (false, Some(sub)) => bad(format!("has {size} sub-faces, not {}", sub + 1)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Doubling and flipping on the held form agree with the reals wherever the reals
    /// are exact, and stay exact next to 1 where they are not.
    #[test]
    fn coords_are_exact_at_both_ends() {
        for x in [0.0, 0.125, 0.3, 0.5, 0.7, 1.0] {
            let c = Coord::new(x);
            let upper = x >= 0.5;
            assert_eq!(c.upper(), upper);
            let want = if upper { 2.0 * x - 1.0 } else { 2.0 * x };
            assert_eq!(c.double(upper).value(), want);
            assert_eq!(c.flip().value(), 1.0 - x);
        }
        // 1 − 2⁻⁷⁰ is 1 as a real; held from 1 it halves its way down exactly.
        let tiny = 2f64.powi(-70);
        let mut c = Coord::from_one(tiny);
        assert!(c.upper());
        for k in 1..=69 {
            c = c.double(true);
            assert_eq!(c, Coord::from_one(tiny * 2f64.powi(k)));
        }
        assert_eq!(c.flip().value(), 0.5);
    }

    #[test]
    fn checks_name_the_face() {
        let p = FacePoint::near_corner(3, None, 2, 0.25, 1.5);
        assert!(p.check(4).unwrap_err().to_string().contains("face 3"));
        assert!(FacePoint::near_corner(1, Some(5), 0, 0.1, 0.1)
            .check(5)
            .is_err());
        assert!(FacePoint::near_corner(1, Some(4), 0, 0.1, 0.1)
            .check(5)
            .is_ok());
        assert!(FacePoint::near_corner(1, None, 0, 0.1, 0.1)
            .check(5)
            .is_err());
    }
}
