// Strongly connected components against the definition: two states share a component
// iff each reaches the other (reachability by a transitive closure on small graphs).

#include <catch2/catch.hpp>

#include <vector>

#include "des/operations/strongly_connected.h"
#include "random_automata.h"

namespace {

using des::Automaton;
using des::StateId;

std::vector<std::vector<bool>> reachability(const Automaton& a) {
  const StateId n = a.num_states();
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (StateId s = 0; s < n; ++s) {
    reach[s][s] = true;
    for (const des::Transition& t : a.transitions_from(s)) reach[s][t.target] = true;
  }
  for (StateId k = 0; k < n; ++k)
    for (StateId i = 0; i < n; ++i)
      if (reach[i][k])
        for (StateId j = 0; j < n; ++j)
          if (reach[k][j]) reach[i][j] = true;
  return reach;
}

}  // namespace

TEST_CASE("strongly connected components agree with mutual reachability") {
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    des::test::RandomAutomatonOptions options;
    options.states = static_cast<StateId>(1 + seed % 9);
    options.events = 2;
    options.density = 0.3;
    std::mt19937_64 rng(seed);
    const Automaton a = des::test::random_automaton(rng, options);
    const des::StronglyConnectedComponents scc = des::strongly_connected_components(a);
    const auto reach = reachability(a);
    REQUIRE(scc.component.size() == a.num_states());
    std::vector<bool> used(scc.count, false);
    for (StateId s = 0; s < a.num_states(); ++s) {
      REQUIRE(scc.component[s] < scc.count);
      used[scc.component[s]] = true;
      for (StateId t = 0; t < a.num_states(); ++t) {
        const bool mutual = reach[s][t] && reach[t][s];
        CHECK((scc.component[s] == scc.component[t]) == mutual);
        // Reverse topological numbering: an edge never leads to a larger component.
        if (reach[s][t]) CHECK(scc.component[t] <= scc.component[s]);
      }
    }
    for (bool u : used) CHECK(u);
  }
}
