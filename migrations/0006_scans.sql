-- A scan: photos of one robot added one at a time, each answered with the robot as all photos
-- so far show it. Closing it makes an identification record of the photos and the last answer.
CREATE TABLE scans (
    seq               INTEGER PRIMARY KEY AUTOINCREMENT,
    id                TEXT NOT NULL UNIQUE,
    state             TEXT NOT NULL CHECK (state IN ('open', 'closed')),
    -- The scan's options (IdentifyOptions): its camera, base, expectation, tolerances.
    options           TEXT NOT NULL CHECK (json_valid(options)),
    photo_count       INTEGER NOT NULL DEFAULT 0 CHECK (photo_count >= 0),
    -- The answer for all photos so far.
    result            TEXT CHECK (result IS NULL OR json_valid(result)),
    urdf              TEXT,
    xacro             TEXT,
    -- The identification record made when the scan was closed.
    identification_id TEXT REFERENCES identifications (id),
    created_at        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    updated_at        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    closed_at         TEXT
) STRICT;

-- The photos of a scan while it is open (copied to the identification's photos on closing).
CREATE TABLE scan_photos (
    scan_id         TEXT NOT NULL REFERENCES scans (id) ON DELETE CASCADE,
    photo           INTEGER NOT NULL CHECK (photo >= 0),
    bytes           BLOB NOT NULL,
    sha256          TEXT NOT NULL,
    -- The photo's own camera options, when it has its own.
    options         TEXT NOT NULL CHECK (json_valid(options)),
    idempotency_key TEXT,
    PRIMARY KEY (scan_id, photo),
    UNIQUE (scan_id, idempotency_key)
) STRICT;
