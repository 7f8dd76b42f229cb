-- coilarena: the paper's Task 1 in a Minetest server, learned with libcoil.
--
-- A scripted expert entity searches for vials by turning (clockwise or
-- anticlockwise, a coin per search; coilarena.search = cw: always clockwise), turns
-- toward the one nearest the centre of its view, walks onto it; vials
-- respawn.  An imitator entity follows it and watches: each sensor cycle
-- (0.1 s) it computes the expert's rotation, motion and the bearing of the
-- vial the expert attends to, with libcoil's feature helpers and the
-- EXPERT's pose as observer, and feeds them to a learner.  After
-- coilarena.demo_seconds the learner goes to act mode and three bots play
-- at once, each in its own copy of the arena (same vials, same start, same
-- time): the expert, the imitator acting alone from coil's decisions, and a
-- random-action bot.  The mod writes the figures to coilarena.result (or
-- <world>/coilarena_result.txt) and shuts the server down.
--
-- Frames (examples/minetest/README.md, docs/BINDINGS.md "Minetest"):
-- Minetest is Y-up, the ground plane is x (east) and z (north), and an
-- object's yaw is measured from +z, anticlockwise seen from above
-- (minetest.yaw_to_dir(yaw) = (-sin yaw, 0, cos yaw)).  libcoil's helpers
-- take a plane with x right, y up and headings anticlockwise from +x.  So:
--   helper x = node x,  helper y = node z,  heading = yaw + pi/2,
--   yaw = heading - pi/2;
-- a clockwise turn seen from above (yaw decreasing) is rotation label 1.

local ie = minetest.request_insecure_environment()
    or error("coilarena: add coilarena to secure.trusted_mods")
local modpath = minetest.get_modpath(minetest.get_current_modname())
local settings = minetest.settings
local library = settings:get("coilarena.library") or (modpath .. "/lib/libcoil.so.1")
local coil = assert(loadfile(modpath .. "/coil.lua"))({ffi = ie.require("ffi"), library = library})
local ie_open = ie.io.open -- the result file may be outside the world (trusted mod)

local function num(name, default) return tonumber(settings:get("coilarena." .. name)) or default end
local DEMO_SECONDS = num("demo_seconds", 60)
local ACT_SECONDS = num("act_seconds", 60)
local SEED = num("seed", 1)
local SEARCH = settings:get("coilarena.search") or "mix" -- mix: a coin per search; cw: always clockwise
assert(SEARCH == "cw" or SEARCH == "mix", "coilarena.search: cw or mix")
local RESULT = settings:get("coilarena.result") or (minetest.get_worldpath() .. "/coilarena_result.txt")

local pi, sin, cos, abs, sqrt, atan2 = math.pi, math.sin, math.cos, math.abs, math.sqrt, math.atan2
local rad = pi / 180

-- The world, in each arena's own helper frame (metres; the arena's
-- south-west corner is (0, 0)): the arena of examples/arena's Task 1.
local W, H = 20, 14
local VIALS = {{2.5, 2.5}, {17.5, 2.5}, {2.5, 11.5}, {17.5, 11.5}}
local PICKUP, RESPAWN, RADIUS = 0.8, 10, 0.4
local RUN_SPEED, TURN_RATE = 4, 120 * rad
local CONE = {half_angle = 45 * rad, ahead_half_angle = 10 * rad}
local START = {x = 10, y = 7, heading = 0.3}
local SENSOR_PERIOD = 0.1
-- The imitator's feature extraction (as docs/ARENA.md).
local TURN_DEAD_BAND, MOTION_DEAD_BAND, FORWARD_HALF_ANGLE = 10 * rad, 0.5, 45 * rad

-- Three arenas side by side, each 2 mapblocks (x 32i+1 .. 32i+21, z 1 .. 15,
-- y 8): 6 forceloaded blocks of the 16 allowed.
local Y = 8
local ARENAS = 3
local function origin(a) return 32 * (a - 1) + 1, 1 end

local function to_node(a, x, y)
  local ox, oz = origin(a)
  return {x = ox + x, y = Y, z = oz + y}
end
local function from_node(a, p)
  local ox, oz = origin(a)
  return p.x - ox, p.z - oz
end
local function yaw_of(heading) return heading - pi / 2 end
local function heading_of(yaw) return yaw + pi / 2 end

do -- the mapping, checked against the engine's own convention
  for _, heading in ipairs({0, 0.5, 2, -2.5}) do
    local d = minetest.yaw_to_dir(yaw_of(heading))
    assert(abs(d.x - cos(heading)) < 1e-9 and abs(d.z - sin(heading)) < 1e-9,
           "coilarena: yaw_to_dir disagrees with heading = yaw + pi/2")
  end
end

minetest.register_entity("coilarena:bot", {
  initial_properties = {
    physical = false, collide_with_objects = false, pointable = false, static_save = false,
    visual = "cube", visual_size = {x = 0.8, y = 0.8}, textures = {"blank.png"},
  },
})
minetest.register_entity("coilarena:vial", {
  initial_properties = {
    physical = false, collide_with_objects = false, pointable = false, static_save = false,
    visual = "sprite", visual_size = {x = 0.3, y = 0.3}, textures = {"blank.png"},
  },
})

-- ------------------------------------------------------------------
-- World state.
-- ------------------------------------------------------------------
local clock = 0 -- seconds of game time: the sum of the globalsteps' dtime (never a 0 step)
local vials = {} -- vials[a][k] = {x, y, obj, respawn_at}

local function spawn_vial(a, k)
  local v = vials[a][k]
  v.obj = minetest.add_entity(to_node(a, v.x, v.y), "coilarena:vial")
  assert(v.obj, "coilarena: could not add a vial (the area is not loaded)")
  v.respawn_at = nil
end

local function reset_vials(a)
  for k, v in ipairs(vials[a] or {}) do
    if v.obj then v.obj:remove() end
  end
  vials[a] = {}
  for k, p in ipairs(VIALS) do
    vials[a][k] = {x = p[1], y = p[2]}
    spawn_vial(a, k)
  end
end

-- The present vials of arena a as bearing targets: positions read back from
-- the vial objects, as a bot's sensors would.  slot[i] = the vial's index.
local targets, slot = {}, {}
local function present(a)
  local n = 0
  for k, v in ipairs(vials[a]) do
    if v.obj then
      n = n + 1
      local x, y = from_node(a, v.obj:get_pos())
      targets[n] = targets[n] or {}
      targets[n][1], targets[n][2] = x, y
      slot[n] = k
    end
  end
  for i = n + 1, #targets do targets[i] = nil end
  return targets
end

-- What an observer at (x, y) facing heading sees in arena a:
-- bearing label, the vial's index (or nil).
local function look(a, x, y, heading)
  local label, i = coil.bearing(x, y, heading, present(a), CONE)
  return label, i and slot[i]
end

-- A bot: its own state in its arena's helper frame, written to its entity.
local function new_bot(a, name)
  local b = {arena = a, name = name, rot = 0, mot = 0, rate = TURN_RATE, vials = 0}
  b.obj = minetest.add_entity(to_node(a, START.x, START.y), "coilarena:bot")
  assert(b.obj, "coilarena: could not add the " .. name)
  return b
end
local function place(b, a, x, y, heading)
  b.arena, b.x, b.y, b.heading = a, x, y, coil.wrap_angle(heading)
  b.obj:set_pos(to_node(a, x, y))
  b.obj:set_yaw(yaw_of(b.heading))
end

local function clamp(v, lo, hi) return v < lo and lo or (v > hi and hi or v) end

-- One physics step: carry out (rot, mot) for dt.  rotation 1 = clockwise
-- (heading decreasing), motion 1 = forward, -1 = backward; walls stop it.
local function move(b, dt)
  local h = b.heading - b.rot * b.rate * dt
  local s = b.mot * RUN_SPEED * dt
  place(b, b.arena, clamp(b.x + s * cos(h), RADIUS, W - RADIUS),
        clamp(b.y + s * sin(h), RADIUS, H - RADIUS), h)
end

local function pick_up(b)
  for k, v in ipairs(vials[b.arena]) do
    if v.obj and (b.x - v.x) ^ 2 + (b.y - v.y) ^ 2 <= PICKUP * PICKUP then
      v.obj:remove()
      v.obj, v.respawn_at = nil, clock + RESPAWN
      b.vials = b.vials + 1
    end
  end
end

local function respawn(a)
  for k, v in ipairs(vials[a]) do
    if not v.obj and v.respawn_at and clock >= v.respawn_at then spawn_vial(a, k) end
  end
end

-- ------------------------------------------------------------------
-- The expert: Task 1 with a reaction time, pauses and aim noise
-- (a smaller version of examples/arena's noise model).
-- ------------------------------------------------------------------
local expert_rng = PcgRandom(SEED)
local function uniform(rng, lo, hi) return lo + (hi - lo) * rng:next(0, 1000000) / 1000000 end

local function expert_pause(b, lo, hi)
  b.mode, b.timer, b.rot, b.mot = "pause", uniform(expert_rng, lo, hi), 0, 0
end

local function expert_step(b, dt)
  local _, k = look(b.arena, b.x, b.y, b.heading)
  b.timer = (b.timer or 0) - dt
  local rel = 0
  if k then
    local v = vials[b.arena][k]
    rel = coil.wrap_angle(atan2(v.y - b.y, v.x - b.x) - b.heading)
  end
  local mode = b.mode or "pause"
  if mode == "pause" then
    b.rot, b.mot = 0, 0
    if b.timer <= 0 then
      if k then
        b.mode, b.aim = "orient", uniform(expert_rng, 0.5, 3) * rad -- stops this far off
      else
        b.mode, b.rate = "search", TURN_RATE * uniform(expert_rng, 0.75, 1)
        b.search = SEARCH == "mix" and (expert_rng:next(0, 1) == 0 and -1 or 1) or 1
      end
    end
  elseif mode == "search" then -- nothing in view: turn (clockwise, or as a coin said)
    b.rot, b.mot = b.search, 0
    if k then b.mode, b.timer = "react", uniform(expert_rng, 0.1, 0.3) end
  elseif mode == "react" then -- carries on for its reaction time, then stops
    if b.timer <= 0 then expert_pause(b, 0.1, 0.3) end
  elseif mode == "orient" then -- turn on the spot toward the attended vial
    if not k then
      expert_pause(b, 0.1, 0.3)
    elseif abs(rel) <= b.aim then
      b.rot, b.mot, b.mode, b.timer = 0, 0, "settle", uniform(expert_rng, 0.15, 0.5)
    else
      b.rot, b.mot = rel > 0 and -1 or 1, 0
      b.rate = math.min(TURN_RATE * 0.9, abs(rel) / dt)
    end
  elseif mode == "settle" then -- stopped, then walks
    b.rot, b.mot = 0, 0
    if b.timer <= 0 then b.mode, b.mot = "run", 1 end
  elseif mode == "run" then -- walk onto it, steering at 45 deg/s when it drifts
    if not k then
      b.mode, b.timer = "carry", uniform(expert_rng, 0.1, 0.3)
    else
      b.mot = 1
      if abs(rel) > 3 * rad then
        b.rot, b.rate = rel > 0 and -1 or 1, 45 * rad
      elseif abs(rel) < 1 * rad then
        b.rot = 0
      end
    end
  elseif mode == "carry" then -- reached (the vial is gone): carries on, then pauses
    if b.timer <= 0 then expert_pause(b, 0.25, 0.9) end
  end
end

-- ------------------------------------------------------------------
-- The learner.  The no-match policy: an embodied bot whose decision is the
-- rest labels in a state it never saw stands still, so its perception never
-- changes and it never decides again.  COIL_NO_MATCH_RANDOM makes such a
-- state a seeded random action instead (outcome RANDOM); act mode draws it
-- when the state changes and repeats it while the state holds, so the mod
-- also re-draws one itself after NO_MATCH_RESTART seconds of rest labels
-- from no item (counted in the result as restarts).
-- ------------------------------------------------------------------
local learner = coil.new({
  coil.action("rotation", {-1, 0, 1}, {rest = 0}),
  coil.action("motion", {-1, 0, 1}, {rest = 0}),
  coil.perception("bearing", {-1, 0, 1, 100},
                  {initial = 100, role = coil.ROLE.EVENT, scale = coil.SCALE.NOMINAL}),
}, {no_match_policy = coil.NO_MATCH[(settings:get("coilarena.no_match_policy") or "random"):upper()]
    or error("coilarena.no_match_policy: none, hold or random"), seed = SEED})
local NO_MATCH_RESTART = num("no_match_restart", 1.0) -- seconds; 0: no guard

local minetest_version = minetest.get_version()
minetest.log("action", "coilarena: libcoil " .. coil.version_string() .. " in " ..
             minetest_version.project .. " " .. minetest_version.string)

-- ------------------------------------------------------------------
-- Phases: wait (emerge, forceload), demo (the expert plays, the imitator
-- watches and learns), act (three arenas at once), done.
-- ------------------------------------------------------------------
local phase, phase_start, next_sensor = "emerge", 0, 0
local expert, imitator, randombot
local watched -- the imitator's previous observation of the expert {x, y, heading}
local random_rng = PcgRandom(SEED + 1)
local result = {}
local outcomes = {}
local restarts, rest_since = 0, nil
local blocks = {}

local minp, maxp = to_node(1, 0, 0), to_node(ARENAS, W, H) -- x 1 .. 85, z 1 .. 15
minp.y, maxp.y = 0, 15
for bx = math.floor(minp.x / 16), math.floor(maxp.x / 16) do
  for bz = math.floor(minp.z / 16), math.floor(maxp.z / 16) do
    blocks[#blocks + 1] = {x = bx * 16 + 8, y = 8, z = bz * 16 + 8}
  end
end
local emerged = false
minetest.after(0, function()
  minetest.emerge_area(minp, maxp, function(_, _, remaining)
    if remaining == 0 then emerged = true end
  end)
end)

local function all_active()
  for _, p in ipairs(blocks) do
    if not minetest.compare_block_status(p, "active") then return false end
  end
  return true
end

local function start_demo()
  for a = 1, ARENAS do reset_vials(a) end
  expert = new_bot(1, "expert")
  place(expert, 1, START.x, START.y, START.heading)
  imitator = new_bot(1, "imitator")
  place(imitator, 1, START.x - 2, START.y, START.heading)
  watched = nil
  phase, phase_start, next_sensor = "demo", clock, clock
  minetest.log("action", ("coilarena: arena ready at %.2f s (%d blocks forceloaded); " ..
               "watching the expert for %g s"):format(clock, #blocks, DEMO_SECONDS))
end

-- The imitator while observing: 2 m behind the expert, 1 m to its right,
-- facing its heading (where it can see it); it picks nothing up.
local function follow(b, e)
  local h = e.heading
  place(b, e.arena, clamp(e.x - 2 * cos(h) + sin(h), RADIUS, W - RADIUS),
        clamp(e.y - 2 * sin(h) - cos(h), RADIUS, H - RADIUS), h)
end

-- One sensor cycle of the demonstration: the expert's pose as the imitator
-- observes it (its entity's position and yaw), mapped to the helpers' frame.
local function observe(t)
  local x, y = from_node(1, expert.obj:get_pos())
  local heading = coil.wrap_angle(heading_of(expert.obj:get_yaw()))
  if watched then
    local dt = t - watched.t
    learner:push("rotation", coil.turn(watched.heading, heading, dt, TURN_DEAD_BAND))
    learner:push("motion", coil.motion(x - watched.x, y - watched.y, dt, heading,
                                       MOTION_DEAD_BAND, FORWARD_HALF_ANGLE))
    learner:push("bearing", (look(1, x, y, heading)))
    learner:step(t)
  end
  watched = watched or {}
  watched.t, watched.x, watched.y, watched.heading = t, x, y, heading
end

local POLICY_STATES = {-1, 0, 1, 100}
local function start_act()
  result.demo_expert_vials = expert.vials
  result.demo_seconds = clock - phase_start
  learner:set_mode(coil.MODE.ACT)
  result.items = learner:item_count()
  result.policy = {}
  for i, b in ipairs(POLICY_STATES) do
    local d = learner:query({b})
    result.policy[i] = ("policy bearing=%g rotation=%g motion=%g outcome=%s item=%s"):format(
      b, d.actions.rotation, d.actions.motion, coil.OUTCOME_NAME[d.outcome], tostring(d.item_id))
    minetest.log("action", "coilarena: " .. result.policy[i])
  end
  for a = 1, ARENAS do reset_vials(a) end
  randombot = new_bot(3, "random bot")
  for _, b in ipairs({expert, imitator, randombot}) do
    b.vials, b.rot, b.mot, b.rate, b.mode = 0, 0, 0, TURN_RATE, nil
  end
  place(expert, 1, START.x, START.y, START.heading)
  place(imitator, 2, START.x, START.y, START.heading)
  place(randombot, 3, START.x, START.y, START.heading)
  randombot.hold_until = clock
  phase, phase_start, next_sensor = "act", clock, clock
  minetest.log("action", ("coilarena: %d items learned; acting alone for %g s beside the expert " ..
               "and a random bot"):format(result.items, ACT_SECONDS))
end

local function act_sensor(t)
  -- The imitator: its own pose and view cone, coil's decision carried out
  -- until the next cycle.
  local label = look(2, imitator.x, imitator.y, imitator.heading)
  learner:push("bearing", label)
  local d = learner:step(t)
  local name = coil.OUTCOME_NAME[d.outcome]
  outcomes[name] = (outcomes[name] or 0) + 1
  imitator.rot, imitator.mot = d.actions.rotation, d.actions.motion
  if d.item_id == nil and imitator.rot == 0 and imitator.mot == 0 then
    rest_since = rest_since or t
    if NO_MATCH_RESTART > 0 and t - rest_since >= NO_MATCH_RESTART then
      restarts = restarts + 1
      repeat -- a random action that is not rest
        imitator.rot, imitator.mot = random_rng:next(-1, 1), random_rng:next(-1, 1)
      until imitator.rot ~= 0 or imitator.mot ~= 0
      rest_since = nil
    end
  else
    rest_since = nil
  end
  -- The random bot: a uniformly random (rotation, motion), held 0.3-1.5 s.
  if t >= randombot.hold_until then
    randombot.rot, randombot.mot = random_rng:next(-1, 1), random_rng:next(-1, 1)
    randombot.hold_until = t + uniform(random_rng, 0.3, 1.5)
  end
end

local function finish()
  local secs = clock - phase_start
  local per_min = function(n, s) return n * 60 / s end
  local lines = {
    ("minetest %s"):format(minetest_version.string),
    ("libcoil %s"):format(coil.version_string()),
    ("demo_seconds %.2f"):format(result.demo_seconds),
    ("act_seconds %.2f"):format(secs),
    ("items %d"):format(result.items),
  }
  for _, l in ipairs(result.policy) do lines[#lines + 1] = l end
  local rows = {
    {"expert_demo", result.demo_expert_vials, result.demo_seconds},
    {"expert", expert.vials, secs},
    {"imitator", imitator.vials, secs},
    {"random", randombot.vials, secs},
  }
  for _, r in ipairs(rows) do
    lines[#lines + 1] = ("vials %s %d %.2f"):format(r[1], r[2], r[3])
    lines[#lines + 1] = ("rate %s %.2f"):format(r[1], per_min(r[2], r[3]))
  end
  local o = {}
  for name, n in pairs(outcomes) do o[#o + 1] = name .. "=" .. n end
  table.sort(o)
  lines[#lines + 1] = "outcomes " .. table.concat(o, " ")
  lines[#lines + 1] = ("no_match_restarts %d"):format(restarts)
  local f = assert(ie_open(RESULT, "w"))
  f:write(table.concat(lines, "\n"), "\n")
  f:close()
  for _, l in ipairs(lines) do minetest.log("action", "coilarena: " .. l) end
  learner:close()
  phase = "done"
  minetest.request_shutdown("coilarena: done", false, 0)
end

-- Minetest's first globalstep has dtime 0 (and a step may be 0 again):
-- such a step is skipped, so the clock summed from dtime always increases
-- and coil_step and coil.turn never see a zero interval.
minetest.register_globalstep(function(dtime)
  if dtime <= 0 then return end
  clock = clock + dtime
  if phase == "emerge" then
    if emerged then
      for _, p in ipairs(blocks) do
        assert(minetest.forceload_block(p, true), "coilarena: forceload refused (max_forceloaded_blocks?)")
      end
      phase = "wait"
    end
    return
  elseif phase == "wait" then
    if all_active() then start_demo() end
    return
  elseif phase == "done" then
    return
  end
  if phase == "demo" then
    if clock >= next_sensor then
      observe(clock)
      next_sensor = next_sensor + SENSOR_PERIOD
      if next_sensor <= clock then next_sensor = clock + SENSOR_PERIOD end
    end
    expert_step(expert, dtime)
    move(expert, dtime)
    pick_up(expert)
    follow(imitator, expert)
    respawn(1)
    if clock - phase_start >= DEMO_SECONDS then start_act() end
    return
  end
  -- act
  if clock >= next_sensor then
    act_sensor(clock)
    next_sensor = next_sensor + SENSOR_PERIOD
    if next_sensor <= clock then next_sensor = clock + SENSOR_PERIOD end
  end
  expert_step(expert, dtime)
  for _, b in ipairs({expert, imitator, randombot}) do
    move(b, dtime)
    pick_up(b)
  end
  for a = 1, ARENAS do respawn(a) end
  if clock - phase_start >= ACT_SECONDS then finish() end
end)
