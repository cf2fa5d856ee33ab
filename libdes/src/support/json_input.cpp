// The validating JSON layer (des/support/json_input.h): a SAX handler builds the DOM itself, so
// that it sees each key before the DOM would overwrite an earlier one, and knows the
// pointer of every value it is given. O(text size), one pass.

#include "des/support/json_input.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

namespace des {

using json = nlohmann::json;

std::string json_pointer_token(const std::string& token) {
  std::string out;
  out.reserve(token.size());
  for (char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

InputError json_parse_failure(const std::string& file, const std::string& pointer,
                              std::size_t byte, const std::exception& error) {
  // The only value nlohmann refuses after lexing it: a number whose double is infinite.
  if (dynamic_cast<const json::out_of_range*>(&error))
    return InputError(file, pointer, "number too large to represent");
  std::string_view message = error.what();
  // nlohmann prefixes "[json.exception.parse_error.101] "; the id means nothing to users.
  if (!message.empty() && message.front() == '[') {
    auto close = message.find("] ");
    if (close != std::string_view::npos) message.remove_prefix(close + 2);
  }
  constexpr std::string_view kAt = "parse error at ";
  if (message.substr(0, kAt.size()) == kAt) {
    std::string_view rest = message.substr(kAt.size());
    auto colon = rest.find(": ");
    if (rest.substr(0, 5) == "line " && colon != std::string_view::npos)
      return InputError(file, std::string(rest.substr(0, colon)),
                        std::string(rest.substr(colon + 2)));
  }
  return InputError(file, "byte " + std::to_string(byte), std::string(message));
}

namespace {

class DomBuilder final : public nlohmann::json_sax<json> {
 public:
  explicit DomBuilder(const std::string& file) : file_(file) {}

  json take() && { return std::move(root_); }

  bool null() override { return add(nullptr); }
  bool boolean(bool value) override { return add(value); }
  bool number_integer(number_integer_t value) override { return add(value); }
  bool number_unsigned(number_unsigned_t value) override { return add(value); }
  bool number_float(number_float_t value, const string_t&) override { return add(value); }
  bool string(string_t& value) override { return add(std::move(value)); }
  // JSON text has no binary values; this only completes the interface.
  bool binary(binary_t& value) override { return add(json::binary(std::move(value))); }

  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& text) override {
    Frame& frame = open_.back();
    if (frame.container->contains(text))
      throw InputError(file_, container_pointer() + "/" + json_pointer_token(text), "duplicate key");
    frame.member = &(*frame.container)[text];
    frame.key = std::move(text);
    return true;
  }

  bool parse_error(std::size_t byte, const std::string&,
                   const nlohmann::detail::exception& error) override {
    throw json_parse_failure(file_, value_pointer(), byte, error);
  }

 private:
  struct Frame {
    json* container;
    json* member = nullptr;  // objects: the slot of the current key
    std::string key = {};
  };

  // Containers are filled one element at a time and a child is complete before its next
  // sibling is added, so the addresses kept in open_ stay valid.
  json* place(json&& value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& frame = open_.back();
    if (frame.container->is_array()) {
      frame.container->push_back(std::move(value));
      return &frame.container->back();
    }
    *frame.member = std::move(value);
    return frame.member;
  }

  bool add(json&& value) {
    place(std::move(value));
    return true;
  }
  bool open(json&& container) {
    open_.push_back({place(std::move(container))});
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }

  // The pointer of the innermost open container: each array's open element is its last.
  std::string container_pointer() const {
    std::string out;
    for (std::size_t i = 0; i + 1 < open_.size(); ++i) out += step(open_[i], 1);
    return out;
  }
  // The pointer of the value the parser is about to deliver.
  std::string value_pointer() const {
    return open_.empty() ? std::string() : container_pointer() + step(open_.back(), 0);
  }
  static std::string step(const Frame& frame, std::size_t open_elements) {
    if (frame.container->is_object()) return "/" + json_pointer_token(frame.key);
    return "/" + std::to_string(frame.container->size() - open_elements);
  }

  const std::string& file_;
  json root_;
  std::vector<Frame> open_;
};

}  // namespace

json parse_json(const std::string& text, const std::string& file) {
  DomBuilder builder(file);
  json::sax_parse(text, &builder);
  return std::move(builder).take();
}

json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot open file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_json(text.str(), path);
}

void JsonValue::fail(const std::string& reason) const { throw InputError(*file_, pointer_, reason); }

JsonValue JsonValue::member(const std::string& key, const nlohmann::json& value) const {
  return JsonValue(value, *file_, pointer_ + "/" + json_pointer_token(key));
}

std::string JsonValue::string() const {
  if (!value_->is_string()) fail("expected a string");
  return value_->get<std::string>();
}

bool JsonValue::boolean() const {
  if (!value_->is_boolean()) fail("expected a boolean");
  return value_->get<bool>();
}

double JsonValue::number() const {
  if (!value_->is_number()) fail("expected a number");
  const double x = value_->get<double>();
  // Parsed text cannot hold these, but a DOM built in code can.
  if (!std::isfinite(x)) fail("expected a finite number");
  return x;
}

std::int64_t JsonValue::signed_integer() const {
  if (!value_->is_number_integer()) fail("expected an integer");
  if (value_->is_number_unsigned() &&
      value_->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    fail("integer too large");
  return value_->get<std::int64_t>();
}

std::uint64_t JsonValue::unsigned_integer(const char* expected) const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  if (value_->is_number_integer() && value_->get<std::int64_t>() >= 0)
    return static_cast<std::uint64_t>(value_->get<std::int64_t>());
  fail(expected);
}

std::vector<JsonValue> JsonValue::array(const std::string& expected) const {
  if (!value_->is_array()) fail(expected);
  std::vector<JsonValue> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.emplace_back((*value_)[i], *file_, pointer_ + "/" + std::to_string(i));
  return out;
}

JsonObject JsonValue::object(const std::string& expected) const {
  if (!value_->is_object()) fail(expected);
  return JsonObject(*this);
}

JsonValue JsonObject::required(const std::string& key) {
  std::optional<JsonValue> found = optional(key);
  if (!found) value_.fail("missing required key \"" + key + "\"");
  return std::move(*found);
}

std::optional<JsonValue> JsonObject::optional(const std::string& key) {
  known_.push_back(key);
  auto found = value_.json().find(key);
  if (found == value_.json().end()) return std::nullopt;
  return value_.member(key, *found);
}

void JsonObject::reject_other_keys() const {
  for (const auto& item : value_.json().items())
    if (std::find(known_.begin(), known_.end(), item.key()) == known_.end())
      value_.member(item.key(), item.value()).fail("unknown key");
}

std::vector<std::pair<std::string, JsonValue>> JsonObject::members() const {
  std::vector<std::pair<std::string, JsonValue>> out;
  for (const auto& item : value_.json().items())
    out.emplace_back(item.key(), value_.member(item.key(), item.value()));
  return out;
}

}  // namespace des
