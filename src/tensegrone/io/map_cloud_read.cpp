// Point cloud readers: PCD as PCL writes it, PLY, XYZ text (docs/maps.md). Written by hand: PCL's
// io pulls in VTK, Qt and Boost, and these formats are a text header over packed records.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "tensegrone/io/detail/map_header.hpp"
#include "tensegrone/io/detail/map_readers.hpp"

namespace tensegrone::io::detail {
namespace {

// A scalar in a packed record: its offset, its byte size and its kind ('F' float, 'I' signed, 'U').
struct Field {
  std::string name;
  std::size_t offset = 0, size = 0;
  char kind = 'F';
};

double readScalar(const char* p, const Field& f) {
  // Little-endian records (PCL writes the host's order; every host it runs on is little-endian).
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < f.size; ++i)
    u |= std::uint64_t{static_cast<unsigned char>(p[i])} << (8 * i);
  if (f.kind == 'F') {
    if (f.size == 4) {
      std::uint32_t w = static_cast<std::uint32_t>(u);
      float v;
      std::memcpy(&v, &w, 4);
      return v;
    }
    double v;
    std::memcpy(&v, &u, 8);
    return v;
  }
  if (f.kind == 'U') return static_cast<double>(u);
  int shift = static_cast<int>(64 - 8 * f.size);
  return static_cast<double>(static_cast<std::int64_t>(u << shift) >> shift);
}

void addPoint(MapData& out, double x, double y, double z) {
  if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) out.points.emplace_back(x, y, z);
}

// Index of x, y, z among `fields`, or the cursor fails naming the missing one.
void findXyz(const std::vector<Field>& fields, const LineCursor& cur, int xyz[3]) {
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    xyz[k] = -1;
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (fields[i].name == names[k]) xyz[k] = static_cast<int>(i);
    if (xyz[k] < 0) cur.fail(std::string("the header has no field ") + names[k]);
  }
}

// ASCII records after the header: exactly `count` non-empty lines of `ntok` numbers.
void readAsciiRecords(LineCursor& cur, std::size_t count, std::size_t ntok, const int xyz[3],
                      MapData& out, bool extra_lines_ok) {
  std::string_view line;
  std::size_t n = 0;
  while (cur.next(line)) {
    auto tok = splitTokens(line);
    if (tok.empty()) continue;
    if (n == count) {
      if (extra_lines_ok) return;
      cur.fail("more records than the header's " + std::to_string(count));
    }
    if (tok.size() != ntok)
      cur.fail("a record of " + std::to_string(tok.size()) + " values where the header gives " +
               std::to_string(ntok));
    double v[3];
    for (int k = 0; k < 3; ++k)
      if (!parseDouble(tok[static_cast<std::size_t>(xyz[k])], v[k]))
        cur.fail("'" + std::string(tok[static_cast<std::size_t>(xyz[k])]) + "' is not a number");
    addPoint(out, v[0], v[1], v[2]);
    ++n;
  }
  if (n < count)
    cur.fail("the header says " + std::to_string(count) + " points, the data holds " +
             std::to_string(n));
}

void readBinaryRecords(const std::string& bytes, std::size_t start, std::size_t count,
                       std::size_t stride, const std::vector<Field>& fields, const int xyz[3],
                       MapData& out) {
  for (std::size_t i = 0; i < count; ++i) {
    const char* rec = bytes.data() + start + i * stride;
    addPoint(out,
             readScalar(rec + fields[static_cast<std::size_t>(xyz[0])].offset,
                        fields[static_cast<std::size_t>(xyz[0])]),
             readScalar(rec + fields[static_cast<std::size_t>(xyz[1])].offset,
                        fields[static_cast<std::size_t>(xyz[1])]),
             readScalar(rec + fields[static_cast<std::size_t>(xyz[2])].offset,
                        fields[static_cast<std::size_t>(xyz[2])]));
  }
}

std::string sizeText(std::size_t n, std::size_t stride) {
  return std::to_string(n) + " records of " + std::to_string(stride) + " bytes";
}

}  // namespace

void parsePcd(const std::string& bytes, const std::string& name, MapData& out) {
  LineCursor cur(bytes, name);
  std::vector<std::string_view> names, sizes, types, counts;
  std::size_t width = 0, height = 1, points = 0;
  bool has_width = false, has_points = false;
  std::string data;
  std::string_view line;
  while (data.empty()) {
    if (!cur.next(line)) cur.fail("the header ends before its DATA line");
    auto tok = splitTokens(line);
    if (tok.empty() || tok[0][0] == '#') continue;
    std::string key(tok[0]);
    std::vector<std::string_view> args(tok.begin() + 1, tok.end());
    auto count = [&](std::size_t& v) {
      if (args.size() != 1 || !parseCount(args[0], v)) cur.fail(key + " needs one whole number");
    };
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS" || key == "COLUMNS")
      names = args;
    else if (key == "SIZE")
      sizes = args;
    else if (key == "TYPE")
      types = args;
    else if (key == "COUNT")
      counts = args;
    else if (key == "WIDTH")
      count(width), has_width = true;
    else if (key == "HEIGHT")
      count(height);
    else if (key == "POINTS")
      count(points), has_points = true;
    else if (key == "DATA") {
      if (args.size() != 1) cur.fail("DATA needs one of ascii, binary");
      data = std::string(args[0]);
    } else
      cur.fail("unknown header line '" + key + "'");
  }
  if (names.empty()) cur.fail("the header has no FIELDS");
  if (sizes.size() != names.size() || types.size() != names.size())
    cur.fail("FIELDS, SIZE and TYPE give different numbers of fields");
  if (!counts.empty() && counts.size() != names.size())
    cur.fail("FIELDS and COUNT give different numbers of fields");
  if (!has_points && !has_width) cur.fail("the header gives neither POINTS nor WIDTH");
  if (!has_points) points = width * height;
  if (has_width && width * height != points)
    cur.fail("WIDTH x HEIGHT = " + std::to_string(width * height) +
             " but POINTS = " + std::to_string(points));
  std::vector<Field> fields;
  std::size_t stride = 0, ntok = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::size_t size = 0, n = 1;
    if (!parseCount(sizes[i], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      cur.fail("SIZE of field " + std::string(names[i]) + " must be 1, 2, 4 or 8");
    char kind = types[i].size() == 1 ? types[i][0] : '?';
    if (kind != 'F' && kind != 'I' && kind != 'U')
      cur.fail("TYPE of " + std::string(names[i]) + " must be F, I or U");
    if (kind == 'F' && size != 4 && size != 8) cur.fail("a TYPE F field has SIZE 4 or 8");
    if (!counts.empty() && (!parseCount(counts[i], n) || n == 0 || n > 4096))
      cur.fail("COUNT of " + std::string(names[i]) + " must be 1 to 4096");
    bool coord = names[i] == "x" || names[i] == "y" || names[i] == "z";
    if (coord && n != 1)
      cur.fail("field " + std::string(names[i]) + " has COUNT " + std::to_string(n) + ", not 1");
    fields.push_back({std::string(names[i]), stride, size, kind});
    for (std::size_t k = 1; k < n; ++k) fields.push_back({"", stride + k * size, size, kind});
    stride += size * n;
    ntok += n;
  }
  int xyz[3];
  findXyz(fields, cur, xyz);
  if (data == "ascii") {
    // One token per value: the fields above list every element of a COUNT > 1 field.
    readAsciiRecords(cur, points, ntok, xyz, out, false);
  } else if (data == "binary") {
    std::size_t have = bytes.size() - cur.offset();
    if (points > have / stride || have != points * stride)
      cur.fail("the header says " + sizeText(points, stride) + ", the data has " +
               std::to_string(have) + " bytes");
    readBinaryRecords(bytes, cur.offset(), points, stride, fields, xyz, out);
  } else if (data == "binary_compressed") {
    cur.fail("DATA binary_compressed is not read: save the cloud with DATA binary or ascii");
  } else {
    cur.fail("DATA " + data + ": expected ascii or binary");
  }
}

void parsePly(const std::string& bytes, const std::string& name, MapData& out) {
  LineCursor cur(bytes, name);
  std::string_view line;
  if (!cur.next(line) || line != "ply") cur.fail("a PLY file starts with the line 'ply'");
  struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<Field> props;
    bool has_list = false;
    std::size_t stride = 0;
  };
  std::vector<Element> elements;
  std::string format;
  for (;;) {
    if (!cur.next(line)) cur.fail("the header ends before end_header");
    auto tok = splitTokens(line);
    if (tok.empty() || tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "end_header") break;
    if (tok[0] == "format") {
      if (tok.size() != 3 || tok[2] != "1.0")
        cur.fail("expected 'format ascii|binary_little_endian 1.0'");
      format = std::string(tok[1]);
      if (format != "ascii" && format != "binary_little_endian")
        cur.fail("format " + format + " is not read: write ascii or binary_little_endian");
    } else if (tok[0] == "element") {
      std::size_t n = 0;
      if (tok.size() != 3 || !parseCount(tok[2], n)) cur.fail("expected 'element NAME COUNT'");
      elements.push_back({std::string(tok[1]), n, {}, false, 0});
    } else if (tok[0] == "property") {
      if (elements.empty()) cur.fail("a property before any element");
      Element& e = elements.back();
      if (tok.size() >= 2 && tok[1] == "list") {
        if (tok.size() != 5) cur.fail("expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        e.has_list = true;
        continue;
      }
      if (tok.size() != 3) cur.fail("expected 'property TYPE NAME'");
      static const struct {
        const char* n;
        std::size_t s;
        char k;
      } kTypes[] = {
          {"char", 1, 'I'},  {"uchar", 1, 'U'},  {"short", 2, 'I'},   {"ushort", 2, 'U'},
          {"int", 4, 'I'},   {"uint", 4, 'U'},   {"float", 4, 'F'},   {"double", 8, 'F'},
          {"int8", 1, 'I'},  {"uint8", 1, 'U'},  {"int16", 2, 'I'},   {"uint16", 2, 'U'},
          {"int32", 4, 'I'}, {"uint32", 4, 'U'}, {"float32", 4, 'F'}, {"float64", 8, 'F'}};
      const auto* t = std::find_if(std::begin(kTypes), std::end(kTypes),
                                   [&](const auto& k) { return tok[1] == k.n; });
      if (t == std::end(kTypes)) cur.fail("unknown property type '" + std::string(tok[1]) + "'");
      e.props.push_back({std::string(tok[2]), e.stride, t->s, t->k});
      e.stride += t->s;
    } else {
      cur.fail("unknown header line '" + std::string(tok[0]) + "'");
    }
  }
  if (format.empty()) cur.fail("the header has no format line");
  std::size_t v = 0;
  while (v < elements.size() && elements[v].name != "vertex") ++v;
  if (v == elements.size()) cur.fail("the header has no element vertex");
  const Element& vert = elements[v];
  if (vert.has_list) cur.fail("element vertex has a list property: not read");
  int xyz[3];
  findXyz(vert.props, cur, xyz);
  if (format == "ascii") {
    std::size_t skip = 0;
    for (std::size_t i = 0; i < v; ++i) skip += elements[i].count;
    for (std::size_t i = 0; i < skip;) {
      if (!cur.next(line)) cur.fail("the data ends before element vertex");
      if (!splitTokens(line).empty()) ++i;
    }
    readAsciiRecords(cur, vert.count, vert.props.size(), xyz, out, v + 1 < elements.size());
    return;
  }
  std::size_t start = cur.offset(), have = bytes.size() - start;
  for (std::size_t i = 0; i < v; ++i) {
    if (elements[i].has_list)
      cur.fail("element " + elements[i].name + " before vertex has a list property: not read");
    if (elements[i].count > have / std::max<std::size_t>(elements[i].stride, 1))
      cur.fail("element " + elements[i].name + " is longer than the data");
    start += elements[i].count * elements[i].stride;
    have -= elements[i].count * elements[i].stride;
  }
  bool last = v + 1 == elements.size();
  if (vert.count > have / std::max<std::size_t>(vert.stride, 1) ||
      (last && have != vert.count * vert.stride))
    cur.fail("the header says " + sizeText(vert.count, vert.stride) +
             " of vertices, the data has " + std::to_string(have) + " bytes");
  readBinaryRecords(bytes, start, vert.count, vert.stride, vert.props, xyz, out);
}

void parseXyz(const std::string& bytes, const std::string& name, MapData& out) {
  LineCursor cur(bytes, name);
  std::string_view line;
  while (cur.next(line)) {
    auto tok = splitTokens(line, true);
    if (tok.empty() || tok[0][0] == '#' || tok[0][0] == '/') continue;
    if (tok.size() < 3) cur.fail("a point needs x y z");
    double v[3];
    for (int k = 0; k < 3; ++k)
      if (!parseDouble(tok[static_cast<std::size_t>(k)], v[k]))
        cur.fail("'" + std::string(tok[static_cast<std::size_t>(k)]) + "' is not a number");
    addPoint(out, v[0], v[1], v[2]);
  }
}

}  // namespace tensegrone::io::detail
