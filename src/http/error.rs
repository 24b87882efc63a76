//! The one error type of the HTTP layer, rendered as RFC 9457 problem details.
//!
//! Every `type` below is stable and listed in `openapi.yaml` (`ProblemType`).

use axum::extract::rejection::{PathRejection, QueryRejection};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde_json::json;

use crate::catalog::FieldError;
use crate::db;

#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// The body parsed but its content is wrong; each error names a field.
    #[error("the request body is invalid")]
    Validation(Vec<FieldError>),
    /// The body is not well-formed JSON.
    #[error("{0}")]
    MalformedBody(String),
    #[error("{0}")]
    BadQuery(String),
    #[error("{0}")]
    BadPath(String),
    #[error("{0}")]
    BadHeader(String),
    #[error("{0}")]
    UnsupportedMediaType(String),
    #[error("{0}")]
    PayloadTooLarge(String),
    /// The content is in a supported format but cannot be used (corrupt, too many pixels).
    #[error("{0}")]
    Unprocessable(String),
    #[error("{0}")]
    NotFound(String),
    #[error("no route for {0}")]
    NoRoute(String),
    #[error("method {0} is not allowed here")]
    MethodNotAllowed(String),
    #[error("{detail}")]
    Conflict { field: String, detail: String },
    #[error("version {expected} was expected, the stored version is {current}")]
    StaleVersion { expected: i64, current: i64 },
    #[error("this write needs the version it is based on: send If-Match: \"<version>\"")]
    PreconditionRequired,
    #[error("{0}")]
    Unavailable(String),
    /// Every worker is busy and the queue is full: try again after `retry_after_s`.
    #[error("every worker is busy and the queue is full; retry after {retry_after_s} s")]
    Busy { retry_after_s: u64 },
    #[error("{0}")]
    DeadlineExceeded(String),
    /// An `Idempotency-Key` sent again with a different photo or options.
    #[error("{0}")]
    IdempotencyKeyReused(String),
    /// The identification has not finished, or finished without what was asked for.
    #[error("{0}")]
    NotReady(String),
    /// The stored photo is past its retention.
    #[error("{0}")]
    PhotoExpired(String),
    /// A scan's new photo cannot be placed with its photos so far.
    #[error("{0}")]
    PhotoDoesNotFit(String),
    /// A problem answered before and stored with its identification, answered again as is.
    #[error("{}", .0["detail"].as_str().unwrap_or("a stored problem"))]
    Recorded(serde_json::Value),
    /// No API key, or one that is unknown or revoked.
    #[error("{0}")]
    Unauthorized(String),
    /// A key whose role does not allow this request.
    #[error("{0}")]
    Forbidden(String),
    /// The key's request rate is past its limit: try again after `retry_after_s`.
    #[error("this key is over its rate limit; retry after {retry_after_s} s")]
    RateLimited { retry_after_s: u64 },
    #[error("internal error")]
    Internal(#[source] anyhow::Error),
}

impl ApiError {
    fn parts(&self) -> (StatusCode, &'static str, &'static str) {
        use ApiError::*;
        match self {
            Validation(_) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "validation",
                "Invalid request body",
            ),
            MalformedBody(_) => (
                StatusCode::BAD_REQUEST,
                "malformed-body",
                "Malformed request body",
            ),
            BadQuery(_) => (
                StatusCode::BAD_REQUEST,
                "bad-query",
                "Invalid query parameter",
            ),
            BadPath(_) => (
                StatusCode::BAD_REQUEST,
                "bad-path",
                "Invalid path parameter",
            ),
            BadHeader(_) => (StatusCode::BAD_REQUEST, "bad-header", "Invalid header"),
            UnsupportedMediaType(_) => (
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "unsupported-media-type",
                "Unsupported media type",
            ),
            PayloadTooLarge(_) => (
                StatusCode::PAYLOAD_TOO_LARGE,
                "payload-too-large",
                "Payload too large",
            ),
            Unprocessable(_) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "unprocessable-image",
                "Unprocessable image",
            ),
            NotFound(_) => (StatusCode::NOT_FOUND, "not-found", "Resource not found"),
            NoRoute(_) => (StatusCode::NOT_FOUND, "no-route", "No such route"),
            MethodNotAllowed(_) => (
                StatusCode::METHOD_NOT_ALLOWED,
                "method-not-allowed",
                "Method not allowed",
            ),
            Conflict { .. } => (
                StatusCode::CONFLICT,
                "conflict",
                "Conflict with stored data",
            ),
            StaleVersion { .. } => (
                StatusCode::PRECONDITION_FAILED,
                "stale-version",
                "Stale version",
            ),
            PreconditionRequired => (
                StatusCode::PRECONDITION_REQUIRED,
                "precondition-required",
                "Precondition required",
            ),
            Unavailable(_) => (
                StatusCode::SERVICE_UNAVAILABLE,
                "unavailable",
                "Service unavailable",
            ),
            Busy { .. } => (StatusCode::SERVICE_UNAVAILABLE, "busy", "Service busy"),
            DeadlineExceeded(_) => (
                StatusCode::SERVICE_UNAVAILABLE,
                "deadline-exceeded",
                "Deadline exceeded",
            ),
            IdempotencyKeyReused(_) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "idempotency-key-reused",
                "Idempotency key reused",
            ),
            NotReady(_) => (StatusCode::CONFLICT, "not-ready", "Not ready"),
            PhotoExpired(_) => (StatusCode::GONE, "photo-expired", "Photo expired"),
            PhotoDoesNotFit(_) => (
                StatusCode::UNPROCESSABLE_ENTITY,
                "photo-does-not-fit",
                "Photo does not fit the scan",
            ),
            Unauthorized(_) => (StatusCode::UNAUTHORIZED, "unauthorized", "Unauthorized"),
            Forbidden(_) => (StatusCode::FORBIDDEN, "forbidden", "Forbidden"),
            RateLimited { .. } => (
                StatusCode::TOO_MANY_REQUESTS,
                "rate-limited",
                "Too many requests",
            ),
            // Never used: `problem()` answers a recorded problem with its own status and body.
            Recorded(_) => (
                StatusCode::INTERNAL_SERVER_ERROR,
                "internal",
                "Internal server error",
            ),
            Internal(_) => (
                StatusCode::INTERNAL_SERVER_ERROR,
                "internal",
                "Internal server error",
            ),
        }
    }
}

/// Problem `type` URIs are relative references under `/problems/`.
pub const PROBLEM_BASE: &str = "/problems/";

impl ApiError {
    /// The status and problem details body this error answers with.
    pub fn problem(&self) -> (StatusCode, serde_json::Value) {
        if let ApiError::Recorded(body) = self {
            let status = body["status"]
                .as_u64()
                .and_then(|s| StatusCode::from_u16(s as u16).ok())
                .unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
            return (status, body.clone());
        }
        let (status, slug, title) = self.parts();
        let mut body = json!({
            "type": format!("{PROBLEM_BASE}{slug}"),
            "title": title,
            "status": status.as_u16(),
            "detail": self.to_string(),
        });
        match self {
            ApiError::Validation(errors) => {
                if let Some(first) = errors.first() {
                    body["detail"] = json!(format!("{}: {}", first.pointer, first.detail));
                }
                body["errors"] = json!(errors);
            }
            ApiError::Conflict { field, .. } => body["field"] = json!(field),
            ApiError::StaleVersion { current, .. } => body["current_version"] = json!(current),
            ApiError::Busy { retry_after_s } | ApiError::RateLimited { retry_after_s } => {
                body["retry_after"] = json!(retry_after_s)
            }
            _ => {}
        }
        (status, body)
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if let ApiError::Internal(err) = &self {
            tracing::error!(error = ?err, "internal error");
        }
        let (status, body) = self.problem();
        let mut response = (status, axum::Json(body)).into_response();
        response.headers_mut().insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/problem+json"),
        );
        if let ApiError::Busy { retry_after_s } | ApiError::RateLimited { retry_after_s } = &self {
            response
                .headers_mut()
                .insert(header::RETRY_AFTER, HeaderValue::from(*retry_after_s));
        }
        if let ApiError::Unauthorized(_) = &self {
            response.headers_mut().insert(
                header::WWW_AUTHENTICATE,
                HeaderValue::from_static("Bearer realm=\"chainsight\""),
            );
        }
        response
    }
}

impl From<db::Error> for ApiError {
    fn from(err: db::Error) -> Self {
        match err {
            db::Error::NotFound(what) => ApiError::NotFound(format!("{what} not found")),
            db::Error::Conflict { field, detail } => ApiError::Conflict { field, detail },
            db::Error::VersionMismatch { expected, current } => {
                ApiError::StaleVersion { expected, current }
            }
            db::Error::Invalid(errors) => ApiError::Validation(errors),
            db::Error::Sqlx(e) if db::is_busy(&e) => ApiError::Unavailable(
                "the database stayed busy past its timeout (its lock, or its connections, held by other requests); try again"
                    .into(),
            ),
            db::Error::Sqlx(e) => ApiError::Internal(e.into()),
        }
    }
}

impl From<crate::workers::PoolError> for ApiError {
    fn from(err: crate::workers::PoolError) -> Self {
        use crate::workers::PoolError;
        if let PoolError::Busy { .. } = &err {
            super::metrics::busy_rejection();
        }
        match err {
            PoolError::Busy { retry_after_s } => ApiError::Busy { retry_after_s },
            PoolError::Deadline(_) => ApiError::DeadlineExceeded(err.to_string()),
            PoolError::ShuttingDown => ApiError::Unavailable(err.to_string()),
            PoolError::Panicked => ApiError::Internal(anyhow::anyhow!(err)),
        }
    }
}

impl From<crate::pipeline::PipelineError> for ApiError {
    fn from(err: crate::pipeline::PipelineError) -> Self {
        use crate::pipeline::PipelineError as P;
        use crate::pipeline::intake::IntakeError;
        match err {
            P::Intake(IntakeError::UnsupportedFormat) => {
                ApiError::UnsupportedMediaType("the image is neither JPEG nor PNG".into())
            }
            P::Intake(e @ IntakeError::TooManyBytes { .. }) => {
                ApiError::PayloadTooLarge(e.to_string())
            }
            P::Intake(e) => ApiError::Unprocessable(e.to_string()),
            P::Options(text) => ApiError::BadQuery(text),
            P::Detector(e) => {
                ApiError::Validation(vec![FieldError::new("/options", e.to_string())])
            }
            e @ (P::ProfileShape { .. } | P::PhotoSizes { .. }) => {
                ApiError::Unprocessable(e.to_string())
            }
            P::Lookup(text) => ApiError::Internal(anyhow::anyhow!(text)),
            e @ P::ViewCount(_) => ApiError::MalformedBody(e.to_string()),
            e @ P::Cancelled(_) => ApiError::DeadlineExceeded(e.to_string()),
        }
    }
}

impl From<PathRejection> for ApiError {
    fn from(rejection: PathRejection) -> Self {
        ApiError::BadPath(rejection.body_text())
    }
}

impl From<QueryRejection> for ApiError {
    fn from(rejection: QueryRejection) -> Self {
        ApiError::BadQuery(rejection.body_text())
    }
}

pub type ApiResult<T> = Result<T, ApiError>;
