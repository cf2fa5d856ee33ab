// Names of the five control labels and the exit edge each selects (Karimoddini et al.,
// Section III-A). O(1).

#include "abstraction/partition/control_label.h"

#include <stdexcept>

namespace abstraction {

std::string_view label_name(Label label) {
  switch (label) {
    case Label::C0: return "C0";
    case Label::Cr_plus: return "Cr+";
    case Label::Cr_minus: return "Cr-";
    case Label::Ctheta_plus: return "Ctheta+";
    case Label::Ctheta_minus: return "Ctheta-";
  }
  throw std::invalid_argument("label_name: not a label");
}

std::optional<Label> parse_label(std::string_view name) {
  for (Label label : kLabels)
    if (label_name(label) == name) return label;
  return std::nullopt;
}

std::optional<Edge> exit_edge(Label label) {
  switch (label) {
    case Label::C0: return std::nullopt;
    case Label::Cr_plus: return Edge::r_plus;
    case Label::Cr_minus: return Edge::r_minus;
    case Label::Ctheta_plus: return Edge::theta_plus;
    case Label::Ctheta_minus: return Edge::theta_minus;
  }
  throw std::invalid_argument("exit_edge: not a label");
}

}  // namespace abstraction
