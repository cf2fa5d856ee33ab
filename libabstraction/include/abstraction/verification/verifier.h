#pragma once
// The sampled bisimulation check of a scenario's abstraction against its continuous
// dynamics (Karimoddini et al., Theorems 1-3, Corollary 3): seeded trajectories per
// region and label must leave through the predicted edge (or stay under C0), exit labels
// must have no equilibrium, exits must survive Theorem 3's rotation, and closed-loop
// runs must obey the supervisor; in real air, also in constant winds of the disturbance
// bound and in sampled gusts and noise. O(regions x labels x samples x steps per
// trajectory).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/model/formation_model.h"
#include "abstraction/verification/sample_key.h"
#include "des/core/automaton.h"
#include "des/support/process_group.h"
#include "des/support/splitmix64.h"

namespace abstraction {

/// splitmix64 (Steele, Lea and Flood, 2014), the step that keys every sample.
using des::splitmix64;
struct VerifyOptions {
  /// Trajectories per region and label (region level), per region and label again on
  /// the entry edges (smooth transitions), and closed-loop runs.
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  bool transitions = true;   // check 3
  bool closed_loop = true;   // check 4; needs a supervisor
  /// Counterexamples kept per region and label and check (all are counted).
  std::size_t max_counterexamples = 3;
  /// In real air with a disturbance bound W > 0: region-level samples are flown again
  /// under the constant winds of norm W at this many evenly spaced angles, each angle
  /// with ceil(samples / wind_directions) points per region and label (0: not).
  std::size_t wind_directions = 8;
  /// In real air: flights per region and label as the detector sees them (noisy fixes,
  /// hysteresis, the regulation lag, a constant wind of the bound in direction k mod
  /// wind_directions), each until the detector declares a region (0: not).
  std::size_t air_samples = 16;
  /// The processes the tasks are spread over (des/support/process_group.h), each on `threads`
  /// threads: every one of them calls verify() alike and gets the whole result.
  const des::ProcessGroup* processes = &des::single_process();
};

enum class Check : std::uint8_t { region, finite_exit, transition, air, closed_loop };
/// "region", "finite_exit", "transition", "air", "closed_loop".
std::string_view check_name(Check check);

struct Counterexample {
  Check check = Check::region;
  RegionId region = 0;  // where the trajectory starts
  Label label = Label::C0;
  std::uint64_t index = 0;  // the sample's index (its key's last component)
  Vec2 initial = Vec2::Zero();
  /// The events: the start region's detection, the label, and the detection of where
  /// the trajectory went (none when it stayed); closed loop: every event and label.
  std::vector<std::string> trace;
  std::string reason;
  /// Region level in real air: the constant wind flown, and its angle's grid index.
  std::optional<Vec2> wind;
  std::size_t wind_direction = 0;
  /// Closed loop in real air: the run's seeds (SimulationOptions), which reproduce it.
  std::optional<std::uint64_t> realisation_seed, noise_seed;
};

/// Per label over all regions where it is offered.
struct LabelSummary {
  std::size_t regions = 0;
  std::size_t trajectories = 0;
  double worst_margin = 0;          // least certified margin; NaN when none offered
  double largest_bound = 0;         // largest exit-time bound (s); inf when uncertified
  double largest_exit_time = 0;     // largest observed exit time (s)
  double largest_bound_ratio = 0;   // largest observed time / bound of its region
};

/// The step control and stopping rules, stated in the report.
struct StepControl {
  int steps_per_region = 12;      // RK4 step = region size / speed / this
  double bisection_fraction = 0;  // crossing bracket, as a fraction of the step
  double cap_factor = 2;          // certified exit label: integrate up to this x bound
  double uncertified_cap = 100;   // otherwise up to this many crossing times
  double invariant_horizon = 8;   // C0: this many crossing times, or until at rest
  double entry_invariant_horizon = 2;  // C0 entered rotating: transition time + this many
  double rest_fraction = 1e-9;    // at rest: a step moves less than this x speed x step
};

/// A check that had nothing to sample, and why (no certified label, an empty supervisor,
/// no admitted start): a verification that flew nothing of a check does not pass.
struct EmptyCheck {
  Check check = Check::region;
  std::string reason;
};

struct VerifyResult {
  std::size_t region_trajectories = 0;
  std::size_t transition_trajectories = 0;
  std::size_t wind_trajectories = 0;      // region level under constant winds
  std::size_t air_trajectories = 0;       // region level through the detector and the lag
  double largest_wind_bound_ratio = 0;    // exit time / (exit distance / (margin - W))
  std::size_t closed_loop_runs = 0;
  std::size_t closed_loop_skipped = 0;  // starts in forbidden or unranked regions
  std::size_t equilibria_checked = 0;   // region and exit label pairs
  std::array<LabelSummary, kNumLabels> labels{};
  StepControl step;
  bool bisimilar = true;
  std::string bisimulation;  // the verdict's explanation
  std::uint32_t blocks = 0;
  double largest_control_step = 0;   // closed loop with smoothing, m/s per sample
  double largest_step_ratio = 0;     // largest step / its bound
  double largest_reach_time = 0;     // s, observed
  double largest_reach_bound = 0;    // s, from the abstract paths
  std::size_t violations = 0;        // all found, including those not listed
  std::vector<Counterexample> counterexamples;  // sorted by check, region, label, index
  std::vector<EmptyCheck> empty_checks;  // in the order the checks run

  std::size_t trajectories() const {
    return region_trajectories + transition_trajectories + wind_trajectories + air_trajectories +
           closed_loop_runs;
  }
  bool clean() const { return violations == 0 && bisimilar && empty_checks.empty(); }
};

/// Runs the checks on a certified model. `supervisor` may be null (no closed loop);
/// otherwise it must use only the plant's events (the caller checks). Deterministic for
/// a seed whatever the thread and process counts. Throws des::InputError naming
/// "samples" or "threads" when it is 0, std::invalid_argument without a process group,
/// std::logic_error when the model holds no certificates.
VerifyResult verify(const FormationModel& model, const des::Automaton* supervisor,
                    const VerifyOptions& options);

/// Whether verify() without its closed loop reads the same from both models, so that
/// one's result stands for the other's (the followers of a team whose partitions and
/// tables agree): the partition, every control table and certificate, the vertex speed
/// and the transition time; never in real air, whose checks read the noise and gusts
/// too. The plants may differ only where those checks do not look: the leader's
/// forbidden and obstacle regions. O(regions x labels).
bool same_region_checks(const FormationModel& a, const FormationModel& b);

/// {"scenario", "seed", "samples", "trajectories", "region_trajectories", ...,
/// "labels": {name: summary}, "step_control", "bisimulation", "closed_loop",
/// "violations", "counterexamples": [{"check", "region", "label", "index", "initial",
/// "trace", "reason"}], "verdict"}. In real air a "real_air" object follows
/// "closed_loop", and counterexamples add "wind" and "wind_direction" (region level) or
/// "realisation_seed" and "noise_seed" (closed loop).
nlohmann::ordered_json verify_report(const FormationModel& model, const VerifyOptions& options,
                                     const VerifyResult& result);

/// "no counterexample in N samples", or "V violations in N samples".
std::string verdict(const VerifyResult& result);

}  // namespace abstraction
