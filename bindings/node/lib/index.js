// libcoil for Node.js: learn a task by watching an expert play it.
//
//   const coil = require('coil');
//   coil.load('/path/to/libcoil.so.1');  // or $COIL_LIBRARY, or libcoil.so.1
//   const learner = new coil.Coil([
//     coil.action('rotation', [-1, 0, 1], { rest: 0 }),
//     coil.action('motion', [-1, 0, 1], { rest: 0 }),
//     coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 }),
//   ], { stm_capacity: 25 });
//
// Pure JavaScript over koffi.  The declarations are lib/decls.js, generated
// from the headers' COIL_CDEF blocks (tools/gen-decls.js; the tests check
// them).  Channel and item indices are 0-based, as in C.  Errors are thrown
// as CoilError, whose message is the library's sentence "coil_xxx: ...".
// Hot path: push, step and query allocate nothing on the JS heap: step and
// query return the learner's own Decision, whose fields read its native
// decision (decision.copy() keeps one; learner.decision() makes another).
'use strict';

const koffi = require('koffi');
const decls = require('./decls');

const ABI_MAJOR = 1;
const C = Object.freeze({ ...decls.stable.constants, ...decls.experimental.constants });

// ------------------------------------------------------------------
// Constants: coil.Status.BAD_VALUE === -6, coil.StatusName[-6] === 'BAD_VALUE'.
// ------------------------------------------------------------------
function group(prefix, extra) {
  const values = { ...extra };
  for (const [name, value] of Object.entries(C)) {
    if (name.startsWith(prefix)) values[name.slice(prefix.length)] = value;
  }
  const names = {};
  for (const [name, value] of Object.entries(values)) names[value] = name;
  return [Object.freeze(values), Object.freeze(names)];
}

const GROUPS = {
  Status: ['COIL_ERR_', { OK: C.COIL_OK }], Kind: ['COIL_KIND_'], Role: ['COIL_ROLE_'],
  Scale: ['COIL_SCALE_'], Mode: ['COIL_MODE_'], NoMatch: ['COIL_NO_MATCH_'], MiMeasure: ['COIL_MI_'],
  ConflictRule: ['COIL_CONFLICT_'], ItemKind: ['COIL_ITEM_'], Outcome: ['COIL_OUTCOME_'],
  LogLevel: ['COIL_LOG_'], Bearing: ['COIL_BEARING_'], Limit: ['COIL_MAX_'],
  Experimental: ['COIL_EXPERIMENTAL_'], Smoothing: ['COIL_SMOOTHING_'], Prototype: ['COIL_PROTOTYPE_'],
  Recurrence: ['COIL_RECURRENCE_'], RecordingEntry: ['COIL_RECORDING_'],
};
const E = {};
for (const [name, [prefix, extra]] of Object.entries(GROUPS)) {
  [E[name], E[name + 'Name']] = group(prefix, extra);
}
const NO_ITEM = C.COIL_NO_ITEM;

// A value the user wrote: a number, or a name of `group` in any case.
function member(groupName, value, where, keyword) {
  const g = E[groupName];
  if (typeof value === 'number' && Number.isInteger(value)) return value;
  if (typeof value === 'string' && Object.hasOwn(g, value.toUpperCase())) return g[value.toUpperCase()];
  throw new TypeError(`${where}: ${keyword}=${JSON.stringify(value)} is not a coil.${groupName} ` +
    `(${Object.keys(g).map((k) => k.toLowerCase()).join(', ')})`);
}

// ------------------------------------------------------------------
// Errors.
// ------------------------------------------------------------------
class CoilError extends Error {
  // status (a coil.Status value), statusName, function (the C call) and
  // message: the library's sentence (coil_error_get), "coil_xxx: ...".
  constructor(status, sentence, func) {
    super(sentence.startsWith(func + ': ') ? sentence : `${func}: ${sentence || E.StatusName[status] || status}`);
    this.name = 'CoilError';
    this.status = status;
    this.statusName = E.StatusName[status] || String(status);
    this.function = func;
  }
}

// ------------------------------------------------------------------
// The library and its declarations, given to koffi once per process.
// ------------------------------------------------------------------
let lib = null; // { path, fn: { coil_xxx: function }, types: {...} }
let types = null;

function koffiType(ctype) {
  // A header spelling as koffi takes it.
  if (ctype.includes('(*)')) return 'void*'; // a function pointer field (the allocator's)
  let m = ctype.match(/^(.*)\[(\d+)\]$/);
  if (m) return koffi.array(koffiType(m[1]), Number(m[2]));
  const bare = ctype.replace(/^const /, '').replace(/\*+$/, '');
  if (types.callbacks[bare]) {
    return koffi.pointer(types.callbacks[bare], (ctype.match(/\*/g) || []).length + 1);
  }
  return ctype.replace(/\* const\*/g, '**');
}

function declareTypes() {
  if (types) return types;
  types = { callbacks: {}, structs: {} };
  for (const part of [decls.stable, decls.experimental]) {
    for (const [name, target] of Object.entries(part.typedefs)) koffi.alias(name, target);
    for (const name of part.opaque) koffi.opaque(name);
    for (const [name, cb] of Object.entries(part.callbacks)) {
      types.callbacks[name] = koffi.proto(name, koffiType(cb.result), cb.params.map(([t]) => koffiType(t)));
    }
    for (const [name, fields] of Object.entries(part.structs)) {
      const def = {};
      for (const [t, field] of fields) def[field] = koffiType(t);
      types.structs[name] = koffi.struct(name, def);
    }
  }
  return types;
}

// Out-parameters (named out or out_*) of a scalar or pointer type are
// _Out_: koffi writes them back into the array or typed array given.  A
// struct is always passed as memory of the binding's (a Buffer or
// koffi.alloc), never through _Out_/_Inout_.
function paramType(ctype, name) {
  const t = koffiType(ctype);
  const pointee = ctype.replace(/^const /, '').replace(/\*$/, '');
  if (/^out(_|$)/.test(name) && ctype.endsWith('*') && !types.structs[pointee]) return koffi.out(t);
  return t;
}

// Every declared function; one the library lacks (a library older than
// the declarations) throws when called, not when loaded.
function bind(handle, part, path) {
  const out = {};
  for (const [name, f] of Object.entries(part.functions)) {
    try {
      out[name] = handle.func(name, koffiType(f.result), f.params.map(([t, n]) => paramType(t, n)));
    } catch (e) {
      out[name] = () => { throw new Error(`${name}: not in ${path} (${e.message})`); };
    }
  }
  return out;
}

// Load the shared library: `path` (a file path, or a name the dynamic
// loader finds), else $COIL_LIBRARY, else libcoil.so.1.  Called by itself on
// first use; a second call with another path throws.  Returns the module.
function load(path) {
  if (lib) {
    if (path && path !== lib.path) {
      throw new Error(`coil.load: the library is loaded already (${lib.path}), not ${path}`);
    }
    return module.exports;
  }
  const env = process.env.COIL_LIBRARY;
  const names = path ? [path] : (env ? [env] : [`libcoil.so.${ABI_MAJOR}`]);
  const errors = [];
  declareTypes();
  for (const name of names) {
    let handle;
    try {
      handle = koffi.load(name);
    } catch (e) {
      errors.push(`${name}: ${e.message}`);  // koffi's message does not name the file
      continue;
    }
    const fn = { ...bind(handle, decls.stable, name), ...bind(handle, decls.experimental, name) };
    const version = fn.coil_version_get();
    if (Math.floor(version / 10000) !== ABI_MAJOR) {
      throw new Error(`coil.load: ${name} is libcoil ${fn.coil_version_get_string()}; this package needs ABI ${ABI_MAJOR}`);
    }
    lib = { path: name, fn };
    return module.exports;
  }
  throw new Error('coil.load: cannot load the libcoil shared library (pass its path to coil.load, ' +
    `or set COIL_LIBRARY): ${errors.join('; ')}`);
}

function need() {
  if (!lib) load();
  return lib.fn;
}

function check(status, handle, func) {
  if (status !== 0) throw new CoilError(status, lib.fn.coil_error_get(handle), func);
}

const version = () => need().coil_version_get();
const versionString = () => need().coil_version_get_string();

// ------------------------------------------------------------------
// Configuration: an object of coil_config fields over the C defaults.
// ------------------------------------------------------------------
const HIDDEN = new Set(['struct_size', 'allocator', 'log', 'log_user', 'log_level', 'experimental']);
const CONFIG_FIELDS = Object.freeze(decls.stable.structs.coil_config.map(([, n]) => n)
  .filter((n) => !HIDDEN.has(n) && !n.startsWith('reserved')));
const CONFIG_ENUMS = { no_match_policy: 'NoMatch', mi_measure: 'MiMeasure', conflict_rule: 'ConflictRule' };
const EXPERIMENTAL_ENUMS = { mi_smoothing: 'Smoothing', item_prototype: 'Prototype', recurrence: 'Recurrence' };

function configBuffer(fields, where) {
  const fn = need();
  const Config = types.structs.coil_config;
  const raw = Buffer.alloc(koffi.sizeof(Config));
  check(fn.coil_config_init(raw, raw.length), null, 'coil_config_init');
  for (const [k, v0] of Object.entries(fields || {})) {
    if (k === 'experimental') {
      for (const [name, value] of Object.entries(v0)) {
        const knob = E.Experimental[name.toUpperCase()];
        if (knob === undefined) {
          throw new TypeError(`${where}: no experimental knob '${name}' (${Object.keys(E.Experimental).map((x) => x.toLowerCase()).join(', ')})`);
        }
        const v = EXPERIMENTAL_ENUMS[name] ? member(EXPERIMENTAL_ENUMS[name], value, where, name) : Number(value);
        check(fn.coil_config_set_experimental(raw, knob, v), null, 'coil_config_set_experimental');
      }
      continue;
    }
    if (!CONFIG_FIELDS.includes(k)) {
      throw new TypeError(`${where}: no config field '${k}' (fields: ${CONFIG_FIELDS.join(', ')}, experimental)`);
    }
    let v = CONFIG_ENUMS[k] ? member(CONFIG_ENUMS[k], v0, where, k) : v0;
    if (typeof v === 'boolean') v = v ? 1 : 0;
    const field = decls.stable.structs.coil_config.find(([, n]) => n === k)[0];
    if (field === 'uint64_t') v = BigInt(v);
    else if (typeof v !== 'number') throw new TypeError(`${where}: ${k}=${JSON.stringify(v0)} is not a number`);
    koffi.encode(raw, koffi.offsetof(Config, k), koffiType(field), v);
  }
  return raw;
}

// The defaults coil_config_init gives (the experimental knobs' under .experimental).
function defaultConfig() {
  const raw = configBuffer(null, 'coil.defaultConfig');
  const all = koffi.decode(raw, types.structs.coil_config);
  const out = {};
  for (const name of CONFIG_FIELDS) out[name] = typeof all[name] === 'bigint' ? Number(all[name]) : all[name];
  out.experimental = {};
  const value = new Float64Array(1);
  for (const [name, knob] of Object.entries(E.Experimental)) {
    check(lib.fn.coil_config_get_experimental(raw, knob, value), null, 'coil_config_get_experimental');
    out.experimental[name.toLowerCase()] = value[0];
  }
  return out;
}

// ------------------------------------------------------------------
// Channels.
// ------------------------------------------------------------------
const CHANNEL_OPTIONS = {
  action: ['rest', 'scale', 'snap', 'weight', 'label_names'],
  perception: ['initial', 'role', 'scale', 'snap', 'weight', 'label_names'],
};

function channel(kind, name, labels, options = {}) {
  const where = `coil.${kind}(${JSON.stringify(name)})`;
  if (typeof name !== 'string') throw new TypeError(`coil.${kind}: a channel needs a name (a string)`);
  if (!Array.isArray(labels)) throw new TypeError(`${where}: labels must be an array of numbers`);
  for (const k of Object.keys(options)) {
    if (!CHANNEL_OPTIONS[kind].includes(k)) {
      throw new TypeError(`${where}: no option '${k}' (it takes ${CHANNEL_OPTIONS[kind].join(', ')})`);
    }
  }
  const restKey = kind === 'action' ? 'rest' : 'initial';
  let rest = options[restKey];
  if (rest === undefined) {
    if (!labels.includes(0)) {
      throw new TypeError(`${where}: missing option '${restKey}' (one of its labels: ${labels.join(', ')}; 0, the default, is not one)`);
    }
    rest = 0;
  } else if (!labels.includes(rest)) {
    throw new TypeError(`${where}: ${restKey}=${rest} is not one of its labels (${labels.join(', ')})`);
  }
  return Object.freeze({
    kind: kind === 'action' ? E.Kind.ACTION : E.Kind.PERCEPTION, name, labels: [...labels], rest,
    role: options.role === undefined ? undefined : member('Role', options.role, where, 'role'),
    scale: options.scale === undefined ? undefined : member('Scale', options.scale, where, 'scale'),
    snap: options.snap, weight: options.weight,
    label_names: options.label_names === undefined ? undefined : [...options.label_names],
  });
}

const action = (name, labels, options) => channel('action', name, labels, options);
const perception = (name, labels, options) => channel('perception', name, labels, options);

let channelDefaults = null;
function channelDefs(channels) {
  const fn = need();
  if (!channelDefaults) {
    const raw = Buffer.alloc(koffi.sizeof(types.structs.coil_channel_def));
    check(fn.coil_channel_def_init(raw, raw.length), null, 'coil_channel_def_init');
    channelDefaults = koffi.decode(raw, types.structs.coil_channel_def);
  }
  if (!Array.isArray(channels)) throw new TypeError('coil.Coil: channels must be an array');
  return channels.map((c) => {
    const d = { ...channelDefaults, kind: c.kind, name: c.name, labels: c.labels, label_count: c.labels.length, rest: c.rest };
    if (c.label_names) d.label_names = c.label_names;
    for (const k of ['role', 'scale', 'weight']) if (c[k] !== undefined) d[k] = c[k];
    if (c.snap !== undefined) d.snap = c.snap ? 1 : 0;
    return d;
  });
}

// Bytes coil_create would ask the allocator for.
function memoryEstimate(channels, config) {
  const raw = configBuffer(config, 'coil.memoryEstimate');
  const defs = channelDefs(channels);
  const out = new BigUint64Array(1);
  check(lib.fn.coil_memory_estimate(raw, defs, defs.length, out), null, 'coil_memory_estimate');
  return Number(out[0]);
}

// ------------------------------------------------------------------
// Decisions: native memory read through views, reused call after call.
// ------------------------------------------------------------------
let decisionLayout = null;

// Native memory is the binding's: a Decision's is freed when the Decision
// is collected (never earlier: a view into freed memory would read garbage),
// a learner's instance by close() or, if it was never closed, when the
// learner is collected.
const decisionMemory = new FinalizationRegistry((pointers) => pointers.forEach((p) => koffi.free(p)));
const learnerMemory = new FinalizationRegistry(({ h, log }) => {
  lib.fn.coil_destroy(h);
  if (log) koffi.unregister(log);
});

class Decision {
  // outcome (a coil.Outcome value), outcomeName, itemId (null: no item),
  // itemKind (null: none), mutualInformation, confidence (0..1), actions (name -> label,
  // live: reads the native buffer).  copy() keeps the values.
  constructor(actionNames) {
    const T = types.structs.coil_decision;
    if (!decisionLayout) {
      decisionLayout = {};
      for (const f of ['struct_size', 'outcome', 'item_id', 'item_kind', 'mutual_information', 'actions',
        'actions_capacity', 'action_count', 'confidence', 'expected_item_id', 'surprise',
        'tree_leaf_cases', 'tree_leaf_agreeing', 'tree_leaf'])
        decisionLayout[f] = koffi.offsetof(T, f);
    }
    const n = actionNames.length;
    this._ptr = koffi.alloc(T, 1);
    this._actionsPtr = koffi.alloc('double', Math.max(n, 1));
    koffi.encode(this._ptr, T, {
      struct_size: koffi.sizeof(T), outcome: 0, item_id: 0, item_kind: -1, mutual_information: 0,
      actions: this._actionsPtr, actions_capacity: n, action_count: 0, confidence: 0,
      expected_item_id: 0, surprise: 0, tree_leaf_cases: 0, tree_leaf_agreeing: 0, tree_leaf: 0,
    });
    this._view = new DataView(koffi.view(this._ptr, koffi.sizeof(T)));
    this._values = new Float64Array(koffi.view(this._actionsPtr, 8 * Math.max(n, 1)));
    decisionMemory.register(this, [this._ptr, this._actionsPtr]);
    this.actionNames = actionNames;
    const values = this._values;
    const actions = {};
    actionNames.forEach((name, i) => {
      Object.defineProperty(actions, name, { get: () => values[i], enumerable: true });
    });
    this.actions = Object.freeze(actions);
  }

  get outcome() { return this._view.getInt32(decisionLayout.outcome, true); }
  get outcomeName() { return E.OutcomeName[this.outcome]; }
  get itemId() {
    const id = this._view.getUint32(decisionLayout.item_id, true);
    return id === NO_ITEM ? null : id;
  }
  get itemKind() {
    const kind = this._view.getInt32(decisionLayout.item_kind, true);
    return kind < 0 ? null : kind;
  }
  get mutualInformation() { return this._view.getFloat64(decisionLayout.mutual_information, true); }
  get actionCount() { return this._view.getUint32(decisionLayout.action_count, true); }
  get confidence() { return this._view.getFloat64(decisionLayout.confidence, true); }
  // Act mode: the Expectation item predicting what the action leads to (null: none).
  get expectedItemId() {
    const id = this._view.getUint32(decisionLayout.expected_item_id, true);
    return id === NO_ITEM ? null : id;
  }
  get surprise() { return this._view.getInt32(decisionLayout.surprise, true) !== 0; }
  // The SVII-A tree's leaf that decided (coil.Outcome.TREE; null: not the tree), and
  // its evidence: the weight of its cases, and of those proposing this action.
  get treeLeaf() {
    const leaf = this._view.getUint32(decisionLayout.tree_leaf, true);
    return leaf === 0 ? null : leaf;
  }
  get treeLeafCases() { return this._view.getFloat64(decisionLayout.tree_leaf_cases, true); }
  get treeLeafAgreeing() { return this._view.getFloat64(decisionLayout.tree_leaf_agreeing, true); }

  // A plain object with this decision's values, which no later call changes.
  copy() {
    return Object.freeze({
      outcome: this.outcome, outcomeName: this.outcomeName, itemId: this.itemId, itemKind: this.itemKind,
      mutualInformation: this.mutualInformation, confidence: this.confidence,
      expectedItemId: this.expectedItemId, surprise: this.surprise,
      treeLeaf: this.treeLeaf, treeLeafCases: this.treeLeafCases, treeLeafAgreeing: this.treeLeafAgreeing,
      actions: Object.freeze({ ...this.actions }),
    });
  }

  toJSON() { return this.copy(); }

  toString() {
    const acts = Object.entries(this.actions).map(([k, v]) => `${k}=${v}`).join(' ');
    return `Decision(${this.outcomeName}, item ${this.itemId}, I=${this.mutualInformation.toFixed(4)}, ` +
      `confidence ${this.confidence.toFixed(4)}, ${acts})`;
  }
}

const idOrNull = (v) => (v === NO_ITEM ? null : v);

// ------------------------------------------------------------------
// The learner.
// ------------------------------------------------------------------
class Coil {
  // new Coil(channels, config = {}, { log(level, message), logLevel })
  constructor(channels, config, options = {}) {
    const fn = need();
    for (const k of Object.keys(options)) {
      if (k !== 'log' && k !== 'logLevel') throw new TypeError(`coil.Coil: no option '${k}' (it takes log, logLevel)`);
    }
    const raw = configBuffer(config, 'coil.Coil');
    this._log = null;
    if (options.log) {
      const log = options.log;
      this._log = koffi.register((_user, level, message) => log(level, message), koffi.pointer(types.callbacks.coil_log_fn));
      const T = types.structs.coil_config;
      koffi.encode(raw, koffi.offsetof(T, 'log'), koffi.pointer(types.callbacks.coil_log_fn), this._log);
      koffi.encode(raw, koffi.offsetof(T, 'log_level'), 'int32_t',
        options.logLevel === undefined ? E.LogLevel.INFO : member('LogLevel', options.logLevel, 'coil.Coil', 'logLevel'));
    }
    const defs = channelDefs(channels);
    const out = [null];
    const status = fn.coil_create(raw, defs, defs.length, out);
    if (status !== 0) {
      if (this._log) koffi.unregister(this._log);
      throw new CoilError(status, fn.coil_error_get(null), 'coil_create');
    }
    this._adopt(out[0]);
  }

  _adopt(h) {
    const fn = lib.fn;
    this._h = h;
    learnerMemory.register(this, { h: this._h, log: this._log }, this);
    this._describe();
    this._push = fn.coil_channel_push;
    this._step = fn.coil_step;
    this._query = fn.coil_query;
  }

  // Model files (docs/FORMAT.md).  The model's bytes as a Buffer
  // (coil_save); with a path, also writes them to that file, replaced
  // whole or not at all (coil_save_file).
  save(path) {
    const h = this._live('coil_save');
    const size = new BigUint64Array(1);
    const status = lib.fn.coil_save(h, null, 0, size);
    if (status !== 0 && status !== E.Status.BUFFER_TOO_SMALL) this._fail(status, 'coil_save');
    const bytes = Buffer.alloc(Math.max(Number(size[0]), 1));
    check(lib.fn.coil_save(h, bytes, size[0], size), h, 'coil_save');
    if (path !== undefined && path !== null) {
      if (typeof path !== 'string') throw new TypeError('coil.Coil.save: path must be a string');
      check(lib.fn.coil_save_file(h, path), h, 'coil_save_file');
    }
    return bytes.subarray(0, Number(size[0]));
  }

  // A new learner from a model: a Buffer / Uint8Array of its bytes
  // (coil_load) or a file path (coil_load_file).  `channels` (as for new
  // Coil), when given, are the ones expected: a model declaring others
  // throws CoilError MODEL_SCHEMA.
  static load(source, channels) {
    const fn = need();
    const T = types.structs.coil_load_options;
    const raw = Buffer.alloc(koffi.sizeof(T));
    check(fn.coil_load_options_init(raw, raw.length), null, 'coil_load_options_init');
    const options = koffi.decode(raw, T);
    if (channels !== undefined && channels !== null) {
      const defs = channelDefs(channels);
      options.channels = defs;
      options.channel_count = defs.length;
    }
    const out = [null];
    let status;
    let func;
    if (source instanceof Uint8Array) {
      func = 'coil_load';
      status = fn.coil_load(source, source.length, options, out);
    } else if (typeof source === 'string') {
      func = 'coil_load_file';
      status = fn.coil_load_file(source, options, out);
    } else {
      throw new TypeError('coil.Coil.load: a Buffer of model bytes or a file path');
    }
    if (status !== 0) throw new CoilError(status, fn.coil_error_get(null), func);
    const self = Object.create(Coil.prototype);
    self._log = null;
    self._adopt(out[0]);
    return self;
  }

  _describe() {
    const fn = lib.fn;
    const h = this._h;
    const n = new Uint32Array(1);
    check(fn.coil_channel_count(h, n), h, 'coil_channel_count');
    const channels = [];
    for (let i = 0; i < n[0]; i++) {
      const kind = new Int32Array(1);
      const count = new Uint32Array(1);
      const name = [null];
      check(fn.coil_channel_get_kind(h, i, kind), h, 'coil_channel_get_kind');
      check(fn.coil_channel_get_label_count(h, i, count), h, 'coil_channel_get_label_count');
      check(fn.coil_channel_get_name(h, i, name), h, 'coil_channel_get_name');
      const labels = new Float64Array(Math.max(count[0], 1));
      check(fn.coil_channel_get_labels(h, i, labels, count[0], count), h, 'coil_channel_get_labels');
      let labelNames = null;
      for (let j = 0; j < count[0]; j++) {
        const label = [null];
        check(fn.coil_channel_get_label_name(h, i, j, label), h, 'coil_channel_get_label_name');
        if (label[0] !== null) (labelNames = labelNames || []).push(label[0]);
      }
      channels.push(Object.freeze({ index: i, name: name[0], kind: kind[0], labels: Object.freeze([...labels.subarray(0, count[0])]),
        labelNames: labelNames && Object.freeze(labelNames) }));
    }
    this.channels = Object.freeze(channels);
    this.actionNames = Object.freeze(channels.filter((c) => c.kind === E.Kind.ACTION).map((c) => c.name));
    this.perceptionNames = Object.freeze(channels.filter((c) => c.kind === E.Kind.PERCEPTION).map((c) => c.name));
    this._index = new Map();
    for (const c of channels) {
      this._index.set(c.name, c.index);
      this._index.set(c.index, c.index);
    }
    this._np = this.perceptionNames.length;
    this._state = new Float64Array(this._np + 1); // +1: a state too long
    this._out = new Decision(this.actionNames);
  }

  // The raw coil_t* address (still owned by the learner).
  get handle() { return this._live('coil.Coil.handle'); }

  get closed() { return this._h === null; }

  // coil_error_get: the sentence of the last failed call on this instance.
  get lastError() { return lib.fn.coil_error_get(this._live('coil.Coil.lastError')); }

  _live(func) {
    if (this._h === null) throw new Error(`${func}: the learner is closed`);
    return this._h;
  }

  _fail(status, func) {
    this._live(func);
    throw new CoilError(status, lib.fn.coil_error_get(this._h), func);
  }

  // Destroy the instance now (twice is fine); a learner never closed is
  // destroyed when it is collected.
  close() {
    if (this._h !== null) {
      const h = this._h;
      this._h = null;
      this._index = new Map();
      learnerMemory.unregister(this);
      lib.fn.coil_destroy(h);
    }
    if (this._log) {
      koffi.unregister(this._log);
      this._log = null;
    }
  }

  // The 0-based index of the channel called `name` (coil_channel_find).
  channelIndex(name) {
    const h = this._live('coil_channel_find');
    const out = new Uint32Array(1);
    check(lib.fn.coil_channel_find(h, String(name), out), h, 'coil_channel_find');
    return out[0];
  }

  // Set a channel (name or 0-based index) for the tick being built.
  push(channel, value) {
    const i = this._index.get(channel);
    if (i === undefined) return this._pushSlow(channel, value);
    const status = this._push(this._h, i, value);
    if (status !== 0) this._fail(status, 'coil_channel_push');
  }

  _pushSlow(channel, value) {
    const h = this._live('coil_channel_push');
    if (typeof channel === 'string') this.channelIndex(channel); // throws UNKNOWN_CHANNEL
    const status = lib.fn.coil_channel_push(h, Number(channel) >>> 0, value);
    if (status !== 0) this._fail(status, 'coil_channel_push');
  }

  // Close the tick starting at `timestamp`.  Returns the learner's Decision
  // (outcome NONE in observe mode), or fills and returns `into`.
  step(timestamp, into) {
    const d = into === undefined ? this._out : into;
    const status = this._step(this._h, timestamp, d._ptr);
    if (status !== 0) this._fail(status, 'coil_step');
    return d;
  }

  // A new Decision to pass as step(t, into) or query(state, into); its
  // native memory is freed when it is collected.
  decision() { return new Decision(this.actionNames); }

  get mode() {
    const h = this._live('coil_mode_get');
    const out = new Int32Array(1);
    check(lib.fn.coil_mode_get(h, out), h, 'coil_mode_get');
    return out[0];
  }

  // Switching mode also restarts the clock (coil_mode_set); 'act' or coil.Mode.ACT.
  set mode(mode) {
    const h = this._live('coil_mode_set');
    check(lib.fn.coil_mode_set(h, member('Mode', mode, 'coil.Coil', 'mode')), h, 'coil_mode_set');
  }

  // The next step may carry any finite timestamp (coil_clock_reset).
  resetClock() {
    const h = this._live('coil_clock_reset');
    check(lib.fn.coil_clock_reset(h), h, 'coil_clock_reset');
  }

  // The act-mode decision for a state: an array with one label per
  // perception channel (declaration order), or an object name -> label.
  // Returns the learner's Decision, or fills and returns `into`.
  query(state, into) {
    const s = this._state;
    let n;
    if (Array.isArray(state) || ArrayBuffer.isView(state)) {
      n = Math.min(state.length, this._np + 1);
      for (let i = 0; i < n; i++) s[i] = state[i];
    } else {
      n = this._np;
      const names = this.perceptionNames;
      for (let i = 0; i < n; i++) {
        const v = state[names[i]];
        if (v === undefined) throw new TypeError(`coil_query: the state has no value for '${names[i]}'`);
        s[i] = v;
      }
    }
    const d = into === undefined ? this._out : into;
    const status = this._query(this._h, s, n, d._ptr);
    if (status !== 0) this._fail(status, 'coil_query');
    return d;
  }

  // The whole policy: an array of rows in odometer order, each
  // { perception: {name: label}, actions, outcome, outcomeName, itemId,
  //   mutualInformation, runnerUpActions, runnerUpItemId, runnerUpMutualInformation }.
  policy() {
    const h = this._live('coil_policy_get');
    const T = types.structs.coil_policy_table;
    const raw = Buffer.alloc(koffi.sizeof(T));
    koffi.encode(raw, koffi.offsetof(T, 'struct_size'), 'uint32_t', koffi.sizeof(T));
    let status = lib.fn.coil_policy_get(h, raw);
    if (status !== 0 && status !== E.Status.BUFFER_TOO_SMALL) check(status, h, 'coil_policy_get');
    const head = koffi.decode(raw, T);
    const rows = head.row_count;
    const pc = head.perception_count;
    const ac = head.action_count;
    const alloc = (t, n) => koffi.alloc(t, Math.max(n, 1));
    const p = {
      perception: alloc('double', rows * pc), actions: alloc('double', rows * ac), runner_up_actions: alloc('double', rows * ac),
      mutual_information: alloc('double', rows), runner_up_mutual_information: alloc('double', rows),
      outcome: alloc('int32_t', rows), item_id: alloc('uint32_t', rows), runner_up_item_id: alloc('uint32_t', rows),
      confidence: alloc('double', rows),
    };
    try {
      koffi.encode(raw, T, { ...head, row_capacity: rows, ...p });
      if (rows > 0) check(lib.fn.coil_policy_get(h, raw), h, 'coil_policy_get');
      const view = (ptr, Type, n) => new Type(koffi.view(ptr, Type.BYTES_PER_ELEMENT * Math.max(n, 1)));
      const perception = view(p.perception, Float64Array, rows * pc);
      const actions = view(p.actions, Float64Array, rows * ac);
      const runner = view(p.runner_up_actions, Float64Array, rows * ac);
      const mi = view(p.mutual_information, Float64Array, rows);
      const runnerMi = view(p.runner_up_mutual_information, Float64Array, rows);
      const outcome = view(p.outcome, Int32Array, rows);
      const item = view(p.item_id, Uint32Array, rows);
      const runnerItem = view(p.runner_up_item_id, Uint32Array, rows);
      const confidence = view(p.confidence, Float64Array, rows);
      const out = [];
      for (let r = 0; r < rows; r++) {
        const row = { perception: {}, actions: {}, runnerUpActions: {}, outcome: outcome[r], outcomeName: E.OutcomeName[outcome[r]],
          itemId: idOrNull(item[r]), mutualInformation: mi[r], runnerUpItemId: idOrNull(runnerItem[r]),
          runnerUpMutualInformation: runnerMi[r], confidence: confidence[r] };
        this.perceptionNames.forEach((name, i) => { row.perception[name] = perception[r * pc + i]; });
        this.actionNames.forEach((name, i) => {
          row.actions[name] = actions[r * ac + i];
          row.runnerUpActions[name] = runner[r * ac + i];
        });
        out.push(row);
      }
      return out;
    } finally {
      for (const ptr of Object.values(p)) koffi.free(ptr);
    }
  }

  // Items in long-term memory now.
  itemCount() {
    const h = this._live('coil_item_count');
    const out = new Uint32Array(1);
    check(lib.fn.coil_item_count(h, out), h, 'coil_item_count');
    return out[0];
  }

  _item(read, arg, func) {
    const h = this._live(func);
    const T = types.structs.coil_item_info;
    const n = this.channels.length;
    const values = koffi.alloc('double', Math.max(n, 1));
    const raw = koffi.alloc(T, 1);
    try {
      koffi.encode(raw, T, { struct_size: koffi.sizeof(T), id: 0, kind: 0, support: 0, a_span: 0n, p_span: 0n,
        radius_a: 0, radius_p: 0, mutual_information: 0, created_at: 0, prototype: values, prototype_capacity: n,
        prototype_count: 0 });
      check(read(h, arg, raw), h, func);
      const info = koffi.decode(raw, T);
      const proto = new Float64Array(koffi.view(values, 8 * Math.max(n, 1)));
      const span = (mask) => this.channels.filter((c) => (BigInt(mask) >> BigInt(c.index)) & 1n).map((c) => c.name);
      const prototype = {};
      for (let i = 0; i < Math.min(info.prototype_count, n); i++) {
        if (!Number.isNaN(proto[i])) prototype[this.channels[i].name] = proto[i];
      }
      return Object.freeze({ id: info.id, kind: info.kind, kindName: E.ItemKindName[info.kind], support: info.support,
        aSpan: span(info.a_span), pSpan: span(info.p_span), radiusA: info.radius_a, radiusP: info.radius_p,
        mutualInformation: info.mutual_information, createdAt: info.created_at, prototype });
    } finally {
      koffi.free(values);
      koffi.free(raw);
    }
  }

  // Item `index` of LTM (0 = the oldest held): a snapshot order that a
  // later step may shift; follow an item by its id (findItem).
  item(index) { return this._item(lib.fn.coil_item_get, index, 'coil_item_get'); }

  // The item with this id; CoilError NOT_FOUND once LTM no longer holds it.
  findItem(id) { return this._item(lib.fn.coil_item_find, id, 'coil_item_find'); }

  // All of LTM, oldest first.
  items() {
    const list = [];
    for (let i = 0, n = this.itemCount(); i < n; i++) list.push(this.item(i));
    return list;
  }

  // The counters of coil_stats, as an object of numbers.
  stats() {
    const h = this._live('coil_stats_get');
    const T = types.structs.coil_stats;
    const raw = Buffer.alloc(koffi.sizeof(T));
    raw.writeUInt32LE(koffi.sizeof(T), 0);
    check(lib.fn.coil_stats_get(h, raw), h, 'coil_stats_get');
    const s = koffi.decode(raw, T);
    const out = {};
    for (const [k, v] of Object.entries(s)) if (k !== 'struct_size' && !k.startsWith('reserved')) out[k] = Number(v);
    return out;
  }

  toString() {
    return this._h === null ? 'coil.Coil(closed)' : `coil.Coil(${this.channels.map((c) => c.name).join(', ')})`;
  }
}

// ------------------------------------------------------------------
// One model, many actors (docs/ACTORS.md).  A Model is a read-only
// snapshot of what a learner learned; an Actor is one bot acting from it.
// Models and actors hold no error sentence: their errors carry the calling
// thread's (coil_error_get(NULL)).
// ------------------------------------------------------------------
const modelMemory = new FinalizationRegistry((h) => lib.fn.coil_model_destroy(h));
// An actor's held value holds its model: a model collected with its actors
// is destroyed only after them.
const actorMemory = new FinalizationRegistry(({ h }) => lib.fn.coil_actor_destroy(h));

function threadFail(status, func) {
  throw new CoilError(status, lib.fn.coil_error_get(null), func);
}

class Model {
  // new Model(learner): a copy of the learner's learned state now
  // (coil_model_create), so the learner may go on learning or be closed.
  constructor(learner) {
    const fn = need();
    if (!(learner instanceof Coil)) throw new TypeError('coil.Model: a coil.Coil learner');
    const out = [null];
    const status = fn.coil_model_create(learner._live('coil_model_create'), out);
    if (status !== 0) threadFail(status, 'coil_model_create');
    this._adopt(out[0]);
  }

  // A model from a Buffer / Uint8Array of a model's bytes (coil_model_load)
  // or a file path (coil_model_load_file).
  static load(source) {
    const fn = need();
    const out = [null];
    let status;
    let func;
    if (source instanceof Uint8Array) {
      func = 'coil_model_load';
      status = fn.coil_model_load(source, source.length, null, out);
    } else if (typeof source === 'string') {
      func = 'coil_model_load_file';
      status = fn.coil_model_load_file(source, null, out);
    } else {
      throw new TypeError('coil.Model.load: a Buffer of model bytes or a file path');
    }
    if (status !== 0) threadFail(status, func);
    const self = Object.create(Model.prototype);
    self._adopt(out[0]);
    return self;
  }

  _adopt(h) {
    const fn = lib.fn;
    this._h = h;
    modelMemory.register(this, h, this);
    const n = new Uint32Array(1);
    const counted = fn.coil_model_channel_count(h, n);
    if (counted !== 0) threadFail(counted, 'coil_model_channel_count');
    const channels = [];
    for (let i = 0; i < n[0]; i++) {
      const kind = new Int32Array(1);
      const name = [null];
      let status = fn.coil_model_channel_get_kind(h, i, kind);
      if (status !== 0) threadFail(status, 'coil_model_channel_get_kind');
      status = fn.coil_model_channel_get_name(h, i, name);
      if (status !== 0) threadFail(status, 'coil_model_channel_get_name');
      channels.push(Object.freeze({ index: i, name: name[0], kind: kind[0] }));
    }
    this.channels = Object.freeze(channels);
    this.actionNames = Object.freeze(channels.filter((c) => c.kind === E.Kind.ACTION).map((c) => c.name));
    this.perceptionNames = Object.freeze(channels.filter((c) => c.kind === E.Kind.PERCEPTION).map((c) => c.name));
    this._index = new Map();
    for (const c of channels) {
      this._index.set(c.name, c.index);
      this._index.set(c.index, c.index);
    }
  }

  get closed() { return this._h === null; }

  _live(func) {
    if (this._h === null) throw new Error(`${func}: the model is closed`);
    return this._h;
  }

  _get(func, Type) {
    const out = new Type(1);
    const status = lib.fn[func](this._live(func), out);
    if (status !== 0) threadFail(status, func);
    return Number(out[0]);
  }

  // The 0-based index of the channel called `name` (coil_model_channel_find).
  channelIndex(name) {
    const out = new Uint32Array(1);
    const status = lib.fn.coil_model_channel_find(this._live('coil_model_channel_find'), String(name), out);
    if (status !== 0) threadFail(status, 'coil_model_channel_find');
    return out[0];
  }

  // The LTM items the model holds.
  itemCount() { return this._get('coil_model_item_count', Uint32Array); }

  // Bytes one actor of this model takes from its allocator.
  actorBytes() { return this._get('coil_model_get_actor_bytes', BigUint64Array); }

  // Actors of this model not yet closed.
  actorCount() { return this._get('coil_model_get_actor_count', Uint32Array); }

  // A new Decision for actor.step(t, into) / actor.query(state, into).
  decision() { return new Decision(this.actionNames); }

  // A new actor (coil_actor_create); seed: its COIL_NO_MATCH_RANDOM stream
  // [0] (the learner's config.seed draws what the learner draws in act
  // mode).  The actor keeps its model alive.
  actor({ seed = 0 } = {}) {
    const h = this._live('coil_actor_create');
    if (!((typeof seed === 'number' && Number.isSafeInteger(seed) && seed >= 0) ||
      (typeof seed === 'bigint' && seed >= 0n && seed < (1n << 64n)))) {
      throw new TypeError(`coil_actor_create: seed ${seed} is not an integer in [0, 2^64)`);
    }
    const T = types.structs.coil_actor_options;
    const raw = Buffer.alloc(koffi.sizeof(T));
    let status = lib.fn.coil_actor_options_init(raw, raw.length);
    if (status !== 0) threadFail(status, 'coil_actor_options_init');
    koffi.encode(raw, koffi.offsetof(T, 'seed'), 'uint64_t', BigInt(seed));
    const out = [null];
    status = lib.fn.coil_actor_create(h, raw, out);
    if (status !== 0) threadFail(status, 'coil_actor_create');
    return new Actor(this, out[0]);
  }

  // Destroy the model now (twice is fine).  While actors of it are open it
  // throws CoilError INVALID_ARGUMENT and stays as it is.
  close() {
    if (this._h === null) return;
    const status = lib.fn.coil_model_destroy(this._h);
    if (status !== 0) threadFail(status, 'coil_model_destroy');
    this._h = null;
    modelMemory.unregister(this);
  }

  toString() {
    return this._h === null ? 'coil.Model(closed)' : `coil.Model(${this.channels.map((c) => c.name).join(', ')})`;
  }
}

class Actor {
  // From model.actor({ seed }).
  constructor(model, h) {
    this.model = model; // the model outlives its actors
    this._h = h;
    actorMemory.register(this, { h, model }, this);
    this._index = model._index;
    this.perceptionNames = model.perceptionNames;
    this._np = model.perceptionNames.length;
    this._state = new Float64Array(this._np + 1); // +1: a state too long
    this._out = model.decision();
    this._push = lib.fn.coil_actor_channel_push;
    this._step = lib.fn.coil_actor_step;
    this._query = lib.fn.coil_actor_query;
  }

  get closed() { return this._h === null; }

  _live(func) {
    if (this._h === null) throw new Error(`${func}: the actor is closed`);
    return this._h;
  }

  _fail(status, func) {
    this._live(func);
    threadFail(status, func);
  }

  // Set a perception channel (name or 0-based index) (coil_actor_channel_push).
  push(channel, value) {
    const i = this._index.get(channel);
    if (i === undefined) return this._pushSlow(channel, value);
    const status = this._push(this._h, i, value);
    if (status !== 0) this._fail(status, 'coil_actor_channel_push');
  }

  _pushSlow(channel, value) {
    const h = this._live('coil_actor_channel_push');
    if (typeof channel === 'string') this.model.channelIndex(channel); // throws UNKNOWN_CHANNEL
    const status = lib.fn.coil_actor_channel_push(h, Number(channel) >>> 0, value);
    if (status !== 0) this._fail(status, 'coil_actor_channel_push');
  }

  // Decide for the labels pushed at `timestamp` (coil_actor_step).
  // Returns the actor's Decision, or fills and returns `into`.
  step(timestamp, into) {
    const d = into === undefined ? this._out : into;
    const status = this._step(this._h, timestamp, d._ptr);
    if (status !== 0) this._fail(status, 'coil_actor_step');
    return d;
  }

  // The next step may carry any finite timestamp (coil_actor_clock_reset).
  resetClock() {
    const status = lib.fn.coil_actor_clock_reset(this._live('coil_actor_clock_reset'));
    if (status !== 0) threadFail(status, 'coil_actor_clock_reset');
  }

  // The model's decision for a state, as Coil's query (an array or an
  // object name -> label); the actor's state is left alone.
  query(state, into) {
    const s = this._state;
    let n;
    if (Array.isArray(state) || ArrayBuffer.isView(state)) {
      n = Math.min(state.length, this._np + 1);
      for (let i = 0; i < n; i++) s[i] = state[i];
    } else {
      n = this._np;
      const names = this.perceptionNames;
      for (let i = 0; i < n; i++) {
        const v = state[names[i]];
        if (v === undefined) throw new TypeError(`coil_actor_query: the state has no value for '${names[i]}'`);
        s[i] = v;
      }
    }
    const d = into === undefined ? this._out : into;
    const status = this._query(this._h, s, n, d._ptr);
    if (status !== 0) this._fail(status, 'coil_actor_query');
    return d;
  }

  // A new Decision for step(t, into) / query(state, into).
  decision() { return this.model.decision(); }

  // Destroy the actor now (twice is fine); one never closed is destroyed
  // when it is collected.
  close() {
    if (this._h !== null) {
      const h = this._h;
      this._h = null;
      this._index = new Map();
      actorMemory.unregister(this);
      lib.fn.coil_actor_destroy(h);
    }
  }

  toString() { return this._h === null ? 'coil.Actor(closed)' : `coil.Actor(${this.model})`; }
}

// ------------------------------------------------------------------
// Feature extraction helpers (DESIGN.md step 1).  Radians, anticlockwise.
// None allocates on the JS heap.
// ------------------------------------------------------------------
const out1 = new Float64Array(1);
const outIndex = new Int32Array(1);
let conePtr = null;
let coneView = null;
let xy = new Float64Array(128);

function helper(status, func) {
  if (status !== 0) throw new CoilError(status, lib.fn.coil_error_get(null), func);
  return out1[0];
}

const wrapAngle = (angle) => helper(need().coil_feature_wrap_angle(angle, out1), 'coil_feature_wrap_angle');
const turn = (before, after, dt, deadBand) =>
  helper(need().coil_feature_classify_turn(before, after, dt, deadBand, out1), 'coil_feature_classify_turn');
const motion = (dx, dy, dt, heading, deadBand, forwardHalfAngle) =>
  helper(need().coil_feature_classify_motion(dx, dy, dt, heading, deadBand, forwardHalfAngle, out1), 'coil_feature_classify_motion');

// The bearing class of the visible target nearest the centre of view, and
// its index: bearing(x, y, heading, targets, { halfAngle, aheadHalfAngle,
// range }) -> [label, index or null].  targets: an array of [x, y], or a
// Float64Array x0, y0, x1, y1, ...  With `into` (an array of 2), fills it
// instead of making a new array.
function bearing(x, y, heading, targets, cone, into) {
  const fn = need();
  if (conePtr === null) {
    const T = types.structs.coil_view_cone;
    conePtr = koffi.alloc(T, 1);
    coneView = new DataView(koffi.view(conePtr, koffi.sizeof(T)));
    coneView.setUint32(koffi.offsetof(T, 'struct_size'), koffi.sizeof(T), true);
    coneView.setUint32(koffi.offsetof(T, 'reserved0'), 0, true);
    coneView.offsets = [koffi.offsetof(T, 'half_angle'), koffi.offsetof(T, 'ahead_half_angle'), koffi.offsetof(T, 'range')];
  }
  const [oh, oa, or] = coneView.offsets;
  coneView.setFloat64(oh, cone.halfAngle, true);
  coneView.setFloat64(oa, cone.aheadHalfAngle, true);
  coneView.setFloat64(or, cone.range || 0, true);
  let flat;
  let n;
  if (targets instanceof Float64Array) {
    flat = targets;
    n = targets.length >> 1;
  } else {
    n = targets.length;
    if (2 * n > xy.length) xy = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) {
      xy[2 * i] = targets[i][0];
      xy[2 * i + 1] = targets[i][1];
    }
    flat = xy;
  }
  const status = fn.coil_feature_classify_bearing(x, y, heading, conePtr, flat, n, out1, outIndex);
  if (status !== 0) throw new CoilError(status, fn.coil_error_get(null), 'coil_feature_classify_bearing');
  const index = outIndex[0] < 0 ? null : outIndex[0];
  if (into) {
    into[0] = out1[0];
    into[1] = index;
    return into;
  }
  return [out1[0], index];
}

module.exports = {
  ABI_MAJOR, NO_ITEM, constants: C, decls, load, version, versionString, CoilError, Coil, Decision, Model, Actor,
  action, perception, defaultConfig, memoryEstimate, CONFIG_FIELDS, wrapAngle, turn, motion, bearing,
  get libraryPath() { return lib ? lib.path : null; },
  get fn() { return need(); },
  ...E,
};
