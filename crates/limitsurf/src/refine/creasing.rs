//! The arithmetic of sharpness, as OpenSubdiv's `Sdc::Crease` defines it: which rule a
//! vertex follows, how sharpness decays per level (uniformly or by Chaikin's rule),
//! and the fractional weight that blends a vertex's masks in the level where its
//! sharpness runs out. All of it in `f32`, as OpenSubdiv computes it, so that blended
//! masks agree with OpenSubdiv's to the last bit of the weight.

use crate::mesh::{CreaseMethod, INFINITELY_SHARP};

/// The rule a vertex follows at a level (OpenSubdiv's `Crease::Rule`), as
/// [`super::RefinementPlan::vertex_rule`] reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Rule {
    /// No sharp edge: the smooth mask.
    Smooth,
    /// One sharp edge: the smooth mask (the crease ends here).
    Dart,
    /// Two sharp edges: the crease (curve) mask along them.
    Crease,
    /// A sharp vertex or three sharp edges or more: the vertex stays.
    Corner,
}

pub(crate) fn is_sharp(s: f32) -> bool {
    s > 0.0
}

pub(crate) fn is_infinite(s: f32) -> bool {
    s >= INFINITELY_SHARP
}

pub(crate) fn is_semi_sharp(s: f32) -> bool {
    s > 0.0 && s < INFINITELY_SHARP
}

/// The rule of a vertex of sharpness `vertex` with `sharp_edges` sharp incident edges.
pub(crate) fn rule(vertex: f32, sharp_edges: usize) -> Rule {
    if is_sharp(vertex) {
        return Rule::Corner;
    }
    match sharp_edges {
        0 => Rule::Smooth,
        1 => Rule::Dart,
        2 => Rule::Crease,
        _ => Rule::Corner,
    }
}

/// One level's decay of a vertex's (or, under the uniform method, an edge's) sharpness.
pub(crate) fn decrement(s: f32) -> f32 {
    if !is_sharp(s) {
        0.0
    } else if is_infinite(s) {
        INFINITELY_SHARP
    } else if s > 1.0 {
        s - 1.0
    } else {
        0.0
    }
}

/// The sharpness of the child edges of a vertex whose incident edges have sharpness
/// `parent` (in ring order), under `method`: each child edge is the half of its parent
/// that touches the vertex.
pub(crate) fn child_edges_at_vertex(parent: &[f32], method: CreaseMethod) -> Vec<f32> {
    if method == CreaseMethod::Uniform || parent.len() < 2 {
        return parent.iter().map(|&s| decrement(s)).collect();
    }
    let (mut sum, mut count) = (0.0f32, 0usize);
    for &s in parent {
        if is_semi_sharp(s) {
            sum += s;
            count += 1;
        }
    }
    if count == 0 {
        return parent.to_vec();
    }
    parent
        .iter()
        .map(|&s| {
            if !is_sharp(s) {
                0.0
            } else if is_infinite(s) {
                INFINITELY_SHARP
            } else if count == 1 {
                decrement(s)
            } else {
                // ¾ of the edge's own sharpness, ¼ of the others' average, less 1.
                let others = (sum - s) / (count - 1) as f32;
                let c = (0.75f32 * s + 0.25f32 * others) - 1.0;
                if is_sharp(c) {
                    c
                } else {
                    0.0
                }
            }
        })
        .collect()
}

/// The weight of the parent's mask where a vertex's rule changes between levels: the
/// average sharpness of what decays to smooth in this step (the vertex, and each edge
/// that does), at most 1.
pub(crate) fn fractional_weight(
    parent_vertex: f32,
    child_vertex: f32,
    parent_edges: &[f32],
    child_edges: &[f32],
    method: CreaseMethod,
) -> f32 {
    let (mut sum, mut count) = (0.0f32, 0usize);
    if is_sharp(parent_vertex) && !is_sharp(child_vertex) {
        sum = parent_vertex;
        count = 1;
    }
    for (&p, &c) in parent_edges.iter().zip(child_edges) {
        let decays = match method {
            CreaseMethod::Uniform => is_sharp(p) && p <= 1.0,
            CreaseMethod::Chaikin => is_sharp(p) && !is_sharp(c),
        };
        if decays {
            sum += p;
            count += 1;
        }
    }
    if count == 0 {
        return 0.0;
    }
    (sum / count as f32).min(1.0)
}

/// The first and last sharp edge of a ring of edge sharpnesses (a crease's two ends).
pub(crate) fn crease_ends(sharpness: &[f32]) -> Option<[usize; 2]> {
    let first = sharpness.iter().position(|&s| is_sharp(s))?;
    let last = sharpness.iter().rposition(|&s| is_sharp(s))?;
    Some([first, last])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_follow_the_sharp_edge_count() {
        assert_eq!(rule(0.0, 0), Rule::Smooth);
        assert_eq!(rule(0.0, 1), Rule::Dart);
        assert_eq!(rule(0.0, 2), Rule::Crease);
        assert_eq!(rule(0.0, 3), Rule::Corner);
        assert_eq!(rule(0.5, 0), Rule::Corner);
    }

    #[test]
    fn sharpness_decays_uniformly_or_by_chaikin() {
        assert_eq!(decrement(2.5), 1.5);
        assert_eq!(decrement(0.7), 0.0);
        assert_eq!(decrement(10.0), 10.0);
        assert_eq!(decrement(-1.0), 0.0);
        let p = [2.0f32, 0.0, 4.0, 10.0];
        assert_eq!(
            child_edges_at_vertex(&p, CreaseMethod::Uniform),
            vec![1.0, 0.0, 3.0, 10.0]
        );
        // Chaikin: 0.75·2 + 0.25·4 − 1 = 1.5 and 0.75·4 + 0.25·2 − 1 = 2.5; the
        // infinitely sharp edge takes no part in the average.
        assert_eq!(
            child_edges_at_vertex(&p, CreaseMethod::Chaikin),
            vec![1.5, 0.0, 2.5, 10.0]
        );
    }

    #[test]
    fn the_fractional_weight_averages_what_decays() {
        let w = fractional_weight(
            0.0,
            0.0,
            &[0.5, 0.0, 1.0],
            &[0.0, 0.0, 0.0],
            CreaseMethod::Uniform,
        );
        assert_eq!(w, 0.75);
        let w = fractional_weight(0.3, 0.0, &[2.0, 0.0], &[1.0, 0.0], CreaseMethod::Uniform);
        assert_eq!(w, 0.3);
        assert_eq!(crease_ends(&[0.0, 2.0, 0.0, 1.0]), Some([1, 3]));
    }
}
