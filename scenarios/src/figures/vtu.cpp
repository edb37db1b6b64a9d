// The paving as a VTK XML unstructured grid (.vtu) for ParaView, and the
// inner surface as VTK XML polygons (.vtp): the arrays in one appended
// block of raw binary, each array compressed the way VTK's
// vtkLZMADataCompressor reads it (VTK >= 8.1, ParaView >= 5.5). The legacy
// ASCII writer (mesh.cpp) stays for .vtk.
#include <lzma.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <stdexcept>
#include <vector>

#include "dexcube/criterion.hpp"
#include "figures.hpp"
#include "corners.hpp"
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
// compressed size of each block], then the compressed blocks. The arrays
// are kept as they are added and compressed together by finish(), every
// block of every array on every core TBB gives us.
class Appended {
 public:
  // Takes the array and returns its DataArray element, whose offset
  // finish() fills in. `stride` elements apart are subtracted before LZMA2
  // (default: one tuple).
  template <class T>
  std::string array(std::vector<T> v, const std::string& name, int components = 1, int stride = 1) {
    auto owner = std::make_shared<std::vector<T>>(std::move(v));
    arrays_.push_back({owner, reinterpret_cast<const std::uint8_t*>(owner->data()), owner->size() * sizeof(T),
                       static_cast<std::uint32_t>(sizeof(T)) * static_cast<std::uint32_t>(components * stride), {}});
    return std::string("<DataArray type=\"") + vtk_type<T>() + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
           std::to_string(components) + "\" format=\"appended\" offset=\"" + marker(arrays_.size() - 1) + "\"/>\n";
  }

  // Compresses every array, puts each one's offset in `xml` (the elements
  // array() returned) and returns the appended block.
  std::string finish(std::string& xml) {
    struct Job {
      std::size_t array, block;
    };
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < arrays_.size(); ++i) {
      Pending& p = arrays_[i];
      p.blocks.resize((p.bytes + kBlockBytes - 1) / kBlockBytes);
      for (std::size_t b = 0; b < p.blocks.size(); ++b) jobs.push_back({i, b});
    }
    std::vector<int> failed(jobs.size(), 0);
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
      Pending& p = arrays_[jobs[j].array];
      const std::size_t b = jobs[j].block;
      const std::size_t n = std::min(kBlockBytes, p.bytes - b * kBlockBytes);
      failed[j] = !compress(p.data + b * kBlockBytes, n, p.stride, p.blocks[b]);
    });
    if (std::any_of(failed.begin(), failed.end(), [](int f) { return f != 0; })) {
      throw std::runtime_error("--vtk: liblzma could not compress the file's arrays");
    }
    std::string data;
    std::size_t total = 0;
    for (const Pending& p : arrays_) {
      total += 8 * (3 + p.blocks.size());
      for (const std::string& c : p.blocks) total += c.size();
    }
    data.reserve(total);
    for (std::size_t i = 0; i < arrays_.size(); ++i) {
      Pending& p = arrays_[i];
      const std::string m = marker(i);
      xml.replace(xml.find(m), m.size(), std::to_string(data.size()));
      std::vector<std::uint64_t> header{p.blocks.size(), kBlockBytes, p.bytes % kBlockBytes};
      for (const std::string& c : p.blocks) header.push_back(c.size());
      data.append(reinterpret_cast<const char*>(header.data()), header.size() * sizeof(std::uint64_t));
      for (std::string& c : p.blocks) data += c, c = {};
      p.owner.reset();
    }
    return data;
  }

 private:
  struct Pending {
    std::shared_ptr<const void> owner;
    const std::uint8_t* data;
    std::size_t bytes;
    std::uint32_t stride;
    std::vector<std::string> blocks;
  };
  struct Encoder {
    lzma_stream stream = LZMA_STREAM_INIT;
    std::vector<std::uint8_t> out;
    Encoder() = default;
    Encoder(const Encoder&) = delete;
    Encoder& operator=(const Encoder&) = delete;
    ~Encoder() { lzma_end(&stream); }
  };

  // The placeholder of array i's offset (no DataArray attribute holds '#').
  static std::string marker(std::size_t i) {
    std::string m(1, '#');
    m.append(std::to_string(i)).push_back('#');
    return m;
  }

  // One block as an .xz stream that VTK's lzma_stream_buffer_decode() reads
  // whatever its filters: a byte delta over `stride` bytes (the next
  // corner's coordinates, the next cell's corners), then LZMA2 in its fast
  // mode (hash chains of 3 bytes, one try, a match of 32 bytes enough) with
  // literals aligned to 4 bytes, and no check (the file's readers check
  // nothing either way; CRC32 cost 2% of the write). On the shipped
  // Orthoglide paving this file is under half the size zlib level 1 gave,
  // in about the same time (docs/performance.md). Each thread reuses its
  // encoder's buffers from block to block (a new encoder per block spends
  // its time having the kernel zero pages).
  bool compress(const std::uint8_t* in, std::size_t n, std::uint32_t stride, std::string& out) {
    lzma_options_lzma lzma2{};
    lzma_lzma_preset(&lzma2, 0);
    lzma2.lc = 0, lzma2.lp = 2, lzma2.pb = 2;
    lzma2.mode = LZMA_MODE_FAST, lzma2.mf = LZMA_MF_HC3, lzma2.nice_len = 32, lzma2.depth = 1;
    lzma_options_delta delta{};
    delta.type = LZMA_DELTA_TYPE_BYTE;
    delta.dist = std::clamp<std::uint32_t>(stride, LZMA_DELTA_DIST_MIN, LZMA_DELTA_DIST_MAX);
    lzma_filter filters[3] = {{LZMA_FILTER_DELTA, &delta}, {LZMA_FILTER_LZMA2, &lzma2}, {LZMA_VLI_UNKNOWN, nullptr}};
    Encoder& e = encoders_.local();
    e.out.resize(std::max(e.out.size(), lzma_stream_buffer_bound(n)));
    lzma_ret r = lzma_stream_encoder(&e.stream, filters, LZMA_CHECK_NONE);
    if (r != LZMA_OK) return false;
    e.stream.next_in = in, e.stream.avail_in = n;
    e.stream.next_out = e.out.data(), e.stream.avail_out = e.out.size();
    if (lzma_code(&e.stream, LZMA_FINISH) != LZMA_STREAM_END) return false;  // the bound was enough: not expected
    out.assign(reinterpret_cast<const char*>(e.out.data()), e.out.size() - e.stream.avail_out);
    return true;
  }

  std::vector<Pending> arrays_;
  tbb::enumerable_thread_specific<Encoder> encoders_;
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

// Whether every value is a float exactly (written as Float32 then, with
// nothing rounded).
bool exact_floats(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return static_cast<double>(static_cast<float>(x)) == x; });
}

template <class T>
std::vector<T> permuted(const std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t j = 0; j < order.size(); ++j) out[j] = v[order[j]];
  return out;
}

// The file's Points, Cells and CellData elements for `cells`, the arrays
// added to `a`.
template <class Index>
std::string grid_piece(Appended& a, const std::vector<Block>& cells, const std::vector<std::uint8_t>& verdict,
                       const std::vector<double>& width, const BoxMargins* margins) {
  detail::NumberedCorners<Index> g = detail::number_corners<Index>(cells);
  // The cells in the order of their first corner: neighbours follow each
  // other there, and their connectivity compresses to a third of the
  // paving's own order's (docs/performance.md).
  std::vector<Index> connectivity(g.by_slot.size());
  tbb::parallel_for(std::size_t{0}, g.order.size(), [&](std::size_t j) {
    for (std::size_t k = 0; k < 8; ++k) connectivity[8 * j + k] = g.by_slot[8 * g.order[j] + k];
  });
  g.by_slot = {};
  // The corners as they are: Float32 when every coordinate is a float
  // exactly (a bisected region's dyadic ends usually are), else Float64.
  const bool floats = std::all_of(g.axis.begin(), g.axis.end(), exact_floats);
  const std::size_t points = g.points.size() / 3;
  std::string piece = "<Piece NumberOfPoints=\"" + std::to_string(points) + "\" NumberOfCells=\"" +
                      std::to_string(cells.size()) + "\">\n<Points>\n";
  piece += floats ? a.array(std::vector<float>(g.points.begin(), g.points.end()), "Points", 3)
                  : a.array(std::move(g.points), "Points", 3);
  piece += "</Points>\n<Cells>\n";
  // A hexahedron's corners less the previous one's (a neighbour, in this
  // order) are small and repeat: the delta spans a cell.
  piece += a.array(std::move(connectivity), "connectivity", 1, 8);
  std::vector<Index> offsets(cells.size());
  for (std::size_t i = 0; i < offsets.size(); ++i) offsets[i] = static_cast<Index>(8 * (i + 1));
  piece += a.array(std::move(offsets), "offsets");
  piece += a.array(std::vector<std::uint8_t>(cells.size(), 12), "types");  // VTK_HEXAHEDRON
  piece += "</Cells>\n<CellData Scalars=\"verdict\">\n";
  piece += a.array(permuted(verdict, g.order), "verdict");
  // The widths likewise: Float32 when that is each one exactly.
  std::vector<double> w = permuted(width, g.order);
  piece += exact_floats(w) ? a.array(std::vector<float>(w.begin(), w.end()), "width") : a.array(std::move(w), "width");
  if (margins) {
    // The cube's cell (the last, when there is one) has none.
    const auto at = [&](const auto& v, std::size_t cell, auto none) { return cell < v.size() ? v[cell] : none; };
    std::vector<float> margin(g.order.size());
    std::vector<std::uint8_t> binding(g.order.size());
    for (std::size_t j = 0; j < g.order.size(); ++j) {
      margin[j] = at(margins->margin, g.order[j], std::numeric_limits<float>::quiet_NaN());
      binding[j] = at(margins->binding, g.order[j], std::uint8_t{0});
    }
    // A guide needs no 24 bits: kept to 8 significant bits (bfloat16's,
    // within 1%), cut towards zero so that no sign changes and 0 stays 0;
    // in full the noise of its last bits doubled the file's compressed size
    // and time.
    for (float& x : margin) x = std::bit_cast<float>(std::bit_cast<std::uint32_t>(x) & 0xffff'0000u);
    piece += a.array(std::move(margin), "margin");
    piece += a.array(std::move(binding), "binding");
  }
  piece += "</CellData>\n</Piece>\n";
  return piece;
}

}  // namespace

BoxMargins box_margins(const Mechanism& mech, const Criteria& criteria, const PaveResult& paving) {
  std::vector<Point> centers;
  centers.reserve(paving.inner.size() + paving.boundary.size() + paving.outer.size());
  for (const std::vector<Box>* boxes : {&paving.inner, &paving.boundary, &paving.outer}) {
    for (const Box& b : *boxes) centers.push_back(mid(b));
  }
  BoxMargins out;
  out.margin.resize(centers.size());
  out.binding.resize(centers.size());
  constexpr std::size_t kBlock = 4096;
  tbb::parallel_for(std::size_t{0}, (centers.size() + kBlock - 1) / kBlock, [&](std::size_t b) {
    const std::size_t first = b * kBlock, n = std::min(kBlock, centers.size() - first);
    std::vector<PointMargins> m(n);
    point_margins(mech, std::span<const Point>(centers).subspan(first, n), criteria, m);
    for (std::size_t i = 0; i < n; ++i) {
      const PointMargins& p = m[i];
      // kBindingNames: 1 psi_min, 2 psi_max, 3 kappa, 4 joint_limit, 5 reach.
      const double least = p.margin();
      out.margin[first + i] = static_cast<float>(least);
      out.binding[first + i] = !p.in_cylinders    ? 5
                               : least == p.lower ? 1
                               : least == p.upper ? 2
                               : least == p.kappa ? 3
                                                  : 4;
    }
  });
  return out;
}

void write_paving_vtu(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height, const BoxMargins* margins) {
  const std::size_t boxes = paving.inner.size() + paving.boundary.size() + paving.outer.size();
  if (margins && (margins->margin.size() != boxes || margins->binding.size() != boxes)) {
    throw std::logic_error("paving_vtu: margins for " + std::to_string(margins->margin.size()) + " boxes of " +
                           std::to_string(boxes));
  }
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

  Appended a;
  const bool narrow = 8 * cells.size() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  std::string piece = narrow ? grid_piece<std::int32_t>(a, cells, verdict, width, margins)
                             : grid_piece<std::int64_t>(a, cells, verdict, width, margins);
  cells = {};
  const std::string data = a.finish(piece);

  std::string out = "<?xml version=\"1.0\"?>\n";
  out += comment(title.empty() ? "dexcube paving" : title);
  out += comment("verdict: 1 inner, 2 boundary, 0 outer, 3 the certified cube; width: a box's largest side");
  if (margins) {
    std::string codes;
    for (std::size_t k = 1; k < kBindingNames.size(); ++k) codes += (k > 1 ? ", " : "") + std::to_string(k) + " " + kBindingNames[k];
    out += comment("margin: the criterion's least margin at the box's centre, in double precision, to 8 significant "
                   "bits (>= 0: dextrous there); binding: which term it is,");
    out += comment(codes + " (a guide, not a proof: the verdict is the proof)");
  }
  out += std::string("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"") +
         (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian") +
         "\" header_type=\"UInt64\" compressor=\"vtkLZMADataCompressor\">\n<UnstructuredGrid>\n";
  out += piece + "</UnstructuredGrid>\n";
  out += "<AppendedData encoding=\"raw\">\n_";
  emit(out);
  emit(data);
  emit("\n</AppendedData>\n</VTKFile>\n");
}

void write_paving_vtp(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height, std::size_t max_cells) {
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
  std::string piece = "<Piece NumberOfPoints=\"" + std::to_string(s.vertices.size()) +
                      "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
                      std::to_string(s.polygons()) + "\">\n";
  // Float32 when every coordinate is a float exactly, as for the grid.
  const bool floats = exact_floats(points);
  piece += "<Points>\n" +
           (floats ? a.array(std::vector<float>(points.begin(), points.end()), "Points", 3)
                   : a.array(std::move(points), "Points", 3)) +
           "</Points>\n<Polys>\n";
  piece += a.array(std::vector<std::int32_t>(s.corners.begin(), s.corners.end()), "connectivity");
  piece += a.array(std::vector<std::int32_t>(s.starts.begin() + 1, s.starts.end()), "offsets");
  piece += "</Polys>\n<CellData Scalars=\"part\">\n" + a.array(std::move(part), "part") + "</CellData>\n</Piece>\n";
  const std::string data = a.finish(piece);

  std::string out = "<?xml version=\"1.0\"?>\n";
  out += comment(title.empty() ? "dexcube paving" : title);
  out += comment("part 1: the boundary of the union of the inner boxes, closed, oriented outwards, no T-junctions; "
                 "part 3: the certified cube");
  out += std::string("<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"") +
         (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian") +
         "\" header_type=\"UInt64\" compressor=\"vtkLZMADataCompressor\">\n<PolyData>\n";
  out += piece + "</PolyData>\n";
  out += "<AppendedData encoding=\"raw\">\n_";
  emit(out);
  emit(data);
  emit("\n</AppendedData>\n</VTKFile>\n");
}

std::string paving_vtu(const PaveResult& paving, const std::optional<CubeFigure>& cube, const std::string& title,
                       double height, const BoxMargins* margins) {
  return detail::whole([&](const Emit& e) { write_paving_vtu(e, paving, cube, title, height, margins); });
}

std::string paving_vtp(const PaveResult& paving, const std::optional<CubeFigure>& cube, const std::string& title,
                       double height, std::size_t max_cells) {
  return detail::whole([&](const Emit& e) { write_paving_vtp(e, paving, cube, title, height, max_cells); });
}

}  // namespace dexcube::scenarios::figures
