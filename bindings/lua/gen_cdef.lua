-- Writes (or checks) the C declarations shipped inside bindings/lua/coil.lua:
-- the COIL_CDEF blocks of coil/coil.h and coil/coil_experimental.h, with the
-- comments, the word COIL_API and the blank lines taken out.
--
--   luajit bindings/lua/gen_cdef.lua [INCLUDE_DIR]          rewrite coil.lua
--   luajit bindings/lua/gen_cdef.lua --check [INCLUDE_DIR]  exit 1 if stale
--
-- INCLUDE_DIR holds coil/coil.h (default: the source tree's include/).  Also
-- a module: require "gen_cdef" gives extract, shipped, compare.
local M = {}

local function read(path)
  local f, err = io.open(path, "rb")
  if not f then error(err, 0) end
  local s = f:read("*a")
  f:close()
  return s
end

local function lines(text)
  local out = {}
  for line in (text:gsub("\r\n", "\n") .. "\n"):gmatch("(.-)\n") do out[#out + 1] = line end
  return out
end

--- The declarations of a header text: what follows the comment that opens
-- with "/* COIL_CDEF_BEGIN", up to the line that is exactly end_line
-- ("/* COIL_CDEF_END */", or "/* COIL_CDEF_END (experimental) */"), with
-- comments, COIL_API, trailing spaces and blank lines removed.  Both markers
-- are whole lines, so a marker's text quoted inside a comment is not one.
function M.extract(text, end_line, what)
  what = what or "the header"
  local all = lines(text)
  local first, last
  for i, line in ipairs(all) do
    if line:find("^/%* COIL_CDEF_BEGIN") then
      if first then error(what .. ": two lines open a COIL_CDEF_BEGIN comment", 0) end
      first = i
    elseif first and line:gsub("%s+$", "") == end_line then
      last = i
      break
    end
  end
  if not first then error(what .. ": no line starts with /* COIL_CDEF_BEGIN", 0) end
  if not last then error(what .. ": no line " .. end_line .. " after COIL_CDEF_BEGIN", 0) end
  local body = table.concat(all, "\n", first, last - 1)
  local close = body:find("*/", 1, true)  -- the end of the opening comment
  body = body:sub(close + 2):gsub("/%*.-%*/", ""):gsub("COIL_API%s+", "")
  local out = {}
  for _, line in ipairs(lines(body)) do
    line = line:gsub("%s+$", "")
    if line ~= "" then out[#out + 1] = line end
  end
  return table.concat(out, "\n") .. "\n"
end

M.BEGIN = "-- BEGIN GENERATED DECLARATIONS"
M.END = "-- END GENERATED DECLARATIONS"

--- The two blocks, as coil.lua holds them, from INCLUDE_DIR's headers.
function M.from_headers(include)
  local h = include .. "/coil/coil.h"
  local x = include .. "/coil/coil_experimental.h"
  return M.extract(read(h), "/* COIL_CDEF_END */", h),
         M.extract(read(x), "/* COIL_CDEF_END (experimental) */", x)
end

local function region(cdef, experimental)
  return M.BEGIN .. " (luajit bindings/lua/gen_cdef.lua, from include/coil/coil.h and\n" ..
         "-- coil_experimental.h's COIL_CDEF blocks: do not edit by hand)\n" ..
         "local CDEF = [==[\n" .. cdef .. "]==]\n" ..
         "local EXPERIMENTAL_CDEF = [==[\n" .. experimental .. "]==]\n" .. M.END
end

local function split(source)
  local a = source:find(M.BEGIN, 1, true)
  local b = source:find(M.END, 1, true)
  if not a or not b then error("coil.lua: no " .. M.BEGIN .. " ... " .. M.END .. " region", 0) end
  return source:sub(1, a - 1), source:sub(a, b + #M.END - 1), source:sub(b + #M.END)
end

--- The names a block declares: functions, typedefs and structs, enum
-- constants (a set name -> true).
local function names(block)
  local out = {}
  for name in block:gmatch("(coil_[%w_]+)%s*%(") do out[name] = true end
  for name in block:gmatch("%(%*%s*(coil_[%w_]+)%)") do out[name] = true end
  for name in block:gmatch("}%s*(coil_[%w_]+)%s*;") do out[name] = true end
  for name in block:gmatch("(COIL_[%u%d_]+)%s*=") do out[name] = true end
  return out
end

local function difference(a, b)
  local list = {}
  for k in pairs(a) do if not b[k] then list[#list + 1] = k end end
  table.sort(list)
  return list
end

--- nil when `shipped` is `wanted`; else a sentence saying what differs.
function M.compare(shipped, wanted, what)
  if shipped == wanted then return nil end
  local have, want = names(shipped), names(wanted)
  local missing, extra = difference(want, have), difference(have, want)
  local parts = {}
  if #missing > 0 then parts[#parts + 1] = "in the header only: " .. table.concat(missing, ", ") end
  if #extra > 0 then parts[#parts + 1] = "in the binding only: " .. table.concat(extra, ", ") end
  if #parts == 0 then
    local a, b = lines(shipped), lines(wanted)
    for i = 1, math.max(#a, #b) do
      if a[i] ~= b[i] then
        parts[1] = ("first difference at line %d: binding %q, header %q"):format(i, a[i] or "",
                                                                                 b[i] or "")
        break
      end
    end
  end
  return what .. " differ from the header's (" .. table.concat(parts, "; ") .. ")"
end

--- The blocks shipped in coil.lua's source text.
function M.shipped(source)
  local _, mid = split(source)
  local cdef = mid:match("local CDEF = %[==%[\n(.-)%]==%]")
  local experimental = mid:match("local EXPERIMENTAL_CDEF = %[==%[\n(.-)%]==%]")
  return cdef, experimental
end

--- nil when coil.lua's declarations are the headers'; else what to do
-- (`command`: how to regenerate them, default the generator with `include`).
function M.check(coil_lua, include, command)
  local cdef, experimental = M.from_headers(include)
  local have, have_x = M.shipped(read(coil_lua))
  local problems = {}
  problems[#problems + 1] = M.compare(have, cdef, "coil.lua's declarations of coil.h")
  problems[#problems + 1] = M.compare(have_x, experimental,
                                      "coil.lua's declarations of coil_experimental.h")
  if #problems == 0 then return nil end
  return table.concat(problems, "\n") .. "\nRegenerate them from the repository's root: " ..
         (command or ("luajit bindings/lua/gen_cdef.lua " .. include)) ..
         " (then commit bindings/lua/coil.lua and rerun luajit bindings/lua/tests/test_coil.lua)"
end

local function main(args)
  local here = debug.getinfo(1, "S").source:sub(2):match("^(.*)/[^/]*$") or "."
  local coil_lua = here .. "/coil.lua"
  local check = args[1] == "--check"
  local given = args[check and 2 or 1]
  local include = given or (here .. "/../../include")
  if check then
    local problem = M.check(coil_lua, include, "luajit bindings/lua/gen_cdef.lua" ..
                                                 (given and (" " .. given) or ""))
    if problem then
      io.stderr:write(problem, "\n")
      os.exit(1)
    end
    print("gen_cdef: bindings/lua/coil.lua's declarations are " .. include .. "'s")
    return
  end
  local before, _, after = split(read(coil_lua))
  local f = assert(io.open(coil_lua, "wb"))
  f:write(before, region(M.from_headers(include)), after)
  f:close()
  print("gen_cdef: wrote the declarations of " .. include .. "/coil into " .. coil_lua)
end

if ... ~= "gen_cdef" then main(arg or {}) end
return M
