// Coarsest bisimulation by Paige & Tarjan, "Three partition refinement algorithms" (SIAM
// J. Comput. 16(6), 1987), labelled: blocks split against the smaller half of a compound
// splitter, with counts per (state, event, compound); O(m log n) time, O(n + m) memory.
// Distinguishing formulas after Cleaveland, "On automatically explaining bisimulation
// inequivalence" (CAV 1990): the split that first separated two states gives the event,
// and the successors to tell apart recurse on strictly earlier splits.
#include "des/checks/bisimulation.h"

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "des/checks/language.h"
#include "des/support/error.h"
#include "operations/refinable_partition.h"

namespace des {

namespace {

using detail::RefinablePartition;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Paige and Tarjan's partition X: compounds are disjoint unions of blocks, each a doubly
/// linked list of its blocks. Compounds of two or more blocks wait in a work list.
class Compounds {
 public:
  std::uint32_t add() {
    head_.push_back(kNone);
    count_.push_back(0);
    queued_.push_back(0);
    return static_cast<std::uint32_t>(head_.size() - 1);
  }

  void insert(std::uint32_t block, std::uint32_t compound) {
    if (block >= of_.size()) {
      of_.resize(static_cast<std::size_t>(block) + 1);
      next_.resize(of_.size());
      prev_.resize(of_.size());
    }
    of_[block] = compound;
    prev_[block] = kNone;
    next_[block] = head_[compound];
    if (head_[compound] != kNone) prev_[head_[compound]] = block;
    head_[compound] = block;
    if (++count_[compound] == 2 && !queued_[compound]) {
      queued_[compound] = 1;
      work_.push_back(compound);
    }
  }

  void remove(std::uint32_t block) {
    const std::uint32_t compound = of_[block];
    if (prev_[block] != kNone)
      next_[prev_[block]] = next_[block];
    else
      head_[compound] = next_[block];
    if (next_[block] != kNone) prev_[next_[block]] = prev_[block];
    --count_[compound];
  }

  std::uint32_t compound_of(std::uint32_t block) const { return of_[block]; }
  std::uint32_t first(std::uint32_t compound) const { return head_[compound]; }
  std::uint32_t next(std::uint32_t block) const { return next_[block]; }

  /// A compound of two or more blocks, or kNone once every compound is a single block.
  std::uint32_t unstable() {
    while (!work_.empty()) {
      const std::uint32_t compound = work_.back();
      if (count_[compound] >= 2) return compound;
      work_.pop_back();
      queued_[compound] = 0;
    }
    return kNone;
  }

 private:
  std::vector<std::uint32_t> of_, next_, prev_;      // per block
  std::vector<std::uint32_t> head_, count_;          // per compound
  std::vector<std::uint8_t> queued_;
  std::vector<std::uint32_t> work_;
};

/// The coarsest stable partition and how it came about. Block ids grow with time: a block
/// with a parent was split off it by `event`, taking the states with an event-successor in
/// the splitter when has_successor is set (otherwise the parent kept those). The blocks
/// without a parent are the marked and the unmarked states.
struct Refinement {
  RefinablePartition blocks;
  std::vector<std::uint32_t> parent;
  std::vector<EventId> event;
  std::vector<std::uint8_t> has_successor;
};

Refinement refine(const Automaton& u) {
  if (u.num_transitions() >= kNone)
    throw ResourceLimit("bisimulation: '" + u.name() + "' has more than 2^32 - 2 transitions");
  const StateId n = u.num_states();
  const auto m = static_cast<std::uint32_t>(u.num_transitions());
  const auto num_events = static_cast<std::uint32_t>(u.alphabet().size());
  const std::vector<Transition>& arcs = u.transitions();

  std::vector<std::uint32_t> tail(m), key(n);
  for (StateId s = 0; s < n; ++s) {
    for (auto t = u.offsets()[s]; t < u.offsets()[s + 1]; ++t) tail[t] = s;
    key[s] = u.is_marked(s) ? 1 : 0;
  }
  std::vector<std::uint32_t> in_offsets(static_cast<std::size_t>(n) + 1, 0), incoming(m);
  for (const Transition& t : arcs) ++in_offsets[t.target + 1];
  for (StateId s = 0; s < n; ++s) in_offsets[s + 1] += in_offsets[s];
  {
    std::vector<std::uint32_t> cursor(in_offsets.begin(), in_offsets.end() - 1);
    for (std::uint32_t t = 0; t < m; ++t) incoming[cursor[arcs[t].target]++] = t;
  }

  Refinement r{RefinablePartition(key, 2), {}, {}, {}};
  Compounds compounds;
  const std::uint32_t universe = compounds.add();
  for (std::uint32_t b = 0; b < r.blocks.num_sets(); ++b) {
    r.parent.push_back(kNone);
    r.event.push_back(0);
    r.has_successor.push_back(0);
    compounds.insert(b, universe);
  }
  EventId splitting = 0;
  auto on_split = [&](std::uint32_t set, std::uint32_t fresh, bool fresh_is_marked) {
    r.parent.push_back(set);
    r.event.push_back(splitting);
    r.has_successor.push_back(fresh_is_marked ? 1 : 0);
    compounds.insert(fresh, compounds.compound_of(set));
  };

  // Paige-Tarjan start from a partition stable against the universe: for each event,
  // the states that have it apart from those that do not.
  {
    std::vector<std::uint32_t> start(static_cast<std::size_t>(num_events) + 1, 0), by_event(m);
    for (const Transition& t : arcs) ++start[t.event + 1];
    for (EventId e = 0; e < num_events; ++e) start[e + 1] += start[e];
    std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
    for (std::uint32_t t = 0; t < m; ++t) by_event[cursor[arcs[t].event]++] = t;
    for (EventId e = 0; e < num_events; ++e) {
      for (std::uint32_t at = start[e]; at < start[e + 1]; ++at) r.blocks.mark(tail[by_event[at]]);
      splitting = e;
      r.blocks.split(on_split);
    }
  }

  // count[record[t]]: transitions of t's event from t's tail into the compound of t's head.
  std::vector<std::uint32_t> record(m), count, image, spare;
  for (StateId s = 0; s < n; ++s)
    for (auto t = u.offsets()[s]; t < u.offsets()[s + 1]; ++t) {
      if (t == u.offsets()[s] || arcs[t - 1].event != arcs[t].event) {
        count.push_back(0);
        image.push_back(kNone);
      }
      record[t] = static_cast<std::uint32_t>(count.size() - 1);
      ++count.back();
    }
  auto new_record = [&] {
    if (spare.empty()) {
      count.push_back(0);
      image.push_back(kNone);
      return static_cast<std::uint32_t>(count.size() - 1);
    }
    const std::uint32_t id = spare.back();
    spare.pop_back();
    count[id] = 0;
    return id;
  };

  std::vector<std::uint32_t> entering, grouped, group_end(num_events, 0), events_seen;
  std::vector<std::pair<std::uint32_t, StateId>> changed;  // (old record, its tail)
  auto size_of = [&](std::uint32_t b) { return r.blocks.past(b) - r.blocks.first(b); };
  for (std::uint32_t compound; (compound = compounds.unstable()) != kNone;) {
    std::uint32_t splitter = compounds.first(compound);
    const std::uint32_t other = compounds.next(splitter);
    if (size_of(other) < size_of(splitter)) splitter = other;
    compounds.remove(splitter);
    compounds.insert(splitter, compounds.add());

    entering.clear();
    for (std::uint32_t at = r.blocks.first(splitter); at < r.blocks.past(splitter); ++at) {
      const StateId s = r.blocks.element(at);
      entering.insert(entering.end(), incoming.begin() + in_offsets[s],
                      incoming.begin() + in_offsets[s + 1]);
    }
    // Counting sort by event over the events that occur, to split one event at a time.
    events_seen.clear();
    for (std::uint32_t t : entering)
      if (group_end[arcs[t].event]++ == 0) events_seen.push_back(arcs[t].event);
    std::uint32_t position = 0;
    for (EventId e : events_seen) {
      const std::uint32_t size = group_end[e];
      group_end[e] = position;
      position += size;
    }
    grouped.resize(entering.size());
    for (std::uint32_t t : entering) grouped[group_end[arcs[t].event]++] = t;

    std::uint32_t begin = 0;
    for (EventId e : events_seen) {
      const std::uint32_t end = group_end[e];
      group_end[e] = 0;
      splitting = e;
      // States with an e-successor in the splitter against those with none there.
      for (std::uint32_t at = begin; at < end; ++at) r.blocks.mark(tail[grouped[at]]);
      r.blocks.split(on_split);
      for (std::uint32_t at = begin; at < end; ++at) {
        const std::uint32_t t = grouped[at], old = record[t];
        if (image[old] == kNone) {
          const std::uint32_t fresh = new_record();
          image[old] = fresh;
          changed.push_back({old, tail[t]});
        }
        ++count[image[old]];
        --count[old];
        record[t] = image[old];
      }
      // Among those, states with an e-successor in the rest of the compound as well.
      for (const auto& [old, s] : changed)
        if (count[old] > 0) r.blocks.mark(s);
      r.blocks.split(on_split);
      for (const auto& [old, s] : changed) {
        image[old] = kNone;
        if (count[old] == 0) spare.push_back(old);
      }
      changed.clear();
      begin = end;
    }
  }
  return r;
}

/// a's states then b's, over the events of both matched by name (a's event ids kept).
Automaton disjoint_union(const Automaton& a, const Automaton& b) {
  const std::uint64_t n = std::uint64_t{a.num_states()} + b.num_states();
  if (n >= kNoState)
    throw ResourceLimit("bisimulation: '" + a.name() + "' and '" + b.name() +
                        "' have more than 2^32 - 2 states together");
  Alphabet joint;
  for (const Event& e : a.alphabet()) joint.add(e.name);
  std::vector<EventId> from_b;
  for (const Event& e : b.alphabet()) from_b.push_back(joint.add(e.name));
  const StateId shift = a.num_states();

  std::vector<std::uint64_t> offsets = a.offsets();
  std::vector<Transition> transitions = a.transitions();
  transitions.reserve(a.num_transitions() + b.num_transitions());
  for (StateId s = 0; s < b.num_states(); ++s) {
    const auto row = static_cast<std::ptrdiff_t>(transitions.size());
    for (const Transition& t : b.transitions_from(s))
      transitions.push_back({from_b[t.event], t.target + shift});
    std::sort(transitions.begin() + row, transitions.end(),
              [](const Transition& x, const Transition& y) {
                return x.event != y.event ? x.event < y.event : x.target < y.target;
              });
    offsets.push_back(transitions.size());
  }
  std::vector<StateId> initial = a.initial_states();
  for (StateId s : b.initial_states()) initial.push_back(s + shift);
  std::vector<std::uint8_t> marked = a.marked();
  marked.insert(marked.end(), b.marked().begin(), b.marked().end());
  return Automaton(a.name() + " + " + b.name(), std::move(joint), static_cast<StateId>(n),
                   std::move(offsets), std::move(transitions), std::move(initial),
                   std::move(marked));
}

/// Distinguishing formulas of pairs of states, interned as a DAG so that a subformula
/// shared by several pairs is built once. Finding the split that separated two states is
/// a lowest-common-ancestor query in the tree of blocks, answered in O(log n) with Myers'
/// skew-binary jump pointers ("An applicative random-access stack", IPL 17, 1983).
class Explainer {
 public:
  Explainer(const Automaton& u, const Refinement& r, std::size_t budget)
      : u_(u), r_(r), budget_(budget), cap_(static_cast<std::uint64_t>(budget) + 1) {
    const std::uint32_t count = r.blocks.num_sets();
    depth_.resize(count);
    jump_.resize(count);
    for (std::uint32_t b = 0; b < count; ++b) {
      const std::uint32_t p = r.parent[b];  // parents have smaller ids
      if (p == kNone) {
        depth_[b] = 0;
        jump_[b] = b;
        continue;
      }
      depth_[b] = depth_[p] + 1;
      const std::uint32_t j = jump_[p];
      jump_[b] = depth_[p] - depth_[j] == depth_[j] - depth_[jump_[j]] ? jump_[j] : p;
    }
  }

  /// A formula that holds in x and in none of `others` (none bisimilar to x), or kNone
  /// when the search exceeds the budget.
  std::uint32_t distinguish(StateId x, const std::vector<StateId>& others) {
    std::vector<std::uint32_t> parts;
    for (StateId y : others) {
      if (!resolve(key(x, y))) return kNone;
      parts.push_back(memo_.at(key(x, y)));
    }
    return conjunction(std::move(parts));
  }

  /// The number of operators and atoms of `node` as a tree, at most budget + 1.
  std::uint64_t size(std::uint32_t node) const { return nodes_[node].size; }

  HmlFormula formula(std::uint32_t node) const {
    const Node& n = nodes_[node];
    HmlFormula f;
    f.kind = n.kind;
    if (n.kind == HmlFormula::Kind::diamond) f.event = u_.alphabet()[n.event].name;
    for (std::uint32_t operand : n.operands) f.operands.push_back(formula(operand));
    return f;
  }

 private:
  struct Node {
    HmlFormula::Kind kind;
    EventId event;
    std::vector<std::uint32_t> operands;
    std::uint64_t size;
  };
  /// The split that first put x and y apart: `block` is the part it created (0 when
  /// they differ in marking) and `has` the one of them with a successor in the splitter
  /// (the marked one for marking).
  struct Separation {
    std::uint32_t block;
    StateId has;
  };
  struct Plan {
    enum class Kind { marking, negation, diamond } kind;
    EventId event;
  };

  std::uint64_t key(StateId x, StateId y) const {
    return std::uint64_t{x} * u_.num_states() + y;
  }

  std::uint32_t ancestor(std::uint32_t b, std::uint32_t depth) const {
    while (depth_[b] > depth) b = depth_[jump_[b]] >= depth ? jump_[b] : r_.parent[b];
    return b;
  }

  /// The lowest common ancestor of two blocks, or kNone when their roots differ.
  std::uint32_t common_ancestor(std::uint32_t x, std::uint32_t y) const {
    if (depth_[x] > depth_[y]) x = ancestor(x, depth_[y]);
    if (depth_[y] > depth_[x]) y = ancestor(y, depth_[x]);
    while (x != y) {
      if (depth_[x] == 0) return kNone;
      if (jump_[x] != jump_[y]) {
        x = jump_[x];
        y = jump_[y];
      } else {
        x = r_.parent[x];
        y = r_.parent[y];
      }
    }
    return x;
  }

  /// Only for states in different final blocks.
  Separation separation(StateId x, StateId y) const {
    const std::uint32_t bx = r_.blocks.set_of(x), by = r_.blocks.set_of(y);
    const std::uint32_t top = common_ancestor(bx, by);
    if (top == kNone) return {0, u_.is_marked(x) ? x : y};
    const std::uint32_t cx = bx == top ? kNone : ancestor(bx, depth_[top] + 1);
    const std::uint32_t cy = by == top ? kNone : ancestor(by, depth_[top] + 1);
    const std::uint32_t block = std::min(cx, cy);
    const bool x_moved = block == cx;
    return {block, x_moved == (r_.has_successor[block] != 0) ? x : y};
  }

  TransitionRange successors(StateId s, EventId e) const {
    const TransitionRange row = u_.transitions_from(s);
    const Transition* first = std::lower_bound(
        row.first, row.last, e, [](const Transition& t, EventId v) { return t.event < v; });
    const Transition* last = first;
    while (last != row.last && last->event == e) ++last;
    return {first, last};
  }

  /// How to tell x from y; the pairs whose formulas that needs go to `needs`. For the
  /// diamond, x's successor c is one whose pairs with all of y's successors separated
  /// before x and y did, so the recursion ends; the split itself guarantees one.
  Plan plan(StateId x, StateId y, std::vector<std::uint64_t>& needs) const {
    const Separation apart = separation(x, y);
    if (apart.block == 0) return {Plan::Kind::marking, 0};
    if (apart.has == y) {
      needs.push_back(key(y, x));
      return {Plan::Kind::negation, 0};
    }
    const EventId e = r_.event[apart.block];
    const TransitionRange from_y = successors(y, e);
    for (const Transition& c : successors(x, e)) {
      const bool earlier = std::all_of(from_y.begin(), from_y.end(), [&](const Transition& t) {
        return r_.blocks.set_of(c.target) != r_.blocks.set_of(t.target) &&
               separation(c.target, t.target).block < apart.block;
      });
      if (!earlier) continue;
      for (const Transition& t : from_y) needs.push_back(key(c.target, t.target));
      return {Plan::Kind::diamond, e};
    }
    throw std::logic_error("bisimulation: a split without a separating successor");
  }

  /// Builds the formulas of `root` and of every pair it needs, depth first without
  /// recursion (formulas can be as deep as the number of splits). False beyond the budget.
  bool resolve(std::uint64_t root) {
    std::vector<std::uint64_t> stack{root}, needs;
    while (!stack.empty()) {
      const std::uint64_t pair = stack.back();
      if (memo_.count(pair) != 0) {
        stack.pop_back();
        continue;
      }
      const auto x = static_cast<StateId>(pair / u_.num_states());
      const auto y = static_cast<StateId>(pair % u_.num_states());
      needs.clear();
      const Plan how = plan(x, y, needs);
      bool ready = true;
      for (std::uint64_t need : needs)
        if (memo_.count(need) == 0) {
          stack.push_back(need);
          ready = false;
        }
      if (!ready) continue;
      std::uint32_t node = kNone;
      switch (how.kind) {
        case Plan::Kind::marking:
          node = intern(HmlFormula::Kind::marked, 0, {});
          if (!u_.is_marked(x)) node = intern(HmlFormula::Kind::negation, 0, {node});
          break;
        case Plan::Kind::negation:
          node = intern(HmlFormula::Kind::negation, 0, {memo_.at(needs.front())});
          break;
        case Plan::Kind::diamond: {
          std::vector<std::uint32_t> parts;
          for (std::uint64_t need : needs) parts.push_back(memo_.at(need));
          node = intern(HmlFormula::Kind::diamond, how.event, {conjunction(std::move(parts))});
          break;
        }
      }
      memo_.emplace(pair, node);
      stack.pop_back();
      if (memo_.size() > budget_) return false;
    }
    return true;
  }

  std::uint32_t conjunction(std::vector<std::uint32_t> parts) {
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    if (parts.empty()) return intern(HmlFormula::Kind::truth, 0, {});
    if (parts.size() == 1) return parts.front();
    return intern(HmlFormula::Kind::conjunction, 0, std::move(parts));
  }

  std::uint32_t intern(HmlFormula::Kind kind, EventId event, std::vector<std::uint32_t> operands) {
    auto [it, fresh] = index_.try_emplace(std::make_tuple(kind, event, operands),
                                          static_cast<std::uint32_t>(nodes_.size()));
    if (fresh) {
      std::uint64_t size = 1;
      for (std::uint32_t operand : operands) size = std::min(cap_, size + nodes_[operand].size);
      nodes_.push_back({kind, event, std::move(operands), size});
    }
    return it->second;
  }

  const Automaton& u_;
  const Refinement& r_;
  std::size_t budget_;
  std::uint64_t cap_;
  std::vector<std::uint32_t> depth_, jump_;
  std::vector<Node> nodes_;
  std::map<std::tuple<HmlFormula::Kind, EventId, std::vector<std::uint32_t>>, std::uint32_t> index_;
  std::unordered_map<std::uint64_t, std::uint32_t> memo_;
};

std::string display(const Automaton& x, const char* fallback) {
  return x.name().empty() ? std::string(fallback) : "'" + x.name() + "'";
}

bool plain_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '.';
  });
}

void append_event(std::string& out, const std::string& name) {
  if (plain_name(name)) {
    out += name;
    return;
  }
  out += '"';
  for (char c : name) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

/// Prints f, or !f when `negated`, pushing negations into boxes where that reads better.
void print(const HmlFormula& f, bool negated, bool top, std::string& out) {
  using Kind = HmlFormula::Kind;
  switch (f.kind) {
    case Kind::truth:
      out += negated ? "false" : "true";
      return;
    case Kind::marked:
      out += negated ? "!marked" : "marked";
      return;
    case Kind::negation:
      print(f.operands.front(), !negated, top, out);
      return;
    case Kind::conjunction: {
      if (negated) out += '!';
      const bool parentheses = negated || !top;
      if (parentheses) out += '(';
      for (std::size_t i = 0; i < f.operands.size(); ++i) {
        if (i != 0) out += " & ";
        print(f.operands[i], false, false, out);
      }
      if (parentheses) out += ')';
      return;
    }
    case Kind::diamond: {
      // "cannot do e" reads better as !<e>true than as [e]false.
      const bool box = negated && f.operands.front().kind != Kind::truth;
      if (negated && !box) out += '!';
      out += box ? '[' : '<';
      append_event(out, f.event);
      out += box ? ']' : '>';
      print(f.operands.front(), box, false, out);
      return;
    }
  }
}

}  // namespace

std::string to_string(const HmlFormula& formula) {
  std::string out;
  print(formula, false, true, out);
  return out;
}

BisimulationClasses bisimulation_classes(const Automaton& a) {
  const Refinement r = refine(a);
  BisimulationClasses classes;
  std::vector<std::uint32_t> number(r.blocks.num_sets(), kNone);
  classes.class_of.resize(a.num_states());
  for (StateId s = 0; s < a.num_states(); ++s) {
    std::uint32_t& n = number[r.blocks.set_of(s)];
    if (n == kNone) n = classes.count++;
    classes.class_of[s] = n;
  }
  return classes;
}

Automaton bisimulation_quotient(const Automaton& a) {
  const BisimulationClasses classes = bisimulation_classes(a);
  // Members of a class have the same transitions between classes: its first one speaks for all.
  std::vector<StateId> representative(classes.count, kNoState);
  for (StateId s = a.num_states(); s-- > 0;) representative[classes.class_of[s]] = s;
  std::vector<std::uint64_t> offsets{0};
  std::vector<Transition> transitions;
  std::vector<std::uint8_t> marked(classes.count);
  offsets.reserve(static_cast<std::size_t>(classes.count) + 1);
  for (std::uint32_t c = 0; c < classes.count; ++c) {
    const auto row = static_cast<std::ptrdiff_t>(transitions.size());
    for (const Transition& t : a.transitions_from(representative[c]))
      transitions.push_back({t.event, classes.class_of[t.target]});
    std::sort(transitions.begin() + row, transitions.end(),
              [](const Transition& x, const Transition& y) {
                return x.event != y.event ? x.event < y.event : x.target < y.target;
              });
    transitions.erase(std::unique(transitions.begin() + row, transitions.end()), transitions.end());
    offsets.push_back(transitions.size());
    marked[c] = a.marked()[representative[c]];
  }
  std::vector<StateId> initial;
  for (StateId s : a.initial_states()) initial.push_back(classes.class_of[s]);
  std::sort(initial.begin(), initial.end());
  initial.erase(std::unique(initial.begin(), initial.end()), initial.end());
  return Automaton(a.name(), a.alphabet(), classes.count, std::move(offsets),
                   std::move(transitions), std::move(initial), std::move(marked));
}

BisimulationVerdict bisimilar(const Automaton& a, const Automaton& b,
                              const BisimulationOptions& options) {
  const Automaton u = disjoint_union(a, b);
  const Refinement r = refine(u);
  BisimulationVerdict verdict;
  verdict.blocks = r.blocks.num_sets();

  std::vector<StateId> initial_a = a.initial_states(), initial_b;
  for (StateId s : b.initial_states()) initial_b.push_back(s + a.num_states());
  // An initial state of `from` whose block holds no initial state of `to`, or kNoState.
  auto unmatched = [&](const std::vector<StateId>& from, const std::vector<StateId>& to) {
    std::vector<std::uint8_t> reached(r.blocks.num_sets(), 0);
    for (StateId s : to) reached[r.blocks.set_of(s)] = 1;
    for (StateId s : from)
      if (!reached[r.blocks.set_of(s)]) return s;
    return kNoState;
  };
  StateId lone = unmatched(initial_a, initial_b);
  if (lone == kNoState) {
    lone = unmatched(initial_b, initial_a);
    if (lone == kNoState) return verdict;
    verdict.holds_in_a = false;
  }
  verdict.bisimilar = false;

  const bool in_a = verdict.holds_in_a;
  const Automaton& has = in_a ? a : b;
  const Automaton& lacks = in_a ? b : a;
  const std::string has_name = display(has, in_a ? "the first automaton" : "the second automaton");
  const std::string lacks_name =
      display(lacks, in_a ? "the second automaton" : "the first automaton");
  const StateId local = in_a ? lone : lone - a.num_states();
  const std::string where =
      "initial state " + has.state_label(local) + " of " + has_name +
      (lacks.initial_states().empty() ? ", and " + lacks_name + " has no initial state"
                                      : " but in no initial state of " + lacks_name);

  Explainer explainer(u, r, options.max_formula_size);
  const std::uint32_t node = explainer.distinguish(lone, in_a ? initial_b : initial_a);
  if (node != kNone && explainer.size(node) <= options.max_formula_size) {
    verdict.formula = explainer.formula(node);
    verdict.explanation = "the formula holds in " + where;
  } else {
    verdict.explanation = "no distinguishing formula within " +
                          std::to_string(options.max_formula_size) +
                          " operators and state pairs was found; one would hold in " + where;
  }
  if (a.is_deterministic() && b.is_deterministic()) {
    Verdict words = languages_equal(a, b);
    verdict.witness = std::move(words.witness);
    verdict.explanation += "; " + words.explanation;
  }
  return verdict;
}

}  // namespace des
