// des reduce's workflow and report, see des/synthesis/reduction_report.h.

#include "des/synthesis/reduction_report.h"

#include "des/support/error.h"

namespace des {

ReductionResult reduce_supervisor(const ReductionRequest& request) {
  if (!request.supervisor) throw ModelError("reduce needs a supervisor");
  const SupervisedPlant plant = supervised_plant(request.plants, {request.supervisor});
  const Alphabet alphabet = supervision_alphabet(plant.plants, *request.supervisor, request.events);
  ReductionOptions options;
  options.max_states = request.max_states;
  options.alphabet = &alphabet;
  return reduce_supervisor(plant.plants, *request.supervisor, options);
}

nlohmann::json to_json(const ReductionResult& result) {
  return {{"supervisor_states", result.stats.supervisor_states},
          {"live_states", result.stats.live_states},
          {"product_states", result.stats.product_states},
          {"states", result.supervisor.num_states()},
          {"transitions", result.supervisor.num_transitions()},
          {"marked", result.supervisor.num_marked()},
          {"merge_tests", result.stats.merge_tests},
          {"merges", result.stats.merges},
          {"merge_order", result.stats.order}};
}

}  // namespace des
