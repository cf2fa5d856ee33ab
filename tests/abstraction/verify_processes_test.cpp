// The verifier spread over a process group: counterexamples survive their byte form
// exactly (optional fields, infinities, NaNs), and ranks simulated by threads of one
// process, meeting in an in-memory all-gather, each end with the result one process
// computes alone; a gather that loses a rank's bytes is refused, not merged.

#include <catch2/catch.hpp>

#include <condition_variable>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "abstraction/model/formation_design.h"
#include "abstraction/model/scenario.h"
#include "abstraction/thread_world.h"
#include "abstraction/verification/verifier.h"
#include "verification/verify_codec.h"

using namespace abstraction;

namespace {

// verify() on every rank of `world`.
std::vector<VerifyResult> verify_on_all(ThreadWorld& world, const FormationModel& model,
                                        const des::Automaton& supervisor,
                                        const VerifyOptions& options) {
  return world.on_all([&](const des::ProcessGroup& rank) {
    VerifyOptions mine = options;
    mine.processes = &rank;
    return verify(model, &supervisor, mine);
  });
}

std::uint64_t bits(double value) {
  std::uint64_t word;
  std::memcpy(&word, &value, sizeof word);
  return word;
}

void require_same(const Counterexample& a, const Counterexample& b) {
  CHECK(a.check == b.check);
  CHECK(a.region == b.region);
  CHECK(a.label == b.label);
  CHECK(a.index == b.index);
  CHECK(bits(a.initial.x()) == bits(b.initial.x()));
  CHECK(bits(a.initial.y()) == bits(b.initial.y()));
  CHECK(a.trace == b.trace);
  CHECK(a.reason == b.reason);
  REQUIRE(a.wind.has_value() == b.wind.has_value());
  if (a.wind) {
    CHECK(bits(a.wind->x()) == bits(b.wind->x()));
    CHECK(bits(a.wind->y()) == bits(b.wind->y()));
  }
  CHECK(a.wind_direction == b.wind_direction);
  CHECK(a.realisation_seed == b.realisation_seed);
  CHECK(a.noise_seed == b.noise_seed);
}

struct Setup {
  FormationModel model;
  des::Automaton supervisor;
  VerifyOptions options;
};

// W = 0.8 m/s with every label kept: region counterexamples name their wind, and
// closed-loop ones their seeds.
Setup too_windy() {
  ModelOptions model_options;
  model_options.assume_certified = true;
  Setup setup{FormationModel(read_scenario_file(std::string(DES_SOURCE_DIR) +
                                                "/specs/uav/broken_too_windy.json"),
                             model_options),
              {},
              {}};
  setup.supervisor = design_supervisor(setup.model).supervisor;
  // Few samples, two wind directions and two air flights per label: every kind of
  // counterexample still appears, at a fraction of the work under the sanitizers.
  setup.options.samples = 6;
  setup.options.wind_directions = 2;
  setup.options.air_samples = 2;
  setup.options.seed = 3;
  setup.options.threads = 2;
  return setup;
}

}  // namespace

TEST_CASE("counterexamples return from their bytes exactly", "[verifier][processes]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Counterexample> examples(4);
  examples[0].trace = {"d_1_1", "C0"};
  examples[0].reason = "plain";
  examples[0].initial = Vec2(0.1, -0.0);
  examples[1] = {Check::region, 7, Label::Cr_plus, 12, Vec2(inf, nan), {"d_2_3", "Cr+", ""},
                 std::string("with \0 inside", 13), Vec2(-inf, 4.9e-324), 5, std::nullopt,
                 std::nullopt};
  examples[2] = {Check::closed_loop, 0xFFFFFFFEu, Label::Ctheta_minus, ~0ull,
                 Vec2(-1e300, 1e-300), {}, "", std::nullopt, 0, 0ull, ~0ull};
  examples[3] = {Check::finite_exit, 3, Label::Ctheta_plus, 0, Vec2::Zero(), {"x"}, "seed only",
                 std::nullopt, 0, 42ull, std::nullopt};
  des::ByteWriter writer;
  for (const Counterexample& example : examples) put_counterexample(writer, example);
  des::ByteReader reader(writer.bytes());
  for (const Counterexample& example : examples) {
    const Counterexample back = read_counterexample(reader);
    require_same(back, example);
  }
  CHECK_NOTHROW(reader.finish());
  // A cut anywhere is refused.
  for (std::size_t cut : {std::size_t{0}, std::size_t{9}, writer.bytes().size() / 2}) {
    des::ByteReader part(std::string_view(writer.bytes()).substr(0, cut));
    CHECK_THROWS_AS(
        [&] {
          for (std::size_t k = 0; k < examples.size(); ++k) read_counterexample(part);
        }(),
        std::runtime_error);
  }
}

TEST_CASE("every rank of a group gets the result of one process", "[verifier][processes]") {
  const Setup setup = too_windy();
  const VerifyResult alone = verify(setup.model, &setup.supervisor, setup.options);
  bool wind = false, seeds = false;
  for (const Counterexample& c : alone.counterexamples) {
    wind = wind || c.wind.has_value();
    seeds = seeds || c.realisation_seed.has_value();
  }
  // Both kinds of optional field travel.
  REQUIRE(wind);
  REQUIRE(seeds);
  const std::string expected = verify_report(setup.model, setup.options, alone).dump();
  for (unsigned size : {2u, 3u}) {
    ThreadWorld world(size);
    const std::vector<VerifyResult> results =
        verify_on_all(world, setup.model, setup.supervisor, setup.options);
    for (unsigned r = 0; r < size; ++r) {
      INFO("rank " << r << " of " << size);
      const VerifyResult& result = results[r];
      CHECK(verify_report(setup.model, setup.options, result).dump() == expected);
      CHECK(verdict(result) == verdict(alone));
      REQUIRE(result.counterexamples.size() == alone.counterexamples.size());
      for (std::size_t k = 0; k < alone.counterexamples.size(); ++k)
        require_same(result.counterexamples[k], alone.counterexamples[k]);
    }
  }
}

TEST_CASE("a gather that loses a rank's results is refused", "[verifier][processes]") {
  const Setup setup = too_windy();
  ThreadWorld world(2, 1u);
  CHECK_THROWS_WITH(verify_on_all(world, setup.model, setup.supervisor, setup.options),
                    Catch::Contains("byte string"));
}
