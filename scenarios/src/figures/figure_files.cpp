#include "figure_files.hpp"
#include "png.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace dexcube::scenarios::figures {

namespace {

// ".svg" for --svg: the extension a file of that format carries.
const char* extension_of(FigureFormat f) {
  switch (f) {
    case FigureFormat::Svg: return ".svg";
    case FigureFormat::Vtk: return ".vtk";  // the legacy VTK format (mesh.cpp)
    case FigureFormat::Obj: return ".obj";
    case FigureFormat::Png: return ".png";
  }
  return ".svg";
}

// The last extension of the file name, lower-cased ("" for none, or for a
// name such as ".svg" or "a." that is all stem or all dot).
std::string extension(const std::string& path) {
  const std::string name = path.substr(path.find_last_of('/') + 1);
  const auto dot = name.find_last_of('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == name.size()) return "";
  std::string ext = name.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// A figure is written in one format whatever its name says: a name whose
// extension promises another (--svg out.png) is refused, before any file
// is made. A name without an extension, and a device or a pipe
// (/dev/stdout), are taken as they are.
void check_extension(const std::string& path, FigureFormat f) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return;
  const std::string ext = extension(path);
  if (ext.empty() || ext == extension_of(f)) return;
  if (f == FigureFormat::Vtk && (ext == ".vtu" || ext == ".vtp")) return;  // VTK XML (vtu.cpp, vtp.cpp)
  if (f == FigureFormat::Obj && ext == ".ply") return;                    // the same surface as PLY (mesh.cpp)
  throw std::runtime_error(std::string(flag_name(f)) + " " + path + ": writes " +
                           (f == FigureFormat::Svg   ? "SVG"
                            : f == FigureFormat::Vtk ? "a legacy VTK file (.vtk) or VTK XML (.vtu grid, .vtp surfaces)"
                            : f == FigureFormat::Png ? "PNG"
                                                     : "Wavefront OBJ (.obj) or PLY (.ply)") +
                           ", so the file name must end in " +
                           (f == FigureFormat::Vtk   ? std::string(".vtk, .vtu or .vtp")
                            : f == FigureFormat::Obj ? std::string(".obj or .ply")
                                                     : extension_of(f)) +
                           ", not " + ext +
                           " (dexcube converts to no other format)");
}

}  // namespace

const char* flag_name(FigureFormat f) {
  switch (f) {
    case FigureFormat::Svg: return "--svg";
    case FigureFormat::Vtk: return "--vtk";
    case FigureFormat::Obj: return "--obj";
    case FigureFormat::Png: return "--png";
  }
  return "--svg";
}

FigureFiles::FigureFiles(const FigurePaths& paths) {
  const std::array<const std::string*, 4> p{&paths.svg, &paths.vtk, &paths.obj, &paths.png};
  for (std::size_t i = 0; i < 4; ++i) {
    if (p[i]->empty()) continue;
    const char* flag = flag_name(static_cast<FigureFormat>(i));
    if (*p[i] == "-") throw std::runtime_error(std::string(flag) + ": a figure needs a file name, not -");
    check_extension(*p[i], static_cast<FigureFormat>(i));
  }
  vtk_ = extension(paths.vtk) == ".vtu"   ? VtkFile::Grid
         : extension(paths.vtk) == ".vtp" ? VtkFile::Surfaces
                                          : VtkFile::Legacy;
  ply_ = extension(paths.obj) == ".ply";
  for (std::size_t i = 0; i < 4; ++i) {
    if (!p[i]->empty()) files_[i].emplace(*p[i], flag_name(static_cast<FigureFormat>(i)));
  }
}

bool FigureFiles::any() const {
  for (const auto& f : files_) {
    if (f) return true;
  }
  return false;
}

void FigureFiles::set(FigureFormat f, std::string text) {
  if (f == FigureFormat::Svg && files_[index(FigureFormat::Png)]) texts_[index(FigureFormat::Png)] = svg_to_png(text);
  if (files_[index(f)]) texts_[index(f)] = std::move(text);
}

void FigureFiles::stream(FigureFormat f, const std::function<void(const Emit&)>& write) {
  if (f == FigureFormat::Svg) throw std::logic_error("FigureFiles::stream: an SVG is set whole (--png draws from it)");
  if (!files_[index(f)]) return;
  OutputFile& file = *files_[index(f)];
  write([&file](std::string_view part) { file.append(part); });
  texts_[index(f)] = std::string();
}

void FigureFiles::stage() {
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (files_[i] && !texts_[i]) {
      throw std::runtime_error(std::string(flag_name(static_cast<FigureFormat>(i))) +
                               ": this task draws no such figure");
    }
  }
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (files_[i]) files_[i]->stage(*texts_[i]);
  }
}

std::vector<OutputFile*> FigureFiles::outputs() {
  std::vector<OutputFile*> out;
  for (auto& f : files_) {
    if (f) out.push_back(&*f);
  }
  return out;
}

}  // namespace dexcube::scenarios::figures
