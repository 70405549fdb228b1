//! Golden images: small scenes rendered and compared byte for byte with the PNGs in
//! `tests/golden/`. A missing or different file fails the test; run with
//! `LIMITSURF_UPDATE_GOLDEN=1` to (re)write them, then look at them before committing.
//! Also: the edge overlay draws the polygons' edges and not the diagonals that split
//! them, hidden edges stay hidden, and bad scenes are errors.

use limitsurf_render::{render, ColorScale, RenderOptions, Scene, Shading, Values, View};
use std::path::PathBuf;

mod common;
use common::saddle;

fn golden(name: &str, png: &[u8]) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name);
    if std::env::var_os("LIMITSURF_UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, png).unwrap();
        return;
    }
    let expected = std::fs::read(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; run with LIMITSURF_UPDATE_GOLDEN=1 to create it",
            path.display()
        )
    });
    assert!(
        expected == png,
        "{} differs from the rendering ({} vs {} bytes); rerun with LIMITSURF_UPDATE_GOLDEN=1 if the change is intended",
        path.display(),
        expected.len(),
        png.len()
    );
}

/// A unit cube of 6 quads (outward, counter-clockwise).
fn cube() -> Scene {
    let p: Vec<[f64; 3]> = (0..8)
        .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
        .collect();
    let faces: [[u32; 4]; 6] = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    Scene::from_polygons(p, &[4; 6], faces.as_flattened())
}

fn small() -> RenderOptions {
    RenderOptions::default()
        .with_size(160, 120)
        .with_supersample(2)
}

#[test]
fn cube_flat_with_edges() {
    let image = render(
        &cube(),
        &small().with_shading(Shading::Flat).with_edges(true),
    )
    .unwrap();
    golden("cube-flat-edges.png", &image.to_png().unwrap());
}

#[test]
fn saddle_smooth_from_the_top() {
    let image = render(&saddle(8), &small().with_view(View::Top)).unwrap();
    golden("saddle-smooth-top.png", &image.to_png().unwrap());
}

#[test]
fn saddle_coloured_by_height_with_a_colour_bar() {
    let mut scene = saddle(8);
    scene.values = Values::PerVertex(scene.positions.iter().map(|p| p[2]).collect());
    let scale = ColorScale {
        label: "z".into(),
        min: -0.5,
        max: 0.5,
    };
    let image = render(&scene, &small().with_size(320, 160).with_scale(scale)).unwrap();
    golden("saddle-colour-bar.png", &image.to_png().unwrap());
}

/// A close-up whose near plane cuts the scene: clipped, not wrapped around.
#[test]
fn close_up_clips_at_the_near_plane() {
    let view = View::CloseUp {
        target: [0.0, 0.0, 0.0],
        direction: [0.0, 0.0, 1.0],
        radius: 0.2,
    };
    let image = render(&saddle(16), &small().with_view(view).with_edges(true)).unwrap();
    golden("saddle-close-up.png", &image.to_png().unwrap());
}

#[test]
fn same_scene_same_bytes() {
    let options = RenderOptions::default().with_edges(true);
    let a = render(&saddle(12), &options).unwrap().to_png().unwrap();
    let b = render(&saddle(12), &options).unwrap().to_png().unwrap();
    assert_eq!(a, b);
}

/// One quad from the top: the pixel on its diagonal is surface, the pixels on its
/// edges are edge colour; with the diagonal listed as an edge too, it is edge colour.
#[test]
fn edges_are_the_polygons_not_the_diagonals() {
    let quad = Scene::from_polygons(
        vec![
            [-1.0, -1.0, 0.0],
            [1.0, -1.0, 0.0],
            [1.0, 1.0, 0.0],
            [-1.0, 1.0, 0.0],
        ],
        &[4],
        &[0, 1, 2, 3],
    );
    assert_eq!(quad.triangles.len(), 2);
    assert_eq!(quad.edges.len(), 4);
    let options = RenderOptions::default()
        .with_size(200, 200)
        .with_view(View::Top)
        .with_shading(Shading::Flat)
        .with_edges(true);
    let image = render(&quad, &options).unwrap();
    // Edge pixels are clearly darker than the flat-shaded surface (one colour).
    let surface: u32 = image.pixel(100, 60).iter().map(|&c| c as u32).sum();
    let dark = |p: [u8; 3]| p.iter().map(|&c| c as u32).sum::<u32>() * 10 < surface * 9;
    // The quad fills the middle; find its left edge along the middle row.
    let row = 100;
    let left = (0..200)
        .find(|&x| image.pixel(x, row) != [255, 255, 255])
        .unwrap();
    assert!(dark(image.pixel(left, row)) || dark(image.pixel(left + 1, row)));
    // On the diagonal (the image centre's neighbourhood, off the middle row and column).
    let on_diagonal = image.pixel(130, 70);
    assert!(!dark(on_diagonal), "{on_diagonal:?}");
    let mut with_diagonal = quad.clone();
    with_diagonal.edges.push([0, 2]);
    let image = render(&with_diagonal, &options).unwrap();
    let mut hit = false;
    for (x, y) in [(70, 130), (130, 70), (100, 100), (101, 99)] {
        hit |= dark(image.pixel(x, y));
    }
    assert!(hit, "the diagonal, when asked for, is drawn");
}

/// An edge behind the surface is hidden: a small square under a big one.
#[test]
fn hidden_edges_stay_hidden() {
    let mut p = vec![
        [-1.0, -1.0, 0.0],
        [1.0, -1.0, 0.0],
        [1.0, 1.0, 0.0],
        [-1.0, 1.0, 0.0],
    ];
    p.extend([
        [-0.5, -0.5, -0.5],
        [0.5, -0.5, -0.5],
        [0.5, 0.5, -0.5],
        [-0.5, 0.5, -0.5],
    ]);
    let mut scene = Scene::from_polygons(p, &[4, 4], &[0, 1, 2, 3, 4, 5, 6, 7]);
    scene.edges.retain(|e| e[0] >= 4);
    let options = RenderOptions::default()
        .with_size(200, 200)
        .with_view(View::Top)
        .with_edges(true);
    let image = render(&scene, &options).unwrap();
    let plain = render(&scene, &options.clone().with_edges(false)).unwrap();
    assert!(image == plain, "an edge under the big square shows through");
    // Lifted above the big square, the same edges show.
    for p in scene.positions.iter_mut().skip(4) {
        p[2] = 0.5;
    }
    let lifted = render(&scene, &options).unwrap();
    assert!(lifted != render(&scene, &options.with_edges(false)).unwrap());
}

#[test]
fn bad_scenes_and_options_are_errors() {
    let mut scene = cube();
    scene.positions[3][1] = f64::NAN;
    let e = render(&scene, &small()).unwrap_err();
    assert!(e.to_string().contains("vertex 3"), "{e}");
    let mut scene = cube();
    scene.triangles.push([0, 1, 99]);
    let e = render(&scene, &small()).unwrap_err();
    assert!(e.to_string().contains("triangle 12"), "{e}");
    let e = render(&Scene::default(), &small()).unwrap_err();
    assert!(e.to_string().contains("no triangles"), "{e}");
    let e = render(&cube(), &small().with_size(4, 4)).unwrap_err();
    assert!(e.to_string().contains("size"), "{e}");
    let e = render(&cube(), &small().with_supersample(0)).unwrap_err();
    assert!(e.to_string().contains("supersample"), "{e}");
    let mut scene = cube();
    scene.values = Values::PerVertex(vec![1.0; 3]);
    assert!(render(&scene, &small()).is_err());
}

/// The same cube at 1e-100 … 1e200 (and moved far from the origin) draws the unit
/// cube's picture: the renderer works in a normalised frame. Scaling by a power of ten
/// rounds the corners, so a few edge pixels may differ; the picture may not be empty or
/// different.
#[test]
fn every_scale_draws_the_same_picture() {
    let options = small().with_shading(Shading::Flat).with_edges(true);
    let unit = render(&cube(), &options).unwrap();
    let background = unit.rgb[..3].to_vec();
    let covered = |rgb: &[u8]| {
        rgb.chunks(3)
            .filter(|p| *p != background.as_slice())
            .count()
    };
    assert!(covered(&unit.rgb) > 1000);
    for (scale, shift) in [
        (1e-100, 0.0),
        (1e-20, 3e-20),
        (1e100, 0.0),
        (1e200, -5e200),
        (3.0, 1e6),
    ] {
        let mut scene = cube();
        for p in &mut scene.positions {
            *p = p.map(|x| x * scale + shift);
        }
        let image = render(&scene, &options).unwrap();
        let differing = image
            .rgb
            .chunks(3)
            .zip(unit.rgb.chunks(3))
            .filter(|(a, b)| a.iter().zip(*b).any(|(x, y)| x.abs_diff(*y) > 8))
            .count();
        assert!(
            differing * 200 < unit.rgb.len() / 3,
            "scale {scale}, shift {shift}: {differing} pixels differ"
        );
    }
}
