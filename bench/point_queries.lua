-- wrk script: "where was oN at t" for random objects at random times.
-- SIMRIP_T_LATEST bounds t; SIMRIP_GRID=1 keeps t on the 0.1 s track grid.
local latest = tonumber(os.getenv("SIMRIP_T_LATEST"))
local grid = os.getenv("SIMRIP_GRID") == "1"
math.randomseed(7)

request = function()
  local id = math.random(1, 20)
  local t
  if grid then
    t = math.random(1, math.floor(latest * 10)) / 10
  else
    t = math.random(0, math.floor(latest * 100)) / 100
  end
  return wrk.format("GET", string.format("/v1/objects/o%d?t=%.2f", id, t))
end
