-- SimRip — episode schema version 1: metadata, objects, keyframes, chunked inputs, events, track.
-- One episode per file, so no table carries an episode id. Applied once, in one transaction,
-- by schema/migrations.cpp, which then sets PRAGMA user_version = 1.

-- 'SRIP' as a big-endian 32-bit integer: tells a SimRip episode from any other SQLite file.
PRAGMA application_id = 1397901648;

-- Exactly one row (singleton = 1), written at creation; latest_tick and finished change as the
-- recorder commits (latest_tick is -1 until the first commit: no tick is replayable before).
-- seed holds the uint64 seed's bits as a signed 64-bit integer.
CREATE TABLE episode (
  singleton        INTEGER PRIMARY KEY CHECK (singleton = 1),
  episode_id       TEXT    NOT NULL,
  scenario         TEXT    NOT NULL,
  seed             INTEGER NOT NULL,
  software_version TEXT    NOT NULL,
  started_at       TEXT    NOT NULL,
  dt_ns            INTEGER NOT NULL CHECK (dt_ns > 0),
  keyframe_period  INTEGER NOT NULL CHECK (keyframe_period > 0),
  track_period     INTEGER NOT NULL CHECK (track_period > 0),
  model            BLOB    NOT NULL,
  latest_tick      INTEGER NOT NULL DEFAULT -1,
  finished         INTEGER NOT NULL DEFAULT 0 CHECK (finished IN (0, 1))
);

-- Every object that ever appeared; ids are never reused within an episode.
CREATE TABLE objects (
  id         INTEGER PRIMARY KEY,
  shape      TEXT    NOT NULL CHECK (shape IN ('ball', 'block')),
  radius_m   REAL    NOT NULL,
  size_x_m   REAL    NOT NULL,
  size_y_m   REAL    NOT NULL,
  size_z_m   REAL    NOT NULL,
  color_name TEXT    NOT NULL,
  color_r    INTEGER NOT NULL CHECK (color_r BETWEEN 0 AND 255),
  color_g    INTEGER NOT NULL CHECK (color_g BETWEEN 0 AND 255),
  color_b    INTEGER NOT NULL CHECK (color_b BETWEEN 0 AND 255),
  mass_kg    REAL    NOT NULL,
  first_tick INTEGER NOT NULL
);

-- Full encoded world states. A rowid table keyed by tick: SQLite's own advice is that
-- WITHOUT ROWID suits small rows, and a 5 KB blob is a large one.
CREATE TABLE keyframes (
  tick  INTEGER PRIMARY KEY,
  state BLOB    NOT NULL
);

-- The input log, tick_count consecutive ticks per row starting at first_tick. records is the
-- concatenation of tick_count records, each an unsigned LEB128 length then that many bytes
-- (see schema/README.md). A row per tick would cost more in row overhead than the inputs.
CREATE TABLE input_chunks (
  first_tick INTEGER PRIMARY KEY,
  tick_count INTEGER NOT NULL CHECK (tick_count > 0),
  records    BLOB    NOT NULL
);

-- What the model noticed. object_id / other_id are NULL when the event concerns no object.
CREATE TABLE events (
  tick      INTEGER NOT NULL,
  type      TEXT    NOT NULL,
  object_id INTEGER,
  other_id  INTEGER
);
CREATE INDEX events_by_tick ON events (tick);

-- Sampled object positions and velocities in integer micrometres (per second). unseen_ticks is
-- tick minus the tick vision last saw the object: 0 while it is in sight, which SQLite stores
-- in no bytes at all.
CREATE TABLE track (
  object_id    INTEGER NOT NULL,
  tick         INTEGER NOT NULL,
  x_um         INTEGER NOT NULL,
  y_um         INTEGER NOT NULL,
  z_um         INTEGER NOT NULL,
  vx_um_s      INTEGER NOT NULL,
  vy_um_s      INTEGER NOT NULL,
  vz_um_s      INTEGER NOT NULL,
  status       INTEGER NOT NULL,
  unseen_ticks INTEGER NOT NULL,
  PRIMARY KEY (object_id, tick)
) WITHOUT ROWID;

-- ObjectStatus codes and their names (StatusName in world/types.cpp; a test keeps them equal).
CREATE TABLE status_names (
  status INTEGER PRIMARY KEY,
  name   TEXT    NOT NULL UNIQUE
);
INSERT INTO status_names (status, name) VALUES
  (0, 'visible'), (1, 'out_of_view'), (2, 'occluded'), (3, 'gone');

-- Views for analysis with plain sqlite3 or pandas: seconds, metres, "o7" ids, names.

CREATE VIEW episode_t AS
SELECT episode_id, scenario, seed, software_version, started_at,
       dt_ns / 1e9                        AS dt_s,
       keyframe_period,
       track_period,
       latest_tick,
       latest_tick * dt_ns / 1e9          AS latest_t,
       finished,
       length(model)                      AS model_bytes
FROM episode;

CREATE VIEW objects_t AS
SELECT 'o' || o.id                        AS object,
       o.id                               AS object_id,
       o.shape, o.radius_m, o.size_x_m, o.size_y_m, o.size_z_m,
       o.color_name,
       printf('#%02x%02x%02x', o.color_r, o.color_g, o.color_b) AS color_hex,
       o.mass_kg,
       o.first_tick,
       o.first_tick * e.dt_ns / 1e9       AS first_t
FROM objects o CROSS JOIN episode e;

CREATE VIEW track_m AS
SELECT 'o' || tr.object_id                AS object,
       tr.object_id,
       tr.tick,
       tr.tick * e.dt_ns / 1e9            AS t,
       tr.x_um / 1e6                      AS x,
       tr.y_um / 1e6                      AS y,
       tr.z_um / 1e6                      AS z,
       tr.vx_um_s / 1e6                   AS vx,
       tr.vy_um_s / 1e6                   AS vy,
       tr.vz_um_s / 1e6                   AS vz,
       tr.status                          AS status_code,
       s.name                             AS status,
       tr.tick - tr.unseen_ticks          AS last_seen_tick,
       (tr.tick - tr.unseen_ticks) * e.dt_ns / 1e9 AS last_seen_t
FROM track tr CROSS JOIN episode e LEFT JOIN status_names s ON s.status = tr.status;

CREATE VIEW events_t AS
SELECT ev.tick,
       ev.tick * e.dt_ns / 1e9            AS t,
       ev.type,
       'o' || ev.object_id                AS object,
       'o' || ev.other_id                 AS other
FROM events ev CROSS JOIN episode e;

CREATE VIEW keyframes_t AS
SELECT k.tick, k.tick * e.dt_ns / 1e9 AS t, length(k.state) AS bytes
FROM keyframes k CROSS JOIN episode e;

CREATE VIEW input_chunks_t AS
SELECT c.first_tick,
       c.first_tick + c.tick_count - 1    AS last_tick,
       c.tick_count,
       c.first_tick * e.dt_ns / 1e9       AS first_t,
       length(c.records)                  AS bytes
FROM input_chunks c CROSS JOIN episode e;
