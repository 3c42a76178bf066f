/*---------------------------------------------------------------------------*\
  fiberFoam | particle-level simulation of magnetorheological fiber suspensions
-------------------------------------------------------------------------------
License
    This file is part of fiberFoam, distributed under the GNU General Public
    License version 3 or later, as OpenFOAM is (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "twoWayCoupling.H"
#include "fiberCloud.H"
#include "eigenConversion.H"
#include "torquePair.H"
#include "PstreamBuffers.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace couplingModels
{
    defineTypeNameAndDebug(twoWayCoupling, 0);
    addToRunTimeSelectionTable(couplingModel, twoWayCoupling, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::couplingModels::twoWayCoupling::addPointForce
(
    const vector& p,
    const vector& f
)
{
    const shearBox& box = cloud_.box();
    for (const fiberCore::kernelWeight& c : kernel_.weights(toEigen(p)))
    {
        const label index = box.index(c.ijk);
        const vector fc(c.weight*f);
        if (box.ownerProc(index) == Pstream::myProcNo())
        {
            source_[box.ownerCell(index)] += fc;
        }
        else
        {
            remote_[box.ownerProc(index)].append
            (
                Tuple2<label, vector>(box.ownerCell(index), fc)
            );
        }
        torque_ += toFoam(c.centre) ^ fc;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingModels::twoWayCoupling::twoWayCoupling
(
    const dictionary& dict,
    const fiberCloud& cloud
)
:
    couplingModel(dict, cloud),
    kernel_(cloud.box().kernel()),
    source_
    (
        IOobject
        (
            "fiberMomentumSource",
            cloud.mesh().time().timeName(),
            cloud.mesh()
        ),
        cloud.mesh(),
        dimensionedVector(dimAcceleration, Zero)
    ),
    remote_(Pstream::nProcs()),
    force_(Zero),
    torque_(Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingModels::twoWayCoupling::clear()
{
    source_.field() = Zero;
    for (auto& list : remote_)
    {
        list.clear();
    }
    force_ = Zero;
    torque_ = Zero;
}


void Foam::couplingModels::twoWayCoupling::deposit
(
    const vector& centre,
    const vector& axis,
    const scalar diameter,
    const vector& F,
    const vector& T
)
{
    addPointForce(centre, -F);

    for
    (
        const fiberCore::pointForce& pf
      : fiberCore::torquePair(-toEigen(T), toEigen(axis), diameter)
    )
    {
        addPointForce(centre + toFoam(pf.offset), toFoam(pf.force));
    }
}


void Foam::couplingModels::twoWayCoupling::finish()
{
    if (Pstream::parRun())
    {
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        forAll(remote_, proci)
        {
            if (proci != Pstream::myProcNo())
            {
                UOPstream toProc(proci, buffers);
                toProc << remote_[proci];
            }
        }
        buffers.finishedSends();
        forAll(remote_, proci)
        {
            if (proci != Pstream::myProcNo())
            {
                UIPstream fromProc(proci, buffers);
                List<Tuple2<label, vector>> received(fromProc);
                for (const Tuple2<label, vector>& entry : received)
                {
                    source_[entry.first()] += entry.second();
                }
            }
        }
    }

    // The force as the fluid has it (the field's integral); the torque from
    // the kernel's unwrapped cell centres
    force_ = gSum(source_.field());
    reduce(torque_, sumOp<vector>());

    const scalarField& V = cloud_.mesh().V();
    source_.field() /= cloud_.fluidDensity()*V;
}


// ************************************************************************* //
