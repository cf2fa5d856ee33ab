// des_bench_attractor: times the attractor ranks of the benchmark families' supervisors,
// explicitly (attractor_ranks on the explicit supervisor, when it has at most 10^7
// states) and symbolically (symbolic_attractor over the guards), and of their plain
// products. One JSON line per problem and kind; the symbolic cost follows the number of
// layers times the BDD sizes, the explicit one the transitions.
//
// usage: des_bench_attractor [line N K | philosophers N | resource N K]...

#include <chrono>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/symbolic/symbolic_attractor.h"
#include "des/symbolic/symbolic_supcon.h"
#include "des/synthesis/attractor.h"
#include "families.h"

namespace {

constexpr int kUsageError = 2;


double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json ranks_json(const des::SymbolicRanks& r, double seconds) {
  return {{"seconds", seconds},
          {"layers", r.layers.size()},
          {"initial_rank", r.initial_rank ? nlohmann::json(*r.initial_rank) : nlohmann::json()},
          {"states", r.reachable_states},
          {"ranked", r.ranked_states},
          {"diagram_nodes", r.diagram.nodes.size()},
          {"bdd_nodes_peak", r.bdd_nodes_peak}};
}

void run(const des::bench::Problem& p) {
  std::vector<const des::Automaton*> components = pointers(p.plants);
  for (const des::Automaton& a : p.specs) components.push_back(&a);
  des::SymbolicSupconOptions options;
  options.explicit_states = 10'000'000;
  options.naming = des::StateNaming::never;
  auto start = std::chrono::steady_clock::now();
  const des::SymbolicSupconResult supervisor =
      des::symbolic_supcon(pointers(p.plants), pointers(p.specs), options);
  const double synthesis = seconds_since(start);

  start = std::chrono::steady_clock::now();
  const des::SymbolicRanks guarded = des::symbolic_attractor(components, supervisor.supervisor);
  nlohmann::json line = ranks_json(guarded, seconds_since(start));
  line["problem"] = p.name;
  line["kind"] = "symbolic supervisor";
  line["synthesis_seconds"] = synthesis;
  std::cout << line.dump() << std::endl;

  if (supervisor.explicit_supervisor) {
    const des::Automaton& loop = *supervisor.explicit_supervisor;
    start = std::chrono::steady_clock::now();
    const std::vector<std::size_t> ranks = des::attractor_ranks(loop);
    const double seconds = seconds_since(start);
    const bool ranked = loop.num_states() > 0 && ranks[loop.initial_state()] != des::kNoRank;
    std::cout << nlohmann::json{{"problem", p.name},
                                {"kind", "explicit supervisor"},
                                {"seconds", seconds},
                                {"states", loop.num_states()},
                                {"transitions", loop.num_transitions()},
                                {"initial_rank", ranked
                                                     ? nlohmann::json(ranks[loop.initial_state()])
                                                     : nlohmann::json()}}
                     .dump()
              << std::endl;
  }

  start = std::chrono::steady_clock::now();
  const des::SymbolicRanks product = des::symbolic_attractor(components);
  line = ranks_json(product, seconds_since(start));
  line["problem"] = p.name;
  line["kind"] = "symbolic product";
  std::cout << line.dump() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<des::bench::Problem> problems;
    const auto number = [&](int i) { return static_cast<unsigned>(std::stoul(argv[i])); };
    for (int i = 1; i < argc;) {
      const std::string family = argv[i];
      if (family == "line" && i + 2 < argc) {
        problems.push_back(des::bench::transfer_line(number(i + 1), number(i + 2)));
        i += 3;
      } else if (family == "resource" && i + 2 < argc) {
        problems.push_back(des::bench::shared_resource(number(i + 1), number(i + 2)));
        i += 3;
      } else if (family == "philosophers" && i + 1 < argc) {
        problems.push_back(des::bench::philosophers(number(i + 1)));
        i += 2;
      } else {
        std::cerr << "usage: des_bench_attractor [line N K | philosophers N | resource N K]...\n";
        return kUsageError;
      }
    }
    if (argc == 1)
      for (unsigned n : {4u, 8u, 12u}) problems.push_back(des::bench::transfer_line(n, 3));
    for (const des::bench::Problem& p : problems) run(p);
  } catch (const std::exception& e) {
    std::cerr << "des_bench_attractor: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
