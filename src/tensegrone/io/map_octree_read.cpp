// OctoMap .bt and .ot files. OctoMap's readers trust the header and recurse over the data without a
// bound, so the header and the tree's layout are checked here first (docs/maps.md).
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

#include "tensegrone/io/detail/map_header.hpp"
#include "tensegrone/io/detail/map_readers.hpp"
#ifdef TENSEGRONE_HAVE_OCTOMAP
#include <octomap/OcTree.h>
#endif

namespace tensegrone::io::detail {
namespace {

constexpr int kTreeDepth =
    16;  // OctoMap's fixed depth: leaves at depth 16 have the resolution's size

// Walks the tree's bytes as OctoMap's reader will, counting nodes; "" or what is wrong.
// .bt: per inner node two bytes, two bits per child (10 free leaf, 01 occupied leaf, 11 inner).
// .ot: per node a float log-odds and a byte of child bits. An explicit stack: no recursion on
// input.
std::string walkTree(const std::string& bytes, std::size_t pos, bool binary, std::size_t& nodes) {
  std::vector<int> stack{0};  // depths of the nodes still to read, in reading order
  nodes = 1;
  while (!stack.empty()) {
    int depth = stack.back();
    stack.pop_back();
    std::size_t need = binary ? 2 : 5;
    if (bytes.size() - pos < need)
      return "the data ends inside the tree (after " + std::to_string(nodes) + " nodes)";
    std::vector<int> inner;
    if (binary) {
      for (int half = 0; half < 2; ++half) {
        unsigned char c = static_cast<unsigned char>(bytes[pos + static_cast<std::size_t>(half)]);
        for (int i = 0; i < 4; ++i) {
          int code = (c >> (2 * i)) & 3;
          if (code != 0) ++nodes;
          if (code == 3) inner.push_back(depth + 1);
        }
      }
      if (!inner.empty() && depth + 1 >= kTreeDepth)
        return "the tree is deeper than OctoMap's 16 levels";
    } else {
      float v;
      std::memcpy(&v, bytes.data() + pos, 4);
      if (!std::isfinite(v)) return "a node's log-odds is not finite";
      unsigned char c = static_cast<unsigned char>(bytes[pos + 4]);
      if (c != 0 && depth >= kTreeDepth) return "the tree is deeper than OctoMap's 16 levels";
      for (int i = 0; i < 8; ++i)
        if ((c >> i) & 1) inner.push_back(depth + 1), ++nodes;
    }
    pos += need;
    // Children are read first to last: push them last to first.
    for (auto it = inner.rbegin(); it != inner.rend(); ++it) stack.push_back(*it);
  }
  if (pos != bytes.size())
    return std::to_string(bytes.size() - pos) + " bytes follow the tree's data";
  return "";
}

}  // namespace

OctomapHeader checkOctomap(const std::string& bytes, bool binary, const std::string& name) {
  LineCursor cur(bytes, name);
  std::string_view line;
  const char* magic = binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
  if (!cur.next(line) || line.substr(0, std::string_view(magic).size()) != magic)
    cur.fail(std::string("an OctoMap ") + (binary ? ".bt" : ".ot") + " file starts with '" + magic +
             "'");
  OctomapHeader h;
  bool has_id = false, has_size = false, has_res = false;
  for (;;) {
    if (!cur.next(line)) cur.fail("the header ends before its 'data' line");
    auto tok = splitTokens(line);
    if (tok.empty() || tok[0][0] == '#') continue;
    if (tok[0] == "data" && tok.size() == 1) break;
    if (tok.size() != 2) cur.fail("expected 'id', 'size', 'res' or 'data' lines");
    if (tok[0] == "id") {
      if (tok[1] != "OcTree") cur.fail("id " + std::string(tok[1]) + ": only OcTree maps are read");
      has_id = true;
    } else if (tok[0] == "size") {
      if (!parseCount(tok[1], h.size)) cur.fail("size needs a whole number");
      has_size = true;
    } else if (tok[0] == "res") {
      if (!parseDouble(tok[1], h.resolution) || !(h.resolution >= 1e-4 && h.resolution <= 100.0))
        cur.fail("res must be a number in [0.0001, 100] m");
      has_res = true;
    } else {
      cur.fail("unknown header line '" + std::string(tok[0]) + "'");
    }
  }
  if (!has_id || !has_size || !has_res)
    cur.fail("the header needs id, size and res lines before 'data'");
  if (h.size == 0) cur.fail("the map holds no nodes (size 0)");
  h.data = cur.offset();
  std::size_t nodes = 0;
  std::string wrong = walkTree(bytes, h.data, binary, nodes);
  if (!wrong.empty()) cur.fail(wrong);
  if (nodes != h.size)
    cur.fail("the header says size " + std::to_string(h.size) + ", the data holds " +
             std::to_string(nodes) + " nodes");
  return h;
}

void parseOctomap(const std::string& bytes, bool binary, const std::string& name, MapData& out) {
  OctomapHeader h = checkOctomap(bytes, binary, name);
#ifdef TENSEGRONE_HAVE_OCTOMAP
  std::istringstream in(bytes);
  std::unique_ptr<octomap::OcTree> tree;
  if (binary) {
    tree = std::make_unique<octomap::OcTree>(h.resolution);
    if (!tree->readBinary(in)) LineCursor::failAt(name, 0, "OctoMap could not read the tree");
  } else {
    octomap::AbstractOcTree* t = octomap::AbstractOcTree::read(in);
    tree.reset(dynamic_cast<octomap::OcTree*>(t));
    if (!tree) {
      delete t;
      LineCursor::failAt(name, 0, "OctoMap could not read the tree");
    }
  }
  out.resolution = tree->getResolution();
  out.cells.reserve(tree->getNumLeafNodes());  // millions of leaves for a city block at 0.2 m
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
    out.cells.push_back({Vec3(it.getX(), it.getY(), it.getZ()), it.getSize(), it->getOccupancy()});
#else
  (void)h;
  (void)out;
  LineCursor::failAt(
      name, 0,
      "this tensegrone was built without OctoMap (liboctomap-dev): .bt and .ot are not read");
#endif
}

}  // namespace tensegrone::io::detail
