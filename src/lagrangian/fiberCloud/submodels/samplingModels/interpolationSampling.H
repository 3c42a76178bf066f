/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::samplingModels::interpolationSampling

Description
    Sampling with OpenFOAM's run-time selected interpolation of U and of
    fvc::grad(U) (cellPoint: linear in the cell's tets, using the wall
    values). Its point values at cyclic-processor corners are not the
    serial ones to round-off, so parallel runs drift from serial ones where
    the flow is not linear.

    \verbatim
        sampling
        {
            type    interpolation;
            U       cellPoint;
            gradU   cellPoint;
        }
    \endverbatim

SourceFiles
    interpolationSampling.C

\*---------------------------------------------------------------------------*/

#ifndef interpolationSampling_H
#define interpolationSampling_H

#include "samplingModel.H"
#include "interpolation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace samplingModels
{

/*---------------------------------------------------------------------------*\
                     Class interpolationSampling Declaration
\*---------------------------------------------------------------------------*/

class interpolationSampling
:
    public samplingModel
{
    // Private Data

        const word UScheme_;
        const word gradUScheme_;

        autoPtr<volTensorField> gradU_;
        autoPtr<interpolation<vector>> UInterp_;
        autoPtr<interpolation<tensor>> gradUInterp_;

        //- Time step the interpolators were built in (the fluid is frozen
        //  over the cloud's sub-steps)
        label timeIndex_;


public:

    //- Runtime type information
    TypeName("interpolation");


    // Constructors

        interpolationSampling(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual void update(const volVectorField& U);

        virtual fiberCore::localFlow sample(const fiberParticle& p) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace samplingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
