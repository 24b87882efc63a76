//! The web app in a real browser: headless Chromium driven over WebDriver (chromedriver),
//! against a live test server. Where Chromium is not installed the test says so and does
//! nothing; `.ci/run` installs it and sets CHAINSIGHT_REQUIRE_TOOLS, which makes it mandatory.
//!
//! Screenshots, phone-sized and desktop, land in `target/screenshots/` for a reviewer.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use fantoccini::{Client, ClientBuilder, Locator};
use serde_json::{Value, json};

use crate::helpers::{TestApp, require, spawn_app};

const PHONE: (u32, u32) = (412, 915);
const DESKTOP: (u32, u32) = (1280, 1000);
/// The 3D view's background (`BACKGROUND` in web/static/viewer.js).
const BACKGROUND: [u8; 3] = [0xf4, 0xf5, 0xf7];

/// chromedriver on a free loopback port, killed when dropped.
struct Driver {
    child: Child,
    url: String,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

async fn start_driver(chromedriver: &Path) -> Driver {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .expect("a free port")
        .port();
    let child = Command::new(chromedriver)
        .arg(format!("--port={port}"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("chromedriver starts");
    let driver = Driver {
        child,
        url: format!("http://127.0.0.1:{port}"),
    };
    let started = Instant::now();
    loop {
        let status = reqwest::get(format!("{}/status", driver.url)).await;
        if let Ok(reply) = status
            && let Ok(body) = reply.json::<Value>().await
            && body["value"]["ready"] == true
        {
            return driver;
        }
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "chromedriver did not get ready"
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

async fn open_browser(driver: &Driver, chromium: &Path, profile: &Path) -> Client {
    // Flags as the machine's notes say: no sandbox as root, no background network (the
    // network is closed), WebGL through SwiftShader (no GPU).
    let args = [
        "--headless=new".to_string(),
        "--no-sandbox".into(),
        "--disable-gpu".into(),
        "--disable-dev-shm-usage".into(),
        "--disable-quic".into(),
        "--no-first-run".into(),
        "--disable-background-networking".into(),
        "--disable-component-update".into(),
        "--disable-sync".into(),
        "--use-angle=swiftshader".into(),
        "--enable-unsafe-swiftshader".into(),
        format!("--user-data-dir={}", profile.display()),
    ];
    let capabilities = json!({
        "browserName": "chrome",
        "goog:chromeOptions": { "binary": chromium, "args": args },
        "goog:loggingPrefs": { "browser": "ALL" },
    });
    let Value::Object(capabilities) = capabilities else {
        unreachable!()
    };
    ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new())
        .capabilities(capabilities)
        .connect(&driver.url)
        .await
        .expect("a Chromium session")
}

/// chromedriver's log endpoint (not in W3C WebDriver, so not in fantoccini).
#[derive(Debug)]
struct BrowserLog;

impl fantoccini::wd::WebDriverCompatibleCommand for BrowserLog {
    fn endpoint(
        &self,
        base: &url::Url,
        session: Option<&str>,
    ) -> Result<url::Url, url::ParseError> {
        base.join(&format!("session/{}/se/log", session.unwrap_or("")))
    }

    fn method_and_body(&self, _: &url::Url) -> (http::Method, Option<String>) {
        (
            http::Method::POST,
            Some(json!({ "type": "browser" }).to_string()),
        )
    }
}

/// The console messages at error level since the last call.
async fn console_errors(browser: &Client) -> Vec<String> {
    let log = browser
        .issue_cmd(BrowserLog)
        .await
        .expect("the browser log");
    log.as_array()
        .into_iter()
        .flatten()
        .filter(|entry| entry["level"] == "SEVERE")
        .map(|entry| entry["message"].as_str().unwrap_or("").to_string())
        .collect()
}

/// Waits until the JavaScript expression is truthy, for at most `timeout`.
async fn until(browser: &Client, expression: &str, timeout: Duration) {
    let started = Instant::now();
    loop {
        let value = browser
            .execute(&format!("return !!({expression});"), vec![])
            .await
            .expect("the script runs");
        if value == true {
            return;
        }
        if started.elapsed() > timeout {
            let problem = browser
                .execute(
                    "return document.getElementById('problem').innerText",
                    vec![],
                )
                .await
                .unwrap_or_default();
            panic!("waited {timeout:?} for `{expression}`; the page shows: {problem}");
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

async fn text(browser: &Client, css: &str) -> String {
    browser
        .find(Locator::Css(css))
        .await
        .unwrap_or_else(|e| panic!("{css}: {e}"))
        .text()
        .await
        .expect("its text")
}

async fn click(browser: &Client, css: &str) {
    browser
        .find(Locator::Css(css))
        .await
        .unwrap_or_else(|e| panic!("{css}: {e}"))
        .click()
        .await
        .unwrap_or_else(|e| panic!("click {css}: {e}"));
}

async fn type_into(browser: &Client, css: &str, value: &str) {
    let field = browser.find(Locator::Css(css)).await.expect(css);
    field.clear().await.expect("clear");
    field.send_keys(value).await.expect("type");
}

fn screenshots() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/screenshots");
    std::fs::create_dir_all(&dir).expect("target/screenshots");
    dir
}

async fn screenshot(browser: &Client, name: &str) {
    let png = browser.screenshot().await.expect("a screenshot");
    std::fs::write(screenshots().join(format!("{name}.png")), png).expect("write it");
}

/// The 3D canvas as RGB pixels.
async fn canvas_pixels(browser: &Client, css: &str) -> Vec<[u8; 3]> {
    let png = browser
        .find(Locator::Css(css))
        .await
        .expect("the canvas")
        .screenshot()
        .await
        .expect("its screenshot");
    let image = image::load_from_memory(&png).expect("a PNG").to_rgb8();
    image.pixels().map(|p| p.0).collect()
}

fn share_drawn(pixels: &[[u8; 3]]) -> f64 {
    let drawn = pixels
        .iter()
        .filter(|p| p.iter().zip(BACKGROUND).any(|(a, b)| a.abs_diff(b) > 24))
        .count();
    drawn as f64 / pixels.len() as f64
}

fn share_changed(a: &[[u8; 3]], b: &[[u8; 3]]) -> f64 {
    let changed = a.iter().zip(b).filter(|(x, y)| x != y).count();
    changed as f64 / a.len().max(1) as f64
}

async fn go(browser: &Client, app: &TestApp, page: &str) {
    browser
        .goto(&format!("{}/#{page}", app.base))
        .await
        .expect("navigate");
}

#[tokio::test]
async fn the_web_app_identifies_a_photo_shows_it_in_3d_and_keeps_the_inventory() {
    let (Some(chromedriver), Some(chromium)) = (require("chromedriver"), require("chromium"))
    else {
        return;
    };
    let app = spawn_app().await;
    // With a key made, the page must ask for one.
    let made = app
        .post("/v1/keys", json!({ "name": "browser", "role": "admin" }))
        .await;
    assert_eq!(made.status, 201, "{}", made.body);
    let secret = made.body["key"].as_str().expect("the key").to_string();

    let driver = start_driver(&chromedriver).await;
    let profile = tempfile::tempdir().expect("a browser profile");
    let browser = open_browser(&driver, &chromium, profile.path()).await;
    browser
        .set_window_size(PHONE.0, PHONE.1)
        .await
        .expect("phone size");
    let wait = Duration::from_secs(60);

    // The key prompt.
    go(&browser, &app, "identify").await;
    until(&browser, "document.getElementById('key-dialog').open", wait).await;
    type_into(&browser, "#key-input", &secret).await;
    click(&browser, "#key-form button[value=use]").await;
    until(
        &browser,
        "document.getElementById('key-button').textContent === 'browser (admin)'",
        wait,
    )
    .await;

    // Identify the paper's manipulator (Fig. 8a) from its rendered photo.
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let truth: Value = serde_json::from_slice(
        &std::fs::read(examples.join("fig8a-manipulator.json")).expect("the truth"),
    )
    .expect("JSON");
    let fx = truth["camera"]["fx"].as_f64().expect("fx").to_string();
    type_into(&browser, "#fx-input", &fx).await;
    // The robot stands on its I module: said, so the answer may be complete.
    type_into(
        &browser,
        "#base-input",
        truth["serials"][0].as_str().expect("a serial"),
    )
    .await;
    browser
        .find(Locator::Css("#photo-input"))
        .await
        .expect("the file input")
        .send_keys(
            examples
                .join("fig8a-manipulator.jpg")
                .to_str()
                .expect("a path"),
        )
        .await
        .expect("choose the photo");
    click(&browser, "#upload-button").await;
    until(&browser, "window.chainsight.photos === 1", wait).await;
    assert_eq!(text(&browser, "#answer-chain").await, truth["chain"]);
    assert_eq!(text(&browser, "#answer-status").await, "complete");
    until(
        &browser,
        "document.getElementById('overlay').complete && document.getElementById('overlay').naturalWidth",
        wait,
    )
    .await;
    let joints = browser
        .find_all(Locator::Css("#joints tbody tr"))
        .await
        .expect("joint rows");
    assert_eq!(
        joints.len(),
        truth["joints"].as_object().expect("joints").len()
    );

    // The 3D view drew the robot, and a slider moves it.
    until(&browser, "window.chainsight.viewers.viewer", wait).await;
    let before = canvas_pixels(&browser, "#viewer canvas").await;
    let drawn = share_drawn(&before);
    assert!(
        (0.01..0.95).contains(&drawn),
        "the 3D canvas is blank or filled: {:.1} % drawn",
        drawn * 100.0
    );
    screenshot(&browser, "phone-identify").await;
    let slider = browser
        .find(Locator::Css("#joint-sliders input[type=range]"))
        .await
        .expect("a joint slider");
    let joint = slider.attr("data-joint").await.unwrap().expect("its joint");
    let moved = browser
        .execute(
            "const [slider] = arguments; slider.value = Number(slider.value) + 0.8; \
             slider.dispatchEvent(new Event('input')); \
             return window.chainsight.viewers.viewer.jointValue(slider.dataset.joint);",
            vec![serde_json::to_value(&slider).expect("an element")],
        )
        .await
        .expect("move the slider");
    let identified = truth["joints"]
        .as_object()
        .unwrap()
        .iter()
        .find(|(serial, _)| joint.contains(serial.as_str()))
        .map(|(_, angle)| angle.as_f64().unwrap())
        .expect("the slider's joint is one of the robot's");
    let moved = moved.as_f64().expect("a joint value");
    assert!(
        (moved - identified).abs() > 0.5,
        "the joint moved from about {identified} to {moved}"
    );
    let after = canvas_pixels(&browser, "#viewer canvas").await;
    assert!(
        share_changed(&before, &after) > 0.002,
        "moving {joint} changed {:.2} % of the 3D view",
        share_changed(&before, &after) * 100.0
    );

    // Finish the scan: it is in the history, and opens there with its overlay and 3D view.
    click(&browser, "#close-scan-button").await;
    until(
        &browser,
        "document.querySelector('#downloads a[href=\"#history\"]')",
        wait,
    )
    .await;
    click(&browser, "#downloads a[href=\"#history\"]").await;
    until(
        &browser,
        &format!(
            "document.getElementById('detail-chain').textContent === {}",
            truth["chain"]
        ),
        wait,
    )
    .await;
    until(&browser, "window.chainsight.viewers['detail-viewer']", wait).await;
    let links = browser
        .find_all(Locator::Css("#detail-downloads a[download]"))
        .await
        .expect("download links");
    assert_eq!(links.len(), 2, "URDF and Xacro to download");
    screenshot(&browser, "phone-history").await;

    // The inventory: register a module, find it listed, print its labels.
    go(&browser, &app, "inventory").await;
    until(
        &browser,
        "document.querySelectorAll('#modules-table tbody tr').length",
        wait,
    )
    .await;
    type_into(&browser, "#module-serial", "WEB-001").await;
    browser
        .find(Locator::Css("#module-type"))
        .await
        .expect("the type list")
        .select_by_value("I")
        .await
        .expect("type I");
    type_into(
        &browser,
        "#module-notes",
        "registered from the browser test",
    )
    .await;
    click(&browser, "#module-save").await;
    until(
        &browser,
        "document.querySelector('#modules-table tr[data-serial=\"WEB-001\"]')",
        wait,
    )
    .await;
    let stored = app.get_with_key("/v1/modules/WEB-001", &secret).await;
    assert_eq!(stored.status, 200, "{}", stored.body);
    assert_eq!(stored.body["notes"], "registered from the browser test");

    // A refused request is shown in words, and the form keeps what was typed.
    assert_eq!(console_errors(&browser).await, Vec::<String>::new());
    type_into(&browser, "#module-serial", "WEB-001").await;
    type_into(&browser, "#module-notes", "typed twice").await;
    click(&browser, "#module-save").await;
    until(&browser, "!document.getElementById('problem').hidden", wait).await;
    let problem = text(&browser, "#problem").await;
    assert!(
        problem.contains("serial"),
        "the problem names the field: {problem}"
    );
    let kept = browser
        .execute(
            "return document.getElementById('module-notes').value",
            vec![],
        )
        .await
        .unwrap();
    assert_eq!(kept, "typed twice");
    // The browser logs the refused request itself; that one error is expected.
    let logged = console_errors(&browser).await;
    assert!(
        logged.len() == 1 && logged[0].contains("409"),
        "only the refused request: {logged:#?}"
    );
    click(&browser, "#problem-close").await;

    // Edit it: the version read is sent with the change.
    click(
        &browser,
        "#modules-table tr[data-serial=\"WEB-001\"] td.actions button",
    )
    .await;
    until(
        &browser,
        "document.getElementById('module-tags').textContent.includes('tag36h11')",
        wait,
    )
    .await;
    type_into(&browser, "#module-bus", "99").await;
    click(&browser, "#module-save").await;
    until(
        &browser,
        "!document.getElementById('module-serial').disabled",
        wait,
    )
    .await;
    let edited = app.get_with_key("/v1/modules/WEB-001", &secret).await;
    assert_eq!(
        (
            edited.body["bus_id"].clone(),
            edited.body["version"].clone()
        ),
        (json!(99), json!(2)),
        "{}",
        edited.body
    );
    click(&browser, "#modules-table tr[data-serial=\"WEB-001\"] .pick").await;
    click(&browser, "#labels-button").await;
    until(
        &browser,
        "document.getElementById('labels-image').complete && document.getElementById('labels-image').naturalWidth",
        wait,
    )
    .await;
    screenshot(&browser, "phone-inventory").await;
    go(&browser, &app, "cameras").await;
    screenshot(&browser, "phone-cameras").await;

    // The same pages on a desktop.
    browser
        .set_window_size(DESKTOP.0, DESKTOP.1)
        .await
        .expect("desktop size");
    for page in ["identify", "history", "inventory", "cameras"] {
        go(&browser, &app, page).await;
        tokio::time::sleep(Duration::from_millis(300)).await;
        screenshot(&browser, &format!("desktop-{page}")).await;
    }

    let errors = console_errors(&browser).await;
    assert!(errors.is_empty(), "console errors: {errors:#?}");
    browser.close().await.expect("close the browser");
}

#[tokio::test]
async fn the_app_is_served_without_a_key_with_a_policy_that_allows_only_its_own_files() {
    let app = spawn_app().await;
    let made = app
        .post("/v1/keys", json!({ "name": "admin", "role": "admin" }))
        .await;
    assert_eq!(made.status, 201);
    for (path, kind) in [
        ("/", "text/html; charset=utf-8"),
        ("/app/app.js", "text/javascript; charset=utf-8"),
        ("/app/vendor.js", "text/javascript; charset=utf-8"),
        ("/app/style.css", "text/css; charset=utf-8"),
    ] {
        let reply = app
            .client()
            .get(format!("{}{path}", app.base))
            .send()
            .await
            .unwrap();
        assert_eq!(reply.status(), 200, "{path} needs no key");
        let header = |name: &str| {
            reply
                .headers()
                .get(name)
                .and_then(|v| v.to_str().ok())
                .unwrap_or("")
                .to_string()
        };
        assert_eq!(header("content-type"), kind);
        let policy = header("content-security-policy");
        assert!(policy.contains("script-src 'self'"), "{policy}");
        assert!(!policy.contains("unsafe"), "{policy}");
        assert_eq!(header("x-content-type-options"), "nosniff");
    }
    // Everything else still needs the key, and an unknown file is a problem like any other.
    assert_eq!(app.get("/v1/modules").await.status, 401);
    let missing = app.get("/app/missing.js").await;
    assert_eq!(missing.status, 404);
    assert_eq!(missing.problem_type(), "/problems/no-route");
}
