// The report of a bisimulation check, see des/checks/bisimulation_report.h.

#include "des/checks/bisimulation_report.h"

namespace des {

nlohmann::ordered_json to_json(const BisimulationVerdict& verdict, const Automaton& a,
                               const Automaton& b) {
  nlohmann::ordered_json line = {{"bisimilar", verdict.bisimilar}};
  line["formula"] = verdict.formula ? nlohmann::ordered_json(to_string(*verdict.formula))
                                    : nlohmann::ordered_json(nullptr);
  line["witness"] = verdict.witness ? nlohmann::ordered_json(*verdict.witness)
                                    : nlohmann::ordered_json(nullptr);
  if (!verdict.bisimilar) line["explanation"] = verdict.explanation;
  line["states_a"] = a.num_states();
  line["states_b"] = b.num_states();
  line["blocks"] = verdict.blocks;
  return line;
}

}  // namespace des
