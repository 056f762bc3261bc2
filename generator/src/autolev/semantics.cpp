// Autolev listings: each statement read and sent to what it means (see semantics.h); commands
// the importer does not know, and macro files.
#include "autolev/semantics.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace kanegen::gen::autolev {

bool one_of(const std::string& s, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (s == n) return true;
  return false;
}

namespace {

// commands that only affect Autolev's session, display or code output
bool no_effect(const std::string& h) {
  return one_of(h, {"autoz", "autorhs", "autoepsilon", "save", "code", "digits", "display", "pause", "overwrite",
                    "beepsound", "printint", "unitsystem", "units_system", "angvel", "kane", "simplify", "record",
                    "run", "list", "write", "new", "cls"});
}

// statements that add constraints kanegen does not import: without them the listing would be a
// different system (DEPENDENT, CONSTRAIN, CONFIG and ZEE_NOT are read in autolev/constraints.cpp)
bool constraint(const std::string& h) { return one_of(h, {"auxiliary", "configuration", "kindiffs"}); }

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

const std::vector<std::string>& known_commands() {
  static const std::vector<std::string> names = {
      "newtonian", "bodies",   "frames",   "points", "particles", "constants", "variables", "motionvariables",
      "specified", "mass",     "inertia",  "simprot", "v2pts",    "a2pts",     "gravity",   "force",
      "torque",    "zero",     "kane",     "input",   "output",   "units",     "unitsystem", "autoz",
      "autorhs",   "save",     "code",     "solve",   "encode",   "angvel",    "exit",      "overwrite",
      "beepsound", "pause",    "digits",   "display", "dependent", "constrain", "auxiliary", "imaginary",
      "config",    "zee_not"};
  return names;
}

bool StatementReader::read(const Statement& s) {
  l_.here = {s.line, s.column};
  try {
    return statement(s);
  } catch (const SkipStatement&) {
    // an assignment left out: what uses its name later is left out too, or an error
    if (s.tokens[0].kind == Token::name && s.tokens.size() > 2) l_.skipped.insert(lower(s.tokens[0].text));
    return true;
  } catch (const AlgebraError& e) {
    l_.error({s.line, s.column}, e.what());  // what cannot be formed, at the statement
  }
}

namespace {

// the first '=' (or := += -= *= /=) outside parentheses, 0 when there is none
size_t assignment_at(const Statement& s) {
  int depth = 0;
  for (size_t i = 0; i < s.tokens.size(); ++i) {
    const Token& t = s.tokens[i];
    if (t.is("(") || t.is("[")) ++depth;
    if (t.is(")") || t.is("]")) --depth;
    if (depth == 0 && (t.is("=") || t.is(":=") || t.is("+=") || t.is("-=") || t.is("*=") || t.is("/="))) return i;
  }
  return 0;
}

bool is_declaration(const std::string& head) {
  return one_of(head, {"newtonian", "bodies", "body", "frames", "frame", "points", "point", "particles", "particle",
                       "constants", "constant", "variables", "variable", "motionvariables", "motionvariable",
                       "specified", "mass", "inertia", "imaginary"});
}

}  // namespace

void StatementReader::refuse_constraint(const Token& t) {
  l_.error(at(t), fmt::format("{}: constraints are not supported yet (without them the listing would import as a "
                              "different system)", t.text));
}

bool StatementReader::statement(const Statement& s) {
  ev_.declare_unknown = false;
  const Token& first = s.tokens[0];
  std::string head = first.kind == Token::name ? lower(first.text) : "";
  if (constraint_statement(head, s, assignment_at(s))) return true;
  if (size_t eq = assignment_at(s)) {
    // CONSTANTS g = 9.81, MASS A = mA, INPUT x = 1, UNITS [x] = m: values in a command, not assignments
    const Token& second = s.tokens[1];
    bool command_with_values = (is_declaration(head) || one_of(head, {"input", "units"})) && eq > 1 &&
                               !second.is(">") && !second.is("'") && (head == "units" || !second.is("["));
    if (constraint(head)) refuse_constraint(first);
    if (!command_with_values) {
      assignment(s, eq);
      return true;
    }
  }
  if (head.empty()) l_.error(at(first), fmt::format("expected a command or an assignment, found {}", describe(first)));
  return command(head, s);
}

bool StatementReader::command(const std::string& head, const Statement& s) {
  Parser p(s, l_.path, 1);
  if (head == "exit" || head == "quit") {
    l_.note(l_.here, "EXIT: the rest of the listing is not read");
    return false;
  }
  if (constraint(head)) refuse_constraint(s.tokens[0]);
  if (no_effect(head)) {
    l_.note(l_.here, fmt::format("'{}' has no effect on the imported model", s.text));
    return true;
  }
  if (is_declaration(head)) {
    declaration(head, s);
    return true;
  }
  if (head == "simprot") simprot(p);
  else if (head == "v2pts" || head == "a2pts") two_points(head, p);
  else if (head == "gravity") gravity(p);
  else if ((head == "force" || head == "torque") && p.at("(")) load(head == "torque", p, s);
  else if (head == "solve") solve(p);
  else if (head == "input") input(p);
  else if (head == "output") output(p);
  else if (head == "units") units(p);
  else if (head == "encode") encode(p);
  else if (!macro(s)) unknown_command(s);
  return true;
}

namespace {

// NAME.a next to the listing, or "" when there is none
std::string macro_file(const std::string& listing, const std::string& name) {
  std::string dir = listing.substr(0, listing.find_last_of('/') + 1);
  for (const std::string& candidate : {dir + name + ".a", dir + lower(name) + ".a", dir + name + ".A"})
    if (std::ifstream(candidate)) return candidate;
  return "";
}

// the macro file's text with #1#, #2#, ... replaced by the arguments
std::string expanded(const std::string& file, const std::vector<std::string>& args) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string body = text.str();
  for (size_t a = 0; a < args.size(); ++a) {
    std::string mark = fmt::format("#{}#", a + 1);
    for (size_t at = body.find(mark); at != std::string::npos; at = body.find(mark, at + args[a].size()))
      body.replace(at, mark.size(), args[a]);
  }
  return body;
}

}  // namespace

// the arguments of NAME(a, b) as written, separated by the commas outside parentheses
std::vector<std::string> StatementReader::macro_arguments(const Statement& s) {
  std::vector<std::string> args{""};
  int depth = 0;
  size_t k = 2;
  for (; k + 1 < s.tokens.size() && !(depth == 0 && s.tokens[k].is(")")); ++k) {
    const Token& t = s.tokens[k];
    if (t.is("(")) ++depth;
    if (t.is(")")) --depth;
    if (depth == 0 && t.is(",")) args.emplace_back();
    else args.back() += t.text;
  }
  if (!s.tokens[k].is(")") || s.tokens[k + 1].kind != Token::end)
    l_.error({s.tokens[k].line, s.tokens[k].column},
             fmt::format("{}(...): expected ')' at the end of the macro call", s.tokens[0].text));
  return args;
}

// NAME(a, b): the macro file NAME.a next to the listing, with #1#, #2# replaced by the arguments.
// Its statements are placed at the call; an error in one names the macro file's line.
bool StatementReader::macro(const Statement& s) {
  if (!s.tokens[1].is("(")) return false;
  const std::string& name = s.tokens[0].text;
  std::string file = macro_file(l_.path, name);
  if (file.empty()) return false;
  if (macro_depth_ > 8) l_.error(l_.here, fmt::format("{}(): macros call each other too deeply", name));
  std::vector<std::string> args = macro_arguments(s);
  Where call = l_.here;
  std::string shown = fmt::format("{}({})", name, fmt::join(args, ", "));
  std::vector<Statement> stmts;
  try {
    stmts = read_statements(expanded(file, args), file);
  } catch (const ModelError& e) {
    l_.error(call, fmt::format("in {}: {}", shown, e.what()));
  }
  ++macro_depth_;
  for (Statement st : stmts) {
    int line = st.line;
    for (Token& t : st.tokens) t.line = call.line, t.column = call.column;
    try {
      read(st);
    } catch (const ModelError& e) {
      l_.error(call, fmt::format("in {}, {}:{}: {}", shown, file, line, e.what_only()));
    }
    l_.here = call;
  }
  --macro_depth_;
  l_.note(call, fmt::format("{} expanded from {}", shown, file));
  return true;
}

void StatementReader::unknown_command(const Statement& s) {
  const Token& t = s.tokens[0];
  std::string k = lower(t.text), best;
  size_t dist = 3;
  for (const auto& c : known_commands()) {
    size_t d = edit_distance(k, c);
    if (d < dist) dist = d, best = c;
  }
  for (char& c : best) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::string hint = best.empty() ? "" : fmt::format(" (did you mean {}?)", best);
  if (s.tokens[1].is("(") && best.empty())
    l_.unsupported(at(t), fmt::format("'{}': not a command kanegen knows (a macro or an Autolev function)", t.text));
  else
    l_.unsupported(at(t), fmt::format("unknown command '{}'{}", t.text, hint));
}

}  // namespace kanegen::gen::autolev
