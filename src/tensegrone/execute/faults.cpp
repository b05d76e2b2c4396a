#include "tensegrone/execute/faults.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "tensegrone/core/error.hpp"

namespace tensegrone::execute {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) out.push_back(part);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

bool number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

bool integer(const std::string& s, int lo, int hi, int& out) {
  double v = 0.0;
  if (!number(s, v) || v != static_cast<double>(static_cast<int>(v)) || v < lo || v > hi)
    return false;
  out = static_cast<int>(v);
  return true;
}

/// `cable_break:C` or `cable_stuck:C` into f; false for another fault, `bad` for a bad cable.
template <typename Bad>
bool cableFault(const std::vector<std::string>& what, InjectedFault& f, const Bad& bad) {
  if (what.empty() || (what[0] != "cable_break" && what[0] != "cable_stuck")) return false;
  f.kind = what[0] == "cable_break" ? FaultKind::kCableBreak : FaultKind::kCableStuck;
  if (what.size() != 2 || !integer(what[1], 0, 23, f.cable)) bad("the cable must be 0..23");
  return true;
}

}  // namespace

std::vector<InjectedFault> parseFaults(const std::string& spec, const std::string& source) {
  std::vector<InjectedFault> faults;
  if (spec.empty()) return faults;
  for (const std::string& item : split(spec, ',')) {
    const auto bad = [&](const std::string& why) {
      throw InputError({tensegrone::Fault{source, 0, 0, "faults", "'" + item + "': " + why}});
    };
    const auto at = item.find('@');
    if (at == std::string::npos) bad("needs @roll:K or @t:T");
    const std::vector<std::string> what = split(item.substr(0, at), ':');
    const std::vector<std::string> when = split(item.substr(at + 1), ':');
    if (what.empty() || when.empty()) bad("expected WHAT@WHEN");
    InjectedFault f;
    if (cableFault(what, f, bad)) {
      // cable_break:C, cable_stuck:C: the cable is read
    } else if (what[0] == "gust") {
      f.kind = FaultKind::kGust;
      if (what.size() != 4 || !number(what[1], f.force.x()) || !number(what[2], f.force.y()) ||
          !number(what[3], f.force.z()))
        bad("a gust is gust:FX:FY:FZ (newtons)");
    } else if (what[0] == "roll_fail") {
      if (what.size() != 1) bad("roll_fail takes no argument");
    } else {
      bad("unknown fault (cable_break, cable_stuck, gust, roll_fail)");
    }
    if (when[0] == "roll") {
      if (when.size() != 2 || !integer(when[1], 1, 1000000, f.at_roll)) bad("@roll:K needs K >= 1");
      if (f.kind == FaultKind::kGust) bad("a gust is timed: @t:T:D");
    } else if (when[0] == "t") {
      const std::size_t n = f.kind == FaultKind::kGust ? 3 : 2;
      if (when.size() != n || !number(when[1], f.at_t) || f.at_t < 0.0)
        bad(n == 3 ? "@t:T:D needs T >= 0 and D > 0" : "@t:T needs T >= 0");
      if (n == 3 && (!number(when[2], f.duration_s) || f.duration_s <= 0.0))
        bad("@t:T:D needs D > 0");
      if (f.kind == FaultKind::kRollFail) bad("roll_fail is @roll:K");
    } else {
      bad("the time is @roll:K or @t:T");
    }
    faults.push_back(f);
  }
  return faults;
}

std::vector<InjectedFault> parseBodyFaults(const std::string& spec, const std::string& source) {
  std::vector<InjectedFault> faults;
  if (spec.empty()) return faults;
  for (const std::string& item : split(spec, ',')) {
    const auto bad = [&](const std::string& why) {
      throw InputError({tensegrone::Fault{source, 0, 0, "faults", "'" + item + "': " + why}});
    };
    const auto at = item.find('@');
    if (at != std::string::npos)
      bad("a calibrated body has its faults from the start: drop '" + item.substr(at) + "'");
    InjectedFault f;
    if (!cableFault(split(item, ':'), f, bad))
      bad("a body's fault is cable_break:C or cable_stuck:C");
    faults.push_back(f);
  }
  return faults;
}

std::string toString(const InjectedFault& f) {
  std::ostringstream s;
  switch (f.kind) {
    case FaultKind::kCableBreak:
      s << "cable_break:" << f.cable;
      break;
    case FaultKind::kCableStuck:
      s << "cable_stuck:" << f.cable;
      break;
    case FaultKind::kGust:
      s << "gust:" << f.force.x() << ':' << f.force.y() << ':' << f.force.z();
      break;
    case FaultKind::kRollFail:
      s << "roll_fail";
      break;
  }
  if (f.at_roll > 0)
    s << "@roll:" << f.at_roll;
  else if (f.at_t >= 0.0)
    s << "@t:" << f.at_t << (f.kind == FaultKind::kGust ? ":" + std::to_string(f.duration_s) : "");
  return s.str();
}

}  // namespace tensegrone::execute
