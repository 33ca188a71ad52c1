// ParaView's XML formats: a VTU UnstructuredGrid of particles (VTK_VERTEX cells) and a PVD series.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "iksph/io/csv.hpp"

namespace iksph_app::vtu {

static_assert(std::endian::native == std::endian::little,
              "vtu.hpp writes host-order bytes and declares them LittleEndian");

/// Standard base64 (RFC 4648) of `n` bytes, with padding.
inline std::string base64(const unsigned char* data, std::size_t n) {
  static constexpr char table[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const std::uint32_t v = (std::uint32_t(data[i]) << 16) | (std::uint32_t(data[i + 1]) << 8) |
                            std::uint32_t(data[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i < n) {
    std::uint32_t v = std::uint32_t(data[i]) << 16;
    if (i + 1 < n) v |= std::uint32_t(data[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < n ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

/// One point-data array: name, VTK type name, components per point and the raw bytes.
struct data_array {
  std::string name;
  std::string type;  ///< "Float32", "Float64", "UInt8", "Int32", "Int64"
  int components = 1;
  std::vector<unsigned char> bytes;
};

/// Makes a data_array from a vector of arithmetic values (host byte order, little endian).
template <class T>
data_array make_array(std::string name, const char* type, int components,
                      const std::vector<T>& values) {
  data_array a{std::move(name), type, components, {}};
  a.bytes.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  return a;
}

namespace detail {
/// Inline "binary" data: base64 of a UInt32 byte count followed by the bytes (VTK's layout for
/// uncompressed inline binary with header_type="UInt32").
inline std::string encode(const std::vector<unsigned char>& bytes) {
  if (bytes.size() > 0xffffffffu) throw std::length_error("vtu: a data array exceeds 4 GiB");
  std::vector<unsigned char> block(4 + bytes.size());
  const std::uint32_t n = static_cast<std::uint32_t>(bytes.size());
  std::memcpy(block.data(), &n, 4);
  if (!bytes.empty()) std::memcpy(block.data() + 4, bytes.data(), bytes.size());
  return base64(block.data(), block.size());
}

inline void write_array(std::ostringstream& s, const data_array& a, const char* indent) {
  s << indent << "<DataArray type=\"" << a.type << "\" Name=\"" << a.name
    << "\" NumberOfComponents=\"" << a.components << "\" format=\"binary\">\n"
    << indent << "  " << encode(a.bytes) << "\n"
    << indent << "</DataArray>\n";
}
}  // namespace detail

/// The text of a VTU file: `points` (3 Float64 per point), one VTK_VERTEX cell per point and
/// the given point-data arrays (each must hold components x points values).
inline std::string unstructured_grid(const std::vector<double>& points,
                                     const std::vector<data_array>& point_data) {
  if (points.size() % 3 != 0) throw std::invalid_argument("vtu: 'points' must hold 3 per point");
  const std::size_t n = points.size() / 3;
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt32\">\n"
    << "  <UnstructuredGrid>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
    << "      <PointData>\n";
  for (const auto& a : point_data) {
    const std::size_t width = a.type == "Float64" || a.type == "Int64"   ? 8
                              : a.type == "Float32" || a.type == "Int32" ? 4
                                                                         : 1;
    if (a.bytes.size() != n * std::size_t(a.components) * width)
      throw std::invalid_argument("vtu: array '" + a.name + "' does not hold " +
                                  std::to_string(a.components) + " values per point");
    detail::write_array(s, a, "        ");
  }
  s << "      </PointData>\n      <Points>\n";
  detail::write_array(s, make_array("Points", "Float64", 3, points), "        ");
  s << "      </Points>\n      <Cells>\n";
  std::vector<std::int64_t> conn(n), off(n);
  for (std::size_t i = 0; i < n; ++i) {
    conn[i] = static_cast<std::int64_t>(i);
    off[i] = static_cast<std::int64_t>(i + 1);
  }
  const std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
  detail::write_array(s, make_array("connectivity", "Int64", 1, conn), "        ");
  detail::write_array(s, make_array("offsets", "Int64", 1, off), "        ");
  detail::write_array(s, make_array("types", "UInt8", 1, types), "        ");
  s << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return s.str();
}

/// A PVD collection (time series): one DataSet per frame, file names relative to the PVD.
class collection {
 public:
  void add(double time, std::string file) { frames_.emplace_back(time, std::move(file)); }
  [[nodiscard]] std::string str() const {
    std::ostringstream s;
    s.precision(17);
    s << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
    for (const auto& [t, f] : frames_)
      s << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
    s << "  </Collection>\n</VTKFile>\n";
    return s.str();
  }
  /// Writes the collection atomically (temporary name, then rename).
  void write(const std::filesystem::path& path) const { iksph::io::write_file_atomic(path, str()); }
  [[nodiscard]] std::size_t size() const noexcept { return frames_.size(); }
  /// The series as (time, file) pairs; `assign` replaces it (a resumed run's).
  [[nodiscard]] const std::vector<std::pair<double, std::string>>& entries() const noexcept {
    return frames_;
  }
  void assign(std::vector<std::pair<double, std::string>> frames) { frames_ = std::move(frames); }

 private:
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace iksph_app::vtu
