// des_bench_write: times writing one large supervisor-like automaton atomically (format,
// write, fsync, rename), the last phase of `des synth -o`. By default 11.5 million
// anonymous states of out-degree 7 over 18 events, the size of transfer-line 9 3's
// supervisor, written in the compact JSON form. One JSON line per repetition; the
// cost is linear in the bytes written.
//
// usage: des_bench_write DIR [states [degree [repeats [json|gen]]]]

#include <chrono>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/core/automaton.h"
#include "des/io/automaton_io.h"
#include "supervisor_like.h"

namespace {

constexpr int kUsageError = 2;

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2 || argc > 6) {
      std::cerr << "usage: des_bench_write DIR [states [degree [repeats [json|gen]]]]\n";
      return kUsageError;
    }
    const std::filesystem::path dir = argv[1];
    const auto states = static_cast<des::StateId>(argc > 2 ? std::stoul(argv[2]) : 11'529'602);
    const auto degree = static_cast<unsigned>(argc > 3 ? std::stoul(argv[3]) : 7);
    const int repeats = argc > 4 ? std::stoi(argv[4]) : 3;
    const std::string format = argc > 5 ? argv[5] : "json";
    if (states == 0 || degree == 0 || repeats <= 0 || (format != "json" && format != "gen")) {
      std::cerr << "des_bench_write: states, degree and repeats must be positive, the "
                   "format json or gen\n";
      return kUsageError;
    }
    const des::Automaton automaton = des::bench::supervisor_like(states, degree);
    const std::filesystem::path path = dir / ("bench_write." + format);
    for (int r = 0; r < repeats; ++r) {
      const auto start = std::chrono::steady_clock::now();
      des::write_automaton_file(path.string(), automaton, {false});
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto bytes = std::filesystem::file_size(path);
      std::cout << nlohmann::json{{"phase", "write_" + format},
                                  {"states", automaton.num_states()},
                                  {"transitions", automaton.num_transitions()},
                                  {"bytes", bytes},
                                  {"seconds", seconds},
                                  {"mb_per_s", static_cast<double>(bytes) / seconds / 1e6}}
                       .dump()
                << std::endl;
      std::filesystem::remove(path);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "des_bench_write: " << e.what() << '\n';
    return 1;
  }
}
