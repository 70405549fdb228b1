//! `limitsurf view`: the viewer page is written, self-contained, with every method; bad
//! requests exit 2 and leave an existing page as it was. The browser tests
//! (`web/tests/viewer.test.mjs`) open the page.

mod common;
use common::*;
use std::path::Path;

fn shape(name: &str, path: &Path) {
    let o = limitsurf(&["shape", name, "-o", s(path)]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// The JSON inside the page's data element.
fn page_data(html: &str) -> serde_json::Value {
    let open = "<script type=\"application/json\" id=\"limitsurf-data\">";
    let start = html.find(open).expect("a data element") + open.len();
    let end = start + html[start..].find("</script>").expect("its end");
    serde_json::from_str(&html[start..end]).expect("JSON data")
}

/// The names of the methods the page shows, in its order.
fn method_names(data: &serde_json::Value) -> Vec<String> {
    let methods = data["methods"].as_array().expect("methods");
    methods
        .iter()
        .map(|m| m["name"].to_string().replace('"', ""))
        .collect()
}

#[test]
fn view_writes_one_self_contained_page_with_every_method() {
    let dir = scratch("view");
    let mesh = dir.join("fan.obj");
    shape("fan-8", &mesh);
    let page = dir.join("fan.html");
    let o = limitsurf(&["view", s(&mesh), "-n", "2", "-o", s(&page)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("wrote") && err.contains("KiB"), "{err}");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    // Nothing is fetched: no URLs, no external scripts, styles or images.
    for banned in ["http://", "https://", " src=", "<link", "import(", "fetch("] {
        assert!(!html.contains(banned), "the page contains {banned:?}");
    }
    let data = page_data(&html);
    let names = method_names(&data);
    assert_eq!(
        names,
        [
            "uniform",
            "limit",
            "adaptive",
            "bezier-spokes",
            "exact",
            "bezier-triangles"
        ]
    );
    assert_eq!(data["scheme"], "catmull-clark");
    assert_eq!(data["levels"], 2);
    assert_eq!(data["evs"][0]["valence"], 8);
    // The triangle counts are compare's.
    let o = limitsurf(&["compare", s(&mesh), "-n", "2", "--json"]);
    let compare: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for (shown, measured) in data["methods"]
        .as_array()
        .unwrap()
        .iter()
        .zip(compare["methods"].as_array().unwrap())
    {
        assert_eq!(shown["triangle_count"], measured["triangles"]);
        assert_eq!(
            shown["max_deviation_deg"],
            measured["max_normal_deviation_deg"]
        );
    }
}

#[test]
fn view_shows_the_chosen_methods_and_lists_refusals() {
    let dir = scratch("view-methods");
    let mesh = dir.join("cube.obj");
    shape("cube", &mesh);
    let page = dir.join("cube.html");
    let o = limitsurf(&[
        "view",
        s(&mesh),
        "--methods",
        "exact,uniform,adaptive,exact",
        "-n",
        "1",
        "-o",
        s(&page),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let data = page_data(&std::fs::read_to_string(&page).unwrap());
    let names = method_names(&data);
    assert_eq!(names, ["exact", "uniform"]);
    // At level 1 every face of the cube touches an EV, and `adaptive` refuses (as in
    // `compare`): the page lists it with its reason.
    assert_eq!(data["refused"][0]["name"], "adaptive");
    assert!(data["refused"][0]["reason"]
        .to_string()
        .contains("regular edge"));
    assert_eq!(data["evs"].as_array().unwrap().len(), 8);
}

#[test]
fn bad_view_requests_exit_2_and_keep_the_old_page() {
    let dir = scratch("view-bad");
    let mesh = dir.join("cube.obj");
    shape("cube", &mesh);
    let torus = dir.join("torus.obj");
    shape("torus-12x8", &torus);
    let page = dir.join("old.html");
    std::fs::write(&page, "the old page").unwrap();
    let bad_mesh = dir.join("bad.obj");
    std::fs::write(&bad_mesh, "v 0 0 0\nv 1 0 0\nf 1 2 9\n").unwrap();
    let missing = dir.join("missing.obj");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec![s(&missing)], "missing.obj"),
        (vec![s(&bad_mesh)], "bad.obj"),
        (vec![s(&mesh), "--scheme", "nonsense"], "nonsense"),
        (vec![s(&mesh), "--methods", "uniform,sideways"], "sideways"),
        (vec![s(&mesh), "--boundary", "sometimes"], "sometimes"),
        (
            vec![s(&torus), "-n", "6"],
            "budget of 64 MiB; --levels 5 would fit",
        ),
    ];
    for (args, part) in cases {
        let mut all = vec!["view"];
        all.extend(args);
        all.extend(["-o", s(&page)]);
        assert_bad_input(&limitsurf(&all), &[part]);
        assert_eq!(
            std::fs::read_to_string(&page).unwrap(),
            "the old page",
            "{all:?}"
        );
    }
    let png = dir.join("view.png");
    assert_bad_input(&limitsurf(&["view", s(&mesh), "-o", s(&png)]), &[".html"]);
    assert!(!png.exists());
    // Nothing else was left in the directory (no temporary files).
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["bad.obj", "cube.obj", "old.html", "torus.obj"]);
}
