// Synthesises the small factory from the installed headers and library; prints the
// supervisor's size so the caller can compare it with the known 12 states.
#include <iostream>

#include "des/io/synthesis_problem.h"
#include "des/synthesis/supcon.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const des::SynthesisProblem problem = des::read_synthesis_problem_file(argv[1]);
  std::vector<const des::Automaton*> plants, specs;
  for (const auto& p : problem.plants) plants.push_back(&p);
  for (const auto& s : problem.specs) specs.push_back(&s);
  const des::SupconResult result = des::supcon(plants, specs);
  std::cout << result.supervisor.num_states() << ' ' << result.supervisor.num_transitions() << '\n';
  return 0;
}
