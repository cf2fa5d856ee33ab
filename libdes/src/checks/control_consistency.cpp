// OCC and LCC of control_consistency.h. OCC is a reachability question on the states
// paired with one flag, "a controllable erased event since the last kept one"; LCC asks,
// per kept uncontrollable event, which states reach it by erased strings and which by
// erased uncontrollable strings, and compares the two backward searches.

#include "des/checks/control_consistency.h"

#include <algorithm>
#include <deque>
#include <string>

#include "des/support/error.h"

namespace des {

namespace {

std::vector<std::string> names(const Automaton& a, const std::vector<EventId>& events) {
  std::vector<std::string> result;
  result.reserve(events.size());
  for (EventId e : events) result.push_back(a.alphabet()[e].name);
  return result;
}

std::vector<std::string> projected(const Automaton& a, const std::vector<EventId>& events,
                                   const std::vector<std::uint8_t>& kept) {
  std::vector<EventId> kept_events;
  for (EventId e : events)
    if (kept[e]) kept_events.push_back(e);
  return names(a, kept_events);
}

void require_masks(const Automaton& a, const std::vector<std::uint8_t>& kept,
                   const std::vector<std::uint8_t>& controllable, const char* check) {
  if (kept.size() != a.alphabet().size() || controllable.size() != a.alphabet().size())
    throw ModelError(std::string(check) + ": the event flags do not match the alphabet of '" +
                     a.name() + "'");
}

// Breadth-first search from `sources` along the transitions `follow` accepts; previous
// and via give the way back from every state reached, `order` the states as reached.
struct Search {
  std::vector<StateId> previous;
  std::vector<EventId> via;
  std::vector<StateId> order;
  std::vector<EventId> path_to(StateId x) const {
    std::vector<EventId> path;
    for (; previous[x] != x; x = previous[x]) path.push_back(via[x]);
    std::reverse(path.begin(), path.end());
    return path;
  }
};

template <class Follow>
Search forward_search(const Automaton& a, const std::vector<StateId>& sources, Follow&& follow) {
  Search search{std::vector<StateId>(a.num_states(), kNoState),
                std::vector<EventId>(a.num_states(), 0), {}};
  for (StateId s : sources)
    if (search.previous[s] == kNoState) {
      search.previous[s] = s;
      search.order.push_back(s);
    }
  for (std::size_t at = 0; at < search.order.size(); ++at) {
    const StateId x = search.order[at];
    for (const Transition& t : a.transitions_from(x))
      if (follow(t.event) && search.previous[t.target] == kNoState) {
        search.previous[t.target] = x;
        search.via[t.target] = t.event;
        search.order.push_back(t.target);
      }
  }
  return search;
}

}  // namespace

std::vector<std::uint8_t> controllable_event_mask(const Alphabet& alphabet) {
  std::vector<std::uint8_t> controllable(alphabet.size(), 0);
  for (EventId e = 0; e < alphabet.size(); ++e) controllable[e] = alphabet[e].controllable();
  return controllable;
}

ProjectionVerdict check_output_control_consistency(const Automaton& a,
                                                   const std::vector<std::uint8_t>& kept,
                                                   const std::vector<std::uint8_t>& controllable) {
  require_masks(a, kept, controllable, "occ");
  // Node 2x + f: state x, f = 1 when a controllable erased event occurred since the last
  // kept event (or the start).
  const std::size_t nodes = 2 * static_cast<std::size_t>(a.num_states());
  constexpr std::uint32_t kNone = static_cast<std::uint32_t>(-1);
  std::vector<std::uint32_t> previous(nodes, kNone);
  std::vector<EventId> via(nodes, 0);
  std::deque<std::uint32_t> queue;
  for (StateId s : a.initial_states())
    if (previous[2 * s] == kNone) {
      previous[2 * s] = 2 * s;
      queue.push_back(2 * s);
    }
  ProjectionVerdict result;
  while (!queue.empty()) {
    const std::uint32_t node = queue.front();
    queue.pop_front();
    const StateId x = node / 2;
    const bool flagged = node % 2 != 0;
    for (const Transition& t : a.transitions_from(x)) {
      if (flagged && kept[t.event] && !controllable[t.event]) {
        std::vector<EventId> witness{t.event};
        for (std::uint32_t n = node; previous[n] != n; n = previous[n]) witness.push_back(via[n]);
        std::reverse(witness.begin(), witness.end());
        // The controllable erased event nearest to sigma, after the last kept event.
        EventId culprit = t.event;
        for (auto e = witness.rbegin() + 1; e != witness.rend() && !kept[*e]; ++e)
          if (controllable[*e]) {
            culprit = *e;
            break;
          }
        result.verdict.holds = false;
        result.verdict.witness = names(a, witness);
        result.projection = projected(a, witness, kept);
        result.verdict.explanation =
            "the kept uncontrollable event " + a.alphabet()[t.event].name +
            " ends the witness, and the erased events just before it include the controllable " +
            a.alphabet()[culprit].name;
        return result;
      }
      const std::uint32_t next =
          2 * t.target + (kept[t.event] ? 0 : (flagged || controllable[t.event]) ? 1 : 0);
      if (previous[next] == kNone) {
        previous[next] = node;
        via[next] = t.event;
        queue.push_back(next);
      }
    }
  }
  return result;
}

ProjectionVerdict check_local_control_consistency(const Automaton& a,
                                                  const std::vector<std::uint8_t>& kept,
                                                  const std::vector<std::uint8_t>& controllable) {
  require_masks(a, kept, controllable, "lcc");
  require_deterministic(a, "lcc");
  ProjectionVerdict result;
  if (a.initial_state() == kNoState) return result;
  const Search from_start = forward_search(a, a.initial_states(), [](EventId) { return true; });
  // The reachable states by increasing distance from the start: the first violation found
  // has a shortest witness.
  const std::vector<StateId>& order = from_start.order;
  std::vector<std::uint32_t> rank(a.num_states(), 0);
  for (std::uint32_t at = 0; at < order.size(); ++at) rank[order[at]] = at;
  const ReverseIndex reverse = reverse_index(a);

  // Marks the states that reach a state enabling `sigma` by erased moves that `follow`
  // accepts.
  const auto reaching = [&](EventId sigma, auto&& follow) {
    std::vector<std::uint8_t> reached(a.num_states(), 0);
    std::vector<StateId> stack;
    for (StateId x = 0; x < a.num_states(); ++x)
      if (a.successor(x, sigma) != kNoState) {
        reached[x] = 1;
        stack.push_back(x);
      }
    while (!stack.empty()) {
      const StateId y = stack.back();
      stack.pop_back();
      for (std::uint64_t at = reverse.offsets[y]; at < reverse.offsets[y + 1]; ++at) {
        const StateId x = reverse.sources[at];
        if (!reached[x] && !kept[reverse.events[at]] && follow(reverse.events[at])) {
          reached[x] = 1;
          stack.push_back(x);
        }
      }
    }
    return reached;
  };

  StateId worst = kNoState;
  EventId worst_event = 0;
  for (EventId sigma = 0; sigma < a.alphabet().size(); ++sigma) {
    if (!kept[sigma] || controllable[sigma]) continue;
    const std::vector<std::uint8_t> any = reaching(sigma, [](EventId) { return true; });
    const std::vector<std::uint8_t> uncontrollable =
        reaching(sigma, [&](EventId e) { return !controllable[e]; });
    for (StateId x : order)
      if (any[x] && !uncontrollable[x]) {
        if (worst == kNoState || rank[x] < rank[worst]) {
          worst = x;
          worst_event = sigma;
        }
        break;
      }
  }
  if (worst == kNoState) return result;
  const std::vector<EventId> s = from_start.path_to(worst);
  const Search erased = forward_search(a, {worst}, [&](EventId e) { return !kept[e]; });
  const StateId enabling = *std::find_if(erased.order.begin(), erased.order.end(), [&](StateId x) {
    return a.successor(x, worst_event) != kNoState;
  });
  std::vector<EventId> continuation = erased.path_to(enabling);
  const EventId culprit = *std::find_if(continuation.begin(), continuation.end(),
                                        [&](EventId e) { return controllable[e] != 0; });
  continuation.push_back(worst_event);
  result.verdict.holds = false;
  result.verdict.witness = names(a, s);
  result.projection = projected(a, s, kept);
  result.continuation = names(a, continuation);
  result.verdict.explanation =
      "after the witness the kept uncontrollable event " + a.alphabet()[worst_event].name +
      " follows the erased string of the continuation, which has the controllable event " +
      a.alphabet()[culprit].name + ", and no string of erased uncontrollable events leads to it";
  return result;
}

}  // namespace des
