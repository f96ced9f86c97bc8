#pragma once
// The figures the commands draw: a path's snapshots (Fig. 5, 6), a shapes scenario's minimized
// shapes with their clamps and pokes (Fig. 3), before and after minimization (Fig. 4).
#include <string>

#include "output/dense_path.h"
#include "output/render_pipeline.h"

namespace defvol {

/// `count` states at even spacing along the path, numbered; earlier ones fainter (overlay) or
/// one per panel.
FigureSpec pathSnapshots(const Scenario& scenario, const Lattice& lattice, const DensePath& path,
                         const RenderOptions& options, ResampleStats* stats = nullptr);

/// Every shape of a shapes scenario minimized from its initial guess (with `before_after`, the
/// guess too, in the panel before it), with clamps over held faces and arrows onto poked masses,
/// coloured by strain. Errors when a shape does not converge.
Result<FigureSpec> shapeFigure(const Scenario& scenario, const Lattice& lattice,
                               const RenderOptions& options, bool before_after);

/// The strain colour range for shapes: the scenario's strain limit, or a round number just
/// above the largest strain when that is well below the limit (so that colours read).
double strainRange(const Scenario& scenario, double largest);

}  // namespace defvol
