// The one owner of output directories: new and owned directories are replaced whole,
// foreign ones refused untouched, and a failure at any step (a throwing writer, an
// injected rename) leaves the old directory as it was with no temporary beside it.

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/support/error.h"
#include "des/support/output_directory.h"
#include "des/support/platform.h"
#include "directory_snapshot.h"
#include "scratch_dir.h"

namespace des {
namespace {

namespace fs = std::filesystem;
using platform::SystemCall;
using test::directory_snapshot;

struct ScratchDir : test::ScratchDir {
  explicit ScratchDir(const std::string& tag) : test::ScratchDir("des_output_directory_test", tag) {}
};

// An injection never outlives its test case.
struct Injection {
  Injection(SystemCall call, std::uint64_t nth, int error) { platform::inject_failure(call, nth, error); }
  ~Injection() { platform::clear_injected_failure(); }
};

// Moves into `dir` for its lifetime.
struct WorkingDirectory {
  explicit WorkingDirectory(const fs::path& dir) : previous(fs::current_path()) { fs::current_path(dir); }
  ~WorkingDirectory() { fs::current_path(previous); }
  fs::path previous;
};

const OutputOwnership kRun = OutputOwnership::manifest("manifest.json");

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void put(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

void write_text(OutputDirectory& output, const std::string& name, const std::string& text) {
  output.write(name, [&](std::ostream& out) { out << text; });
}

// A previous run's output in `dir`: a.txt, sub/b.txt, and the manifest listing them.
void previous_run(const std::string& dir) {
  OutputDirectory output(dir, kRun);
  write_text(output, "a.txt", "old a\n");
  write_text(output, "sub/b.txt", "old b\n");
  output.commit();
}

// Expects InputError naming `dir` whose reason contains `reason`.
template <class Body>
void require_refusal(const std::string& dir, const std::string& reason, Body body) {
  try {
    body();
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == dir);
    CHECK_THAT(e.reason(), Catch::Contains(reason));
  }
}

TEST_CASE("a new directory, with its parents and subdirectories, appears at the commit") {
  ScratchDir scratch("new");
  const std::string dir = scratch / "deep/out";
  OutputDirectory output(dir, kRun);
  CHECK_FALSE(fs::exists(scratch / "deep"));  // nothing before the first file
  write_text(output, "a.txt", "a\n");
  std::ofstream(output.stage("sub/deeper/c.txt")) << "c\n";
  output.add_later("figure.png");
  CHECK_FALSE(fs::exists(dir));
  output.commit(nlohmann::json{{"kind", "test"}, {"files", "replaced"}});
  CHECK(directory_snapshot(scratch.path / "deep") ==
        std::map<std::string, std::string>{{"out/", ""},
                                           {"out/a.txt", "a\n"},
                                           {"out/manifest.json", contents(dir + "/manifest.json")},
                                           {"out/sub/", ""},
                                           {"out/sub/deeper/", ""},
                                           {"out/sub/deeper/c.txt", "c\n"}});
  const nlohmann::json manifest = nlohmann::json::parse(contents(dir + "/manifest.json"));
  CHECK(manifest == nlohmann::json{{"kind", "test"},
                                   {"files", {"a.txt", "sub/deeper/c.txt"}},
                                   {"later", {"figure.png"}}});
}

TEST_CASE("nothing is created when the caller stops before its first file or its commit") {
  ScratchDir scratch("abandoned");
  { const OutputDirectory output(scratch / "never", kRun); }
  {
    OutputDirectory output(scratch / "staged", kRun);
    write_text(output, "a.txt", "a\n");
  }
  CHECK(scratch.entries().empty());
}

TEST_CASE("a rerun replaces an owned directory, its later files and what it no longer writes") {
  ScratchDir scratch("rerun");
  const std::string dir = scratch / "out";
  {
    OutputDirectory output(dir, kRun);
    write_text(output, "a.txt", "old a\n");
    write_text(output, "sub/b.txt", "old b\n");
    output.add_later("sub/figure.png");
    output.commit();
  }
  put(dir + "/sub/figure.png", "drawn after the commit\n");
  ::chmod(dir.c_str(), 0750);
  OutputDirectory output(dir, kRun);
  write_text(output, "a.txt", "new a\n");
  output.commit();
  CHECK(directory_snapshot(dir) == std::map<std::string, std::string>{
                             {"a.txt", "new a\n"}, {"manifest.json", contents(dir + "/manifest.json")}});
  CHECK(nlohmann::json::parse(contents(dir + "/manifest.json")) == nlohmann::json{{"files", {"a.txt"}}});
  CHECK((fs::status(dir).permissions() & fs::perms::all) == static_cast<fs::perms>(0750));
  CHECK(scratch.entries() == std::vector<std::string>{"out"});
}

TEST_CASE("an empty directory is owned; a file where the directory should be is refused") {
  ScratchDir scratch("empty_and_file");
  fs::create_directory(scratch / "empty");
  OutputDirectory output(scratch / "empty", kRun);
  write_text(output, "a.txt", "a\n");
  output.commit();
  CHECK(fs::exists(scratch / "empty/a.txt"));
  put(scratch / "plain", "mine\n");
  require_refusal(scratch / "plain", "exists and is not a directory",
                  [&] { OutputDirectory(scratch / "plain", kRun); });
  CHECK(contents(scratch / "plain") == "mine\n");
}

TEST_CASE("a foreign entry is refused and the directory left as it was") {
  ScratchDir scratch("foreign");
  const std::string dir = scratch / "out";
  const auto check_refused = [&](const std::string& entry) {
    INFO(entry);
    const auto before = directory_snapshot(dir);
    require_refusal(dir, "holds '" + entry + "'", [&] { OutputDirectory(dir, kRun); });
    CHECK(directory_snapshot(dir) == before);
    CHECK(scratch.entries() == std::vector<std::string>{"out"});
  };
  put(dir + "/notes.txt", "mine\n");
  check_refused("notes.txt");  // no manifest
  fs::remove_all(dir);
  previous_run(dir);
  put(dir + "/notes.txt", "mine\n");
  check_refused("notes.txt");
  fs::remove(dir + "/notes.txt");
  put(dir + "/sub/notes.txt", "mine\n");
  check_refused("sub/notes.txt");
  fs::remove(dir + "/sub/notes.txt");
  fs::create_directory(dir + "/empty");
  check_refused("empty");
  fs::remove(dir + "/empty");
  fs::create_symlink("a.txt", dir + "/link");
  check_refused("link");
  fs::remove(dir + "/link");
  // The files a manifest lists count only as the kind it lists: a listed file that is
  // now a folder is someone else's.
  fs::remove(dir + "/a.txt");
  fs::create_directory(dir + "/a.txt");
  check_refused("a.txt");
}

TEST_CASE("a foreign file that appears during the work is refused at the commit") {
  ScratchDir scratch("late_foreign");
  const std::string dir = scratch / "out";
  previous_run(dir);
  OutputDirectory output(dir, kRun);
  write_text(output, "a.txt", "new a\n");
  put(dir + "/notes.txt", "mine\n");
  const auto before = directory_snapshot(dir);
  require_refusal(dir, "holds 'notes.txt'", [&] { output.commit(); });
  CHECK(directory_snapshot(dir) == before);
}

TEST_CASE("a manifest cannot make anything outside its directory replaceable") {
  ScratchDir scratch("manifest");
  const std::string dir = scratch / "out";
  put(scratch / "outside.txt", "mine\n");
  put(dir + "/manifest.json", R"({"files": ["../outside.txt", "/etc/passwd", "x.txt", "a/./b", 3]})");
  put(dir + "/x.txt", "x\n");
  OutputDirectory output(dir, kRun);
  write_text(output, "y.txt", "y\n");
  output.commit();
  CHECK(contents(scratch / "outside.txt") == "mine\n");
  CHECK(directory_snapshot(dir) == std::map<std::string, std::string>{
                             {"manifest.json", contents(dir + "/manifest.json")}, {"y.txt", "y\n"}});
  put(dir + "/manifest.json", R"(["not", "a", "manifest"])");
  require_refusal(dir, "not a manifest of this command", [&] { OutputDirectory(dir, kRun); });
}

TEST_CASE("without its manifest, a directory is owned by the names an earlier version wrote") {
  ScratchDir scratch("unlisted");
  const std::string dir = scratch / "out";
  const OutputOwnership before_manifests = OutputOwnership::manifest("manifest.json", {"a.txt", "sub/b.txt"});
  put(dir + "/a.txt", "a\n");
  put(dir + "/sub/b.txt", "b\n");
  {
    OutputDirectory output(dir, before_manifests);
    write_text(output, "c.txt", "c\n");
    output.commit();
  }
  CHECK(fs::exists(dir + "/manifest.json"));
  CHECK_FALSE(fs::exists(dir + "/a.txt"));
  // Once a manifest is there, it alone says what is owned.
  put(dir + "/a.txt", "a\n");
  require_refusal(dir, "holds 'a.txt'", [&] { OutputDirectory(dir, before_manifests); });
  fs::remove(dir + "/manifest.json");
  require_refusal(dir, "holds 'c.txt'", [&] { OutputDirectory(dir, before_manifests); });
}

TEST_CASE("names outside the directory, repeated names and the manifest's own are refused") {
  ScratchDir scratch("names");
  OutputDirectory output(scratch / "out", kRun);
  for (const char* name : {"", "../x", "/tmp/x", "a//b", "a/./b", "a/", "sub/../x"})
    require_refusal(scratch / "out", "is not a name inside the directory", [&] { output.stage(name); });
  write_text(output, "a.txt", "a\n");
  require_refusal(scratch / "out", "written twice", [&] { output.stage("a.txt"); });
  require_refusal(scratch / "out", "written twice", [&] { output.add_later("a.txt"); });
  require_refusal(scratch / "out", "written twice", [&] { output.stage("manifest.json"); });
}

// Over a previous run, stages a file and calls `fail`, which must fail the output;
// expects the old directory as it was and nothing beside it.
template <class Fail>
void check_failure_keeps_old(Fail fail) {
  ScratchDir scratch("failure");
  const std::string dir = scratch / "out";
  previous_run(dir);
  const auto before = directory_snapshot(dir);
  {
    OutputDirectory output(dir, kRun);
    write_text(output, "a.txt", "new a\n");
    CHECK(scratch.entries().size() == 2);  // the directory and its staged sibling
    fail(output);
  }
  CHECK(directory_snapshot(dir) == before);
  CHECK(scratch.entries() == std::vector<std::string>{"out"});
}

TEST_CASE("a writer that throws leaves the old directory and no temporary") {
  check_failure_keeps_old([](OutputDirectory& output) {
    CHECK_THROWS_AS(output.write("c.txt", [](std::ostream&) { throw std::runtime_error("disk"); }),
                    std::runtime_error);
  });
}

TEST_CASE("a failed rename at the commit leaves the old directory and no temporary") {
  // The commit's renames: the manifest's file (1), the old directory aside (2), the new
  // one into its place (3).
  for (const std::uint64_t nth : {1, 2, 3}) {
    INFO("rename " << nth);
    check_failure_keeps_old([&](OutputDirectory& output) {
      const Injection injection(SystemCall::rename, nth, EXDEV);
      CHECK_THROWS_AS(output.commit(), InputError);
      CHECK_FALSE(platform::injected_failure_pending());
    });
  }
  // Into a directory that does not exist yet: the one rename after the manifest's.
  ScratchDir scratch("failed_create");
  {
    OutputDirectory output(scratch / "out", kRun);
    write_text(output, "a.txt", "a\n");
    const Injection injection(SystemCall::rename, 2, EACCES);
    require_refusal(scratch / "out", "cannot create it", [&] { output.commit(); });
  }
  CHECK(scratch.entries().empty());
}

TEST_CASE("the marker rule owns only marked files of the names it writes") {
  ScratchDir scratch("marker");
  const std::string dir = scratch / "gen";
  const OutputOwnership c = OutputOwnership::marked("generated", {"x.h", "x.c"});
  const auto generate = [&](const OutputOwnership& ownership, const std::vector<std::string>& names) {
    OutputDirectory output(dir, ownership);
    for (const std::string& name : names) write_text(output, name, "/* generated */\n" + name + "\n");
    output.commit();
  };
  generate(c, {"x.h", "x.c"});
  generate(c, {"x.h", "x.c"});
  CHECK(directory_snapshot(dir) == std::map<std::string, std::string>{{"x.c", "/* generated */\nx.c\n"},
                                                            {"x.h", "/* generated */\nx.h\n"}});
  CHECK(scratch.entries() == std::vector<std::string>{"gen"});
  // Marked files of other names are another generation's.
  const auto before = directory_snapshot(dir);
  require_refusal(dir, "holds 'x.", [&] { generate(OutputOwnership::marked("generated", {"x.st"}), {"x.st"}); });
  // An unmarked file of a generated name is the user's.
  put(dir + "/x.h", "/* mine */\n");
  require_refusal(dir, "holds 'x.h'", [&] { generate(c, {"x.h", "x.c"}); });
  CHECK(contents(dir + "/x.h") == "/* mine */\n");
  CHECK(contents(dir + "/x.c") == before.at("x.c"));
  // Later files need a manifest, which the marker rule has not.
  CHECK_THROWS_AS(OutputDirectory(scratch / "other", c).add_later("y.png"), std::logic_error);
}

TEST_CASE("the working directory is refused; a link to a directory stays a link") {
  ScratchDir scratch("links");
  const std::string dir = scratch / "real";
  previous_run(dir);
  fs::create_directory_symlink("real", scratch / "link");
  {
    OutputDirectory output(scratch / "link", kRun);
    write_text(output, "a.txt", "through the link\n");
    output.commit();
  }
  CHECK(fs::is_symlink(scratch / "link"));
  CHECK(contents(dir + "/a.txt") == "through the link\n");
  CHECK_FALSE(fs::exists(dir + "/sub"));

  const auto before = directory_snapshot(dir);
  {
    const WorkingDirectory inside(dir);
    for (const std::string& name : {std::string("."), std::string(".."), dir})
      require_refusal(name, "is the working directory", [&] { OutputDirectory(name, kRun); });
  }
  CHECK(directory_snapshot(dir) == before);
}

}  // namespace
}  // namespace des
