//! The HTTP layer: a thin shell of handlers over the catalog and the database.

mod app;
mod audit;
pub mod auth;
mod browser;
mod cameras;
mod detections;
pub mod error;
pub mod extract;
mod health;
mod identifications;
mod keys;
mod labels;
pub mod metrics;
mod module_types;
mod modules;
mod paging;
mod photo_job;
mod photo_request;
mod robots;
mod scans;
mod tags;

use std::sync::Arc;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::handler::Handler;
use axum::http::{Method, Uri, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{MethodFilter, on};
use sqlx::SqlitePool;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::set_header::SetResponseHeaderLayer;
use tower_http::trace::TraceLayer;

use crate::settings::Settings;
use error::ApiError;

#[derive(Clone)]
pub struct AppState {
    /// Reads; every write goes through `writer`.
    pub pool: SqlitePool,
    pub writer: crate::db::Writer,
    /// The catalog and tags in memory, made again when the database's change
    /// count moves.
    pub inventory: Arc<crate::db::inventory::InventoryCache>,
    pub workers: Arc<crate::workers::WorkerPool>,
    pub settings: Arc<Settings>,
    /// Identifications running in the background; shutdown waits for them.
    pub tasks: tokio_util::task::TaskTracker,
    /// API keys: open or not, and each key's rate.
    pub gate: Arc<auth::Gate>,
    /// Where the metrics listener listens, when there is one.
    pub metrics_addr: Option<std::net::SocketAddr>,
    /// Cancelled when the service has shut down (ends the metrics listener).
    pub stopped: tokio_util::sync::CancellationToken,
}

/// A router that remembers what it routes, so tests can hold it against `openapi.yaml`.
struct Api {
    router: Router<AppState>,
    routes: Vec<(Method, &'static str)>,
}

impl Api {
    fn new() -> Self {
        Self {
            router: Router::new(),
            routes: Vec::new(),
        }
    }

    fn route<H, T>(self, method: Method, path: &'static str, handler: H) -> Self
    where
        H: Handler<T, AppState>,
        T: 'static,
    {
        self.route_limited(method, path, handler, None)
    }

    /// A route with its own body limit (image uploads are larger than JSON bodies).
    fn route_limited<H, T>(
        mut self,
        method: Method,
        path: &'static str,
        handler: H,
        limit: Option<usize>,
    ) -> Self
    where
        H: Handler<T, AppState>,
        T: 'static,
    {
        let filter = MethodFilter::try_from(method.clone()).expect("a standard HTTP method");
        let mut method_router = on(filter, handler);
        if let Some(limit) = limit {
            method_router = method_router.layer(DefaultBodyLimit::max(limit));
        }
        self.router = self.router.route(path, method_router);
        self.routes.push((method, path));
        self
    }
}

fn api(image_limit: usize) -> Api {
    use Method as M;
    Api::new()
        .route(M::GET, "/healthz", health::live)
        .route(M::GET, "/readyz", health::ready)
        .route(M::GET, "/openapi.yaml", openapi)
        .route(M::GET, "/v1/access", auth::access)
        .route(M::GET, "/v1/module-types", module_types::list)
        .route(M::POST, "/v1/module-types", module_types::create)
        .route(M::GET, "/v1/module-types/{code}", module_types::get)
        .route(M::PUT, "/v1/module-types/{code}", module_types::replace)
        .route(M::DELETE, "/v1/module-types/{code}", module_types::delete)
        .route(M::GET, "/v1/modules", modules::list)
        .route(M::POST, "/v1/modules", modules::create)
        .route(M::GET, "/v1/modules/{serial}", modules::get)
        .route(M::PATCH, "/v1/modules/{serial}", modules::update)
        .route(M::DELETE, "/v1/modules/{serial}", modules::delete)
        .route(M::POST, "/v1/modules/{serial}/retire", modules::retire)
        .route(
            M::GET,
            "/v1/modules/{serial}/labels.svg",
            labels::module_labels,
        )
        .route(M::GET, "/v1/labels.svg", labels::sheet)
        .route(M::GET, "/v1/tags/{family}/{tag_id}", tags::lookup)
        .route(M::POST, "/v1/robots/describe", robots::describe)
        .route(M::GET, "/v1/cameras", cameras::list)
        .route(M::POST, "/v1/cameras", cameras::create)
        .route(M::GET, "/v1/cameras/{name}", cameras::get)
        .route(M::PUT, "/v1/cameras/{name}", cameras::replace)
        .route(M::DELETE, "/v1/cameras/{name}", cameras::delete)
        .route_limited(
            M::POST,
            "/v1/detections",
            detections::detect,
            Some(image_limit),
        )
        .route_limited(
            M::POST,
            "/v1/identify",
            identifications::submit,
            Some(image_limit),
        )
        .route(M::POST, "/v1/scans", scans::create)
        .route(M::GET, "/v1/scans/{id}", scans::get)
        .route_limited(
            M::POST,
            "/v1/scans/{id}/photos",
            scans::add_photo,
            Some(image_limit),
        )
        .route(M::POST, "/v1/scans/{id}/close", scans::close)
        .route(M::GET, "/v1/scans/{id}/overlay.png", scans::overlay)
        .route(M::GET, "/v1/keys", keys::list)
        .route(M::POST, "/v1/keys", keys::create)
        .route(M::DELETE, "/v1/keys/{name}", keys::revoke)
        .route(M::GET, "/v1/audit", audit::list)
        .route(M::GET, "/v1/identifications", identifications::list)
        .route(M::GET, "/v1/identifications/{id}", identifications::get)
        .route(
            M::GET,
            "/v1/identifications/{id}/urdf",
            identifications::urdf,
        )
        .route(
            M::GET,
            "/v1/identifications/{id}/xacro",
            identifications::xacro,
        )
        .route(
            M::GET,
            "/v1/identifications/{id}/overlay.png",
            identifications::overlay,
        )
}

/// Every (method, path template) the service routes.
pub fn route_table() -> Vec<(Method, &'static str)> {
    api(0).routes
}

pub fn router(state: AppState) -> Router {
    let max_json = state.settings.max_json_bytes;
    let mut router = api(state.settings.max_image_bytes)
        .router
        .route_layer(axum::middleware::from_fn_with_state(
            state.clone(),
            auth::authorize,
        ))
        // The web app's files hold no data: no key (the page asks for one for its API calls).
        .route("/", axum::routing::get(app::index))
        .route("/app/{file}", axum::routing::get(app::file))
        .fallback(no_route)
        .method_not_allowed_fallback(method_not_allowed)
        .layer(DefaultBodyLimit::max(max_json))
        .layer(CatchPanicLayer::custom(|_| {
            ApiError::Internal(anyhow::anyhow!("a handler panicked")).into_response()
        }));
    for (name, value) in browser::safety_headers() {
        router = router.layer(SetResponseHeaderLayer::if_not_present(name, value));
    }
    if let Some(cors) = browser::cors(&state.settings.cors_origins) {
        router = router.layer(cors);
    }
    router
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            browser::check_host,
        ))
        .layer(axum::middleware::from_fn(metrics::track))
        .layer(TraceLayer::new_for_http().make_span_with(request_span))
        .layer(PropagateRequestIdLayer::x_request_id())
        .layer(SetRequestIdLayer::x_request_id(MakeRequestUuid))
        .with_state(state)
}

/// The log span of a request: method, path and the request ID (`x-request-id`, made when the
/// client sends none, and sent back).
fn request_span(request: &axum::http::Request<axum::body::Body>) -> tracing::Span {
    let id = request
        .headers()
        .get("x-request-id")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    tracing::info_span!("request", method = %request.method(), path = %request.uri().path(), request_id = %id)
}

async fn no_route(uri: Uri) -> ApiError {
    ApiError::NoRoute(uri.path().to_string())
}

async fn method_not_allowed(method: Method) -> ApiError {
    ApiError::MethodNotAllowed(method.to_string())
}

pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

async fn openapi() -> Response {
    ([(header::CONTENT_TYPE, "application/yaml")], OPENAPI_YAML).into_response()
}
