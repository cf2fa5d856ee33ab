// Normality check (Lin & Wonham 1988), see des/checks/normality.h. K fails to be normal exactly
// when some s in L(G) \ K looks like some t in K. Since K is prefix-closed, the first
// event of s that leaves K gives such a pair already, so the first run follows the plant
// only until it leaves K, and the search stops there.

#include "des/checks/normality.h"

#include "checks/closed_loop.h"

namespace des {

Verdict is_normal(const std::vector<const Automaton*>& plants, const Automaton& supervisor,
                  const ObservationOptions& options) {
  const detail::ClosedLoop loop(plants, supervisor, options.alphabet, "the normality check");
  Verdict verdict;
  if (!loop.started()) return verdict;  // K is empty (normal) or L(G) is (so is K)
  detail::RunPairSearch search(options.max_states);
  search.start(loop);
  StateId id = 0;
  detail::RunPair p{};
  while (search.next(id, p)) {
    if (p[1] == kNoState) {
      const auto [s, t] = search.runs_to(id);
      verdict.holds = false;
      verdict.witness = detail::event_names(loop, s);
      verdict.look_alike = detail::event_names(loop, t);
      verdict.explanation = "the plant can execute the witness, which leaves the supervised language, "
                            "but an observer cannot tell it from the look-alike string, which stays in it";
      return verdict;
    }
    // The first run follows the plant alone, the second stays supervised.
    for (EventId e = 0; e < loop.num_events(); ++e) {
      const detail::RunPair next = detail::step_runs(loop, p, e);
      search.extend(p, next, id, e, loop.observable(e), next[0] != kNoState, next[3] != kNoState);
    }
  }
  return verdict;
}

}  // namespace des
