//! Reproducible point sets for the evaluation rows (uniform on every face, or
//! log-uniformly close to one vertex) and the sets a–e and poles built from them.

use super::eval_osd::{Method, ALL_METHODS, BFR_ONLY};
use limitsurf::mesh::PolyMesh;
use limitsurf::shapes::{fan, octagon_torus, pole, prism, torus};

/// (base face, u, v) in Bfr's parameterization of the face.
pub type Point = (usize, f64, f64);

/// SplitMix64: small, fast, reproducible.
pub struct Rng(pub u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }

    /// Log-uniform in (10^-decades, 1].
    fn log_uniform(&mut self, decades: f64) -> f64 {
        10f64.powf(-decades * self.unit())
    }
}

/// Tiles per row of OpenSubdiv's quad sub-face layout of an n-gon.
fn subface_dim(n: usize) -> usize {
    match n {
        0..=4 => 2,
        5..=9 => 3,
        _ => 1 + (n - 1).isqrt(),
    }
}

/// Uniform (u, v) on a face of `n` corners: the unit square, or a uniformly chosen
/// quad sub-face [a, a + ½] × [b, b + ½].
fn uniform_uv(rng: &mut Rng, n: usize) -> (f64, f64) {
    let (s, t) = (rng.unit(), rng.unit());
    if n == 4 {
        return (s, t);
    }
    let d = subface_dim(n);
    let i = rng.below(n);
    ((i % d) as f64 + 0.5 * s, (i / d) as f64 + 0.5 * t)
}

/// `count` points, each on a uniformly chosen face, uniform on it.
pub fn uniform_points(mesh: &PolyMesh, count: usize, rng: &mut Rng) -> Vec<Point> {
    let sizes: Vec<usize> = mesh.faces().map(<[u32]>::len).collect();
    (0..count)
        .map(|_| {
            let f = rng.below(sizes.len());
            let (u, v) = uniform_uv(rng, sizes[f]);
            (f, u, v)
        })
        .collect()
}

/// Points on the quads at vertex `centre`, offsets from its corner log-uniform over
/// `decades` decades.
pub fn corner_points(
    mesh: &PolyMesh,
    centre: u32,
    count: usize,
    decades: f64,
    rng: &mut Rng,
) -> Vec<Point> {
    let faces: Vec<(usize, usize)> = mesh
        .faces()
        .enumerate()
        .filter(|(_, f)| f.len() == 4)
        .filter_map(|(i, f)| f.iter().position(|&v| v == centre).map(|c| (i, c)))
        .collect();
    assert!(!faces.is_empty(), "no quad touches vertex {centre}");
    (0..count)
        .map(|_| {
            let (f, corner) = faces[rng.below(faces.len())];
            let (x, y) = (rng.log_uniform(decades), rng.log_uniform(decades));
            // Corners (0,0), (1,0), (1,1), (0,1).
            let u = if corner == 1 || corner == 2 {
                1.0 - x
            } else {
                x
            };
            let v = if corner >= 2 { 1.0 - y } else { y };
            (f, u, v)
        })
        .collect()
}

const BOUNDED_LAMBDA: f64 = 0.9;

/// A point set on a mesh, the scheme it is evaluated under and the OpenSubdiv
/// methods it is compared with.
pub struct Set {
    pub label: String,
    pub mesh_name: String,
    pub mesh: PolyMesh,
    /// `None`: Catmull-Clark; `Some(λ)`: the bounded scheme.
    pub bounded: Option<f64>,
    pub points: Vec<Point>,
    pub methods: &'static [Method],
    /// The earlier set whose Catmull-Clark run on the same mesh and points stands in
    /// for OpenSubdiv (which has no tuned schemes).
    pub twin: Option<usize>,
    /// The row times the whole command (build + evaluation against setup +
    /// evaluation), as `limitsurf eval` runs it once.
    pub whole: bool,
}

/// Sets a–e and the three poles, always the same points.
pub fn sets() -> Vec<Set> {
    let mut rng = Rng(0x5eed_2024);
    let set = |label: &str, name: &str, mesh: PolyMesh, points, methods| Set {
        label: label.to_string(),
        mesh_name: name.to_string(),
        mesh,
        bounded: None,
        points,
        methods,
        twin: None,
        whole: false,
    };
    let torus = torus(64, 64);
    let regular = uniform_points(&torus, 200_000, &mut rng);
    let fan = fan(8, 4);
    let deep = corner_points(&fan, 0, 100_000, 6.0, &mut rng);
    let mixed_mesh = octagon_torus(4, 3);
    let mixed = uniform_points(&mixed_mesh, 100_000, &mut rng);
    let prism = prism(6);
    let ngons = uniform_points(&prism, 50_000, &mut rng);
    let mut out = vec![
        set("a. regular", "torus 64×64", torus, regular, &ALL_METHODS),
        set(
            "b. EV faces, CC",
            "fan(8, 4), faces at the centre, u, v log-uniform in [1e-6, 1]",
            fan.clone(),
            deep.clone(),
            &ALL_METHODS,
        ),
        Set {
            bounded: Some(BOUNDED_LAMBDA),
            twin: Some(1),
            ..set(
                "c. EV faces, bounded λ = 0.9",
                "fan(8, 4), the points of b",
                fan,
                deep,
                &ALL_METHODS,
            )
        },
        set(
            "d. mixed",
            "octagon_torus(4, 3), uniform on all faces",
            mixed_mesh,
            mixed,
            &ALL_METHODS,
        ),
        set(
            "e. n-gons",
            "prism(6), uniform on all faces (hexagons: quad sub-faces)",
            prism,
            ngons,
            &ALL_METHODS,
        ),
    ];
    for n in [8, 64, 360] {
        let mesh = pole(n, 2);
        let points = uniform_points(&mesh, 2000, &mut rng);
        let name = format!(
            "pole({n}, 2), {} faces, uniform on all faces",
            mesh.face_count()
        );
        out.push(Set {
            whole: true,
            ..set(&format!("pole valence {n}"), &name, mesh, points, &BFR_ONLY)
        });
    }
    out
}
