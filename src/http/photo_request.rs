//! The photo request: a raw image body (JPEG or PNG) with options in the query, or
//! `multipart/form-data` with an `image` part and an optional JSON `options` part. Shared by
//! `/v1/detections` and `/v1/identify`.

use axum::body::Bytes;
use axum::extract::{FromRequest, Multipart, Request};
use axum::http::{StatusCode, header};

use super::error::ApiError;
use super::extract::parse_json;
use crate::pipeline::PhotoOptions;

/// The image and options of a request in either form.
pub struct PhotoRequest {
    pub image: Bytes,
    pub options: PhotoOptions,
}

impl<S: Send + Sync> FromRequest<S> for PhotoRequest {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        let content_type = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .split(';')
            .next()
            .unwrap_or("")
            .trim()
            .to_ascii_lowercase();
        let too_large = |status: StatusCode, text: String| {
            if status == StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::PayloadTooLarge(text)
            } else {
                ApiError::MalformedBody(text)
            }
        };
        match content_type.as_str() {
            "image/jpeg" | "image/png" | "application/octet-stream" => {
                let query = req.uri().query().unwrap_or("").to_string();
                let options: PhotoOptions = serde_urlencoded::from_str(&query)
                    .map_err(|e| ApiError::BadQuery(format!("invalid options: {e}")))?;
                let image = Bytes::from_request(req, state).await.map_err(|r| too_large(r.status(), r.body_text()))?;
                Ok(PhotoRequest { image, options })
            }
            "multipart/form-data" => {
                // One place for the options, so none is silently dropped.
                if let Some(query) = req.uri().query().filter(|q| !q.is_empty()) {
                    return Err(ApiError::BadQuery(format!(
                        "with multipart/form-data the options go in the JSON `options` part, not the query (`{query}`)"
                    )));
                }
                let mut multipart = Multipart::from_request(req, state)
                    .await
                    .map_err(|r| ApiError::MalformedBody(r.body_text()))?;
                let mut image = None;
                let mut options = None;
                while let Some(field) = multipart.next_field().await.map_err(|e| too_large(e.status(), e.body_text()))? {
                    match field.name().unwrap_or("") {
                        "image" if image.is_some() => {
                            return Err(ApiError::MalformedBody(
                                "the multipart body has several `image` parts; send one photo per request".into(),
                            ));
                        }
                        "options" if options.is_some() => {
                            return Err(ApiError::MalformedBody(
                                "the multipart body has several `options` parts; send one".into(),
                            ));
                        }
                        "image" => image = Some(field.bytes().await.map_err(|e| too_large(e.status(), e.body_text()))?),
                        "options" => {
                            let bytes = field.bytes().await.map_err(|e| too_large(e.status(), e.body_text()))?;
                            options = Some(parse_json(&bytes)?);
                        }
                        other => {
                            return Err(ApiError::MalformedBody(format!(
                                "unexpected multipart part `{other}`: send `image` and optionally `options`"
                            )));
                        }
                    }
                }
                let image = image.ok_or_else(|| ApiError::MalformedBody("the multipart body has no `image` part".into()))?;
                Ok(PhotoRequest { image, options: options.unwrap_or_default() })
            }
            _ => Err(ApiError::UnsupportedMediaType(
                "send the image as the body (image/jpeg or image/png) or as the `image` part of multipart/form-data".into(),
            )),
        }
    }
}
