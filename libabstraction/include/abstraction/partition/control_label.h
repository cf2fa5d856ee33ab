#pragma once
// The control labels of the abstraction: C0 keeps a region invariant, the others make
// one edge the exit edge (Karimoddini et al., Section III-A).

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "abstraction/partition/polar_partition.h"

namespace abstraction {

enum class Label : std::uint8_t { C0, Cr_plus, Cr_minus, Ctheta_plus, Ctheta_minus };
inline constexpr int kNumLabels = 5;
inline constexpr std::array<Label, kNumLabels> kLabels = {
    Label::C0, Label::Cr_plus, Label::Cr_minus, Label::Ctheta_plus, Label::Ctheta_minus};

/// The event and JSON name of each label: "C0", "Cr+", "Cr-", "Ctheta+", "Ctheta-".
std::string_view label_name(Label label);
/// The label of that name, or nullopt.
std::optional<Label> parse_label(std::string_view name);
/// The edge a label makes the exit edge; nullopt for C0.
std::optional<Edge> exit_edge(Label label);

/// A label's place in the order that breaks ties between equally short routes: C0,
/// Cr-, Ctheta+, Ctheta-, Cr+ (holding beats moving inward, which beats turning, and
/// moving outward comes last).
constexpr int tie_place(Label label) {
  constexpr std::array<int, kNumLabels> kPlace = {0, 4, 1, 2, 3};
  return kPlace[static_cast<int>(label)];
}

}  // namespace abstraction
