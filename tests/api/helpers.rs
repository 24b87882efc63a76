//! A real chainsight server on 127.0.0.1 port 0 over a fresh SQLite file, and a client whose
//! every JSON answer is checked against `openapi.yaml`.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

use chainsight::Settings;
use reqwest::StatusCode;
use reqwest::header::HeaderMap;
use serde_json::{Value, json};
use tempfile::TempDir;
use tokio::sync::oneshot;
use tokio::task::JoinHandle;

pub struct TestApp {
    pub base: String,
    /// The metrics listener's base URL, when the settings ask for one.
    pub metrics: Option<String>,
    pub db_path: PathBuf,
    client: reqwest::Client,
    dir: Option<TempDir>,
    shutdown: Option<oneshot::Sender<()>>,
    server: Option<JoinHandle<anyhow::Result<()>>>,
}

pub struct Reply {
    pub status: StatusCode,
    pub headers: HeaderMap,
    pub body: Value,
}

impl Reply {
    pub fn header(&self, name: &str) -> Option<&str> {
        self.headers.get(name).and_then(|v| v.to_str().ok())
    }

    /// The problem `type` of an error answer.
    pub fn problem_type(&self) -> &str {
        assert_eq!(
            self.header("content-type"),
            Some("application/problem+json"),
            "an error answer is problem+json: {}",
            self.body
        );
        self.body["type"].as_str().unwrap_or("")
    }

    pub fn pointers(&self) -> Vec<String> {
        self.body["errors"]
            .as_array()
            .map(|errors| {
                errors
                    .iter()
                    .map(|e| e["pointer"].as_str().unwrap_or("").to_string())
                    .collect()
            })
            .unwrap_or_default()
    }
}

pub async fn spawn_app() -> TestApp {
    spawn_app_with(|_| {}).await
}

pub async fn spawn_app_with(configure: impl FnOnce(&mut Settings)) -> TestApp {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let db_path = dir.path().join("chainsight.db");
    let mut app = start(db_path, configure).await;
    app.dir = Some(dir);
    app
}

async fn start(db_path: PathBuf, configure: impl FnOnce(&mut Settings)) -> TestApp {
    let mut settings = Settings::for_database(db_path.clone());
    configure(&mut settings);
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind port 0");
    let addr: SocketAddr = listener.local_addr().unwrap();
    let state = chainsight::prepare(settings)
        .await
        .expect("the service starts");
    let metrics = state.metrics_addr.map(|a| format!("http://{a}"));
    let (tx, rx) = oneshot::channel::<()>();
    let server = tokio::spawn(chainsight::serve(listener, state, async {
        let _ = rx.await;
    }));
    TestApp {
        base: format!("http://{addr}"),
        metrics,
        db_path,
        client: reqwest::Client::new(),
        dir: None,
        shutdown: Some(tx),
        server: Some(server),
    }
}

impl TestApp {
    /// Shuts the server down gracefully and starts a new one on the same database file.
    pub async fn restart(mut self) -> TestApp {
        self.stop().await;
        let mut next = start(self.db_path.clone(), |_| {}).await;
        next.dir = self.dir.take();
        next
    }

    pub async fn stop(&mut self) {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
        if let Some(server) = self.server.take() {
            server
                .await
                .expect("the server task")
                .expect("the server shuts down cleanly");
        }
    }

    /// The plain HTTP client, for answers that are not JSON.
    pub fn client(&self) -> &reqwest::Client {
        &self.client
    }

    pub async fn get(&self, path: &str) -> Reply {
        self.send(reqwest::Method::GET, path, None, &[]).await
    }

    /// A GET that names an API key.
    pub async fn get_with_key(&self, path: &str, key: &str) -> Reply {
        self.send(reqwest::Method::GET, path, None, &[("x-api-key", key)])
            .await
    }

    pub async fn post(&self, path: &str, body: Value) -> Reply {
        self.send(reqwest::Method::POST, path, Some(body), &[])
            .await
    }

    pub async fn send(
        &self,
        method: reqwest::Method,
        path: &str,
        body: Option<Value>,
        headers: &[(&str, &str)],
    ) -> Reply {
        let mut request = self
            .client
            .request(method.clone(), format!("{}{path}", self.base));
        if let Some(body) = body {
            request = request.json(&body);
        }
        for (name, value) in headers {
            request = request.header(*name, *value);
        }
        self.finish(method, path, request).await
    }

    /// Sends raw bytes with the given content type.
    pub async fn send_raw(
        &self,
        method: reqwest::Method,
        path: &str,
        content_type: &str,
        body: Vec<u8>,
    ) -> Reply {
        self.send_raw_with(method, path, content_type, body, &[])
            .await
    }

    /// Sends raw bytes with the given content type and extra headers.
    pub async fn send_raw_with(
        &self,
        method: reqwest::Method,
        path: &str,
        content_type: &str,
        body: Vec<u8>,
        headers: &[(&str, &str)],
    ) -> Reply {
        let mut request = self
            .client
            .request(method.clone(), format!("{}{path}", self.base))
            .header("content-type", content_type)
            .body(body);
        for (name, value) in headers {
            request = request.header(*name, *value);
        }
        self.finish(method, path, request).await
    }

    /// Sends photos as `image` parts of one multipart body, in order, with `options` as the
    /// JSON `options` part when given.
    pub async fn send_photos(
        &self,
        path: &str,
        photos: &[Vec<u8>],
        options: Option<Value>,
    ) -> Reply {
        let mut form = reqwest::multipart::Form::new();
        for photo in photos {
            let mime = if photo.starts_with(&[0xFF, 0xD8]) {
                "image/jpeg"
            } else {
                "image/png"
            };
            let part = reqwest::multipart::Part::bytes(photo.clone())
                .mime_str(mime)
                .expect("a MIME type");
            form = form.part("image", part);
        }
        if let Some(options) = options {
            form = form.text("options", options.to_string());
        }
        let request = self
            .client
            .post(format!("{}{path}", self.base))
            .multipart(form);
        self.finish(reqwest::Method::POST, path, request).await
    }

    /// A GET whose body is binary (an image): status, content type and bytes, the status and
    /// content type checked against `openapi.yaml`.
    pub async fn get_bytes(&self, path: &str) -> (StatusCode, String, Vec<u8>) {
        let response = self
            .client
            .get(format!("{}{path}", self.base))
            .send()
            .await
            .expect("the server answers");
        let status = response.status();
        let headers = response.headers().clone();
        let bytes = response.bytes().await.expect("a body").to_vec();
        let content_type = headers
            .get("content-type")
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_string();
        let body = if content_type.ends_with("json") {
            serde_json::from_slice(&bytes).unwrap_or(Value::Null)
        } else {
            Value::String(String::new())
        };
        let reply = Reply {
            status,
            headers,
            body,
        };
        spec().check(&reqwest::Method::GET, path, &reply);
        (status, content_type, bytes)
    }

    async fn finish(
        &self,
        method: reqwest::Method,
        path: &str,
        request: reqwest::RequestBuilder,
    ) -> Reply {
        let response = request.send().await.expect("the server answers");
        let status = response.status();
        let headers = response.headers().clone();
        let bytes = response.bytes().await.expect("a body");
        let body = if bytes.is_empty() {
            Value::Null
        } else {
            serde_json::from_slice(&bytes)
                .unwrap_or_else(|_| Value::String(String::from_utf8_lossy(&bytes).into()))
        };
        let reply = Reply {
            status,
            headers,
            body,
        };
        spec().check(&method, path, &reply);
        reply
    }

    /// A connection pool on the service's SQLite file, beside the service's own.
    pub async fn database(&self) -> sqlx::SqlitePool {
        sqlx::SqlitePool::connect(&format!("sqlite://{}", self.db_path.display()))
            .await
            .expect("open the database file")
    }

    /// Rows of `table`, straight from the SQLite file.
    pub async fn rows(&self, table: &str) -> i64 {
        let pool = self.database().await;
        let sql = format!("SELECT count(*) FROM {table}");
        let n = sqlx::query_scalar(sqlx::AssertSqlSafe(sql))
            .fetch_one(&pool)
            .await
            .unwrap();
        pool.close().await;
        n
    }

    /// Row counts of the inventory tables, to check that a failed write changed nothing.
    pub async fn row_counts(&self) -> Value {
        let mut counts = serde_json::Map::new();
        for table in ["module_types", "tag_slots", "modules", "tags"] {
            counts.insert(table.into(), json!(self.rows(table).await));
        }
        Value::Object(counts)
    }
}

impl Drop for TestApp {
    fn drop(&mut self) {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
    }
}

/// `openapi.yaml`, parsed once, able to check an answer against its operation.
pub struct Spec {
    pub doc: Value,
}

pub fn spec() -> Arc<Spec> {
    static SPEC: OnceLock<Arc<Spec>> = OnceLock::new();
    SPEC.get_or_init(|| {
        let text =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml")).unwrap();
        let doc: Value = serde_yaml_ng::from_str(&text).expect("openapi.yaml is YAML");
        Arc::new(Spec { doc })
    })
    .clone()
}

/// Does `path` (a concrete URL path) fit the template `template` (`/v1/modules/{serial}`)?
pub fn path_matches(template: &str, path: &str) -> bool {
    let t: Vec<&str> = template.split('/').collect();
    let p: Vec<&str> = path.split('/').collect();
    t.len() == p.len()
        && t.iter()
            .zip(&p)
            .all(|(t, p)| (t.starts_with('{') && !p.is_empty()) || t == p)
}

impl Spec {
    pub fn operations(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        for (path, item) in self.doc["paths"].as_object().unwrap() {
            for method in ["get", "put", "post", "delete", "patch"] {
                if item.get(method).is_some() {
                    out.push((method.to_uppercase(), path.clone()));
                }
            }
        }
        out
    }

    /// Panics unless the spec documents this answer and its body fits the documented schema.
    pub fn check(&self, method: &reqwest::Method, url_path: &str, reply: &Reply) {
        let path = url_path.split('?').next().unwrap();
        let paths = self.doc["paths"].as_object().unwrap();
        let Some((template, item)) = paths.iter().find(|(t, _)| path_matches(t, path)) else {
            assert_eq!(
                reply.status, 404,
                "{path} is not in openapi.yaml yet answered {}",
                reply.status
            );
            assert_eq!(reply.body["type"], "/problems/no-route");
            return;
        };
        let Some(operation) = item.get(method.as_str().to_lowercase()) else {
            assert_eq!(
                reply.status, 405,
                "{method} {template} is not in openapi.yaml"
            );
            return;
        };
        let status = reply.status.as_u16().to_string();
        let response = operation["responses"].get(&status).unwrap_or_else(|| {
            panic!(
                "{method} {template} answered {status}, which openapi.yaml does not list: {}",
                reply.body
            )
        });
        let response = self.resolve(response);
        let Some(content) = response.get("content") else {
            assert!(
                reply.body.is_null(),
                "{method} {template} {status} documents no body"
            );
            return;
        };
        let content_type = reply
            .header("content-type")
            .unwrap_or("")
            .split(';')
            .next()
            .unwrap()
            .to_string();
        let media = content.get(&content_type).unwrap_or_else(|| {
            panic!("{method} {template} {status}: content type {content_type} not documented")
        });
        if !content_type.ends_with("json") {
            return;
        }
        let schema = json!({
            "$schema": "https://json-schema.org/draft/2020-12/schema",
            "components": self.doc["components"],
            "allOf": [media["schema"]],
        });
        let validator = jsonschema::validator_for(&schema).expect("the schema compiles");
        let errors: Vec<String> = validator
            .iter_errors(&reply.body)
            .map(|e| format!("{} at {}", e, e.instance_path()))
            .collect();
        assert!(
            errors.is_empty(),
            "{method} {template} {status}: the body does not fit openapi.yaml:\n{}\nbody: {}",
            errors.join("\n"),
            reply.body
        );
    }

    fn resolve<'a>(&'a self, value: &'a Value) -> &'a Value {
        match value.get("$ref").and_then(Value::as_str) {
            Some(reference) => {
                let pointer = reference.trim_start_matches('#');
                self.doc
                    .pointer(pointer)
                    .unwrap_or_else(|| panic!("dangling $ref {reference}"))
            }
            None => value,
        }
    }
}

/// A ground-truth or detected tag's four corners, in pixels.
/// A 64 × 64 PNG whose header is sound and whose pixel data is not: it passes every check
/// before decoding and fails in the decoder.
pub fn broken_png() -> Vec<u8> {
    let mut png = Vec::new();
    image::DynamicImage::ImageLuma8(image::GrayImage::from_pixel(64, 64, image::Luma([90])))
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .unwrap();
    let idat = png.windows(4).position(|w| w == b"IDAT").unwrap();
    for byte in &mut png[idat + 4..idat + 20] {
        *byte ^= 0x5A;
    }
    png
}

pub fn corners(tag: &Value) -> Vec<[f64; 2]> {
    (0..4)
        .map(|k| {
            [
                tag["corners"][k][0].as_f64().unwrap(),
                tag["corners"][k][1].as_f64().unwrap(),
            ]
        })
        .collect()
}

/// The area of a quadrilateral (shoelace formula), square pixels.
pub fn quad_area(c: &[[f64; 2]]) -> f64 {
    (0..c.len())
        .map(|k| c[k][0] * c[(k + 1) % c.len()][1] - c[(k + 1) % c.len()][0] * c[k][1])
        .sum::<f64>()
        .abs()
        / 2.0
}

/// A pose as the API writes one (`xyz`, `rpy`).
pub fn iso(pose: &Value) -> nalgebra::Isometry3<f64> {
    let v = |k: &str, i: usize| pose[k][i].as_f64().unwrap();
    nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(v("xyz", 0), v("xyz", 1), v("xyz", 2)),
        nalgebra::UnitQuaternion::from_euler_angles(v("rpy", 0), v("rpy", 1), v("rpy", 2)),
    )
}

/// The camera intrinsics of a scene's truth as query parameters.
pub fn intrinsics(truth: &Value) -> String {
    let c = &truth["camera"];
    format!(
        "fx={}&fy={}&cx={}&cy={}",
        c["fx"], c["fy"], c["cx"], c["cy"]
    )
}

/// The camera of a scene's truth and its first module as the base, as query parameters: what a
/// client that knows where the robot stands sends.
pub fn intrinsics_and_base(truth: &Value) -> String {
    format!(
        "{}&base={}",
        intrinsics(truth),
        truth["serials"][0].as_str().unwrap()
    )
}

/// Render settings for a clean PNG scene of `chain` (or, with `None`, a random robot) with two
/// distractor tags, written under `dir`.
pub fn render_args(
    dir: &std::path::Path,
    chain: Option<&str>,
    seed: u64,
    camera: &str,
) -> chainsight::scenes::RenderArgs {
    chainsight::scenes::RenderArgs {
        database: PathBuf::new(),
        chain: chain.map(str::to_string),
        random: chain.is_none(),
        joints: None,
        serials: None,
        camera: Some(camera.into()),
        seed,
        supersample: None,
        background: chainsight::scenes::BackgroundArg::Texture,
        light_gradient: 0.0,
        noise: 0.0,
        defocus: 0.0,
        motion_blur: 0.0,
        jpeg_quality: 95,
        distractors: 2,
        out: dir.join(format!("scene{seed}.png")),
    }
}

/// Renders a scene from the app's own inventory; gives the image bytes and the truth.
pub async fn render(app: &TestApp, args: &chainsight::scenes::RenderArgs) -> (Vec<u8>, Value) {
    let pool = app.database().await;
    let mut args = args.clone();
    args.database = app.db_path.clone();
    let (image, json) = chainsight::scenes::render_to_files(&pool, &args)
        .await
        .unwrap();
    pool.close().await;
    (
        std::fs::read(image).unwrap(),
        serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap(),
    )
}

/// A stored module type as a client writes one: its document without the bookkeeping fields.
pub async fn type_spec(app: &TestApp, code: &str) -> Value {
    let mut spec = app.get(&format!("/v1/module-types/{code}")).await.body;
    for key in ["version", "created_at", "updated_at"] {
        spec.as_object_mut().unwrap().remove(key);
    }
    spec
}

/// Adds `Hub`, a module type with two large outputs (for trees), made from `L` through the
/// API: a type added to the database is all the service needs to identify it.
pub async fn add_hub(app: &TestApp) {
    let mut hub = type_spec(app, "L").await;
    hub["code"] = json!("Hub");
    hub["name"] = json!("Two-way hub");
    let out = hub["outputs"][0].clone();
    let mut side = out.clone();
    side["name"] = json!("side");
    side["origin"] =
        json!({"xyz": [0.04, 0.0, 0.0], "rpy": [0.0, std::f64::consts::FRAC_PI_2, 0.0]});
    hub["outputs"] = json!([out, side]);
    let reply = app.post("/v1/module-types", hub).await;
    assert_eq!(reply.status, 201, "{}", reply.body);
}

/// Paints over every tag of the modules `modules` (indices in the truth, by its corners), as if
/// something stood in front of them.
pub fn hide_modules(png: &[u8], truth: &Value, modules: &[usize]) -> Vec<u8> {
    hide_tags(png, truth, |tag| {
        modules
            .iter()
            .any(|m| tag["module"] == serde_json::json!(m))
    })
}

/// Paints over every tag of the truth that `hidden` picks (by its corners), as if something
/// stood in front of it.
pub fn hide_tags(png: &[u8], truth: &Value, hidden: impl Fn(&Value) -> bool) -> Vec<u8> {
    let mut image = image::load_from_memory(png).unwrap().to_rgb8();
    for tag in truth["tags"].as_array().unwrap() {
        if !hidden(tag) {
            continue;
        }
        let corners = tag["corners"].as_array().unwrap();
        let xs: Vec<f64> = corners.iter().map(|c| c[0].as_f64().unwrap()).collect();
        let ys: Vec<f64> = corners.iter().map(|c| c[1].as_f64().unwrap()).collect();
        let clamp = |v: f64, hi: u32| (v.max(0.0) as u32).min(hi - 1);
        let (x0, x1) = (
            xs.iter().copied().fold(f64::MAX, f64::min),
            xs.iter().copied().fold(f64::MIN, f64::max),
        );
        let (y0, y1) = (
            ys.iter().copied().fold(f64::MAX, f64::min),
            ys.iter().copied().fold(f64::MIN, f64::max),
        );
        let pad = 0.2 * (x1 - x0).max(y1 - y0);
        for y in clamp(y0 - pad, image.height())..=clamp(y1 + pad, image.height()) {
            for x in clamp(x0 - pad, image.width())..=clamp(x1 + pad, image.width()) {
                image.put_pixel(x, y, image::Rgb([120, 120, 120]));
            }
        }
    }
    let mut out = std::io::Cursor::new(Vec::new());
    image.write_to(&mut out, image::ImageFormat::Png).unwrap();
    out.into_inner()
}

/// Paints over one corner of every tag of the truth that `covered` picks: the part of the
/// square within `share` of its side from its first corner, and a little of the quiet border
/// beyond, as if something stood in front of that corner.
pub fn cover_corner_of_tags(
    png: &[u8],
    truth: &Value,
    share: f64,
    covered: impl Fn(&Value) -> bool,
) -> Vec<u8> {
    let mut image = image::load_from_memory(png).unwrap().to_rgb8();
    for tag in truth["tags"].as_array().unwrap() {
        if !covered(tag) {
            continue;
        }
        let c: Vec<[f64; 2]> = tag["corners"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| [c[0].as_f64().unwrap(), c[1].as_f64().unwrap()])
            .collect();
        // Where a pixel lies along the square's first two sides (affine: the tag is small).
        let (u, v) = (
            [c[1][0] - c[0][0], c[1][1] - c[0][1]],
            [c[3][0] - c[0][0], c[3][1] - c[0][1]],
        );
        let det = u[0] * v[1] - u[1] * v[0];
        for y in 0..image.height() {
            for x in 0..image.width() {
                let (dx, dy) = (x as f64 + 0.5 - c[0][0], y as f64 + 0.5 - c[0][1]);
                let a = (dx * v[1] - dy * v[0]) / det;
                let b = (u[0] * dy - u[1] * dx) / det;
                if (-0.2..share).contains(&a) && (-0.2..share).contains(&b) {
                    image.put_pixel(x, y, image::Rgb([120, 120, 120]));
                }
            }
        }
    }
    let mut out = std::io::Cursor::new(Vec::new());
    image.write_to(&mut out, image::ImageFormat::Png).unwrap();
    out.into_inner()
}

/// The `serials` of a scene's truth or of an answer, in order (a truth's base first).
pub fn serials_of(value: &serde_json::Value) -> Vec<&str> {
    value["serials"]
        .as_array()
        .expect("serials")
        .iter()
        .map(|s| s.as_str().expect("a serial"))
        .collect()
}

pub fn tool(name: &str) -> Option<std::path::PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

/// CI installs the external tools and sets CHAINSIGHT_REQUIRE_TOOLS=1, so there a missing tool
/// fails the test instead of skipping its check.
pub fn require(name: &str) -> Option<std::path::PathBuf> {
    let found = tool(name);
    if found.is_none() {
        assert!(
            std::env::var_os("CHAINSIGHT_REQUIRE_TOOLS").is_none(),
            "{name} is required but not installed"
        );
        eprintln!("{name} is not installed: its check is not run here");
    }
    found
}
