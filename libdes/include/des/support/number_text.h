#pragma once
// A number as messages and reports write it: six significant digits, the shortest of
// fixed and scientific ("%.6g", as a default std::ostream writes it).

#include <cstdio>
#include <string>

namespace des {

inline std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

}  // namespace des
