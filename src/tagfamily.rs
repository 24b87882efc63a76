//! AprilTag families: the code tables of the C library the detector uses, and the bitmap of
//! any tag drawn from them.
//!
//! The codes and bit positions are read from the library's own family structures, so the tags
//! chainsight prints and renders are exactly the ones its detector decodes.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use apriltag_sys as sys;

/// A tag family's layout and codes, copied out of the C library.
#[derive(Debug, Clone)]
pub struct TagFamilyCodes {
    pub name: String,
    pub codes: Vec<u64>,
    /// Cells across the black border's outer edge: the square a detector reports.
    pub width_at_border: u32,
    /// Cells across the whole drawing, quiet border included.
    pub total_width: u32,
    pub reversed_border: bool,
    /// Where data bit `i` (most significant first) sits, in cells from the border's corner.
    pub bit_x: Vec<u32>,
    pub bit_y: Vec<u32>,
}

/// A drawn tag: `total_width`² cells, row-major from the top-left, `true` for white.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TagBitmap {
    pub width: u32,
    pub cells: Vec<bool>,
    /// Where the detected square starts, in cells from the drawing's edge.
    pub border_start: u32,
    pub width_at_border: u32,
}

impl TagBitmap {
    pub fn is_white(&self, x: u32, y: u32) -> bool {
        self.cells[(y * self.width + x) as usize]
    }
}

type Constructor = (
    unsafe extern "C" fn() -> *mut sys::apriltag_family_t,
    unsafe extern "C" fn(*mut sys::apriltag_family_t),
);

fn constructor(name: &str) -> Option<Constructor> {
    Some(match name {
        "tag36h11" => (sys::tag36h11_create, sys::tag36h11_destroy),
        "tag25h9" => (sys::tag25h9_create, sys::tag25h9_destroy),
        "tag16h5" => (sys::tag16h5_create, sys::tag16h5_destroy),
        "tagStandard41h12" => (sys::tagStandard41h12_create, sys::tagStandard41h12_destroy),
        "tagCircle21h7" => (sys::tagCircle21h7_create, sys::tagCircle21h7_destroy),
        _ => return None,
    })
}

impl TagFamilyCodes {
    /// The family called `name`, or `None` if the library has no such family.
    pub fn get(name: &str) -> Option<Arc<TagFamilyCodes>> {
        static CACHE: OnceLock<Mutex<HashMap<String, Arc<TagFamilyCodes>>>> = OnceLock::new();
        let cache = CACHE.get_or_init(Default::default);
        let mut cache = cache.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(found) = cache.get(name) {
            return Some(found.clone());
        }
        let (create, destroy) = constructor(name)?;
        // SAFETY: the constructor returns a valid family whose arrays hold `ncodes` codes and
        // `nbits` bit positions; everything is copied before the family is destroyed.
        let family = unsafe {
            let raw = create();
            if raw.is_null() {
                return None;
            }
            let f = &*raw;
            let codes = std::slice::from_raw_parts(f.codes, f.ncodes as usize).to_vec();
            let bit_x = std::slice::from_raw_parts(f.bit_x, f.nbits as usize).to_vec();
            let bit_y = std::slice::from_raw_parts(f.bit_y, f.nbits as usize).to_vec();
            let family = TagFamilyCodes {
                name: name.to_string(),
                codes,
                width_at_border: f.width_at_border as u32,
                total_width: f.total_width as u32,
                reversed_border: f.reversed_border,
                bit_x,
                bit_y,
            };
            destroy(raw);
            family
        };
        let family = Arc::new(family);
        cache.insert(name.to_string(), family.clone());
        Some(family)
    }

    /// Draws tag `id` the way the library's reference images draw it: a quiet border of the
    /// opposite colour around the detected square, data bits white where set.
    pub fn bitmap(&self, id: u32) -> Option<TagBitmap> {
        let code = *self.codes.get(id as usize)?;
        let total = self.total_width;
        let mut cells = vec![false; (total * total) as usize];
        let ring = self.width_at_border + if self.reversed_border { 0 } else { 2 };
        let ring_start = (total - ring) / 2;
        for i in 0..ring {
            for (x, y) in [
                (ring_start + i, ring_start),
                (ring_start + i, ring_start + ring - 1),
                (ring_start, ring_start + i),
                (ring_start + ring - 1, ring_start + i),
            ] {
                cells[(y * total + x) as usize] = true;
            }
        }
        let border_start = (total - self.width_at_border) / 2;
        let nbits = self.bit_x.len();
        for i in 0..nbits {
            if code & (1u64 << (nbits - 1 - i)) != 0 {
                let (x, y) = (self.bit_x[i] + border_start, self.bit_y[i] + border_start);
                cells[(y * total + x) as usize] = true;
            }
        }
        Some(TagBitmap {
            width: total,
            cells,
            border_start,
            width_at_border: self.width_at_border,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tag36h11_matches_the_official_bitmaps_bit_for_bit() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/tag36h11-official/tag36h11.txt"
        );
        let text =
            std::fs::read_to_string(path).expect("the official tag36h11 bitmaps in tests/data");
        let family = TagFamilyCodes::get("tag36h11").unwrap();
        assert_eq!(family.codes.len(), 587);
        let mut checked = 0;
        for line in text.lines().filter(|l| !l.trim().is_empty()) {
            let mut parts = line.split_whitespace();
            let id: u32 = parts.next().unwrap().parse().unwrap();
            let rows: Vec<&str> = parts.collect();
            assert_eq!(rows.len(), 10);
            let bitmap = family.bitmap(id).unwrap();
            for (y, row) in rows.iter().enumerate() {
                for (x, cell) in row.chars().enumerate() {
                    assert_eq!(
                        bitmap.is_white(x as u32, y as u32),
                        cell == '1',
                        "tag {id} cell ({x}, {y})"
                    );
                }
            }
            checked += 1;
        }
        assert_eq!(checked, 587);
    }

    #[test]
    fn unknown_families_and_ids_are_none() {
        assert!(TagFamilyCodes::get("tag99h1").is_none());
        assert!(
            TagFamilyCodes::get("tag36h11")
                .unwrap()
                .bitmap(587)
                .is_none()
        );
        let small = TagFamilyCodes::get("tag16h5").unwrap().bitmap(0).unwrap();
        assert_eq!(small.width, 8);
    }
}
