#pragma once
// Breadth-first exploration of the reachable part of a synchronous product of plant and
// specification components, shared by the product, supcon and the checks; states are
// numbered in discovery order, so the forward CSR is appended as states are expanded.
// O(m * p * log d + n * k * E / 64) time for n states, m transitions with p participants,
// out-degree d, k components and E events.
// For a small alphabet a tuple's enabled and blocked events are the AND of one
// precomputed event bitset per component state (sum over components of n_c * E / 8
// bytes); for a large one each event is driven by the participant in whose states it is
// rarest, which walks its rows and checks the other participants by binary search, in
// O(m * p * log d) with no term in E. Tuples are bit-packed and
// interned in an open-addressing table whose slots carry a 32-bit tag (the tuple itself
// when it fits), until there is a state for every 8 tuples of the tuple space (the
// product of the components' sizes), or for every 128 in a space of at most 2^25
// tuples: then a direct index by the tuple's mixed-radix number takes over, 4 bytes
// per tuple and no probing. Main memory is far, so the slots of successors are
// prefetched several states ahead of their lookup, and the pages of the growing arrays
// are faulted in ahead of their filling by a second thread.
// The table is not des::detail::IdIndex: for these keys it was measured faster end to
// end (docs/benchmarks.md, one id index).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <unordered_map>
#include <vector>

#include "des/core/automaton.h"
#include "des/operations/synchronous_product.h"
#include "des/support/fault_ahead.h"
#include "des/support/hash_mix.h"
#include "des/support/large_array.h"

namespace des::detail {

/// A zero-filled array from calloc: fresh memory comes zeroed from the kernel, so even a
/// large table costs no pass over it before use. T must be an integer type.
template <typename T>
class ZeroedArray {
 public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t size)
      : data_(static_cast<T*>(std::calloc(size, sizeof(T)))), size_(size) {
    if (!data_ && size != 0) throw std::bad_alloc();
    advise_large_array(data_.get(), size * sizeof(T));
  }
  T& operator[](std::size_t i) { return data_.get()[i]; }
  const T& operator[](std::size_t i) const { return data_.get()[i]; }
  const T* data() const { return data_.get(); }
  std::size_t size() const { return size_; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T[], Free> data_;
  std::size_t size_ = 0;
};

/// How a tuple's enabled events are found: the AND of per-state event bitsets (fast for
/// small alphabets, but n_c * E / 8 bytes per component), or by walking the component
/// rows (memory and time independent of E). `automatic` takes bitsets for at most
/// kBitsetEvents events.
enum class EventSets { automatic, bitsets, sparse };
constexpr std::size_t kBitsetEvents = 256;

struct ExplorerOptions {
  std::size_t max_states = 0;
  EventSets event_sets = EventSets::automatic;
  bool record_parents = false;     // BFS tree, for shortest witness strings
  bool stop_at_first_bad = false;  // a controllability check needs one witness only
  std::vector<ForbiddenStates> forbidden;
};

/// Components [0, num_plants) are plant, the rest specification. A state is bad when an
/// uncontrollable event that the plant can execute (events private to the
/// specification count as self-loops of the plant) is blocked by a specification
/// component, or when it matches a forbidden pattern. Bad states are not expanded.
class ProductExplorer {
 public:
  ProductExplorer(std::vector<const Automaton*> components, std::size_t num_plants,
                  Alphabet alphabet, ExplorerOptions options);

  void run();

  const Alphabet& alphabet() const { return alphabet_; }
  StateId num_states() const { return num_states_; }
  std::vector<std::uint64_t>& offsets() { return offsets_; }
  std::vector<Transition>& transitions() { return transitions_; }
  const std::vector<std::uint8_t>& marked() const { return marked_; }
  std::vector<std::uint8_t>& marked() { return marked_; }
  const std::vector<StateId>& initial() const { return initial_; }
  const std::vector<std::uint8_t>& bad() const { return bad_; }
  std::size_t num_bad() const { return num_bad_; }
  /// The first state found bad with the uncontrollable event that made it bad
  /// (Alphabet::kNoEvent for a forbidden pattern); kNoState when there is none.
  std::pair<StateId, EventId> first_bad() const { return first_bad_; }
  /// Parent state and event of each state in the BFS tree (kNoState for initial ones).
  std::vector<EventId> path_to(StateId state) const;

  StateId local_state(StateId state, std::size_t component) const {
    return static_cast<StateId>((keys_[std::size_t{state} * words_ + word_[component]] &
                                 mask_[component]) >> shift_[component]);
  }
  std::string tuple_name(StateId state) const;
  /// Moves the explored product out as an automaton restricted to the states with
  /// keep[s] != 0 (all states when `keep` is null), named by `naming`. The explorer is
  /// spent afterwards.
  Automaton take_automaton(std::string name, const std::vector<std::uint8_t>* keep,
                           StateNaming naming);

 private:
  StateId intern(const std::uint64_t* key, std::uint64_t hash, std::uint64_t index,
                 StateId parent, EventId event);
  // A state's successors, collected ahead of interning: states are prepared (successor
  // keys computed, their table slots prefetched) several states before they are
  // committed (successors interned, the CSR row appended).
  struct Successor {
    EventId event;
    std::uint64_t hash;   // for the table
    std::uint64_t index;  // for the direct index, when the tuple space allows one
  };
  struct Expansion {
    StateId state = kNoState;
    bool skip = false;                       // forbidden, hence not expanded
    EventId bad_event = Alphabet::kNoEvent;  // an uncontrollable event it blocks
    std::vector<Successor> successors;       // in event order
    std::vector<std::uint64_t> keys;         // words_ per successor
  };
  void prepare(StateId state, Expansion& expansion);
  void collect_successors(EventId event, Expansion& expansion);
  void add_successor(EventId event, const std::uint64_t* key, std::uint64_t index,
                     Expansion& expansion);
  void commit(const Expansion& expansion);
  void prepare_dense(Expansion& expansion);
  void prepare_sparse(Expansion& expansion);
  void build_bitsets();
  void build_drivers();
  bool has_event(std::size_t component, EventId global) const;
  EventId bad_event(const std::uint64_t* plant_allows, const std::uint64_t* spec_allows) const;
  static constexpr std::uint64_t kTagMask = ~std::uint64_t{0} << 32;  // a slot's tag half
  // Where a component's local state lives in a tuple, and its id of one global event.
  struct Participant {
    std::uint32_t component;
    EventId local_event;
    std::uint32_t word, shift;
    std::uint64_t mask;
  };
  // Defined here so that they inline into the hot loops even in position-independent
  // code, where an out-of-line member could be interposed.
  void set_local(std::uint64_t* key, std::size_t component, StateId local) const {
    key[word_[component]] = (key[word_[component]] & ~mask_[component]) |
                            (std::uint64_t{local} << shift_[component]);
  }
  std::uint64_t hash(const std::uint64_t* key) const {
    std::uint64_t h = kHashSeed;
    for (std::size_t w = 0; w < words_; ++w) h = mix64(key[w] + h);
    return h;
  }
  // The slot index takes the low bits of the hash, the tag its high half, so the two are
  // independent for any table of fewer than 2^32 slots.
  std::uint64_t tag(const std::uint64_t* key, std::uint64_t hash) const {
    return exact_tags_ ? key[0] << 32 : hash & kTagMask;
  }
  bool forbidden(const std::uint64_t* key) const;
  void grow_table();
  std::uint64_t tuple_index(const std::uint64_t* key) const;
  bool index_pays() const;
  void switch_to_index();
  void keep_only(const std::vector<std::uint8_t>& keep);
  // The arrays filled as states are found, each followed by fault_ahead_.
  enum Array : std::size_t { kKeys, kOffsets, kMarked, kBad, kTransitions, kArrays };
  template <typename T>
  void reserve(std::vector<T>& v, std::size_t count, Array array) {
    fault_ahead_.forget(array);
    reserve_large(v, count);
    fault_ahead_.track(array, v.data(), v.capacity() * sizeof(T), v.size() * sizeof(T));
  }
  /// Makes room for `count` more elements, growing geometrically.
  template <typename T>
  void make_room(std::vector<T>& v, std::size_t count, Array array) {
    if (v.capacity() - v.size() < count)
      reserve(v, std::max({std::size_t{1024}, v.size() + count, 2 * v.capacity()}), array);
    fault_ahead_.filled(array, (v.size() + count) * sizeof(T));
  }
  void note_bad(StateId state, EventId event);

  std::vector<const Automaton*> components_;
  std::size_t num_plants_;
  Alphabet alphabet_;
  ExplorerOptions options_;
  // The forbidden patterns grouped by the components they name, each group's patterns
  // hashed by their local states: a state is matched against a group in one lookup
  // (a team's separation gives 10^4 patterns and more, all over the same two followers).
  struct PatternGroup {
    std::vector<std::size_t> components;  // ascending
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> by_hash;
    std::vector<StateId> locals;  // components.size() per pattern, pattern by pattern
  };
  std::vector<PatternGroup> pattern_groups_;
  void index_patterns();
  std::uint64_t local(const std::uint64_t* key, std::size_t c) const {
    return (key[word_[c]] & mask_[c]) >> shift_[c];
  }
  std::size_t words_ = 1;
  std::vector<unsigned> shift_, word_;  // where each component's bits live
  std::vector<std::uint64_t> mask_;
  // local_event_[c][g]: component c's id of global event g, or kNoEvent.
  std::vector<std::vector<EventId>> local_event_;
  std::vector<std::vector<EventId>> global_event_;  // inverse map per component
  std::vector<std::vector<std::uint32_t>> participants_;  // per global event
  // participants_ laid out flat for the successor loop: event g's are
  // participant_[participant_begin_[g] .. participant_begin_[g + 1]).
  std::vector<Participant> participant_;
  std::vector<std::uint32_t> participant_begin_;
  // Successor tables next_[c][q * E_c + local event] of small deterministic components
  // (kNoState where q lacks the event; empty for the others), and for each event
  // whether all its participants have one: its successor is then found without search.
  std::vector<std::vector<StateId>> next_;
  std::vector<std::uint8_t> tabled_;
  // Event bitsets of event_words_ words. allows_[c] holds one per local state of c: the
  // events c has there, plus those outside c's alphabet, which c does not constrain.
  std::size_t event_words_ = 1;
  std::vector<std::vector<std::uint64_t>> allows_;
  bool dense_ = true;
  // Sparse mode: per component, CSR over local states of the global events it drives
  // there, the uncontrollable events only specification components share (which no
  // row walk of a plant would find blocked), and each event's rank in blame_order_.
  std::vector<std::vector<std::uint32_t>> driven_offsets_;
  std::vector<std::vector<EventId>> driven_;
  std::vector<EventId> spec_private_uncontrollable_;
  std::vector<std::uint32_t> blame_rank_;
  std::vector<EventId> enabled_;  // scratch of prepare_sparse
  std::vector<std::uint64_t> uncontrollable_;
  std::vector<std::uint64_t> participating_;  // events some component has
  // Uncontrollable events in the order a bad state is attributed to them: led by a plant
  // component (component, then local event order), then private to the specification.
  std::vector<EventId> blame_order_;

  StateId num_states_ = 0;
  std::vector<std::uint64_t> keys_;  // words_ per state
  // Linear probing; a slot is (tag << 32 | state id + 1), or 0 when empty.
  ZeroedArray<std::uint64_t> table_;
  std::uint64_t table_mask_ = 0;
  bool exact_tags_ = false;  // tuples fit in 32 bits and are their own tags
  // The direct index: state id + 1 at a tuple's mixed-radix number, sum of local state
  // times radix_[c]. tuple_space_ is 0 when the space is too large to index.
  std::uint64_t tuple_space_ = 0;
  std::vector<std::uint64_t> radix_;
  ZeroedArray<std::uint32_t> index_;
  bool indexed_ = false;
  std::uint64_t current_index_ = 0;  // of the state being prepared
  std::vector<std::uint64_t> offsets_;
  std::vector<Transition> transitions_;
  std::vector<std::uint8_t> marked_, bad_;
  std::size_t num_bad_ = 0;
  std::pair<StateId, EventId> first_bad_{kNoState, Alphabet::kNoEvent};
  std::vector<StateId> initial_;
  std::vector<StateId> parent_;
  std::vector<EventId> parent_event_;
  bool stopped_ = false;
  // Scratch space of prepare(), kept to avoid allocation per state.
  std::vector<StateId> local_;
  std::vector<std::uint64_t> plant_allows_, spec_allows_;
  std::vector<TransitionRange> ranges_;
  std::vector<const Transition*> choice_;
  std::vector<std::uint64_t> current_key_;
  static constexpr std::size_t kAhead = 8;
  std::vector<Expansion> expansions_;  // a ring: state s is prepared into s % kAhead
  FaultAhead fault_ahead_{kArrays};
};

}  // namespace des::detail
