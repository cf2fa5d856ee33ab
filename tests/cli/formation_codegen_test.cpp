// des codegen --formation: the generated on-board controller, compiled with the system's
// C compiler and formation_codegen_driver.c, must give at every sample of the paper's 60 s
// flight test the region, label and control (|du| <= 1e-12) of the library's simulation,
// and follow the library's detector, controller and actuator through region changes
// inside Theorem 3's smoothing interval, where a rotation is cut short by the next one.
// The flight test alone would not do: along its route the paper's tables agree at the
// shared vertices, so none of its switches rotates a value.

#include "cli/run_des.h"

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>

#include "abstraction/control/actuator.h"
#include "abstraction/control/controller.h"
#include "abstraction/control/detector.h"
#include "abstraction/model/formation_design.h"
#include "abstraction/model/formation_model.h"
#include "abstraction/model/scenario.h"
#include "abstraction/simulation/simulation.h"
#include "des/support/error.h"

using namespace des::cli_test;
using abstraction::Label;
using abstraction::RegionId;
using abstraction::Vec2;

namespace {

const std::string kPaper = DES_SOURCE_DIR "/specs/uav/paper_flight_test.json";
constexpr double kTolerance = 1e-12;

// What one formation_step call gives; status and label as the generated enumerations.
struct Output {
  int status = 0;
  RegionId region = 0;
  int label = 0;
  bool rotating = false;
  Vec2 u = Vec2::Zero();
};

struct Query {
  double t = 0;
  Vec2 x = Vec2::Zero();
  bool init = false;  // formation_init instead of a step
};

// `des codegen --formation SCENARIO`, compiled with the driver, in a directory of the
// build tree.
class GeneratedController {
 public:
  GeneratedController(const std::string& tag, const std::string& scenario)
      : dir_(tag, DES_BINARY_DIR) {
    run_ok({"codegen", "--formation", scenario, "--lang", "c", "-o", dir_ / "gen"});
  }
  std::string source(const std::string& name) const { return read_text(dir_ / ("gen/" + name)); }
  void replace_source(const std::string& name, const std::string& text) const {
    write_text(dir_ / ("gen/" + name), text);
  }

  // The driver's outputs for `queries`, one per step.
  std::vector<Output> run(const std::vector<Query>& queries) const {
    const std::string compiler = DES_C_COMPILER;
    INFO("the C compiler CMake found: '" << compiler << "'");
    REQUIRE(::access(compiler.c_str(), X_OK) == 0);
    const std::string gen = dir_ / "gen", driver = dir_ / "driver";
    // No contraction into fused multiply-adds, which would round differently from the
    // library's separate operations on a target that has them.
    const Run built =
        run_program(compiler.c_str(),
                    {"cc", "-std=c99", "-O2", "-ffp-contract=off", "-Wall", "-Wextra", "-Wpedantic",
                     "-Werror", "-fsanitize=undefined", "-fsanitize-undefined-trap-on-error", "-I",
                     gen, DES_SOURCE_DIR "/tests/cli/formation_codegen_driver.c",
                     gen + "/formation.c", gen + "/formation_loop.c", "-o", driver, "-lm"});
    INFO(describe(built));
    REQUIRE(built.code == 0);
    std::string input;
    std::size_t steps = 0;
    for (const Query& q : queries) {
      if (q.init) {
        input += "init\n";
        continue;
      }
      ++steps;
      char line[128];
      std::snprintf(line, sizeof line, "%a %a %a\n", q.t, q.x.x(), q.x.y());
      input += line;
    }
    const Run ran = run_program(driver.c_str(), {"driver", dir_.put("queries.txt", input)});
    REQUIRE(ran.code == 0);
    std::vector<Output> outputs;
    std::istringstream lines(ran.out);
    for (std::string line; std::getline(lines, line);) {
      Output o;
      char* at = line.data();
      o.status = static_cast<int>(std::strtol(at, &at, 10));
      o.region = static_cast<RegionId>(std::strtoul(at, &at, 10));
      o.label = static_cast<int>(std::strtol(at, &at, 10));
      o.rotating = std::strtol(at, &at, 10) != 0;
      const double ux = std::strtod(at, &at);
      o.u = Vec2(ux, std::strtod(at, &at));
      outputs.push_back(o);
    }
    REQUIRE(outputs.size() == steps);
    return outputs;
  }

 private:
  ScratchDir dir_;
};

// A point well inside `region`, at local coordinates (lambda_r, lambda_theta).
Vec2 point_in(const abstraction::PolarPartition& partition, RegionId region, double lambda_r,
              double lambda_theta) {
  const abstraction::RegionIndex at = partition.index(region);
  const double r = partition.radius(at.ring) + lambda_r * partition.ring_width();
  const double theta = partition.angle(at.sector) + lambda_theta * partition.sector_width();
  return r * Vec2(std::cos(theta), std::sin(theta));
}

// The library's on-board loop as simulate drives it: on a call in a new region the
// detector's events go to the controller and its label to the actuator; then control().
// Statuses are the generated code's (0 running, 2 event rejected, 3 no label).
class LibraryController {
 public:
  LibraryController(const abstraction::FormationModel& model, const des::Automaton& supervisor)
      : model_(model),
        detector_(model),
        controller_(model.plant(), supervisor),
        actuator_(model.partition(), model.scenario().tables,
                  {model.scenario().transition_time, true}) {}

  Output step(double t, const Vec2& x) {
    Output out;
    if (status_ == 0) {
      const std::optional<RegionId> region = model_.partition().locate(x);
      if (!started_ || region != actuator_.region()) enter(region, t);
    }
    out.status = status_;
    out.region =
        started_ ? actuator_.region() : static_cast<RegionId>(model_.partition().num_regions());
    out.label = started_ ? static_cast<int>(actuator_.label()) : abstraction::kNumLabels;
    out.rotating = started_ && actuator_.rotating(t);
    if (status_ == 0) out.u = actuator_.control(x, t);
    return out;
  }
  const abstraction::Actuator& actuator() const { return actuator_; }

 private:
  void enter(std::optional<RegionId> region, double t) {
    try {
      for (des::EventId event : detector_.events(region)) controller_.observe(event);
    } catch (const des::ModelError&) {
      status_ = 2;
      return;
    }
    const std::optional<Label> label = controller_.decide();
    if (!label || !region) {
      status_ = 3;
      return;
    }
    if (started_) {
      actuator_.switch_to(*region, *label, t);
    } else {
      actuator_.start(*region, *label, t);
      started_ = true;
    }
  }

  const abstraction::FormationModel& model_;
  abstraction::Detector detector_;
  abstraction::Controller controller_;
  abstraction::Actuator actuator_;
  bool started_ = false;
  int status_ = 0;
};

struct FlightComparison {
  std::size_t samples = 0, switches = 0, mismatches = 0;
  std::string first_mismatch;
};

// The paper's flight test, simulated by the library, replayed on the generated code:
// every sample, and at each crossing time a call in the region entered, so that the
// generated controller switches when the simulation does.
FlightComparison compare_flight(const GeneratedController& generated,
                                const abstraction::FormationModel& model,
                                const abstraction::SimulationResult& result) {
  const abstraction::PolarPartition& partition = model.partition();
  std::vector<Query> queries;
  std::vector<std::ptrdiff_t> sample_of;  // per query: its sample, or -1 - its switch
  std::size_t next_switch = 1;            // the first is applied at the first sample
  for (std::size_t k = 0; k < result.samples.size(); ++k) {
    const abstraction::Sample& s = result.samples[k];
    for (; next_switch < result.switches.size() && result.switches[next_switch].t <= s.t;
         ++next_switch) {
      const abstraction::LabelSwitch& w = result.switches[next_switch];
      queries.push_back({w.t, point_in(partition, w.region, 0.5, 0.5)});
      sample_of.push_back(-1 - static_cast<std::ptrdiff_t>(next_switch));
    }
    queries.push_back({s.t, s.relative});
    sample_of.push_back(static_cast<std::ptrdiff_t>(k));
  }
  const std::vector<Output> outputs = generated.run(queries);
  FlightComparison c;
  const auto mismatch = [&](const std::string& what) {
    if (c.mismatches++ == 0) c.first_mismatch = what;
  };
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const Output& o = outputs[q];
    const std::string at = "t = " + std::to_string(queries[q].t) + ": ";
    if (o.status != 0) {
      mismatch(at + "generated status " + std::to_string(o.status));
      continue;
    }
    if (sample_of[q] < 0) {
      const abstraction::LabelSwitch& w =
          result.switches[static_cast<std::size_t>(-1 - sample_of[q])];
      ++c.switches;
      if (o.region != w.region || o.label != static_cast<int>(w.label))
        mismatch(at + "switch to " + partition.region_name(o.region) + ", library " +
                 partition.region_name(w.region));
      continue;
    }
    const abstraction::Sample& s = result.samples[static_cast<std::size_t>(sample_of[q])];
    ++c.samples;
    if (!s.region || o.region != *s.region) mismatch(at + "region " + std::to_string(o.region));
    if (o.label != static_cast<int>(s.label)) mismatch(at + "label " + std::to_string(o.label));
    if (!((o.u - s.u).cwiseAbs().maxCoeff() <= kTolerance))
      mismatch(at + "|du| = " + std::to_string((o.u - s.u).cwiseAbs().maxCoeff()));
  }
  return c;
}

struct Paper {
  abstraction::FormationModel model{abstraction::read_scenario_file(kPaper)};
  des::Automaton supervisor = abstraction::design_supervisor(model).supervisor;
  abstraction::SimulationResult smoothed() const {
    abstraction::Controller controller(model.plant(), supervisor);
    return abstraction::simulate(model, controller, model.scenario().follower_start,
                                 abstraction::simulation_options(model.scenario()));
  }
};

}  // namespace

TEST_CASE("codegen --formation: the 60 s flight test, sample by sample, as the library flies it") {
  const Paper paper;
  const abstraction::SimulationResult result = paper.smoothed();
  REQUIRE(result.status == abstraction::SimulationStatus::completed);
  REQUIRE(result.samples.size() == 6001);
  REQUIRE(result.switches.size() >= 4);
  const GeneratedController generated("formation_flight", kPaper);
  const FlightComparison c = compare_flight(generated, paper.model, result);
  INFO(c.first_mismatch);
  CHECK(c.mismatches == 0);
  // Every sample and every switch was compared.
  CHECK(c.samples == result.samples.size());
  CHECK(c.switches == result.switches.size() - 1);
}

TEST_CASE("codegen --formation: the comparison finds a ring width one part in 10^9 off") {
  const Paper paper;
  const abstraction::SimulationResult result = paper.smoothed();
  const GeneratedController generated("formation_tampered", kPaper);
  const std::string text = generated.source("formation.c");
  const std::string line = "formation_ring_width = ";
  const std::size_t at = text.find(line);
  REQUIRE(at != std::string::npos);
  const std::size_t end = text.find(';', at);
  const double width = std::stod(text.substr(at + line.size(), end - at - line.size()));
  REQUIRE(width == paper.model.partition().ring_width());
  char changed[40];
  std::snprintf(changed, sizeof changed, "%.17g", width * (1 + 1e-9));
  generated.replace_source("formation.c",
                           text.substr(0, at + line.size()) + changed + text.substr(end));
  const FlightComparison c = compare_flight(generated, paper.model, result);
  CHECK(c.mismatches > 0);
  CHECK(c.samples == result.samples.size());
}

TEST_CASE("codegen --formation: region changes inside the smoothing interval match the library") {
  const Paper paper;
  const abstraction::PolarPartition& partition = paper.model.partition();
  const double transition = paper.model.scenario().transition_time;
  REQUIRE(transition > 0);
  // From the middle of every region, follow the labels decided: every 0.4 Delta t the
  // follower enters the region across the exit edge, so a switch where the label turns
  // starts from values still rotating; in between, calls at random points and times of
  // the region sample the interpolation and the rotation. In the target ring (C0) the
  // walk jumps to a far region, which the abstraction rules out, and must stop.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  std::vector<Query> queries;
  std::vector<Output> expected;
  std::size_t switches_while_rotating = 0, rotating_calls = 0, obstacle_starts = 0;
  std::array<std::size_t, 4> stops{};  // by status
  for (RegionId start = 0; start < partition.num_regions(); ++start) {
    LibraryController library(paper.model, paper.supervisor);
    const auto call = [&](double t, const Vec2& x) {
      queries.push_back({t, x});
      expected.push_back(library.step(t, x));
      return expected.back();
    };
    queries.push_back({0, Vec2::Zero(), true});
    double t = 0;
    Output now = call(t, point_in(partition, start, 0.5, 0.5));
    obstacle_starts += now.status == 0 && paper.model.obstacle(start);
    for (int changes = 0; now.status == 0 && changes < 40; ++changes) {
      for (int k = 0; k < 8; ++k) {
        t += 0.05 * transition * unit(rng);
        rotating_calls += call(t, point_in(partition, now.region, unit(rng), unit(rng))).rotating;
      }
      const std::optional<abstraction::Edge> exit =
          abstraction::exit_edge(static_cast<Label>(now.label));
      const std::optional<RegionId> next =
          exit ? partition.neighbour(now.region, *exit)
               : std::optional<RegionId>((now.region + partition.num_regions() / 2) %
                                         partition.num_regions());
      t += 0.4 * transition * unit(rng);
      switches_while_rotating += library.actuator().rotating(t);
      now = call(t, next ? point_in(partition, *next, unit(rng), unit(rng))
                         : Vec2(2 * partition.horizon(), 0));
    }
    ++stops[now.status];
  }
  // A first call beyond the horizon: d_out before any region.
  {
    LibraryController library(paper.model, paper.supervisor);
    queries.push_back({0, Vec2::Zero(), true});
    queries.push_back({0, Vec2(2 * partition.horizon(), 0)});
    expected.push_back(library.step(0, queries.back().x));
    ++stops[expected.back().status];
  }
  CHECK(switches_while_rotating >= 3);
  CHECK(rotating_calls >= 20);
  CHECK(obstacle_starts > 0);  // d_i_j, then Ob, then a label
  // Every walk ends rejected: by a jump the abstraction rules out, or by d_out on the
  // first call, which the closed loop's initial state does not allow.
  INFO("stops: running " << stops[0] << ", rejected " << stops[2] << ", no label " << stops[3]);
  CHECK(stops[2] == partition.num_regions() + 1);

  const GeneratedController generated("formation_smoothing", kPaper);
  const std::vector<Output> got = generated.run(queries);
  REQUIRE(got.size() == expected.size());
  std::size_t mismatches = 0;
  for (std::size_t q = 0; q < got.size(); ++q) {
    const bool same = got[q].status == expected[q].status && got[q].region == expected[q].region &&
                      got[q].label == expected[q].label &&
                      got[q].rotating == expected[q].rotating &&
                      (got[q].u - expected[q].u).cwiseAbs().maxCoeff() <= kTolerance;
    if (!same && mismatches++ == 0) {
      INFO("call " << q << ": generated status " << got[q].status << " region " << got[q].region
                   << " label " << got[q].label << " u " << got[q].u.transpose()
                   << "; library status " << expected[q].status << " region " << expected[q].region
                   << " label " << expected[q].label << " u " << expected[q].u.transpose());
      CHECK(same);
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("codegen --formation: bad requests are refused and nothing is written") {
  ScratchDir dir("formation_codegen_errors", DES_BINARY_DIR);
  const Run st = run_des({"codegen", "--formation", kPaper, "--lang", "st", "-o", dir / "out"});
  INFO(describe(st));
  CHECK(st.code == 2);
  CHECK(st.out.empty());
  CHECK_THAT(st.err,
             Catch::StartsWith("des: error: --lang: 'st' is not available with --formation"));
  const std::string broken = dir.put("broken.json", R"({"name": "b", "Rm": -1})");
  const Run bad = run_des({"codegen", "--formation", broken, "--lang", "c", "-o", dir / "out"});
  INFO(describe(bad));
  CHECK(bad.code == 2);
  CHECK(bad.out.empty());
  CHECK_THAT(bad.err, Catch::StartsWith("des: error: " + broken + ": "));
  const Run both =
      run_des({"codegen", kMachine1, "--formation", kPaper, "--lang", "c", "-o", dir / "out"});
  CHECK(both.code == 2);
  const Run named =
      run_des({"codegen", "--formation", kPaper, "--name", "x", "--lang", "c", "-o", dir / "out"});
  CHECK(named.code == 2);
  const Run neither = run_des({"codegen", "--lang", "c", "-o", dir / "out"});
  CHECK(neither.code == 2);
  CHECK(dir.entries() == std::vector<std::string>{"broken.json"});
  // A directory with other files is refused as for supervisors, and left as it was.
  dir.put("mine/notes.txt", "mine\n");
  require_input_error(
      run_des({"codegen", "--formation", kPaper, "--lang", "c", "-o", dir / "mine"}), dir / "mine",
      "", "holds 'notes.txt'");
  CHECK(directory_entries(dir / "mine") == std::vector<std::string>{"notes.txt"});
  // A directory of an earlier generation is regenerated in place.
  run_ok({"codegen", "--formation", kPaper, "--lang", "c", "-o", dir / "again"});
  const Run again = run_ok({"codegen", "--formation", kPaper, "--lang", "c", "-o", dir / "again"});
  CHECK(again.out == dir / "again/formation_loop.h\n" + dir / "again/formation_loop.c\n" +
                         dir / "again/formation.h\n" + dir / "again/formation.c\n");
  const Run format = run_des(
      {"codegen", "--formation", kPaper, "--format", "json", "--lang", "c", "-o", dir / "out"});
  CHECK(format.code == 2);
  CHECK_FALSE(fs::exists(dir / "out"));
}
