// The boxes of a paving as the 3D writers draw them (mesh.cpp, vtu.cpp):
// axis-aligned blocks, a planar paving's squares extruded along z.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "figures.hpp"

namespace dexcube::scenarios::figures::detail {

using Corner = std::array<double, 3>;
// An axis-aligned box as lower and upper corners.
struct Block {
  Corner lo, hi;
};

// The z extent of an extruded planar paving: `height` when > 0, else the
// cube's edge, else a tenth of the paving's larger width.
double extrusion_height(const PaveResult& p, const std::optional<CubeFigure>& cube, double height);
Block block(const Box& b, int dim, double height);
Block cube_block(const CubeFigure& c, int dim);

// A file's text as a writer makes it, passed to emit in parts of about
// kFlush bytes (or as append_lines() formats them), in order.
class Parts {
 public:
  explicit Parts(const Emit& emit) : emit_(emit) {}
  Parts& operator+=(std::string_view s) {
    buffer_ += s;
    if (buffer_.size() >= kFlush) flush();
    return *this;
  }
  // Passes on what is kept, then `part` itself.
  void emit(std::string_view part) {
    flush();
    emit_(part);
  }
  void flush() {
    if (!buffer_.empty()) emit_(buffer_), buffer_.clear();
  }

 private:
  static constexpr std::size_t kFlush = std::size_t{1} << 20;
  const Emit& emit_;
  std::string buffer_;
};

// The whole file a write_paving_*() writer emits, as one text.
template <class Write>
std::string whole(const Write& write) {
  std::string text;
  write([&text](std::string_view part) { text.append(part); });
  return text;
}

}  // namespace dexcube::scenarios::figures::detail
