// Cloud loading through PCL's PCD / PLY readers, read field by field so that float or double coordinates and
// organised clouds with NaN holes all load the same way.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/text_file.h"
#include "sw/recognize/cloud.h"
#include "sw/recognize/pcl_stages.h"

namespace covis {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const pcl::PCLPointField* FindField(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields)
    if (f.name == name) return &f;
  return nullptr;
}

std::optional<double> ReadScalar(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::FLOAT32: { float v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT64: { double v; std::memcpy(&v, p, 8); return v; }
    case pcl::PCLPointField::INT8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::UINT8: return static_cast<double>(*p);
    case pcl::PCLPointField::INT16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::UINT16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::INT32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::UINT32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    default: return std::nullopt;
  }
}

std::size_t DatatypeSize(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: case pcl::PCLPointField::UINT8: return 1;
    case pcl::PCLPointField::INT16: case pcl::PCLPointField::UINT16: return 2;
    case pcl::PCLPointField::INT32: case pcl::PCLPointField::UINT32: case pcl::PCLPointField::FLOAT32: return 4;
    case pcl::PCLPointField::FLOAT64: return 8;
    default: return 0;
  }
}


const std::set<std::string> kPcdKeywords = {"VERSION", "FIELDS", "COLUMNS",   "SIZE",   "TYPE", "COUNT",
                                            "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

// PCL 1.13's PCDReader dereferences header fields it never found (it crashes on a file that is not a PCD), so the
// header is validated here first: every field list of one length, WIDTH x HEIGHT = POINTS, a known DATA kind, and for
// binary data enough bytes behind the header.
void CheckPcdHeader(const std::filesystem::path& path) {
  const std::string name = path.string();
  // A header line is short; the limit keeps a file without newlines from being read whole.
  TextFileReader in(path, "point cloud", {std::size_t{1} << 30, std::size_t{4} << 10});
  std::map<std::string, std::vector<std::string>> keys;
  std::string line, data_kind;
  std::size_t header_bytes = 0;
  for (int lines = 0; lines < 64 && in.ReadLine(line); ++lines) {
    header_bytes = in.bytes_read();
    if (!line.empty() && line[0] == '#') continue;
    // PCL splits header lines at spaces and tabs only; other bytes ("\v", a second "\r", 0xA7) made it count
    // fields differently from this check and dereference a field it never found.
    if (std::any_of(line.begin(), line.end(), [](char c) {
          const auto u = static_cast<unsigned char>(c);
          return (u < 0x20 && c != '\t') || u > 0x7e;
        }))
      throw InputError("point cloud '" + name + "' is not a valid PCD file: header line " +
                       std::to_string(in.line_number()) + " holds a byte that is not printable ASCII");
    // PCL reads a blank header line as a keyword it then never finds (the same null dereference).
    if (line.find_first_not_of(" \t") == std::string::npos)
      throw InputError("point cloud '" + name + "' is not a valid PCD file: header line " +
                       std::to_string(in.line_number()) + " is blank");
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    std::vector<std::string> values;
    while (words >> word) values.push_back(word);
    // PCL reads a line it does not know as header too and then fails inside (a null dereference for data lines
    // ahead of the header), so only the PCD keywords may come before DATA.
    if (kPcdKeywords.count(key) == 0) {
      throw InputError("point cloud '" + name + "' is not a valid PCD file: line " + std::to_string(in.line_number()) +
                       " is neither a comment nor a header keyword");
    }
    if (key == "DATA") {
      data_kind = values.empty() ? "" : values[0];
      break;
    }
    keys[key] = values;
  }
  auto fail = [&](const std::string& why) { throw InputError("point cloud '" + name + "' is not a valid PCD file: " + why); };
  if (data_kind.empty()) fail("no DATA line in the header");
  if (data_kind != "ascii" && data_kind != "binary" && data_kind != "binary_compressed") fail("unknown DATA '" + data_kind + "'");
  for (const char* k : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "POINTS"})
    if (keys[k].empty()) fail(std::string("no ") + k + " line");
  const std::size_t nfields = keys["FIELDS"].size();
  if (keys["SIZE"].size() != nfields || keys["TYPE"].size() != nfields ||
      (!keys["COUNT"].empty() && keys["COUNT"].size() != nfields))
    fail("FIELDS, SIZE, TYPE and COUNT list different numbers of entries");
  auto number = [&](const std::string& key, std::size_t i) -> unsigned long long {
    const std::string& w = keys[key][i];
    if (w.empty() || w.find_first_not_of("0123456789") != std::string::npos) fail(key + " '" + w + "' is not a count");
    if (w.size() > 12) fail(key + " '" + w + "' is implausibly large");
    return std::stoull(w);
  };
  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path, ec);
  std::size_t point_bytes = 0;
  for (std::size_t i = 0; i < nfields; ++i) {
    const auto size = number("SIZE", i);
    const auto count = keys["COUNT"].empty() ? 1ull : number("COUNT", i);
    if (count == 0) fail("COUNT 0 for field " + keys["FIELDS"][i]);
    // PCL sizes its field table from COUNT while reading the header; every value takes at least a byte of the file.
    if (count > file_bytes) {
      fail("COUNT " + std::to_string(count) + " for field " + keys["FIELDS"][i] + " is more values than the file has bytes");
    }
    const std::string& type = keys["TYPE"][i];
    if (type != "F" && type != "U" && type != "I") fail("TYPE '" + type + "' is not F, U or I");
    if (size != 1 && size != 2 && size != 4 && size != 8) fail("SIZE " + std::to_string(size) + " is not 1, 2, 4 or 8");
    point_bytes += size * count;
  }
  const auto width = number("WIDTH", 0), height = number("HEIGHT", 0), points = number("POINTS", 0);
  if (width * height != points) fail("WIDTH x HEIGHT != POINTS");
  if (data_kind == "binary" && file_bytes < header_bytes + points * point_bytes)
    fail("truncated: " + std::to_string(file_bytes - std::min<std::uintmax_t>(file_bytes, header_bytes)) + " data bytes for " +
         std::to_string(points) + " points of " + std::to_string(point_bytes) + " bytes");
  {
    // PCL 1.13 takes data (ascii or binary) that begins with a header keyword (FIELDS, COLUMNS, COUNT...) for one
    // more header line and then asks for terabytes.
    std::ifstream data(path, std::ios::binary);
    data.seekg(static_cast<std::streamoff>(header_bytes));
    char start[9] = {};
    data.read(start, sizeof(start));
    const std::string begins(start, static_cast<std::size_t>(data.gcount()));
    for (const std::string& keyword : kPcdKeywords)
      if (begins.rfind(keyword, 0) == 0) fail("the data begins with the header keyword " + keyword);
  }
  if (data_kind == "binary_compressed") {
    std::uint32_t sizes[2] = {0, 0};
    if (points > 0 && !in.ReadBytes(reinterpret_cast<char*>(sizes), sizeof(sizes))) fail("truncated compressed data");
    if (points > 0 && (sizes[0] > file_bytes - header_bytes - 8 || sizes[1] != points * point_bytes))
      fail("compressed block sizes do not match the file (truncated or corrupt)");
  }
}

// PCL 1.13's PLYReader packs red, green and blue into one field that it creates on "red" and fills on "blue"; a
// vertex with blue but no red before it, or colours without the coordinates, makes it write outside the cloud and
// stop on an assertion. The header is therefore checked first: only PLY header keywords, properties spelled
// "property <type> <name>" or "property list <count type> <type> <name>", a vertex with x, y and z, and colours
// none or uchar red, green and blue (optionally "diffuse_"), each once and in that order.
void CheckPlyHeader(const std::filesystem::path& path) {
  auto fail = [&](const std::string& why) {
    throw InputError("point cloud '" + path.string() + "' is not a valid PLY file: " + why);
  };
  static const std::set<std::string> kKeywords = {"ply", "format", "comment", "obj_info", "element", "property"};
  TextFileReader in(path, "point cloud", {std::size_t{1} << 30, std::size_t{4} << 10});
  std::string line, element;
  std::vector<std::string> colours;
  std::set<std::string> vertex_properties;
  bool ended = false;
  for (int lines = 0; lines < 1024 && in.ReadLine(line); ++lines) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    if (w[0] == "end_header") {
      ended = true;
      break;
    }
    if (kKeywords.count(w[0]) == 0) fail("line " + std::to_string(in.line_number()) + " is no PLY header line");
    if (w[0] == "element") {
      element = w.size() > 1 ? w[1] : "";
      // Every element takes at least one byte of the file; PCL sizes the cloud from the count before reading.
      std::error_code ec;
      const std::string count = w.size() == 3 ? w[2] : "";
      if (count.empty() || count.size() > 12 || count.find_first_not_of("0123456789") != std::string::npos ||
          std::stoull(count) > std::filesystem::file_size(path, ec))
        fail("line " + std::to_string(in.line_number()) + ": element count '" + count + "' is not a count the file holds");
    } else if (w[0] == "property") {
      const bool list = w.size() > 1 && w[1] == "list";
      if (w.size() != (list ? 5u : 3u)) fail("line " + std::to_string(in.line_number()) + " is no property line");
      if (element != "vertex") continue;
      std::string name = w.back();
      vertex_properties.insert(name);
      if (name.rfind("diffuse_", 0) == 0) name = name.substr(8);
      if (name == "red" || name == "green" || name == "blue") {
        if (list || (w[1] != "uchar" && w[1] != "uint8")) fail("the vertex colour '" + w.back() + "' is not uchar");
        colours.push_back(name);
      }
    }
  }
  if (!ended) fail("no end_header line");
  for (const char* axis : {"x", "y", "z"})
    if (vertex_properties.count(axis) == 0) fail(std::string("the vertex has no '") + axis + "' property");
  if (!colours.empty() && colours != std::vector<std::string>{"red", "green", "blue"})
    fail("the vertex colour properties must be red, green and blue, each once, in that order");
}

Cloud FromBlob(const pcl::PCLPointCloud2& blob, const std::string& name) {
  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  if (n == 0) throw InputError("point cloud '" + name + "' has no points");
  const pcl::PCLPointField* axes[3] = {FindField(blob, "x"), FindField(blob, "y"), FindField(blob, "z")};
  for (int a = 0; a < 3; ++a) {
    if (axes[a] == nullptr) throw InputError("point cloud '" + name + "' has no '" + "xyz"[a] + "' field");
    if (DatatypeSize(axes[a]->datatype) == 0 || axes[a]->offset + DatatypeSize(axes[a]->datatype) > blob.point_step)
      throw InputError("point cloud '" + name + "' has a malformed '" + "xyz"[a] + "' field");
  }
  if (blob.row_step < static_cast<std::size_t>(blob.width) * blob.point_step ||
      blob.data.size() < static_cast<std::size_t>(blob.row_step) * blob.height)
    throw InputError("point cloud '" + name + "' is truncated: " + std::to_string(blob.data.size()) + " bytes for " +
                     std::to_string(n) + " points of " + std::to_string(blob.point_step) + " bytes");
  // Packed colour: PCD "rgb" (float bits) / "rgba" (uint32), and PCL's PLY reader packs red/green/blue the same way.
  const pcl::PCLPointField* rgb = FindField(blob, "rgba");
  if (rgb == nullptr) rgb = FindField(blob, "rgb");
  if (rgb != nullptr && (DatatypeSize(rgb->datatype) != 4 || rgb->offset + 4 > blob.point_step)) rgb = nullptr;

  Cloud cloud;
  cloud.source_width = static_cast<int>(blob.width);
  cloud.source_height = static_cast<int>(blob.height);
  cloud.source_points = n;
  cloud.points.reserve(n);
  if (rgb != nullptr) cloud.colors.reserve(n);
  for (std::uint32_t r = 0; r < blob.height; ++r) {
    for (std::uint32_t c = 0; c < blob.width; ++c) {
      const std::uint8_t* p = blob.data.data() + static_cast<std::size_t>(r) * blob.row_step +
                              static_cast<std::size_t>(c) * blob.point_step;
      Eigen::Vector3f xyz;
      for (int a = 0; a < 3; ++a) xyz[a] = static_cast<float>(*ReadScalar(p + axes[a]->offset, axes[a]->datatype));
      if (!xyz.allFinite()) continue;
      cloud.points.push_back(xyz);
      if (blob.height > 1) cloud.pixels.push_back(static_cast<std::int32_t>(r * blob.width + c));
      if (rgb != nullptr) {
        std::uint32_t packed;
        std::memcpy(&packed, p + rgb->offset, 4);
        cloud.colors.push_back({static_cast<std::uint8_t>(packed >> 16), static_cast<std::uint8_t>(packed >> 8),
                                static_cast<std::uint8_t>(packed)});
      }
    }
  }
  if (cloud.points.empty())
    throw InputError("point cloud '" + name + "' has no finite point (all " + std::to_string(n) + " are NaN/Inf)");
  return cloud;
}

}  // namespace

Cloud LoadCloud(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError("point cloud '" + name + "' does not exist or is not a file");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError("point cloud '" + name + "' is an empty file");
  const std::string ext = Lower(path.extension().string());
  pcl::PCLPointCloud2 blob;
  int status = -1;
  {
    recognize_detail::QuietPcl quiet;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    try {
      if (ext == ".pcd") {
        CheckPcdHeader(path);
        pcl::PCDReader reader;
        int version = 0;
        status = reader.read(name, blob, origin, orientation, version);
      } else if (ext == ".ply") {
        CheckPlyHeader(path);
        pcl::PLYReader reader;
        int version = 0;
        status = reader.read(name, blob, origin, orientation, version);
      } else {
        throw InputError("point cloud '" + name + "': unknown extension '" + ext + "' (expected .pcd or .ply)");
      }
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError("point cloud '" + name + "' could not be parsed: " + e.what());
    }
  }
  if (status < 0) throw InputError("point cloud '" + name + "' could not be parsed (corrupt or not a " + ext.substr(1) + " file)");
  return FromBlob(blob, name);
}

Cloud MakeCloud(const std::vector<Eigen::Vector3f>& points, const std::string& what) {
  Cloud cloud;
  cloud.source_width = static_cast<int>(points.size());
  cloud.source_height = 1;
  cloud.source_points = points.size();
  for (const auto& p : points)
    if (p.allFinite()) cloud.points.push_back(p);
  if (points.empty()) throw InputError("point cloud '" + what + "' has no points");
  if (cloud.points.empty()) throw InputError("point cloud '" + what + "' has no finite point (all " + std::to_string(points.size()) + " are NaN/Inf)");
  return cloud;
}

void SaveColoredPly(const std::filesystem::path& path, const std::vector<Eigen::Vector3f>& points,
                    const std::vector<std::array<std::uint8_t, 3>>& colors) {
  if (!colors.empty() && colors.size() != points.size())
    throw InputError("SaveColoredPly: " + std::to_string(colors.size()) + " colours for " + std::to_string(points.size()) + " points");
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "ply\nformat binary_little_endian 1.0\ncomment covis recognize\nelement vertex " << points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
           "property uchar blue\nend_header\n";
    std::vector<char> record(15);
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::memcpy(record.data(), points[i].data(), 12);
      const std::array<std::uint8_t, 3> c = colors.empty() ? std::array<std::uint8_t, 3>{160, 160, 160} : colors[i];
      std::memcpy(record.data() + 12, c.data(), 3);
      out.write(record.data(), static_cast<std::streamsize>(record.size()));
    }
  });
}

}  // namespace covis
