#include "report.hpp"

#include "config_settings.hpp"
#include "items.hpp"
#include "json_writer.hpp"
#include "model_sections.hpp"
#include "policy.hpp"
#include "report_assets.hpp"  // generated from report/ (embed_assets.cmake)
#include "timeline.hpp"

namespace coil_tool {

namespace {

std::string asset(const unsigned char* bytes, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(bytes), size);
}

void replace(std::string& page, const std::string& marker, const std::string& with) {
  const std::size_t at = page.find(marker);
  if (at != std::string::npos) page.replace(at, marker.size(), with);
}

}  // namespace

std::string report_html(const Model& model, const DemoTicks* demo) {
  const ModelSections sections = read_model_sections(model.coil.get(), model.path);
  JsonWriter j;
  j.begin_object();
  j.field("model", model.path);
  j.key("demo");
  if (demo) {
    j.value(demo->path);
  } else {
    j.null();
  }
  j.field("library", coil_version_get_string());
  channels_json(j, model);
  j.key("relevant").begin_array();
  for (std::size_t k = 0; k < model.perceptions.size(); ++k) {
    if ((sections.relevant >> k) & 1) j.value(model.perception(k).name);
  }
  j.end_array();
  j.key("settings").begin_array();
  for (const std::string& s : describe_settings(sections.config)) j.value(s);
  j.end_array();
  j.key("policy").begin_object();
  policy_json(j, model, compute_policy(model));
  j.end_object();
  items_json(j, model, read_items(model));
  if (demo) {
    timeline_json(j, model, sections, *demo);
  } else {
    j.key("timeline").null();
  }
  j.end_object();

  std::string page = asset(kPageHtml, sizeof kPageHtml);
  // The data last, so that nothing in it (a path, a label name) is taken
  // for a marker; JsonWriter escapes '<', so it cannot end its <script>.
  replace(page, "@CSS@", asset(kPageCss, sizeof kPageCss));
  replace(page, "@JS@", asset(kPageJs, sizeof kPageJs));
  replace(page, "@DATA@", j.text());
  return page;
}

}  // namespace coil_tool
