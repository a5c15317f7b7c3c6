-- wrk script: the mixed questions clients ask a recording server — where was an object,
-- the whole world, relations, a small render, events, a short what-if — at random past times.
-- t is drawn from [SIMRIP_T_FIRST, SIMRIP_T_LATEST]; SIMRIP_IDS lists object ids ("o1,o2");
-- SIMRIP_ONLY picks one kind of question.
local first = tonumber(os.getenv("SIMRIP_T_FIRST"))
local latest = tonumber(os.getenv("SIMRIP_T_LATEST"))
local ids = {}
for id in string.gmatch(os.getenv("SIMRIP_IDS"), "[^,]+") do ids[#ids + 1] = id end
local only = os.getenv("SIMRIP_ONLY") or ""
local threads = {}

local function past_t() return math.random(math.ceil(first * 100), math.floor(latest * 100)) / 100 end
local function any_id() return ids[math.random(1, #ids)] end

local kinds = {
  health = function() return wrk.format("GET", "/v1/health") end,
  object = function() return wrk.format("GET", string.format("/v1/objects/%s?t=%.2f", any_id(), past_t())) end,
  world = function() return wrk.format("GET", string.format("/v1/world?t=%.2f", past_t())) end,
  relations = function()
    return wrk.format("GET", string.format("/v1/relations?t=%.2f&viewer=user&relation=left_of&ref=viewer", past_t()))
  end,
  render = function()
    return wrk.format("GET", string.format("/v1/render?t=%.2f&viewer=top&width=320&height=240", past_t()))
  end,
  events = function() return wrk.format("GET", string.format("/v1/events?from=0&to=%.2f", past_t())) end,
  simulate = function()
    local body = string.format('{"t":%.2f,"horizon":1.0,"changes":[{"action":"push","object":"%s","velocity":[0.2,0,0]}]}',
                               past_t(), any_id())
    return wrk.format("POST", "/v1/simulate", {["Content-Type"] = "application/json"}, body)
  end,
}
local order = {"object", "object", "object", "world", "relations", "relations", "render", "events", "simulate"}

setup = function(thread)
  threads[#threads + 1] = thread
  thread:set("id", #threads)  -- each thread its own sequence, the same every run
end
init = function() math.randomseed(7 + id); failures = 0 end

request = function()
  if only ~= "" then return kinds[only]() end
  return kinds[order[math.random(1, #order)]]()
end

response = function(status) if status >= 400 then failures = failures + 1 end end

done = function()
  local total = 0
  for _, thread in ipairs(threads) do total = total + (thread:get("failures") or 0) end
  io.write(string.format("failed responses (4xx/5xx): %d\n", total))
end
