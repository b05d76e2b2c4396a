#pragma once
// The simulation trace file, tensegrone-trace/1 (docs/trace.md): per run its seed and drawn
// parameters, what a robot would have measured at every planned roll step and flight, the
// verdicts, and the campaign's summary.
#include <string>

#include "tensegrone/core/trace.hpp"

namespace tensegrone::io {

inline constexpr const char* kTraceFormat = "tensegrone-trace/1";

/// The trace as JSON text (1-space indent, keys in docs/trace.md's order, a trailing newline).
/// `timing` is the last key, written only when `with_timing`: everything before it is the same
/// bytes for the same inputs, seed and build.
std::string writeTraceJson(const Trace& trace, bool with_timing = true);

/// Reads a trace strictly. @throws InputError naming FILE:LINE:COL and the field of every fault.
Trace parseTraceJson(const std::string& text, const std::string& file_label);
Trace readTraceFile(const std::string& path);

}  // namespace tensegrone::io
