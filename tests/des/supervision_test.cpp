// The overrides of events' attributes and the plant-event rule that the des command and
// the Python module share: exactly the listed events get the attribute, an unknown name
// is an InputError naming the list and leaves the alphabet as it was, and a supervisor
// event outside every plant component is an InputError naming the supervisor.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "build_automaton.h"
#include "des/checks/supervision.h"
#include "des/support/error.h"

using namespace des;

namespace {

Alphabet three_events() {
  Alphabet alphabet;
  alphabet.add({"a", Control::controllable, false});
  alphabet.add({"b", Control::unspecified, true});
  alphabet.add({"c", Control::uncontrollable, true});
  return alphabet;
}

}  // namespace

TEST_CASE("set_controllable makes exactly the listed events controllable") {
  Alphabet alphabet = three_events();
  set_controllable(alphabet, {"b"}, "--controllable");
  CHECK(alphabet[alphabet.find("a")].control == Control::uncontrollable);
  CHECK(alphabet[alphabet.find("b")].control == Control::controllable);
  CHECK(alphabet[alphabet.find("c")].control == Control::uncontrollable);
  set_controllable(alphabet, {}, "--controllable");
  for (EventId e = 0; e < alphabet.size(); ++e) CHECK(alphabet[e].control == Control::uncontrollable);
}

TEST_CASE("set_observable makes exactly the listed events observable") {
  Alphabet alphabet = three_events();
  set_observable(alphabet, {"a", "c"}, "observable");
  CHECK(alphabet[alphabet.find("a")].observable);
  CHECK_FALSE(alphabet[alphabet.find("b")].observable);
  CHECK(alphabet[alphabet.find("c")].observable);
}

TEST_CASE("an unknown event names the list and changes nothing") {
  Alphabet alphabet = three_events();
  for (int attribute = 0; attribute < 2; ++attribute) {
    try {
      if (attribute == 0)
        set_controllable(alphabet, {"b", "zz"}, "--controllable");
      else
        set_observable(alphabet, {"b", "zz"}, "observable");
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(e.file() == (attribute == 0 ? "--controllable" : "observable"));
      CHECK(e.reason() == "event 'zz' occurs in no input");
    }
    const Alphabet original = three_events();
    for (EventId e = 0; e < alphabet.size(); ++e) {
      CHECK(alphabet[e].control == original[e].control);
      CHECK(alphabet[e].observable == original[e].observable);
    }
  }
}

TEST_CASE("require_plant_events accepts plant events and names the first other one") {
  const Automaton g1 = test::build("G1", 1, {{0, "a", 0}}, {0});
  const Automaton g2 = test::build("G2", 1, {{0, "b", 0}}, {0});
  const Automaton supervisor = test::build("S", 1, {{0, "a", 0}, {0, "b", 0}}, {0});
  CHECK_NOTHROW(require_plant_events({&g1, &g2}, supervisor, "sup.json"));
  try {
    require_plant_events({&g1}, supervisor, "sup.json");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "sup.json");
    CHECK(e.reason() == "event 'b' is in no plant component's alphabet");
  }
}
