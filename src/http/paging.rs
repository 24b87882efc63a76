//! Cursor paging for the list endpoints: a page size within bounds, and opaque cursors (the row
//! to continue from, labelled with the direction, in base64url).

use base64::Engine;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;

use super::error::ApiError;

/// The largest page any list answers.
pub const MAX_PAGE_SIZE: u32 = 500;

/// The page size: `limit` if given (1 to `MAX_PAGE_SIZE`), else the configured default.
pub fn page_size(limit: Option<u32>, default: u32) -> Result<u32, ApiError> {
    let limit = limit.unwrap_or(default);
    if (1..=MAX_PAGE_SIZE).contains(&limit) {
        Ok(limit)
    } else {
        Err(ApiError::BadQuery(format!(
            "limit must be 1 to {MAX_PAGE_SIZE}, got {limit}"
        )))
    }
}

pub fn encode_cursor(label: &str, row: i64) -> String {
    URL_SAFE_NO_PAD.encode(format!("{label}:{row}"))
}

/// The row of a cursor `encode_cursor(label, row)` made.
pub fn decode_cursor(label: &str, cursor: &str) -> Result<i64, ApiError> {
    URL_SAFE_NO_PAD
        .decode(cursor)
        .ok()
        .and_then(|bytes| String::from_utf8(bytes).ok())
        .and_then(|text| text.strip_prefix(label)?.strip_prefix(':')?.parse().ok())
        .ok_or_else(|| ApiError::BadQuery("cursor is not one this server issued".into()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cursor_decodes_to_its_row_only_with_its_own_label() {
        let cursor = encode_cursor("after", 42);
        assert_eq!(decode_cursor("after", &cursor).unwrap(), 42);
        assert!(decode_cursor("before", &cursor).is_err());
        assert!(decode_cursor("after", "not base64 at all!").is_err());
    }

    #[test]
    fn page_sizes_outside_the_bounds_are_refused() {
        assert_eq!(page_size(None, 50).unwrap(), 50);
        assert_eq!(page_size(Some(MAX_PAGE_SIZE), 50).unwrap(), MAX_PAGE_SIZE);
        assert!(page_size(Some(0), 50).is_err());
        assert!(page_size(Some(MAX_PAGE_SIZE + 1), 50).is_err());
    }
}
