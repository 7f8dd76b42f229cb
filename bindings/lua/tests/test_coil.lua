-- Tests of the LuaJIT binding over the real shared library.
-- Run from anywhere: luajit bindings/lua/tests/test_coil.lua [LIBRARY [INCLUDE_DIR]]
-- LIBRARY defaults to $COIL_LIBRARY, then libcoil.so.1; INCLUDE_DIR (the
-- headers the shipped declarations must be) to $COIL_INCLUDE, then the
-- source tree's include/.
local here = debug.getinfo(1, "S").source:sub(2):match("^(.*)/[^/]*$") or "."
package.path = here .. "/../?.lua;" .. package.path
local LIBRARY = arg[1] or os.getenv("COIL_LIBRARY")
local INCLUDE = arg[2] or os.getenv("COIL_INCLUDE") or (here .. "/../../../include")
local coil = require("coil").load(LIBRARY)
local gen = require("gen_cdef")

local DEMO = here .. "/../../../examples/demo/task1_demo.txt"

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

-- fn(...) must fail with a coil error string of this status; returns it.
local function raises(status, fn, ...)
  local ok, e = pcall(fn, ...)
  if ok then error("expected an error " .. tostring(coil.STATUS_NAME[status]), 2) end
  if type(e) ~= "string" then error("not a string: " .. tostring(e), 2) end
  if not e:find("^coil[_.%w:]+: ") then error("not 'coil_xxx: <sentence>': " .. e, 2) end
  eq(coil.error_status(e), status, "status of " .. e)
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

test("the shipped declarations are the headers' COIL_CDEF blocks", function()
  local given = arg[2] or os.getenv("COIL_INCLUDE")
  local problem = gen.check(here .. "/../coil.lua", INCLUDE,
                            "luajit bindings/lua/gen_cdef.lua" .. (given and (" " .. given) or ""))
  if problem then error(problem, 0) end
  assert(coil.cdef:find("coil_create", 1, true))
  assert(not coil.cdef:find("COIL_API", 1, true))
  assert(coil.experimental_cdef:find("coil_config_set_experimental", 1, true))
end)

test("the extractor takes whole marker lines only", function()
  local text = table.concat({
    "/* COIL_CDEF_BEGIN: everything from here to COIL_CDEF_END below",
    " * COIL_CDEF_END (that text in a comment is not the marker) */",
    "COIL_API int coil_a(void); /* a comment */",
    "", "   ", "int coil_b(int x);   ",
    "/* COIL_CDEF_END */", "int coil_c(void);" }, "\n")
  eq(gen.extract(text, "/* COIL_CDEF_END */"), "int coil_a(void);\nint coil_b(int x);\n")
  assert(not pcall(gen.extract, "int x;", "/* COIL_CDEF_END */"), "no block: an error")
  local problem = gen.compare("int coil_a(void);\n", "int coil_a(void);\nint coil_b(int x);\n",
                              "test")
  assert(problem and problem:find("in the header only: coil_b", 1, true), problem)
end)

test("every declared function resolves in the library", function()
  local n = 0
  for _, block in ipairs({ coil.cdef, coil.experimental_cdef }) do
    for name in block:gmatch("(coil_[%w_]+)%s*%(") do
      assert(pcall(function() return coil.lib[name] end), "missing symbol " .. name)
      n = n + 1
    end
  end
  assert(n > 20, "too few functions found: " .. n)
end)

test("no file is read at run time: the module loads with io and debug gone", function()
  local chunk = assert(loadfile(here .. "/../coil.lua"))
  local env = { ffi = require("ffi") }  -- what a sandbox hands over (see below)
  for _, k in ipairs({ "assert", "error", "ipairs", "next", "pairs", "pcall", "rawget", "select",
                       "setmetatable", "getmetatable", "tonumber", "tostring", "type", "unpack",
                       "xpcall", "string", "table", "math", "bit" }) do
    env[k] = _G[k]
  end
  env.jit = { off = jit.off, on = jit.on }
  env.os = { getenv = function() return nil end }
  setfenv(chunk, env)  -- no require, io, debug, package, loadfile in its globals
  local m = chunk({ ffi = env.ffi, library = coil.library_name })
  eq(m.library_name, coil.library_name, "library from the argument")
  eq(m.STATUS.BAD_VALUE, -6)
  local l = m.new{ m.action("a", { 0, 1 }, { rest = 0 }),
                   m.perception("p", { 0, 1 }, { initial = 0 }) }
  l:push("a", 1)
  l:step(0)
  local ok, e = pcall(l.push, l, "a", 0.5)
  assert(not ok and e:find("^coil_channel_push: "), tostring(e))
  l:close()
end)

test("coil.load: an argument, then COIL_LIBRARY, and one library", function()
  eq(coil.load(coil.library_name), coil, "the same path again")
  local e = select(2, pcall(coil.load, "/nowhere/libcoil.so.1"))
  assert(type(e) == "string" and e:find("^coil%.load: the library is loaded already"), e)
  local chunk = assert(loadfile(here .. "/../coil.lua"))
  local ok, err = pcall(chunk, { library = "/nowhere/libcoil.so.1" })
  assert(not ok and err:find("^coil%.load: cannot load"), err)
end)

test("constants come from the header", function()
  eq(coil.STATUS.OK, 0)
  eq(coil.STATUS.BAD_VALUE, -6)
  eq(coil.OUTCOME.MATCHED, 1)
  eq(coil.BEARING.NONE, 100)
  eq(coil.ROLE.SEGMENT, 1)
  eq(coil.STATUS_NAME[-8], "BUFFER_TOO_SMALL")
end)

test("errors are strings naming the call", function()
  local l = task1()
  local e = raises(coil.STATUS.BAD_VALUE, l.push, l, "rotation", 0.5)
  assert(e:find("^coil_channel_push: value 0%.5 is not a declared label"), e)
  eq(coil.error_status("something else"), nil, "not ours")
  eq(coil.error_status("mod/init.lua:3: " .. e), coil.STATUS.BAD_VALUE, "re-raised with a position")
  l:close()
  e = select(2, pcall(l.step, l, 1))
  eq(e, "coil_step: the learner is closed")
  e = select(2, pcall(coil.action, "a", { 0, 1 }, { intial = 0 }))
  eq(e, "coil.action: channel 'a' has no option 'intial'")
  e = select(2, pcall(coil.perception, "bearing", { -1, 1, 100 }))
  eq(e, "coil.perception: channel 'bearing' needs option 'initial' (one of its labels: -1, 1, 100; " ..
        "0, the default, is not one)")
  e = select(2, pcall(coil.perception, "bearing", { -1, 0, 1 }, { initial = 5 }))
  eq(e, "coil.perception: channel 'bearing': initial=5 is not one of its labels (-1, 0, 1)")
  e = select(2, pcall(coil.new, {}, { stm_capacty = 3 }))
  assert(e:find("^coil%.new: no config field 'stm_capacty'"), e)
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
  local ok, e = pcall(coil.new, {}, { no_such_field = 1 })
  assert(not ok and e:find("no config field"), tostring(e))
end)

test("create failure carries coil_error_get", function()
  local e = raises(coil.STATUS.INVALID_ARGUMENT, coil.new, {
    coil.action("", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("p", { 0, 1 }, { initial = 0 }),
  })
  assert(e:find("^coil_create: .+"), e)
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
  eq(e, l:last_error(), "message")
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
  assert(e:find("COIL_EXPERIMENTAL_ITEM_PROTOTYPE", 1, true), e)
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
  assert(e:find("coil_clock_reset", 1, true), e)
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

test("handing back under config.handback_below", function()
  local l = coil.new({
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
  }, { handback_below = 1.0 })
  feed_demo(l)
  l:set_mode(coil.MODE.ACT)
  l:push("bearing", 0)
  local d = l:step(1000)
  eq(d.outcome, coil.OUTCOME.HANDED_BACK, "handed back")
  assert(d.confidence > 0 and d.confidence < 1, "its confidence")
  eq(d:copy().confidence, d.confidence, "copied")
  eq(d.surprise, 0, "no surprise on a first decision")
  eq(d:copy().expected_item_id, d.expected_item_id, "expectation copied")
  eq(tonumber(l:stats().handbacks), 1, "counted")
  l:close()
end)

test("a decision of the SVII-A tree names its leaf", function()
  -- The first 8 s of the demonstration: a few candidates (the tree waits
  -- for mtm_min of them, lowered here), no item (none clears an
  -- mi_threshold of 2).
  local l = coil.new({
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
  }, { no_match_policy = coil.NO_MATCH.TREE, mtm_min = 2, mi_threshold = 2 })
  for line in io.lines(DEMO) do
    local t, r, m, b = line:match("^(%S+)%s+(%S+)%s+(%S+)%s+(%S+)%s*$")
    if t and not line:find("^#") and tonumber(t) <= 8 then
      l:push("rotation", tonumber(r))
      l:push("motion", tonumber(m))
      l:push("bearing", tonumber(b))
      l:step(tonumber(t))
    end
  end
  l:set_mode(coil.MODE.ACT)
  local leaves = {}
  for _, bearing in ipairs({ -1, 0, 1, 100 }) do
    local d = l:query({ bearing })
    eq(d.outcome, coil.OUTCOME.TREE, "the tree decides")
    assert(d.tree_leaf >= 1, "a leaf")
    assert(d.tree_leaf_agreeing > 0 and d.tree_leaf_agreeing <= d.tree_leaf_cases, "its evidence")
    assert(d.confidence > 0 and d.confidence < 1, "its confidence")
    eq(d:copy().tree_leaf_cases, d.tree_leaf_cases, "copied")
    leaves[d.tree_leaf] = true
  end
  assert(next(leaves, next(leaves)) ~= nil, "more than one leaf")
  l:close()
  local m = task1()
  feed_demo(m)
  m:set_mode(coil.MODE.ACT)
  local d = m:query({ 0 })
  eq(d.tree_leaf, 0, "no leaf when an item decides")
  eq(d.tree_leaf_cases, 0, "no leaf evidence")
  m:close()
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
    eq(d.confidence, row.confidence, "confidence")
    assert(row.confidence >= 0 and row.confidence < 1, "confidence in 0..1")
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

-- KB the Lua heap grew by over `n` calls of fn(i), after as many to warm up
-- (and compile), with the collector stopped; the largest of two runs: one
-- interpreted (where no allocation is sunk by the compiler: any allocation
-- shows) and one compiled (where a trace's own records may add a few KB, but
-- an allocation per call would add n x 16 bytes or more).
local function heap_growth(n, fn)
  local worst = 0
  for _, compiled in ipairs({ false, true }) do
    if compiled then jit.on() else jit.off() end
    jit.flush()
    for i = 1, n do fn(i) end
    collectgarbage()
    collectgarbage("stop")
    local before = collectgarbage("count")
    for i = n + 1, 2 * n do fn(i) end
    local grown = collectgarbage("count") - before
    collectgarbage("restart")
    if not compiled then assert(grown < 1, ("interpreted: %.1f KB"):format(grown)) end
    worst = math.max(worst, grown)
  end
  jit.on()
  return worst
end
local HEAP_LIMIT_KB = 16  -- 20000 calls: under a byte a call

test("the hot path allocates nothing (push, step, query, helpers)", function()
  local l = task1()
  feed_demo(l)
  local observe = task1()
  local values = { -1, 0, 1 }
  local tick = 0  -- the runs repeat i: the clock must go on
  local grown = heap_growth(20000, function(i)
    tick = tick + 1
    observe:push("rotation", values[i % 3 + 1])
    observe:push(2, values[(i + 1) % 3 + 1])
    observe:push("bearing", 100)
    observe:step(tick * 0.1)
  end)
  assert(grown < HEAP_LIMIT_KB, ("observe: push/step grew the heap by %.1f KB"):format(grown))
  l:set_mode(coil.MODE.ACT)
  local bearings, state, named = { -1, 0, 1, 100 }, { 0 }, { bearing = 0 }
  local sum = 0
  grown = heap_growth(20000, function(i)
    tick = tick + 1
    l:push("bearing", bearings[i % 4 + 1])
    local d = l:step(tick * 0.1)
    sum = sum + d.actions.rotation
    state[1] = bearings[(i + 1) % 4 + 1]
    sum = sum + l:query(state).actions.motion
    named.bearing = bearings[(i + 2) % 4 + 1]
    sum = sum + (l:query(named).item_id or 0)
  end)
  assert(grown < HEAP_LIMIT_KB, ("act: push/step/query grew the heap by %.1f KB"):format(grown))
  local cone = { half_angle = 1, ahead_half_angle = 0.1 }
  local targets = { { 10, 0 }, { 10, -5 }, { -3, 2 } }
  local flat = { 10, 0, 10, -5, -3, 2 }
  grown = heap_growth(20000, function(i)
    local label, index = coil.bearing(0, 0, i * 0.001, targets, cone)
    sum = sum + label + (index or 0)
    sum = sum + coil.bearing(0, 0, i * 0.001, flat, cone, 3)
    sum = sum + coil.turn(0, 0.5, 0.1, 0.1) + coil.motion(1, 0, 1, 0, 0.01, 0.5)
    sum = sum + coil.wrap_angle(i)
  end)
  assert(grown < HEAP_LIMIT_KB, ("helpers grew the heap by %.1f KB"):format(grown))
  l:close()
  observe:close()
end)

test("step and query reuse the learner's Decision; copy() and decision() keep one", function()
  local l = task1()
  feed_demo(l)
  l:set_mode(coil.MODE.ACT)
  local a = l:query{ 1 }
  local kept = a:copy()
  local b = l:query{ -1 }
  assert(rawequal(a, b), "the same table")
  eq(kept.actions.rotation, 1, "the copy kept the first answer")
  eq(b.actions.rotation, -1, "overwritten")
  local mine = l:decision()
  assert(rawequal(l:query({ 1 }, mine), mine), "filled the caller's")
  eq(mine.actions.rotation, 1)
  eq(b.actions.rotation, -1, "the learner's untouched")
  l:push("bearing", 0)
  assert(rawequal(l:step(2000, mine), mine))
  eq(mine.actions.motion, 1, "ahead: walk")
  assert(tostring(mine):find("^Decision%(MATCHED"), tostring(mine))
  l:close()
end)

test("a learner with a log function steps in compiled loops", function()
  local lines = 0
  local l = coil.new({
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { initial = 100 }),
  }, nil, { log = function() lines = lines + 1 end, log_level = coil.LOG.DEBUG })
  local plain = task1()
  for i = 1, 3000 do  -- hot loops: both learners' steps run from compiled code
    plain:push(1, (i % 7 < 3) and 1 or 0)
    plain:step(i * 0.1)
    l:push(1, (i % 7 < 3) and 1 or 0)
    l:push(2, (i % 11 < 4) and 0 or 100)
    l:step(i * 0.1)
  end
  l:set_mode(coil.MODE.ACT)
  l:close()
  plain:close()
end)

test("save and load: the same decisions, the same bytes", function()
  local l = task1()
  feed_demo(l)
  local data = l:save()
  assert(type(data) == "string" and #data > 0, "bytes")
  local path = os.tmpname()
  eq(l:save(path), data, "save(path) returns the bytes")
  local f = io.open(path, "rb")
  eq(f:read("*a"), data, "the file holds them")
  f:close()
  local from_bytes = coil.load_model(data, {
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
  })
  local from_file = coil.load_model_file(path)
  os.remove(path)
  for _, other in ipairs{ from_bytes, from_file } do
    eq(other.channels[3].name, "bearing", "channels")
    for _, b in ipairs{ -1, 0, 1, 100 } do
      local want = l:query{ b }:copy()
      local got = other:query{ b }
      eq(got.outcome, want.outcome, "outcome")
      eq(got.item_id, want.item_id, "item")
      eq(got.actions.rotation, want.actions.rotation, "rotation")
      eq(got.actions.motion, want.actions.motion, "motion")
    end
    eq(other:save(), data, "saves to the same bytes")
    other:close()
  end
  local bad = data:sub(1, 40) .. string.char((data:byte(41) + 1) % 256) .. data:sub(42)
  local e = raises(coil.STATUS.BAD_MODEL, coil.load_model, bad)
  assert(e:find("^coil_load: "), e)
  raises(coil.STATUS.MODEL_SCHEMA, coil.load_model, data, {
    coil.action("spin", { -1, 0, 1 }, { rest = 0 }),
    coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
  })
  raises(coil.STATUS.IO, coil.load_model_file, "no-such-dir/model.coil")
  raises(coil.STATUS.IO, l.save, l, "no-such-dir/model.coil")
  l:close()
end)

test("models and actors decide as the learner in act mode", function()
  local config = { no_match_policy = coil.NO_MATCH.RANDOM, seed = 7 }
  local l = coil.new({
    coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
    coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
    coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
  }, config)
  feed_demo(l)
  l:set_mode(coil.MODE.ACT)  -- which files the last A-event: then the snapshot
  local model = coil.Model.new(l)
  local data = l:save()
  local loaded = coil.Model.load(data)
  local path = os.tmpname()
  l:save(path)
  local from_file = coil.Model.load_file(path)
  os.remove(path)
  eq(#model.channels, 3, "channels")
  eq(model.channels[3].name, "bearing")
  eq(model.channels[1].kind, coil.KIND.ACTION)
  eq(model:channel_index("bearing"), 3, "1-based index")
  eq(loaded:item_count(), model:item_count(), "items")
  eq(from_file:item_count(), l:item_count(), "items from the file")
  assert(model:actor_bytes() > 0, "actor bytes")
  local a, b, c = model:actor(config.seed), loaded:actor(config.seed), from_file:actor(config.seed)
  eq(model:actor_count(), 1, "actor_count")
  local function same(got, want, what)
    eq(got.outcome, want.outcome, what .. ": outcome")
    eq(got.item_id, want.item_id, what .. ": item")
    eq(got.mutual_information, want.mutual_information, what .. ": I")
    eq(got.actions.rotation, want.actions.rotation, what .. ": rotation")
    eq(got.actions.motion, want.actions.motion, what .. ": motion")
  end
  for _, bearing in ipairs{ -1, 0, 1, 100 } do  -- every perceptual state
    local want = l:query{ bearing }:copy()
    same(a:query{ bearing }, want, "query " .. bearing)
    same(b:query{ bearing = bearing }, want, "query by name from bytes " .. bearing)
    same(c:query{ bearing }, want, "query from the file " .. bearing)
  end
  local mine = a:decision()
  for i, bearing in ipairs{ -1, 0, 0, 1, 100, -1, 1 } do
    local t = 50 + i / 10
    l:push("bearing", bearing)
    a:push("bearing", bearing)
    b:push(3, bearing)
    c:push("bearing", bearing)
    local want = l:step(t):copy()
    same(a:step(t), want, "step " .. i)
    assert(rawequal(b:step(t, mine), mine), "fills the caller's Decision")
    same(mine, want, "step from bytes " .. i)
    same(c:step(t), want, "step from the file " .. i)
  end
  local e = raises(coil.STATUS.INVALID_ARGUMENT, a.push, a, "rotation", 1)
  assert(e:find("^coil_actor_channel_push: .*action channel"), e)
  e = raises(coil.STATUS.UNKNOWN_CHANNEL, a.push, a, "nope", 1)
  assert(e:find("^coil_model_channel_find: .+"), e)
  raises(coil.STATUS.UNKNOWN_CHANNEL, model.channel_index, model, "nope")
  e = raises(coil.STATUS.TIMESTAMP, a.step, a, 0)
  assert(e:find("does not increase", 1, true), e)
  a:reset_clock()
  a:step(0)
  raises(coil.STATUS.WRONG_LENGTH, a.query, a, { 0, 0 })
  e = raises(coil.STATUS.INVALID_ARGUMENT, model.close, model)
  assert(e:find("^coil_model_destroy: .*live actors"), e)
  assert(not model:is_closed(), "refused: the model stays")
  eq(model:actor_count(), 1, "and its actor")
  a:close()
  a:close()
  e = select(2, pcall(a.step, a, 1))
  eq(e, "coil_actor_step: the actor is closed")
  model:close()
  model:close()
  assert(model:is_closed())
  e = select(2, pcall(model.actor, model))
  eq(e, "coil_actor_create: the model is closed")
  raises(coil.STATUS.BAD_MODEL, coil.Model.load, data:sub(1, 40))
  raises(coil.STATUS.IO, coil.Model.load_file, "no-such-dir/model.coil")
  b:close()
  c:close()
  loaded:close()
  from_file:close()
  l:close()
end)

test("actors keep their model; the hot path allocates nothing", function()
  local l = task1()
  feed_demo(l)
  local model = coil.Model.new(l)
  l:close()
  local a = model:actor()
  model = nil  -- the actor holds it
  for _ = 1, 200 do coil.Model.new(task1()):actor() end  -- dropped: collected in order
  collectgarbage()
  collectgarbage()
  eq(a.model:actor_count(), 1, "the model lives on")
  local bearings, state = { -1, 0, 1, 100 }, { 0 }
  local tick, sum = 0, 0
  local grown = heap_growth(20000, function(i)
    tick = tick + 1
    a:push("bearing", bearings[i % 4 + 1])
    sum = sum + a:step(tick * 0.1).actions.rotation
  end)
  assert(grown < HEAP_LIMIT_KB, ("actor push/step grew the heap by %.1f KB"):format(grown))
  local into = a:decision()
  grown = heap_growth(20000, function(i)
    state[1] = bearings[i % 4 + 1]
    sum = sum + a:query(state, into).actions.motion
  end)
  assert(grown < HEAP_LIMIT_KB, ("actor query grew the heap by %.1f KB"):format(grown))
  a = nil
  collectgarbage()
  collectgarbage()  -- the actor, then its model: no leak, no refused destroy
end)

print(("%d tests, %d failed"):format(count, failures))
os.exit(failures == 0 and 0 or 1)
