/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "interpolationSampling.H"
#include "fiberCloud.H"
#include "fvcGrad.H"
#include "dictionaryKeys.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace samplingModels
{
    defineTypeNameAndDebug(interpolationSampling, 0);
    addToRunTimeSelectionTable
    (
        samplingModel,
        interpolationSampling,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::samplingModels::interpolationSampling::interpolationSampling
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    samplingModel(dict, cloud),
    UScheme_(dict.get<word>("U")),
    gradUScheme_(dict.get<word>("gradU")),
    timeIndex_(-1)
{
    warnUnknownKeys(dict, {"type", "U", "gradU"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::samplingModels::interpolationSampling::update
(
    const volVectorField& U
)
{
    if (U.time().timeIndex() == timeIndex_)
    {
        return;
    }
    timeIndex_ = U.time().timeIndex();
    gradUInterp_.clear();
    gradU_.reset(new volTensorField(fvc::grad(U)));
    UInterp_ = interpolation<vector>::New(UScheme_, U);
    gradUInterp_ = interpolation<tensor>::New(gradUScheme_, gradU_());
}


fiberCore::localFlow Foam::samplingModels::interpolationSampling::sample
(
    const fiberParticle& p
) const
{
    const tetIndices tetIs = p.currentTetIndices();
    return flow
    (
        UInterp_->interpolate(p.coordinates(), tetIs),
        gradUInterp_->interpolate(p.coordinates(), tetIs)
    );
}


// ************************************************************************* //
