-- Tests of the LuaJIT binding over the real shared library.
-- Run from anywhere: luajit bindings/lua/tests/test_coil.lua
local here = debug.getinfo(1, "S").source:sub(2):match("^(.*)/[^/]*$") or "."
package.path = here .. "/../?.lua;" .. package.path
local coil = require "coil"

local DEMO = here .. "/../../../examples/demo/task1_demo.txt"
local REPO_HEADER = here .. "/../../../include/coil/coil.h"

local failures, count = 0, 0
local function test(name, fn)
  count = count + 1
  local ok, err = xpcall(fn, function(e) return debug.traceback(tostring(e), 2) end)
  if ok then
    print("ok   " .. name)
  else
    failures = failures + 1
    print("FAIL " .. name .. "\n" .. err)
  end
end

local function eq(a, b, what)
  if a ~= b then
    error(("%s: expected %s, got %s"):format(what or "value", tostring(b), tostring(a)), 2)
  end
end

local function raises(status, fn, ...)
  local ok, e = pcall(fn, ...)
  if ok then error("expected an error " .. tostring(coil.STATUS_NAME[status]), 2) end
  if not coil.is_error(e) then error("not a coil.Error: " .. tostring(e), 2) end
  eq(e.status, status, "status")
  return e
end

local function task1()
  return coil.new{
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
  }
end

local function feed_demo(learner, offset)
  for line in io.lines(DEMO) do
    local t, r, m, b = line:match("^(%S+)%s+(%S+)%s+(%S+)%s+(%S+)%s*$")
    if t and not line:find("^#") then
      learner:push("rotation", tonumber(r))
      learner:push("motion", tonumber(m))
      learner:push("bearing", tonumber(b))
      learner:step(tonumber(t) + (offset or 0))
    end
  end
end

local function read(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read("*a")
  f:close()
  return s
end

test("the cdef is the header's COIL_CDEF block", function()
  local header = assert(read(coil.header_path))
  eq(coil.cdef, coil.extract_cdef(header), "cdef")
  assert(coil.cdef:find("coil_create", 1, true))
  assert(not coil.cdef:find("COIL_API", 1, true))
  local repo = read(REPO_HEADER)
  if repo and coil.extract_cdef(repo) ~= coil.cdef then
    error("the header loaded (" .. coil.header_path .. ") is not the source tree's " ..
          REPO_HEADER .. ": install the current tree or set COIL_HEADER")
  end
end)

test("every declared function resolves in the library", function()
  local n = 0
  for name in coil.cdef:gmatch("(coil_[%w_]+)%s*%(") do
    if not name:find("_fn$") then
      assert(pcall(function() return coil.lib[name] end), "missing symbol " .. name)
      n = n + 1
    end
  end
  assert(n > 20, "too few functions found: " .. n)
end)

test("constants come from the header", function()
  eq(coil.STATUS.OK, 0)
  eq(coil.STATUS.BAD_VALUE, -6)
  eq(coil.OUTCOME.MATCHED, 1)
  eq(coil.BEARING.NONE, 100)
  eq(coil.ROLE.SEGMENT, 1)
  eq(coil.STATUS_NAME[-8], "BUFFER_TOO_SMALL")
end)

test("version", function()
  eq(math.floor(coil.version() / 10000), 1)
  assert(coil.version_string():match("^1%.%d+%.%d+"))
end)

test("config defaults come from the library", function()
  local d = coil.default_config()
  eq(d.stm_capacity, 25, "stm_capacity")
  eq(d.kappa, nil, "kappa is experimental, not a stable field")
  eq(d.experimental.kappa, 1, "experimental kappa")
  eq(d.experimental.item_prototype, coil.PROTOTYPE.SEED, "experimental item_prototype")
  local ok, e = pcall(coil.new, {}, { no_such_field = 1 })  -- a Lua error, not a coil.Error
  assert(not ok and tostring(e):find("no config field"), tostring(e))
end)

test("create failure carries coil_error_get", function()
  local e = raises(coil.STATUS.INVALID_ARGUMENT, coil.new, {
    coil.action("", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("p", { 0, 1 }, { initial = 0 }),
  })
  assert(#e.message > 0, "empty message")
  assert(tostring(e):find(e.message, 1, true))
  assert(tostring(e):find("coil_create", 1, true))
end)

test("channels", function()
  local l = task1()
  eq(#l.channels, 3)
  eq(l.channels[1].name, "rotation")
  eq(l.channels[3].kind, coil.KIND.PERCEPTION)
  eq(l.channels[3].labels[4], 100)
  eq(l:channel_index("motion"), 2)
  raises(coil.STATUS.UNKNOWN_CHANNEL, l.channel_index, l, "nope")
  eq(l.action_names[2], "motion")
  eq(l.perception_names[1], "bearing")
  l:close()
end)

test("push and step errors", function()
  local l = task1()
  local e = raises(coil.STATUS.BAD_VALUE, l.push, l, "rotation", 0.5)
  eq(e.message, l:last_error(), "message")
  assert(#e.message > 0)
  raises(coil.STATUS.UNKNOWN_CHANNEL, l.push, l, 17, 0)
  raises(coil.STATUS.UNKNOWN_CHANNEL, l.push, l, "nope", 0)
  eq(l:step(0).outcome, coil.OUTCOME.NONE, "observe-mode outcome")
  raises(coil.STATUS.TIMESTAMP, l.step, l, 0)
  raises(coil.STATUS.TIMESTAMP, l.step, l, 0 / 0)
  l:close()
end)

test("experimental knobs", function()
  local l = coil.new({
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { initial = 100 }),
  }, { experimental = { kappa = 2, mi_smoothing = coil.SMOOTHING.SUPPORT } })
  l:close()
  local e = raises(coil.STATUS.INVALID_ARGUMENT, coil.new, {
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { initial = 100 }),
  }, { experimental = { item_prototype = 7 } })
  assert(e.message:find("COIL_EXPERIMENTAL_ITEM_PROTOTYPE", 1, true), e.message)
  local ok, err = pcall(coil.new, {}, { experimental = { no_such_knob = 1 } })
  assert(not ok and tostring(err):find("no experimental knob"), tostring(err))
end)

test("label names", function()
  local l = coil.new{
    coil.action("rotation", { -1, 0, 1 }, { rest = 0, label_names = { "ccw", "none", "cw" } }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { initial = 100 }),
  }
  eq(l.channels[1].label_names[3], "cw", "label name")
  eq(l.channels[2].label_names, nil, "no label names")
  l:close()
end)

test("clock restart", function()
  local l = task1()
  feed_demo(l)
  local e = raises(coil.STATUS.TIMESTAMP, l.step, l, 0)
  assert(e.message:find("coil_clock_reset", 1, true), e.message)
  l:reset_clock()
  l:step(0)
  l:set_mode(coil.MODE.ACT)  -- restarts it too
  l:step(0)
  eq(l:stats().clock_resets, 2, "clock_resets")
  l:close()
end)

test("mode", function()
  local l = task1()
  eq(l:mode(), coil.MODE.OBSERVE)
  l:set_mode(coil.MODE.ACT)
  eq(l:mode(), coil.MODE.ACT)
  raises(coil.STATUS.INVALID_ARGUMENT, l.set_mode, l, 7)
  l:close()
end)

test("policy, query and items after the demonstration", function()
  local l = task1()
  feed_demo(l)
  l:set_mode(coil.MODE.ACT)
  local policy = l:policy()
  eq(#policy, 4, "rows")
  local expect = { -1, 0, 1, 100 }
  for i, row in ipairs(policy) do
    eq(row.perception.bearing, expect[i], "row order")
    local d = l:query{ row.perception.bearing }
    eq(d.actions.rotation, row.actions.rotation, "query = policy (rotation)")
    eq(d.actions.motion, row.actions.motion, "query = policy (motion)")
    eq(d.item_id, row.item_id, "item")
    eq(l:query{ bearing = row.perception.bearing }.item_id, row.item_id, "by name")
  end
  raises(coil.STATUS.WRONG_LENGTH, l.query, l, { 0, 0 })
  raises(coil.STATUS.BAD_VALUE, l.query, l, { 0.5 })
  local items = l:items()
  eq(#items, l:item_count(), "item count")
  for _, it in ipairs(items) do
    for _, name in ipairs(it.a_span) do assert(name == "rotation" or name == "motion") end
    for _, name in ipairs(it.p_span) do eq(name, "bearing") end
    assert(tostring(it):find("^Item%("))
  end
  raises(coil.STATUS.OUT_OF_RANGE, l.item, l, #items + 1)
  for _, it in ipairs(items) do
    assert(it.id >= 1, "ids start at 1")
    eq(l:find_item(it.id).support, it.support, "find_item")
  end
  raises(coil.STATUS.NOT_FOUND, l.find_item, l, coil.NO_ITEM)
  assert(l:stats().ticks > 0)
  l:push("bearing", 100)
  local d = l:step(1000)
  assert(d.outcome ~= coil.OUTCOME.NONE, "act mode decides")
  assert(d.actions.rotation ~= nil and d.actions.motion ~= nil)
  l:close()
end)

test("close and garbage collection", function()
  local l = task1()
  l:close()
  l:close()
  assert(l:is_closed())
  assert(not pcall(l.step, l, 1))
  eq(tostring(l), "coil.Coil(closed)")
  for _ = 1, 200 do task1() end  -- dropped: ffi.gc destroys them
  collectgarbage()
  collectgarbage()
  assert(coil.memory_estimate({
    coil.action("a", { 0, 1 }, { rest = 0 }), coil.perception("p", { 0, 1 }, { initial = 0 }),
  }) > 0)
end)

test("log callback (and no 'bad callback' from JIT-compiled loops)", function()
  local seen = 0
  local l = coil.new({
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
  }, nil, { log = function(level, message)
    assert(type(level) == "number" and type(message) == "string")
    seen = seen + 1
  end, log_level = coil.LOG.DEBUG })
  for i = 0, 2 do feed_demo(l, 100 * i) end  -- long enough for the loops to get compiled
  l:set_mode(coil.MODE.ACT)
  l:close()
  assert(seen >= 0)
end)

test("feature helpers", function()
  assert(math.abs(coil.wrap_angle(3 * math.pi) - math.pi) < 1e-12)
  eq(coil.turn(0, -0.5, 0.1, 0.1), 1, "clockwise")
  eq(coil.turn(0, 0.5, 0.1, 0.1), -1, "anticlockwise")
  eq(coil.motion(1, 0, 1, 0, 0.01, 0.5), 1, "forward")
  local cone = { half_angle = 1, ahead_half_angle = 0.1 }
  local label, index = coil.bearing(0, 0, 0, { { 10, 0 } }, cone)
  eq(label, coil.BEARING.AHEAD)
  eq(index, 1)
  label, index = coil.bearing(0, 0, 0, { { 10, -5 } }, cone)
  eq(label, coil.BEARING.CLOCKWISE)
  label, index = coil.bearing(0, 0, 0, {}, cone)
  eq(label, coil.BEARING.NONE)
  eq(index, nil)
end)

print(("%d tests, %d failed"):format(count, failures))
os.exit(failures == 0 and 0 or 1)
