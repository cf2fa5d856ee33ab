// The flight campaign: keyed admissible starts by rejection of keyed draws over the
// horizon disc, a seed pair per flight keyed by its index, simulate() per flight on one
// controller per worker, then order statistics and histograms. O(flights x steps per
// flight + flights log flights).

#include "abstraction/verification/campaign.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "abstraction/control/controller.h"
#include "abstraction/simulation/closed_loop_starts.h"
#include "abstraction/simulation/run_summary.h"
#include "abstraction/verification/sample_key.h"
#include "des/support/error.h"
#include "des/support/parallel_for.h"
#include "des/support/splitmix64.h"

namespace abstraction {

namespace {

// Every field of FlightRecord, in order: one added there must be added here.
void put_optional(des::ByteWriter& writer, const std::optional<std::uint64_t>& value) {
  writer.put_bool(value.has_value());
  writer.put_u64(value.value_or(0));
}
std::optional<std::uint64_t> read_optional(des::ByteReader& reader) {
  const bool present = reader.boolean();
  const std::uint64_t value = reader.u64();
  return present ? std::optional<std::uint64_t>(value) : std::nullopt;
}

void put_record(des::ByteWriter& writer, const FlightRecord& r) {
  writer.put_u64(r.index);
  writer.put_f64(r.start.x());
  writer.put_f64(r.start.y());
  writer.put_u64(r.start_region);
  writer.put_u64(r.draws);
  put_optional(writer, r.realisation_seed);
  put_optional(writer, r.noise_seed);
  writer.put_f64(r.duration);
  writer.put_f64(r.reach_bound);
  writer.put_u64(static_cast<std::uint64_t>(r.status));
  writer.put_bool(r.reached);
  writer.put_bool(r.reach_time.has_value());
  writer.put_f64(r.reach_time.value_or(0));
  writer.put_f64(r.min_leader_distance);
  writer.put_f64(r.max_control_step);
  writer.put_bool(r.entered_forbidden);
  writer.put_text(r.failure);
}

FlightRecord read_record(des::ByteReader& reader) {
  FlightRecord r;
  r.index = reader.unsigned_as<std::size_t>();
  const double x = reader.f64();
  r.start = Vec2(x, reader.f64());
  r.start_region = reader.unsigned_as<RegionId>();
  r.draws = reader.unsigned_as<std::size_t>();
  r.realisation_seed = read_optional(reader);
  r.noise_seed = read_optional(reader);
  r.duration = reader.f64();
  r.reach_bound = reader.f64();
  r.status = static_cast<SimulationStatus>(reader.unsigned_as<std::uint8_t>());
  r.reached = reader.boolean();
  const bool formed = reader.boolean();
  const double reach_time = reader.f64();
  if (formed) r.reach_time = reach_time;
  r.min_leader_distance = reader.f64();
  r.max_control_step = reader.f64();
  r.entered_forbidden = reader.boolean();
  r.failure = reader.text();
  return r;
}

// Keys of a campaign use this region, which no partition reaches (des verify's closed
// loop uses the next one up), so a campaign's draws are not verify's.
constexpr RegionId kCampaignKey = 0xFFFFFFFEu;
// The streams of one flight's key; its start draws follow them (stream kFirstDraw + j).
constexpr std::uint64_t kRealisationStream = 0, kNoiseStream = 1, kFirstDraw = 2;

// A key of flight k alone, never of the flight count, so that a flight is the same in
// any campaign that contains its index.
std::uint64_t flight_key(std::uint64_t seed, std::size_t k, std::uint64_t stream) {
  return des::splitmix64(sample_key(seed, kCampaignKey, Label::C0, k) ^ stream);
}

FlightRecord fly(const FormationModel& model, Controller& controller,
                 const std::vector<double>& bounds, const CampaignOptions& options,
                 std::size_t k) {
  const PolarPartition& partition = model.partition();
  FlightRecord record;
  record.index = k;
  // Some region is admissible (checked before), and each has positive area, so a draw
  // lands in one with positive probability and the loop ends.
  for (std::uint64_t j = 0;; ++j) {
    const Vec2 start = disc_start(partition, flight_key(options.seed, k, kFirstDraw + j));
    const std::optional<RegionId> region = partition.locate(start);
    if (region && std::isfinite(bounds[*region])) {
      record.start = start;
      record.start_region = *region;
      record.draws = static_cast<std::size_t>(j + 1);
      break;
    }
  }
  SimulationOptions sim = simulation_options(model.scenario());
  record.reach_bound = bounds[record.start_region];
  record.duration = sim.duration =
      run_duration(sim.duration, sim.transition_time, record.reach_bound);
  if (model.scenario().real_air.declared) {
    record.realisation_seed = sim.realisation_seed =
        flight_key(options.seed, k, kRealisationStream);
    record.noise_seed = sim.noise_seed = flight_key(options.seed, k, kNoiseStream);
  }
  const SimulationResult run = simulate(model, controller, record.start, sim);
  // The summary's figures, of which only the smoothed run's are read.
  const RunSummary summary = summarize_run(model, run, run);
  const FormationReach reach = formation_reach(model, run);
  record.status = run.status;
  record.reach_time = reach.time;
  record.reached = run.status == SimulationStatus::completed && reach.kept();
  record.min_leader_distance = summary.min_leader_distance;
  record.max_control_step = summary.max_control_step;
  record.entered_forbidden = summary.entered_forbidden;
  record.failure = formation_failure(model, run, reach);
  return record;
}

nlohmann::ordered_json number_or_null(const std::optional<double>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json seed_or_null(const std::optional<std::uint64_t>& seed) {
  return seed ? nlohmann::ordered_json(*seed) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json to_json(const Distribution& d) {
  return {{"count", d.count},  {"min", d.min}, {"median", d.median}, {"p90", d.p90},
          {"p99", d.p99},      {"max", d.max}, {"histogram", {{"low", d.min}, {"high", d.max},
                                                              {"counts", d.histogram}}}};
}

}  // namespace

std::vector<FlightRecord> run_campaign(const FormationModel& model,
                                       const des::Automaton& supervisor,
                                       const CampaignOptions& options) {
  if (options.threads == 0) throw des::InputError("threads", "", "must be positive");
  const auto policy = std::make_shared<const ControlPolicy>(model.plant(), supervisor);
  Controller planner(policy);
  const std::vector<double> bounds = reach_bounds(model, planner);
  if (std::none_of(bounds.begin(), bounds.end(), [](double b) { return std::isfinite(b); }))
    throw des::ModelError("run_campaign: no start region is admissible: from none does the "
                          "supervisor's abstract path form");
  std::vector<FlightRecord> records(options.flights);
  std::vector<std::optional<Controller>> controllers(options.threads);
  const des::ProcessGroup& group = *options.processes;
  const std::vector<std::size_t> mine = group.owned(options.flights);
  des::parallel_for(mine.size(), options.threads, [&](unsigned worker, std::size_t j) {
    if (!controllers[worker]) controllers[worker].emplace(policy);
    records[mine[j]] = fly(model, *controllers[worker], bounds, options, options.first + mine[j]);
  });
  des::gather_owned(
      group, options.flights,
      [&](des::ByteWriter& writer, std::size_t k) { put_record(writer, records[k]); },
      [&](des::ByteReader& reader, std::size_t k) { records[k] = read_record(reader); });
  return records;
}

Distribution distribution(std::vector<double> values, std::size_t bins) {
  Distribution d;
  d.count = values.size();
  d.histogram.assign(bins, 0);
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  const auto quantile = [&](double q) {
    const double rank = std::ceil(q * static_cast<double>(values.size()));
    return values[static_cast<std::size_t>(std::max(rank, 1.0)) - 1];
  };
  d.min = values.front();
  d.max = values.back();
  d.median = quantile(0.5);
  d.p90 = quantile(0.9);
  d.p99 = quantile(0.99);
  if (bins == 0) return d;
  const double width = (d.max - d.min) / static_cast<double>(bins);
  for (const double v : values) {
    const std::size_t bin =
        width > 0 ? static_cast<std::size_t>((v - d.min) / width) : 0;
    ++d.histogram[std::min(bin, bins - 1)];
  }
  return d;
}

CampaignSummary summarize_campaign(const std::vector<FlightRecord>& records, std::size_t bins) {
  CampaignSummary summary;
  summary.flights = records.size();
  std::vector<double> reach_times, distances;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const FlightRecord& r = records[i];
    summary.draws += r.draws;
    summary.largest_reach_bound = std::max(summary.largest_reach_bound, r.reach_bound);
    if (r.reached) ++summary.reached;
    if (r.reach_time) {
      reach_times.push_back(*r.reach_time);
      // The tolerance of des verify's closed-loop check.
      if (*r.reach_time > r.reach_bound * (1 + 1e-9) + 1e-9) ++summary.beyond_bound;
    }
    distances.push_back(r.min_leader_distance);
    if (!r.failure.empty()) summary.failures.push_back(i);
  }
  summary.reach_time = distribution(std::move(reach_times), bins);
  summary.min_leader_distance = distribution(std::move(distances), bins);
  return summary;
}

nlohmann::ordered_json campaign_report(const FormationModel& model, const CampaignOptions& options,
                                       const std::vector<FlightRecord>& records) {
  using nlohmann::ordered_json;
  const CampaignSummary summary = summarize_campaign(records, options.bins);
  const PolarPartition& partition = model.partition();
  const auto point = [](const Vec2& v) { return ordered_json::array({v.x(), v.y()}); };
  ordered_json report;
  report["scenario"] = model.scenario().name;
  report["seed"] = options.seed;
  report["first"] = options.first;
  report["flights"] = summary.flights;
  report["starts"] = "uniform over the horizon disc, keyed draws rejected until the start "
                     "region's reach bound is finite";
  report["duration"] = "the scenario's duration_s, or the reach bound + 2 transition times + "
                       "1 s when longer";
  report["target_ring"] = model.scenario().target_ring + 1;
  report["safety_radius_m"] = model.scenario().safety_radius;
  report["reached"] = summary.reached;
  report["reached_fraction"] =
      summary.flights ? static_cast<double>(summary.reached) / static_cast<double>(summary.flights)
                      : 0.0;
  report["draws"] = summary.draws;
  report["beyond_bound"] = summary.beyond_bound;
  report["largest_reach_bound_s"] = summary.largest_reach_bound;
  report["reach_time_s"] = to_json(summary.reach_time);
  report["min_leader_distance_m"] = to_json(summary.min_leader_distance);
  ordered_json failures = ordered_json::array();
  for (const std::size_t i : summary.failures) {
    const FlightRecord& r = records[i];
    failures.push_back({{"index", r.index},
                        {"start", point(r.start)},
                        {"start_region", partition.region_name(r.start_region)},
                        {"realisation_seed", seed_or_null(r.realisation_seed)},
                        {"noise_seed", seed_or_null(r.noise_seed)},
                        {"reason", r.failure}});
  }
  report["failures"] = failures;
  ordered_json flights = ordered_json::array();
  for (const FlightRecord& r : records)
    flights.push_back({{"index", r.index},
                       {"start", point(r.start)},
                       {"start_region", partition.region_name(r.start_region)},
                       {"draws", r.draws},
                       {"realisation_seed", seed_or_null(r.realisation_seed)},
                       {"noise_seed", seed_or_null(r.noise_seed)},
                       {"duration_s", r.duration},
                       {"reach_bound_s", r.reach_bound},
                       {"status", status_name(r.status)},
                       {"reached", r.reached},
                       {"reach_time_s", number_or_null(r.reach_time)},
                       {"min_leader_distance_m", r.min_leader_distance},
                       {"max_control_step", r.max_control_step},
                       {"entered_forbidden", r.entered_forbidden},
                       {"failure", r.failure.empty() ? ordered_json(nullptr)
                                                     : ordered_json(r.failure)}});
  report["records"] = flights;
  return report;
}

}  // namespace abstraction
