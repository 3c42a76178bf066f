/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::couplingModels::oneWayCoupling

Description
    One-way coupling: the fluid moves the fibers, the fibers give the fluid
    nothing.

SourceFiles
    oneWayCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef oneWayCoupling_H
#define oneWayCoupling_H

#include "couplingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingModels
{

/*---------------------------------------------------------------------------*\
                        Class oneWayCoupling Declaration
\*---------------------------------------------------------------------------*/

class oneWayCoupling
:
    public couplingModel
{
    // Private Data

        //- Zero source and drag rate
        volVectorField::Internal source_;
        volScalarField::Internal dragRate_;


public:

    //- Runtime type information
    TypeName("oneWay");


    // Constructors

        oneWayCoupling(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual bool takesStresslet() const
        {
            return false;
        }

        virtual void clear()
        {}

        virtual void deposit
        (
            const vector&,
            const vector&,
            const scalar,
            const vector&,
            const vector&,
            const tensor&,
            const scalar
        )
        {}

        virtual void finish()
        {}

        virtual const volVectorField::Internal& momentumSource() const
        {
            return source_;
        }

        virtual const volScalarField::Internal& dragRate() const
        {
            return dragRate_;
        }

        virtual vector forceToFluid() const
        {
            return Zero;
        }

        virtual vector torqueToFluid() const
        {
            return Zero;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace couplingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
