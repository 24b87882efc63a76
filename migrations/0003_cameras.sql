-- Stored camera profiles: the intrinsics of a camera (a phone model, a lab camera) for images
-- of the size it was calibrated at.
CREATE TABLE cameras (
    name       TEXT PRIMARY KEY NOT NULL,
    width      INTEGER NOT NULL CHECK (width > 0),
    height     INTEGER NOT NULL CHECK (height > 0),
    fx         REAL NOT NULL CHECK (fx > 0),
    fy         REAL NOT NULL CHECK (fy > 0),
    cx         REAL NOT NULL,
    cy         REAL NOT NULL,
    distortion TEXT NOT NULL CHECK (json_valid(distortion)),
    version    INTEGER NOT NULL DEFAULT 1,
    created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    updated_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;
