// Locating faults in expression text as GiNaC's parser reads it (+ - * / ^, unary signs, numbers,
// names, calls and parentheses), so that messages point at the fault rather than at the string.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace kanegen::gen {

struct SyntaxFault {
  std::size_t offset = 0;  // into the text; its length where the text ends too early
  std::string what;
};

// the first syntax fault of `text`, or nullopt when its syntax is sound
std::optional<SyntaxFault> find_syntax_fault(const std::string& text);

// offset of the first use of the name `name` as a whole word in `text`, or std::string::npos
std::size_t find_name(const std::string& text, const std::string& name);

}  // namespace kanegen::gen
