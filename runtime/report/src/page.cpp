#include "kanegen/report/page.h"

#include <cstring>
#include <stdexcept>

#include "assets.h"

namespace kanegen::report {
namespace {

std::string escaped_html(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

// JSON that cannot end its <script> element: every '<' (only ever inside strings) as \u003c
std::string script_json(const Json& doc) {
  std::string out;
  for (char c : doc.dump()) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string value_of(const std::string& key, const Json& doc) {
  if (key == "title") return escaped_html(doc.value("title", std::string("kanegen report")));
  if (key == "data") return script_json(doc);
  if (key == "uplot_js") return assets::uplot_js;
  if (key == "uplot_css") return assets::uplot_css;
  if (key == "uplot_licence") return escaped_html(assets::uplot_licence);
  if (key == "report_js") return assets::report_js;
  if (key == "report_css") return assets::report_css;
  throw std::logic_error("page.html: unknown placeholder @@" + key + "@@");
}

}  // namespace

std::string page_html(const Json& doc) {
  if (std::strlen(assets::uplot_js) == 0)
    throw std::runtime_error("kanegen was built without uPlot: run tools/setup (npm ci fetches it), then rebuild");
  // one pass over the template: @@name@@ replaced, inserted text never scanned again
  const std::string t = assets::page_html;
  std::string out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t open = t.find("@@", at);
    if (open == std::string::npos) break;
    const std::size_t close = t.find("@@", open + 2);
    if (close == std::string::npos) break;
    out.append(t, at, open - at);
    out += value_of(t.substr(open + 2, close - open - 2), doc);
    at = close + 2;
  }
  out.append(t, at, std::string::npos);
  return out;
}

}  // namespace kanegen::report
