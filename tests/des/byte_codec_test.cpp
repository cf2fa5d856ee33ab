// The byte codec of the process group's all-gather: every double returns with its bits
// (infinities, NaNs with their payloads, -0, subnormals), integers at their extremes,
// texts with any bytes, and a short or overlong string is refused.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "des/support/byte_codec.h"

namespace des {
namespace {

std::uint64_t bits_of(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

double from_bits(std::uint64_t bits) {
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST_CASE("byte codec: doubles return bit for bit") {
  using limits = std::numeric_limits<double>;
  const std::vector<double> values{0.0,
                                   -0.0,
                                   0.1,
                                   -1.0 / 3,
                                   limits::infinity(),
                                   -limits::infinity(),
                                   limits::quiet_NaN(),
                                   -limits::quiet_NaN(),
                                   from_bits(0x7FF8'0000'0000'1234ull),  // a NaN's payload
                                   from_bits(0x7FF0'0000'0000'0001ull),  // signalling
                                   limits::denorm_min(),
                                   limits::max(),
                                   limits::lowest(),
                                   limits::epsilon()};
  ByteWriter writer;
  for (double value : values) writer.put_f64(value);
  CHECK(writer.bytes().size() == 8 * values.size());
  ByteReader reader(writer.bytes());
  for (double value : values) {
    const double back = reader.f64();
    INFO(value);
    CHECK(bits_of(back) == bits_of(value));
  }
  CHECK_NOTHROW(reader.finish());
}

TEST_CASE("byte codec: integers, booleans and texts return, little-endian") {
  ByteWriter writer;
  writer.put_u64(0x0102030405060708ull);
  writer.put_u64(std::numeric_limits<std::uint64_t>::max());
  writer.put_i64(std::numeric_limits<std::int64_t>::min());
  writer.put_i64(-2);
  writer.put_bool(true);
  writer.put_bool(false);
  writer.put_text(std::string("a\0b", 3));
  writer.put_text("");
  writer.put_u64(255);
  CHECK(writer.bytes().substr(0, 8) == std::string("\x08\x07\x06\x05\x04\x03\x02\x01", 8));
  ByteReader reader(writer.bytes());
  CHECK(reader.u64() == 0x0102030405060708ull);
  CHECK(reader.u64() == std::numeric_limits<std::uint64_t>::max());
  CHECK(reader.i64() == std::numeric_limits<std::int64_t>::min());
  CHECK(reader.i64() == -2);
  CHECK(reader.boolean());
  CHECK_FALSE(reader.boolean());
  CHECK(reader.text() == std::string("a\0b", 3));
  CHECK(reader.text().empty());
  CHECK(reader.unsigned_as<std::uint8_t>() == 255);
  CHECK_NOTHROW(reader.finish());
}

TEST_CASE("byte codec: short strings, leftovers and values out of range are refused") {
  ByteWriter writer;
  writer.put_text("abcdef");
  const std::string& bytes = writer.bytes();
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    ByteReader reader(std::string_view(bytes).substr(0, cut));
    CHECK_THROWS_AS(reader.text(), std::runtime_error);
  }
  ByteReader leftover(bytes);
  leftover.u64();
  CHECK_THROWS_AS(leftover.finish(), std::runtime_error);

  ByteWriter wide;
  wide.put_u64(256);
  wide.put_u64(2);
  ByteReader narrow(wide.bytes());
  CHECK_THROWS_AS(narrow.unsigned_as<std::uint8_t>(), std::runtime_error);
  CHECK_THROWS_AS(narrow.boolean(), std::runtime_error);
}

}  // namespace
}  // namespace des
