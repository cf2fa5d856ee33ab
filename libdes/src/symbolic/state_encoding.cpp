// Binary encoding of composed states and the FORCE component order (see state_encoding.h).

#include "symbolic/state_encoding.h"

#include <algorithm>
#include <numeric>

namespace des::detail {

namespace {

unsigned bits_for(StateId states) {
  unsigned bits = 0;
  while (bits < 32 && (std::uint64_t{1} << bits) < states) ++bits;
  return bits;
}

std::size_t total_span(const std::vector<std::vector<std::size_t>>& participants,
                       const std::vector<double>& position) {
  std::size_t span = 0;
  for (const std::vector<std::size_t>& p : participants) {
    if (p.size() < 2) continue;
    double low = position[p.front()], high = low;
    for (std::size_t c : p) low = std::min(low, position[c]), high = std::max(high, position[c]);
    span += static_cast<std::size_t>(high - low);
  }
  return span;
}

// FORCE: every event pulls its participants towards their centre of gravity; each round
// moves every component to the mean of its events' centres and ranks the components by
// that. The best order of the rounds (least total span) is kept.
std::vector<std::size_t> force_order(std::size_t k,
                                     const std::vector<std::vector<std::size_t>>& participants) {
  constexpr int kRounds = 64;
  std::vector<double> position(k);
  std::iota(position.begin(), position.end(), 0.0);
  std::vector<std::size_t> best(k);
  std::iota(best.begin(), best.end(), 0);
  std::size_t best_span = total_span(participants, position);
  std::vector<double> sum(k), count(k);
  std::vector<std::size_t> rank(k);
  for (int round = 0; round < kRounds; ++round) {
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(count.begin(), count.end(), 0.0);
    for (const std::vector<std::size_t>& p : participants) {
      if (p.size() < 2) continue;
      double centre = 0;
      for (std::size_t c : p) centre += position[c];
      centre /= static_cast<double>(p.size());
      for (std::size_t c : p) sum[c] += centre, count[c] += 1;
    }
    std::vector<double> target(k);
    for (std::size_t c = 0; c < k; ++c) target[c] = count[c] > 0 ? sum[c] / count[c] : position[c];
    std::iota(rank.begin(), rank.end(), 0);
    std::stable_sort(rank.begin(), rank.end(),
                     [&](std::size_t a, std::size_t b) { return target[a] < target[b]; });
    for (std::size_t i = 0; i < k; ++i) position[rank[i]] = static_cast<double>(i);
    const std::size_t span = total_span(participants, position);
    if (span < best_span) {
      best_span = span;
      best = rank;
    } else if (span == best_span && rank == best) {
      break;  // a fixed point
    }
  }
  return best;
}

}  // namespace

std::vector<std::vector<std::size_t>> event_participants(
    const std::vector<const Automaton*>& components, const Alphabet& alphabet) {
  std::vector<std::vector<std::size_t>> participants(alphabet.size());
  for (std::size_t c = 0; c < components.size(); ++c)
    for (const Event& e : components[c]->alphabet()) {
      const EventId g = alphabet.find(e.name);
      if (g != Alphabet::kNoEvent) participants[g].push_back(c);
    }
  return participants;
}

StateEncoding::StateEncoding(const std::vector<const Automaton*>& components,
                             const Alphabet& alphabet, VariableOrder order) {
  const std::size_t k = components.size();
  const std::vector<std::vector<std::size_t>> participants = event_participants(components, alphabet);
  if (order == VariableOrder::force) {
    order_ = force_order(k, participants);
  } else {
    order_.resize(k);
    std::iota(order_.begin(), order_.end(), 0);
  }
  bits_.resize(k);
  first_bit_.resize(k);
  std::vector<double> position(k);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t c = order_[i];
    position[c] = static_cast<double>(i);
    bits_[c] = bits_for(components[c]->num_states());
    first_bit_[c] = total_bits_;
    total_bits_ += bits_[c];
    for (unsigned b = 0; b < bits_[c]; ++b) {
      variable_component_.push_back(c);
      variable_bit_.push_back(b);
    }
  }
  span_ = total_span(participants, position);
}

}  // namespace des::detail
