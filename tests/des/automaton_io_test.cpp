#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "automaton_equality.h"
#include "des/core/automaton.h"
#include "des/io/automaton_io.h"
#include "des/support/atomic_write.h"
#include "des/support/error.h"
#include "scratch_dir.h"

using namespace des;
namespace fs = std::filesystem;

namespace {

using des::test::require_equal;

// A fresh directory per test case, removed afterwards.
struct ScratchDir : test::ScratchDir {
  explicit ScratchDir(const std::string& tag) : test::ScratchDir("des_io_test", tag) {}
};

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Automaton machine() {
  AutomatonBuilder b("M1");
  Event start{"start"};
  start.control = Control::controllable;
  Event finish{"finish"};
  finish.control = Control::uncontrollable;
  EventId s = b.add_event(start), f = b.add_event(finish);
  StateId idle = b.add_state("idle"), busy = b.add_state("busy");
  b.add_initial(idle);
  b.set_marked(idle);
  b.add_transition(idle, s, busy);
  b.add_transition(busy, f, idle);
  return std::move(b).build();
}

}  // namespace

TEST_CASE("files are read and written by extension") {
  ScratchDir dir("ext");
  const Automaton m = machine();
  write_automaton_file(dir / "m.json", m);
  CHECK(contents(dir / "m.json").front() == '{');
  require_equal(read_automaton_file(dir / "m.json"), m);
  write_automaton_file(dir / "m.gen", m);
  CHECK_THAT(contents(dir / "m.gen"), Catch::Contains("<Generator"));
  require_equal(read_automaton_file(dir / "m.gen"), m);
  write_automaton_file(dir / "m.dot", m);
  CHECK_THAT(contents(dir / "m.dot"), Catch::StartsWith("digraph"));
  // Compact JSON on request.
  write_automaton_file(dir / "c.json", m, JsonWriteOptions{false});
  CHECK_FALSE(read_automaton_file(dir / "c.json").has_state_names());
  CHECK(automaton_file_format("a/b.json") == AutomatonFileFormat::json);
  CHECK(automaton_file_format("b.gen") == AutomatonFileFormat::gen);
  CHECK(automaton_file_format("b.dot") == AutomatonFileFormat::dot);
  CHECK(automaton_file_format("b.json.txt") == AutomatonFileFormat::unknown);
  CHECK(automaton_file_format("json") == AutomatonFileFormat::unknown);
}

TEST_CASE("unknown extensions and unreadable formats are input errors") {
  ScratchDir dir("unknown");
  CHECK_THROWS_AS(read_automaton_file(dir / "m.txt"), InputError);
  CHECK_THROWS_AS(read_automaton_file(dir / "m.dot"), InputError);
  CHECK_THROWS_AS(write_automaton_file(dir / "m.txt", machine()), InputError);
  CHECK(dir.entries().empty());
  try {
    read_automaton_file(dir / "absent.json");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == dir / "absent.json");
  }
}

TEST_CASE("streams are read in the format named or sniffed from the content") {
  const Automaton m = machine();
  std::ostringstream json, gen;
  write_automaton(json, m, AutomatonFileFormat::json);
  write_automaton(gen, m, AutomatonFileFormat::gen);
  CHECK_THAT(gen.str(), Catch::StartsWith("<Generator"));
  CHECK(sniff_automaton_format(json.str()) == AutomatonFileFormat::json);
  CHECK(sniff_automaton_format(gen.str()) == AutomatonFileFormat::gen);
  CHECK(sniff_automaton_format("\xEF\xBB\xBF \r\n\t{") == AutomatonFileFormat::json);
  CHECK(sniff_automaton_format("") == AutomatonFileFormat::gen);
  CHECK(sniff_automaton_format("% {\n<Generator>") == AutomatonFileFormat::gen);
  for (const std::string& text : {json.str(), gen.str(), "\n\n  " + json.str()}) {
    std::istringstream in(text);
    require_equal(read_automaton(in, "<stdin>"), m);
  }
  std::istringstream named(gen.str());
  require_equal(read_automaton(named, "<stdin>", AutomatonFileFormat::gen), m);
  // Sniffing reads the whole stream first; the places of errors stay those of the text.
  std::istringstream bad("\n\n<Generator>\n<TransRel>\n1 a\n</TransRel>\n</Generator>\n");
  try {
    read_automaton(bad, "<stdin>");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "<stdin>");
    CHECK(e.place() == "line 5");
  }
  std::istringstream as_json(gen.str());
  CHECK_THROWS_AS(read_automaton(as_json, "<stdin>", AutomatonFileFormat::json), InputError);
  std::istringstream dot("digraph {}");
  CHECK_THROWS_AS(read_automaton(dot, "<stdin>", AutomatonFileFormat::dot), InputError);
}

TEST_CASE("a failed write leaves no file and no temporary behind") {
  ScratchDir dir("atomic");
  // A directory that does not exist.
  const std::string missing = dir / "no/such/dir/m.json";
  CHECK_THROWS_AS(write_automaton_file(missing, machine()), InputError);
  CHECK_FALSE(fs::exists(missing));
  CHECK(dir.entries().empty());

  // The writer itself fails part-way (a name JSON cannot carry): the previous file stays
  // as it was and nothing else appears.
  write_automaton_file(dir / "m.json", machine());
  const std::string before = contents(dir / "m.json");
  AutomatonBuilder b("bad");
  b.add_event({"ok"});
  b.add_state("\xff");
  const Automaton bad = std::move(b).build();
  CHECK_THROWS_AS(write_automaton_file(dir / "m.json", bad), ModelError);
  CHECK(contents(dir / "m.json") == before);
  CHECK(dir.entries() == std::vector<std::string>{"m.json"});

  // Writing onto a directory cannot replace it.
  fs::create_directory(dir / "d.json");
  CHECK_THROWS_AS(write_automaton_file(dir / "d.json", machine()), InputError);
  CHECK(fs::is_directory(dir / "d.json"));
  std::vector<std::string> entries = dir.entries();
  std::sort(entries.begin(), entries.end());
  CHECK(entries == std::vector<std::string>{"d.json", "m.json"});
}

// Tens of megabytes go through the background writer: every byte lands, in order, both
// while full buffers go out by direct I/O and after a flush in mid-stream has left the
// offset unaligned; a writer that fails late still leaves nothing behind.
TEST_CASE("large atomic writes arrive whole and in order") {
  ScratchDir dir("large");
  std::string expected;
  const auto write = [&](std::ostream& out) {
    for (int line = 0; line < 1500000; ++line) {
      const std::string text = std::to_string(std::uint64_t{7919} * line) + " transition line\n";
      out << text;
      expected += text;
      if (line % 400000 == 399999) out.flush();  // the first after 10 MB
      if (line == 900000) {
        const std::string block(9 << 20, static_cast<char>('a' + line % 26));
        out.write(block.data(), static_cast<std::streamsize>(block.size()));
        expected += block;
      }
    }
  };
  write_file_atomically(dir / "big.txt", write);
  REQUIRE(expected.size() > 40u << 20);
  CHECK(contents(dir / "big.txt") == expected);
  CHECK(dir.entries() == std::vector<std::string>{"big.txt"});

  struct Late {};
  CHECK_THROWS_AS(write_file_atomically(dir / "late.txt",
                                        [&](std::ostream& out) {
                                          out << expected;
                                          throw Late{};
                                        }),
                  Late);
  CHECK(dir.entries() == std::vector<std::string>{"big.txt"});
}

TEST_CASE("a successful write replaces the previous file") {
  ScratchDir dir("replace");
  write_automaton_file(dir / "m.json", machine());
  AutomatonBuilder b("other");
  b.add_states(3);
  const Automaton other = std::move(b).build();
  write_automaton_file(dir / "m.json", other);
  require_equal(read_automaton_file(dir / "m.json"), other);
  CHECK(dir.entries() == std::vector<std::string>{"m.json"});
}
