// The tuning switch DES_PLATFORM_TUNING: 0 turns off huge-page advice, background paging
// and direct I/O, anything else or nothing leaves them on; files are the same either way.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "des/core/automaton.h"
#include "des/io/automaton_io.h"
#include "des/io/automaton_json.h"
#include "des/support/atomic_write.h"
#include "des/support/error.h"
#include "des/support/fault_ahead.h"
#include "des/support/large_array.h"
#include "des/support/platform.h"
#include "scratch_dir.h"

namespace des {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMiB = std::size_t{1} << 20;

// Sets DES_PLATFORM_TUNING (or unsets it) for the scope, then restores what was there.
class Tuning {
 public:
  explicit Tuning(std::optional<std::string> value) {
    if (const char* old = std::getenv("DES_PLATFORM_TUNING")) old_ = old;
    if (value)
      ::setenv("DES_PLATFORM_TUNING", value->c_str(), 1);
    else
      ::unsetenv("DES_PLATFORM_TUNING");
  }
  ~Tuning() {
    if (old_)
      ::setenv("DES_PLATFORM_TUNING", old_->c_str(), 1);
    else
      ::unsetenv("DES_PLATFORM_TUNING");
  }

 private:
  std::optional<std::string> old_;
};

// A fresh directory per test case, removed afterwards.
struct ScratchDir : test::ScratchDir {
  explicit ScratchDir(const std::string& tag) : test::ScratchDir("des_platform_tuning_test", tag) {}
};

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Pages of the mapping [begin, begin + bytes) that are resident.
std::size_t resident_pages(void* begin, std::size_t bytes) {
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  std::vector<unsigned char> in_core(bytes / page);
  REQUIRE(::mincore(begin, bytes, in_core.data()) == 0);
  std::size_t count = 0;
  for (unsigned char c : in_core) count += c & 1;
  return count;
}

// Several MB, so that the writer thread and direct I/O take part.
std::string large_text() {
  std::string text;
  for (std::uint64_t line = 0; text.size() < (std::size_t{13} << 20); ++line)
    text += std::to_string(line * 104729) + " a line\n";
  return text;
}

void write_text(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

// A compact automaton large enough to fill several file buffers.
Automaton large_automaton() {
  constexpr StateId kStates = 300000;
  std::vector<Event> events{{"a", Control::controllable}, {"b", Control::uncontrollable}};
  std::vector<std::uint64_t> offsets{0};
  std::vector<Transition> transitions;
  for (StateId s = 0; s < kStates; ++s) {
    transitions.push_back({0, (s + 1) % kStates});
    transitions.push_back({1, (s * 7 + 3) % kStates});
    offsets.push_back(transitions.size());
  }
  std::vector<std::uint8_t> marked(kStates, 0);
  marked[0] = 1;
  return Automaton("large", Alphabet(std::move(events)), kStates, std::move(offsets),
                   std::move(transitions), {0}, std::move(marked));
}

TEST_CASE("DES_PLATFORM_TUNING=0 turns the tuning off; anything else leaves it on") {
  {
    const Tuning tuning(std::nullopt);
    CHECK(platform::tuning_enabled());
  }
  {
    const Tuning tuning(std::string("1"));
    CHECK(platform::tuning_enabled());
  }
  {
    const Tuning tuning(std::string("0"));
    CHECK_FALSE(platform::tuning_enabled());
  }
}

TEST_CASE("with the tuning off no huge pages are asked for") {
  const Tuning tuning(std::string("0"));
  std::vector<std::uint8_t> array;
  reserve_large(array, 64 * kMiB);
  CHECK_FALSE(advise_large_array(array.data(), array.capacity()));
}

TEST_CASE("with the tuning off nothing is populated in the background") {
  const Tuning tuning(std::string("0"));
  const std::size_t bytes = 32 * kMiB;
  void* mapping = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  REQUIRE(mapping != MAP_FAILED);
  {
    detail::FaultAhead fault_ahead(1);
    fault_ahead.track(0, mapping, bytes, 0);
    fault_ahead.populate_whole(0);
    fault_ahead.stop();
  }
  CHECK(resident_pages(mapping, bytes) == 0);
  ::munmap(mapping, bytes);
}

TEST_CASE("with the tuning off no file is put in direct mode") {
  const Tuning tuning(std::string("0"));
  ScratchDir dir("direct");
  const int fd = ::open((dir / "f").c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
  REQUIRE(fd >= 0);
  CHECK_FALSE(platform::set_direct_io(fd, true));
  ::close(fd);

  // An EINVAL where a direct write would be is a failure, not a reason to leave
  // direct I/O: there is none.
  const std::string text = large_text();
  platform::inject_failure(platform::SystemCall::write, 2, EINVAL);
  CHECK_THROWS_AS(write_text(dir / "big.txt", text), InputError);
  platform::clear_injected_failure();
  CHECK_FALSE(fs::exists(dir / "big.txt"));
}

TEST_CASE("files are the same with the tuning on and off") {
  ScratchDir dir("same");
  const std::string text = large_text();
  const Automaton automaton = large_automaton();
  for (const char* value : {"1", "0"}) {
    const Tuning tuning{std::string(value)};
    write_text(dir / (std::string("text") + value), text);
    write_automaton_file(dir / (std::string("automaton") + value + ".json"), automaton, {false});
  }
  CHECK(contents(dir / "text1") == text);
  CHECK(contents(dir / "text0") == text);
  const std::string json = contents(dir / "automaton1.json");
  CHECK(json.size() > (std::size_t{8} << 20));
  CHECK(contents(dir / "automaton0.json") == json);
  // The same writer onto a stream that is not a file buffer.
  std::ostringstream stream;
  write_automaton_json(stream, automaton, {false});
  CHECK(stream.str() == json);
}

}  // namespace
}  // namespace des
