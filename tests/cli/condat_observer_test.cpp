// des condat --observer: help, the keys of the "observer" object on a case worked out by
// hand, the observer automaton written by --observer-output, and input errors (exit 2).

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

// L(G) = closure{ub, bu}, b controllable; K = closure{ub}. With u unobservable the
// initial estimate {e, u} has b cut after e and enabled after u: b is not disabled
// there and the estimate is ambiguous (K is not observable).
const char* const kCondatPlant = R"({"name": "G",
  "events": [{"name": "u"}, {"name": "b", "controllable": true}],
  "states": ["0", "1", "2", "3", "4"], "initial": "0", "marked": ["3", "4"],
  "transitions": [["0", "u", "1"], ["1", "b", "3"], ["0", "b", "2"], ["2", "u", "4"]]})";
const char* const kCondatSpec = R"({"name": "K",
  "events": [{"name": "u"}, {"name": "b", "controllable": true}],
  "states": ["0", "1", "2"], "initial": "0", "marked": ["2"],
  "transitions": [["0", "u", "1"], ["1", "b", "2"]]})";

}  // namespace

TEST_CASE("condat --observer: --help") {
  const Run run = run_des({"condat", "--help"});
  INFO(describe(run));
  CHECK(run.code == 0);
  CHECK_THAT(run.out, Catch::Contains("--observer"));
  CHECK_THAT(run.out, Catch::Contains("--observable"));
  CHECK_THAT(run.out, Catch::Contains("--observer-output"));
}

TEST_CASE("condat --observer: the observer, its disabled and ambiguous events") {
  ScratchDir dir("condat_observer");
  const std::string g = dir.put("g.json", kCondatPlant), k = dir.put("k.json", kCondatSpec);
  // Without --observer the result is as before.
  json result = stdout_json(run_ok({"condat", "--plant", g, "--supervisor", k}));
  CHECK_FALSE(result.contains("observer"));
  CHECK(result["disabled"] == json{{"0", {"b"}}});

  result = stdout_json(run_ok({"condat", "--plant", g, "--supervisor", k, "--observer", "--observable", "b"}));
  CHECK(result["supervisor"] == "K");
  CHECK(result["disabled"] == json{{"0", {"b"}}});
  const json& observer = result["observer"];
  CHECK(observer["states"] == 2);
  CHECK(observer["initial"] == 0);
  CHECK(observer["marked"] == json{1});
  CHECK(observer["transitions"] == json{{0, "b", 1}});
  CHECK(observer["disabled"] == json::object());
  CHECK(observer["ambiguous"] == json{{"0", {"b"}}});
  CHECK(observer["exact"] == false);

  // Everything observable: the observer is the closed loop, b disabled at its start.
  result = stdout_json(run_ok({"condat", "--plant", g, "--supervisor", k, "--observer"}));
  CHECK(result["observer"]["states"] == 3);
  CHECK(result["observer"]["disabled"] == json{{"0", {"b"}}});
  CHECK(result["observer"]["ambiguous"] == json::object());
  CHECK(result["observer"]["exact"] == true);

  // The observer automaton itself, over the observable events.
  run_ok({"condat", "--plant", g, "--supervisor", k, "--observer", "--observable", "b",
          "--observer-output", dir / "observer.json", "-o", dir / "c.json"});
  CHECK(json::parse(read_text(dir / "c.json")) == json::parse(run_des({"condat", "--plant", g, "--supervisor", k, "--observer", "--observable", "b"}).out));
  const json written = info(dir / "observer.json");
  CHECK(written["states"] == 2);
  CHECK(written["transitions"] == 1);
}

TEST_CASE("condat --observer: input errors exit 2") {
  ScratchDir dir("condat_observer_errors");
  const std::string g = dir.put("g.json", kCondatPlant), k = dir.put("k.json", kCondatSpec);
  Run run = run_des({"condat", "--plant", g, "--supervisor", k, "--observer", "--observable", "b,zz"});
  INFO(describe(run));
  CHECK(run.code == 2);
  CHECK(run.out.empty());
  CHECK_THAT(run.err, Catch::Contains("--observable") && Catch::Contains("'zz'"));
  // --observable and --observer-output mean nothing without --observer.
  CHECK(run_des({"condat", "--plant", g, "--supervisor", k, "--observable", "b"}).code == 2);
  CHECK(run_des({"condat", "--plant", g, "--supervisor", k, "--observer-output", dir / "o.json"}).code == 2);
  // Standard output cannot take both results.
  run = run_des({"condat", "--plant", g, "--supervisor", k, "--observer", "--observer-output", "-"});
  require_input_error(run, "--observer-output", "", "standard output takes the JSON result");
  CHECK(dir.entries() == std::vector<std::string>{"g.json", "k.json"});
}
