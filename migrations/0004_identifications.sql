-- Every identification the service ran or is running, synchronous or not: what was asked
-- (the photo's hash, the options), what came of it (the answer or the problem), and when.
CREATE TABLE identifications (
    seq             INTEGER PRIMARY KEY AUTOINCREMENT,
    id              TEXT NOT NULL UNIQUE,
    state           TEXT NOT NULL CHECK (state IN ('queued', 'running', 'done', 'failed')),
    -- The answer's status once done: complete, partial or ambiguous.
    status          TEXT CHECK (status IN ('complete', 'partial', 'ambiguous')),
    chain           TEXT,
    -- The placed serials, base first, as a JSON array (for the serial filter).
    serials         TEXT NOT NULL DEFAULT '[]' CHECK (json_valid(serials)),
    photo_sha256    TEXT NOT NULL,
    photo_bytes     INTEGER NOT NULL,
    photo_format    TEXT NOT NULL,
    options         TEXT NOT NULL CHECK (json_valid(options)),
    async           INTEGER NOT NULL CHECK (async IN (0, 1)),
    -- The identify answer, when done.
    result          TEXT CHECK (result IS NULL OR json_valid(result)),
    -- The problem details, when failed.
    problem         TEXT CHECK (problem IS NULL OR json_valid(problem)),
    timings         TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(timings)),
    urdf            TEXT,
    xacro           TEXT,
    service_version TEXT NOT NULL,
    idempotency_key TEXT UNIQUE,
    -- SHA-256 of the photo and the options, to tell a repeated request from a different one.
    request_hash    TEXT NOT NULL,
    created_at      TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    started_at      TEXT,
    finished_at     TEXT
) STRICT;

CREATE INDEX identifications_created_at ON identifications (created_at);

-- The photos, kept apart so that listing never reads them, until their retention runs out.
CREATE TABLE identification_photos (
    identification_id TEXT PRIMARY KEY NOT NULL
        REFERENCES identifications (id) ON DELETE CASCADE,
    bytes             BLOB NOT NULL,
    expires_at        TEXT NOT NULL
) STRICT;

CREATE INDEX identification_photos_expires_at ON identification_photos (expires_at);
