// `study view`: the self-contained page.
#include <stdexcept>
#include <string>

#include "study/viewer/view.h"
#include "study/viewer/view_assets.h"

namespace walkopt {
namespace {

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// JSON inside a <script> element: "</" would end the element early, and "<\/" is the same
// string to a JSON parser.
std::string ScriptSafeJson(const nlohmann::json& data) {
  const std::string text = data.dump();
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

}  // namespace

std::string ViewPage(const nlohmann::json& data, const std::string& title) {
  const std::string page = kViewPageTemplate;
  const std::pair<std::string, std::string> slots[] = {
      {"@TITLE@", HtmlEscape(title)}, {"@DATA@", ScriptSafeJson(data)},
      {"/*@THREE@*/", kThreeJs},      {"/*@CONTROLS@*/", kOrbitControlsJs},
      {"/*@VIEWER@*/", kViewScript},
  };
  // One pass over the template, so nothing inside an inlined file is taken for a slot.
  std::string out;
  size_t at = 0;
  while (at < page.size()) {
    size_t next = std::string::npos;
    const std::pair<std::string, std::string>* slot = nullptr;
    for (const auto& s : slots) {
      const size_t found = page.find(s.first, at);
      if (found < next) next = found, slot = &s;
    }
    if (!slot) break;
    out.append(page, at, next - at);
    out += slot->second;
    at = next + slot->first.size();
  }
  if (at < page.size()) out.append(page, at, std::string::npos);
  return out;
}

}  // namespace walkopt
