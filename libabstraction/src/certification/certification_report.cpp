// The certification report, in region order then label order. O(regions x labels),
// each region and label appended once.

#include "abstraction/certification/certification_report.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace abstraction {

namespace {

// An object of keys known to be distinct, appended in order: ordered_json's own insertion
// looks for the key first, which makes 10^6 regions quadratic.
using Members = std::vector<std::pair<const std::string, nlohmann::ordered_json>>;

nlohmann::ordered_json::object_t members(std::size_t count) {
  nlohmann::ordered_json::object_t object;
  object.reserve(count);
  return object;
}

void append(nlohmann::ordered_json::object_t& object, std::string key,
            nlohmann::ordered_json value) {
  static_cast<Members&>(object).emplace_back(std::move(key), std::move(value));
}

nlohmann::ordered_json number_or_null(double value) {
  return std::isnan(value) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(value);
}

}  // namespace

CertificationSummary summarize_certification(const Certification& certification) {
  CertificationSummary summary;
  double worst = std::numeric_limits<double>::infinity();
  for (RegionId id = 0; id < certification.num_regions(); ++id)
    for (Label label : kLabels) {
      const double margin = certification.margin(id, label);
      if (certification.available(id, label)) {
        ++summary.available;
        if (!std::isnan(margin)) worst = std::min(worst, margin);
      } else if (!std::isnan(margin)) {
        ++summary.failed;
      }
    }
  summary.worst_margin = std::isfinite(worst) ? worst : std::numeric_limits<double>::quiet_NaN();
  summary.max_disturbance = certification.least_max_disturbance();
  return summary;
}

nlohmann::ordered_json certification_report(const PolarPartition& partition,
                                            const Certification& certification) {
  using nlohmann::ordered_json;
  const CertificationSummary summary = summarize_certification(certification);
  ordered_json failures = ordered_json::array();
  ordered_json::object_t margins = members(partition.num_regions());
  ordered_json::object_t disturbances = members(certification.robust() ? partition.num_regions() : 0);
  for (RegionId id = 0; id < partition.num_regions(); ++id) {
    const std::string region = partition.region_name(id);
    ordered_json::object_t per_label = members(kNumLabels);
    ordered_json::object_t disturbance_per_label = members(kNumLabels);
    for (Label label : kLabels) {
      const std::string name(label_name(label));
      const double margin = certification.margin(id, label);
      append(per_label, name, number_or_null(margin));
      if (certification.robust())
        append(disturbance_per_label, name, number_or_null(certification.max_disturbance(id, label)));
      if (!certification.available(id, label) && !std::isnan(margin))
        failures.push_back({{"region", region}, {"label", name}, {"margin", margin},
                            {"reason", certification.at(id, label).failure}});
    }
    append(margins, region, std::move(per_label));
    if (certification.robust()) append(disturbances, region, std::move(disturbance_per_label));
  }
  ordered_json report;
  report["regions"] = partition.num_regions();
  report["labels_available"] = summary.available;
  report["labels_failed"] = summary.failed;
  report["worst_margin"] = number_or_null(summary.worst_margin);
  // Only a scenario in real air has these keys: a nominal report stays as it was.
  if (certification.robust()) report["max_disturbance_mps"] = number_or_null(summary.max_disturbance);
  report["failures"] = std::move(failures);
  report["margins"] = std::move(margins);
  if (certification.robust()) report["max_disturbance_by_label"] = std::move(disturbances);
  return report;
}

}  // namespace abstraction
