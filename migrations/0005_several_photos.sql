-- An identification may take several photos of one robot: they are numbered from 0 in the
-- order given, and the record counts them.
ALTER TABLE identifications ADD COLUMN photo_count INTEGER NOT NULL DEFAULT 1
    CHECK (photo_count >= 1);

CREATE TABLE identification_photos_numbered (
    identification_id TEXT NOT NULL REFERENCES identifications (id) ON DELETE CASCADE,
    photo             INTEGER NOT NULL CHECK (photo >= 0),
    bytes             BLOB NOT NULL,
    expires_at        TEXT NOT NULL,
    PRIMARY KEY (identification_id, photo)
) STRICT;

INSERT INTO identification_photos_numbered (identification_id, photo, bytes, expires_at)
    SELECT identification_id, 0, bytes, expires_at FROM identification_photos;
DROP TABLE identification_photos;
ALTER TABLE identification_photos_numbered RENAME TO identification_photos;
CREATE INDEX identification_photos_expires_at ON identification_photos (expires_at);
