// Binary little-endian PLY: the header read to find the vertex record's layout, then the
// vertices streamed as records and the rest of the file copied.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <vector>

#include "cloud_detail.hpp"

namespace rigidbatch::trajectory::detail {

namespace {

// Bytes of a PLY scalar type (both the old and the sized names), 0 for an unknown one.
std::size_t type_bytes(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// float32 is float, float64 double; other names as they are.
std::string scalar_kind(const std::string& t) {
  if (t == "float32") return "float";
  if (t == "float64") return "double";
  return t;
}

struct property {
  std::string name, type;
  std::size_t offset = 0;
};

struct element {
  std::string name;
  std::size_t count = 0, bytes = 0;
  std::vector<property> props;
  bool has_list = false;
  std::size_t line = 0;
};

struct header {
  std::string text;  // as read, end_header line included
  std::vector<element> elements;
};

header read_header(std::FILE* f, const std::string& path) {
  header h;
  auto bad = [&](std::size_t line, const std::string& what) -> io_error {
    return io_error(path + ": PLY header line " + std::to_string(line) + ": " + what);
  };
  std::size_t line_no = 0;
  bool format_seen = false;
  constexpr std::size_t max_header = std::size_t(1) << 20;
  while (true) {
    std::string line;
    int c;
    while ((c = std::fgetc(f)) != EOF && c != '\n') {
      line += static_cast<char>(c);
      if (line_no == 0 && line.size() > 4) throw io_error(path + ": not a PLY file (its first line is not 'ply')");
      if (h.text.size() + line.size() > max_header) throw bad(line_no + 1, "no end_header in the first 1 MiB");
    }
    if (c == EOF) throw bad(line_no + 1, "the file ends before end_header");
    ++line_no;
    h.text += line;
    h.text += '\n';
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (line_no == 1) {
      if (line != "ply") throw io_error(path + ": not a PLY file (its first line is not 'ply')");
      continue;
    }
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      std::string kind, version;
      words >> kind >> version;
      if (kind != "binary_little_endian")
        throw bad(line_no, "format " + kind + " " + version +
                               " is not supported (only binary_little_endian; convert ASCII or big-endian files first)");
      format_seen = true;
    } else if (key == "element") {
      element e;
      long long n = -1;
      words >> e.name >> n;
      words >> std::ws;
      if (e.name.empty() || n < 0 || !words.eof()) throw bad(line_no, "expected 'element NAME COUNT'");
      e.count = static_cast<std::size_t>(n);
      e.line = line_no;
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) throw bad(line_no, "a property before any element");
      element& e = h.elements.back();
      property p;
      words >> p.type;
      if (p.type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        e.has_list = true;
        e.props.push_back(p);
        continue;
      }
      words >> p.name;
      const std::size_t b = type_bytes(p.type);
      if (b == 0 || p.name.empty()) throw bad(line_no, "expected 'property TYPE NAME' with a PLY type, found '" + line + "'");
      p.offset = e.bytes;
      e.bytes += b;
      e.props.push_back(p);
    } else if (key == "end_header") {
      if (!format_seen) throw bad(line_no, "no format line before end_header");
      return h;
    } else {
      throw bad(line_no, "unknown keyword '" + key + "'");
    }
  }
}

const property* find(const element& e, const char* name) {
  for (const auto& p : e.props)
    if (p.name == name) return &p;
  return nullptr;
}

// Copies n bytes from in to out (the elements that are not vertices).
void copy_bytes(std::FILE* in, const std::string& path, std::size_t n, atomic_file& out, cloud_stats& stats,
                const std::string& what) {
  std::vector<char> buf(std::size_t(1) << 20);
  while (n) {
    const std::size_t want = std::min(n, buf.size());
    if (std::fread(buf.data(), 1, want, in) != want) throw io_error(path + ": truncated in " + what);
    out.write(buf.data(), want);
    n -= want;
    stats.bytes_read += want;
    stats.bytes_written += want;
  }
}

}  // namespace

void transform_ply(const std::string& in, atomic_file& out, const cloud_pose& g, const cloud_options& opt,
                   cloud_stats& stats) {
  input_file f(in);
  const header h = read_header(f.get(), in);
  std::size_t v = 0;
  while (v < h.elements.size() && h.elements[v].name != "vertex") ++v;
  if (v == h.elements.size()) throw io_error(in + ": PLY header: no vertex element");
  const element& vert = h.elements[v];
  for (const auto& p : vert.props)
    if (p.type == "list")
      throw io_error(in + ": PLY header line " + std::to_string(vert.line) + ": vertex property '" + p.name +
                     "' is a list; only fixed-size vertex properties are supported");
  for (std::size_t k = 0; k < v; ++k)
    if (h.elements[k].has_list)
      throw io_error(in + ": PLY header line " + std::to_string(h.elements[k].line) + ": element '" +
                     h.elements[k].name + "' before the vertices has a list property; not supported");
  const property* xyz[3] = {find(vert, "x"), find(vert, "y"), find(vert, "z")};
  for (int k = 0; k < 3; ++k)
    if (!xyz[k])
      throw io_error(in + ": PLY header line " + std::to_string(vert.line) + ": the vertex element has no property '" +
                     "xyz"[k] + "'");
  const std::string kind = scalar_kind(xyz[0]->type);
  if ((kind != "float" && kind != "double") || scalar_kind(xyz[1]->type) != kind || scalar_kind(xyz[2]->type) != kind)
    throw io_error(in + ": PLY header: vertex x, y, z are " + xyz[0]->type + ", " + xyz[1]->type + ", " +
                   xyz[2]->type + "; supported are float or double, all three alike");
  const bool f32 = kind == "float";
  record_layout r;
  r.bytes = vert.bytes;
  r.f32 = f32;
  r.x = xyz[0]->offset;
  r.y = xyz[1]->offset;
  r.z = xyz[2]->offset;
  const property* n[3] = {find(vert, "nx"), find(vert, "ny"), find(vert, "nz")};
  if (n[0] || n[1] || n[2]) {
    // Normals are rotated with the points; ones that could not be would be wrong afterwards.
    if (!n[0] || !n[1] || !n[2] || scalar_kind(n[0]->type) != kind || scalar_kind(n[1]->type) != kind ||
        scalar_kind(n[2]->type) != kind)
      throw io_error(in + ": PLY header: vertex normals must be all of nx, ny, nz and of the type of x, y, z (" +
                     xyz[0]->type + ")");
    r.normals = true;
    r.nx = n[0]->offset;
    r.ny = n[1]->offset;
    r.nz = n[2]->offset;
  }
  stats.f32 = f32;
  out.write(h.text);
  stats.bytes_read += h.text.size();
  stats.bytes_written += h.text.size();
  for (std::size_t k = 0; k < v; ++k)
    copy_bytes(f.get(), in, h.elements[k].count * h.elements[k].bytes, out, stats,
               "element '" + h.elements[k].name + "'");
  stream_records(f.get(), in, vert.count, r, g, opt.chunk_points, out, stats);
  // What follows the vertices (faces with their lists, ...) is not looked into: copied whole.
  std::vector<char> buf(std::size_t(1) << 20);
  std::size_t got;
  while ((got = std::fread(buf.data(), 1, buf.size(), f.get())) != 0) {
    out.write(buf.data(), got);
    stats.bytes_read += got;
    stats.bytes_written += got;
  }
  if (std::ferror(f.get())) throw io_error(in + ": read error: " + std::strerror(errno));
}

}  // namespace rigidbatch::trajectory::detail
