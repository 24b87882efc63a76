//! What a browser needs to be kept safe: a Host check (against DNS rebinding onto a service
//! that runs open on loopback), CORS only for configured origins, and headers that stop
//! content sniffing, framing, scripts in SVG answers and caching of private answers.

use axum::extract::{Request, State};
use axum::http::{HeaderName, HeaderValue, Method, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use tower_http::cors::{AllowOrigin, CorsLayer};

use super::AppState;
use super::error::ApiError;

/// The Host names a service answers for: the configured ones, or, with none configured and
/// listening on loopback, only loopback names (so a web page cannot reach it under another
/// name that resolves to 127.0.0.1); otherwise any.
pub fn host_allowed(allowed: &[String], loopback: bool, host: &str) -> bool {
    let name = match host.strip_prefix('[') {
        Some(v6) => v6.split(']').next().unwrap_or(""),
        None => host.rsplit_once(':').map_or(host, |(name, _)| name),
    };
    if !allowed.is_empty() {
        return allowed.iter().any(|a| a.eq_ignore_ascii_case(name));
    }
    !loopback || matches!(name, "localhost" | "127.0.0.1" | "::1")
}

pub async fn check_host(State(state): State<AppState>, request: Request, next: Next) -> Response {
    let host = request
        .headers()
        .get(header::HOST)
        .and_then(|h| h.to_str().ok())
        .or_else(|| request.uri().authority().map(|a| a.as_str()))
        .unwrap_or("");
    let settings = &state.settings;
    if !host_allowed(
        &settings.allowed_hosts,
        settings.listen.ip().is_loopback(),
        host,
    ) {
        return ApiError::BadHeader(format!(
            "Host `{host}` is not a name this service answers for (--allowed-hosts)"
        ))
        .into_response();
    }
    next.run(request).await
}

/// Headers on every answer, unless a handler set its own.
pub fn safety_headers() -> [(HeaderName, HeaderValue); 4] {
    [
        (
            header::X_CONTENT_TYPE_OPTIONS,
            HeaderValue::from_static("nosniff"),
        ),
        // Answers are data, SVG labels included: no scripts, no frames, inline styles only.
        (
            header::CONTENT_SECURITY_POLICY,
            HeaderValue::from_static(
                "default-src 'none'; style-src 'unsafe-inline'; frame-ancestors 'none'",
            ),
        ),
        (header::X_FRAME_OPTIONS, HeaderValue::from_static("DENY")),
        // Inventory and identifications are private to the keys that may read them.
        (
            header::CACHE_CONTROL,
            HeaderValue::from_static("private, no-store"),
        ),
    ]
}

/// CORS for the configured origins only; `None` (no CORS headers at all) by default.
pub fn cors(origins: &[String]) -> Option<CorsLayer> {
    if origins.is_empty() {
        return None;
    }
    let origins: Vec<HeaderValue> = origins
        .iter()
        .filter_map(|o| HeaderValue::from_str(o).ok())
        .collect();
    Some(
        CorsLayer::new()
            .allow_origin(AllowOrigin::list(origins))
            .allow_methods([
                Method::GET,
                Method::POST,
                Method::PUT,
                Method::PATCH,
                Method::DELETE,
            ])
            .allow_headers([
                header::CONTENT_TYPE,
                header::AUTHORIZATION,
                header::IF_MATCH,
                HeaderName::from_static("x-api-key"),
                HeaderName::from_static("idempotency-key"),
                HeaderName::from_static("prefer"),
            ])
            .expose_headers([
                header::LOCATION,
                header::ETAG,
                header::RETRY_AFTER,
                HeaderName::from_static("preference-applied"),
            ]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loopback_answers_loopback_names_only_unless_told() {
        assert!(host_allowed(&[], true, "127.0.0.1:8080"));
        assert!(host_allowed(&[], true, "localhost"));
        assert!(host_allowed(&[], true, "[::1]:8080"));
        assert!(!host_allowed(&[], true, "evil.example:8080"));
        assert!(host_allowed(&[], false, "anything.example"));
        let lab = ["chainsight.lab".to_string()];
        assert!(host_allowed(&lab, false, "chainsight.lab:443"));
        assert!(!host_allowed(&lab, false, "other.lab"));
    }
}
