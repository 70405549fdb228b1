use super::*;
use limitsurf::eval::EvalOptions;
use limitsurf::metrics::measure;
use limitsurf::scheme::CatmullClark;
use limitsurf::tessellate::{tessellate, TessellateOptions};

/// The page of `mesh` under Catmull-Clark at level `levels`, with `methods`.
fn page_of(mesh: &PolyMesh, methods: &[Method], levels: u32) -> Result<String> {
    let topology = Topology::new(mesh)?;
    let scheme = CatmullClark;
    let surface = Evaluator::new(mesh, &scheme, &EvalOptions::default())?;
    let options = TessellateOptions::default().with_levels(levels);
    let made: Vec<(TriMesh, Fidelity)> = methods
        .iter()
        .map(|&m| {
            let t = tessellate(mesh, &scheme, m, &options)?;
            let f = measure(&t, &surface, m.name(), 0.0, false)?;
            Ok((t, f))
        })
        .collect::<Result<_>>()?;
    page(&PageInput {
        title: "cube </script> {{DATA}}",
        cage: mesh,
        topology: &topology,
        scheme: &scheme,
        surface: &surface,
        levels,
        shown: made
            .iter()
            .map(|(mesh, fidelity)| Shown { mesh, fidelity })
            .collect(),
        refused: vec![(Method::Adaptive, "a reason".into())],
    })
}

/// The JSON inside the page's data element.
fn data_of(page: &str) -> Value {
    let start = page.find("id=\"limitsurf-data\">").unwrap() + "id=\"limitsurf-data\">".len();
    let end = start + page[start..].find("</script>").unwrap();
    serde_json::from_str(&page[start..end]).unwrap()
}

#[test]
fn the_page_embeds_every_method_its_evs_and_the_cage() {
    let cube = limitsurf::shapes::shape("cube").unwrap();
    let html = page_of(&cube, &[Method::Uniform, Method::Exact], 1).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    for key in ["{{TITLE}}", "{{STYLE}}", "{{SCRIPT}}"] {
        assert!(!html.contains(key), "{key} was left");
    }
    assert!(!html.contains("http://") && !html.contains("https://"));
    // The title is escaped in the HTML, copied as it is (the title, the heading, the
    // data), and cannot close the data's script element.
    assert!(html.contains("<title>cube &lt;/script&gt; {{DATA}} · limitsurf</title>"));
    assert_eq!(html.matches("{{DATA}}").count(), 3);
    let data = data_of(&html);
    assert_eq!(data["title"], "cube </script> {{DATA}}");
    assert_eq!(data["methods"][0]["name"], "uniform");
    assert_eq!(data["methods"][1]["name"], "exact");
    assert_eq!(data["methods"].as_array().unwrap().len(), 2);
    assert_eq!(data["refused"][0]["name"], "adaptive");
    // The cube's 8 corners are its EVs (valence 3).
    assert_eq!(data["evs"].as_array().unwrap().len(), 8);
    let m = &data["methods"][0];
    let triangles = m["triangle_count"].as_u64().unwrap() as usize;
    let decoded = |key: &str| m[key].as_str().unwrap().len() / 4 * 3 / 4;
    assert_eq!(decoded("triangles"), 3 * triangles);
    assert_eq!(decoded("deviation"), triangles);
    assert_eq!(
        decoded("positions"),
        3 * m["vertex_count"].as_u64().unwrap() as usize
    );
    // The cube's 12 edges.
    assert_eq!(
        data["cage"]["edges"].as_str().unwrap().len() / 4 * 3 / 4,
        24
    );
}

#[test]
fn the_estimate_bounds_the_embedded_bytes() {
    let cube = limitsurf::shapes::shape("cube").unwrap();
    let all = Method::ALL
        .iter()
        .copied()
        .filter(|&m| m != Method::Adaptive);
    let methods: Vec<Method> = all.collect();
    let html = page_of(&cube, &methods, 3).unwrap();
    let data = data_of(&html);
    let triangles: u64 = data["methods"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["triangle_count"].as_u64().unwrap())
        .sum();
    let embedded = data.to_string().len() as f64;
    let estimate = estimated_bytes(1, triangles as f64);
    assert!(
        embedded < estimate,
        "{embedded} bytes, estimated {estimate}"
    );
}

#[test]
fn fill_replaces_only_the_templates_placeholders() {
    let out = fill("a {{X}} b {{Y}}", &[("X", "{{Y}}"), ("Y", "y")]).unwrap();
    assert_eq!(out, "a {{Y}} b y");
    assert!(fill("{{Z}}", &[]).is_err());
    assert!(fill("{{X", &[("X", "")]).is_err());
}

#[test]
fn the_shipped_files_cannot_break_out_of_their_elements() {
    assert!(!SCRIPT.contains("</script"));
    assert!(!STYLE.contains("</style"));
    for key in ["{{TITLE}}", "{{STYLE}}", "{{DATA}}", "{{SCRIPT}}"] {
        assert!(TEMPLATE.contains(key), "{key}");
    }
}
