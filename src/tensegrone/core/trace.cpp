#include "tensegrone/core/trace.hpp"

namespace tensegrone {

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::kReached:
      return "reached";
    case Verdict::kOffTolerance:
      return "off_tolerance";
    case Verdict::kWrongFace:
      return "wrong_face";
    case Verdict::kUnexpectedContact:
      return "unexpected_contact";
    case Verdict::kUnstable:
      return "unstable";
    case Verdict::kTimeout:
      return "timeout";
  }
  return "unknown";
}

}  // namespace tensegrone
