#include "spindle/io/submechanism_file.hpp"

namespace spindle {

std::string ModuleSpec::label() const {
  if (contextual_name.empty()) return name;
  if (name.empty()) return contextual_name;
  return contextual_name + " (" + name + ")";
}

}  // namespace spindle
