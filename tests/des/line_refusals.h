#pragma once
// Checks a line-based reader's refusals: each text is refused with an InputError that
// names the file, the line and (a part of) the reason.

#include <string>
#include <tuple>
#include <vector>

#include <catch2/catch.hpp>

#include "des/support/error.h"

namespace des::test {

/// (text, line, reason) cases, read by `read(text)`, which must refuse every one.
using LineRefusals = std::vector<std::tuple<std::string, int, std::string>>;

template <typename Read>
void check_line_refusals(Read read, const std::string& file, const LineRefusals& cases) {
  for (const auto& [text, line, reason] : cases) {
    INFO(text);
    try {
      read(text);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.file() == file);
      CHECK(e.place() == "line " + std::to_string(line));
      CHECK_THAT(e.reason(), Catch::Matchers::Contains(reason));
    }
  }
}

}  // namespace des::test
