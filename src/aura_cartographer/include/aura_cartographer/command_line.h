// Numbers on a command line: the whole word must be one, and finite.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace aura {
namespace ltm {

// `s` as a finite double; otherwise std::invalid_argument naming `what` and the word.
inline double commandLineNumber(const std::string& s, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size()) throw std::invalid_argument(what + " must be a number, not '" + s + "'");
  if (!std::isfinite(v)) throw std::invalid_argument(what + " must be a finite number, not '" + s + "'");
  return v;
}

}  // namespace ltm
}  // namespace aura
