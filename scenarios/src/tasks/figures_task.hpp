// The figures a task draws for --svg, --vtk and --obj.
#pragma once

#include <optional>
#include <vector>

#include "../figures/figures.hpp"
#include "dexcube/largest_cube.hpp"
#include "dexcube/pave.hpp"
#include "task.hpp"

namespace dexcube::scenarios {

// Draws the paving and the cube (either may be absent) into ctx.figures:
// the x-y paving (planar) or three sections through the cube centre, or
// through the region's centre without a cube (spatial), the VTK grid and
// the OBJ surface. Without a paving, and only when a figure is asked for,
// paves task_region() at ctx.flags.figure_accuracy first, within what is
// left of task.time_limit and within task.max_memory, and returns how that
// paving ended (nullopt when it did not pave); a paving stopped by a limit
// is drawn with its unfinished boxes as boundary boxes. With a cube, the
// boundary boxes near it are then paved again at a quarter of the figure
// accuracy (figures_task.cpp, refine_near_cube), within the same limits.
struct FigurePavingEnd {
  Termination termination = Termination::Converged;  // of the paving, or of the refinement after it
  std::optional<double> accuracy_near_cube{};         // the refinement's accuracy, when it paved again
};
std::optional<FigurePavingEnd> draw_figures(const TaskContext& ctx, const PaveResult* paving,
                                            const std::optional<figures::CubeFigure>& cube);

// The sweep plot for --svg (the sweep draws no 3D figure).
void draw_sweep_figure(const TaskContext& ctx, const std::vector<figures::SweepPointFigure>& points,
                       const std::string& xlabel);

// The certified cube of a largest_cube() result with its proven upper
// bound; nullopt when none was certified (no centre).
std::optional<figures::CubeFigure> cube_figure(const LargestCubeResult& result);

// The scenario's [reference] cube, when it gives both edge and centre.
std::optional<figures::CubeFigure> reference_cube(const Scenario& scenario);

}  // namespace dexcube::scenarios
