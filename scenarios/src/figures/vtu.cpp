// The paving as a VTK XML unstructured grid (.vtu) for ParaView, and the
// inner surface as VTK XML polygons (.vtp): the arrays in one appended
// block of raw binary, each array compressed the way VTK's
// vtkLZMADataCompressor reads it (VTK >= 8.1, ParaView >= 5.5). The legacy
// ASCII writer (mesh.cpp) stays for .vtk.
#include <lzma.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <unordered_set>
#include <stdexcept>
#include <vector>

#include "figures.hpp"
#include "inner_surface.hpp"
#include "mesh_blocks.hpp"

namespace dexcube::scenarios::figures {

namespace {

using detail::Block;
using detail::Corner;

// Uncompressed bytes per compressed block (VTK's reader takes any block size).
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
  // Appends `bytes` bytes, elements of `stride` bytes, and returns the
  // array's offset in the block.
  std::size_t add(const void* data, std::size_t bytes, std::uint32_t stride) {
    const std::size_t offset = data_.size();
    const std::size_t blocks = (bytes + kBlockBytes - 1) / kBlockBytes;
    std::vector<std::uint64_t> header{blocks, kBlockBytes, bytes % kBlockBytes};
    std::vector<std::string> compressed(blocks);
    std::vector<lzma_ret> status(blocks, LZMA_OK);
    const auto* in = static_cast<const std::uint8_t*>(data);
    // Each block an .xz stream that VTK's lzma_stream_buffer_decode() reads
    // whatever its filters: a byte delta over one element (the next corner's
    // coordinates, the next index), then LZMA2 in its fast mode with short
    // matches (hash chains of 3 bytes, one try, 4 bytes enough) and
    // literals aligned to 4 bytes. On the shipped Orthoglide paving this
    // file is under half the size zlib level 1 gave, in about the same time
    // (docs/performance.md).
    lzma_options_lzma lzma2{};
    lzma_lzma_preset(&lzma2, 0);
    lzma2.lc = 0, lzma2.lp = 2, lzma2.pb = 2;
    lzma2.mode = LZMA_MODE_FAST, lzma2.mf = LZMA_MF_HC3, lzma2.nice_len = 4, lzma2.depth = 1;
    lzma_options_delta delta{};
    delta.type = LZMA_DELTA_TYPE_BYTE;
    delta.dist = std::clamp<std::uint32_t>(stride, LZMA_DELTA_DIST_MIN, LZMA_DELTA_DIST_MAX);
    // The blocks are independent: compressed on every core TBB gives us,
    // each thread reusing its encoder's buffers from block to block (a new
    // encoder per block spends its time having the kernel zero pages).
    tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
      lzma_filter filters[3] = {{LZMA_FILTER_DELTA, &delta}, {LZMA_FILTER_LZMA2, &lzma2}, {LZMA_VLI_UNKNOWN, nullptr}};
      const std::size_t n = std::min(kBlockBytes, bytes - b * kBlockBytes);
      Encoder& e = encoders_.local();
      e.out.resize(std::max(e.out.size(), lzma_stream_buffer_bound(n)));
      lzma_ret r = lzma_stream_encoder(&e.stream, filters, LZMA_CHECK_CRC32);
      if (r == LZMA_OK) {
        e.stream.next_in = in + b * kBlockBytes, e.stream.avail_in = n;
        e.stream.next_out = e.out.data(), e.stream.avail_out = e.out.size();
        r = lzma_code(&e.stream, LZMA_FINISH);
      }
      if (r == LZMA_STREAM_END) {
        compressed[b].assign(reinterpret_cast<const char*>(e.out.data()), e.out.size() - e.stream.avail_out);
        r = LZMA_OK;
      } else if (r == LZMA_OK) {
        r = LZMA_BUF_ERROR;  // the bound was not enough: not expected
      }
      status[b] = r;
    });
    if (std::any_of(status.begin(), status.end(), [](lzma_ret z) { return z != LZMA_OK; })) {
      throw std::runtime_error("--vtk: liblzma could not compress the file's arrays");
    }
    for (const std::string& c : compressed) header.push_back(c.size());
    data_.append(reinterpret_cast<const char*>(header.data()), header.size() * sizeof(std::uint64_t));
    for (const std::string& c : compressed) data_ += c;
    return offset;
  }

  template <class T>
  // `stride` elements apart are subtracted before LZMA2 (default: one tuple).
  std::string array(const std::vector<T>& v, const std::string& name, int components = 1, int stride = 1) {
    const std::size_t offset =
        add(v.data(), v.size() * sizeof(T), static_cast<std::uint32_t>(sizeof(T)) * static_cast<std::uint32_t>(components * stride));
    return std::string("<DataArray type=\"") + vtk_type<T>() + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
           std::to_string(components) + "\" format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
  }

  const std::string& data() const { return data_; }

 private:
  struct Encoder {
    lzma_stream stream = LZMA_STREAM_INIT;
    std::vector<std::uint8_t> out;
    Encoder() = default;
    Encoder(const Encoder&) = delete;
    Encoder& operator=(const Encoder&) = delete;
    ~Encoder() { lzma_end(&stream); }
  };
  tbb::enumerable_thread_specific<Encoder> encoders_;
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

// The connectivity of the cells in `order` and the offsets, Int32 when
// every index fits. A hexahedron's corners less the previous one's (a
// neighbour, in this order) are small and repeat: the delta spans a cell.
template <class Index>
std::string cells_xml(Appended& a, const std::vector<std::uint64_t>& connectivity,
                      const std::vector<std::size_t>& order) {
  std::vector<Index> conn(connectivity.size());
  tbb::parallel_for(std::size_t{0}, order.size(), [&](std::size_t j) {
    for (std::size_t k = 0; k < 8; ++k) conn[8 * j + k] = static_cast<Index>(connectivity[8 * order[j] + k]);
  });
  std::vector<Index> offsets(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) offsets[i] = static_cast<Index>(8 * (i + 1));
  std::string out = a.array(conn, "connectivity", 1, 8);
  out += a.array(offsets, "offsets");
  return out;
}

template <class T>
std::vector<T> permuted(const std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t j = 0; j < order.size(); ++j) out[j] = v[order[j]];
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

  // Corners shared by neighbouring boxes are written once. Each
  // coordinate is replaced by its rank among that axis's distinct values
  // (a paving has few), a corner by its rank triple packed with the slot
  // it fills, in VTK_HEXAHEDRON's order (the bottom face counter-clockwise,
  // then the top face); one radix sort of those keys then numbers the
  // corners in lexicographic order.
  std::array<std::vector<double>, 3> axis;
  tbb::parallel_for(std::size_t{0}, std::size_t{3}, [&](std::size_t k) {
    // The few distinct values first (a hash set), then only those sorted.
    std::unordered_set<double> distinct;
    for (const Block& b : cells) distinct.insert(b.lo[k]), distinct.insert(b.hi[k]);
    std::vector<double>& v = axis[k];
    v.assign(distinct.begin(), distinct.end());
    std::sort(v.begin(), v.end());
  });
  const auto rank = [&axis](std::size_t k, double x) {
    return static_cast<std::uint64_t>(std::lower_bound(axis[k].begin(), axis[k].end(), x) - axis[k].begin());
  };
  const auto bits = [](std::uint64_t n) { return n <= 1 ? 0 : std::bit_width(n - 1); };
  const int slot_bits = bits(8 * cells.size());
  const int ny = static_cast<int>(axis[1].size()), nz = static_cast<int>(axis[2].size());
  const int key_bits = bits(axis[0].size()) + bits(axis[1].size()) + bits(axis[2].size());
  if (slot_bits + key_bits > 64) {
    throw std::runtime_error("--vtk: the paving has too many distinct corners for one file");
  }
  std::vector<std::uint64_t> keys(8 * cells.size()), spare(keys.size());
  const int zb = bits(static_cast<std::uint64_t>(nz)), yb = bits(static_cast<std::uint64_t>(ny));
  tbb::parallel_for(std::size_t{0}, cells.size(), [&](std::size_t i) {
    const Block& b = cells[i];
    const std::uint64_t x0 = rank(0, b.lo[0]), x1 = rank(0, b.hi[0]), y0 = rank(1, b.lo[1]), y1 = rank(1, b.hi[1]),
                        z0 = rank(2, b.lo[2]), z1 = rank(2, b.hi[2]);
    const std::array<std::uint64_t, 8> corner{
        ((x0 << yb | y0) << zb | z0), ((x1 << yb | y0) << zb | z0), ((x1 << yb | y1) << zb | z0),
        ((x0 << yb | y1) << zb | z0), ((x0 << yb | y0) << zb | z1), ((x1 << yb | y0) << zb | z1),
        ((x1 << yb | y1) << zb | z1), ((x0 << yb | y1) << zb | z1)};
    for (std::size_t k = 0; k < 8; ++k) keys[8 * i + k] = corner[k] << slot_bits | (8 * i + k);
  });
  // LSD radix sort on the key bits only (the slot bits below need no order).
  constexpr int kDigit = 11;
  for (int shift = slot_bits; shift < slot_bits + key_bits; shift += kDigit) {
    std::vector<std::size_t> count((std::size_t{1} << kDigit) + 1, 0);
    const std::uint64_t mask = (std::uint64_t{1} << kDigit) - 1;
    for (const std::uint64_t k : keys) ++count[((k >> shift) & mask) + 1];
    for (std::size_t d = 1; d < count.size(); ++d) count[d] += count[d - 1];
    for (const std::uint64_t k : keys) spare[count[(k >> shift) & mask]++] = k;
    keys.swap(spare);
  }
  spare = {};
  std::vector<double> points;
  std::vector<std::uint64_t> connectivity(keys.size());
  // The cells are written in the order of their first corner (the sort is
  // stable, so the slots of one corner stay in cell order): neighbours
  // follow each other, and their connectivity compresses to a third of the
  // paving's own order's (docs/performance.md).
  std::vector<std::size_t> order;
  order.reserve(cells.size());
  const std::uint64_t slot_mask = slot_bits == 0 ? 0 : (std::uint64_t{1} << slot_bits) - 1;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::uint64_t corner = keys[i] >> slot_bits;
    if (i == 0 || corner != keys[i - 1] >> slot_bits) {
      points.push_back(axis[0][corner >> (yb + zb)]);
      points.push_back(axis[1][(corner >> zb) & ((std::uint64_t{1} << yb) - 1)]);
      points.push_back(axis[2][corner & ((std::uint64_t{1} << zb) - 1)]);
    }
    const std::uint64_t slot = keys[i] & slot_mask;
    connectivity[slot] = points.size() / 3 - 1;
    if (slot % 8 == 0) order.push_back(slot / 8);
  }
  keys = {};

  Appended a;
  // The corners as they are: Float32 when every coordinate is a float
  // exactly (a bisected region's dyadic ends usually are), else Float64.
  const auto exact_floats = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return static_cast<double>(static_cast<float>(x)) == x; });
  };
  const bool floats = exact_floats(points);
  std::string piece = "<Points>\n" +
                      (floats ? a.array(std::vector<float>(points.begin(), points.end()), "Points", 3)
                              : a.array(points, "Points", 3)) +
                      "</Points>\n<Cells>\n";
  const bool narrow = connectivity.size() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  piece += narrow ? cells_xml<std::int32_t>(a, connectivity, order) : cells_xml<std::int64_t>(a, connectivity, order);
  piece += a.array(std::vector<std::uint8_t>(cells.size(), 12), "types");  // VTK_HEXAHEDRON
  piece += "</Cells>\n<CellData Scalars=\"verdict\">\n";
  piece += a.array(permuted(verdict, order), "verdict");
  // The widths likewise: Float32 when that is each one exactly.
  width = permuted(width, order);
  piece += exact_floats(width) ? a.array(std::vector<float>(width.begin(), width.end()), "width")
                               : a.array(width, "width");
  piece += "</CellData>\n";

  std::string out = "<?xml version=\"1.0\"?>\n";
  out += comment(title.empty() ? "dexcube paving" : title);
  out += comment("verdict: 1 inner, 2 boundary, 0 outer, 3 the certified cube; width: a box's largest side");
  out += std::string("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"") +
         (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian") +
         "\" header_type=\"UInt64\" compressor=\"vtkLZMADataCompressor\">\n<UnstructuredGrid>\n";
  out += "<Piece NumberOfPoints=\"" + std::to_string(points.size() / 3) + "\" NumberOfCells=\"" +
         std::to_string(cells.size()) + "\">\n" + piece + "</Piece>\n</UnstructuredGrid>\n";
  out += "<AppendedData encoding=\"raw\">\n_";
  out += a.data();
  out += "\n</AppendedData>\n</VTKFile>\n";
  return out;
}

std::string paving_vtp(const PaveResult& paving, const std::optional<CubeFigure>& cube, const std::string& title,
                       double height, std::size_t max_cells) {
  const double h = detail::extrusion_height(paving, cube, height);
  detail::Surface s = detail::inner_union(paving, h, max_cells);
  std::vector<std::uint8_t> part(s.polygons(), 1);
  if (cube) {
    // The cube's corner m lies at the top of axis k where bit k of m is set.
    const Block b = detail::cube_block(*cube, paving.dimension);
    const auto base = static_cast<std::uint32_t>(s.vertices.size());
    for (int m = 0; m < 8; ++m) {
      s.vertices.push_back({m & 1 ? b.hi[0] : b.lo[0], m & 2 ? b.hi[1] : b.lo[1], m & 4 ? b.hi[2] : b.lo[2]});
    }
    static constexpr std::uint32_t kFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                   {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& f : kFaces) {
      for (std::uint32_t k : f) s.corners.push_back(base + k);
      s.starts.push_back(static_cast<std::uint32_t>(s.corners.size()));
      part.push_back(3);
    }
  }
  std::vector<double> points;
  points.reserve(3 * s.vertices.size());
  for (const Corner& c : s.vertices) points.insert(points.end(), c.begin(), c.end());
  Appended a;
  std::string piece = "<Points>\n" + a.array(points, "Points", 3) + "</Points>\n<Polys>\n";
  piece += a.array(std::vector<std::int32_t>(s.corners.begin(), s.corners.end()), "connectivity");
  piece += a.array(std::vector<std::int32_t>(s.starts.begin() + 1, s.starts.end()), "offsets");
  piece += "</Polys>\n<CellData Scalars=\"part\">\n" + a.array(part, "part") + "</CellData>\n";

  std::string out = "<?xml version=\"1.0\"?>\n";
  out += comment(title.empty() ? "dexcube paving" : title);
  out += comment("part 1: the boundary of the union of the inner boxes, closed, oriented outwards, no T-junctions; "
                 "part 3: the certified cube");
  out += std::string("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"") +
         (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian") +
         "\" header_type=\"UInt64\" compressor=\"vtkLZMADataCompressor\">\n<PolyData>\n";
  out += "<Piece NumberOfPoints=\"" + std::to_string(s.vertices.size()) +
         "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
         std::to_string(s.polygons()) + "\">\n" + piece + "</Piece>\n</PolyData>\n";
  out += "<AppendedData encoding=\"raw\">\n_";
  out += a.data();
  out += "\n</AppendedData>\n</VTKFile>\n";
  return out;
}

}  // namespace dexcube::scenarios::figures
