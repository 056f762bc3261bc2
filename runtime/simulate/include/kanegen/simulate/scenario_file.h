// kanegen simulate: a scenario file read into one tree (includes merged, --set applied), every value
// with the file:line:col it came from.
//
// A scenario is TOML (docs/scenario-format.md). `include = ["a.toml", ...]` (paths relative to the
// including file) are read first, in order, and the including file is laid over them: tables merge
// key by key, arrays of tables whose entries have a `name` merge entry by entry (same name: merged;
// new name: appended; `replace = true` in the entry: the included one discarded), anything else is
// replaced. `[remove]` drops named entries of included arrays
// (`remove.contact = ["heel"]`). Every file must say `format = "kanegen.scenario/1"`.
//
// Every number has a dotted name: its table path, with an entry's `name` for an array-of-tables
// entry and the index for a plain array (`activation.knee_extensor_mono.a1`, `contact.heel.k1`,
// `initial.joint_angles_deg.knee`, `activation.x.t.3`). That namespace is what `--set` changes and
// what a matching optimiser varies.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace kanegen::simulate {

// "file:line:col: what" errors of scenario files
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Location {
  std::string file;  // as opened (empty for --set)
  int line = 0, column = 0;
  std::string str() const;  // "file:line:col", or "--set"
};

// one value of the tree
struct Value {
  enum class Kind { table, array, number, boolean, string } kind = Kind::table;
  double number = 0;
  bool integer = false;  // written as a TOML integer
  bool boolean = false;
  std::string string;
  std::vector<std::pair<std::string, Value>> fields;  // table, in file order
  std::vector<Value> items;                           // array
  Location at;

  bool is_table() const { return kind == Kind::table; }
  bool is_array() const { return kind == Kind::array; }
  bool is_number() const { return kind == Kind::number; }
  // the field `key` of a table, or null
  const Value* get(const std::string& key) const;
  Value* get(const std::string& key);
  // `name` of an array-of-tables entry, or empty
  std::string entry_name() const;
};

// a number of the scenario, for --list-parameters
struct Parameter {
  std::string name;   // dotted name
  double value = 0;
  std::string unit;   // from its key's suffix, else its table's key's (_s, _m, _deg, ...), may be empty
  Location at;
};

inline const std::string kScenarioFormat = "kanegen.scenario/1";

class ScenarioFile {
 public:
  // read `path` and its includes; throws ScenarioError. `format`: what every file must declare
  // (other file kinds built the same way, e.g. match files, name theirs)
  static ScenarioFile load(const std::string& path, const std::string& format = kScenarioFormat);
  // the same from text (`name` in messages; includes relative to the current directory)
  static ScenarioFile parse(const std::string& text, const std::string& name,
                            const std::string& format = kScenarioFormat);

  const Value& root() const { return root_; }
  const std::string& path() const { return path_; }

  // --set: "dotted.name=value" for an existing number, boolean or string (numbers stay numbers);
  // throws ScenarioError naming the unknown name or the bad value
  void set(const std::string& assignment);
  void set_number(const std::string& name, double value);
  // the value at a dotted name, or null
  const Value* find(const std::string& name) const;
  // every number, in file order
  std::vector<Parameter> parameters() const;

 private:
  Value* find_mutable(const std::string& name);
  Value root_;
  std::string path_;
};

// the unit a key's suffix names (_s, _m, _N, _deg, _rad, _m_s, _deg_s, ...; of the last key of a
// dotted name), or empty
std::string unit_from_name(const std::string& dotted);

}  // namespace kanegen::simulate
