/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberInjectionModel

Description
    Run-time selectable initial placement of the fibers, used when a run
    starts without a written cloud: a list of centres and axes, the same on
    every processor. The cloud checks the list (inside the box, clear of
    the walls, no overlaps) before it makes the fibers.

    \verbatim
        initialFibers
        {
            type    random;     // random | fromFile | none
            ...
        }
    \endverbatim

SourceFiles
    fiberInjectionModel.C

\*---------------------------------------------------------------------------*/

#ifndef fiberInjectionModel_H
#define fiberInjectionModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "fiberSubmodel.H"
#include "Pair.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberCloud;

//- Centre and axis of a fiber
typedef Pair<vector> fiberPlacement;

/*---------------------------------------------------------------------------*\
                     Class fiberInjectionModel Declaration
\*---------------------------------------------------------------------------*/

class fiberInjectionModel
:
    public fiberSubmodel
{
public:

    //- Runtime type information
    TypeName("fiberInjectionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        fiberInjectionModel,
        dictionary,
        (const dictionary& dict, const fiberCloud& cloud),
        (dict, cloud)
    );


    // Constructors

        fiberInjectionModel(const dictionary& dict, const fiberCloud& cloud);

        //- Select from the dictionary's type
        static autoPtr<fiberInjectionModel> New
        (
            const dictionary& dict,
            const fiberCloud& cloud
        );


    //- Destructor
    virtual ~fiberInjectionModel() = default;


    // Member Functions

        //- Centres and axes of all fibers (identical on every processor)
        virtual List<fiberPlacement> placements() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
