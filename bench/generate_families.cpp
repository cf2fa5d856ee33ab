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

#include "des/atomic_write.h"
#include "des/automaton.h"
#include "des/automaton_io.h"

namespace {

namespace fs = std::filesystem;
using des::Automaton;
using des::AutomatonBuilder;
using des::Control;
using des::EventId;
using des::StateId;

constexpr int kUsageError = 2;
// Components with more states are written in the compact form.
constexpr StateId kNamedStatesLimit = 1000;

struct Problem {
  std::string name;
  std::vector<Automaton> plants, specs;
};

std::string indexed(const std::string& prefix, unsigned i) { return prefix + std::to_string(i); }

using Events = std::vector<std::pair<std::string, Control>>;

/// A counter 0..capacity: `up` events increment it, `down` events decrement it, 0 is
/// initial and marked. Buffers and the resource are such counters.
Automaton counter(const std::string& name, unsigned capacity, const Events& up,
                  const Events& down) {
  AutomatonBuilder b(name);
  std::vector<EventId> up_ids, down_ids;
  for (const auto& [event, control] : up) up_ids.push_back(b.add_event({event, control}));
  for (const auto& [event, control] : down) down_ids.push_back(b.add_event({event, control}));
  for (unsigned c = 0; c <= capacity; ++c) b.add_state(std::to_string(c));
  b.add_initial(0);
  b.set_marked(0);
  for (StateId c = 0; c < capacity; ++c) {
    for (EventId e : up_ids) b.add_transition(c, e, c + 1);
    for (EventId e : down_ids) b.add_transition(c + 1, e, c);
  }
  return std::move(b).build();
}

/// States in a cycle, the i-th event leading from state i to state i+1; the first state
/// is initial and marked.
Automaton cycle(const std::string& name, const std::vector<std::string>& states,
                const Events& events) {
  AutomatonBuilder b(name);
  for (const std::string& s : states) b.add_state(s);
  b.add_initial(0);
  b.set_marked(0);
  const auto n = static_cast<StateId>(states.size());
  for (StateId s = 0; s < n; ++s)
    b.add_transition(s, b.add_event({events[s].first, events[s].second}), (s + 1) % n);
  return std::move(b).build();
}

// Machine i starts (s_i, controllable) by taking a part from buffer i-1 and finishes
// (f_i, uncontrollable) by putting it into buffer i; machine 1 takes its parts from
// outside and machine N delivers them outside. The specification: no buffer underflows
// (s_i disabled on an empty buffer) or overflows (f_i would, so s_i must not start it).
Problem transfer_line(unsigned n, unsigned k) {
  Problem p{"transfer line of " + std::to_string(n) + " machines, buffers of capacity " +
                std::to_string(k),
            {},
            {}};
  for (unsigned i = 1; i <= n; ++i)
    p.plants.push_back(cycle(indexed("M", i), {"idle", "working"},
                             {{indexed("s", i), Control::controllable},
                              {indexed("f", i), Control::uncontrollable}}));
  for (unsigned i = 1; i < n; ++i)
    p.specs.push_back(counter(indexed("B", i), k, {{indexed("f", i), Control::uncontrollable}},
                              {{indexed("s", i + 1), Control::controllable}}));
  return p;
}

// Philosopher i (plant) takes fork i on the left (l_i), then fork i+1 on the right (r_i),
// eats, and puts both back (p_i, uncontrollable). The specification is the forks: fork j
// is held by philosopher j (left) or j-1 (right), never both. When every philosopher
// holds a left fork nobody can go on; the nonblocking requirement removes that state.
Problem philosophers(unsigned n) {
  Problem p{std::to_string(n) + " dining philosophers", {}, {}};
  const auto l = [](unsigned i) { return indexed("l", i); };
  const auto r = [](unsigned i) { return indexed("r", i); };
  const auto put = [](unsigned i) { return indexed("p", i); };
  for (unsigned i = 1; i <= n; ++i)
    p.plants.push_back(cycle(indexed("P", i), {"think", "has_left", "eating"},
                             {{l(i), Control::controllable},
                              {r(i), Control::controllable},
                              {put(i), Control::uncontrollable}}));
  for (unsigned j = 1; j <= n; ++j) {
    const unsigned prev = j == 1 ? n : j - 1;  // fork j is the right fork of philosopher j-1
    AutomatonBuilder b(indexed("F", j));
    const EventId take_left = b.add_event({l(j), Control::controllable}),
                  take_right = b.add_event({r(prev), Control::controllable}),
                  put_left = b.add_event({put(j), Control::uncontrollable}),
                  put_right = b.add_event({put(prev), Control::uncontrollable});
    const StateId free = b.add_state("free"), mine = b.add_state(indexed("held_by_", j)),
                  theirs = b.add_state(indexed("held_by_", prev));
    b.add_initial(free);
    b.set_marked(free);
    b.add_transition(free, take_left, mine);
    b.add_transition(mine, put_left, free);
    b.add_transition(free, take_right, theirs);
    b.add_transition(theirs, put_right, free);
    p.specs.push_back(std::move(b).build());
  }
  return p;
}

// User i requests the resource (r_i, controllable); the resource grants it on its own
// (g_i, uncontrollable) and the user releases it (e_i, uncontrollable). The
// specification is the capacity: at most k users hold it. A grant cannot be refused, so
// the supervisor must keep requests from outnumbering the free capacity.
Problem shared_resource(unsigned n, unsigned k) {
  Problem p{std::to_string(n) + " users of a resource of capacity " + std::to_string(k), {}, {}};
  Events grants, releases;
  for (unsigned i = 1; i <= n; ++i) {
    p.plants.push_back(cycle(indexed("U", i), {"idle", "waiting", "using"},
                             {{indexed("r", i), Control::controllable},
                              {indexed("g", i), Control::uncontrollable},
                              {indexed("e", i), Control::uncontrollable}}));
    grants.emplace_back(indexed("g", i), Control::uncontrollable);
    releases.emplace_back(indexed("e", i), Control::uncontrollable);
  }
  p.specs.push_back(counter("RESOURCE", k, grants, releases));
  return p;
}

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
      write_problem(transfer_line(params[0], params[1]), dir);
    else if (family == "philosophers" && params.size() == 1 && params[0] >= 2)
      write_problem(philosophers(params[0]), dir);
    else if (family == "shared-resource" && params.size() == 2)
      write_problem(shared_resource(params[0], params[1]), dir);
    else
      return usage();
  } catch (const std::exception& e) {
    std::cerr << "des_bench_generate: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
