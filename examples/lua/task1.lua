-- Minimal libcoil from LuaJIT: watch the Task 1 demonstration with the
-- defaults, print the learned policy (expected.txt, exactly).
-- Run: LUA_PATH='bindings/lua/?.lua;;' luajit examples/lua/task1.lua
local coil = require "coil"

local OUTCOME = { [0] = "none", "matched", "repeated", "no match", "random", "held" }
local here = debug.getinfo(1, "S").source:sub(2):match("^(.*)/[^/]*$") or "."
local demo = arg[1] or (here .. "/../demo/task1_demo.txt")

local learner = coil.new{
  coil.action("rotation", { -1, 0, 1 }, { rest = 0 }),
  coil.action("motion", { -1, 0, 1 }, { rest = 0 }),
  coil.perception("bearing", { -1, 0, 1, 100 }, { role = coil.ROLE.EVENT, initial = 100 }),
}
for line in io.lines(demo) do
  local t, rotation, motion, bearing = line:match("^(%S+)%s+(%S+)%s+(%S+)%s+(%S+)%s*$")
  if t and not line:find("^#") then
    learner:push(1, tonumber(rotation))
    learner:push(2, tonumber(motion))
    learner:push(3, tonumber(bearing))
    learner:step(tonumber(t))
  end
end
learner:set_mode(coil.MODE.ACT)
for _, row in ipairs(learner:policy()) do
  print(("bearing=%g -> rotation=%g motion=%g (%s, item %d, I=%.2f)"):format(
    row.perception.bearing, row.actions.rotation, row.actions.motion, OUTCOME[row.outcome],
    row.item_id or 0, row.mutual_information))
end
learner:close()
