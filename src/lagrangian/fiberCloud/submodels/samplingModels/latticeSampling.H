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
    the two-way deposition, and for the same fluid field the same to the
    last bit in serial and parallel: once a fluid step each processor
    fetches the values of every lattice cell it maps (latticeOwners: its
    own and a halo of 1 + ceil(D/h) cells around them, which holds every
    stencil) from the processors owning them, and samples at the sub-steps
    without exchanging.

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

        //- u and grad(u) of each lattice cell this processor maps, by its
        //  offset in the block (latticeOwners), as 12 numbers
        List<FixedList<scalar, 12>> mapped_;

        //- Time step mapped_ was filled in (the fluid is frozen over the
        //  cloud's sub-steps)
        label timeIndex_;

        //- Per processor: the local cells here of the cells it maps that
        //  this processor owns, in the order it asked for them
        List<DynamicList<label>> asked_;

        //- Per processor: the offsets in this processor's block of the
        //  cells it owns that this one maps, in the order they were asked
        List<DynamicList<label>> asking_;


    // Private Member Functions

        //- Values of a mapped lattice cell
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
