// des synth --modular and des check nonconflicting: exit codes 0/1/2/3, the output
// directory and its manifest, and what the messages name.

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

const std::string kTransferLine = spec_file("transfer_line/problem.json");

}  // namespace

TEST_CASE("modular: help names the options") {
  const Run synth = run_ok({"synth", "--help"});
  CHECK_THAT(synth.out, Catch::Contains("--modular"));
  CHECK_THAT(synth.out, Catch::Contains("--threads"));
  CHECK_THAT(run_ok({"check", "nonconflicting", "--help"}).out, Catch::Contains("--max-states"));
}

TEST_CASE("modular: nonconflicting supervisors, the directory and its manifest (exit 0)") {
  ScratchDir dir("modular_ok");
  const std::string out = dir / "out";
  const Run run = run_ok({"synth", "--modular", kProblem, "-o", out, "--stats"});
  const json stats = stdout_json(run);
  CHECK(stats["nonconflict"] == "nonconflicting");
  CHECK(stats["supervisors"] == 1);
  CHECK(stats["local_states"] == json{12});
  CHECK(directory_entries(out) == std::vector<std::string>{"BUF.json", "modular.json"});
  const json manifest = json::parse(read_text(out + "/modular.json"));
  CHECK(manifest["files"] == json{"BUF.json"});
  CHECK(manifest["nonconflict"] == "nonconflicting");
  CHECK(manifest["supervisors"][0]["spec"] == "BUF");
  CHECK(manifest["supervisors"][0]["plants"] == json{"MACH1", "MACH2"});
  // The local supervisor of the only spec is the monolithic one.
  const Run monolithic = run_ok({"synth", kProblem, "--names", "never"});
  const std::string whole = dir.put("whole.json", monolithic.out);
  run_ok({"check", "equivalent", out + "/BUF.json", whole});
  // Plants and local supervisors together, as des check nonconflicting sees them.
  CHECK(stdout_json(run_ok({"check", "nonconflicting", kMachine1, kMachine2, out + "/BUF.json"}))
            ["holds"] == true);
  // A second run replaces its own output.
  run_ok({"synth", "--modular", kProblem, "-o", out, "--format", "gen"});
  CHECK(directory_entries(out) == std::vector<std::string>{"BUF.gen", "modular.json"});
  CHECK(json::parse(read_text(out + "/modular.json"))["files"] == json{"BUF.gen"});
  CHECK(dir.entries() == std::vector<std::string>{"out", "whole.json"});
}

TEST_CASE("modular: Wonham's transfer line conflicts (exit 1), naming the subset") {
  ScratchDir dir("modular_conflict");
  const std::string out = dir / "out";
  const Run run = run_des({"synth", "--modular", kTransferLine, "-o", out, "--stats"});
  INFO(describe(run));
  REQUIRE(run.code == 1);
  const json stats = stdout_json(run);
  CHECK(stats["nonconflict"] == "conflicting");
  CHECK(stats["conflicting_subset"] == json{"supervisor B1", "supervisor B2"});
  CHECK_FALSE(stats["witness"].empty());
  CHECK_THAT(run.err, Catch::StartsWith("des: the local supervisors conflict"));
  CHECK_THAT(run.err, Catch::Contains("conflicting subset: supervisor B1, supervisor B2"));
  CHECK(directory_entries(out) == std::vector<std::string>{"B1.json", "B2.json", "modular.json"});
  const json manifest = json::parse(read_text(out + "/modular.json"));
  CHECK(manifest["supervisors"][1]["plants"] == json{"M2", "TU"});

  const Run check = run_des({"check", "nonconflicting", spec_file("transfer_line/M1.json"),
                             spec_file("transfer_line/M2.json"), spec_file("transfer_line/TU.json"),
                             out + "/B1.json", out + "/B2.json"});
  REQUIRE(check.code == 1);
  const json line = stdout_json(check);
  CHECK(line["holds"] == false);
  CHECK(line["witness"] == stats["witness"]);
  CHECK(line["conflicting_subset"] == json{out + "/B1.json", out + "/B2.json"});
  CHECK_THAT(check.err, Catch::StartsWith("des: nonconflicting: does not hold: "));
}

TEST_CASE("modular: --engine symbolic checks nonconflict on BDDs, with the same verdicts") {
  ScratchDir dir("modular_symbolic");
  for (const std::string& problem : {kProblem, kTransferLine}) {
    INFO(problem);
    const Run explicit_run = run_des({"synth", "--modular", problem, "-o", dir / "e", "--stats"});
    const Run symbolic_run =
        run_des({"synth", "--modular", problem, "-o", dir / "s", "--stats", "--engine", "symbolic"});
    INFO(describe(symbolic_run));
    REQUIRE(symbolic_run.code == explicit_run.code);
    CHECK(json::parse(read_text(dir / "s/modular.json")) ==
          json::parse(read_text(dir / "e/modular.json")));
    const json stats = stdout_json(symbolic_run), reference = stdout_json(explicit_run);
    CHECK(stats["nonconflict_method"] == "symbolic");
    CHECK(stats["bdd_nodes_peak"] > 0);
    CHECK(reference["nonconflict_method"] == "explicit");
    CHECK(reference["bdd_nodes_peak"] == 0);
    if (reference["nonconflict"] == "nonconflicting") continue;
    CHECK(stats.at("conflicting_subset") == reference.at("conflicting_subset"));
    CHECK(stats.at("witness").size() == reference.at("witness").size());  // both shortest
  }
}

TEST_CASE("modular: input errors (exit 2) and resource limits (exit 3)") {
  ScratchDir dir("modular_errors");
  require_input_error(run_des({"synth", "--modular", kProblem}), "--modular", "", "-o DIR");
  require_input_error(run_des({"synth", "--modular", kProblem, "-o", "-"}), "--modular", "", "-o DIR");
  require_input_error(run_des({"synth", "--modular", kProblem, "-o", dir / "o", "--reduce"}),
                      "--modular", "", "--reduce");
  // A directory with someone else's file is not written into; nor is a file.
  const std::string foreign = dir.put("foreign/notes.txt", "mine");
  require_input_error(run_des({"synth", "--modular", kProblem, "-o", dir / "foreign"}),
                      dir / "foreign", "", "'notes.txt'");
  CHECK(directory_entries(dir / "foreign") == std::vector<std::string>{"notes.txt"});
  const std::string file = dir.put("plain", "x");
  require_input_error(run_des({"synth", "--modular", kProblem, "-o", file}), file, "",
                      "not a directory");
  // A bad component is named.
  const std::string bad = dir.put("bad.json", "{\"name\": ");
  const Run bad_spec = run_des({"synth", "--modular", "--plant", kMachine1, "--spec", bad, "-o",
                                dir / "o2"});
  CHECK(bad_spec.code == 2);
  CHECK_THAT(bad_spec.err, Catch::StartsWith("des: error: " + bad));
  const Run bad_check = run_des({"check", "nonconflicting", kMachine1, bad});
  CHECK(bad_check.code == 2);
  CHECK_THAT(bad_check.err, Catch::StartsWith("des: error: " + bad));
  // A local product beyond --max-states stops the synthesis.
  const Run limited = run_des({"synth", "--modular", kProblem, "-o", dir / "o3", "--max-states", "2"});
  CHECK(limited.code == 3);
  CHECK_THAT(limited.err, Catch::StartsWith("des: stopped: "));
  CHECK_FALSE(fs::exists(dir / "o3"));  // a failing command writes nothing
  // A manifest naming a path outside its directory does not make that path replaceable.
  const std::string outside = dir.put("outside.json", "{}");
  dir.put("tricky/modular.json", R"({"files": ["../outside.json", "x.json"]})");
  dir.put("tricky/x.json", "{}");
  run_ok({"synth", "--modular", kProblem, "-o", dir / "tricky"});
  CHECK(fs::exists(outside));
  CHECK(directory_entries(dir / "tricky") == std::vector<std::string>{"BUF.json", "modular.json"});
}
