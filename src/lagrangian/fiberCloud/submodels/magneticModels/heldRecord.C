/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "heldRecord.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::heldRecord::heldRecord()
:
    id(-1),
    values(Zero)
{}


Foam::heldRecord::heldRecord
(
    const label id,
    const fiberCore::poleAction& action
)
:
    id(id)
{
    scalar* v = values.begin();
    const auto put = [&v](const double* x, const label n)
    {
        v = std::copy(x, x + n, v);
    };
    put(action.force.data(), 3);
    put(action.torque.data(), 3);
    put(action.stress.data(), 9);
    put(action.wallForces[0].data(), 3);
    put(action.wallForces[1].data(), 3);
    *v++ = action.stiffness;
    *v++ = scalar(action.evaluations);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::poleAction Foam::heldRecord::action() const
{
    fiberCore::poleAction a(fiberCore::poleAction::zero());
    const scalar* v = values.cbegin();
    const auto take = [&v](double* x, const label n)
    {
        std::copy(v, v + n, x);
        v += n;
    };
    take(a.force.data(), 3);
    take(a.torque.data(), 3);
    take(a.stress.data(), 9);
    take(a.wallForces[0].data(), 3);
    take(a.wallForces[1].data(), 3);
    a.stiffness = *v++;
    a.evaluations = long(*v++);
    return a;
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Istream& Foam::operator>>(Istream& is, heldRecord& r)
{
    is  >> r.id >> r.values;
    is.check(FUNCTION_NAME);
    return is;
}


Foam::Ostream& Foam::operator<<(Ostream& os, const heldRecord& r)
{
    os  << r.id << token::SPACE << r.values;
    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
