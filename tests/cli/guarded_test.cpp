// guarded (tools/des/command.cpp), run in process: every kind of exception a subcommand
// may throw becomes one line on stderr and the exit code of docs/cli.md, 2 for input and
// 3 for resources. Throwing in process keeps the memory case free of address-space limits.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cerrno>
#include <iostream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "command.h"
#include "des/support/error.h"

using des::cli::guarded;

namespace {

struct Outcome {
  int code;
  std::string err;
};

// Runs `body` through guarded with std::cerr captured.
template <typename Body>
Outcome run(Body body) {
  std::ostringstream err;
  std::streambuf* const old = std::cerr.rdbuf(err.rdbuf());
  const int code = guarded([&] { return body(); });
  std::cerr.rdbuf(old);
  return {code, err.str()};
}

void require_line(const Outcome& outcome, int code, const std::string& prefix,
                  const std::string& part) {
  INFO(outcome.err);
  CHECK(outcome.code == code);
  CHECK_THAT(outcome.err, Catch::StartsWith(prefix));
  CHECK_THAT(outcome.err, Catch::Contains(part));
  CHECK_THAT(outcome.err, Catch::EndsWith("\n"));
  CHECK(std::count(outcome.err.begin(), outcome.err.end(), '\n') == 1);
}

}  // namespace

TEST_CASE("guarded passes the body's exit code through and prints nothing") {
  const Outcome outcome = run([] { return 1; });
  CHECK(outcome.code == 1);
  CHECK(outcome.err.empty());
}

TEST_CASE("the library's own exceptions keep their messages and codes") {
  require_line(run([]() -> int { throw des::InputError("p.json", "/plant/0", "expected a string"); }),
               2, "des: error: p.json: /plant/0: expected a string", "");
  require_line(run([]() -> int { throw des::ModelError("automaton 'M' is nondeterministic"); }), 2,
               "des: error: automaton 'M' is nondeterministic", "");
  require_line(run([]() -> int { throw des::ResourceLimit("more than 5 states"); }), 3,
               "des: stopped: more than 5 states", "");
}

TEST_CASE("exhausted memory and system resources stop with exit 3") {
  require_line(run([]() -> int { throw std::bad_alloc(); }), 3, "des: stopped: out of memory",
               "--max-states");
  require_line(run([] {
                 std::vector<int> v;
                 v.reserve(v.max_size() + 1);
                 return 0;
               }),
               3, "des: stopped: out of memory", "--max-states");
  require_line(run([]() -> int { throw std::system_error(ENOMEM, std::generic_category(), "mmap"); }),
               3, "des: stopped: mmap", "");
  require_line(
      run([]() -> int { throw std::system_error(EAGAIN, std::generic_category(), "thread"); }), 3,
      "des: stopped: thread", "");
}

TEST_CASE("every other exception is an input error with exit 2") {
  SECTION("nlohmann's, without their internal ids") {
    for (const Outcome& outcome :
         {run([] { return static_cast<int>(nlohmann::json::parse("{\"a\": ").size()); }),
          run([] { return static_cast<int>(nlohmann::json::parse("1e400").size()); }),
          run([] { return static_cast<int>(nlohmann::json(1).get<std::string>().size()); }),
          run([] { return nlohmann::json::object().at("x").get<int>(); })}) {
      require_line(outcome, 2, "des: error: ", "");
      CHECK_THAT(outcome.err, !Catch::Contains("[json.exception"));
    }
  }
  SECTION("conversions and lookups of the standard library") {
    require_line(run([] { return std::stoi("seven"); }), 2, "des: error: ", "stoi");
    require_line(run([] { return std::vector<int>().at(3); }), 2, "des: error: ", "");
    require_line(run([]() -> int { throw std::system_error(EIO, std::generic_category(), "read"); }),
                 2, "des: error: read", "");
    require_line(run([]() -> int { throw std::runtime_error("something else"); }), 2,
                 "des: error: something else", "");
  }
  SECTION("and what is no std::exception at all") {
    require_line(run([]() -> int { throw 7; }), 2, "des: error: ", "unknown type");
  }
}
