/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "randomPlacement.H"
#include "fiberCloud.H"
#include "fiberPacking.H"
#include "Random.H"
#include "dictionaryKeys.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fiberInjectionModels
{
    defineTypeNameAndDebug(randomPlacement, 0);
    addToRunTimeSelectionTable
    (
        fiberInjectionModel,
        randomPlacement,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberInjectionModels::randomPlacement::randomPlacement
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    fiberInjectionModel(dict, cloud),
    dict_(dict),
    number_(0),
    seed_(dict.getOrDefault<label>("seed", 1)),
    maxAttempts_(dict.getOrDefault<label>("maxAttempts", 1000)),
    axis_(Zero)
{
    warnUnknownKeys
    (
        dict,
        {"type", "number", "volumeFraction", "seed", "maxAttempts", "axis"}
    );
    const bool byNumber = dict.found("number");
    const bool byFraction = dict.found("volumeFraction");
    if (byNumber == byFraction)
    {
        FatalIOErrorInFunction(dict)
            << "give exactly one of 'number' (a count) or 'volumeFraction'"
            << " (of the box volume)" << exit(FatalIOError);
    }
    if (byNumber)
    {
        number_ = dict.get<label>("number");
    }
    else
    {
        const scalar phi = dict.get<scalar>("volumeFraction");
        if (phi <= 0 || phi >= 0.5)
        {
            FatalIOErrorInFunction(dict)
                << "volumeFraction " << phi << " is outside (0, 0.5)"
                << exit(FatalIOError);
        }
        const vector& L = cloud.box().L();
        const scalar l = cloud.fiberLength(), D = cloud.fiberDiameter();
        number_ = label(std::round(phi*L.x()*L.y()*L.z()/(M_PI*D*D*l/4)));
    }
    if (number_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "number " << number_ << " of fibers is negative"
            << exit(FatalIOError);
    }

    // 'isotropic' (the default) or a vector, told apart by their tokens
    if (dict.found("axis"))
    {
        const ITstream& is = dict.lookup("axis");
        const bool isotropic = is.size() == 1 && is[0].isWord()
            && is[0].wordToken() == "isotropic";
        const bool isVector = is.size() == 5
            && is[0] == token::BEGIN_LIST && is[4] == token::END_LIST
            && is[1].isNumber() && is[2].isNumber() && is[3].isNumber();
        if (isVector)
        {
            axis_ = dict.get<vector>("axis");
        }
        if (!isotropic && mag(axis_) == 0)
        {
            FatalIOErrorInFunction(dict)
                << "axis " << is.toString().c_str() << " is not one of:"
                << " isotropic (the default), a non-zero vector such as"
                << " (1 0 0)"
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::fiberPlacement>
Foam::fiberInjectionModels::randomPlacement::placements() const
{
    const shearBox& box = cloud_.box();
    fiberPacking packing(box, cloud_.fiberLength(), cloud_.fiberDiameter());
    Random rnd(seed_);

    for (label fiberi = 0; fiberi < number_; ++fiberi)
    {
        label attempt = 0;
        for (; attempt < maxAttempts_; ++attempt)
        {
            const vector centre
            (
                box.origin() + cmptMultiply(rnd.sample01<vector>(), box.L())
            );
            vector axis(axis_);
            while (mag(axis_) == 0 && (mag(axis) < 1e-3 || mag(axis) > 1))
            {
                // Isotropic: uniform in the unit ball, then normalised
                axis = 2*rnd.sample01<vector>() - vector::one;
            }
            const fiberPlacement p(centre, axis/mag(axis));
            if (packing.wallClearance(p) >= 0 && packing.overlapping(p) < 0)
            {
                packing.add(p);
                break;
            }
        }
        if (attempt == maxAttempts_)
        {
            FatalIOErrorInFunction(dict_)
                << "placed only " << fiberi << " of " << number_
                << " fibers without overlap in " << maxAttempts_
                << " attempts for the next: lower 'number' or"
                << " 'volumeFraction', or raise 'maxAttempts'"
                << exit(FatalIOError);
        }
    }
    return List<fiberPlacement>(packing.placed());
}


// ************************************************************************* //
