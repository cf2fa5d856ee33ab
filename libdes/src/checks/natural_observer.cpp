// The observer test of natural_observer.h. With F(x) = P(Lm(G, x)) (L(G, x) for the
// closed language), P is an observer iff F(x) = P(s)\P(Lm(G)) for every s reaching x. Then F is constant on the classes of
// the smallest equivalence that relates the ends of every silent (erased) transition and
// is closed under kept successors; conversely, when the signature "a marked state follows
// silently; these kept events follow silently and lead on to a marked state" is constant
// on every pair of states reached by strings of one projection, induction on |t| makes P
// an observer, and those pairs lie in the classes. A class's signature is constant iff
// each bottom strongly connected component of its silent moves has the class's whole
// signature. Congruence closure by union-find, small lists into large: O(m log n + n + m).

#include "des/checks/natural_observer.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

#include "des/operations/strongly_connected.h"
#include "des/operations/trim.h"
#include "des/support/error.h"
#include "des/support/hash_mix.h"
#include "des/support/id_index.h"

namespace des {

namespace {

using detail::IdIndex;

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

// What both the test and the search read off the automaton: for each state its
// signature elements (kept events that lead to a coreachable state, and `marked_element`
// when the state is marked), and the silent moves' bottom components.
class Signatures {
 public:
  Signatures(const Automaton& a, const std::vector<std::uint8_t>& kept, ObserverLanguage language)
      : a_(a), kept_(kept), marked_element_(static_cast<std::uint32_t>(a.alphabet().size())) {
    if (kept.size() != a.alphabet().size())
      throw ModelError("observer: the kept events do not match the alphabet of '" + a.name() + "'");
    require_deterministic(a, "observer");
    closed_ = language == ObserverLanguage::closed;
    coreachable_ = closed_ ? std::vector<std::uint8_t>(a.num_states(), 1) : coaccessible_states(a);
    RowBuilder rows(a.name(), a.alphabet().size(), a.num_states());
    for (StateId x = 0; x < a.num_states(); ++x)
      for (const Transition& t : a.transitions_from(x))
        if (!kept[t.event]) rows.add(x, t.event, t.target);
    const StronglyConnectedComponents scc =
        strongly_connected_components(std::move(rows).build(a.alphabet()));
    component_.assign(scc.component.begin(), scc.component.end());
    bottom_.assign(scc.count, 1);
    for (StateId x = 0; x < a.num_states(); ++x)
      for (const Transition& t : a.transitions_from(x))
        if (!kept[t.event] && component_[t.target] != component_[x]) bottom_[component_[x]] = 0;
  }

  std::uint32_t marked_element() const { return marked_element_; }
  std::uint32_t component(StateId x) const { return component_[x]; }
  bool bottom(StateId x) const { return bottom_[component_[x]] != 0; }
  std::size_t num_components() const { return bottom_.size(); }
  bool kept(EventId e) const { return kept_[e] != 0; }
  bool closed() const { return closed_; }

  template <class Visit>
  void for_each_element(StateId x, Visit&& visit) const {
    if (closed_ || a_.is_marked(x)) visit(marked_element_);
    for (const Transition& t : a_.transitions_from(x))
      if (kept_[t.event] && coreachable_[t.target]) visit(t.event);
  }

 private:
  const Automaton& a_;
  const std::vector<std::uint8_t>& kept_;
  std::uint32_t marked_element_;
  bool closed_ = false;
  std::vector<std::uint8_t> coreachable_;
  std::vector<std::uint32_t> component_;
  std::vector<std::uint8_t> bottom_;
};

// The smallest equivalence on the reachable states containing the silent moves and closed
// under kept successors. Each class lists its members' kept moves; a merge looks the
// smaller list up in an index of (class, event) -> one successor and queues the merges
// of the successors it finds.
class CongruenceClosure {
 public:
  CongruenceClosure(const Automaton& a, const std::vector<std::uint8_t>& kept,
                    const std::vector<std::uint8_t>& reachable)
      : parent_(a.num_states()), head_(a.num_states(), kNone), tail_(a.num_states(), kNone),
        length_(a.num_states(), 0) {
    for (StateId x = 0; x < a.num_states(); ++x) {
      parent_[x] = x;
      if (!reachable[x]) continue;
      for (const Transition& t : a.transitions_from(x))
        if (kept[t.event]) {
          const auto move = static_cast<std::uint32_t>(moves_.size());
          moves_.push_back({x, t.event, t.target, kNone});
          if (head_[x] == kNone) head_[x] = move;
          else moves_[tail_[x]].next = move;
          tail_[x] = move;
          ++length_[x];
          record(x, move);
        }
    }
    for (StateId x = 0; x < a.num_states(); ++x)
      if (reachable[x])
        for (const Transition& t : a.transitions_from(x))
          if (!kept[t.event]) unite(x, t.target);
  }

  StateId find(StateId x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

 private:
  static constexpr std::uint32_t kNone = static_cast<std::uint32_t>(-1);
  struct Move {
    StateId root;  // the class the move was recorded under
    EventId event;
    StateId target;
    std::uint32_t next;
  };

  std::uint64_t hash(StateId root, EventId event) const {
    return detail::mix64(pair_key(root, event) + detail::kHashSeed);
  }

  // Records `move` under `root`; returns the target already recorded there, or kNone.
  // A move recorded under a class that later joins another keeps its index entry; the
  // entry then matches only keys of the move's current root, where it is recorded too.
  std::uint32_t record(StateId root, std::uint32_t move) {
    const EventId event = moves_[move].event;
    index_.make_room(1);
    const IdIndex::Position at = index_.locate(hash(root, event), [&](IdIndex::Id id) {
      return moves_[id].root == root && moves_[id].event == event;
    });
    if (at.id != IdIndex::kAbsent) return moves_[at.id].target;
    moves_[move].root = root;
    index_.place(at, hash(root, event), move);
    return kNone;
  }

  void unite(StateId x, StateId y) {
    pending_.push_back({x, y});
    while (!pending_.empty()) {
      StateId small = find(pending_.back().first), large = find(pending_.back().second);
      pending_.pop_back();
      if (small == large) continue;
      if (length_[small] > length_[large]) std::swap(small, large);
      parent_[small] = large;
      for (std::uint32_t move = head_[small]; move != kNone; move = moves_[move].next) {
        const std::uint32_t other = record(large, move);
        if (other != kNone) pending_.push_back({moves_[move].target, other});
      }
      if (head_[small] == kNone) continue;
      if (head_[large] == kNone) head_[large] = head_[small];
      else moves_[tail_[large]].next = head_[small];
      tail_[large] = tail_[small];
      length_[large] += length_[small];
    }
  }

  std::vector<StateId> parent_;
  std::vector<std::uint32_t> head_, tail_, length_;
  std::vector<Move> moves_;
  IdIndex index_;
  std::vector<std::pair<StateId, StateId>> pending_;
};

// How many distinct signature elements each group of states has, the groups given as
// group[x] (kNoState: in none).
std::vector<std::uint32_t> distinct_elements(const Signatures& signatures,
                                             const std::vector<StateId>& group,
                                             std::size_t num_groups, std::size_t num_elements) {
  std::vector<std::uint32_t> start(num_groups + 1, 0);
  for (StateId g : group)
    if (g != kNoState) ++start[g + 1];
  for (std::size_t g = 0; g < num_groups; ++g) start[g + 1] += start[g];
  std::vector<StateId> members(start.back());
  std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
  for (StateId x = 0; x < group.size(); ++x)
    if (group[x] != kNoState) members[cursor[group[x]]++] = x;
  std::vector<std::uint32_t> count(num_groups, 0), stamp(num_elements, kNoState);
  for (std::uint32_t g = 0; g < num_groups; ++g)
    for (std::uint32_t at = start[g]; at < start[g + 1]; ++at)
      signatures.for_each_element(members[at], [&](std::uint32_t e) {
        if (stamp[e] != g) {
          stamp[e] = g;
          ++count[g];
        }
      });
  return count;
}

std::vector<std::string> names(const Automaton& a, const std::vector<EventId>& events) {
  std::vector<std::string> result;
  result.reserve(events.size());
  for (EventId e : events) result.push_back(a.alphabet()[e].name);
  return result;
}

std::string spelled(const std::vector<std::string>& word) {
  if (word.empty()) return "the empty string";
  std::string text;
  for (const std::string& name : word) text += (text.empty() ? "" : " ") + name;
  return text;
}

}  // namespace

std::vector<std::uint8_t> kept_event_mask(const Automaton& a, const std::vector<std::string>& keep,
                                          const std::string& source) {
  std::vector<std::uint8_t> kept(a.alphabet().size(), 0);
  for (const std::string& name : keep) {
    if (name.empty()) continue;
    const EventId e = a.alphabet().find(name);
    if (e == Alphabet::kNoEvent)
      throw InputError(source, "",
                       "event '" + name + "' is not in the alphabet of '" + a.name() + "'");
    kept[e] = 1;
  }
  return kept;
}

bool is_natural_observer(const Automaton& a, const std::vector<std::uint8_t>& kept,
                         ObserverLanguage language) {
  const Signatures signatures(a, kept, language);
  const std::vector<std::uint8_t> reachable = accessible_states(a);
  CongruenceClosure closure(a, kept, reachable);
  const std::size_t num_elements = a.alphabet().size() + 1;
  std::vector<StateId> by_class(a.num_states(), kNoState), by_component(a.num_states(), kNoState);
  for (StateId x = 0; x < a.num_states(); ++x)
    if (reachable[x]) {
      by_class[x] = closure.find(x);
      if (signatures.bottom(x)) by_component[x] = signatures.component(x);
    }
  const std::vector<std::uint32_t> of_class =
      distinct_elements(signatures, by_class, a.num_states(), num_elements);
  const std::vector<std::uint32_t> of_component =
      distinct_elements(signatures, by_component, signatures.num_components(), num_elements);
  // A bottom component's elements are among its class's: equal counts, equal sets.
  for (StateId x = 0; x < a.num_states(); ++x)
    if (by_component[x] != kNoState && of_component[by_component[x]] != of_class[by_class[x]])
      return false;
  return true;
}

std::optional<ObserverViolation> find_observer_violation(const Automaton& a,
                                                         const std::vector<std::uint8_t>& kept,
                                                         ObserverLanguage language,
                                                         std::size_t max_pairs) {
  const Signatures signatures(a, kept, language);
  if (a.initial_state() == kNoState) return std::nullopt;
  // The sorted elements of each bottom component.
  std::vector<std::vector<std::uint32_t>> bottom_elements(signatures.num_components());
  for (StateId x = 0; x < a.num_states(); ++x)
    if (signatures.bottom(x))
      signatures.for_each_element(x, [&](std::uint32_t e) {
        bottom_elements[signatures.component(x)].push_back(e);
      });
  for (std::vector<std::uint32_t>& elements : bottom_elements) {
    std::sort(elements.begin(), elements.end());
    elements.erase(std::unique(elements.begin(), elements.end()), elements.end());
  }
  // An element of `has`'s signature missing from that of `lacks` (in a bottom
  // component: its silent future is that component), or kNone.
  constexpr std::uint32_t kNone = static_cast<std::uint32_t>(-1);
  const auto missing = [&](StateId lacks, StateId has) {
    std::uint32_t found = kNone;
    if (!signatures.bottom(lacks)) return found;
    const std::vector<std::uint32_t>& elements = bottom_elements[signatures.component(lacks)];
    signatures.for_each_element(has, [&](std::uint32_t e) {
      if (found == kNone && !std::binary_search(elements.begin(), elements.end(), e)) found = e;
    });
    return found;
  };

  // Pairs (x, y) reached by strings s, s' with P(s) = P(s'), breadth-first; side 1 moves
  // x silently, side 2 moves y silently, side 0 moves both on one kept event.
  struct Pair {
    StateId x, y;
    std::uint32_t parent;
    EventId event;
    std::uint8_t side;
  };
  std::vector<Pair> pairs;
  IdIndex index;
  const auto visit = [&](StateId x, StateId y, std::uint32_t parent, EventId event,
                         std::uint8_t side) {
    const std::uint64_t hash = detail::mix64(pair_key(x, y) + detail::kHashSeed);
    index.make_room(1);
    const IdIndex::Position at = index.locate(
        hash, [&](IdIndex::Id id) { return pairs[id].x == x && pairs[id].y == y; });
    if (at.id != IdIndex::kAbsent) return;
    if (max_pairs > 0 && pairs.size() >= max_pairs)
      throw ResourceLimit("check observer: more than " + std::to_string(max_pairs) +
                          " pairs of states");
    index.place(at, hash, static_cast<IdIndex::Id>(pairs.size()));
    pairs.push_back({x, y, parent, event, side});
  };
  visit(a.initial_state(), a.initial_state(), kNone, 0, 0);
  for (std::uint32_t at = 0; at < pairs.size(); ++at) {
    const Pair pair = pairs[at];
    bool swapped = false;
    std::uint32_t element = missing(pair.x, pair.y);
    if (element == kNone) {
      element = missing(pair.y, pair.x);
      swapped = true;
    }
    if (element != kNone) {
      ObserverViolation violation;
      for (std::uint32_t p = at; pairs[p].parent != kNone; p = pairs[p].parent) {
        if (pairs[p].side != 2) violation.string.push_back(pairs[p].event);
        if (pairs[p].side != 1) violation.look_alike.push_back(pairs[p].event);
      }
      std::reverse(violation.string.begin(), violation.string.end());
      std::reverse(violation.look_alike.begin(), violation.look_alike.end());
      if (swapped) std::swap(violation.string, violation.look_alike);
      const StateId has = swapped ? pair.x : pair.y;
      if (element != signatures.marked_element()) {
        violation.continuation.push_back(element);
        violation.completion.push_back(element);
        if (!signatures.closed()) {
          // Onwards to a marked state by a shortest path, breadth-first.
          const StateId from = a.successor(has, element);
          std::vector<StateId> previous(a.num_states(), kNoState);
          std::vector<EventId> via(a.num_states(), 0);
          std::deque<StateId> queue{from};
          previous[from] = from;
          while (!a.is_marked(queue.front())) {
            const StateId x = queue.front();
            queue.pop_front();
            for (const Transition& t : a.transitions_from(x))
              if (previous[t.target] == kNoState) {
                previous[t.target] = x;
                via[t.target] = t.event;
                queue.push_back(t.target);
              }
          }
          std::vector<EventId> path;
          for (StateId x = queue.front(); x != from; x = previous[x]) path.push_back(via[x]);
          std::reverse(path.begin(), path.end());
          for (EventId e : path) {
            violation.completion.push_back(e);
            if (signatures.kept(e)) violation.continuation.push_back(e);
          }
        }
      }
      return violation;
    }
    for (const Transition& t : a.transitions_from(pair.x))
      if (!signatures.kept(t.event)) visit(t.target, pair.y, at, t.event, 1);
    for (const Transition& t : a.transitions_from(pair.y))
      if (!signatures.kept(t.event)) visit(pair.x, t.target, at, t.event, 2);
    const TransitionRange ys = a.transitions_from(pair.y);
    const Transition* y_move = ys.begin();
    for (const Transition& t : a.transitions_from(pair.x)) {
      if (!signatures.kept(t.event)) continue;
      while (y_move != ys.end() && y_move->event < t.event) ++y_move;
      if (y_move != ys.end() && y_move->event == t.event) visit(t.target, y_move->target, at, t.event, 0);
    }
  }
  return std::nullopt;
}

ProjectionVerdict check_natural_observer(const Automaton& a, const std::vector<std::uint8_t>& kept,
                                         ObserverLanguage language, std::size_t max_pairs) {
  ProjectionVerdict result;
  if (is_natural_observer(a, kept, language)) return result;
  const std::optional<ObserverViolation> violation =
      find_observer_violation(a, kept, language, max_pairs);
  if (!violation)
    throw std::logic_error("observer: the test failed and the search found no counterexample");
  std::vector<EventId> projection;
  for (EventId e : violation->string)
    if (kept[e]) projection.push_back(e);
  result.verdict.holds = false;
  result.verdict.witness = names(a, violation->string);
  result.verdict.look_alike = names(a, violation->look_alike);
  result.projection = names(a, projection);
  result.continuation = names(a, violation->continuation);
  const bool closed = language == ObserverLanguage::closed;
  result.verdict.explanation =
      "the witness and its look-alike both project to " + spelled(result.projection) +
      "; the look-alike goes on to " + (closed ? "the projection " : "a marked state with the projection ") +
      spelled(result.continuation) + ", but no continuation of the witness projects to it" +
      (closed ? "" : " and ends in a marked state");
  return result;
}

}  // namespace des
