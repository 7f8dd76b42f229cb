--- libcoil for LuaJIT: learn a task by watching an expert play it.
--
--   local coil = require "coil"
--   local learner = coil.new{
--     coil.action("rotation", {-1, 0, 1}, {rest = 0}),
--     coil.action("motion", {-1, 0, 1}, {rest = 0}),
--     coil.perception("bearing", {-1, 0, 1, 100}, {role = coil.ROLE.EVENT, initial = 100}),
--   }
--
-- The FFI declarations are not a copy: at load time the module reads the
-- COIL_CDEF block of the real header (coil/coil.h) and hands it to
-- ffi.cdef, so the Lua view of every struct, function and constant is the
-- header's.  Where things are looked for (first found wins):
--   library: $COIL_LIBRARY (a path), else libcoil.so.1, else "coil";
--   header:  $COIL_HEADER, else <prefix>/include/coil/coil.h next to the
--            library named by $COIL_LIBRARY, else relative to this file
--            (<prefix>/share/lua/5.1/ or the source tree's bindings/lua/),
--            else /usr/local/include, /usr/include.
--
-- The research knobs of coil/coil_experimental.h (which may change in any
-- release) are read from that header beside coil.h when it is there:
-- config = { experimental = { kappa = 1, item_prototype = coil.PROTOTYPE.SEED } }.
--
-- Errors are raised as coil.Error tables {status, name, message, func}
-- (message is coil_error_get); tostring() gives one line.  Channel and
-- item indices are 1-based here (C's are 0-based).  As in C, one learner
-- belongs to one thread (Lua state) at a time; distinct ones are
-- independent.
local ffi = require "ffi"

local M = { ABI_MAJOR = 1 }

local function read_file(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read("*a")
  f:close()
  return s
end

local function dirname(path)
  return path:match("^(.*)/[^/]*$") or "."
end

--- The declarations of a coil.h text, as ffi.cdef takes them (end_marker:
-- "/* COIL_CDEF_END */" unless given, as for coil_experimental.h).
function M.extract_cdef(header, end_marker)
  local first = header:find("COIL_CDEF_BEGIN", 1, true)
  local last = header:find(end_marker or "/* COIL_CDEF_END */", 1, true)
  assert(first and last, "coil: no COIL_CDEF_BEGIN/COIL_CDEF_END block in the header")
  local _, close = header:find("*/", first, true)  -- end of the marker comment
  return (header:sub(close + 1, last - 1):gsub("COIL_API", ""))
end

local function header_candidates(libpath)
  local list = {}
  local env = os.getenv("COIL_HEADER")
  if env and env ~= "" then list[#list + 1] = env end
  if libpath and libpath:find("/", 1, true) then
    local libdir = dirname(libpath)  -- <prefix>/lib or <prefix>/lib/<multiarch>
    list[#list + 1] = dirname(libdir) .. "/include/coil/coil.h"
    list[#list + 1] = dirname(dirname(libdir)) .. "/include/coil/coil.h"
  end
  local source = debug.getinfo(1, "S").source
  if source:sub(1, 1) == "@" then
    local here = dirname(source:sub(2))
    list[#list + 1] = here .. "/../../../include/coil/coil.h"  -- <prefix>/share/lua/5.1
    list[#list + 1] = here .. "/../../include/coil/coil.h"     -- bindings/lua in the tree
  end
  list[#list + 1] = "/usr/local/include/coil/coil.h"
  list[#list + 1] = "/usr/include/coil/coil.h"
  return list
end

local function load_library()
  local env = os.getenv("COIL_LIBRARY")
  local names = (env and env ~= "") and { env } or { "libcoil.so." .. M.ABI_MAJOR, "coil" }
  local errors = {}
  for _, name in ipairs(names) do
    local ok, lib = pcall(ffi.load, name)
    if ok then return lib, name end
    errors[#errors + 1] = tostring(lib)
  end
  error("coil: cannot load the libcoil shared library (set COIL_LIBRARY to its path): " ..
        table.concat(errors, "; "), 0)
end

local lib, libname = load_library()
local header_path, header
for _, path in ipairs(header_candidates(libname)) do
  header = read_file(path)
  if header then header_path = path break end
end
if not header then
  error("coil: cannot find coil/coil.h (set COIL_HEADER to its path)", 0)
end
M.cdef = M.extract_cdef(header)
M.header_path = header_path
M.library_name = libname
if not pcall(ffi.typeof, "struct coil_config") then  -- another module may have declared it
  ffi.cdef(M.cdef)
end
M.lib = lib

-- The experimental header, when it is installed beside coil.h.
M.experimental_header_path = header_path:gsub("coil%.h$", "coil_experimental.h")
do
  local text = read_file(M.experimental_header_path)
  if text then
    M.experimental_cdef = M.extract_cdef(text, "/* COIL_CDEF_END (experimental) */")
    -- Fails only when another module declared the same already.
    pcall(ffi.cdef, M.experimental_cdef)
  else
    M.experimental_header_path = nil
  end
end

-- ------------------------------------------------------------------
-- Constants, read from the header's enums: coil.STATUS.BAD_VALUE == -6 ...
-- ------------------------------------------------------------------
local GROUPS = {
  { "STATUS", "COIL_ERR_" }, { "KIND", "COIL_KIND_" }, { "ROLE", "COIL_ROLE_" },
  { "SCALE", "COIL_SCALE_" }, { "MODE", "COIL_MODE_" }, { "NO_MATCH", "COIL_NO_MATCH_" },
  { "MI", "COIL_MI_" }, { "CONFLICT", "COIL_CONFLICT_" },
  { "ITEM", "COIL_ITEM_" }, { "OUTCOME", "COIL_OUTCOME_" }, { "LOG", "COIL_LOG_" },
  { "BEARING", "COIL_BEARING_" }, { "MAX", "COIL_MAX_" },
  -- coil_experimental.h (empty tables without it)
  { "EXPERIMENTAL", "COIL_EXPERIMENTAL_" }, { "SMOOTHING", "COIL_SMOOTHING_" },
  { "PROTOTYPE", "COIL_PROTOTYPE_" },
}
M.constants = {}
for _, block in ipairs({ M.cdef, M.experimental_cdef or "" }) do
  for name in block:gmatch("(COIL_[%u%d_]+)%s*=") do
    M.constants[name] = tonumber(lib[name])
  end
end
for _, g in ipairs(GROUPS) do
  local t, names = {}, {}
  for name, value in pairs(M.constants) do
    if name:sub(1, #g[2]) == g[2] then
      local short = name:sub(#g[2] + 1)
      t[short] = value
      names[value] = short
    end
  end
  M[g[1]] = t
  M[g[1] .. "_NAME"] = names
end
M.STATUS.OK = M.constants.COIL_OK
M.STATUS_NAME[M.STATUS.OK] = "OK"
M.NO_ITEM = M.constants.COIL_NO_ITEM  -- item ids count up from 1

function M.version() return tonumber(lib.coil_version_get()) end
function M.version_string() return ffi.string(lib.coil_version_get_string()) end
if math.floor(M.version() / 10000) ~= M.ABI_MAJOR then
  error(("coil: %s is libcoil %s; this module needs ABI %d"):format(libname, M.version_string(),
        M.ABI_MAJOR), 0)
end

-- ------------------------------------------------------------------
-- Errors.
-- ------------------------------------------------------------------
local Error = {}
Error.__index = Error
Error.__tostring = function(e)
  local text = e.name .. (e.message ~= "" and (": " .. e.message) or "")
  return e.func and (e.func .. ": " .. text) or text
end
M.Error = Error

function M.is_error(value) return getmetatable(value) == Error end

local function raise(status, handle, func)
  status = tonumber(status)
  local e = setmetatable({
    status = status,
    name = M.STATUS_NAME[status] or tostring(status),
    message = ffi.string(lib.coil_error_get(handle)),
    func = func,
  }, Error)
  error(e, 3)
end

local function check(status, handle, func)
  if status ~= 0 then raise(status, handle, func) end
end

-- ------------------------------------------------------------------
-- Configuration: a Lua table of coil_config fields over the C defaults.
-- ------------------------------------------------------------------
local HIDDEN = { struct_size = true, allocator = true, log = true, log_user = true,
                 log_level = true, experimental = true }

local function config_fields()
  local names = {}
  local block = M.cdef:match("typedef struct coil_config {(.-)} coil_config;")
  for decl in block:gsub("/%*.-%*/", ""):gmatch("([^;]+);") do
    local name = decl:match("([%w_]+)%s*$")
    if name and not HIDDEN[name] and not name:find("^reserved") then names[#names + 1] = name end
  end
  return names
end
M.CONFIG_FIELDS = config_fields()

-- fields.experimental: a table of coil_experimental.h knobs by lower-case
-- name (kappa, mi_smoothing, ...), set with coil_config_set_experimental.
local function make_config(fields)
  local raw = ffi.new("coil_config")
  check(lib.coil_config_init(raw, ffi.sizeof(raw)), nil, "coil_config_init")
  for k, v in pairs(fields or {}) do
    if k == "experimental" then
      if not M.experimental_cdef then
        error("coil: experimental knobs need coil/coil_experimental.h beside coil.h", 3)
      end
      for name, value in pairs(v) do
        local knob = M.EXPERIMENTAL[tostring(name):upper()]
        if not knob then error("coil: no experimental knob '" .. tostring(name) .. "'", 3) end
        if type(value) == "boolean" then value = value and 1 or 0 end
        local status = lib.coil_config_set_experimental(raw, knob, value)
        if status ~= 0 then raise(status, nil, "coil_config_set_experimental") end
      end
    else
      if HIDDEN[k] or not pcall(function() return raw[k] end) then
        error("coil: no config field '" .. tostring(k) .. "'", 3)
      end
      if type(v) == "boolean" then v = v and 1 or 0 end
      raw[k] = v
    end
  end
  return raw
end

--- The defaults coil_config_init gives, as a Lua table (with the
-- experimental knobs' under .experimental when that header is there).
function M.default_config()
  local raw, t = make_config(), {}
  for _, name in ipairs(M.CONFIG_FIELDS) do t[name] = tonumber(raw[name]) end
  if M.experimental_cdef then
    t.experimental = {}
    local out = ffi.new("double[1]")
    for name, knob in pairs(M.EXPERIMENTAL) do
      check(lib.coil_config_get_experimental(raw, knob, out), nil,
            "coil_config_get_experimental")
      t.experimental[name:lower()] = out[0]
    end
  end
  return t
end

-- ------------------------------------------------------------------
-- Channels.
-- ------------------------------------------------------------------
local function channel(kind, name, labels, opts)
  assert(type(name) == "string", "coil: a channel needs a name")
  assert(type(labels) == "table", "coil: a channel needs a table of labels")
  return { kind = kind, name = name, labels = labels, opts = opts or {} }
end

--- An action channel; opts: rest, scale, snap, weight, label_names.
function M.action(name, labels, opts) return channel(M.KIND.ACTION, name, labels, opts) end

--- A perception channel; opts: role, initial, scale, snap, weight, label_names.
function M.perception(name, labels, opts)
  return channel(M.KIND.PERCEPTION, name, labels, opts)
end

local function channel_defs(channels, keep)
  local n = #channels
  local defs = ffi.new("coil_channel_def[?]", math.max(n, 1))
  for i, c in ipairs(channels) do
    local d = defs[i - 1]
    check(lib.coil_channel_def_init(d, ffi.sizeof("coil_channel_def")), nil,
          "coil_channel_def_init")
    d.kind = c.kind
    d.name = c.name  -- the Lua string is kept alive in `channels` during the call
    local labels = ffi.new("double[?]", math.max(#c.labels, 1), c.labels)
    keep[#keep + 1] = labels
    d.labels = labels
    d.label_count = #c.labels
    local o = c.opts
    if o.label_names then
      local names = ffi.new("const char*[?]", #o.label_names)
      for j, s in ipairs(o.label_names) do names[j - 1] = s end
      keep[#keep + 1] = names
      keep[#keep + 1] = o.label_names
      d.label_names = names
    end
    local rest = (c.kind == M.KIND.ACTION) and o.rest or o.initial
    if rest ~= nil then d.rest = rest end
    if o.role ~= nil then d.role = o.role end
    if o.scale ~= nil then d.scale = o.scale end
    if o.snap ~= nil then d.snap = o.snap and 1 or 0 end
    if o.weight ~= nil then d.weight = o.weight end
  end
  return defs, n
end

-- ------------------------------------------------------------------
-- Value types.
-- ------------------------------------------------------------------
local Decision = { __name = "coil.Decision" }
Decision.__index = Decision
Decision.__tostring = function(d)
  local parts = {}
  for _, name in ipairs(d.action_names) do
    if d.actions[name] then parts[#parts + 1] = ("%s=%g"):format(name, d.actions[name]) end
  end
  return ("Decision(%s, item %s, I=%.4f, %s)"):format(M.OUTCOME_NAME[d.outcome] or d.outcome,
    tostring(d.item_id), d.mutual_information, table.concat(parts, " "))
end
M.Decision = Decision

local Item = { __name = "coil.Item" }
Item.__index = Item
Item.__tostring = function(it)
  return ("Item(%d, %s, support %d, I=%.4f)"):format(it.id, M.ITEM_NAME[it.kind] or it.kind,
    it.support, it.mutual_information)
end
M.Item = Item

local function id_or_nil(v)  -- COIL_NO_ITEM is nil
  v = tonumber(v)
  return v ~= M.NO_ITEM and v or nil
end

local function kind_or_nil(v)  -- COIL_ITEM_NONE is nil
  v = tonumber(v)
  return v >= 0 and v or nil
end

-- ------------------------------------------------------------------
-- The learner.
-- ------------------------------------------------------------------
local Coil = {}
Coil.__index = Coil
M.Coil = Coil

--- A new learner.  channels: an array of coil.action / coil.perception;
-- config: a table of coil_config fields; opts.log(level, message) and
-- opts.log_level.  A learner with a log function holds one of LuaJIT's
-- few callback slots until close() (not freed by garbage collection).
function M.new(channels, config, opts)
  opts = opts or {}
  local raw = make_config(config)
  local self = setmetatable({}, Coil)
  if opts.log then
    local fn = opts.log
    self._log = ffi.cast("coil_log_fn", function(_, level, message)
      fn(tonumber(level), ffi.string(message))
    end)
    raw.log = self._log
    raw.log_level = opts.log_level or M.LOG.INFO
  end
  local keep = {}
  local defs, n = channel_defs(channels, keep)
  local out = ffi.new("coil_t*[1]")
  local status = lib.coil_create(raw, defs, n, out)
  if status ~= 0 then
    if self._log then self._log:free() end
    raise(status, nil, "coil_create")
  end
  self._h = ffi.gc(out[0], lib.coil_destroy)
  self:_describe()
  return self
end

--- Bytes coil_create would ask the allocator for.
function M.memory_estimate(channels, config)
  local raw = make_config(config)
  local keep = {}
  local defs, n = channel_defs(channels, keep)
  local out = ffi.new("uint64_t[1]")
  check(lib.coil_memory_estimate(raw, defs, n, out), nil, "coil_memory_estimate")
  return tonumber(out[0])
end

function Coil:_handle()
  if self._h == nil then error("coil: the learner is closed", 3) end
  return self._h
end

function Coil:_describe()
  local h = self._h
  local n = ffi.new("uint32_t[1]")
  check(lib.coil_channel_count(h, n), h, "coil_channel_count")
  self.channels, self.action_names, self.perception_names = {}, {}, {}
  self._index = {}
  for i = 0, n[0] - 1 do
    local kind, count, name = ffi.new("int32_t[1]"), ffi.new("uint32_t[1]"),
                              ffi.new("const char*[1]")
    check(lib.coil_channel_get_kind(h, i, kind), h, "coil_channel_get_kind")
    check(lib.coil_channel_get_label_count(h, i, count), h, "coil_channel_get_label_count")
    check(lib.coil_channel_get_name(h, i, name), h, "coil_channel_get_name")
    local labels = ffi.new("double[?]", math.max(count[0], 1))
    check(lib.coil_channel_get_labels(h, i, labels, count[0], count), h, "coil_channel_get_labels")
    local info = { index = i + 1, name = ffi.string(name[0]), kind = tonumber(kind[0]),
                   labels = {} }
    local label_name = ffi.new("const char*[1]")
    for j = 0, count[0] - 1 do
      info.labels[j + 1] = labels[j]
      check(lib.coil_channel_get_label_name(h, i, j, label_name), h,
            "coil_channel_get_label_name")
      if label_name[0] ~= nil then
        info.label_names = info.label_names or {}  -- nil when declared without names
        info.label_names[j + 1] = ffi.string(label_name[0])
      end
    end
    self.channels[i + 1] = info
    self._index[info.name] = i
    local list = info.kind == M.KIND.ACTION and self.action_names or self.perception_names
    list[#list + 1] = info.name
  end
  local na = math.max(#self.action_names, 1)
  self._actions = ffi.new("double[?]", na)
  self._decision = ffi.new("coil_decision")
  self._perception = ffi.new("double[?]", math.max(#self.perception_names, 1))
end

--- Destroy the instance now (it is also destroyed when collected).
function Coil:close()
  if self._h ~= nil then
    local h = self._h
    self._h = nil
    ffi.gc(h, nil)
    lib.coil_destroy(h)
  end
  if self._log then
    self._log:free()
    self._log = nil
  end
end

function Coil:is_closed() return self._h == nil end

--- The raw coil_t* (still owned by the learner).
function Coil:handle() return self:_handle() end

function Coil:last_error() return ffi.string(lib.coil_error_get(self:_handle())) end

--- 1-based index of a channel name.
function Coil:channel_index(name)
  local h = self:_handle()
  local out = ffi.new("uint32_t[1]")
  check(lib.coil_channel_find(h, name, out), h, "coil_channel_find")
  return out[0] + 1
end

local function c_index(self, channel)
  if type(channel) == "string" then
    local i = self._index[channel]
    if i then return i end
    return self:channel_index(channel) - 1  -- raises UNKNOWN_CHANNEL
  end
  return channel - 1
end

--- Set a channel (name or 1-based index) for the tick being built.
function Coil:push(channel, value)
  local h = self:_handle()
  check(lib.coil_channel_push(h, c_index(self, channel), value), h, "coil_channel_push")
end

function Coil:_prepare()
  local d = self._decision
  d.struct_size = ffi.sizeof("coil_decision")
  d.actions = self._actions
  d.actions_capacity = #self.action_names
  return d
end

function Coil:_result()
  local d = self._decision
  local out = setmetatable({
    outcome = tonumber(d.outcome),
    item_id = id_or_nil(d.item_id),
    item_kind = kind_or_nil(d.item_kind),
    mutual_information = tonumber(d.mutual_information),
    actions = {},
    action_names = self.action_names,
  }, Decision)
  for i = 1, math.min(tonumber(d.action_count), #self.action_names) do
    out.actions[self.action_names[i]] = self._actions[i - 1]
  end
  return out
end

--- Close the tick starting at `timestamp`; returns the Decision (outcome
-- NONE in observe mode).
function Coil:step(timestamp)
  local h = self:_handle()
  check(lib.coil_step(h, timestamp, self:_prepare()), h, "coil_step")
  return self:_result()
end

--- Switching mode also restarts the clock (coil_mode_set).
function Coil:set_mode(mode)
  local h = self:_handle()
  check(lib.coil_mode_set(h, mode), h, "coil_mode_set")
end

--- The next step may carry any finite timestamp (coil_clock_reset).
function Coil:reset_clock()
  local h = self:_handle()
  check(lib.coil_clock_reset(h), h, "coil_clock_reset")
end

function Coil:mode()
  local h = self:_handle()
  local out = ffi.new("int32_t[1]")
  check(lib.coil_mode_get(h, out), h, "coil_mode_get")
  return tonumber(out[0])
end

--- The act-mode decision for a state: an array with one label per
-- perception channel (declaration order) or a table name -> label.
function Coil:query(state)
  local h = self:_handle()
  local n = #state
  if n == 0 and next(state) ~= nil then  -- by name
    local ordered = {}
    for i, name in ipairs(self.perception_names) do ordered[i] = state[name] end
    state, n = ordered, #self.perception_names
  end
  local p = ffi.new("double[?]", math.max(n, 1))
  for i = 1, n do p[i - 1] = state[i] end
  check(lib.coil_query(h, p, n, self:_prepare()), h, "coil_query")
  return self:_result()
end

--- The whole policy: an array of rows in odometer order, each
-- {perception = {name = label}, actions = {name = label}, outcome,
--  item_id, mutual_information, runner_up_actions, runner_up_item_id,
--  runner_up_mutual_information}.
function Coil:policy()
  local h = self:_handle()
  local t = ffi.new("coil_policy_table")
  t.struct_size = ffi.sizeof(t)
  local status = lib.coil_policy_get(h, t)
  if status ~= 0 and status ~= M.STATUS.BUFFER_TOO_SMALL then check(status, h, "coil_policy_get") end
  local rows, pc, ac = tonumber(t.row_count), tonumber(t.perception_count),
                       tonumber(t.action_count)
  local function doubles(n) return ffi.new("double[?]", math.max(n, 1)) end
  local function ints(n) return ffi.new("int32_t[?]", math.max(n, 1)) end
  local function ids(n) return ffi.new("uint32_t[?]", math.max(n, 1)) end
  local perception, actions, runner = doubles(rows * pc), doubles(rows * ac), doubles(rows * ac)
  local mi, runner_mi = doubles(rows), doubles(rows)
  local outcome, item, runner_item = ints(rows), ids(rows), ids(rows)
  t.row_capacity = rows
  t.perception, t.actions, t.runner_up_actions = perception, actions, runner
  t.mutual_information, t.runner_up_mutual_information = mi, runner_mi
  t.outcome, t.item_id, t.runner_up_item_id = outcome, item, runner_item
  if rows > 0 then check(lib.coil_policy_get(h, t), h, "coil_policy_get") end
  local out = {}
  for r = 0, tonumber(t.row_count) - 1 do
    local row = { perception = {}, actions = {}, runner_up_actions = {},
                  outcome = tonumber(outcome[r]), item_id = id_or_nil(item[r]),
                  mutual_information = mi[r], runner_up_item_id = id_or_nil(runner_item[r]),
                  runner_up_mutual_information = runner_mi[r] }
    for i, name in ipairs(self.perception_names) do
      row.perception[name] = perception[r * pc + i - 1]
    end
    for i, name in ipairs(self.action_names) do
      row.actions[name] = actions[r * ac + i - 1]
      row.runner_up_actions[name] = runner[r * ac + i - 1]
    end
    out[r + 1] = row
  end
  return out
end

function Coil:item_count()
  local h = self:_handle()
  local out = ffi.new("uint32_t[1]")
  check(lib.coil_item_count(h, out), h, "coil_item_count")
  return tonumber(out[0])
end

local function span_names(self, mask)
  local names = {}
  for i, c in ipairs(self.channels) do
    if bit.band(bit.rshift(mask, i - 1), 1ULL) ~= 0ULL then names[#names + 1] = c.name end
  end
  return names
end

function Coil:_item(read, func)
  local h = self:_handle()
  local n = #self.channels
  local values = ffi.new("double[?]", math.max(n, 1))
  local info = ffi.new("coil_item_info")
  info.struct_size = ffi.sizeof(info)
  info.prototype, info.prototype_capacity = values, n
  check(read(h, info), h, func)
  local it = setmetatable({
    id = tonumber(info.id), kind = tonumber(info.kind), support = tonumber(info.support),
    a_span = span_names(self, info.a_span), p_span = span_names(self, info.p_span),
    radius_a = info.radius_a, radius_p = info.radius_p,
    mutual_information = info.mutual_information, created_at = info.created_at, prototype = {},
  }, Item)
  for i = 1, math.min(tonumber(info.prototype_count), n) do
    local v = values[i - 1]
    if v == v then it.prototype[self.channels[i].name] = v end  -- NaN: outside the spans
  end
  return it
end

--- Item `index` of LTM (1 = the oldest held): a snapshot order that a later
-- step may shift; follow an item by its id (find_item).
function Coil:item(index)
  return self:_item(function(h, info) return lib.coil_item_get(h, index - 1, info) end,
                    "coil_item_get")
end

--- The item with this id; raises NOT_FOUND once LTM no longer holds it.
function Coil:find_item(id)
  return self:_item(function(h, info) return lib.coil_item_find(h, id, info) end,
                    "coil_item_find")
end

--- All of LTM, oldest first.
function Coil:items()
  local list = {}
  for i = 1, self:item_count() do list[i] = self:item(i) end
  return list
end

--- The counters of coil_stats, as a table of numbers.
function Coil:stats()
  local h = self:_handle()
  local s = ffi.new("coil_stats")
  s.struct_size = ffi.sizeof(s)
  check(lib.coil_stats_get(h, s), h, "coil_stats_get")
  local out = {}
  local block = M.cdef:match("typedef struct coil_stats {(.-)} coil_stats;")
  for name in block:gsub("/%*.-%*/", ""):gmatch("uint64_t%s+([%w_]+)%s*;") do
    out[name] = tonumber(s[name])
  end
  return out
end

-- The calls that may invoke the log callback run interpreted: LuaJIT
-- forbids a callback from a C function called by JIT-compiled code ("bad
-- callback").  Their cost is the C work, not the Lua around it.
jit.off(M.new)
jit.off(Coil.step)
jit.off(Coil.set_mode)
jit.off(Coil.reset_clock)
jit.off(Coil.close)

Coil.__tostring = function(self)
  if self._h == nil then return "coil.Coil(closed)" end
  local names = {}
  for i, c in ipairs(self.channels) do names[i] = c.name end
  return "coil.Coil(" .. table.concat(names, ", ") .. ")"
end

-- ------------------------------------------------------------------
-- Feature extraction helpers.  Radians, anticlockwise.
-- ------------------------------------------------------------------
local out1 = ffi.new("double[1]")

function M.wrap_angle(angle)
  check(lib.coil_feature_wrap_angle(angle, out1), nil, "coil_feature_wrap_angle")
  return out1[0]
end

function M.turn(before, after, dt, dead_band)
  check(lib.coil_feature_classify_turn(before, after, dt, dead_band, out1), nil, "coil_feature_classify_turn")
  return out1[0]
end

function M.motion(dx, dy, dt, heading, dead_band, forward_half_angle)
  check(lib.coil_feature_classify_motion(dx, dy, dt, heading, dead_band, forward_half_angle, out1), nil,
        "coil_feature_classify_motion")
  return out1[0]
end

--- label, index (1-based, nil when none is visible) of the target nearest
-- the centre of view.  targets: array of {x, y}; cone: {half_angle,
-- ahead_half_angle, range}.
function M.bearing(x, y, heading, targets, cone)
  local c = ffi.new("coil_view_cone")
  c.struct_size = ffi.sizeof(c)
  c.half_angle, c.ahead_half_angle, c.range = cone.half_angle, cone.ahead_half_angle,
                                              cone.range or 0
  local xy = ffi.new("double[?]", math.max(2 * #targets, 1))
  for i, t in ipairs(targets) do xy[2 * i - 2], xy[2 * i - 1] = t[1], t[2] end
  local label, index = ffi.new("double[1]"), ffi.new("int32_t[1]")
  check(lib.coil_feature_classify_bearing(x, y, heading, c, xy, #targets, label, index), nil,
        "coil_feature_classify_bearing")
  local i = tonumber(index[0])
  return label[0], i >= 0 and i + 1 or nil
end

return M
