#pragma once
// des verify on one follower as one library call, whatever the front end: the supervisor
// given (its events checked against the abstraction) or designed, the checks of verify(),
// the report with the run's own fields and the lines the command prints. O(verify()).

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/model/formation_model.h"
#include "abstraction/verification/verifier.h"
#include "des/core/automaton.h"

namespace abstraction {

struct VerificationOptions {
  VerifyOptions checks;
  bool assume_certified = false;  // how the model was built, for the report
};

struct Verification {
  VerifyOptions checks;
  bool assume_certified = false;
  VerifyResult result;
  double seconds = 0;  // of the checks
  bool passed() const { return result.clean(); }
};

/// The supervisor to verify: `given`, whose events must be the abstraction's (else
/// des::InputError naming `source`), or design_supervisor(model)'s when it is null. Apart
/// from verify_formation so that a front end spreading the checks over processes refuses
/// a bad input before the processes join.
des::Automaton supervisor_to_verify(const FormationModel& model, const des::Automaton* given,
                                    const std::string& source);

/// The checks over `supervisor`; throws what verify() throws.
Verification verify_formation(const FormationModel& model, const des::Automaton& supervisor,
                              const VerificationOptions& options);

/// verify_report() with "assume_certified", "threads", "processes" (the size of the
/// checks' process group) and "seconds".
nlohmann::ordered_json to_json(const FormationModel& model, const Verification& verification);

/// The verdict line, then one line per listed counterexample ("  CHECK REGION LABEL #K
/// from (x, y)[ with noise seed N][ in the wind (wx, wy)][ with realisation seed R and
/// noise seed N]: reason"), each ending in a newline.
std::string verification_text(const FormationModel& model, const VerifyResult& result);

}  // namespace abstraction
