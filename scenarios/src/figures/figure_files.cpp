#include "figure_files.hpp"

#include <stdexcept>

namespace dexcube::scenarios::figures {

const char* flag_name(FigureFormat f) {
  switch (f) {
    case FigureFormat::Svg: return "--svg";
    case FigureFormat::Vtk: return "--vtk";
    case FigureFormat::Obj: return "--obj";
  }
  return "--svg";
}

FigureFiles::FigureFiles(const FigurePaths& paths) {
  const std::array<const std::string*, 3> p{&paths.svg, &paths.vtk, &paths.obj};
  for (std::size_t i = 0; i < 3; ++i) {
    if (p[i]->empty()) continue;
    const char* flag = flag_name(static_cast<FigureFormat>(i));
    if (*p[i] == "-") throw std::runtime_error(std::string(flag) + ": a figure needs a file name, not -");
    files_[i].emplace(*p[i], flag);
  }
}

bool FigureFiles::any() const {
  for (const auto& f : files_) {
    if (f) return true;
  }
  return false;
}

void FigureFiles::set(FigureFormat f, std::string text) {
  if (wants(f)) texts_[index(f)] = std::move(text);
}

void FigureFiles::stage() {
  for (std::size_t i = 0; i < 3; ++i) {
    if (files_[i] && !texts_[i]) {
      throw std::runtime_error(std::string(flag_name(static_cast<FigureFormat>(i))) +
                               ": this task draws no such figure");
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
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
