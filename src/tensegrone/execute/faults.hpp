#pragma once
// Injected faults (docs/execute.md, Faults): what the simulated world does to the robot. The
// executive is never told; it notices them from what it measures.
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone::execute {

enum class FaultKind { kCableBreak, kCableStuck, kGust, kRollFail };

struct InjectedFault {
  FaultKind kind = FaultKind::kRollFail;
  int cable = -1;      ///< 0..23 for cable faults
  int at_roll = 0;     ///< > 0: when the K-th roll (1-based, counted over the run) is commanded
  double at_t = -1.0;  ///< >= 0: at this simulated time
  Vec3 force = Vec3::Zero();  ///< a gust's force, N, world frame
  double duration_s = 0.0;    ///< a gust's duration
};

/// Parses `cable_break:C@roll:K`, `cable_stuck:C@t:T`, `gust:FX:FY:FZ@t:T:D`, `roll_fail@roll:K`,
/// comma separated. @throws InputError naming `source` (the flag) and the faulty item.
std::vector<InjectedFault> parseFaults(const std::string& spec,
                                       const std::string& source = "--faults");

/// The faults of a body calibrated damaged (`tensegrone calibrate --faults`): `cable_break:C`,
/// `cable_stuck:C`, comma separated, in place from the start, so `@roll:K` and `@t:T` are refused,
/// and so are gusts and roll_fail (events, not a body). @throws InputError as parseFaults.
std::vector<InjectedFault> parseBodyFaults(const std::string& spec,
                                           const std::string& source = "--faults");

std::string toString(const InjectedFault& f);

}  // namespace tensegrone::execute
