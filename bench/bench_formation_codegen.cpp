// des_bench_formation_codegen: the on-board controller that des codegen --formation
// generates for a scenario (default the paper's flight test), compiled with -O2, timed
// call by call on walks that start in every region and follow the decided labels,
// entering the next region every 0.4 Delta t so that switches cut rotations short, with
// eight calls at random points in between. Each call is timed as the mean of R repeats
// from a copy of the state before it (the copy's cost included), the fastest of 5 such
// batches, and the 64 dearest once more with 20 batches, so that the maximum over the
// calls is the worst case of the paths the walks take rather than a slow spell of a
// shared machine. Prints one JSON line.
//
// usage: des_bench_formation_codegen DIR [scenario [repeats]]   (DIR must not exist)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "abstraction/codegen/formation_codegen.h"
#include "abstraction/model/formation_design.h"
#include "abstraction/model/scenario.h"

namespace {

constexpr int kUsageError = 2;

// The walk of the header comment; DR, DTHETA and DELTA_T are defined on the command line.
const char* const kTimingMain = R"(#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "formation.h"

#define MAX_CALLS 100000
#define RETIMED 64

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static uint64_t x = 88172645463325252ull;
static double unit(void) {
  x ^= x << 13; x ^= x >> 7; x ^= x << 17;
  return 0.02 + 0.96 * (double)(x >> 11) / 9007199254740992.0;
}

/* Every call of the walks: the state before it, its arguments, its kind (0 within a
   region, 1 a region change, 2 a change while a rotation runs) and its cost. */
static formation_state before[MAX_CALLS];
static double call_t[MAX_CALLS], call_x[MAX_CALLS], call_y[MAX_CALLS], cost[MAX_CALLS];
static int kind[MAX_CALLS];
static unsigned long calls, repeats;
static double sink;

static formation_status record(formation_state* state, double t, uint32_t region, double lr,
                               double lt) {
  const double r = ((double)(region / FORMATION_NUM_SECTORS) + lr) * DR;
  const double theta = ((double)(region % FORMATION_NUM_SECTORS) + lt) * DTHETA;
  double ux, uy;
  if (calls == MAX_CALLS) exit(3);
  before[calls] = *state;
  call_t[calls] = t;
  call_x[calls] = r * cos(theta);
  call_y[calls] = r * sin(theta);
  kind[calls] = region == state->region ? 0 : formation_rotating(state, t) ? 2 : 1;
  ++calls;
  return formation_step(state, t, r * cos(theta), r * sin(theta), &ux, &uy);
}

/* The mean of `repeats` calls from a copy of the state before call i, the fastest of
   `batches` such batches: a batch the scheduler interrupted says nothing of the call. */
static double time_call(unsigned long i, int batches) {
  double best = 1e300, ux, uy;
  int batch;
  for (batch = 0; batch < batches; ++batch) {
    const double start = now();
    double ns;
    unsigned long k;
    for (k = 0; k < repeats; ++k) {
      formation_state copy = before[i];
      formation_step(&copy, call_t[i], call_x[i], call_y[i], &ux, &uy);
      sink += ux;
    }
    ns = (now() - start) / (double)repeats;
    if (ns < best) best = ns;
  }
  return best;
}

static void walk(void) {
  formation_state state;
  uint32_t start;
  for (start = 0; start < FORMATION_NUM_REGIONS; ++start) {
    double t = 0;
    int changes, k;
    formation_init(&state);
    if (record(&state, t, start, 0.5, 0.5) != FORMATION_RUNNING) continue;
    for (changes = 0; changes < 40; ++changes) {
      int ring = (int)(state.region / FORMATION_NUM_SECTORS);
      int sector = (int)(state.region % FORMATION_NUM_SECTORS);
      for (k = 0; k < 8; ++k) {
        t += 0.05 * DELTA_T * unit();
        record(&state, t, state.region, unit(), unit());
      }
      switch (state.label) {
        case FORMATION_LABEL_CR_PLUS: ++ring; break;
        case FORMATION_LABEL_CR_MINUS: --ring; break;
        case FORMATION_LABEL_CTHETA_PLUS: sector = (sector + 1) % FORMATION_NUM_SECTORS; break;
        case FORMATION_LABEL_CTHETA_MINUS:
          sector = (sector + FORMATION_NUM_SECTORS - 1) % FORMATION_NUM_SECTORS;
          break;
        default: ring = -1;
      }
      if (ring < 0 || ring >= FORMATION_NUM_RINGS) break;
      t += 0.4 * DELTA_T * unit();
      if (record(&state, t, (uint32_t)(ring * FORMATION_NUM_SECTORS + sector), unit(), unit()) !=
          FORMATION_RUNNING)
        break;
    }
  }
}

int main(int argc, char** argv) {
  unsigned long i, count[3] = {0, 0, 0};
  double total = 0, worst[3] = {0, 0, 0};
  int round;
  (void)argc;
  repeats = strtoul(argv[1], NULL, 10);
  walk();
  for (i = 0; i < calls; ++i) cost[i] = time_call(i, 5);
  /* The dearest calls once more, 20 batches each, so that a slow spell of the shared
     machine does not pass for the worst case. */
  for (round = 0; round < RETIMED; ++round) {
    unsigned long j, top = 0;
    for (j = 1; j < calls; ++j)
      if (cost[j] > cost[top]) top = j;
    cost[top] = -time_call(top, 20);
  }
  for (i = 0; i < calls; ++i) {
    if (cost[i] < 0) cost[i] = -cost[i];
    total += cost[i];
    ++count[kind[i]];
    if (cost[i] > worst[kind[i]]) worst[kind[i]] = cost[i];
  }
  printf("%lu %lu %lu %.2f %.2f %.2f %.2f %g\n", calls, count[1] + count[2], count[2],
         total / (double)calls, worst[0], worst[1], worst[2], sink);
  return 0;
}
)";

std::string c_double(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2 || argc > 4) {
      std::cerr << "usage: des_bench_formation_codegen DIR [scenario [repeats]]\n";
      return kUsageError;
    }
    const std::filesystem::path dir = argv[1];
    const std::string scenario =
        argc > 2 ? argv[2] : DES_SOURCE_DIR "/specs/uav/paper_flight_test.json";
    const unsigned long repeats = argc > 3 ? std::stoul(argv[3]) : 200;
    const abstraction::FormationModel model(abstraction::read_scenario_file(scenario));
    const des::Automaton supervisor = abstraction::design_supervisor(model).supervisor;

    const auto start = std::chrono::steady_clock::now();
    const std::vector<des::GeneratedFile> files =
        abstraction::generate_formation_c(model, supervisor);
    const double generate_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    des::write_generated_files(dir.string(), files);
    std::ofstream((dir / "main.c").string()) << kTimingMain;

    const std::string program = (dir / "bench_main").string();
    const std::string compile = std::string(DES_C_COMPILER) + " -std=c99 -O2 -ffp-contract=off -I" +
                                dir.string() + " -DDR=" + c_double(model.partition().ring_width()) +
                                " -DDTHETA=" + c_double(model.partition().sector_width()) +
                                " -DDELTA_T=" + c_double(model.scenario().transition_time) + " " +
                                (dir / "main.c").string() + " " + (dir / "formation.c").string() +
                                " " + (dir / "formation_loop.c").string() + " -o " + program +
                                " -lm";
    if (std::system(compile.c_str()) != 0) throw std::runtime_error("cannot compile: " + compile);
    const std::string output = (dir / "timing.txt").string();
    if (std::system((program + " " + std::to_string(repeats) + " > " + output).c_str()) != 0)
      throw std::runtime_error("the timing program failed");
    unsigned long calls = 0, switches = 0, rotating_switches = 0;
    double mean_ns = 0, worst_change_ns = 0, worst_cut_ns = 0, worst_in_region_ns = 0;
    std::ifstream(output) >> calls >> switches >> rotating_switches >> mean_ns >>
        worst_in_region_ns >> worst_change_ns >> worst_cut_ns;
    const double worst_ns = std::max({worst_in_region_ns, worst_change_ns, worst_cut_ns});
    std::cout << nlohmann::json{{"scenario", model.scenario().name},
                                {"generate_ms", generate_ms},
                                {"source_bytes",
                                 std::filesystem::file_size(dir / "formation.c") +
                                     std::filesystem::file_size(dir / "formation_loop.c")},
                                {"calls", calls},
                                {"region_changes", switches},
                                {"changes_while_rotating", rotating_switches},
                                {"repeats", repeats},
                                {"mean_step_ns", mean_ns},
                                {"worst_step_ns", worst_ns},
                                {"worst_change_ns", worst_change_ns},
                                {"worst_change_while_rotating_ns", worst_cut_ns},
                                {"worst_in_region_ns", worst_in_region_ns}}
                     .dump()
              << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "des_bench_formation_codegen: " << e.what() << '\n';
    return 1;
  }
}
