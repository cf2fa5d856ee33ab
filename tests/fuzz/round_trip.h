#pragma once
// Round-trip checks shared by the fuzz harnesses: an automaton a reader accepted is
// written and read again, and anything but an equal automaton aborts so that the fuzzer
// reports the input. O(n + m) per check, plus the readers' sorts.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>

#include "automaton_difference.h"
#include "des/core/automaton.h"
#include "des/io/ads_format.h"
#include "des/io/automaton_json.h"
#include "des/io/fsm_format.h"
#include "des/io/gen_format.h"

namespace des::fuzz {

[[noreturn]] inline void fail(const std::string& check, const std::string& detail) {
  std::fprintf(stderr, "%s failed: %s\n", check.c_str(), detail.c_str());
  std::abort();
}

inline void require_same(const std::string& check, const Automaton& original,
                         const Automaton& again, bool with_names) {
  const std::string difference = test::first_difference(original, again, with_names);
  if (!difference.empty()) fail(check, "the automaton read back differs in " + difference);
}

// Reading back what the writer produced must not fail at all, so every exception here is
// a finding, reported with its message rather than as an anonymous uncaught exception.
template <typename Read>
Automaton read_back(const std::string& check, const std::string& text, Read read) {
  try {
    std::istringstream in(text);
    return read(in);
  } catch (const std::exception& error) {
    fail(check, std::string("the written file does not read back: ") + error.what() +
                    "\n--- written:\n" + text);
  }
}

/// Both JSON forms: named (state names kept when there are any) and compact (ids only).
inline void require_json_round_trip(const Automaton& a) {
  for (const bool names : {true, false}) {
    const std::string check = names ? "JSON round trip" : "compact JSON round trip";
    std::ostringstream out;
    write_automaton_json(out, a, JsonWriteOptions{names});
    const Automaton again = read_back(
        check, out.str(), [](std::istream& in) { return read_automaton_json(in, "again.json"); });
    require_same(check, a, again, names);
  }
}

/// For automata whose states all have names, as read_gen gives them.
inline void require_gen_round_trip(const Automaton& a) {
  std::ostringstream out;
  write_gen(out, a);
  const Automaton again = read_back(".gen round trip", out.str(),
                                    [](std::istream& in) { return read_gen(in, "again.gen"); });
  require_same(".gen round trip", a, again, true);
}

/// For automata as read_ads gives them: numbered states, state 0 initial, events ordered
/// by number and declared by parity.
inline void require_ads_round_trip(const Automaton& a) {
  std::ostringstream out;
  write_ads(out, a);
  const Automaton again = read_back(".ads round trip", out.str(),
                                    [](std::istream& in) { return read_ads(in, "again.ads"); });
  require_same(".ads round trip", a, again, true);
}

/// For automata as read_fsm gives them: the initial state first, events in order of
/// first use, which is the order write_fsm uses them in again.
inline void require_fsm_round_trip(const Automaton& a) {
  std::ostringstream out;
  write_fsm(out, a);
  const Automaton again = read_back(".fsm round trip", out.str(), [&a](std::istream& in) {
    return read_fsm(in, "again.fsm", a.name());
  });
  require_same(".fsm round trip", a, again, true);
}

}  // namespace des::fuzz
