// The symbolic engine against independent evidence: the explicit engine on the textbook
// small factory (Wonham, Supervisory Control of DES, 3.7) and on the benchmark families
// in every variable order and schedule, the families' closed forms (docs/benchmarks.md)
// on sizes the explicit engine cannot reach, the guards run through the Supervisor
// interface against the explicit supervisor, and the refusals of the explicit engine.

#include <catch2/catch.hpp>

#include "build_automaton.h"

#include <random>
#include <string>
#include <vector>

#include "des/automaton_difference.h"
#include "des/io/synthesis_problem.h"
#include "des/support/error.h"
#include "des/symbolic/symbolic_supcon.h"
#include "des/synthesis/supcon.h"
#include "des/synthesis/supervisor.h"
#include "families.h"
#include "random_automata.h"
#include "symbolic/exact_count.h"

using namespace des;

namespace {


SymbolicSupconOptions engine(VariableOrder order, ImageSchedule schedule) {
  SymbolicSupconOptions options;
  options.engine.order = order;
  options.engine.schedule = schedule;
  options.explicit_states = 1000000;
  options.naming = StateNaming::always;
  return options;
}

const std::vector<std::pair<VariableOrder, ImageSchedule>> kEngines = {
    {VariableOrder::given, ImageSchedule::breadth_first},
    {VariableOrder::given, ImageSchedule::chaining},
    {VariableOrder::force, ImageSchedule::breadth_first},
    {VariableOrder::force, ImageSchedule::chaining}};

// Both engines on one problem: the same supervisor up to the numbering of its states, and
// the same counts.
void require_same_as_explicit(const std::vector<Automaton>& plants, const std::vector<Automaton>& specs,
                              bool prefix_closed = false) {
  SupconOptions explicit_options;
  explicit_options.naming = StateNaming::always;
  explicit_options.prefix_closed = prefix_closed;
  const SupconResult expected = supcon(pointers(plants), pointers(specs), explicit_options);
  for (const auto& [order, schedule] : kEngines) {
    CAPTURE(static_cast<int>(order), static_cast<int>(schedule));
    SymbolicSupconOptions options = engine(order, schedule);
    options.prefix_closed = prefix_closed;
    const SymbolicSupconResult got = symbolic_supcon(pointers(plants), pointers(specs), options);
    REQUIRE(got.explicit_supervisor.has_value());
    CHECK(test::first_difference_up_to_numbering(expected.supervisor, *got.explicit_supervisor) == "");
    CHECK(got.stats.states == std::to_string(expected.supervisor.num_states()));
    CHECK(got.stats.transitions == std::to_string(expected.supervisor.num_transitions()));
    CHECK(got.stats.marked == std::to_string(expected.supervisor.num_marked()));
    CHECK(got.stats.product_states == std::to_string(expected.stats.product_states));
    CHECK(got.stats.product_transitions == std::to_string(expected.stats.product_transitions));
    CHECK(got.stats.bad_states == std::to_string(expected.stats.bad_states));
    CHECK(got.stats.rounds == expected.stats.rounds);
    CHECK(got.empty == (expected.supervisor.num_states() == 0));
  }
}

// n! / (j! (n-j)!) 2^j summed over j <= k, in exact integers for the sizes used here.
std::uint64_t shared_resource_states(unsigned n, unsigned k) {
  std::uint64_t sum = 0, binomial = 1;
  for (unsigned j = 0; j <= k && j <= n; ++j) {
    sum += binomial << j;
    binomial = binomial * (n - j) / (j + 1);
  }
  return sum;
}

// Decimal digit strings, least significant first: the closed forms are computed without
// the engine's own big integers.
std::string add_decimal(const std::string& a, const std::string& b) {
  std::string sum;
  unsigned carry = 0;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()) || carry; ++i) {
    const unsigned v = (i < a.size() ? a[i] - '0' : 0) + (i < b.size() ? b[i] - '0' : 0) + carry;
    sum.push_back(static_cast<char>('0' + v % 10));
    carry = v / 10;
  }
  return sum;
}

// Cyclic words over think (0), has_left (1), eating (2) where eating is never followed by
// a fork taker, less the deadlock where every philosopher holds the left fork: the trace
// of the transfer matrix to the power n, minus one (the trace ends in 1 or more, so the
// subtraction touches the last digit only when n > 0).
std::string philosophers_states(unsigned n) {
  const auto allowed = [](int a, int b) { return !(a == 2 && b > 0); };
  std::string power[3][3] = {{"1", "0", "0"}, {"0", "1", "0"}, {"0", "0", "1"}};
  for (unsigned i = 0; i < n; ++i) {
    std::string next[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        next[a][b] = "0";
        for (int c = 0; c < 3; ++c)
          if (allowed(c, b)) next[a][b] = add_decimal(next[a][b], power[a][c]);
      }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) power[a][b] = next[a][b];
  }
  std::string trace = add_decimal(add_decimal(power[0][0], power[1][1]), power[2][2]);
  for (char& d : trace) {  // minus one
    if (d != '0') {
      --d;
      break;
    }
    d = '9';
  }
  while (trace.size() > 1 && trace.back() == '0') trace.pop_back();
  return std::string(trace.rbegin(), trace.rend());
}

// 2 (2K+1)^(N-1) in decimal, by schoolbook multiplication of a digit string.
std::string transfer_line_states(unsigned n, unsigned k) {
  std::string digits = "2";  // least significant first
  for (unsigned i = 1; i < n; ++i) {
    unsigned carry = 0;
    for (char& d : digits) {
      const unsigned v = static_cast<unsigned>(d - '0') * (2 * k + 1) + carry;
      d = static_cast<char>('0' + v % 10);
      carry = v / 10;
    }
    for (; carry != 0; carry /= 10) digits.push_back(static_cast<char>('0' + carry % 10));
  }
  return std::string(digits.rbegin(), digits.rend());
}

}  // namespace

TEST_CASE("symbolic supcon gives the explicit supervisor of the small factory") {
  const SynthesisProblem problem =
      read_synthesis_problem_file(std::string(DES_SOURCE_DIR) + "/specs/des/small_factory/problem.json");
  std::vector<const Automaton*> all = pointers(problem.plants);
  for (const Automaton& a : problem.specs) all.push_back(&a);
  REQUIRE(problem.forbidden.empty());
  require_same_as_explicit(problem.plants, problem.specs);
  require_same_as_explicit(problem.plants, problem.specs, true);
  const SymbolicSupconResult got = symbolic_supcon(pointers(problem.plants), pointers(problem.specs));
  CHECK(got.stats.states == "12");  // the textbook's supervisor, and the package test's
  CHECK(got.stats.transitions == "25");
}

TEST_CASE("symbolic supcon gives the explicit supervisor with forbidden states") {
  const SynthesisProblem problem =
      read_synthesis_problem_file(std::string(DES_SOURCE_DIR) + "/specs/des/transfer_line/problem.json");
  SupconOptions explicit_options;
  explicit_options.naming = StateNaming::always;
  explicit_options.forbidden = problem.forbidden;
  const SupconResult expected = supcon(pointers(problem.plants), pointers(problem.specs), explicit_options);
  SymbolicSupconOptions options = engine(VariableOrder::force, ImageSchedule::chaining);
  options.forbidden = problem.forbidden;
  const SymbolicSupconResult got = symbolic_supcon(pointers(problem.plants), pointers(problem.specs), options);
  REQUIRE(got.explicit_supervisor.has_value());
  CHECK(test::first_difference_up_to_numbering(expected.supervisor, *got.explicit_supervisor) == "");
  CHECK(got.stats.bad_states == std::to_string(expected.stats.bad_states));
}

TEST_CASE("many forbidden patterns sharing prefixes give the explicit supervisor") {
  // The symbolic engine joins patterns grouped by prefix; the explicit one matches each.
  std::mt19937_64 rng(20261221);
  for (int trial = 0; trial < 150; ++trial) {
    CAPTURE(trial);
    std::vector<Automaton> plants;
    const std::size_t num_plants = 1 + test::random_below(rng, 3);
    for (std::size_t k = 0; k < num_plants; ++k) {
      test::RandomAutomatonOptions o;
      o.states = static_cast<StateId>(3 + test::random_below(rng, 5));
      o.events = 3;
      o.event_prefix = "p" + std::to_string(k) + "e";
      plants.push_back(test::random_automaton(rng, o));
    }
    std::vector<ForbiddenStates> forbidden;
    const std::size_t num_patterns = test::random_below(rng, 40);
    for (std::size_t p = 0; p < num_patterns; ++p) {
      ForbiddenStates pattern;
      // Few components and states, so that patterns repeat, nest and share prefixes.
      const std::size_t length = 1 + test::random_below(rng, std::min<std::size_t>(num_plants, 3));
      for (std::size_t i = 0; i < length; ++i) {
        const std::size_t c = test::random_below(rng, num_plants);
        pattern.push_back({c, static_cast<StateId>(test::random_below(rng, plants[c].num_states()))});
      }
      forbidden.push_back(pattern);
    }
    SupconOptions explicit_options;
    explicit_options.naming = StateNaming::always;
    explicit_options.forbidden = forbidden;
    const SupconResult expected = supcon(pointers(plants), {}, explicit_options);
    SymbolicSupconOptions options = engine(VariableOrder::given, ImageSchedule::chaining);
    options.forbidden = forbidden;
    const SymbolicSupconResult got = symbolic_supcon(pointers(plants), {}, options);
    REQUIRE(got.explicit_supervisor.has_value());
    CHECK(test::first_difference_up_to_numbering(expected.supervisor, *got.explicit_supervisor) == "");
    CHECK(got.stats.bad_states == std::to_string(expected.stats.bad_states));
  }
}

TEST_CASE("symbolic supcon gives the explicit supervisor of the benchmark families") {
  for (unsigned n = 2; n <= 5; ++n)
    for (unsigned k = 1; k <= 3; ++k) {
      CAPTURE(n, k);
      const bench::Problem line = bench::transfer_line(n, k);
      require_same_as_explicit(line.plants, line.specs);
      const bench::Problem users = bench::shared_resource(n + 1, k);
      require_same_as_explicit(users.plants, users.specs);
    }
  for (unsigned n = 2; n <= 6; ++n) {
    CAPTURE(n);
    const bench::Problem table = bench::philosophers(n);
    require_same_as_explicit(table.plants, table.specs);
    require_same_as_explicit(table.plants, table.specs, true);
  }
}

TEST_CASE("symbolic supcon meets the families' closed forms where the explicit engine cannot go") {
  SymbolicSupconOptions options;  // FORCE and chaining, the defaults
  {
    const bench::Problem line = bench::transfer_line(12, 3);  // 2 * 7^11 ~ 4.0e9 states
    const SymbolicSupconResult got = symbolic_supcon(pointers(line.plants), pointers(line.specs), options);
    CHECK(got.stats.states == transfer_line_states(12, 3));
    CHECK_FALSE(got.explicit_supervisor.has_value());
  }
  {
    const bench::Problem users = bench::shared_resource(30, 8);
    const SymbolicSupconResult got = symbolic_supcon(pointers(users.plants), pointers(users.specs), options);
    CHECK(got.stats.states == std::to_string(shared_resource_states(30, 8)));
  }
  {
    const bench::Problem table = bench::philosophers(52);  // 8.0e19 states, beyond 2^64
    const SymbolicSupconResult got = symbolic_supcon(pointers(table.plants), pointers(table.specs), options);
    CHECK(got.stats.states == philosophers_states(52));
  }
}

TEST_CASE("the guards run through the Supervisor interface as the explicit supervisor does") {
  std::vector<bench::Problem> problems;
  problems.push_back(bench::transfer_line(4, 2));
  problems.push_back(bench::philosophers(5));
  problems.push_back(bench::shared_resource(5, 2));
  std::mt19937_64 rng(0x9a5d);
  for (const bench::Problem& p : problems) {
    CAPTURE(p.name);
    const SupconResult expected = supcon(pointers(p.plants), pointers(p.specs));
    std::vector<const Automaton*> components = pointers(p.plants);
    for (const Automaton& a : p.specs) components.push_back(&a);
    const SymbolicSupconResult got = symbolic_supcon(pointers(p.plants), pointers(p.specs));
    ExplicitSupervisor explicit_run(expected.supervisor);
    GuardedSupervisor guarded_run(components, got.supervisor);
    const Alphabet& events = got.supervisor.alphabet;
    std::size_t accepted = 0, refused = 0;
    for (int string = 0; string < 1000; ++string) {
      explicit_run.reset();
      guarded_run.reset();
      for (int i = 0; i < 60; ++i) {
        const auto g = static_cast<EventId>(rng() % events.size());
        const EventId e = expected.supervisor.alphabet().find(events[g].name);
        REQUIRE(e != Alphabet::kNoEvent);
        REQUIRE(guarded_run.is_enabled(g) == explicit_run.is_enabled(e));
        const bool moved = guarded_run.step(g);
        REQUIRE(moved == explicit_run.step(e));
        REQUIRE(guarded_run.is_marked() == explicit_run.is_marked());
        (moved ? accepted : refused) += 1;
      }
    }
    CHECK(accepted > 1000);  // both decisions occur often
    CHECK(refused > 1000);
  }
}

TEST_CASE("symbolic supcon refuses what the explicit engine refuses, with its messages") {
  const Automaton nondeterministic = des::test::build("N", 2, {{0, "a", 0}, {0, "a", 1}}, {}, {"a"});
  AutomatonBuilder c("U");
  c.add_event({"a", Control::uncontrollable});
  c.add_states(1);
  c.add_initial(0);
  const Automaton contradicting = std::move(c).build();
  const auto message = [](auto&& run) {
    try {
      run();
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const Automaton* spec : {&nondeterministic, &contradicting}) {
    const std::vector<const Automaton*> plants{&nondeterministic == spec ? &contradicting : &nondeterministic};
    const std::string expected = message([&] { supcon(plants, {spec}); });
    CHECK(expected != "no error");
    CHECK(message([&] { symbolic_supcon(plants, {spec}); }) == expected);
  }
}

TEST_CASE("a full BDD node table is a ResourceLimit, and the engine works afterwards") {
  const bench::Problem table = bench::philosophers(12);
  SymbolicSupconOptions tiny;
  tiny.engine.max_nodes = 2000;
  CHECK_THROWS_AS(symbolic_supcon(pointers(table.plants), pointers(table.specs), tiny), ResourceLimit);
  const SymbolicSupconResult got = symbolic_supcon(pointers(table.plants), pointers(table.specs));
  CHECK(got.stats.states == philosophers_states(12));
}

TEST_CASE("exact counts print in decimal beyond every machine integer") {
  detail::BigCount one(1);
  CHECK(one.shifted_left(100).decimal() == "1267650600228229401496703205376");
  detail::BigCount sum = detail::BigCount(0xffffffffffffffffULL);
  sum += detail::BigCount(1);
  CHECK(sum.decimal() == "18446744073709551616");
  CHECK(sum.small_value() == -1);
  CHECK(detail::BigCount((std::uint64_t{1} << 53) - 1).small_value() == 9007199254740991.0);
  CHECK(detail::BigCount(1000000000).decimal() == "1000000000");
  CHECK(detail::BigCount(0).decimal() == "0");
}
