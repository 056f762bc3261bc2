// Equations -> C++: a hash-consed expression DAG, CSE by use counts, a deterministic printer.
#include "kanegen/gen/codegen.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>

#include "kanegen/gen/version.h"

namespace kanegen::gen {

std::string text_hash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

namespace {

using GiNaC::ex;
using GiNaC::numeric;

uint64_t mix(uint64_t h, uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdull;
}
uint64_t hash_str(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string number_literal(double d) {
  if (d == std::floor(d) && std::fabs(d) < 1e15) return fmt::format("{:.1f}", d);
  std::string s = fmt::format("{:.17g}", d);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// a value is coef * node (node < 0: the value is the number coef)
struct Value {
  numeric coef;
  int node = -1;
};

enum class Kind { sym, add, mul, pow, fun };

struct Node {
  Kind kind;
  uint64_t hash = 0;
  std::string name;                          // sym: leaf name; fun: function name
  std::vector<std::pair<numeric, int>> terms; // add: coef * child; sorted by child hash
  numeric constant;                           // add: constant term
  std::vector<std::pair<int, int>> factors;   // mul: child ^ integer exponent; sorted by child hash
  Value base, exponent;                       // pow: non-integer or symbolic exponent
  std::vector<Value> args;                    // fun
};

struct NumLess {
  bool operator()(const numeric& a, const numeric& b) const { return a.compare(b) < 0; }
};

class Graph {
 public:
  explicit Graph(const std::map<ex, ex, GiNaC::ex_is_less>& definitions) : defs_(definitions) {}

  const Node& node(int i) const { return nodes_[i]; }
  size_t size() const { return nodes_.size(); }

  Value convert(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    Value v = convert_uncached(e);
    memo_.emplace(e, v);
    return v;
  }

 private:
  uint64_t value_hash(const Value& v) const {
    uint64_t h = hash_str(number_literal(v.coef.to_double()));
    return mix(h, v.node < 0 ? 0 : nodes_[v.node].hash);
  }

  int intern(Node n) {
    // structural key from children ids (identity within this graph)
    std::string key = fmt::format("{}|{}|", static_cast<int>(n.kind), n.name);
    for (auto& [c, id] : n.terms) key += fmt::format("{}*{},", c.to_double(), id);
    key += fmt::format("|{}|", n.constant.to_double());
    for (auto& [id, k] : n.factors) key += fmt::format("{}^{},", id, k);
    key += fmt::format("|{}:{}|{}:{}|", n.base.coef.to_double(), n.base.node, n.exponent.coef.to_double(),
                       n.exponent.node);
    for (auto& a : n.args) key += fmt::format("{}:{},", a.coef.to_double(), a.node);
    auto it = interned_.find(key);
    if (it != interned_.end()) return it->second;
    // stable hash: names, numbers and children's stable hashes only
    uint64_t h = mix(hash_str(n.name), static_cast<uint64_t>(n.kind) + 1);
    for (auto& [c, id] : n.terms) h = mix(h, mix(hash_str(number_literal(c.to_double())), nodes_[id].hash));
    h = mix(h, hash_str(number_literal(n.constant.to_double())));
    for (auto& [id, k] : n.factors) h = mix(h, mix(nodes_[id].hash, static_cast<uint64_t>(k + 1000)));
    if (n.kind == Kind::pow) h = mix(mix(h, value_hash(n.base)), value_hash(n.exponent));
    for (auto& a : n.args) h = mix(h, value_hash(a));
    n.hash = h;
    nodes_.push_back(std::move(n));
    int id = static_cast<int>(nodes_.size()) - 1;
    interned_.emplace(std::move(key), id);
    return id;
  }

  Value symbol_value(const std::string& name) {
    Node n;
    n.kind = Kind::sym;
    n.name = name;
    return Value{1, intern(std::move(n))};
  }

  Value make_add(std::map<int, numeric>& acc, const numeric& constant) {
    std::vector<std::pair<numeric, int>> terms;
    for (auto& [id, c] : acc)
      if (!c.is_zero()) terms.push_back({c, id});
    if (terms.empty()) return Value{constant, -1};
    if (terms.size() == 1 && constant.is_zero()) return Value{terms[0].first, terms[0].second};
    std::sort(terms.begin(), terms.end(), [&](const auto& a, const auto& b) {
      return nodes_[a.second].hash < nodes_[b.second].hash;
    });
    numeric lead = terms[0].first;
    Node n;
    n.kind = Kind::add;
    for (auto& [c, id] : terms) n.terms.push_back({c / lead, id});
    n.constant = constant / lead;
    return Value{lead, intern(std::move(n))};
  }

  Value make_mul(numeric coef, std::map<int, int>& acc) {
    std::vector<std::pair<int, int>> factors;
    for (auto& [id, k] : acc)
      if (k != 0) factors.push_back({id, k});
    if (coef.is_zero()) return Value{0, -1};
    if (factors.empty()) return Value{coef, -1};
    if (factors.size() == 1 && factors[0].second == 1) return Value{coef, factors[0].first};
    std::sort(factors.begin(), factors.end(), [&](const auto& a, const auto& b) {
      return nodes_[a.first].hash < nodes_[b.first].hash;
    });
    Node n;
    n.kind = Kind::mul;
    n.factors = std::move(factors);
    return Value{coef, intern(std::move(n))};
  }

  // multiply (coef, factors) by v^k
  void absorb(numeric& coef, std::map<int, int>& acc, const Value& v, int k) {
    coef = coef * GiNaC::pow(v.coef, numeric(k));
    if (v.node >= 0) acc[v.node] += k;
  }

  Value convert_uncached(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) {
      if (!GiNaC::ex_to<numeric>(e).is_real()) throw std::runtime_error("codegen: a complex number in the equations");
      return Value{GiNaC::ex_to<numeric>(e), -1};
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto d = defs_.find(e);
      if (d != defs_.end()) return convert(d->second);  // an intermediate: its definition, shared
      return symbol_value(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) return Value{GiNaC::ex_to<numeric>(e.evalf()), -1};
    if (GiNaC::is_a<GiNaC::add>(e)) {
      std::map<int, numeric> acc;
      numeric constant = 0;
      for (size_t i = 0; i < e.nops(); ++i) {
        Value v = convert(e.op(i));
        if (v.node < 0) {
          constant += v.coef;
        } else {
          acc[v.node] += v.coef;
        }
      }
      return make_add(acc, constant);
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      numeric coef = 1;
      std::map<int, int> acc;
      for (size_t i = 0; i < e.nops(); ++i) {
        const ex& f = e.op(i);
        if (GiNaC::is_a<GiNaC::power>(f) && f.op(1).info(GiNaC::info_flags::integer)) {
          absorb(coef, acc, convert(f.op(0)), GiNaC::ex_to<numeric>(f.op(1)).to_int());
        } else {
          absorb(coef, acc, convert(f), 1);
        }
      }
      return make_mul(coef, acc);
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      if (e.op(1).info(GiNaC::info_flags::integer)) {
        numeric coef = 1;
        std::map<int, int> acc;
        absorb(coef, acc, convert(e.op(0)), GiNaC::ex_to<numeric>(e.op(1)).to_int());
        return make_mul(coef, acc);
      }
      Value b = convert(e.op(0)), x = convert(e.op(1));
      if (b.node < 0 && x.node < 0) return Value{GiNaC::ex_to<numeric>(ex(GiNaC::pow(b.coef, x.coef)).evalf()), -1};
      Node n;
      n.kind = Kind::pow;
      n.base = b;
      n.exponent = x;
      return Value{1, intern(std::move(n))};
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
      Node n;
      n.kind = Kind::fun;
      n.name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      bool all_numeric = true;
      for (size_t i = 0; i < e.nops(); ++i) {
        n.args.push_back(convert(e.op(i)));
        all_numeric = all_numeric && n.args.back().node < 0;
      }
      if (all_numeric) {
        ex v = e.evalf();
        if (GiNaC::is_a<numeric>(v)) {
          if (!GiNaC::ex_to<numeric>(v).is_real()) throw std::runtime_error("codegen: a complex number in the equations");
          return Value{GiNaC::ex_to<numeric>(v), -1};
        }
      }
      return Value{1, intern(std::move(n))};
    }
    throw std::runtime_error(fmt::format("codegen: cannot print expression of type {}", GiNaC::ex_to<GiNaC::basic>(e).class_name()));
  }

  const std::map<ex, ex, GiNaC::ex_is_less>& defs_;
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> interned_;
  std::map<ex, Value, GiNaC::ex_is_less> memo_;
};

// prints one function body: temporaries for shared nodes, then the assignments
class Printer {
 public:
  Printer(const Graph& g, const std::map<std::string, std::string>& leaf_names)
      : g_(g), leaf_(leaf_names), uses_(g.size(), 0), emitted_(g.size(), -1) {}

  // count references from every root, each node's children once
  void count(const Value& v) {
    if (v.node < 0) return;
    if (uses_[v.node]++ > 0) return;
    const Node& n = g_.node(v.node);
    for (auto& [c, id] : n.terms) count(Value{c, id});
    for (auto& [id, k] : n.factors) {
      count(Value{1, id});
      if (std::abs(k) >= 2) count(Value{1, id});  // printed k times: a temporary, not k copies
    }
    if (n.kind == Kind::pow) {
      count(n.base);
      count(n.exponent);
    }
    for (auto& a : n.args) count(a);
  }

  // the assignment `target = value;`, after any temporaries it needs
  void assign(const std::string& target, const Value& v) {
    std::string rhs = value(v);
    body_ << "  " << target << " = " << rhs << ";\n";
  }

  std::string body() const { return body_.str(); }
  const std::set<std::string>& leaves_used() const { return leaves_used_; }
  size_t operations() const { return ops_; }

 private:
  std::string value(const Value& v) {
    double c = v.coef.to_double();
    if (v.node < 0) return number_literal(c);
    std::string t = ref(v.node);
    if (c == 1) return t;
    ++ops_;
    if (c == -1) return "-" + atom(v.node, t);
    return number_literal(c) + "*" + atom(v.node, t);
  }
  // parenthesised unless a name, call or product
  std::string atom(int id, const std::string& text) const {
    if (emitted_[id] >= 0) return text;
    Kind k = g_.node(id).kind;
    if (k == Kind::add) return "(" + text + ")";
    return text;
  }
  std::string operand(const Value& v) {
    std::string s = value(v);
    if (v.node < 0) return v.coef.to_double() < 0 ? "(" + s + ")" : s;
    double c = v.coef.to_double();
    if (c != 1) return "(" + s + ")";
    return atom(v.node, s);
  }

  std::string ref(int id) {
    if (emitted_[id] >= 0) return fmt::format("z{}", emitted_[id]);
    const Node& n = g_.node(id);
    if (n.kind == Kind::sym) {
      auto it = leaf_.find(n.name);
      std::string s = it == leaf_.end() ? n.name : it->second;
      leaves_used_.insert(n.name);
      return s;
    }
    std::string text = render(n);
    if (uses_[id] >= 2) {
      int k = next_temp_++;
      body_ << "  const double z" << k << " = " << text << ";\n";
      emitted_[id] = k;
      return fmt::format("z{}", k);
    }
    return text;
  }

  std::string power(const std::string& base_atom, int k) {
    if (k == 1) return base_atom;
    if (k <= 4) {
      ops_ += k - 1;
      std::string s = base_atom;
      for (int i = 1; i < k; ++i) s += "*" + base_atom;
      return s;
    }
    ++ops_;
    return fmt::format("std::pow({}, {})", base_atom, k);
  }

  std::string render(const Node& n) {
    switch (n.kind) {
      case Kind::sym: return n.name;
      case Kind::add: {
        std::string s;
        bool first = true;
        for (auto& [c, id] : n.terms) {
          std::string t = ref(id);
          double d = c.to_double();
          double a = std::fabs(d);
          std::string term = a == 1 ? t : number_literal(a) + "*" + atom(id, t);
          if (a != 1) ++ops_;
          if (first) {
            s = d < 0 ? "-" + (a == 1 ? atom(id, t) : term) : term;
          } else {
            s += (d < 0 ? " - " : " + ") + (a == 1 ? atom(id, t) : term);
            ++ops_;
          }
          first = false;
        }
        double k = n.constant.to_double();
        if (k != 0) {
          s += (k < 0 ? " - " : " + ") + number_literal(std::fabs(k));
          ++ops_;
        }
        return s;
      }
      case Kind::mul: {
        std::vector<std::string> num, den;
        for (auto& [id, k] : n.factors) {
          std::string b = ref(id);
          b = atom(id, b);
          // an inline product may hold a division: parenthesised, so that a/(b/c) stays that
          if (emitted_[id] < 0 && g_.node(id).kind == Kind::mul) b = "(" + b + ")";
          (k > 0 ? num : den).push_back(power(b, std::abs(k)));
        }
        auto join = [&](const std::vector<std::string>& v) {
          std::string s;
          for (size_t i = 0; i < v.size(); ++i) {
            if (i) {
              s += "*";
              ++ops_;
            }
            s += v[i];
          }
          return s;
        };
        std::string s = num.empty() ? "1.0" : join(num);
        if (!den.empty()) {
          ++ops_;
          s += den.size() == 1 && den[0].find('*') == std::string::npos ? "/" + den[0] : "/(" + join(den) + ")";
        }
        return s;
      }
      case Kind::pow: {
        std::string b = operand(n.base);
        ++ops_;
        if (n.exponent.node < 0) {
          double x = n.exponent.coef.to_double();
          if (x == 0.5) return "std::sqrt(" + b + ")";
          if (x == -0.5) return "(1.0/std::sqrt(" + b + "))";
          return fmt::format("std::pow({}, {})", b, number_literal(x));
        }
        return fmt::format("std::pow({}, {})", b, value(n.exponent));
      }
      case Kind::fun: {
        static const std::map<std::string, std::string> names = {
            {"sin", "std::sin"},   {"cos", "std::cos"},   {"tan", "std::tan"},   {"exp", "std::exp"},
            {"log", "std::log"},   {"asin", "std::asin"}, {"acos", "std::acos"}, {"atan", "std::atan"},
            {"atan2", "std::atan2"}, {"sinh", "std::sinh"}, {"cosh", "std::cosh"}, {"tanh", "std::tanh"},
            {"abs", "std::fabs"}, {"kg_abs", "std::fabs"}, {"kg_sign", "kg_sign"}};
        auto it = names.find(n.name);
        if (it == names.end()) throw std::runtime_error("codegen: function '" + n.name + "' has no C++ form");
        ++ops_;
        std::string s = it->second + "(";
        for (size_t i = 0; i < n.args.size(); ++i) s += (i ? ", " : "") + value(n.args[i]);
        return s + ")";
      }
    }
    return "";
  }

  const Graph& g_;
  const std::map<std::string, std::string>& leaf_;
  std::vector<int> uses_;
  std::vector<int> emitted_;
  std::ostringstream body_;
  std::set<std::string> leaves_used_;
  int next_temp_ = 0;
  size_t ops_ = 0;
};

std::string c_string(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      o += fmt::format("\\{:03o}", c);  // control characters as octal escapes
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "\"";
}

// text as // comment lines
std::string comment(const std::string& text) {
  std::string o;
  for (char c : text) o += c == '\n' ? std::string("\n//   ") : c == '\r' ? std::string() : std::string(1, c);
  return o;
}

// a model name used as a C++ local unless it could be a keyword or a macro (then kg_v_<name>; model
// names never start with kg_)
std::string local_name(const std::string& n) {
  static const std::set<std::string> words = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
      "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
      "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
      "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
      "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
      "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
      "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
      "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq", "errno",
      "assert", "std", "t"};
  bool upper = true;
  for (char c : n) upper = upper && !(c >= 'a' && c <= 'z');
  bool macro_like = upper || n.rfind("M_", 0) == 0 || n[0] == '_';
  return words.count(n) || macro_like ? "kg_v_" + n : n;
}

std::string string_array(const std::string& name, const std::vector<std::string>& v) {
  if (v.empty()) return fmt::format("const char* const* const {} = nullptr;\n", name);
  std::string s = fmt::format("const char* const {}[] = {{", name);
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + c_string(v[i]);
  return s + "};\n";
}
std::string double_array(const std::string& name, const std::vector<double>& v) {
  if (v.empty()) return fmt::format("const double* const {} = nullptr;\n", name);
  std::string s = fmt::format("const double {}[] = {{", name);
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt::format("{:.17g}", v[i]);
  return s + "};\n";
}

// M x = b by an L D L^T factorisation, unrolled over the structural non-zeros of M and their fill-in: the
// elimination pattern is known when the equations are, so the factorisation is straight-line code
// with no loop, index or zero test, and a tree's branches (zero blocks of M) cost nothing.
// Numeric, not symbolic: nothing is inverted in closed form.
// a + b + c + ... as a balanced tree, so the sums of an unrolled factorisation are not one long
// chain of dependent additions
std::string balanced_sum(const std::vector<std::string>& terms, size_t lo, size_t hi) {
  if (hi - lo == 1) return terms[lo];
  size_t mid = lo + (hi - lo) / 2;
  return "(" + balanced_sum(terms, lo, mid) + " + " + balanced_sum(terms, mid, hi) + ")";
}
std::string minus_sum(const std::string& first, const std::vector<std::string>& products, size_t* count) {
  if (products.empty()) return first;
  *count += 2 * products.size();
  return first + " - " + balanced_sum(products, 0, products.size());
}

// elimination order: greedy minimum degree on the structural graph of M (ties by index, so the
// order is deterministic); a kinematic tree's leaves go first and its branches fill nothing in
std::vector<size_t> minimum_degree_order(const std::vector<std::vector<bool>>& adj0) {
  const size_t n = adj0.size();
  std::vector<std::vector<bool>> adj = adj0;
  std::vector<bool> done(n, false);
  std::vector<size_t> order;
  for (size_t step = 0; step < n; ++step) {
    size_t best = n, best_degree = n + 1;
    for (size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      size_t d = 0;
      for (size_t w = 0; w < n; ++w) d += (!done[w] && w != v && adj[v][w]) ? 1 : 0;
      if (d < best_degree) {
        best = v;
        best_degree = d;
      }
    }
    // eliminating `best` joins its remaining neighbours
    std::vector<size_t> nb;
    for (size_t w = 0; w < n; ++w)
      if (!done[w] && w != best && adj[best][w]) nb.push_back(w);
    for (size_t a : nb)
      for (size_t b : nb) adj[a][b] = true;
    done[best] = true;
    order.push_back(best);
  }
  return order;
}

std::string cholesky_solve(const std::vector<ex>& M, size_t n, size_t* ops) {
  // P M P^T = L L^T with P from a minimum-degree order
  std::vector<std::vector<bool>> adj(n, std::vector<bool>(n, false));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) adj[i][j] = !M[i * n + j].is_zero();
  const std::vector<size_t> perm = minimum_degree_order(adj);
  auto Mp = [&](size_t i, size_t j) { return perm[i] * n + perm[j]; };  // entry (i, j) of P M P^T
  std::vector<std::vector<bool>> nz(n, std::vector<bool>(n, false));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j <= i; ++j) nz[i][j] = !M[Mp(i, j)].is_zero();
  // fill-in: L_ij != 0 when M_ij != 0 or L_ik L_jk != 0 for some k < j
  for (size_t j = 0; j < n; ++j)
    for (size_t i = j + 1; i < n; ++i)
      if (!nz[i][j])
        for (size_t k = 0; k < j && !nz[i][j]; ++k) nz[i][j] = nz[i][k] && nz[j][k];
  // L D L^T without square roots: w_ij = L_ij d_j, then L_ij = w_ij / d_j (one reciprocal per
  // pivot on the critical path instead of a square root and a reciprocal)
  std::string o;
  size_t count = 0, entries = 0;
  auto L = [](size_t i, size_t j) { return fmt::format("l{}_{}", i, j); };
  auto W = [](size_t i, size_t j) { return fmt::format("w{}_{}", i, j); };
  for (size_t j = 0; j < n; ++j) {
    // pivot d_j = M_jj - sum_k w_jk L_jk
    std::vector<std::string> p;
    for (size_t k = 0; k < j; ++k)
      if (nz[j][k]) p.push_back(W(j, k) + "*" + L(j, k));
    o += fmt::format("  const double d{} = {};\n  if (!(d{} > 0.0)) return 1;\n", j,
                     minus_sum(fmt::format("kg_M[{}]", Mp(j, j)), p, &count), j);
    o += fmt::format("  const double v{} = 1.0/d{};\n", j, j);
    ++count;
    // the column below it: w_ij = M_ij - sum_k w_ik L_jk, L_ij = w_ij / d_j
    for (size_t i = j + 1; i < n; ++i) {
      if (!nz[i][j]) continue;
      ++entries;
      std::vector<std::string> q;
      for (size_t k = 0; k < j; ++k)
        if (nz[i][k] && nz[j][k]) q.push_back(W(i, k) + "*" + L(j, k));
      std::string e = M[Mp(i, j)].is_zero() ? std::string("0.0") : fmt::format("kg_M[{}]", Mp(i, j));
      o += fmt::format("  const double {} = {};\n  const double {} = {}*v{};\n", W(i, j), minus_sum(e, q, &count),
                       L(i, j), W(i, j), j);
      ++count;
    }
  }
  // L y = P b, z = D^-1 y, L^T x' = z, x = P^T x'
  for (size_t i = 0; i < n; ++i) {
    std::vector<std::string> p;
    for (size_t k = 0; k < i; ++k)
      if (nz[i][k]) p.push_back(fmt::format("{}*y{}", L(i, k), k));
    o += fmt::format("  const double y{} = {};\n", i, minus_sum(fmt::format("kg_x[{}]", perm[i]), p, &count));
  }
  for (size_t i = n; i-- > 0;) {
    std::vector<std::string> p;
    for (size_t k = i + 1; k < n; ++k)
      if (nz[k][i]) p.push_back(fmt::format("{}*x{}", L(k, i), k));
    o += fmt::format("  const double x{} = {};\n", i, minus_sum(fmt::format("y{}*v{}", i, i), p, &count));
    ++count;
  }
  for (size_t i = 0; i < n; ++i) o += fmt::format("  kg_x[{}] = x{};\n", perm[i], i);
  *ops += count;
  return fmt::format("  // {} x {} in minimum-degree order, {} of {} entries below the diagonal non-zero after "
                     "fill-in\n", n, n, entries, n * (n - 1) / 2) + o;
}

// columns of a forcing derivative per emitted function
constexpr size_t kJacobianColumnsPerPart = 6;

struct Target {
  std::string lhs;
  ex value;
  std::vector<std::string> also;  // further lvalues taking the same value (symmetric M)
};

class Emitter {
 public:
  Emitter(const System& s, const Equations& eq, const EquationDerivatives& d) : s_(s), eq_(eq), d_(d) {
    for (const auto& z : eq.intermediates) defs_.emplace(z.sym, z.def);
    for (const auto& z : d.intermediates) defs_.emplace(z.sym, z.def);
    // leaf symbols -> how the generated code names them
    leaf_["t"] = "t";
    for (size_t i = 0; i < s.q.size(); ++i) leaf_[s.q_names[i]] = local_name(s.q_names[i]);
    for (size_t i = 0; i < s.u.size(); ++i) {
      leaf_[s.u_names[i]] = local_name(s.u_names[i]);
      leaf_[s.u_names[i] + "_dot"] = local_name(s.u_names[i] + "_dot");
    }
    for (size_t i = 0; i < s.r.size(); ++i) leaf_[s.r_names[i]] = local_name(s.r_names[i]);
    for (size_t i = 0; i < s.p.size(); ++i) leaf_[s.p_names[i]] = local_name(s.p_names[i]);
  }

  // body of one function: locals for the leaves it uses, temporaries, assignments
  std::string function_body(const std::vector<Target>& targets, std::set<std::string>* leaves = nullptr) {
    Graph g(defs_);
    std::vector<Value> values;
    for (const auto& t : targets) values.push_back(g.convert(t.value));
    Printer pr(g, leaf_);
    for (const auto& v : values) pr.count(v);
    for (size_t i = 0; i < targets.size(); ++i) {
      pr.assign(targets[i].lhs, values[i]);
    }
    ops_ += pr.operations();
    // locals, in array order
    std::string pre;
    const auto& used = pr.leaves_used();
    auto locals = [&](const std::vector<std::string>& names, const char* arr, const std::string& suffix) {
      for (size_t i = 0; i < names.size(); ++i)
        if (used.count(names[i] + suffix))
          pre += fmt::format("  const double {} = kg_{}[{}];\n", leaf_.at(names[i] + suffix), arr, i);
    };
    locals(s_.q_names, "q", "");
    locals(s_.u_names, "u", "");
    locals(s_.u_names, "udot", "_dot");
    locals(s_.r_names, "r", "");
    locals(s_.p_names, "p", "");
    if (leaves) *leaves = used;
    // symmetric copies
    std::string post;
    for (const auto& t : targets)
      for (const auto& a : t.also) post += fmt::format("  {} = {};\n", a, t.lhs);
    return pre + pr.body() + post;
  }

  // row-major matrix targets kg_<name>[i] = values[i]
  static std::vector<Target> matrix_targets(const std::string& name, const std::vector<ex>& values) {
    std::vector<Target> t;
    for (size_t i = 0; i < values.size(); ++i) t.push_back({fmt::format("kg_{}[{}]", name, i), values[i], {}});
    return t;
  }
  static void append(std::vector<Target>& a, std::vector<Target> b) { a.insert(a.end(), b.begin(), b.end()); }

  // the entries of columns [c0, c1) of a rows x cols row-major matrix, as targets kg_<name>[i]
  static std::vector<Target> column_targets(const std::string& name, const std::vector<ex>& m, size_t cols, size_t c0,
                                            size_t c1) {
    std::vector<Target> t;
    for (size_t i = 0; i < m.size(); ++i)
      if (i % cols >= c0 && i % cols < c1) t.push_back({fmt::format("kg_{}[{}]", name, i), m[i], {}});
    return t;
  }

  // the derivatives of R = F - M u', F and G (derivatives.h). The forcing's are split into parts of
  // a few columns each, every part recomputing the values it needs: the compiler's register
  // allocation grows faster than linearly with a function's size
  std::string jacobian_functions() {
    const size_t nq = s_.q.size(), nu = s_.u.size(), nr = s_.r.size();
    const std::string args = "double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,\n"
                             "    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr";
    const std::string unused = "  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq;"
                               " (void)kg_dF_du; (void)kg_dF_dr;\n";
    std::string o, calls;
    size_t part = 0;
    auto parts = [&](const std::string& name, const std::vector<ex>& m, size_t cols) {
      for (size_t c0 = 0; c0 < cols; c0 += kJacobianColumnsPerPart) {
        const size_t c1 = std::min(cols, c0 + kJacobianColumnsPerPart);
        o += fmt::format("// {}: columns {} to {}\nvoid forcing_jacobian_{}({}) {{\n", name, c0, c1 - 1, part, args);
        o += unused + function_body(column_targets(name, m, cols, c0, c1)) + "}\n\n";
        calls += fmt::format("  forcing_jacobian_{}(t, kg_q, kg_u, kg_udot, kg_r, kg_p, kg_dR_dq, kg_dF_du, kg_dF_dr);\n", part++);
      }
    };
    parts("dR_dq", d_.residual_q, nq);
    parts("dF_du", d_.forcing_u, nu);
    parts("dF_dr", d_.forcing_r, nr);
    o += "// with R = F - M u': dR/dq (nu*nq), dF/du (nu*nu), dF/dr (nu*nr), row-major\n";
    o += fmt::format("void forcing_jacobian({}) {{\n", args) + unused + calls + "}\n\n";
    std::vector<Target> g = matrix_targets("dG_dq", d_.kinematics_q);
    append(g, matrix_targets("dG_du", d_.kinematics_u));
    o += "// dG/dq (nq*nq), dG/du (nq*nu), row-major\n";
    o += "void kinematics_jacobian(double t, const double* kg_q, const double* kg_u, const double* kg_p,\n"
         "                         double* kg_dG_dq, double* kg_dG_du) {\n";
    o += "  (void)t; (void)kg_q; (void)kg_u; (void)kg_p; (void)kg_dG_dq; (void)kg_dG_du;\n" + function_body(g) + "}\n\n";
    return o;
  }

  // output group g's dy/dq (n*nq), dy/du (n*nu)
  std::string group_jacobian(size_t g) {
    std::vector<Target> t = matrix_targets("dy_dq", d_.groups[g].q);
    append(t, matrix_targets("dy_du", d_.groups[g].u));
    return fmt::format("void output_group_{}_jacobian(double t, const double* kg_q, const double* kg_u, "
                       "const double* kg_p,\n    double* kg_dy_dq, double* kg_dy_du) {{\n", g) +
           "  (void)t; (void)kg_q; (void)kg_u; (void)kg_p; (void)kg_dy_dq; (void)kg_dy_du;\n" + function_body(t) +
           "}\n";
  }

  GeneratedCode emit(const EmitOptions& opt) {
    const size_t nq = s_.q.size(), nu = s_.u.size(), nr = s_.r.size(), np = s_.p.size(), ny = s_.outputs.size();
    std::vector<Target> m_targets, mf_targets, g_targets, y_targets;
    for (size_t r = 0; r < nu; ++r)
      for (size_t c = 0; c <= r; ++c) {
        Target t{fmt::format("kg_M[{}]", r * nu + c), eq_.mass_matrix[r * nu + c], {}};
        if (c != r) t.also.push_back(fmt::format("kg_M[{}]", c * nu + r));
        m_targets.push_back(t);
      }
    mf_targets = m_targets;
    for (size_t r = 0; r < nu; ++r) mf_targets.push_back({fmt::format("kg_F[{}]", r), eq_.forcing[r], {}});
    for (size_t i = 0; i < nq; ++i) g_targets.push_back({fmt::format("kg_qdot[{}]", i), eq_.kinematics[i], {}});
    for (size_t i = 0; i < ny; ++i) y_targets.push_back({fmt::format("kg_y[{}]", i), eq_.outputs[i], {}});

    std::set<std::string> y_leaves;
    std::string mf = function_body(mf_targets);
    std::string g = function_body(g_targets);
    std::string y = function_body(y_targets, &y_leaves);
    bool need_udot = false;
    for (const auto& n : s_.u_names) need_udot = need_udot || y_leaves.count(n + "_dot");

    const std::string& name = s_.name;
    std::string banner = fmt::format(
        "// generated from {} by kanegen {} — do not edit.\n"
        "// Regenerate with: kanegen generate {} -o DIR (the build does this when the model changes).\n",
        comment(opt.source_label), KANEGEN_VERSION, comment(opt.source_label));
    auto list = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& x : v) s += " " + x;
      return s;
    };
    std::vector<std::string> y_names;
    for (const auto& o : s_.outputs) y_names.push_back(o.name);

    std::ostringstream src;
    src << banner << "//\n";
    src << "// model " << name << (s_.description.empty() ? "" : ": " + comment(s_.description)) << "\n";
    src << "//   M(q, p) u' = F(t, q, u, r, p),  q' = G(q, u, t, p)\n";
    src << fmt::format("//   q ({}):{}\n//   u ({}):{}\n//   r ({}):{}\n//   p ({}):{}\n//   y ({}):{}\n", nq,
                       list(s_.q_names), nu, list(s_.u_names), nr, list(s_.r_names), np, list(s_.p_names), ny,
                       list(y_names));
    src << "// source hash: @HASH@\n\n";
    src << "#include <cmath>\n\n#include \"kanegen/model_abi.h\"\n\n";
    src << "namespace {\n\n";
    src << "// sign(x): the derivative of |x|\n"
           "[[maybe_unused]] inline double kg_sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }\n\n";
    src << "// M (nu*nu, row-major) and F (nu)\n";
    src << "void mass_matrix_forcing(double t, const double* kg_q, const double* kg_u, const double* kg_r,\n"
           "                         const double* kg_p, double* kg_M, double* kg_F) {\n";
    src << "  (void)t; (void)kg_q; (void)kg_u; (void)kg_r; (void)kg_p;\n" << mf << "}\n\n";
    // M does not depend on u or r: the combined function at u = 0, r = 0 (one copy of the M code)
    src << "// M (nu*nu, row-major): mass_matrix_forcing at u = 0, r = 0, F discarded\n";
    src << "void mass_matrix(double t, const double* kg_q, const double* kg_p, double* kg_M) {\n";
    src << fmt::format("  const double kg_zero[{}] = {{0.0}};\n  double kg_F[{}];\n", std::max<size_t>(1, std::max(nu, nr)),
                       nu);
    src << "  mass_matrix_forcing(t, kg_q, kg_zero, kg_zero, kg_p, kg_M, kg_F);\n}\n\n";
    src << "// qdot (nq) = G(q, u, t, p)\n";
    src << "void kinematics(double t, const double* kg_q, const double* kg_u, const double* kg_p, double* kg_qdot) {\n";
    src << "  (void)t; (void)kg_q; (void)kg_u; (void)kg_p;\n" << g << "}\n\n";
    src << "// solve M x = b in place (x (nu) holds b), unrolled L D L^T; 1 when M is not positive definite\n";
    src << "int solve_mass_matrix(const double* kg_M, double* kg_x) {\n";
    src << cholesky_solve(eq_.mass_matrix, nu, &ops_) << "  return 0;\n}\n\n";
    src << "// y (ny)\n";
    src << "void outputs(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,\n"
           "             const double* kg_p, double* kg_y) {\n";
    src << "  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p;" << (ny ? "\n" : " (void)kg_y;\n") << y << "}\n\n";
    if (opt.derivatives) src << jacobian_functions();
    // output groups: each its outputs alone, with only the work they need
    std::string group_table;
    for (size_t g = 0; g < s_.output_groups.size(); ++g) {
      const OutputGroup& og = s_.output_groups[g];
      std::vector<Target> targets;
      std::string idx;
      for (size_t k = 0; k < og.outputs.size(); ++k) {
        targets.push_back({fmt::format("kg_y[{}]", k), eq_.outputs[og.outputs[k]], {}});
        idx += (k ? ", " : "") + std::to_string(og.outputs[k]);
      }
      src << fmt::format("// output group {} ({} outputs, in its order): y[k] = outputs y[{{{}}}[k]]\n", og.name,
                         og.outputs.size(), idx);
      src << fmt::format("void output_group_{}(double t, const double* kg_q, const double* kg_u, const double* kg_udot,\n"
                         "    const double* kg_r, const double* kg_p, double* kg_y) {{\n", g);
      src << "  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p;\n" << function_body(targets)
          << "}\n";
      src << fmt::format("const int output_group_{}_outputs[] = {{{}}};\n", g, idx);
      const bool jacobian = opt.derivatives && (!d_.groups[g].q.empty() || og.outputs.empty());
      if (jacobian) src << group_jacobian(g);
      src << "\n";
      group_table += fmt::format("    {{{}, {}, output_group_{}_outputs, output_group_{}, {}}},\n", c_string(og.name),
                                 og.outputs.size(), g, g,
                                 jacobian ? fmt::format("output_group_{}_jacobian", g) : std::string("nullptr"));
    }
    if (!group_table.empty()) src << "const kanegen_output_group output_groups[] = {\n" << group_table << "};\n\n";
    // metadata
    src << string_array("q_names", s_.q_names) << string_array("u_names", s_.u_names)
        << string_array("input_names", s_.r_names) << string_array("parameter_names", s_.p_names)
        << string_array("parameter_units", s_.p_units) << string_array("output_names", y_names);
    // the model file's values: in the source, or zeros in the source the JIT compiles once for all
    // values (they are given when the model is loaded)
    const std::string head = src.str();
    auto values = [&](bool zeros) {
      auto v = [&](const std::vector<double>& x) { return zeros ? std::vector<double>(x.size(), 0.0) : x; };
      return double_array("parameter_defaults", v(s_.p_defaults)) + double_array("q_initial", v(s_.q_initial)) +
             double_array("u_initial", v(s_.u_initial)) + "\n";
    };
    src.str("");
    src << "const kanegen_model_abi model_abi = {\n";
    src << fmt::format("    KANEGEN_MODEL_ABI_VERSION, {}, {}, \"@HASH@\",\n", c_string(name), c_string(opt.source_label));
    src << fmt::format("    {}, {}, {}, {}, {},\n", nq, nu, nr, np, ny);
    src << "    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,\n";
    src << fmt::format("    q_initial, u_initial, {},\n", need_udot ? 1 : 0);
    src << "    mass_matrix_forcing, mass_matrix, kinematics, outputs, solve_mass_matrix,\n";
    src << fmt::format("    {}, {},\n", s_.output_groups.size(), group_table.empty() ? "nullptr" : "output_groups");
    src << (opt.derivatives ? "    forcing_jacobian, kinematics_jacobian,\n};\n\n" : "    nullptr, nullptr,\n};\n\n");
    src << "}  // namespace\n\n";
    src << fmt::format("extern \"C\" const kanegen_model_abi* kanegen_model_{}(void) {{ return &model_abi; }}\n", name);
    src << "#ifdef KANEGEN_MODEL_SHARED\n"
           "extern \"C\" __attribute__((visibility(\"default\"))) const kanegen_model_abi* kanegen_model(void) {\n"
           "  return &model_abi;\n}\n#endif\n";

    GeneratedCode out;
    out.source = head + values(false) + src.str();
    out.hash = text_hash(out.source);
    for (size_t pos; (pos = out.source.find("@HASH@")) != std::string::npos;) out.source.replace(pos, 6, out.hash);
    out.source_without_values = head + "// values given when loaded\n" + values(true) + src.str();
    const std::string hash_without_values = text_hash(out.source_without_values);
    for (size_t pos; (pos = out.source_without_values.find("@HASH@")) != std::string::npos;)
      out.source_without_values.replace(pos, 6, hash_without_values);
    out.header = banner + "#pragma once\n\n#include \"kanegen/model_abi.h\"\n\n" +
                 fmt::format("// the model {}: sizes, names and functions (see kanegen/model_abi.h)\n", name) +
                 fmt::format("extern \"C\" const kanegen_model_abi* kanegen_model_{}(void);\n", name);
    out.operations = ops_;
    return out;
  }

 private:
  const System& s_;
  const Equations& eq_;
  const EquationDerivatives& d_;
  std::map<ex, ex, GiNaC::ex_is_less> defs_;
  std::map<std::string, std::string> leaf_;
  size_t ops_ = 0;
};

}  // namespace

GeneratedCode emit_cpp(const System& system, const Equations& equations, const EquationDerivatives& derivatives,
                       const EmitOptions& options) {
  return Emitter(system, equations, derivatives).emit(options);
}

}  // namespace kanegen::gen
