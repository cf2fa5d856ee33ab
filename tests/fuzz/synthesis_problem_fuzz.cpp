// Fuzz harness for read_synthesis_problem_file: the input is written to a problem file
// in a fresh directory (the reader takes only paths) and read; every component of a
// problem that reads must come back equal through JSON. O(input size) per input.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "des/io/synthesis_problem.h"
#include "des/support/error.h"
#include "input_bounds.h"
#include "round_trip.h"

namespace {

// One directory per process, so that parallel runs do not share the file, and relative
// component names find nothing but the problem file itself. In memory where the system
// has such a folder: with a file on disk per input, the fuzzer mostly waits for the disk.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    std::string pattern = (base / "des-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) des::fuzz::fail("setup", "cannot create a scratch directory");
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (des::fuzz::mentions_large_count(data, size)) return 0;
  static const ScratchDirectory scratch;
  const std::string file = (scratch.path() / "problem.json").string();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) des::fuzz::fail("setup", "cannot write " + file);
  }
  des::SynthesisProblem problem;
  try {
    problem = des::read_synthesis_problem_file(file);
  } catch (const des::InputError&) {
    return 0;
  } catch (const des::ModelError&) {
    return 0;
  }
  for (const auto* group : {&problem.plants, &problem.specs})
    for (const des::Automaton& component : *group) des::fuzz::require_json_round_trip(component);
  return 0;
}
