#pragma once
// The validating JSON layer of every reader: text to a nlohmann::json DOM that refuses
// duplicate keys and numbers beyond a double (RFC 8259 leaves both to the reader), and
// typed views whose failures are InputError(file, JSON pointer, reason). O(text size).

#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "des/support/error.h"

namespace des {

/// `token` as one reference token of a JSON pointer (RFC 6901: "~" -> "~0", "/" -> "~1").
std::string json_pointer_token(const std::string& token);

/// The InputError for what nlohmann's parser reports to a SAX handler's parse_error:
/// a number too large for a double at `pointer` (the value being read), or a syntax
/// error at "line L, column C" (the parser's own words), "byte N" when it names no line.
InputError json_parse_failure(const std::string& file, const std::string& pointer,
                              std::size_t byte, const std::exception& error);

/// Parses one JSON document. Throws InputError(file, place, reason) for a syntax error
/// ("line L, column C"), a key given twice in one object (its pointer, "duplicate key")
/// and a number that overflows a double (its pointer).
nlohmann::json parse_json(const std::string& text, const std::string& file);
/// parse_json of the file's contents; InputError(path, "", ...) when it cannot be read.
nlohmann::json read_json_file(const std::string& path);

class JsonObject;

/// A value of a parsed document together with its file and JSON pointer, so that every
/// typed access that does not fit names them. A view: the document must outlive it.
class JsonValue {
 public:
  JsonValue(const nlohmann::json& value, const std::string& file, std::string pointer = {})
      : value_(&value), file_(&file), pointer_(std::move(pointer)) {}

  const nlohmann::json& json() const { return *value_; }
  const std::string& pointer() const { return pointer_; }

  /// Throws InputError(file, pointer, reason).
  [[noreturn]] void fail(const std::string& reason) const;

  std::string string() const;
  bool boolean() const;
  /// A finite number, integer or not.
  double number() const;
  /// An integer (not 2.0) within T's range: "expected an integer" ("expected a
  /// non-negative integer" for unsigned T), "integer too large", "integer too small".
  template <typename T>
  T integer() const;
  /// The elements of an array; `expected` is the reason when the value is none.
  std::vector<JsonValue> array(const std::string& expected = "expected an array") const;
  /// The value as an object whose keys are checked by JsonObject.
  JsonObject object(const std::string& expected = "expected an object") const;

 private:
  friend class JsonObject;
  JsonValue member(const std::string& key, const nlohmann::json& value) const;
  std::int64_t signed_integer() const;
  std::uint64_t unsigned_integer(const char* expected) const;

  const nlohmann::json* value_;
  const std::string* file_;
  std::string pointer_;
};

/// An object whose readers ask for each key they know (required or optional), then call
/// reject_other_keys(): any key not asked for is an "unknown key" at its pointer.
class JsonObject {
 public:
  explicit JsonObject(JsonValue value) : value_(std::move(value)) {}

  std::size_t size() const { return value_.json().size(); }
  /// Throws "missing required key \"KEY\"" at the object's pointer when `key` is absent.
  JsonValue required(const std::string& key);
  std::optional<JsonValue> optional(const std::string& key);
  void reject_other_keys() const;
  /// Every member in key order, for objects whose keys are data, not a schema.
  std::vector<std::pair<std::string, JsonValue>> members() const;

 private:
  JsonValue value_;
  std::vector<std::string> known_;
};

template <typename T>
T JsonValue::integer() const {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>, "an integer type");
  if constexpr (std::is_unsigned_v<T>) {
    const std::uint64_t x = unsigned_integer("expected a non-negative integer");
    if (x > std::numeric_limits<T>::max()) fail("integer too large");
    return static_cast<T>(x);
  } else {
    const std::int64_t x = signed_integer();
    if (x > std::numeric_limits<T>::max()) fail("integer too large");
    if (x < std::numeric_limits<T>::min()) fail("integer too small");
    return static_cast<T>(x);
  }
}

}  // namespace des
