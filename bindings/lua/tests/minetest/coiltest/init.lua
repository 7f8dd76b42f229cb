-- Loads bindings/lua/coil.lua the way docs/BINDINGS.md says a mod does
-- (mod security on, the mod in secure.trusted_mods, no environment
-- variable), learns for a few globalsteps, then makes a coil call fail in a
-- callback: the server must print the call's sentence.  run.sh copies
-- coil.lua and the library into this mod.
local ie = minetest.request_insecure_environment()
    or error("coiltest: add coiltest to secure.trusted_mods")
local modpath = minetest.get_modpath(minetest.get_current_modname())
local coil = assert(loadfile(modpath .. "/coil.lua"))({
  ffi = ie.require("ffi"),
  library = modpath .. "/lib/libcoil.so.1",
})
minetest.log("action", "coiltest: libcoil " .. coil.version_string() .. " loaded, COIL_LIBRARY " ..
             tostring(os.getenv("COIL_LIBRARY")))

local learner = coil.new{
  coil.action("rotation", {-1, 0, 1}, {rest = 0}),
  coil.perception("bearing", {-1, 0, 1, 100}, {initial = 100}),
}
local cone = {half_angle = 1, ahead_half_angle = 0.1}
local t, steps = 0, 0
minetest.register_globalstep(function(dtime)
  if dtime <= 0 then return end  -- a first globalstep of dtime 0 would repeat t
  t = t + dtime
  steps = steps + 1
  learner:push("rotation", steps % 3 - 1)
  learner:push("bearing", (coil.bearing(0, 0, t, {{10, 0}}, cone)))
  local d = learner:step(t)
  if steps == 10 then
    minetest.log("action", "coiltest: 10 steps, last " .. tostring(d))
    learner:step(t)  -- the same timestamp again: raises "coil_step: timestamp ... does not increase"
  end
end)
