#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "des/codegen/codegen_names.h"

namespace {

// [A-Za-z0-9]+(_[A-Za-z0-9]+)*, written out: std::regex trips GCC 12's warnings under
// the sanitizers.
bool is_identifier(const std::string& s) {
  if (s.empty() || s.front() == '_' || s.back() == '_') return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (c == '_' ? s[i + 1] == '_' : !alnum) return false;
  }
  return true;
}

std::string lowered(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Short names over letters of both cases, digits, separators and a non-ASCII byte, so
// that collisions after mangling are frequent.
std::vector<std::string> random_names(std::mt19937_64& rng, std::size_t count) {
  const std::string alphabet = "aAbB01_-. *\xc3";
  std::vector<std::string> names;
  for (std::size_t i = 0; i < count; ++i) {
    std::string name;
    for (std::uint64_t k = rng() % 5; k > 0; --k) name += alphabet[rng() % alphabet.size()];
    names.push_back(name);
  }
  return names;
}

}  // namespace

TEST_CASE("identifier stems are valid in C and ST and unique ignoring case") {
  std::mt19937_64 rng(11);
  for (int round = 0; round < 200; ++round) {
    const std::vector<std::string> names = random_names(rng, 1 + rng() % 30);
    const std::vector<std::string> stems = des::identifier_stems(names);
    REQUIRE(stems.size() == names.size());
    CHECK(des::identifier_stems(names) == stems);
    std::set<std::string> seen;
    for (std::size_t i = 0; i < stems.size(); ++i) {
      INFO("name '" << names[i] << "' gives '" << stems[i] << "'");
      CHECK(is_identifier(stems[i]));
      CHECK(seen.insert(lowered(stems[i])).second);
    }
    // A name that is an identifier keeps it unless an earlier one spells it in other case.
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!is_identifier(names[i])) continue;
      const bool earlier = std::any_of(names.begin(), names.begin() + static_cast<long>(i),
                                       [&](const std::string& n) {
                                         return is_identifier(n) &&
                                                lowered(n) == lowered(names[i]);
                                       });
      CHECK((stems[i] == names[i]) != earlier);
    }
  }
}

TEST_CASE("identifier stems follow the documented examples") {
  CHECK(des::identifier_stems({"(idle,empty)", "caf\xc3\xa9", "*/", "", "__a__b__"}) ==
        std::vector<std::string>{"idle_empty", "caf", "x", "x_2", "a_b"});
  CHECK(des::identifier_stems({"a-b", "a.b", "A_B", "a_b_2"}) ==
        std::vector<std::string>{"a_b_3", "a_b_4", "A_B", "a_b_2"});
}

TEST_CASE("module prefixes avoid a leading digit and the keywords of C and ST") {
  CHECK(des::module_prefix("sf") == "sf");
  CHECK(des::module_prefix("3-way case") == "sup_3_way_case");
  CHECK(des::module_prefix("case") == "sup_case");
  CHECK(des::module_prefix("End_Case") == "sup_End_Case");
  CHECK(des::module_prefix("bool") == "sup_bool");
  CHECK(des::module_prefix("volatile") == "sup_volatile");
  CHECK(des::module_prefix("casework") == "casework");
  CHECK(des::module_prefix("--") == "supervisor");
}

TEST_CASE("names quoted for comments cannot end a comment or a line") {
  CHECK(des::quoted_for_comment("(idle,empty)") == "\"(idle,empty)\"");
  CHECK(des::quoted_for_comment("a*/b*)c(*\n\"\\?\?/") ==
        "\"a\\x2A/b\\x2A)c(\\x2A\\x0A\\x22\\x5C\\x3F\\x3F/\"");
}
