// Renders the coil report from the JSON in #coil-data.  No framework, no
// network.  On success document.title ends in "[rendered]" and
// #coil-rendered exists (CI checks both); on an error the page says so
// and the title ends in "[failed]".
"use strict";
(function () {
  var SVGNS = "http://www.w3.org/2000/svg";
  // A lane's rest label is grey; its other labels take these in turn.
  var REST = "#e4e8ee";
  var PALETTE = ["#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948",
                 "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"];
  function laneColour(lane, label) {
    if (label === lane.rest) return REST;
    return PALETTE[(label < lane.rest ? label : label - 1) % PALETTE.length];
  }

  function el(tag, attrs, children) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) {
      if (k === "text") e.textContent = attrs[k];
      else e.setAttribute(k, attrs[k]);
    }
    (children || []).forEach(function (c) { if (c) e.appendChild(c); });
    return e;
  }
  function svg(tag, attrs) {
    var e = document.createElementNS(SVGNS, tag);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    return e;
  }
  function fixed(x, n) { return x === null || x === undefined ? "-" : Number(x).toFixed(n); }

  var data = JSON.parse(document.getElementById("coil-data").textContent);
  var byName = {};
  data.channels.forEach(function (c) { byName[c.name] = c; });

  // A channel's label value as text: its name when the channel has names.
  function labelText(channel, value) {
    var c = byName[channel];
    var i = c.labels.indexOf(value);
    if (c.label_names && i >= 0) return c.label_names[i];
    return String(value);
  }
  function assignments(obj) {
    return Object.keys(obj).map(function (k) { return k + "=" + labelText(k, obj[k]); }).join(" ");
  }

  function summary() {
    var p = data.channels.filter(function (c) { return c.kind === "perception"; }).length;
    document.getElementById("title").textContent = "coil report: " + data.model;
    document.getElementById("summary").textContent =
        "Model " + data.model + (data.demo ? ", demonstration " + data.demo : "") + ". " +
        (data.channels.length - p) + " action and " + p + " perception channels; " +
        data.items.length + " items; " + data.policy.rows.length + " perceptual states. " +
        "Perception channels found relevant: " +
        (data.relevant.length ? data.relevant.join(", ") : "none") + ". libcoil " + data.library + ".";
  }

  // ------------------------------------------------------------ policy
  var cellsByItem = {};
  function policyCell(row) {
    var td = el("td", {"class": row.outcome});
    td.appendChild(el("div", {"class": "cell-action", text: assignments(row.actions)}));
    var meta = row.outcome.replace("_", " ");
    if (row.item) meta += ", item " + row.item + ", I=" + fixed(row.mutual_information, 2);
    td.appendChild(el("div", {"class": "cell-meta", text: meta}));
    var ru = row.runner_up;
    td.title = assignments(row.state) + "\nrunner-up: " +
        (ru.item ? "item " + ru.item + " (I=" + fixed(ru.mutual_information, 2) + "): " +
                   assignments(ru.actions) : "none");
    (cellsByItem[row.item] = cellsByItem[row.item] || []).push(td);
    return td;
  }
  function labelsOf(name) {
    var c = byName[name];
    return c.labels.map(function (v) { return labelText(name, v); });
  }
  function grid(rows, rowCh, colCh) {
    var table = el("table", {"class": "grid"});
    var head = el("tr", {}, [el("th", {text: rowCh + " \\ " + colCh})]);
    byName[colCh].labels.forEach(function (v) { head.appendChild(el("th", {text: labelText(colCh, v)})); });
    table.appendChild(head);
    byName[rowCh].labels.forEach(function (rv) {
      var tr = el("tr", {}, [el("th", {text: labelText(rowCh, rv)})]);
      byName[colCh].labels.forEach(function (cv) {
        var row = rows.filter(function (r) { return r.state[rowCh] === rv && r.state[colCh] === cv; })[0];
        tr.appendChild(row ? policyCell(row) : el("td", {text: "-"}));
      });
      table.appendChild(tr);
    });
    return table;
  }
  function policy() {
    var box = document.getElementById("policy-grid");
    var pc = data.policy.perception, rows = data.policy.rows;
    if (pc.length === 1) {
      var table = el("table", {"class": "grid"});
      var head = el("tr", {}, [el("th", {text: pc[0]})]);
      var tr = el("tr", {}, [el("th", {text: "decision"})]);
      rows.forEach(function (r) {
        head.appendChild(el("th", {text: labelText(pc[0], r.state[pc[0]])}));
        tr.appendChild(policyCell(r));
      });
      table.appendChild(head);
      table.appendChild(tr);
      box.appendChild(table);
      return;
    }
    if (pc.length === 2) { box.appendChild(grid(rows, pc[0], pc[1])); return; }
    // More channels: one 2-D grid over the first two per combination of
    // the others, while that stays readable; a flat table beyond.
    var groups = {}, order = [];
    rows.forEach(function (r) {
      var key = pc.slice(2).map(function (c) { return c + "=" + labelText(c, r.state[c]); }).join(", ");
      if (!groups[key]) { groups[key] = []; order.push(key); }
      groups[key].push(r);
    });
    if (order.length <= 64) {
      order.forEach(function (key) {
        box.appendChild(el("h3", {text: key}));
        box.appendChild(grid(groups[key], pc[0], pc[1]));
      });
      return;
    }
    var flat = el("table");
    flat.appendChild(el("tr", {}, pc.map(function (c) { return el("th", {text: c}); })
        .concat([el("th", {text: "decision"})])));
    rows.forEach(function (r) {
      flat.appendChild(el("tr", {}, pc.map(function (c) { return el("td", {text: labelText(c, r.state[c])}); })
          .concat([policyCell(r)])));
    });
    box.appendChild(flat);
  }

  // ------------------------------------------------------------ items
  function prototypeText(item, span) {
    return span.map(function (c) {
      var v = item.prototype[c], ch = byName[c];
      var exact = ch.labels.indexOf(v) >= 0;
      return c + (exact ? "=" + labelText(c, v) : "~" + fixed(v, 3));
    }).join(" ");
  }
  function items() {
    var box = document.getElementById("item-table");
    if (!data.items.length) { box.appendChild(el("p", {text: "No items: nothing was learned."})); return; }
    var table = el("table");
    table.appendChild(el("tr", {}, ["id", "kind", "P-span", "P-prototype", "r_p", "A-span",
        "A-prototype", "r_a", "I", "support", "made at (s)", "decides"].map(function (h) {
      return el("th", {text: h});
    })));
    data.items.forEach(function (it) {
      var decides = (cellsByItem[it.id] || []).length;
      var kind = it.kind === "motivation" ? "M" : "E";
      var tr = el("tr", {"class": "item-row", id: "item-" + it.id}, [
        el("td", {"class": "num", text: it.id}),
        el("td", {"class": "kind-" + kind, text: kind}),
        el("td", {text: "{" + it.p_span.join(", ") + "}"}),
        el("td", {text: prototypeText(it, it.p_span)}),
        el("td", {"class": "num", text: fixed(it.radius_p, 3)}),
        el("td", {text: "{" + it.a_span.join(", ") + "}"}),
        el("td", {text: prototypeText(it, it.a_span)}),
        el("td", {"class": "num", text: fixed(it.radius_a, 3)}),
        el("td", {"class": "num", text: fixed(it.mutual_information, 3)}),
        el("td", {"class": "num", text: it.support}),
        el("td", {"class": "num", text: fixed(it.created_at, 1)}),
        el("td", {"class": "num", text: decides + (decides === 1 ? " state" : " states")})]);
      tr.addEventListener("click", function () { select(it.id, tr); });
      table.appendChild(tr);
    });
    box.appendChild(table);
  }
  function select(id, tr) {
    document.querySelectorAll("td.marked").forEach(function (td) { td.classList.remove("marked"); });
    document.querySelectorAll("tr.selected").forEach(function (r) { r.classList.remove("selected"); });
    tr.classList.add("selected");
    (cellsByItem[id] || []).forEach(function (td) { td.classList.add("marked"); });
  }

  // ------------------------------------------------------------ timeline
  function timeline() {
    var box = document.getElementById("timeline-body");
    var t = data.timeline;
    if (!t) {
      box.appendChild(el("p", {"class": "note",
          text: "No demonstration given (coil report MODEL DEMO -o FILE draws one)."}));
      return;
    }
    box.appendChild(el("p", {"class": "note", text: t.note}));
    box.appendChild(el("p", {"class": "note", text: t.ticks + " ticks from " + fixed(t.start, 2) +
        " s to " + fixed(t.end, 2) + " s; " + t.a_events.length + " A-events."}));
    var duration = Math.max(t.end - t.start, 1e-9);
    var pxPerSecond = Math.max(2, Math.min(40, 1200 / duration));
    if (duration * pxPerSecond > 30000) pxPerSecond = 30000 / duration;
    var left = 130, laneH = 22, gap = 6, top = 22;
    var width = left + Math.ceil(duration * pxPerSecond) + 20;
    var lanes = t.lanes.length + 1;
    var height = top + lanes * (laneH + gap) + 20;
    var s = svg("svg", {width: width, height: height, viewBox: "0 0 " + width + " " + height});
    function x(time) { return left + (time - t.start) * pxPerSecond; }
    // Time axis: a tick mark every "step" seconds.
    var step = [1, 2, 5, 10, 20, 30, 60, 120, 300, 600].filter(function (v) {
      return v * pxPerSecond >= 60; })[0] || 600;
    for (var at = Math.ceil(t.start / step) * step; at <= t.end; at += step) {
      s.appendChild(svg("line", {x1: x(at), x2: x(at), y1: 14, y2: height - 16, stroke: "#e6e9ee"}));
      var lab = svg("text", {x: x(at) + 2, y: 11}); lab.textContent = at + " s"; s.appendChild(lab);
    }
    t.lanes.forEach(function (lane, i) {
      var y = top + i * (laneH + gap);
      var name = svg("text", {x: 4, y: y + 15}); name.textContent = lane.channel; s.appendChild(name);
      lane.runs.forEach(function (run) {
        var r = svg("rect", {x: x(run[0]), y: y, height: laneH,
            width: Math.max(0.5, (run[1] - run[0]) * pxPerSecond),
            fill: laneColour(lane, run[2])});
        var tip = svg("title", {});
        tip.textContent = lane.channel + "=" + labelText(lane.channel, byName[lane.channel].labels[run[2]]) +
            " from " + fixed(run[0], 2) + " s to " + fixed(run[1], 2) + " s";
        r.appendChild(tip);
        s.appendChild(r);
      });
    });
    var ay = top + t.lanes.length * (laneH + gap);
    var aname = svg("text", {x: 4, y: ay + 15}); aname.textContent = "A-events"; s.appendChild(aname);
    var made = svg("text", {x: 4, y: ay + laneH + 11}); made.textContent = "\u25b2 items made"; s.appendChild(made);
    t.a_events.forEach(function (a, i) {
      var r = svg("rect", {x: x(a.start), y: ay, height: laneH, rx: 3,
          width: Math.max(1, (a.end - a.start) * pxPerSecond),
          fill: a.made.length ? "#2f6fd6" : "#9fb6dc"});
      var tip = svg("title", {});
      tip.textContent = "A-event " + (i + 1) + ": " + fixed(a.start, 2) + " s to " + fixed(a.end, 2) +
          " s" + (a.cut ? " (cut at max_a_event_seconds)" : "") +
          "\nitems made when it closed: " + (a.made.length ? a.made.join(", ") : "none") +
          "\nitems whose P-category and action it matches: " +
          (a.consistent.length ? a.consistent.join(", ") : "none");
      r.appendChild(tip);
      s.appendChild(r);
      if (a.made.length) {  // a triangle under the step that made items
        var mx = x(a.end);
        var m = svg("path", {d: "M" + mx + " " + (ay + laneH + 2) + " l4 8 l-8 0 z", fill: "#2f6fd6"});
        var mt = svg("title", {});
        mt.textContent = "items made at " + fixed(a.end, 2) + " s: " + a.made.join(", ");
        m.appendChild(mt);
        s.appendChild(m);
      }
    });
    box.appendChild(el("div", {"class": "lanes"}, [s]));
    // Legend: the colours of each lane's labels.
    t.lanes.forEach(function (lane) {
      var c = byName[lane.channel];
      var lg = el("div", {"class": "legend"}, [el("strong", {text: lane.channel + ":"})]);
      c.labels.forEach(function (v, i) {
        lg.appendChild(el("span", {}, [el("span", {"class": "swatch",
            style: "background:" + laneColour(lane, i)}), document.createTextNode(labelText(lane.channel, v))]));
      });
      box.appendChild(lg);
    });
    var table = el("table");
    table.appendChild(el("tr", {}, ["A-event", "from (s)", "to (s)", "items made when it closed",
        "items it is consistent with"].map(function (h) { return el("th", {text: h}); })));
    t.a_events.forEach(function (a, i) {
      if (!a.made.length && !a.consistent.length) return;
      table.appendChild(el("tr", {}, [el("td", {"class": "num", text: i + 1}),
          el("td", {"class": "num", text: fixed(a.start, 2)}), el("td", {"class": "num", text: fixed(a.end, 2)}),
          el("td", {text: a.made.join(", ") || "-"}), el("td", {text: a.consistent.join(", ") || "-"})]));
    });
    box.appendChild(el("h3", {text: "A-events and items"}));
    box.appendChild(table);
  }

  function settings() {
    var box = document.getElementById("settings-body");
    box.appendChild(el("p", {"class": "note", text: "The configuration the model was learned with."}));
    box.appendChild(el("code", {text: data.settings.join("  ")}));
  }

  try {
    summary();
    policy();
    items();
    timeline();
    settings();
    document.body.appendChild(el("div", {id: "coil-rendered", hidden: "", "data-items": data.items.length,
        "data-states": data.policy.rows.length}));
    document.title = "coil report: " + data.model + " [rendered]";
  } catch (e) {
    var st = document.getElementById("status");
    st.hidden = false;
    st.textContent = "The report could not be drawn: " + e;
    document.title = "coil report [failed]";
    console.error("coil report: " + e);
  }
})();
