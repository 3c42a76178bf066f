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
#include "stressletDipoles.H"
#include "dictionaryKeys.H"
#include "Tuple2.H"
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


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Add v to a remote cell's entry
template<class Type>
void accumulate
(
    Foam::Map<Type>& remote,
    const Foam::label celli,
    const Type& v
)
{
    auto iter = remote.find(celli);
    if (iter.found())
    {
        *iter += v;
    }
    else
    {
        remote.insert(celli, v);
    }
}


//- Send each processor the sums on its cells, and add those received
template<class Type>
void addRemote
(
    const Foam::processorHalo& halo,
    const Foam::List<Foam::Map<Type>>& remote,
    Foam::Field<Type>& field
)
{
    using namespace Foam;

    List<DynamicList<Tuple2<label, Type>>> toEach(remote.size());
    forAll(remote, proci)
    {
        forAllConstIters(remote[proci], iter)
        {
            toEach[proci].append(Tuple2<label, Type>(iter.key(), iter.val()));
        }
    }
    for (const Tuple2<label, Type>& entry : halo.sendEach(toEach))
    {
        field[entry.first()] += entry.second();
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::couplingModels::twoWayCoupling::addPointForce
(
    const vector& p,
    const vector& f,
    const scalar heldDrag
)
{
    // The force keeps its moment (a weight may be negative next to a
    // wall); the held drag, a damping rate, is spread over the same cells
    // with the weights that dominate the exchange through them (the
    // stresslet's dipoles carry none)
    const shearBox& box = cloud_.box();
    const fiberCore::boxKernel::stencil cells(kernel_.weights(toEigen(p)));
    const fiberCore::boxKernel::stencil rates
    (
        heldDrag > 0 ? kernel_.dominatingWeights(toEigen(p)) : cells
    );
    for (std::size_t k = 0; k < cells.size(); ++k)
    {
        const fiberCore::kernelWeight& c = cells[k];
        const labelPair owner(box.owner(c.ijk));
        const vector fc(c.weight*f);
        const scalar kc(rates[k].weight*heldDrag);
        if (owner.first() == Pstream::myProcNo())
        {
            source_[owner.second()] += fc;
            dragRate_[owner.second()] += kc;
        }
        else
        {
            accumulate(remote_[owner.first()], owner.second(), fc);
            if (heldDrag > 0)
            {
                accumulate(remoteDrag_[owner.first()], owner.second(), kc);
            }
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
    stresslet_(dict.getOrDefault<bool>("stresslet", false)),
    source_
    (
        cellFieldIO(cloud.mesh(), "fiberMomentumSource"),
        cloud.mesh(),
        dimensionedVector(dimAcceleration, Zero)
    ),
    dragRate_
    (
        cellFieldIO(cloud.mesh(), "fiberDragRate"),
        cloud.mesh(),
        dimensionedScalar(inv(dimTime), Zero)
    ),
    remote_(Pstream::nProcs()),
    remoteDrag_(Pstream::nProcs()),
    force_(Zero),
    torque_(Zero)
{
    warnUnknownKeys(dict, {"type", "stresslet"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingModels::twoWayCoupling::clear()
{
    source_.field() = Zero;
    dragRate_.field() = Zero;
    for (auto& list : remote_)
    {
        list.clear();
    }
    for (auto& list : remoteDrag_)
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
    const vector& T,
    const tensor& S,
    const scalar heldDrag
)
{
    addPointForce(centre, -F, heldDrag);
    if (stresslet_)
    {
        for
        (
            const fiberCore::pointForce& pf
          : fiberCore::stressletDipoles(toEigen(S), diameter)
        )
        {
            addPointForce(centre + toFoam(pf.offset), toFoam(pf.force), 0);
        }
    }

    for
    (
        const fiberCore::pointForce& pf
      : fiberCore::torquePairs(-toEigen(T), toEigen(axis), diameter)
    )
    {
        addPointForce(centre + toFoam(pf.offset), toFoam(pf.force), 0);
    }
}


void Foam::couplingModels::twoWayCoupling::finish()
{
    if (Pstream::parRun())
    {
        addRemote(cloud_.halo(), remote_, source_.field());
        addRemote(cloud_.halo(), remoteDrag_, dragRate_.field());
    }

    // The force as the fluid has it (the field's integral); the torque from
    // the kernel's unwrapped cell centres
    force_ = gSum(source_.field());
    reduce(torque_, sumOp<vector>());

    const scalarField& V = cloud_.mesh().V();
    source_.field() /= cloud_.fluidDensity()*V;
    dragRate_.field() /= cloud_.fluidDensity()*V;
}


// ************************************************************************* //
