// des_bench_generate: writes scalable synthesis problems (component automata as JSON plus
// a problem.json naming them): Wonham's transfer line of machines and buffers generalised
// to N machines, Dijkstra's dining philosophers, and users of a shared resource.
// O(N * K) output; docs/benchmarks.md gives the closed forms of their supervisors.

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/core/automaton.h"
#include "des/io/automaton_io.h"
#include "des/support/atomic_write.h"
#include "families.h"

namespace {

namespace fs = std::filesystem;
using des::Automaton;
using des::StateId;
using des::bench::Problem;

constexpr int kUsageError = 2;
// Components with more states are written in the compact form.
constexpr StateId kNamedStatesLimit = 1000;

nlohmann::json write_components(const std::vector<Automaton>& components, const fs::path& dir) {
  nlohmann::json names = nlohmann::json::array();
  for (const Automaton& a : components) {
    des::JsonWriteOptions options;
    options.state_names = a.num_states() <= kNamedStatesLimit;
    des::write_automaton_file((dir / (a.name() + ".json")).string(), a, options);
    names.push_back(a.name() + ".json");
  }
  return names;
}

void write_problem(const Problem& p, const fs::path& dir) {
  fs::create_directories(dir);
  const nlohmann::json problem = {{"name", p.name},
                                  {"plant", write_components(p.plants, dir)},
                                  {"spec", write_components(p.specs, dir)}};
  des::write_file_atomically((dir / "problem.json").string(),
                             [&](std::ostream& out) { out << problem.dump(2) << '\n'; });
}

int usage() {
  std::cerr << "usage: des_bench_generate FAMILY OUTDIR PARAMS\n"
               "  transfer-line N K     N >= 2 machines, N-1 buffers of capacity K >= 1\n"
               "  philosophers N        N >= 2 philosophers and forks\n"
               "  shared-resource N K   N >= 1 users, resource of capacity K >= 1\n";
  return kUsageError;
}

/// A positive integer argument of at most 10^6, or 0 when it is not one.
unsigned positive(const char* text) {
  char* end = nullptr;
  const unsigned long value = std::strtoul(text, &end, 10);
  if (*text < '0' || *text > '9' || *end != '\0' || value > 1000000) return 0;
  return static_cast<unsigned>(value);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) return usage();
  const std::string family = argv[1];
  const fs::path dir = argv[2];
  std::vector<unsigned> params;
  for (int i = 3; i < argc; ++i) params.push_back(positive(argv[i]));
  for (unsigned v : params)
    if (v == 0) return usage();
  try {
    if (family == "transfer-line" && params.size() == 2 && params[0] >= 2)
      write_problem(des::bench::transfer_line(params[0], params[1]), dir);
    else if (family == "philosophers" && params.size() == 1 && params[0] >= 2)
      write_problem(des::bench::philosophers(params[0]), dir);
    else if (family == "shared-resource" && params.size() == 2)
      write_problem(des::bench::shared_resource(params[0], params[1]), dir);
    else
      return usage();
  } catch (const std::exception& e) {
    std::cerr << "des_bench_generate: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
