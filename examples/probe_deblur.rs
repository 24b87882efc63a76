use chainsight::pipeline::detect::{AprilTagDetector, DetectorConfig, TagDetector};
use image::GrayImage;

fn gauss(sigma: f32) -> Vec<f32> {
    let r = (3.0 * sigma).ceil() as i32;
    let mut k: Vec<f32> = (-r..=r)
        .map(|i| (-(i * i) as f32 / (2.0 * sigma * sigma)).exp())
        .collect();
    let s: f32 = k.iter().sum();
    k.iter_mut().for_each(|v| *v /= s);
    k
}
fn conv(src: &[f32], w: usize, h: usize, k: &[f32]) -> Vec<f32> {
    let r = (k.len() / 2) as isize;
    let mut tmp = vec![0.0; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut a = 0.0;
            for (i, kv) in k.iter().enumerate() {
                let xx = (x as isize + i as isize - r).clamp(0, w as isize - 1) as usize;
                a += kv * src[y * w + xx];
            }
            tmp[y * w + x] = a;
        }
    }
    let mut out = vec![0.0; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut a = 0.0;
            for (i, kv) in k.iter().enumerate() {
                let yy = (y as isize + i as isize - r).clamp(0, h as isize - 1) as usize;
                a += kv * tmp[yy * w + x];
            }
            out[y * w + x] = a;
        }
    }
    out
}
fn rl(img: &GrayImage, sigma: f32, iters: usize) -> GrayImage {
    let (w, h) = (img.width() as usize, img.height() as usize);
    let obs: Vec<f32> = img.as_raw().iter().map(|&v| v as f32 + 1.0).collect();
    let k = gauss(sigma);
    let mut est = obs.clone();
    for _ in 0..iters {
        let b = conv(&est, w, h, &k);
        let ratio: Vec<f32> = obs.iter().zip(&b).map(|(o, b)| o / b.max(1e-3)).collect();
        let c = conv(&ratio, w, h, &k);
        for (e, c) in est.iter_mut().zip(&c) {
            *e *= c;
        }
    }
    GrayImage::from_raw(
        w as u32,
        h as u32,
        est.iter()
            .map(|v| (v - 1.0).round().clamp(0.0, 255.0) as u8)
            .collect(),
    )
    .unwrap()
}
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let img = image::open(&args[1]).unwrap().into_luma8();
    let mut det = AprilTagDetector::new(DetectorConfig {
        decimate: 1.0,
        ..Default::default()
    })
    .unwrap();
    println!("plain: {}", det.detect(&img).len());
    for sigma in args[2].split(',').map(|s| s.parse::<f32>().unwrap()) {
        for iters in [5, 10, 20, 40] {
            let t = std::time::Instant::now();
            let d = rl(&img, sigma, iters);
            let found = det.detect(&d);
            println!(
                "rl sigma {sigma} iters {iters}: {} tags ({:?}) ids {:?}",
                found.len(),
                t.elapsed(),
                found.iter().map(|f| f.id).collect::<Vec<_>>()
            );
            if iters == 20 {
                d.save(format!("/tmp/rl-{sigma}.png")).unwrap();
            }
        }
    }
}
