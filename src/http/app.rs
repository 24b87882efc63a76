//! The web app: a few static files embedded in the binary (`web/static/`), served at `/` and
//! `/app/{file}`. The page talks to the API like any other client, with the key the person
//! types in; the files themselves need no key (they hold no data).
//!
//! A fixed table rather than a crate: six files, each with its content type, all known at
//! build time.

use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};

use super::error::ApiError;
use super::extract::ApiPath;

struct Asset {
    name: &'static str,
    content_type: &'static str,
    body: &'static [u8],
}

macro_rules! asset {
    ($name:literal, $type:literal) => {
        Asset {
            name: $name,
            content_type: $type,
            body: include_bytes!(concat!("../../web/static/", $name)),
        }
    };
}

const ASSETS: [Asset; 5] = [
    asset!("index.html", "text/html; charset=utf-8"),
    asset!("app.js", "text/javascript; charset=utf-8"),
    asset!("viewer.js", "text/javascript; charset=utf-8"),
    asset!("vendor.js", "text/javascript; charset=utf-8"),
    asset!("style.css", "text/css; charset=utf-8"),
];

/// The page's own policy: its scripts, styles and API calls from this origin only; images
/// also from `blob:` (the selected photo, overlays and label sheets fetched with the key).
const PAGE_POLICY: &str = "default-src 'none'; script-src 'self'; style-src 'self'; \
    img-src 'self' blob: data:; connect-src 'self'; base-uri 'none'; form-action 'none'; \
    frame-ancestors 'none'";

fn serve(name: &str) -> Result<Response, ApiError> {
    let asset = ASSETS
        .iter()
        .find(|a| a.name == name)
        .ok_or_else(|| ApiError::NoRoute(format!("/app/{name}")))?;
    let mut response = asset.body.into_response();
    let headers = response.headers_mut();
    headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static(asset.content_type),
    );
    headers.insert(
        header::CONTENT_SECURITY_POLICY,
        HeaderValue::from_static(PAGE_POLICY),
    );
    // The files change with the binary only; revalidating each load keeps an upgrade visible.
    headers.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    Ok(response)
}

/// `GET /`: the app.
pub async fn index() -> Result<Response, ApiError> {
    serve("index.html")
}

/// `GET /app/{file}`: its scripts and styles.
pub async fn file(ApiPath(name): ApiPath<String>) -> Result<Response, ApiError> {
    serve(&name)
}
