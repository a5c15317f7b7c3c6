// SimRip — the inspector's client of the server's API: JSON and PNG requests that turn an error
// answer ({"error":{"code","message"}}) into an ApiError, and a "latest wins" request slot.

//! An answer the server refused, with its error code ("not_yet_seen") and message.
export class ApiError extends Error {
  constructor(status, code, message) {
    super(message);
    this.status = status;
    this.code = code;
  }
}

//! "/v1/objects" with { t: 2, episode: "ep" } → "/v1/objects?t=2&episode=ep".
export function apiUrl(path, params) {
  const query = new URLSearchParams();
  for (const [name, value] of Object.entries(params)) {
    if (value !== undefined && value !== null) query.set(name, String(value));
  }
  const text = query.toString();
  return text ? `${path}?${text}` : path;
}

async function refusal(response) {
  try {
    const body = await response.json();
    return new ApiError(response.status, body.error.code, body.error.message);
  } catch {
    return new ApiError(response.status, "http_" + response.status, `${response.url}: HTTP ${response.status}`);
  }
}

export async function getJson(url) {
  const response = await fetch(url);
  if (!response.ok) throw await refusal(response);
  return response.json();
}

//! A PNG as a Blob (so a refusal's message can be shown instead of a broken image).
export async function getImage(url) {
  const response = await fetch(url);
  if (!response.ok) throw await refusal(response);
  return response.blob();
}

//! Runs at most one request at a time; asking while one is in flight keeps only the newest
//! ask, run when the current one ends. `run(key)` returns a promise; `show(key, result)` and
//! `fail(key, error)` see only answers that are still the newest asked for; `changed()` hears
//! of every start and end, so a caller can tell when nothing is in flight.
export class LatestWins {
  constructor({ run, show, fail, changed }) {
    Object.assign(this, { run, show, fail, changed });
    this.busy = false;
    this.pending = null;
    this.newest = null;
  }

  get idle() {
    return !this.busy && this.pending === null;
  }

  ask(key) {
    this.newest = key;
    if (this.busy) this.pending = key;
    else this.start(key);
    this.changed();
  }

  async start(key) {
    this.busy = true;
    try {
      const result = await this.run(key);
      if (key === this.newest) this.show(key, result);
    } catch (error) {
      if (key === this.newest) this.fail(key, error);
    }
    this.busy = false;
    const next = this.pending;
    this.pending = null;
    if (next !== null) this.start(next);
    this.changed();
  }
}
