-- The module inventory: catalog data (interface sizes, tag families, module types with their
-- geometry), fabricated modules (serials) and the tags stuck on them.

CREATE TABLE interface_sizes (
    name       TEXT PRIMARY KEY NOT NULL,
    diameter_m REAL NOT NULL CHECK (diameter_m > 0)
) STRICT;

CREATE TABLE tag_families (
    name    TEXT PRIMARY KEY NOT NULL,
    id_count INTEGER NOT NULL CHECK (id_count > 0)
) STRICT;

-- Geometry is one validated JSON document (links, interfaces, joint, visuals, inertials, tag
-- slots); tag slots are also listed in their own table so that tags can reference them.
CREATE TABLE module_types (
    code       TEXT PRIMARY KEY NOT NULL,
    name       TEXT NOT NULL,
    kind       TEXT NOT NULL CHECK (kind IN ('joint', 'tool', 'link', 'adapter')),
    geometry   TEXT NOT NULL CHECK (json_valid(geometry)),
    version    INTEGER NOT NULL DEFAULT 1,
    created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    updated_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;

CREATE TABLE tag_slots (
    type_code TEXT NOT NULL REFERENCES module_types (code) ON DELETE CASCADE,
    name      TEXT NOT NULL,
    link      TEXT NOT NULL,
    size_m    REAL NOT NULL CHECK (size_m > 0),
    PRIMARY KEY (type_code, name)
) STRICT;

CREATE TABLE modules (
    id         INTEGER PRIMARY KEY,
    serial     TEXT NOT NULL UNIQUE,
    type_code  TEXT NOT NULL REFERENCES module_types (code) ON DELETE RESTRICT,
    bus_id     INTEGER UNIQUE,
    status     TEXT NOT NULL DEFAULT 'active' CHECK (status IN ('active', 'damaged', 'retired')),
    notes      TEXT NOT NULL DEFAULT '',
    version    INTEGER NOT NULL DEFAULT 1,
    created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    updated_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    UNIQUE (id, type_code)
) STRICT;

CREATE INDEX modules_type ON modules (type_code, id);
CREATE INDEX modules_status ON modules (status, id);

-- A tag belongs to one slot of one module, and the slot must exist on that module's type.
CREATE TABLE tags (
    family    TEXT NOT NULL REFERENCES tag_families (name),
    tag_id    INTEGER NOT NULL CHECK (tag_id >= 0),
    module_id INTEGER NOT NULL,
    type_code TEXT NOT NULL,
    slot      TEXT NOT NULL,
    PRIMARY KEY (family, tag_id),
    UNIQUE (module_id, slot),
    FOREIGN KEY (module_id, type_code) REFERENCES modules (id, type_code) ON DELETE CASCADE,
    FOREIGN KEY (type_code, slot) REFERENCES tag_slots (type_code, name)
) STRICT;

-- One-off facts about this database, such as whether the default catalog was seeded.
CREATE TABLE meta (
    key   TEXT PRIMARY KEY NOT NULL,
    value TEXT NOT NULL
) STRICT;
