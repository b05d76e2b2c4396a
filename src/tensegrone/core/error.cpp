#include "tensegrone/core/error.hpp"

namespace tensegrone {
namespace {
std::string joinFaults(const std::vector<Fault>& faults) {
  std::string s;
  for (const auto& f : faults) {
    if (!s.empty()) s += '\n';
    s += f.str();
  }
  return s;
}
}  // namespace

std::string Fault::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  if (!s.empty()) s += ": ";
  if (!path.empty()) s += path + ": ";
  return s + message;
}

InputError::InputError(std::vector<Fault> faults)
    : std::runtime_error(joinFaults(faults)), faults_(std::move(faults)) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), faults_{Fault{"", 0, 0, "", message}} {}

}  // namespace tensegrone
