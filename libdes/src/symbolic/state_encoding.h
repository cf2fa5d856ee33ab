#pragma once
// The binary encoding of composed states: component c's local state in ceil(log2 n_c)
// bits, most significant first, each bit a current-state variable followed by its
// next-state variable, components placed in an order chosen before any BDD is built.
// The FORCE heuristic (Aloul, Markov & Sakallah 2003) places components that share
// events next to each other: O(iterations * sum of event participants).

#include <cstddef>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/symbolic/symbolic_options.h"

namespace des::detail {

class StateEncoding {
 public:
  StateEncoding(const std::vector<const Automaton*>& components, const Alphabet& alphabet,
                VariableOrder order);

  std::size_t num_components() const { return bits_.size(); }
  unsigned bits(std::size_t component) const { return bits_[component]; }
  /// BDD variable of bit `bit` (0: most significant) of `component`'s current state; the
  /// next-state variable is the one after it.
  int current_variable(std::size_t component, unsigned bit) const {
    return 2 * static_cast<int>(first_bit_[component] + bit);
  }
  /// The component and the bit (0: most significant) of a current-state variable.
  std::size_t component_of(int variable) const { return variable_component_[static_cast<std::size_t>(variable) / 2]; }
  unsigned bit_of(int variable) const { return variable_bit_[static_cast<std::size_t>(variable) / 2]; }
  int num_variables() const { return 2 * static_cast<int>(total_bits_); }
  /// The components from the top of the order down.
  const std::vector<std::size_t>& order() const { return order_; }
  /// Total span of the events (sum over events of last minus first position of their
  /// participants), the quantity FORCE lowers.
  std::size_t span() const { return span_; }

 private:
  std::vector<unsigned> bits_;
  std::vector<std::size_t> first_bit_;
  std::vector<std::size_t> order_;
  std::vector<std::size_t> variable_component_;  // per bit of the order
  std::vector<unsigned> variable_bit_;
  std::size_t total_bits_ = 0;
  std::size_t span_ = 0;
};

/// The components that have each event of `alphabet` (matched by name), in component order.
std::vector<std::vector<std::size_t>> event_participants(
    const std::vector<const Automaton*>& components, const Alphabet& alphabet);

}  // namespace des::detail
