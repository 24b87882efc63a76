-- API keys: random secrets shown once, stored as their SHA-256; a role each. Revoked keys stay
-- (their name is in the audit trail) but no longer authenticate.
CREATE TABLE api_keys (
    name       TEXT PRIMARY KEY,
    role       TEXT NOT NULL CHECK (role IN ('reader', 'operator', 'inventory', 'admin')),
    sha256     TEXT NOT NULL UNIQUE,
    created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    revoked_at TEXT
) STRICT;

-- Every write to the inventory (modules, module types, cameras) and to the keys: who, when,
-- what. `key_name` is NULL for a service running open (no key made yet).
CREATE TABLE audit (
    seq      INTEGER PRIMARY KEY AUTOINCREMENT,
    at       TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    key_name TEXT,
    action   TEXT NOT NULL,
    resource TEXT NOT NULL,
    detail   TEXT NOT NULL CHECK (json_valid(detail))
) STRICT;
CREATE INDEX audit_resource ON audit (resource, seq);
CREATE INDEX audit_key ON audit (key_name, seq);

-- Which key made an identification or a scan: it sees them; others only where their role
-- allows.
ALTER TABLE identifications ADD COLUMN key_name TEXT;
ALTER TABLE scans ADD COLUMN key_name TEXT;
