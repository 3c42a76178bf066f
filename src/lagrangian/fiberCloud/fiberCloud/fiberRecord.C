/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberRecord.H"
#include "fiberParticle.H"
#include "eigenConversion.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberRecord::fiberRecord()
:
    id(-1),
    centre(Zero),
    axis(Zero),
    U(Zero),
    omega(Zero),
    length(0),
    diameter(0)
{}


Foam::fiberRecord::fiberRecord(const fiberParticle& p)
:
    id(p.id()),
    centre(p.position()),
    axis(p.axis()),
    U(p.U()),
    omega(p.omega()),
    length(p.length()),
    diameter(p.diameter())
{}


Foam::fiberRecord::fiberRecord
(
    const label id,
    const fiberCore::bodyState& body
)
:
    id(id),
    centre(toFoam(body.centre)),
    axis(toFoam(body.axis)),
    U(toFoam(body.v)),
    omega(toFoam(body.omega)),
    length(body.length),
    diameter(body.diameter)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

fiberCore::bodyState Foam::fiberRecord::body() const
{
    return fiberCore::bodyState
    {
        toEigen(centre), toEigen(axis), toEigen(U), toEigen(omega), length,
        diameter
    };
}


fiberCore::magneticFiber Foam::fiberRecord::magnetic() const
{
    return fiberCore::magneticFiber
    {
        int(id), toEigen(centre), toEigen(axis), length, diameter
    };
}


bool Foam::fiberRecord::operator==(const fiberRecord& r) const
{
    return id == r.id && centre == r.centre && axis == r.axis && U == r.U
        && omega == r.omega && length == r.length && diameter == r.diameter;
}


bool Foam::fiberRecord::operator!=(const fiberRecord& r) const
{
    return !operator==(r);
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Istream& Foam::operator>>(Istream& is, fiberRecord& r)
{
    is  >> r.id >> r.centre >> r.axis >> r.U >> r.omega >> r.length
        >> r.diameter;
    is.check(FUNCTION_NAME);
    return is;
}


Foam::Ostream& Foam::operator<<(Ostream& os, const fiberRecord& r)
{
    os  << r.id << token::SPACE << r.centre << token::SPACE << r.axis
        << token::SPACE << r.U << token::SPACE << r.omega << token::SPACE
        << r.length << token::SPACE << r.diameter;
    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
