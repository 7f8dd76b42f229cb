--- libcoil for LuaJIT: learn a task by watching an expert play it.
--
--   local coil = require("coil").load("/path/to/libcoil.so.1")  -- or load() / no call
--   local learner = coil.new{
--     coil.action("rotation", {-1, 0, 1}, {rest = 0}),
--     coil.action("motion", {-1, 0, 1}, {rest = 0}),
--     coil.perception("bearing", {-1, 0, 1, 100}, {role = coil.ROLE.EVENT, initial = 100}),
--   }
--
-- One file, no other file read at run time: the C declarations are shipped
-- below (generated from include/coil/coil.h by gen_cdef.lua, checked against
-- it by the tests).  The library is the path given to coil.load (or as
-- `library` when this file is run as a chunk, see below), else
-- $COIL_LIBRARY, else libcoil.so.1 through the dynamic loader; it is loaded
-- on first use when coil.load was not called.
--
-- In a sandbox with no `require` (Minetest's mod security), run the file as
-- a chunk and hand it the FFI:
--   local ie = minetest.request_insecure_environment()  -- in init.lua's main scope
--   local coil = loadfile(modpath .. "/coil.lua")({ffi = ie.require("ffi"),
--                                                   library = modpath .. "/libcoil.so.1"})
--
-- Errors are raised as strings "coil_xxx: <sentence>" (level 0: no position
-- prefix); coil.error_status(message) gives the status of the last one.
-- Channel and item indices are 1-based here (C's are 0-based).  As in C, one
-- learner belongs to one thread (Lua state) at a time.
--
-- Hot path: push, step, query and the feature helpers allocate nothing.
-- step and query return the learner's own Decision table, overwritten by
-- the next step or query (decision:copy() keeps one).
local args = ...
local opts = type(args) == "table" and args or {}
local ffi = opts.ffi or require("ffi")
local bit = opts.bit or bit or require("bit")
local jit = opts.jit or jit  -- jit.off only; absent in some sandboxes
local getenv = opts.getenv or (os and os.getenv)

local M = { ABI_MAJOR = 1 }

-- BEGIN GENERATED DECLARATIONS (luajit bindings/lua/gen_cdef.lua, from include/coil/coil.h and
-- coil_experimental.h's COIL_CDEF blocks: do not edit by hand)
local CDEF = [==[
typedef int32_t coil_status;
enum {
  COIL_OK = 0,
  COIL_ERR_NULL_ARGUMENT = -1,
  COIL_ERR_STRUCT_SIZE = -2,
  COIL_ERR_INVALID_ARGUMENT = -3,
  COIL_ERR_OUT_OF_MEMORY = -4,
  COIL_ERR_UNKNOWN_CHANNEL = -5,
  COIL_ERR_BAD_VALUE = -6,
  COIL_ERR_TIMESTAMP = -7,
  COIL_ERR_BUFFER_TOO_SMALL = -8,
  COIL_ERR_WRONG_LENGTH = -9,
  COIL_ERR_OUT_OF_RANGE = -10,
  COIL_ERR_INTERNAL = -11,
  COIL_ERR_NOT_FOUND = -12
};
enum {
  COIL_MAX_CHANNELS = 64,
  COIL_MAX_LABELS = 255,
  COIL_MAX_NAME_BYTES = 255,
  COIL_MAX_LABEL_NAMES_BYTES = 65536,
  COIL_MAX_STRUCT_SIZE = 4096,
  COIL_MAX_POLICY_ROWS = 1048576
};
enum { COIL_NO_ITEM = 0 };
enum { COIL_KIND_ACTION = 0, COIL_KIND_PERCEPTION = 1 };
enum {
  COIL_ROLE_EVENT = 0,
  COIL_ROLE_SEGMENT = 1
};
enum {
  COIL_SCALE_ORDINAL = 0,
  COIL_SCALE_NOMINAL = 1
};
enum { COIL_MODE_OBSERVE = 0, COIL_MODE_ACT = 1 };
enum {
  COIL_NO_MATCH_NONE = 0,
  COIL_NO_MATCH_HOLD = 1,
  COIL_NO_MATCH_RANDOM = 2,
  COIL_NO_MATCH_TREE = 3
};
enum {
  COIL_MI_BITS = 0,
  COIL_MI_NORMALISED_MIN = 1
};
enum {
  COIL_CONFLICT_HIGHEST_MI = 0,
  COIL_CONFLICT_MOST_SPECIFIC = 1,
  COIL_CONFLICT_NARROWEST = 2
};
enum {
  COIL_ITEM_NONE = -1,
  COIL_ITEM_MOTIVATION = 0,
  COIL_ITEM_EXPECTATION = 1
};
enum {
  COIL_OUTCOME_NONE = 0,
  COIL_OUTCOME_MATCHED = 1,
  COIL_OUTCOME_REPEATED = 2,
  COIL_OUTCOME_NO_MATCH = 3,
  COIL_OUTCOME_RANDOM = 4,
  COIL_OUTCOME_HELD = 5,
  COIL_OUTCOME_HANDED_BACK = 6,
  COIL_OUTCOME_TREE = 7
};
enum { COIL_LOG_DEBUG = 0, COIL_LOG_INFO = 1, COIL_LOG_WARNING = 2 };
enum {
  COIL_BEARING_ANTICLOCKWISE = -1,
  COIL_BEARING_AHEAD = 0,
  COIL_BEARING_CLOCKWISE = 1,
  COIL_BEARING_NONE = 100
};
typedef struct coil_allocator {
  void* (*alloc)(void* user, size_t size, size_t align);
  void (*free)(void* user, void* ptr, size_t size, size_t align);
  void* user;
} coil_allocator;
typedef void (*coil_log_fn)(void* user, int32_t level, const char* message);
typedef struct coil_config {
  uint32_t struct_size;
  uint32_t stm_capacity;
  uint32_t mtm_capacity;
  uint32_t mtm_min;
  uint32_t ltm_capacity;
  uint32_t timeline_capacity;
  uint32_t max_segments_per_subevent;
  uint32_t max_span_channels;
  uint32_t max_pairs_per_ap_event;
  uint32_t max_subevents_per_event;
  uint32_t max_relevant_channels;
  int32_t expectation_fallback;
  int32_t no_match_policy;
  int32_t mi_measure;
  int32_t conflict_rule;
  int32_t log_level;
  double t_a;
  double t_p;
  double mi_threshold;
  double max_a_event_seconds;
  double min_a_subevent_seconds;
  double relevance_alpha;
  uint64_t seed;
  uint64_t memory_budget;
  double experimental[8];
  coil_allocator allocator;
  coil_log_fn log;
  void* log_user;
  double handback_below;
} coil_config;
typedef struct coil_channel_def {
  uint32_t struct_size;
  int32_t kind;
  const char* name;
  const double* labels;
  const char* const* label_names;
  uint32_t label_count;
  int32_t role;
  double rest;
  int32_t scale;
  int32_t snap;
  double weight;
} coil_channel_def;
typedef struct coil_decision {
  uint32_t struct_size;
  int32_t outcome;
  uint32_t item_id;
  int32_t item_kind;
  double mutual_information;
  double* actions;
  uint32_t actions_capacity;
  uint32_t action_count;
  double confidence;
  uint32_t expected_item_id;
  int32_t surprise;
  double tree_leaf_cases;
  double tree_leaf_agreeing;
  uint32_t tree_leaf;
} coil_decision;
typedef struct coil_policy_table {
  uint32_t struct_size;
  uint32_t row_capacity;
  uint32_t row_count;
  uint32_t perception_count;
  uint32_t action_count;
  uint32_t reserved0;
  double* perception;
  double* actions;
  int32_t* outcome;
  uint32_t* item_id;
  double* mutual_information;
  double* runner_up_actions;
  uint32_t* runner_up_item_id;
  double* runner_up_mutual_information;
  double* confidence;
  uint32_t* tree_leaf;
} coil_policy_table;
typedef struct coil_item_info {
  uint32_t struct_size;
  uint32_t id;
  int32_t kind;
  uint32_t support;
  uint64_t a_span;
  uint64_t p_span;
  double radius_a;
  double radius_p;
  double mutual_information;
  double created_at;
  double* prototype;
  uint32_t prototype_capacity;
  uint32_t prototype_count;
} coil_item_info;
typedef struct coil_stats {
  uint32_t struct_size;
  uint32_t reserved0;
  uint64_t ticks;
  uint64_t a_events;
  uint64_t a_events_cut;
  uint64_t p_events;
  uint64_t ap_events;
  uint64_t stm_evicted;
  uint64_t candidates;
  uint64_t candidates_evicted;
  uint64_t mi_runs;
  uint64_t items;
  uint64_t items_merged;
  uint64_t items_evicted;
  uint64_t timeline_evicted;
  uint64_t subevents_dropped;
  uint64_t pairs_dropped;
  uint64_t decisions;
  uint64_t arena_bytes;
  uint64_t arena_bytes_in_use;
  uint64_t arena_high_water;
  uint64_t allocator_calls;
  uint64_t relevant_channels;
  uint64_t relevant_capped;
  uint64_t span_sizes_dropped;
  uint64_t clock_resets;
  uint64_t handbacks;
  uint64_t handback_ticks;
  uint64_t predictions;
  uint64_t surprises;
} coil_stats;
typedef struct coil_view_cone {
  uint32_t struct_size;
  uint32_t reserved0;
  double half_angle;
  double ahead_half_angle;
  double range;
} coil_view_cone;
typedef struct coil_t coil_t;
uint32_t coil_version_get(void);
const char* coil_version_get_string(void);
const char* coil_status_get_string(coil_status status);
const char* coil_error_get(const coil_t* coil);
coil_status coil_config_init(coil_config* config, uint32_t struct_size);
coil_status coil_channel_def_init(coil_channel_def* def, uint32_t struct_size);
coil_status coil_memory_estimate(const coil_config* config,
                                          const coil_channel_def* channels, uint32_t channel_count,
                                          uint64_t* out_bytes);
coil_status coil_create(const coil_config* config, const coil_channel_def* channels,
                                 uint32_t channel_count, coil_t** out);
coil_status coil_destroy(coil_t* coil);
coil_status coil_channel_count(const coil_t* coil, uint32_t* out_count);
coil_status coil_channel_find(const coil_t* coil, const char* name, uint32_t* out_index);
coil_status coil_channel_get_kind(const coil_t* coil, uint32_t index, int32_t* out_kind);
coil_status coil_channel_get_label_count(const coil_t* coil, uint32_t index,
                                                  uint32_t* out_count);
coil_status coil_channel_get_name(const coil_t* coil, uint32_t index,
                                           const char** out_name);
coil_status coil_channel_get_labels(const coil_t* coil, uint32_t index, double* labels,
                                             uint32_t capacity, uint32_t* out_count);
coil_status coil_channel_get_label_name(const coil_t* coil, uint32_t index,
                                                 uint32_t label_index, const char** out_name);
coil_status coil_channel_push(coil_t* coil, uint32_t channel, double value);
coil_status coil_step(coil_t* coil, double timestamp, coil_decision* decision);
coil_status coil_clock_reset(coil_t* coil);
coil_status coil_mode_set(coil_t* coil, int32_t mode);
coil_status coil_mode_get(const coil_t* coil, int32_t* out_mode);
coil_status coil_query(const coil_t* coil, const double* perception,
                                uint32_t perception_count, coil_decision* decision);
coil_status coil_policy_get(const coil_t* coil, coil_policy_table* table);
coil_status coil_item_count(const coil_t* coil, uint32_t* out_count);
coil_status coil_item_get(const coil_t* coil, uint32_t index, coil_item_info* out);
coil_status coil_item_find(const coil_t* coil, uint32_t id, coil_item_info* out);
coil_status coil_stats_get(const coil_t* coil, coil_stats* out);
coil_status coil_feature_wrap_angle(double angle, double* out);
coil_status coil_feature_classify_turn(double heading_before, double heading_after,
                                                double dt, double dead_band, double* out_label);
coil_status coil_feature_classify_motion(double dx, double dy, double dt, double heading,
                                                  double dead_band, double forward_half_angle,
                                                  double* out_label);
coil_status coil_feature_classify_bearing(double x, double y, double heading,
                                                   const coil_view_cone* cone,
                                                   const double* targets_xy, uint32_t target_count,
                                                   double* out_label, int32_t* out_target_index);
enum {
  COIL_ERR_IO = -13,
  COIL_ERR_BAD_MODEL = -14,
  COIL_ERR_MODEL_VERSION = -15,
  COIL_ERR_MODEL_SCHEMA = -16
};
typedef int32_t (*coil_write_fn)(void* user, const void* data, uint64_t size);
typedef int32_t (*coil_read_fn)(void* user, void* buffer, uint64_t size, uint64_t* out_read);
typedef struct coil_load_options {
  uint32_t struct_size;
  uint32_t channel_count;
  const coil_channel_def* channels;
  coil_allocator allocator;
  coil_log_fn log;
  void* log_user;
} coil_load_options;
coil_status coil_load_options_init(coil_load_options* options, uint32_t struct_size);
coil_status coil_save(const coil_t* coil, void* buffer, uint64_t capacity,
                               uint64_t* out_size);
coil_status coil_save_file(const coil_t* coil, const char* path);
coil_status coil_save_stream(const coil_t* coil, coil_write_fn write, void* user);
coil_status coil_load(const void* data, uint64_t size, const coil_load_options* options,
                               coil_t** out);
coil_status coil_load_file(const char* path, const coil_load_options* options,
                                    coil_t** out);
coil_status coil_load_stream(coil_read_fn read, void* user,
                                      const coil_load_options* options, coil_t** out);
enum {
  COIL_ERR_BAD_RECORDING = -17,
  COIL_ERR_RECORDING_SCHEMA = -18
};
enum {
  COIL_RECORDING_END = 0,
  COIL_RECORDING_TICK = 1,
  COIL_RECORDING_CLOCK_RESET = 2
};
enum {
  COIL_MAX_RECORDING_LINE_BYTES = 4096
};
coil_status coil_recording_start(coil_t* coil, coil_write_fn write, void* user);
coil_status coil_recording_stop(coil_t* coil);
typedef struct coil_recording_reader coil_recording_reader;
typedef struct coil_recording_options {
  uint32_t struct_size;
  uint32_t reserved0;
  coil_allocator allocator;
} coil_recording_options;
coil_status coil_recording_options_init(coil_recording_options* options,
                                                 uint32_t struct_size);
coil_status coil_recording_reader_open(const void* data, uint64_t size,
                                                const coil_recording_options* options,
                                                coil_recording_reader** out);
coil_status coil_recording_reader_open_file(const char* path,
                                                     const coil_recording_options* options,
                                                     coil_recording_reader** out);
coil_status coil_recording_reader_open_stream(coil_read_fn read, void* user,
                                                       const coil_recording_options* options,
                                                       coil_recording_reader** out);
coil_status coil_recording_reader_close(coil_recording_reader* reader);
coil_status coil_recording_reader_channel_count(const coil_recording_reader* reader,
                                                         uint32_t* out_count);
coil_status coil_recording_reader_get_channel(const coil_recording_reader* reader,
                                                       uint32_t index, coil_channel_def* out);
coil_status coil_recording_reader_next(coil_recording_reader* reader, int32_t* out_kind,
                                                double* out_timestamp, double* values,
                                                uint32_t capacity, uint32_t* out_count);
coil_status coil_recording_reader_get_position(const coil_recording_reader* reader,
                                                        uint64_t* out_line, uint64_t* out_bytes);
coil_status coil_recording_replay(coil_t* coil, coil_recording_reader* reader);
typedef struct coil_model coil_model;
typedef struct coil_actor coil_actor;
coil_status coil_model_create(const coil_t* coil, coil_model** out);
coil_status coil_model_load(const void* data, uint64_t size,
                                     const coil_load_options* options, coil_model** out);
coil_status coil_model_load_file(const char* path, const coil_load_options* options,
                                          coil_model** out);
coil_status coil_model_load_stream(coil_read_fn read, void* user,
                                            const coil_load_options* options, coil_model** out);
coil_status coil_model_destroy(coil_model* model);
coil_status coil_model_channel_count(const coil_model* model, uint32_t* out_count);
coil_status coil_model_channel_find(const coil_model* model, const char* name,
                                             uint32_t* out_index);
coil_status coil_model_channel_get_kind(const coil_model* model, uint32_t index,
                                                 int32_t* out_kind);
coil_status coil_model_channel_get_name(const coil_model* model, uint32_t index,
                                                 const char** out_name);
coil_status coil_model_item_count(const coil_model* model, uint32_t* out_count);
coil_status coil_model_get_actor_bytes(const coil_model* model, uint64_t* out_bytes);
coil_status coil_model_get_actor_count(const coil_model* model, uint32_t* out_count);
typedef struct coil_actor_options {
  uint32_t struct_size;
  uint32_t reserved0;
  uint64_t seed;
  coil_allocator allocator;
} coil_actor_options;
coil_status coil_actor_options_init(coil_actor_options* options, uint32_t struct_size);
coil_status coil_actor_create(const coil_model* model, const coil_actor_options* options,
                                       coil_actor** out);
coil_status coil_actor_destroy(coil_actor* actor);
coil_status coil_actor_channel_push(coil_actor* actor, uint32_t channel, double value);
coil_status coil_actor_step(coil_actor* actor, double timestamp, coil_decision* decision);
coil_status coil_actor_clock_reset(coil_actor* actor);
coil_status coil_actor_query(coil_actor* actor, const double* perception,
                                      uint32_t perception_count, coil_decision* decision);
]==]
local EXPERIMENTAL_CDEF = [==[
enum {
  COIL_EXPERIMENTAL_KAPPA = 1000,
  COIL_EXPERIMENTAL_MI_SMOOTHING = 1001,
  COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES = 1002,
  COIL_EXPERIMENTAL_ITEM_PROTOTYPE = 1003,
  COIL_EXPERIMENTAL_RECURRENCE = 1004
};
enum {
  COIL_SMOOTHING_GLOBAL = 0,
  COIL_SMOOTHING_SUPPORT = 1
};
enum {
  COIL_PROTOTYPE_SEED = 0,
  COIL_PROTOTYPE_CENTROID = 1,
  COIL_PROTOTYPE_MAJORITY = 2
};
enum {
  COIL_RECURRENCE_STM = 0,
  COIL_RECURRENCE_EPISODIC = 1
};
coil_status coil_config_set_experimental(coil_config* config, int32_t knob, double value);
coil_status coil_config_get_experimental(const coil_config* config, int32_t knob,
                                                  double* out_value);
typedef struct coil_experimental_candidate {
  uint32_t struct_size;
  int32_t kind;
  uint64_t a_span;
  uint64_t p_span;
  double* labels;
  uint32_t label_capacity;
  uint32_t label_count;
  int32_t batch_start;
} coil_experimental_candidate;
coil_status coil_experimental_candidate_count(const coil_t* coil, uint32_t* out_count);
coil_status coil_experimental_candidate_get(const coil_t* coil, uint32_t index,
                                                     coil_experimental_candidate* out);
coil_status coil_experimental_usable_channels(const coil_t* coil, uint64_t* out_mask);
]==]
-- END GENERATED DECLARATIONS

M.cdef, M.experimental_cdef = CDEF, EXPERIMENTAL_CDEF
if not pcall(ffi.typeof, "struct coil_config") then  -- another copy may have declared them
  ffi.cdef(CDEF)
  ffi.cdef(EXPERIMENTAL_CDEF)
end

-- ------------------------------------------------------------------
-- Constants, from the shipped enums: coil.STATUS.BAD_VALUE == -6 ...
-- ------------------------------------------------------------------
local GROUPS = {
  { "STATUS", "COIL_ERR_" }, { "KIND", "COIL_KIND_" }, { "ROLE", "COIL_ROLE_" },
  { "SCALE", "COIL_SCALE_" }, { "MODE", "COIL_MODE_" }, { "NO_MATCH", "COIL_NO_MATCH_" },
  { "MI", "COIL_MI_" }, { "CONFLICT", "COIL_CONFLICT_" },
  { "ITEM", "COIL_ITEM_" }, { "OUTCOME", "COIL_OUTCOME_" }, { "LOG", "COIL_LOG_" },
  { "BEARING", "COIL_BEARING_" }, { "MAX", "COIL_MAX_" },
  { "EXPERIMENTAL", "COIL_EXPERIMENTAL_" }, { "SMOOTHING", "COIL_SMOOTHING_" },
  { "PROTOTYPE", "COIL_PROTOTYPE_" }, { "RECURRENCE", "COIL_RECURRENCE_" },
}
M.constants = {}
for _, block in ipairs({ CDEF, EXPERIMENTAL_CDEF }) do
  for name in block:gmatch("(COIL_[%u%d_]+)%s*=") do
    M.constants[name] = tonumber(ffi.C[name])  -- enum constants need no library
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

-- ------------------------------------------------------------------
-- Errors: strings "coil_xxx: <sentence>".
-- ------------------------------------------------------------------
local last_message, last_status

local function fail(message, status)
  last_message, last_status = message, status
  error(message, 0)
end

--- The status (a coil.STATUS value) of the error `message` raised by this
-- module, or nil (a message not raised here, or one older than the last).
function M.error_status(message)
  if type(message) ~= "string" or last_message == nil then return nil end
  if message == last_message or message:sub(-#last_message) == last_message then
    return last_status
  end
  return nil
end

local lib  -- the loaded library (a clib); set by M.load

local function raise(status, handle, func)
  status = tonumber(status)
  local sentence = ffi.string(lib.coil_error_get(handle))
  if sentence == "" then
    sentence = func .. ": " .. (M.STATUS_NAME[status] or tostring(status))
  elseif sentence:sub(1, #func + 2) ~= func .. ": " then  -- the C sentences name their call
    sentence = func .. ": " .. sentence
  end
  fail(sentence, status)
end

local function check(status, handle, func)
  if status ~= 0 then raise(status, handle, func) end
end

-- ------------------------------------------------------------------
-- The library.
-- ------------------------------------------------------------------
--- Load the shared library: `path` (a file path or a name the dynamic
-- loader finds), else $COIL_LIBRARY, else libcoil.so.1.  Returns the module.
-- Called by itself on first use; a second call with another path fails.
function M.load(path)
  if lib then
    if path and path ~= M.library_name then
      fail(("coil.load: the library is loaded already (%s), not %s"):format(M.library_name, path))
    end
    return M
  end
  local env = getenv and getenv("COIL_LIBRARY")
  local names = path and { path } or ((env and env ~= "") and { env } or
                                      { "libcoil.so." .. M.ABI_MAJOR, "coil" })
  local errors = {}
  for _, name in ipairs(names) do
    local ok, loaded = pcall(ffi.load, name)
    if ok then
      local version = tonumber(loaded.coil_version_get())
      if math.floor(version / 10000) ~= M.ABI_MAJOR then
        fail(("coil.load: %s is libcoil %s; this module needs ABI %d"):format(
          name, ffi.string(loaded.coil_version_get_string()), M.ABI_MAJOR))
      end
      lib, M.lib, M.library_name = loaded, loaded, name
      return M
    end
    errors[#errors + 1] = tostring(loaded)
  end
  fail("coil.load: cannot load the libcoil shared library (pass its path to coil.load, or set " ..
       "COIL_LIBRARY): " .. table.concat(errors, "; "))
end

local function need()
  if not lib then M.load() end
  return lib
end

function M.version() return tonumber(need().coil_version_get()) end
function M.version_string() return ffi.string(need().coil_version_get_string()) end

-- ------------------------------------------------------------------
-- Configuration: a Lua table of coil_config fields over the C defaults.
-- ------------------------------------------------------------------
local HIDDEN = { struct_size = true, allocator = true, log = true, log_user = true,
                 log_level = true, experimental = true }

local function config_fields()
  local names = {}
  local block = CDEF:match("typedef struct coil_config {(.-)} coil_config;")
  for decl in block:gmatch("([^;]+);") do
    local name = decl:match("([%w_]+)%s*$") or decl:match("([%w_]+)%s*%[%d+%]%s*$")
    if name and not HIDDEN[name] and not name:find("^reserved") then names[#names + 1] = name end
  end
  return names
end
M.CONFIG_FIELDS = config_fields()
local IS_FIELD = {}
for _, name in ipairs(M.CONFIG_FIELDS) do IS_FIELD[name] = true end

-- fields.experimental: a table of coil_experimental.h knobs by lower-case
-- name (kappa, mi_smoothing, ...), set with coil_config_set_experimental.
local function make_config(fields, func)
  need()
  local raw = ffi.new("coil_config")
  check(lib.coil_config_init(raw, ffi.sizeof(raw)), nil, "coil_config_init")
  for k, v in pairs(fields or {}) do
    if k == "experimental" then
      for name, value in pairs(v) do
        local knob = M.EXPERIMENTAL[tostring(name):upper()]
        if not knob then
          fail(("%s: no experimental knob '%s'"):format(func, tostring(name)))
        end
        if type(value) == "boolean" then value = value and 1 or 0 end
        check(lib.coil_config_set_experimental(raw, knob, value), nil,
              "coil_config_set_experimental")
      end
    else
      if not IS_FIELD[k] then
        fail(("%s: no config field '%s' (fields: %s)"):format(func, tostring(k),
                                                               table.concat(M.CONFIG_FIELDS, ", ")))
      end
      if type(v) == "boolean" then v = v and 1 or 0 end
      if type(v) ~= "number" then
        fail(("%s: config field '%s' takes a number, not %s"):format(func, k, type(v)))
      end
      raw[k] = v
    end
  end
  return raw
end

--- The defaults coil_config_init gives, as a Lua table (the experimental
-- knobs' under .experimental).
function M.default_config()
  local raw, t = make_config(nil, "coil.default_config"), {}
  for _, name in ipairs(M.CONFIG_FIELDS) do t[name] = tonumber(raw[name]) end
  t.experimental = {}
  local out = ffi.new("double[1]")
  for name, knob in pairs(M.EXPERIMENTAL) do
    check(lib.coil_config_get_experimental(raw, knob, out), nil, "coil_config_get_experimental")
    t.experimental[name:lower()] = out[0]
  end
  return t
end

-- ------------------------------------------------------------------
-- Channels.
-- ------------------------------------------------------------------
local CHANNEL_OPTS = {
  [0] = { rest = true, scale = true, snap = true, weight = true, label_names = true },
  [1] = { role = true, initial = true, scale = true, snap = true, weight = true,
          label_names = true },
}

local function channel(kind, func, name, labels, o)
  if type(name) ~= "string" then fail(func .. ": a channel needs a name (a string)") end
  if type(labels) ~= "table" then fail(func .. ": channel '" .. name .. "' needs a table of labels") end
  o = o or {}
  for k in pairs(o) do
    if not CHANNEL_OPTS[kind][k] then
      fail(("%s: channel '%s' has no option '%s'"):format(func, name, tostring(k)))
    end
  end
  local key = kind == 0 and "rest" or "initial"
  local rest, found, zero = o[key], false, false
  for _, v in ipairs(labels) do
    if v == rest then found = true end
    if v == 0 then zero = true end
  end
  if rest == nil and not zero then
    fail(("%s: channel '%s' needs option '%s' (one of its labels: %s; 0, the default, is not one)")
      :format(func, name, key, table.concat(labels, ", ")))
  elseif rest ~= nil and not found then
    fail(("%s: channel '%s': %s=%s is not one of its labels (%s)"):format(func, name, key,
      tostring(rest), table.concat(labels, ", ")))
  end
  return { kind = kind, name = name, labels = labels, opts = o }
end

--- An action channel; opts: rest, scale, snap, weight, label_names.
function M.action(name, labels, o) return channel(M.KIND.ACTION, "coil.action", name, labels, o) end

--- A perception channel; opts: role, initial, scale, snap, weight, label_names.
function M.perception(name, labels, o)
  return channel(M.KIND.PERCEPTION, "coil.perception", name, labels, o)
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
  return ("Decision(%s, item %s, I=%.4f, confidence %.4f, %s)"):format(
    M.OUTCOME_NAME[d.outcome] or d.outcome, tostring(d.item_id), d.mutual_information,
    d.confidence, table.concat(parts, " "))
end
M.Decision = Decision

--- A snapshot of a Decision (a new table: the learner's own is overwritten).
function Decision:copy()
  local c = setmetatable({ outcome = self.outcome, item_id = self.item_id,
                           item_kind = self.item_kind, mutual_information = self.mutual_information,
                           confidence = self.confidence,
                           expected_item_id = self.expected_item_id, surprise = self.surprise,
                           tree_leaf = self.tree_leaf, tree_leaf_cases = self.tree_leaf_cases,
                           tree_leaf_agreeing = self.tree_leaf_agreeing,
                           actions = {},
                           action_names = self.action_names }, Decision)
  for k, v in pairs(self.actions) do c.actions[k] = v end
  return c
end

local Item = { __name = "coil.Item" }
Item.__index = Item
Item.__tostring = function(it)
  return ("Item(%d, %s, support %d, I=%.4f)"):format(it.id, M.ITEM_NAME[it.kind] or it.kind,
    it.support, it.mutual_information)
end
M.Item = Item

local NO_ITEM = M.NO_ITEM

local function id_or_nil(v)  -- COIL_NO_ITEM is nil
  v = tonumber(v)
  if v == NO_ITEM then return nil end
  return v
end

-- ------------------------------------------------------------------
-- The learner.
-- ------------------------------------------------------------------
local Coil = {}
Coil.__index = Coil
M.Coil = Coil

local closed_sentence = "the learner is closed"

local function handle(self, func)
  local h = self._h
  if h == nil then fail(func .. ": " .. closed_sentence) end
  return h
end

--- A new learner.  channels: an array of coil.action / coil.perception;
-- config: a table of coil_config fields; opts.log(level, message) and
-- opts.log_level.  A learner with a log function holds one of LuaJIT's
-- few callback slots until close() (not freed by garbage collection).
function M.new(channels, config, o)
  o = o or {}
  for k in pairs(o) do
    if k ~= "log" and k ~= "log_level" then fail("coil.new: no option '" .. tostring(k) .. "'") end
  end
  if type(channels) ~= "table" then fail("coil.new: channels must be a table") end
  local raw = make_config(config, "coil.new")
  local self = setmetatable({}, Coil)
  if o.log then
    local fn = o.log
    self._log = ffi.cast("coil_log_fn", function(_, level, message)
      fn(tonumber(level), ffi.string(message))
    end)
    raw.log = self._log
    raw.log_level = o.log_level or M.LOG.INFO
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
  if self._log then
    -- The calls that may log run interpreted: LuaJIT forbids a callback
    -- from C code called by compiled code ("bad callback").
    self.step, self.set_mode, self.reset_clock, self.close =
      Coil._step_logged, Coil._set_mode_logged, Coil._reset_clock_logged, Coil._close_logged
  end
  return self
end

--- Bytes coil_create would ask the allocator for.
function M.memory_estimate(channels, config)
  local raw = make_config(config, "coil.memory_estimate")
  local keep = {}
  local defs, n = channel_defs(channels, keep)
  local out = ffi.new("uint64_t[1]")
  check(lib.coil_memory_estimate(raw, defs, n, out), nil, "coil_memory_estimate")
  return tonumber(out[0])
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
  self._nchannels = #self.channels
  self._nperception = #self.perception_names
  self._perception = ffi.new("double[?]", self._nperception + 1)  -- +1: a long state
  self._out = self:decision()
end

--- A new Decision for step(t, decision) / query(state, decision): each one
-- holds its own C buffers, so a host can keep several.
function Coil:decision()
  local na = #self.action_names
  local raw = ffi.new("coil_decision")
  local buf = ffi.new("double[?]", math.max(na, 1))
  raw.struct_size = ffi.sizeof(raw)
  raw.actions = buf
  raw.actions_capacity = na
  local actions = {}
  for _, name in ipairs(self.action_names) do actions[name] = 0 end
  return setmetatable({ outcome = 0, item_id = nil, item_kind = nil, mutual_information = 0,
                        confidence = 0, expected_item_id = nil, surprise = 0,
                        tree_leaf = 0, tree_leaf_cases = 0, tree_leaf_agreeing = 0,
                        actions = actions, action_names = self.action_names,
                        _raw = raw, _buf = buf, _n = na }, Decision)
end

local function fill(d)  -- the C decision into the Lua table, allocating nothing
  local raw, buf = d._raw, d._buf
  d.outcome = raw.outcome
  local id = raw.item_id
  if id == NO_ITEM then d.item_id = nil else d.item_id = id end
  local kind = raw.item_kind
  if kind < 0 then d.item_kind = nil else d.item_kind = kind end
  d.mutual_information = raw.mutual_information
  d.confidence = raw.confidence
  local expected = raw.expected_item_id
  if expected == NO_ITEM then d.expected_item_id = nil else d.expected_item_id = expected end
  d.surprise = raw.surprise  -- 1: a surprise (a number: a boolean here made traces allocate)
  -- The SVII-A tree's leaf that decided (0: not the tree) and its evidence.
  d.tree_leaf = raw.tree_leaf
  d.tree_leaf_cases = raw.tree_leaf_cases
  d.tree_leaf_agreeing = raw.tree_leaf_agreeing
  local names, actions = d.action_names, d.actions
  local n = raw.action_count
  if n > d._n then n = d._n end
  -- The first four unrolled: a loop of a few iterations inside the host's
  -- tick loop makes LuaJIT abort the trace ("loop unroll limit reached").
  if n > 0 then actions[names[1]] = buf[0] end
  if n > 1 then actions[names[2]] = buf[1] end
  if n > 2 then actions[names[3]] = buf[2] end
  if n > 3 then actions[names[4]] = buf[3] end
  for i = 5, n do actions[names[i]] = buf[i - 1] end
  return d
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

-- ------------------------------------------------------------------
-- Model files (docs/FORMAT.md).
-- ------------------------------------------------------------------
--- The model's bytes as a Lua string (coil_save).  With a path, also writes
-- them to that file, replaced whole or not at all (coil_save_file).
function Coil:save(path)
  local h = handle(self, "Coil:save")
  local size = ffi.new("uint64_t[1]")
  local status = lib.coil_save(h, nil, 0, size)
  if status ~= 0 and status ~= M.STATUS.BUFFER_TOO_SMALL then raise(status, h, "coil_save") end
  local n = tonumber(size[0])
  local buf = ffi.new("uint8_t[?]", math.max(n, 1))
  check(lib.coil_save(h, buf, n, size), h, "coil_save")
  if path ~= nil then
    if type(path) ~= "string" then fail("Coil:save: path must be a string") end
    check(lib.coil_save_file(h, path), h, "coil_save_file")
  end
  return ffi.string(buf, n)
end

local function load_model(func, channels, call)
  local lib_ = need()
  local o = ffi.new("coil_load_options")
  check(lib_.coil_load_options_init(o, ffi.sizeof(o)), nil, "coil_load_options_init")
  local keep = {}
  if channels ~= nil then
    if type(channels) ~= "table" then fail(func .. ": channels must be a table") end
    local defs, n = channel_defs(channels, keep)
    o.channels, o.channel_count = defs, n
  end
  local out = ffi.new("coil_t*[1]")
  local status, name = call(o, out)
  if status ~= 0 then raise(status, nil, name) end
  local self = setmetatable({}, Coil)
  self._h = ffi.gc(out[0], lib_.coil_destroy)
  self:_describe()
  return self
end

--- A new learner from a model's bytes (a Lua string, as Coil:save returns;
-- coil_load).  channels (as for coil.new), when given, are the ones
-- expected: a model declaring others fails with STATUS.MODEL_SCHEMA.
function M.load_model(data, channels)
  if type(data) ~= "string" then fail("coil.load_model: data must be a string of bytes") end
  return load_model("coil.load_model", channels, function(o, out)
    return lib.coil_load(data, #data, o, out), "coil_load"
  end)
end

--- The same from a file (coil_load_file).
function M.load_model_file(path, channels)
  if type(path) ~= "string" then fail("coil.load_model_file: path must be a string") end
  return load_model("coil.load_model_file", channels, function(o, out)
    return lib.coil_load_file(path, o, out), "coil_load_file"
  end)
end


--- The raw coil_t* (still owned by the learner).
function Coil:handle() return handle(self, "Coil:handle") end

function Coil:last_error() return ffi.string(lib.coil_error_get(handle(self, "Coil:last_error"))) end

--- 1-based index of a channel name.
function Coil:channel_index(name)
  local i = self._index[name]
  if i then return i + 1 end
  local h = handle(self, "coil_channel_find")
  local out = ffi.new("uint32_t[1]")
  check(lib.coil_channel_find(h, tostring(name), out), h, "coil_channel_find")
  return out[0] + 1
end

--- Set a channel (name or 1-based index) for the tick being built.
function Coil:push(channel, value)
  local h = self._h
  if h == nil then fail("coil_channel_push: " .. closed_sentence) end
  local i
  if type(channel) == "number" then i = channel - 1 else i = self._index[channel] end
  if i == nil then i = self:channel_index(channel) - 1 end  -- raises UNKNOWN_CHANNEL
  local status = lib.coil_channel_push(h, i, value)
  if status ~= 0 then raise(status, h, "coil_channel_push") end
end

--- Close the tick starting at `timestamp`; returns the learner's Decision
-- (outcome NONE in observe mode), or fills `decision` (from
-- learner:decision()) and returns it.
function Coil:step(timestamp, decision)
  local h = self._h
  if h == nil then fail("coil_step: " .. closed_sentence) end
  local d = decision or self._out
  local status = lib.coil_step(h, timestamp, d._raw)
  if status ~= 0 then raise(status, h, "coil_step") end
  return fill(d)
end

--- The act-mode decision for a state: an array with one label per
-- perception channel (declaration order) or a table name -> label.
-- Returns the learner's Decision, or fills `decision`.
function Coil:query(state, decision)
  local h = self._h
  if h == nil then fail("coil_query: " .. closed_sentence) end
  local p = self._perception
  local n = #state
  if n == 0 and next(state) ~= nil then  -- by name
    local names = self.perception_names
    n = self._nperception
    for i = 1, n do
      local v = state[names[i]]
      if v == nil then fail("coil_query: the state has no value for '" .. names[i] .. "'") end
      p[i - 1] = v
    end
  else
    if n > self._nperception then n = self._nperception + 1 end  -- WRONG_LENGTH below
    for i = 1, math.min(n, self._nperception) do p[i - 1] = state[i] end
  end
  local d = decision or self._out
  local status = lib.coil_query(h, p, n, d._raw)
  if status ~= 0 then raise(status, h, "coil_query") end
  return fill(d)
end

--- Switching mode also restarts the clock (coil_mode_set).
function Coil:set_mode(mode)
  local h = handle(self, "coil_mode_set")
  check(lib.coil_mode_set(h, mode), h, "coil_mode_set")
end

--- The next step may carry any finite timestamp (coil_clock_reset).
function Coil:reset_clock()
  local h = handle(self, "coil_clock_reset")
  check(lib.coil_clock_reset(h), h, "coil_clock_reset")
end

function Coil:mode()
  local h = handle(self, "coil_mode_get")
  local out = ffi.new("int32_t[1]")
  check(lib.coil_mode_get(h, out), h, "coil_mode_get")
  return tonumber(out[0])
end

--- The whole policy: an array of rows in odometer order, each
-- {perception = {name = label}, actions = {name = label}, outcome,
--  item_id, mutual_information, runner_up_actions, runner_up_item_id,
--  runner_up_mutual_information, confidence}.
function Coil:policy()
  local h = handle(self, "coil_policy_get")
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
  local mi, runner_mi, confidence = doubles(rows), doubles(rows), doubles(rows)
  local outcome, item, runner_item = ints(rows), ids(rows), ids(rows)
  t.row_capacity = rows
  t.perception, t.actions, t.runner_up_actions = perception, actions, runner
  t.mutual_information, t.runner_up_mutual_information = mi, runner_mi
  t.outcome, t.item_id, t.runner_up_item_id = outcome, item, runner_item
  t.confidence = confidence
  if rows > 0 then check(lib.coil_policy_get(h, t), h, "coil_policy_get") end
  local out = {}
  for r = 0, tonumber(t.row_count) - 1 do
    local row = { perception = {}, actions = {}, runner_up_actions = {},
                  outcome = tonumber(outcome[r]), item_id = id_or_nil(item[r]),
                  mutual_information = mi[r], runner_up_item_id = id_or_nil(runner_item[r]),
                  runner_up_mutual_information = runner_mi[r], confidence = confidence[r] }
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
  local h = handle(self, "coil_item_count")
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

function Coil:_item(read, arg, func)
  local h = handle(self, func)
  local n = self._nchannels
  local values = ffi.new("double[?]", math.max(n, 1))
  local info = ffi.new("coil_item_info")
  info.struct_size = ffi.sizeof(info)
  info.prototype, info.prototype_capacity = values, n
  check(read(h, arg, info), h, func)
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
  if type(index) ~= "number" or index < 1 then
    fail("coil_item_get: index " .. tostring(index) .. " is not a 1-based item index")
  end
  return self:_item(lib.coil_item_get, index - 1, "coil_item_get")
end

--- The item with this id; raises NOT_FOUND once LTM no longer holds it.
function Coil:find_item(id)
  return self:_item(lib.coil_item_find, id, "coil_item_find")
end

--- All of LTM, oldest first.
function Coil:items()
  local list = {}
  for i = 1, self:item_count() do list[i] = self:item(i) end
  return list
end

local STATS_FIELDS = {}
for name in CDEF:match("typedef struct coil_stats {(.-)} coil_stats;"):gmatch(
    "uint64_t%s+([%w_]+)%s*;") do
  STATS_FIELDS[#STATS_FIELDS + 1] = name
end
M.STATS_FIELDS = STATS_FIELDS

--- The counters of coil_stats, as a table of numbers.
function Coil:stats()
  local h = handle(self, "coil_stats_get")
  local s = ffi.new("coil_stats")
  s.struct_size = ffi.sizeof(s)
  check(lib.coil_stats_get(h, s), h, "coil_stats_get")
  local out = {}
  for _, name in ipairs(STATS_FIELDS) do out[name] = tonumber(s[name]) end
  return out
end

-- The interpreted twins of the calls that may log (see M.new): copies, not
-- wrappers, so that no compiled trace of the plain ones is entered.
function Coil._step_logged(self, timestamp, decision)
  local h = self._h
  if h == nil then fail("coil_step: " .. closed_sentence) end
  local d = decision or self._out
  local status = lib.coil_step(h, timestamp, d._raw)
  if status ~= 0 then raise(status, h, "coil_step") end
  return fill(d)
end

function Coil._set_mode_logged(self, mode)
  local h = handle(self, "coil_mode_set")
  check(lib.coil_mode_set(h, mode), h, "coil_mode_set")
end

function Coil._reset_clock_logged(self)
  local h = handle(self, "coil_clock_reset")
  check(lib.coil_clock_reset(h), h, "coil_clock_reset")
end

function Coil._close_logged(self)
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

if jit then
  jit.off(Coil._step_logged)
  jit.off(Coil._set_mode_logged)
  jit.off(Coil._reset_clock_logged)
  jit.off(Coil._close_logged)
end
if jit then jit.off(M.new) end

Coil.__tostring = function(self)
  if self._h == nil then return "coil.Coil(closed)" end
  local names = {}
  for i, c in ipairs(self.channels) do names[i] = c.name end
  return "coil.Coil(" .. table.concat(names, ", ") .. ")"
end

-- ------------------------------------------------------------------
-- One model, many actors (docs/ACTORS.md).  A Model is a read-only
-- snapshot of what a learner learned; an Actor is one bot acting from it.
-- Models and actors hold no error sentence: their errors carry the calling
-- thread's (coil_error_get(NULL)).
-- ------------------------------------------------------------------
local Model = { __name = "coil.Model" }
Model.__index = Model
M.Model = Model
local Actor = { __name = "coil.Actor" }
Actor.__index = Actor
M.Actor = Actor

local model_closed, actor_closed = "the model is closed", "the actor is closed"

local function model_handle(self, func)
  local h = self._h
  if h == nil then fail(func .. ": " .. model_closed) end
  return h
end

local function adopt_model(h)
  local self = setmetatable({}, Model)
  -- Collected only once no actor holds it (each actor's finalizer keeps it).
  self._h = ffi.gc(h, lib.coil_model_destroy)
  local n = ffi.new("uint32_t[1]")
  check(lib.coil_model_channel_count(h, n), nil, "coil_model_channel_count")
  self.channels, self.action_names, self.perception_names, self._index = {}, {}, {}, {}
  local kind, name = ffi.new("int32_t[1]"), ffi.new("const char*[1]")
  for i = 0, n[0] - 1 do
    check(lib.coil_model_channel_get_kind(h, i, kind), nil, "coil_model_channel_get_kind")
    check(lib.coil_model_channel_get_name(h, i, name), nil, "coil_model_channel_get_name")
    local info = { index = i + 1, name = ffi.string(name[0]), kind = tonumber(kind[0]) }
    self.channels[i + 1] = info
    self._index[info.name] = i
    local list = info.kind == M.KIND.ACTION and self.action_names or self.perception_names
    list[#list + 1] = info.name
  end
  self._nperception = #self.perception_names
  return self
end

--- A model from a learner's learned state now (coil_model_create): a copy,
-- so the learner may go on learning or be closed.
function Model.new(learner)
  if getmetatable(learner) ~= Coil then fail("coil.Model.new: learner must be a coil learner") end
  local h = handle(learner, "coil_model_create")
  local out = ffi.new("coil_model*[1]")
  check(lib.coil_model_create(h, out), nil, "coil_model_create")
  return adopt_model(out[0])
end

--- A model from a model's bytes (a Lua string, as Coil:save returns;
-- coil_model_load).
function Model.load(data)
  need()
  if type(data) ~= "string" then fail("coil.Model.load: data must be a string of bytes") end
  local out = ffi.new("coil_model*[1]")
  check(lib.coil_model_load(data, #data, nil, out), nil, "coil_model_load")
  return adopt_model(out[0])
end

--- The same from a file (coil_model_load_file).
function Model.load_file(path)
  need()
  if type(path) ~= "string" then fail("coil.Model.load_file: path must be a string") end
  local out = ffi.new("coil_model*[1]")
  check(lib.coil_model_load_file(path, nil, out), nil, "coil_model_load_file")
  return adopt_model(out[0])
end

local function model_count(self, call, ctype, func)
  local h = model_handle(self, func)
  local out = ffi.new(ctype)
  check(call(h, out), nil, func)
  return tonumber(out[0])
end

--- 1-based index of a channel name (coil_model_channel_find).
function Model:channel_index(name)
  local h = model_handle(self, "coil_model_channel_find")
  local out = ffi.new("uint32_t[1]")
  check(lib.coil_model_channel_find(h, tostring(name), out), nil, "coil_model_channel_find")
  return out[0] + 1
end

--- The LTM items the model holds.
function Model:item_count()
  return model_count(self, lib.coil_model_item_count, "uint32_t[1]", "coil_model_item_count")
end

--- Bytes one actor of this model takes from its allocator.
function Model:actor_bytes()
  return model_count(self, lib.coil_model_get_actor_bytes, "uint64_t[1]",
                     "coil_model_get_actor_bytes")
end

--- Actors of this model not yet closed.
function Model:actor_count()
  return model_count(self, lib.coil_model_get_actor_count, "uint32_t[1]",
                     "coil_model_get_actor_count")
end

--- A new Decision for actor:step(t, decision) / actor:query(state, decision).
Model.decision = Coil.decision

--- Destroy the model now (twice is fine).  While actors of it are open it
-- raises STATUS.INVALID_ARGUMENT and stays as it is.
function Model:close()
  local h = self._h
  if h == nil then return end
  check(lib.coil_model_destroy(h), nil, "coil_model_destroy")
  self._h = nil
  ffi.gc(h, nil)
end

function Model:is_closed() return self._h == nil end

--- A new actor (coil_actor_create) with this COIL_NO_MATCH_RANDOM seed [0]:
-- the learner's config.seed draws what the learner draws in act mode.  The
-- actor keeps its model alive.
function Model:actor(seed)
  local h = model_handle(self, "coil_actor_create")
  seed = seed or 0
  if type(seed) == "number" and (seed < 0 or seed % 1 ~= 0 or seed >= 2 ^ 64) then
    fail("coil_actor_create: seed " .. tostring(seed) .. " is not an integer in [0, 2^64)")
  end
  local o = ffi.new("coil_actor_options")
  check(lib.coil_actor_options_init(o, ffi.sizeof(o)), nil, "coil_actor_options_init")
  o.seed = seed
  local out = ffi.new("coil_actor*[1]")
  check(lib.coil_actor_create(h, o, out), nil, "coil_actor_create")
  local model = self
  local actor = setmetatable({ model = model, _index = self._index,
                               _nperception = self._nperception,
                               perception_names = self.perception_names }, Actor)
  -- The finalizer holds the model: a model collected with its actors is
  -- destroyed only after them.
  actor._h = ffi.gc(out[0], function(a)
    lib.coil_actor_destroy(a)
    return model
  end)
  actor._perception = ffi.new("double[?]", self._nperception + 1)  -- +1: a long state
  actor._out = self:decision()
  return actor
end

Model.__tostring = function(self)
  if self._h == nil then return "coil.Model(closed)" end
  local names = {}
  for i, c in ipairs(self.channels) do names[i] = c.name end
  return "coil.Model(" .. table.concat(names, ", ") .. ")"
end

--- Set a perception channel (name or 1-based index) (coil_actor_channel_push).
function Actor:push(channel, value)
  local h = self._h
  if h == nil then fail("coil_actor_channel_push: " .. actor_closed) end
  local i
  if type(channel) == "number" then i = channel - 1 else i = self._index[channel] end
  if i == nil then i = self.model:channel_index(channel) - 1 end  -- raises UNKNOWN_CHANNEL
  local status = lib.coil_actor_channel_push(h, i, value)
  if status ~= 0 then raise(status, nil, "coil_actor_channel_push") end
end

--- Decide for the labels pushed at `timestamp` (coil_actor_step): returns
-- the actor's Decision, or fills `decision` (from model:decision()).
function Actor:step(timestamp, decision)
  local h = self._h
  if h == nil then fail("coil_actor_step: " .. actor_closed) end
  local d = decision or self._out
  local status = lib.coil_actor_step(h, timestamp, d._raw)
  if status ~= 0 then raise(status, nil, "coil_actor_step") end
  return fill(d)
end

--- The next step may carry any finite timestamp (coil_actor_clock_reset).
function Actor:reset_clock()
  local h = self._h
  if h == nil then fail("coil_actor_clock_reset: " .. actor_closed) end
  check(lib.coil_actor_clock_reset(h), nil, "coil_actor_clock_reset")
end

--- The model's decision for a state, as Coil:query (an array or a table
-- name -> label); the actor's state is left alone (coil_actor_query).
function Actor:query(state, decision)
  local h = self._h
  if h == nil then fail("coil_actor_query: " .. actor_closed) end
  local p = self._perception
  local n = #state
  if n == 0 and next(state) ~= nil then  -- by name
    local names = self.perception_names
    n = self._nperception
    for i = 1, n do
      local v = state[names[i]]
      if v == nil then fail("coil_actor_query: the state has no value for '" .. names[i] .. "'") end
      p[i - 1] = v
    end
  else
    if n > self._nperception then n = self._nperception + 1 end  -- WRONG_LENGTH below
    for i = 1, math.min(n, self._nperception) do p[i - 1] = state[i] end
  end
  local d = decision or self._out
  local status = lib.coil_actor_query(h, p, n, d._raw)
  if status ~= 0 then raise(status, nil, "coil_actor_query") end
  return fill(d)
end

--- A new Decision for step(t, decision) / query(state, decision).
function Actor:decision() return self.model:decision() end

--- Destroy the actor now (twice is fine; also done when it is collected).
function Actor:close()
  local h = self._h
  if h ~= nil then
    self._h = nil
    ffi.gc(h, nil)
    lib.coil_actor_destroy(h)
  end
end

function Actor:is_closed() return self._h == nil end

Actor.__tostring = function(self)
  if self._h == nil then return "coil.Actor(closed)" end
  return "coil.Actor(" .. tostring(self.model) .. ")"
end

-- ------------------------------------------------------------------
-- Feature extraction helpers.  Radians, anticlockwise.  None allocates.
-- ------------------------------------------------------------------
local out1 = ffi.new("double[1]")
local out_index = ffi.new("int32_t[1]")
local cone_c = ffi.new("coil_view_cone")
local xy_capacity = 64
local xy = ffi.new("double[?]", 2 * xy_capacity)

function M.wrap_angle(angle)
  local status = (lib or need()).coil_feature_wrap_angle(angle, out1)
  if status ~= 0 then raise(status, nil, "coil_feature_wrap_angle") end
  return out1[0]
end

function M.turn(before, after, dt, dead_band)
  local status = (lib or need()).coil_feature_classify_turn(before, after, dt, dead_band, out1)
  if status ~= 0 then raise(status, nil, "coil_feature_classify_turn") end
  return out1[0]
end

function M.motion(dx, dy, dt, heading, dead_band, forward_half_angle)
  local status = (lib or need()).coil_feature_classify_motion(dx, dy, dt, heading, dead_band,
                                                              forward_half_angle, out1)
  if status ~= 0 then raise(status, nil, "coil_feature_classify_motion") end
  return out1[0]
end

--- label, index (1-based, nil when none is visible) of the target nearest
-- the centre of view.  targets: an array of {x, y}, or an array of numbers
-- x1, y1, x2, y2, ... with `count` given; cone: {half_angle,
-- ahead_half_angle, range}.  Allocates nothing (more than 64 targets grow
-- a buffer once).
function M.bearing(x, y, heading, targets, cone, count)
  local l = lib or need()
  local n
  if count then
    n = count
    if n > xy_capacity then
      xy_capacity = n
      xy = ffi.new("double[?]", 2 * n)
    end
    for i = 0, 2 * n - 1 do xy[i] = targets[i + 1] end
  else
    n = #targets
    if n > xy_capacity then
      xy_capacity = n
      xy = ffi.new("double[?]", 2 * n)
    end
    for i = 1, n do
      local t = targets[i]
      xy[2 * i - 2], xy[2 * i - 1] = t[1], t[2]
    end
  end
  cone_c.struct_size = ffi.sizeof(cone_c)
  cone_c.half_angle, cone_c.ahead_half_angle = cone.half_angle, cone.ahead_half_angle
  cone_c.range = cone.range or 0
  local status = l.coil_feature_classify_bearing(x, y, heading, cone_c, xy, n, out1, out_index)
  if status ~= 0 then raise(status, nil, "coil_feature_classify_bearing") end
  local i = out_index[0]
  if i < 0 then return out1[0], nil end
  return out1[0], i + 1
end

if opts.library then M.load(opts.library) end
return M
