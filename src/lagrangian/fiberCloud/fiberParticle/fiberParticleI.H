/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

inline Foam::fiberParticle::fiberParticle
(
    const polyMesh& mesh,
    const vector& position,
    const label celli,
    const vector& axis,
    const scalar length,
    const scalar diameter,
    const label id
)
:
    particle(mesh, position, celli),
    axis_(axis/mag(axis)),
    U_(Zero),
    omega_(Zero),
    length_(length),
    diameter_(diameter),
    id_(id),
    subStepping_(false),
    nextSolve_(0),
    place_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline const Foam::vector& Foam::fiberParticle::axis() const
{
    return axis_;
}


inline Foam::vector& Foam::fiberParticle::axis()
{
    return axis_;
}


inline const Foam::vector& Foam::fiberParticle::U() const
{
    return U_;
}


inline Foam::vector& Foam::fiberParticle::U()
{
    return U_;
}


inline const Foam::vector& Foam::fiberParticle::omega() const
{
    return omega_;
}


inline Foam::vector& Foam::fiberParticle::omega()
{
    return omega_;
}


inline Foam::scalar Foam::fiberParticle::length() const
{
    return length_;
}


inline Foam::scalar Foam::fiberParticle::diameter() const
{
    return diameter_;
}


inline Foam::label Foam::fiberParticle::id() const
{
    return id_;
}


inline bool Foam::fiberParticle::subStepping() const
{
    return subStepping_;
}


inline bool& Foam::fiberParticle::subStepping()
{
    return subStepping_;
}


inline Foam::scalar Foam::fiberParticle::nextSolve() const
{
    return nextSolve_;
}


inline Foam::scalar& Foam::fiberParticle::nextSolve()
{
    return nextSolve_;
}


inline Foam::label Foam::fiberParticle::place() const
{
    return place_;
}


inline Foam::label& Foam::fiberParticle::place()
{
    return place_;
}


// ************************************************************************* //
