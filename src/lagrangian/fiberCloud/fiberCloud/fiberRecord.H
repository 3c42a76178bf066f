/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

Class
    Foam::fiberRecord

Description
    A fiber's state as processors exchange it (the contact and magnetic
    halos of processorHalo, the history): id, centre, axis, velocity,
    angular velocity, length and diameter, streamed in that order (as one
    block of bytes in binary streams: lists of records are contiguous),
    with its views as fiberCore's bodies.

SourceFiles
    fiberRecord.C

\*---------------------------------------------------------------------------*/

#ifndef fiberRecord_H
#define fiberRecord_H

#include "vector.H"
#include "List.H"
#include "fiberContact.H"
#include "periodicPoleSum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class fiberParticle;

/*---------------------------------------------------------------------------*\
                         Class fiberRecord Declaration
\*---------------------------------------------------------------------------*/

struct fiberRecord
{
    label id;
    vector centre;
    vector axis;
    vector U;
    vector omega;
    scalar length;
    scalar diameter;

    fiberRecord();

    explicit fiberRecord(const fiberParticle& p);

    fiberRecord(const label id, const fiberCore::bodyState& body);

    //- As a body for the contacts
    fiberCore::bodyState body() const;

    //- As a fiber for the magnetic pole sum
    fiberCore::magneticFiber magnetic() const;

    bool operator==(const fiberRecord& r) const;
    bool operator!=(const fiberRecord& r) const;
};


Istream& operator>>(Istream& is, fiberRecord& r);
Ostream& operator<<(Ostream& os, const fiberRecord& r);

//- Plain data: lists of records stream as blocks of bytes
template<>
struct is_contiguous<fiberRecord> : std::true_type {};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
