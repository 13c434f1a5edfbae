#include "sensing/pcd_io.hpp"

#include <fstream>
#include <map>
#include <sstream>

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
  std::size_t points = 0;
  std::string data;
  std::size_t data_offset = 0;
  std::vector<double> viewpoint;
};

// The header as the PCD 0.7 format defines it; enough to know the data's size.
Header read_header(const std::filesystem::path& path, const std::string& bytes) {
  Header h;
  std::size_t pos = 0;
  std::map<std::string, bool> seen;
  int line_no = 0;
  while (pos < bytes.size()) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) fail(path, "the header ends without a DATA line");
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string key;
    in >> key;
    seen[key] = true;
    auto numbers = [&](std::vector<int>& out) {
      for (long long v; in >> v;) {
        if (v <= 0 || v > 1'000'000)
          fail(path, "line " + std::to_string(line_no) + ": bad " + key + " value");
        out.push_back(static_cast<int>(v));
      }
    };
    if (key == "FIELDS") {
      for (std::string f; in >> f;) h.fields.push_back(f);
    } else if (key == "SIZE") {
      numbers(h.sizes);
    } else if (key == "COUNT") {
      numbers(h.counts);
    } else if (key == "POINTS") {
      long long n = -1;
      in >> n;
      if (n < 0 || n > 100'000'000)
        fail(path, "line " + std::to_string(line_no) + ": bad POINTS count");
      h.points = static_cast<std::size_t>(n);
    } else if (key == "VIEWPOINT") {
      for (double v; in >> v;) h.viewpoint.push_back(v);
    } else if (key == "DATA") {
      in >> h.data;
      h.data_offset = pos;
      break;
    }
  }
  if (h.data.empty()) fail(path, "not a PCD file: no DATA line");
  for (const char* key : {"FIELDS", "SIZE", "POINTS"}) {
    if (!seen[key]) fail(path, std::string("the header has no ") + key + " line");
  }
  if (h.counts.empty()) h.counts.assign(h.fields.size(), 1);
  if (h.sizes.size() != h.fields.size() || h.counts.size() != h.fields.size()) {
    fail(path, "FIELDS, SIZE and COUNT list different numbers of fields");
  }
  for (const char* f : {"x", "y", "z"}) {
    if (std::find(h.fields.begin(), h.fields.end(), f) == h.fields.end()) {
      fail(path, std::string("no '") + f + "' field");
    }
  }
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed") {
    fail(path, "unknown DATA kind '" + h.data + "'");
  }
  return h;
}

void check_size(const std::filesystem::path& path, const Header& h, const std::string& bytes) {
  std::size_t point_bytes = 0;
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    point_bytes += static_cast<std::size_t>(h.sizes[k]) * static_cast<std::size_t>(h.counts[k]);
  }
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

}  // namespace

Cloud read_pcd(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "cannot read the file");
  std::ostringstream buffer;
  buffer << file.rdbuf();
  const std::string bytes = buffer.str();
  const Header h = read_header(path, bytes);
  check_size(path, h, bytes);
  pcl::PointCloud<pcl::PointXYZ> pc;
  pcl::PCDReader reader;
  int code = -1;
  try {
    code = reader.read(path.string(), pc);
  } catch (const std::exception& e) {
    fail(path, std::string("unreadable: ") + e.what());
  }
  if (code < 0) fail(path, "PCL could not read it (code " + std::to_string(code) + ")");
  Cloud out;
  out.points.reserve(pc.size());
  for (const pcl::PointXYZ& p : pc) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      out.points.push_back({p.x, p.y, p.z});
  }
  if (h.viewpoint.size() >= 3 &&
      (h.viewpoint[0] != 0 || h.viewpoint[1] != 0 || h.viewpoint[2] != 0)) {
    out.sensor = Origin{h.viewpoint[0], h.viewpoint[1], h.viewpoint[2]};
  }
  return out;
}

void write_pcd(const std::filesystem::path& path, const Cloud& cloud, PcdFormat format) {
  pcl::PointCloud<pcl::PointXYZ> pc;
  pc.reserve(cloud.points.size());
  for (const Point& p : cloud.points) pc.push_back({p.x, p.y, p.z});
  if (cloud.sensor) {
    pc.sensor_origin_ =
        Eigen::Vector4f(static_cast<float>(cloud.sensor->x), static_cast<float>(cloud.sensor->y),
                        static_cast<float>(cloud.sensor->z), 0.f);
  }
  const std::filesystem::path tmp = path.string() + ".tmp";
  pcl::PCDWriter writer;
  int code = -1;
  try {
    switch (format) {
      case PcdFormat::kAscii:
        code = writer.writeASCII(tmp.string(), pc);
        break;
      case PcdFormat::kBinary:
        code = writer.writeBinary(tmp.string(), pc);
        break;
      case PcdFormat::kBinaryCompressed:
        code = writer.writeBinaryCompressed(tmp.string(), pc);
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
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail(path, "cannot write the file: " + ec.message());
}

}  // namespace tandem::sensing
