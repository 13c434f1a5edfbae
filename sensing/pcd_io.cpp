#include "sensing/pcd_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

namespace tandem::sensing {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw SensingError(path.string() + ": " + why);
}

struct Header {
  std::vector<std::string> fields;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  std::size_t point_bytes = 0;  // one point's data: the fields' SIZE x COUNT
  std::size_t points = 0;
  std::string data;
  std::size_t data_offset = 0;
  std::vector<double> viewpoint;
  std::vector<std::string> sensor_names;  // a "# sensors: a b" comment
};

constexpr const char* kSensorsComment = "# sensors:";

// A header token as an error message may show it: at most 24 characters, bytes that
// are not printable as '?'.
std::string shown(const std::string& token) {
  std::string out = token.substr(0, 24);
  for (char& c : out) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  return token.size() > 24 ? out + "..." : out;
}

// The header as the PCD 0.7 format defines it, every line checked before PCL sees the
// file: PCL's reader goes on with a header it could not parse (a garbled VERSION line
// crashed it), so what reaches it is well formed.
Header read_header(const std::filesystem::path& path, const std::string& bytes) {
  static const std::set<std::string> kKeys{"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                           "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  Header h;
  std::size_t pos = 0, width = 0, height = 0;
  std::set<std::string> seen;
  int line_no = 0;
  while (pos < bytes.size()) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) fail(path, "the header ends without a DATA line");
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind(kSensorsComment, 0) == 0) {
      std::istringstream names(line.substr(std::string(kSensorsComment).size()));
      for (std::string n; names >> n;) h.sensor_names.push_back(n);
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string key;
    in >> key;
    const std::string at = "line " + std::to_string(line_no) + ": ";
    if (seen.empty() && key != "VERSION") {
      fail(path, "not a PCD file: " + at + "'" + shown(key) + "' where VERSION starts a header");
    }
    if (!kKeys.count(key)) fail(path, at + "'" + shown(key) + "' is not a PCD header line");
    if (!seen.insert(key).second) fail(path, at + key + " comes twice");
    auto count = [&](long long most) {
      long long v = -1;
      if (!(in >> v) || v < 0 || v > most) fail(path, at + "bad " + key + " value");
      return static_cast<std::size_t>(v);
    };
    auto numbers = [&](std::vector<int>& out) {
      for (long long v; in >> v;) {
        if (v <= 0 || v > 1'000'000) fail(path, at + "bad " + key + " value");
        out.push_back(static_cast<int>(v));
      }
    };
    if (key == "VERSION") {
      std::string v;
      in >> v;
      if (v != "0.7" && v != ".7") fail(path, at + "PCD version '" + shown(v) + "': 0.7 is read");
    } else if (key == "FIELDS") {
      for (std::string f; in >> f;) h.fields.push_back(f);
    } else if (key == "SIZE") {
      numbers(h.sizes);
    } else if (key == "TYPE") {
      for (std::string t; in >> t;) {
        if (t != "F" && t != "I" && t != "U") fail(path, at + "TYPE '" + shown(t) + "'");
        h.types.push_back(t[0]);
      }
    } else if (key == "COUNT") {
      numbers(h.counts);
    } else if (key == "WIDTH") {
      width = count(100'000'000);
    } else if (key == "HEIGHT") {
      height = count(100'000'000);
    } else if (key == "POINTS") {
      h.points = count(100'000'000);
    } else if (key == "VIEWPOINT") {
      for (double v; in >> v;) h.viewpoint.push_back(v);
    } else if (key == "DATA") {
      in >> h.data;
      h.data_offset = pos;
      break;
    }
    std::string rest;
    if (in.clear(), in >> rest)
      fail(path, at + "'" + shown(rest) + "' after the " + key + " values");
  }
  if (h.data.empty()) fail(path, "not a PCD file: no DATA line");
  for (const char* key : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "POINTS"}) {
    if (!seen.count(key)) fail(path, std::string("the header has no ") + key + " line");
  }
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);
  if (h.sizes.size() != h.fields.size() || h.types.size() != h.fields.size() ||
      h.counts.size() != h.fields.size()) {
    fail(path, "FIELDS, SIZE, TYPE and COUNT list different numbers of fields");
  }
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    const int size = h.sizes[k];
    const bool fits = h.types[k] == 'F' ? size == 4 || size == 8
                                        : size == 1 || size == 2 || size == 4 || size == 8;
    if (!fits) {
      fail(path, "field '" + shown(h.fields[k]) + "': TYPE " + h.types[k] + " of SIZE " +
                     std::to_string(size));
    }
  }
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    h.point_bytes += static_cast<std::size_t>(h.sizes[k]) * static_cast<std::size_t>(h.counts[k]);
  }
  if (h.point_bytes > (1u << 20))
    fail(path, "a point of " + std::to_string(h.point_bytes) + " bytes");
  if (width * height != h.points) {
    fail(path, "WIDTH x HEIGHT (" + std::to_string(width) + " x " + std::to_string(height) +
                   ") is not POINTS (" + std::to_string(h.points) + ")");
  }
  for (const char* f : {"x", "y", "z"}) {
    if (std::find(h.fields.begin(), h.fields.end(), f) == h.fields.end()) {
      fail(path, std::string("no '") + f + "' field");
    }
  }
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed") {
    fail(path, "unknown DATA kind '" + shown(h.data) + "'");
  }
  return h;
}

void check_size(const std::filesystem::path& path, const Header& h, const std::string& bytes) {
  const std::size_t point_bytes = h.point_bytes;
  const std::size_t have = bytes.size() - h.data_offset;
  if (h.data == "binary") {
    if (have < point_bytes * h.points) {
      fail(path, "truncated: " + std::to_string(h.points) + " points declared, data for " +
                     std::to_string(point_bytes ? have / point_bytes : 0));
    }
  } else if (h.data == "binary_compressed") {
    if (have < 8) fail(path, "truncated: no compressed block sizes");
    std::uint32_t compressed = 0, raw = 0;
    std::memcpy(&compressed, bytes.data() + h.data_offset, 4);
    std::memcpy(&raw, bytes.data() + h.data_offset + 4, 4);
    if (raw != point_bytes * h.points)
      fail(path, "corrupt: the compressed block does not hold the declared points");
    // LZF's best is 264 bytes out of a 3-byte back-reference: a block claiming more is
    // corrupt, and its raw size would otherwise be allocated as it claims.
    if (raw > 100ull * compressed + 64) {
      fail(path, "corrupt: a compressed block of " + std::to_string(compressed) +
                     " bytes cannot hold " + std::to_string(raw));
    }
    if (have - 8 < compressed) {
      fail(path, "truncated: compressed block of " + std::to_string(compressed) + " bytes, " +
                     std::to_string(have - 8) + " present");
    }
  } else {
    std::size_t lines = 0;
    for (std::size_t i = h.data_offset; i < bytes.size(); ++i) lines += bytes[i] == '\n';
    if (bytes.size() > h.data_offset && bytes.back() != '\n') ++lines;
    if (lines < h.points) {
      fail(path, "truncated: " + std::to_string(h.points) + " points declared, " +
                     std::to_string(lines) + " lines");
    }
  }
}

// One field's element type as PCL names it.
std::uint8_t pcl_type(char type, int size) {
  if (type == 'F') return size == 4 ? pcl::PCLPointField::FLOAT32 : pcl::PCLPointField::FLOAT64;
  const bool is_signed = type == 'I';
  switch (size) {
    case 1:
      return is_signed ? pcl::PCLPointField::INT8 : pcl::PCLPointField::UINT8;
    case 2:
      return is_signed ? pcl::PCLPointField::INT16 : pcl::PCLPointField::UINT16;
    case 4:
      return is_signed ? pcl::PCLPointField::INT32 : pcl::PCLPointField::UINT32;
    default:
      return is_signed ? pcl::PCLPointField::INT64 : pcl::PCLPointField::UINT64;
  }
}

// The blob PCL fills, laid out as the header states: fields one after another, no
// padding, as PCD files store them.
pcl::PCLPointCloud2 layout(const Header& h) {
  pcl::PCLPointCloud2 blob;
  std::uint32_t offset = 0;
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    pcl::PCLPointField f;
    f.name = h.fields[k];
    f.offset = offset;
    f.count = static_cast<std::uint32_t>(h.counts[k]);
    f.datatype = pcl_type(h.types[k], h.sizes[k]);
    offset += static_cast<std::uint32_t>(h.sizes[k] * h.counts[k]);
    blob.fields.push_back(f);
  }
  blob.width = static_cast<std::uint32_t>(h.points);
  blob.height = 1;
  blob.point_step = offset;
  blob.row_step = offset * blob.width;
  blob.is_dense = false;
  blob.data.resize(h.point_bytes * h.points);
  return blob;
}

// One coordinate in a point's data, as the header lays it out: its first element when
// COUNT is more.
class Coordinate {
 public:
  Coordinate(const Header& h, const char* name) {
    for (std::size_t k = 0; k < h.fields.size(); ++k) {
      if (h.fields[k] == name) {
        type_ = h.types[k];
        size_ = h.sizes[k];
        return;
      }
      offset_ += static_cast<std::size_t>(h.sizes[k] * h.counts[k]);
    }
  }  // read_header has checked that x, y and z are there

  [[nodiscard]] double at(const std::uint8_t* point) const {
    const std::uint8_t* p = point + offset_;
    if (type_ == 'F') return size_ == 4 ? read<float>(p) : read<double>(p);
    const bool is_signed = type_ == 'I';
    switch (size_) {
      case 1:
        return is_signed ? read<std::int8_t>(p) : read<std::uint8_t>(p);
      case 2:
        return is_signed ? read<std::int16_t>(p) : read<std::uint16_t>(p);
      case 4:
        return is_signed ? read<std::int32_t>(p) : read<std::uint32_t>(p);
      default:
        return is_signed ? read<std::int64_t>(p) : read<std::uint64_t>(p);
    }
  }

 private:
  template <typename T>
  static double read(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  }

  std::size_t offset_ = 0;
  char type_ = 'F';
  int size_ = 4;
};

// PCL's writer for a blob pads a binary file to a whole page with zeros after its data:
// those bytes are cut, so that the file is what its header says and a cut file is
// found truncated. "# sensors: a b" goes after the header's first line (a comment there
// is still the header; the data, binary or not, follows DATA unmoved).
void finish_file(const std::filesystem::path& path, const std::filesystem::path& tmp,
                 const std::vector<std::string>& names) {
  std::ifstream in(tmp, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::string bytes = buffer.str();
  in.close();
  const Header h = read_header(tmp, bytes);
  std::size_t end = bytes.size();
  if (h.data == "binary") {
    end = h.data_offset + h.point_bytes * h.points;
  } else if (h.data == "binary_compressed" && bytes.size() >= h.data_offset + 8) {
    std::uint32_t compressed = 0;
    std::memcpy(&compressed, bytes.data() + h.data_offset, 4);
    end = h.data_offset + 8 + compressed;
  }
  bytes.resize(std::min(end, bytes.size()));
  if (!names.empty()) {
    std::string comment = kSensorsComment;
    for (const std::string& n : names) {
      if (n.empty() || n.find_first_of(" \t\r\n") != std::string::npos)
        fail(path, "sensor name '" + shown(n) + "' is empty or has a space");
      comment += " " + n;
    }
    const std::size_t first = bytes.find('\n');
    bytes.insert(first == std::string::npos ? 0 : first + 1, comment + "\n");
  }
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out) fail(path, "cannot write the file");
}

}  // namespace

Cloud read_pcd(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "cannot read the file");
  std::ostringstream buffer;
  buffer << file.rdbuf();
  const std::string bytes = buffer.str();
  const Header h = read_header(path, bytes);
  check_size(path, h, bytes);
  // PCL reads the body into a blob laid out from the header checked here (its own header
  // parser is not used: it goes on after lines it could not read, and crashed), whatever
  // the fields' types. Read straight into PointXYZ, PCL leaves a coordinate that is not
  // a 32-bit float at 0 with only a warning, and a cloud of doubles would become zeros.
  pcl::PCLPointCloud2 blob = layout(h);
  pcl::PCDReader reader;
  int code = -1;
  try {
    if (h.data == "ascii") {
      std::istringstream body(bytes.substr(h.data_offset));
      code = reader.readBodyASCII(body, blob, pcl::PCDReader::PCD_V7);
    } else {
      code = reader.readBodyBinary(reinterpret_cast<const unsigned char*>(bytes.data()), blob,
                                   pcl::PCDReader::PCD_V7, h.data == "binary_compressed",
                                   static_cast<unsigned int>(h.data_offset));
    }
  } catch (const std::exception& e) {
    fail(path, std::string("unreadable: ") + e.what());
  }
  if (code < 0) fail(path, "PCL could not read its points (code " + std::to_string(code) + ")");
  if (blob.data.size() != h.point_bytes * h.points) fail(path, "PCL read a different size");
  const Coordinate x(h, "x"), y(h, "y"), z(h, "z");
  std::optional<Coordinate> sensor;
  if (std::find(h.fields.begin(), h.fields.end(), "sensor") != h.fields.end())
    sensor.emplace(h, "sensor");
  Cloud out;
  out.points.reserve(h.points);
  out.sensor_names = h.sensor_names;
  for (std::size_t k = 0; k < h.points; ++k) {
    const std::uint8_t* at = blob.data.data() + k * h.point_bytes;
    const double px = x.at(at), py = y.at(at), pz = z.at(at);
    if (!(std::isfinite(px) && std::isfinite(py) && std::isfinite(pz))) continue;
    out.points.push_back({static_cast<float>(px), static_cast<float>(py), static_cast<float>(pz)});
    if (!sensor) continue;
    // "sensor": which sensor saw the point, an index into the names (or the site's).
    const double index = sensor->at(at);
    const bool named = h.sensor_names.empty() || index < static_cast<double>(h.sensor_names.size());
    if (!(index >= 0 && index < 256 && index == std::floor(index)) || !named) {
      fail(path, "point " + std::to_string(k) + ": sensor " + std::to_string(index) +
                     " is not the index of a sensor" +
                     (h.sensor_names.empty()
                          ? std::string(" (0 to 255)")
                          : " of the " + std::to_string(h.sensor_names.size()) + " named"));
    }
    out.point_sensor.push_back(static_cast<std::uint8_t>(index));
  }
  if (h.viewpoint.size() >= 3 &&
      (h.viewpoint[0] != 0 || h.viewpoint[1] != 0 || h.viewpoint[2] != 0)) {
    out.sensor = Origin{h.viewpoint[0], h.viewpoint[1], h.viewpoint[2]};
  }
  return out;
}

void write_pcd(const std::filesystem::path& path, const Cloud& cloud, PcdFormat format) {
  const bool tagged = !cloud.point_sensor.empty();
  if (tagged && cloud.point_sensor.size() != cloud.points.size())
    fail(path, "the cloud names a sensor for some of its points only");
  // x, y, z as 32-bit floats and, when the points' sensors are known, "sensor" (U1).
  pcl::PCLPointCloud2 blob;
  const std::size_t bytes = tagged ? 13 : 12;
  for (const char* name : {"x", "y", "z"}) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = static_cast<std::uint32_t>(4 * blob.fields.size());
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    blob.fields.push_back(f);
  }
  if (tagged) {
    pcl::PCLPointField f;
    f.name = "sensor";
    f.offset = 12;
    f.datatype = pcl::PCLPointField::UINT8;
    f.count = 1;
    blob.fields.push_back(f);
  }
  blob.width = static_cast<std::uint32_t>(cloud.points.size());
  blob.height = 1;
  blob.point_step = static_cast<std::uint32_t>(bytes);
  blob.row_step = static_cast<std::uint32_t>(bytes * cloud.points.size());
  blob.is_dense = true;
  blob.data.resize(bytes * cloud.points.size());
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    std::uint8_t* at = blob.data.data() + k * bytes;
    std::memcpy(at, &cloud.points[k].x, 4);
    std::memcpy(at + 4, &cloud.points[k].y, 4);
    std::memcpy(at + 8, &cloud.points[k].z, 4);
    if (tagged) at[12] = cloud.point_sensor[k];
  }
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  if (cloud.sensor) {
    origin =
        Eigen::Vector4f(static_cast<float>(cloud.sensor->x), static_cast<float>(cloud.sensor->y),
                        static_cast<float>(cloud.sensor->z), 0.f);
  }
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  const std::filesystem::path tmp = path.string() + ".tmp";
  pcl::PCDWriter writer;
  int code = -1;
  try {
    switch (format) {
      case PcdFormat::kAscii:
        code = writer.writeASCII(tmp.string(), blob, origin, orientation);
        break;
      case PcdFormat::kBinary:
        code = writer.writeBinary(tmp.string(), blob, origin, orientation);
        break;
      case PcdFormat::kBinaryCompressed:
        code = writer.writeBinaryCompressed(tmp.string(), blob, origin, orientation);
        break;
    }
  } catch (const std::exception& e) {
    fail(path, std::string("cannot write: ") + e.what());
  }
  std::error_code ec;
  if (code < 0) {
    std::filesystem::remove(tmp, ec);
    fail(path, "cannot write the file");
  }
  finish_file(path, tmp, cloud.sensor_names);
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail(path, "cannot write the file: " + ec.message());
}

}  // namespace tandem::sensing
