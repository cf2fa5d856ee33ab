// TCT's .ads and UMDES's .fsm files wherever an automaton file goes: the textbook models
// of tests/data synthesise to the supervisors of specs/des, and a malformed file is an
// input error that leaves no output behind.

#include "cli/run_des.h"

using namespace des::cli_test;
using nlohmann::json;

namespace {

const std::string kTct = DES_SOURCE_DIR "/tests/data/tct/";
const std::string kUmdes = DES_SOURCE_DIR "/tests/data/umdes/";

json synth_field_stats(const std::string& plants, const std::string& specs,
                       const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"synth", "--stats", "--plant", plants, "--spec", specs};
  args.insert(args.end(), more.begin(), more.end());
  return stdout_json(run_ok(args));
}

}  // namespace

TEST_CASE("field formats: the small factory from .ads and .fsm files, 12 states and 25 transitions") {
  ScratchDir dir("field_small_factory");
  for (const std::string& d : {kTct, kUmdes}) {
    const std::string ext = d == kTct ? ".ads" : ".fsm";
    INFO(ext);
    const json s = synth_field_stats(d + "MACH1" + ext + "," + d + "MACH2" + ext, d + "BUF" + ext,
                                     {"-o", dir / ("sup" + ext)});
    CHECK(s["plant_states"] == 9);
    CHECK(s["states"] == 12);
    CHECK(s["transitions"] == 25);
    const json written = info(dir / ("sup" + ext));
    CHECK(written["states"] == 12);
    CHECK(written["transitions"] == 25);
    run_ok({"check", "controllable", "--plant", d + "MACH1" + ext, "--plant", d + "MACH2" + ext,
            "--supervisor", dir / ("sup" + ext)});
  }
  // The same supervisor as from the JSON models, up to the events' names.
  CHECK(stdout_json(run_ok({"synth", "--stats", kProblem}))["states"] == 12);
}

TEST_CASE("field formats: the transfer line from .ads and .fsm files, 28 states and 65 transitions") {
  for (const std::string& d : {kTct, kUmdes}) {
    const std::string ext = d == kTct ? ".ads" : ".fsm";
    INFO(ext);
    const json s = synth_field_stats(d + "M1" + ext + "," + d + "M2" + ext + "," + d + "TU" + ext,
                                     d + "B1" + ext + "," + d + "B2" + ext);
    CHECK(s["plant_states"] == 8);
    CHECK(s["states"] == 28);
    CHECK(s["transitions"] == 65);
  }
  // The JSON transfer line is numbered as in TCT, so its .ads files are those of tests/data.
  ScratchDir dir("field_transfer_line");
  run_ok({"convert", spec_file("transfer_line/B1.json"), dir / "B1.ads"});
  run_ok({"check", "equivalent", dir / "B1.ads", kTct + "B1.ads"});
}

TEST_CASE("field formats: --format ads and fsm name the stream, which is not sniffed") {
  const Run named = run_shell("$DES info --json --format ads - < " + shell_quote(kTct + "MACH1.ads"));
  INFO(describe(named));
  REQUIRE(named.code == 0);
  CHECK(stdout_json(named) == info(kTct + "MACH1.ads"));
  const Run fsm = run_shell("$DES convert --format fsm " + shell_quote(kUmdes + "BUF.fsm") + " -");
  INFO(describe(fsm));
  CHECK(fsm.code == 0);
  CHECK(fsm.out == read_text(kUmdes + "BUF.fsm"));
  // Without --format, a stream that is not JSON is read as .gen.
  const Run sniffed = run_shell("$DES info - < " + shell_quote(kTct + "MACH1.ads"));
  CHECK(sniffed.code == 2);
}

TEST_CASE("field formats: a malformed .ads or .fsm is exit 2 with file, line and reason, and no output") {
  ScratchDir dir("field_bad");
  const std::string ads = dir.put("bad.ads", "G\nState size\n2\nMarker states:\n0\nVocal states:\n"
                                             "Transitions:\n0 11 2\n");
  const std::string fsm = dir.put("bad.fsm", "2\na\t1\t1\ne\tb\tc\to\nb\t0\t1\ne\ta\tuc\to\n");
  const std::vector<std::tuple<std::string, std::string, std::string>> cases{
      {ads, "line 8", "state 2 is not below the state size 2"},
      {fsm, "line 5", "event 'e' is uc o here but c o at line 3"}};
  for (const auto& [file, line, reason] : cases) {
    INFO(file);
    require_input_error(run_des({"convert", file, dir / "out.json"}), file, line, reason);
    require_input_error(run_des({"synth", "--plant", file, "--spec", kBuffer, "-o", dir / "sup.json"}),
                        file, line, reason);
    CHECK_FALSE(std::filesystem::exists(dir / "out.json"));
    CHECK_FALSE(std::filesystem::exists(dir / "sup.json"));
  }
  // A model .ads cannot hold is refused when written, and the target is not created.
  const Run refused = run_des({"convert", kMachine1, dir / "m1.ads"});
  CHECK(refused.code == 2);
  CHECK_THAT(refused.err, Catch::Contains("event 'a1' is not a TCT event number"));
  CHECK_FALSE(std::filesystem::exists(dir / "m1.ads"));
}
