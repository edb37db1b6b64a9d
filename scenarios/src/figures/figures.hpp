// Pictures of what was proven: SVG pavings and cubes, sweep plots, and 3D
// meshes (VTK for ParaView, Wavefront OBJ). Every writer is a pure function
// from results to the file's text; the command writes the text atomically
// (figure_files.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dexcube/box.hpp"
#include "dexcube/models/machine.hpp"
#include "dexcube/pave.hpp"

namespace dexcube::scenarios {
struct Scenario;
}

namespace dexcube::scenarios::figures {

// Leg i's cylinder (models/machine.hpp): for drawing only.
using Cylinder = LegCylinder;

// A cube (dimension 3) or square (dimension 2) to draw: the certified one,
// with the proven upper bound on the edge, or a reference (the paper's).
struct CubeFigure {
  Point center{};
  double edge = 0.0;
  std::optional<double> edge_upper{};
  // What limits the cube: the witness nearest the centre, a point proven
  // outside W (LargestCubeResult::binding_point), and the constraint it
  // violates in the paper's symbols ("ψ₃ > ψmax"; empty when not known).
  std::optional<Point> binding{};
  std::string binding_constraint{};
};

// What every paving figure says about the machine.
struct FigureInfo {
  std::string title;                // e.g. "uranesx: dextrous workspace, psi in [0.5, 2]"
  std::string subtitle;             // e.g. "paving accuracy 0.02; square edge in [0.51, 0.511]"
  std::vector<Cylinder> cylinders;  // drawn as their traces
  std::string unit;                 // of the axes: "mm", or empty for normalized lengths
  // The actuator limits' name in the legend, as the solver reports a
  // binding one: "rho_limit" (linear actuators) or "theta_limit".
  std::string joint_limit = "rho_limit";
};

// The title and cylinders of a loaded scenario.
FigureInfo figure_info(const Scenario& scenario);

// What a paving figure's panels show (--view): the hull of the inner and
// boundary boxes, so that a small workspace in a large region is not a
// speck, or the whole paved region as paved.
enum class View { Workspace, Region };

struct PavingSvgOptions {
  View view = View::Workspace;
  // Merge boxes of one kind that share a whole face into larger rectangles.
  bool merge = true;
  // More rectangles than this (after merging) in one panel: rasterise that
  // panel onto its pixel grid (one rectangle per run of pixels of a kind).
  std::size_t max_rects = 40'000;
  double plot_size = 640.0;  // pixels, the longer side of a panel
  // sections_svg(): per axis, the plane normal to it chosen by the user
  // (--section), in place of section_planes()' choice.
  std::array<std::optional<double>, 3> section_at{};
  // The names of the criteria whose own verdict over a boundary box is not
  // Inside (CriterionVerifier's names): each boundary box drawn is
  // coloured by them. Empty function: boundary boxes in one colour.
  std::function<std::vector<std::string>(const Box&)> undecided_by{};
};

// Planar machine: the x-y paving (outer, inner and boundary boxes in three
// colours), the cylinder circles, the square and its centre, the reference
// square dashed, axes, legend and title.
std::string paving_svg(const PaveResult& paving, const FigureInfo& info,
                       const std::optional<CubeFigure>& cube,
                       const std::optional<CubeFigure>& reference = std::nullopt,
                       const PavingSvgOptions& options = {});

// The coordinates of the three section planes (x, y, z) that show what
// limits `cube`: through its binding point, moved onto the cube's nearest
// face where the point lies beyond it (so every section cuts the cube and
// holds the contact, the point at most the gap off the plane); without a
// cube or a binding point, through `center`.
Point section_planes(const Point& center, const std::optional<CubeFigure>& cube);

// Spatial machine: three sections side by side, x-y at z = t_z, y-z at
// x = t_x and x-z at y = t_y with t = section_planes(center, cube). A section holds
// the boxes whose closed-open range [inf, sup) along the normal contains the
// plane (so neighbours sharing the plane are not drawn twice), the cube's
// and reference's squares, and the cylinder traces (circles, ellipses or
// pairs of lines).
std::string sections_svg(const PaveResult& paving, const FigureInfo& info, const Point& center,
                         const std::optional<CubeFigure>& cube,
                         const std::optional<CubeFigure>& reference = std::nullopt,
                         const PavingSvgOptions& options = {});

struct SweepPointFigure {
  double x = 0.0;                   // the swept value (or offset) as plotted
  double edge = 0.0;                // certified edge
  double edge_upper = 0.0;          // proven upper bound
  std::optional<double> paper{};    // the paper's edge at this point
};

// Two panels over the swept value: the certified edges (dots, each labelled
// with its bracket) against the paper's (rings), and below it the proven
// bracket width edge_upper - edge (bars), each with its own y axis.
std::string sweep_svg(const std::vector<SweepPointFigure>& points, const std::string& title,
                      const std::string& xlabel, const std::string& ylabel = "edge");

// A 2-D design map: the grid of (x, y) designs, each cell coloured by its
// certified edge.
struct MapFigure {
  std::string title;
  std::string xlabel, ylabel, value_label;  // axes and colour bar, with their units
  std::vector<double> xs, ys;               // the designs along each axis, ascending
  // Per design, x slowest (cell ix * ys.size() + iy): the certified edge
  // and proven bound, absent for a design not solved (an interrupted map).
  std::vector<std::optional<double>> edge;
  std::vector<double> edge_upper;
  std::vector<bool> converged;              // false: drawn hatched, its bracket is wider than asked
  std::optional<std::size_t> best;          // the cell marked as the optimum
  std::string best_label;                   // what the figure says of it
};

// Cells bounded halfway between neighbouring designs, a colour bar with
// ticks, the optimum ringed and labelled with its edge; designs not
// solved are grey, designs whose search did not converge are hatched.
std::string map_svg(const MapFigure& map);

// One machine of a comparison: its paving and certified cube.
struct ComparePanel {
  std::string title;
  const PaveResult* paving = nullptr;
  int dimension = 3;
  std::optional<CubeFigure> cube{};
  std::vector<Cylinder> cylinders{};
  std::string unit{};
};

// The machines side by side at one scale (the same data window in every
// panel): the x-y section through the cube's centre (a planar machine's
// whole x-y paving), inner and boundary boxes, the cube's square and the
// cylinders along z.
std::string compare_svg(const std::vector<ComparePanel>& panels, const std::string& title);

// A comparison over a parameter: one series a machine, its certified
// bracket [lo, hi] of a row (edge / L) at each swept value as a bar from
// lo (a dot) to hi; absent where the machine had no cube.
struct CompareSweepSeries {
  std::string name;
  std::vector<std::optional<std::array<double, 2>>> brackets;
};
std::string compare_sweep_svg(const std::vector<double>& xs, const std::vector<CompareSweepSeries>& series,
                              const std::string& title, const std::string& xlabel, const std::string& ylabel);

// The 3D writers below return their file whole; each write_paving_*()
// twin passes it to emit in parts, in order, as it makes them (the command
// streams them to the file, so no file is held whole: FigureFiles::stream).
using Emit = std::function<void(std::string_view)>;

// VTK legacy ASCII unstructured grid: every inner and boundary box as a
// hexahedron (shared corners written once), then the cube, with the cell
// field "kind": 1 inner, 2 boundary, 3 cube. A planar paving (dimension 2)
// is extruded to z in [0, height]; height <= 0 means the cube's edge, or a
// tenth of the paving's larger width when there is no cube.
std::string paving_vtk(const PaveResult& paving, const std::optional<CubeFigure>& cube,
                       const std::string& title, double height = 0.0);
void write_paving_vtk(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height = 0.0);

// VTK XML unstructured grid (.vtu, binary appended data compressed with
// LZMA, vtkLZMADataCompressor): every inner, boundary and outer box and the
// cube as a hexahedron, in the order of their lowest corner (shared corners
// written once), with the cell fields "verdict" (1 inner, 2 boundary,
// 0 outer, 3 cube) and "width" (a box's largest side, the cube's edge).
// Coordinates and widths are exact: Float32 only when every value is a
// float exactly, else Float64. Planar pavings are extruded as for paving_vtk().
//
// With `margins`, two more cell fields from the criterion at each box's
// centre in double precision: "margin" (PointMargins::margin() to 8
// significant bits, cut towards zero; >= 0 where the centre is dextrous)
// and "binding" (which term of it is least, a code
// of kBindingNames). They are a guide for looking at the file, not a proof:
// the verdict is the proof. The cube's cell has margin NaN, binding 0.
struct BoxMargins {
  // Per box of the paving, inner then boundary then outer, as PaveResult
  // holds them.
  std::vector<float> margin;
  std::vector<std::uint8_t> binding;
};
// The criterion at the centre of each box of `paving`, on every core.
BoxMargins box_margins(const Mechanism& mech, const Criteria& criteria, const PaveResult& paving);
inline constexpr std::array<const char*, 6> kBindingNames{"none", "psi_min", "psi_max", "kappa", "joint_limit",
                                                          "reach"};
std::string paving_vtu(const PaveResult& paving, const std::optional<CubeFigure>& cube,
                       const std::string& title, double height = 0.0, const BoxMargins* margins = nullptr);
void write_paving_vtu(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height = 0.0, const BoxMargins* margins = nullptr);

// VTK XML polygon data (.vtp, binary, LZMA): the inner surface as
// paving_obj() writes it (cell field "part" 1) and the cube's six faces
// ("part" 3), the coordinates exact: Float32 when every one is a float
// exactly, else Float64 (the boxes' own doubles).
std::string paving_vtp(const PaveResult& paving, const std::optional<CubeFigure>& cube,
                       const std::string& title, double height = 0.0,
                       std::size_t max_cells = 64'000'000);
void write_paving_vtp(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height = 0.0, std::size_t max_cells = 64'000'000);

// Wavefront OBJ with two objects: "cube" (when there is one), and
// "inner_union", the boundary of the union of the inner boxes as
// union_surface() builds it (inner_surface.hpp): closed, oriented outwards,
// coplanar faces merged into rectangles whose edges pass through every
// vertex on them (polygons of 4 or more corners, no T-junctions), the
// boxes' coordinates written exactly (%.17g). Planar pavings are extruded
// as for paving_vtk(). Throws std::runtime_error when one plane's grid of
// face endpoints would exceed max_cells.
std::string paving_obj(const PaveResult& paving, const std::optional<CubeFigure>& cube,
                       const std::string& title, double height = 0.0,
                       std::size_t max_cells = 64'000'000);
void write_paving_obj(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height = 0.0, std::size_t max_cells = 64'000'000);

// The same inner surface as binary little-endian PLY (doubles, int32
// indices; the corner count a uchar, or a uint when a polygon has more than
// 255 corners), without the cube.
std::string paving_ply(const PaveResult& paving, const std::optional<CubeFigure>& cube,
                       const std::string& title, double height = 0.0,
                       std::size_t max_cells = 64'000'000);
void write_paving_ply(const Emit& emit, const PaveResult& paving, const std::optional<CubeFigure>& cube,
                      const std::string& title, double height = 0.0, std::size_t max_cells = 64'000'000);

}  // namespace dexcube::scenarios::figures
