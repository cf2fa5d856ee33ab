// des verify on one follower, see abstraction/verification/verification.h.

#include "abstraction/verification/verification.h"

#include <chrono>
#include <sstream>

#include <nlohmann/json.hpp>

#include "abstraction/model/formation_design.h"

namespace abstraction {

des::Automaton supervisor_to_verify(const FormationModel& model, const des::Automaton* given,
                                    const std::string& source) {
  if (!given) return design_supervisor(model).supervisor;
  require_abstraction_events(model, *given, source);
  return *given;
}

Verification verify_formation(const FormationModel& model, const des::Automaton& supervisor,
                              const VerificationOptions& options) {
  Verification verification;
  verification.checks = options.checks;
  verification.assume_certified = options.assume_certified;
  const auto start = std::chrono::steady_clock::now();
  verification.result = verify(model, &supervisor, options.checks);
  verification.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return verification;
}

nlohmann::ordered_json to_json(const FormationModel& model, const Verification& verification) {
  nlohmann::ordered_json report = verify_report(model, verification.checks, verification.result);
  report["assume_certified"] = verification.assume_certified;
  report["threads"] = verification.checks.threads;
  report["processes"] = verification.checks.processes->size();
  report["seconds"] = verification.seconds;
  return report;
}

std::string verification_text(const FormationModel& model, const VerifyResult& result) {
  std::ostringstream text;
  text << verdict(result) << '\n';
  for (const Counterexample& c : result.counterexamples) {
    text << "  " << check_name(c.check) << ' ' << model.partition().region_name(c.region) << ' '
         << label_name(c.label) << " #" << c.index << " from (" << c.initial.x() << ", "
         << c.initial.y() << ")";
    if (c.check == Check::air && c.noise_seed) text << " with noise seed " << *c.noise_seed;
    if (c.wind) text << " in the wind (" << c.wind->x() << ", " << c.wind->y() << ")";
    if (c.realisation_seed && c.noise_seed)
      text << " with realisation seed " << *c.realisation_seed << " and noise seed " << *c.noise_seed;
    text << ": " << c.reason << '\n';
  }
  return text.str();
}

}  // namespace abstraction
