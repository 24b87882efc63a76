//! Intake: from request bytes to an upright 8-bit gray image, checking format and size before
//! decoding, applying the EXIF orientation (and turning the camera with the image).

use std::io::Cursor;

use image::GrayImage;
use serde::Serialize;

use crate::camera::Camera;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    Jpeg,
    Png,
}

impl Format {
    pub fn content_type(self) -> &'static str {
        match self {
            Format::Jpeg => "image/jpeg",
            Format::Png => "image/png",
        }
    }
}

#[derive(Debug, Clone, Copy)]
pub struct Limits {
    pub max_bytes: usize,
    pub max_pixels: u64,
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum IntakeError {
    #[error("the body is empty")]
    Empty,
    #[error("the image is {size} bytes, over the limit of {limit}")]
    TooManyBytes { size: usize, limit: usize },
    #[error("not a JPEG or PNG image")]
    UnsupportedFormat,
    #[error("the image is {width} × {height} = {pixels} pixels, over the limit of {limit}")]
    TooManyPixels {
        width: u64,
        height: u64,
        pixels: u64,
        limit: u64,
    },
    #[error("the image cannot be decoded: {0}")]
    Corrupt(String),
}

/// EXIF orientation as a transform from the stored image to the upright one: transpose first
/// (when `swap`), then mirror x and/or y in the upright image.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Orientation {
    /// The EXIF value, 1 to 8.
    pub exif: u16,
    #[serde(skip)]
    swap: bool,
    #[serde(skip)]
    flip_x: bool,
    #[serde(skip)]
    flip_y: bool,
}

impl Orientation {
    pub fn from_exif(value: u16) -> Orientation {
        let (swap, flip_x, flip_y) = match value {
            2 => (false, true, false),
            3 => (false, true, true),
            4 => (false, false, true),
            5 => (true, false, false),
            6 => (true, true, false),
            7 => (true, true, true),
            8 => (true, false, true),
            _ => (false, false, false),
        };
        Orientation {
            exif: if (1..=8).contains(&value) { value } else { 1 },
            swap,
            flip_x,
            flip_y,
        }
    }

    pub fn upright_size(&self, width: u32, height: u32) -> (u32, u32) {
        if self.swap {
            (height, width)
        } else {
            (width, height)
        }
    }

    /// The stored pixel shown at upright pixel (i, j).
    fn source(&self, i: u32, j: u32, up_w: u32, up_h: u32) -> (u32, u32) {
        let i = if self.flip_x { up_w - 1 - i } else { i };
        let j = if self.flip_y { up_h - 1 - j } else { j };
        if self.swap { (j, i) } else { (i, j) }
    }

    /// Turns a stored image upright.
    pub fn apply<P: image::Pixel>(
        &self,
        stored: &image::ImageBuffer<P, Vec<P::Subpixel>>,
    ) -> image::ImageBuffer<P, Vec<P::Subpixel>> {
        if self.exif == 1 {
            return stored.clone();
        }
        let (w, h) = self.upright_size(stored.width(), stored.height());
        image::ImageBuffer::from_fn(w, h, |i, j| {
            let (x, y) = self.source(i, j, w, h);
            *stored.get_pixel(x, y)
        })
    }

    /// The camera of the upright image, given the camera of the stored one: focal lengths and
    /// principal point move with the axes, tangential distortion turns with them.
    pub fn camera(&self, stored: &Camera) -> Camera {
        let mut c = *stored;
        if self.swap {
            c = Camera {
                width: c.height,
                height: c.width,
                fx: c.fy,
                fy: c.fx,
                cx: c.cy,
                cy: c.cx,
                distortion: [
                    c.distortion[0],
                    c.distortion[1],
                    c.distortion[3],
                    c.distortion[2],
                    c.distortion[4],
                ],
            };
        }
        if self.flip_x {
            c.cx = f64::from(c.width) - c.cx;
            c.distortion[3] = -c.distortion[3];
        }
        if self.flip_y {
            c.cy = f64::from(c.height) - c.cy;
            c.distortion[2] = -c.distortion[2];
        }
        c
    }
}

/// What EXIF says that matters here.
#[derive(Debug, Clone, Default)]
pub struct ExifInfo {
    pub orientation: Option<u16>,
    /// Focal length in 35 mm film terms, mm.
    pub focal_35mm: Option<f64>,
}

fn read_exif(bytes: &[u8]) -> ExifInfo {
    let Ok(exif) = exif::Reader::new().read_from_container(&mut Cursor::new(bytes)) else {
        return ExifInfo::default();
    };
    let orientation = exif
        .get_field(exif::Tag::Orientation, exif::In::PRIMARY)
        .and_then(|f| f.value.get_uint(0))
        .and_then(|v| u16::try_from(v).ok());
    let focal_35mm = exif
        .get_field(exif::Tag::FocalLengthIn35mmFilm, exif::In::PRIMARY)
        .and_then(|f| f.value.get_uint(0))
        .filter(|v| *v > 0)
        .map(f64::from);
    ExifInfo {
        orientation,
        focal_35mm,
    }
}

/// A decoded, upright image.
pub struct Intake {
    pub format: Format,
    /// Upright.
    pub gray: GrayImage,
    /// The stored image's size, before orientation.
    pub stored_size: (u32, u32),
    pub orientation: Orientation,
    pub exif: ExifInfo,
}

pub fn sniff(bytes: &[u8]) -> Option<Format> {
    if bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
        Some(Format::Jpeg)
    } else if bytes.starts_with(&[0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A]) {
        Some(Format::Png)
    } else {
        None
    }
}

/// Whether a JPEG's compressed data is complete: an end-of-image marker (FF D9) follows the
/// first start-of-scan. The segments before the scan are stepped over by their lengths (an
/// EXIF thumbnail there ends in FF D9 of its own), and anything after the end marker is
/// allowed (phones append the video of a "motion photo"). FF D9 cannot occur inside
/// entropy-coded data (an FF there is followed by 00 or a restart marker), so a file cut
/// short lacks it. Written by hand: the decoder fills a cut-off scan with grey instead of
/// failing, and no crate answers this question alone.
fn has_complete_scan(bytes: &[u8]) -> bool {
    let mut pos = 2;
    loop {
        // Markers may be preceded by fill bytes (FF).
        while bytes.get(pos) == Some(&0xFF) && bytes.get(pos + 1) == Some(&0xFF) {
            pos += 1;
        }
        let (Some(0xFF), Some(&marker)) = (bytes.get(pos), bytes.get(pos + 1)) else {
            return false;
        };
        match marker {
            0xDA => break,
            0x01 | 0xD0..=0xD8 => pos += 2,
            _ => {
                let Some(length) = bytes.get(pos + 2..pos + 4) else {
                    return false;
                };
                pos += 2 + usize::from(u16::from_be_bytes([length[0], length[1]]));
            }
        }
    }
    bytes[pos..].windows(2).any(|w| w == [0xFF, 0xD9])
}

/// The largest side a JPEG can state (its header holds 16-bit sizes); the pixel limit is what
/// bounds the decode.
const JPEG_MAX_SIDE: usize = u16::MAX as usize;

/// The image's size from its header alone.
fn header_size(bytes: &[u8], format: Format) -> Result<(u32, u32), IntakeError> {
    match format {
        Format::Jpeg => {
            let options = zune_core::options::DecoderOptions::default()
                .set_max_width(JPEG_MAX_SIDE)
                .set_max_height(JPEG_MAX_SIDE);
            let mut decoder = zune_jpeg::JpegDecoder::new_with_options(
                zune_core::bytestream::ZCursor::new(bytes),
                options,
            );
            decoder
                .decode_headers()
                .map_err(|e| IntakeError::Corrupt(format!("{e:?}")))?;
            let info = decoder
                .info()
                .ok_or_else(|| IntakeError::Corrupt("no frame header".into()))?;
            Ok((u32::from(info.width), u32::from(info.height)))
        }
        Format::Png => {
            // IHDR is the first chunk: width and height are big-endian at bytes 16..24.
            if bytes.len() < 24 || &bytes[12..16] != b"IHDR" {
                return Err(IntakeError::Corrupt("a PNG without its IHDR header".into()));
            }
            let w = u32::from_be_bytes([bytes[16], bytes[17], bytes[18], bytes[19]]);
            let h = u32::from_be_bytes([bytes[20], bytes[21], bytes[22], bytes[23]]);
            Ok((w, h))
        }
    }
}

fn decode_gray(bytes: &[u8], format: Format, size: (u32, u32)) -> Result<GrayImage, IntakeError> {
    match format {
        Format::Jpeg => {
            use zune_core::colorspace::ColorSpace;
            let open = |out: ColorSpace| {
                let options = zune_core::options::DecoderOptions::default()
                    .jpeg_set_out_colorspace(out)
                    .set_max_width(size.0 as usize + 1)
                    .set_max_height(size.1 as usize + 1);
                zune_jpeg::JpegDecoder::new_with_options(
                    zune_core::bytestream::ZCursor::new(bytes),
                    options,
                )
            };
            let corrupt =
                |e: zune_jpeg::errors::DecodeErrors| IntakeError::Corrupt(format!("{e:?}"));
            let mut decoder = open(ColorSpace::Luma);
            decoder.decode_headers().map_err(corrupt)?;
            // The decoder maps CMYK and YCCK (print workflows) to RGB but not to gray.
            let four_channels = matches!(
                decoder.input_colorspace(),
                Some(ColorSpace::CMYK | ColorSpace::YCCK)
            );
            if four_channels {
                decoder = open(ColorSpace::RGB);
            }
            let pixels = decoder.decode().map_err(corrupt)?;
            let info = decoder
                .info()
                .ok_or_else(|| IntakeError::Corrupt("no frame header".into()))?;
            let (w, h) = (u32::from(info.width), u32::from(info.height));
            let gray = if four_channels {
                image::RgbImage::from_raw(w, h, pixels)
                    .map(|rgb| image::DynamicImage::ImageRgb8(rgb).into_luma8())
            } else {
                GrayImage::from_raw(w, h, pixels)
            };
            gray.ok_or_else(|| {
                IntakeError::Corrupt("the decoded size does not match the header".into())
            })
        }
        Format::Png => decode_png(bytes),
    }
}

/// A PNG to 8-bit gray, row by row: whatever its bit depth and channels, the memory is the
/// gray image (one byte a pixel) and one row, not the full-depth colour image (a 16-bit RGBA
/// one is eight bytes a pixel); interlaced rows are spread into place pass by pass. The gray
/// values are the `image` crate's (`Pixel::to_luma`).
fn decode_png(bytes: &[u8]) -> Result<GrayImage, IntakeError> {
    use image::Pixel;
    let corrupt = |e: png::DecodingError| IntakeError::Corrupt(e.to_string());
    let mut decoder = png::Decoder::new(Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::normalize_to_color8());
    let mut reader = decoder.read_info().map_err(corrupt)?;
    let (width, height) = (reader.info().width, reader.info().height);
    let channels = reader.output_color_type().0.samples();
    let luma = |p: &[u8]| -> u8 {
        match p {
            [l] | [l, _] => *l,
            [r, g, b] | [r, g, b, _] => image::Rgb([*r, *g, *b]).to_luma()[0],
            _ => 0,
        }
    };
    let mut gray = vec![0u8; width as usize * height as usize];
    let mut row_gray = Vec::with_capacity(width as usize);
    let mut rows = 0;
    while let Some(row) = reader.next_interlaced_row().map_err(corrupt)? {
        row_gray.clear();
        row_gray.extend(row.data().chunks_exact(channels).map(luma));
        match row.interlace() {
            // Not interlaced: rows come top to bottom.
            png::InterlaceInfo::Null(_) => {
                let start = rows * width as usize;
                let Some(line) = gray.get_mut(start..start + row_gray.len()) else {
                    return Err(IntakeError::Corrupt(
                        "the PNG has more rows than its size".into(),
                    ));
                };
                line.copy_from_slice(&row_gray);
            }
            png::InterlaceInfo::Adam7(info) => {
                png::expand_interlaced_row(&mut gray, width as usize, &row_gray, info, 8);
            }
        }
        rows += 1;
    }
    if rows == 0 || (!reader.info().interlaced && rows != height as usize) {
        return Err(IntakeError::Corrupt(
            "the PNG ended before its last row".into(),
        ));
    }
    GrayImage::from_raw(width, height, gray)
        .ok_or_else(|| IntakeError::Corrupt("the PNG's rows do not match its size".into()))
}

/// The checks that need no decoding: not empty, within the byte limit, JPEG or PNG, a header
/// with a size within the pixel limit, a JPEG's scan complete. Cheap (the header and one pass
/// over the bytes), so a request can be refused before anything of it is stored.
pub fn check(bytes: &[u8], limits: Limits) -> Result<(Format, (u32, u32)), IntakeError> {
    if bytes.is_empty() {
        return Err(IntakeError::Empty);
    }
    if bytes.len() > limits.max_bytes {
        return Err(IntakeError::TooManyBytes {
            size: bytes.len(),
            limit: limits.max_bytes,
        });
    }
    let format = sniff(bytes).ok_or(IntakeError::UnsupportedFormat)?;
    if format == Format::Jpeg && !has_complete_scan(bytes) {
        return Err(IntakeError::Corrupt(
            "the JPEG is truncated: it has no end-of-image marker".into(),
        ));
    }
    let (w, h) = header_size(bytes, format)?;
    let pixels = u64::from(w) * u64::from(h);
    if pixels > limits.max_pixels {
        return Err(IntakeError::TooManyPixels {
            width: w.into(),
            height: h.into(),
            pixels,
            limit: limits.max_pixels,
        });
    }
    if pixels == 0 {
        return Err(IntakeError::Corrupt("the image has no pixels".into()));
    }
    Ok((format, (w, h)))
}

/// Checks and decodes an uploaded image.
pub fn intake(bytes: &[u8], limits: Limits) -> Result<Intake, IntakeError> {
    let (format, (w, h)) = check(bytes, limits)?;
    // The decoders are fuzzed, but a panic must never escape a request: contain it.
    let stored = std::panic::catch_unwind(|| decode_gray(bytes, format, (w, h)))
        .map_err(|_| IntakeError::Corrupt("the decoder gave up on this file".into()))??;
    let exif = read_exif(bytes);
    let orientation = Orientation::from_exif(exif.orientation.unwrap_or(1));
    let stored_size = (stored.width(), stored.height());
    let gray = if orientation.exif == 1 {
        stored
    } else {
        orientation.apply(&stored)
    };
    Ok(Intake {
        format,
        gray,
        stored_size,
        orientation,
        exif,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orientation_moves_pixels_and_camera_together() {
        let stored = GrayImage::from_fn(5, 3, |x, y| image::Luma([(10 * y + x) as u8]));
        let mut camera = Camera::with_fov(5, 3, 1.0);
        camera.cx = 1.7;
        camera.cy = 1.2;
        camera.fy = camera.fx * 1.1;
        camera.distortion = [0.1, -0.02, 0.003, -0.004, 0.001];
        for value in 1..=8 {
            let o = Orientation::from_exif(value);
            let upright = o.apply(&stored);
            let up_cam = o.camera(&camera);
            assert_eq!(
                (upright.width(), upright.height()),
                (up_cam.width, up_cam.height)
            );
            // A point seen by the stored camera and, in its own axes, by the upright one (the
            // upright camera's x and y are the stored ones swapped and mirrored as the image is)
            // shows the same content in both images.
            let p = nalgebra::Point3::new(0.13, -0.07, 1.0);
            let (mut x, mut y) = if o.swap { (p.y, p.x) } else { (p.x, p.y) };
            if o.flip_x {
                x = -x;
            }
            if o.flip_y {
                y = -y;
            }
            let a = camera.project(&p).unwrap();
            let b = up_cam.project(&nalgebra::Point3::new(x, y, p.z)).unwrap();
            let (i, j) = (b.x.floor() as u32, b.y.floor() as u32);
            let (si, sj) = o.source(i, j, upright.width(), upright.height());
            assert_eq!(
                (si, sj),
                (a.x.floor() as u32, a.y.floor() as u32),
                "orientation {value}"
            );
            assert_eq!(upright.get_pixel(i, j), stored.get_pixel(si, sj));
        }
    }

    #[test]
    fn bad_bytes_are_named() {
        let limits = Limits {
            max_bytes: 1000,
            max_pixels: 1000,
        };
        assert_eq!(intake(b"", limits).err(), Some(IntakeError::Empty));
        assert_eq!(
            intake(b"hello, world", limits).err(),
            Some(IntakeError::UnsupportedFormat)
        );
        assert!(matches!(
            intake(&[0u8; 2000], limits),
            Err(IntakeError::TooManyBytes { .. })
        ));
        let mut png = vec![0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13];
        png.extend_from_slice(b"IHDR");
        png.extend_from_slice(&100_000u32.to_be_bytes());
        png.extend_from_slice(&100_000u32.to_be_bytes());
        png.extend_from_slice(&[8, 0, 0, 0, 0, 0, 0, 0, 0]);
        assert!(matches!(
            intake(&png, limits),
            Err(IntakeError::TooManyPixels {
                pixels: 10_000_000_000,
                ..
            })
        ));
        assert!(matches!(
            intake(&[0xFF, 0xD8, 0xFF, 0xE0, 0, 4], limits),
            Err(IntakeError::Corrupt(_))
        ));
    }

    fn jpeg(
        width: u16,
        height: u16,
        color: jpeg_encoder::ColorType,
        pixel: impl Fn(u16, u16) -> Vec<u8>,
    ) -> Vec<u8> {
        let data: Vec<u8> = (0..height)
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .flat_map(|(x, y)| pixel(x, y))
            .collect();
        let mut out = Vec::new();
        jpeg_encoder::Encoder::new(&mut out, 90)
            .encode(&data, width, height, color)
            .unwrap();
        out
    }

    const ANY: Limits = Limits {
        max_bytes: usize::MAX,
        max_pixels: 50_000_000,
    };

    #[test]
    fn jpegs_phones_and_print_shops_write_are_read() {
        // CMYK: black ink in a rectangle reads dark, no ink reads white.
        let cmyk = jpeg(64, 48, jpeg_encoder::ColorType::Cmyk, |x, y| {
            let ink = (10..40).contains(&x) && (10..30).contains(&y);
            vec![0, 0, 0, if ink { 255 } else { 0 }]
        });
        let read = intake(&cmyk, ANY).expect("a CMYK JPEG");
        assert!(read.gray.get_pixel(20, 20)[0] < 40);
        assert!(read.gray.get_pixel(2, 2)[0] > 215);

        // Wider than the decoder's default limit of 16 384.
        let wide = jpeg(17_000, 16, jpeg_encoder::ColorType::Luma, |x, _| {
            vec![(x % 251) as u8]
        });
        assert_eq!(
            intake(&wide, ANY).expect("a wide JPEG").gray.width(),
            17_000
        );

        // A motion photo: a megabyte of video after the end marker.
        let still = jpeg(64, 48, jpeg_encoder::ColorType::Luma, |x, _| {
            vec![(x * 4) as u8]
        });
        let mut motion = still.clone();
        motion.extend((0..1_000_000u32).map(|i| (i % 253) as u8));
        let read = intake(&motion, ANY).expect("a JPEG with trailing data");
        assert_eq!(read.gray, intake(&still, ANY).unwrap().gray);

        // Cut short: no end marker after the scan, even with one in the header's thumbnail.
        let cut = &still[..still.len() - 40];
        assert!(
            matches!(intake(cut, ANY), Err(IntakeError::Corrupt(m)) if m.contains("truncated"))
        );
        let mut with_thumbnail = still[..2].to_vec();
        let thumbnail = jpeg(8, 8, jpeg_encoder::ColorType::Luma, |_, _| vec![9]);
        with_thumbnail.extend([0xFF, 0xE1]);
        with_thumbnail.extend(((thumbnail.len() + 2) as u16).to_be_bytes());
        with_thumbnail.extend(&thumbnail);
        with_thumbnail.extend(&cut[2..]);
        assert!(matches!(
            intake(&with_thumbnail, ANY),
            Err(IntakeError::Corrupt(_))
        ));
    }

    #[test]
    fn pngs_of_any_depth_decode_to_the_gray_image_would_give() {
        let rgba16 = image::ImageBuffer::from_fn(300, 200, |x, y| {
            image::Rgba([
                (x * 200) as u16,
                (y * 300) as u16,
                ((x + y) * 97) as u16,
                40_000,
            ])
        });
        let rgb8 = image::RgbImage::from_fn(300, 200, |x, y| {
            image::Rgb([(x % 256) as u8, (y % 256) as u8, ((x * y) % 256) as u8])
        });
        for (name, dynamic, tolerance) in [
            ("16-bit RGBA", image::DynamicImage::ImageRgba16(rgba16), 2),
            ("8-bit RGB", image::DynamicImage::ImageRgb8(rgb8), 1),
        ] {
            let mut png = Vec::new();
            dynamic
                .write_to(&mut Cursor::new(&mut png), image::ImageFormat::Png)
                .unwrap();
            let ours = intake(&png, ANY).unwrap().gray;
            let theirs = dynamic.into_luma8();
            let worst = ours
                .pixels()
                .zip(theirs.pixels())
                .map(|(a, b)| a[0].abs_diff(b[0]))
                .max();
            // Rounding differs by a level; 16-bit samples are cut to their high byte first.
            assert!(worst <= Some(tolerance), "{name}: off by {worst:?}");
            let cut = &png[..png.len() / 2];
            assert!(
                matches!(intake(cut, ANY), Err(IntakeError::Corrupt(_))),
                "{name} cut"
            );
        }
    }
}
