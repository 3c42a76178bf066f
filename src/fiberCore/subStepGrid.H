/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Description
    The sub-steps of a fluid step that fibers asking for their own counts
    share (asking[c]: how many fibers ask for c sub-steps, the stiffest
    for left): each fiber solves at the largest multiple of the shared
    sub-step within its own limit. solvesOn gives the fibers' solves on n
    sub-steps; sharedSubSteps takes left, or the next multiple of the
    median fiber's count where that costs less and stays within `most`
    sub-steps (a few stiff fibers then take the finer sub-steps, the
    others each their own count, not the stiffest's). The cost of n
    sub-steps: the solves, and each sub-step's moving of all nAll fibers
    at moveCost of a solve each.

SourceFiles
    subStepGrid.C

\*---------------------------------------------------------------------------*/

#ifndef fiberCore_subStepGrid_H
#define fiberCore_subStepGrid_H

#include <vector>

namespace fiberCore
{

//- The fibers' solves on n sub-steps of the fluid step
double solvesOn(const std::vector<int>& asking, int n);

//- The shared sub-steps: left or the median count's next multiple
int sharedSubSteps
(
    const std::vector<int>& asking,
    int left,
    int most,
    double nAll,
    double moveCost
);

} // End namespace fiberCore

#endif

// ************************************************************************* //
