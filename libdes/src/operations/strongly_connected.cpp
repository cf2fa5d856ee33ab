// Strongly connected components through Boost.Graph. The automaton's CSR arrays are
// already sorted by source, so the Boost CSR graph is built without a sort; events are
// dropped because connectivity ignores them. O(n + m) time and memory.

#include "des/operations/strongly_connected.h"

#include <utility>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/strong_components.hpp>

namespace des {

StronglyConnectedComponents strongly_connected_components(const Automaton& automaton) {
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property,
                                                   boost::no_property, boost::no_property,
                                                   StateId, std::size_t>;
  std::vector<std::pair<StateId, StateId>> edges;
  edges.reserve(automaton.num_transitions());
  for (StateId s = 0; s < automaton.num_states(); ++s)
    for (const Transition& t : automaton.transitions_from(s)) edges.emplace_back(s, t.target);
  const Graph graph(boost::edges_are_sorted, edges.begin(), edges.end(),
                    static_cast<std::size_t>(automaton.num_states()));

  StronglyConnectedComponents result;
  result.component.resize(automaton.num_states());
  result.count = boost::strong_components(
      graph, boost::make_iterator_property_map(result.component.begin(),
                                               boost::get(boost::vertex_index, graph)));
  return result;
}

}  // namespace des
