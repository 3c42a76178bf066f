/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberInjectionModels::noInjection

Description
    No fibers placed: the cloud starts empty unless a written cloud is read.

SourceFiles
    noInjection.C

\*---------------------------------------------------------------------------*/

#ifndef noInjection_H
#define noInjection_H

#include "fiberInjectionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fiberInjectionModels
{

/*---------------------------------------------------------------------------*\
                         Class noInjection Declaration
\*---------------------------------------------------------------------------*/

class noInjection
:
    public fiberInjectionModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noInjection(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual List<fiberPlacement> placements() const
        {
            return List<fiberPlacement>();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fiberInjectionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
