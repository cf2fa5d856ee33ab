// Supremal controllable and nonblocking sublanguage (Wonham & Ramadge 1987), see
// des/synthesis/supcon.h: explored plant x spec, then backward sweeps to a fixpoint over a
// predecessor CSR, O(n + m) per round.

#include "des/synthesis/supcon.h"

#include "des/operations/trim.h"
#include "des/support/error.h"
#include "des/support/fault_ahead.h"
#include "des/support/interrupt.h"
#include "operations/product_explorer.h"

namespace des {

namespace {

constexpr StateId kUncontrollableEdge = StateId{1} << 31;

/// Predecessor lists with the edge's controllability in the top bit, so that both
/// sweeps of a round read 4 bytes per edge.
struct Predecessors {
  detail::ZeroedArray<std::uint32_t> offsets;  // supcon bounds the transitions to 2^32
  detail::ZeroedArray<StateId> entries;
};

// Counting sort by target. Each count becomes the end of its list and the fill moves it
// back to the start, so no cursor array is needed; filling from the last source keeps
// every list in increasing source order. Both passes hit the counts in random order, so
// the count of a transition kAhead further on is prefetched.
Predecessors predecessors(StateId n, const std::vector<std::uint64_t>& offsets,
                          const std::vector<Transition>& transitions, const Alphabet& alphabet) {
  constexpr std::size_t kAhead = 16;
  const std::size_t m = transitions.size();
  Predecessors pred{detail::ZeroedArray<std::uint32_t>(std::size_t{n} + 1),
                    detail::ZeroedArray<StateId>(m)};
  // The fill writes the entries in random order, but only after the count: meanwhile
  // another thread backs them with memory.
  detail::FaultAhead fault_ahead(1);
  fault_ahead.track(0, pred.entries.data(), m * sizeof(StateId), 0);
  fault_ahead.populate_whole(0);
  for (std::size_t i = 0; i < m; ++i) {
    if (i + kAhead < m) __builtin_prefetch(&pred.offsets[transitions[i + kAhead].target]);
    ++pred.offsets[transitions[i].target];
  }
  std::uint32_t end = 0;
  for (std::size_t s = 0; s <= n; ++s) end = pred.offsets[s] += end;
  std::vector<std::uint8_t> uncontrollable(alphabet.size());
  for (EventId e = 0; e < alphabet.size(); ++e) uncontrollable[e] = !alphabet[e].controllable();
  for (StateId s = n; s-- > 0;)
    for (auto i = offsets[s + 1]; i-- > offsets[s];) {
      if (i >= kAhead) __builtin_prefetch(&pred.offsets[transitions[i - kAhead].target]);
      const Transition& t = transitions[i];
      pred.entries[--pred.offsets[t.target]] =
          s | (uncontrollable[t.event] ? kUncontrollableEdge : 0);
    }
  return pred;
}

/// Breadth-first over predecessor lists from the states in `queue`, appending each
/// predecessor p for which reach(entry) says it is newly reached. In FIFO order a state
/// waits long enough in the queue for its list to be prefetched.
template <typename Reach>
void search_backward(const Predecessors& pred, std::vector<StateId>& queue, Reach&& reach) {
  constexpr std::size_t kAhead = 16;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    if (head + kAhead < queue.size())
      __builtin_prefetch(pred.entries.data() + pred.offsets[queue[head + kAhead]]);
    const StateId s = queue[head];
    for (auto i = pred.offsets[s]; i < pred.offsets[s + 1]; ++i) {
      const StateId entry = pred.entries[i];
      const StateId p = entry & ~kUncontrollableEdge;
      if (reach(entry, p)) {
        __builtin_prefetch(&pred.offsets[p]);
        queue.push_back(p);
      }
    }
  }
}

}  // namespace

SupconResult supcon(const std::vector<const Automaton*>& plants,
                    const std::vector<const Automaton*>& specs,
                    const SupconOptions& options) {
  std::vector<const Automaton*> components(plants);
  components.insert(components.end(), specs.begin(), specs.end());
  for (const Automaton* c : components) require_deterministic(*c, "supcon");
  Alphabet alphabet = options.alphabet ? *options.alphabet : union_alphabet(components);

  detail::ExplorerOptions explore;
  explore.max_states = options.max_states;
  require_plant_patterns(options.forbidden, plants);
  explore.forbidden = options.forbidden;
  detail::ProductExplorer explorer(components, plants.size(), std::move(alphabet), explore);
  explorer.run();

  const StateId n = explorer.num_states();
  if (n >= kUncontrollableEdge) throw ResourceLimit("supcon handles at most 2^31 states");
  if (explorer.transitions().size() >= (std::uint64_t{1} << 32))
    throw ResourceLimit("supcon handles at most 2^32 transitions");
  SupconResult result;
  result.stats.product_states = n;
  result.stats.product_transitions = explorer.transitions().size();
  result.stats.bad_states = explorer.num_bad();

  const auto& offsets = explorer.offsets();
  const auto& transitions = explorer.transitions();
  Predecessors pred = predecessors(n, offsets, transitions, explorer.alphabet());
  std::vector<std::uint8_t> alive = large_vector<std::uint8_t>(n);
  std::vector<StateId> dead;  // killed, their uncontrollable predecessors not yet
  reserve_large(dead, n);
  for (StateId s = 0; s < n; ++s) {
    alive[s] = explorer.bad()[s] ? 0 : 1;
    if (!alive[s]) dead.push_back(s);
  }
  std::vector<std::uint8_t> coreachable = large_vector<std::uint8_t>(n);
  std::vector<StateId> queue;
  reserve_large(queue, n);
  while (true) {
    throw_if_stop_requested();
    ++result.stats.rounds;
    // A state with an uncontrollable edge into a removed state cannot be kept.
    search_backward(pred, dead, [&](StateId entry, StateId p) {
      if (!(entry & kUncontrollableEdge) || !alive[p]) return false;
      alive[p] = 0;
      return true;
    });
    dead.clear();
    if (options.prefix_closed) break;
    // A state that can no longer reach a marked state is blocking.
    std::fill(coreachable.begin(), coreachable.end(), 0);
    queue.clear();
    for (StateId s = 0; s < n; ++s)
      if (alive[s] && explorer.marked()[s]) coreachable[s] = 1, queue.push_back(s);
    search_backward(pred, queue, [&](StateId, StateId p) {
      if (!alive[p] || coreachable[p]) return false;
      coreachable[p] = 1;
      return true;
    });
    for (StateId s = 0; s < n; ++s)
      if (alive[s] && !coreachable[s]) alive[s] = 0, dead.push_back(s);
    if (dead.empty()) break;
  }
  // Freed now, the predecessor lists lower the peak, and the arrays below reuse pages
  // the process just gave back, which on a virtual machine fault in several times
  // faster than memory it never had.
  pred = Predecessors{};

  // The survivors reachable from the initial state through survivors. States are
  // numbered breadth-first, so nearly every edge that first reaches a state leads to a
  // higher id: a sweep in id order finds those reading the CSR front to back, and only
  // states first reached by an edge back to a lower id need a depth-first search.
  std::vector<std::uint8_t> keep = large_vector<std::uint8_t>(n);
  for (StateId s : explorer.initial())
    if (alive[s]) keep[s] = 1;
  std::vector<StateId>& stack = queue;
  stack.clear();
  StateId swept = 0;  // states below this have been visited
  auto visit = [&](StateId s) {
    for (auto i = offsets[s]; i < offsets[s + 1]; ++i) {
      const StateId t = transitions[i].target;
      if (!alive[t] || keep[t]) continue;
      keep[t] = 1;
      if (t < swept) stack.push_back(t);
    }
  };
  for (StateId s = 0; s < n; ++s) {
    if (!keep[s]) continue;
    swept = s + 1;
    visit(s);
    while (!stack.empty()) {
      const StateId t = stack.back();
      stack.pop_back();
      visit(t);
    }
  }
  std::string name = "supcon(";
  for (std::size_t c = 0; c < components.size(); ++c)
    name += (c == 0 ? "" : c == plants.size() ? ", " : "||") + components[c]->name();
  result.supervisor = explorer.take_automaton(name + ")", &keep, options.naming);
  return result;
}

Automaton supcon(const Automaton& plant, const Automaton& spec, const SupconOptions& options) {
  return supcon(std::vector<const Automaton*>{&plant}, std::vector<const Automaton*>{&spec},
                options).supervisor;
}

}  // namespace des
