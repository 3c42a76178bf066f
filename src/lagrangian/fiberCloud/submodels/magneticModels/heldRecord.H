/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::heldRecord

Description
    A fiber's pole action (fiberCore::poleAction) as processors exchange
    it: the held pole pairs of a fiber that changes processor within the
    step, and the reaction of the pairs another processor evaluated. Its
    id and the action's numbers in a list.

SourceFiles
    heldRecord.C

\*---------------------------------------------------------------------------*/

#ifndef heldRecord_H
#define heldRecord_H

#include "periodicPoleSum.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class heldRecord Declaration
\*---------------------------------------------------------------------------*/

struct heldRecord
{
    //- Force, torque, stress, the two wall forces, stiffness, evaluations
    static constexpr label size = 3 + 3 + 9 + 6 + 2;

    label id;
    FixedList<scalar, size> values;

    heldRecord();

    heldRecord(const label id, const fiberCore::poleAction& action);

    //- The action again
    fiberCore::poleAction action() const;

    bool operator==(const heldRecord& r) const
    {
        return id == r.id && values == r.values;
    }

    bool operator!=(const heldRecord& r) const
    {
        return !operator==(r);
    }
};


Istream& operator>>(Istream& is, heldRecord& r);
Ostream& operator<<(Ostream& os, const heldRecord& r);

//- Plain data: lists of records stream as blocks of bytes
template<>
struct is_contiguous<heldRecord> : std::true_type {};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
