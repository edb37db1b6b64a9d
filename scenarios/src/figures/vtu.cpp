// The paving as a VTK XML unstructured grid (.vtu) for ParaView: every box
// a hexahedron, the arrays in one appended block of raw binary, each array
// compressed with zlib the way VTK's vtkZLibDataCompressor reads it. The
// legacy ASCII writer (mesh.cpp) stays for .vtk.
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "figures.hpp"
#include "mesh_blocks.hpp"

namespace dexcube::scenarios::figures {

namespace {

using detail::Block;
using detail::Corner;

// Uncompressed bytes per zlib block (VTK's reader takes any block size).
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

template <class T>
const char* vtk_type();
template <>
const char* vtk_type<double>() { return "Float64"; }
template <>
const char* vtk_type<float>() { return "Float32"; }
template <>
const char* vtk_type<std::int32_t>() { return "Int32"; }
template <>
const char* vtk_type<std::int64_t>() { return "Int64"; }
template <>
const char* vtk_type<std::uint8_t>() { return "UInt8"; }

// The appended data: each array as VTK's compressed layout with a UInt64
// header, [blocks, block size, last block's size (0 when full),
// compressed size of each block], then the compressed blocks.
class Appended {
 public:
  // Appends `bytes` bytes and returns the array's offset in the block.
  std::size_t add(const void* data, std::size_t bytes) {
    const std::size_t offset = data_.size();
    const std::size_t blocks = (bytes + kBlockBytes - 1) / kBlockBytes;
    std::vector<std::uint64_t> header{blocks, kBlockBytes, bytes % kBlockBytes};
    std::string compressed;
    const auto* in = static_cast<const Bytef*>(data);
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t n = std::min(kBlockBytes, bytes - b * kBlockBytes);
      uLongf size = compressBound(static_cast<uLong>(n));
      const std::size_t at = compressed.size();
      compressed.resize(at + size);
      // Level 1: on the shipped Orthoglide paving 8% larger than level 6, in half the time.
      if (compress2(reinterpret_cast<Bytef*>(compressed.data() + at), &size, in + b * kBlockBytes,
                    static_cast<uLong>(n), 1) != Z_OK) {
        throw std::runtime_error("--vtk: zlib could not compress the grid");
      }
      compressed.resize(at + size);
      header.push_back(size);
    }
    data_.append(reinterpret_cast<const char*>(header.data()), header.size() * sizeof(std::uint64_t));
    data_ += compressed;
    return offset;
  }

  template <class T>
  std::string array(const std::vector<T>& v, const std::string& name, int components = 1) {
    const std::size_t offset = add(v.data(), v.size() * sizeof(T));
    return std::string("<DataArray type=\"") + vtk_type<T>() + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
           std::to_string(components) + "\" format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
  }

  const std::string& data() const { return data_; }

 private:
  std::string data_;
};

// A comment holds no "--" and does not end in "-".
std::string comment(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::string out;
  for (char c : s.substr(0, 200)) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  return "<!-- " + out + " -->\n";
}

// The connectivity and offsets, Int32 when every index fits.
template <class Index>
std::string cells_xml(Appended& a, const std::vector<std::uint64_t>& connectivity, std::size_t cells) {
  std::vector<Index> conn(connectivity.begin(), connectivity.end());
  std::vector<Index> offsets(cells);
  for (std::size_t i = 0; i < cells; ++i) offsets[i] = static_cast<Index>(8 * (i + 1));
  std::string out = a.array(conn, "connectivity");
  out += a.array(offsets, "offsets");
  return out;
}

}  // namespace

std::string paving_vtu(const PaveResult& paving, const std::optional<CubeFigure>& cube, const std::string& title,
                       double height) {
  const int dim = paving.dimension;
  const double h = detail::extrusion_height(paving, cube, height);
  std::vector<Block> cells;
  std::vector<std::uint8_t> verdict;
  std::vector<double> width;
  const std::size_t count = paving.inner.size() + paving.boundary.size() + paving.outer.size() + (cube ? 1 : 0);
  cells.reserve(count), verdict.reserve(count), width.reserve(count);
  const auto add = [&](const std::vector<Box>& boxes, std::uint8_t v) {
    for (const Box& b : boxes) {
      cells.push_back(detail::block(b, dim, h));
      verdict.push_back(v);
      width.push_back(max_width(b, dim));
    }
  };
  add(paving.inner, 1);
  add(paving.boundary, 2);
  add(paving.outer, 0);
  if (cube) {
    cells.push_back(detail::cube_block(*cube, dim));
    verdict.push_back(3);
    width.push_back(cube->edge);
  }

  // Cells in lexicographic order of their lower corners: a box and the one
  // stacked on it along z then follow each other, the top face's corner
  // indices repeat as the next cell's bottom face, and zlib finds them
  // (on the shipped Orthoglide paving the file is 3% smaller).
  {
    std::vector<std::size_t> order(cells.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&cells](std::size_t x, std::size_t y) {
      return cells[x].lo != cells[y].lo ? cells[x].lo < cells[y].lo : x < y;
    });
    std::vector<Block> sorted_cells(cells.size());
    std::vector<std::uint8_t> sorted_verdict(cells.size());
    std::vector<double> sorted_width(cells.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      sorted_cells[i] = cells[order[i]];
      sorted_verdict[i] = verdict[order[i]];
      sorted_width[i] = width[order[i]];
    }
    cells.swap(sorted_cells), verdict.swap(sorted_verdict), width.swap(sorted_width);
  }

  // Corners shared by neighbouring boxes are written once: one sort of
  // every corner with the slot it fills, in VTK_HEXAHEDRON's order (the
  // bottom face counter-clockwise, then the top face).
  struct Slot {
    Corner c;
    std::uint64_t slot;
  };
  std::vector<Slot> slots;
  slots.reserve(8 * cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Block& b = cells[i];
    const std::array<Corner, 8> corners{
        Corner{b.lo[0], b.lo[1], b.lo[2]}, Corner{b.hi[0], b.lo[1], b.lo[2]}, Corner{b.hi[0], b.hi[1], b.lo[2]},
        Corner{b.lo[0], b.hi[1], b.lo[2]}, Corner{b.lo[0], b.lo[1], b.hi[2]}, Corner{b.hi[0], b.lo[1], b.hi[2]},
        Corner{b.hi[0], b.hi[1], b.hi[2]}, Corner{b.lo[0], b.hi[1], b.hi[2]}};
    for (std::size_t k = 0; k < 8; ++k) slots.push_back({corners[k], 8 * i + k});
  }
  std::sort(slots.begin(), slots.end(), [](const Slot& x, const Slot& y) { return x.c < y.c; });
  std::vector<double> points;
  std::vector<std::uint64_t> connectivity(slots.size());
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (i == 0 || slots[i].c != slots[i - 1].c) points.insert(points.end(), slots[i].c.begin(), slots[i].c.end());
    connectivity[slots[i].slot] = points.size() / 3 - 1;
  }
  slots = {};

  Appended a;
  // The corners as they are: Float32 when every coordinate is a float
  // exactly (a bisected region's dyadic ends usually are), else Float64.
  const bool floats = std::all_of(points.begin(), points.end(), [](double x) {
    return static_cast<double>(static_cast<float>(x)) == x;
  });
  std::string piece = "<Points>\n" +
                      (floats ? a.array(std::vector<float>(points.begin(), points.end()), "Points", 3)
                              : a.array(points, "Points", 3)) +
                      "</Points>\n<Cells>\n";
  const bool narrow = connectivity.size() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  piece += narrow ? cells_xml<std::int32_t>(a, connectivity, cells.size())
                  : cells_xml<std::int64_t>(a, connectivity, cells.size());
  piece += a.array(std::vector<std::uint8_t>(cells.size(), 12), "types");  // VTK_HEXAHEDRON
  piece += "</Cells>\n<CellData Scalars=\"verdict\">\n";
  piece += a.array(verdict, "verdict");
  piece += a.array(width, "width");
  piece += "</CellData>\n";

  std::string out = "<?xml version=\"1.0\"?>\n";
  out += comment(title.empty() ? "dexcube paving" : title);
  out += comment("verdict: 1 inner, 2 boundary, 0 outer, 3 the certified cube; width: a box's largest side");
  out += std::string("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"") +
         (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian") +
         "\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<UnstructuredGrid>\n";
  out += "<Piece NumberOfPoints=\"" + std::to_string(points.size() / 3) + "\" NumberOfCells=\"" +
         std::to_string(cells.size()) + "\">\n" + piece + "</Piece>\n</UnstructuredGrid>\n";
  out += "<AppendedData encoding=\"raw\">\n_";
  out += a.data();
  out += "\n</AppendedData>\n</VTKFile>\n";
  return out;
}

}  // namespace dexcube::scenarios::figures
