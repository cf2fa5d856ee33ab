// des_bench_codegen: the C that des codegen generates for a supervisor-like automaton
// (by default 10^5 states of out-degree 7 over 18 events), compiled with -O2 and timed
// in a random walk: ns per step() call, the events drawn uniformly so that most are
// rejected, as most of a controller's requests are not; and ns per is_enabled().
// Prints one JSON line with the generation time and sizes too.
//
// usage: des_bench_codegen DIR [states [degree [steps]]]   (DIR must not exist)

#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "des/codegen/codegen.h"
#include "supervisor_like.h"

namespace {

constexpr int kUsageError = 2;

// xorshift keeps the driver's own cost to a few cycles per call, next to the step's.
const char* const kTimingMain = R"(#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "bench.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

int main(int argc, char** argv) {
  const unsigned long steps = strtoul(argv[1], NULL, 10);
  bench_state state;
  unsigned long accepted = 0, enabled = 0, i;
  uint64_t x = 88172645463325252ull;
  double start, step_ns, enabled_ns;
  (void)argc;
  bench_init(&state);
  start = now();
  for (i = 0; i < steps; ++i) {
    x ^= x << 13; x ^= x >> 7; x ^= x << 17;
    accepted += bench_step(&state, (bench_event)(x % bench_NUM_EVENTS));
  }
  step_ns = (now() - start) / (double)steps;
  start = now();
  for (i = 0; i < steps; ++i) {
    x ^= x << 13; x ^= x >> 7; x ^= x << 17;
    enabled += bench_is_enabled(&state, (bench_event)(x % bench_NUM_EVENTS));
  }
  enabled_ns = (now() - start) / (double)steps;
  printf("%.2f %.2f %.4f %lu\n", step_ns, enabled_ns, (double)accepted / (double)steps,
         enabled + (unsigned long)state.current);
  return 0;
}
)";

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2 || argc > 5) {
      std::cerr << "usage: des_bench_codegen DIR [states [degree [steps]]]\n";
      return kUsageError;
    }
    const std::filesystem::path dir = argv[1];
    const auto states = static_cast<des::StateId>(argc > 2 ? std::stoul(argv[2]) : 100'000);
    const auto degree = static_cast<unsigned>(argc > 3 ? std::stoul(argv[3]) : 7);
    const unsigned long steps = argc > 4 ? std::stoul(argv[4]) : 100'000'000;
    const des::Automaton automaton = des::bench::supervisor_like(states, degree);

    const auto start = std::chrono::steady_clock::now();
    const std::vector<des::GeneratedFile> files = des::generate_c(automaton, "bench");
    const double generate_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    des::write_generated_files(dir.string(), files);
    std::ofstream((dir / "main.c").string()) << kTimingMain;

    const std::string program = (dir / "bench_main").string();
    const std::string compile = std::string(DES_C_COMPILER) + " -std=c99 -O2 -I" + dir.string() +
                                " " + (dir / "main.c").string() + " " + (dir / "bench.c").string() +
                                " -o " + program;
    if (std::system(compile.c_str()) != 0) throw std::runtime_error("cannot compile: " + compile);
    const std::string output = (dir / "timing.txt").string();
    if (std::system((program + " " + std::to_string(steps) + " > " + output).c_str()) != 0)
      throw std::runtime_error("the timing program failed");
    double step_ns = 0, enabled_ns = 0, accepted = 0;
    std::ifstream(output) >> step_ns >> enabled_ns >> accepted;
    std::cout << nlohmann::json{{"states", automaton.num_states()},
                                {"transitions", automaton.num_transitions()},
                                {"generate_ms", generate_ms},
                                {"source_bytes", std::filesystem::file_size(dir / "bench.c")},
                                {"header_bytes", std::filesystem::file_size(dir / "bench.h")},
                                {"step_ns", step_ns},
                                {"is_enabled_ns", enabled_ns},
                                {"accepted_fraction", accepted}}
                     .dump()
              << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "des_bench_codegen: " << e.what() << '\n';
    return 1;
  }
}
