#pragma once
// The machine-readable certification report (`des abstract --report`): per region and
// label, whether the label is offered, its worst margin and why it fails. O(regions).

#include <cstddef>

#include <nlohmann/json_fwd.hpp>

#include "abstraction/certification/certification.h"

namespace abstraction {

/// The report's counts: labels available and failed (structurally excluded ones are
/// neither), the least margin of an available label (NaN when none is) and, for a
/// robust certification, the least max_disturbance of one (NaN when none or nominal).
struct CertificationSummary {
  std::size_t available = 0, failed = 0;
  double worst_margin = 0;
  double max_disturbance = 0;
};
CertificationSummary summarize_certification(const Certification& certification);

/// {"regions", "labels_available", "labels_failed", "worst_margin" (the least margin of
/// an available label, m/s), "failures": [{"region", "label", "margin", "reason"}],
/// "margins": {"R_i_j": {"C0": margin or null, ...}}}. Structurally excluded labels
/// (Cr- in ring 1) are neither available nor failures; their margin is null. A robust
/// certification (a scenario in real air) adds "max_disturbance_mps" after
/// "worst_margin" (the least max_disturbance of an available label, null when none is)
/// and "max_disturbance_by_label" last ({"R_i_j": {"C0": m/s or null, ...}}).
nlohmann::ordered_json certification_report(const PolarPartition& partition,
                                            const Certification& certification);

}  // namespace abstraction
