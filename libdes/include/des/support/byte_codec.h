#pragma once
// A byte string of fixed-width little-endian words, written and read back in the same
// order: the payload a ProcessGroup's all-gather carries. Doubles travel as their IEEE
// bits, so every value (inf, NaN and its payload, -0) returns exactly. O(1) per word.

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace des {

static_assert(std::numeric_limits<double>::is_iec559 && sizeof(double) == 8,
              "doubles travel as IEEE 754 binary64 bits");

class ByteWriter {
 public:
  void put_u64(std::uint64_t value) {
    // Little-endian whatever the host, so that ranks on unlike machines agree.
    for (int shift = 0; shift < 64; shift += 8)
      bytes_.push_back(static_cast<char>((value >> shift) & 0xFF));
  }
  void put_i64(std::int64_t value) { put_u64(static_cast<std::uint64_t>(value)); }
  void put_bool(bool value) { put_u64(value ? 1 : 0); }
  void put_f64(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    put_u64(bits);
  }
  /// Its length, then its bytes (any, NUL included).
  void put_text(std::string_view text) {
    put_u64(text.size());
    bytes_.append(text.data(), text.size());
  }

  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads what a ByteWriter wrote, in its order; throws std::runtime_error when the
/// bytes end early or a value does not fit what it is read as.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

  std::uint64_t u64() {
    need(8);
    std::uint64_t value = 0;
    for (int k = 0; k < 8; ++k)
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + k])) << (8 * k);
    at_ += 8;
    return value;
  }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  bool boolean() {
    const std::uint64_t value = u64();
    if (value > 1) throw std::runtime_error("byte string: not a boolean");
    return value == 1;
  }
  /// An unsigned value that must fit `Int` (a count, an id, an enumeration's code).
  template <class Int>
  Int unsigned_as() {
    const std::uint64_t value = u64();
    if (value > static_cast<std::uint64_t>(std::numeric_limits<Int>::max()))
      throw std::runtime_error("byte string: a value out of range");
    return static_cast<Int>(value);
  }
  double f64() {
    const std::uint64_t bits = u64();
    double value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  std::string text() {
    const std::uint64_t size = u64();
    need(size);
    std::string value(bytes_.substr(at_, size));
    at_ += size;
    return value;
  }

  /// Throws unless every byte was read: a reader that stops short read something else.
  void finish() const {
    if (at_ != bytes_.size()) throw std::runtime_error("byte string: bytes left over");
  }

 private:
  void need(std::uint64_t count) const {
    if (count > bytes_.size() - at_) throw std::runtime_error("byte string: ends early");
  }

  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace des
