#pragma once
// A strict YAML tree for the scenario reader, built from yaml-cpp's parser events so that anchors,
// aliases, tags and several documents are seen (yaml-cpp's Node API hides them), with 1-based marks
// and a path ("world.obstacles[3].size[1]") on every node.
#include <string>
#include <vector>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::io {

struct YNode {
  enum class Kind { kNull, kScalar, kSeq, kMap };
  Kind kind = Kind::kNull;
  int line = 0;         ///< 1-based
  int column = 0;       ///< 1-based
  bool quoted = false;  ///< a scalar written in quotes (or as a block literal): always a string
  std::string value;    ///< scalar text
  std::string path;
  std::vector<YNode> keys;   ///< map: keys[i] maps to items[i]
  std::vector<YNode> items;  ///< sequence items, or map values
};

inline constexpr int kMaxYamlDepth = 32;
/// A cap against hostile input; a 2 km site of 50,000 obstacles (docs/suites.md) takes about 1.1 M.
inline constexpr std::size_t kMaxYamlNodes = 4000000;

/// Parses `text`; appends syntax errors, anchors, aliases, tags, extra documents and excess depth
/// to `faults`, and records every node's mark in `marks`. Returns the first document's root (kNull
/// when the text holds no document).
YNode parseYamlTree(const std::string& text, const std::string& file, std::vector<Fault>& faults,
                    SourceMap& marks);

}  // namespace tensegrone::io
