// Autolev listing -> kanegen model file: the stages put together (see autolev.h).
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "autolev/lexer.h"
#include "autolev/listing.h"
#include "autolev/resolve.h"
#include "autolev/semantics.h"
#include "autolev/writer.h"
#include "kanegen/gen/autolev.h"
#include "kanegen/gen/system.h"

namespace kanegen::gen {

namespace {
std::string with_warnings(const SourceLoc& where, const std::string& what, const std::vector<std::string>& warnings) {
  std::string s;
  for (auto& w : warnings) s += "warning: " + w + "\n";
  return s + where.str() + ": " + what;
}
}  // namespace

AutolevError::AutolevError(const SourceLoc& where, const std::string& what, std::vector<std::string> warnings)
    : ModelError(where, what), warnings_(std::move(warnings)), full_(with_warnings(where, what, warnings_)) {}

AutolevImport import_autolev_from_string(const std::string& text, const std::string& path, const AutolevOptions& options) {
  autolev::Listing l(path, options.permissive);
  try {
    autolev::StatementReader reader(l);
    for (const auto& st : autolev::read_statements(text, path))
      if (!reader.read(st)) break;
    autolev::resolve(l);
    autolev::WrittenModel m = autolev::write_model(l);
    AutolevImport im;
    im.listing = path;
    im.toml = std::move(m.toml);
    im.warnings = l.formatted(l.warnings);
    for (auto& w : m.origin) im.origin.push_back(SourceLoc{path, w.line, w.column});
    return im;
  } catch (const AutolevError&) {
    throw;
  } catch (const ModelError& e) {
    throw AutolevError(e.where(), e.what_only(), l.formatted(l.warnings));
  } catch (const autolev::AlgebraError& e) {
    throw AutolevError(SourceLoc{path, l.here.line, l.here.column}, e.what(), l.formatted(l.warnings));
  } catch (...) {
    // a library's own failure: reported at the statement, without its internals
    throw AutolevError(SourceLoc{path, l.here.line, l.here.column}, "this statement cannot be evaluated",
                       l.formatted(l.warnings));
  }
}

AutolevImport import_autolev(const std::string& path, const AutolevOptions& options) {
  std::ifstream in(path);
  if (!in) throw ModelError(SourceLoc{path, 0, 0}, "cannot open the Autolev listing");
  std::stringstream ss;
  ss << in.rdbuf();
  return import_autolev_from_string(ss.str(), path, options);
}

ModelSpec imported_model_spec(const AutolevImport& im) {
  const std::string virtual_name = im.listing + " (imported)";
  try {
    ModelSpec spec = load_model_spec_from_string(im.toml, virtual_name);
    build_system(spec);
    spec.files = {im.listing};
    return spec;
  } catch (const ModelError& e) {
    if (e.where().file != virtual_name) throw;
    // each error of the imported model at the listing's statement that made the offending line
    auto at_listing = [&](const ModelError& x) {
      int line = x.where().line;
      SourceLoc at{im.listing, 1, 1};
      if (line >= 1 && line <= static_cast<int>(im.origin.size())) at = im.origin[line - 1];
      return std::make_pair(at, "the imported model is not valid: " + x.what_only());
    };
    const auto* several = dynamic_cast<const ModelErrors*>(&e);
    const std::vector<ModelError> errors = several ? several->errors() : std::vector<ModelError>{e};
    auto [at, what] = at_listing(errors.front());
    for (std::size_t i = 1; i < errors.size(); ++i) {
      auto [more_at, more] = at_listing(errors[i]);
      what += "\n" + more_at.str() + ": " + more;
    }
    throw AutolevError(at, what, im.warnings);
  }
}

bool is_autolev_file(const std::string& path) {
  return path.size() > 3 && autolev::lower(path.substr(path.size() - 3)) == ".al";
}

}  // namespace kanegen::gen
