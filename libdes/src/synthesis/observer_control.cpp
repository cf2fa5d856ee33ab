// The P-supervisor, see des/synthesis/observer_control.h: the closed loop is built over pairs
// (plant state, supervisor state) so that each state of the observer, made by the one
// subset construction of libdes (des/operations/determinize.h), can be read back as pairs whose
// plant and supervisor moves decide what to disable.

#include "des/synthesis/observer_control.h"

#include <array>
#include <string>
#include <utility>

#include "checks/closed_loop.h"
#include "des/operations/determinize.h"
#include "des/support/error.h"
#include "des/support/hash_mix.h"
#include "des/support/interrupt.h"

namespace des {

namespace {

using Pair = std::array<StateId, 2>;  // plant state, supervisor state

// The reachable closed loop as an automaton over the loop's events, with the pair that
// each of its states stands for.
Automaton explore(const detail::ClosedLoop& loop, const Alphabet& events, std::size_t max_states,
                  std::vector<Pair>& pairs) {
  detail::IdIndex ids;
  std::vector<std::uint64_t> offsets{0};
  std::vector<Transition> transitions;
  std::vector<std::uint8_t> marked;
  auto intern = [&](const Pair& pair) {
    const std::uint64_t hash = detail::mix64(detail::mix64(detail::kHashSeed + pair[0]) + pair[1]);
    const auto [id, fresh] = ids.insert(hash, static_cast<detail::IdIndex::Id>(pairs.size()),
                                        [&](detail::IdIndex::Id k) { return pairs[k] == pair; });
    if (fresh) {
      if ((max_states != 0 && pairs.size() >= max_states) || pairs.size() + 1 >= kNoState)
        throw ResourceLimit("the closed loop of the observer controller exceeds " +
                            std::to_string(max_states != 0 ? max_states : kNoState - 1) + " states");
      pairs.push_back(pair);
    }
    return static_cast<StateId>(id);
  };
  pairs.clear();
  std::vector<StateId> initial;
  if (loop.started()) initial.push_back(intern({loop.plant_initial(), loop.supervisor_initial()}));
  for (std::size_t x = 0; x < pairs.size(); ++x) {
    if (x % 4096 == 0) throw_if_stop_requested();
    const Pair here = pairs[x];  // a copy: intern may grow `pairs`
    marked.push_back(loop.plant_marked(here[0]) && loop.supervisor_marked(here[1]) ? 1 : 0);
    // Events in id order and one target each (deterministic inputs): CSR order.
    for (EventId e = 0; e < loop.num_events(); ++e) {
      const StateId g = loop.plant_step(here[0], e);
      if (g == kNoState) continue;
      const StateId k = loop.supervisor_step(here[1], e);
      if (k != kNoState) transitions.push_back({e, intern({g, k})});
    }
    offsets.push_back(transitions.size());
  }
  return Automaton("closed loop", events, static_cast<StateId>(pairs.size()), std::move(offsets),
                   std::move(transitions), std::move(initial), std::move(marked));
}

}  // namespace

bool ObserverControl::exact() const {
  for (const std::vector<EventId>& events : ambiguous)
    if (!events.empty()) return false;
  return true;
}

ObserverControl observer_control(const std::vector<const Automaton*>& plants,
                                 const Automaton& supervisor, const ObservationOptions& options) {
  const detail::ClosedLoop loop(plants, supervisor, options.alphabet, "the observer controller");
  ObserverControl result;
  std::vector<std::uint8_t> silent(loop.num_events());
  for (EventId e = 0; e < loop.num_events(); ++e) {
    Event event = loop.plant_alphabet()[e];
    event.observable = loop.observable(e);
    event.control = loop.controllable(e) ? Control::controllable : Control::uncontrollable;
    result.events.add(event);
    silent[e] = loop.observable(e) ? 0 : 1;
  }
  std::vector<Pair> pairs;
  const Automaton closed = explore(loop, result.events, options.max_states, pairs);
  SubsetMembers members;
  result.observer = subset_construction(closed, silent, options.max_states, &members);
  result.observer.set_name("observer(" + supervisor.name() + ")");

  const StateId count = result.observer.num_states();
  result.disabled.resize(count);
  result.ambiguous.resize(count);
  for (StateId x = 0; x < count; ++x) {
    if (x % 4096 == 0) throw_if_stop_requested();
    for (EventId e = 0; e < loop.num_events(); ++e) {
      if (!loop.controllable(e)) continue;
      bool enabled = false, cut = false;  // by some pair: in the closed loop; by the plant only
      for (auto i = members.offsets[x]; i < members.offsets[x + 1]; ++i) {
        const Pair& pair = pairs[members.states[i]];
        if (loop.plant_step(pair[0], e) == kNoState) continue;
        if (loop.supervisor_step(pair[1], e) != kNoState)
          enabled = true;
        else
          cut = true;
      }
      if (cut && !enabled) result.disabled[x].push_back(e);
      if (cut && enabled) result.ambiguous[x].push_back(e);
    }
  }
  return result;
}

}  // namespace des
