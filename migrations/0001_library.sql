-- The set-up library (issue 13). One schema for SQLite and PostgreSQL: only types both
-- know (TEXT, BIGINT), natural keys (no autoincrement), times as Unix milliseconds.

-- A set-up: its name as first saved, the lower-cased key that makes names unique
-- regardless of case, its latest version and its tombstone.
CREATE TABLE setups (
    name_key TEXT PRIMARY KEY,
    name TEXT NOT NULL,
    latest_version BIGINT NOT NULL,
    created_at BIGINT NOT NULL,
    updated_at BIGINT NOT NULL,
    deleted_at BIGINT,
    deleted_by TEXT
);

-- The immutable versions: the canonical set-up (JSON text), its SHA-256 (the ETag's
-- hash), who saved it, when and why. Never updated, never deleted.
CREATE TABLE setup_versions (
    name_key TEXT NOT NULL REFERENCES setups (name_key),
    version BIGINT NOT NULL,
    setup TEXT NOT NULL,
    sha256 TEXT NOT NULL,
    author TEXT NOT NULL,
    saved_at BIGINT NOT NULL,
    note TEXT,
    PRIMARY KEY (name_key, version)
);

CREATE TABLE setup_tags (
    name_key TEXT NOT NULL REFERENCES setups (name_key),
    tag TEXT NOT NULL,
    PRIMARY KEY (name_key, tag)
);
CREATE INDEX setup_tags_by_tag ON setup_tags (tag, name_key);

-- Access tokens: the SHA-256 of the token (hex), never the token.
CREATE TABLE tokens (
    name TEXT PRIMARY KEY,
    role TEXT NOT NULL CHECK (role IN ('read', 'write', 'admin')),
    sha256 TEXT NOT NULL UNIQUE,
    created_at BIGINT NOT NULL,
    revoked_at BIGINT
);
