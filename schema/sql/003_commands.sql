-- SimRip — episode schema version 3: the command log. Every command the robot took up (from a
-- client, or from a replay of this log), with the tick it took effect in, so the same scene,
-- seed and log re-run the same episode (simrip record --replay). Applied by
-- schema/migrations.cpp, which then sets PRAGMA user_version = 3. Older files have no log.

-- seq: 1, 2, 3, ... in the order the robot took the commands up.
-- tick: the tick whose plant steps the command started in (a stop: halted the robot in).
-- command: the command as carried out, JSON, its objects resolved to where the model held them.
-- end_tick, outcome: the model's tick whose input told of its end, and how it ended (JSON:
-- succeeded, reason, object, weight, t_start, t_end, or refused with a code); NULL while running.
CREATE TABLE commands (
  seq      INTEGER PRIMARY KEY CHECK (seq > 0),
  tick     INTEGER NOT NULL CHECK (tick > 0),
  action   TEXT    NOT NULL,
  command  TEXT    NOT NULL,
  end_tick INTEGER,
  outcome  TEXT
);

-- The log for analysts, in seconds, with whether each command succeeded.
CREATE VIEW commands_t AS
SELECT c.seq, c.tick, c.tick * e.dt_ns / 1e9 AS t, c.action, c.command,
       c.end_tick, c.end_tick * e.dt_ns / 1e9 AS end_t,
       json_extract(c.outcome, '$.succeeded') AS succeeded,
       json_extract(c.outcome, '$.reason')    AS reason,
       c.outcome
FROM commands c, episode e;
