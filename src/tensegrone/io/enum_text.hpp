#pragma once
// The texts that files carry for the library's enums: scenario settings that choose a method
// (docs/scenario.md), stop reasons and planner statuses (docs/plan.md, docs/roadmap.md). The one
// place where these enums become text and back.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/status.hpp"

namespace tensegrone::io {

template <class E>
struct EnumTexts;

template <>
struct EnumTexts<RollingMethod> {
  static constexpr std::array<std::pair<RollingMethod, const char*>, 2> kAll{
      {{RollingMethod::kSst, "sst"}, {RollingMethod::kReference, "reference"}}};
};

template <>
struct EnumTexts<CollisionMethod> {
  static constexpr std::array<std::pair<CollisionMethod, const char*>, 2> kAll{
      {{CollisionMethod::kEsdf, "esdf"}, {CollisionMethod::kGuided, "guided"}}};
};

template <>
struct EnumTexts<StopReason> {
  static constexpr std::array<std::pair<StopReason, const char*>, 5> kAll{
      {{StopReason::kNone, "none"},
       {StopReason::kBudget, "budget"},
       {StopReason::kStall, "stall"},
       {StopReason::kDeadline, "deadline"},
       {StopReason::kStopRequested, "stop"}}};
};

template <>
struct EnumTexts<PlannerStatus> {
  static constexpr std::array<std::pair<PlannerStatus, const char*>, 4> kAll{
      {{PlannerStatus::kExactSolution, "solved"},
       {PlannerStatus::kApproximateSolution, "approximate"},
       {PlannerStatus::kNoSolution, "no solution"},
       {PlannerStatus::kTimeout, "timeout"}}};
};

/// The text of `e` (every enumerator has one).
template <class E>
const char* toText(E e) {
  for (const auto& [value, text] : EnumTexts<E>::kAll)
    if (value == e) return text;
  return "";
}

/// The enumerator whose text is `text`, if any.
template <class E>
std::optional<E> fromText(std::string_view text) {
  for (const auto& [value, t] : EnumTexts<E>::kAll)
    if (text == t) return value;
  return std::nullopt;
}

/// Every text of E, in declaration order (for "expected one of ..." messages).
template <class E>
std::vector<std::string> textsOf() {
  std::vector<std::string> out;
  for (const auto& [value, text] : EnumTexts<E>::kAll) out.emplace_back(text);
  return out;
}

}  // namespace tensegrone::io
