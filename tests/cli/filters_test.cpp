// des as a Unix filter: "-" reads an automaton from standard input (JSON or .gen, named
// by --format or sniffed) and "-o -" writes one to standard output, so that commands
// chain through pipes; and list options that leave the positionals around them alone.

#include <tuple>
#include <utility>

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

std::string q(const std::string& word) { return shell_quote(word); }

/// A pipeline that must succeed.
Run shell_ok(const std::string& script) {
  Run run = run_shell(script);
  INFO(script);
  INFO(describe(run));
  REQUIRE(run.code == 0);
  return run;
}

const std::string kGenMachine = DES_SOURCE_DIR "/tests/data/gen/arm.gen";

}  // namespace

TEST_CASE("filters: compose | minimize through pipes equals the file-based result") {
  ScratchDir dir("pipeline");
  run_ok({"compose", kMachine1, kMachine2, "-o", dir / "product.json"});
  const Run from_files = run_ok({"minimize", dir / "product.json", "-o", "-"});
  const Run piped = shell_ok("$DES compose " + q(kMachine1) + " " + q(kMachine2) +
                             " -o - | $DES minimize - -o -");
  CHECK(piped.out == from_files.out);
  CHECK(piped.err.empty());
  // .gen through the pipe, marked by --format on both sides.
  const Run gen = shell_ok("$DES compose " + q(kMachine1) + " " + q(kMachine2) +
                           " -o - --format gen | $DES minimize - -o - --format gen");
  run_ok({"minimize", dir / "product.json", "-o", dir / "minimal.gen"});
  CHECK(gen.out == read_text(dir / "minimal.gen"));
}

TEST_CASE("filters: every subcommand that reads automata reads - as its file") {
  ScratchDir dir("stdin");
  run_ok({"synth", kProblem, "-o", dir / "sup.json"});
  const std::string sup = dir / "sup.json";
  // (arguments with the file, the same with "-", the file piped in)
  const std::vector<std::tuple<std::vector<std::string>, std::vector<std::string>, std::string>>
      cases{
          {{"info", "--json", kMachine1}, {"info", "--json", "-"}, kMachine1},
          {{"info", kGenMachine}, {"info", "-"}, kGenMachine},
          {{"convert", kGenMachine, "-"}, {"convert", "-", "-"}, kGenMachine},
          {{"minimize", kMachine1}, {"minimize", "-"}, kMachine1},
          {{"project", kMachine1, "--keep", "a1,b1"},
           {"project", "-", "--keep", "a1,b1"},
           kMachine1},
          {{"compose", kMachine1, kMachine2}, {"compose", kMachine1, "-"}, kMachine2},
          {{"check", "nonblocking", sup}, {"check", "nonblocking", "-"}, sup},
          {{"check", "nonconflicting", kMachine1, kBuffer},
           {"check", "nonconflicting", "-", kBuffer},
           kMachine1},
          {{"check", "equivalent", sup, sup}, {"check", "equivalent", sup, "-"}, sup},
          {{"check", "controllable", "--plant", kMachine1, "--plant", kMachine2, "--supervisor",
            sup},
           {"check", "controllable", "--plant", kMachine1, "--plant", kMachine2, "--supervisor",
            "-"},
           sup},
          {{"condat", "--plant", kMachine1, "--plant", kMachine2, "--supervisor", sup},
           {"condat", "--plant", "-", "--plant", kMachine2, "--supervisor", sup},
           kMachine1},
          {{"bisim", kMachine1, kMachine1}, {"bisim", "-", kMachine1}, kMachine1},
          {{"synth", "--plant", kMachine1, "--plant", kMachine2, "--spec", kBuffer},
           {"synth", "--plant", kMachine1, "--plant", kMachine2, "--spec", "-"},
           kBuffer},
      };
  for (const auto& [with_file, with_stdin, piped_file] : cases) {
    std::string script = "$DES";
    for (const std::string& word : with_stdin) script += " " + q(word);
    script += " < " + q(piped_file);
    INFO(script);
    const Run expected = run_ok(with_file);
    const Run piped = shell_ok(script);
    CHECK(piped.out == expected.out);
  }
}

TEST_CASE("filters: the format of standard input is named by --format or sniffed") {
  ScratchDir dir("sniff");
  const json from_file = info(kGenMachine);
  // .gen content without --format, with --format gen, and JSON content with leading blanks.
  CHECK(stdout_json(shell_ok("$DES info --json - < " + q(kGenMachine))) == from_file);
  CHECK(stdout_json(shell_ok("$DES info --json --format gen - < " + q(kGenMachine))) == from_file);
  CHECK(stdout_json(shell_ok("{ printf '\\n \\t'; cat " + q(kMachine1) +
                             "; } | $DES info --json -")) == info(kMachine1));
  // A named format is not second-guessed: .gen content read as JSON is a JSON error.
  require_input_error(run_shell("$DES info --format json - < " + q(kGenMachine)), "<stdin>",
                      "line 1, column 1", "syntax error");
  // -o - --format gen writes what a .gen file holds.
  run_ok({"convert", kMachine1, dir / "m1.gen"});
  CHECK(shell_ok("$DES convert --format gen " + q(kMachine1) + " -").out ==
        read_text(dir / "m1.gen"));
  CHECK(shell_ok("$DES synth " + q(kProblem) + " --format gen").out ==
        shell_ok("$DES synth " + q(kProblem) +
                 " -o - | $DES convert - - --format json | "
                 "$DES convert - " +
                 q(dir / "sup.gen") + " && cat " + q(dir / "sup.gen"))
            .out);
}

TEST_CASE("filters: errors on standard input name <stdin> and the place") {
  ScratchDir dir("stdin_errors");
  const std::string bad_json = dir.put("bad.json", "{\"name\": \"m\",\n \"events\": [1]}\n");
  const std::string bad_gen =
      dir.put("bad.gen", "<Generator>\n<TransRel>\n1 a\n</TransRel>\n</Generator>\n");
  require_input_error(run_shell("$DES info - < " + q(bad_json)), "<stdin>", "/events/0", "");
  require_input_error(run_shell("$DES minimize - -o - < " + q(bad_gen)), "<stdin>", "line 3",
                      "incomplete transition");
  require_input_error(run_shell("printf '{\"name\": ' | $DES info -"), "<stdin>",
                      "line 1, column 10", "");
  require_input_error(run_shell("$DES info - < /dev/null"), "<stdin>", "line 1",
                      "expected <Generator>");
  // Standard input can be read once: a second "-" is refused before anything is read.
  for (const std::string& script :
       {"$DES compose - - < " + q(kMachine1), "$DES check equivalent - - < " + q(kMachine1),
        "$DES synth --plant - --spec - < " + q(kMachine1),
        "$DES condat --plant - --supervisor - < " + q(kMachine1)}) {
    INFO(script);
    require_input_error(run_shell(script), "<stdin>", "", "only one of the inputs");
  }
  // A failing filter writes nothing to its output file.
  const Run failed = run_shell("$DES minimize - -o " + q(dir / "out.json") + " < " + q(bad_gen));
  CHECK(failed.code == 2);
  CHECK_FALSE(fs::exists(dir / "out.json"));
}

TEST_CASE("list options take one value each, so positionals may come before or after them") {
  ScratchDir dir("option_order");
  const std::string sup = dir / "sup.json";
  run_ok({"synth", kProblem, "-o", sup});
  // The same command with its positionals first and last.
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases{
      {{"project", kMachine1, "--keep", "a1,b1", "--max-states", "9"},
       {"project", "--keep", "a1,b1", "--max-states", "9", kMachine1}},
      {{"project", kMachine1, "--keep", "a1", "--keep", "b1"},
       {"project", "--keep", "a1", "--keep", "b1", kMachine1}},
      {{"compose", kMachine1, kMachine2, "--names", "never"},
       {"compose", "--names", "never", kMachine1, kMachine2}},
      {{"minimize", kMachine1, "-o", "-"}, {"minimize", "-o", "-", kMachine1}},
      {{"convert", kMachine1, "-", "--compact"}, {"convert", "--compact", kMachine1, "-"}},
      {{"info", kMachine1, "--json"}, {"info", "--json", kMachine1}},
      {{"bisim", kMachine1, kMachine1, "--json"}, {"bisim", "--json", kMachine1, kMachine1}},
      {{"check", "nonblocking", sup, "--format", "json"},
       {"check", "nonblocking", "--format", "json", sup}},
      {{"check", "nonconflicting", kMachine1, kBuffer, "--max-states", "99"},
       {"check", "nonconflicting", "--max-states", "99", kMachine1, kBuffer}},
      {{"check", "equivalent", sup, sup, "--max-states", "99"},
       {"check", "equivalent", "--max-states", "99", sup, sup}},
      {{"synth", kProblem, "--controllable", "a1,a2"},
       {"synth", "--controllable", "a1,a2", kProblem}},
      {{"synth", kProblem, "--plant", kMachine1, "--names", "never"},
       {"synth", "--plant", kMachine1, kProblem, "--names", "never"}},
  };
  for (const auto& [positionals_first, positionals_last] : cases) {
    CHECK(run_ok(positionals_first).out == run_ok(positionals_last).out);
  }
  // Options without positionals, in either order, and lists split at commas or repeated.
  const Run listed = run_ok(
      {"check", "controllable", "--plant", kMachine1 + "," + kMachine2, "--supervisor", sup});
  CHECK(run_ok({"check", "controllable", "--supervisor", sup, "--plant", kMachine1, "--plant",
                kMachine2})
            .out == listed.out);
  CHECK(run_ok({"condat", "--plant", kMachine1 + "," + kMachine2, "--supervisor", sup,
                "--controllable", "a1,a2"})
            .out == run_ok({"condat", "--controllable", "a1", "--supervisor", sup, "--controllable",
                            "a2", "--plant", kMachine1, "--plant", kMachine2})
                        .out);
  // The case: a list option followed by the input and -o.
  run_ok({"project", "--keep", "a1,b1", kMachine1, "-o", dir / "p.json"});
  CHECK(info(dir / "p.json")["events"] == 2);
  // A second word after a list option's value is a positional, not a second value.
  const Run extra =
      run_des({"check", "controllable", "--plant", kMachine1, kMachine2, "--supervisor", sup});
  CHECK(extra.code == 2);
  CHECK(extra.out.empty());
}
