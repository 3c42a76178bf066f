/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::samplingModel

Description
    Run-time selectable sampling of the fluid at the fiber centres: velocity
    u, rotation Omega = curl(u)/2 and strain rate E = sym(grad u).
    update() prepares a time step's fields (and any parallel exchange);
    sample() then gives the flow at one fiber.

    \verbatim
        sampling
        {
            type    lattice;    // lattice | interpolation
        }
    \endverbatim

SourceFiles
    samplingModel.C

\*---------------------------------------------------------------------------*/

#ifndef samplingModel_H
#define samplingModel_H

#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "fiberSubmodel.H"
#include "spheroidDrag.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;
class fiberParticle;

/*---------------------------------------------------------------------------*\
                        Class samplingModel Declaration
\*---------------------------------------------------------------------------*/

class samplingModel
:
    public fiberSubmodel
{
protected:

    // Protected Member Functions

        //- Omega and E from u and G = grad(u), G_ij = d u_j/d x_i
        static fiberCore::localFlow flow(const vector& u, const tensor& G);


public:

    //- Runtime type information
    TypeName("samplingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        samplingModel,
        dictionary,
        (const dictionary& dict, const fiberCloud& cloud),
        (dict, cloud)
    );


    // Constructors

        samplingModel(const dictionary& dict, const fiberCloud& cloud);

        //- Select from the dictionary's type
        static autoPtr<samplingModel> New
        (
            const dictionary& dict,
            const fiberCloud& cloud
        );


    //- Destructor
    virtual ~samplingModel() = default;


    // Member Functions

        //- Prepare the step's sampling of U
        virtual void update(const volVectorField& U) = 0;

        //- The flow at a fiber's centre
        virtual fiberCore::localFlow sample(const fiberParticle& p) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
