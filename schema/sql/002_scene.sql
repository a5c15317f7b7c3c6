-- SimRip — episode schema version 2: the tabletop an episode was recorded on, for a library
-- of episodes to describe each one. Applied by schema/migrations.cpp, which then sets
-- PRAGMA user_version = 2. Version-1 files keep no such columns; readers take them as NULL.

-- scene: the tabletop as scene-file JSON, NULL when the episode has none (scripted scenarios).
-- scene_file: the scene file's name when recorded with --scene, else NULL.
ALTER TABLE episode ADD COLUMN scene TEXT;
ALTER TABLE episode ADD COLUMN scene_file TEXT;

-- A view's columns are fixed when it is created: recreate it to show the new ones. The old
-- columns keep their order; duration_s names latest_t for readers of a library.
DROP VIEW episode_t;
CREATE VIEW episode_t AS
SELECT episode_id, scenario, seed, software_version, started_at,
       dt_ns / 1e9                        AS dt_s,
       keyframe_period,
       track_period,
       latest_tick,
       latest_tick * dt_ns / 1e9          AS latest_t,
       finished,
       length(model)                      AS model_bytes,
       latest_tick * dt_ns / 1e9          AS duration_s,
       scene_file,
       scene
FROM episode;
