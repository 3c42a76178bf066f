/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberInjectionModels::fromFile

Description
    Fibers from a list of (centre axis) pairs in a dictionary file of the
    case (default constant/fiberPositions):
    \verbatim
        fibers
        (
            ((5e-4 5e-4 5e-4) (1 0 0))
            ((2e-4 7e-4 4e-4) (0 0.6 0.8))
        );
    \endverbatim

    \verbatim
        initialFibers
        {
            type    fromFile;
            file    "constant/fiberPositions";
        }
    \endverbatim

SourceFiles
    fromFile.C

\*---------------------------------------------------------------------------*/

#ifndef fromFile_H
#define fromFile_H

#include "fiberInjectionModel.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fiberInjectionModels
{

/*---------------------------------------------------------------------------*\
                          Class fromFile Declaration
\*---------------------------------------------------------------------------*/

class fromFile
:
    public fiberInjectionModel
{
    // Private Data

        //- The file, relative to the case
        fileName file_;


public:

    //- Runtime type information
    TypeName("fromFile");


    // Constructors

        fromFile(const dictionary& dict, const fiberCloud& cloud);


    // Member Functions

        virtual List<fiberPlacement> placements() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fiberInjectionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
