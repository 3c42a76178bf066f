/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::samplingModels::latticeSampling

Description
    Sampling on the shear box's lattice with the deposition kernel's own
    weights (cloud-in-cell over the cell centres, linear extrapolation next
    to the walls): u and fvc::grad(U) at a fiber centre are the weighted
    sums of the 8 cells around it. Exact for linear fields, the adjoint of
    the two-way deposition, and bit-identical in serial and parallel: the
    values of stencil cells on other processors are fetched each step.

    \verbatim
        sampling
        {
            type    lattice;
        }
    \endverbatim

SourceFiles
    latticeSampling.C

\*---------------------------------------------------------------------------*/

#ifndef latticeSampling_H
#define latticeSampling_H

#include "samplingModel.H"
#include "boxKernel.H"
#include "HashTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace samplingModels
{

/*---------------------------------------------------------------------------*\
                       Class latticeSampling Declaration
\*---------------------------------------------------------------------------*/

class latticeSampling
:
    public samplingModel
{
    // Private Data

        fiberCore::boxKernel kernel_;

        //- u and grad(u) of each local cell, as 12 numbers
        List<FixedList<scalar, 12>> local_;

        //- Time step local_ was filled in (the fluid is frozen over the
        //  cloud's sub-steps)
        label timeIndex_;

        //- The same for the stencil cells of other processors, by lattice
        //  index, fetched as this time step's sub-steps ask for them
        HashTable<FixedList<scalar, 12>, label, Hash<label>> remote_;


    // Private Member Functions

        //- Values of a lattice cell: local or fetched
        const FixedList<scalar, 12>& values(const std::array<int, 3>& ijk)
            const;


public:

    //- Runtime type information
    TypeName("lattice");


    // Constructors

        latticeSampling(const dictionary& dict, const fiberCloud& cloud);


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
