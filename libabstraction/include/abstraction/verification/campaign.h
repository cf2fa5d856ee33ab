#pragma once
// A Monte-Carlo campaign of closed-loop flights of one scenario (docs/theory.md, "Flying
// in real air"): flight k starts at a keyed admissible point of the horizon disc and, in
// real air, flies its own gust and noise realisation, each a pure function of (model,
// supervisor, seed, k); then the distributions of reach time and least leader distance.
// O(flights x steps per flight), spread over threads by flight.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/model/formation_model.h"
#include "abstraction/simulation/simulation.h"
#include "des/core/automaton.h"
#include "des/support/process_group.h"

namespace abstraction {

struct CampaignOptions {
  std::size_t flights = 1000;
  /// The first flight's index: flights [first, first + flights) are flown, so that
  /// disjoint index ranges (one per process) concatenate into one campaign.
  std::size_t first = 0;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::size_t bins = 20;  // of each histogram in the summary
  /// The processes the flights are spread over (des/support/process_group.h), each on `threads`
  /// threads: every one of them calls run_campaign() alike and gets every record.
  const des::ProcessGroup* processes = &des::single_process();
};

/// One flight. The start is relative to the follower's desired position.
struct FlightRecord {
  std::size_t index = 0;
  Vec2 start = Vec2::Zero();
  RegionId start_region = 0;
  std::size_t draws = 1;  // keyed draws until an admissible start, this one included
  /// Real air only: the seeds that replace the scenario's gust seed and noise_seed.
  std::optional<std::uint64_t> realisation_seed, noise_seed;
  double duration = 0;     // s flown (run_duration of the reach bound)
  double reach_bound = 0;  // s, reach_bounds() of the start region
  SimulationStatus status = SimulationStatus::completed;
  bool reached = false;  // completed, formed (FormationReach::time) and kept the ring
  std::optional<double> reach_time;  // s, FormationReach::time
  double min_leader_distance = 0;    // m, RunSummary::min_leader_distance
  double max_control_step = 0;       // m/s, smoothing on
  bool entered_forbidden = false;
  /// Empty for a flight that reached and never entered a forbidden region; else why not.
  std::string failure;
};

/// The records of flights [first, first + flights) in index order, each as simulate()
/// flies it. Flight k draws keyed starts disc_start(key(seed, k, j)), j = 0, 1, ..., and
/// keeps the first admissible one (a region whose reach bound is finite, as des verify's
/// closed loop keeps), so exactly `flights` flights fly; in real air it flies with
/// realisation_seed = key(seed, k, realisation) and noise_seed = key(seed, k, noise).
/// Every flight lasts run_duration() of its bound. Deterministic whatever the thread
/// count. Throws des::InputError naming "threads" when it is 0, std::logic_error when the model
/// holds no certificates, des::ModelError when no region is admissible.
std::vector<FlightRecord> run_campaign(const FormationModel& model,
                                       const des::Automaton& supervisor,
                                       const CampaignOptions& options);

/// A sample's order statistics (nearest rank: the q-quantile of n sorted values is the
/// one of rank ceil(q n)) and its histogram of equal bins over [min, max], the last bin
/// closed; all zero for an empty sample.
struct Distribution {
  std::size_t count = 0;
  double min = 0, median = 0, p90 = 0, p99 = 0, max = 0;
  std::vector<std::size_t> histogram;
};
Distribution distribution(std::vector<double> values, std::size_t bins);

struct CampaignSummary {
  std::size_t flights = 0, reached = 0;
  std::size_t draws = 0;         // keyed draws of all flights' starts
  std::size_t beyond_bound = 0;  // flights that formed after their reach bound
  double largest_reach_bound = 0;  // s, over the flights
  Distribution reach_time;           // over the flights that formed
  Distribution min_leader_distance;  // over all flights
  std::vector<std::size_t> failures;  // positions in the records of the failed flights
};
CampaignSummary summarize_campaign(const std::vector<FlightRecord>& records, std::size_t bins);

/// {"scenario", "seed", "first", "flights", "starts", "duration", "target_ring" (1-based),
/// "safety_radius_m", "reached", "reached_fraction", "draws", "beyond_bound",
/// "largest_reach_bound_s", "reach_time_s" and "min_leader_distance_m" ({"count", "min",
/// "median", "p90", "p99", "max", "histogram": {"low", "high", "counts"}}), "failures"
/// ([{"index", "start", "start_region", "realisation_seed", "noise_seed", "reason"}]),
/// "records" (one object per flight, in index order, keyed as FlightRecord)}.
nlohmann::ordered_json campaign_report(const FormationModel& model, const CampaignOptions& options,
                                       const std::vector<FlightRecord>& records);

}  // namespace abstraction
