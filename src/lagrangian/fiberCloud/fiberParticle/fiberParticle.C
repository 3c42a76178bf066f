/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "fiberParticle.H"
#include "fiberCloud.H"
#include "transform.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<fiberParticle>, 0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fiberParticle::move
(
    fiberCloud& cloud,
    trackingData& td,
    const scalar dt
)
{
    td.switchProcessor = false;
    td.keepParticle = true;

    while (td.keepParticle && !td.switchProcessor && stepFraction() < 1)
    {
        const scalar f = 1 - stepFraction();
        trackToAndHitFace(f*dt*U_, f, cloud, td);
    }

    return td.keepParticle;
}


void Foam::fiberParticle::hitProcessorPatch(fiberCloud&, trackingData& td)
{
    td.switchProcessor = true;
}


void Foam::fiberParticle::hitWallPatch(fiberCloud&, trackingData&)
{
    const vector nw = normal();
    const scalar Un = U_ & nw;
    if (Un > 0)
    {
        U_ -= 2*Un*nw;
    }
}


void Foam::fiberParticle::transformProperties(const tensor& T)
{
    particle::transformProperties(T);
    axis_ = transform(T, axis_);
    U_ = transform(T, U_);
    omega_ = transform(T, omega_);
}


void Foam::fiberParticle::transformProperties(const vector& separation)
{
    particle::transformProperties(separation);
}


// ************************************************************************* //
