//! The photo request: a raw image body (JPEG or PNG) with options in the query, or
//! `multipart/form-data` with one or more `image` parts (photos of one robot, in order) and an
//! optional JSON `options` part. Shared by `/v1/detections` (one photo) and `/v1/identify`.

use axum::body::Bytes;
use axum::extract::{FromRequest, Multipart, Request};
use axum::http::{StatusCode, header};

use super::error::ApiError;
use super::extract::parse_json;
use crate::pipeline::PhotoOptions;

/// The images and options of a request in either form; at least one image.
pub struct PhotoRequest {
    pub images: Vec<Bytes>,
    pub options: PhotoOptions,
}

impl PhotoRequest {
    /// The one image of a request that takes one.
    pub fn single(mut self, endpoint: &str) -> Result<(Bytes, PhotoOptions), ApiError> {
        if self.images.len() > 1 {
            return Err(ApiError::MalformedBody(format!(
                "{endpoint} takes one photo; the multipart body has {} `image` parts",
                self.images.len()
            )));
        }
        Ok((self.images.remove(0), self.options))
    }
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
                Ok(PhotoRequest { images: vec![image], options })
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
                let mut images = Vec::new();
                let mut options = None;
                while let Some(field) = multipart.next_field().await.map_err(|e| too_large(e.status(), e.body_text()))? {
                    match field.name().unwrap_or("") {
                        "options" if options.is_some() => {
                            return Err(ApiError::MalformedBody(
                                "the multipart body has several `options` parts; send one".into(),
                            ));
                        }
                        "image" => images.push(field.bytes().await.map_err(|e| too_large(e.status(), e.body_text()))?),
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
                if images.is_empty() {
                    return Err(ApiError::MalformedBody("the multipart body has no `image` part".into()));
                }
                Ok(PhotoRequest { images, options: options.unwrap_or_default() })
            }
            _ => Err(ApiError::UnsupportedMediaType(
                "send the image as the body (image/jpeg or image/png) or as the `image` part of multipart/form-data".into(),
            )),
        }
    }
}
