//! The overlay: a photo with what identification made of it drawn on top — tag outlines and
//! IDs, module labels, and the chain as lines from each module to its parent. Pure drawing;
//! what to draw comes from a stored answer (`Overlay::from_answer`).

use image::{Rgb, RgbImage};
use imageproc::drawing::{draw_filled_circle_mut, draw_filled_rect_mut, draw_line_segment_mut};
use imageproc::rect::Rect;
use serde::Deserialize;

/// A tag to outline.
#[derive(Debug, Clone)]
pub struct OverlayTag {
    pub id: u32,
    pub corners: [[f64; 2]; 4],
    /// In the inventory and used (green), or rejected (red).
    pub accepted: bool,
}

/// A placed module: its label at the centre of its tags, and its parent.
#[derive(Debug, Clone)]
pub struct OverlayModule {
    pub label: String,
    /// Image position; `None` when none of the module's tags was seen.
    pub anchor: Option<[f64; 2]>,
    /// Index of the parent in `Overlay::modules`.
    pub parent: Option<usize>,
}

#[derive(Debug, Clone, Default)]
pub struct Overlay {
    pub tags: Vec<OverlayTag>,
    pub modules: Vec<OverlayModule>,
    /// Drawn in the top-left corner (the chain and its status).
    pub title: String,
}

/// The parts of a stored identify answer the overlay needs; everything else is ignored.
#[derive(Debug, Deserialize)]
struct StoredAnswer {
    status: String,
    chain: Option<String>,
    #[serde(default)]
    tags: Vec<StoredTag>,
    #[serde(default)]
    rejected: Vec<StoredRejected>,
    #[serde(default)]
    modules: Vec<StoredModule>,
    /// Every photo's tags (answers stored before several photos were taken have none: their
    /// one photo's tags are the top-level ones).
    #[serde(default)]
    photos: Vec<StoredPhoto>,
}

#[derive(Debug, Deserialize)]
struct StoredPhoto {
    #[serde(default)]
    tags: Vec<StoredTag>,
    #[serde(default)]
    rejected: Vec<StoredRejected>,
}

#[derive(Debug, Deserialize)]
struct StoredTag {
    id: u32,
    corners: [[f64; 2]; 4],
    center: [f64; 2],
    serial: String,
}

#[derive(Debug, Deserialize)]
struct StoredRejected {
    id: u32,
    corners: [[f64; 2]; 4],
}

#[derive(Debug, Deserialize)]
struct StoredModule {
    index: usize,
    #[serde(rename = "type")]
    type_code: String,
    serial: Option<String>,
    parent: Option<usize>,
}

impl Overlay {
    /// What to draw on photo `photo` (from 0) for a stored `/v1/identify` answer.
    pub fn from_answer(
        answer: &serde_json::Value,
        photo: usize,
    ) -> Result<Overlay, serde_json::Error> {
        let mut stored = StoredAnswer::deserialize(answer)?;
        if stored.photos.len() > photo {
            let seen = stored.photos.swap_remove(photo);
            stored.tags = seen.tags;
            stored.rejected = seen.rejected;
        }
        let mut tags: Vec<OverlayTag> = stored
            .tags
            .iter()
            .map(|t| OverlayTag {
                id: t.id,
                corners: t.corners,
                accepted: true,
            })
            .collect();
        tags.extend(stored.rejected.iter().map(|t| OverlayTag {
            id: t.id,
            corners: t.corners,
            accepted: false,
        }));
        let position = |index: usize| stored.modules.iter().position(|m| m.index == index);
        let modules = stored
            .modules
            .iter()
            .map(|m| {
                let centres: Vec<[f64; 2]> = stored
                    .tags
                    .iter()
                    .filter(|t| Some(&t.serial) == m.serial.as_ref())
                    .map(|t| t.center)
                    .collect();
                let anchor = (!centres.is_empty()).then(|| {
                    let n = centres.len() as f64;
                    [
                        centres.iter().map(|c| c[0]).sum::<f64>() / n,
                        centres.iter().map(|c| c[1]).sum::<f64>() / n,
                    ]
                });
                OverlayModule {
                    label: match &m.serial {
                        Some(serial) => format!("{} {serial}", m.type_code),
                        None => m.type_code.clone(),
                    },
                    anchor,
                    parent: m.parent.and_then(position),
                }
            })
            .collect();
        let title = match &stored.chain {
            Some(chain) => format!("{chain} ({})", stored.status),
            None => format!("no chain ({})", stored.status),
        };
        Ok(Overlay {
            tags,
            modules,
            title,
        })
    }
}

const ACCEPTED: Rgb<u8> = Rgb([40, 220, 60]);
const REJECTED: Rgb<u8> = Rgb([235, 40, 40]);
const CHAIN: Rgb<u8> = Rgb([255, 190, 0]);
const TEXT: Rgb<u8> = Rgb([255, 255, 255]);
const TEXT_BACKGROUND: Rgb<u8> = Rgb([20, 20, 20]);

/// Line widths and text size grow with the image so the drawing reads on a phone photo and on
/// a small render alike.
fn scale(image: &RgbImage) -> u32 {
    (image.width().max(image.height()) / 640).max(1)
}

/// Draws `overlay` on `image`.
pub fn draw(image: &mut RgbImage, overlay: &Overlay) {
    let s = scale(image);
    for tag in &overlay.tags {
        let colour = if tag.accepted { ACCEPTED } else { REJECTED };
        for k in 0..4 {
            thick_line(image, tag.corners[k], tag.corners[(k + 1) % 4], s, colour);
        }
        let [x, y] = tag.corners[3];
        text(
            image,
            &tag.id.to_string(),
            x,
            y - f64::from(10 * s),
            s,
            colour,
        );
    }
    for module in &overlay.modules {
        let (Some(a), Some(p)) = (
            module.anchor,
            module
                .parent
                .and_then(|p| overlay.modules.get(p))
                .and_then(|p| p.anchor),
        ) else {
            continue;
        };
        thick_line(image, a, p, s + 1, CHAIN);
    }
    for module in &overlay.modules {
        if let Some([x, y]) = module.anchor {
            let r = (4 * s) as i32;
            draw_filled_circle_mut(image, (x as i32, y as i32), r, CHAIN);
            text(image, &module.label, x + f64::from(6 * s), y, s, TEXT);
        }
    }
    text(
        image,
        &overlay.title,
        f64::from(4 * s),
        f64::from(4 * s),
        s,
        TEXT,
    );
}

/// A line `width` pixels wide, as parallel one-pixel lines (imageproc draws only those).
fn thick_line(image: &mut RgbImage, a: [f64; 2], b: [f64; 2], width: u32, colour: Rgb<u8>) {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let length = dx.hypot(dy);
    if !length.is_finite() || length < 1e-6 {
        return;
    }
    let (nx, ny) = (-dy / length, dx / length);
    let half = f64::from(width) / 2.0;
    let steps = (2 * width).max(1);
    for k in 0..=steps {
        let o = -half + f64::from(k) * f64::from(width) / f64::from(steps);
        draw_line_segment_mut(
            image,
            ((a[0] + o * nx) as f32, (a[1] + o * ny) as f32),
            ((b[0] + o * nx) as f32, (b[1] + o * ny) as f32),
            colour,
        );
    }
}

/// Text in the 8×8 bitmap font, scaled by `s`, on a dark box, top-left at (x, y). Written
/// here because imageproc's text drawing needs a TrueType font file, which a server may lack;
/// the glyphs come from the `font8x8` crate.
fn text(image: &mut RgbImage, text: &str, x: f64, y: f64, s: u32, colour: Rgb<u8>) {
    use font8x8::UnicodeFonts;
    let glyph = 8 * s as i32;
    let (x0, y0) = (x.round() as i32, y.round() as i32);
    let count = text.chars().count() as u32;
    if count == 0 {
        return;
    }
    let pad = s as i32;
    draw_filled_rect_mut(
        image,
        Rect::at(x0 - pad, y0 - pad).of_size(count * 8 * s + 2 * s, 8 * s + 2 * s),
        TEXT_BACKGROUND,
    );
    for (k, ch) in text.chars().enumerate() {
        let Some(rows) = font8x8::BASIC_FONTS
            .get(ch)
            .or_else(|| font8x8::BASIC_FONTS.get('?'))
        else {
            continue;
        };
        let gx = x0 + k as i32 * glyph;
        for (row, bits) in rows.iter().enumerate() {
            for col in 0..8 {
                if bits >> col & 1 == 1 {
                    let px = gx + col * s as i32;
                    let py = y0 + row as i32 * s as i32;
                    draw_filled_rect_mut(image, Rect::at(px, py).of_size(s, s), colour);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_outlines_labels_and_chain_and_survives_shapes_off_the_image() {
        let mut image = RgbImage::from_pixel(200, 120, Rgb([128, 128, 128]));
        let overlay = Overlay {
            tags: vec![
                OverlayTag {
                    id: 7,
                    corners: [[20.0, 80.0], [60.0, 80.0], [60.0, 40.0], [20.0, 40.0]],
                    accepted: true,
                },
                OverlayTag {
                    id: 9,
                    corners: [
                        [-50.0, 500.0],
                        [900.0, 500.0],
                        [900.0, -40.0],
                        [f64::NAN, 0.0],
                    ],
                    accepted: false,
                },
            ],
            modules: vec![
                OverlayModule {
                    label: "I S-1".into(),
                    anchor: Some([40.0, 60.0]),
                    parent: None,
                },
                OverlayModule {
                    label: "T S-2".into(),
                    anchor: Some([150.0, 60.0]),
                    parent: Some(0),
                },
            ],
            title: "I-T0 (complete)".into(),
        };
        draw(&mut image, &overlay);
        // The tag's left edge is green, the chain line between the anchors is amber.
        assert_eq!(*image.get_pixel(20, 60), ACCEPTED);
        assert_eq!(*image.get_pixel(100, 60), CHAIN);
        // The title's box is dark.
        assert_eq!(*image.get_pixel(3, 3), TEXT_BACKGROUND);
    }
}
