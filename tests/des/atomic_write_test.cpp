// Every failure path of the atomic writer, injected into the platform module's system
// calls: a failure names file and reason and leaves the previous file, and no temporary;
// a recovered one (short write, direct I/O's EINVAL, a taken name) writes it all.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "des/support/atomic_write.h"
#include "des/support/error.h"
#include "des/support/platform.h"
#include "scratch_dir.h"

namespace des {
namespace {

namespace fs = std::filesystem;
using platform::SystemCall;

// A fresh directory per test case, removed afterwards.
struct ScratchDir : test::ScratchDir {
  explicit ScratchDir(const std::string& tag) : test::ScratchDir("des_atomic_write_test", tag) {}
};

// An injection never outlives its test case.
struct Injection {
  Injection(SystemCall call, std::uint64_t nth, int error) {
    platform::inject_failure(call, nth, error);
  }
  ~Injection() { platform::clear_injected_failure(); }
};

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Large enough for the background writer and direct I/O: the first 4 MiB buffer is
// written by the caller, the later ones by the writer thread.
std::string large_text() {
  std::string text;
  for (std::uint64_t line = 0; text.size() < (std::size_t{21} << 20); ++line)
    text += std::to_string(line * 7919) + " line of the large file\n";
  return text;
}

const std::string kPrevious = "the previous content\n";
const std::string kSmall = "a small file\n";

void write_text(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

// Writes `text` over a file holding kPrevious under the injection; expects InputError
// naming the file and `reason`, and the previous file alone in the directory.
void check_failure(SystemCall call, std::uint64_t nth, int error, const std::string& text,
                   const std::string& reason) {
  ScratchDir dir("failure");
  const std::string target = dir / "out.txt";
  write_text(target, kPrevious);
  const Injection injection(call, nth, error);
  try {
    write_text(target, text);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == target);
    CHECK(e.reason() == reason + ": " + std::strerror(error));
  }
  CHECK_FALSE(platform::injected_failure_pending());
  CHECK(contents(target) == kPrevious);
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});
}

// Writes `text` over kPrevious under the injection; expects success and the new content.
void check_recovery(SystemCall call, std::uint64_t nth, int error, const std::string& text) {
  ScratchDir dir("recovery");
  const std::string target = dir / "out.txt";
  write_text(target, kPrevious);
  const Injection injection(call, nth, error);
  write_text(target, text);
  CHECK_FALSE(platform::injected_failure_pending());
  CHECK(contents(target) == text);
  CHECK(dir.entries() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("a short write is completed by the next one") {
  check_recovery(SystemCall::write, 1, 0, kSmall);
  // The second write is the writer thread's first, by direct I/O: the rest of its buffer
  // follows in another.
  check_recovery(SystemCall::write, 2, 0, large_text());
}

TEST_CASE("EINVAL from a direct write falls back to the page cache") {
  check_recovery(SystemCall::write, 2, EINVAL, large_text());
}

TEST_CASE("EINVAL from a write through the page cache is a failure") {
  check_failure(SystemCall::write, 1, EINVAL, kSmall, "cannot write file");
}

TEST_CASE("a full disk fails the write, in the caller's write or the writer thread's") {
  check_failure(SystemCall::write, 1, ENOSPC, kSmall, "cannot write file");
  check_failure(SystemCall::write, 1, ENOSPC, large_text(), "cannot write file");
  check_failure(SystemCall::write, 3, ENOSPC, large_text(), "cannot write file");
}

TEST_CASE("a temporary name already taken is passed over; a refused one is a failure") {
  check_recovery(SystemCall::open, 1, EEXIST, kSmall);
  check_failure(SystemCall::open, 1, EACCES, kSmall, "cannot create file");
}

TEST_CASE("a failed fsync fails the write") {
  check_failure(SystemCall::fsync, 1, EIO, kSmall, "cannot flush file");
  check_failure(SystemCall::fsync, 1, EIO, large_text(), "cannot flush file");
}

TEST_CASE("a failed rename fails the write") {
  check_failure(SystemCall::rename, 1, EXDEV, kSmall, "cannot replace file");
  check_failure(SystemCall::rename, 1, EACCES, large_text(), "cannot replace file");
}

TEST_CASE("an injection waits for its call and is withdrawn unused") {
  ScratchDir dir("pending");
  const Injection injection(SystemCall::rename, 2, EIO);
  write_text(dir / "first.txt", kSmall);
  CHECK(platform::injected_failure_pending());
  platform::clear_injected_failure();
  write_text(dir / "second.txt", kSmall);
  CHECK(contents(dir / "second.txt") == kSmall);
}

}  // namespace
}  // namespace des
