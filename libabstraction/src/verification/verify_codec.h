#pragma once
// Counterexamples as bytes and back, every field exact (the optional wind and seeds
// included), for the verifier's all-gather over a process group. O(trace length).

#include "abstraction/verification/verifier.h"
#include "des/support/byte_codec.h"

namespace abstraction {

void put_counterexample(des::ByteWriter& writer, const Counterexample& example);
/// Throws std::runtime_error on bytes put_counterexample did not write.
Counterexample read_counterexample(des::ByteReader& reader);

}  // namespace abstraction
