//! Printable labels: the tag's black square is the slot's size, to 0.01 mm.

use serde_json::Value;

use crate::helpers::spawn_app;

/// The bounding box (mm) of the black cells of each tag group, with the group's data.
fn black_squares(svg: &str) -> Vec<(String, String, u32, f64, f64)> {
    let doc = roxmltree::Document::parse(svg).expect("the SVG is XML");
    let root = doc.root_element();
    assert_eq!(
        root.attribute("width").unwrap().strip_suffix("mm").unwrap(),
        root.attribute("viewBox")
            .unwrap()
            .split(' ')
            .nth(2)
            .unwrap(),
        "one user unit is one millimetre"
    );
    let mut out = Vec::new();
    for group in root
        .children()
        .filter(|n| n.attribute("class") == Some("tag"))
    {
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for rect in group
            .children()
            .filter(|n| n.attribute("class") == Some("black"))
        {
            let v = |a: &str| rect.attribute(a).unwrap().parse::<f64>().unwrap();
            x0 = x0.min(v("x"));
            y0 = y0.min(v("y"));
            x1 = x1.max(v("x") + v("width"));
            y1 = y1.max(v("y") + v("height"));
        }
        let crops = group
            .children()
            .filter(|n| n.attribute("class") == Some("crop"))
            .count();
        assert_eq!(crops, 8, "two crop lines at each corner");
        let text: String = group
            .descendants()
            .filter(|n| n.is_text())
            .map(|n| n.text().unwrap())
            .collect();
        out.push((
            group.attribute("data-serial").unwrap().to_string(),
            text,
            group.attribute("data-id").unwrap().parse().unwrap(),
            x1 - x0,
            y1 - y0,
        ));
    }
    out
}

#[tokio::test]
async fn a_modules_labels_have_each_tag_at_its_slot_size() {
    let app = spawn_app().await;
    let module = app.get("/v1/modules/I-002").await.body;
    let module_type = app.get("/v1/module-types/I").await.body;
    let reply = app.get("/v1/modules/I-002/labels.svg").await;
    assert_eq!(reply.status, 200);
    assert_eq!(reply.header("content-type"), Some("image/svg+xml"));
    let squares = black_squares(reply.body.as_str().unwrap());
    assert_eq!(squares.len(), 8);
    for tag in module["tags"].as_array().unwrap() {
        let slot = module_type["tag_slots"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["slot"] == tag["slot"] || s["name"] == tag["slot"])
            .unwrap();
        let size_mm = slot["size"].as_f64().unwrap() * 1000.0;
        let id = tag["tag_id"].as_u64().unwrap() as u32;
        let (_, text, _, w, h) = squares
            .iter()
            .find(|s| s.2 == id)
            .expect("every tag is on the sheet");
        assert!(
            (w - size_mm).abs() < 0.01 && (h - size_mm).abs() < 0.01,
            "tag {id}: {w} × {h} mm, slot {size_mm} mm"
        );
        assert!(
            text.contains("I-002") && text.contains(tag["slot"].as_str().unwrap()),
            "{text}"
        );
    }
}

#[tokio::test]
async fn a_sheet_holds_several_modules_and_unknown_serials_are_404() {
    let app = spawn_app().await;
    let reply = app.get("/v1/labels.svg?serials=T-001,g-002,L-003").await;
    assert_eq!(reply.status, 200);
    let squares = black_squares(reply.body.as_str().unwrap());
    let serials: Vec<&str> = squares.iter().map(|s| s.0.as_str()).collect();
    assert_eq!(serials.iter().filter(|s| **s == "g-002").count(), 4);
    assert_eq!(squares.len(), 12);
    let g = app.get("/v1/module-types/g").await.body;
    let sizes: Vec<f64> = g["tag_slots"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["size"].as_f64().unwrap() * 1000.0)
        .collect();
    for (serial, _, _, w, _) in &squares {
        if serial == "g-002" {
            assert!(
                sizes.iter().any(|s| (s - w).abs() < 0.01),
                "{w} mm is one of g's slot sizes"
            );
        }
    }

    let missing = app.get("/v1/labels.svg?serials=T-001,nope").await;
    assert_eq!(missing.status, 404);
    assert_eq!(app.get("/v1/modules/nope/labels.svg").await.status, 404);
    let empty = app.get("/v1/labels.svg?serials=,").await;
    assert_eq!(empty.status, 400);
    let _: Value = missing.body;
}
