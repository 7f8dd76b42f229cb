-- Per-tick overhead of the LuaJIT binding, in one run: each tick three
-- pushes and a step (observe mode, then act mode after the Task 1
-- demonstration), through learner:push/step, through the same C functions
-- called straight through the FFI (a decision struct made once), and, with
-- a third argument (bindings/bench/c_tick.c built), in C.  Each round runs
-- both, back to back, in alternating order; the ratio is the median of the
-- rounds' ratios, the ns per tick the fastest round's.
--
--   luajit bindings/lua/bench/overhead.lua [LIBRARY] [TICKS] [C_TICK]
local here = debug.getinfo(1, "S").source:sub(2):match("^(.*)/[^/]*$") or "."
package.path = here .. "/../?.lua;" .. package.path
local ffi = require("ffi")
local coil = require("coil").load(arg[1] ~= "" and arg[1] or nil)
local TICKS, ROUNDS = tonumber(arg[2]) or 600, 41
local DEMO = here .. "/../../../examples/demo/task1_demo.txt"

ffi.cdef("int clock_gettime(int clk, struct timespec_ *ts); struct timespec_ { long sec; long nsec; };")
local ts = ffi.new("struct timespec_")
local function now()
  ffi.C.clock_gettime(1, ts)  -- CLOCK_MONOTONIC
  return tonumber(ts.sec) * 1e9 + tonumber(ts.nsec)
end

local demo = {}
for line in io.lines(DEMO) do
  local t, r, m, b = line:match("^(%S+)%s+(%S+)%s+(%S+)%s+(%S+)%s*$")
  if t and not line:find("^#") then demo[#demo + 1] = { tonumber(t), tonumber(r), tonumber(m), tonumber(b) } end
end

local c = {}
if arg[3] then
  local p = assert(io.popen(("%q %q %d %d"):format(arg[3], DEMO, TICKS, ROUNDS)))
  for mode, ns in p:read("*a"):gmatch("(%a+) (%d+)") do c[mode] = tonumber(ns) end
  p:close()
end

local function task1()
  return coil.new{
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
  }
end

local function median(xs)
  local s = {}
  for i, x in ipairs(xs) do s[i] = x end
  table.sort(s)
  return s[math.floor(#s / 2) + 1]
end

local lib = coil.lib
for _, mode in ipairs({ "observe", "act" }) do
  local binding, raw = task1(), task1()
  if mode == "act" then
    for _, l in ipairs({ binding, raw }) do
      for _, d in ipairs(demo) do
        l:push(1, d[2]); l:push(2, d[3]); l:push(3, d[4]); l:step(d[1])
      end
      l:set_mode(coil.MODE.ACT)
    end
  end
  local h = raw:handle()
  local actions = ffi.new("double[2]")
  local decision = ffi.new("coil_decision", { ffi.sizeof("coil_decision"), 0, 0, 0, 0, actions, 2, 0 })
  local clock = { binding = 1000, raw = 1000 }
  local runs = {
    binding = function()
      local t = clock.binding
      for i = 1, TICKS do
        local d = demo[(i - 1) % #demo + 1]
        t = t + 0.1
        binding:push("rotation", d[2]); binding:push("motion", d[3]); binding:push("bearing", d[4])
        binding:step(t)
      end
      clock.binding = t
    end,
    raw = function()
      local t = clock.raw
      for i = 1, TICKS do
        local d = demo[(i - 1) % #demo + 1]
        t = t + 0.1
        if lib.coil_channel_push(h, 0, d[2]) ~= 0 or lib.coil_channel_push(h, 1, d[3]) ~= 0 or
           lib.coil_channel_push(h, 2, d[4]) ~= 0 or lib.coil_step(h, t, decision) ~= 0 then
          error(ffi.string(lib.coil_error_get(h)))
        end
      end
      clock.raw = t
    end,
  }
  local samples = { binding = {}, raw = {} }
  for r = 1, ROUNDS do
    local order = (r % 2 == 0) and { "binding", "raw" } or { "raw", "binding" }
    for _, name in ipairs(order) do
      local start = now()
      runs[name]()
      local list = samples[name]
      list[#list + 1] = (now() - start) / TICKS
    end
  end
  local ratios = {}
  for i = 1, ROUNDS do ratios[i] = samples.binding[i] / samples.raw[i] end
  local b, k = math.min(unpack(samples.binding)), math.min(unpack(samples.raw))
  local line = ("%-7s push x3 + step: binding %6.0f ns/tick, raw ffi %6.0f ns/tick, ratio %.2f"):format(
    mode, b, k, median(ratios))
  if c[mode] then line = line .. ("; C %.0f ns/tick: binding - C = %.0f ns/tick"):format(c[mode], b - c[mode]) end
  print(line)
  binding:close()
  raw:close()
end
