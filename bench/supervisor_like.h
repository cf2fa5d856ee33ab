#pragma once
// A supervisor-like automaton for the benchmarks: anonymous states numbered breadth-first,
// as a product's are, each with up to `degree` transitions over 18 events, half of them
// controllable. O(states x degree).

#include <cstdint>
#include <string>
#include <vector>

#include "des/core/automaton.h"

namespace des::bench {

inline constexpr EventId kSupervisorLikeEvents = 18;

// Targets a few thousand states ahead, as in the breadth-first numbering of a product,
// and rows in event order without repeats, as the CSR requires.
inline Automaton supervisor_like(StateId states, unsigned degree) {
  std::vector<Event> events;
  for (EventId e = 0; e < kSupervisorLikeEvents; ++e)
    events.push_back({"e" + std::to_string(e),
                      e % 2 == 0 ? Control::controllable : Control::uncontrollable, true});
  std::vector<std::uint64_t> offsets{0};
  std::vector<Transition> transitions;
  offsets.reserve(states + std::size_t{1});
  transitions.reserve(std::size_t{states} * degree);
  std::uint64_t random = 0x9e3779b97f4a7c15u;
  for (StateId s = 0; s < states; ++s) {
    EventId event = 0;
    for (unsigned i = 0; i < degree && event < kSupervisorLikeEvents; ++i) {
      random = random * 6364136223846793005u + 1442695040888963407u;
      event += static_cast<EventId>((random >> 60) % 2);
      if (event >= kSupervisorLikeEvents) break;
      const auto target = static_cast<StateId>((s + (random >> 40) % 4096) % states);
      transitions.push_back({event++, target});
    }
    offsets.push_back(transitions.size());
  }
  std::vector<std::uint8_t> marked(states, 0);
  marked[0] = 1;
  return Automaton("bench", Alphabet(std::move(events)), states, std::move(offsets),
                   std::move(transitions), {0}, std::move(marked));
}

}  // namespace des::bench
