// Message formatting of libdes's exception types (see des/support/error.h).

#include "des/support/error.h"

namespace des {

namespace {
std::string compose_message(const std::string& file, const std::string& place,
                            const std::string& reason) {
  std::string message = file.empty() ? std::string("<input>") : file;
  if (!place.empty()) message += ": " + place;
  return message + ": " + reason;
}
}  // namespace

InputError::InputError(std::string file, std::string place, std::string reason)
    : std::runtime_error(compose_message(file, place, reason)),
      file_(std::move(file)),
      place_(std::move(place)),
      reason_(std::move(reason)) {}

}  // namespace des
