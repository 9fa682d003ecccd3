#include "spindle/error.hpp"

namespace spindle {
namespace {
std::string compose(const std::string& file, const std::string& element, const std::string& reason) {
  std::string msg;
  if (!file.empty()) msg += file + ": ";
  if (!element.empty()) msg += element + ": ";
  return msg + reason;
}
}  // namespace

Error::Error(const std::string& file, const std::string& element, const std::string& reason)
    : std::runtime_error(compose(file, element, reason)), file_(file), element_(element), reason_(reason) {}

Error::Error(const std::string& reason) : Error("", "", reason) {}

}  // namespace spindle
