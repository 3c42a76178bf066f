/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "samplingModel.H"
#include "eigenConversion.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineFiberSubmodel(samplingModel)
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

fiberCore::localFlow Foam::samplingModel::flow(const vector& u, const tensor& G)
{
    fiberCore::localFlow flow;
    flow.u = toEigen(u);
    flow.Omega = 0.5*Eigen::Vector3d
    (
        G.yz() - G.zy(),
        G.zx() - G.xz(),
        G.xy() - G.yx()
    );
    const Eigen::Matrix3d M(toEigen(G));
    flow.E = 0.5*(M + M.transpose());
    return flow;
}


// ************************************************************************* //
