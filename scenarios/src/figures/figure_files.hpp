// Where --svg, --vtk and --obj write. Like the JSON result (OutputFile),
// each figure gets a temporary file beside its destination before the run
// (so an unwritable directory fails early) and is renamed into place only
// when the run succeeded and the figure was drawn.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dexcube/scenarios/output_file.hpp"

namespace dexcube::scenarios::figures {

// Png is the Svg figure rendered (png.cpp): a figure writer sets only Svg.
enum class FigureFormat { Svg = 0, Vtk = 1, Obj = 2, Png = 3 };

const char* flag_name(FigureFormat f);  // "--svg", "--vtk", "--obj", "--png"

struct FigurePaths {
  std::string svg, vtk, obj, png;  // empty: not asked
};

class FigureFiles {
 public:
  // Throws std::runtime_error naming the flag when a file cannot be created
  // or the path is "-" (figures are files, not standard output).
  explicit FigureFiles(const FigurePaths& paths);

  // Svg is wanted for --png too: the PNG is drawn from the SVG text.
  bool wants(FigureFormat f) const {
    return files_[index(f)].has_value() || (f == FigureFormat::Svg && files_[index(FigureFormat::Png)]);
  }
  bool any() const;
  // --vtk FILE.vtu asks for the VTK XML grid of boxes, FILE.vtp for the VTK
  // XML surfaces (the cube and the inner union); any other name for the
  // legacy format.
  enum class VtkFile { Legacy, Grid, Surfaces };
  VtkFile vtk_file() const { return vtk_; }
  // --obj FILE.ply asks for the inner surface as PLY; any other name for OBJ.
  bool ply() const { return ply_; }
  void set(FigureFormat f, std::string text);
  // A figure written as it is made: write(emit) calls emit with each part
  // of the file in order, and each part goes straight to the temporary
  // file (OutputFile::append), so the whole file is never held in memory.
  // Not for Svg (the PNG is drawn from the whole SVG).
  using Emit = std::function<void(std::string_view)>;
  void stream(FigureFormat f, const std::function<void(const Emit&)>& write);
  // Writes every figure's temporary file (OutputFile::stage); throws
  // std::runtime_error, before writing any, when one that was asked for
  // was not drawn.
  void stage();
  // The figures' files, to publish once every output is staged.
  std::vector<OutputFile*> outputs();

 private:
  static std::size_t index(FigureFormat f) { return static_cast<std::size_t>(f); }
  std::array<std::optional<OutputFile>, 4> files_;
  std::array<std::optional<std::string>, 4> texts_;  // streamed: the empty last part
  VtkFile vtk_ = VtkFile::Legacy;
  bool ply_ = false;
};

}  // namespace dexcube::scenarios::figures
