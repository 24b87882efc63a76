//! Printable tag labels: an SVG sheet in millimetres with every tag of some modules at its
//! exact physical size, the serial and slot beside each, and crop marks.
//!
//! The SVG's user unit is the millimetre (`width="210mm"` over a 210-unit view box), so a
//! print at 100 % scale gives each tag's black square the slot's `size` exactly.

use std::fmt::Write;

use crate::tagfamily::TagFamilyCodes;

/// One tag to print.
#[derive(Debug, Clone)]
pub struct LabelTag {
    pub slot: String,
    pub family: String,
    pub tag_id: u32,
    /// Edge of the black square, metres.
    pub size: f64,
}

/// A module and the tags stuck on it.
#[derive(Debug, Clone)]
pub struct LabelModule {
    pub serial: String,
    pub type_code: String,
    pub tags: Vec<LabelTag>,
}

#[derive(Debug, thiserror::Error)]
pub enum LabelError {
    #[error("tag family {0} cannot be drawn")]
    UnknownFamily(String),
    #[error("{family} has no tag {id}")]
    UnknownTag { family: String, id: u32 },
}

/// Sheet layout, in millimetres. Paper is A4 wide; the sheet grows as long as it needs.
const PAGE_WIDTH: f64 = 210.0;
const MARGIN: f64 = 10.0;
const GAP: f64 = 8.0;
const CROP_GAP: f64 = 1.0;
const CROP_LENGTH: f64 = 3.0;
const TEXT_SIZE: f64 = 2.6;
const TEXT_BLOCK: f64 = 2.0 * TEXT_SIZE + 3.0;

fn mm(v: f64) -> String {
    let s = format!("{:.4}", v + 0.0);
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn esc(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

struct Placed<'a> {
    module: &'a LabelModule,
    tag: &'a LabelTag,
    family: std::sync::Arc<TagFamilyCodes>,
    /// Width of the whole drawing (quiet border included), mm.
    width: f64,
}

/// The SVG sheet for `modules`, their tags in order.
pub fn sheet(modules: &[LabelModule]) -> Result<String, LabelError> {
    let mut placed = Vec::new();
    for module in modules {
        for tag in &module.tags {
            let family = TagFamilyCodes::get(&tag.family)
                .ok_or_else(|| LabelError::UnknownFamily(tag.family.clone()))?;
            if tag.tag_id as usize >= family.codes.len() {
                return Err(LabelError::UnknownTag {
                    family: tag.family.clone(),
                    id: tag.tag_id,
                });
            }
            let cell = tag.size * 1000.0 / f64::from(family.width_at_border);
            let width = cell * f64::from(family.total_width);
            placed.push(Placed {
                module,
                tag,
                family,
                width,
            });
        }
    }

    // Shelf packing: left to right, a new row when the next label does not fit.
    let mut positions = Vec::with_capacity(placed.len());
    let (mut x, mut y, mut row_height) = (MARGIN, MARGIN, 0.0_f64);
    for p in &placed {
        let footprint = p.width + 2.0 * (CROP_GAP + CROP_LENGTH);
        if x + footprint > PAGE_WIDTH - MARGIN && x > MARGIN {
            x = MARGIN;
            y += row_height + GAP;
            row_height = 0.0;
        }
        positions.push((x + CROP_GAP + CROP_LENGTH, y + CROP_GAP + CROP_LENGTH));
        x += footprint + GAP;
        row_height = row_height.max(footprint + TEXT_BLOCK);
    }
    let height = (y + row_height + MARGIN).max(297.0);

    let mut out = String::new();
    let _ = writeln!(out, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}mm" height="{}mm" viewBox="0 0 {} {}">"#,
        mm(PAGE_WIDTH),
        mm(height),
        mm(PAGE_WIDTH),
        mm(height)
    );
    let _ = writeln!(
        out,
        "  <title>chainsight tag labels: print at 100 % (actual size)</title>"
    );
    let _ = writeln!(
        out,
        r#"  <rect x="0" y="0" width="{}" height="{}" fill="white"/>"#,
        mm(PAGE_WIDTH),
        mm(height)
    );
    for (p, (x, y)) in placed.iter().zip(positions) {
        write_label(&mut out, p, x, y)?;
    }
    out.push_str("</svg>\n");
    Ok(out)
}

fn write_label(out: &mut String, p: &Placed, x: f64, y: f64) -> Result<(), LabelError> {
    let bitmap = p
        .family
        .bitmap(p.tag.tag_id)
        .ok_or_else(|| LabelError::UnknownTag {
            family: p.tag.family.clone(),
            id: p.tag.tag_id,
        })?;
    let cell = p.width / f64::from(bitmap.width);
    let _ = writeln!(
        out,
        r#"  <g class="tag" data-serial="{}" data-slot="{}" data-family="{}" data-id="{}" data-size-mm="{}" transform="translate({} {})">"#,
        esc(&p.module.serial),
        esc(&p.tag.slot),
        esc(&p.tag.family),
        p.tag.tag_id,
        mm(p.tag.size * 1000.0),
        mm(x),
        mm(y)
    );
    let _ = writeln!(
        out,
        r#"    <rect x="0" y="0" width="{w}" height="{w}" fill="white"/>"#,
        w = mm(p.width)
    );
    // Black cells, merged into runs along each row.
    for row in 0..bitmap.width {
        let mut col = 0;
        while col < bitmap.width {
            if bitmap.is_white(col, row) {
                col += 1;
                continue;
            }
            let start = col;
            while col < bitmap.width && !bitmap.is_white(col, row) {
                col += 1;
            }
            let _ = writeln!(
                out,
                r#"    <rect class="black" x="{}" y="{}" width="{}" height="{}" fill="black"/>"#,
                mm(f64::from(start) * cell),
                mm(f64::from(row) * cell),
                mm(f64::from(col - start) * cell),
                mm(cell)
            );
        }
    }
    // Crop marks at the corners of the drawing, outside it.
    let w = p.width;
    let (g, l) = (CROP_GAP, CROP_LENGTH);
    for (cx, cy, dx, dy) in [
        (0.0, 0.0, -1.0, -1.0),
        (w, 0.0, 1.0, -1.0),
        (0.0, w, -1.0, 1.0),
        (w, w, 1.0, 1.0),
    ] {
        for (x1, y1, x2, y2) in [
            (cx + dx * g, cy, cx + dx * (g + l), cy),
            (cx, cy + dy * g, cx, cy + dy * (g + l)),
        ] {
            let _ = writeln!(
                out,
                r#"    <line class="crop" x1="{}" y1="{}" x2="{}" y2="{}" stroke="black" stroke-width="0.1"/>"#,
                mm(x1),
                mm(y1),
                mm(x2),
                mm(y2)
            );
        }
    }
    let text_y = w + g + l + TEXT_SIZE + 0.5;
    let _ = writeln!(
        out,
        r#"    <text x="0" y="{}" font-family="sans-serif" font-size="{}">{} · {}</text>"#,
        mm(text_y),
        mm(TEXT_SIZE),
        esc(&p.module.serial),
        esc(&p.tag.slot)
    );
    let _ = writeln!(
        out,
        r#"    <text x="0" y="{}" font-family="sans-serif" font-size="{}">{} {} · {} mm</text>"#,
        mm(text_y + TEXT_SIZE + 0.8),
        mm(TEXT_SIZE * 0.85),
        esc(&p.tag.family),
        p.tag.tag_id,
        mm(p.tag.size * 1000.0)
    );
    let _ = writeln!(out, "  </g>");
    Ok(())
}
