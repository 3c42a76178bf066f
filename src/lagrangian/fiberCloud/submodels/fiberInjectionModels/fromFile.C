/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fromFile.H"
#include "fiberCloud.H"
#include "IOdictionary.H"
#include "dictionaryKeys.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fiberInjectionModels
{
    defineTypeNameAndDebug(fromFile, 0);
    addToRunTimeSelectionTable(fiberInjectionModel, fromFile, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberInjectionModels::fromFile::fromFile
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    fiberInjectionModel(dict, cloud),
    file_(dict.getOrDefault<fileName>("file", "constant/fiberPositions"))
{
    warnUnknownKeys(dict, {"type", "file"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::fiberPlacement>
Foam::fiberInjectionModels::fromFile::placements() const
{
    const Time& runTime = cloud_.mesh().time();
    const IOdictionary positions
    (
        IOobject
        (
            file_.name(),
            file_.path(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    return positions.get<List<fiberPlacement>>("fibers");
}


// ************************************************************************* //
