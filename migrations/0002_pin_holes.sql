-- The number of pin holes on an interface sets the connection angles it allows
-- (multiples of 360° / pin_holes).
ALTER TABLE interface_sizes ADD COLUMN pin_holes INTEGER NOT NULL DEFAULT 4 CHECK (pin_holes > 0);
