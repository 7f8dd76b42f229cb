#include "explain.hpp"

#include <fmt/format.h>

#include "errors.hpp"
#include "items.hpp"
#include "matching.hpp"
#include "model_sections.hpp"
#include "state.hpp"
#include "text_table.hpp"

namespace coil_tool {

const char* conflict_rule_name(int rule) {
  switch (rule) {
    case COIL_CONFLICT_HIGHEST_MI:
      return "highest_mi";
    case COIL_CONFLICT_MOST_SPECIFIC:
      return "most_specific";
    case COIL_CONFLICT_NARROWEST:
      return "narrowest";
  }
  return "unknown";
}

std::string conflict_rule_sentence(int rule) {
  std::string first;
  switch (rule) {
    case COIL_CONFLICT_HIGHEST_MI:
      first = "the highest I first";
      break;
    case COIL_CONFLICT_MOST_SPECIFIC:
      first = "the widest P-span first, then the highest I";
      break;
    default:
      first = "the widest P-span first, then the smallest P-radius, then the highest I";
  }
  return fmt::format(
      "conflict rule {}: {}; ties go to the action more matching items propose, then the wider "
      "P-span, then the older item",
      conflict_rule_name(rule), first);
}

namespace {

std::string actions_text(const Model& model, const std::vector<double>& actions) {
  std::string s;
  for (std::size_t k = 0; k < actions.size(); ++k)
    s += (k ? " " : "") + assignment_text(model.action(k), actions[k]);
  return s;
}

const char* kind_word(int kind) { return kind == 0 ? "Motivation" : "Expectation"; }

}  // namespace

std::string explain_state(const Model& model, const std::string& text) {
  const std::vector<double> state = parse_state(model, text);
  const coil_t* coil = model.coil.get();
  std::vector<double> actions(model.actions.size());
  coil_decision d{};
  d.struct_size = sizeof d;
  d.actions = actions.data();
  d.actions_capacity = static_cast<std::uint32_t>(actions.size());
  coil_status st = coil_query(coil, state.data(), static_cast<std::uint32_t>(state.size()), &d);
  if (st != COIL_OK) fail_with(st, coil, model.path);

  const ModelSections sections = read_model_sections(coil, model.path);
  const Matching match = match_state(sections, state);
  const std::vector<ItemRow> items = read_items(model);

  std::string out = "state: " + state_text(model, state) + "\n";
  out += "decision: " + actions_text(model, actions);
  if (d.outcome == COIL_OUTCOME_MATCHED) {
    out += fmt::format(" (matched: item {}, {}, I={:.3f})\n", d.item_id,
                       d.item_kind == COIL_ITEM_MOTIVATION ? "Motivation" : "Expectation",
                       d.mutual_information);
  } else if (d.outcome == COIL_OUTCOME_TREE) {
    out += fmt::format(
        " (no item matched: the SVII-A tree on MTM's candidates decided, leaf {}: {:g} cases, "
        "{:g} agreeing, confidence {:.2f}; no_match_policy=tree)\n",
        d.tree_leaf, d.tree_leaf_cases, d.tree_leaf_agreeing, d.confidence);
  } else if (d.outcome == COIL_OUTCOME_RANDOM) {
    out += " (no item matched: a seeded random action, no_match_policy=random)\n";
  } else if (sections.config.no_match_policy == COIL_NO_MATCH_TREE) {
    out +=
        " (no item matched, and the SVII-A tree has nothing to say yet: fewer than mtm_min "
        "candidates; the rest labels, no_match_policy=tree)\n";
  } else {
    out += " (no item matched: the rest labels, no_match_policy=" +
           std::string(sections.config.no_match_policy == COIL_NO_MATCH_HOLD ? "hold" : "none") +
           ")\n";
  }
  out += "why: " + conflict_rule_sentence(sections.config.conflict_rule) + ".\n";
  out +=
      std::string("     Motivation items are consulted first; Expectation items ") +
      (sections.config.expectation_fallback ? "when no Motivation item matches, or when one whose "
                                              "P-span strictly contains the winner's refines it"
                                            : "never (expectation_fallback=0)") +
      ".\n";

  for (int kind = 0; kind < 2; ++kind) {
    const auto& list = match.ranked[kind];
    if (list.empty()) {
      out += fmt::format("{} items whose P-category holds the state: none\n", kind_word(kind));
      continue;
    }
    out += fmt::format(
        "{} items whose P-category holds the state, best first{}:\n", kind_word(kind),
        match.deciding_kind == kind && match.refined
            ? " (consulted: one whose P-span strictly contains the Motivation winner's refines it)"
        : match.deciding_kind == kind           ? ""
        : kind == 1 && match.deciding_kind == 0 ? " (not consulted: a Motivation item matched)"
        : kind == 0 && match.refined            ? " (the first is refined by an Expectation item)"
                                                : " (not consulted: expectation_fallback=0)");
    std::vector<std::vector<std::string>> cells = {
        {"rank", "item", "P-span", "distance", "r_p", "I", "support", "votes", "proposes", ""}};
    for (std::size_t r = 0; r < list.size(); ++r) {
      const MatchedItem& m = list[r];
      const StoredItem& it = sections.items[m.stored];
      std::vector<double> proposed;
      for (std::size_t k = 0; k < m.action.size(); ++k)
        proposed.push_back(model.action(k).labels[m.action[k]]);
      cells.push_back(
          {std::to_string(r + 1), std::to_string(it.id), span_text(model, items[m.stored].p_span),
           fmt::format("{:.3f}", m.distance), fmt::format("{:.3f}", it.radius_p),
           fmt::format("{:.3f}", it.mutual_information), std::to_string(it.support),
           std::to_string(m.votes), actions_text(model, proposed),
           match.deciding_kind == kind && r == match.deciding_rank ? "<- decided" : ""});
    }
    out += text_table(cells);
  }
  if (!match.irrelevant.empty()) {
    std::string ids;
    for (std::size_t i : match.irrelevant)
      ids += (ids.empty() ? "" : ", ") + std::to_string(sections.items[i].id);
    out += "left out (their P-span holds a channel not found relevant): items " + ids + "\n";
  }
  if (!match.withheld.empty()) {
    std::string ids;
    for (std::size_t i : match.withheld)
      ids += (ids.empty() ? "" : ", ") + std::to_string(sections.items[i].id);
    out += "left out (the expert withholds their action in this state): items " + ids + "\n";
    if (d.outcome == COIL_OUTCOME_TREE)
      out +=
          "the tree's leaf is held to the same: a channel whose label the expert withholds "
          "here stays at rest\n";
  }
  // The reconstruction must agree with the library's own choice.
  const std::uint32_t ours =
      match.deciding_kind >= 0
          ? sections.items[match.ranked[match.deciding_kind][match.deciding_rank].stored].id
          : static_cast<std::uint32_t>(COIL_NO_ITEM);
  if (ours != d.item_id) {
    out += fmt::format(
        "note: this explanation ranks item {} first, but the library decided with item {}; the "
        "decision above is the library's (please report this: the tool's reading of the model "
        "differs from the library's)\n",
        ours, d.item_id);
  }
  return out;
}

}  // namespace coil_tool
