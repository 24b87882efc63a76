-- A count that every change to what a photo's lookup reads moves: the catalog (module types,
-- interface sizes), the modules and their tags. The service keeps all of it in memory and reads
-- this one row per request to know whether its copy still holds. Triggers, so that a change made
-- by any connection, this service's or another process's on the same file, counts.
CREATE TABLE inventory_version (
    id      INTEGER PRIMARY KEY CHECK (id = 1),
    version INTEGER NOT NULL
) STRICT;

INSERT INTO inventory_version (id, version) VALUES (1, 0);

CREATE TRIGGER module_types_insert_moves_inventory_version AFTER INSERT ON module_types
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER module_types_update_moves_inventory_version AFTER UPDATE ON module_types
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER module_types_delete_moves_inventory_version AFTER DELETE ON module_types
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER interface_sizes_insert_moves_inventory_version AFTER INSERT ON interface_sizes
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER interface_sizes_update_moves_inventory_version AFTER UPDATE ON interface_sizes
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER interface_sizes_delete_moves_inventory_version AFTER DELETE ON interface_sizes
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER modules_insert_moves_inventory_version AFTER INSERT ON modules
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER modules_update_moves_inventory_version AFTER UPDATE ON modules
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER modules_delete_moves_inventory_version AFTER DELETE ON modules
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER tags_insert_moves_inventory_version AFTER INSERT ON tags
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER tags_update_moves_inventory_version AFTER UPDATE ON tags
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;

CREATE TRIGGER tags_delete_moves_inventory_version AFTER DELETE ON tags
BEGIN
    UPDATE inventory_version SET version = version + 1;
END;
