// Observability check (Lin & Wonham 1988; Cassandras & Lafortune 2008, 3.7.1), see
// des/checks/observability.h. Both runs stay in the closed loop; a pair is bad when the first
// enables a controllable event that the plant allows after the second but the supervisor
// there disables: no supervisor that sees only P could enable the event after one and not
// after the other. It is bad for the marking condition when the first run is marked in
// K and the second is marked by the plant but not by the supervisor: a supervisor that
// sees only P cannot mark one and not the other.

#include "des/checks/observability.h"

#include "checks/closed_loop.h"

namespace des {

Verdict is_observable(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                      const ObservationOptions& options) {
  const detail::ClosedLoop loop(plants, supervisor, options.alphabet, "the observability check");
  Verdict verdict;
  if (!loop.started()) return verdict;
  detail::RunPairSearch search(options.max_states);
  search.start(loop);
  StateId id = 0;
  detail::RunPair p{};
  while (search.next(id, p)) {
    if (!options.closed_only && loop.plant_marked(p[0]) && loop.supervisor_marked(p[1]) &&
        loop.plant_marked(p[2]) && !loop.supervisor_marked(p[3])) {
      const auto [s, s_prime] = search.runs_to(id);
      verdict.holds = false;
      verdict.witness = detail::event_names(loop, s_prime);
      verdict.look_alike = detail::event_names(loop, s);
      verdict.explanation =
          "marking condition: the look-alike string is marked in the supervised language and "
          "the witness, which an observer cannot tell apart from it, is marked by the plant "
          "but not by the supervisor";
      return verdict;
    }
    for (EventId e = 0; e < loop.num_events(); ++e) {
      const detail::RunPair next = detail::step_runs(loop, p, e);
      const StateId k1 = next[1], g2 = next[2], k2 = next[3];
      if (loop.controllable(e) && k1 != kNoState && g2 != kNoState && k2 == kNoState) {
        auto [s, s_prime] = search.runs_to(id);
        s.push_back(e);
        s_prime.push_back(e);
        verdict.holds = false;
        verdict.witness = detail::event_names(loop, s_prime);
        verdict.look_alike = detail::event_names(loop, s);
        verdict.explanation = "the supervisor enables the controllable event '" + loop.name(e) +
                              "' after the look-alike string but disables it after the witness, "
                              "which the plant can execute and an observer cannot tell apart";
        return verdict;
      }
      search.extend(p, next, id, e, loop.observable(e), k1 != kNoState, k2 != kNoState);
    }
  }
  return verdict;
}

}  // namespace des
